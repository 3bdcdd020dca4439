#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace helmsman;
using namespace helmsman::test;

namespace {
// Own ship 300 m from the other (at the origin, heading east at 3 m/s), at
// `bearing` from the other's heading, steering straight at it at 10 m/s.
ShipSnapshot own_at_bearing(double bearing_rad) {
  const Vec2 p = heading_vector(bearing_rad) * 300.0;
  return ship("own", p.x(), p.y(), std::atan2(-p.y(), -p.x()), 10.0);
}

// A 250 m deep-sea ship (7.5 m/s east, omega 0.00857 rad/s) at own_m
// overtaking `her`, dt_s on with both ships holding course and speed; the
// goal at goal_m (moved with own when goal_moves).
std::unique_ptr<TestWorld> deep_sea_overtaking(Vec2 own_m, const ShipSnapshot& her, double dt_s, Vec2 goal_m,
                                               bool goal_moves = false) {
  auto w = std::make_unique<TestWorld>(
      ship("own", own_m.x() + 7.5 * dt_s, own_m.y(), 0.0, 7.5, VesselType::power_driven, 250.0, 40.0),
      std::vector<ShipSnapshot>{her});
  w->view.others[0].position_m += her.velocity_mps() * dt_s;
  w->own_class.omega_max_radps = 0.00857143;
  w->own_class.a_max_mps2 = 0.008;
  w->own_class.v_max_mps = 7.5;
  w->goal(goal_m.x() + (goal_moves ? 7.5 * dt_s : 0.0), goal_m.y());
  return w;
}

Situation overtaking_situation(double min_range_m) {
  Situation s;
  s.rule = "rule13";
  s.role = Role::give_way;
  s.min_range_m = min_range_m;
  return s;
}
}  // namespace

