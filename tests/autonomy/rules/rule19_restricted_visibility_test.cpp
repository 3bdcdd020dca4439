#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"
#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/situation_tracker.h"
#include "autonomy/closed_loop.h"
#include "autonomy_process/local_planner/combiners/potential_field_combiner.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace helmsman;
using namespace helmsman::test;

namespace {

// Another ship at `range_m` on relative bearing `bearing_rad` (> 0 port) of
// own at the origin heading east, on `heading_rad` at `speed_mps`.
ShipSnapshot at_bearing(double bearing_rad, double range_m, double heading_rad, double speed_mps) {
  return ship("bravo", range_m * std::cos(bearing_rad), range_m * std::sin(bearing_rad), heading_rad, speed_mps);
}

// A rule-19 situation with "bravo" (give way), without history.
Situation give_way_situation() {
  Situation s;
  s.rule = "rule19";
  s.other_ship = "bravo";
  s.role = Role::give_way;
  return s;
}

// Both ships moved on along their headings by dt.
void advance(TestWorld& w, double dt_s) {
  w.view.t_s += dt_s;
  w.view.own.position_m += w.view.own.velocity_mps() * dt_s;
  for (ShipSnapshot& o : w.view.others) o.position_m += o.velocity_mps() * dt_s;
}

}  // namespace

TEST_CASE("Rule 19: which pairs are in sight", "[rule19]") {
  const Rule19Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 5.0), {ship("bravo", 5000, 0, kPi, 5.0)});
  SECTION("clear weather: within the 6 NM of a masthead light") {
    CHECK(in_sight(w.view, w.other(), cfg, false));
    w.view.others[0].position_m = {12000, 0};
    CHECK_FALSE(in_sight(w.view, w.other(), cfg, false));
  }
  SECTION("hysteresis: once in sight, lost only 10 % beyond the visibility distance") {
    w.view.others[0].position_m = {11500, 0};  // 11112 m < 11500 m < 12223 m
    CHECK_FALSE(in_sight(w.view, w.other(), cfg, false));
    CHECK(in_sight(w.view, w.other(), cfg, true));
  }
  SECTION("moderate visibility (r 0.6): the distance shrinks with the sight ratio") {
    w.view.environment.sight_ratio = 0.6;  // 6667 m
    w.view.others[0].position_m = {6000, 0};
    CHECK(in_sight(w.view, w.other(), cfg, false));
    w.view.others[0].position_m = {7000, 0};
    CHECK_FALSE(in_sight(w.view, w.other(), cfg, false));
  }
  SECTION("restricted visibility (r 0.3): not in sight even close by") {
    w.view.environment.sight_ratio = 0.3;
    w.view.others[0].position_m = {100, 0};
    CHECK(cfg.restricted(0.3));
    CHECK_FALSE(in_sight(w.view, w.other(), cfg, true));
  }
}

TEST_CASE("Rule 19(d)(i), (ii): the alterations forbidden by the other's bearing", "[rule19]") {
  const Rule19Config cfg;  // abeam sector 10 deg
  auto turns = [&](double bearing_deg, double heading_rad = kPi, double speed = 5.0) {
    TestWorld w(ship("own", 0, 0, 0.0, 5.0), {at_bearing(deg(bearing_deg), 1000, heading_rad, speed)});
    return rule19_forbidden_turns(w.view, w.other(), cfg);
  };
  SECTION("forward of the beam, either side: no port alteration (i)") {
    for (double b : {30.0, -30.0, 0.0, 75.0, -75.0}) {
      INFO("bearing " << b);
      const Rule19Turns t = turns(b);
      CHECK(t.no_port);
      CHECK_FALSE(t.no_starboard);
    }
  }
  SECTION("abaft the beam: no alteration towards her (ii)") {
    const Rule19Turns stbd = turns(-135.0, 0.0, 8.0);  // overtaking from the starboard quarter
    CHECK(stbd.no_starboard);
    CHECK_FALSE(stbd.no_port);
    const Rule19Turns port = turns(135.0, 0.0, 8.0);
    CHECK(port.no_port);
    CHECK_FALSE(port.no_starboard);
  }
  SECTION("about abeam, not past: forward and abeam at once, so on the starboard side neither way") {
    const Rule19Turns stbd = turns(-95.0, 0.0, 8.0);  // closing from just abaft the starboard beam
    CHECK(stbd.no_port);
    CHECK(stbd.no_starboard);
    const Rule19Turns port = turns(85.0, 0.0, 8.0);
    CHECK(port.no_port);
    CHECK_FALSE(port.no_starboard);
  }
  SECTION("abaft the beam and past (opening, beyond d_cq, the way back clear): own may turn back") {
    // On the port quarter on the reciprocal course, drawing away: 1000 m
    // is beyond d_cq (max(5 x 40 m, 30 s x 10 m/s) = 300 m).
    const Rule19Turns past = turns(135.0, kPi, 5.0);
    CHECK_FALSE(past.no_port);
    CHECK_FALSE(past.no_starboard);
    // The same ship closing (she overtakes own from the quarter): (ii) holds.
    const Rule19Turns closing = turns(135.0, 0.0, 8.0);
    CHECK(closing.no_port);
    // Drawing away but still within close quarters: (ii) holds too.
    TestWorld near(ship("own", 0, 0, 0.0, 5.0), {at_bearing(deg(135.0), 250, kPi, 5.0)});
    REQUIRE(cfg.close_quarters_m(near.view, near.other()) > 250.0);
    CHECK(rule19_forbidden_turns(near.view, near.other(), cfg).no_port);
    // Beyond d_cq (max(200 m, 30 s x 3 m/s)) and drawing away (she follows
    // on own's course, slower), but the course back to a goal to the north
    // would cross close ahead of her: (ii) holds.
    TestWorld back(ship("own", 0, 0, 0.0, 5.0), {at_bearing(deg(135.0), 400, 0.0, 2.0)});
    back.goal(0, 3000);
    CHECK(rule19_forbidden_turns(back.view, back.other(), cfg).no_port);
    back.goal(3000, 0);  // ahead: the way on keeps clear of her
    CHECK_FALSE(rule19_forbidden_turns(back.view, back.other(), cfg).no_port);
  }
  SECTION("just abaft the beam and past: (i)'s abeam sector no longer holds the turn back") {
    // 5 deg abaft the port beam, 1000 m off (d_cq 300 m) on the reciprocal
    // course, drawing away; the goal ahead and to port, the way back to it
    // clear of her. (ii) is lifted, and (i) binds only for a ship truly
    // forward of the beam: the sector, there so that the limits do not swap
    // sides, no longer forbids the port turn.
    TestWorld w(ship("own", 0, 0, 0.0, 5.0), {at_bearing(deg(95.0), 1000, kPi, 5.0)});
    w.goal(3000, 1000);
    REQUIRE(past_close_quarters(w.view, w.other(), cfg));
    const Rule19Turns t = rule19_forbidden_turns(w.view, w.other(), cfg);
    CHECK_FALSE(t.no_port);
    CHECK_FALSE(t.no_starboard);
    // 5 deg forward of the beam, drawing away to the north, past as well:
    // (i) still forbids the port turn.
    TestWorld fwd(ship("own", 0, 0, 0.0, 5.0), {at_bearing(deg(85.0), 1000, 0.5 * kPi, 5.0)});
    fwd.goal(3000, 1000);
    REQUIRE(past_close_quarters(fwd.view, fwd.other(), cfg));
    CHECK(rule19_forbidden_turns(fwd.view, fwd.other(), cfg).no_port);
    // 5 deg abaft the beam and closing (not past): both limits hold there.
    TestWorld closing(ship("own", 0, 0, 0.0, 5.0), {at_bearing(deg(95.0), 1000, 0.0, 8.0)});
    closing.goal(3000, 1000);
    REQUIRE_FALSE(past_close_quarters(closing.view, closing.other(), cfg));
    CHECK(rule19_forbidden_turns(closing.view, closing.other(), cfg).no_port);
  }
  SECTION("a vessel being overtaken by own, forward of the beam: a port alteration is allowed") {
    const Rule19Turns t = turns(10.0, 0.0, 2.0);  // ahead, same course, slower
    CHECK_FALSE(t.no_port);
    CHECK_FALSE(t.no_starboard);
  }
}

TEST_CASE("Rule 19: start, processing and the steerage way of 19(e)", "[rule19]") {
  const Rule19RestrictedVisibility rule;
  // Own east at 5 m/s; bravo from the port bow on a collision course at
  // (500, 0) in 100 s (range 813 m, bearing 35.6 deg to port).
  const double psi = -1.9;
  const Vec2 hit(500, 0);
  const Vec2 p0 = hit - heading_vector(psi) * 500.0;
  TestWorld w(ship("own", 0, 0, 0.0, 5.0), {ship("bravo", p0.x(), p0.y(), psi, 5.0)});
  w.goal(2000, 0);
  const double d_cq = rule.config().close_quarters_m(w.view, w.other());
  // sizes 40 m: max(5 x 40 m, 30 s x 8.13 m/s)
  CHECK(d_cq == Approx(30.0 * (w.view.own.velocity_mps() - w.other().velocity_mps()).norm()));
  CHECK(d_cq == Approx(244.0).margin(1.0));

  SECTION("clear weather: no situation (rules 12-18 apply)") {
    CHECK_FALSE(rule.start(w.view, w.other()));
  }
  w.view.environment.sight_ratio = 0.3;
  SECTION("a crossing vessel far off the track: no close quarters, no situation") {
    w.view.others[0].position_m += Vec2(800, 0);  // CPA 466 m
    CHECK_FALSE(rule.start(w.view, w.other()));
  }
  SECTION("restricted visibility: avoid close quarters, no port alteration, speed kept") {
    std::optional<Situation> s = rule.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->rule == "rule19");
    CHECK(s->role == Role::give_way);
    CHECK(s->t_cpa_s == Approx(100.0).margin(0.1));
    CHECK_FALSE(rule.end(w.view, w.other(), *s));
    BehaviorData d;
    rule.process(w.view, w.other(), *s, d);
    // The line over her reaching d_cq, and the first manoeuvre's leg (a
    // starboard turn wins against slowing for a ship as fast as own): its
    // course line.
    REQUIRE(count_origin(d, "rule19") == 2);
    CHECK(d.sources[0].kind == SourceKind::movable_line);
    CHECK(d.sources[0].strength_m == Approx(d_cq));
    CHECK(d.sources[1].kind == SourceKind::directed_line);
    CHECK(d.sources[1].strength_m < 0.0);
    const Vec2 leg = d.sources[1].points_m[1] - d.sources[1].points_m[0];
    CHECK(std::atan2(leg.y(), leg.x()) < -deg(10.0));  // to starboard
    REQUIRE(d.turn_restrictions.size() == 1);
    CHECK(d.turn_restrictions[0].origin == "rule19");
    CHECK(d.turn_restrictions[0].other_ship == "bravo");
    CHECK(d.turn_restrictions[0].no_port);
    CHECK_FALSE(d.turn_restrictions[0].no_starboard);
    CHECK(std::isinf(d.v_upper_mps));  // t_cpa 100 s > 15.7 s + 244 m / 5 m/s
    CHECK_FALSE(close_quarters_unavoidable(w.view, w.other(), rule.config()));

    SECTION("60 s on, both held on: 325 m off, 40 s left: the turn at speed can still avoid close quarters") {
      advance(w, 60.0);
      CHECK_FALSE(close_quarters_unavoidable(w.view, w.other(), rule.config()));
      BehaviorData d2;
      rule.process(w.view, w.other(), *s, d2);
      CHECK(std::isinf(d2.v_upper_mps));
    }
    SECTION("75 s on, both held on: she is within d_cq (203 m): close quarters can no longer be avoided: steerage way") {
      advance(w, 75.0);
      CHECK(close_quarters_unavoidable(w.view, w.other(), rule.config()));
      BehaviorData d2;
      rule.process(w.view, w.other(), *s, d2);
      CHECK(d2.v_upper_mps == Approx(2.0));  // 0.2 x v_max 10 m/s
      SECTION("... and kept for the rest of the situation") {
        advance(w, -75.0);
        BehaviorData d3;
        rule.process(w.view, w.other(), *s, d3);
        CHECK(d3.v_upper_mps == Approx(2.0));
      }
      SECTION("... until the danger of collision is over: she has crossed ahead and resuming keeps d_cq") {
        // Own on at steerage way, she on across its track: 60 s later she
        // is 174 m off on the starboard quarter, inside d_cq: still held.
        w.view.own.speed_mps = 2.0;
        advance(w, 60.0);
        REQUIRE((w.other().position_m - w.view.own.position_m).norm() == Approx(174.0).margin(2.0));
        BehaviorData d3;
        rule.process(w.view, w.other(), *s, d3);
        CHECK(d3.v_upper_mps == Approx(2.0));
        // 60 s more: 523 m off and opening; back at 5 m/s for the goal own
        // keeps d_cq from her: the limit is lifted, the situation goes on.
        advance(w, 60.0);
        REQUIRE((w.other().position_m - w.view.own.position_m).norm() == Approx(523.0).margin(3.0));
        REQUIRE(resume_keeps_clear(w.view, w.other(), rule.config(), 5.0));
        BehaviorData d4;
        rule.process(w.view, w.other(), *s, d4);
        CHECK(std::isinf(d4.v_upper_mps));
        // Not re-imposed while she draws away.
        advance(w, 10.0);
        BehaviorData d5;
        rule.process(w.view, w.other(), *s, d5);
        CHECK(std::isinf(d5.v_upper_mps));
      }
    }
    SECTION("past and clear of close quarters: the situation ends") {
      advance(w, 200.0);  // bravo 500 m beyond the crossing point, own 500 m beyond it
      s->min_range_m = 0.0;  // the CPA achieved on the way, as the tracker keeps it (they met)
      CHECK(rule.end(w.view, w.other(), *s));
    }
  }
  SECTION("close quarters with a vessel abaft the beam: no steerage-way limit (19(e) is for ships forward)") {
    // Overtaking from the starboard quarter, 180 m off, converging.
    TestWorld q(ship("own", 0, 0, 0.0, 5.0), {at_bearing(deg(-135), 180, 0.3, 8.0)});
    q.view.environment.sight_ratio = 0.3;
    q.goal(2000, 0);
    REQUIRE(close_quarters_unavoidable(q.view, q.other(), rule.config()));
    std::optional<Situation> s = rule.start(q.view, q.other());
    REQUIRE(s);
    CHECK_FALSE(rule.end(q.view, q.other(), *s));  // own is "left behind" her, but she closes in
    BehaviorData d;
    rule.process(q.view, q.other(), *s, d);
    CHECK(std::isinf(d.v_upper_mps));
    REQUIRE(d.turn_restrictions.size() == 1);
    CHECK(d.turn_restrictions[0].no_starboard);  // not towards her
    CHECK_FALSE(d.turn_restrictions[0].no_port);
  }
}

