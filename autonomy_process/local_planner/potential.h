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

// eq. 4.10
double source_magnitude(double strength_m, double distance_m);

// Force of one source on a point p at time offset t_s [s] (unit-less vector
// whose length follows eq. 4.10).
Vec2 source_force(const PotentialSource& s, const Vec2& p_m, double t_s);

// Sum over all sources.
Vec2 field_force(const std::vector<PotentialSource>& sources, const Vec2& p_m, double t_s);

// Points of a movable source after t_s (the line also rotates).
std::vector<Vec2> source_points_at(const PotentialSource& s, double t_s);

}  // namespace helmsman
