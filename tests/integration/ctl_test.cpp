// helmsman_ctl against a running real-time simulation: pause, step, resume,
// stop, and manual control of a ship.
#include "process_harness.h"

#include "tools/lib/run_log.h"

#include "helmsman/event_t.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <thread>

using namespace helmsman;
using namespace helmsman::test;

namespace {

struct LiveRun {
  std::string dir, url, run_id, log_file;
  ChildProcess logger, sim;

  explicit LiveRun(const std::string& name, const std::string& scenario, const std::string& speed_factor) {
    dir = fresh_run_dir(name);
    url = unique_lcm_url();
    run_id = name + "-live";
    log_file = dir + "/run.lcmlog";
    const std::string ready = dir + "/ready";
    logger = ChildProcess({bin("helmsman_logger"), "--output", log_file, "--lcm-url", url, "--stop-on-run-end",
                           "--ready-file", ready, "--quiet"},
                          dir + "/logger.log");
    for (int i = 0; i < 500 && !std::ifstream(ready).good(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    sim = ChildProcess({bin("sim_process"), "--scenario", scenario, "--run-id", run_id, "--lcm-url", url,
                        "--clock", "realtime", "--speed-factor", speed_factor},
                       dir + "/sim.log");
  }

  int ctl(const std::vector<std::string>& args) {
    std::vector<std::string> argv{bin("helmsman_ctl"), "--lcm-url", url, "--run-id", run_id};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess p(argv, dir + "/ctl.log");
    return p.wait(std::chrono::milliseconds(10000));
  }
};

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

}  // namespace

TEST_CASE("helmsman_ctl pauses, steps, resumes and stops a real-time run", "[integration][ctl]") {
  LiveRun run("ctl_pause", source("tests/integration/scenarios/course_keeping.yaml"), "2");
  sleep_ms(800);
  REQUIRE(run.ctl({"pause"}) == 0);
  sleep_ms(1500);  // paused: no new ticks, only keep-alive states
  REQUIRE(run.ctl({"step", "5"}) == 0);
  sleep_ms(1500);
  REQUIRE(run.ctl({"resume"}) == 0);
  sleep_ms(500);
  REQUIRE(run.ctl({"stop"}) == 0);
  CHECK(run.sim.wait(std::chrono::milliseconds(10000)) == 0);
  CHECK(run.logger.wait(std::chrono::milliseconds(10000)) == 0);

  const RunLog log = read_run_log(run.log_file);
  // Ticks are contiguous; the run went past the pause and ended early by the stop.
  for (size_t i = 0; i < log.world_states.size(); ++i) REQUIRE(log.world_states[i].tick == static_cast<int64_t>(i));
  CHECK(log.world_states.back().tick < 200);
  bool stop_reason = false;
  for (const event_t& e : log.events)
    if (e.kind == event_t::KIND_RUN_END) stop_reason = e.text.find("stop") != std::string::npos;
  CHECK(stop_reason);
  // About 3 s of the run were spent paused, at speed factor 2: far fewer ticks
  // than 2 x 10 x (wall time) were computed.
  CHECK(log.world_states.back().tick < 2 * 10 * 4);
}

TEST_CASE("helmsman_ctl gives a manually controlled ship a course and speed", "[integration][ctl]") {
  LiveRun run("ctl_manual", source("tests/integration/scenarios/manual.yaml"), "10");
  sleep_ms(500);
  // Course 090 (east, nautical) at 6 m/s.
  REQUIRE(run.ctl({"manual", "trainee", "90", "6"}) == 0);
  CHECK(run.sim.wait(std::chrono::milliseconds(30000)) == 0);
  CHECK(run.logger.wait(std::chrono::milliseconds(10000)) == 0);
  const RunLog log = read_run_log(run.log_file);
  const world_state_t& last = log.world_states.back();
  REQUIRE(last.ships.size() == 1);
  const ship_state_t& s = last.ships[0];
  CHECK(s.control_mode == ship_state_t::CONTROL_MANUAL);
  CHECK(s.heading_rad == Approx(0.0).margin(1e-9));  // east
  CHECK(s.speed_mps == Approx(6.0).margin(1e-9));
  CHECK(s.x_m > 0.0);  // it went east after starting northwards at the origin

  SECTION("bad arguments get one clear error and exit code 2") {
    CHECK(run.ctl({"manual", "trainee", "east", "6"}) == 2);
    CHECK(run.ctl({"speed", "-1"}) == 2);
    CHECK(run.ctl({"fly"}) == 2);
    const std::string out = read_file(run.dir + "/ctl.log");
    CHECK_THAT(out, Catch::Contains("manual COURSE_DEG: expected a number, got 'east'"));
    CHECK_THAT(out, Catch::Contains("speed FACTOR: must be > 0"));
    CHECK_THAT(out, Catch::Contains("fly: unknown command"));
  }
}
