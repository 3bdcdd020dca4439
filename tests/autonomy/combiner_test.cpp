// Combiner (thesis ch. 4.2.4.4, alg. 8; SPEC section 4): interface and
// factory, speed limits, single-cycle decisions, and closed loops that step
// a simple kinematic ship (SPEC section 1, written here, not the simulator's)
// at 10 Hz.
#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/combiners/potential_field_combiner.h"
#include "autonomy_process/local_planner/local_planner.h"
#include "autonomy_process/local_planner/modules/route_bounds.h"
#include "autonomy_process/local_planner/modules/target.h"

#include "autonomy/closed_loop.h"
#include "autonomy_process/planner_params.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace helmsman;
using namespace helmsman::test;

namespace {

using Loop = ClosedLoop<PotentialFieldCombiner>;

}  // namespace

TEST_CASE("combined speed limits: max of lowers, min of uppers, within the class", "[combiner]") {
  VesselClass cls;  // v in [-2, 10]
  SECTION("no limits: the class's range") {
    const SpeedLimits l = combined_speed_limits(BehaviorData{}, cls);
    CHECK(l.lower_mps == -2.0);
    CHECK(l.upper_mps == 10.0);
  }
  SECTION("several modules") {
    BehaviorData d;
    d.limit_speed(1.0, 8.0);
    d.limit_speed(2.0, 12.0);
    d.limit_speed(-5.0, 7.5);
    const SpeedLimits l = combined_speed_limits(d, cls);
    CHECK(l.lower_mps == 2.0);
    CHECK(l.upper_mps == 7.5);
  }
  SECTION("conflicting limits resolve to the slower one") {
    BehaviorData d;
    d.limit_speed(9.0, 5.0);
    const SpeedLimits l = combined_speed_limits(d, cls);
    CHECK(l.lower_mps == 5.0);
    CHECK(l.upper_mps == 5.0);
  }
}

TEST_CASE("combiner factory by name", "[combiner]") {
  const auto names = combiner_names();
  REQUIRE(std::find(names.begin(), names.end(), "potential_field") != names.end());
  auto c = make_combiner("potential_field", {});
  REQUIRE(c);
  CHECK(std::string(c->name()) == "potential_field");
  CHECK_FALSE(make_combiner("no_such_combiner", {}));
  for (const auto& n : names) CHECK(make_combiner(n, {}));
}

// Defaults and every key: tests/autonomy/planner_params_test.cpp.
TEST_CASE("potential-field config reads its own keys and the shared target keys", "[combiner]") {
  const auto c = PotentialFieldConfig::from_params({{"potential_field.horizon_steps", 12.0}, {"combiner.ahead_angle_rad", 0.3}});
  CHECK(c.horizon_steps == 12);
  CHECK(c.target.ahead_angle_rad == 0.3);
}

