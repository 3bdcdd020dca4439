#include "autonomy_process/local_planner/rules/rule08_manoeuvre.h"
#include "autonomy_process/local_planner/rules/rule14_head_on.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;
using namespace helmsman::test;

// 20 m x 5 m ships (sizes 40 m): d_cpa_max 120 m, d_pass 144 m; omega_max
// 0.1 rad/s, v_max 10 m/s, a_max 0.5 m/s^2 (the VesselClass defaults).

namespace {
ManoeuvreDemand demand(const ShipSnapshot& s, bool starboard_only = false, bool astern = false, bool mutual = false) {
  ManoeuvreDemand d;
  d.other = &s;
  d.passing.starboard_only = starboard_only;
  d.passing.pass_astern = astern;
  d.passing.mutual = mutual;
  return d;
}

}  // namespace

TEST_CASE("Rule 8 prediction of a leg", "[rule08]") {
  const Rule08Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 2000, -100, kPi, 10.0)});
  const std::vector<ManoeuvreDemand> ds = {demand(w.other())};
  LegQuery q;
  q.course_rad = 0.0;
  q.base_course_rad = 0.0;
  q.v_cruise_mps = 10.0;
  q.required_m = {200.0};
  SECTION("straight on: the distance to the other's give-way line is the lateral offset") {
    const LegPrediction p = predict_leg(w.view, ds, q, cfg);
    CHECK(p.min_distance_m[0] == Approx(100.0).margin(1.0));
    CHECK(p.score == Approx(0.5).margin(0.01));
    CHECK(p.t_open_s == Approx(100.0).margin(1.0));  // the ranges open at the CPA
    CHECK(p.in_route);
    CHECK_FALSE(p.crossed_ahead[0]);
  }
  SECTION("30 deg to port opens the distance; resuming the base course keeps it") {
    q.course_rad = deg(30.0);
    const LegPrediction held = predict_leg(w.view, ds, q, cfg);
    q.resume = true;
    q.resume_m = {250.0};
    const LegPrediction resumed = predict_leg(w.view, ds, q, cfg);
    REQUIRE(resumed.t_resume_s > 0.0);
    // Resumed when the base course passes 250 m from the other's centre
    // less half its line (30 m), i.e. own 180 m north of its start: the 5.2 s
    // turn gains 100 (1 - cos 30 deg) = 13.4 m, then 5 m/s sideways.
    CHECK(resumed.t_resume_s == Approx(5.2 + (180.0 - 13.4) / 5.0).margin(2.0));
    CHECK(resumed.min_distance_m[0] >= 250.0 - 30.0 - 1.0);
    CHECK(held.min_distance_m[0] > resumed.min_distance_m[0]);
  }
  SECTION("the route: a leg that leaves the route polygons is flagged") {
    NavMesh mesh({{{-100, -50}, {3000, -50}, {3000, 3000}, {-100, 3000}}});
    Route r = mesh.plan({0, 0}, {2500, 0});
    REQUIRE(r.valid);
    w.view.navmesh = &mesh;
    w.view.route = &r;
    q.course_rad = -deg(30.0);
    CHECK_FALSE(predict_leg(w.view, ds, q, cfg).in_route);
    q.course_rad = deg(30.0);
    CHECK(predict_leg(w.view, ds, q, cfg).in_route);
  }
}

TEST_CASE("Rule 8: a leg alongside a ship of equal speed does not open the range", "[rule08]") {
  // The other 1 km to port on a course 37 deg to starboard of own's, at
  // own's speed. Steering her course runs alongside her (the geometry
  // freezes); turning away 60 deg from her opens the range.
  const Rule08Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 0, 1000, -deg(37.0), 10.0)});
  const std::vector<ManoeuvreDemand> ds = {demand(w.other())};
  LegQuery q;
  q.base_course_rad = 0.0;
  q.v_cruise_mps = 10.0;
  q.required_m = {100.0};
  q.course_rad = -deg(37.0);
  const LegPrediction alongside = predict_leg(w.view, ds, q, cfg);
  CHECK(alongside.score >= 1.0);  // wide enough ...
  CHECK_FALSE(alongside.opens);   // ... but it resolves nothing
  q.course_rad = -deg(97.0);
  CHECK(predict_leg(w.view, ds, q, cfg).opens);
}