TEST_CASE("Tracker: rule 19 instead of rules 12-18 for ships not in sight", "[rule19][tracker]") {
  SituationTracker tr;
  // Head-on as in the tracker's first test: rule 14 in clear weather.
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("bravo", 600, 0, kPi - 0.1, 10.0)});
  w.goal(1000, 0);
  SECTION("clear weather: rule 14, no turn restriction") {
    BehaviorData d;
    tr.process(w.view, d);
    REQUIRE(tr.encounter_with("bravo"));
    CHECK(tr.encounter_with("bravo")->rule == "rule14");
    CHECK(d.turn_restrictions.empty());
    CHECK(count_origin(d, "rule19") == 0);
  }
  SECTION("restricted visibility: rule 19, give way, no port alteration, no rule-8 manoeuvre") {
    w.view.environment.sight_ratio = 0.3;
    BehaviorData d;
    tr.process(w.view, d);
    const auto ev = take_changes(tr);
    REQUIRE(ev.size() == 1);
    CHECK(ev[0].rule == "rule19");
    CHECK(ev[0].role == Role::give_way);
    CHECK(ev[0].text.find("rule19 restricted visibility, close quarters with bravo: give_way") == 0);
    REQUIRE(tr.active_situations().size() == 1);
    CHECK(tr.active_situations()[0].rule == "rule19");
    CHECK(count_origin(d, "rule19") == 1);
    CHECK(count_origin(d, "rule14") == 0);
    CHECK(count_origin(d, "rule08") == 0);
    CHECK_FALSE(tr.manoeuvre().active());
    REQUIRE(d.turn_restrictions.size() == 1);
    CHECK(d.turn_restrictions[0].no_port);
  }
  SECTION("fog comes down during a rule-14 situation: it ends, rule 19 takes over; clear again: back") {
    // One cycle at sim time t and sight ratio r: its single event.
    BehaviorData last;
    auto cycle = [&](double t, double r) {
      w.view.t_s = t;
      w.view.environment.sight_ratio = r;
      last = BehaviorData{};
      tr.process(w.view, last);
      const auto ev = take_changes(tr);
      REQUIRE(ev.size() == 1);
      return ev[0];
    };
    CHECK(cycle(0.0, 1.0).rule == "rule14");
    SituationEvent e = cycle(0.1, 0.3);
    CHECK(e.kind == SituationEvent::Kind::end);
    CHECK(e.rule == "rule14");
    CHECK(e.text.find("not in sight") != std::string::npos);
    e = cycle(0.2, 0.3);
    CHECK(e.kind == SituationEvent::Kind::start);
    CHECK(e.rule == "rule19");
    e = cycle(0.3, 1.0);
    CHECK(e.kind == SituationEvent::Kind::end);
    CHECK(e.rule == "rule19");
    CHECK(e.text.find("ended (in sight)") != std::string::npos);
    CHECK(last.turn_restrictions.empty());
  }
}

TEST_CASE("Combiners: a turn restriction holds for every step of the plan", "[rule19][combiner]") {
  // Open water, own east at 5 m/s, the goal 500 m abeam: the plain plan
  // turns towards it.
  VesselClass cls;
  cls.length_m = 20;
  cls.beam_m = 5;
  WorldView w;
  w.own_class = &cls;
  w.own = ship("own", 0, 0, 0.0, 5.0);
  for (const std::string& name : combiner_names()) {
    INFO(name);
    // The first step's alteration [rad] (> 0 port) towards a goal at
    // (0, goal_y), with or without a restriction; every step of the chosen
    // plan is checked against it.
    auto first_turn = [&](double goal_y, bool no_port, bool no_starboard) {
      w.goal_m = Vec2(0, goal_y);
      BehaviorData d;
      if (no_port || no_starboard) d.forbid_turns({"rule19", "bravo", no_port, no_starboard});
      PlanDebug dbg;
      const Command u = make_combiner(name, {})->combine(w, d, &dbg);
      for (const PlanNode& n : dbg.nodes) {
        if (!n.chosen || n.parent < 0) continue;
        const double turn = normalize_angle(n.heading_rad - dbg.nodes[n.parent].heading_rad);
        if (no_port) CHECK(turn <= 1e-9);
        if (no_starboard) CHECK(turn >= -1e-9);
      }
      return normalize_angle(u.psi_target_rad - w.own.heading_rad);
    };
    CHECK(first_turn(500, false, false) > deg(5));
    CHECK(first_turn(500, true, false) <= 1e-9);
    CHECK(first_turn(-500, false, false) < -deg(5));
    CHECK(first_turn(-500, false, true) >= -1e-9);
    CHECK(std::abs(first_turn(500, true, true)) <= 1e-9);
  }
}

TEST_CASE("Rule 19: past her, held on the avoiding course by 19(d)(ii): cruise speed, not her speed beside her",
          "[rule19]") {
  const Rule19RestrictedVisibility rule;
  // The sweep's thesis-b030-c300-k0.5-power-rv 51 s after the closest
  // approach: own (40 m) on its starboard alteration, she (40 m, 3.2 m/s)
  // nearly parallel on own's port quarter, 460 m off and opening; the goal
  // lies beyond her track, so the way back would cross close ahead of her.
  TestWorld w(ship("own", 843.5, -533.4, -0.9015, 6.3, VesselType::power_driven, 40, 10),
              {ship("bravo", 982.5, -93.2, -1.0472, 3.2, VesselType::power_driven, 40, 10)});
  w.goal(2049, 0);
  w.view.environment.sight_ratio = 0.4;
  const Rule19Config& cfg = rule.config();
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  REQUIRE(d_cq == Approx(400.0));
  REQUIRE_FALSE(is_approaching(w.view.own, w.other()));
  REQUIRE(relative_bearing_rad(w.view.own, w.other()) > deg(120));
  REQUIRE_FALSE(past_and_clear(w.view, w.other(), cfg.situation, d_cq));  // the way back crosses her bow
  CHECK(draw_clear(w.view, w.other(), cfg));
  Situation s = give_way_situation();
  BehaviorData d;
  rule.process(w.view, w.other(), s, d);
  REQUIRE(d.turn_restrictions.size() == 1);
  CHECK(d.turn_restrictions[0].no_port);              // (ii): not back towards her yet
  CHECK(d.v_lower_mps == Approx(10.0));               // v_max: the speed limits of rule 6 cap it
  CHECK(std::isinf(d.v_upper_mps));

  SECTION("she as fast as own: slowing lets her draw ahead, no lower limit") {
    w.view.others[0].speed_mps = 6.3;  // along own's heading 6.2 m/s: 0.1 m/s to gain, 4.2 m/s by slowing
    CHECK_FALSE(draw_clear(w.view, w.other(), cfg));
    BehaviorData d2;
    rule.process(w.view, w.other(), s, d2);
    CHECK(std::isinf(d2.v_lower_mps));
    CHECK(std::isinf(d2.v_upper_mps));
  }
  SECTION("while she still closes (before the closest approach): no lower limit") {
    TestWorld c(ship("own", 0, 0, 0.0, 6.4, VesselType::power_driven, 40, 10),
                {ship("bravo", 716.9, 366.8, -1.0472, 3.2, VesselType::power_driven, 40, 10)});
    c.goal(2049, 0);
    c.view.environment.sight_ratio = 0.4;
    CHECK_FALSE(draw_clear(c.view, c.other(), cfg));
  }
  SECTION("own abreast of its goal, the goal beyond her: no speed kept, running on leads away from it") {
    // As coastal-b000-c000-k0.5-power-rv: own overtook her and ran on at
    // cruise speed with the goal beside and then behind it, the way back
    // never clear of her, to the edge of the area.
    w.goal(900, 0);
    const Vec2 to_goal = Vec2(900, 0) - w.view.own.position_m;
    REQUIRE(to_goal.dot(heading_vector(w.view.own.heading_rad)) < 0.0);  // abaft own's beam
    REQUIRE_FALSE(past_and_clear(w.view, w.other(), cfg.situation, d_cq));
    CHECK_FALSE(draw_clear(w.view, w.other(), cfg));
    BehaviorData d2;
    rule.process(w.view, w.other(), s, d2);
    REQUIRE(d2.turn_restrictions.size() == 1);
    CHECK(d2.turn_restrictions[0].no_port);  // (ii) still binds: slowing is left
    CHECK(std::isinf(d2.v_lower_mps));
    CHECK(std::isinf(d2.v_upper_mps));  // the speed is left to the field
  }
  SECTION("the way back keeps d_cq: (ii) lifted, no speed kept for it") {
    w.goal(843.5 + 2000.0 * std::cos(-0.9015), -533.4 + 2000.0 * std::sin(-0.9015));  // straight on
    BehaviorData d2;
    rule.process(w.view, w.other(), s, d2);
    CHECK(d2.turn_restrictions.empty());
    CHECK(std::isinf(d2.v_lower_mps));
  }
}

namespace {
// The sweep's thesis scale in fog with the whole local planner: own a 40 m
// craft (a_min -1 m/s^2), sight ratio 0.4, one ship "t1" holding course and
// speed.
void thesis_fog(ClosedLoop<PotentialFieldCombiner>& loop, Vec2 pos, double psi, double v, double length,
                double beam) {
  loop.full_planner = true;
  loop.cls.length_m = 40.0;
  loop.cls.beam_m = 10.0;
  loop.cls.a_min_mps2 = -1.0;
  loop.env.sight_ratio = 0.4;
  Traffic other;
  other.name = "t1";
  other.pos = pos;
  other.psi = psi;
  other.v = v;
  other.length = length;
  other.beam = beam;
  loop.traffic = {other};
}
}  // namespace

TEST_CASE("Rule 19, closed loop: own lets a slow ship crossing from the port bow pass ahead, then resumes speed",
          "[rule19][closed_loop]") {
  // The sweep case thesis-b030-c300-k0.5-power-rv with the whole local
  // planner: own 40 m east at 6.4 m/s (rule 6's safe speed at sight ratio
  // 0.4), she crosses from 27 deg on the port bow at 3.2 m/s (CPA 41 m in
  // 145 s). It used to alter 52 deg to starboard onto a course nearly
  // parallel to hers, the goal beyond her track, and run beside and ahead
  // of her with the way back across her bow (first slowed to her speed,
  // later at cruise speed, 1.7 km short of the goal at the end). Now the
  // first manoeuvre is a speed reduction: she crosses ahead outside d_cq,
  // own resumes its speed on its track and passes astern of her.
  const NavMesh mesh({rect(-2870, -2020, 2870, 2020)});
  ClosedLoop<PotentialFieldCombiner> loop(mesh, {2049, 0});
  thesis_fog(loop, {716.9, 366.8}, -1.0472, 3.2, 40.0, 10.0);
  TestShip s;
  s.v = 6.4;
  const TestShip end = loop.run(s, 3000);  // 300 s, the CPA at about 120 s
  const double range = (loop.traffic[0].pos - end.pos).norm();
  INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") v " << end.v << " range " << range << " min speed "
               << loop.min_speed_moving << " min centre d " << loop.min_centre_distance);
  CHECK(loop.min_centre_distance > 400.0);     // d_cq kept
  CHECK(loop.min_speed_moving < 3.2);          // slowed below her speed: she crossed ahead
  CHECK(end.v > 6.0);                          // speed resumed
  CHECK(std::abs(end.pos.y()) < 40.0);         // on its track (a ship length), not run off beside her
  CHECK(std::abs(normalize_angle(end.psi)) < deg(10.0));  // heading for the goal
  CHECK(end.pos.x() > 1000.0);                 // on its passage (1920 m at 6.4 m/s unhindered)
  CHECK(loop.traffic[0].pos.y() < end.pos.y());  // she passed ahead to starboard
  CHECK(range > 400.0);
  CHECK_FALSE(loop.nan);
}

namespace {
// One cycle of `rule` for w's only other ship: the port limit of 19(d)(i).
bool port_forbidden(const Rule19RestrictedVisibility& rule, const TestWorld& w, Situation& s) {
  BehaviorData d;
  rule.process(w.view, w.other(), s, d);
  for (const TurnRestriction& t : d.turn_restrictions)
    if (t.no_port) return true;
  return false;
}

// w in fog (sight ratio 0.4), the goal at goal_x_m ahead on the x axis:
// the rule-19 situation with its only other ship, whether own overtakes
// her at the start as `overtaking` says.
Situation fog_situation(const Rule19RestrictedVisibility& rule, TestWorld& w, double goal_x_m, bool overtaking) {
  w.goal(goal_x_m, 0);
  w.view.environment.sight_ratio = 0.4;
  REQUIRE(is_overtaking(w.view.own, w.other(), rule.config().overtaking_abaft_beam_rad) == overtaking);
  std::optional<Situation> s = rule.start(w.view, w.other());
  REQUIRE(s);
  return *s;
}
}  // namespace

TEST_CASE("Rule 19(d)(i): a crossing ship stays a crossing ship to the situation's end (rule 13(d))", "[rule19]") {
  // As the sweep's thesis-b330-c060-k0.5-fishing-rv: a slow fishing vessel
  // (3.2 m/s) on own's starboard bow crossing ahead towards port; own (40 m,
  // 6.4 m/s) sees her from 89 deg off her heading: crossing. Turned away to
  // starboard and slowed to about her speed, own comes to bear more than
  // 22.5 deg abaft her beam while she is on its port bow, and its speed
  // goes above and below hers: the test asked every cycle lifted (i)'s
  // port limit every other cycle and own swung back towards her before the
  // closest approach (3 reversals).
  const Rule19RestrictedVisibility rule;
  TestWorld w(ship("own", 0, 0, 0.0, 6.4, VesselType::power_driven, 40, 10),
              {ship("t1", 691.6, -410.7, deg(60.0), 3.2, VesselType::fishing, 20, 6)});
  const Rule19Config& cfg = rule.config();
  Situation s = fog_situation(rule, w, 2049, false);
  CHECK(port_forbidden(rule, w, s));
  int lifted_instant = 0;
  int cycle = 0;
  for (double own_from_her_deg = 105.0; own_from_her_deg <= 130.0; own_from_her_deg += 2.5, ++cycle) {
    const double phi = deg(own_from_her_deg - 120.0);  // her direction from own
    w.view.t_s += 1.0;
    w.view.own.heading_rad = deg(-50.0);
    w.view.own.speed_mps = cycle % 2 == 0 ? 3.3 : 3.1;
    w.view.others[0].position_m = w.view.own.position_m + 320.0 * heading_vector(phi);
    INFO("own " << own_from_her_deg << " deg off her heading at " << w.view.own.speed_mps << " m/s");
    const double b = relative_bearing_rad(w.view.own, w.other());
    REQUIRE(b > deg(30.0));
    REQUIRE(b < deg(65.0));  // on own's port bow
    if (is_overtaking(w.view.own, w.other(), cfg.overtaking_abaft_beam_rad)) ++lifted_instant;
    CHECK(port_forbidden(rule, w, s));  // (i) every cycle
  }
  CHECK(lifted_instant >= 3);  // the instant test does flicker over this sequence
}

TEST_CASE("Rule 19(d)(i): an overtaking is held until own is past her, then over for good",
          "[rule19]") {
  // Own (40 m, 6.4 m/s) comes up from dead astern with a ship of half its
  // speed 600 m ahead, the goal beyond her: overtaking, so (i) leaves own
  // its port alteration round her.
  const Rule19RestrictedVisibility rule;
  TestWorld w(ship("own", 0, 0, 0.0, 6.4, VesselType::power_driven, 40, 10),
              {ship("t1", 600, 0, 0.0, 3.2, VesselType::power_driven, 40, 10)});
  const Rule19Config& cfg = rule.config();
  Situation s = fog_situation(rule, w, 3000, true);
  CHECK_FALSE(port_forbidden(rule, w, s));
  // Own out to her starboard side and coming up: she 300 m abreast, own
  // 100 m astern of her, heading 20 deg to port, still faster along her
  // course. She bears 108 deg from her heading: the instant test says
  // crossing, the overtaking holds.
  auto place = [&](double behind_m, double beside_m, double heading_rad, double v) {
    w.view.t_s += 1.0;
    w.view.own.position_m = w.view.others[0].position_m + Vec2(-behind_m, -beside_m);
    w.view.own.heading_rad = heading_rad;
    w.view.own.speed_mps = v;
  };
  place(100.0, 300.0, deg(20.0), 6.4);
  REQUIRE_FALSE(is_overtaking(w.view.own, w.other(), cfg.overtaking_abaft_beam_rad));
  REQUIRE(relative_bearing_rad(w.view.own, w.other()) > 0.0);  // forward of own's beam, to port
  REQUIRE(relative_bearing_rad(w.view.own, w.other()) < deg(80.0));
  CHECK_FALSE(port_forbidden(rule, w, s));

  SECTION("own slowed below her speed in its turn away: still overtaking") {
    place(300.0, 300.0, deg(-20.0), 3.0);
    REQUIRE_FALSE(is_overtaking(w.view.own, w.other(), cfg.overtaking_abaft_beam_rad));
    CHECK_FALSE(port_forbidden(rule, w, s));
  }
  SECTION("own past her (she abaft own's beam and the abeam sector): over; forward again she is no longer overtaken") {
    place(-200.0, 300.0, 0.0, 6.4);
    REQUIRE(relative_bearing_rad(w.view.own, w.other()) > deg(100.0));
    port_forbidden(rule, w, s);
    place(400.0, 150.0, 0.0, 6.4);  // say own had turned round and come up from astern again
    REQUIRE(is_overtaking(w.view.own, w.other(), cfg.overtaking_abaft_beam_rad));
    CHECK(port_forbidden(rule, w, s));
  }
}

