#include "sim_process/dynamics.h"

#include <algorithm>
#include <cmath>

namespace helmsman {

bool is_finite(const ShipCommand& u) {
  return std::isfinite(u.v_target_mps) && std::isfinite(u.a_mps2) && std::isfinite(u.psi_target_rad) &&
         std::isfinite(u.omega_radps);
}

ShipKinematics step_ship(const ShipKinematics& s, const ShipCommand& u, const VesselClass& c,
                         const Environment& env, double dt_s) {
  // Speed (eq. 2.14, 2.16, 2.17). The thesis writes v_t = v_{t-1} + a dt and
  // clamps; the command semantics (SPEC section 1: "towards v_target without
  // overshoot") make the step the smaller of |a| dt and the remaining gap.
  // "Speeding up" means increasing body-x speed (thrust ahead, limit a_max);
  // decreasing it (braking, or going astern) uses the deceleration limit |a_min|.
  const double v_target = std::clamp(u.v_target_mps, c.v_min_mps, c.v_max_mps);
  const double dv_wanted = v_target - s.speed_mps;
  double dv = 0.0;
  if (dv_wanted > 0.0) {
    dv = std::min(dv_wanted, std::min(std::abs(u.a_mps2), c.a_max_mps2) * dt_s);
  } else if (dv_wanted < 0.0) {
    dv = std::max(dv_wanted, -std::min(std::abs(u.a_mps2), std::abs(c.a_min_mps2)) * dt_s);
  }
  const double v_new = std::clamp(s.speed_mps + dv, c.v_min_mps, c.v_max_mps);

  // Heading (eq. 2.15): the short way round, no overshoot. Working with the
  // unwrapped increment keeps the mean heading right across the +-pi seam
  // (the mean of 3.1 and -3.1 is pi, not 0). An exact half turn goes to port
  // (normalize_angle maps to +pi), so the choice is deterministic.
  const double dpsi_wanted = normalize_angle(u.psi_target_rad - s.heading_rad);
  const double dpsi_max = std::min(std::abs(u.omega_radps), c.omega_max_radps) * dt_s;
  const double dpsi = std::clamp(dpsi_wanted, -dpsi_max, dpsi_max);

  // Position (eq. 2.18, 2.19) with the step means of speed and heading; the
  // thesis argues (fig. 2.7) that for small dt the chord ~ the arc.
  const double v_mean = 0.5 * (s.speed_mps + v_new);
  const double psi_mean = s.heading_rad + 0.5 * dpsi;
  const Vec2 v_world = heading_vector(psi_mean) * v_mean + env.wind_mps * c.tau_wind + env.current_mps * c.tau_current;

  ShipKinematics n;
  n.position_m = s.position_m + v_world * dt_s;
  n.heading_rad = normalize_angle(s.heading_rad + dpsi);
  n.speed_mps = v_new;
  n.turn_rate_radps = dpsi / dt_s;
  return n;
}

ShipCommand hold_command(double psi_rad, double v_mps, const VesselClass& c) {
  ShipCommand u;
  u.v_target_mps = v_mps;
  u.a_mps2 = std::max(c.a_max_mps2, std::abs(c.a_min_mps2));  // capped per direction by step_ship
  u.psi_target_rad = psi_rad;
  u.omega_radps = c.omega_max_radps;
  return u;
}

}  // namespace helmsman
