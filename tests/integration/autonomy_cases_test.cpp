// Thesis cases over loopback with the real processes (logger, simulator, one
// autonomy process per autonomous ship), checked from the log.
#include "process_harness.h"

#include "tools/lib/run_log.h"
#include "tools/lib/run_summary.h"

#include "common/geometry.h"

#include "helmsman/event_t.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;
using namespace helmsman::test;

namespace {

RunOptions with_autonomy(std::vector<std::string> ships) {
  RunOptions o;
  o.autonomous_ships = std::move(ships);
  o.timeout = std::chrono::seconds(300);
  return o;
}

bool has_event(const RunLog& log, int8_t kind, const std::string& ship) {
  for (const event_t& e : log.events)
    if (e.kind == kind && e.ship == ship) return true;
  return false;
}

}  // namespace

TEST_CASE("case 5.1.2: the ship turns round and stops at its goal", "[integration][autonomy]") {
  const RunResult r = run_scenario(source("scenarios/evaluation/case_5_1_02_approach.yaml"), "case_5_1_2",
                                   with_autonomy({"own"}));
  REQUIRE(r.sim_exit == 0);
  REQUIRE(r.autonomy_exits == std::vector<int>{0});
  const RunLog log = read_run_log(r.log_file);
  const ship_state_t* own = find_ship(log.world_states.back(), "own");
  REQUIRE(own);
  CHECK_FALSE(own->collided);
  const Vec2 goal(100, 200);
  const double final_error_m = (Vec2(own->x_m, own->y_m) - goal).norm();
  INFO("final position (" << own->x_m << ", " << own->y_m << "), " << final_error_m << " m from the goal");
  CHECK(final_error_m < 8.0);  // "within a few metres": a quarter of its 30 m length
  CHECK(std::abs(own->speed_mps) < 0.3);
  CHECK(has_event(log, event_t::KIND_TASK_DONE, "own"));
  // It turned round rather than reversing the whole way: it went ahead (positive
  // speed) for most of the run, never ran astern faster than 1 m/s, and never
  // overshot the goal's latitude by more than a ship length.
  double min_speed = 0.0, max_y = -1e9;
  for (const world_state_t& ws : log.world_states) {
    const ship_state_t* s = find_ship(ws, "own");
    min_speed = std::min(min_speed, s->speed_mps);
    max_y = std::max(max_y, s->y_m);
  }
  CHECK(min_speed > -1.0);
  CHECK(max_y < 200.0 + 30.0);
  CHECK(log.world_states.back().utime < 240e6);
}

TEST_CASE("case 5.1.9: head-on, own turns to starboard and passes port to port", "[integration][autonomy]") {
  const RunResult r =
      run_scenario(source("scenarios/evaluation/case_5_1_09_rule14.yaml"), "case_5_1_9", with_autonomy({"own"}));
  REQUIRE(r.sim_exit == 0);
  const RunLog log = read_run_log(r.log_file);

  // Closest approach, and on which side of own the other ship was then.
  double best_d = 1e300, side = 0.0, first_turn = 0.0;
  for (const world_state_t& ws : log.world_states) {
    const ship_state_t* own = find_ship(ws, "own");
    const ship_state_t* other = find_ship(ws, "other");
    REQUIRE(own);
    REQUIRE(other);
    CHECK_FALSE(own->collided);
    const Vec2 rel(other->x_m - own->x_m, other->y_m - own->y_m);
    if (rel.norm() < best_d) {
      best_d = rel.norm();
      side = cross(heading_vector(own->heading_rad), rel);  // > 0: other on own's port side
    }
    // The first clear alteration (more than 5 deg) from the initial heading 0.
    if (first_turn == 0.0 && std::abs(normalize_angle(own->heading_rad)) > 5.0 * kPi / 180.0)
      first_turn = normalize_angle(own->heading_rad);
  }
  INFO("closest approach " << best_d << " m");
  CHECK(side > 0.0);         // port to port
  CHECK(first_turn < 0.0);   // to starboard (clockwise)
  const RunSummary summary = summarize(log);
  double hull_m = 0.0;
  for (const ShipSummary& s : summary.ships)
    if (s.name == "own")
      for (const ClosestApproach& c : s.closest)
        if (c.other == "other") hull_m = c.hull_m;
  CHECK(hull_m >= 2 * 30.0);  // two ship lengths between hulls in open water
  CHECK(has_event(log, event_t::KIND_TASK_DONE, "own"));
  bool rule14 = false;
  for (const event_t& e : log.events)
    rule14 |= e.kind == event_t::KIND_SITUATION_START && e.ship == "own" && e.rule == "rule14";
  CHECK(rule14);
}