TEST_CASE("Rule 8 head-on at long range: 30 deg to starboard, then back on the base course", "[rule08]") {
  Rule08Manoeuvre m;
  // t_cpa 58 s: the situation has just started (rule 14's start test).
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 1160, 0, kPi, 10.0)});
  w.goal(5000, 0);
  REQUIRE(Rule14HeadOn().start(w.view, w.other()));
  BehaviorData d;
  m.process(w.view, {demand(w.other(), true, false, true)}, d);
  REQUIRE(m.active());
  const ManoeuvreState& s = m.state();
  CHECK(s.phase == ManoeuvrePhase::alter);
  CHECK(s.base_course_rad == Approx(0.0));
  // The smallest readily apparent alteration suffices (and port is not
  // allowed): 30 deg plus the heading-keeping margin, 31 deg.
  const double a = m.config().situation.act_alteration_rad + m.config().apparent_margin_rad;
  CHECK(s.alteration_rad == Approx(-a));
  CHECK(s.course_rad == Approx(-a));
  CHECK(std::isinf(s.speed_limit_mps));
  REQUIRE(count_origin(d, "rule08") == 1);
  const PotentialSource& line = d.sources[0];
  CHECK(line.kind == SourceKind::directed_line);
  CHECK(line.strength_m == Approx(-100.0));  // 5 ship lengths
  const Vec2 dir = (line.points_m[1] - line.points_m[0]).normalized();
  CHECK(std::atan2(dir.y(), dir.x()) == Approx(-a));
  // The leg is laid where own is steady on it after turning 31 deg at
  // omega_max (r = 100 m): r sin 31 ahead, r (1 - cos 31) to starboard,
  // 14.3 m to port of the same course through own's position, abreast of
  // own (leg_anchor_m).
  const double r = 100.0;
  const Vec2 steady(r * std::sin(a), -r * (1.0 - std::cos(a)));
  const Vec2 port_of_leg(std::sin(a), std::cos(a));
  CHECK(line.points_m[0].dot(dir) == Approx(0.0).margin(1e-9));
  CHECK(line.points_m[0].dot(port_of_leg) == Approx(r * (1.0 - std::cos(a))));
  CHECK(steady.dot(port_of_leg) == Approx(r * (1.0 - std::cos(a))));
  // There it pulls own along the new course, not across it.
  const Vec2 f = field_force(d.sources, steady, 0.0);
  CHECK(std::atan2(f.y(), f.x()) == Approx(-a));

  SECTION("held while it still passes clear; resumed once the offset is open") {
    // 10 s later, turned and 50 m off: still altering.
    w.view.own.position_m = {90, -45};
    w.view.own.heading_rad = -deg(30.0);
    w.view.others[0].position_m = {1060, 0};
    BehaviorData d2;
    m.process(w.view, {demand(w.other(), true, false, true)}, d2);
    CHECK(m.state().phase == ManoeuvrePhase::alter);
    CHECK(m.state().anchor_m.x() == Approx(line.points_m[0].x()));
    // 200 m off the other's track (> 144 m + 30 m of its line): resume.
    w.view.own.position_m = {350, -200};
    w.view.others[0].position_m = {800, 0};
    BehaviorData d3;
    m.process(w.view, {demand(w.other(), true, false, true)}, d3);
    CHECK(m.state().phase == ManoeuvrePhase::resume);
    CHECK(m.state().course_rad == Approx(0.0));
    // Turning back 30 deg to port at omega_max own runs on 13.4 m to
    // starboard before it is steady on its base course: the line is laid
    // there, abreast of own, not through own's position (whose pull to its
    // end drew own across it, to port of its base course, and back).
    const double swing = r * (1.0 - std::cos(deg(30.0)));
    CHECK(m.state().anchor_m.x() == Approx(350.0));
    CHECK(m.state().anchor_m.y() == Approx(-200.0 - swing));
    const Vec2 back(350.0 + r * std::sin(deg(30.0)), -200.0 - swing);
    const Vec2 f3 = field_force(d3.sources, back, 0.0);
    CHECK(std::atan2(f3.y(), f3.x()) == Approx(0.0).margin(1e-9));
  }
  SECTION("no give-way situation left: the manoeuvre ends, no line") {
    BehaviorData d2;
    m.process(w.view, {}, d2);
    CHECK_FALSE(m.active());
    CHECK(d2.sources.empty());
  }
}

TEST_CASE("Rule 8 crossing (5.1.10): to starboard and astern of the other", "[rule08]") {
  Rule08Manoeuvre m;
  // Other from the starboard bow, crossing to port ahead of own.
  TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 100, -300, 2.0, 10.0)});
  w.goal(400, 0);
  const std::vector<ManoeuvreDemand> ds = {demand(w.other(), true, true)};
  BehaviorData d;
  m.process(w.view, ds, d);
  REQUIRE(m.active());
  CHECK(m.state().alteration_rad < 0.0);
  // The leg chosen does not cross ahead and passes at d_pass; the base course
  // does not.
  LegQuery q;
  q.base_course_rad = 0.0;
  q.v_cruise_mps = 10.0;
  q.required_m = {144.0};
  q.course_rad = 0.0;
  CHECK(predict_leg(w.view, ds, q, m.config()).score < 1.0);
  q.course_rad = m.state().course_rad;
  q.resume = true;
  q.resume_m = {144.0 + 100.0 * (1.0 - std::cos(m.state().alteration_rad))};
  const LegPrediction p = predict_leg(w.view, ds, q, m.config());
  CHECK_FALSE(p.crossed_ahead[0]);
  CHECK(p.score >= 1.0);
}

TEST_CASE("Rule 8 side and speed when the route is narrow to starboard", "[rule08]") {
  // The route ends 60 m to starboard of own: no starboard alteration fits.
  NavMesh mesh({{{-100, -60}, {3000, -60}, {3000, 1500}, {-100, 1500}}});
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 1480, 0, kPi, 10.0)});
  Route r = mesh.plan({0, 0}, {2800, 0});
  REQUIRE(r.valid);
  w.view.navmesh = &mesh;
  w.view.route = &r;
  w.goal(2800, 0);
  SECTION("no side prescribed: to port") {
    Rule08Manoeuvre m;
    BehaviorData d;
    m.process(w.view, {demand(w.other())}, d);
    CHECK(m.state().alteration_rad == Approx(deg(30.0) + m.config().apparent_margin_rad));
    CHECK(std::isinf(m.state().speed_limit_mps));
  }
  SECTION("starboard demanded: the best it can do, at half speed (rule 8(e)) when that is best") {
    Rule08Manoeuvre m;
    BehaviorData d;
    m.process(w.view, {demand(w.other(), true)}, d);
    CHECK(m.state().alteration_rad <= 0.0);
    CHECK(m.state().score < 1.0);
  }
}

