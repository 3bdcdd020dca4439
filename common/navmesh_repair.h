// The CGAL-free last stage of navmesh generation (internal to
// cgal_navmesh_generate.cpp, kept out of it so that it compiles without
// CGAL): making the merged water polygons pass NavMesh validation.
#pragma once

#include "common/geometry.h"

#include <cstddef>
#include <vector>

namespace helmsman::navmesh_repair {

// Union-find: the root of i, halving the path on the way.
inline int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Makes the merged polygons (counter-clockwise vertex ids into vpos) pass
// NavMesh validation, whose tolerance eps (tol::mesh_tolerance_m of the
// mesh's bounding box diagonal) is computed here the same way. Slivers
// thinner than eps can survive the triangulation (nearly collinear points
// of different cycles, cut points rounded to double) and break validation
// in three ways, each repaired:
// - a water polygon thinner than eps (2 area / longest edge <= eps, the
//   validator's test): dropped, no hull fits through it;
// - distinct vertices closer than eps (the validator would snap one onto the
//   other): merged into one; repeated vertices of a polygon removed;
// - a vertex of one polygon within eps of the inside of another's edge
//   (T-junction, typically across a land sliver of width < eps): inserted
//   into that edge, so the two share whole edges. The polygon stays convex
//   within eps (the inserted vertex is at most eps off the edge).
// Only vertices marked in near_sliver are merged or inserted. Counts the
// dropped polygons in *dropped (may be null).
std::vector<std::vector<int>> repair_for_validation(std::vector<std::vector<int>> polys, const std::vector<Vec2>& vpos,
                                                    const std::vector<char>& near_sliver, std::size_t* dropped);

}  // namespace helmsman::navmesh_repair
