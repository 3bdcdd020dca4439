// Navmesh generation with CGAL (navmesh_generator.h): convexity,
// coverage, clearance, validation by NavMesh and routes on generated meshes.
#include "common/navmesh.h"
#include "common/navmesh_generator.h"
#include "common/splitmix64.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

using namespace helmsman;

namespace {

Polygon rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

double total_area(const std::vector<Polygon>& mesh) {
  double a = 0.0;
  for (const Polygon& p : mesh) a += signed_area(p);
  return a;
}

// A star-shaped, non-convex island: `spikes` points at radius r_out, valleys at r_in.
Polygon star(const Vec2& c, double r_out, double r_in, int spikes) {
  Polygon p;
  for (int k = 0; k < 2 * spikes; ++k) {
    const double r = k % 2 == 0 ? r_out : r_in;
    p.push_back(c + r * heading_vector(k * kPi / spikes));
  }
  return p;
}

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min({distance_point_segment(a, c, d), distance_point_segment(b, c, d),
                   distance_point_segment(c, a, b), distance_point_segment(d, a, b)});
}

// Smallest distance between the mesh and a land polygon (0 when they touch
// or a mesh vertex lies inside the land).
double mesh_land_distance(const std::vector<Polygon>& mesh, const Polygon& land) {
  double dmin = std::numeric_limits<double>::infinity();
  for (const Polygon& p : mesh) {
    for (const Vec2& v : p)
      if (point_in_polygon(v, land)) return 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
      for (size_t j = 0; j < land.size(); ++j) {
        dmin = std::min(dmin, segment_distance(p[i], p[(i + 1) % p.size()], land[j], land[(j + 1) % land.size()]));
      }
    }
  }
  return dmin;
}

double path_land_distance(const std::vector<Vec2>& path, const Polygon& land) {
  double dmin = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < path.size(); ++i)
    for (size_t j = 0; j < land.size(); ++j)
      dmin = std::min(dmin, segment_distance(path[i - 1], path[i], land[j], land[(j + 1) % land.size()]));
  return dmin;
}

}  // namespace

TEST_CASE("clearance disc circumscribes the circle", "[navmesh_gen]") {
  NavMeshGenConfig cfg;
  for (const auto& [ratio, corners] : {std::make_pair(0.1, 8), std::make_pair(0.02, 16), std::make_pair(0.005, 32)}) {
    cfg.disc_overshoot_ratio = ratio;
    const Polygon d = clearance_disc(10.0, cfg);
    REQUIRE(static_cast<int>(d.size()) == corners);
    const double m = corners;
    CHECK(signed_area(d) == Approx(m * 100.0 * std::tan(kPi / m)));
    CHECK(is_convex(d));
    // Corners overshoot by 1 / cos(pi / m) - 1: 8.2 %, 2.0 %, 0.5 %.
    for (const Vec2& p : d) CHECK(p.norm() == Approx(10.0 / std::cos(kPi / m)));
    CHECK(10.0 / std::cos(kPi / m) <= 10.0 * (1.0 + ratio));
    // Edges touch the circle: the apothem along the axes is exactly r.
    double x_max = 0.0;
    for (const Vec2& p : d) x_max = std::max(x_max, p.x());
    CHECK(x_max == Approx(10.0));
  }
  CHECK(NavMeshGenConfig{}.disc_overshoot_ratio == 0.02);
}

