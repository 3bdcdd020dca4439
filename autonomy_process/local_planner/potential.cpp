// Potential sources (thesis ch. 4.2.4.1, eq. 4.10, fig. 4.19).
//
// Why it is built the way it is:
// - Every force is "signed magnitude times the unit vector from the source's
//   closest point to the probe": with c < 0 the magnitude is negative, so the
//   same expression attracts. The directed line is the one exception: its
//   direction is towards its end point, not towards the closest point.
// - The multi-line follows the thesis literally: the segment forces are
//   summed for the direction only, the magnitude comes from the minimum
//   distance. Summing magnitudes would double the push at every polygon
//   corner of the route bounds.
// - Movable sources are integrated in closed form (exact for constant
//   acceleration and turn rate), so the field at time t does not depend on a
//   step size and is cheap enough for the combiner's many probes.
#include "autonomy_process/local_planner/potential.h"
#include "common/geometry_tolerances.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman {

namespace {

constexpr double kDegenerate_m = tol::kLength_m;  // probe "on" the source below this distance

bool is_movable(SourceKind k) { return k == SourceKind::movable_point || k == SourceKind::movable_line; }

// Displacement of a source moving with speed v0, acceleration a, heading
// psi0 and turn rate w for t seconds (exact integral of
// (v0 + a tau) * heading_vector(psi0 + w tau) over [0, t]).
Vec2 displacement(double v0, double a, double psi0, double w, double t) {
  if (t <= 0.0) return Vec2::Zero();
  // A decelerating source stops at zero speed instead of reversing.
  if (a != 0.0 && v0 != 0.0 && (v0 > 0.0) != (a > 0.0)) t = std::min(t, -v0 / a);
  if (std::abs(w * t) < 1e-4) {
    // Straight to second order in w t: the mean heading weighted by the
    // distance travelled (error O((w t)^2) of the path length).
    const double s = v0 * t + 0.5 * a * t * t;
    if (s == 0.0) return Vec2::Zero();
    const double tau_mean = (0.5 * v0 * t * t + a * t * t * t / 3.0) / s;
    return heading_vector(psi0 + w * tau_mean) * s;
  }
  const double psi1 = psi0 + w * t;
  const double s0 = std::sin(psi0), c0 = std::cos(psi0);
  const double s1 = std::sin(psi1), c1 = std::cos(psi1);
  const double x = v0 / w * (s1 - s0) + a * (t * s1 / w + (c1 - c0) / (w * w));
  const double y = -v0 / w * (c1 - c0) + a * (-t * c1 / w + (s1 - s0) / (w * w));
  return {x, y};
}

// Right-hand perpendicular of d (d rotated by -90 deg).
Vec2 right_of(const Vec2& d) { return {d.y(), -d.x()}; }

struct Probe {
  Vec2 force = Vec2::Zero();
  double distance_m = std::numeric_limits<double>::infinity();
};

// Point force; `astern` is the unit direction used when p lies on q.
Probe point_probe(double c, const Vec2& q, const Vec2& p, const Vec2& astern) {
  Probe r;
  const Vec2 d = p - q;
  r.distance_m = d.norm();
  const double m = source_magnitude(c, r.distance_m);
  if (m == 0.0) return r;
  if (r.distance_m < kDegenerate_m) {
    if (c > 0.0) r.force = astern * m;
    return r;
  }
  r.force = d / r.distance_m * m;
  return r;
}

// Segment force; `behind` (may be zero) selects the side for p on the line,
// `astern` the direction for a zero-length segment.
Probe line_probe(double c, const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& behind,
                 const Vec2& astern) {
  const Vec2 ab = b - a;
  if (ab.norm() < kDegenerate_m) return point_probe(c, a, p, astern);
  Probe r;
  const Vec2 q = closest_point_on_segment(p, a, b);
  const Vec2 d = p - q;
  r.distance_m = d.norm();
  const double m = source_magnitude(c, r.distance_m);
  if (m == 0.0) return r;
  if (r.distance_m < kDegenerate_m) {
    if (c <= 0.0) return r;
    Vec2 n = right_of(ab).normalized();
    const double side = n.dot(behind);
    if (std::abs(side) > tol::kSideOf) n *= side > 0.0 ? 1.0 : -1.0;
    r.force = n * m;
    return r;
  }
  r.force = d / r.distance_m * m;
  return r;
}

Probe polyline_probe(double c, const std::vector<Vec2>& pts, const Vec2& p, const Vec2& behind,
                     const Vec2& astern) {
  Probe r;
  Vec2 sum = Vec2::Zero();
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Probe s = line_probe(c, pts[i], pts[i + 1], p, behind, astern);
    sum += s.force;
    r.distance_m = std::min(r.distance_m, s.distance_m);
  }
  const double m = source_magnitude(c, r.distance_m);
  const double n = sum.norm();
  // Cancelling segment forces (e.g. midway in a channel) leave no direction.
  if (m != 0.0 && n > tol::kForceCancel * std::abs(c)) r.force = sum / n * std::abs(m);
  return r;
}

