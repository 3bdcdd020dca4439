#include "autonomy_process/local_planner/situation_tracker.h"
#include "autonomy_process/local_planner/rules/rule15_crossing.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Tracker: one situation per ship, owned by one rule", "[tracker]") {
  SituationTracker tr;
  TestWorld w(ship("own", 0, 0, 0.0, 10.0), {ship("bravo", 600, 0, kPi - 0.1, 10.0)});
  w.goal(1000, 0);
  BehaviorData d;
  tr.process(w.view, d);
  auto ev = tr.take_events();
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
    CHECK(tr.take_events().empty());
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
    REQUIRE(ev.size() == 2);
    CHECK(ev[0].rule == "rule15");
    CHECK(ev[0].role == Role::stand_on);
    CHECK(ev[1].rule == "rule17");
    REQUIRE(tr.last_moment_with("other"));
    CHECK(count_origin(d, "rule15") == 0);  // keep-course line suspended
    CHECK(count_origin(d, "rule17") >= 1);
    CHECK(tr.active_situations().size() == 2);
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
  SituationTracker tr(std::move(rules), nullptr);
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
}