TEST_CASE("Rule 13 start: 22.5 deg abaft the beam", "[rule13]") {
  const Rule13Overtaking r;
  const ShipSnapshot slow = ship("slow", 0, 0, 0.0, 3.0);
  SECTION("112.6 deg: just inside, own overtakes and gives way") {
    TestWorld w(own_at_bearing(deg(112.6)), {slow});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->rule == "rule13");
    CHECK(s->role == Role::give_way);
    CHECK(s->other_ship == "slow");
  }
  SECTION("112.4 deg: just outside, not overtaking") {
    TestWorld w(own_at_bearing(deg(112.4)), {slow});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("247.4 deg (-112.6): just inside on the other side") {
    TestWorld w(own_at_bearing(deg(-112.6)), {slow});
    REQUIRE(r.start(w.view, w.other()));
  }
  SECTION("247.6 deg (-112.4): just outside") {
    TestWorld w(own_at_bearing(deg(-112.4)), {slow});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("own slower than the other: no overtaking (thesis: v_own > v_other)") {
    ShipSnapshot own = own_at_bearing(deg(180.0));
    own.speed_mps = 2.0;
    TestWorld w(own, {slow});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("any vessel types: a power-driven ship overtaking a sailing vessel") {
    ShipSnapshot sail = slow;
    sail.type = VesselType::sailing;
    TestWorld w(own_at_bearing(deg(170.0)), {sail});
    REQUIRE(r.start(w.view, w.other()));
  }
  SECTION("scenario 5.1.8 once own runs faster than the other") {
    // t_cpa 60 s < 2 x (0.52 / 0.1 + 120 / (8 sin 30 deg)) = 70.5 s.
    TestWorld w(ship("own", -400, 0, 0.0, 8.0), {ship("other", -100, 25, 0.1, 3.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
  }
}

TEST_CASE("Rule 13 start: own ship being overtaken stands on", "[rule13]") {
  const Rule13Overtaking r;
  TestWorld w(ship("own", 0, 0, 0.0, 3.0), {ship("fast", -300, 20, 0.0, 10.0)});
  const auto s = r.start(w.view, w.other());
  REQUIRE(s);
  CHECK(s->role == Role::stand_on);
  CHECK(s->d_cpa_m == Approx(20.0));
  SECTION("stand-on processing keeps the course: force along own heading") {
    BehaviorData d;
    Situation sit = *s;
    r.process(w.view, w.other(), sit, d);
    REQUIRE(d.sources.size() == 1);
    CHECK(d.sources[0].kind == SourceKind::directed_line);
    const Vec2 f = body_force(d.sources, w.view.own, w.view.own.position_m);
    CHECK(f.x() > 0.0);
    CHECK(f.y() == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("Rule 13 end conditions", "[rule13]") {
  const Rule13Overtaking r;
  Situation give_way;
  give_way.rule = "rule13";
  give_way.role = Role::give_way;
  const ShipSnapshot slow = ship("slow", 0, 0, 0.0, 3.0);
  SECTION("alongside: not ended") {
    TestWorld w(ship("own", -20, 30, 0.0, 10.0), {slow});
    w.goal(1000, 0);
    CHECK_FALSE(r.end(w.view, w.other(), give_way));
  }
  SECTION("own has left the other behind by d_ofs (40 m) along heading and target") {
    TestWorld w(ship("own", 100, 30, 0.0, 10.0), {slow});
    w.goal(1000, 0);
    CHECK(r.end(w.view, w.other(), give_way));
  }
  SECTION("own became slower and lies d_ofs behind: gave up") {
    TestWorld w(ship("own", -50, 0, 0.0, 2.0), {slow});
    w.goal(1000, 0);
    CHECK(r.end(w.view, w.other(), give_way));
    w.view.own.speed_mps = 4.0;
    CHECK_FALSE(r.end(w.view, w.other(), give_way));
  }
  SECTION("own a hair slower but still closing on a converging course: not given up") {
    // Held at her speed by the give-way field, own's speed crosses hers by
    // a fraction of a mm/s either way; ending on that alone restarted the
    // situation every cycle (deep sea: 114 times in 2000 s).
    TestWorld w(ship("own", -500, -100, 0.3, 2.999), {slow});
    w.goal(1000, 0);
    CHECK_FALSE(r.end(w.view, w.other(), give_way));
    w.view.own.heading_rad = 0.0;  // the same course: the range opens, she draws away
    CHECK(r.end(w.view, w.other(), give_way));
  }
  SECTION("past and clear: d_ofs ahead of the other's bow and beyond d_cpa_max (120 m)") {
    TestWorld w(ship("own", 100, -170, 0.7, 10.0), {slow});
    w.goal(400, 0);  // beside the other's track: fig. 4.24 alone would not end it
    CHECK(r.end(w.view, w.other(), give_way));
    w.view.own.position_m = {100, -60};  // 117 m: past, not yet clear
    CHECK_FALSE(r.end(w.view, w.other(), give_way));
  }
  SECTION("being overtaken: ends once the overtaker is d_ofs ahead and drawing away") {
    Situation stand_on = give_way;
    stand_on.role = Role::stand_on;
    TestWorld w(ship("own", 0, 0, 0.0, 3.0), {ship("fast", 50, 20, 0.0, 10.0)});
    w.goal(1000, 0);
    CHECK(r.end(w.view, w.other(), stand_on));
    w.view.others[0].position_m = {-10, 20};
    CHECK_FALSE(r.end(w.view, w.other(), stand_on));
    // Own is ahead of the overtaker from the start: fig. 4.24's "left
    // behind" (300 m ahead along own heading and towards the goal) must not
    // end it (it started and ended every other cycle).
    w.view.others[0].position_m = {-300, 20};
    CHECK_FALSE(r.end(w.view, w.other(), stand_on));
  }
}

TEST_CASE("Rule 13 end: finally past and clear only once the way back passes her at d_pass", "[rule13]") {
  // deep_sea-b015-c330-k0.5-fishing (250 m ship, 7.5 m/s, omega 0.00857
  // rad/s; d_cpa_max 1852 m, d_pass 2222 m): own overtook t1 (fishing, 2.75
  // m/s, heading -30 deg) on a 30 deg leg to starboard and is back on its
  // base course (east), ~2.4 km off her, ~1.1 km ahead of her bow and still
  // closing. The goal lies beyond her track, 18 deg to port. Rule 13 ended
  // at 2176.2 s (at(0)), the way back predicted at the start threshold
  // itself (1852 m); own turned to port, the straight CPA came out at 1851
  // m, rule 18 started with her 57 s later and own turned out and back
  // again (three reversals). 10 s on (at(10)) the way back is predicted at
  // 1868 m: still well inside d_pass, so 13(d) she is not finally past and
  // clear yet.
  const Rule13Overtaking r;
  const Situation s = overtaking_situation(2427.0);
  const ShipSnapshot her0 = ship("t1", 15804.9, -179.7, -kPi / 6.0, 2.74519, VesselType::fishing, 70.0, 14.0);
  // The state dt_s after 2176.2 s, both ships holding course and speed.
  const auto at = [&](double dt_s) { return deep_sea_overtaking({15646.1, -2601.5}, her0, dt_s, {23606.0, 0.0}); };
  const SituationConfig& sc = r.config().situation;
  {
    const auto w = at(10.0);
    REQUIRE(sc.d_cpa_max_m(w->view, w->other()) == Approx(1852.0));
    REQUIRE(is_approaching(w->view.own, w->other()));
    const double back_m = closest_on_turn_to_m(w->view, *reaim_velocity(w->view, sc), w->other());
    CHECK(back_m > sc.d_cpa_max_m(w->view, w->other()));  // the old test's limit: it ended here
    CHECK(back_m < sc.d_pass_m(w->view, w->other()));
    CHECK_FALSE(r.end(w->view, w->other(), s));
  }
  {
    // 250 s on along the base course: past her CPA (at ~147 s), the range
    // opening and the way back passing her beyond d_pass: finally past and
    // clear (the fixed run ended it at 2374 s, 198 s on).
    const auto w = at(250.0);
    REQUIRE_FALSE(is_approaching(w->view.own, w->other()));
    const double back_m = closest_on_turn_to_m(w->view, *reaim_velocity(w->view, sc), w->other());
    CHECK(back_m > sc.d_pass_m(w->view, w->other()));
    CHECK(r.end(w->view, w->other(), s));
  }
}

TEST_CASE("Rule 13 end: left behind only once the way back passes her at d_pass", "[rule13]") {
  // A 250 m ship (7.5 m/s, omega 0.00857 rad/s; d_cpa_max 1852 m, d_pass
  // 2222 m) overtaking a fishing vessel (4.5 m/s, heading 30 deg to
  // starboard of own's, converging on own's track), 400 m ahead of her and
  // 2.2 km to starboard, the goal 2 km ahead. Own has left her behind by
  // fig. 4.24 (d_ofs 320 m ahead along its heading and its goal direction),
  // the range still closes, and the way back passes her at 2078 m: clear of
  // the start threshold, not of d_pass. Before, common_end's left_behind_end
  // ended the situation here (13(d)'s own test did not).
  const Rule13Overtaking r;
  const Situation s = overtaking_situation(2236.0);
  const ShipSnapshot her0 = ship("t1", 0, 0, -deg(30.0), 4.5, VesselType::fishing, 70.0, 14.0);
  const auto at = [&](double dt_s) {
    return deep_sea_overtaking({400.0, -2200.0}, her0, dt_s, {2400.0, -2200.0}, true);
  };
  const SituationConfig& sc = r.config().situation;
  {
    const auto w = at(0.0);
    REQUIRE(left_behind(w->view, w->other(), sc.d_ofs_m(w->view.own, w->other())));
    REQUIRE(is_approaching(w->view.own, w->other()));
    const double back_m = closest_on_turn_to_m(w->view, *reaim_velocity(w->view, sc), w->other());
    CHECK(back_m > sc.d_cpa_max_m(w->view, w->other()));  // the old limit: it ended here
    CHECK(back_m < sc.d_pass_m(w->view, w->other()));
    CHECK_FALSE(r.end(w->view, w->other(), s));
  }
  {
    // Later on the base course, the way back passing her beyond d_pass:
    // left behind and clear.
    const auto w = at(400.0);
    const double back_m = closest_on_turn_to_m(w->view, *reaim_velocity(w->view, sc), w->other());
    INFO("way back " << back_m << " m");
    CHECK(back_m > sc.d_pass_m(w->view, w->other()));
    CHECK(r.end(w->view, w->other(), s));
  }
}
