#include "common/planner_params.h"

#include <sstream>
#include <stdexcept>

namespace helmsman {

// The table is filled by the autonomy modules' documentation (scenarios/FORMAT.md
// mirrors it). Keep it sorted by module.
const std::vector<PlannerParamSpec>& planner_param_specs() {
  static const std::vector<PlannerParamSpec> specs = {
#include "common/planner_params_local_planner.inc"
#include "common/planner_params_rules.inc"
#include "common/planner_params_autonomy.inc"
  };
  return specs;
}

const PlannerParamSpec* find_planner_param(const std::string& key) {
  for (const auto& s : planner_param_specs())
    if (key == s.key) return &s;
  return nullptr;
}

std::optional<std::string> check_planner_param(const std::string& key, double value) {
  const PlannerParamSpec* s = find_planner_param(key);
  if (!s) return "unknown planner parameter '" + key + "' (see scenarios/FORMAT.md)";
  if (!(value >= s->min_value && value <= s->max_value)) {
    std::ostringstream os;
    os << key << " = " << value << " is outside [" << s->min_value << ", " << s->max_value << "] "
       << s->unit;
    return os.str();
  }
  return std::nullopt;
}

double planner_param(const std::map<std::string, double>& params, const char* key) {
  const PlannerParamSpec* s = find_planner_param(key);
  if (!s) throw std::logic_error(std::string("planner parameter not registered: ") + key);
  const auto it = params.find(key);
  return it == params.end() ? s->default_value : it->second;
}

}  // namespace helmsman
