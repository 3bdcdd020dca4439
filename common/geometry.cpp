#include "common/geometry.h"

#include <algorithm>

namespace helmsman {

double normalize_angle(double a_rad) {
  double a = std::fmod(a_rad, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closest_point_on_segment(p, a, b)).norm();
}

namespace {
// Orientation of (a, b, c): > 0 left turn, < 0 right turn, 0 collinear.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

double signed_area(const Polygon& poly) {
  double a = 0.0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * a;
}

bool point_in_polygon(const Vec2& p, const Polygon& poly) {
  const size_t n = poly.size();
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if (orient(a, b, p) == 0.0 && on_segment(a, b, p)) return true;  // on the boundary
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool is_convex(const Polygon& poly) {
  const size_t n = poly.size();
  if (n < 3) return false;
  int sign = 0;
  for (size_t i = 0; i < n; ++i) {
    const double c = orient(poly[i], poly[(i + 1) % n], poly[(i + 2) % n]);
    if (c == 0.0) continue;  // collinear points are allowed
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    else if (s != sign) return false;
  }
  return sign != 0;
}

Vec2 centroid(const Polygon& poly) {
  const double a = signed_area(poly);
  if (std::abs(a) < 1e-12) {
    Vec2 m = Vec2::Zero();
    for (const Vec2& p : poly) m += p;
    return poly.empty() ? m : Vec2(m / static_cast<double>(poly.size()));
  }
  Vec2 c = Vec2::Zero();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    c += (p + q) * cross(p, q);
  }
  return c / (6.0 * a);
}

std::array<Vec2, 4> OrientedRect::corners() const {
  const Vec2 ax = heading_vector(heading_rad) * (0.5 * length_m);
  const Vec2 ay = Vec2(-std::sin(heading_rad), std::cos(heading_rad)) * (0.5 * beam_m);
  return {center_m + ax - ay, center_m + ax + ay, center_m - ax + ay, center_m - ax - ay};
}

namespace {
// Projection interval of points onto axis.
template <typename Points>
void project(const Points& pts, const Vec2& axis, double& lo, double& hi) {
  lo = hi = pts[0].dot(axis);
  for (const Vec2& p : pts) {
    const double d = p.dot(axis);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
}
}  // namespace

bool rects_overlap(const OrientedRect& a, const OrientedRect& b) {
  const auto ca = a.corners();
  const auto cb = b.corners();
  const Vec2 axes[4] = {heading_vector(a.heading_rad), heading_vector(a.heading_rad + 0.5 * kPi),
                        heading_vector(b.heading_rad), heading_vector(b.heading_rad + 0.5 * kPi)};
  for (const Vec2& axis : axes) {
    double lo_a, hi_a, lo_b, hi_b;
    project(ca, axis, lo_a, hi_a);
    project(cb, axis, lo_b, hi_b);
    if (hi_a < lo_b || hi_b < lo_a) return false;
  }
  return true;
}

bool segment_intersects_rect(const Vec2& a, const Vec2& b, const OrientedRect& r) {
  const auto c = r.corners();
  const Polygon poly(c.begin(), c.end());
  if (point_in_polygon(a, poly) || point_in_polygon(b, poly)) return true;
  for (int i = 0; i < 4; ++i)
    if (segments_intersect(a, b, c[i], c[(i + 1) % 4])) return true;
  return false;
}

}  // namespace helmsman