TEST_CASE("Rule 19: on the way back, a range held steady by the turn does not bind 19(d)(ii) again", "[rule19]") {
  const Rule19RestrictedVisibility rule;
  // As the sweep's thesis-b000-c180-k1.0-fishing-rv (head-on in fog) just
  // past the closest approach, passed a little wider: own (40 m) 54 deg to
  // starboard of its course, she (20 m fishing, 6.4 m/s) on own's port
  // quarter, 415 m off, the goal ahead on own's old track. Turning back
  // towards the goal holds the range steady, so the range rate flickers
  // about zero; d_cq (the time term) grows as own's speed comes back.
  TestWorld w(ship("own", 255.1, -297.5, -0.9352, 6.3, VesselType::power_driven, 40, 10),
              {ship("t1", 404.2, 90.0, kPi, 6.4, VesselType::fishing, 20, 6)});
  w.goal(1522, 0);
  w.view.environment.sight_ratio = 0.4;
  const Rule19Config& cfg = rule.config();
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  REQUIRE(past_and_clear(w.view, w.other(), cfg.situation, d_cq));
  Rule19State st;
  const double achieved = 385.0;  // the closest approach, a little before: the range has opened since
  REQUIRE(on_way_back(w.view, w.other(), cfg, achieved, past_close_quarters(w.view, w.other(), cfg), st));
  CHECK(st.way_back_limit_m == Approx(achieved));  // the larger of it and d_cq
  Situation s;
  s.rule = "rule19";
  s.other_ship = "t1";
  s.role = Role::give_way;
  s.min_range_m = achieved;
  set_rule_state(s, st);

  SECTION("turned part way back, the range closing by a little: (ii) stays lifted") {
    w.view.own.heading_rad = -0.6;  // 19 deg further to port: the range now closes slowly
    REQUIRE(is_approaching(w.view.own, w.other()));
    REQUIRE(relative_bearing_rad(w.view.own, w.other()) > deg(90));  // abaft the beam, in the abeam sector
    REQUIRE(rule19_forbidden_turns(w.view, w.other(), cfg).no_port);  // the instant test binds again
    BehaviorData d;
    rule.process(w.view, w.other(), s, d);
    CHECK(d.turn_restrictions.empty());
    CHECK(std::isinf(d.v_lower_mps));  // no speed kept to draw clear on the old course
    REQUIRE(rule_state<Rule19State>(s));
    CHECK(rule_state<Rule19State>(s)->way_back_limit_m == Approx(achieved));
  }
  // The limit is from her centre; the line reaches its strength beyond its
  // ends too, half the line (3 x 20 m / 2) further along her track.
  const double half_line = 0.5 * cfg.situation.give_way_line_factor * 20.0;
  SECTION("own's speed back, d_cq grown above the range: the line reaches only the d_cq of the way back") {
    w.view.own.speed_mps = 10.0;  // v_rel ~16 m/s: d_cq ~490 m, beyond the range
    REQUIRE(cfg.close_quarters_m(w.view, w.other()) > 415.0);
    BehaviorData d;
    rule.process(w.view, w.other(), s, d);
    CHECK(d.turn_restrictions.empty());
    REQUIRE(d.sources.size() == 1);
    CHECK(d.sources[0].strength_m == Approx(achieved - half_line));
  }
  SECTION("the way back's reach is kept once the way back flickers off: no jump in the line's push") {
    w.view.own.speed_mps = 10.0;  // d_cq ~490 m: the way back's reach binds
    BehaviorData d;
    rule.process(w.view, w.other(), s, d);
    REQUIRE(d.sources.size() == 1);
    CHECK(d.sources[0].strength_m == Approx(achieved - half_line));
    w.goal(-600, 400);  // back across her track: the way back ends
    BehaviorData d2;
    rule.process(w.view, w.other(), s, d2);
    REQUIRE_FALSE(std::isfinite(rule_state<Rule19State>(s)->way_back_limit_m));
    REQUIRE(d2.sources.size() == 1);
    CHECK(d2.sources[0].strength_m == Approx(achieved - half_line));
  }
  SECTION("a way back that would come within that d_cq ends it: (ii) binds again") {
    w.goal(-600, 400);  // back across her track, close ahead of her
    REQUIRE_FALSE(way_back_keeps(w.view, w.other(), cfg.situation, d_cq));
    CHECK_FALSE(on_way_back(w.view, w.other(), cfg, achieved, past_close_quarters(w.view, w.other(), cfg), st));
    CHECK_FALSE(std::isfinite(st.way_back_limit_m));
    BehaviorData d;
    rule.process(w.view, w.other(), s, d);
    REQUIRE(d.turn_restrictions.size() == 1);
    CHECK(d.turn_restrictions[0].no_port);
  }
}

namespace {
// Turn reversals as the sweep counts them (tools/lib: turns of at least
// 5 deg, ticks turning at 0.5 deg/s or more).
int reversals(const std::vector<TestShip>& track, double dt) {
  const double a_min = deg(5.0), rate_min = deg(0.5);
  double h = 0.0, lo = 0.0, hi = 0.0, ext = 0.0;
  int dir = 0, n = 0;
  for (size_t k = 1; k < track.size(); ++k) {
    const double dh = normalize_angle(track[k].psi - track[k - 1].psi);
    if (std::abs(dh) < rate_min * dt) continue;
    h += dh;
    if (dir == 0) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      if (h - lo >= a_min) dir = 1, ext = h;
      else if (hi - h >= a_min) dir = -1, ext = h;
    } else if (dir * (h - ext) > 0) {
      ext = h;
    } else if (dir * (ext - h) >= a_min) {
      ++n;
      dir = -dir;
      ext = h;
    }
  }
  return n;
}
}  // namespace

TEST_CASE("Rule 19, closed loop: head-on in fog, one alteration out and one back", "[rule19][closed_loop]") {
  // thesis-b000-c180-k1.0-fishing-rv with the whole local planner: own 40 m
  // east at 6.4 m/s, a 20 m fishing vessel 804 m ahead on the reciprocal
  // course at 6.4 m/s (CPA 24 m in 63 s). Own altered to starboard, turned
  // back after the closest approach, and turned out again half-way back
  // (19(d)(ii) bound again: the range held steady by the turn read as
  // closing, d_cq grew with own's speed), then back once more: 3 reversals.
  const NavMesh mesh({rect(-2920, -870, 2920, 870)});
  ClosedLoop<PotentialFieldCombiner> loop(mesh, {1522, 0});
  thesis_fog(loop, {804.2, 23.8}, kPi, 6.4, 20.0, 6.0);
  TestShip s;
  s.v = 6.4;
  const TestShip end = loop.run(s, 3000);  // 300 s
  const int n = reversals(loop.track, 0.1);
  INFO("reversals " << n << " end (" << end.pos.x() << ", " << end.pos.y() << ") min centre d "
                    << loop.min_centre_distance << " first turn " << loop.first_turn);
  CHECK(loop.first_turn < 0.0);                          // to starboard (19(d)(i))
  CHECK(loop.min_centre_distance > 0.5 * 384.0 + 30.0);  // half d_cq between the hulls (the sweep's test)
  CHECK(n <= 2);                                         // out, back, steadied on the goal course
  CHECK((end.pos - Vec2(1522, 0)).norm() < 100.0);       // back on passage, at the goal by 300 s
  CHECK_FALSE(loop.nan);
}

namespace {

// Own 40 m at 6.4 m/s heading east (the thesis class: 10 m/s, 0.1 rad/s,
// +0.5 / -1 m/s^2), goal 2049 m ahead; she 40 m at 27 deg on the port bow,
// 808 m off, crossing ahead towards starboard on 300 deg relative at
// `speed_mps` (straight tracks meet: CPA 41 m in 145 s at 3.2 m/s).
// The thesis class in fog: own and she 40 m, own 10 m/s, 0.1 rad/s,
// +0.5 / -1 m/s^2, sight ratio 0.4, own's goal on the x axis at goal_x.
// Own's class (length, v_max, acceleration, deceleration, turn rate) and
// hers (length) in fog at sight ratio 0.4, own's goal on the x axis.
void fog_world(TestWorld& w, double length_m, double v_max_mps, double a_max_mps2, double a_min_mps2,
               double omega_radps, double other_length_m, double goal_x) {
  w.own_class.length_m = length_m;
  w.own_class.v_max_mps = v_max_mps;
  w.own_class.a_max_mps2 = a_max_mps2;
  w.own_class.a_min_mps2 = a_min_mps2;
  w.own_class.omega_max_radps = omega_radps;
  w.view.own.length_m = length_m;
  w.view.others[0].length_m = other_length_m;
  w.view.environment.sight_ratio = 0.4;
  w.goal(goal_x, 0.0);
}
void thesis_fog_world(TestWorld& w, double goal_x) { fog_world(w, 40.0, 10.0, 0.5, -1.0, 0.1, 40.0, goal_x); }

struct PortBowCrosser {
  TestWorld w;
  explicit PortBowCrosser(double speed_mps)
      : w(ship("own", 0, 0, 0.0, 6.4), {ship("bravo", 716.9, 366.8, -1.0472, speed_mps)}) {
    thesis_fog_world(w, 2049.0);
  }
};

}  // namespace

TEST_CASE("Rule 19: the first manoeuvre for a slow ship crossing ahead from the port bow is a speed reduction",
          "[rule19]") {
  const Rule19Config cfg;
  PortBowCrosser s(3.2);
  const double d_cq = cfg.close_quarters_m(s.w.view, s.w.other());
  REQUIRE(compute_cpa(s.w.view.own, s.w.other()).d_cpa_m < d_cq);
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(s.w.view, s.w.other(), cfg);
  INFO("speed " << m.arrival_speed_s << " s, turn " << m.arrival_turn_s << " s");
  CHECK(m.by_speed);
  CHECK(m.speed_mps < 6.4);
  CHECK(m.speed_mps >= steerage_speed_mps(s.w.view, cfg));
  CHECK(m.back_speed_s < m.back_turn_s);  // back on passage sooner than after any turn
  // At the reduced speed she crosses ahead outside close quarters.
  ShipSnapshot slowed = s.w.view.own;
  slowed.speed_mps = m.speed_mps;
  CHECK(compute_cpa(slowed, s.w.other()).d_cpa_m >= d_cq);
  // Resuming the passage speed at once would not keep d_cq.
  CHECK_FALSE(resume_keeps_clear(s.w.view, s.w.other(), cfg, 6.4));

  SECTION("process() limits the speed until resuming it keeps d_cq, then lifts the limit") {
    const Rule19RestrictedVisibility rule(cfg);
    std::optional<Situation> sit = rule.start(s.w.view, s.w.other());
    REQUIRE(sit);
    BehaviorData data;
    rule.process(s.w.view, s.w.other(), *sit, data);
    CHECK(data.v_upper_mps == Approx(m.speed_mps));
    // She crosses ahead while own runs at the reduced speed; the limit goes
    // once she is far enough over to starboard.
    bool lifted = false;
    for (int i = 0; i < 400 && !lifted; ++i) {
      s.w.view.own.speed_mps = m.speed_mps;
      advance(s.w, 1.0);
      BehaviorData d;
      rule.process(s.w.view, s.w.other(), *sit, d);
      CHECK((s.w.other().position_m - s.w.view.own.position_m).norm() >= d_cq);
      lifted = !(d.v_upper_mps < 6.4);
      // The situation does not end while only the reduction keeps own clear.
      if (!lifted) CHECK_FALSE(rule.end(s.w.view, s.w.other(), *sit));
    }
    CHECK(lifted);
    CHECK(relative_bearing_rad(s.w.view.own, s.w.other()) < 0.0);  // she is on the starboard side then
  }
}

TEST_CASE("Rule 19: the first manoeuvre for a ship as fast as own crossing from the port bow is a turn",
          "[rule19]") {
  // At own's speed she is 19(d)'s classic case: slowing only lets her close;
  // the starboard turn is the action.
  const Rule19Config cfg;
  PortBowCrosser s(6.4);
  s.w.view.others[0].position_m = {716.9 * 1.5, 366.8 * 1.5};
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(s.w.view, s.w.other(), cfg);
  INFO("speed " << m.arrival_speed_s << " s, turn " << m.arrival_turn_s << " s");
  CHECK(m.arrival_turn_s < std::numeric_limits<double>::infinity());
}

