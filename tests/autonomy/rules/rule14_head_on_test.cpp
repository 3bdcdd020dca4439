#include "autonomy_process/local_planner/rules/rule14_head_on.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Rule 14 start: the head-on cone", "[rule14]") {
  const Rule14HeadOn r;
  REQUIRE(r.config().phi_threshold_rad == Approx(0.2618));
  const ShipSnapshot own = ship("own", 0, 0, 0.0, 10.0);
  SECTION("reciprocal within the cone (0.25 rad off): head-on, give way") {
    TestWorld w(own, {ship("other", 600, 0, kPi - 0.25, 10.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
    CHECK(s->t_cpa_s == Approx(30.0).margin(0.5));
  }
  SECTION("just outside the cone (0.28 rad off): not head-on") {
    TestWorld w(own, {ship("other", 600, 0, kPi - 0.28, 10.0)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("cone edge on the other side") {
    TestWorld w1(own, {ship("other", 600, 0, -kPi + 0.25, 10.0)});
    CHECK(r.start(w1.view, w1.other()));
    TestWorld w2(own, {ship("other", 600, 0, -kPi + 0.28, 10.0)});
    CHECK_FALSE(r.start(w2.view, w2.other()));
  }
  SECTION("is_head_on is the thesis formula") {
    CHECK(is_head_on(0.0, 3.0, 0.2618));        // scenario 5.1.9: 8.1 deg
    CHECK(is_head_on(0.1, -3.1, 0.2618));
    CHECK_FALSE(is_head_on(0.0, 2.0, 0.2618));  // 5.1.10: crossing
  }
  SECTION("only two power-driven vessels") {
    TestWorld w(own, {ship("other", 600, 0, kPi, 10.0, VesselType::sailing)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("a stopped ship has no course") {
    TestWorld w(own, {ship("other", 600, 0, kPi, 0.0)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("too early: t_cpa 60 s > 2 x (0.52 / 0.1 + 120 / (10 sin 30 deg)) = 58.5 s") {
    TestWorld w(own, {ship("other", 1200, 0, kPi, 10.0)});
    CHECK_FALSE(r.start(w.view, w.other()));
    TestWorld w2(own, {ship("other", 1160, 0, kPi, 10.0)});  // t_cpa 58 s
    CHECK(r.start(w2.view, w2.other()));
  }
  SECTION("no risk: reciprocal courses 300 m apart sideways (d_cpa_max 120 m)") {
    TestWorld w(own, {ship("other", 600, 300, kPi, 10.0)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("diverging: not approaching") {
    TestWorld w(own, {ship("other", -600, 0, kPi, 10.0)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
}

TEST_CASE("Rule 14 processing: a fence on the port side, a keep-out over the other, starboard demanded", "[rule14]") {
  const Rule14HeadOn r;
  // Scenario 5.1.9 (own under way).
  TestWorld w(ship("own", -450, 0, 0.0, 5.0), {ship("other", 200, 0, 3.0, 10.0)});
  auto s = r.start(w.view, w.other());
  REQUIRE(s);
  BehaviorData d;
  r.process(w.view, w.other(), *s, d);
  REQUIRE(d.sources.size() == 2);
  const PotentialSource& line = d.sources[0];
  CHECK(line.kind == SourceKind::line);
  CHECK(line.strength_m == Approx(40.0));  // reaches d_side = 1 size sum
  CHECK(line.points_m[0].x() == Approx(200.0));
  CHECK(line.points_m[1].x() == Approx(-450.0));
  CHECK(line.points_m[1].y() == Approx(40.0));  // d_side to port
  const PotentialSource& keep_out = d.sources[1];
  CHECK(keep_out.kind == SourceKind::movable_line);
  CHECK(keep_out.strength_m == Approx(120.0));  // d_cpa_max, 3 sizes
  CHECK(keep_out.speed_mps == Approx(10.0));
  // On own's track (almost) nothing pushes: less than F_ignore (1 m for
  // 20 m); the size of the alteration is rule 8's.
  CHECK(body_force(d.sources, w.view.own, w.view.own.position_m).norm() < 0.1);
  // To port of the track the fence pushes back to starboard.
  for (double ahead : {0.0, 50.0, 150.0}) {
    const Vec2 p = ahead_of(w.view.own, ahead) + Vec2(0.0, 20.0);
    INFO("ahead " << ahead);
    CHECK(body_force(d.sources, w.view.own, p).y() < 0.0);
  }
  const PassingDemand pd = r.passing_demand(w.view, w.other(), *s);
  CHECK(pd.starboard_only);
  CHECK(pd.mutual);
  CHECK_FALSE(pd.pass_astern);
}

TEST_CASE("Rule 14 line is anchored in the world, not to own's present pose", "[rule14]") {
  const Rule14HeadOn r;
  TestWorld w(ship("own", -450, 0, 0.0, 5.0), {ship("other", 200, 0, 3.0, 10.0)});
  auto s = r.start(w.view, w.other());
  REQUIRE(s);
  // Own has turned 57 deg to starboard and run off to the south-east.
  w.view.own.position_m = {-300, -200};
  w.view.own.heading_rad = -1.0;
  w.view.others[0].position_m = {100, 14};
  BehaviorData d;
  r.process(w.view, w.other(), *s, d);
  REQUIRE(d.sources.size() == 2);
  CHECK(d.sources[0].points_m[1].x() == Approx(-450.0));
  CHECK(d.sources[0].points_m[1].y() == Approx(40.0));
  // Out of both ranges: nothing holds own off its way back.
  CHECK(field_force(d.sources, w.view.own.position_m, 0.0).norm() == Approx(0.0).margin(1e-9));
}

TEST_CASE("Rule 14 end after passing", "[rule14]") {
  const Rule14HeadOn r;
  Situation s;
  s.rule = "rule14";
  s.role = Role::give_way;
  SECTION("still approaching: continues") {
    TestWorld w(ship("own", -100, -60, 0.0, 10.0), {ship("other", 100, 0, kPi, 10.0)});
    w.goal(500, 0);
    CHECK_FALSE(r.end(w.view, w.other(), s));
  }
  SECTION("left behind by d_ofs along heading and towards the goal") {
    TestWorld w(ship("own", 100, -60, 0.0, 10.0), {ship("other", 0, 0, kPi, 10.0)});
    w.goal(500, 0);
    CHECK(r.end(w.view, w.other(), s));
  }
}

TEST_CASE("Situation helpers: intended course, stand-on line at a goal, sea room of a channel", "[rules]") {
  SECTION("intended course: towards the next target, not the heading of a turn") {
    TestWorld w(ship("own", 0, 0, 0.5 * kPi, 2.0));
    w.goal(500, 0);
    CHECK(intended_course(w.view) == Approx(0.0));
    w.goal(10, 0);  // within a ship length: the heading
    CHECK(intended_course(w.view) == Approx(0.5 * kPi));
  }
  SECTION("the stand-on line ends at a goal where own stops") {
    const ShipSnapshot own = ship("own", 0, 0, 0.0, 10.0);
    const ShipSnapshot other = ship("other", 300, 300, -2.0, 10.0);
    const SituationConfig cfg;
    const PotentialSource free = stand_on_line("rule15", own, other, 0.0, cfg);
    CHECK(free.points_m[1].x() == Approx(600.0));  // 60 s at 10 m/s
    const PotentialSource capped = stand_on_line("rule15", own, other, 0.0, cfg, Vec2(300, 20));
    CHECK(capped.points_m[1].x() == Approx(300.0));
    const PotentialSource at_goal = stand_on_line("rule15", own, other, 0.0, cfg, Vec2(-5, 0));
    CHECK((at_goal.points_m[1] - at_goal.points_m[0]).norm() == Approx(0.0));
  }
  SECTION("sea room: 0.4 x the width of a narrow channel of the route holding a ship") {
    // Open water, a channel 100 m wide and 1 km long, open water.
    const NavMesh mesh({{{-1500, -500}, {-500, -500}, {-500, -50}, {-500, 50}, {-500, 500}, {-1500, 500}},
                        {{-500, -50}, {500, -50}, {500, 50}, {-500, 50}},
                        {{500, -500}, {1500, -500}, {1500, 500}, {500, 500}, {500, 50}, {500, -50}}});
    const Route r = mesh.plan({-1000, 0}, {1000, 0});
    REQUIRE(r.valid);
    REQUIRE(r.polygons.size() == 3);
    TestWorld w(ship("own", -1000, 0, 0.0, 10.0), {ship("inbound", 0, 20, kPi, 5.0), ship("far", -1000, 300, 0.0, 5.0)});
    w.view.navmesh = &mesh;
    w.view.route = &r;
    w.goal(1000, 0);
    const SituationConfig cfg;
    CHECK(cfg.sea_room_m(w.view, w.other(0)) == Approx(40.0));
    CHECK(std::isinf(cfg.sea_room_m(w.view, w.other(1))));  // both in open water
    CHECK(cfg.d_cpa_max_m(w.view, w.other(0)) == Approx(40.0));  // min(120, 40)
    CHECK(cfg.d_cpa_max_m(w.view, w.other(1)) == Approx(120.0));
  }
}
