#include "autonomy_process/local_planner/rules/rule17_stand_on.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

namespace {
// The alg. 7 case the last process() used (-1: no rule-17 state).
int alg7_case(const Situation& s) {
  const Rule17State* st = rule_state<Rule17State>(s);
  return st ? st->alg7_case : -1;
}
}  // namespace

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

TEST_CASE("Rule 17 end: the range opens (alg. 7 lines), past and clear (one manoeuvre)", "[rule17]") {
  Situation s;
  s.rule = "rule17";
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 100, 30, kPi, 10.0)});
  SECTION("thesis: ends once the range opens") {
    Rule17Config c;
    c.manoeuvre = false;
    const Rule17StandOn r(c);
    CHECK_FALSE(r.end(w.view, w.other(), s));
    w.view.others[0].position_m = {-20, 30};
    CHECK(r.end(w.view, w.other(), s));
  }
  SECTION("one manoeuvre (17(a)(ii)): not while the other is still close (it would start again at once)") {
    const Rule17StandOn r;
    set_rule_state(s, Rule17State{Rule17State::Start::not_acting});
    CHECK_FALSE(r.end(w.view, w.other(), s));
    w.view.others[0].position_m = {-20, 30};
    CHECK_FALSE(r.end(w.view, w.other(), s));  // opening, but 30 m abeam: not past and clear
    w.view.others[0].position_m = {-400, 30};
    CHECK(r.end(w.view, w.other(), s));
  }
  SECTION("a faster ship closing from astern: own is ahead of her, but nothing has passed") {
    // 15 m/s from 300 m astern on own's track line (own 10 m/s): own is
    // "ahead by d_ofs" all the way to the CPA; the range still closes.
    TestWorld astern(ship("own", 0, 0, 0.0, 10.0), {ship("other", -300, -10, 0.0, 15.0)});
    Rule17Config c;
    c.manoeuvre = false;
    CHECK_FALSE(Rule17StandOn(c).end(astern.view, astern.other(), s));
    set_rule_state(s, Rule17State{Rule17State::Start::not_acting});
    CHECK_FALSE(Rule17StandOn().end(astern.view, astern.other(), s));
    // 17(b) starts 20 s (k / omega_max) before the CPA and is not ended at once.
    TestWorld close(ship("own", 0, 0, 0.0, 10.0), {ship("other", -90, -10, 0.0, 15.0)});
    const auto s17 = Rule17StandOn().start(close.view, close.other());
    REQUIRE(s17);
    CHECK_FALSE(Rule17StandOn().end(close.view, close.other(), *s17));
  }
}

TEST_CASE("Rule 17 end: a 17(a)(ii) turn away from a faster ship astern is not 'left behind'", "[rule17]") {
  // Own (10 m/s) has turned 30 deg away from a ship coming up from astern
  // at 15 m/s on own's old track; she is 164 m off on the quarter, own
  // ahead of her by more than d_ofs, and the range has stopped closing.
  const ShipSnapshot own = ship("own", 0, 0, 30.0 * kPi / 180.0, 10.0);
  const ShipSnapshot other = ship("other", -100, -130, 0.0, 15.0);
  Situation s;
  s.rule = "rule17";
  set_rule_state(s, Rule17State{Rule17State::Start::not_acting});
  REQUIRE_FALSE(is_approaching(own, other));
  SECTION("back on the course to its goal (east) the range would close again: the action goes on") {
    TestWorld w(own, {other});
    w.goal(3000, 0);
    CHECK(Rule17StandOn::closes_on_passage(w.view, w.other()));
    CHECK_FALSE(Rule17StandOn().end(w.view, w.other(), s));
  }
  SECTION("its goal along the present heading: she is left behind, the action ends") {
    TestWorld w(own, {other});
    w.goal(2598, 1500);
    CHECK_FALSE(Rule17StandOn::closes_on_passage(w.view, w.other()));
    CHECK(Rule17StandOn().end(w.view, w.other(), s));
  }
}

