// Integration tests of the foundation: logger and simulator as real processes
// over loopback LCM, checked from the log they leave.
#include "process_harness.h"

#include "tools/lib/csv_export.h"
#include "tools/lib/run_log.h"
#include "tools/lib/run_summary.h"

#include "helmsman/event_t.hpp"

#include <lcm/eventlog.h>

#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

using namespace helmsman;
using namespace helmsman::test;

namespace {

RunOptions no_autonomy() {
  RunOptions o;
  o.autonomy = false;
  o.timeout = std::chrono::seconds(120);
  return o;
}

}  // namespace

TEST_CASE("course-keeping ships move in straight lines, as logged by the real processes", "[integration]") {
  const RunResult r = run_scenario(source("tests/integration/scenarios/course_keeping.yaml"), "course_keeping",
                                   no_autonomy());
  REQUIRE(r.sim_exit == 0);
  REQUIRE(r.logger_exit == 0);
  const RunLog log = read_run_log(r.log_file);
  REQUIRE(log.scenario);
  CHECK(log.scenario->name == "course_keeping");
  CHECK(log.trailing_bytes == 0);
  // Ticks 0..200 (20 s at 10 Hz), each exactly once.
  REQUIRE(log.world_states.size() == 201);
  for (size_t i = 0; i < log.world_states.size(); ++i) REQUIRE(log.world_states[i].tick == static_cast<int64_t>(i));

  const world_state_t& last = log.world_states.back();
  CHECK(last.utime == 20000000);
  const ship_state_t* east = find_ship(last, "east");
  const ship_state_t* north = find_ship(last, "north");
  const ship_state_t* drift = find_ship(last, "drift");
  REQUIRE(east);
  REQUIRE(north);
  REQUIRE(drift);
  // east: 5 m/s along x for 20 s, no drift (tau_current 0).
  CHECK(east->x_m == Approx(-500.0 + 100.0).margin(1e-6));
  CHECK(east->y_m == Approx(0.0).margin(1e-6));
  CHECK(east->heading_rad == Approx(0.0).margin(1e-12));
  // north: 4 m/s along y for 20 s.
  CHECK(north->x_m == Approx(300.0).margin(1e-6));
  CHECK(north->y_m == Approx(-600.0 + 80.0).margin(1e-6));
  // drift: at rest, carried by the 0.5 m/s northward current (tau_current 1).
  CHECK(drift->x_m == Approx(500.0).margin(1e-6));
  CHECK(drift->y_m == Approx(500.0 + 10.0).margin(1e-6));
  CHECK_FALSE(east->collided);

  // The run ended normally and said so.
  bool run_end = false;
  for (const event_t& e : log.events) run_end |= e.kind == event_t::KIND_RUN_END;
  CHECK(run_end);
}

TEST_CASE("collisions stop the ships involved and are reported", "[integration]") {
  const RunResult r = run_scenario(source("tests/integration/scenarios/collision.yaml"), "collision", no_autonomy());
  REQUIRE(r.sim_exit == 0);
  const RunLog log = read_run_log(r.log_file);
  const RunSummary summary = summarize(log);

  // Bows meet at x = 0 after (600 - 40) / 10 = 56 s; the grounder's bow
  // reaches the land at x = 400 after (400 - 220) / 5 = 36 s.
  const world_state_t& last = log.world_states.back();
  const ship_state_t* west = find_ship(last, "west");
  const ship_state_t* east = find_ship(last, "east");
  const ship_state_t* grounder = find_ship(last, "grounder");
  REQUIRE(west);
  REQUIRE(east);
  REQUIRE(grounder);
  CHECK(west->collided);
  CHECK(east->collided);
  CHECK(grounder->collided);
  CHECK(west->speed_mps == 0.0);
  CHECK(west->x_m == Approx(-20.0).margin(0.6));
  CHECK(east->x_m == Approx(20.0).margin(0.6));
  CHECK(grounder->x_m == Approx(380.0).margin(0.6));

  bool ship_ship = false, ship_land = false;
  for (const event_t& e : log.events) {
    if (e.kind != event_t::KIND_COLLISION) continue;
    if ((e.ship == "west" && e.other == "east") || (e.ship == "east" && e.other == "west")) {
      ship_ship = true;
      CHECK(e.utime == Approx(56e6).margin(0.15e6));
    }
    if (e.ship == "grounder" && e.other == "land") {
      ship_land = true;
      CHECK(e.utime == Approx(36e6).margin(0.15e6));
    }
  }
  CHECK(ship_ship);
  CHECK(ship_land);
  CHECK(summary.collisions.size() >= 2);
}

