// helmsman_ctl against a running simulation: pause, step, resume, stop,
// manual control of a ship; the simulator's answers (accepted, rejected and
// why, none: exit 0, 1, 3) and `status`.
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

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

struct CtlResult {
  int exit = -1;
  std::string output;  // stdout and stderr
};

struct LiveRun {
  std::string dir, url, run_id, log_file;
  ChildProcess logger, sim;
  int ctl_calls = 0;

  // A real-time run at this speed factor.
  LiveRun(const std::string& name, const std::string& scenario, const std::string& speed_factor)
      : LiveRun(name, scenario, std::vector<std::string>{"--clock", "realtime", "--speed-factor", speed_factor}) {}

  LiveRun(const std::string& name, const std::string& scenario, const std::vector<std::string>& sim_args) {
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
    std::vector<std::string> argv{bin("sim_process"), "--scenario", scenario, "--run-id", run_id, "--lcm-url", url};
    argv.insert(argv.end(), sim_args.begin(), sim_args.end());
    sim = ChildProcess(argv, dir + "/sim.log");
  }

  int ctl(const std::vector<std::string>& args) { return ctl_out(args).exit; }

  // helmsman_ctl with this run's URL and id; its exit code and output.
  CtlResult ctl_out(const std::vector<std::string>& args) {
    std::vector<std::string> argv{bin("helmsman_ctl"), "--lcm-url", url, "--run-id", run_id};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string out = dir + "/ctl-" + std::to_string(++ctl_calls) + ".log";
    ChildProcess p(argv, out);
    CtlResult r;
    r.exit = p.wait(std::chrono::milliseconds(20000));
    r.output = read_file(out);
    return r;
  }

  // `status` until the simulator has published one that contains `text`
  // (it starts in the background; the startup wait may still run).
  CtlResult status(const std::string& text = "") {
    CtlResult r;
    for (int i = 0; i < 20 && (r.exit != 0 || r.output.find(text) == std::string::npos); ++i) {
      if (r.exit == 0) sleep_ms(200);
      r = ctl_out({"status"});
    }
    return r;
  }
};

// The tick in a `helmsman_ctl status` output ("run ID: tick N, ..."), -1 if none.
long long status_tick(const std::string& out) {
  const std::size_t at = out.find(": tick ");
  return at == std::string::npos ? -1 : std::atoll(out.c_str() + at + 7);
}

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
    const CtlResult course = run.ctl_out({"manual", "trainee", "east", "6"});
    CHECK(course.exit == 2);
    CHECK_THAT(course.output, Catch::Contains("manual COURSE_DEG: expected a number, got 'east'"));
    const CtlResult fly = run.ctl_out({"fly"});
    CHECK(fly.exit == 2);
    CHECK_THAT(fly.output, Catch::Contains("fly: unknown command"));
    CHECK(run.ctl({"--timeout-s", "-1", "pause"}) == 2);
  }
}

TEST_CASE("helmsman_ctl: an accepted pause stops the clock; status shows it", "[integration][ctl]") {
  LiveRun run("ctl_answer_pause", source("tests/integration/scenarios/course_keeping.yaml"), "2");
  REQUIRE(run.status().exit == 0);  // the simulator is up
  const CtlResult pause = run.ctl_out({"pause"});
  CHECK(pause.exit == 0);
  CHECK_THAT(pause.output, Catch::StartsWith("accepted: pause: paused at tick "));
  const long long paused_at = std::atoll(pause.output.c_str() + std::string("accepted: pause: paused at tick ").size());
  const CtlResult st1 = run.ctl_out({"status"});
  REQUIRE(st1.exit == 0);
  CHECK_THAT(st1.output, Catch::Contains("clock real time x2, paused"));
  CHECK(status_tick(st1.output) == paused_at);
  sleep_ms(600);  // 12 ticks at speed 2 if the clock still ran
  const CtlResult st2 = run.ctl_out({"status"});
  REQUIRE(st2.exit == 0);
  CHECK(status_tick(st2.output) == paused_at);  // the clock stopped
  for (const char* ship : {"east", "north", "drift"}) CHECK_THAT(st2.output, Catch::Contains(ship));

  const CtlResult step = run.ctl_out({"step", "3"});
  CHECK(step.exit == 0);
  CHECK_THAT(step.output, Catch::Contains("accepted: step: stepping 3 ticks from tick " + std::to_string(paused_at)));
  const CtlResult speed = run.ctl_out({"speed", "4"});
  CHECK(speed.exit == 0);
  CHECK_THAT(speed.output, Catch::Contains("accepted: speed: speed factor 4"));
  CHECK(run.ctl({"stop"}) == 0);
  CHECK(run.sim.wait(std::chrono::milliseconds(10000)) == 0);
  CHECK(run.logger.wait(std::chrono::milliseconds(10000)) == 0);

  // The answers are in the log like any event, with the request's sender.
  const RunLog log = read_run_log(run.log_file);
  int accepted = 0;
  for (const event_t& e : log.events)
    if (e.kind == event_t::KIND_CONTROL_ACCEPTED) {
      ++accepted;
      CHECK(e.other == "helmsman_ctl");
    }
  CHECK(accepted == 4);  // pause, step, speed, stop
}