TEST_CASE("Rule 19(e): for a ship as fast as own crossing from the port bow on a course 120 deg across own's, "
          "the first manoeuvre takes all way off",
          "[rule19]") {
  // The sweep case thesis-b030-c240-k1.0-nuc-rv: she is 28 deg on the port
  // bow, 805 m off, at own's speed on 240 deg relative (CPA 28 m in 73 s).
  // Steerage way leaves own in her path (about 230 m), and every starboard
  // leg runs with her: the one clear of close quarters, 90 deg, held own
  // beside her until it could turn back at 258 s, and own ended 976 m
  // short of its goal. Stopped, own lets her cross ahead at the range she
  // bears from its stopping point (about 407 m from her centre and her
  // give-way line, d_cq 400 m).
  const Rule19Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("bravo", 710.7, 377.6, -2.0944, 6.4)});
  thesis_fog_world(w, 1584.0);
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  REQUIRE(compute_cpa(w.view.own, w.other()).d_cpa_m < 50.0);
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
  INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                << m.arrival_turn_s << " s");
  CHECK(m.by_speed);
  CHECK(m.speed_mps == 0.0);
  CHECK(m.back_speed_s < m.back_turn_s);
  // Stopped where the deceleration leaves own (6.4^2 / 2 m ahead), she
  // crosses ahead outside d_cq; at steerage way she would not.
  ShipSnapshot stopped = w.view.own;
  stopped.position_m.x() += 6.4 * 6.4 / 2.0;
  stopped.speed_mps = 0.0;
  CHECK(compute_cpa(stopped, w.other()).d_cpa_m >= d_cq);
  ShipSnapshot steerage = w.view.own;
  steerage.speed_mps = steerage_speed_mps(w.view, cfg);
  CHECK(compute_cpa(steerage, w.other()).d_cpa_m < d_cq);
  CHECK(first_manoeuvre_note(m, "bravo", 0.0) == "first manoeuvre for bravo: hold course and take all way off (19(e))");

  SECTION("process() holds the upper speed limit at zero until resuming keeps clear") {
    const Rule19RestrictedVisibility rule(cfg);
    std::optional<Situation> sit = rule.start(w.view, w.other());
    REQUIRE(sit);
    BehaviorData data;
    rule.process(w.view, w.other(), *sit, data);
    CHECK(data.v_upper_mps == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("Rule 19, closed loop: own takes all way off for a ship as fast as own crossing from the port bow, "
          "she crosses ahead, own resumes its passage",
          "[rule19][closed_loop]") {
  // thesis-b030-c240-k1.0-nuc-rv with the whole local planner (see above).
  const NavMesh mesh({rect(-2420, -3070, 2420, 3070)});
  ClosedLoop<PotentialFieldCombiner> loop(mesh, {1584, 0});
  thesis_fog(loop, {710.7, 377.6}, -2.0944, 6.4, 40.0, 10.0);
  TestShip s;
  s.v = 6.4;
  const TestShip end = loop.run(s, 2500);  // 250 s; she crosses ahead at about 105 s
  INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") v " << end.v << " min speed " << loop.min_speed_moving
               << " min centre d " << loop.min_centre_distance);
  CHECK(loop.min_centre_distance > 400.0);               // d_cq kept
  CHECK(std::abs(end.pos.y()) < 40.0);                   // on its track, not run off beside her
  CHECK(std::abs(normalize_angle(end.psi)) < deg(10.0));  // heading for the goal
  CHECK(end.v > 6.0);                                    // speed resumed
  CHECK(end.pos.x() > 500.0);                            // on its passage (the 90 deg leg: x 64 m)
  CHECK_FALSE(loop.nan);
}

TEST_CASE("Rule 19: the first manoeuvre for a slow ship own overtakes, crossing ahead towards starboard, may be a "
          "port leg astern of her",
          "[rule19]") {
  // The sweep case thesis-b015-c330-k0.5-power-rv: she is 804 m off on the
  // port bow (16 deg), heading 330 deg at 2.3 m/s, own coming up from more
  // than 22.5 deg abaft her beam (rule 13: overtaking; 19(d)(i) excepts
  // her). Starboard legs run with her and slowing waits ~430 s for her to
  // cross; a port leg passes astern of her.
  const Rule19Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("bravo", 772.4, 224.6, -0.523599, 2.34256)});
  thesis_fog_world(w, 2257.0);
  REQUIRE(is_overtaking(w.view.own, w.other(), cfg.overtaking_abaft_beam_rad));
  const Rule19FirstManoeuvre crossing = choose_first_manoeuvre(w.view, w.other(), cfg, false);
  CHECK_FALSE(crossing.leg_rad > 0.0);  // no port leg unless overtaking
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg, true);
  INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                << m.arrival_turn_s << " s, leg " << m.leg_rad);
  CHECK_FALSE(m.by_speed);
  CHECK(m.leg_rad > deg(10.0));  // to port
  CHECK(m.leg_rad <= cfg.avoid_alteration_rad + 1e-9);
  CHECK(m.back_turn_s + m.arrival_turn_s < crossing.back_speed_s + crossing.arrival_speed_s);
  CHECK(m.back_turn_s + m.arrival_turn_s < crossing.back_turn_s + crossing.arrival_turn_s);

  SECTION("process() holds own on that leg to port: a course line along it, no port limit") {
    const Rule19RestrictedVisibility rule(cfg);
    std::optional<Situation> sit = rule.start(w.view, w.other());
    REQUIRE(sit);
    BehaviorData d;
    rule.process(w.view, w.other(), *sit, d);
    bool port_line = false;
    for (const PotentialSource& src : d.sources)
      if (src.origin == "rule19" && src.kind == SourceKind::directed_line) {
        const Vec2 leg = src.points_m[1] - src.points_m[0];
        port_line = std::atan2(leg.y(), leg.x()) == Approx(m.leg_rad).margin(1e-6);
      }
    CHECK(port_line);
    for (const TurnRestriction& t : d.turn_restrictions) CHECK_FALSE(t.no_port);
    CHECK(std::isinf(d.v_upper_mps));
  }
}

TEST_CASE("Rule 19: no speed reduction is weighed for a ship on the starboard bow", "[rule19]") {
  // The same geometry mirrored: she crosses from 27 deg on the starboard bow
  // towards port; own's starboard turn passes round her stern.
  const Rule19Config cfg;
  PortBowCrosser s(3.2);
  s.w.view.others[0].position_m = {716.9, -366.8};
  s.w.view.others[0].heading_rad = 1.0472;
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(s.w.view, s.w.other(), cfg);
  CHECK_FALSE(m.by_speed);
  const Rule19RestrictedVisibility rule(cfg);
  std::optional<Situation> sit = rule.start(s.w.view, s.w.other());
  REQUIRE(sit);
  BehaviorData data;
  rule.process(s.w.view, s.w.other(), *sit, data);
  CHECK(std::isinf(data.v_upper_mps));
}

namespace {

// The sweep case thesis-b030-c270-k0.5-restricted-rv: own 40 m east at
// 6.4 m/s (the thesis class), goal 1816 m ahead; she 40 m at 29 deg on the
// port bow, 804 m off, crossing ahead towards starboard on 270 deg relative
// at 3.7 m/s (CPA 14 m in 109 s). A starboard turn beats slowing here.
struct PortBowSouthbound {
  TestWorld w;
  PortBowSouthbound() : w(ship("own", 0, 0, 0.0, 6.4), {ship("t1", 703.5, 390.0, -0.5 * kPi, 3.695)}) {
    thesis_fog_world(w, 1816.0);
  }
};

// The rule's course line along the leg, if process() gave one.
const PotentialSource* leg_line(const BehaviorData& d) {
  for (const PotentialSource& s : d.sources)
    if (s.origin == "rule19" && s.kind == SourceKind::directed_line) return &s;
  return nullptr;
}

}  // namespace

TEST_CASE("Rule 19: a first manoeuvre that turns is held on its leg until the prediction turns back", "[rule19]") {
  const Rule19Config cfg;
  PortBowSouthbound s;
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(s.w.view, s.w.other(), cfg);
  INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                << m.arrival_turn_s << " s, leg " << m.leg_rad);
  REQUIRE_FALSE(m.by_speed);
  REQUIRE(std::isfinite(m.leg_rad));
  CHECK(m.leg_rad < -deg(10.0));  // to starboard (19(d)(i))
  CHECK(m.leg_rad >= -cfg.avoid_alteration_rad - 1e-9);

  const Rule19RestrictedVisibility rule(cfg);
  std::optional<Situation> sit = rule.start(s.w.view, s.w.other());
  REQUIRE(sit);
  BehaviorData d0;
  rule.process(s.w.view, s.w.other(), *sit, d0);
  const PotentialSource* line = leg_line(d0);
  REQUIRE(line);  // from the first cycle, not once the field's range is reached
  CHECK(line->strength_m < 0.0);
  const Vec2 dir = line->points_m[1] - line->points_m[0];
  CHECK(std::abs(normalize_angle(std::atan2(dir.y(), dir.x()) - m.leg_rad)) < 1e-6);
  CHECK(std::isinf(d0.v_upper_mps));  // no speed reduction with it

  // Own runs the prediction's turn (omega_max onto the leg at 6.4 m/s), she
  // holds on: the line stays until about the predicted turn back; the
  // situation does not end meanwhile; d_cq is kept.
  const double d_cq = cfg.close_quarters_m(s.w.view, s.w.other());
  double released = -1.0, achieved = 1e9;
  for (int i = 1; i <= 600 && released < 0.0; ++i) {
    ShipSnapshot& own = s.w.view.own;
    own.heading_rad = std::max(m.leg_rad, own.heading_rad - 0.1 * 0.5);
    advance(s.w, 0.5);
    const double range = (s.w.other().position_m - own.position_m).norm();
    achieved = std::min(achieved, range);
    sit->min_range_m = std::min(sit->min_range_m, range);
    CHECK(range >= d_cq);
    BehaviorData d;
    rule.process(s.w.view, s.w.other(), *sit, d);
    if (!leg_line(d)) released = s.w.view.t_s;
    else CHECK_FALSE(rule.end(s.w.view, s.w.other(), *sit));
  }
  INFO("released at " << released << " s");
  REQUIRE(released > 0.0);
  CHECK(released == Approx(m.back_turn_s).margin(5.0));
  // Released, the straight way back to the goal keeps the closest approach
  // already made, up to the situation's end distance: it stays behind own
  // (no second, closer approach inside close quarters and its margin).
  ShipSnapshot back = s.w.view.own;
  const Vec2 to_goal = Vec2(1816.0, 0.0) - back.position_m;
  back.heading_rad = std::atan2(to_goal.y(), to_goal.x());
  const Cpa c = compute_cpa(back, s.w.other());
  CHECK((c.t_cpa_s <= 0.0 || c.d_cpa_m >= std::min(achieved, cfg.way_back_clear_m(s.w.view, s.w.other())) - 1.0));
}

TEST_CASE("Rule 19, closed loop: a starboard leg chosen first is sailed as predicted and own comes back after the "
          "closest approach", "[rule19][closed_loop]") {
  // thesis-b030-c270-k0.5-restricted-rv with the whole local planner. The
  // field alone turned late and by degrees (28 deg at 20 s, 59 deg by 120
  // s), and headed for the goal 149 s after the closest approach (122 s
  // allowed).
  const NavMesh mesh({rect(-2620, -2370, 2620, 2370)});
  ClosedLoop<PotentialFieldCombiner> loop(mesh, {1816, 0});
  thesis_fog(loop, {703.5, 390.0}, -0.5 * kPi, 3.695, 40.0, 10.0);
  const Vec2 her0 = loop.traffic[0].pos;
  TestShip s;
  s.v = 6.4;
  loop.run(s, 4000);  // 400 s
  // Her position at tick k (she holds course and speed), and the closest approach.
  auto her = [&](size_t k) -> Vec2 { return her0 + Vec2(0.0, -3.695) * (0.1 * static_cast<double>(k + 1)); };
  size_t kc = 0;
  for (size_t k = 0; k < loop.track.size(); ++k)
    if ((her(k) - loop.track[k].pos).norm() < (her(kc) - loop.track[kc].pos).norm()) kc = k;
  double port = 0.0, stbd = 0.0, t_leg = -1.0, t_back = -1.0;
  for (size_t k = 0; k < loop.track.size(); ++k) {
    const double h = normalize_angle(loop.track[k].psi);
    if (k <= kc) port = std::max(port, h), stbd = std::max(stbd, -h);
    if (t_leg < 0.0 && -h >= deg(40.0)) t_leg = 0.1 * static_cast<double>(k + 1);
    const Vec2 g = Vec2(1816, 0) - loop.track[k].pos;
    if (k > kc && t_back < 0.0 && std::abs(normalize_angle(std::atan2(g.y(), g.x()) - h)) < deg(10.0))
      t_back = 0.1 * static_cast<double>(k - kc);
  }
  INFO("CPA " << (her(kc) - loop.track[kc].pos).norm() << " m at " << 0.1 * kc << " s, leg reached at " << t_leg
              << " s, port " << port << " stbd " << stbd << ", heading for the goal " << t_back
              << " s after the CPA");
  CHECK(loop.min_centre_distance > 400.0);  // d_cq (5 x 80 m)
  CHECK(t_leg > 0.0);
  CHECK(t_leg < 15.0);                      // the 45 deg leg at once: 8 s at 0.1 rad/s, not 100 s
  CHECK(port <= deg(5.0));                  // no port turn before the closest approach (19(d)(i))
  CHECK(t_back > 0.0);
  CHECK(t_back < 122.0);                    // the sweep's returns_to_goal
  CHECK_FALSE(loop.nan);
}

TEST_CASE("Rule 19(d)(i): overtaking a ship that crosses towards port from the starboard bow, no port turn across "
          "her bow",
          "[rule19]") {
  // The sweep case thesis-b330-c030-k0.5-power-rv: she 40 m at 27 deg on the
  // starboard bow, 805 m off, heading 30 deg to port of own's course at
  // 3.7 m/s; own overtakes her (rule 13's sector). The exemption of (i) for
  // a vessel being overtaken lets own pass either side of a ship on its
  // course; it does not let own cross ahead of one that crosses its bow.
  const Rule19Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("t1", 715.6, -369.0, deg(30.0), 3.695)});
  thesis_fog_world(w, 2513.0);
  REQUIRE(is_overtaking(w.view.own, w.other(), cfg.overtaking_abaft_beam_rad));
  CHECK(port_turn_crosses_her_bow(w.view, w.other(), 0.0, cfg));
  const Rule19RestrictedVisibility rule(cfg);
  // The turn restriction process() gives on a cycle with own heading psi.
  auto restriction = [&](double psi) {
    std::optional<Situation> sit = rule.start(w.view, w.other());
    REQUIRE(sit);
    w.view.own.heading_rad = psi;
    BehaviorData d;
    rule.process(w.view, w.other(), *sit, d);
    w.view.own.heading_rad = 0.0;
    return d.turn_restrictions.empty() ? TurnRestriction{} : d.turn_restrictions.front();
  };
  CHECK(restriction(0.0).no_port);
  CHECK_FALSE(restriction(0.0).no_starboard);
  // Own's manoeuvre does not swing the test: it is made against the
  // passage course, not own's heading.
  CHECK(restriction(deg(-20.0)).no_port);

  SECTION("about on own's course, or crossing towards starboard, the exemption holds") {
    for (const double heading : {0.0, deg(5.0), deg(-30.0)}) {
      INFO("her heading " << heading);
      w.view.others[0].heading_rad = heading;
      CHECK_FALSE(port_turn_crosses_her_bow(w.view, w.other(), 0.0, cfg));
    }
  }
  SECTION("once she is over on the port side of the passage line a port turn follows behind her: allowed") {
    w.view.others[0].position_m = {715.6, 369.0};
    CHECK_FALSE(port_turn_crosses_her_bow(w.view, w.other(), 0.0, cfg));
  }
  SECTION("the first manoeuvre is a starboard leg round her stern, held from the first cycle") {
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
    INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                  << m.arrival_turn_s << " s, leg " << m.leg_rad);
    REQUIRE_FALSE(m.by_speed);
    REQUIRE(std::isfinite(m.leg_rad));
    CHECK(m.leg_rad < -deg(10.0));
    std::optional<Situation> sit = rule.start(w.view, w.other());
    REQUIRE(sit);
    BehaviorData d0;
    rule.process(w.view, w.other(), *sit, d0);
    REQUIRE(leg_line(d0));
    // On the leg (turned at omega_max) own keeps d_cq from her and passes
    // astern of her: she ends up on own's port side.
    const double d_cq = cfg.close_quarters_m(w.view, w.other());
    for (int i = 0; i < 300; ++i) {
      w.view.own.heading_rad = std::max(m.leg_rad, w.view.own.heading_rad - 0.1 * 0.5);
      advance(w, 0.5);
      CHECK((w.other().position_m - w.view.own.position_m).norm() >= d_cq);
    }
    CHECK(relative_bearing_rad(w.view.own, w.other()) > 0.0);
  }
}