TEST_CASE("Rule 8: the smallest leg is readily apparent with the heading-keeping margin", "[rule08]") {
  // Head-on at long range (as above): the smallest alteration suffices.
  // Decided at exactly 30 deg (margin 0) own holds it only within the
  // heading-keeping accuracy: a 250 m ship's 30 deg leg settled at 29.99 deg
  // (deep_sea-b030-c300-k0.5-restricted, early_action). With the margin the
  // leg is 31 deg; the next one tried stays on the 5 deg grid (35 deg).
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 1160, 0, kPi, 10.0)});
  w.goal(5000, 0);
  const std::vector<ManoeuvreDemand> ds = {demand(w.other(), true, false, true)};
  Rule08Config exact;
  exact.apparent_margin_rad = 0.0;
  Rule08Manoeuvre m_exact(exact), m;
  BehaviorData d1, d2;
  m_exact.process(w.view, ds, d1);
  m.process(w.view, ds, d2);
  CHECK(m_exact.state().alteration_rad == Approx(-deg(30.0)).margin(1e-4));
  CHECK(m.config().apparent_margin_rad == Approx(deg(1.0)).margin(1e-4));
  CHECK(m.state().alteration_rad == Approx(-deg(31.0)).margin(1e-4));
  CHECK(-m.state().alteration_rad > m.config().situation.act_alteration_rad + 0.5 * m.config().apparent_margin_rad);
  // The leg's line runs along the decided course: own steadied on it has
  // turned more than the readily apparent 30 deg.
  REQUIRE(count_origin(d2, "rule08") == 1);
  const Vec2 dir = (d2.sources[0].points_m[1] - d2.sources[0].points_m[0]).normalized();
  CHECK(-std::atan2(dir.y(), dir.x()) > m.config().situation.act_alteration_rad + 0.5 * deg(1.0));

  SECTION("a leg larger than the smallest stays on the grid") {
    // Head-on at 600 m: 31 deg does not pass at d_pass; the next leg tried
    // is act_alteration + one step (35 deg), not the margin's 36.
    TestWorld w2(ship("own", 0, 0, 0.0, 10.0), {ship("other", 600, 0, kPi, 10.0)});
    w2.goal(5000, 0);
    Rule08Manoeuvre m2;
    BehaviorData d3;
    m2.process(w2.view, {demand(w2.other(), true, false, true)}, d3);
    CHECK(m2.state().alteration_rad ==
          Approx(-(m2.config().situation.act_alteration_rad + m2.config().alteration_step_rad)).margin(1e-6));
  }
}

TEST_CASE("Rule 8 config from the registry", "[rule08][config]") {
  const Rule08Config c = Rule08Config::from_params({{"rule08.port_penalty", 2.0}});
  CHECK(c.port_penalty == 2.0);
  CHECK(c.max_alteration_rad == Approx(0.75 * kPi).margin(1e-4));  // 135 deg: turn away before slowing
  CHECK(c.alteration_step_rad == Approx(deg(5.0)).margin(1e-4));
  CHECK(c.slow_speed_ratio == 0.5);
  CHECK(c.situation.act_alteration_rad == Approx(deg(30.0)).margin(1e-4));
}

TEST_CASE("Rule 8: back on a base course that passes clear resolves the encounter beyond the prediction",
          "[rule08]") {
  // The other 15 km abeam to starboard, converging at 30 deg with her speed
  // along own's course equal to own's: on the base course she closes at
  // 5.8 m/s only (2600 s, beyond the 1800 s prediction). Turning away 40 deg
  // to port and back, own is steady on its base course long before the
  // closest approach (she crosses ahead).
  const Rule08Config cfg;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 0, -15000, deg(30.0), 10.0 / std::cos(deg(30.0)))});
  const std::vector<ManoeuvreDemand> ds = {demand(w.other(), false, true)};
  LegQuery q;
  q.base_course_rad = 0.0;
  q.v_cruise_mps = 10.0;
  q.required_m = {144.0};
  q.course_rad = deg(40.0);
  q.resume = true;
  q.resume_m = {300.0};
  const LegPrediction p = predict_leg(w.view, ds, q, cfg);
  REQUIRE(p.t_resume_s > 0.0);
  CHECK(p.opens);
  CHECK_FALSE(p.crossed_ahead[0]);
  // The straight run after the prediction is folded in: she passes ahead at
  // the resume distance (less half her give-way line), not at the range
  // left at the end of the prediction.
  CHECK(p.min_distance_m[0] >= 300.0 - 30.0 - 1.0);
  CHECK(p.min_distance_m[0] < 1000.0);
}

namespace {
// The leg in hand of `m` predicted from `v` (base course 0 rad east, at
// most 10 m/s, d_pass 144 m, turning back at 0.1 rad/s).
LegPrediction leg_in_hand(const WorldView& v, const std::vector<ManoeuvreDemand>& ds, const Rule08Manoeuvre& m) {
  LegQuery q;
  q.base_course_rad = 0.0;
  q.v_cruise_mps = std::min(10.0, m.state().speed_limit_mps);
  q.required_m = {144.0};
  q.course_rad = m.state().course_rad;
  q.resume = true;
  q.resume_m = {144.0 + 100.0 * (1.0 - std::cos(std::min(std::abs(m.state().alteration_rad), 0.5 * kPi)))};
  return predict_leg(v, ds, q, m.config());
}
// How long it holds own off its base course: until the turn back, or the
// ranges open.
double hold_s(const LegPrediction& p) { return p.t_resume_s >= 0.0 ? p.t_resume_s : p.t_open_s; }
// The first cycle of `m` and of `m_cheapest` (hold_ratio 100: the
// cheapest leg, however long it holds); both must start a manoeuvre.
void first_cycles(const WorldView& v, const std::vector<ManoeuvreDemand>& ds, Rule08Manoeuvre& m,
                  Rule08Manoeuvre& m_cheapest) {
  REQUIRE(m_cheapest.config().hold_ratio == 100.0);
  BehaviorData d1, d2;
  m_cheapest.process(v, ds, d1);
  m.process(v, ds, d2);
  REQUIRE(m_cheapest.active());
  REQUIRE(m.active());
}
Rule08Config cheapest_config(Rule08Config c = {}) {
  c.hold_ratio = 100.0;
  return c;
}
}  // namespace

