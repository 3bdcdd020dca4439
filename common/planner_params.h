// Registry of the planner tunables a vessel class may set under `autonomy:`
// in a scenario file. The scenario loader rejects keys that are not listed
// here; the autonomy process reads its configuration structs through it.
// Each key is "<module>.<field>", e.g. "rule14.phi_threshold_rad".
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct PlannerParamSpec {
  const char* key;
  double default_value;
  double min_value;  // inclusive
  double max_value;  // inclusive
  const char* unit;
  const char* doc;
};

// All known tunables, in documentation order.
const std::vector<PlannerParamSpec>& planner_param_specs();
const PlannerParamSpec* find_planner_param(const std::string& key);
// Empty when key and value are acceptable, else the reason.
std::optional<std::string> check_planner_param(const std::string& key, double value);

// The value of `key` in a class's params, or the registry default.
// Throws std::logic_error for a key missing from the registry (a programming error).
double planner_param(const std::map<std::string, double>& params, const char* key);

}  // namespace helmsman
