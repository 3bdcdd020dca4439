// CONTRACT of a general (whole-world) module of the local planner (thesis
// ch. 4.1.1.5, 4.2.4.2): route_bounds and target (modules/), and the rules
// that look at the whole world rather than at one other ship (rules 6, 9,
// 10 in rules/).
// - Called once per cycle by the local planner, in the fixed order of
//   local_planner.h (the rules' order: rules/rule_set.cpp), before the
//   situation tracker; the combiner runs last (combiner.h).
// - Gets the cycle's world (world_view.h).
// - Returns: adds velocity limits and potential sources to the cycle's
//   behaviour data; may keep state of its own across cycles.
// Rules about one other ship are encounter rules (rule_module.h), the
// manoeuvre that resolves them is the manoeuvre rule (manoeuvre.h).
//
// A module has one config struct built from its vessel class's params
// (fields and keys declared in its visit member, planner_params.h), e.g.
//   RouteBoundsConfig::from_params(cls.params)
#pragma once

#include "autonomy_process/local_planner/behavior.h"
#include "autonomy_process/local_planner/world_view.h"

namespace helmsman {

class Module {
 public:
  virtual ~Module() = default;
  // Log/debug tag, also PotentialSource::origin of what it adds, e.g. "route_bounds".
  virtual const char* tag() const = 0;
  // Adds this cycle's limits and sources to `data`. Must not remove what
  // earlier modules wrote. Must cope with world.route == nullptr or invalid,
  // world.goal_m unset and world.navmesh == nullptr (then add nothing).
  virtual void process(const WorldView& world, BehaviorData& data) = 0;
};

}  // namespace helmsman
