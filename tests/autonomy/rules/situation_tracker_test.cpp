#include "autonomy_process/local_planner/situation_tracker.h"
#include "autonomy_process/local_planner/rules/rule15_crossing.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Tracker: one situation per ship, owned by one rule", "[tracker]") {
  SituationTracker tr;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("bravo", 600, 0, kPi - 0.1, 10.0)});
  w.goal(1000, 0);
  BehaviorData d;
  tr.process(w.view, d);
  auto ev = take_changes(tr);
  REQUIRE(ev.size() == 1);
  CHECK(ev[0].kind == SituationEvent::Kind::start);
  CHECK(ev[0].rule == "rule14");
  CHECK(ev[0].other_ship == "bravo");
  CHECK(ev[0].role == Role::give_way);
  CHECK(ev[0].text.find("rule14 head-on with bravo: give_way") == 0);
  CHECK(count_origin(d, "rule14") == 2);  // port-side fence, keep-out over bravo
  CHECK(count_origin(d, "rule08") == 1);  // the manoeuvre's course line
  REQUIRE(tr.manoeuvre().active());
  CHECK(tr.manoeuvre().state().alteration_rad < 0.0);  // to starboard

  SECTION("the same world again: no new event") {
    BehaviorData d2;
    tr.process(w.view, d2);
    CHECK(tr.take_events().empty());
    CHECK(count_origin(d2, "rule14") == 2);
  }
  SECTION("evading to starboard turns the geometry into a crossing: still rule 14") {
    w.view.t_s = 10.0;
    w.view.own.position_m = {100, -10};
    w.view.own.heading_rad = -0.4;
    w.view.others[0].position_m = {450, 10};
    // On its own, rule 15 would now start a situation with bravo.
    REQUIRE(Rule15Crossing().start(w.view, w.other()));
    BehaviorData d2;
    tr.process(w.view, d2);
    // No start or end (the jump makes the manoeuvre re-plan: a decision).
    for (const auto& e : tr.take_events()) CHECK(e.kind == SituationEvent::Kind::decision);
    REQUIRE(tr.encounter_with("bravo"));
    CHECK(tr.encounter_with("bravo")->rule == "rule14");
    CHECK(count_origin(d2, "rule15") == 0);
    CHECK(count_origin(d2, "rule14") == 2);
  }
  SECTION("past and clear: the end is reported once") {
    w.view.own.position_m = {400, -80};
    w.view.others[0].position_m = {250, 0};
    BehaviorData d2;
    tr.process(w.view, d2);
    ev = tr.take_events();
    REQUIRE(ev.size() == 1);
    CHECK(ev[0].kind == SituationEvent::Kind::end);
    CHECK(ev[0].rule == "rule14");
    CHECK(d2.sources.empty());
    CHECK(tr.active_situations().empty());
    CHECK_FALSE(tr.manoeuvre().active());
  }
  SECTION("a ship that disappeared ends its situation") {
    w.view.others.clear();
    BehaviorData d2;
    tr.process(w.view, d2);
    ev = tr.take_events();
    REQUIRE(ev.size() == 1);
    CHECK(ev[0].kind == SituationEvent::Kind::end);
    CHECK(ev[0].text.find("ship gone") != std::string::npos);
    CHECK_FALSE(tr.encounter_with("bravo"));
  }
}

TEST_CASE("Tracker: own ship being overtaken stands on", "[tracker]") {
  SituationTracker tr;
  TestWorld w(ship("own", 0, 0, 0.0, 3.0), {ship("fast", -300, 20, 0.0, 10.0)});
  w.goal(1000, 0);
  BehaviorData d;
  tr.process(w.view, d);
  const Situation* s = tr.encounter_with("fast");
  REQUIRE(s);
  CHECK(s->rule == "rule13");
  CHECK(s->role == Role::stand_on);
  REQUIRE(d.sources.size() == 1);
  CHECK(d.sources[0].kind == SourceKind::directed_line);
}