TEST_CASE("single cycle decisions in open water", "[combiner]") {
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  VesselClass cls;  // 20 x 5 m, v_max 10, a 0.5 / -0.5, omega 0.1
  PotentialFieldCombiner comb;

  SECTION("target ahead: upper speed limit, plan reaches the horizon") {
    const Route route = mesh.plan({0, 0}, {800, 0});
    BehaviorData data;
    data.limit_speed(-10.0, 7.0);
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 5.0, Vec2(800, 0)), data, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(dbg.combiner == "potential_field");
    CHECK(dbg.v_upper_mps == 7.0);
    CHECK(u.v_target_mps == Approx(6.0));  // 5 + a_max * dt(2 s), towards the limit 7
    CHECK(u.a_mps2 == Approx(0.5));
    CHECK(u.psi_target_rad == Approx(0.0).margin(1e-9));
    CHECK(u.omega_radps == 0.0);           // no turn in the first step: rate |dpsi| / dt
    // The chosen chain runs from the root to t_max = 30 steps of 2 s.
    REQUIRE(!dbg.nodes.empty());
    CHECK(dbg.nodes[0].parent == -1);
    double t_last = 0.0;
    int chosen = 0;
    for (const auto& n : dbg.nodes)
      if (n.chosen) {
        ++chosen;
        t_last = std::max(t_last, n.t_s);
      }
    CHECK(chosen == 31);
    CHECK(t_last == Approx(60.0));
  }
  SECTION("target at the side (45 deg): keep speed, turn in") {
    const Route route = mesh.plan({0, 0}, {500, 500});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 6.0, Vec2(500, 500)), {}, &dbg);
    CHECK(u.v_target_mps == Approx(6.0));
    CHECK(u.psi_target_rad == Approx(0.2));  // omega_max * dt, to port
  }
  SECTION("target behind, outside the turning circle, open water: keep speed and turn") {
    // 500 m, within 10 turning diameters (2 km), but the turn at 8 m/s
    // (radius 80 m, the rate omega_max at any speed) reaches it: no slowing.
    const Route route = mesh.plan({0, 0}, {-500, 10});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 8.0, Vec2(-500, 10)), {}, &dbg);
    CHECK(u.v_target_mps == Approx(8.0));
    CHECK(u.psi_target_rad == Approx(0.2));  // the goal is slightly to port
  }
  SECTION("target behind, outside the turning circle, the turn to it forbidden: slow to the turn-in speed") {
    // A rule forbids the port turn (19(d)(ii) for a ship abaft the port
    // beam): running on at speed would only carry own away.
    const Route route = mesh.plan({0, 0}, {-500, 10});
    BehaviorData data;
    data.forbid_turns({"rule19", "t1", true, false});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 8.0, Vec2(-500, 10)), data, &dbg);
    CHECK(u.v_target_mps == Approx(7.0));  // 8 - |a_min| * 2 s, on the way to 3
  }
  SECTION("target behind, inside the turning circle: slow to the turn-in speed (0.3 v_max) and turn") {
    // Circle to port centred (0, 80), radius 80 m; the goal 14 m from its
    // centre: at speed own would circle round it.
    const Route route = mesh.plan({0, 0}, {-10, 70});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 8.0, Vec2(-10, 70)), {}, &dbg);
    CHECK(u.v_target_mps == Approx(7.0));  // 8 - |a_min| * 2 s, on the way to 3
    CHECK(u.a_mps2 == Approx(0.5));
    CHECK(u.psi_target_rad == Approx(0.2));
  }
  SECTION("target behind in a channel narrower than the turning circle: slow to the turn-in speed") {
    // 120 m wide, own 20 m from its southern bank: at 5 m/s the turn to
    // port sweeps 100 m north (and the hull), beyond the northern bank; at
    // the turn-in speed, 3 m/s, 60 m.
    const NavMesh channel({rect(-1000, -60, 1000, 60)});
    const Route route = channel.plan({0, -40}, {-500, -30});
    PlanDebug dbg;
    const Command u =
        comb.combine(single_view(&channel, &route, cls, {0, -40}, 0.0, 5.0, Vec2(-500, -30)), {}, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.v_target_mps == Approx(4.0));  // 5 - |a_min| * 2 s, on the way to 3
  }
  SECTION("goal close ahead: brake so it is not overshot") {
    const Route route = mesh.plan({0, 0}, {60, 0});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 8.0, Vec2(60, 0)), {}, &dbg);
    CHECK(u.v_target_mps == Approx(7.0));  // braking distance 64 m > 60 m: full braking
    CHECK(u.a_mps2 == Approx(0.5));
  }
  SECTION("at the goal and stopped: hold") {
    const Route route = mesh.plan({0, 0}, {2, 0});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.5, 0.0, Vec2(2, 0)), {}, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.v_target_mps == 0.0);
    CHECK(u.psi_target_rad == Approx(0.5));
  }
  SECTION("no goal: stop, keep the heading") {
    Route none;
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &none, cls, {0, 0}, 1.0, 5.0, std::nullopt), {}, &dbg);
    CHECK(u.v_target_mps == Approx(4.0));  // towards 0 at |a_min|
    CHECK(u.psi_target_rad == Approx(1.0));
  }
  SECTION("current: crab into it") {
    const Route route = mesh.plan({0, 0}, {800, 0});
    WorldView w = single_view(&mesh, &route, cls, {0, 0}, 0.0, 5.0, Vec2(800, 0));
    w.environment.current_mps = Vec2(0, 0.5);  // sets north; tau_current 1
    PlanDebug dbg;
    const Command u = comb.combine(w, {}, &dbg);
    CHECK(u.psi_target_rad == Approx(-std::asin(0.5 / 5.0)).margin(1e-6));
  }
  SECTION("a repulsive source to port: the field turns the step to starboard") {
    const Route route = mesh.plan({0, 0}, {800, 0});
    BehaviorData data;
    PotentialSource wall;
    wall.kind = SourceKind::line;
    wall.strength_m = 40.0;
    wall.points_m = {{0, 15}, {300, 15}};
    data.add(wall);
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 8.0, Vec2(800, 0)), data, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.psi_target_rad < -0.05);
  }
}

