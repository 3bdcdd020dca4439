// The state machine of the encounter rules (thesis ch. 4.2.4.3, alg. 4; SPEC
// section 3), run as one general module of the local planner.
//
// Per other ship it owns at most ONE encounter situation, owned by one rule
// for its whole life: a rule-14 evasion that turns the geometry into a
// crossing stays rule 14 until rule 14 says it has ended (the thesis let it
// flip into rule 15, ch. 6.1). Each cycle, for every other ship (alg. 4):
//   in a situation:  rule.end ? remove : rule.process
//   else:            the first rule whose start test fires (and whose end
//                    test does not close the new situation at once, which
//                    made start and end alternate every cycle), in this
//                    priority order, adds a situation (role fixed) and
//                    processes it:
//     1. rule 13 overtaking / being overtaken (any types; "notwithstanding
//        rules 4-18", and rule 18 yields to it);
//     2. rule 18 responsibilities (the types differ, table 2.1);
//     3. rule 12 sailing vessels (both sailing);
//     4. rule 14 head-on, then 5. rule 15 crossing (both power-driven)
//   (the order of rules/rule_set.cpp).
//   The type preconditions make 2-5 mutually exclusive; 13 before 14/15
//   keeps an overtaking ship from being taken for a crossing one.
// Sight (rule 19, rules/rule19_restricted_visibility.h): per other ship the
// visibility rule says each cycle whether the pair is in sight (with
// hysteresis, the last answer kept here). Rules 12-18 and the rule-17 layer
// (COLREG section II) apply only to pairs in sight; for the others the
// visibility rule alone starts a situation. A situation of the wrong set
// ends when sight changes (reason "not in sight" / "in sight"; the other set
// may start from the next cycle). Rule 19 situations are not fed to the
// rule-8 manoeuvre: their avoiding action has turn limits it does not know.
// On top, per other ship, the rule-17 layer (last-moment action): tried and
// kept only while own is not giving way to that ship (it is stand-on or has
// no situation with it); while it is active the stand-on processing of the
// encounter (keep course) is suspended, since the two would fight.
// The give-way situations together are resolved by ONE rule-8 manoeuvre
// (rules/rule08_manoeuvre.h), fed with what each rule demands
// (EncounterRule::passing_demand); while it is active, stand-on situations
// do not lay their keep-course line either (the manoeuvre keeps those ships
// no closer than they would come anyway).
// Each cycle: (1) starts and ends of all situations, (2) the manoeuvre, (3)
// the processing of every situation. The rules are met only through their
// contracts (rule_module.h, manoeuvre.h): the rule-17 layer is the
// LastMomentRule, rule 19 the VisibilityRule, rule 8 the ManoeuvreRule.
//
// Beyond the thesis (rules 2(b), 17(a)(ii), good seamanship at any scale):
// - The rule-17 layer starts on 17(b) (eq. 4.17-4.19) or, for a stand-on
//   encounter whose give-way ship has not altered course or speed since it
//   began, on 17(a)(ii) (Rule17StandOn::start_not_acting). With
//   rule17.manoeuvre the 17(a)(ii) action is a demand of the one rule-8
//   manoeuvre (never to port for a ship on own's port side, 17(c)) instead
//   of the alg. 7 lines (which 17(b) keeps).
// - Several ships, rule 2(b): while own gives way to one ship it is still
//   the stand-on vessel for others; keeping course for them is impossible
//   while manoeuvring, so every stand-on ship becomes a demand of the same
//   manoeuvre as well (passed at d_pass on either side), rather than only
//   "no closer than on the base course" (which left only slowing down).
//   Which duty won and why is reported: each new leg of the manoeuvre
//   emits a decision event (Kind::decision) naming the ships, their rules
//   and roles, the alteration and speed and the predicted CPA per ship;
//   every situation's end text gives the CPA achieved (closest range
//   between the centres while it was active, and when).
// A ship that disappeared from the world ends its situations. Every start
// and end is reported once as a SituationEvent (the autonomy process turns
// them into event_t KIND_SITUATION_START / _END).
//
// Deterministic: situations are kept in a map ordered by ship name; ships
// are visited in the order of world.others.
#pragma once

#include "autonomy_process/local_planner/manoeuvre.h"
#include "autonomy_process/local_planner/module.h"
#include "autonomy_process/local_planner/rule_module.h"
#include "autonomy_process/local_planner/rule_set.h"

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct SituationEvent {
  // decision: which duty the manoeuvre answers and how (an INFO event).
  enum class Kind : int8_t { start = 0, end = 1, decision = 2 };
  Kind kind = Kind::start;
  std::string rule;        // "rule14"
  std::string other_ship;
  Role role = Role::none;
  std::string text;        // human-readable, e.g. "rule14 head-on with bravo: give_way, d_cpa 12 m in 34 s"
  double t_s = 0.0;        // sim time
};