TEST_CASE("Tracker: priority order", "[tracker]") {
  SituationTracker tr;
  SECTION("overtaking a fishing vessel is rule 13, not rule 18") {
    TestWorld w(ship("own", -300, 10, 0.0, 10.0), {ship("fisher", 0, 0, 0.0, 3.0, VesselType::fishing)});
    BehaviorData d;
    tr.process(w.view, d);
    REQUIRE(tr.encounter_with("fisher"));
    CHECK(tr.encounter_with("fisher")->rule == "rule13");
  }
  SECTION("crossing a fishing vessel is rule 18") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0), {ship("fisher", 100, 150, -2.3, 5.0, VesselType::fishing)});
    BehaviorData d;
    tr.process(w.view, d);
    REQUIRE(tr.encounter_with("fisher"));
    CHECK(tr.encounter_with("fisher")->rule == "rule18");
  }
  SECTION("situations are listed by ship name") {
    TestWorld w(ship("own", -400, 0, 0.0, 5.0),
                {ship("zulu", 100, 150, -2.3, 5.0, VesselType::fishing), ship("alpha", 300, 0, kPi, 5.0)});
    BehaviorData d;
    tr.process(w.view, d);
    const auto all = tr.active_situations();
    REQUIRE(all.size() == 2);
    CHECK(all[0].other_ship == "alpha");
    CHECK(all[1].other_ship == "zulu");
  }
}

TEST_CASE("Tracker: the rule-17 layer", "[tracker]") {
  SituationTracker tr;
  SECTION("scenario 5.1.11 close in: on top of the stand-on situation, which pauses") {
    const double t = 34.63 - 15.0;
    const Vec2 o = Vec2(100, 300) + heading_vector(-2.0) * (10.0 * t);
    TestWorld w(ship("own", -400 + 10.0 * t, 0, 0.0, 10.0), {ship("other", o.x(), o.y(), -2.0, 10.0)});
    w.goal(400, 0);
    BehaviorData d;
    tr.process(w.view, d);
    const auto ev = tr.take_events();
    // 17(b) (t_cpa 20 s): the alg. 7 lines, also with rule17.manoeuvre.
    REQUIRE(ev.size() == 2);
    CHECK(ev[0].rule == "rule15");
    CHECK(ev[0].role == Role::stand_on);
    CHECK(ev[1].rule == "rule17");
    CHECK(ev[1].text.find("17(b)") != std::string::npos);
    REQUIRE(tr.last_moment_with("other"));
    CHECK(count_origin(d, "rule15") == 0);  // keep-course line suspended
    CHECK(count_origin(d, "rule17") >= 1);
    CHECK_FALSE(tr.manoeuvre().active());
    CHECK(tr.active_situations().size() == 2);
  }
  SECTION("17(a)(ii) (150 m ships, she is not acting): one rule-8 manoeuvre, to starboard, and its decision") {
    const double v = 5.14;
    TestWorld w(ship("own", -7857, 0, 0.0, v, VesselType::power_driven, 150, 25),
                {ship("other", 0, 7857, -0.5 * kPi, v, VesselType::power_driven, 150, 25)});
    w.own_class.omega_max_radps = 0.01;
    w.own_class.v_max_mps = v;
    w.goal(9000, 0);
    std::vector<SituationEvent> ev;
    BehaviorData d;
    for (double t = 0.0; t <= 800.0 && !tr.last_moment_with("other"); t += 1.0) {
      w.view.t_s = t;
      w.view.own.position_m.x() = -7857 + v * t;
      w.view.others[0].position_m.y() = 7857 - v * t;
      d = BehaviorData{};
      tr.process(w.view, d);
      for (auto& e : tr.take_events()) ev.push_back(e);
    }
    REQUIRE(tr.last_moment_with("other"));
    REQUIRE(ev.size() == 3);
    CHECK(ev[1].rule == "rule17");
    CHECK(ev[1].text.find("17(a)(ii)") != std::string::npos);
    CHECK(ev[2].kind == SituationEvent::Kind::decision);
    CHECK(ev[2].text.find("rule 17(a)(ii)") != std::string::npos);
    // t_cpa when it acted: her act time, 52 + 721 = 773 s.
    CHECK(7857 - v * w.view.t_s == Approx(v * 773.0).margin(v * 5.0));
    REQUIRE(tr.manoeuvre().active());
    CHECK(tr.manoeuvre().state().alteration_rad <= -deg(30.0));  // to starboard, readily apparent
    CHECK(count_origin(d, "rule17") == 0);
    CHECK(count_origin(d, "rule08") == 1);
  }
  SECTION("rule17.manoeuvre 0: the alg. 7 lines of the thesis") {
    SituationTracker t7({{"rule17.manoeuvre", 0.0}});
    const double t = 34.63 - 15.0;
    const Vec2 o = Vec2(100, 300) + heading_vector(-2.0) * (10.0 * t);
    TestWorld w(ship("own", -400 + 10.0 * t, 0, 0.0, 10.0), {ship("other", o.x(), o.y(), -2.0, 10.0)});
    w.goal(400, 0);
    BehaviorData d;
    t7.process(w.view, d);
    CHECK(t7.take_events().size() == 2);
    CHECK(count_origin(d, "rule17") >= 1);
    CHECK_FALSE(t7.manoeuvre().active());
  }
  SECTION("stand on first, then the last-moment layer once close") {
    TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("other", 100, 300, -2.0, 10.0)});
    w.goal(400, 0);
    BehaviorData d;
    tr.process(w.view, d);
    CHECK_FALSE(tr.last_moment_with("other"));
    CHECK(count_origin(d, "rule15") == 1);
  }
  SECTION("not while own gives way (5.1.10 close in)") {
    const double t = 34.63 - 15.0;
    const Vec2 o = Vec2(100, -300) + heading_vector(2.0) * (10.0 * t);
    TestWorld w(ship("own", -400 + 10.0 * t, 0, 0.0, 10.0), {ship("other", o.x(), o.y(), 2.0, 10.0)});
    BehaviorData d;
    tr.process(w.view, d);
    REQUIRE(tr.encounter_with("other"));
    CHECK(tr.encounter_with("other")->role == Role::give_way);
    CHECK_FALSE(tr.last_moment_with("other"));
  }
}

