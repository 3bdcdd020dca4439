// The rules a local planner runs, by contract (module.h, rule_module.h,
// manoeuvre.h). The framework never names a rule: standard_rule_set() in
// rules/rule_set.cpp is the one table that does, so adding a rule is its
// .h, its .cpp and one line there.
#pragma once

#include "autonomy_process/local_planner/manoeuvre.h"
#include "autonomy_process/local_planner/module.h"
#include "autonomy_process/local_planner/rule_module.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace helmsman {

// What the situation tracker runs (situation_tracker.h).
struct EncounterRules {
  std::vector<std::unique_ptr<EncounterRule>> encounter;  // in priority order
  std::unique_ptr<LastMomentRule> last_moment;            // may be null
  std::unique_ptr<ManoeuvreRule> manoeuvre;               // may be null: no manoeuvre
  std::unique_ptr<VisibilityRule> visibility;             // null: every pair is in sight
};

struct RuleSet {
  // Whole-world rules, run in this order after route_bounds and target.
  std::vector<std::unique_ptr<Module>> modules;
  EncounterRules encounters;
};

// The standard rules, configured from a vessel class's params with
// each config's from_params() (rules/rule_set.cpp).
RuleSet standard_rule_set(const std::map<std::string, double>& params);

}  // namespace helmsman