TEST_CASE("Rule 19: the first manoeuvre for a faster ship crossing ahead from abaft the starboard beam",
          "[rule19]") {
  // The sweep case b255-c030-k1.5-rv: she comes up from 102 deg on the
  // starboard side, 30 deg to port of own's course, 1.4 x own's speed, her
  // track crossing ahead of own. 19(d)(ii) forbids the starboard turn; the
  // field's repulsion reached her only at about d_cq, too late for a ship
  // that needs minutes to stop (the deep-sea run passed 775 m apart, 926 m
  // asked). Answered from the first cycle: slow and let her cross ahead, or
  // turn to port, away from her.
  const Rule19Config cfg;
  SECTION("thesis scale: a speed reduction, lifted once resuming keeps d_cq") {
    TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("t1", -164.0, -788.7, deg(30.0), 8.74)});
    thesis_fog_world(w, 2257.0);
    const double d_cq = cfg.close_quarters_m(w.view, w.other());
    REQUIRE(compute_cpa(w.view.own, w.other()).d_cpa_m < d_cq);
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
    INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                  << m.arrival_turn_s << " s, leg " << m.leg_rad);
    REQUIRE(m.by_speed);
    CHECK(m.speed_mps < 6.4);
    const Rule19RestrictedVisibility rule(cfg);
    std::optional<Situation> sit = rule.start(w.view, w.other());
    REQUIRE(sit);
    BehaviorData d0;
    rule.process(w.view, w.other(), *sit, d0);
    CHECK(d0.v_upper_mps == Approx(m.speed_mps));
    bool lifted = false;
    for (int i = 0; i < 400 && !lifted; ++i) {
      w.view.own.speed_mps = m.speed_mps;
      advance(w, 1.0);
      BehaviorData d;
      rule.process(w.view, w.other(), *sit, d);
      CHECK((w.other().position_m - w.view.own.position_m).norm() >= d_cq);
      lifted = !(d.v_upper_mps < 6.4);
    }
    CHECK(lifted);
    CHECK(relative_bearing_rad(w.view.own, w.other()) > -0.5 * kPi);  // she has come forward of the beam
  }
  SECTION("deep-sea scale: some candidate keeps d_cq, and the legs weighed turn to port") {
    // 250 m at 4.8 m/s (7.5 m/s, 0.0086 rad/s, +0.008 / -0.012 m/s^2), she
    // 60 m at 6.56 m/s, 4.7 km off when the situation starts.
    TestWorld w(ship("own", 0, 0, 0.0, 4.8), {ship("t1", -947.0, -4715.0, deg(30.0), 6.557)});
    fog_world(w, 250.0, 7.5, 0.008, -0.012, 0.00857, 60.0, 14842.0);
    REQUIRE(compute_cpa(w.view.own, w.other()).d_cpa_m < cfg.close_quarters_m(w.view, w.other()));
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
    INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                  << m.arrival_turn_s << " s, leg " << m.leg_rad);
    CHECK((std::isfinite(m.back_speed_s) || std::isfinite(m.back_turn_s)));
    if (std::isfinite(m.leg_rad)) CHECK(m.leg_rad > 0.0);
  }
  SECTION("mirrored, from abaft the port beam crossing towards starboard: the legs turn to starboard") {
    TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("t1", -164.0, 788.7, deg(-30.0), 8.74)});
    thesis_fog_world(w, 2257.0);
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
    CHECK((std::isfinite(m.back_speed_s) || std::isfinite(m.back_turn_s)));
    if (std::isfinite(m.leg_rad)) CHECK(m.leg_rad < 0.0);
  }
}

TEST_CASE("Rule 19: the first manoeuvre keeps out of close quarters with the other ships not in sight too",
          "[rule19]") {
  // The sweep case deep_sea-m3-06-rv at its start: 250 m own at 4.8 m/s
  // (7.5 m/s, 0.0086 rad/s, +0.008 / -0.012 m/s^2); a 250 m ship (first of
  // the list) on the port beam 7.2 km off crossing towards starboard, and two
  // 70 m trawlers nearly head-on 7.4 and 9.6 km off. For her alone a
  // reduction to steerage way wins; with the trawlers coming on, holding
  // course at steerage way meets them inside close quarters (the run passed
  // 845 m between the hulls, 926 m asked), so it is out.
  const Rule19Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 4.8), {ship("t2", 297.2, 7222.1, -0.65299, 5.79464)});
  fog_world(w, 250.0, 7.5, 0.008, -0.012, 0.00857, 250.0, 17894.0);
  const Rule19FirstManoeuvre alone = choose_first_manoeuvre(w.view, w.other(), cfg);
  REQUIRE(alone.by_speed);
  w.view.others.push_back(ship("t1", 7343.4, 495.6, -3.03597, 5.25385));
  w.view.others.push_back(ship("t3", 9390.4, 1889.0, -2.82684, 5.06712));
  w.view.others[1].length_m = w.view.others[2].length_m = 70.0;
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
  INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                << m.arrival_turn_s << " s, leg " << m.leg_rad);
  CHECK_FALSE(m.by_speed);
  CHECK(std::isinf(m.back_speed_s));
  SECTION("in sight, the others do not count") {
    w.view.environment.sight_ratio = 1.0;
    CHECK(choose_first_manoeuvre(w.view, w.other(), cfg).by_speed);
  }
}

TEST_CASE("Rule 19: a ship beside own at a steady range, no close quarters developing, does not hold own off its "
          "passage", "[rule19]") {
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  // thesis-m2-11-rv at 200 s: own (40 m) on its starboard alteration at
  // 6.4 m/s, she (40 m, 6.59 m/s) on a near-parallel course 1269 m off,
  // 104 deg on the port side. She draws ahead by 0.2 m/s, so the range
  // closes by centimetres a second (CPA 326 m, but 3000 s away), and she
  // was never "past": (i) and (ii) forbade the port turn back for 160 s.
  TestWorld w(ship("own", 772.9, -973.3, -0.6998, 6.4, VesselType::power_driven, 40, 10),
              {ship("bravo", 1322.3, 171.0, -0.6954, 6.589, VesselType::power_driven, 40, 10)});
  w.goal(2654, 0);
  w.view.environment.sight_ratio = 0.4;
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  REQUIRE(d_cq == Approx(400.0));
  REQUIRE(is_approaching(w.view.own, w.other()));
  REQUIRE(relative_bearing_rad(w.view.own, w.other()) > deg(100));
  REQUIRE_FALSE(past_close_quarters(w.view, w.other(), cfg));  // the range closes
  REQUIRE_FALSE(rule.start(w.view, w.other()));                // but no close quarters within act time
  CHECK(no_close_quarters_developing(w.view, w.other(), cfg, 1045.0));
  Situation s = give_way_situation();
  BehaviorData d;
  rule.process(w.view, w.other(), s, d);
  CHECK(d.turn_restrictions.empty());  // own may turn back for its goal
  CHECK(count_origin(d, "rule19") == 0);  // no line to push it off that way back
  CHECK(std::isinf(d.v_lower_mps));

  SECTION("she closer, on the bow, heading for own (a situation would start): the limits hold") {
    w.view.others[0].position_m = {772.9 + 600.0 * std::cos(-0.6998 + deg(60)),
                                   -973.3 + 600.0 * std::sin(-0.6998 + deg(60))};
    const Vec2 to_own = w.view.own.position_m - w.view.others[0].position_m;
    w.view.others[0].heading_rad = std::atan2(to_own.y(), to_own.x());  // straight at own
    REQUIRE(rule.start(w.view, w.other()));
    CHECK_FALSE(no_close_quarters_developing(w.view, w.other(), cfg, 1045.0));
    BehaviorData d2;
    rule.process(w.view, w.other(), s, d2);
    REQUIRE(d2.turn_restrictions.size() == 1);
    CHECK(d2.turn_restrictions[0].no_port);
    CHECK(count_origin(d2, "rule19") == 1);  // the 19(d) line over her
  }
  SECTION("the way back would pass her within d_cq: the limits hold") {
    w.view.others[0].position_m = {772.9 + 450.0 * std::cos(-0.6998 + deg(104)),
                                   -973.3 + 450.0 * std::sin(-0.6998 + deg(104))};
    REQUIRE_FALSE(rule.start(w.view, w.other()));
    REQUIRE_FALSE(way_back_keeps(w.view, w.other(), cfg.situation, d_cq));
    CHECK_FALSE(no_close_quarters_developing(w.view, w.other(), cfg, 1045.0));
  }
  SECTION("nearer, the way back must keep the closest approach already made") {
    // 1150 m off (inside end_return_far_ratio x d_cq = 1200 m): the way
    // back keeps d_cq, but not the 1150 m already made (she ran beside own).
    w.view.others[0].position_m = {772.9 + 1150.0 * std::cos(-0.6998 + deg(104)),
                                   -973.3 + 1150.0 * std::sin(-0.6998 + deg(104))};
    REQUIRE_FALSE(rule.start(w.view, w.other()));
    REQUIRE(way_back_keeps(w.view, w.other(), cfg.situation, d_cq));
    REQUIRE_FALSE(way_back_keeps(w.view, w.other(), cfg.situation, 1150.0));
    CHECK(no_close_quarters_developing(w.view, w.other(), cfg, std::numeric_limits<double>::quiet_NaN()));
    CHECK_FALSE(no_close_quarters_developing(w.view, w.other(), cfg, 1150.0));
  }
  SECTION("inside d_cq: the limits hold") {
    w.view.others[0].position_m = {772.9 + 350.0 * std::cos(-0.6998 + deg(104)),
                                   -973.3 + 350.0 * std::sin(-0.6998 + deg(104))};
    CHECK_FALSE(no_close_quarters_developing(w.view, w.other(), cfg, 1045.0));
  }
}

TEST_CASE("Rule 19, closed loop: ships crossing from the port bow, one left beside own at a steady range, own "
          "comes back to its passage", "[rule19][closed_loop]") {
  // The sweep case thesis-m2-11-rv with the whole local planner: own 40 m
  // east at 6.4 m/s, goal 2654 m ahead; t1 (20 m) 20 deg on the port bow at
  // 5.1 m/s (CPA 20 m in 63 s), t2 (40 m) 73 deg on the port bow at 6.6 m/s
  // on a course 40 deg south of east (CPA 11 m in 240 s). After its
  // starboard alteration own ran beside t2, 1269 m off at a steady range,
  // until 360 s: the goal at 679 s, 631 s allowed.
  const NavMesh mesh({rect(-4670, -2970, 4670, 2970)});
  const Vec2 goal(2654, 0);
  ClosedLoop<PotentialFieldCombiner> loop(mesh, goal);
  thesis_fog(loop, {631.1, 232.7}, -2.40548, 5.05603, 20.0, 6.0);
  Traffic t2;
  t2.name = "t2";
  t2.pos = {310.5, 1015.4};
  t2.psi = -0.695419;
  t2.v = 6.58926;
  t2.length = 40.0;
  t2.beam = 10.0;
  loop.traffic.push_back(t2);
  TestShip s;
  s.v = 6.4;
  loop.run(s, 6310);  // 631 s, the sweep's limit for the passage
  INFO("arrived at " << loop.arrived_t << " s, closest " << loop.min_centre_distance << " m");
  CHECK(loop.arrived_t > 0.0);
  CHECK(loop.min_centre_distance > 200.0);  // half d_cq (5 x 80 m)
  CHECK_FALSE(loop.nan);
}

TEST_CASE("Rule 19: no close quarters developing is held as one turn back while the way back keeps its limit",
          "[rule19]") {
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  // Own 40 m heading 40 deg to starboard of its goal course (east) at 6.4
  // m/s; she (40 m) stopped 680 m off on that heading's starboard side:
  // on the present heading she comes within d_cq (a situation would
  // start), on the way back east she stays 530 m off.
  TestWorld w(ship("own", 0, 0, deg(-40.0), 6.4, VesselType::power_driven, 40, 10),
              {ship("bravo", 400, -550, 0.0, 0.0, VesselType::power_driven, 40, 10)});
  w.goal(3000, 0);
  w.view.environment.sight_ratio = 0.4;
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  REQUIRE(d_cq == Approx(400.0));
  REQUIRE(rule.start(w.view, w.other()));
  REQUIRE(way_back_keeps(w.view, w.other(), cfg.situation, d_cq));
  CHECK_FALSE(no_close_quarters_developing(w.view, w.other(), cfg, std::numeric_limits<double>::quiet_NaN()));
  SECTION("not clear before: not started half-way round") {
    Rule19State st;
    CHECK_FALSE(held_clear(w.view, w.other(), cfg, std::numeric_limits<double>::quiet_NaN(), st));
  }
  SECTION("clear since an earlier cycle: held, the way back keeps its limit") {
    Rule19State st;
    st.clear_limit_m = d_cq;
    CHECK(held_clear(w.view, w.other(), cfg, std::numeric_limits<double>::quiet_NaN(), st));
    SECTION("... no longer once the way back would pass her inside it") {
      w.view.others[0].position_m = {400, -250};
      REQUIRE_FALSE(way_back_keeps(w.view, w.other(), cfg.situation, d_cq));
      CHECK_FALSE(held_clear(w.view, w.other(), cfg, std::numeric_limits<double>::quiet_NaN(), st));
      CHECK(std::isnan(st.clear_limit_m));
    }
  }
}

TEST_CASE("Rule 19: the leg's way back keeps the closest approach made, d_cq only when it overtakes her beside "
          "her track",
          "[rule19]") {
  // thesis-b345-c030-k0.5-restricted-rv at 160 s: own (overtaking her at
  // the first cycle) on its 45 deg leg, the closest approach (601 m) made
  // with her on the port side; she (2.3 m/s, heading 30 deg) draws
  // north-east, and the straight way back to the goal overtakes her
  // without crossing her track, keeping 485 m: more than the field's reach
  // (d_cq 400 m + 60 m), less than 601 m. The leg may end (before: held to
  // 220 s, back 151 s after the closest approach).
  const Rule19Config cfg;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    TestWorld w(ship("own", 733.3, -707.7, -deg(45.0), 6.4), {ship("t1", 1096.8, -38.3, deg(30.0), 2.34256)});
    thesis_fog_world(w, 2257.0);
    const double reach = cfg.field_reach_m(w.view, w.other());
    INFO("reach " << reach);
    CHECK(reach < 485.0);
    CHECK(leg_may_end(w.view, w.other(), cfg, -deg(45.0), 6.4, 601.0, true));
    // A ship own does not overtake: the closest approach made is kept up to
    // the situation's end distance (480 m), which 485 m keeps as well.
    CHECK(leg_may_end(w.view, w.other(), cfg, -deg(45.0), 6.4, 601.0, false));
    // Not while the way back comes inside the reach (at 150 s: 454 m).
    TestWorld w150(ship("own", 688.1, -662.5, -deg(45.0), 6.4), {ship("t1", 1076.5, -50.0, deg(30.0), 2.34256)});
    thesis_fog_world(w150, 2257.0);
    CHECK_FALSE(leg_may_end(w150.view, w150.other(), cfg, -deg(45.0), 6.4, 601.0, true));
  }
  // thesis-b015-c300-k0.5-power-rv at 220 s: the way back to the goal
  // crosses ahead of her (1.7 m/s, heading -60 deg), 494 m at its closest,
  // less than the 638 m already made but more than the situation's end
  // distance (end_clear_ratio x d_cq = 480 m), where rule 19 holds her past
  // and clear: no close quarters develop, the leg may end, overtaking or
  // not (before: held to 318 s, back 244 s after the closest approach).
  {
    TestWorld w(ship("own", 1005.0, -979.0, -deg(45.0), 6.4), {ship("t1", 964.0, -116.0, -deg(60.0), 1.71487)});
    thesis_fog_world(w, 2017.0);
    INFO("end distance " << cfg.way_back_clear_m(w.view, w.other()));
    CHECK(cfg.way_back_clear_m(w.view, w.other()) == Approx(480.0));
    CHECK(leg_may_end(w.view, w.other(), cfg, -deg(45.0), 6.4, 638.0, true));
    CHECK(leg_may_end(w.view, w.other(), cfg, -deg(45.0), 6.4, 638.0, false));
    // Without a closest approach to keep, the reach alone: it may end.
    CHECK(leg_may_end(w.view, w.other(), cfg, -deg(45.0), 6.4, nan, false));
  }
  // The same at 190 s: the way back would pass her at about 433 m, inside
  // the end distance and the field's reach (460 m): the leg is held,
  // whatever closest approach was made.
  {
    TestWorld w(ship("own", 870.0, -843.0, -deg(45.0), 6.4), {ship("t1", 939.3, -72.2, -deg(60.0), 1.71487)});
    thesis_fog_world(w, 2017.0);
    CHECK_FALSE(leg_may_end(w.view, w.other(), cfg, -deg(45.0), 6.4, 638.0, false));
    CHECK_FALSE(leg_may_end(w.view, w.other(), cfg, -deg(45.0), 6.4, 470.0, false));
  }
}

