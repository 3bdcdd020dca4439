#include "common/geometry.h"

#include <catch2/catch.hpp>

using namespace helmsman;

TEST_CASE("angles wrap to the interval from -pi (excluded) to pi (included)", "[geometry]") {
  CHECK(normalize_angle(0.0) == 0.0);
  CHECK(normalize_angle(kPi) == Approx(kPi));
  CHECK(normalize_angle(-kPi) == Approx(kPi));
  CHECK(normalize_angle(3 * kPi / 2) == Approx(-kPi / 2));
  CHECK(normalize_angle(-5 * kPi / 2) == Approx(-kPi / 2));
  CHECK(normalize_angle(7.0) == Approx(7.0 - 2 * kPi));
}

TEST_CASE("nautical courses: 0 = north, clockwise; headings: 0 = east, counter-clockwise", "[geometry]") {
  SECTION("course to heading") {
    CHECK(nautical_deg_to_heading_rad(0.0) == Approx(kPi / 2));
    CHECK(nautical_deg_to_heading_rad(90.0) == Approx(0.0).margin(1e-12));  // east
    CHECK(nautical_deg_to_heading_rad(180.0) == Approx(-kPi / 2));
    CHECK(nautical_deg_to_heading_rad(270.0) == Approx(kPi));  // west: +pi, the end kept
    CHECK(nautical_deg_to_heading_rad(360.0) == Approx(kPi / 2));
    CHECK(nautical_deg_to_heading_rad(-90.0) == Approx(kPi));
    CHECK(nautical_deg_to_heading_rad(45.0) == Approx(kPi / 4));
  }
  SECTION("heading to course, in [0, 360)") {
    CHECK(heading_rad_to_nautical_deg(kPi / 2) == Approx(0.0).margin(1e-12));
    CHECK(heading_rad_to_nautical_deg(0.0) == Approx(90.0));
    CHECK(heading_rad_to_nautical_deg(-kPi / 2) == Approx(180.0));
    CHECK(heading_rad_to_nautical_deg(kPi) == Approx(270.0));
    CHECK(heading_rad_to_nautical_deg(-kPi) == Approx(270.0));
    CHECK(heading_rad_to_nautical_deg(kPi / 2 + 1e-15) < 360.0);
    CHECK(heading_rad_to_nautical_deg(5 * kPi / 2) == Approx(0.0).margin(1e-9));
  }
  SECTION("round trip") {
    for (double c = 0.0; c < 360.0; c += 7.5) CHECK(heading_rad_to_nautical_deg(nautical_deg_to_heading_rad(c)) == Approx(c).margin(1e-9));
  }
  SECTION("written with three digits") {
    CHECK(format_nautical_course(0.0) == "090");
    CHECK(format_nautical_course(kPi / 2) == "000");
    CHECK(format_nautical_course(nautical_deg_to_heading_rad(5.0)) == "005");
    CHECK(format_nautical_course(nautical_deg_to_heading_rad(359.96)) == "000");
    CHECK(format_nautical_course(nautical_deg_to_heading_rad(12.5)) == "012.5");
    CHECK(format_nautical_course(-kPi / 2) == "180");
  }
}

TEST_CASE("segment distance and intersection", "[geometry]") {
  CHECK(distance_point_segment({0, 1}, {-1, 0}, {1, 0}) == Approx(1.0));
  CHECK(distance_point_segment({3, 4}, {-1, 0}, {0, 0}) == Approx(5.0));
  CHECK(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  CHECK_FALSE(segments_intersect({0, 0}, {1, 1}, {2, 2}, {3, 0}));
  SECTION("touching at an end point counts") { CHECK(segments_intersect({0, 0}, {1, 0}, {1, 0}, {1, 5})); }
  SECTION("collinear overlap counts, collinear gap does not") {
    CHECK(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));
    CHECK_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));
  }
}