TEST_CASE("Rule 8: no small alteration that runs beside a crossing ship for most of the prediction",
          "[rule08]") {
  // The stand-on ship's 17(a)(ii) action (to starboard only) for a ship
  // crossing from abeam to port, 15 % faster, on a course 35 deg to
  // starboard of own's: 35-40 deg to starboard puts own nearly parallel to
  // her; she passes wide but the geometry hardly changes.
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("other", 0, 250, -35.0 * kPi / 180.0, 11.5)});
  w.goal(3000, 0);
  const std::vector<ManoeuvreDemand> ds = {demand(w.other(), true)};
  const auto hold = [&](const Rule08Manoeuvre& m) {
    const LegPrediction p = leg_in_hand(w.view, ds, m);
    CHECK(p.score >= 1.0);
    return hold_s(p);
  };
  Rule08Manoeuvre m_cheapest(cheapest_config()), m;  // the cheapest leg that passes
  first_cycles(w.view, ds, m, m_cheapest);
  INFO("cheapest " << m_cheapest.state().alteration_rad * 180.0 / kPi << " deg, held " << hold(m_cheapest)
                   << " s; chosen " << m.state().alteration_rad * 180.0 / kPi << " deg, held " << hold(m));
  CHECK(m.state().alteration_rad < 0.0);  // to starboard
  CHECK(m.state().alteration_rad < m_cheapest.state().alteration_rad);
  CHECK(hold(m) < 0.5 * hold(m_cheapest));
}

namespace {
// 17(a)(ii)/(c): own (10 m/s east, goal 5 km ahead) acts for a give-way
// ship from port that does not (10 m/s south, meeting at (700, 0) in 70 s).
struct PortCrossing {
  TestWorld w;
  Rule08Manoeuvre m;
  ManoeuvreDemand d;
  Vec2 own0, her0;
  double leg = 0.0;       // the course of the leg chosen at the start
  BehaviorData first;     // the first cycle's data

  explicit PortCrossing(bool stand_on)
      : w(ship("own", 0, 0, 0.0, 10.0), {ship("give_way", 700, 700, -0.5 * kPi, 10.0)}) {
    w.goal(5000, 0);
    d = demand(w.other(), true);
    d.stand_on = stand_on;
    m.process(w.view, {d}, first);
    REQUIRE(m.active());
    REQUIRE(m.state().alteration_rad < 0.0);
    leg = m.state().course_rad;
    own0 = w.view.own.position_m;
    her0 = w.other().position_m;
  }
  // One cycle at t s: own at p on heading psi, she t s down her track.
  BehaviorData cycle(double t, const Vec2& p, double psi) {
    w.view.own.position_m = p;
    w.view.own.heading_rad = psi;
    w.view.others[0].position_m = her0 + Vec2(0.0, -10.0 * t);
    BehaviorData b;
    m.process(w.view, {d}, b);
    return b;
  }
  // Along the leg, one cycle a second, until the manoeuvre resumes its base
  // course: the time (-1: not within 200 s).
  double run_leg() {
    for (double t = 1.0; t <= 200.0; t += 1.0) {
      cycle(t, own0 + heading_vector(leg) * (10.0 * t), leg);
      if (m.state().phase == ManoeuvrePhase::resume) return t;
    }
    return -1.0;
  }
};

bool rule08_forbids_port(const BehaviorData& b) {
  return std::any_of(b.turn_restrictions.begin(), b.turn_restrictions.end(),
                     [](const TurnRestriction& r) { return r.origin == "rule08" && r.no_port; });
}
}  // namespace

TEST_CASE("Rule 8: a stand-on ship's leg is held while the ship on its port side still closes", "[rule08]") {
  // The leg to starboard opens the offset early; turning back to port onto
  // the base course before she is past would be a turn towards her.
  PortCrossing give_way(false), stand_on(true);
  const double t_give_way = give_way.run_leg();
  const double t_stand_on = stand_on.run_leg();
  // As a give-way demand, the base course is resumed once it passes at
  // d_pass, with her still closing on the port side.
  REQUIRE(t_give_way > 0.0);
  CHECK(is_approaching(give_way.w.view.own, give_way.w.other()));
  // As the stand-on ship's own action: held until she is past.
  REQUIRE(t_stand_on > t_give_way);
  CHECK_FALSE(is_approaching(stand_on.w.view.own, stand_on.w.other()));
}