TEST_CASE("Rule 19: the way back keeps the closest approach made only up to the situation's end distance",
          "[rule19]") {
  // thesis-b075-c300-k1.5-restricted-rv at 100 s: own on its 90 deg leg
  // south; she (9.6 m/s, heading -60 deg), fast from the port side, crossed
  // astern of own and draws off to the south-east. The "closest approach
  // made", 754 m, is the range at 15 s, before own's turn had taken effect.
  // The way back to the goal crosses astern of her at about 520 m: past and
  // clear of close quarters (d_cq 400 m, the end distance 480 m), so own
  // turns back now, with 480 m the limit its way back keeps (before: 754 m,
  // held on the leg to 150 s, the goal 16 s late).
  const Rule19Config cfg;
  TestWorld w(ship("own", 64.0, -603.0, -deg(90.0), 6.4), {ship("t1", 0.0, 0.0, -deg(60.0), 9.6)});
  thesis_fog_world(w, 1777.0);
  // She 865 m off on own's port quarter, as in the run.
  w.view.others[0].position_m = w.view.own.position_m + 865.0 * heading_vector(-deg(90.0) + deg(135.5));
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  INFO("d_cq " << d_cq);
  CHECK(d_cq == Approx(400.0));
  CHECK(past_close_quarters(w.view, w.other(), cfg));
  Rule19State st;
  CHECK(on_way_back(w.view, w.other(), cfg, 754.0, true, st));
  CHECK(st.way_back_limit_m == Approx(1.2 * d_cq));
  // A closest approach made inside the end distance is kept.
  Rule19State st2;
  on_way_back(w.view, w.other(), cfg, 430.0, true, st2);
  CHECK(st2.way_back_limit_m == Approx(430.0));
}


namespace {

// The runaway (let_her_draw_ahead()): she is past her closest approach,
// the way back across her bow, and running on does not draw own clear.
void check_runaway(const TestWorld& w, const Rule19Config& cfg) {
  REQUIRE_FALSE(is_approaching(w.view.own, w.other()));
  REQUIRE_FALSE(past_close_quarters(w.view, w.other(), cfg));  // the way back crosses her bow
  CHECK_FALSE(draw_clear(w.view, w.other(), cfg));             // running on does not draw own clear
  CHECK(let_her_draw_ahead(w.view, w.other(), cfg, false));
}

// A fall back turned away from her, to starboard with her and the way back
// on the port side, slower than she, keeping her at d_cpa_max or more.
void check_falls_back_to_starboard(const Rule19FallBack& f, const TestWorld& w, const Rule19Config& cfg) {
  REQUIRE(std::isfinite(f.heading_rad));
  CHECK(f.speed_mps < w.other().speed_mps);
  CHECK(normalize_angle(f.heading_rad - w.view.own.heading_rad) < 0.0);
  CHECK(f.side > 0.0);
  CHECK(f.min_range_m >= cfg.situation.d_cpa_max_m(w.view, w.other()) - 1e-6);
}

// The situation with her started and processed twice (the first cycle
// chooses the first manoeuvre); d holds the second cycle's data.
Situation processed_twice(const Rule19RestrictedVisibility& rule, const TestWorld& w, BehaviorData& d) {
  std::optional<Situation> s0 = rule.start(w.view, w.other());
  Situation s = s0 ? *s0 : give_way_situation();
  BehaviorData d0;
  rule.process(w.view, w.other(), s, d0);
  rule.process(w.view, w.other(), s, d);
  return s;
}

}  // namespace

TEST_CASE("Rule 19: own ahead of a ship on its quarter on about her course and speed falls back so she draws ahead",
          "[rule19]") {
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  // The sweep's thesis-m2-12-rv at 54 s (main 1bcfc78): own (40 m, 6.4
  // m/s) has turned 133 deg to starboard for two ships and runs on about
  // the course and speed of "bravo" (40 m, 5.94 m/s), who is 450 m off
  // nearly dead astern, a little on the port quarter; the goal lies 160 deg
  // to port, so the way back crosses her bow.
  TestWorld w(ship("own", 120.8, -271.0, -2.3083, 6.4, VesselType::power_driven, 40, 10),
              {ship("bravo", 424.1, 62.8, -2.22438, 5.93953, VesselType::power_driven, 40, 10)});
  w.goal(1677, 0);
  w.view.environment.sight_ratio = 0.4;
  const double b = relative_bearing_rad(w.view.own, w.other());
  REQUIRE(std::abs(b) > deg(170));  // about dead astern
  check_runaway(w, cfg);

  const Rule19FallBack f = choose_fall_back(w.view, w.other(), cfg);
  check_falls_back_to_starboard(f, w, cfg);  // no closer than 240 m predicted
  CHECK(f.back_s > 0.0);

  SECTION("process: held as an upper speed limit and a course line, (ii) on her held side") {
    BehaviorData d;
    Situation s = processed_twice(rule, w, d);
    const Rule19State* st = rule_state<Rule19State>(s);
    REQUIRE(st);
    REQUIRE(st->fall_back);
    CHECK(d.v_upper_mps == Approx(st->fall_back_mps));
    CHECK(d.v_upper_mps < w.other().speed_mps);
    CHECK(count_origin(d, "rule19") >= 2);  // the line over her and the fall back's course line
    bool no_port = false, no_starboard = false;
    for (const TurnRestriction& t : d.turn_restrictions) {
      no_port = no_port || t.no_port;
      no_starboard = no_starboard || t.no_starboard;
    }
    CHECK(no_port);             // not back towards her yet
    CHECK_FALSE(no_starboard);  // the turn away is free, whatever the sign of her bearing astern
    // Her bearing flips to the other side of dead astern: the side held.
    w.view.own.heading_rad += 2.0 * (kPi - std::abs(b)) * (b > 0.0 ? 1.0 : -1.0) + deg(0.5) * (b > 0.0 ? 1.0 : -1.0);
    BehaviorData d2;
    rule.process(w.view, w.other(), s, d2);
    bool port2 = false, starboard2 = false;
    for (const TurnRestriction& t : d2.turn_restrictions) {
      port2 = port2 || t.no_port;
      starboard2 = starboard2 || t.no_starboard;
    }
    CHECK(port2);
    CHECK_FALSE(starboard2);
  }
  SECTION("process: the turn away onto the fall back's heading is free once her bearing leaves dead astern") {
    // The turn to starboard itself swings her bearing from just to port of
    // dead astern onto the starboard quarter; (ii) read on that bearing
    // forbade the rest of the turn, and own came round at about 0.5 deg/s.
    REQUIRE(normalize_angle(f.heading_rad - w.view.own.heading_rad) < -deg(60.0));
    std::optional<Situation> s0 = rule.start(w.view, w.other());
    Situation s = s0 ? *s0 : give_way_situation();
    BehaviorData d0;
    rule.process(w.view, w.other(), s, d0);
    BehaviorData d1;
    rule.process(w.view, w.other(), s, d1);
    REQUIRE(rule_state<Rule19State>(s)->fall_back);
    const auto turns = [&](double alteration_rad, bool& no_port, bool& no_starboard) {
      const double psi0 = w.view.own.heading_rad;
      w.view.own.heading_rad = psi0 + alteration_rad;
      REQUIRE_FALSE(past_close_quarters(w.view, w.other(), cfg));
      BehaviorData d;
      rule.process(w.view, w.other(), s, d);
      w.view.own.heading_rad = psi0;
      REQUIRE(rule_state<Rule19State>(s)->fall_back);
      no_port = no_starboard = false;
      for (const TurnRestriction& r : d.turn_restrictions) {
        no_port = no_port || r.no_port;
        no_starboard = no_starboard || r.no_starboard;
      }
    };
    bool no_port = false, no_starboard = false;
    turns(-deg(30.0), no_port, no_starboard);  // a third of the way round: she 28 deg off dead astern to starboard
    REQUIRE(std::abs(relative_bearing_rad(w.view.own.position_m, w.view.own.heading_rad - deg(30.0),
                                          w.other().position_m)) < kPi - cfg.abeam_sector_rad);
    CHECK(no_port);             // not back towards the goal side, where she was
    CHECK_FALSE(no_starboard);  // the rest of the turn away is free
    // Past the fall back's heading she is on the starboard beam: (ii) binds
    // again, no further turn towards her.
    turns(normalize_angle(f.heading_rad - w.view.own.heading_rad) - deg(10.0), no_port, no_starboard);
    CHECK(no_starboard);
  }
  SECTION("over once the way back keeps d_cq, or she makes no more than steerage way") {
    CHECK(fall_back_over(w.view, w.other(), cfg, true, f.speed_mps));
    CHECK_FALSE(fall_back_over(w.view, w.other(), cfg, false, f.speed_mps));
    CHECK(fall_back_over(w.view, w.other(), cfg, false, 6.4));  // at own's speed she does not draw ahead
    w.view.others[0].speed_mps = steerage_speed_mps(w.view, cfg);
    CHECK(fall_back_over(w.view, w.other(), cfg, false, f.speed_mps));
  }
  SECTION("not while own's turn away is still under way") {
    w.view.own.turn_rate_radps = -0.05;  // half the rate of a 40 m craft
    CHECK_FALSE(let_her_draw_ahead(w.view, w.other(), cfg, false));
  }
  SECTION("not with the goal on the other side: the way back turns away from her") {
    w.goal(120.8 + 2000.0 * std::cos(-2.3083 - 0.5), -271.0 + 2000.0 * std::sin(-2.3083 - 0.5));
    CHECK_FALSE(let_her_draw_ahead(w.view, w.other(), cfg, false));
  }
  SECTION("not for a slower ship: own draws clear by its speed (draw_clear)") {
    w.view.others[0].speed_mps = 3.0;
    CHECK_FALSE(let_her_draw_ahead(w.view, w.other(), cfg, false));
  }
}

TEST_CASE("Rule 19: a ship abeam at a steady range, the way back across her bow: at her closest approach, own "
          "falls back so she draws ahead",
          "[rule19]") {
  const Rule19Config cfg;
  // thesis-m2-03-rv at 160 s: own on -67.1 deg at 4.5 m/s (its turn-in
  // speed), t2 1209 m off 93.5 deg on the port beam on -68.8 deg at 3.47 m/s;
  // the range closes at 0.04 m/s and the way back to the goal crosses her bow
  // inside d_cq (400 m).
  TestWorld w(ship("own", 12.05, -442.07, -1.17125, 4.5, VesselType::power_driven, 40, 10),
              {ship("bravo", 1095.07, 94.89, -1.20119, 3.47005, VesselType::power_driven, 40, 10)});
  w.own_class.v_max_mps = 10.0;
  w.own_class.omega_max_radps = 0.1;
  w.own_class.a_max_mps2 = 0.5;
  w.goal(2260, 0);
  w.view.environment.sight_ratio = 0.4;
  REQUIRE(is_approaching(w.view.own, w.other()));
  REQUIRE(range_rate_mps(w.view.own.position_m, w.view.own.velocity_mps(), w.other().position_m,
                         w.other().velocity_mps()) > -0.1);
  REQUIRE_FALSE(past_close_quarters(w.view, w.other(), cfg));  // the way back crosses her bow
  // Closing by centimetres a second, the closest approach on present
  // courses far beyond d_cq: she is at her closest approach now.
  CHECK(past_closest_approach(w.view, w.other(), cfg));
  CHECK_FALSE(draw_clear(w.view, w.other(), cfg));  // she is about as fast as own: running on does not clear her
  CHECK(let_her_draw_ahead(w.view, w.other(), cfg, false));
  SECTION("not when she closes into close quarters") {
    w.view.others[0].heading_rad = -2.086;  // at 8 m/s on a collision course
    w.view.others[0].speed_mps = 8.0;
    REQUIRE(compute_cpa(w.view.own, w.other()).d_cpa_m < 50.0);
    CHECK_FALSE(past_closest_approach(w.view, w.other(), cfg));
    CHECK_FALSE(let_her_draw_ahead(w.view, w.other(), cfg, false));
  }
}

TEST_CASE("Rule 19: a slower ship on the quarter beyond the situation's end distance, holding own off its way "
          "back: own falls back so she draws ahead",
          "[rule19]") {
  // The sweep's thesis-m3-04-rv at 21 s (main ed4a4d0): own (40 m, 6.4 m/s)
  // has turned 54 deg to starboard for two ships crossing from port; t2
  // (40 m, 5.3 m/s) is 820 m off on the port quarter, on about own's course,
  // the range opening. The goal lies to port, across her bow. At ed4a4d0 own
  // ran on 380 s on this heading (her range opening at 1.2 m/s) before the
  // straight way back cleared her, and ended 340 m short of its goal.
  TestWorld w(ship("own", 98.7, -84.5, -0.942666, 6.4, VesselType::power_driven, 40, 10),
              {ship("t2", 543.9, 605.9, -0.837544, 5.3035, VesselType::power_driven, 40, 10)});
  w.view.environment.sight_ratio = 0.4;
  w.goal(2793, 0);
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  REQUIRE(relative_bearing_rad(w.view.own, w.other()) > 0.5 * kPi);  // abaft the port beam
  const double range = (w.other().position_m - w.view.own.position_m).norm();
  REQUIRE(range > cfg.situation.end_clear_ratio * cfg.close_quarters_m(w.view, w.other()));  // beyond the end distance
  // She holds own off its way back at this range too: weighed as near her.
  check_runaway(w, cfg);

  const Rule19FallBack f = choose_fall_back(w.view, w.other(), cfg);
  CHECK_FALSE(f.hold_on);  // falling back beats holding course and speed
  check_falls_back_to_starboard(f, w, cfg);

  // process() takes it, as an upper speed limit below her speed.
  BehaviorData data;
  Situation sit = processed_twice(rule, w, data);
  CHECK(data.v_upper_mps < w.other().speed_mps);
  REQUIRE(rule_state<Rule19State>(sit));
  CHECK(rule_state<Rule19State>(sit)->fall_back);
}