namespace {
// A rule whose situation is over as soon as it starts.
struct AlwaysOver : EncounterRule {
  const char* tag() const override { return "rule99"; }
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override {
    Situation s;
    s.rule = tag();
    s.other_ship = other.name;
    s.role = Role::give_way;
    s.start_t_s = world.t_s;
    return s;
  }
  bool end(const WorldView&, const ShipSnapshot&, const Situation&) const override { return true; }
  void process(const WorldView&, const ShipSnapshot&, Situation&, BehaviorData&) const override {}
};
}  // namespace

TEST_CASE("Tracker: a situation its own end test closes at once is not started", "[tracker]") {
  std::vector<std::unique_ptr<EncounterRule>> rules;
  rules.push_back(std::make_unique<AlwaysOver>());
  EncounterRules set;
  set.encounter = std::move(rules);
  SituationTracker tr(std::move(set));
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("bravo", 600, 0, kPi, 10.0)});
  for (int k = 0; k < 3; ++k) {
    BehaviorData d;
    w.view.t_s = 0.1 * k;
    tr.process(w.view, d);
    CHECK(tr.take_events().empty());  // before: start, end, start, end ...
    CHECK(tr.active_situations().empty());
  }
}

TEST_CASE("Tracker: stand-on lines pause while own manoeuvres for another ship", "[tracker]") {
  SituationTracker tr;
  // Head-on with bravo (own gives way) and a crossing ship from port for
  // which own stands on (5.1.11 geometry, t_cpa 35 s).
  TestWorld w(ship("own", -400, 0, 0.0, 10.0),
              {ship("bravo", 180, -10, kPi, 10.0), ship("charlie", 100, 300, -2.0, 10.0)});
  w.goal(2000, 0);
  BehaviorData d;
  tr.process(w.view, d);
  REQUIRE(tr.encounter_with("bravo"));
  REQUIRE(tr.encounter_with("charlie"));
  CHECK(tr.encounter_with("charlie")->role == Role::stand_on);
  REQUIRE(tr.manoeuvre().active());
  int stand_on_lines = 0;
  for (const auto& s : d.sources) stand_on_lines += s.origin == "rule15" && s.kind == SourceKind::directed_line;
  CHECK(stand_on_lines == 0);
  // Rule 2(b): the manoeuvre for bravo answers charlie too, and says so.
  const auto& ships = tr.manoeuvre().state().ships;
  CHECK(std::find(ships.begin(), ships.end(), "charlie") != ships.end());
  bool told = false;
  for (const auto& e : tr.take_events())
    told = told || (e.kind == SituationEvent::Kind::decision && e.text.find("rule 2(b)") != std::string::npos);
  CHECK(told);
}

