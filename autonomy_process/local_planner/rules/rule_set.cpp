// The standard rule set: the one place that names the rules (rule_set.h).
// One line per rule; the order within each list is the order they run in
// (whole-world modules) or are tried (encounter rules: the priority of
// situation_tracker.h).
#include "autonomy_process/local_planner/rule_set.h"

#include "autonomy_process/local_planner/rules/rule06_safe_speed.h"
#include "autonomy_process/local_planner/rules/rule08_manoeuvre.h"
#include "autonomy_process/local_planner/rules/rule09_narrow_channel.h"
#include "autonomy_process/local_planner/rules/rule10_tsa.h"
#include "autonomy_process/local_planner/rules/rule12_sailing.h"
#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/local_planner/rules/rule14_head_on.h"
#include "autonomy_process/local_planner/rules/rule15_crossing.h"
#include "autonomy_process/local_planner/rules/rule17_stand_on.h"
#include "autonomy_process/local_planner/rules/rule18_responsibilities.h"
#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"

namespace helmsman {

RuleSet standard_rule_set(const std::map<std::string, double>& p) {
  RuleSet r;
  r.modules.push_back(std::make_unique<Rule06SafeSpeed>(Rule06Config::from_params(p)));
  r.modules.push_back(std::make_unique<Rule09NarrowChannel>(Rule09Config::from_params(p)));
  r.modules.push_back(std::make_unique<Rule10Tsa>(Rule10Config::from_params(p)));
  EncounterRules& e = r.encounters;
  e.encounter.push_back(std::make_unique<Rule13Overtaking>(Rule13Config::from_params(p)));
  e.encounter.push_back(std::make_unique<Rule18Responsibilities>(Rule18Config::from_params(p)));
  e.encounter.push_back(std::make_unique<Rule12Sailing>(Rule12Config::from_params(p)));
  e.encounter.push_back(std::make_unique<Rule14HeadOn>(Rule14Config::from_params(p)));
  e.encounter.push_back(std::make_unique<Rule15Crossing>(Rule15Config::from_params(p)));
  e.last_moment = std::make_unique<Rule17StandOn>(Rule17Config::from_params(p));
  e.manoeuvre = std::make_unique<Rule08Manoeuvre>(Rule08Config::from_params(p));
  e.visibility = std::make_unique<Rule19RestrictedVisibility>(Rule19Config::from_params(p));
  return r;
}

}  // namespace helmsman
