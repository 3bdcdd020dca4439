#include "autonomy_process/local_planner/rules/rule09_narrow_channel.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

namespace {
// Open water west and east of a 400 m x 100 m channel along y = 0.
NavMesh channel_mesh() {
  return NavMesh({
      {{-1000, -500}, {-200, -500}, {-200, -50}, {-200, 50}, {-200, 500}, {-1000, 500}},
      {{-200, -50}, {200, -50}, {200, 50}, {-200, 50}},
      {{200, -500}, {1000, -500}, {1000, 500}, {200, 500}, {200, 50}, {200, -50}},
  });
}
}  // namespace

TEST_CASE("Rule 9 polygon geometry", "[rule09]") {
  const Polygon rect = {{0, 0}, {400, 0}, {400, 100}, {0, 100}};
  SECTION("chord of a line through a convex polygon") {
    const auto c = polygon_chord(rect, {100, 50}, {0, 1});
    REQUIRE(c);
    CHECK(c->first.y() == Approx(0.0).margin(1e-9));
    CHECK(c->second.y() == Approx(100.0));
    CHECK_FALSE(polygon_chord(rect, {100, 200}, {1, 0}));
  }
  SECTION("width across the travel direction") {
    CHECK(polygon_width_across(rect, {0, 50}, {400, 50}) == Approx(100.0));
    CHECK(polygon_width_across(rect, {200, 0}, {200, 100}) == Approx(400.0));
  }
}

TEST_CASE("Rule 9 narrow-channel test", "[rule09]") {
  const NavMesh mesh = channel_mesh();
  const Rule09Config cfg;  // gates < 15 x 20 m = 300 m, width < 400 m
  const Route route = mesh.plan({-800, 0}, {800, 0});
  REQUIRE(route.valid);
  REQUIRE(route.polygons.size() == 3);
  const auto secs = channel_sections(mesh, route, {-800, 0}, 20.0, cfg);
  REQUIRE(secs.size() == 3);
  CHECK_FALSE(secs[0].narrow);  // open water: the chord through own is 1000 m wide
  CHECK(secs[1].narrow);
  CHECK(secs[1].in_width_m == Approx(100.0));
  CHECK(secs[1].width_m == Approx(100.0));
  CHECK_FALSE(secs[2].narrow);
  SECTION("a ship of 5 m length finds the same channel wide (thresholds scale with length)") {
    const auto small = channel_sections(mesh, route, {-800, 0}, 5.0, cfg);
    CHECK_FALSE(small[1].narrow);  // 100 m gate >= 75 m
  }
  SECTION("own inside the channel (first route polygon: chord through own stands in)") {
    const Route r2 = mesh.plan({0, 10}, {800, 0});
    TestWorld w(ship("own", 0, 10, 0.0, 5.0));
    w.view.navmesh = &mesh;
    w.view.route = &r2;
    CHECK(in_narrow_channel(w.view, cfg));
    w.view.own.position_m = {-800, 0};
    CHECK_FALSE(in_narrow_channel(w.view, cfg));
  }
}

TEST_CASE("Rule 9 keeps to the starboard half", "[rule09]") {
  const NavMesh mesh = channel_mesh();
  Rule09NarrowChannel m;
  SECTION("eastbound: line a quarter width in from the north bank, pushes south") {
    const Route route = mesh.plan({-800, 0}, {800, 0});
    TestWorld w(ship("own", -800, 0, 0.0, 5.0));
    w.view.navmesh = &mesh;
    w.view.route = &route;
    BehaviorData d;
    m.process(w.view, d);
    REQUIRE(d.sources.size() == 1);
    const PotentialSource& s = d.sources[0];
    CHECK(s.strength_m == Approx(50.0));
    CHECK(s.points_m[0].x() == Approx(-200.0));
    CHECK(s.points_m[0].y() == Approx(25.0));
    CHECK(s.points_m[1].x() == Approx(200.0));
    CHECK(s.points_m[1].y() == Approx(25.0));
    const Vec2 f = field_force(d.sources, {0, 0}, 0.0);
    CHECK(f.y() == Approx(-25.0));  // 50 (1 - 25/50), to starboard
    CHECK(field_force(d.sources, {0, -26}, 0.0).norm() == Approx(0.0).margin(1e-9));  // starboard half free
  }
  SECTION("westbound: the line lies south, pushes north (starboard heading west)") {
    const Route route = mesh.plan({800, 0}, {-800, 0});
    TestWorld w(ship("own", 800, 0, kPi, 5.0));
    w.view.navmesh = &mesh;
    w.view.route = &route;
    BehaviorData d;
    m.process(w.view, d);
    REQUIRE(d.sources.size() == 1);
    CHECK(d.sources[0].points_m[0].y() == Approx(-25.0));
    CHECK(field_force(d.sources, {0, 0}, 0.0).y() > 0.0);
  }
  SECTION("no route: nothing") {
    TestWorld w(ship("own", 800, 0, kPi, 5.0));
    BehaviorData d;
    m.process(w.view, d);
    CHECK(d.sources.empty());
  }
}
