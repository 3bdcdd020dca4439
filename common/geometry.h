// Plane geometry in the world frame (x east, y north, metres, radians
// mathematically positive from east). SPEC section 1.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;  // counter-clockwise, last point not repeated

constexpr double kPi = 3.14159265358979323846;

// Angle wrapped to (-pi, pi].
double normalize_angle(double a_rad);

// The one conversion between what people type and read (nautical course:
// degrees, 0 = north, clockwise) and what every message and computation
// uses (world heading: radians, 0 = east, counter-clockwise). Used only at
// the edges (helmsman_ctl, helmsman_view, event texts).
// Course [deg] (any value) -> heading [rad] in (-pi, pi].
double nautical_deg_to_heading_rad(double course_deg);
// Heading [rad] (any value) -> course [deg] in [0, 360).
double heading_rad_to_nautical_deg(double heading_rad);
// The course as people write it: three digits, "090", "005", "359.5".
std::string format_nautical_course(double heading_rad);

// Unit vector of heading psi.
inline Vec2 heading_vector(double psi_rad) { return {std::cos(psi_rad), std::sin(psi_rad)}; }

// 2-D cross product (z of a x b).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Closest point of segment [a, b] to p.
Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b);
double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b);

// True when the closed segments [a, b] and [c, d] share a point.
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Signed area (> 0 for counter-clockwise).
double signed_area(const Polygon& poly);
// Point in polygon (boundary counts as inside), any orientation, simple polygon.
bool point_in_polygon(const Vec2& p, const Polygon& poly);
bool is_convex(const Polygon& poly);
// Why `poly` is not a simple polygon, e.g. "edge 3 crosses edge 7", or
// nullopt when it is one. Simple: >= 3 pairwise distinct points, no edge meets
// another except its two neighbours at their shared vertex; neighbours may be
// collinear (a vertex in the middle of a straight side) but not fold back
// over each other. Edge i joins points i and i + 1 (mod n). O(n log n):
// a Shamos-Hoey sweep over the edges with exact orientation predicates, so
// touching and collinear cases are decided without rounding.
std::optional<std::string> polygon_simplicity_problem(const Polygon& poly);
Vec2 centroid(const Polygon& poly);

// An oriented rectangle: a ship hull for collision checks (SPEC section 1).
struct OrientedRect {
  Vec2 center_m;
  double heading_rad = 0.0;
  double length_m = 0.0;  // along heading
  double beam_m = 0.0;    // across heading
  // Corners counter-clockwise, starting at the starboard bow.
  std::array<Vec2, 4> corners() const;
};

// Separating-axis test; touching counts as overlap.
bool rects_overlap(const OrientedRect& a, const OrientedRect& b);
// True when segment [a, b] intersects the rectangle (crossing an edge or lying inside).
bool segment_intersects_rect(const Vec2& a, const Vec2& b, const OrientedRect& r);

}  // namespace helmsman
