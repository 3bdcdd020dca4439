// The combiner of the local planner (thesis ch. 4.1.1.5, 4.2.4.4): runs last
// in each cycle and alone turns the behaviour data of all modules into the
// ship's command. Abstract so that a vessel class can choose its combiner by
// name (vessel class key `combiner`): "potential_field" (alg. 8,
// combiners/potential_field_combiner.h) or "search_tree" (SPEC section 4,
// combiners/search_tree_combiner.h); make_combiner() below builds one.
#pragma once

#include "autonomy_process/local_planner/behavior.h"
#include "autonomy_process/local_planner/world_view.h"
#include "autonomy_process/planner_params.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace helmsman {

// u = (v_target, a, psi_target, omega) (SPEC section 1, = command_t): speed
// moves towards v_target at |a|, heading towards psi_target the short way
// round at |omega|, neither overshoots.
struct Command {
  double v_target_mps = 0.0;
  double a_mps2 = 0.0;         // [m/s^2] >= 0, magnitude used
  double psi_target_rad = 0.0;
  double omega_radps = 0.0;    // [rad/s] >= 0, magnitude used
};

// One node of the plan tree (= plan_node_t), including rejected branches.
struct PlanNode {
  int parent = -1;          // index into PlanDebug::nodes, -1 for the root
  double t_s = 0.0;         // [s] offset from the current state
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  bool chosen = false;      // on the plan whose first step was commanded
  bool invalid = false;     // rejected: outside the route, force too strong, no valid successor
};

// What the combiner did, for the debug channel (planner_debug_t).
struct PlanDebug {
  std::string combiner;      // name(), e.g. "potential_field"
  bool plan_valid = false;   // false: no valid plan, a fallback command was taken
  std::string reason;        // why the plan is invalid or which shortcut was taken
  double v_lower_mps = 0.0;  // combined velocity limits, clipped to the class's range
  double v_upper_mps = 0.0;
  // What in the combiner chose the target-directed speed of the current
  // state below v_upper_mps (plan::PlanContext::target_step's `why`, e.g.
  // "turn-in speed, the target far to the side, the turn to port held"):
  // empty when the upper limit (a module's, BehaviorData::v_upper_by) binds.
  std::string speed_by;
  std::vector<PlanNode> nodes;  // [0] is the root (current state) when planned
  int nodes_expanded = 0;       // search effort, also when nodes were not recorded
};

class Combiner {
 public:
  virtual ~Combiner() = default;
  virtual const char* name() const = 0;
  // One planning cycle. world.own_class must be set (kinematic limits).
  // Never returns NaN; when no valid plan exists it returns the safest
  // command it knows and says so in debug->plan_valid (debug may be null).
  virtual Command combine(const WorldView& world, const BehaviorData& data, PlanDebug* debug) = 0;
};

// Combined velocity limits (alg. 8: max of lowers, min of uppers) clipped to
// the class's [v_min, v_max]; an empty interval collapses to the upper limit.
struct SpeedLimits {
  double lower_mps = 0.0;
  double upper_mps = 0.0;
};
SpeedLimits combined_speed_limits(const BehaviorData& data, const VesselClass& cls);

// Combined turn restrictions (BehaviorData::turn_restrictions): a direction
// is forbidden when any restriction forbids it. Both combiners hold every
// step of a plan to the allowed directions (plan::PlanContext::clamp_step:
// a step that would turn the forbidden way keeps its heading), for the
// whole horizon: the rules that forbid a turn recompute it every cycle.
// A departure (BehaviorData::departures, rule 2(b)) allows the directions it
// names whatever the restrictions say, and raises the upper speed limit to
// the way it keeps (combined_speed_limits).
struct TurnLimits {
  bool no_port = false;
  bool no_starboard = false;
};
TurnLimits combined_turn_limits(const BehaviorData& data);

// make_combiner() accepts the names combiner_names() lists (planner_params.h).
// A new combiner configured from the class's params (its config's
// from_params); "" is the first of combiner_names(); null for an unknown name.
std::unique_ptr<Combiner> make_combiner(const std::string& name, const std::map<std::string, double>& params);

}  // namespace helmsman