TEST_CASE("generated navmesh covers the water with convex polygons", "[navmesh_gen]") {
  NavMeshGenConfig cfg;
  NavMeshGenStats stats;
  SECTION("open water is one polygon") {
    const auto mesh = generate_navmesh(rect(-50, -50, 50, 50), {}, cfg, &stats);
    REQUIRE(mesh.size() == 1);
    CHECK(total_area(mesh) == Approx(10000.0));
    CHECK(stats.triangles == 2);
  }
  SECTION("square island, no clearance") {
    const auto mesh = generate_navmesh(rect(-500, -500, 500, 500), {rect(-100, -100, 100, 100)}, cfg, &stats);
    CHECK(total_area(mesh) == Approx(1e6 - 4e4).epsilon(1e-12));
    CHECK(stats.water_area_m2 == Approx(1e6 - 4e4).epsilon(1e-12));
    for (const Polygon& p : mesh) CHECK(is_convex(p));
    CHECK_NOTHROW(NavMesh(mesh));
    // A square ring needs at least 4 convex pieces; HM is at most 4x optimal.
    CHECK(mesh.size() >= 4);
    CHECK(mesh.size() <= 16);
  }
  SECTION("square island grown by the clearance") {
    const double r = 20.0;
    cfg.clearance_m = r;
    const auto mesh = generate_navmesh(rect(-500, -500, 500, 500), {rect(-100, -100, 100, 100)}, cfg, &stats);
    // Area shrunk by r: 960^2. Island grown by the disc (apothem r along the
    // axes): 200^2 + 4 * 200 * r + area of the m-gon.
    const double m = static_cast<double>(clearance_disc(r, cfg).size());
    const double disc = m * r * r * std::tan(kPi / m);
    const double expected = 960.0 * 960.0 - (200.0 * 200.0 + 4 * 200.0 * r + disc);
    CHECK(stats.water_area_m2 == Approx(expected).epsilon(1e-12));
    CHECK(total_area(mesh) == Approx(expected).epsilon(1e-9));
    for (const Polygon& p : mesh) CHECK(is_convex(p));
    CHECK_NOTHROW(NavMesh(mesh));
  }
  SECTION("overlapping islands are united") {
    // Two 200 x 200 squares overlapping in a 100 x 100 square: union 70000.
    const auto mesh = generate_navmesh(rect(-500, -500, 500, 500),
                                       {rect(-100, -100, 100, 100), rect(0, 0, 200, 200)}, cfg, &stats);
    CHECK(total_area(mesh) == Approx(1e6 - 7e4).epsilon(1e-12));
    CHECK_NOTHROW(NavMesh(mesh));
  }
  SECTION("land reaching out of the area is clipped") {
    const auto mesh = generate_navmesh(rect(0, 0, 100, 100), {rect(-50, -50, 50, 50)}, cfg, &stats);
    CHECK(total_area(mesh) == Approx(10000.0 - 2500.0));
  }
  SECTION("non-convex area shrinks by the clearance") {
    // L of [0,200]x[0,100] and [0,100]x[100,200]; shrunk by r = 10 it is
    // [10,190]x[10,90] and [10,90]x[10,190] (14400 + 8000) plus, at the
    // re-entrant corner (100, 100), the part of the square [90,100]^2 that
    // the disc around the corner does not reach: r^2 minus a quarter disc.
    const double r = 10.0;
    cfg.clearance_m = r;
    const Polygon l = {{0, 0}, {200, 0}, {200, 100}, {100, 100}, {100, 200}, {0, 200}};
    const auto mesh = generate_navmesh(l, {}, cfg, &stats);
    const double m = static_cast<double>(clearance_disc(r, cfg).size());
    const double quarter_disc = 0.25 * m * r * r * std::tan(kPi / m);
    CHECK(total_area(mesh) == Approx(22400.0 + r * r - quarter_disc).epsilon(1e-12));
    CHECK_NOTHROW(NavMesh(mesh));
  }
  SECTION("clockwise input is accepted") {
    Polygon area = rect(-500, -500, 500, 500), island = rect(-100, -100, 100, 100);
    std::reverse(area.begin(), area.end());
    std::reverse(island.begin(), island.end());
    CHECK(total_area(generate_navmesh(area, {island}, cfg)) == Approx(1e6 - 4e4));
  }
  SECTION("no water left") {
    CHECK(generate_navmesh(rect(0, 0, 10, 10), {rect(-1, -1, 11, 11)}, cfg).empty());
    cfg.clearance_m = 6.0;  // the 10 m area shrinks to nothing
    CHECK(generate_navmesh(rect(0, 0, 10, 10), {}, cfg).empty());
  }
}

