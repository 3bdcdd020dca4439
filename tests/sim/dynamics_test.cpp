// Ship dynamics (eq. 2.14-2.19) against hand-computed values.
#include "sim_fixture.h"
#include "sim_process/dynamics.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;
using helmsman::test::test_class;

namespace {
constexpr double kDt = 0.1;
const Environment kCalm{};

ShipKinematics at(Vec2 p, double psi, double v) {
  ShipKinematics k;
  k.position_m = p;
  k.heading_rad = psi;
  k.speed_mps = v;
  return k;
}
}  // namespace

TEST_CASE("turning at omega_max: psi = omega t on a circle of radius v / omega", "[sim][dynamics]") {
  const VesselClass c = test_class();  // omega_max 0.1 rad/s
  ShipKinematics s = at({0, 0}, 0.0, 5.0);
  // Centre of the turning circle to port: (0, r). The midpoint-heading step
  // of length v dt is a chord of the circle of radius
  // r_d = v dt / (2 sin(omega dt / 2)) = 0.5 / (2 sin 0.005) = 50.000208 m;
  // the continuous radius is v / omega = 50 m.
  const double r_discrete = 5.0 * kDt / (2.0 * std::sin(0.1 * kDt / 2.0));
  const Vec2 centre(0.0, r_discrete);
  double unwrapped = 0.0;
  for (int k = 1; k <= 700; ++k) {  // 70 s: more than one full circle (62.8 s)
    // Target always 1 rad ahead: the ship keeps turning; omega 1.0 is capped to 0.1.
    ShipCommand u{5.0, 0.5, s.heading_rad + 1.0, 1.0};
    s = step_ship(s, u, c, kCalm, kDt);
    unwrapped += s.turn_rate_radps * kDt;
    REQUIRE(s.turn_rate_radps == Approx(0.1));
    REQUIRE(s.heading_rad == Approx(normalize_angle(0.1 * k * kDt)).margin(1e-9));
    REQUIRE((s.position_m - centre).norm() == Approx(r_discrete).epsilon(1e-12));
  }
  CHECK(unwrapped == Approx(0.1 * 70.0));
  CHECK(r_discrete == Approx(5.0 / 0.1).epsilon(1e-5));
  CHECK(s.speed_mps == 5.0);
}

TEST_CASE("accelerating to v_max takes (v_max - v0) / a and clamps", "[sim][dynamics]") {
  const VesselClass c = test_class();  // v_max 10, a_max 0.5, a_min -0.5, v_min -2
  SECTION("from 2 m/s at 0.5 m/s^2: 16 s, then stays at v_max") {
    ShipKinematics s = at({0, 0}, 0.0, 2.0);
    const ShipCommand u{20.0, 0.5, 0.0, 0.0};  // v_target above v_max: clamped to 10
    for (int k = 1; k <= 159; ++k) s = step_ship(s, u, c, kCalm, kDt);
    CHECK(s.speed_mps == Approx(2.0 + 0.5 * 15.9));
    CHECK(s.speed_mps < 10.0);
    s = step_ship(s, u, c, kCalm, kDt);
    CHECK(s.speed_mps == Approx(10.0));
    for (int k = 0; k < 50; ++k) s = step_ship(s, u, c, kCalm, kDt);
    CHECK(s.speed_mps == 10.0);
  }
  SECTION("a larger |a| than a_max is capped at a_max when speeding up") {
    const ShipKinematics s = step_ship(at({0, 0}, 0.0, 0.0), {10.0, 3.0, 0.0, 0.0}, c, kCalm, kDt);
    CHECK(s.speed_mps == Approx(0.05));
  }
  SECTION("slowing down is capped at |a_min|, the sign of a does not matter") {
    VesselClass slow_brake = c;
    slow_brake.a_min_mps2 = -0.25;
    ShipKinematics s = at({0, 0}, 0.0, 10.0);
    s = step_ship(s, {0.0, -2.0, 0.0, 0.0}, slow_brake, kCalm, kDt);
    CHECK(s.speed_mps == Approx(10.0 - 0.025));
    for (int k = 2; k <= 400; ++k) s = step_ship(s, {0.0, 2.0, 0.0, 0.0}, slow_brake, kCalm, kDt);
    CHECK(s.speed_mps == Approx(0.0).margin(1e-9));  // 10 / 0.25 = 40 s = 400 ticks
  }
  SECTION("astern: v_target below v_min clamps to v_min") {
    ShipKinematics s = at({0, 0}, 0.0, 0.0);
    for (int k = 0; k < 100; ++k) s = step_ship(s, {-5.0, 0.5, 0.0, 0.0}, c, kCalm, kDt);
    CHECK(s.speed_mps == Approx(-2.0));
  }
  SECTION("an initial speed above v_max is clamped (eq. 2.16)") {
    const ShipKinematics s = step_ship(at({0, 0}, 0.0, 12.0), {12.0, 0.5, 0.0, 0.0}, c, kCalm, kDt);
    CHECK(s.speed_mps == 10.0);
  }
}