TEST_CASE("Rule 17(a)(ii): the give-way ship is not acting", "[rule17]") {
  // 150 m ships at 10 kn, omega 0.01 rad/s; the other crosses from port on a
  // collision course. d_cpa_max = 1 NM (deep-sea floor): her act time is
  // 30 deg / 0.01 + 1852 / (5.14 sin 30 deg) = 52 + 721 = 773 s; the wait
  // is 3 x 52 = 157 s.
  const double v = 5.14;
  auto world_at = [&](TestWorld& w, double t_cpa) {
    w.view.own.position_m = {-v * t_cpa, 0.0};
    w.view.others[0].position_m = {0.0, v * t_cpa};
  };
  TestWorld w(ship("own", 0, 0, 0.0, v, VesselType::power_driven, 150, 25),
              {ship("other", 0, 0, -0.5 * kPi, v, VesselType::power_driven, 150, 25)});
  w.own_class.omega_max_radps = 0.01;
  w.own_class.v_max_mps = v;
  w.goal(9000, 0);
  const Rule17StandOn r;
  CHECK(r.not_acting_wait_s(w.view) == Approx(3.0 * 0.5236 / 0.01));
  CHECK(r.not_acting_tcpa_s(w.view, w.other()) == Approx(52.36 + 1852.0 / (v * 0.5)).margin(1.0));
  Situation stand_on;
  stand_on.rule = "rule15";
  stand_on.role = Role::stand_on;
  stand_on.start_t_s = 0.0;
  std::string why;
  SECTION("too early: she still has the time to act alone") {
    world_at(w, 1000.0);
    w.view.t_s = 500.0;
    CHECK_FALSE(r.start_not_acting(w.view, w.other(), stand_on, -0.5 * kPi, v, &why));
  }
  SECTION("she had her chance and is still on course: act") {
    world_at(w, 700.0);
    w.view.t_s = 500.0;
    const auto s = r.start_not_acting(w.view, w.other(), stand_on, -0.5 * kPi, v, &why);
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
    REQUIRE(rule_state<Rule17State>(*s));
    CHECK(rule_state<Rule17State>(*s)->start == Rule17State::Start::not_acting);
    CHECK(why.find("17(a)(ii)") != std::string::npos);
  }
  SECTION("the situation only just began: wait and watch her") {
    world_at(w, 700.0);
    w.view.t_s = 100.0;
    CHECK_FALSE(r.start_not_acting(w.view, w.other(), stand_on, -0.5 * kPi, v, &why));
  }
  SECTION("she altered course: she is acting") {
    world_at(w, 700.0);
    w.view.t_s = 500.0;
    CHECK_FALSE(r.start_not_acting(w.view, w.other(), stand_on, -0.5 * kPi + deg(20.0), v, &why));
  }
  SECTION("only for a stand-on encounter") {
    world_at(w, 700.0);
    w.view.t_s = 500.0;
    stand_on.role = Role::give_way;
    CHECK_FALSE(r.start_not_acting(w.view, w.other(), stand_on, -0.5 * kPi, v, &why));
  }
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
    CHECK(alg7_case(*s) == 2);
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
    CHECK(alg7_case(s) == 1);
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
    CHECK(alg7_case(s) == 4);
    const Vec2 f = body_force(d.sources, w.view.own, w.view.own.position_m);
    CHECK(f.y() < 0.0);  // overtaker to port: away to starboard
  }
  SECTION("head-on stand-on (other not power-driven pair): case 6, starboard") {
    TestWorld w(ship("own", 0, 0, 0.0, 5.0, VesselType::sailing), {ship("other", 200, 10, kPi, 10.0)});
    Situation s;
    BehaviorData d;
    r.process(w.view, w.other(), s, d);
    CHECK(alg7_case(s) == 6);
    CHECK(body_force(d.sources, w.view.own, ahead_of(w.view.own, 10.0)).y() < 0.0);
  }
}

TEST_CASE("Rule 17 end: not while the way back to the target closes on her again", "[rule17]") {
  // The sweep's stand-on case (40 m craft, 10 m/s, omega 0.1 rad/s): own
  // turned 45 deg to starboard for a give-way ship from port that did not
  // act; the CPA achieved was 371 m and the range has just begun to open.
  // She heads south at 5.8 m/s, on own's port quarter; the goal lies to the
  // north-east. Turning back now (50 deg to port) closes on her to ~290 m:
  // the closest approach would come after a turn to port towards a ship on
  // the port side (rule 17(c)).
  Situation s;
  s.rule = "rule17";
  set_rule_state(s, Rule17State{Rule17State::Start::not_acting});
  const ShipSnapshot own = ship("own", 1072.23, -497.71, deg(-46.34), 10.0, VesselType::power_driven, 40.0, 10.0);
  const ShipSnapshot her = ship("t1", 1095.30, -123.39, -0.5 * kPi, 5.7735, VesselType::power_driven, 40.0, 10.0);
  const auto at = [&](double hold_s) {
    ShipSnapshot o = own;
    ShipSnapshot h = her;
    o.position_m += o.velocity_mps() * hold_s;
    h.position_m += h.velocity_mps() * hold_s;
    return std::pair{o, h};
  };
  const Rule17StandOn r;
  const auto end_after = [&](double hold_s, double achieved_m) {
    const auto [o, h] = at(hold_s);
    TestWorld w(o, {h});
    w.own_class.omega_max_radps = 0.1;
    w.own_class.v_max_mps = 10.0;
    w.goal(2208, 0);
    Situation t = s;
    t.min_range_m = achieved_m;
    REQUIRE_FALSE(is_approaching(w.view.own, w.other()));
    const double d_pass = r.config().situation.d_pass_m(w.view, w.other());
    REQUIRE(d_pass == Approx(288.0));
    // Not the far fallback: she is within 3 d_pass throughout.
    REQUIRE((h.position_m - o.position_m).norm() < r.config().situation.end_return_far_ratio * d_pass);
    return r.end(w.view, w.other(), t);
  };
  SECTION("the way back would close on her below the CPA achieved: own keeps its avoiding course") {
    CHECK_FALSE(end_after(0.0, 371.0));
    CHECK_FALSE(end_after(20.0, 371.0));
  }
  SECTION("held on, the way back no longer comes closer than the CPA achieved: the situation ends") {
    CHECK(end_after(45.0, 371.0));  // range 526 m, the way back ~480 m
  }
  SECTION("without a history only d_pass counts (a hand-made situation ends earlier)") {
    CHECK(end_after(15.0, std::numeric_limits<double>::infinity()));
    CHECK_FALSE(end_after(15.0, 371.0));
  }
}