TEST_CASE("Tracker: the CPA achieved is in the end text", "[tracker]") {
  SituationTracker tr;
  TestWorld w(ship("own", -400, 0, 0.0, 10.0), {ship("bravo", 400, -40, kPi, 10.0)});
  w.goal(2000, 0);
  std::string end_text;
  for (int k = 0; k < 1200 && end_text.empty(); ++k) {
    BehaviorData d;
    w.view.t_s = 0.1 * k;
    tr.process(w.view, d);
    for (const auto& e : tr.take_events())
      if (e.kind == SituationEvent::Kind::end) end_text = e.text;
    // Both keep course (no combiner here): they pass 40 m apart at t = 40 s.
    w.view.own.position_m.x() += 1.0;
    w.view.others[0].position_m.x() -= 1.0;
  }
  REQUIRE_FALSE(end_text.empty());
  CHECK(end_text.find("CPA achieved 40 m at 40 s") != std::string::npos);
}

TEST_CASE("Rule set: the standard rules by contract, in their order", "[tracker]") {
  const RuleSet r = standard_rule_set({});
  std::vector<std::string> modules, encounter;
  for (const auto& m : r.modules) modules.push_back(m->tag());
  for (const auto& e : r.encounters.encounter) encounter.push_back(e->tag());
  CHECK(modules == std::vector<std::string>{"rule06", "rule09", "rule10"});
  CHECK(encounter == std::vector<std::string>{"rule13", "rule18", "rule12", "rule14", "rule15"});
  REQUIRE(r.encounters.last_moment);
  CHECK(std::string(r.encounters.last_moment->tag()) == "rule17");
  REQUIRE(r.encounters.manoeuvre);
  CHECK(std::string(r.encounters.manoeuvre->tag()) == "rule08");
  REQUIRE(r.encounters.visibility);
  CHECK(std::string(r.encounters.visibility->tag()) == "rule19");
}

namespace {
struct StateA {
  int n = 0;
};
struct StateB {
  double x = 0.0;
};
}  // namespace

TEST_CASE("Situation state: typed, one struct per rule", "[tracker]") {
  Situation s;
  CHECK(rule_state<StateA>(s) == nullptr);  // a hand-made situation holds none
  mutable_rule_state<StateA>(s).n = 3;
  REQUIRE(rule_state<StateA>(s));
  CHECK(rule_state<StateA>(s)->n == 3);
  CHECK(rule_state<StateB>(s) == nullptr);  // another rule's type is not read as this one
  set_rule_state(s, StateB{2.5});
  CHECK(rule_state<StateA>(s) == nullptr);
  CHECK(rule_state<StateB>(s)->x == 2.5);
  const Situation copy = s;  // copies with the situation
  CHECK(rule_state<StateB>(copy)->x == 2.5);
}