class SituationTracker : public Module {
 public:
  // The standard rule set (rules/rule_set.cpp: 13, 18, 12, 14, 15, the
  // rule-17 layer, the rule-8 manoeuvre and rule 19), configured from a
  // vessel class's params through each config's from_params().
  explicit SituationTracker(const std::map<std::string, double>& params = {});
  // Any rule set (rule_set.h EncounterRules): encounter rules in priority
  // order, plus the optional last-moment layer, manoeuvre and visibility
  // rule (null: none; without a visibility rule every pair is in sight).
  explicit SituationTracker(EncounterRules rules);

  const char* tag() const override { return "situations"; }
  // Alg. 4 for all other ships; adds the situations' sources to `data` and
  // queues start / end events.
  void process(const WorldView& world, BehaviorData& data) override;

  // Events since the last call, in the order they happened.
  std::vector<SituationEvent> take_events();
  // All active situations (debug view, situation_t): ordered by other ship,
  // the encounter before its rule-17 layer.
  std::vector<Situation> active_situations() const;
  const Situation* encounter_with(const std::string& other_ship) const;
  const Situation* last_moment_with(const std::string& other_ship) const;
  // The rule-8 manoeuvre (debug view, tests); one that never acts when the
  // rule set has none.
  const ManoeuvreRule& manoeuvre() const { return *manoeuvre_; }
  // Forgets every situation without events (e.g. the run restarted).
  void clear() {
    entries_.clear();
    events_.clear();
    in_sight_.clear();
    manoeuvre_->clear();
  }

 private:
  struct Entry {
    std::optional<Situation> encounter;
    std::optional<Situation> last_moment;
    // The other's heading and speed when the encounter began (17(a)(ii)).
    double other_heading0_rad = 0.0;
    double other_speed0_mps = 0.0;
    // Closest range (centres) while a situation is active, and when.
    double min_range_m = std::numeric_limits<double>::infinity();
    double min_range_t_s = 0.0;
    // Own departed from standing on for this ship (rule 2(b)): it stays a
    // demand of the manoeuvre until its situation ends (keeping course
    // again after the give-way ship was passed meant turning back towards
    // her, then acting for her under 17(a)(ii): five reversals).
    bool departed = false;
  };
  // The stages of process(), in this order.
  void forget_departed(const WorldView& world);
  void update_situations(const WorldView& world);
  void update_encounter(const WorldView& world, const ShipSnapshot& other, bool sight, Entry& e);
  void update_last_moment(const WorldView& world, const ShipSnapshot& other, bool sight, Entry& e);
  std::vector<ManoeuvreDemand> manoeuvre_demands(const WorldView& world);
  void run_manoeuvre(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, BehaviorData& data);
  void process_situations(const WorldView& world, BehaviorData& data);
  // The last-moment rule hands situation `s` to the manoeuvre.
  bool by_manoeuvre(const Situation& s) const { return last_moment_ && last_moment_->by_manoeuvre(s); }

  // The encounter rule or the visibility rule of that tag; null if none.
  const EncounterRule* rule_by_tag(const std::string& tag) const;
  // What the event text calls situation `s` (EncounterRule::phrase).
  const char* phrase(const Situation& s) const;
  bool is_visibility_rule(const std::string& tag) const;
  // The visibility rule's answer for `other` (true without one), kept for
  // the next cycle's hysteresis.
  bool update_sight(const WorldView& world, const ShipSnapshot& other);
  void emit(SituationEvent::Kind kind, const Situation& s, double t_s, const std::string& why,
            const Entry* entry = nullptr);
  void emit_decision(const WorldView& world, const std::vector<ManoeuvreDemand>& demands);

  std::vector<std::unique_ptr<EncounterRule>> rules_;
  std::unique_ptr<LastMomentRule> last_moment_;
  std::unique_ptr<VisibilityRule> visibility_;
  std::unique_ptr<ManoeuvreRule> manoeuvre_;
  std::map<std::string, Entry> entries_;
  std::map<std::string, bool> in_sight_;  // per other ship: in sight at the last cycle
  std::vector<SituationEvent> events_;
  int decisions_seen_ = 0;  // manoeuvre_.state().plans last reported
};

}  // namespace helmsman
