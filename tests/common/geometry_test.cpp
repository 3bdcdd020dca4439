#include "common/geometry.h"

#include <catch2/catch.hpp>

using namespace helmsman;

TEST_CASE("angles wrap to (-pi, pi]", "[geometry]") {
  CHECK(normalize_angle(0.0) == 0.0);
  CHECK(normalize_angle(kPi) == Approx(kPi));
  CHECK(normalize_angle(-kPi) == Approx(kPi));
  CHECK(normalize_angle(3 * kPi / 2) == Approx(-kPi / 2));
  CHECK(normalize_angle(-5 * kPi / 2) == Approx(-kPi / 2));
  CHECK(normalize_angle(7.0) == Approx(7.0 - 2 * kPi));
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