TEST_CASE("polygon area, containment and convexity", "[geometry]") {
  const Polygon square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  CHECK(signed_area(square) == Approx(4.0));
  CHECK(point_in_polygon({1, 1}, square));
  CHECK(point_in_polygon({2, 1}, square));  // boundary
  CHECK_FALSE(point_in_polygon({3, 1}, square));
  CHECK(is_convex(square));
  CHECK_FALSE(is_convex({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}));
  CHECK(centroid(square).isApprox(Vec2(1, 1)));
}

TEST_CASE("oriented rectangles", "[geometry]") {
  const OrientedRect a{{0, 0}, 0.0, 40.0, 10.0};
  SECTION("corners start at the starboard bow and run counter-clockwise") {
    const auto c = a.corners();
    CHECK(c[0].isApprox(Vec2(20, -5)));
    CHECK(c[1].isApprox(Vec2(20, 5)));
    CHECK(c[2].isApprox(Vec2(-20, 5)));
  }
  SECTION("separated, touching, overlapping") {
    CHECK_FALSE(rects_overlap(a, {{41, 0}, 0.0, 40.0, 10.0}));
    CHECK(rects_overlap(a, {{40, 0}, 0.0, 40.0, 10.0}));
    CHECK(rects_overlap(a, {{30, 8}, 0.0, 40.0, 10.0}));
  }
  SECTION("a rotated near miss that bounding boxes would call a hit") {
    // b is rotated 45 deg at the corner region of a; axis-aligned boxes overlap, the hulls do not.
    const OrientedRect b{{27, 13}, kPi / 4, 20.0, 4.0};
    CHECK_FALSE(rects_overlap(a, b));
  }
  SECTION("segments against a rectangle") {
    CHECK(segment_intersects_rect({-100, 0}, {100, 0}, a));   // crossing
    CHECK(segment_intersects_rect({-1, 1}, {1, -1}, a));      // fully inside
    CHECK(segment_intersects_rect({19, 6}, {21, 4}, a));      // clipping a corner
    CHECK_FALSE(segment_intersects_rect({19, 6.5}, {21.5, 4}, a));  // passing outside the corner
  }
}

namespace {
// The definition, pair by pair (O(n^2)); exact for the small integer
// coordinates the property test uses.
bool simple_by_brute_force(const Polygon& p) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (p[i] == p[j]) return false;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const Vec2 &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
      if (j == i + 1 || (i == 0 && j == n - 1)) {  // neighbours: only a fold back along one line
        const Vec2& v = j == i + 1 ? b : a;
        const Vec2& x = j == i + 1 ? a : b;
        const Vec2& y = j == i + 1 ? d : c;
        if (cross(x - v, y - v) == 0.0 && (x - v).dot(y - v) > 0.0) return false;
        continue;
      }
      if (segments_intersect(a, b, c, d)) return false;
    }
  return true;
}

// n points round a circle with alternating radii: a simple star.
Polygon star(size_t n, double r_in, double r_out) {
  Polygon p(n);
  for (size_t i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);
    const double r = i % 2 ? r_out : r_in;
    p[i] = Vec2(r * std::cos(a), r * std::sin(a));
  }
  return p;
}
}  // namespace