TEST_CASE("Past and clear: a stand-on ship's CPA achieved fades as the range opens", "[tracker]") {
  // The sweep's three-ship case (40 m craft, 10 m/s, omega 0.1 rad/s): own
  // stood on for t2 crossing from port, turned 105 deg away under
  // 17(a)(ii) and passed her at 541 m (d_pass 288 m). She heads south-east
  // and is past; the goal lies to the north-east, beyond her track, so the
  // way back closes on her again before it opens.
  Situation s;
  s.rule = "rule15";
  s.role = Role::stand_on;
  s.min_range_m = 541.0;
  const auto clear_at = [&](const ShipSnapshot& own, const ShipSnapshot& her) {
    TestWorld w(own, {her});
    w.own_class.omega_max_radps = 0.1;
    w.own_class.v_max_mps = 10.0;
    w.goal(2457, 0);
    const SituationConfig cfg;
    REQUIRE(cfg.d_pass_m(w.view, w.other()) == Approx(288.0));
    REQUIRE_FALSE(is_approaching(w.view.own, w.other()));
    // Within the far range throughout: the CPA achieved still counts.
    REQUIRE((her.position_m - own.position_m).norm() < cfg.end_return_far_ratio * 288.0);
    const bool d_pass_only = way_back_passes(w.view, w.other(), cfg, 288.0);
    return std::pair{past_and_clear(w.view, w.other(), s, cfg), d_pass_only};
  };
  const auto at = [](double ox, double oy, double opsi, double hx, double hy) {
    return std::pair{ship("own", ox, oy, opsi, 10.0, VesselType::power_driven, 40.0, 10.0),
                     ship("t2", hx, hy, -1.00257, 9.24219, VesselType::power_driven, 40.0, 10.0)};
  };
  SECTION("range 773 m, the way back ~300 m: d_pass alone would end it, the CPA achieved still holds own") {
    const auto [o, h] = at(1153.6, -1039.1, -1.5963, 1615.0, -418.8);
    const auto [clear, d_pass_only] = clear_at(o, h);
    CHECK(d_pass_only);
    CHECK_FALSE(clear);
  }
  SECTION("range 822 m, the way back ~360 m (1.25 d_pass): past and clear, though short of 3 d_pass") {
    const auto [o, h] = at(1151.8, -1139.1, -1.5822, 1664.7, -496.7);
    CHECK(clear_at(o, h).first);
  }
}

TEST_CASE("Past and clear: a stand-on ship slowed by its action speeds up on the way back", "[tracker]") {
  // deep_sea-b045-c330-k0.5-power at 2600 s (250 m ship, 7.5 m/s, omega
  // 0.00857 rad/s, a_max 0.008 m/s^2): the 17(a)(ii) leg, 40 deg to
  // starboard at 3.8 m/s, let t1 (5.5 m/s, heading -30 deg) cross ahead
  // from port; the goal lies to the east-north-east, beyond her track. At
  // its slow speed the way back passes her ahead at about her CPA achieved
  // (2025 m); speeding up to 7.5 m/s (460 s at a_max) it crosses her bow
  // at about 1 km.
  Situation s;
  s.rule = "rule15";
  s.role = Role::stand_on;
  s.min_range_m = 2025.0;
  const auto own_at = [](double v) {
    return ship("own", 18446.0, -1080.0, -37.7 * kPi / 180.0, v, VesselType::power_driven, 250.0, 40.0);
  };
  const ShipSnapshot her = ship("t1", 20229.0, 546.0, -kPi / 6.0, 5.49, VesselType::power_driven, 250.0, 40.0);
  const auto clear = [&](double own_v, double v_max) {
    TestWorld w(own_at(own_v), {her});
    w.own_class.omega_max_radps = 0.00857143;
    w.own_class.a_max_mps2 = 0.008;
    w.own_class.v_max_mps = v_max;
    w.goal(29298.0, 0.0);
    const SituationConfig cfg;
    REQUIRE_FALSE(is_approaching(w.view.own, w.other()));
    return past_and_clear(w.view, w.other(), s, cfg);
  };
  SECTION("at its cruise speed already (v_max 3.84 m/s): past and clear") { CHECK(clear(3.84, 3.84)); }
  SECTION("slowed to 3.84 of 7.5 m/s: not yet, the way back at speed would cross her bow") {
    CHECK_FALSE(clear(3.84, 7.5));
  }
}

