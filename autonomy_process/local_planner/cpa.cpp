#include "autonomy_process/local_planner/cpa.h"
#include "common/geometry_tolerances.h"

#include <cmath>

namespace helmsman {

Cpa compute_cpa(const Vec2& x1_m, const Vec2& v1_mps, const Vec2& x2_m, const Vec2& v2_mps) {
  const Vec2 dx = x1_m - x2_m;
  const Vec2 dv = v1_mps - v2_mps;
  const double dv2 = dv.squaredNorm();
  Cpa c;
  // Equal velocities: the relative position never changes, so every instant
  // is a closest point; report "now" so callers see neither past nor future.
  c.t_cpa_s = dv2 < kCpaEqualVelocity2 ? 0.0 : -dx.dot(dv) / dv2;
  c.own_at_cpa_m = x1_m + c.t_cpa_s * v1_mps;
  c.other_at_cpa_m = x2_m + c.t_cpa_s * v2_mps;
  c.d_cpa_m = (c.own_at_cpa_m - c.other_at_cpa_m).norm();
  return c;
}

Cpa compute_cpa(const ShipSnapshot& own, const ShipSnapshot& other) {
  return compute_cpa(own.position_m, own.velocity_mps(), other.position_m, other.velocity_mps());
}

double range_rate_mps(const Vec2& x1_m, const Vec2& v1_mps, const Vec2& x2_m, const Vec2& v2_mps) {
  const Vec2 dx = x1_m - x2_m;
  const double r = dx.norm();
  if (r <= 0.0) return 0.0;
  // d|dx|/dt = dx.dv / |dx|
  return dx.dot(v1_mps - v2_mps) / r;
}

bool is_approaching(const ShipSnapshot& own, const ShipSnapshot& other, double eps_mps) {
  return range_rate_mps(own.position_m, own.velocity_mps(), other.position_m, other.velocity_mps()) <
         -eps_mps;
}

double relative_bearing_rad(const Vec2& from_m, double heading_rad, const Vec2& target_m) {
  const Vec2 d = target_m - from_m;
  if (d.squaredNorm() <= 0.0) return 0.0;
  return normalize_angle(std::atan2(d.y(), d.x()) - heading_rad);
}

double relative_bearing_rad(const ShipSnapshot& observer, const ShipSnapshot& target) {
  return relative_bearing_rad(observer.position_m, observer.heading_rad, target.position_m);
}

bool is_abaft_beam(double bearing_rad, double margin_rad) {
  return std::abs(normalize_angle(bearing_rad)) >= 0.5 * kPi + margin_rad;
}

Vec2 to_body(const Vec2& origin_m, double heading_rad, const Vec2& p_m) {
  const Vec2 d = p_m - origin_m;
  const Vec2 h = heading_vector(heading_rad);
  return {d.dot(h), cross(h, d)};
}

std::optional<Vec2> line_intersection(const Vec2& p1, const Vec2& d1, const Vec2& p2, const Vec2& d2,
                                      double* s1, double* s2) {
  const double den = cross(d1, d2);
  // Parallel within kAngle_rad (den is the sine of the angle times the
  // product of the lengths): no usable point.
  if (std::abs(den) <= tol::kAngle_rad * d1.norm() * d2.norm()) return std::nullopt;
  const Vec2 w = p2 - p1;
  const double s = cross(w, d2) / den;
  const double r = cross(w, d1) / den;
  if (s1) *s1 = s;
  if (s2) *s2 = r;
  return p1 + s * d1;
}

}  // namespace helmsman
