#include "autonomy_process/debug_schedule.h"
#include "common/geometry_tolerances.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <cmath>

namespace helmsman {

bool DebugSchedule::due(double t_s, bool situation_changed, const std::vector<double>& situation_t_cpa_s) {
  if (!(cfg_.period_s > 0.0)) return true;
  if (situation_changed) last_change_t_s_ = t_s;
  bool due = t_s - last_change_t_s_ <= cfg_.window_s;
  for (double t_cpa : situation_t_cpa_s)
    if (std::abs(t_cpa) <= cfg_.window_s) due = true;
  // Ticks are multiples of dt: a relative margin keeps t = k * period on
  // its own period despite rounding (0.1 * 10 = 0.99999...).
  const int64_t period = static_cast<int64_t>(std::floor(t_s / cfg_.period_s * (1.0 + tol::kPeriodStretch) + tol::kCeilSlack));
  if (!published_ || period != last_period_) {
    due = true;
    last_period_ = period;
  }
  published_ = published_ || due;
  return due;
}

}  // namespace helmsman