TEST_CASE("Rule 8: resumed, a stand-on ship is not drawn to port of its base course while the ship on its port side "
          "still closes",
          "[rule08]") {
  // Once the leg to starboard has set own off its track, its goal lies to
  // port of the base course: back on that course, port turns are forbidden
  // while she would still close on it or on the course to the goal.
  const auto closes_on_base_or_goal = [](const PortCrossing& c) {
    const WorldView& v = c.w.view;
    const Vec2 to_goal = (Vec2(5000.0, 0.0) - v.own.position_m).normalized() * 10.0;
    const auto closes = [&](const Vec2& v_own) {
      return range_rate_mps(v.own.position_m, v_own, c.w.other().position_m, c.w.other().velocity_mps()) < 0.0;
    };
    return closes(Vec2(10.0, 0.0)) || closes(to_goal);
  };
  PortCrossing c(true);
  CHECK_FALSE(rule08_forbids_port(c.first));  // on the leg, to starboard of the base course
  const double t_resume = c.run_leg();
  REQUIRE(t_resume > 0.0);
  const Vec2 p_resume = c.w.view.own.position_m;
  // Off its track to starboard: the goal lies to port of the base course.
  REQUIRE(p_resume.y() < -50.0);
  // Steady on the base course from there: forbidden while she closes (on
  // either course; the leg itself ran away from her), lifted once past.
  bool forbidden_at_resume = false, forbidden_past = false, passed = false;
  for (double s = 0.0; s <= 200.0 && !passed; s += 1.0) {
    const BehaviorData b = c.cycle(t_resume + s, p_resume + Vec2(10.0 * s, 0.0), 0.0);
    if (!c.m.active()) break;
    const bool closing = closes_on_base_or_goal(c);
    if (s == 0.0) {
      REQUIRE(closing);
      forbidden_at_resume = rule08_forbids_port(b);
    }
    passed = !closing;
    if (passed) forbidden_past = rule08_forbids_port(b);
  }
  CHECK(forbidden_at_resume);
  REQUIRE(passed);
  CHECK_FALSE(forbidden_past);
  // A give-way demand sets no such restriction.
  PortCrossing g(false);
  const double tg = g.run_leg();
  REQUIRE(tg > 0.0);
  CHECK_FALSE(rule08_forbids_port(g.cycle(tg, g.w.view.own.position_m, 0.0)));
}

TEST_CASE("Rule 8: the port-side hold lasts while she closes, also once she has crossed to the starboard bow",
          "[rule08]") {
  // A ship own stands on for, seen on its port side in this manoeuvre, that
  // has crossed ahead onto the starboard bow and still closes on the course
  // to the goal: turning to port now brings the closest approach after the
  // turn, so port turns stay forbidden.
  PortCrossing c(true);
  const double t_resume = c.run_leg();
  REQUIRE(t_resume > 0.0);
  REQUIRE(c.m.state().port_stand_on == std::vector<std::string>{"give_way"});
  // Own back on its base course; she 300 m ahead, 20 m to starboard, on
  // her course south: on the starboard bow, the range closing.
  const Vec2 p = c.w.view.own.position_m;
  c.w.view.own.position_m = p;
  c.w.view.own.heading_rad = 0.0;
  c.w.view.others[0].position_m = p + Vec2(300.0, -20.0);
  REQUIRE(relative_bearing_rad(c.w.view.own, c.w.other()) < 0.0);
  BehaviorData b;
  c.m.process(c.w.view, {c.d}, b);
  REQUIRE(c.m.active());
  CHECK(rule08_forbids_port(b));
}

namespace {
// The stand-on ship's 17(a)(ii) action (to starboard only) for a ship on
// the port bow (60 deg, 130 m), inside d_pass (144 m) already, on a course
// 30 deg to starboard of own's at 0.87 of its speed (10 m/s east, goal
// 5 km ahead).
struct InsideDPass {
  TestWorld w;
  ManoeuvreDemand d;
  InsideDPass()
      : w(ship("own", 0, 0, 0.0, 10.0),
          {ship("other", 130.0 * std::cos(kPi / 3.0), 130.0 * std::sin(kPi / 3.0), -30.0 * kPi / 180.0, 8.7)}) {
    w.goal(5000, 0);
    d = demand(w.other(), true);
    d.stand_on = true;
  }
};
}  // namespace

TEST_CASE("Rule 8: when no leg passes at d_pass, the near-best leg that runs beside her is not taken", "[rule08]") {
  // InsideDPass: every leg scores alike (the range now), and the
  // cheapest, 30 deg to starboard, is her very course: own runs beside
  // her, the geometry hardly changes.
  InsideDPass c;
  TestWorld& w = c.w;
  const std::vector<ManoeuvreDemand> ds = {c.d};
  const auto hold = [&](const Rule08Manoeuvre& m) { return hold_s(leg_in_hand(w.view, ds, m)); };
  Rule08Manoeuvre m_cheapest(cheapest_config()), m;  // the cheapest near-best leg
  first_cycles(w.view, ds, m, m_cheapest);
  INFO("cheapest " << m_cheapest.state().alteration_rad * 180.0 / kPi << " deg, held " << hold(m_cheapest)
                   << " s; chosen " << m.state().alteration_rad * 180.0 / kPi << " deg at "
                   << m.state().speed_limit_mps << " m/s, held " << hold(m) << " s");
  // No leg passes at d_pass: both are the best achievable.
  REQUIRE(m_cheapest.state().score < 1.0);
  // The cheapest: the smallest alteration (31 deg), about onto her course.
  CHECK(m_cheapest.state().alteration_rad ==
        Approx(-(m_cheapest.config().situation.act_alteration_rad + m_cheapest.config().apparent_margin_rad))
            .margin(0.01));
  // Chosen: to starboard, larger (or slower), and off the course for a
  // good deal less (147 s against 103 s when written).
  CHECK(m.state().alteration_rad < 0.0);
  CHECK((m.state().alteration_rad < m_cheapest.state().alteration_rad - 0.1 ||
         std::isfinite(m.state().speed_limit_mps)));
  CHECK(hold(m) < 0.8 * hold(m_cheapest));
  // It passes her no closer than the cheapest leg would (within the
  // near-best band).
  CHECK(m.state().score >= Rule08Manoeuvre::kNearBestFrac * m_cheapest.state().score);
}

