#include "autonomy_process/local_planner/cpa.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;

namespace {
double deg(double d) { return d * kPi / 180.0; }
}  // namespace

TEST_CASE("CPA of two constant-velocity tracks (eq. 4.13-4.16)", "[cpa]") {
  SECTION("head-on on one line meets at the midpoint") {
    const Cpa c = compute_cpa({0, 0}, {10, 0}, {1000, 0}, {-10, 0});
    CHECK(c.t_cpa_s == Approx(50.0));
    CHECK(c.d_cpa_m == Approx(0.0).margin(1e-9));
    CHECK(c.own_at_cpa_m.x() == Approx(500.0));
  }
  SECTION("crossing with an offset: hand-computed") {
    // dx = (-100, 110), dv = (10, -10): t = 2100 / 200 = 10.5 s;
    // own (105, 0), other (100, -5): d = sqrt(50).
    const Cpa c = compute_cpa({0, 0}, {10, 0}, {100, -110}, {0, 10});
    CHECK(c.t_cpa_s == Approx(10.5));
    CHECK(c.d_cpa_m == Approx(std::sqrt(50.0)));
    CHECK(c.own_at_cpa_m.x() == Approx(105.0));
    CHECK(c.other_at_cpa_m.y() == Approx(-5.0));
  }
  SECTION("thesis scenario 5.1.10: collision course") {
    // own (-400, 0) east at 10; other (100, -300) heading 2.0 at 10:
    // dv = (14.161, -9.093), t = 9807.4 / 283.21 = 34.63 s, d = 17.7 m.
    const Vec2 v2 = heading_vector(2.0) * 10.0;
    const Cpa c = compute_cpa({-400, 0}, {10, 0}, {100, -300}, v2);
    CHECK(c.t_cpa_s == Approx(34.63).margin(0.01));
    CHECK(c.d_cpa_m == Approx(17.7).margin(0.1));
  }
  SECTION("equal velocities: no closest point in the future, distance stays") {
    const Cpa c = compute_cpa({0, 0}, {5, 1}, {30, 40}, {5, 1});
    CHECK(c.t_cpa_s == 0.0);
    CHECK(c.d_cpa_m == Approx(50.0));
  }
  SECTION("diverging ships: closest point in the past") {
    const Cpa c = compute_cpa({0, 0}, {-10, 0}, {100, 0}, {10, 0});
    CHECK(c.t_cpa_s == Approx(-5.0));
    CHECK(c.d_cpa_m == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("Range rate and the approaching test", "[cpa]") {
  CHECK(range_rate_mps({0, 0}, {10, 0}, {100, 0}, {0, 0}) == Approx(-10.0));
  CHECK(range_rate_mps({0, 0}, {0, 10}, {100, 0}, {0, 0}) == Approx(0.0).margin(1e-12));
  CHECK(range_rate_mps({0, 0}, {0, 0}, {0, 0}, {1, 0}) == 0.0);
  ShipSnapshot own, other;
  own.position_m = {0, 0};
  own.heading_rad = 0.0;
  own.speed_mps = 5.0;
  other.position_m = {100, 0};
  other.heading_rad = 0.0;
  other.speed_mps = 3.0;
  CHECK(is_approaching(own, other));  // faster behind it
  other.speed_mps = 5.0;
  CHECK_FALSE(is_approaching(own, other));  // same speed: range constant
  other.speed_mps = 6.0;
  CHECK_FALSE(is_approaching(own, other));
}

TEST_CASE("Relative bearings (positive to port)", "[cpa]") {
  SECTION("cardinal points from a ship heading north") {
    const double psi = 0.5 * kPi;
    CHECK(relative_bearing_rad({0, 0}, psi, {0, 100}) == Approx(0.0).margin(1e-12));
    CHECK(relative_bearing_rad({0, 0}, psi, {-100, 0}) == Approx(0.5 * kPi));   // west = port
    CHECK(relative_bearing_rad({0, 0}, psi, {100, 0}) == Approx(-0.5 * kPi));   // east = starboard
    CHECK(std::abs(relative_bearing_rad({0, 0}, psi, {0, -100})) == Approx(kPi));
  }
  SECTION("22.5 deg abaft the beam: the rule 13 sector [112.5, 247.5] deg") {
    CHECK(is_abaft_beam(deg(112.6), deg(22.5)));
    CHECK_FALSE(is_abaft_beam(deg(112.4), deg(22.5)));
    CHECK(is_abaft_beam(deg(-112.6), deg(22.5)));   // 247.4 deg
    CHECK_FALSE(is_abaft_beam(deg(-112.4), deg(22.5)));  // 247.6 deg
    CHECK(is_abaft_beam(deg(180.0), deg(22.5)));
  }
  SECTION("body frame: x ahead, y to port") {
    const Vec2 b = to_body({10, 10}, 0.5 * kPi, {0, 20});
    CHECK(b.x() == Approx(10.0));
    CHECK(b.y() == Approx(10.0));
    CHECK(port_vector(0.0).y() == Approx(1.0));
  }
}

TEST_CASE("Line intersection", "[cpa]") {
  double s = 0, r = 0;
  const auto x = line_intersection({0, 0}, {1, 0}, {5, -5}, {0, 2}, &s, &r);
  REQUIRE(x);
  CHECK(x->x() == Approx(5.0));
  CHECK(x->y() == Approx(0.0).margin(1e-12));
  CHECK(s == Approx(5.0));
  CHECK(r == Approx(2.5));
  CHECK_FALSE(line_intersection({0, 0}, {1, 0}, {0, 1}, {-3, 0}));
}