TEST_CASE("generated navmesh keeps the clearance from land", "[navmesh_gen]") {
  const Polygon area = rect(-1000, -1000, 1000, 1000);
  const std::vector<Polygon> land = {star({-300, 0}, 250, 120, 7), star({300, 100}, 200, 60, 5),
                                     rect(-100, 500, 150, 700)};
  for (double r : {0.0, 5.0, 25.0}) {
    NavMeshGenConfig cfg;
    cfg.clearance_m = r;
    const auto mesh = generate_navmesh(area, land, cfg);
    REQUIRE_NOTHROW(NavMesh(mesh));
    for (const Polygon& p : mesh) CHECK(is_convex(p));
    for (const Polygon& l : land) {
      const double d = mesh_land_distance(mesh, l);
      // Never closer than r (up to the rounding cleanup, 1e-8 of the area).
      CHECK(d >= r - 1e-4);
      // But not much farther either: the disc overshoots by at most 2 %.
      CHECK(d <= r * (1.0 + cfg.disc_overshoot_ratio) + 1e-4);
    }
    // Distance from the area's edge.
    for (const Polygon& p : mesh)
      for (const Vec2& v : p) {
        CHECK(std::abs(v.x()) <= 1000.0 - r + 1e-6);
        CHECK(std::abs(v.y()) <= 1000.0 - r + 1e-6);
      }
  }
}

TEST_CASE("generated navmesh options", "[navmesh_gen]") {
  const Polygon area = rect(-1000, -1000, 1000, 1000);
  const std::vector<Polygon> land = {star({0, 0}, 300, 150, 9)};
  NavMeshGenConfig cfg;
  cfg.clearance_m = 10.0;
  const auto free_mesh = generate_navmesh(area, land, cfg);
  SECTION("vertex cap") {
    cfg.max_polygon_vertices = 4;
    const auto capped = generate_navmesh(area, land, cfg);
    for (const Polygon& p : capped) CHECK(p.size() <= 4);
    CHECK(capped.size() >= free_mesh.size());
    CHECK(total_area(capped) == Approx(total_area(free_mesh)).epsilon(1e-9));
    CHECK_NOTHROW(NavMesh(capped));
  }
  SECTION("deterministic") {
    const auto again = generate_navmesh(area, land, cfg);
    CHECK(again == free_mesh);
  }
  SECTION("invalid input") {
    NavMeshGenConfig bad;
    bad.clearance_m = -1.0;
    CHECK_THROWS_AS(generate_navmesh(area, land, bad), NavMeshGenError);
    bad = NavMeshGenConfig{};
    bad.max_polygon_vertices = 2;
    CHECK_THROWS_AS(generate_navmesh(area, land, bad), NavMeshGenError);
    CHECK_THROWS_AS(generate_navmesh({{0, 0}, {1, 0}}, {}, NavMeshGenConfig{}), NavMeshGenError);
    // A bow tie is not simple.
    CHECK_THROWS_WITH(generate_navmesh(area, {{{0, 0}, {10, 10}, {10, 0}, {0, 10}}}, NavMeshGenConfig{}),
                      Catch::Contains("land polygon 0") && Catch::Contains("not simple"));
  }
}

TEST_CASE("routes on a generated navmesh go round the island with clearance", "[navmesh_gen]") {
  const Polygon island = rect(-100, -100, 100, 100);
  NavMeshGenConfig cfg;
  cfg.clearance_m = 20.0;
  const NavMesh mesh(generate_navmesh(rect(-500, -500, 500, 500), {island}, cfg));
  const Route r = mesh.plan({-400, 0}, {400, 0});
  REQUIRE(r.valid);
  // Longer than the shortest way round the bare island (over its corners),
  // shorter than the way over the corners of its 20 m bounding square.
  CHECK(r.length_m() > 2.0 * std::hypot(300.0, 100.0) + 200.0);
  CHECK(r.length_m() < 2.0 * std::hypot(280.0, 120.0) + 240.0);
  CHECK(path_land_distance(r.path_m, island) >= 20.0 - 1e-4);
  CHECK(r.length_m() <= [&] {
    double l = 0.0;
    for (size_t i = 1; i < r.midpoint_path_m.size(); ++i) l += (r.midpoint_path_m[i] - r.midpoint_path_m[i - 1]).norm();
    return l;
  }() + 1e-9);
  CHECK(mesh.locate({0, 0}) == -1);   // on land
  CHECK(mesh.locate({0, 115}) == -1);  // within the clearance
  CHECK(mesh.locate({0, 125}) >= 0);
}

