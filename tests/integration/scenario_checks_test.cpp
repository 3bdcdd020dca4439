// Names and tasks that would break a run are refused by the real processes:
// a ship name that is no valid LCM channel (autonomy_process --ship), and a
// TASK_<ship> with a goal off the area (a WARNING event, the ship keeps its task).
#include "process_harness.h"

#include "tools/lib/run_log.h"

#include "helmsman/event_t.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <thread>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("autonomy_process refuses a ship name that is no valid LCM channel", "[integration][names]") {
  const std::string dir = fresh_run_dir("ship_names");
  const std::string url = unique_lcm_url();
  SECTION("regular-expression characters (LCM compiles subscriptions as regexes)") {
    ChildProcess p({bin("autonomy_process"), "--ship", "a(b", "--run-id", "x", "--lcm-url", url}, dir + "/regex.log");
    CHECK(p.wait(std::chrono::milliseconds(10000)) == 2);
    CHECK_THAT(read_file(dir + "/regex.log"),
               Catch::Contains("autonomy_process: --ship: 'a(b' contains '(': only letters, digits, '_' and '-'"));
  }
  SECTION("longer than LCM's channel limit with the prefix PLANNER_DEBUG_") {
    ChildProcess p({bin("autonomy_process"), "--ship", std::string(80, 'a'), "--run-id", "x", "--lcm-url", url},
                   dir + "/long.log");
    CHECK(p.wait(std::chrono::milliseconds(10000)) == 2);
    CHECK_THAT(read_file(dir + "/long.log"), Catch::Contains("is 80 characters long, at most 49 are allowed"));
  }
}

TEST_CASE("helmsman_scenario check refuses a scenario name that would leave the runs folder", "[integration][names]") {
  const std::string dir = fresh_run_dir("check_names");
  const std::string text = read_file(source("tests/integration/scenarios/collision.yaml"));
  auto check = [&](const std::string& from, const std::string& to, const std::string& log) {
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    std::string bad = text;
    bad.replace(at, from.size(), to);
    const std::string file = dir + "/" + log + ".yaml";
    std::ofstream(file) << bad;
    ChildProcess p({bin("helmsman_scenario"), "check", file}, dir + "/" + log + ".log");
    CHECK(p.wait(std::chrono::milliseconds(30000)) == 2);
    return read_file(dir + "/" + log + ".log");
  };
  CHECK_THAT(check("name: collision", "name: ../../x", "traversal"),
             Catch::Contains("name: '../../x' must start with a letter or a digit"));
}

TEST_CASE("a TASK with a goal off the area gets a WARNING naming the ship and the ship keeps its task",
          "[integration][task]") {
  const std::string dir = fresh_run_dir("bad_task");
  const std::string url = unique_lcm_url();
  const std::string run_id = "bad-task-live";
  const std::string scenario = dir + "/bad_task.yaml";
  std::ofstream(scenario) << R"YAML(name: bad_task
map:
  area: {length_m: 2000, width_m: 1000}
  navmesh:
    - [[-1000, -500], [1000, -500], [1000, 500], [-1000, 500]]
vessel_classes:
  coaster: {type: power_driven, length_m: 40, beam_m: 8, v_max_mps: 8, a_max_mps2: 0.3, a_min_mps2: -0.4,
            omega_max_radps: 0.06}
ships:
  - {name: alpha, class: coaster, position_m: [-800, 0], speed_mps: 5, task: {goal: [800, 0]}}
run:
  duration_s: 120
)YAML";
  const std::string log_file = dir + "/run.lcmlog", ready = dir + "/ready";
  ChildProcess logger({bin("helmsman_logger"), "--output", log_file, "--lcm-url", url, "--stop-on-run-end",
                       "--ready-file", ready, "--quiet"},
                      dir + "/logger.log");
  for (int i = 0; i < 500 && !std::ifstream(ready).good(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ChildProcess autonomy({bin("autonomy_process"), "--ship", "alpha", "--run-id", run_id, "--lcm-url", url},
                        dir + "/autonomy_alpha.log");
  ChildProcess sim({bin("sim_process"), "--scenario", scenario, "--run-id", run_id, "--lcm-url", url, "--clock",
                    "realtime", "--speed-factor", "10"},
                   dir + "/sim.log");
  // The task is only heard once the autonomy process has the scenario: send
  // it a few times while the run goes on.
  for (int i = 0; i < 6 && sim.running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    ChildProcess ctl({bin("helmsman_ctl"), "--lcm-url", url, "--run-id", run_id, "goal", "alpha", "99999", "0"},
                     dir + "/ctl.log");
    CHECK(ctl.wait(std::chrono::milliseconds(10000)) == 0);
  }
  CHECK(sim.wait(std::chrono::milliseconds(120000)) == 0);
  CHECK(logger.wait(std::chrono::milliseconds(10000)) == 0);
  const RunLog log = read_run_log(log_file);
  int warnings = 0;
  for (const event_t& e : log.events)
    if (e.kind == event_t::KIND_WARNING && e.source == "autonomy_process/alpha") {
      ++warnings;
      CHECK(e.ship == "alpha");
      CHECK_THAT(e.text, Catch::Contains("TASK_alpha rejected: task point 0 (99999, 0) lies outside the area"));
    }
  CHECK(warnings >= 1);
  CHECK(log.tasks.size() >= 1);  // the bad tasks were on the bus
  // Still bound for (800, 0): well east of the start, inside the area.
  REQUIRE(!log.world_states.empty());
  const ship_state_t& last = log.world_states.back().ships.at(0);
  CHECK(last.x_m > -400.0);
  CHECK(last.x_m <= 1000.0);
}
