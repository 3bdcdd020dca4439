// Named tolerances of the navigation mesh (validation, vertex matching, point
// location, generation). One relative tolerance sets them all, so the
// generator, the mesh and the planner agree on what "the same point" is.
#pragma once

#include <algorithm>

namespace helmsman::tol {

// Relative to the mesh size (diagonal of its bounding box) [-] > 0.
// 1e-9 of a 10 km sea is 10 um, far below any drawing or ship scale, far
// above the rounding of double coordinates (~1e-16 relative).
inline constexpr double kMeshRelative = 1e-9;

// The absolute mesh tolerance [m] of a mesh whose bounding box has this
// diagonal [m]; meshes under 1 m are treated as 1 m.
inline double mesh_tolerance_m(double bbox_diagonal_m) {
  return kMeshRelative * std::max(bbox_diagonal_m, 1.0);
}

// Slack of snapping a route or a plan to the mesh [m]: a thousand mesh
// tolerances (so still 1e-6 of the mesh size), at least 1 um for a mesh
// without size (or no mesh, tolerance 0).
inline double snap_slack_m(double mesh_tolerance_m) { return std::max(1e3 * mesh_tolerance_m, 1e-6); }

}  // namespace helmsman::tol
