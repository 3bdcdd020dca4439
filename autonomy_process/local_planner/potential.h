// Potential sources of the local planner (SPEC section 3, thesis ch. 4.2.4.1,
// eq. 4.10). A source of strength c acts within distance |c|:
//   F(c, d) = c (1 - d/|c|) for d < |c|, else 0;  c > 0 repels, c < 0 attracts.
// The field is time-variant: movable sources move with their kinematics, so
// a force is probed at a time offset t_s from now.
#pragma once

#include "common/geometry.h"

#include <string>
#include <vector>

namespace helmsman {

enum class SourceKind : int8_t {  // = potential_source_t.KIND_*
  point = 0,
  line = 1,
  multi_line = 2,      // polyline: sum of the segment forces, distance = minimum
  directed_line = 3,   // attractive only: pulls towards points[1] until past it
  movable_point = 4,
  movable_line = 5,
};

struct PotentialSource {
  SourceKind kind = SourceKind::point;
  std::string origin;       // module tag, e.g. "rule14", "route_bounds"
  std::string other_ship;   // ship it concerns, empty if none
  double strength_m = 0.0;  // c [m]: range, sign = repel (+) / attract (-)
  std::vector<Vec2> points_m;  // at time offset 0
  // Kinematics of movable sources (world frame).
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double heading_rad = 0.0;
  double turn_rate_radps = 0.0;
};

const char* to_string(SourceKind k);

// eq. 4.10: signed magnitude c (1 - d/|c|) for d < |c|, else 0.
double source_magnitude(double strength_m, double distance_m);

// Force of one source on a point p at time offset t_s [s] (a vector in
// metres whose length follows eq. 4.10; zero for strength 0 or no points).
// Direction (ch. 4.2.4.1): away from the closest point of the source for
// c > 0, towards it for c < 0; a directed line always acts along the
// direction to its end point, and is zero once p is past the end (beyond the
// perpendicular through points[1]).
//  - point / movable point: closest point = the point (points[0]).
//  - line / movable line: closest point on the segment points[0..1].
//  - multi-line (and a movable line with > 2 points): a polyline through
//    all points; direction of the sum of the segment forces, magnitude from
//    the minimum distance (so a corner does not count twice); zero when the
//    segment forces cancel (e.g. midway between two parallel walls).
//  - fewer points than the kind needs: a line with one point acts as a
//    point, a source without points gives zero.
// Degenerate cases (p exactly on the source, |p - q| < 1e-9 m) are defined,
// never NaN:
//  - attractive (c < 0): zero (already there; nothing to pull towards);
//  - repulsive point: away from the source's heading, -heading_vector(
//    heading_rad at t_s) (astern of a moving source);
//  - repulsive line: perpendicular to the segment, on the side astern of a
//    movable source's heading; for a static line, or a movable line whose
//    heading runs along the segment, to the right of points[0] -> points[1].
Vec2 source_force(const PotentialSource& s, const Vec2& p_m, double t_s);

// Distance [m] from p to the source at t_s (the d of eq. 4.10; a multi-line
// gives its minimum, a directed line the distance to its segment). Infinity
// for a source without points.
double source_distance(const PotentialSource& s, const Vec2& p_m, double t_s);

// Sum over all sources.
Vec2 field_force(const std::vector<PotentialSource>& sources, const Vec2& p_m, double t_s);

// Points of a movable source after t_s (the line also rotates); static
// sources return points_m unchanged. Kinematics: speed v(t) = speed + accel t
// along heading(t) = heading + turn_rate t; a decelerating source stops when
// its speed reaches zero (it does not reverse), its heading keeps turning.
// The reference point that moves is points[0] for a point and the mean of
// the points for a line; the line's points rotate about it by turn_rate t.
std::vector<Vec2> source_points_at(const PotentialSource& s, double t_s);

// Heading [rad] of a source after t_s: heading + turn_rate t.
inline double source_heading_at(const PotentialSource& s, double t_s) {
  return s.heading_rad + s.turn_rate_radps * t_s;
}

}  // namespace helmsman
