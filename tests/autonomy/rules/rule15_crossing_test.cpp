#include "autonomy_process/local_planner/rules/rule15_crossing.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Rule 15 start and roles", "[rule15]") {
  const Rule15Crossing r;
  SECTION("scenario 5.1.10: other on the starboard side -> give way, pass astern") {
    TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 100, -300, 2.0, 10.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
    CHECK(rule15_passes_astern(*s));
    // Side anchor: own position + 40 m to port at the start, and its heading.
    CHECK(side_anchor(*s, w.view.own, w.other(), r.config().situation).y() == Approx(40.0));
    CHECK(start_heading(*s, w.view.own) == 0.0);
    CHECK(s->t_cpa_s == Approx(34.63).margin(0.01));
  }
  SECTION("scenario 5.1.11: other on the port side, own on its starboard -> stand on") {
    TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 100, 300, -2.0, 10.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::stand_on);
  }
  SECTION("head-on cone edge: 0.25 rad off reciprocal is rule 14's, 0.28 rad is crossing") {
    TestWorld w1(ship("own", 0, 0, 0.0, 10.0), {ship("other", 600, 0, kPi - 0.25, 10.0)});
    CHECK_FALSE(r.start(w1.view, w1.other()));
    TestWorld w2(ship("own", 0, 0, 0.0, 10.0), {ship("other", 600, 0, kPi - 0.28, 10.0)});
    const auto s = r.start(w2.view, w2.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);  // dead ahead counts as starboard
  }
  SECTION("neither has the other to starboard: give way without a side (doubt)") {
    TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 300, 50, deg(150.0), 5.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
    REQUIRE(rule_state<Rule15State>(*s));
    CHECK_FALSE(rule_state<Rule15State>(*s)->pass_astern);
  }
  SECTION("a stopped ship on the port side: own gives way") {
    TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 0, 20, -2.5, 0.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
  }
  SECTION("only power-driven pairs") {
    TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 100, -300, 2.0, 10.0, VesselType::fishing)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("the other in own's astern sector is not a crossing") {
    const CrossingGeometry g = crossing_geometry(ship("own", 0, 0, 0.0, 10.0), ship("other", -100, -200, 1.0, 12.0),
                                                 0.2618, deg(22.5));
    CHECK_FALSE(g.crossing);
  }
}

TEST_CASE("Rule 15 give-way processing fences off the water ahead of the other", "[rule15]") {
  const Rule15Crossing r;
  TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 100, -300, 2.0, 10.0)});
  SECTION("helper point: other's heading line meets the line 40 m to port") {
    const auto x = crossing_helper_point(w.view.own, w.other(), Vec2(-400, 40), 0.0);
    REQUIRE(x);
    CHECK(x->y() == Approx(40.0));
    CHECK(x->x() == Approx(100.0 + std::cos(2.0) * 340.0 / std::sin(2.0)));  // -55.6
  }
  auto s = r.start(w.view, w.other());
  REQUIRE(s);
  BehaviorData d;
  r.process(w.view, w.other(), *s, d);
  REQUIRE(d.sources.size() == 2);
  const Vec2 h_other = heading_vector(2.0);
  // The port-side fence reaches d_side (40 m): nothing at own's position.
  CHECK(d.sources[0].strength_m == Approx(40.0));
  CHECK(d.sources[1].strength_m == Approx(120.0));
  CHECK(body_force({d.sources[0]}, w.view.own, w.view.own.position_m).norm() == Approx(0.0).margin(1e-9));
  SECTION("to port of own's track the fence pushes to starboard") {
    const Vec2 p = ahead_of(w.view.own, 100.0) + Vec2(0.0, 25.0);
    CHECK(body_force({d.sources[0]}, w.view.own, p).y() < 0.0);
  }
  SECTION("near the other's track ahead of it the force keeps own off its bow") {
    // A point on the other's track 100 m ahead of it: pushed to the side own
    // came from (left of the track, where own is), not across it.
    const Vec2 p = w.other().position_m + h_other * 100.0 + Vec2(-5.0, -2.0);
    const Vec2 f = field_force(d.sources, p, 0.0);
    CHECK(cross(h_other, f) > 0.0);
  }
  SECTION("demand: starboard only, pass astern") {
    const PassingDemand pd = r.passing_demand(w.view, w.other(), *s);
    CHECK(pd.starboard_only);
    CHECK(pd.pass_astern);
    CHECK_FALSE(pd.mutual);
  }
}

