// Combiner selection by name (combiner.h). A new combiner adds one line to
// each table below; no static self-registration, which a static library
// would silently drop.
#include "autonomy_process/local_planner/combiner.h"

#include "autonomy_process/local_planner/combiners/potential_field_combiner.h"
#include "autonomy_process/local_planner/combiners/search_tree_combiner.h"

#include <algorithm>
#include <cmath>

namespace helmsman {

// Alg. 8 ("Geschwindigkeitslimit L"): the highest lower bound and the lowest
// upper bound of all modules, then the class's kinematic range. Conflicting
// limits (lower > upper) resolve to the upper one: going slower is the safe
// side of every speed rule (rule 6).
SpeedLimits combined_speed_limits(const BehaviorData& data, const VesselClass& cls) {
  SpeedLimits l;
  const double lo = std::isnan(data.v_lower_mps) ? cls.v_min_mps : data.v_lower_mps;
  double hi = std::isnan(data.v_upper_mps) ? cls.v_max_mps : data.v_upper_mps;
  // A departure (rule 2(b)) keeps the way its turn needs.
  for (const TurnDeparture& d : data.departures) hi = std::max(hi, d.keep_speed_mps);
  l.upper_mps = std::clamp(hi, cls.v_min_mps, cls.v_max_mps);
  l.lower_mps = std::clamp(lo, cls.v_min_mps, cls.v_max_mps);
  if (l.lower_mps > l.upper_mps) l.lower_mps = l.upper_mps;
  return l;
}

TurnLimits combined_turn_limits(const BehaviorData& data) {
  TurnLimits t;
  for (const TurnRestriction& r : data.turn_restrictions) {
    t.no_port = t.no_port || r.no_port;
    t.no_starboard = t.no_starboard || r.no_starboard;
  }
  // A departure from the rules (rule 2(b)) allows what it names.
  for (const TurnDeparture& d : data.departures) {
    if (d.port) t.no_port = false;
    if (d.starboard) t.no_starboard = false;
  }
  return t;
}

std::unique_ptr<Combiner> make_combiner(const std::string& requested, const std::map<std::string, double>& params) {
  const std::string name = requested.empty() ? combiner_names().front() : requested;
  if (name == "potential_field")
    return std::make_unique<PotentialFieldCombiner>(PotentialFieldConfig::from_params(params));
  if (name == "search_tree") return std::make_unique<SearchTreeCombiner>(SearchTreeConfig::from_params(params));
  return nullptr;
}

}  // namespace helmsman