TEST_CASE("Past and clear: a give-way ship slowed for its manoeuvre speeds up on the way back", "[tracker]") {
  // deep_sea-b045-c330-k0.5-fishing at 1887 s (250 m ship, 7.5 m/s, omega
  // 0.00857 rad/s, a_max 0.008 m/s^2, d_pass 2222 m): own gives way by rule
  // 18 to t1 (fishing, 5.5 m/s, heading -30 deg) on a 45 deg leg to
  // starboard slowed to 5.5 m/s; she is 4.2 km off on the port bow, the goal
  // to the east-north-east beyond her track. At 5.5 m/s the way back passes
  // her at d_pass; speeding up to 7.5 m/s it closes to well inside it.
  Situation s;
  s.rule = "rule18";
  s.role = Role::give_way;
  s.min_range_m = 4178.0;
  const ShipSnapshot her = ship("t1", 16840.1, 2502.7, -kPi / 6.0, 5.49, VesselType::fishing, 70.0, 14.0);
  const auto clear = [&](double v_max) {
    TestWorld w(ship("own", 13759.7, -577.5, -0.94565, 5.52, VesselType::power_driven, 250.0, 40.0), {her});
    w.own_class.omega_max_radps = 0.00857143;
    w.own_class.a_max_mps2 = 0.008;
    w.own_class.v_max_mps = v_max;
    w.goal(29298.0, 0.0);
    const SituationConfig cfg;
    REQUIRE(cfg.d_pass_m(w.view, w.other()) == Approx(2222.4));
    REQUIRE_FALSE(is_approaching(w.view.own, w.other()));
    return past_and_clear(w.view, w.other(), s, cfg);
  };
  SECTION("at its cruise speed already (v_max 5.52 m/s): past and clear") { CHECK(clear(5.52)); }
  SECTION("slowed to 5.52 of 7.5 m/s: not yet, the way back at speed would close on her") {
    CHECK_FALSE(clear(7.5));
  }
}

TEST_CASE("Left behind: a stand-on ship's way back must not close on her again", "[tracker]") {
  // deep_sea-m3-01 at 1388 s (250 m ships, omega 0.00857 rad/s): own,
  // stand-on for t1 crossing from port, gave way to t3 (rule 2(b)) and is
  // 1.2 km ahead of t1, 2.5 km off; she heads south across own's wake. The
  // way back to the goal (7 deg to port) brings her to ~2530 m.
  const ShipSnapshot own = ship("own", 8507.9, -4582.7, 0.0, 7.5, VesselType::power_driven, 250.0, 40.0);
  const ShipSnapshot her = ship("t1", 7273.4, -2319.7, -1.40544, 4.84324, VesselType::power_driven, 250.0, 40.0);
  TestWorld w(own, {her});
  w.own_class.omega_max_radps = 0.00857143;
  w.own_class.a_max_mps2 = 0.008;
  w.own_class.v_max_mps = 7.5;
  w.goal(23109.0, 0.0);
  const SituationConfig cfg;
  REQUIRE(left_behind(w.view, w.other(), cfg.d_ofs_m(w.view.own, w.other())));
  REQUIRE(no_new_risk_back(w.view, w.other(), cfg));
  const double range = (her.position_m - own.position_m).norm();
  const Vec2 v_back = *reaim_velocity(w.view, cfg);
  CHECK(closest_on_turn_to_m(w.view, v_back, w.other()) < range - 10.0);
  Situation s;
  s.rule = "rule15";
  s.min_range_m = range;
  SECTION("stand-on: not ended") {
    s.role = Role::stand_on;
    CHECK_FALSE(left_behind_end(w.view, w.other(), s, cfg));
  }
  SECTION("give-way: ended as before") {
    s.role = Role::give_way;
    CHECK(left_behind_end(w.view, w.other(), s, cfg));
  }
}

