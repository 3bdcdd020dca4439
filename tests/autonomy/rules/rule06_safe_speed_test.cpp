#include "autonomy_process/local_planner/rules/rule06_safe_speed.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Rule 6 visibility limit (eq. 4.11, scenario 5.1.3)", "[rule06]") {
  CHECK(visibility_speed_limit_mps(10.0, 0.5) == Approx(7.5));
  CHECK(visibility_speed_limit_mps(10.0, 0.25) == Approx(4.375));
  CHECK(visibility_speed_limit_mps(10.0, 1.0) == Approx(10.0));
  CHECK(visibility_speed_limit_mps(10.0, 0.0) == Approx(0.0));
  CHECK(visibility_speed_limit_mps(10.0, 1.5) == Approx(10.0));  // clamped
}

TEST_CASE("Rule 6 module sets the upper speed limit", "[rule06]") {
  Rule06SafeSpeed m;
  TestWorld w(ship("own", -300, 0, 0.0, 0.0));
  REQUIRE(w.own_class.v_max_mps == 10.0);
  SECTION("sight 50 %: 7.5 m/s") {
    w.view.environment.sight_ratio = 0.5;
    BehaviorData d;
    m.process(w.view, d);
    CHECK(d.v_upper_mps == Approx(7.5));
    CHECK(std::isinf(d.v_lower_mps));
  }
  SECTION("sight 25 %: 4.375 m/s") {
    w.view.environment.sight_ratio = 0.25;
    BehaviorData d;
    m.process(w.view, d);
    CHECK(d.v_upper_mps == Approx(4.375));
  }
  SECTION("perfect sight, no traffic: no limit") {
    BehaviorData d;
    m.process(w.view, d);
    CHECK(std::isinf(d.v_upper_mps));
  }
}

TEST_CASE("Rule 6 traffic density (alg. 5)", "[rule06]") {
  const Rule06Config cfg;
  SECTION("density limit: b_lower 2, b_upper 7, v_b,min = 5 m/s for v_max 10") {
    CHECK(density_speed_limit_mps(10.0, 1.0, cfg) == Approx(10.0));
    CHECK(density_speed_limit_mps(10.0, 2.0, cfg) == Approx(10.0));
    CHECK(density_speed_limit_mps(10.0, 4.5, cfg) == Approx(7.5));
    CHECK(density_speed_limit_mps(10.0, 7.0, cfg) == Approx(5.0));
    CHECK(density_speed_limit_mps(10.0, 20.0, cfg) == Approx(5.0));
  }
  TestWorld w(ship("own", 0, 0, 0.0, 5.0));
  Rule06SafeSpeed m;
  const double r = m.density_radius_m(w.view);
  REQUIRE(r == Approx(1800.0));  // max(180 s x 10 m/s, 20 x 20 m)
  SECTION("inner half: every ship counts with weight 1 - d/d_max") {
    w.view.others = {ship("a", 450, 0, kPi, 5.0), ship("b", 0, -900 + 1e-6, 0.5 * kPi, 5.0)};
    CHECK(traffic_density(w.view, r, 0.25) == Approx(0.75 + 0.5).epsilon(1e-6));
  }
  SECTION("outer half: only ships that do not move away") {
    w.view.others = {ship("port_away", 0, 1350, 0.5 * kPi, 5.0)};
    CHECK(traffic_density(w.view, r, 0.25) == Approx(0.0));
    w.view.others = {ship("port_towards", 0, 1350, -0.5 * kPi, 5.0)};
    CHECK(traffic_density(w.view, r, 0.25) == Approx(0.25));
    w.view.others = {ship("stbd_away", 0, -1350, -0.5 * kPi, 5.0)};
    CHECK(traffic_density(w.view, r, 0.25) == Approx(0.0));
    w.view.others = {ship("stbd_towards", 0, -1350, 0.5 * kPi, 5.0)};
    CHECK(traffic_density(w.view, r, 0.25) == Approx(0.25));
    w.view.others = {ship("port_stopped", 0, 1350, 0.5 * kPi, 0.0)};
    CHECK(traffic_density(w.view, r, 0.25) == Approx(0.25));
    w.view.others = {ship("beyond", 0, 1900, -0.5 * kPi, 5.0)};
    CHECK(traffic_density(w.view, r, 0.25) == Approx(0.0));
  }
  SECTION("dense traffic lowers the limit: five ships at 360 m (sum 4) -> 8 m/s") {
    for (int i = 0; i < 5; ++i) {
      const Vec2 p = heading_vector(0.4 * kPi * i) * 360.0;
      w.view.others.push_back(ship("s" + std::to_string(i), p.x(), p.y(), 0.0, 3.0));
    }
    BehaviorData d;
    m.process(w.view, d);
    CHECK(d.v_upper_mps == Approx(5.0 + (1.0 - 2.0 / 5.0) * 5.0));
  }
}