TEST_CASE("Rule 8: when no leg passes at d_pass and every course runs beside her, own slows to let her pass",
          "[rule08]") {
  // As above, with alterations of at most 35 deg: at full speed both legs
  // run beside her (30 deg is her course); at half speed (8(e)) she draws
  // ahead and the range opens far sooner, as wide.
  InsideDPass c;
  TestWorld& w = c.w;
  const std::vector<ManoeuvreDemand> ds = {c.d};
  Rule08Config narrow;
  narrow.max_alteration_rad = 35.0 * kPi / 180.0;
  Rule08Manoeuvre m(narrow), m_cheapest(cheapest_config(narrow));
  first_cycles(w.view, ds, m, m_cheapest);
  INFO("cheapest " << m_cheapest.state().alteration_rad * 180.0 / kPi << " deg at "
                   << m_cheapest.state().speed_limit_mps << " m/s; chosen "
                   << m.state().alteration_rad * 180.0 / kPi << " deg at " << m.state().speed_limit_mps << " m/s");
  // Without the hold comparison: full speed, onto her course.
  CHECK_FALSE(std::isfinite(m_cheapest.state().speed_limit_mps));
  // With it: half speed, to starboard, passing as wide (within 5 %).
  REQUIRE(std::isfinite(m.state().speed_limit_mps));
  CHECK(m.state().speed_limit_mps == Approx(5.0).margin(0.01));
  CHECK(m.state().alteration_rad <= 0.0);
  CHECK(m.state().score >= Rule08Manoeuvre::kNearBestFrac * m_cheapest.state().score);
  CHECK(m.state().t_open_s < m_cheapest.state().t_open_s);
}

namespace {
// The stand-on ship's 17(a)(ii) action (to starboard only, 17(c)) for a
// give-way ship from the port bow that does not act: 40 m ships (d_pass
// 288 m, the thesis scale), she at 7.5 m/s on a course 44.5 deg to
// starboard of own's (10 m/s east), meeting own's track 20 m astern of it
// in 65 s; own's goal 1330 m ahead, beyond her track once own has turned
// away to starboard: on any leg to starboard she runs along it beside own.
struct PortBowSlower {
  TestWorld w;
  ManoeuvreDemand d;
  static Vec2 her0() { return Vec2(650.0 - 20.0, 0.0) - heading_vector(-deg(44.5)) * (7.5 * 65.0); }
  PortBowSlower()
      : w(ship("own", 0, 0, 0.0, 10.0, VesselType::power_driven, 40.0, 10.0),
          {ship("other", her0().x(), her0().y(), -deg(44.5), 7.5, VesselType::power_driven, 40.0, 10.0)}) {
    w.goal(1330, 0);
    d = demand(w.other(), true);
    d.stand_on = true;
  }
};
constexpr double kPass40_m = 288.0;  // d_pass of two 40 m ships
// The leg in hand of `m` with the time own would reach its goal, turning
// for it once that course passes her at d_pass, speeding up to 10 m/s.
double arrival_in_hand(const WorldView& v, const std::vector<ManoeuvreDemand>& ds, const Rule08Manoeuvre& m) {
  LegQuery q;
  q.base_course_rad = 0.0;
  q.v_cruise_mps = std::min(10.0, m.state().speed_limit_mps);
  q.required_m = {kPass40_m};
  q.course_rad = m.state().course_rad;
  q.resume = true;
  q.resume_m = {kPass40_m + 100.0 * (1.0 - std::cos(std::min(std::abs(m.state().alteration_rad), 0.5 * kPi)))};
  q.target_m = Vec2(1330.0, 0.0);
  q.v_target_mps = 10.0;
  q.free_m = {kPass40_m};
  return predict_leg(v, ds, q, m.config()).t_arrive_s;
}
}  // namespace

TEST_CASE("Rule 8: a leg that passes but runs beside her with the goal beyond her track is not taken when slowing "
          "on the base course gets own there much sooner",
          "[rule08]") {
  PortBowSlower c;
  TestWorld& w = c.w;
  const std::vector<ManoeuvreDemand> ds = {c.d};
  Rule08Config no_weigh = cheapest_config();  // hold_ratio 100: the arrival is not weighed either
  Rule08Manoeuvre m_cheapest(no_weigh), m;
  first_cycles(w.view, ds, m, m_cheapest);
  const double t_cheapest = arrival_in_hand(w.view, ds, m_cheapest);
  const double t_chosen = arrival_in_hand(w.view, ds, m);
  INFO("cheapest " << m_cheapest.state().alteration_rad * 180.0 / kPi << " deg at "
                   << m_cheapest.state().speed_limit_mps << " m/s, at the goal in " << t_cheapest << " s; chosen "
                   << m.state().alteration_rad * 180.0 / kPi << " deg at " << m.state().speed_limit_mps
                   << " m/s, in " << t_chosen << " s");
  // The cheapest passing leg: a turn to starboard at full speed, beside her.
  REQUIRE(m_cheapest.state().alteration_rad < 0.0);
  REQUIRE_FALSE(std::isfinite(m_cheapest.state().speed_limit_mps));
  // Chosen: the base course at a reduced speed (she crosses ahead), that
  // passes her at d_pass too and is at the goal sooner by more than half the
  // cheapest leg's delay (the straight run takes 133 s).
  CHECK(m.state().alteration_rad == 0.0);
  REQUIRE(std::isfinite(m.state().speed_limit_mps));
  CHECK(m.state().speed_limit_mps < 10.0);
  CHECK(m.state().score >= 1.0);
  CHECK(t_chosen - 133.0 < 0.5 * (t_cheapest - 133.0));
}