TEST_CASE("Rule 19: a fall back chosen before the turn away is held: its end test reads the fall back's heading",
          "[rule19]") {
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  // The sweep's thesis-m3-09-rv at 215.3 s (main e85deb3): own (40 m) runs
  // south at 5.3 m/s, steady on -96 deg after its turns for three ships;
  // "bravo" (40 m, 3.85 m/s) 985 m off on the port quarter on about own's
  // course (-104 deg); the goal lies far to port, across her bow. Own falls
  // back 90 deg to starboard, slower than she: on that heading she draws
  // ahead. On own's present heading, before the turn, own at the fall
  // back's speed still makes more along her course than she does: the end
  // test read that heading, ended the fall back in the next cycle, and own
  // ran on beside her 985 m off for 340 s (3596 m short at the end).
  TestWorld w(ship("own", -682.99, -742.78, -1.67974, 5.30022, VesselType::power_driven, 40, 10),
              {ship("bravo", 277.09, -522.35, -1.81475, 3.84804, VesselType::power_driven, 40, 10)});
  w.goal(2339, 0);
  w.view.environment.sight_ratio = 0.4;
  REQUIRE(let_her_draw_ahead(w.view, w.other(), cfg, false));
  const Rule19FallBack f = choose_fall_back(w.view, w.other(), cfg);
  REQUIRE(std::isfinite(f.heading_rad));
  REQUIRE(normalize_angle(f.heading_rad - w.view.own.heading_rad) < -deg(60.0));  // to starboard, still to come
  CHECK(f.side > 0.0);
  CHECK(f.min_range_m >= cfg.situation.d_cpa_max_m(w.view, w.other()) - 1e-6);
  // Faster than she, but across her course: she draws ahead along it.
  CHECK(f.speed_mps * std::cos(normalize_angle(f.heading_rad - w.other().heading_rad)) < w.other().speed_mps);
  const double own_along_her_now = f.speed_mps * std::cos(normalize_angle(w.view.own.heading_rad - w.other().heading_rad));
  REQUIRE(own_along_her_now > w.other().speed_mps);  // before the turn she does not draw ahead

  // The situation after its first manoeuvre and the fall back's choice.
  const auto falling_back = [&]() {
    BehaviorData d;
    Situation s = processed_twice(rule, w, d);  // the first manoeuvre, then the fall back
    REQUIRE(rule_state<Rule19State>(s)->fall_back);
    return s;
  };

  SECTION("fall_back_over(): not over on the fall back's heading, over on own's present one") {
    CHECK_FALSE(fall_back_over(w.view, w.other(), cfg, false, f.speed_mps, f.heading_rad));
    CHECK(fall_back_over(w.view, w.other(), cfg, false, f.speed_mps));  // a fall back holding course
    CHECK(fall_back_over(w.view, w.other(), cfg, true, f.speed_mps, f.heading_rad));  // lifted: the way back free
  }
  SECTION("process: held from cycle to cycle while own has not yet come round") {
    Situation s = falling_back();
    const double chosen_rad = rule_state<Rule19State>(s)->fall_back_rad;
    // Own comes round to starboard at the rate of a 40 m craft (0.1 rad/s).
    w.view.own.turn_rate_radps = -0.1;
    for (int i = 0; i < 5; ++i) {
      advance(w, 0.1);
      w.view.own.heading_rad -= 0.01;
      BehaviorData d;
      rule.process(w.view, w.other(), s, d);
      const Rule19State* st = rule_state<Rule19State>(s);
      REQUIRE(st->fall_back);
      CHECK(st->fall_back_rad == Approx(chosen_rad));  // the same decision, not one chosen afresh
      CHECK(d.v_upper_mps == Approx(st->fall_back_mps));
    }
  }
  SECTION("process: held when own's first degrees of the turn away make her seem past close quarters") {
    Situation s = falling_back();
    // The next tick of the run: 0.57 deg into the turn to starboard, 0.04
    // m/s slower. The straight way back now keeps d_cq (past close
    // quarters), not the field's reach the fall back was chosen to give her.
    w.view.t_s += 0.1;
    w.view.own.position_m = Vec2(-683.05, -743.31);
    w.view.own.heading_rad = -1.68974;
    w.view.own.speed_mps = 5.25897;
    w.view.own.turn_rate_radps = -0.1;
    w.view.others[0].position_m = Vec2(276.99, -522.73);
    REQUIRE(past_close_quarters(w.view, w.other(), cfg));
    CHECK_FALSE(fall_back_way_back_free(w.view, w.other(), cfg));
    BehaviorData d;
    rule.process(w.view, w.other(), s, d);
    CHECK(rule_state<Rule19State>(s)->fall_back);
    CHECK(d.v_upper_mps == Approx(rule_state<Rule19State>(s)->fall_back_mps));
  }
  SECTION("process: over when own does not come round to the fall back's heading (another ship holds the turn)") {
    Situation s = falling_back();
    w.view.own.turn_rate_radps = 0.05;  // turning to port, away from the fall back's heading
    advance(w, 0.1);
    w.view.own.heading_rad += 0.005;
    BehaviorData d;
    rule.process(w.view, w.other(), s, d);
    CHECK_FALSE(rule_state<Rule19State>(s)->fall_back);
  }
  SECTION("fall_back_way_back_free(): once she has drawn ahead, the straight way back keeps the field's reach") {
    // 150 s on, own on the fall back's heading at its speed: she is well
    // ahead of own's way back across her track.
    w.view.own.heading_rad = f.heading_rad;
    w.view.own.speed_mps = f.speed_mps;
    advance(w, 150.0);
    CHECK(fall_back_way_back_free(w.view, w.other(), cfg));
  }
}

TEST_CASE("Rule 19: a ship coming up from astern that passes clear while own holds on: no fall back",
          "[rule19]") {
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  // The sweep's coastal-m2-08-rv at 450 s (main 94d222c: 446.6 s): own (90 m
  // coaster, 3.84 m/s) heading about south after its 60 deg leg; "t1" (30 m
  // sailing, 4.11 m/s) 625 m off nearly dead astern on a course 20 deg to
  // starboard of own's, drawing past on own's starboard side; the goal
  // (4599, 0) to port, so the way back crosses her bow. At main own slowed
  // to 3.18 m/s: she passed at 580 m (d_cq 600 m), and own was 273 s late.
  // Held on, she passes at 625 m and the way back is free sooner.
  TestWorld w(ship("own", 947.54, -1339.77, -1.52053, 3.84, VesselType::power_driven, 90, 15),
              {ship("t1", 916.38, -715.45, -1.8925, 4.1096, VesselType::sailing, 30, 7)});
  fog_world(w, 90.0, 6.0, 0.03, -0.045, 0.0222222, 30.0, 4599.0);
  const bool past = past_close_quarters(w.view, w.other(), cfg);
  REQUIRE(let_her_draw_ahead(w.view, w.other(), cfg, past));  // the runaway's test holds
  const Rule19FallBack f = choose_fall_back(w.view, w.other(), cfg);
  CHECK(f.hold_on);
  CHECK_FALSE(std::isfinite(f.heading_rad));
  CHECK(f.min_range_m >= cfg.situation.d_cpa_max_m(w.view, w.other()) - 1e-6);
  CHECK(fall_back_note(f, "t1", w.view.own.heading_rad).find("hold course and speed for t1") == 0);

  // process(): no speed limit and no fall back course line; own holds on.
  std::optional<Situation> s0 = rule.start(w.view, w.other());
  Situation s = s0 ? *s0 : give_way_situation();
  mutable_rule_state<Rule19State>(s).chosen = true;  // its first manoeuvre (the leg) is over
  BehaviorData d;
  rule.process(w.view, w.other(), s, d);
  CHECK_FALSE(rule_state<Rule19State>(s)->fall_back);
  CHECK(std::isinf(d.v_upper_mps));
  CHECK(s.note.find("hold course and speed for t1") == 0);

  SECTION("a ship that holding on would keep beside own: the fall back is made") {
    // As coastal-m2-12-rv at 1195.9 s: "t2" (90 m, not under command,
    // 2.84 m/s) 910 m off on the port quarter on about own's course, a
    // little slower; held on, the way back is free only after some 1400 s,
    // turned away and slowed after 170 s.
    TestWorld b(ship("own", 3031.1, -1550.2, -1.22138, 3.1764, VesselType::power_driven, 90, 15),
                {ship("t2", 3730.6, -971.0, -1.0627, 2.83697, VesselType::not_under_command, 90, 15)});
    fog_world(b, 90.0, 6.0, 0.03, -0.045, 0.0222222, 90.0, 5735.0);
    REQUIRE(let_her_draw_ahead(b.view, b.other(), cfg, past_close_quarters(b.view, b.other(), cfg)));
    const Rule19FallBack g = choose_fall_back(b.view, b.other(), cfg);
    CHECK_FALSE(g.hold_on);
    CHECK(std::isfinite(g.heading_rad));
  }
}

TEST_CASE("Rule 19, closed loop: the runaway: own falls back, lets her draw ahead and heads for its goal",
          "[rule19][closed_loop]") {
  // thesis-m2-12-rv from 50 s with the whole local planner and t1 alone:
  // at main own ran on ahead of her on her course, 458-515 m ahead, for
  // 440 s and ended 3954 m short of its goal.
  const NavMesh mesh({rect(-2520, -4420, 2520, 4420)});
  ClosedLoop<PotentialFieldCombiner> loop(mesh, {1677, 0});
  thesis_fog(loop, {438.5, 81.6}, -2.22438, 5.93953, 40.0, 10.0);
  TestShip s;
  s.pos = {137.9, -252.0};
  s.psi = -2.2757;
  s.v = 6.4;
  const TestShip end = loop.run(s, 4400);
  const double to_goal = (Vec2(1677, 0) - end.pos).norm();
  INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") psi " << end.psi << " v " << end.v << " to goal "
               << to_goal << " min speed " << loop.min_speed_moving << " min centre d "
               << loop.min_centre_distance);
  CHECK(loop.min_centre_distance > 240.0);  // d_cpa_max kept: she passed clear
  CHECK(loop.min_speed_moving < 5.9);       // slowed below her speed: she drew ahead
  CHECK(to_goal < 1000.0);                  // on its way (1677 m at the start of the sweep case)
  CHECK_FALSE(loop.nan);
}

TEST_CASE("Rule 19: with no first manoeuvre clear of every ship not in sight, a reduction keeping them all at "
          "d_cpa_max is made and the ship that decided it named", "[rule19]") {
  const Rule19Config cfg;
  SECTION("thesis-m3-07-rv at its start: holding course slowed keeps every ship at d_cpa_max") {
    // Own 40 m at 6.4 m/s east, goal 2276 m ahead; t2 (40 m, 3.66 m/s) on
    // the starboard bow crossing slowly towards port, t1 (15 m yacht,
    // 9.29 m/s) from the starboard quarter heading north, t3 (15 m yacht,
    // 7.21 m/s) from the port bow heading south.
    TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("t2", 554.3, -272.1, 0.426348, 3.6648)});
    thesis_fog_world(w, 2276.0);
    w.view.others.push_back(ship("t1", 406.3, -585.5, 1.5822, 9.29104));
    w.view.others.push_back(ship("t3", 827.2, 754.1, -1.78261, 7.21024));
    w.view.others[1].length_m = w.view.others[2].length_m = 15.0;
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
    INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s at " << m.speed_mps << " m/s, turn "
                  << m.back_turn_s << " + " << m.arrival_turn_s << " s, leg " << m.leg_rad << ", worst "
                  << m.worst_ratio << " (" << m.worst_ship << ")");
    REQUIRE(m.fallback);
    REQUIRE(m.by_speed);
    CHECK(std::isfinite(m.back_speed_s));
    CHECK(m.speed_mps < 6.4);
    CHECK(m.worst_ratio >= 1.0);
    CHECK((m.worst_ship == "t1" || m.worst_ship == "t2" || m.worst_ship == "t3"));
    const std::string note = first_manoeuvre_note(m, "t2", 0.0);
    CHECK(note.find("first manoeuvre for t2: hold course at") != std::string::npos);
    CHECK(note.find("decided by " + m.worst_ship) != std::string::npos);
    SECTION("in sight the others do not count: no fallback") {
      w.view.environment.sight_ratio = 1.0;
      CHECK_FALSE(choose_first_manoeuvre(w.view, w.other(), cfg).fallback);
    }
  }
  SECTION("thesis-m3-04-rv at its start: no reduction keeps them all at d_cpa_max, nothing is chosen") {
    // Own as above, goal 2793 m ahead; t1 (15 m sailing, 8.81 m/s) 917 m
    // off on the port bow crossing towards starboard, t2 and t3 (40 m) from
    // the port bow and beam crossing too. Steerage way is predicted to
    // come within 0.55 d_cpa_max of t1, a 90 deg leg kept 1.4 d_cpa_max but
    // held own 1.4 km off its track: the field answers, as before.
    TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("t1", 854.0, 334.5, -2.55956, 8.81185)});
    thesis_fog_world(w, 2793.0);
    w.view.others[0].length_m = 15.0;
    w.view.others.push_back(ship("t2", 469.0, 689.0, -0.837544, 5.3035));
    w.view.others.push_back(ship("t3", -419.8, 763.1, -0.363717, 8.40757));
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
    CHECK_FALSE(m.fallback);
    CHECK_FALSE(m.by_speed);
    CHECK(std::isinf(m.back_speed_s));
    CHECK_FALSE(std::isfinite(m.leg_rad));
    CHECK(first_manoeuvre_note(m, "t1", 0.0).empty());
    const Rule19RestrictedVisibility rule(cfg);
    std::optional<Situation> sit = rule.start(w.view, w.other());
    REQUIRE(sit);
    BehaviorData d;
    rule.process(w.view, w.other(), *sit, d);
    CHECK(sit->note.empty());
    CHECK(std::isinf(d.v_upper_mps));
  }
}

namespace {
// thesis-m3-11-rv of seed 2027 at its start: own 40 m at 6.4 m/s east, goal
// 2351 m ahead; t1 (40 m, restricted) 5 deg on the starboard bow nearly
// head-on (CPA 45 m in 63 s), t2 (40 m) from the starboard quarter
// overtaking (CPA 26 m in 192 s), t3 (40 m, nuc) from 43 deg on the
// starboard bow crossing towards port (CPA 28 m in 89 s).
struct ThreeInFog {
  TestWorld w;
  ThreeInFog() : w(ship("own", 0, 0, 0.0, 6.4), {ship("t1", 848.6, -74.4, 3.07513, 7.14651)}) {
    thesis_fog_world(w, 2351.0);
    w.view.others.push_back(ship("t2", -381.4, -503.0, 0.289878, 8.85472));
    w.view.others.push_back(ship("t3", 787.3, -731.4, 1.83271, 8.7835));
    for (ShipSnapshot& o : w.view.others) o.length_m = 40.0;
  }
};
}  // namespace

TEST_CASE("Rule 2(b): every alteration forbidden in fog and stopping leaves the ship ahead in close quarters: "
          "the departure that keeps every ship farthest", "[rule19]") {
  const Rule19Config cfg;
  ThreeInFog f;
  const ShipSnapshot& t1 = f.w.other(0);
  // 19(d)(i) forbids port for t1 (and t3), (ii) starboard for t2 on the
  // starboard quarter.
  const Rule19Turns turns = rule19_forbidden_turns(f.w.view, t1, cfg);
  REQUIRE(turns.no_port);
  REQUIRE_FALSE(turns.no_starboard);
  CHECK(rule19_forbidden_turns(f.w.view, f.w.other(1), cfg).no_starboard);
  const Rule19Departure d = choose_departure(f.w.view, t1, cfg, turns);
  INFO("leg " << d.leg_rad << " score " << d.score << " stop " << d.stop_score << " worst " << d.worst_ship);
  // Stopped on her track, she still comes within 0.4 d_cq (her hull 116 m
  // off own's, under half the passing distance, 120 m); every starboard
  // leg runs into t2 or t3 (worse than stopping); a port leg keeps all
  // three at d_cq or more.
  CHECK(d.stop_score < 0.5);
  REQUIRE(std::isfinite(d.leg_rad));
  CHECK(d.leg_rad > 0.0);  // to port, away from all three
  CHECK(d.leg_rad <= cfg.avoid_alteration_rad + 1e-9);
  CHECK(d.score >= d.stop_score + cfg.departure_min_gain);
  CHECK(d.speed_mps == Approx(6.4));  // the way is kept
  CHECK(d.forbidder.find("t1") != std::string::npos);
  const std::string note = departure_note(d, "t1", 0.0);
  CHECK(note.find("rule 2(b) departure for t1") != std::string::npos);
  CHECK(note.find("to port") != std::string::npos);

  SECTION("process(): the departure is held as a leg, its side allowed and the way kept, reported once") {
    const Rule19RestrictedVisibility rule(cfg);
    std::optional<Situation> sit = rule.start(f.w.view, t1);
    REQUIRE(sit);
    BehaviorData data;
    rule.process(f.w.view, t1, *sit, data);
    REQUIRE(data.departures.size() == 1);
    CHECK(data.departures[0].port);
    CHECK_FALSE(data.departures[0].starboard);
    CHECK(data.departures[0].keep_speed_mps == Approx(6.4));
    CHECK(sit->note.find("rule 2(b) departure for t1") != std::string::npos);
    // t2's and t3's limits, made in their own processing, do not hold it.
    data.forbid_turns({"rule19", "t2", false, true});
    data.forbid_turns({"rule19", "t3", true, false});
    data.limit_speed(-std::numeric_limits<double>::infinity(), steerage_speed_mps(f.w.view, cfg));
    const TurnLimits lim = combined_turn_limits(data);
    CHECK_FALSE(lim.no_port);
    CHECK(lim.no_starboard);
    CHECK(combined_speed_limits(data, f.w.own_class).upper_mps == Approx(6.4));
    // Decided once: a later cycle adds no second note.
    const std::string first = sit->note;
    advance(f.w, 1.0);
    BehaviorData later;
    rule.process(f.w.view, f.w.other(0), *sit, later);
    CHECK(sit->note == first);
    CHECK(later.departures.size() == 1);
  }
  SECTION("the immediate danger first: none for t3, whom t1 meets sooner (t1's departure weighs her)") {
    const ShipSnapshot& t3 = f.w.other(2);
    const Rule19Departure d3 = choose_departure(f.w.view, t3, cfg, rule19_forbidden_turns(f.w.view, t3, cfg));
    CHECK_FALSE(std::isfinite(d3.leg_rad));
  }
  SECTION("with one side free of every limit, no departure: 19(d) answers") {
    f.w.view.others.erase(f.w.view.others.begin() + 1);  // t2 gone: starboard is free
    CHECK_FALSE(std::isfinite(choose_departure(f.w.view, f.w.other(0), cfg, turns).leg_rad));
  }
  SECTION("stopping keeps her out of close quarters: no departure") {
    // t1 passing 500 m off to starboard.
    f.w.view.others[0].position_m = {848.6, -574.4};
    f.w.view.others[0].heading_rad = kPi;
    CHECK_FALSE(std::isfinite(choose_departure(f.w.view, f.w.other(0), cfg, turns).leg_rad));
  }
}