TEST_CASE("backtracking takes the mirrored alternative when the improved step fails", "[combiner]") {
  // A strip whose north edge is 4 m from the ship's centre line (half beam
  // 2.5 m): a source to the south-west pushes the step to port, where the
  // bow leaves the route; the mirrored step turns to starboard instead.
  const NavMesh mesh({rect(-500, -200, 2000, 4)});
  VesselClass cls;
  const Route route = mesh.plan({0, 0}, {1500, 0});
  REQUIRE(route.valid);
  BehaviorData data;
  data.add(point_source(30.0, {5, -10}));
  PotentialFieldCombiner comb;
  PlanDebug dbg;
  const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 5.0, Vec2(1500, 0)), data, &dbg);
  CHECK(dbg.plan_valid);
  CHECK(u.psi_target_rad < -0.01);  // starboard: the mirror of the field's port correction
  // The first child of the root was rejected, the second one chosen.
  std::vector<int> children;
  for (size_t i = 0; i < dbg.nodes.size(); ++i)
    if (dbg.nodes[i].parent == 0) children.push_back(static_cast<int>(i));
  REQUIRE(children.size() == 2);
  CHECK(dbg.nodes[children[0]].invalid);
  CHECK_FALSE(dbg.nodes[children[0]].chosen);
  CHECK(dbg.nodes[children[1]].chosen);
  CHECK(dbg.nodes[children[0]].heading_rad > 0.0);
  CHECK(dbg.nodes[children[1]].heading_rad < 0.0);
}

TEST_CASE("closed loop: approach across a current (crab angle, drift in the plan)", "[combiner][closed_loop]") {
  // Case 5.1.2 in a 0.58 m/s current setting east-north-east (tau_current 1).
  // A stopped ship drifts off the goal again (the task planner's arrival
  // test catches the first arrival); here the first arrival is checked.
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  Loop loop(mesh, {100, 200});
  loop.env.current_mps = Vec2(0.5, 0.3);
  TestShip s;
  s.pos = {0, -300};
  s.psi = -1.57;
  loop.run(s, 1800);
  CHECK(loop.arrived_t > 0.0);
  CHECK(loop.arrived_t < 150.0);
  CHECK_FALSE(loop.left_mesh);
  CHECK(loop.invalid_plans == 0);
}

TEST_CASE("closed loop: alg. 8 alone (no course offsets) swerves late, inside the range", "[combiner][closed_loop]") {
  // The same obstacle with offset_count = 0: the field and the backtracking
  // alone still avoid it, but only once inside its range (the thesis's
  // "manoeuvres start late").
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  PotentialFieldConfig cfg;
  cfg.offset_count = 0;
  Loop loop(mesh, {400, 0});
  loop.combiner = PotentialFieldCombiner(cfg);
  loop.extra = {point_source(100.0, {0, 0})};
  loop.probe = Vec2(0, 0);
  TestShip s;
  s.pos = {-400, 0};
  s.v = 10.0;
  const TestShip end = loop.run(s, 2000);
  INFO("min d " << loop.min_probe_distance);
  CHECK((end.pos - Vec2(400, 0)).norm() < 5.0);
  CHECK(loop.min_probe_distance > 0.2 * 100.0);  // outside the threshold's inner fifth
  CHECK(loop.min_probe_distance < 0.9 * 100.0);  // but well inside the range
}

TEST_CASE("closed loop: a goal too close to the route's edge for the hull: stop short, inside", "[combiner][closed_loop]") {
  // The goal lies 4 m from the north edge; a 20 m ship arriving bow-on
  // would stick out 6 m (into the coast, if the edge is one). The hull
  // check keeps it inside (it ends up stopped short of it, turned across).
  const NavMesh mesh({rect(-500, -500, 500, 100)});
  Loop loop(mesh, {0, 96});
  TestShip s;
  s.pos = {0, -300};
  s.psi = kPi / 2;
  const TestShip end = loop.run(s, 1500);
  INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") v " << end.v);
  CHECK_FALSE(loop.left_mesh);
  CHECK_FALSE(loop.nan);
  CHECK(std::abs(end.v) < 0.25);
  CHECK((end.pos - Vec2(0, 96)).norm() < 0.75 * 20.0);  // within about half a length and a margin
}