TEST_CASE("helmsman_ctl: rejections exit 1 with the reason", "[integration][ctl]") {
  // Lock-step, waiting for alpha's autonomy (none is started): the simulator
  // answers from its message handler, without a tick.
  LiveRun run("ctl_answer_reject", source("tests/integration/scenarios/console.yaml"), std::vector<std::string>{});
  REQUIRE(run.status().exit == 0);
  struct Case {
    std::vector<std::string> args;
    std::string line;
  };
  const std::vector<Case> cases{
      {{"manual", "zulu", "90", "5"}, "rejected: handover zulu: unknown ship 'zulu'"},
      {{"handover", "zulu", "autonomous"}, "rejected: handover zulu: unknown ship 'zulu'"},
      {{"goal", "zulu", "10", "20"}, "rejected: task zulu: unknown ship 'zulu'"},
      {{"remove", "zulu"}, "rejected: remove zulu: unknown ship 'zulu'"},
      {{"speed", "-1"}, "rejected: speed: speed factor must be > 0, got -1"},
      {{"speed", "2"}, "rejected: speed: a lock-step run has no speed factor"},
      {{"step", "0"}, "rejected: step: steps must be >= 1, got 0"},
  };
  for (const Case& c : cases) {
    const CtlResult r = run.ctl_out(c.args);
    INFO(c.args[0] << " -> " << r.output);
    CHECK(r.exit == 1);
    CHECK_THAT(r.output, Catch::StartsWith(c.line));
  }
  // Accepted while lock-step waits: pause, and a manual order (nautical 090 = east).
  const CtlResult pause = run.ctl_out({"pause"});
  CHECK(pause.exit == 0);
  CHECK_THAT(pause.output, Catch::StartsWith("accepted: pause: paused at tick 0"));
  const CtlResult manual = run.ctl_out({"manual", "trainee", "090", "6"});
  CHECK(manual.exit == 0);
  CHECK_THAT(manual.output, Catch::StartsWith("accepted: handover trainee: control: manual (course 090, speed 6 m/s)"));
  CHECK(run.ctl({"stop"}) == 0);
  CHECK(run.sim.wait(std::chrono::milliseconds(10000)) == 0);
}

TEST_CASE("helmsman_ctl status: tick, clock, every ship's control mode, task and lag", "[integration][ctl]") {
  LiveRun run("ctl_status", source("tests/integration/scenarios/console.yaml"), std::vector<std::string>{});
  const CtlResult st = run.status("running");  // after the startup wait for alpha's autonomy (none)
  REQUIRE(st.exit == 0);
  CHECK_THAT(st.output, Catch::Contains("run ctl_status-live: tick 0, sim time 0 s, clock lock-step, running"));
  CHECK_THAT(st.output, Catch::Contains("ship     control     task                 lag [ticks]"));
  CHECK_THAT(st.output, Catch::Contains("alpha    autonomous  move to (1500, 200)  0 (max 0)"));
  CHECK_THAT(st.output, Catch::Contains("trainee  manual      none                 -"));
  // A new goal is accepted and shows in the status.
  const CtlResult goal = run.ctl_out({"goal", "alpha", "-500", "750"});
  CHECK(goal.exit == 0);
  CHECK_THAT(goal.output, Catch::StartsWith("accepted: task alpha: move to (-500, 750)"));
  const CtlResult st2 = run.ctl_out({"status"});
  REQUIRE(st2.exit == 0);
  CHECK_THAT(st2.output, Catch::Contains("alpha    autonomous  move to (-500, 750)  0 (max 0)"));
  CHECK(run.ctl({"stop"}) == 0);
  CHECK(run.sim.wait(std::chrono::milliseconds(10000)) == 0);
}

TEST_CASE("helmsman_ctl: no simulator, no answer: exit 3 within the timeout", "[integration][ctl]") {
  const std::string dir = fresh_run_dir("ctl_no_sim");
  for (const std::vector<std::string>& cmd : {std::vector<std::string>{"pause"}, {"status"}, {"goal", "a", "1", "2"}}) {
    std::vector<std::string> argv{bin("helmsman_ctl"), "--lcm-url", unique_lcm_url(), "--run-id", "nobody",
                                  "--timeout-s", "0.5"};
    argv.insert(argv.end(), cmd.begin(), cmd.end());
    ChildProcess p(argv, dir + "/ctl.log");
    CHECK(p.wait(std::chrono::milliseconds(10000)) == 3);  // -1 would be: still waiting after 10 s
  }
  const std::string out = read_file(dir + "/ctl.log");
  CHECK_THAT(out, Catch::Contains("no answer from sim_process of run 'nobody' within 0.5 s"));
  CHECK_THAT(out, Catch::Contains("no SIM_STATUS from sim_process of run 'nobody' within 0.5 s"));
}