TEST_CASE("Rule 15 give way to a faster ship from abaft the starboard beam: turn away, to port", "[rule15]") {
  // The other 15 deg abaft the starboard beam, 1.5 x own's speed, on a
  // course 30 deg to port of own's: she comes up from the quarter and
  // crosses ahead. A starboard turn heads towards her.
  const Rule15Crossing r;
  const double b = -deg(105.0);
  const Vec2 p = Vec2(std::cos(b), std::sin(b)) * 400.0;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", p.x(), p.y(), deg(30.0), 15.0)});
  auto s = r.start(w.view, w.other());
  REQUIRE(s);
  CHECK(s->role == Role::give_way);
  const PassingDemand pd = r.passing_demand(w.view, w.other(), *s);
  CHECK(pd.port_only);
  CHECK_FALSE(pd.starboard_only);
  CHECK(pd.pass_astern);
  BehaviorData d;
  r.process(w.view, w.other(), *s, d);
  // No port-offset fence: nothing pushes own to starboard ahead of it.
  for (const PotentialSource& src : d.sources)
    CHECK((src.kind != SourceKind::line || src.points_m[0] == w.other().position_m));
  SECTION("forward of the beam by more than 10 deg: starboard only, as before") {
    const double b2 = -deg(45.0);  // crossing at 90 deg, equal speed
    const Vec2 p2 = Vec2(std::cos(b2), std::sin(b2)) * 400.0;
    TestWorld w2(ship("own", 0, 0, 0.0, 10.0), {ship("other", p2.x(), p2.y(), deg(90.0), 10.0)});
    const auto s2 = r.start(w2.view, w2.other());
    REQUIRE(s2);
    const PassingDemand pd2 = r.passing_demand(w2.view, w2.other(), *s2);
    CHECK(pd2.starboard_only);
    CHECK_FALSE(pd2.port_only);
  }
}

TEST_CASE("Rule 15 stand-on processing keeps the course", "[rule15]") {
  const Rule15Crossing r;
  TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 100, 300, -2.0, 10.0)});
  auto s = r.start(w.view, w.other());
  REQUIRE(s);
  BehaviorData d;
  r.process(w.view, w.other(), *s, d);
  REQUIRE(d.sources.size() == 1);
  CHECK(d.sources[0].kind == SourceKind::directed_line);
  CHECK(d.sources[0].strength_m == Approx(-80.0));
  CHECK((d.sources[0].points_m[1] - d.sources[0].points_m[0]).norm() == Approx(600.0));  // 60 s at 10 m/s
  const Vec2 f = body_force(d.sources, w.view.own, w.view.own.position_m);
  CHECK(f.x() == Approx(80.0));
  CHECK(f.y() == Approx(0.0).margin(1e-9));
  SECTION("keeps the course of the start, also after own has turned away") {
    w.view.own.heading_rad = -1.2;
    BehaviorData d2;
    r.process(w.view, w.other(), *s, d2);
    REQUIRE(d2.sources.size() == 1);
    const Vec2 dir = d2.sources[0].points_m[1] - d2.sources[0].points_m[0];
    CHECK(dir.y() == Approx(0.0).margin(1e-9));
    CHECK(dir.x() > 0.0);
  }
}

TEST_CASE("Rule 15 end: past and clear must not cross ahead", "[rule15]") {
  const Rule15Crossing r;
  Situation s;
  s.rule = "rule15";
  s.role = Role::give_way;
  set_rule_state(s, Rule15State{true});
  // Own heads south, away from the other, which heads north: the range
  // opens (CPA in the past), 632 m apart (> 1.2 x 120 m).
  TestWorld w(ship("own", -600, -200, -0.5 * kPi, 10.0), {ship("other", 0, 0, 0.5 * kPi, 5.0)});
  // Turning on the spot: the course to the goal counts from here (past and
  // clear predicts the turn at omega_max; a 160 deg turn at the default
  // 0.1 rad/s carries own 200 m east first, which is not what this tests).
  w.own_class.omega_max_radps = 100.0;
  REQUIRE_FALSE(is_approaching(w.view.own, w.other()));
  SECTION("goal course would cross the other's track ahead of it: not ended") {
    // Towards (600, 3000) at 10 m/s own passes 341 m from the other (clear),
    // its CPA south-west of it, but crosses x = 0 after 171 s at y = 1400,
    // when the other is at y = 855: ahead of it.
    w.goal(600, 3000);
    CHECK_FALSE(r.end(w.view, w.other(), s));
    Situation generic = s;
    set_rule_state(generic, Rule15State{false});
    CHECK(r.end(w.view, w.other(), generic));  // no side prescribed: may end
  }
  SECTION("goal course passes astern of the other: ended") {
    w.goal(600, -1400);
    CHECK(r.end(w.view, w.other(), s));
  }
  SECTION("still approaching: never before the closest point") {
    TestWorld w2(ship("own", -600, 200, 0.0, 10.0), {ship("other", 0, -600, 0.5 * kPi, 5.0)});
    w2.goal(600, -1400);
    REQUIRE(is_approaching(w2.view.own, w2.other()));
    CHECK_FALSE(r.end(w2.view, w2.other(), s));
  }
}