TEST_CASE("a larger clearance closes a narrow channel", "[navmesh_gen]") {
  // A wall across the sea with a 30 m gap at x in [-15, 15].
  const Polygon area = rect(-500, -500, 500, 500);
  const std::vector<Polygon> wall = {rect(-600, -20, -15, 20), rect(15, -20, 600, 20)};
  NavMeshGenConfig small, large;
  small.clearance_m = 10.0;  // 10 m of the gap stay open
  large.clearance_m = 16.0;  // grown walls overlap
  const NavMesh open(generate_navmesh(area, wall, small));
  const Route through = open.plan({0, -300}, {0, 300});
  REQUIRE(through.valid);
  CHECK(through.length_m() == Approx(600.0).epsilon(1e-9));
  const NavMesh closed(generate_navmesh(area, wall, large));
  const Route blocked = closed.plan({0, -300}, {0, 300});
  CHECK_FALSE(blocked.valid);
  CHECK(blocked.reason.find("not reachable") != std::string::npos);
}

TEST_CASE("exact booleans and convolution windings give the same water", "[navmesh_gen]") {
  // Overlapping non-convex islands, one reaching over the area's edge, one
  // with a deep bay that the clearance closes off into a lagoon.
  const Polygon area = {{-1000, -800}, {900, -1000}, {1000, 900}, {-300, 700}, {-900, 1000}};  // non-convex
  const Polygon bay = {{200, 200}, {600, 200}, {600, 600}, {420, 600}, {420, 300}, {380, 300}, {380, 600}, {200, 600}};
  const std::vector<Polygon> land = {star({-300, -200}, 250, 120, 7), star({-100, -100}, 200, 90, 5),
                                     rect(800, -200, 1200, 100), bay};
  for (double r : {0.0, 12.0, 30.0}) {
    NavMeshGenConfig fast, exact;
    fast.clearance_m = exact.clearance_m = r;
    exact.exact_booleans = true;
    NavMeshGenStats sf, se;
    const auto mf = generate_navmesh(area, land, fast, &sf);
    const auto me = generate_navmesh(area, land, exact, &se);
    CHECK(sf.water_area_m2 == Approx(se.water_area_m2).epsilon(1e-9));
    CHECK(total_area(mf) == Approx(total_area(me)).epsilon(1e-9));
    CHECK_NOTHROW(NavMesh(mf));
    CHECK_NOTHROW(NavMesh(me));
    for (const Polygon& l : land) {
      CHECK(mesh_land_distance(mf, l) >= r - 1e-4);
      CHECK(mesh_land_distance(me, l) >= r - 1e-4);
    }
  }
}

namespace {

// The land of scenarios/default.yaml (area 6000 x 4000 m): a northern coast
// with a headland and a bay, and an island.
const std::vector<Polygon> kDefaultLand = {
    {{-3000, 2000}, {-3000, 1400}, {-2300, 1300}, {-1500, 1450}, {-900, 1350}, {-650, 1050}, {-450, 900},
     {-250, 1050}, {0, 1350}, {600, 1450}, {750, 1750}, {1250, 1750}, {1400, 1450}, {2200, 1400}, {3000, 1300},
     {3000, 2000}},
    {{-1800, 300}, {-1500, 150}, {-1200, 250}, {-1150, 550}, {-1450, 700}, {-1750, 600}}};

double exact_water_area(const Polygon& area, const std::vector<Polygon>& land, double r,
                        double disc_overshoot_ratio = NavMeshGenConfig{}.disc_overshoot_ratio) {
  NavMeshGenConfig cfg;
  cfg.clearance_m = r;
  cfg.disc_overshoot_ratio = disc_overshoot_ratio;
  cfg.exact_booleans = true;
  NavMeshGenStats st;
  generate_navmesh(area, land, cfg, &st);
  return st.water_area_m2;
}

}  // namespace