TEST_CASE("Way back: the turn to the target may close on her where both courses do not", "[tracker]") {
  // deep_sea-b105-c330-k1.5-power at 2722 s: own on its base course (east)
  // at t1's CPA (2487 m), t1 (10.2 m/s, heading -30 deg) crossing ahead
  // from port; the goal is 39 deg to port. Neither the base course nor the
  // course to the goal closes on her, but the headings between do.
  const ShipSnapshot own = ship("own", 18695.9, -4030.6, 0.0, 7.5, VesselType::power_driven, 250.0, 40.0);
  const ShipSnapshot her = ship("t1", 21096.3, -3378.8, -kPi / 6.0, 10.2452, VesselType::power_driven, 250.0, 40.0);
  TestWorld w(own, {her});
  w.own_class.omega_max_radps = 0.00857143;
  w.own_class.v_max_mps = 7.5;
  w.goal(23606.0, 0.0);
  const SituationConfig cfg;
  const Vec2 v_base = heading_vector(0.0) * 7.5;
  const Vec2 v_goal = *reaim_velocity(w.view, cfg);
  const Vec2 v_mid = heading_vector(0.2) * 7.5;
  CHECK(range_rate_mps(own.position_m, v_base, her.position_m, her.velocity_mps()) > -0.05);
  CHECK(range_rate_mps(own.position_m, v_goal, her.position_m, her.velocity_mps()) > 0.0);
  CHECK(range_rate_mps(own.position_m, v_mid, her.position_m, her.velocity_mps()) < 0.0);
  const double range = (her.position_m - own.position_m).norm();
  CHECK(closest_on_turn_to_m(w.view, v_goal, w.other()) < range - 0.1);  // 0.6 m: a flat CPA
}

TEST_CASE("Tracker: a rule's note on its situation (rule 19's first manoeuvre) is reported once as a decision",
          "[tracker][rule19]") {
  // thesis-m3-07-rv at its start (rule19_restricted_visibility_test.cpp):
  // in fog no first manoeuvre for t2 keeps d_cq from all three ships, and
  // holding course slowed keeps each at d_cpa_max; the event names the ship
  // that decided it.
  SituationTracker tr;
  TestWorld w(ship("own", 0, 0, 0.0, 6.4), {ship("t2", 554.3, -272.1, 0.426348, 3.6648),
                                            ship("t1", 406.3, -585.5, 1.5822, 9.29104),
                                            ship("t3", 827.2, 754.1, -1.78261, 7.21024)});
  w.own_class.length_m = 40.0;
  w.own_class.v_max_mps = 10.0;
  w.own_class.a_max_mps2 = 0.5;
  w.own_class.a_min_mps2 = -1.0;
  w.own_class.omega_max_radps = 0.1;
  w.view.own.length_m = w.view.others[0].length_m = 40.0;
  w.view.others[1].length_m = w.view.others[2].length_m = 15.0;
  w.view.environment.sight_ratio = 0.4;
  w.goal(2276.0, 0.0);
  BehaviorData d;
  tr.process(w.view, d);
  const std::vector<SituationEvent> ev = tr.take_events();
  int notes = 0;
  for (const SituationEvent& e : ev) {
    if (e.kind != SituationEvent::Kind::decision || e.rule != "rule19") continue;
    ++notes;
    INFO(e.text);
    CHECK(e.text.find("rule19 first manoeuvre for " + e.other_ship) == 0);
    if (e.other_ship == "t2") CHECK(e.text.find("decided by t") != std::string::npos);
  }
  CHECK(notes >= 1);
  SECTION("the same note is not reported again") {
    BehaviorData d2;
    w.view.t_s = 0.1;
    tr.process(w.view, d2);
    for (const SituationEvent& e : tr.take_events())
      CHECK_FALSE((e.kind == SituationEvent::Kind::decision && e.rule == "rule19"));
  }
}