TEST_CASE("limit report hold: a new binder is reported once it has held a second, a flicker is not",
          "[combiner][debug]") {
  LimitReportHold hold;
  const LimitReport a{"speed by rule06", "limits: a"}, b{"speed by rule19 t2", "limits: b"};
  CHECK(hold.update(a, 0.0).empty());
  CHECK(hold.update(a, 0.5).empty());
  CHECK(hold.update(a, 1.0) == "limits: a");
  CHECK(hold.update(a, 1.1).empty());  // reported once
  // b for 0.2 s, back to a, b again: the flicker is not reported.
  CHECK(hold.update(b, 2.0).empty());
  CHECK(hold.update(b, 2.2).empty());
  CHECK(hold.update(a, 2.3).empty());
  CHECK(hold.update(b, 2.4).empty());
  CHECK(hold.update(b, 3.3).empty());  // held 0.9 s since it came back
  CHECK(hold.update(b, 3.4) == "limits: b");
  CHECK(hold.update(b, 5.0).empty());
}

TEST_CASE("limit report: which module and ship bound own's speed and turns", "[combiner][debug]") {
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  VesselClass cls;  // v_max 10, turn-in speed 0.3 v_max = 3 m/s
  PotentialFieldCombiner comb;
  SECTION("the binding upper limit and its module") {
    BehaviorData d;
    d.limit_speed(-10.0, 6.4, "rule06: safe speed in the visibility");
    d.limit_speed(-10.0, 2.0, "rule19 t2: 19(e) steerage way");
    d.limit_speed(-10.0, 5.0, "rule19 t1: the fall back's speed");  // not binding
    d.limit_speed(1.0, 12.0, "rule19 t1: cruise speed to draw clear");
    CHECK(d.v_upper_mps == 2.0);
    CHECK(d.v_upper_by == "rule19 t2: 19(e) steerage way");
    CHECK(d.v_lower_by == "rule19 t1: cruise speed to draw clear");
    d.forbid_turns({"rule19", "t2", true, false});
    const Route route = mesh.plan({0, 0}, {800, 0});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 2.0, Vec2(800, 0)), d, &dbg);
    CHECK(dbg.speed_by.empty());  // the target ahead: the upper limit binds, not the combiner
    const LimitReport r = limit_report(d, dbg, u.v_target_mps);
    CHECK(r.text == "limits: speed <= 2.0 m/s by rule19 t2: 19(e) steerage way; speed >= 1.0 m/s by rule19 t1: "
                    "cruise speed to draw clear; no port turn: rule19 t2");
    CHECK(r.key.find("2.0") == std::string::npos);  // who, not how much: reported on a change of binder
  }
  SECTION("the combiner's turn-in speed, with the turn to port held by a rule") {
    // The goal astern, slightly to port: alg. 8 slows to the turn-in speed
    // to turn in; 19(d)(ii) holds the port turn, so own runs on slowed.
    const Route route = mesh.plan({0, 0}, {-500, 10});
    BehaviorData d;
    d.forbid_turns({"rule19", "t2", true, false});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 8.0, Vec2(-500, 10)), d, &dbg);
    CHECK(dbg.speed_by == "turn-in speed, the target far to the side, the turn to port held");
    const LimitReport r = limit_report(d, dbg, u.v_target_mps);
    CHECK(r.text.find("limits: speed <= 7.0 m/s by the combiner: turn-in speed") == 0);
    CHECK(r.text.find("(upper 10.0 m/s by the class's v_max); no port turn: rule19 t2") != std::string::npos);
  }
  SECTION("the target at the side: speed kept (never back up to the limit)") {
    const Route route = mesh.plan({0, 0}, {500, 500});
    BehaviorData d;
    d.limit_speed(-10.0, 9.0, "rule06: safe speed in the visibility");
    PlanDebug dbg;
    comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 6.0, Vec2(500, 500)), d, &dbg);
    CHECK(dbg.speed_by == "speed kept, the target at the side");
  }
}