Probe directed_probe(double c, const Vec2& a, const Vec2& b, const Vec2& p) {
  Probe r;
  r.distance_m = distance_point_segment(p, a, b);
  if ((p - b).dot(b - a) > 0.0) return r;  // past the end: no more pull
  const double m = source_magnitude(c, r.distance_m);
  const Vec2 d = p - b;
  const double n = d.norm();
  if (m == 0.0 || n < kDegenerate_m) return r;  // at the end point: arrived
  r.force = d / n * m;  // m < 0: towards the end point
  return r;
}

Probe probe(const PotentialSource& s, const Vec2& p, double t_s) {
  if (s.points_m.empty()) return {};
  const std::vector<Vec2> pts = is_movable(s.kind) ? source_points_at(s, t_s) : s.points_m;
  const Vec2 astern = -heading_vector(source_heading_at(s, t_s));
  const Vec2 none = Vec2::Zero();
  const double c = s.strength_m;
  switch (s.kind) {
    case SourceKind::point:
    case SourceKind::movable_point:
      return point_probe(c, pts[0], p, astern);
    case SourceKind::line:
    case SourceKind::multi_line:
      if (pts.size() == 1) return point_probe(c, pts[0], p, astern);
      if (pts.size() == 2) return line_probe(c, pts[0], pts[1], p, none, astern);
      return polyline_probe(c, pts, p, none, astern);
    case SourceKind::movable_line:
      if (pts.size() == 1) return point_probe(c, pts[0], p, astern);
      if (pts.size() == 2) return line_probe(c, pts[0], pts[1], p, astern, astern);
      return polyline_probe(c, pts, p, astern, astern);
    case SourceKind::directed_line:
      if (pts.size() == 1) return point_probe(c, pts[0], p, astern);
      return directed_probe(c, pts[0], pts[1], p);
  }
  return {};
}

}  // namespace

const char* to_string(SourceKind k) {
  switch (k) {
    case SourceKind::point: return "point";
    case SourceKind::line: return "line";
    case SourceKind::multi_line: return "multi_line";
    case SourceKind::directed_line: return "directed_line";
    case SourceKind::movable_point: return "movable_point";
    case SourceKind::movable_line: return "movable_line";
  }
  return "unknown";
}

// eq. 4.10. The strength doubles as the range.
double source_magnitude(double strength_m, double distance_m) {
  const double range = std::abs(strength_m);
  if (!(distance_m < range)) return 0.0;
  return strength_m * (1.0 - distance_m / range);
}

Vec2 source_force(const PotentialSource& s, const Vec2& p_m, double t_s) { return probe(s, p_m, t_s).force; }

double source_distance(const PotentialSource& s, const Vec2& p_m, double t_s) {
  if (s.points_m.empty()) return std::numeric_limits<double>::infinity();
  return probe(s, p_m, t_s).distance_m;
}

Vec2 field_force(const std::vector<PotentialSource>& sources, const Vec2& p_m, double t_s) {
  Vec2 f = Vec2::Zero();
  for (const PotentialSource& s : sources) f += source_force(s, p_m, t_s);
  return f;
}

// ch. 4.2.4.1 "bewegliches Punkt-/Linienpotential": the reference point moves
// like a ship with constant acceleration and turn rate, a line rotates about
// its centre with the heading change.
std::vector<Vec2> source_points_at(const PotentialSource& s, double t_s) {
  if (!is_movable(s.kind) || s.points_m.empty() || t_s == 0.0) return s.points_m;
  const Vec2 shift = displacement(s.speed_mps, s.accel_mps2, s.heading_rad, s.turn_rate_radps, t_s);
  std::vector<Vec2> out = s.points_m;
  if (s.kind == SourceKind::movable_point) {
    for (Vec2& p : out) p += shift;
    return out;
  }
  Vec2 centre = Vec2::Zero();
  for (const Vec2& p : s.points_m) centre += p;
  centre /= static_cast<double>(s.points_m.size());
  const double rot = s.turn_rate_radps * t_s;
  const double cr = std::cos(rot), sr = std::sin(rot);
  for (Vec2& p : out) {
    const Vec2 r = p - centre;
    p = centre + shift + Vec2(cr * r.x() - sr * r.y(), sr * r.x() + cr * r.y());
  }
  return out;
}

}  // namespace helmsman
