// NavMesh: validation, gates, point location, A* and funnel (SPEC section 2,
// thesis ch. 4.2.3, alg. 2-3) on hand-made meshes with hand-computed routes.
#include "common/navmesh.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace helmsman;

namespace {

Polygon rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A ring of eight rectangles around a hole at [4, 6] x [3, 7] in the square
// [0, 10]^2 (a 3 x 3 grid without its centre cell). Indices:
//   5 6 7      top    y in [7, 10]
//   3 . 4      middle y in [3, 7]
//   0 1 2      bottom y in [0, 3]
std::vector<Polygon> ring_mesh() {
  const double xs[] = {0, 4, 6, 10};
  const double ys[] = {0, 3, 7, 10};
  std::vector<Polygon> m;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      if (i == 1 && j == 1) continue;
      m.push_back(rect(xs[i], ys[j], xs[i + 1], ys[j + 1]));
    }
  }
  return m;
}

double polyline_length(const std::vector<Vec2>& p) {
  double l = 0.0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

std::string error_of(const std::vector<Polygon>& polys) {
  try {
    NavMesh m(polys);
  } catch (const NavMeshError& e) {
    return e.what();
  }
  return "";
}

// Every point of every path segment lies in one of the route's polygons.
bool path_inside_corridor(const NavMesh& mesh, const Route& r) {
  for (size_t k = 1; k < r.path_m.size(); ++k) {
    for (int s = 0; s <= 100; ++s) {
      const Vec2 p = r.path_m[k - 1] + (r.path_m[k] - r.path_m[k - 1]) * (s / 100.0);
      bool inside = false;
      for (int i : r.polygons) {
        const Polygon& poly = mesh.polygons()[i];
        bool in = true;
        for (size_t e = 0; e < poly.size(); ++e) {
          const Vec2 a = poly[e], b = poly[(e + 1) % poly.size()];
          if (cross(b - a, p - a) < -1e-9) in = false;
        }
        inside = inside || in;
      }
      if (!inside) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("navmesh gates are the shared edges, oriented left/right", "[navmesh]") {
  const NavMesh mesh(ring_mesh());
  // 8 ring cells, each joined to its two ring neighbours: 8 gates.
  REQUIRE(mesh.gates().size() == 8);
  for (int i = 0; i < 8; ++i) CHECK(mesh.gates_of(i).size() == 2);
  SECTION("gate between bottom-left (0) and bottom-middle (1)") {
    const Gate& g = mesh.gates()[mesh.gates_of(0)[0]];
    REQUIRE(g.polygon_a == 0);
    REQUIRE(g.polygon_b == 1);
    // Travelling east from 0 into 1, north (y = 3) is on the left.
    CHECK(g.a_m == Vec2(4, 3));
    CHECK(g.b_m == Vec2(4, 0));
    CHECK(g.width_m() == Approx(3.0));
    const Gate back = g.leaving(1);
    CHECK(back.polygon_a == 1);
    CHECK(back.a_m == Vec2(4, 0));
    CHECK(back.b_m == Vec2(4, 3));
  }
  SECTION("clockwise polygons are normalised to counter-clockwise") {
    std::vector<Polygon> m = ring_mesh();
    std::reverse(m[3].begin(), m[3].end());
    const NavMesh cw(m);
    CHECK(signed_area(cw.polygons()[3]) == Approx(16.0));
    CHECK(cw.gates().size() == 8);
  }
  SECTION("vertices within the tolerance are matched and snapped") {
    std::vector<Polygon> m = {rect(0, 0, 1, 1), rect(1, 0, 2, 1)};
    m[1][0] += Vec2(1e-12, -1e-12);
    const NavMesh near(m);
    REQUIRE(near.gates().size() == 1);
    CHECK(near.polygons()[1][0] == near.polygons()[0][1]);
  }
  SECTION("collinear pieces of one shared segment form one gate") {
    // Polygon 0 has a flat vertex at (1, 1) on its top edge; polygon 1 too.
    const std::vector<Polygon> m = {{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}},
                                    {{0, 1}, {1, 1}, {2, 1}, {2, 2}, {0, 2}}};
    const NavMesh flat(m);
    REQUIRE(flat.gates().size() == 1);
    CHECK(flat.gates()[0].a_m == Vec2(0, 1));
    CHECK(flat.gates()[0].b_m == Vec2(2, 1));
  }
}

TEST_CASE("navmesh point location", "[navmesh]") {
  const NavMesh mesh(ring_mesh());
  CHECK(mesh.locate({1, 1}) == 0);
  CHECK(mesh.locate({9, 9}) == 7);
  CHECK(mesh.locate({5, 8}) == 6);
  CHECK(mesh.locate({5, 5}) == -1);   // the hole
  CHECK(mesh.locate({-1, 5}) == -1);  // outside
  CHECK(mesh.locate({11, 5}) == -1);
  CHECK(mesh.locate({0, 0}) == 0);    // corner: boundary counts
  CHECK(mesh.locate({4, 1}) == 0);    // on the gate 0|1: the lower index
  CHECK(mesh.locate({5, 3}) == 1);    // on the hole's boundary
  CHECK(NavMesh().locate({0, 0}) == -1);
}

TEST_CASE("navmesh plan picks the shorter of two ways round", "[navmesh]") {
  const NavMesh mesh(ring_mesh());
  SECTION("below the hole") {
    const Route r = mesh.plan({1, 4}, {9, 4});
    REQUIRE(r.valid);
    CHECK(r.reason.empty());
    // (1,4) is in 3, (9,4) in 4; below: 3-0-1-2-4 (via midpoints 9.83 m)
    // versus above: 3-5-6-7-4 (13.32 m).
    CHECK(r.polygons == std::vector<int>{3, 0, 1, 2, 4});
    REQUIRE(r.gates.size() == 4);
    for (size_t i = 0; i < r.gates.size(); ++i) {
      CHECK(r.gates[i].polygon_a == r.polygons[i]);
      CHECK(r.gates[i].polygon_b == r.polygons[i + 1]);
    }
    // Leaving 3 southwards, east is on the left.
    CHECK(r.gates[0].a_m == Vec2(4, 3));
    CHECK(r.gates[0].b_m == Vec2(0, 3));
    // Entering 4 northwards from 2, west is on the left.
    CHECK(r.gates[3].a_m == Vec2(6, 3));
    CHECK(r.gates[3].b_m == Vec2(10, 3));
    const std::vector<Vec2> mids = {{1, 4}, {2, 3}, {4, 1.5}, {6, 1.5}, {8, 3}, {9, 4}};
    CHECK(r.midpoint_path_m == mids);
    // Pulled tight round the hole's lower corners.
    const std::vector<Vec2> tight = {{1, 4}, {4, 3}, {6, 3}, {9, 4}};
    CHECK(r.path_m == tight);
    CHECK(r.length_m() == Approx(2.0 * std::sqrt(10.0) + 2.0));
  }
  SECTION("above the hole") {
    const Route r = mesh.plan({1, 6}, {9, 6.5});
    REQUIRE(r.valid);
    CHECK(r.polygons == std::vector<int>{3, 5, 6, 7, 4});
    const std::vector<Vec2> tight = {{1, 6}, {4, 7}, {6, 7}, {9, 6.5}};
    CHECK(r.path_m == tight);
  }
  SECTION("straight line of sight through gates") {
    // From bottom-left to bottom-right: a straight line along y = 1.
    const Route r = mesh.plan({1, 1}, {9, 1});
    REQUIRE(r.valid);
    CHECK(r.polygons == std::vector<int>{0, 1, 2});
    const std::vector<Vec2> straight = {{1, 1}, {9, 1}};
    CHECK(r.path_m == straight);
  }
}

TEST_CASE("navmesh plan within one polygon", "[navmesh]") {
  const NavMesh mesh(ring_mesh());
  const Route r = mesh.plan({0.5, 0.5}, {3.5, 2.5});
  REQUIRE(r.valid);
  CHECK(r.polygons == std::vector<int>{0});
  CHECK(r.gates.empty());
  const std::vector<Vec2> direct = {{0.5, 0.5}, {3.5, 2.5}};
  CHECK(r.path_m == direct);
  CHECK(r.midpoint_path_m == direct);
  CHECK(r.length_m() == Approx(std::sqrt(13.0)));
}

TEST_CASE("navmesh plan gives an invalid route with a reason", "[navmesh]") {
  SECTION("two disconnected islands of polygons") {
    const NavMesh mesh({rect(0, 0, 1, 1), rect(1, 0, 2, 1), rect(5, 0, 6, 1), rect(6, 0, 7, 1)});
    REQUIRE(mesh.gates().size() == 2);
    const Route r = mesh.plan({0.5, 0.5}, {6.5, 0.5});
    CHECK_FALSE(r.valid);
    CHECK(r.reason.find("not reachable") != std::string::npos);
    CHECK(r.path_m.empty());
    CHECK(r.polygons.empty());
    // Within one island it works.
    CHECK(mesh.plan({0.5, 0.5}, {1.5, 0.5}).valid);
  }
  SECTION("start outside the mesh") {
    const NavMesh mesh(ring_mesh());
    const Route r = mesh.plan({5, 5}, {1, 1});
    CHECK_FALSE(r.valid);
    CHECK(r.reason.find("start") != std::string::npos);
    CHECK(r.reason.find("outside") != std::string::npos);
  }
  SECTION("goal outside the mesh") {
    const NavMesh mesh(ring_mesh());
    const Route r = mesh.plan({1, 1}, {20, 1});
    CHECK_FALSE(r.valid);
    CHECK(r.reason.find("goal") != std::string::npos);
    CHECK(r.reason.find("outside") != std::string::npos);
  }
  SECTION("empty mesh") {
    const Route r = NavMesh().plan({0, 0}, {1, 1});
    CHECK_FALSE(r.valid);
    CHECK_FALSE(r.reason.empty());
  }
}

TEST_CASE("navmesh validation errors name the polygon and the reason", "[navmesh]") {
  SECTION("non-convex") {
    const std::vector<Polygon> m = {rect(-3, 0, -1, 2),
                                    {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
    CHECK(error_of(m) == "navmesh polygon 1: not convex at vertex 3");
    try {
      NavMesh bad(m);
    } catch (const NavMeshError& e) {
      CHECK(e.polygon_index == 1);
    }
  }
  SECTION("overlap") {
    CHECK(error_of({rect(0, 0, 2, 2), rect(5, 5, 6, 6), rect(1, 1, 3, 3)}) ==
          "navmesh polygons 0 and 2 overlap");
    // A copy of a polygon overlaps it too.
    CHECK(error_of({rect(0, 0, 1, 1), rect(0, 0, 1, 1)}) == "navmesh polygons 0 and 1 overlap");
    // One inside another.
    CHECK(error_of({rect(0, 0, 4, 4), rect(1, 1, 2, 2)}) == "navmesh polygons 0 and 1 overlap");
  }
  SECTION("T-junction") {
    // (1, 1), a corner of polygons 1 and 2, lies inside the top edge of 0.
    CHECK(error_of({rect(0, 0, 2, 1), rect(0, 1, 1, 2), rect(1, 1, 2, 2)}) ==
          "navmesh polygons 0 and 1: vertex 1 of polygon 1 lies inside edge 2-3 of polygon 0 "
          "(T-junction: neighbours must share whole edges)");
  }
  SECTION("too few points, coincident vertices, zero area, self-intersection") {
    CHECK(error_of({rect(0, 0, 1, 1), {{2, 0}, {3, 0}}}) == "navmesh polygon 1: fewer than 3 points (2)");
    CHECK(error_of({{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}}) ==
          "navmesh polygon 0: vertices 4 and 0 coincide");
    CHECK(error_of({{{0, 0}, {1, 0}, {2, 0}}}) == "navmesh polygon 0: degenerate (zero area)");
    // A pentagram turns left at every vertex but winds twice.
    Polygon star;
    for (int k = 0; k < 5; ++k) star.push_back(heading_vector(k * 4.0 * kPi / 5.0));
    CHECK(error_of({star}) == "navmesh polygon 0: not simple (its boundary winds around more than once)");
  }
  SECTION("valid meshes pass") {
    CHECK(error_of(ring_mesh()).empty());
    CHECK(error_of({}).empty());
    // Touching at one corner only is no gate and no error.
    const NavMesh corner({rect(0, 0, 1, 1), rect(1, 1, 2, 2)});
    CHECK(corner.gates().empty());
  }
}

TEST_CASE("navmesh funnel path is no longer than the midpoint path and stays in the corridor",
          "[navmesh]") {
  // A staircase corridor of unit squares plus a triangle fan: the path must
  // bend at inner corners.
  const std::vector<Polygon> stairs = {
      rect(0, 0, 1, 1), rect(1, 0, 2, 1), rect(1, 1, 2, 2), rect(2, 1, 3, 2),
      rect(2, 2, 3, 3), rect(3, 2, 4, 3), rect(3, 3, 4, 4)};
  const NavMesh mesh(stairs);
  REQUIRE(mesh.gates().size() == 6);
  SECTION("staircase") {
    const Route r = mesh.plan({0.1, 0.5}, {3.5, 3.9});
    REQUIRE(r.valid);
    CHECK(r.polygons == std::vector<int>{0, 1, 2, 3, 4, 5, 6});
    CHECK(r.length_m() <= polyline_length(r.midpoint_path_m) + 1e-12);
    CHECK(path_inside_corridor(mesh, r));
    // The path bends at inner corners of the staircase only.
    for (size_t k = 1; k + 1 < r.path_m.size(); ++k) {
      const Vec2 c = r.path_m[k];
      CHECK(c.x() == std::round(c.x()));
      CHECK(c.y() == std::round(c.y()));
    }
  }
  SECTION("every pair of cell centres") {
    for (size_t i = 0; i < stairs.size(); ++i) {
      for (size_t j = 0; j < stairs.size(); ++j) {
        const Route r = mesh.plan(centroid(stairs[i]), centroid(stairs[j]));
        REQUIRE(r.valid);
        CHECK(r.length_m() <= polyline_length(r.midpoint_path_m) + 1e-12);
        CHECK(r.length_m() >= (r.goal_m - r.start_m).norm() - 1e-12);
        CHECK(path_inside_corridor(mesh, r));
        CHECK(r.path_m.front() == r.start_m);
        CHECK(r.path_m.back() == r.goal_m);
      }
    }
  }
  SECTION("ring, many start/goal pairs") {
    const NavMesh ring(ring_mesh());
    for (double sx = 0.5; sx < 10.0; sx += 1.5) {
      for (double gy = 0.25; gy < 10.0; gy += 1.25) {
        const Vec2 s(sx, 0.5), g(9.5 - 0.3 * sx, gy);
        if (ring.locate(s) < 0 || ring.locate(g) < 0) continue;
        const Route r = ring.plan(s, g);
        REQUIRE(r.valid);
        CHECK(r.length_m() <= polyline_length(r.midpoint_path_m) + 1e-12);
        CHECK(path_inside_corridor(ring, r));
      }
    }
  }
}
