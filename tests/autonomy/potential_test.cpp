// Potential sources (thesis ch. 4.2.4.1, eq. 4.10, fig. 4.19): every kind's
// force against hand-computed values.
#include "autonomy_process/local_planner/potential.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;

namespace {

PotentialSource make(SourceKind kind, double c, std::vector<Vec2> pts) {
  PotentialSource s;
  s.kind = kind;
  s.strength_m = c;
  s.points_m = std::move(pts);
  return s;
}

void require_vec(const Vec2& got, double x, double y, double eps = 1e-9) {
  INFO("got (" << got.x() << ", " << got.y() << "), want (" << x << ", " << y << ")");
  REQUIRE(got.x() == Approx(x).margin(eps));
  REQUIRE(got.y() == Approx(y).margin(eps));
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

TEST_CASE("eq. 4.10: strength doubles as range", "[potential]") {
  CHECK(source_magnitude(10.0, 5.0) == Approx(5.0));    // 10 (1 - 5/10)
  CHECK(source_magnitude(10.0, 0.0) == Approx(10.0));   // full strength at the source
  CHECK(source_magnitude(-10.0, 5.0) == Approx(-5.0));  // attractive: negative
  CHECK(source_magnitude(10.0, 2.5) == Approx(7.5));
  CHECK(source_magnitude(10.0, 10.0) == 0.0);           // at the range
  CHECK(source_magnitude(10.0, 12.0) == 0.0);           // beyond it
  CHECK(source_magnitude(0.0, 0.0) == 0.0);
}

TEST_CASE("point source", "[potential]") {
  SECTION("repulsive: c (1 - d/c) away from the point") {
    // d = 5, c = 10: magnitude 5 along (0.6, 0.8).
    require_vec(source_force(make(SourceKind::point, 10.0, {{1, 1}}), {4, 5}, 0.0), 3.0, 4.0);
  }
  SECTION("attractive: towards the point") {
    require_vec(source_force(make(SourceKind::point, -10.0, {{1, 1}}), {4, 5}, 0.0), -3.0, -4.0);
  }
  SECTION("beyond the range: zero") {
    require_vec(source_force(make(SourceKind::point, 10.0, {{0, 0}}), {6, 8}, 0.0), 0.0, 0.0);
    require_vec(source_force(make(SourceKind::point, 10.0, {{0, 0}}), {0, -10.5}, 0.0), 0.0, 0.0);
    CHECK(source_distance(make(SourceKind::point, 10.0, {{0, 0}}), {6, 8}, 0.0) == Approx(10.0));
  }
  SECTION("time offset does not move a static point") {
    PotentialSource s = make(SourceKind::point, 10.0, {{1, 1}});
    s.speed_mps = 5.0;  // ignored: not movable
    require_vec(source_force(s, {4, 5}, 10.0), 3.0, 4.0);
  }
}

TEST_CASE("line source", "[potential]") {
  const PotentialSource line = make(SourceKind::line, 8.0, {{0, 0}, {10, 0}});
  SECTION("closest point inside the segment") {
    // closest (4, 0), d = 2: 8 (1 - 2/8) = 6 straight up.
    require_vec(source_force(line, {4, 2}, 0.0), 0.0, 6.0);
    require_vec(source_force(line, {7, -3}, 0.0), 0.0, -5.0);
  }
  SECTION("closest point is an end") {
    // closest (10, 0), d = 5: 8 (1 - 5/8) = 3 along (0.6, 0.8).
    require_vec(source_force(line, {13, 4}, 0.0), 1.8, 2.4);
    CHECK(source_distance(line, {13, 4}, 0.0) == Approx(5.0));
  }
  SECTION("attractive line pulls to the closest point") {
    require_vec(source_force(make(SourceKind::line, -8.0, {{0, 0}, {10, 0}}), {4, 2}, 0.0), 0.0, -6.0);
  }
  SECTION("out of range") { require_vec(source_force(line, {4, 8.5}, 0.0), 0.0, 0.0); }
  SECTION("one point acts as a point") {
    require_vec(source_force(make(SourceKind::line, 10.0, {{1, 1}}), {4, 5}, 0.0), 3.0, 4.0);
  }
}

TEST_CASE("multi-line source", "[potential]") {
  SECTION("direction of the summed segment forces, magnitude from the minimum distance") {
    // Segments (0,0)-(10,0) and (10,0)-(10,10), probe (8, 2): both at d = 2,
    // forces 8 (0, 1) and 8 (-1, 0); sum along (-1, 1)/sqrt 2, magnitude
    // F(10, 2) = 8, not the 11.3 of the plain sum.
    const PotentialSource s = make(SourceKind::multi_line, 10.0, {{0, 0}, {10, 0}, {10, 10}});
    const double k = 8.0 / std::sqrt(2.0);
    require_vec(source_force(s, {8, 2}, 0.0), -k, k);
    CHECK(source_distance(s, {8, 2}, 0.0) == Approx(2.0));
  }
  SECTION("unequal distances: weighted sum for the direction") {
    // Probe (9, 3): d1 = 3 -> 7 (0, 1); d2 = 1 -> 9 (-1, 0); sum (-9, 7),
    // magnitude F(10, 1) = 9.
    const PotentialSource s = make(SourceKind::multi_line, 10.0, {{0, 0}, {10, 0}, {10, 10}});
    const Vec2 f = source_force(s, {9, 3}, 0.0);
    const Vec2 want = Vec2(-9, 7).normalized() * 9.0;
    require_vec(f, want.x(), want.y());
  }
  SECTION("a shared vertex does not push twice") {
    // Probe (12, -2): both segments' closest point is the vertex (10, 0);
    // d = 2 sqrt 2, magnitude 10 - 2.828 along (1, -1)/sqrt 2.
    const PotentialSource s = make(SourceKind::multi_line, 10.0, {{0, 0}, {10, 0}, {10, 10}});
    const double m = 10.0 - 2.0 * std::sqrt(2.0);
    require_vec(source_force(s, {12, -2}, 0.0), m / std::sqrt(2.0), -m / std::sqrt(2.0));
  }
  SECTION("opposite walls cancel midway") {
    const PotentialSource s =
        make(SourceKind::multi_line, 20.0, {{-100, 10}, {100, 10}, {100, -10}, {-100, -10}});
    require_vec(source_force(s, {0, 0}, 0.0), 0.0, 0.0);
    // Off the middle the nearer wall wins: at y = 4, 14 down and 6 up ->
    // direction down, magnitude F(20, 6) = 14.
    require_vec(source_force(s, {0, 4}, 0.0), 0.0, -14.0);
  }
}

TEST_CASE("directed line source", "[potential]") {
  const PotentialSource s = make(SourceKind::directed_line, -8.0, {{0, 0}, {10, 0}});
  SECTION("pulls towards the end point, magnitude from the distance to the segment") {
    // d = 2 -> |F| = 6 along (6, -2)/|(6, -2)|.
    const Vec2 want = Vec2(6, -2).normalized() * 6.0;
    require_vec(source_force(s, {4, 2}, 0.0), want.x(), want.y());
    // Before the start: d = 2 to (0, 0), pulls along the line to the end.
    require_vec(source_force(s, {-2, 0}, 0.0), 6.0, 0.0);
  }
  SECTION("zero once past the end") {
    require_vec(source_force(s, {12, 1}, 0.0), 0.0, 0.0);
    require_vec(source_force(s, {10.001, 0}, 0.0), 0.0, 0.0);
  }
  SECTION("just before the end it still pulls") {
    const Vec2 f = source_force(s, {9, 1}, 0.0);
    CHECK(f.x() > 0.0);
    CHECK(f.norm() == Approx(7.0));  // d = 1
  }
}

TEST_CASE("movable point source", "[potential]") {
  PotentialSource s = make(SourceKind::movable_point, 5.0, {{0, 0}});
  s.heading_rad = kPi / 2;
  s.speed_mps = 2.0;
  SECTION("constant speed: moves along its heading") {
    // After 5 s at (0, 10); probe (0, 13): d = 3 -> 2 upwards.
    require_vec(source_points_at(s, 5.0)[0], 0.0, 10.0);
    require_vec(source_force(s, {0, 13}, 5.0), 0.0, 2.0);
    // At t = 0 the same probe is out of range.
    require_vec(source_force(s, {0, 13}, 0.0), 0.0, 0.0);
  }
  SECTION("acceleration") {
    s.accel_mps2 = 0.4;  // 2 * 5 + 0.5 * 0.4 * 25 = 15 m
    require_vec(source_points_at(s, 5.0)[0], 0.0, 15.0);
  }
  SECTION("deceleration stops it instead of reversing") {
    s.heading_rad = 0.0;
    s.speed_mps = 4.0;
    s.accel_mps2 = -1.0;  // stops after 4 s, 8 m
    require_vec(source_points_at(s, 10.0)[0], 8.0, 0.0);
  }
  SECTION("turn rate: a circle of radius v / omega") {
    s.heading_rad = 0.0;
    s.speed_mps = 1.0;
    s.turn_rate_radps = 0.1;  // radius 10, half circle after pi / 0.1 s
    require_vec(source_points_at(s, kPi / 0.1)[0], 0.0, 20.0, 1e-9);
    require_vec(source_points_at(s, 0.5 * kPi / 0.1)[0], 10.0, 10.0, 1e-9);
  }
  SECTION("tiny turn rate matches the straight line") {
    s.heading_rad = 0.0;
    s.speed_mps = 3.0;
    s.turn_rate_radps = 1e-7;
    require_vec(source_points_at(s, 10.0)[0], 30.0, 0.0, 1e-3);
  }
}

TEST_CASE("movable line source", "[potential]") {
  PotentialSource s = make(SourceKind::movable_line, 5.0, {{-5, 0}, {5, 0}});
  SECTION("translates without turn") {
    s.speed_mps = 2.0;
    s.heading_rad = 0.0;
    const auto p = source_points_at(s, 3.0);
    require_vec(p[0], 1.0, 0.0);
    require_vec(p[1], 11.0, 0.0);
  }
  SECTION("rotated and moved after t seconds") {
    // Centre (0, 0) on a circle of radius 10 for a quarter turn: (10, 10);
    // the line turns by pi/2 about it: (10, 5) .. (10, 15).
    s.speed_mps = 1.0;
    s.heading_rad = 0.0;
    s.turn_rate_radps = 0.1;
    const double t = 0.5 * kPi / 0.1;
    const auto p = source_points_at(s, t);
    require_vec(p[0], 10.0, 5.0, 1e-9);
    require_vec(p[1], 10.0, 15.0, 1e-9);
    // Probe (13, 10): d = 3 to the rotated line -> 2 along +x. At t = 0 the
    // same probe is far from the line.
    require_vec(source_force(s, {13, 10}, t), 2.0, 0.0, 1e-9);
    require_vec(source_force(s, {13, 10}, 0.0), 0.0, 0.0);
  }
  SECTION("static line kinds ignore kinematics") {
    PotentialSource l = s;
    l.kind = SourceKind::line;
    l.speed_mps = 10.0;
    l.turn_rate_radps = 1.0;
    require_vec(source_points_at(l, 7.0)[1], 5.0, 0.0);
  }
}

TEST_CASE("degenerate probes give a defined direction, never NaN", "[potential]") {
  SECTION("repulsive static point: opposite its heading") {
    const Vec2 f = source_force(make(SourceKind::point, 5.0, {{2, 3}}), {2, 3}, 0.0);
    require_vec(f, -5.0, 0.0);  // heading 0 -> pushed west at full strength
  }
  SECTION("repulsive movable point: astern of it") {
    PotentialSource s = make(SourceKind::movable_point, 5.0, {{0, 0}});
    s.heading_rad = kPi / 2;
    s.speed_mps = 1.0;
    require_vec(source_force(s, {0, 2}, 2.0), 0.0, -5.0);
  }
  SECTION("attractive sources: zero on the source") {
    require_vec(source_force(make(SourceKind::point, -5.0, {{2, 3}}), {2, 3}, 0.0), 0.0, 0.0);
    require_vec(source_force(make(SourceKind::line, -5.0, {{0, 0}, {4, 0}}), {2, 0}, 0.0), 0.0, 0.0);
    require_vec(source_force(make(SourceKind::directed_line, -5.0, {{0, 0}, {4, 0}}), {4, 0}, 0.0), 0.0, 0.0);
  }
  SECTION("static line: perpendicular, to the right of points[0] -> points[1]") {
    require_vec(source_force(make(SourceKind::line, 4.0, {{0, 0}, {10, 0}}), {5, 0}, 0.0), 0.0, -4.0);
    require_vec(source_force(make(SourceKind::line, 4.0, {{10, 0}, {0, 0}}), {5, 0}, 0.0), 0.0, 4.0);
  }
  SECTION("movable line: perpendicular, astern of its motion") {
    PotentialSource s = make(SourceKind::movable_line, 4.0, {{0, 0}, {10, 0}});
    s.heading_rad = -kPi / 2;  // moving south: astern is north (left of the line)
    require_vec(source_force(s, {5, 0}, 0.0), 0.0, 4.0);
    s.heading_rad = 0.0;  // moving along the line: falls back to the right
    require_vec(source_force(s, {5, 0}, 0.0), 0.0, -4.0);
  }
  SECTION("zero-length line and probes on multi-line vertices") {
    CHECK(finite(source_force(make(SourceKind::line, 4.0, {{1, 1}, {1, 1}}), {1, 1}, 0.0)));
    const Vec2 f = source_force(make(SourceKind::multi_line, 4.0, {{0, 0}, {10, 0}, {10, 10}}), {10, 0}, 0.0);
    CHECK(finite(f));
    CHECK(f.norm() == Approx(4.0));
  }
  SECTION("no points, zero strength") {
    require_vec(source_force(make(SourceKind::multi_line, 4.0, {}), {0, 0}, 0.0), 0.0, 0.0);
    require_vec(source_force(make(SourceKind::point, 0.0, {{0, 0}}), {0, 0}, 0.0), 0.0, 0.0);
  }
}

TEST_CASE("field_force sums all sources", "[potential]") {
  const std::vector<PotentialSource> sources = {
      make(SourceKind::point, 10.0, {{1, 1}}),          // (3, 4) at (4, 5)
      make(SourceKind::line, 8.0, {{0, 3}, {10, 3}}),   // d = 2 -> (0, 6)
      make(SourceKind::point, -3.0, {{100, 100}}),      // out of range
  };
  require_vec(field_force(sources, {4, 5}, 0.0), 3.0, 10.0);
}
