#include "autonomy_process/local_planner/rules/rule09_narrow_channel.h"

#include "autonomy_process/local_planner/cpa.h"
#include "autonomy_process/planner_params.h"

#include <algorithm>

namespace helmsman {

Rule09Config Rule09Config::from_params(const std::map<std::string, double>& p) {
  return read_params<Rule09Config>(p);
}

bool operator==(const Rule09Config& a, const Rule09Config& b) {
  return static_cast<const ChannelConfig&>(a) == static_cast<const ChannelConfig&>(b) &&
         a.strength_width_ratio == b.strength_width_ratio;
}

void Rule09NarrowChannel::process(const WorldView& world, BehaviorData& data) {
  if (!world.navmesh || !world.route || !world.route->valid) return;
  for (const ChannelSection& s : channel_sections(world, cfg_)) {
    if (!s.narrow) continue;
    // The thesis: the mean gate width. Measured in the water a section can
    // widen a lot (a mouth opening into a basin); the narrower end keeps
    // the line's range from reaching past the middle of the starboard half
    // there, where the route bounds already hold the outer quarter.
    const double width_m = cfg_.measure_water ? std::min(s.in_width_m, s.out_width_m)
                                              : 0.5 * (s.in_width_m + s.out_width_m);
    const double c = cfg_.strength_width_ratio * width_m;
    if (c <= 0.0) continue;
    PotentialSource src;
    src.kind = SourceKind::line;
    src.origin = tag();
    src.strength_m = c;
    // Halfway between the left end and the centre of each gate: a quarter
    // of the width in from the port-side limit (fig. 4.21).
    src.points_m = {0.5 * (s.in_left_m + s.in_center_m), 0.5 * (s.out_left_m + s.out_center_m)};
    data.add(src);
  }
}

}  // namespace helmsman
