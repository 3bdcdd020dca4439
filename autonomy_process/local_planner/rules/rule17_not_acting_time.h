// Rule 17(a)(ii): the time to the closest approach below which the give-way
// vessel, still not acting, can no longer resolve the encounter herself with
// a readily apparent alteration, so that the stand-on vessel may act.
//
// One function, shared by the planner (Rule17StandOn::not_acting_tcpa_s) and
// by the encounter sweep's stand-on expectation (tools/lib/sweep.cpp), so
// that what the planner does and what the sweep expects cannot drift apart.
// Header only and free of planner types: the sweep links no planner code.
#pragma once

#include "autonomy_process/local_planner/planning_tolerances.h"

#include <cmath>
#include <limits>

namespace helmsman {

// [s] 17(a)(ii) applies once t_cpa < factor x (phi / omega + d_cpa_max / (v
// sin phi)): her time to turn through the readily apparent alteration phi at
// full rate and then open d_cpa_max sideways at that alteration (own's
// manoeuvrability stands for hers). 0 when factor <= 0 (17(a)(ii) disabled);
// infinite when the ship cannot move or turn.
//   factor:        rule17.not_acting_time_factor [-]
//   phi_rad:       situation.act_alteration_rad [rad]
//   omega_radps:   own's omega_max [rad/s]
//   v_mps:         own's speed, at least situation.reaim_speed_ratio x v_max [m/s]
//   d_cpa_max_m:   the encounter's risk threshold (SituationConfig::d_cpa_max_m) [m]
inline double rule17_not_acting_tcpa_s(double factor, double phi_rad, double omega_radps,
                                       double v_mps, double d_cpa_max_m) {
  if (!(factor > 0.0)) return 0.0;
  const double sin_phi = std::sin(phi_rad);
  // (the bounds of SituationConfig::act_time_s: below them a divisor is none)
  if (!(v_mps > tol::kSpeed_mps) || !(omega_radps > tol::kRateFloor_radps) || !(sin_phi > tol::kUnitComponent))
    return std::numeric_limits<double>::infinity();
  return factor * (phi_rad / omega_radps + d_cpa_max_m / (v_mps * sin_phi));
}

}  // namespace helmsman
