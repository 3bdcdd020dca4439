// When the autonomy publishes its debug view (PLANNER_DEBUG_<ship>): every
// cycle it would be 9 KB per ship per tick, 95 % of a run's log. The
// schedule keeps what the plots and a reader of the log need: one view per
// period of sim time, and every cycle near the moments that matter, from
// window_s before to window_s after each closest approach with a ship own
// has a situation with, and for window_s after each situation change.
// Sim time only: a lock-step log is the same bit for bit on every run.
// By default a view carries the chosen plan, not the whole search tree.
#pragma once

#include <cstdint>
#include <vector>

namespace helmsman {

struct DebugScheduleConfig {
  // [s] >= 0: one debug view per this much sim time (aligned to multiples of
  // it); 0 = every cycle (autonomy_process --full-debug). 1 s: a plot's
  // hulls and plans every 10 ticks at 10 Hz.
  double period_s = 1.0;
  // [s] >= 0: every cycle while a ship own has a situation with is within
  // this time of its closest approach (|t_cpa| <= window_s: before and after
  // it), and for this long after each situation start or end. 30 s: half a
  // minute either side of a close-quarters pass of thesis-scale craft, the
  // span the evaluation plots draw plans in.
  double window_s = 30.0;
  // Every plan node the combiner explored (the search tree, ~10 KB per
  // message), or only the root and the chosen plan (false, ~1 KB).
  bool plan_tree = false;
};

class DebugSchedule {
 public:
  explicit DebugSchedule(DebugScheduleConfig cfg = {}) : cfg_(cfg) {}
  // Whether the cycle at sim time t_s publishes its debug view.
  // situation_changed: a situation started or ended this cycle;
  // situation_t_cpa_s: the time to the closest approach [s] (negative once
  // passed) of every ship own has an active situation with.
  bool due(double t_s, bool situation_changed, const std::vector<double>& situation_t_cpa_s);
  const DebugScheduleConfig& config() const { return cfg_; }

 private:
  DebugScheduleConfig cfg_;
  bool published_ = false;
  int64_t last_period_ = 0;             // floor(t / period_s) of the last periodic view
  double last_change_t_s_ = -1e300;     // sim time of the last situation change
};

}  // namespace helmsman