TEST_CASE("Rule 8: slowed on its base course, own speeds up once that course at cruise speed passes her at d_pass",
          "[rule08]") {
  // As above; she runs on down her track, own holds its base course at the
  // chosen speed, one cycle a second.
  PortBowSlower c;
  WorldView& v = c.w.view;
  Rule08Manoeuvre m;
  BehaviorData first;
  m.process(v, {c.d}, first);
  REQUIRE(m.active());
  REQUIRE(std::isfinite(m.state().speed_limit_mps));
  const double v_slow = m.state().speed_limit_mps;
  REQUIRE(v_slow < 10.0);
  REQUIRE(m.state().alteration_rad == 0.0);
  const Vec2 her0 = c.w.other().position_m;
  const Vec2 her_v = c.w.other().velocity_mps();
  double x = 0.0, t_up = -1.0;
  for (double t = 1.0; t <= 200.0 && t_up < 0.0; t += 1.0) {
    x += v_slow;
    v.own.position_m = Vec2(x, 0.0);
    v.own.speed_mps = v_slow;
    v.others[0].position_m = her0 + her_v * t;
    BehaviorData b;
    m.process(v, {c.d}, b);
    if (!std::isfinite(m.state().speed_limit_mps)) t_up = t;
  }
  INFO("slowed to " << v_slow << " m/s, up again at " << t_up << " s");
  REQUIRE(t_up > 0.0);
  // By then she is crossing ahead of own, and the base course at cruise
  // speed passes her at d_pass (less half her give-way line) astern.
  CHECK(c.w.other().position_m.x() > v.own.position_m.x() + kPass40_m);
  const Cpa cpa = compute_cpa(v.own.position_m, Vec2(10.0, 0.0), c.w.other().position_m, her_v);
  CHECK((cpa.t_cpa_s <= 0.0 || cpa.d_cpa_m >= kPass40_m - 60.0));
}

TEST_CASE("Rule 8's prediction frees the course to the target only once she is past, as the situation ends",
          "[rule08]") {
  // thesis-m3-04 at 60 s (40 m craft, d_pass 288 m): own on a 95 deg leg to
  // starboard, heading south at 10 m/s, beside t3 (not under command,
  // 13.4 m/s, 7 deg to port of own's course, 1.1 km off on the port
  // quarter); the goal lies to the north-east, beyond her track. The course
  // to the goal passes astern of her at d_pass from about 60 s on while
  // she still closes; the give-way situation ends (past_and_clear) only once
  // the range no longer closes, at the CPA of the two tracks.
  TestWorld w(ship("own", 460.0, -337.0, -deg(97.1), 10.0, VesselType::power_driven, 40.0, 10.0),
              {ship("t3", 992.0, 619.0, -deg(82.6), 13.38, VesselType::not_under_command, 40.0, 10.0)});
  w.goal(2547.0, 0.0);
  const std::vector<ManoeuvreDemand> ds = {demand(w.other(), false, true)};  // rule 18: astern of her
  LegQuery q;
  q.course_rad = -deg(97.1);
  q.base_course_rad = -deg(97.1);
  q.v_cruise_mps = 10.0;
  q.required_m = {kPass40_m};
  q.target_m = Vec2(2547.0, 0.0);
  q.v_target_mps = 10.0;
  q.free_m = {kPass40_m};
  const LegPrediction p = predict_leg(w.view, ds, q, Rule08Config{});
  const Cpa cpa = compute_cpa(w.view.own, w.other());
  INFO("free at " << p.t_free_s << " s; the range stops closing at " << cpa.t_cpa_s << " s");
  REQUIRE(cpa.t_cpa_s > 60.0);
  REQUIRE(p.t_free_s > 0.0);
  CHECK(p.t_free_s >= cpa.t_cpa_s - 1.0);
  CHECK(p.t_free_s <= cpa.t_cpa_s + 5.0);
}

namespace {
// deep_sea-b045-c330-k0.5-fishing at 1722 s, the situation's start: own,
// 250 m at 7.5 m/s east (omega 0.00857 rad/s, a_max 0.008, a_min -0.012
// m/s^2, d_pass 2222 m), gives way by rule 18 to a fishing vessel (70 m,
// 5.5 m/s, on a course 30 deg to starboard of own's) 4.1 km off on the port
// bow; her track meets own's 8 km ahead, own's goal 16.4 km ahead.
struct SlowFishingFromPort {
  TestWorld w;
  ManoeuvreDemand d;
  SlowFishingFromPort()
      : w(ship("own", 12918.0, 0.0, 0.0, 7.5, VesselType::power_driven, 250.0, 40.0),
          {ship("t1", 16056.1, 2955.4, -kPi / 6.0, 5.49, VesselType::fishing, 70.0, 14.0)}) {
    w.own_class.omega_max_radps = 0.00857143;
    w.own_class.a_max_mps2 = 0.008;
    w.own_class.a_min_mps2 = -0.012;
    w.own_class.v_max_mps = 7.5;
    w.goal(29298.0, 0.0);
    d = demand(w.other(), false, true);  // rule 18 from port, converging: astern of her
  }
};
}  // namespace

