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

namespace {
// The same channel, the open water cut into a grid of 200 m squares (as a
// Steiner grid cuts it) and the channel cut lengthwise along its axis.
NavMesh fine_channel_mesh() {
  std::vector<Polygon> polys;
  for (double x0 : {-1000.0, -800.0, -600.0, -400.0})
    for (double y0 : {-500.0, -300.0, -100.0, 100.0, 300.0}) {
      const double y1 = y0 + 200.0;
      // The column at the mouth must meet the channel's vertices.
      if (x0 == -400.0 && y0 == -100.0) {
        polys.push_back({{x0, y0}, {-200, y0}, {-200, -50}, {-200, 0}, {-200, 50}, {-200, y1}, {x0, y1}});
        continue;
      }
      polys.push_back({{x0, y0}, {x0 + 200.0, y0}, {x0 + 200.0, y1}, {x0, y1}});
    }
  // x0 = -400 squares end at -200 = the channel's mouth line; the land at
  // the mouth (x = -200, |y| > 50) is the squares' east edge.
  polys.push_back({{-200, -50}, {200, -50}, {200, 0}, {-200, 0}});
  polys.push_back({{-200, 0}, {200, 0}, {200, 50}, {-200, 50}});
  polys.push_back({{200, -500}, {1000, -500}, {1000, 500}, {200, 500}, {200, 50}, {200, 0}, {200, -50}});
  return NavMesh(polys);
}
}  // namespace

TEST_CASE("water extent: to the first non-gate edge, whatever the partition", "[rule09][navmesh]") {
  for (const NavMesh& mesh : {channel_mesh(), fine_channel_mesh()}) {
    CHECK(mesh.water_extent_m({0, 0}, {0, 1}) == Approx(50.0));
    CHECK(mesh.water_extent_m({0, -25}, {0, 3}) == Approx(75.0));
    CHECK(mesh.water_extent_m({-800, 0}, {0, 1}) == Approx(500.0));
    CHECK(mesh.water_extent_m({-800, 200}, {1, 0}) == Approx(600.0));  // to the coast by the mouth
    CHECK(mesh.water_extent_m({-800, 0}, {1, 0}) == Approx(1800.0));   // through the mouth and channel
    CHECK(mesh.water_extent_m({-800, 0}, {-1, 0}) == Approx(200.0));
    // Along the mouth line: the gate, then the coast (no water) beyond.
    CHECK(mesh.water_extent_m({-200, 0}, {0, 1}) == Approx(50.0));
    CHECK(mesh.water_extent_m({-100, 0}, {1, 0}) == Approx(1100.0));
    CHECK(mesh.water_extent_m({5000, 0}, {1, 0}) == -1.0);  // outside
  }
  const auto c = water_chord(channel_mesh(), {0, 10}, {1, 0});
  REQUIRE(c);
  CHECK(c->width_m == Approx(100.0));
  CHECK(c->center_m.y() == Approx(0.0).margin(1e-9));
  CHECK(c->left_m.y() == Approx(50.0));  // port of eastbound = north
  // Tilted tries find the cross-section of a channel the travel crosses
  // obliquely: 100 m, not 100 / cos(0.5).
  const auto t = water_chord(channel_mesh(), {0, 0}, {std::cos(0.5), std::sin(0.5)}, 0.6, 4);
  REQUIRE(t);
  CHECK(t->width_m == Approx(100.0 / std::cos(0.05)).epsilon(1e-6));
}

TEST_CASE("Rule 9 measured in the water: a finely cut mesh keeps its channel and its open water", "[rule09]") {
  const NavMesh fine = fine_channel_mesh();
  const Route route = fine.plan({-900, 0}, {800, 0});
  REQUIRE(route.valid);
  Rule09Config thesis;
  Rule09Config water;
  water.measure_water = true;
  const auto t_secs = channel_sections(fine, route, {-900, 0}, 20.0, thesis);
  const auto w_secs = channel_sections(fine, route, {-900, 0}, 20.0, water);
  REQUIRE(t_secs.size() == w_secs.size());
  int thesis_narrow_open = 0, water_narrow_open = 0, water_narrow_channel = 0;
  for (size_t i = 0; i < w_secs.size(); ++i) {
    const Polygon& p = fine.polygons()[route.polygons[i]];
    const bool in_channel = centroid(p).x() > -200.0 && centroid(p).x() < 200.0;
    if (!in_channel && t_secs[i].narrow) ++thesis_narrow_open;
    if (!in_channel && w_secs[i].narrow) ++water_narrow_open;
    if (in_channel && w_secs[i].narrow) {
      ++water_narrow_channel;
      // The channel's centre and width, not the half polygon's.
      CHECK(w_secs[i].in_width_m == Approx(100.0));
      CHECK(w_secs[i].in_center_m.y() == Approx(0.0).margin(1e-6));
    }
  }
  CHECK(thesis_narrow_open > 0);  // 200 m squares pass for channels (< 300 m gates, < 400 m wide)
  CHECK(water_narrow_open == 0);
  CHECK(water_narrow_channel == 1);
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