TEST_CASE("two lock-step runs give identical trajectories", "[integration][determinism]") {
  const std::string scenario = source("tests/integration/scenarios/collision.yaml");
  const RunResult a = run_scenario(scenario, "determinism_a", no_autonomy());
  const RunResult b = run_scenario(scenario, "determinism_b", no_autonomy());
  REQUIRE(a.sim_exit == 0);
  REQUIRE(b.sim_exit == 0);
  const std::string csv_a = to_csv(read_run_log(a.log_file));
  const std::string csv_b = to_csv(read_run_log(b.log_file));
  CHECK(csv_a.size() > 1000);
  CHECK(csv_a == csv_b);
}

TEST_CASE("a logger stopped by a signal leaves a complete, readable log", "[integration][logger]") {
  const std::string dir = fresh_run_dir("logger_signal");
  const std::string url = unique_lcm_url();
  const std::string log_file = dir + "/run.lcmlog";
  const std::string ready = dir + "/ready";
  for (const int sig : {SIGINT, SIGTERM}) {
    ChildProcess logger({bin("helmsman_logger"), "--output", log_file, "--lcm-url", url, "--ready-file", ready,
                         "--quiet"},
                        dir + "/logger.log");
    for (int i = 0; i < 500 && !std::ifstream(ready).good(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // A real-time run that would last 60 s; stop the logger after about 1 s.
    ChildProcess sim({bin("sim_process"), "--scenario", source("tests/integration/scenarios/course_keeping.yaml"),
                      "--run-id", "sig", "--lcm-url", url, "--no-autonomy", "--clock", "realtime",
                      "--duration-s", "60"},
                     dir + "/sim.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    kill(logger.pid(), sig);
    CHECK(logger.wait(std::chrono::milliseconds(5000)) == 0);
    sim.terminate();
    CHECK(sim.wait(std::chrono::milliseconds(5000)) == 0);
    const RunLog log = read_run_log(log_file);
    CHECK(log.trailing_bytes == 0);
    CHECK(log.world_states.size() >= 3);
    std::remove(ready.c_str());
  }
}

TEST_CASE("the simulator rejects a bad scenario with one clear error and exit code 2", "[integration]") {
  const std::string dir = fresh_run_dir("bad_scenario");
  const std::string bad = dir + "/bad.yaml";
  {
    std::ofstream out(bad);
    out << "name: bad\nmap:\n  area: {length_m: -5, width_m: 100}\n  navmesh: []\nvessel_classes: {}\nships: []\n";
  }
  ChildProcess sim({bin("sim_process"), "--scenario", bad, "--run-id", "x", "--lcm-url", unique_lcm_url()},
                   dir + "/sim.log");
  CHECK(sim.wait(std::chrono::milliseconds(10000)) == 2);
  const std::string out = read_file(dir + "/sim.log");
  CHECK_THAT(out, Catch::Contains(bad + ":3:"));
  CHECK_THAT(out, Catch::Contains("map.area.length_m: must be in [1, 2e+06], got -5"));

  ChildProcess bad_opt({bin("sim_process"), "--scenario", bad, "--run-id", "x", "--clock", "sundial"},
                       dir + "/opt.log");
  CHECK(bad_opt.wait(std::chrono::milliseconds(10000)) == 2);
  CHECK_THAT(read_file(dir + "/opt.log"), Catch::Contains("--clock"));
}

TEST_CASE("the log holds the scenario once although the simulator resends it every second",
          "[integration][logger]") {
  RunOptions o = no_autonomy();
  // 4 s of real time: the simulator publishes SCENARIO at least 4 times.
  o.sim_args = {"--clock", "realtime", "--duration-s", "4"};
  const RunResult r = run_scenario(source("tests/integration/scenarios/course_keeping.yaml"), "scenario_once", o);
  REQUIRE(r.sim_exit == 0);
  int scenarios = 0, states = 0;
  lcm_eventlog_t* log = lcm_eventlog_create(r.log_file.c_str(), "r");
  REQUIRE(log);
  while (lcm_eventlog_event_t* ev = lcm_eventlog_read_next_event(log)) {
    const std::string channel(ev->channel, ev->channellen);
    scenarios += channel == "SCENARIO";
    states += channel == "WORLD_STATE";
    lcm_eventlog_free_event(ev);
  }
  lcm_eventlog_destroy(log);
  CHECK(states >= 40);
  CHECK(scenarios == 1);
  // (Late joiners still get it from the bus: see the autonomy rejoin test.)
  const RunLog rl = read_run_log(r.log_file);
  REQUIRE(rl.scenario);
  CHECK(rl.scenario->name == "course_keeping");
}