TEST_CASE("default scenario map: generated meshes validate for both vessel classes", "[navmesh_gen]") {
  // Regression: with the yacht's clearance (beam 4 / 2 + margin 10) the
  // convolution cycle had a spur at the bay's north-east corner (1250,
  // 1750) whose tip lay exactly on the bay's grown north edge; a cut point
  // rounded to double next to it left a sliver, CGAL snapped the crossing
  // of the grown south-east bay edge 10 m to the spur tip, a piece of the
  // grown land became water and two polygons met in a T-junction.
  const Polygon area = rect(-3000, -2000, 3000, 2000);
  for (double r : {12.0, 34.0}) {  // yacht, coaster (beam 8 / 2 + margin 30)
    NavMeshGenConfig cfg;
    cfg.clearance_m = r;
    NavMeshGenStats st;
    const std::vector<Polygon> polys = generate_navmesh(area, kDefaultLand, cfg, &st);
    INFO("clearance " << r);
    REQUIRE_NOTHROW(NavMesh(polys));
    CHECK(st.water_area_m2 == Approx(exact_water_area(area, kDefaultLand, r)).epsilon(1e-9));
    CHECK(total_area(polys) == Approx(st.water_area_m2).epsilon(1e-9));
    for (const Polygon& l : kDefaultLand) CHECK(mesh_land_distance(polys, l) >= r - 1e-4);
    const NavMesh mesh(polys);
    // (1245, 1740) is 11.2 m from the bay corner: land for both classes;
    // (1240, 1736) is 14 m from the north edge, 15.2 m from the south-east
    // edge and 17.2 m from the corner: water with the yacht's 12 m (disc
    // corners 13 m from their centre).
    CHECK(mesh.locate({1245, 1740}) == -1);
    if (r == 12.0) CHECK(mesh.locate({1240, 1736}) >= 0);
  }
}

TEST_CASE("degenerate maps: exact fallback and slivers", "[navmesh_gen]") {
  NavMeshGenConfig cfg;
  NavMeshGenStats st;
  SECTION("land touching the area from outside: exact cut points") {
    // The rect's grown top edge (y = -900 + 5) lies on the shrunk area's
    // bottom edge; rounded cut points there moved a cycle, so the water is
    // triangulated again with exact ones. Water: the shrunk area, 5890 x 1790.
    cfg.clearance_m = 5.0;
    cfg.disc_overshoot_ratio = 0.02;  // the 16-gon of the map this came from
    cfg.steiner_spacing_m = 0.0;
    const auto polys = generate_navmesh(rect(-2950, -900, 2950, 900), {rect(-1450, -1100, -1350, -900)}, cfg, &st);
    CHECK(st.exact_triangulation);
    CHECK(st.water_area_m2 == Approx(5890.0 * 1790.0).epsilon(1e-12));
    REQUIRE(polys.size() == 1);
    CHECK_NOTHROW(NavMesh(polys));
  }
  SECTION("land polygons sharing an edge line: a zero-width sliver is dropped") {
    // x = -400 is an edge of both rects; the crossing of the area's edge
    // y = -1500 with it is rounded 6e-14 m off the line, which leaves a
    // water triangle of zero width between the two rects' edges.
    const auto polys = generate_navmesh(rect(-850, -1500, 850, 1500),
                                        {rect(-600, -1550, -400, -950), rect(-400, -1450, -150, -900)}, cfg, &st);
    CHECK_FALSE(st.exact_triangulation);
    CHECK(st.dropped_slivers == 1);
    // 1700 x 3000 minus 200 x 550 (the part inside the area) and 250 x 550.
    CHECK(total_area(polys) == Approx(5.1e6 - 110000.0 - 137500.0).epsilon(1e-12));
    CHECK_NOTHROW(NavMesh(polys));
  }
}

