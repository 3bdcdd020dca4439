// The local planner (thesis ch. 4.1.1.5, 4.2.4): its modules run in a fixed
// order each cycle and write behaviour data that lives for that cycle only;
// the combiner runs last and alone produces the command.
//
// Module order (documented here, nowhere else):
//   1. route_bounds  route polygons' non-gate edges as repulsive multi-lines
//   2. target        weak attraction to the goal
//   3. rule06        safe speed: visibility and traffic density (eq. 4.11, alg. 5)
//   4. rule09        narrow channels: keep to starboard
//   5. rule10        traffic separation areas (alg. 6)
//   6. situations    alg. 4 over rules 13, 18, 12, 14, 15 and the rule-17 layer
//                    for ships in sight, rule 19 for the others, and the
//                    rule-8 manoeuvre
// 3-6 are the rule set of rules/rule_set.cpp (rule_set.h), the one place
// that names the rules.
//   7. combiner      vessel class's `combiner` (potential_field: alg. 8)
#pragma once

#include "autonomy_process/local_planner/behavior.h"
#include "autonomy_process/local_planner/channel_geometry.h"
#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/module.h"
#include "autonomy_process/local_planner/rule_set.h"
#include "autonomy_process/local_planner/situation_tracker.h"
#include "autonomy_process/local_planner/world_view.h"

#include "helmsman/planner_debug_t.hpp"

#include <memory>
#include <string>
#include <vector>

namespace helmsman {

// A situation started or ended this cycle.
struct SituationChange {
  bool started = true;
  bool decision = false;  // neither: a manoeuvre decision (which duty won, why)
  std::string rule;
  std::string other_ship;
  Role role = Role::none;
  std::string text;
};

struct LocalPlanResult {
  Command command;
  PlanDebug debug;
  BehaviorData behavior;
  std::vector<Situation> situations;      // active after this cycle
  std::vector<SituationChange> changes;   // starts and ends this cycle, decisions
  std::string limit_event;                // the limit report to send this cycle (LimitReportHold), or empty
};

// The limit report (debug): what bounds own's speed and forbids its turns
// this cycle, and who set it: the module and ship of the binding upper and
// lower speed limits (BehaviorData::v_upper_by, v_lower_by), the combiner's
// own reason when it plans below the upper limit (PlanDebug::speed_by, e.g.
// its turn-in speed), and every turn restriction (rule 19(d)). `key` names
// only who and what, `text` adds the figures:
//   "limits: speed <= 3.0 m/s by the combiner: turn-in speed, the target far
//    to the side, the turn to port held (upper 6.4 m/s by rule06: safe speed
//    in the visibility); no port turn: rule19 t2"
// LocalPlanner::plan() hands the text on as LocalPlanResult::limit_event (an info event)
// once a new key has held for LimitReportHold::kHold_s of sim time.
struct LimitReport {
  std::string key;
  std::string text;
};
LimitReport limit_report(const BehaviorData& behavior, const PlanDebug& debug, double commanded_mps);

// Which limit reports become events: a new key once it has held kHold_s.
// A binder that flickers (19(d)(ii)'s side with her about dead astern
// switched every 0.1-1 s in thesis-m2-04-rv: 170 reports in one run) is
// not reported at every switch; going back to the reported key reports
// nothing.
class LimitReportHold {
 public:
  static constexpr double kHold_s = 1.0;  // [s] of sim time (debug output only)
  // The text to report at sim time t_s, or empty.
  std::string update(LimitReport report, double t_s);

 private:
  std::string reported_key_;
  std::string pending_key_;
  double pending_since_s_ = 0.0;
};

class LocalPlanner {
 public:
  // Modules and combiner configured from the class's params; throws
  // std::invalid_argument for an unknown combiner name.
  explicit LocalPlanner(const VesselClass& own_class);
  LocalPlanResult plan(const WorldView& world);
  std::string combiner_name() const { return combiner_->name(); }
  const ChannelSectionCache& channel_cache() const { return channel_cache_; }

 private:
  LocalPlanner(const VesselClass& own_class, RuleSet rules);

  std::vector<std::unique_ptr<Module>> modules_;  // 1-5 above
  SituationTracker situations_;                   // 6
  std::unique_ptr<Combiner> combiner_;            // 7
  ChannelSectionCache channel_cache_;             // route geometry across cycles (lent through WorldView)
  LimitReportHold limits_;                        // which limit reports become events
};

// The debug view on PLANNER_DEBUG_<ship>. plan_tree: every node the
// combiner explored; false: only the root and the chosen plan (a tenth of
// the size; what plots and the live view draw).
planner_debug_t to_message(const LocalPlanResult& r, const std::string& ship, const std::string& run_id,
                           int64_t utime, int64_t tick, bool plan_tree = true);

}  // namespace helmsman
