#include "autonomy_process/local_planner/rules/rule18_responsibilities.h"
#include "autonomy_process/local_planner/rules/rule08_manoeuvre.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Rule 18 table 2.1", "[rule18]") {
  using T = VesselType;
  SECTION("row power-driven: gives way to sailing, fishing, restricted, NUC") {
    CHECK(gives_way_to(T::power_driven, T::sailing));
    CHECK(gives_way_to(T::power_driven, T::fishing));
    CHECK(gives_way_to(T::power_driven, T::restricted));
    CHECK(gives_way_to(T::power_driven, T::not_under_command));
    CHECK_FALSE(gives_way_to(T::power_driven, T::power_driven));
  }
  SECTION("row sailing: gives way to fishing, restricted, NUC, not to power") {
    CHECK_FALSE(gives_way_to(T::sailing, T::power_driven));
    CHECK(gives_way_to(T::sailing, T::fishing));
    CHECK(gives_way_to(T::sailing, T::restricted));
    CHECK(gives_way_to(T::sailing, T::not_under_command));
    CHECK_FALSE(gives_way_to(T::sailing, T::sailing));
  }
  SECTION("row fishing: gives way to restricted and NUC only") {
    CHECK_FALSE(gives_way_to(T::fishing, T::power_driven));
    CHECK_FALSE(gives_way_to(T::fishing, T::sailing));
    CHECK(gives_way_to(T::fishing, T::restricted));
    CHECK(gives_way_to(T::fishing, T::not_under_command));
  }
  SECTION("restricted and NUC give way to nobody") {
    for (T t : {T::power_driven, T::sailing, T::fishing, T::restricted, T::not_under_command,
                T::constrained_by_draught}) {
      CHECK_FALSE(gives_way_to(T::restricted, t));
      CHECK_FALSE(gives_way_to(T::not_under_command, t));
    }
  }
  SECTION("18(d): others avoid impeding a vessel constrained by her draught, which yields to NUC and restricted") {
    CHECK(gives_way_to(T::power_driven, T::constrained_by_draught));
    CHECK(gives_way_to(T::sailing, T::constrained_by_draught));
    CHECK(gives_way_to(T::fishing, T::constrained_by_draught));
    CHECK(gives_way_to(T::constrained_by_draught, T::restricted));
    CHECK(gives_way_to(T::constrained_by_draught, T::not_under_command));
    CHECK_FALSE(gives_way_to(T::constrained_by_draught, T::sailing));
  }
}

TEST_CASE("Rule 18 start", "[rule18]") {
  const Rule18Responsibilities r;
  SECTION("scenario 5.1.12: power-driven own gives way to a fishing vessel") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0), {ship("fisher", 100, 150, -2.3, 5.0, VesselType::fishing)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
  }
  SECTION("a sailing own ship stands on against a power-driven one") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0, VesselType::sailing), {ship("motor", 100, 150, -2.3, 5.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::stand_on);
  }
  SECTION("... but gives way when the power-driven ship is stopped") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0, VesselType::sailing), {ship("motor", 0, 10, -2.3, 0.0)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
  }
  SECTION("restricted vs NUC: not ordered by the table, own gives way") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0, VesselType::restricted),
                {ship("nuc", 100, 150, -2.3, 5.0, VesselType::not_under_command)});
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
  }
  SECTION("same types: not rule 18") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0), {ship("motor", 100, 150, -2.3, 5.0)});
    CHECK_FALSE(r.start(w.view, w.other()));
  }
  SECTION("rule 10 otherwise requires: following a TSA lane, own stands on against sailing") {
    TestWorld w(ship("own", -100, -90, 0.0, 8.0), {ship("yacht", 200, 0, -2.0, 4.0, VesselType::sailing)});
    Tsa t;
    t.center_m = {0, 0};
    t.angle_rad = 0.0;
    t.length_m = 1000;
    t.width_m = 300;
    t.separation_width_m = 60;
    w.scenario.tsas = {t};
    auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::stand_on);
    Rule18Config cfg;
    cfg.lane_priority = false;
    s = Rule18Responsibilities(cfg).start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
  }
}