namespace {

// SplitMix64 (common/splitmix64.h), so that the property test below always
// sees the same maps; sizes on a grid of `step`.
struct SeededRng : SplitMix64 {
  double grid(double lo, double hi, double step) { return std::round(uniform(lo, hi) / step) * step; }
};

bool simple_ring(const Polygon& p) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (segments_intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  return true;
}

// Maps of four kinds, rich in the degeneracies hand-drawn maps have:
// 0 rectangles on a 50 m grid (touching, overlapping, crossing the area's
// edge), 1 random star islands (general position), 2 a northern coast of
// grid points with grid islands, 3 rows of rectangles sharing edges with
// decimal coordinates and a roof triangle on top.
void seeded_map(int kind, SeededRng& rng, Polygon& area, std::vector<Polygon>& land) {
  const double L = rng.grid(1000, 5000, 100), W = rng.grid(1000, 5000, 100);
  area = rect(-L / 2, -W / 2, L / 2, W / 2);
  const int n = rng.integer(1, 7);
  for (int k = 0; k < n; ++k) {
    if (kind == 0) {
      const double x0 = rng.grid(-L / 2 - 200, L / 2, 50), y0 = rng.grid(-W / 2 - 200, W / 2, 50);
      land.push_back(rect(x0, y0, x0 + rng.grid(50, 800, 50), y0 + rng.grid(50, 800, 50)));
    } else if (kind == 1) {
      const Vec2 c(rng.uniform(-L / 2, L / 2), rng.uniform(-W / 2, W / 2));
      const int m = rng.integer(3, 30);
      const double r0 = rng.uniform(30, 600);
      Polygon p;
      for (int i = 0; i < m; ++i) p.push_back(c + r0 * rng.uniform(0.4, 1.0) * heading_vector(2 * kPi * i / m));
      land.push_back(p);
    } else if (kind == 2) {
      Polygon p;
      if (k == 0) {
        const int m = rng.integer(3, 12);
        p.push_back({L / 2, W / 2});
        for (int i = m; i >= 0; --i) p.push_back({-L / 2 + L * i / m, W / 2 - rng.grid(100, W / 3, 50)});
        p.push_back({-L / 2, W / 2});
      } else {
        const double x0 = rng.grid(-L / 2, L / 2, 50), y0 = rng.grid(-W / 2, W / 2, 50);
        const int m = rng.integer(3, 7);
        for (int i = 0; i < m; ++i) {
          const double rr = rng.grid(50, 400, 50), a = 2 * kPi * i / m;
          p.push_back({x0 + std::round(rr * std::cos(a) / 50) * 50, y0 + std::round(rr * std::sin(a) / 50) * 50});
        }
      }
      if (simple_ring(p) && std::abs(signed_area(p)) > 0.0) land.push_back(p);
    } else {
      const double x0 = rng.grid(-L / 2, L / 2, 0.1), y0 = rng.grid(-W / 2, W / 2, 0.1);
      const double w = rng.grid(10, 300, 0.1), h = rng.grid(10, 300, 0.1);
      const int cols = rng.integer(1, 3);
      for (int c = 0; c < cols; ++c) land.push_back(rect(x0 + c * w, y0, x0 + (c + 1) * w, y0 + h));
      land.push_back({{x0, y0 + h}, {x0 + w, y0 + h}, {x0 + 0.5 * w, y0 + 2.3 * h}});
    }
  }
}

}  // namespace

TEST_CASE("property: generated meshes of many seeded maps validate, cover the water, keep the clearance",
          "[navmesh_gen]") {
  int exact_fallbacks = 0, sliver_maps = 0, meshes = 0;
  for (int seed = 0; seed < 60; ++seed) {
    for (int kind = 0; kind < 4; ++kind) {
      SeededRng rng{{static_cast<uint64_t>(seed) * 7919 + static_cast<uint64_t>(kind) * 104729 + 1}};
      Polygon area;
      std::vector<Polygon> land;
      seeded_map(kind, rng, area, land);
      for (double r : {0.0, 5.0, 34.0, 100.0}) {
        INFO("seed " << seed << " kind " << kind << " clearance " << r);
        NavMeshGenConfig cfg;
        cfg.clearance_m = r;
        // Odd seeds: the Steiner grid and the 8-gon disc (not the default).
        if (seed % 2 == 1) {
          cfg.steiner_spacing_m = -1.0;
          cfg.disc_overshoot_ratio = 0.1;
        }
        NavMeshGenStats st;
        const std::vector<Polygon> polys = generate_navmesh(area, land, cfg, &st);
        exact_fallbacks += st.exact_triangulation ? 1 : 0;
        sliver_maps += st.dropped_slivers > 0 ? 1 : 0;
        if (polys.empty()) continue;
        ++meshes;
        REQUIRE_NOTHROW(NavMesh(polys));
        const double reference = exact_water_area(area, land, r, cfg.disc_overshoot_ratio);
        CHECK(total_area(polys) == Approx(reference).epsilon(1e-6));
        for (const Polygon& l : land) CHECK(mesh_land_distance(polys, l) >= r - 1e-4);
        for (const Polygon& p : polys)
          for (const Vec2& v : p) {
            CHECK(std::abs(v.x()) <= 0.5 * (area[1].x() - area[0].x()) - r + 1e-6);
            CHECK(std::abs(v.y()) <= 0.5 * (area[2].y() - area[1].y()) - r + 1e-6);
          }
      }
    }
  }
  CHECK(meshes > 600);
  // The maps do exercise both repairs.
  CHECK(exact_fallbacks > 0);
  CHECK(sliver_maps > 0);
}

