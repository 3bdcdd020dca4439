// Behaviour data (thesis ch. 4.2.4.1): what every module of the local planner
// writes in one cycle and the combiner reads. Lives for one cycle only.
#pragma once

#include "autonomy_process/local_planner/potential.h"

#include <algorithm>
#include <any>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

enum class Role : int8_t { none = 0, give_way = 1, stand_on = 2 };  // = situation_t.ROLE_*
const char* to_string(Role r);

// An encounter with one other ship, owned by one rule (alg. 4).
struct Situation {
  std::string rule;        // "rule14"
  std::string other_ship;
  Role role = Role::none;  // fixed for the whole situation
  double start_t_s = 0.0;  // sim time it started
  double t_cpa_s = 0.0;    // at start
  double d_cpa_m = 0.0;    // at start
  // Own's pose when the situation started (make_situation(), rule_module.h):
  // the side anchor d_side to port of own's intended course, and that
  // course, fixed in the world for the situation's life. None for a
  // hand-made situation: then own's present pose counts.
  std::optional<Vec2> side_anchor_m;
  std::optional<double> start_course_rad;
  // [m] Closest range between the centres since the situation began (the
  // "CPA achieved"): make_situation() starts it at the range then, the
  // situation tracker lowers it every cycle before the end tests. Infinite
  // for a hand-made situation (no history: past_and_clear then asks only
  // for the passing distance).
  double min_range_m = std::numeric_limits<double>::infinity();
  // What the rule that owns the situation keeps between cycles: one struct
  // per rule, declared in its header (e.g. Rule15State), read and written
  // with rule_state<T>() / set_rule_state() (rule_module.h). Empty when the
  // rule keeps nothing.
  std::any rule_state;
  // What the owning rule decided for it and why (debug text, e.g. rule 19's
  // first manoeuvre and the ship that decided it): the situation tracker
  // reports each new note once as a decision event. Empty: nothing to say.
  std::string note;
};

// An alteration of course a rule forbids this cycle (rule 19(d)(i), (ii)):
// the combiners plan no step of the plan that turns that way (a step that
// would is held straight; combiner.h, combined_turn_limits()).
struct TurnRestriction {
  std::string origin;       // module tag, e.g. "rule19"
  std::string other_ship;   // the ship it is for
  bool no_port = false;
  bool no_starboard = false;
};

// A departure from the rules (rule 2(b)) a rule decided this cycle: the
// alterations it allows are allowed whatever a TurnRestriction forbids, and
// the combined upper speed limit is at least keep_speed_mps (the way the
// departure's turn needs; rule 19(e)'s steerage way would take it off).
// Rule 19 makes one when every turn is forbidden (19(d)(i) for a ship
// ahead, (ii) for another abaft the beam) and taking all way off does not
// keep the ship ahead out of close quarters (rule19_restricted_visibility.h,
// choose_departure()).
struct TurnDeparture {
  std::string origin;      // module tag, e.g. "rule19"
  std::string other_ship;  // the ship it is for (the immediate danger)
  bool port = false;       // a port alteration is allowed
  bool starboard = false;  // a starboard alteration is allowed
  double keep_speed_mps = 0.0;
};

struct BehaviorData {
  // [m/s] velocity limits: the combiner uses (max of lowers, min of uppers).
  double v_lower_mps = -std::numeric_limits<double>::infinity();
  double v_upper_mps = std::numeric_limits<double>::infinity();
  // Who set the binding limit above (debug, LocalPlanner's limit report):
  // "<module> <ship>: <what>", e.g. "rule19 t2: 19(e) steerage way"; the
  // first of equal limits; empty when no module limited it.
  std::string v_lower_by;
  std::string v_upper_by;
  std::vector<PotentialSource> sources;
  // Forbidden alterations: the combiner honours all of them.
  std::vector<TurnRestriction> turn_restrictions;
  // Departures (rule 2(b)): they override the restrictions and upper speed
  // limits above (combiner.h, combined_turn_limits / combined_speed_limits).
  std::vector<TurnDeparture> departures;

  void limit_speed(double lower_mps, double upper_mps, const std::string& by = {}) {
    if (lower_mps > v_lower_mps) {
      v_lower_mps = lower_mps;
      v_lower_by = by;
    }
    if (upper_mps < v_upper_mps) {
      v_upper_mps = upper_mps;
      v_upper_by = by;
    }
  }
  void add(PotentialSource s) { sources.push_back(std::move(s)); }
  void forbid_turns(TurnRestriction r) { turn_restrictions.push_back(std::move(r)); }
  void depart(TurnDeparture d) { departures.push_back(std::move(d)); }
};

}  // namespace helmsman