TEST_CASE("speed and heading never overshoot their targets", "[sim][dynamics]") {
  const VesselClass c = test_class();
  SECTION("speed 0.01 below the target reaches it exactly") {
    const ShipKinematics s = step_ship(at({0, 0}, 0.0, 4.99), {5.0, 0.5, 0.0, 0.0}, c, kCalm, kDt);
    CHECK(s.speed_mps == 5.0);
  }
  SECTION("speed above the target slows to it exactly") {
    const ShipKinematics s = step_ship(at({0, 0}, 0.0, 5.02), {5.0, 0.5, 0.0, 0.0}, c, kCalm, kDt);
    CHECK(s.speed_mps == 5.0);
  }
  SECTION("heading 0.005 rad short of the target: reaches it, turn rate = change / dt") {
    const ShipKinematics s = step_ship(at({0, 0}, 0.0, 5.0), {5.0, 0.5, 0.005, 0.1}, c, kCalm, kDt);
    CHECK(s.heading_rad == 0.005);
    CHECK(s.turn_rate_radps == Approx(0.05));
  }
  SECTION("a turn of 0.3 rad at 0.1 rad/s takes 3 s and then holds") {
    ShipKinematics s = at({0, 0}, 0.0, 5.0);
    for (int k = 0; k < 29; ++k) s = step_ship(s, {5.0, 0.5, 0.3, 0.1}, c, kCalm, kDt);
    CHECK(s.heading_rad == Approx(0.29));
    s = step_ship(s, {5.0, 0.5, 0.3, 0.1}, c, kCalm, kDt);
    CHECK(s.heading_rad == Approx(0.3));
    s = step_ship(s, {5.0, 0.5, 0.3, 0.1}, c, kCalm, kDt);
    CHECK(s.heading_rad == Approx(0.3));
    CHECK(s.turn_rate_radps == Approx(0.0).margin(1e-12));
  }
  SECTION("the short way round across +-pi, with the mean heading on the seam") {
    // From 3.1 to -3.1: 0.083 rad to port through pi, not 6.2 rad to starboard.
    const ShipKinematics s = step_ship(at({0, 0}, 3.1, 5.0), {5.0, 0.5, -3.1, 0.1}, c, kCalm, kDt);
    CHECK(s.turn_rate_radps == Approx(0.1));
    CHECK(s.heading_rad == Approx(3.11));
    // Mean heading 3.105 rad: dx = 0.5 cos 3.105, dy = 0.5 sin 3.105.
    CHECK(s.position_m.x() == Approx(0.5 * std::cos(3.105)));
    CHECK(s.position_m.y() == Approx(0.5 * std::sin(3.105)));
    ShipKinematics t = s;
    // 2 pi - 6.2 = 0.0832 rad in all: 8 more steps (the last one short).
    for (int k = 0; k < 7; ++k) t = step_ship(t, {5.0, 0.5, -3.1, 0.1}, c, kCalm, kDt);
    CHECK(t.heading_rad == Approx(3.18 - 2 * kPi));  // already past pi, 0.0032 rad short
    t = step_ship(t, {5.0, 0.5, -3.1, 0.1}, c, kCalm, kDt);
    CHECK(t.heading_rad == Approx(-3.1));  // wrapped past pi, stopped on the target
    CHECK(t.turn_rate_radps == Approx((2 * kPi - 6.2 - 0.08) / kDt));
  }
  SECTION("to starboard at omega") {
    const ShipKinematics s = step_ship(at({0, 0}, 0.0, 5.0), {5.0, 0.5, -1.0, 0.05}, c, kCalm, kDt);
    CHECK(s.heading_rad == Approx(-0.005));
    CHECK(s.turn_rate_radps == Approx(-0.05));
  }
}

TEST_CASE("position uses the mean speed and the mean heading (eq. 2.18)", "[sim][dynamics]") {
  const VesselClass c = test_class();
  SECTION("from rest at 0.5 m/s^2 heading north: v_mean 0.025 m/s over 0.1 s") {
    const ShipKinematics s = step_ship(at({10, 20}, kPi / 2, 0.0), {5.0, 0.5, kPi / 2, 0.1}, c, kCalm, kDt);
    CHECK(s.speed_mps == Approx(0.05));
    CHECK(s.position_m.x() == Approx(10.0));
    CHECK(s.position_m.y() == Approx(20.0 + 0.0025));
  }
}

TEST_CASE("wind and current drift: (tau_wind wind + tau_current current) t for a ship at rest",
          "[sim][dynamics]") {
  VesselClass c = test_class();
  c.tau_wind = 0.1;
  c.tau_current = 0.8;
  Environment env;
  env.wind_mps = Vec2(2.0, -1.0);
  env.current_mps = Vec2(-0.5, 0.25);
  ShipKinematics s = at({100, -50}, 1.0, 0.0);
  for (int k = 0; k < 200; ++k) s = step_ship(s, {0.0, 0.5, 1.0, 0.1}, c, env, kDt);
  // 20 s x (0.1 (2, -1) + 0.8 (-0.5, 0.25)) = 20 s x (-0.2, 0.1) m/s = (-4, 2) m.
  CHECK(s.position_m.x() == Approx(100.0 - 4.0).margin(1e-9));
  CHECK(s.position_m.y() == Approx(-50.0 + 2.0).margin(1e-9));
  CHECK(s.heading_rad == 1.0);  // drift does not turn the ship
  CHECK(s.speed_mps == 0.0);     // nor change its speed through the water
}

TEST_CASE("hold_command keeps course and speed", "[sim][dynamics]") {
  const VesselClass c = test_class();
  ShipKinematics s = at({0, 0}, 0.7, 6.0);
  const ShipCommand u = hold_command(0.7, 6.0, c);
  for (int k = 0; k < 100; ++k) s = step_ship(s, u, c, kCalm, kDt);
  CHECK(s.heading_rad == 0.7);
  CHECK(s.speed_mps == 6.0);
  CHECK(s.position_m.x() == Approx(60.0 * std::cos(0.7)));
  CHECK(s.position_m.y() == Approx(60.0 * std::sin(0.7)));
  CHECK_FALSE(is_finite(ShipCommand{std::nan(""), 0, 0, 0}));
  CHECK(is_finite(u));
}
