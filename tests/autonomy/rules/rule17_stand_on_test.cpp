#include "autonomy_process/local_planner/rules/rule17_stand_on.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Rule 17 start distance (eq. 4.17-4.19)", "[rule17]") {
  const Rule17StandOn r;
  const ShipSnapshot own = ship("own", 0, 0, 0.0, 10.0);
  SECTION("limit for two 20 m x 5 m ships: 20 + 20 + d_safety 40 = 80 m") {
    CHECK(rule17_d_cpa_limit_m(own, ship("o", 0, 0, 0, 0), r.config()) == Approx(80.0));
  }
  SECTION("passing 79 m off, 15 s to the CPA: starts") {
    TestWorld w(own, {ship("other", 300, 79, kPi, 10.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->rule == "rule17");
    CHECK(s->role == Role::give_way);
    CHECK(s->t_cpa_s == Approx(15.0));
  }
  SECTION("passing 81 m off: no last-moment situation") {
    TestWorld w(own, {ship("other", 300, 81, kPi, 10.0)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("CPA within k / omega_max = 20 s (own CPA point within 2 turning radii = 200 m)") {
    TestWorld near(own, {ship("other", 380, 0, kPi, 10.0)});  // 19 s, own CPA point 190 m ahead
    CHECK(r.start(near.view, near.other()));
    TestWorld far(own, {ship("other", 420, 0, kPi, 10.0)});  // 21 s, 210 m
    CHECK_FALSE(r.start(far.view, far.other()));
  }
  SECTION("a stopped own ship is covered too (time form of eq. 4.19)") {
    TestWorld w(ship("own", 0, 0, 0.0, 0.0), {ship("other", 150, 0, kPi, 10.0)});
    CHECK(r.start(w.view, w.other()));
  }
  SECTION("any vessel types") {
    TestWorld w(own, {ship("other", 300, 0, kPi, 10.0, VesselType::not_under_command)});
    CHECK(r.start(w.view, w.other()));
  }
}

TEST_CASE("Rule 17 end: the range opens", "[rule17]") {
  const Rule17StandOn r;
  Situation s;
  s.rule = "rule17";
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 100, 30, kPi, 10.0)});
  CHECK_FALSE(r.end(w.view, w.other(), s));
  w.view.others[0].position_m = {-20, 30};
  CHECK(r.end(w.view, w.other(), s));
}

TEST_CASE("Rule 17 processing: never to port for a crossing vessel on the port side", "[rule17]") {
  const Rule17StandOn r;
  SECTION("scenario 5.1.11, 15 s before the CPA: case 2, starboard / astern only") {
    const double t = 34.63 - 15.0;
    const Vec2 o = Vec2(100, 300) + heading_vector(-2.0) * (10.0 * t);
    TestWorld w(ship("own", -400 + 10.0 * t, 0, 0.0, 10.0), {ship("other", o.x(), o.y(), -2.0, 10.0)});
    auto s = r.start(w.view, w.other());
    REQUIRE(s);
    BehaviorData d;
    r.process(w.view, w.other(), *s, d);
    CHECK(rule_memory(*s, 0, -1.0) == 2.0);
    REQUIRE_FALSE(d.sources.empty());
    for (double ahead : {0.0, 10.0, 50.0, 100.0}) {
      const Vec2 f = body_force(d.sources, w.view.own, ahead_of(w.view.own, ahead));
      INFO("ahead " << ahead << " force " << f.transpose());
      CHECK(f.y() <= 1e-9);                 // no port component
      CHECK((f.x() < 0.0 || f.y() < 0.0));  // brakes and / or turns to starboard
    }
  }
  SECTION("case 1 geometry that would push to port is replaced by a port-side wall") {
    // A fast craft at bearing 110 deg on own's port side, heading -75 deg
    // (same general direction, crossing to starboard): its track passes just
    // on own's starboard side, so a line on it would push own to port.
    const Vec2 o = heading_vector(deg(110.0)) * 150.0;
    TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", o.x(), o.y(), deg(-75.0), 30.0)});
    Situation s;
    s.rule = "rule17";
    BehaviorData d;
    r.process(w.view, w.other(), s, d);
    CHECK(rule_memory(s, 0, -1.0) == 1.0);
    REQUIRE(d.sources.size() == 1);
    CHECK(d.sources[0].points_m[0].y() == Approx(40.0));  // d_side to port, along the heading
    CHECK(d.sources[0].points_m[1].y() == Approx(40.0));
    const Vec2 f = body_force(d.sources, w.view.own, ahead_of(w.view.own, 10.0));
    CHECK(f.y() < 0.0);
  }
  SECTION("being overtaken too close (same course): case 4, pushed away from the overtaker's track") {
    TestWorld w(ship("own", 0, 0, 0.0, 3.0), {ship("fast", -100, 15, 0.0, 10.0)});
    Situation s;
    BehaviorData d;
    r.process(w.view, w.other(), s, d);
    CHECK(rule_memory(s, 0, -1.0) == 4.0);
    const Vec2 f = body_force(d.sources, w.view.own, w.view.own.position_m);
    CHECK(f.y() < 0.0);  // overtaker to port: away to starboard
  }
  SECTION("head-on stand-on (other not power-driven pair): case 6, starboard") {
    TestWorld w(ship("own", 0, 0, 0.0, 5.0, VesselType::sailing), {ship("other", 200, 10, kPi, 10.0)});
    Situation s;
    BehaviorData d;
    r.process(w.view, w.other(), s, d);
    CHECK(rule_memory(s, 0, -1.0) == 6.0);
    CHECK(body_force(d.sources, w.view.own, ahead_of(w.view.own, 10.0)).y() < 0.0);
  }
}