namespace {

// Minimum width of a convex polygon (narrowest enclosing strip, which is
// perpendicular to one of its edges).
double min_width(const Polygon& p) {
  double w = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 e = p[(i + 1) % p.size()] - p[i];
    double h = 0.0;
    for (const Vec2& v : p) h = std::max(h, std::abs(cross(e, v - p[i])) / e.norm());
    w = std::min(w, h);
  }
  return w;
}

}  // namespace

TEST_CASE("open water is cut into few large pieces", "[navmesh_gen]") {
  const Polygon area = rect(-3000, -2000, 3000, 2000);
  NavMeshGenConfig cfg;
  cfg.clearance_m = 34.0;  // default scenario, coaster
  NavMeshGenStats st;
  SECTION("8-gon disc and Steiner grid (derived spacing)") {
    cfg.disc_overshoot_ratio = 0.1;
    cfg.steiner_spacing_m = -1.0;
    const std::vector<Polygon> polys = generate_navmesh(area, kDefaultLand, cfg, &st);
    // Grid spacing 40 x 34 m = 1360 m: floor(6000 / 1360) x floor(4000 /
    // 1360) = 4 x 2 points, 6 of them far enough from the coast.
    CHECK(st.steiner_points == 6);
    CHECK(polys.size() <= 30);
    std::vector<double> w;
    for (const Polygon& p : polys) w.push_back(min_width(p));
    std::sort(w.begin(), w.end());
    CHECK(w.front() > 15.0);
    CHECK(w[w.size() / 2] > 300.0);
    // The polygon in the south-west corner of the sea stays far from the
    // island (without the grid it is a fan reaching up to it).
    const NavMesh mesh(polys);
    const int corner = mesh.locate({-2950, -1950});
    REQUIRE(corner >= 0);
    for (const Vec2& v : polys[corner])
      for (const Vec2& q : kDefaultLand[1]) CHECK((v - q).norm() > 500.0);
  }
  SECTION("default, 16-gon disc without grid: fans of slivers") {
    CHECK(NavMeshGenConfig{}.steiner_spacing_m == 0.0);
    cfg.disc_overshoot_ratio = 0.02;
    cfg.steiner_spacing_m = 0.0;
    const std::vector<Polygon> polys = generate_navmesh(area, kDefaultLand, cfg, &st);
    CHECK(st.steiner_points == 0);
    std::vector<double> w;
    for (const Polygon& p : polys) w.push_back(min_width(p));
    std::sort(w.begin(), w.end());
    CHECK(w[w.size() / 2] < 50.0);
    const NavMesh mesh(polys);
    const int corner = mesh.locate({-2950, -1950});
    REQUIRE(corner >= 0);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec2& v : polys[corner])
      for (const Vec2& q : kDefaultLand[1]) nearest = std::min(nearest, (v - q).norm());
    CHECK(nearest < 100.0);
  }
  SECTION("fattest-first merge order: same water, valid") {
    cfg.merge_order = MergeOrder::fattest_first;
    const std::vector<Polygon> polys = generate_navmesh(area, kDefaultLand, cfg, &st);
    CHECK_NOTHROW(NavMesh(polys));
    CHECK(total_area(polys) == Approx(exact_water_area(area, kDefaultLand, 34.0)).epsilon(1e-9));
  }
}

TEST_CASE("Steiner points in open water", "[navmesh_gen]") {
  NavMeshGenConfig cfg;
  cfg.clearance_m = 10.0;
  cfg.steiner_spacing_m = 1000.0;
  NavMeshGenStats st;
  // 4 x 4 grid points at -1500, -500, 500, 1500 (all 490 m or more from
  // the shrunk edge at 1990 m, keep-off 350 m).
  const std::vector<Polygon> polys = generate_navmesh(rect(-2000, -2000, 2000, 2000), {}, cfg, &st);
  CHECK(st.steiner_points == 16);
  CHECK(total_area(polys) == Approx(3980.0 * 3980.0).epsilon(1e-12));
  CHECK_NOTHROW(NavMesh(polys));
  // The grid's 32 triangles merge into rectangles (greedy merging can end
  // with pieces no two of which form a convex union).
  CHECK(polys.size() <= 16);
  for (const Polygon& p : polys) CHECK(min_width(p) >= 490.0 - 1e-6);
  cfg.steiner_spacing_m = 0.0;
  CHECK(generate_navmesh(rect(-2000, -2000, 2000, 2000), {}, cfg, &st).size() == 1);
  CHECK(st.steiner_points == 0);
}
