// General (non-per-ship) modules of the local planner (thesis ch. 4.1.1.5,
// 4.2.4.2): each runs once per cycle in a fixed order and adds velocity
// limits and potential sources to the cycle's behaviour data; the combiner
// runs last (combiner.h). Rule modules that keep one state machine per other
// ship (alg. 4) have their own framework in rules/.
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