TEST_CASE("Rule 2(b): stopped, the ship ahead would pass outside the passing distance: no departure, 19(e) answers",
          "[rule19]") {
  // thesis-m2-12-rv of seed 2027 at 1.8 s, own turned 10 deg to
  // starboard: t1 (40 m) 23 deg on the port bow crossing towards
  // starboard (CPA 19 m in 63 s at the start), t2 (20 m fishing) from the
  // starboard quarter overtaking. (i) forbids port for t1, (ii) starboard
  // for t2; taking all way off leaves t1 inside d_cq (400 m) but her hull
  // about 200 m off own's, beyond half the passing distance (120 m): no
  // immediate danger, the rules hold (a departure to port passed her at
  // 346-389 m, failing 19(d)(i); the rules alone passed her at 121 m).
  const Rule19Config cfg;
  TestWorld w(ship("own", 11.458, -1.034, -0.18, 6.4), {ship("t1", 730.935, 309.658, -2.34697, 7.50619)});
  thesis_fog_world(w, 2765.0);
  w.view.others.push_back(ship("t2", -510.249, -697.592, 0.295741, 8.97356));
  w.view.others[1].length_m = 20.0;
  const ShipSnapshot& t1 = w.other(0);
  const Rule19Turns turns = rule19_forbidden_turns(w.view, t1, cfg);
  REQUIRE(turns.no_port);
  REQUIRE(Rule19RestrictedVisibility(cfg).start(w.view, w.other(1)));
  REQUIRE(rule19_forbidden_turns(w.view, w.other(1), cfg).no_starboard);
  CHECK_FALSE(std::isfinite(choose_departure(w.view, t1, cfg, turns).leg_rad));
}

TEST_CASE("Rule 19: the situation ends only when the way back at the safe speed keeps the end distance",
          "[rule19]") {
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  // The sweep's coastal-b315-c030-k0.5-restricted-rv at 692.7 s (main
  // ed4a4d0): own (90 m coaster, v_max 6 m/s, safe speed in fog 3.84 m/s)
  // on its 55 deg leg to starboard, slowed to 2.97 m/s; "t1" (90 m,
  // restricted, 2.81 m/s on 030) 1080 m off on the port bow, past her
  // closest approach (998 m) and drawing ahead; the goal (6763, 0) 10 deg
  // to port of east. The way back at 2.97 m/s passes her at the end
  // distance (1080 m); back at 3.84 m/s own closes on her to 790 m. At main
  // the situation ended here, began again at 749 s and own snaked (three
  // reversals).
  TestWorld w(ship("own", 2153.39, -795.01, -0.95416, 2.967, VesselType::power_driven, 90, 15),
              {ship("t1", 3210.45, -573.18, 0.523599, 2.81108, VesselType::restricted, 90, 15)});
  fog_world(w, 90.0, 6.0, 0.03, -0.045, 0.0222222, 90.0, 6763.0);
  REQUIRE(cfg.way_back_speed_mps(w.view) == Approx(3.84).margin(0.01));
  const double limit_m = cfg.way_back_clear_m(w.view, w.other());
  REQUIRE(limit_m == Approx(1080.0).margin(1.0));
  advance(w, 2.0);  // the range just past the end distance (1080.1 m at 692.7 s)
  Situation s = give_way_situation();
  s.min_range_m = 998.0;
  mutable_rule_state<Rule19State>(s).chosen = true;
  // Past and clear at the reduced speed alone...
  REQUIRE(past_and_clear(w.view, w.other(), s, cfg.situation, limit_m));
  // ... not back at its safe speed: the situation goes on, own holds on.
  CHECK_FALSE(way_back_keeps_speeding_up(w.view, w.other(), cfg.situation, limit_m, cfg.way_back_speed_mps(w.view)));
  CHECK_FALSE(rule.end(w.view, w.other(), s));
  // Own already at its safe speed: nothing to speed up, the test is the
  // way back as it is (it is not the fix for a ship not slowed).
  w.view.own.speed_mps = 3.84;
  CHECK(way_back_keeps_speeding_up(w.view, w.other(), cfg.situation, limit_m, 3.84));
  // Held on its leg until the way back at the safe speed keeps the end
  // distance: then it ends, one turn back.
  w.view.own.speed_mps = 2.967;
  bool ended = false;
  double held_s = 0.0;
  for (; held_s < 1200.0 && !ended; held_s += 10.0) {
    advance(w, 10.0);
    ended = rule.end(w.view, w.other(), s);
  }
  CHECK(ended);
  CHECK(held_s > 10.0);
  CHECK(way_back_keeps_speeding_up(w.view, w.other(), cfg.situation, limit_m, 3.84));
}

TEST_CASE("Rule 19: no turn back towards a ship on the bow that the way back at the safe speed closes on",
          "[rule19]") {
  const Rule19RestrictedVisibility rule;
  const Rule19Config& cfg = rule.config();
  // The sweep's coastal-b300-c030-k1.0-sailing-rv at 791.5 s (main
  // ed4a4d0): own (90 m coaster, safe speed in fog 3.84 m/s) on its 55 deg
  // leg to starboard, slowed to 2.5 m/s; "t1" (30 m sailing, 3.33 m/s on
  // 030) 697 m off, 49 deg on the port bow, past her closest approach
  // (638 m) and crossing on ahead to port; the goal (6911, 0). At main own
  // turned back 60 deg to port here, towards her, and back at 3.84 m/s
  // came within 607 m of her (19(d)(i): 7.8 deg to port before the closest
  // approach).
  TestWorld w(ship("own", 2626.28, -518.72, -0.96156, 2.502, VesselType::power_driven, 90, 15),
              {ship("t1", 3319.72, -590.72, 0.523599, 3.32554, VesselType::sailing, 30, 7)});
  fog_world(w, 90.0, 6.0, 0.03, -0.045, 0.0222222, 30.0, 6911.0);
  const double achieved_m = 638.0;
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  // At the speed own turns back with, the way back keeps the closest
  // approach made; back at its safe speed it does not.
  CHECK(way_back_keeps(w.view, w.other(), cfg.situation, achieved_m));
  CHECK_FALSE(
      way_back_keeps_speeding_up(w.view, w.other(), cfg.situation, achieved_m, cfg.way_back_speed_mps(w.view)));
  // So no close quarters-free way back lifts 19(d)'s limits: (i) holds for
  // her on the port bow, and own stays on its leg.
  CHECK_FALSE(no_close_quarters_developing(w.view, w.other(), cfg, achieved_m));
  Rule19State st;
  CHECK_FALSE(held_clear(w.view, w.other(), cfg, achieved_m, st));
  CHECK_FALSE(on_way_back(w.view, w.other(), cfg, achieved_m, past_close_quarters(w.view, w.other(), cfg), st));
  CHECK(rule19_forbidden_turns(w.view, w.other(), cfg).no_port);
  CHECK(d_cq < achieved_m);
}

namespace {

// The overtaking leg carried out: own turns at omega_radps towards the
// rule's leg line each cycle of 0.5 s (she holds on) until the rule
// releases it; the situation must not end meanwhile.
struct OvertakingLeg {
  double parallel_at_s = -1.0;     // the leg line first along her course
  double parallel_bearing_rad = 0;  // her relative bearing then
  double released_s = -1.0;        // no leg line any more
  double achieved_m = 1e9;         // the closest approach on the way
};
OvertakingLeg sail_overtaking_leg(TestWorld& w, double omega_radps) {
  const Rule19RestrictedVisibility rule{Rule19Config{}};
  std::optional<Situation> sit = rule.start(w.view, w.other());
  REQUIRE(sit);
  OvertakingLeg r;
  for (int i = 0; i <= 6000; ++i) {
    BehaviorData d;
    rule.process(w.view, w.other(), *sit, d);
    const PotentialSource* line = leg_line(d);
    if (!line) {
      r.released_s = w.view.t_s;
      break;
    }
    const Vec2 dir = line->points_m[1] - line->points_m[0];
    const double leg = std::atan2(dir.y(), dir.x());
    if (r.parallel_at_s < 0.0 && std::abs(normalize_angle(leg - w.other().heading_rad)) < 1e-6) {
      r.parallel_at_s = w.view.t_s;
      r.parallel_bearing_rad = relative_bearing_rad(w.view.own, w.other());
    }
    ShipSnapshot& own = w.view.own;
    own.heading_rad += std::clamp(normalize_angle(leg - own.heading_rad), -omega_radps * 0.5, omega_radps * 0.5);
    advance(w, 0.5);
    const double range = (w.other().position_m - own.position_m).norm();
    r.achieved_m = std::min(r.achieved_m, range);
    sit->min_range_m = std::min(sit->min_range_m, range);
    CHECK_FALSE(rule.end(w.view, w.other(), *sit));
  }
  return r;
}

// [m] The closest the straight way from own to the goal at v_mps comes to her.
double straight_way_closest_m(const TestWorld& w, const Vec2& goal_m, double v_mps) {
  const Vec2 to_goal = goal_m - w.view.own.position_m;
  const Vec2 vel = to_goal / to_goal.norm() * v_mps;
  double closest = 1e9;
  for (double t = 0.0; t <= to_goal.norm() / v_mps; t += 1.0)
    closest = std::min(closest, ((w.other().position_m + w.other().velocity_mps() * t) -
                                 (w.view.own.position_m + vel * t)).norm());
  return closest;
}

}  // namespace

TEST_CASE("Rule 19(d)(i): a slow ship dead ahead on own's course with the goal beyond her on her track: pass her "
          "at d_cq off her track, then cross back ahead of her keeping d_cq",
          "[rule19]") {
  // coastal-b000-c000-k0.5-power-rv at the situation's start: two 90 m
  // coasters, own at its fog speed 3.84 m/s, she at half that 1886 m ahead
  // on the same course, the goal 6349 m ahead on her track. Holding course
  // slowed (19(e)) let her draw ahead through the goal and own reached it
  // after 2878 s; the field alone braked against the line over her, came up
  // abreast of the goal too late to cross ahead of her and ended 161 m short.
  const Rule19Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 3.84), {ship("t1", 1886.0, 5.6, 0.0, 1.92)});
  fog_world(w, 90.0, 6.0, 0.03, -0.045, 0.0222222, 90.0, 6349.0);
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
  INFO("speed " << m.back_speed_s << " + " << m.arrival_speed_s << " s, turn " << m.back_turn_s << " + "
                << m.arrival_turn_s << " s, leg " << m.leg_rad * 180.0 / kPi << " deg");
  REQUIRE_FALSE(m.by_speed);
  REQUIRE(std::isfinite(m.leg_rad));
  CHECK(m.overtaken_ahead);
  // The least alteration that opens d_cq, not a 30 deg or wider detour,
  // and more than a radar plot's noise.
  CHECK(std::abs(m.leg_rad) > deg(10.0));
  CHECK(std::abs(m.leg_rad) < deg(30.0) - 1e-6);
  CHECK(m.parallel_rad == Approx(0.0).margin(1e-9));  // her course
  CHECK(m.parallel_offset_m == Approx(d_cq));
  // At the goal well before she reaches it: before the slowed hold's 2878 s.
  CHECK(m.arrival_turn_s < 2000.0);

  // Carried out: out, then parallel to her course d_cq off her track, then
  // released with the straight way back to the goal keeping d_cq from her.
  const OvertakingLeg r = sail_overtaking_leg(w, 0.0222222);
  INFO("parallel at " << r.parallel_at_s << " s, released at " << r.released_s << " s, closest " << r.achieved_m
                      << " m");
  REQUIRE(r.parallel_at_s > 0.0);
  REQUIRE(r.released_s > r.parallel_at_s);
  CHECK(r.released_s == Approx(m.back_turn_s).margin(30.0));
  CHECK(r.achieved_m >= d_cq - 5.0);
  // Own is past her and ahead when released, off her track by d_cq.
  const Vec2 rel = w.view.own.position_m - w.other().position_m;
  CHECK(rel.x() > 0.0);
  CHECK(-rel.y() == Approx(d_cq).margin(20.0));
  CHECK(straight_way_closest_m(w, Vec2(6349.0, 0.0), 3.84) >= d_cq - 1.0);
}

TEST_CASE("Rule 19(d)(ii): the overtaking leg opens d_cq off her track while she is still forward of the beam",
          "[rule19]") {
  // thesis-b000-c000-k0.5-power-rv, seed 2027: 40 m craft, own at 6.4
  // m/s, she at half that 804 m ahead on own's course, the goal 2728 m
  // ahead. The least 15-deg-step-free leg (17 deg) came out d_cq off her
  // track with her already in the abeam sector, where 19(d)(ii) forbade the
  // port turn onto her course: own ran on out on the leg to 814 m off her
  // track, and a fall back left it 1017 m short at the end.
  const Rule19Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("t1", 804.2, 7.1, 0.0, 3.2)});
  thesis_fog_world(w, 2728.0);
  const double d_cq = cfg.close_quarters_m(w.view, w.other());
  const Rule19FirstManoeuvre m = choose_first_manoeuvre(w.view, w.other(), cfg);
  INFO("leg " << m.leg_rad * 180.0 / kPi << " deg");
  REQUIRE(std::isfinite(m.leg_rad));
  REQUIRE(m.overtaken_ahead);
  const OvertakingLeg r = sail_overtaking_leg(w, 0.1);
  INFO("parallel at " << r.parallel_at_s << " s, her bearing " << r.parallel_bearing_rad * 180.0 / kPi
                      << " deg, released at " << r.released_s << " s, closest " << r.achieved_m << " m");
  REQUIRE(r.parallel_at_s > 0.0);
  CHECK(std::abs(r.parallel_bearing_rad) < 0.5 * kPi - cfg.abeam_sector_rad);
  REQUIRE(r.released_s > r.parallel_at_s);
  CHECK(r.achieved_m >= d_cq - 5.0);
  CHECK(-(w.view.own.position_m - w.other().position_m).y() == Approx(d_cq).margin(20.0));
  CHECK(straight_way_closest_m(w, Vec2(2728.0, 0.0), 6.4) >= d_cq - 1.0);
}
