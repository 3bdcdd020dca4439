// AutonomyCore and TASK_<ship> messages: a task that cannot run (NaN, off
// the area, on land, no points) is rejected with a WARNING event naming the
// ship, and the ship keeps its previous task.
#include "autonomy_process/planner_params.h"
#include "autonomy_process/autonomy_core.h"
#include "common/messages.h"
#include "common/scenario_loader.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;

namespace {

const char* kScenario = R"YAML(name: task_check
map:
  area: {length_m: 2000, width_m: 1000}
  land:
    - [[-100, 300], [100, 300], [100, 500], [-100, 500]]
  navmesh:
    - [[-1000, -500], [1000, -500], [1000, 300], [100, 300], [-100, 300], [-1000, 300]]
    - [[-1000, 300], [-100, 300], [-100, 500], [-1000, 500]]
    - [[100, 300], [1000, 300], [1000, 500], [100, 500]]
vessel_classes:
  coaster: {type: power_driven, length_m: 40, beam_m: 8, v_max_mps: 10, a_max_mps2: 0.3, a_min_mps2: -0.4,
            omega_max_radps: 0.06}
ships:
  - {name: alpha, class: coaster, position_m: [-500, 0], speed_mps: 5, task: {goal: [800, 0]}}
)YAML";

world_state_t world(int64_t tick, double x_m) {
  world_state_t w{};
  w.utime = tick * 100000;
  w.run_id = "r1";
  w.tick = tick;
  w.environment.sight_ratio = 1.0;
  ship_state_t s{};
  s.name = "alpha";
  s.vessel_class = "coaster";
  s.length_m = 40;
  s.beam_m = 8;
  s.x_m = x_m;
  s.speed_mps = 5;
  s.control_mode = ship_state_t::CONTROL_AUTONOMOUS;
  w.ships = {s};
  w.num_ships = 1;
  return w;
}

task_t goal_task(std::vector<Vec2> points) {
  task_t t{};
  t.run_id = "r1";
  t.ship = "alpha";
  t.kind = task_t::KIND_MOVE_TO;
  for (const Vec2& p : points) {
    t.x_m.push_back(p.x());
    t.y_m.push_back(p.y());
  }
  t.num_points = static_cast<int32_t>(points.size());
  return t;
}

std::vector<event_t> warnings(const AutonomyOutputs& out) {
  std::vector<event_t> w;
  for (const event_t& e : out.events)
    if (e.kind == event_t::KIND_WARNING) w.push_back(e);
  return w;
}

}  // namespace

TEST_CASE("a TASK with a bad goal is rejected with a warning naming the ship", "[autonomy][task]") {
  const Scenario sc = load_scenario_from_string(kScenario, "task_check.yaml", with_planner_params({}));
  AutonomyCore core("alpha", "r1");
  core.on_scenario(to_message(sc, "r1", 0));
  AutonomyOutputs out = core.on_world_state(world(0, -500));
  REQUIRE(out.route);
  CHECK(out.route->goal_x_m == 800.0);
  REQUIRE(out.command);
  CHECK(out.command->v_target_mps > 0.0);

  struct Bad {
    const char* what;
    std::vector<Vec2> points;
    const char* text;
  };
  const Bad bad[] = {
      {"NaN goal", {Vec2(std::nan(""), 0.0)}, "task point 0 (nan, 0) is not a finite point"},
      {"goal off the area", {Vec2(5000.0, 0.0)}, "task point 0 (5000, 0) lies outside the area"},
      {"goal on land", {Vec2(0.0, 400.0)}, "task point 0 (0, 400) lies on land polygon 0"},
      {"empty goal", {}, "a goal needs exactly 1 point, got 0"},
  };
  int64_t tick = 1;
  for (const Bad& b : bad) {
    INFO(b.what);
    core.on_task(goal_task(b.points));
    out = core.on_world_state(world(tick, -500 + tick));
    const std::vector<event_t> w = warnings(out);
    REQUIRE(w.size() == 1);
    CHECK(w[0].ship == "alpha");
    CHECK(w[0].source == "autonomy_process/alpha");
    CHECK(w[0].utime == tick * 100000);
    CHECK_THAT(w[0].text, Catch::StartsWith("ship 'alpha': TASK_alpha rejected: "));
    CHECK_THAT(w[0].text, Catch::Contains(b.text));
    CHECK_THAT(w[0].text, Catch::EndsWith("keeping the previous task"));
    // The previous task stands: no new route, still under way to (800, 0).
    CHECK_FALSE(out.route);
    REQUIRE(out.command);
    CHECK(out.command->v_target_mps > 0.0);
    ++tick;
    out = core.on_world_state(world(tick, -500 + tick));
    CHECK(warnings(out).empty());  // once per bad task
    ++tick;
  }

  SECTION("a good task after bad ones replaces the task") {
    core.on_task(goal_task({Vec2(-800.0, 200.0)}));
    out = core.on_world_state(world(tick, -500));
    CHECK(warnings(out).empty());
    REQUIRE(out.route);
    CHECK(out.route->goal_x_m == -800.0);
    CHECK(out.route->goal_y_m == 200.0);
  }
  SECTION("an unknown task kind is rejected too") {
    task_t t = goal_task({Vec2(-800.0, 200.0)});
    t.kind = 42;
    core.on_task(t);
    out = core.on_world_state(world(tick, -500));
    REQUIRE(warnings(out).size() == 1);
    CHECK_THAT(warnings(out)[0].text, Catch::Contains("unknown task kind 42"));
    CHECK_FALSE(out.route);
  }
}
