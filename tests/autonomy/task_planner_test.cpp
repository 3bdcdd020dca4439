#include "autonomy_process/task_planner/task_planner.h"

#include <catch2/catch.hpp>

using namespace helmsman;

namespace {

ShipSnapshot at(double x, double y, double heading_rad, double speed_mps, double length_m = 40.0) {
  ShipSnapshot s;
  s.name = "own";
  s.length_m = length_m;
  s.beam_m = 8.0;
  s.position_m = {x, y};
  s.heading_rad = heading_rad;
  s.speed_mps = speed_mps;
  s.control = ControlMode::autonomous;
  return s;
}

Task task(TaskKind kind, std::vector<Vec2> points, bool loop = false, double dwell_s = 0.0) {
  Task t;
  t.kind = kind;
  t.points_m = std::move(points);
  t.loop = loop;
  t.dwell_s = dwell_s;
  return t;
}

}  // namespace

TEST_CASE("task planner: move to target is reached inside the arrival radius and stopped", "[task]") {
  TaskPlanner tp;  // 0.25 L = 10 m for 40 m, stopped below 0.25 m/s
  tp.set_task(task(TaskKind::move_to, {{100, 0}}));
  std::vector<TaskEvent> ev;
  auto g = tp.update(at(0, 0, 0, 5), 0.0, ev);
  REQUIRE(g);
  CHECK(g->point_m.x() == 100.0);
  CHECK(g->stop_here);
  CHECK(ev.empty());
  tp.update(at(95, 0, 0, 1.0), 1.0, ev);  // close but still moving
  CHECK(ev.empty());
  tp.update(at(89, 0, 0, 0.1), 2.0, ev);  // stopped, 11 m off
  CHECK(ev.empty());
  tp.update(at(91, 0, 0, 0.1), 3.0, ev);  // stopped, 9 m off
  REQUIRE(ev.size() == 2);
  CHECK(ev[0].kind == TaskEvent::goal_reached);
  CHECK(ev[1].kind == TaskEvent::task_done);
  CHECK(tp.done());
}

TEST_CASE("task planner: stopped means over the ground (holding station in a stream)", "[task]") {
  TaskPlanner tp;
  tp.set_task(task(TaskKind::move_to, {{100, 0}}));
  std::vector<TaskEvent> ev;
  // At the goal, heading west into an east-setting stream of 0.5 m/s with
  // 0.5 m/s through the water: not moving over the ground (measured in the
  // Dover scenario: the ship hovered 17 m from its goal for 1400 s).
  const Vec2 stream(0.5, 0.0);
  tp.update(at(95, 0, 3.14159265358979, 0.5), 0.0, ev, Vec2::Zero());
  CHECK(ev.empty());  // no stream: 0.5 m/s is moving
  tp.update(at(95, 0, 3.14159265358979, 0.5), 1.0, ev, stream);
  REQUIRE_FALSE(ev.empty());
  CHECK(ev[0].kind == TaskEvent::goal_reached);
  // Stopped in the water and carried by the stream: stopped as well (the
  // planner does not keep station; a ship bound with the stream stops
  // through the water at its goal: ne_bound in the Dover scenario).
  TaskPlanner drifting;
  drifting.set_task(task(TaskKind::move_to, {{100, 0}}));
  std::vector<TaskEvent> ev2;
  drifting.update(at(95, 0, 0, 0.0), 0.0, ev2, stream);
  CHECK_FALSE(ev2.empty());
  // Under way with the stream: moving by both measures.
  TaskPlanner under_way;
  under_way.set_task(task(TaskKind::move_to, {{100, 0}}));
  std::vector<TaskEvent> ev3;
  under_way.update(at(95, 0, 0, 0.5), 0.0, ev3, stream);
  CHECK(ev3.empty());
}

TEST_CASE("task planner: waypoints are passed through, the last is a stop", "[task]") {
  TaskPlanner tp;  // pass-through radius 2 L = 80 m
  tp.set_task(task(TaskKind::waypoints, {{500, 0}, {500, 500}}));
  std::vector<TaskEvent> ev;
  auto g = tp.update(at(0, 0, 0, 8), 0.0, ev);
  REQUIRE(g);
  CHECK_FALSE(g->stop_here);
  g = tp.update(at(430, 0, 0, 8), 1.0, ev);  // 70 m off at full speed: passed
  REQUIRE(g);
  CHECK(g->point_m == Vec2(500, 500));
  CHECK(g->stop_here);
  REQUIRE(ev.size() == 1);
  CHECK(ev[0].kind == TaskEvent::goal_reached);
  CHECK_FALSE(tp.done());
}

TEST_CASE("task planner: a shuttle dwells at each port and goes on for ever", "[task]") {
  TaskPlanner tp;
  tp.set_task(task(TaskKind::shuttle, {{0, 0}, {1000, 0}}, true, 60.0));
  std::vector<TaskEvent> ev;
  auto g = tp.update(at(0, 0, 0, 0), 0.0, ev);  // at the first port, stopped
  REQUIRE(g);
  CHECK(g->point_m == Vec2(0, 0));  // dwelling
  g = tp.update(at(0, 0, 0, 0), 59.0, ev);
  CHECK(g->point_m == Vec2(0, 0));
  g = tp.update(at(0, 0, 0, 0), 60.0, ev);
  CHECK(g->point_m == Vec2(1000, 0));
  g = tp.update(at(1000, 0, 0, 0), 200.0, ev);
  g = tp.update(at(1000, 0, 0, 0), 260.0, ev);
  CHECK(g->point_m == Vec2(0, 0));  // back to the first
  CHECK_FALSE(tp.done());
}

TEST_CASE("task planner: no task, no goal", "[task]") {
  TaskPlanner tp;
  std::vector<TaskEvent> ev;
  CHECK_FALSE(tp.update(at(0, 0, 0, 0), 0.0, ev));
  tp.set_task(task(TaskKind::none, {}));
  CHECK_FALSE(tp.update(at(0, 0, 0, 0), 0.0, ev));
  CHECK(tp.done());
}