TEST_CASE("Rule 18 give-way processing alters to starboard", "[rule18]") {
  const Rule18Responsibilities r;
  SECTION("case C (5.1.16): a stopped sailing vessel dead ahead across the track") {
    TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("yacht", 0, 0, 0.5 * kPi, 0.0, VesselType::sailing)});
    auto s = r.start(w.view, w.other());
    REQUIRE(s);
    REQUIRE(s->role == Role::give_way);
    BehaviorData d;
    r.process(w.view, w.other(), *s, d);
    REQUIRE(d.sources.size() == 2);
    CHECK(d.sources[0].kind == SourceKind::movable_line);
    CHECK((d.sources[0].points_m[1] - d.sources[0].points_m[0]).norm() == Approx(60.0));  // 3 x 20 m
    for (double ahead : {10.0, 150.0, 300.0}) {
      INFO("ahead " << ahead);
      CHECK(body_force(d.sources, w.view.own, ahead_of(w.view.own, ahead)).y() < 0.0);
    }
    SECTION("without the starboard bias (thesis) the force at 300 m only brakes") {
      Rule18Config cfg;
      cfg.situation.starboard_bias = false;
      BehaviorData d0;
      Rule18Responsibilities(cfg).process(w.view, w.other(), *s, d0);
      REQUIRE(d0.sources.size() == 1);
      const Vec2 f = body_force(d0.sources, w.view.own, ahead_of(w.view.own, 300.0));
      CHECK(f.x() < 0.0);
      CHECK(f.y() == Approx(0.0).margin(1e-9));
    }
  }
  SECTION("5.1.12: the fishing vessel from the port bow") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0), {ship("fisher", 100, 150, -2.3, 5.0, VesselType::fishing)});
    auto s = r.start(w.view, w.other());
    REQUIRE(s);
    BehaviorData d;
    r.process(w.view, w.other(), *s, d);
    // The bias line is a fence reaching d_side (40 m): it does not push on
    // own's track (the alteration is rule 8's), only back from port of it.
    CHECK(body_force(d.sources, w.view.own, ahead_of(w.view.own, 10.0)).norm() == Approx(0.0).margin(1e-9));
    CHECK(body_force(d.sources, w.view.own, ahead_of(w.view.own, 10.0) + Vec2(0.0, 20.0)).y() < 0.0);
    // No side prescribed: either side, starboard preferred.
    const PassingDemand pd = r.passing_demand(w.view, w.other(), *s);
    CHECK_FALSE(pd.starboard_only);
    CHECK_FALSE(pd.pass_astern);
  }
}

namespace {
// The rule-8 manoeuvre's first cycle for the world's other ship with demand pd.
// Rule 18's situation with w.other() at the start (own gives way) and its
// passing demand.
PassingDemand give_way_demand(const Rule18Responsibilities& r, const TestWorld& w, Situation& s) {
  auto started = r.start(w.view, w.other());
  REQUIRE(started);
  REQUIRE(started->role == Role::give_way);
  s = *started;
  return r.passing_demand(w.view, w.other(), s);
}

ManoeuvreDemand first_leg(Rule08Manoeuvre& m, const TestWorld& w, const PassingDemand& pd) {
  ManoeuvreDemand d;
  d.other = &w.other();
  d.passing = pd;
  BehaviorData data;
  m.process(w.view, {d}, data);
  return d;
}
}  // namespace

