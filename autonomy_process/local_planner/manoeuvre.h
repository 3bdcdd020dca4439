// CONTRACT of the manoeuvre rule (rule 8, rules/rule08_manoeuvre.h): ONE
// manoeuvre of own ship that resolves every give-way duty at once (rules
// 8(a)-(e), 16).
// - Called by the situation tracker (situation_tracker.h) once per cycle,
//   after every situation's start and end test and before their
//   processing, with the demands of that cycle (empty: nothing to give way
//   to): each give-way encounter (with what its rule demands,
//   EncounterRule::passing_demand), each last-moment situation the
//   last-moment rule hands over (LastMomentRule::by_manoeuvre), and, while
//   own gives way to one ship, the ships it stands on for (rule 2(b)).
// - Gets the cycle's world and the demands; keeps its own state across
//   cycles (ManoeuvreState) until clear().
// - Returns: adds its sources and speed limit to `data`; state() says what
//   it decided (the tracker reports each new leg as a decision event, and
//   pauses the stand-on processing while it is active()).
// - Registered in rules/rule_set.cpp (standard_rule_set()).
#pragma once

#include "autonomy_process/local_planner/behavior.h"
#include "autonomy_process/local_planner/rule_module.h"
#include "autonomy_process/local_planner/world_view.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace helmsman {

// One give-way situation the manoeuvre must resolve.
struct ManoeuvreDemand {
  const ShipSnapshot* other = nullptr;
  PassingDemand passing;
  // Own is the stand-on ship to `other` (its own action under 17(a)(ii) or
  // (b), or passing her clear under rule 2(b)): while she is on own's port
  // side and still closing, the manoeuvre does not turn back to port onto
  // its base course (17(c)); it holds its leg until she is past.
  bool stand_on = false;
};

enum class ManoeuvrePhase : int8_t { none = 0, alter = 1, resume = 2 };
inline const char* to_string(ManoeuvrePhase p) {
  switch (p) {
    case ManoeuvrePhase::none: return "none";
    case ManoeuvrePhase::alter: return "alter";
    case ManoeuvrePhase::resume: return "resume";
  }
  return "none";
}

struct ManoeuvreState {
  ManoeuvrePhase phase = ManoeuvrePhase::none;
  double base_course_rad = 0.0;  // course to the next target when the manoeuvre began
  double course_rad = 0.0;       // of the present leg: base + alteration, or base when resumed
  double alteration_rad = 0.0;   // signed: < 0 to starboard
  double speed_limit_mps = std::numeric_limits<double>::infinity();  // finite for a slow manoeuvre
  Vec2 anchor_m = Vec2::Zero();  // where the present leg began
  double t_open_s = 0.0;         // predicted time to the opening of all ranges (from the last check)
  double score = 0.0;            // predicted min distance / required distance of the present leg
  bool altered = false;          // course or speed has been altered in this manoeuvre
  // Score (vs d_cpa_max) the present leg must keep: 1, or for a leg that was
  // only the best achievable what it held at its first check less 0.1 (NaN:
  // not checked yet).
  double hold_min = 1.0;
  std::vector<std::string> ships;  // give-way ships it answers, sorted
  // Ships own stands on for (ManoeuvreDemand::stand_on) that have been on
  // its port side in this manoeuvre, sorted: 17(c) holds for them until
  // they are past, also once one has crossed ahead to the starboard bow
  // while the range still closes.
  std::vector<std::string> port_stand_on;
  int plans = 0;                   // legs chosen in this manoeuvre (1: one leg out; debug, events)
  // Per demand (in the order given when the leg was chosen): the smallest
  // distance to its give-way line the leg predicts (debug, events).
  std::vector<double> predicted_m;
};

class ManoeuvreRule {
 public:
  virtual ~ManoeuvreRule() = default;
  // Log tag and source origin, e.g. "rule08".
  virtual const char* tag() const = 0;
  // One cycle for the give-way `demands` (see above).
  virtual void process(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, BehaviorData& data) = 0;
  virtual const ManoeuvreState& state() const = 0;
  bool active() const { return state().phase != ManoeuvrePhase::none; }
  // Forgets the manoeuvre (the run restarted).
  virtual void clear() = 0;
};

}  // namespace helmsman
