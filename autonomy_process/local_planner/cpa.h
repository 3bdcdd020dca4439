// Closest point of approach and bearing helpers of the encounter rules
// (thesis ch. 4.2.4.3, eq. 4.13-4.16; SPEC section 3). World frame, SI units,
// angles mathematically positive (a positive relative bearing is to port).
#pragma once

#include "autonomy_process/local_planner/world_view.h"
#include "common/geometry.h"

#include <optional>

namespace helmsman {

// Closest point of approach of two points moving at constant velocity.
struct Cpa {
  // [s] t_cpa = -((x1 - x2).(v1 - v2)) / |v1 - v2|^2 (eq. 4.16). Negative when
  // the closest point lies in the past (the range is opening). 0 when the
  // relative velocity is (numerically) zero: the range never changes.
  double t_cpa_s = 0.0;
  // [m] d_cpa = |(x1 + t_cpa v1) - (x2 + t_cpa v2)| (eq. 4.13-4.15), >= 0.
  double d_cpa_m = 0.0;
  Vec2 own_at_cpa_m = Vec2::Zero();    // x1 + t_cpa v1
  Vec2 other_at_cpa_m = Vec2::Zero();  // x2 + t_cpa v2
};

// [m/s]^2: below this |v1 - v2|^2 the velocities count as equal (eq. 4.16
// guard; 1e-3 m/s of relative speed).
constexpr double kCpaEqualVelocity2 = 1e-6;

// Eq. 4.13-4.16 for ship 1 (x1, v1) and ship 2 (x2, v2). Not clamped: a
// negative t_cpa gives the closest point in the past.
Cpa compute_cpa(const Vec2& x1_m, const Vec2& v1_mps, const Vec2& x2_m, const Vec2& v2_mps);
// Same for two ship snapshots (velocity along the heading).
Cpa compute_cpa(const ShipSnapshot& own, const ShipSnapshot& other);

// [m/s] d|x1 - x2|/dt: < 0 while the ships approach each other, 0 when the
// positions coincide.
double range_rate_mps(const Vec2& x1_m, const Vec2& v1_mps, const Vec2& x2_m, const Vec2& v2_mps);

// "Approaching" test of the encounter rules (ch. 4.2.4.3, Situationsbeginn):
// the range decreases faster than eps_mps [m/s] >= 0 (by default
// kApproachingRate_mps).
inline constexpr double kApproachingRate_mps = 1e-3;
bool is_approaching(const ShipSnapshot& own, const ShipSnapshot& other, double eps_mps = kApproachingRate_mps);

// [rad] in (-pi, pi]: bearing of `target` seen from a ship at `from` with
// heading `heading_rad`, relative to its bow: 0 dead ahead, > 0 to port,
// < 0 to starboard, pi dead astern. 0 when target == from.
double relative_bearing_rad(const Vec2& from_m, double heading_rad, const Vec2& target_m);
// Bearing of `target` relative to the heading of `observer`.
double relative_bearing_rad(const ShipSnapshot& observer, const ShipSnapshot& target);

// True when a relative bearing lies more than margin_rad abaft the beam:
// |bearing| >= pi/2 + margin_rad. With margin 22.5 deg this is the COLREG
// rule 13 sector [112.5, 247.5] deg (boundaries included, SPEC section 3).
bool is_abaft_beam(double bearing_rad, double margin_rad);

// p in the body frame of a ship at `origin` with heading `heading_rad`:
// x ahead, y to port.
Vec2 to_body(const Vec2& origin_m, double heading_rad, const Vec2& p_m);
// Unit vector to port of heading psi (body +y).
inline Vec2 port_vector(double psi_rad) { return heading_vector(psi_rad + 0.5 * kPi); }

// Intersection of the lines p1 + s d1 and p2 + r d2 (directions need not be
// unit). None when they are (nearly) parallel. s1 / s2 receive the line
// parameters of the intersection when given.
std::optional<Vec2> line_intersection(const Vec2& p1, const Vec2& d1, const Vec2& p2, const Vec2& d2,
                                      double* s1 = nullptr, double* s2 = nullptr);

}  // namespace helmsman