TEST_CASE("Rule 18 give way to a vessel crossing from the starboard bow: starboard, astern of her", "[rule18]") {
  // A restricted vessel 62 deg on the starboard bow, on a course 30 deg to
  // port of own's at 0.87 x own's speed: she crosses ahead at a fine angle,
  // closing at 5 m/s (40 m ships, d_cpa_max 240 m: the thesis-scale sweep
  // case at its start). Running parallel to her (a 30 deg port turn) was the
  // cheapest leg; the seamanlike answer is a large turn to starboard that
  // passes astern of her, as rule 15 asks of two power-driven vessels.
  const Rule18Responsibilities r;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0, VesselType::power_driven, 40.0, 10.0),
              {ship("ram", 253, -468, deg(30.0), 8.66, VesselType::restricted, 40.0, 10.0)});
  Situation s;
  const PassingDemand pd = give_way_demand(r, w, s);
  CHECK(pd.starboard_only);
  CHECK(pd.pass_astern);
  SECTION("the manoeuvre: one starboard leg of at least 30 deg") {
    Rule08Manoeuvre m;
    first_leg(m, w, pd);
    CHECK(m.state().phase == ManoeuvrePhase::alter);
    CHECK(m.state().alteration_rad <= -deg(30.0) + 1e-6);
  }
  SECTION("the fields: the crossing fences, no port-side line from her (it lay along the starboard leg)") {
    BehaviorData d;
    r.process(w.view, w.other(), s, d);
    REQUIRE(d.sources.size() == 2);
    // From own's port offset to where she crosses, and along her track ahead.
    CHECK(d.sources[1].points_m[0] == w.other().position_m);
    CHECK(d.sources[0].points_m[0] != w.other().position_m);
  }
  SECTION("the same ship dead ahead on the reciprocal course: no side prescribed (not a crossing)") {
    TestWorld h(ship("own", 0, 0, 0.0, 10.0), {ship("ram", 800, -1, kPi, 5.0, VesselType::restricted)});
    auto sh = r.start(h.view, h.other());
    REQUIRE(sh);
    const PassingDemand ph = r.passing_demand(h.view, h.other(), *sh);
    CHECK_FALSE(ph.starboard_only);
    CHECK_FALSE(ph.pass_astern);
  }
}

TEST_CASE("Rule 18 give way to a vessel converging from the port bow: pass astern of her", "[rule18]") {
  // A fishing vessel 66 deg on the port bow, on a course 30 deg to starboard
  // of own's at 0.87 x own's speed (40 m ships, the thesis-scale sweep case
  // at its start). A 30 deg starboard leg ran parallel to her, then crossed
  // ahead of her when it resumed its course, 750 m off track.
  const Rule18Responsibilities r;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0, VesselType::power_driven, 40.0, 10.0),
              {ship("fisher", 168, 379, -deg(30.0), 8.66, VesselType::fishing, 40.0, 10.0)});
  Situation s;
  const PassingDemand pd = give_way_demand(r, w, s);
  CHECK(pd.pass_astern);
  CHECK_FALSE(pd.starboard_only);
  // Her give-way line alone: no fence to own's port side against passing
  // astern of her.
  BehaviorData d;
  r.process(w.view, w.other(), s, d);
  REQUIRE(d.sources.size() == 1);
  CHECK(body_force(d.sources, w.view.own, ahead_of(w.view.own, 10.0) + Vec2(0.0, 20.0)).norm() ==
        Approx(0.0).margin(1e-9));
  // The manoeuvre's leg, turned back as planned, never crosses ahead of her.
  Rule08Manoeuvre m;
  const ManoeuvreDemand md = first_leg(m, w, pd);
  REQUIRE(m.state().phase == ManoeuvrePhase::alter);
  CHECK(std::abs(m.state().alteration_rad) >= deg(30.0) - 1e-6);
  LegQuery q;
  q.course_rad = m.state().course_rad;
  q.base_course_rad = m.state().base_course_rad;
  q.v_cruise_mps = 10.0;
  q.required_m = {288.0};
  q.resume = true;
  q.resume_m = {288.0};
  CHECK_FALSE(predict_leg(w.view, {md}, q, m.config()).crossed_ahead[0]);
}
