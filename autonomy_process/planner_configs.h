// Every config struct that declares planner parameters (planner_params.h),
// in the documentation order of the registry. A nested config (e.g.
// SituationConfig inside each encounter rule's config) is listed here once
// by itself; the registry visits each listed struct's own fields and skips
// its nested ones, so every key is registered exactly once. A new config
// struct adds one line here.
#pragma once

#include "autonomy_process/local_planner/combiners/plan_support.h"
#include "autonomy_process/local_planner/combiners/potential_field_combiner.h"
#include "autonomy_process/local_planner/combiners/search_tree_combiner.h"
#include "autonomy_process/local_planner/modules/route_bounds.h"
#include "autonomy_process/local_planner/modules/target.h"
#include "autonomy_process/local_planner/rule_module.h"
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
#include "autonomy_process/task_planner/task_planner.h"

namespace helmsman {

// Calls f(config) with a default-constructed instance of each struct.
template <class F>
void for_each_planner_config(F&& f) {
  auto each = [&f](auto c) { f(c); };
  each(plan::TargetParams{});
  each(PotentialFieldConfig{});
  each(RouteBoundsConfig{});
  each(TargetConfig{});
  each(SearchTreeConfig{});
  each(SituationConfig{});
  each(Rule08Config{});
  each(Rule06Config{});
  each(Rule09Config{});
  each(Rule10Config{});
  each(Rule12Config{});
  each(Rule13Config{});
  each(Rule14Config{});
  each(Rule15Config{});
  each(Rule17Config{});
  each(Rule18Config{});
  each(Rule19Config{});
  each(TaskPlannerConfig{});
}

}  // namespace helmsman
