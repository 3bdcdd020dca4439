// What both combiners (potential field and search tree) must do alike: the
// same plan for the same input, the safest command when no plan is valid, and the closed loops of case 5.1.2,
// an L-shaped corridor and an obstacle dead ahead, on the kinematic ship of
// closed_loop.h.
#include "autonomy_process/local_planner/combiners/potential_field_combiner.h"
#include "autonomy_process/local_planner/combiners/search_tree_combiner.h"

#include "autonomy/closed_loop.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;
using namespace helmsman::test;

namespace {

// How well each combiner passes an obstacle dead ahead, as fractions of the
// obstacle's range: the potential field's course offsets keep (nearly) out
// of it; the search tree passes it mostly outside.
template <class C>
struct ObstaclePass;
template <>
struct ObstaclePass<PotentialFieldCombiner> {
  static constexpr double side = 0.9, distance = 0.9;
};
template <>
struct ObstaclePass<SearchTreeCombiner> {
  static constexpr double side = 0.8, distance = 0.7;
};

}  // namespace

TEMPLATE_TEST_CASE("deterministic: the same input gives the same plan", "[combiner][search_tree]",
                   PotentialFieldCombiner, SearchTreeCombiner) {
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  VesselClass cls;
  const Route route = mesh.plan({0, 0}, {300, 400});
  BehaviorData data;
  data.add(point_source(60.0, {100, 120}));
  TestType a, b;
  PlanDebug da, db;
  const auto w = single_view(&mesh, &route, cls, {0, 0}, 0.3, 6.0, Vec2(300, 400));
  const Command ua = a.combine(w, data, &da), ub = b.combine(w, data, &db);
  CHECK(ua.v_target_mps == ub.v_target_mps);
  CHECK(ua.psi_target_rad == ub.psi_target_rad);
  CHECK(ua.omega_radps == ub.omega_radps);
  REQUIRE(da.nodes.size() == db.nodes.size());
  for (size_t i = 0; i < da.nodes.size(); ++i) {
    CHECK(da.nodes[i].x_m == db.nodes[i].x_m);
    CHECK(da.nodes[i].chosen == db.nodes[i].chosen);
  }
}

TEMPLATE_TEST_CASE("no valid plan: slow down and turn away from the strongest repulsion", "[combiner][search_tree]",
                   PotentialFieldCombiner, SearchTreeCombiner) {
  // A pool barely larger than the hull: every step at 6 m/s leaves it.
  const NavMesh mesh({rect(-11, -3, 11, 3), rect(11, -3, 40, 3)});
  VesselClass cls;
  const Route route = mesh.plan({0, 0}, {30, 0});
  REQUIRE(route.valid);
  Route stay = route;  // only the pool
  stay.polygons = {route.polygons[0]};
  stay.gates.clear();
  stay.path_m = {{0, 0}, {10, 0}};
  BehaviorData data;
  data.add(point_source(50.0, {0, 20}));  // pushes south
  data.add(point_source(10.0, {-5, 0}));  // weaker, pushes east
  TestType comb;
  PlanDebug dbg;
  const Command u = comb.combine(single_view(&mesh, &stay, cls, {0, 0}, 0.0, 6.0, Vec2(10, 0)), data, &dbg);
  CHECK_FALSE(dbg.plan_valid);
  CHECK(finite(u));
  CHECK(u.v_target_mps == 0.0);
  CHECK(u.a_mps2 == Approx(0.5));
  CHECK(u.psi_target_rad == Approx(-kPi / 2));
  CHECK(u.omega_radps == Approx(0.1));
  CHECK_FALSE(dbg.reason.empty());
}

TEMPLATE_TEST_CASE("closed loop: approach, turn round and stop at the goal (case 5.1.2)",
                   "[combiner][search_tree][closed_loop]", PotentialFieldCombiner, SearchTreeCombiner) {
  // Evaluation map (open water), own ship (0, -300, -1.57), v 0, goal (100, 200).
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  const Vec2 goal(100, 200);
  for (const bool modules : {true, false}) {
    DYNAMIC_SECTION((modules ? "with route bounds and target" : "no sources at all")) {
      ClosedLoop<TestType> loop(mesh, goal);
      loop.use_modules = modules;
      TestShip s;
      s.pos = {0, -300};
      s.psi = -1.57;
      const TestShip end = loop.run(s, 1800);  // 180 s
      INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") v " << end.v << " psi " << end.psi);
      CHECK((end.pos - goal).norm() < 5.0);
      CHECK(std::abs(end.v) < 0.25);
      CHECK_FALSE(loop.left_mesh);
      CHECK_FALSE(loop.nan);
      CHECK(loop.invalid_plans == 0);
      CHECK(loop.max_speed > 9.0);  // it did go at full speed on the way
    }
  }
}

TEMPLATE_TEST_CASE("closed loop: an L-shaped corridor of three polygons", "[combiner][search_tree][closed_loop]",
                   PotentialFieldCombiner, SearchTreeCombiner) {
  // 100 m wide: east along y in [0, 100], round the corner at (0, 100), north.
  const NavMesh mesh({rect(-400, 0, 0, 100), rect(0, 0, 100, 100), rect(0, 100, 100, 500)});
  const Vec2 goal(50, 450);
  ClosedLoop<TestType> loop(mesh, goal);
  TestShip s;
  s.pos = {-350, 50};
  s.psi = 0.0;
  s.v = 5.0;
  const TestShip end = loop.run(s, 2000);
  INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") v " << end.v);
  CHECK((end.pos - goal).norm() < 5.0);
  CHECK(std::abs(end.v) < 0.25);
  CHECK_FALSE(loop.left_mesh);
  CHECK_FALSE(loop.nan);
}

TEMPLATE_TEST_CASE("closed loop: an obstacle dead ahead is passed early to starboard at speed",
                   "[combiner][search_tree][closed_loop]", PotentialFieldCombiner, SearchTreeCombiner) {
  // Case 5.1.16 in miniature: a stationary repulsive point (what a rule lays
  // on a stationary vessel) on the track (-400, 0) -> (400, 0). The thesis
  // braked and reversed; alg. 8 alone swerves at the range's edge. Both
  // combiners turn early, to starboard (south), keep the speed and keep
  // (mostly) out of the range.
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  for (const double c : {100.0, 240.0}) {
    DYNAMIC_SECTION("range " << c << " m") {
      ClosedLoop<TestType> loop(mesh, {400, 0});
      loop.extra = {point_source(c, {0, 0})};
      loop.probe = Vec2(0, 0);
      TestShip s;
      s.pos = {-400, 0};
      s.v = 10.0;
      const TestShip end = loop.run(s, 2000);
      INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") min d " << loop.min_probe_distance << " min v "
                   << loop.min_speed_moving << " y at x=0 " << loop.y_at_probe_x);
      CHECK((end.pos - Vec2(400, 0)).norm() < 5.0);
      CHECK(loop.y_at_probe_x < -ObstaclePass<TestType>::side * c);          // south of it: a starboard pass
      CHECK(loop.min_probe_distance > ObstaclePass<TestType>::distance * c);  // kept out of its range
      CHECK(loop.min_speed_moving > 0.7 * 10.0);                            // a course change, not a stop
      CHECK(loop.invalid_plans == 0);
      CHECK_FALSE(loop.nan);
    }
  }
}
