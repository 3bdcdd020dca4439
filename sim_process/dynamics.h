// Ship dynamics of the simulator (SPEC section 1, thesis ch. 2.2.3,
// eq. 2.13-2.19): a phenomenological point model, no forces, no sideways
// motion, no angular acceleration. Pure functions: no state, no clock.
#pragma once

#include "common/geometry.h"
#include "common/scenario.h"

namespace helmsman {

// Steering command u = (v_target, a, psi_target, omega) (eq. 2.13).
struct ShipCommand {
  double v_target_mps = 0.0;    // [m/s] speed to reach; clamped to [v_min, v_max] of the class
  double a_mps2 = 0.0;          // [m/s^2] magnitude used; capped by a_max (speeding up) or |a_min| (slowing down)
  double psi_target_rad = 0.0;  // [rad] heading to reach, any value (reached the short way round)
  double omega_radps = 0.0;     // [rad/s] magnitude used; capped by omega_max
};

// Kinematic state of one ship (pose = hull centre, world frame).
struct ShipKinematics {
  Vec2 position_m = Vec2::Zero();  // [m] world frame
  double heading_rad = 0.0;        // [rad] in (-pi, pi], 0 = east
  double speed_mps = 0.0;          // [m/s] along body x, negative = astern
  double turn_rate_radps = 0.0;    // [rad/s] actual heading change of the last step / dt, > 0 = to port
};

// True when every field is finite (a command with NaN/inf is rejected by the simulator).
bool is_finite(const ShipCommand& u);

// One step of duration dt_s [s] (> 0) (eq. 2.14-2.19):
//  - speed moves towards clamp(v_target, v_min, v_max) by at most |a| dt, with
//    |a| capped by a_max when the speed increases and by |a_min| when it
//    decreases, never overshooting, then clamped to [v_min, v_max] (eq. 2.16/2.17);
//  - heading moves towards psi_target the short way by at most
//    min(|omega|, omega_max) dt, never overshooting;
//  - position: x += (R(psi_mean) [v_mean, 0]^T + tau_wind v_wind + tau_current v_current) dt
//    with v_mean, psi_mean the means over the step (eq. 2.18/2.19);
//  - turn_rate = actual heading change / dt.
ShipKinematics step_ship(const ShipKinematics& s, const ShipCommand& u, const VesselClass& c,
                         const Environment& env, double dt_s);

// The command that holds heading psi_rad and speed v_mps, using the class's
// full limits (course keeping, and autonomous ships before their first command).
ShipCommand hold_command(double psi_rad, double v_mps, const VesselClass& c);

}  // namespace helmsman
