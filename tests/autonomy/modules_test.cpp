// General modules of the local planner (thesis ch. 4.2.4.2): route bounds
// and target, on hand-made meshes with routes from NavMesh::plan.
#include "autonomy_process/local_planner/modules/route_bounds.h"
#include "autonomy_process/local_planner/modules/target.h"

#include "autonomy_process/planner_params.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;

namespace {

Polygon rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

double length_of(const std::vector<Vec2>& p) {
  double l = 0.0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// L-shaped corridor, 100 m wide: east along y in [0, 100], then north along x in [0, 100].
std::vector<Polygon> l_mesh() {
  return {rect(-400, 0, 0, 100), rect(0, 0, 100, 100), rect(0, 100, 100, 500)};
}

bool has_segment_on_gate(const std::vector<Vec2>& chain, const Vec2& a, const Vec2& b) {
  // True when some piece of the chain runs along [a, b] (its midpoint on the gate).
  for (size_t i = 1; i < chain.size(); ++i) {
    const Vec2 m = 0.5 * (chain[i] + chain[i - 1]);
    if (distance_point_segment(m, a, b) < 1e-6) return true;
  }
  return false;
}

WorldView view(const NavMesh& mesh, const Route& route, const VesselClass& cls, Vec2 pos, double speed) {
  WorldView w;
  w.navmesh = &mesh;
  w.route = &route;
  w.own_class = &cls;
  w.own.length_m = cls.length_m;
  w.own.beam_m = cls.beam_m;
  w.own.position_m = pos;
  w.own.speed_mps = speed;
  w.goal_m = route.goal_m;
  return w;
}

}  // namespace

TEST_CASE("module configs read their registered params", "[modules]") {
  SECTION("a class's params override") {
    const auto r = RouteBoundsConfig::from_params({{"route_bounds.lookahead_s", 12.0}});
    CHECK(r.lookahead_s == 12.0);
    CHECK(TargetConfig::from_params({{"target.strength_lengths", 3.0}}).strength_lengths == 3.0);
  }
  SECTION("range checks come from the registry") {
    CHECK_FALSE(check_planner_param("route_bounds.lookahead_s", 60.0));
    CHECK(check_planner_param("route_bounds.lookahead_s", -1.0));
    CHECK(check_planner_param("target.strength_lengths", 0.0));
  }
  SECTION("strength from the ship size: half a beam plus 1.5 lengths") {
    CHECK(RouteBoundsConfig{}.strength_m(20.0, 5.0) == Approx(32.5));
    CHECK(RouteBoundsConfig{}.strength_m(150.0, 25.0) == Approx(237.5));
    // The target must outpull the bounds at the goal (modules/target.h).
    CHECK(TargetConfig{}.strength_lengths * 20.0 > RouteBoundsConfig{}.strength_m(20.0, 5.0));
  }
}

TEST_CASE("route_boundary: non-gate edges chained into the corridor outline", "[modules]") {
  const NavMesh mesh(l_mesh());
  const Route route = mesh.plan({-350, 50}, {50, 450});
  REQUIRE(route.valid);
  REQUIRE(route.polygons.size() == 3);
  REQUIRE(route.gates.size() == 2);

  SECTION("all polygons: one closed loop around the L, gates left out") {
    const auto chains = route_boundary(mesh, route);
    REQUIRE(chains.size() == 1);
    const auto& c = chains[0];
    CHECK(c.front() == c.back());  // closed
    // Outline of the L: 400 + 100 + 100 + 400 + 100 + 400 + 400 + 100.
    CHECK(length_of(c) == Approx(2000.0));
    CHECK_FALSE(has_segment_on_gate(c, {0, 0}, {0, 100}));     // gate P0|P1
    CHECK_FALSE(has_segment_on_gate(c, {0, 100}, {100, 100}));  // gate P1|P2
    CHECK(has_segment_on_gate(c, {-400, 100}, {0, 100}));      // north bank of the first arm
    // Counter-clockwise around the water (water on the left): positive area.
    CHECK(signed_area(Polygon(c.begin(), c.end() - 1)) == Approx(400 * 100 + 100 * 100 + 100 * 400));
  }
  SECTION("a subset: an open chain that stops at the gate to the left-out polygon") {
    const auto chains = route_boundary(mesh, route, {0, 1});
    REQUIRE(chains.size() == 1);
    const auto& c = chains[0];
    CHECK(c.front() != c.back());
    // P0 without its gate (400 + 400 + 100) and P1 bottom + right (100 + 100).
    CHECK(length_of(c) == Approx(1100.0));
    CHECK_FALSE(has_segment_on_gate(c, {0, 100}, {100, 100}));  // still a gate of the route
  }
  SECTION("invalid route: nothing") {
    Route bad;
    CHECK(route_boundary(mesh, bad).empty());
  }
}

TEST_CASE("route_boundary: an edge to a mesh polygon off the route is water, no wall", "[modules]") {
  // Two squares side by side; the route stays in the western one.
  const NavMesh mesh({{{-100, 0}, {0, 0}, {0, 100}, {-100, 100}}, {{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
  const Route route = mesh.plan({-80, 50}, {-20, 50});
  REQUIRE(route.valid);
  REQUIRE(route.polygons.size() == 1);
  const auto chains = route_boundary(mesh, route);
  REQUIRE(chains.size() == 1);
  // West, south and north sides only: 100 + 100 + 100.
  CHECK(length_of(chains[0]) == Approx(300.0));
  CHECK_FALSE(has_segment_on_gate(chains[0], {0, 0}, {0, 100}));
}

TEST_CASE("distance_to_polygon", "[modules]") {
  const Polygon sq = rect(0, 0, 10, 10);
  CHECK(distance_to_polygon({5, 5}, sq) == 0.0);
  CHECK(distance_to_polygon({10, 5}, sq) == 0.0);
  CHECK(distance_to_polygon({13, 14}, sq) == Approx(5.0));
  CHECK(distance_to_polygon({-2, 5}, sq) == Approx(2.0));
}

TEST_CASE("RouteBoundsModule", "[modules]") {
  // Five 100 m squares in a row; ship in the first.
  std::vector<Polygon> polys;
  for (int i = 0; i < 5; ++i) polys.push_back(rect(100 * i, 0, 100 * (i + 1), 100));
  const NavMesh mesh(polys);
  const Route route = mesh.plan({50, 50}, {450, 50});
  REQUIRE(route.valid);
  REQUIRE(route.polygons.size() == 5);
  VesselClass cls;  // 20 m x 5 m
  RouteBoundsModule module;
  CHECK(std::string(module.tag()) == "route_bounds");

  SECTION("stopped: only polygons within 5 lengths (100 m) -> the first two, an open U") {
    BehaviorData data;
    module.process(view(mesh, route, cls, {50, 50}, 0.0), data);
    REQUIRE(data.sources.size() == 1);
    const PotentialSource& s = data.sources[0];
    CHECK(s.kind == SourceKind::multi_line);
    CHECK(s.origin == "route_bounds");
    CHECK(s.strength_m == Approx(32.5));
    // (200,100) -> (100,100) -> (0,100) -> (0,0) -> (100,0) -> (200,0).
    REQUIRE(s.points_m.size() == 6);
    CHECK(length_of(s.points_m) == Approx(500.0));
    CHECK(s.points_m.front() == Vec2(200, 100));
    CHECK(s.points_m.back() == Vec2(200, 0));
    // Repels from the west bank, nothing in the middle of the corridor.
    CHECK(source_force(s, {10, 50}, 0.0).x() == Approx(22.5));
    CHECK(source_force(s, {50, 50}, 0.0).norm() == 0.0);
  }
  SECTION("at 10 m/s the 60 s lookahead covers the whole route: one closed loop") {
    BehaviorData data;
    module.process(view(mesh, route, cls, {50, 50}, 10.0), data);
    REQUIRE(data.sources.size() == 1);
    CHECK(data.sources[0].points_m.front() == data.sources[0].points_m.back());
    CHECK(length_of(data.sources[0].points_m) == Approx(2 * 500 + 2 * 100));
  }
  SECTION("a larger ship: stronger bounds") {
    VesselClass big;
    big.length_m = 150;
    big.beam_m = 25;
    BehaviorData data;
    module.process(view(mesh, route, big, {50, 50}, 0.0), data);
    REQUIRE(data.sources.size() == 1);
    CHECK(data.sources[0].strength_m == Approx(237.5));
  }
  SECTION("no route, no mesh: nothing") {
    BehaviorData data;
    WorldView w = view(mesh, route, cls, {50, 50}, 0.0);
    Route invalid;
    w.route = &invalid;
    module.process(w, data);
    w.route = nullptr;
    module.process(w, data);
    w.route = &route;
    w.navmesh = nullptr;
    module.process(w, data);
    CHECK(data.sources.empty());
  }
}

TEST_CASE("TargetModule", "[modules]") {
  VesselClass cls;
  WorldView w;
  w.own_class = &cls;
  w.own.length_m = 20.0;
  TargetModule module;
  SECTION("a weak attractive point at the goal") {
    w.goal_m = Vec2(100, 200);
    BehaviorData data;
    module.process(w, data);
    REQUIRE(data.sources.size() == 1);
    const PotentialSource& s = data.sources[0];
    CHECK(s.kind == SourceKind::point);
    CHECK(s.origin == "target");
    CHECK(s.strength_m == Approx(-40.0));
    REQUIRE(s.points_m.size() == 1);
    CHECK(s.points_m[0] == Vec2(100, 200));
    // 10 m from the goal it pulls with 30 m towards it; 50 m away not at all.
    const Vec2 f = source_force(s, {110, 200}, 0.0);
    CHECK(f.x() == Approx(-30.0));
    CHECK(source_force(s, {150, 200}, 0.0).norm() == 0.0);
  }
  SECTION("no goal: nothing") {
    BehaviorData data;
    module.process(w, data);
    CHECK(data.sources.empty());
  }
}