TEST_CASE("Rule 8: a leg that leaves own ahead of a slower ship, beside her, with the goal beyond her track, "
          "is slowed so that she crosses ahead",
          "[rule08]") {
  SlowFishingFromPort c;
  WorldView& v = c.w.view;
  const std::vector<ManoeuvreDemand> ds = {c.d};
  // 45 deg to starboard at full speed passes her, but along it own is faster
  // than she (7.5 cos 15 deg > 5.5 m/s): it draws ahead of her and the course
  // to the goal crosses ahead of her throughout the prediction.
  const Rule08Config cfg;
  LegQuery q;
  q.base_course_rad = 0.0;
  q.course_rad = -deg(45.0);
  q.v_cruise_mps = 7.5;
  q.required_m = {cfg.situation.d_pass_m(v, c.w.other())};
  q.target_m = Vec2(29298.0, 0.0);
  q.v_target_mps = 7.5;
  q.free_m = q.required_m;
  const LegPrediction full = predict_leg(v, ds, q, cfg);
  CHECK(full.score >= 1.0);
  CHECK(full.t_free_s < 0.0);
  CHECK_FALSE(std::isfinite(full.t_arrive_s));  // never free: no arrival predicted
  // The manoeuvre: a substantial alteration to starboard (rule 16), held at
  // a reduced speed (8(e)), so that she draws ahead and own passes astern.
  Rule08Manoeuvre m;
  BehaviorData b;
  m.process(v, ds, b);
  REQUIRE(m.active());
  INFO(m.state().alteration_rad * 180.0 / kPi << " deg at " << m.state().speed_limit_mps << " m/s");
  CHECK(m.state().alteration_rad <= -deg(30.0) + 1e-6);
  REQUIRE(std::isfinite(m.state().speed_limit_mps));
  CHECK(m.state().speed_limit_mps < 5.49 / std::cos(deg(15.0)));
  CHECK(m.state().score >= 1.0);
  // On that leg the course to the goal frees within the prediction.
  q.course_rad = m.state().course_rad;
  q.v_cruise_mps = m.state().speed_limit_mps;
  q.resume = true;
  q.resume_m = q.required_m;
  CHECK(predict_leg(v, ds, q, cfg).t_free_s > 0.0);
}

TEST_CASE("Rule 8: a leg slowed against a leg that never frees own must itself free own within the prediction",
          "[rule08]") {
  // deep_sea-b015-c300-k0.5-fishing at 525 s: own (250 m, 7.5 m/s east)
  // gives way by rule 18 to a fishing vessel (70 m, 2 m/s, heading -60 deg)
  // 7.5 km off, 15 deg on the port bow; the goal 16.4 km ahead. A 30 deg
  // leg at a quarter of own's speed, taken on its straight-run estimate,
  // never freed own (she crosses no sooner).
  TestWorld w(ship("own", 3939.75, 0.0, 0.0, 7.5, VesselType::power_driven, 250.0, 40.0),
              {ship("t1", 11143.5, 1951.1, -deg(60.0), 2.00962, VesselType::fishing, 70.0, 14.0)});
  w.own_class.omega_max_radps = 0.00857143;
  w.own_class.a_max_mps2 = 0.008;
  w.own_class.a_min_mps2 = -0.012;
  w.own_class.v_max_mps = 7.5;
  w.goal(20320.0, 0.0);
  const std::vector<ManoeuvreDemand> ds = {demand(w.other(), false, true)};
  Rule08Manoeuvre m;
  BehaviorData b;
  m.process(w.view, ds, b);
  REQUIRE(m.active());
  INFO(m.state().alteration_rad * 180.0 / kPi << " deg at " << m.state().speed_limit_mps << " m/s");
  CHECK(m.state().alteration_rad <= -deg(30.0) + 1e-6);
  if (std::isfinite(m.state().speed_limit_mps)) {
    // Slowed: that leg frees the course to the goal within the prediction.
    const Rule08Config cfg;
    LegQuery q;
    q.base_course_rad = 0.0;
    q.course_rad = m.state().course_rad;
    q.v_cruise_mps = m.state().speed_limit_mps;
    q.required_m = {cfg.situation.d_pass_m(w.view, w.other())};
    q.resume = true;
    q.resume_m = q.required_m;
    q.target_m = Vec2(20320.0, 0.0);
    q.v_target_mps = 7.5;
    q.free_m = q.required_m;
    CHECK(predict_leg(w.view, ds, q, cfg).t_free_s > 0.0);
  }
}

TEST_CASE("Rule 8: a leg begins abreast of own where its turn onto the leg ends", "[rule08]") {
  // The deep-sea ship: 7.5 m/s, 0.49 deg/s at full rudder, r = 877 m.
  const double omega = deg(0.49);
  const double r = 7.5 / omega;
  ShipSnapshot own = ship("own", 0, 0, 0.0, 7.5);
  SECTION("no turn: the leg begins at own") {
    const Vec2 a = leg_anchor_m(own, 0.0, omega);
    CHECK(a.x() == Approx(0.0).margin(1e-9));
    CHECK(a.y() == Approx(0.0).margin(1e-9));
  }
  SECTION("90 deg to starboard: the leg runs south r to the east of own") {
    const Vec2 a = leg_anchor_m(own, -deg(90.0), omega);
    CHECK(a.x() == Approx(r));
    CHECK(a.y() == Approx(0.0).margin(1e-6));
  }
  SECTION("turning back 40 deg to port onto the base course: r (1 - cos 40) on to starboard") {
    own.heading_rad = -deg(40.0);
    const Vec2 a = leg_anchor_m(own, 0.0, omega);
    CHECK(a.x() == Approx(0.0).margin(1e-6));
    CHECK(a.y() == Approx(-r * (1.0 - std::cos(deg(40.0)))));
    CHECK(-a.y() == Approx(205.0).margin(1.0));
  }
  SECTION("stopped: no swing") {
    own.speed_mps = 0.0;
    own.heading_rad = -deg(40.0);
    const Vec2 a = leg_anchor_m(own, 0.0, omega);
    CHECK(a.norm() == Approx(0.0).margin(1e-9));
  }
}
