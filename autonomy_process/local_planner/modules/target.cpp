// Target (thesis ch. 4.2.4.2): eq. 4.10 like every other source, not the
// usual distance-growing goal potential (eq. 3.5), because the combiner
// steers to the goal itself; this only holds the goal against nearby
// repulsion.
#include "autonomy_process/local_planner/modules/target.h"

#include "autonomy_process/planner_params.h"

namespace helmsman {

TargetConfig TargetConfig::from_params(const std::map<std::string, double>& params) {
  return read_params<TargetConfig>(params);
}

void TargetModule::process(const WorldView& world, BehaviorData& data) {
  if (!world.goal_m) return;
  const double length = world.own.length_m > 0.0 ? world.own.length_m
                        : world.own_class    ? world.own_class->length_m
                                             : 0.0;
  const double strength = cfg_.strength_lengths * length;
  if (!(strength > 0.0)) return;
  PotentialSource s;
  s.kind = SourceKind::point;
  s.origin = tag();
  s.strength_m = -strength;
  s.points_m = {*world.goal_m};
  data.add(std::move(s));
}

}  // namespace helmsman