TEST_CASE("simple polygons: crossings, touches and overlaps are found", "[geometry][simple]") {
  CHECK_FALSE(polygon_simplicity_problem({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  SECTION("collinear vertices on a straight side are allowed") {
    CHECK_FALSE(polygon_simplicity_problem({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {0, 2}, {0, 1}}));
  }
  SECTION("a bow tie crosses") {
    CHECK(polygon_simplicity_problem({{0, 0}, {2, 2}, {2, 0}, {0, 2}}) == std::string("edge 0 crosses edge 2"));
  }
  SECTION("a vertex on another edge touches it") {
    const auto p = polygon_simplicity_problem({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}});
    REQUIRE(p);
    CHECK_THAT(*p, Catch::Contains("touches"));
  }
  SECTION("a repeated point (figure eight through one vertex)") {
    const auto p = polygon_simplicity_problem({{0, 0}, {2, 2}, {4, 0}, {4, 4}, {2, 2}, {0, 4}});
    CHECK(p == std::string("points 1 and 4 coincide"));
  }
  SECTION("a zero-length edge") {
    CHECK(polygon_simplicity_problem({{0, 0}, {2, 0}, {2, 0}, {0, 2}}) == std::string("points 1 and 2 coincide"));
  }
  SECTION("neighbours folding back along one line overlap") {
    CHECK(polygon_simplicity_problem({{0, 0}, {4, 0}, {2, 0}, {2, 3}}) == std::string("edge 0 overlaps edge 1"));
    CHECK(polygon_simplicity_problem({{0, 0}, {0, 4}, {0, 2}, {3, 2}}) == std::string("edge 0 overlaps edge 1"));
  }
  SECTION("collinear overlap of edges that are not neighbours") {
    // two vertical edges on x = 2 sharing the stretch y in [1, 2]
    const auto p = polygon_simplicity_problem({{0, 0}, {2, 0}, {2, 2}, {4, 2}, {4, 3}, {2, 3}, {2, 1}, {0, 3}});
    REQUIRE(p);
    CHECK_THAT(*p, Catch::StartsWith("edge 1 touches edge"));
  }
  SECTION("vertical edges and a crossing between them") {
    CHECK(polygon_simplicity_problem({{0, 0}, {0, 4}, {3, 4}, {3, 0}, {1, 0}, {1, 5}, {-1, 5}, {-1, 0}}));
    CHECK_FALSE(polygon_simplicity_problem({{0, 0}, {3, 0}, {3, 4}, {2, 4}, {2, 1}, {1, 1}, {1, 4}, {0, 4}}));
  }
  SECTION("a vertex closer to an edge than double rounding is decided exactly") {
    // c lies 1e-17 m below edge 0: plain double arithmetic finds it on the
    // edge (segments_intersect says they touch), the exact predicate does not.
    const Vec2 a(0.651592972722763, 0.7887233511355132), b(3.6515929727227627, 1.7887233511355132);
    const Vec2 c(0.9331717330454676, 0.8825829379097481);
    const Polygon p{a, b, {4, 3}, {-1, 3}, {-1, -1}, {4, -1}, {4, 0.5}, c, {0.5, 0.2}};
    CHECK(segments_intersect(a, b, {4, 0.5}, c));
    CHECK_FALSE(polygon_simplicity_problem(p));
  }
  SECTION("fewer than 3 points") { CHECK(polygon_simplicity_problem({{0, 0}, {1, 0}})); }
}

TEST_CASE("simple polygons: the sweep agrees with the pairwise definition", "[geometry][simple]") {
  // Small integer coordinates on a 4 x 4 grid: many collinear points,
  // shared vertices, touches and overlaps.
  uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % 4);
  };
  int simple = 0, not_simple = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Polygon p(3 + trial % 6);
    for (Vec2& v : p) v = Vec2(next(), next());
    const bool expected = simple_by_brute_force(p);
    INFO("trial " << trial);
    REQUIRE(!polygon_simplicity_problem(p) == expected);
    (expected ? simple : not_simple) += 1;
  }
  CHECK(simple > 100);
  CHECK(not_simple > 100);
}

TEST_CASE("simple polygons: a million vertices are checked in one sweep", "[geometry][simple]") {
  Polygon p = star(1000000, 400.0, 450.0);
  CHECK_FALSE(polygon_simplicity_problem(p));
  SECTION("one vertex pulled across the polygon makes it cross") {
    p[500001] = Vec2(-440.0, 1.0);
    const auto problem = polygon_simplicity_problem(p);
    REQUIRE(problem);
    CHECK_THAT(*problem, Catch::Contains("crosses"));
  }
  SECTION("one vertex placed on another edge makes it touch") {
    p[500001] = 0.5 * (p[10] + p[11]);
    const auto problem = polygon_simplicity_problem(p);
    REQUIRE(problem);
    CHECK_THAT(*problem, Catch::Contains("edge 10"));
  }
}
