// Navigation mesh queries (SPEC section 2, thesis ch. 4.1.1.4, 4.2.3, alg. 2-3):
// validation, polygon-adjacency graph with gates, point location, A* over
// gate midpoints (Boost.Graph) and the funnel (string pulling) through the
// route's gates. No CGAL here: generation lives in cgal_navmesh_generate.cpp.
#pragma once

#include "common/geometry.h"
#include "common/mesh_tolerances.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman {

// A bad mesh: names the polygon (index) and the reason.
struct NavMeshError : std::runtime_error {
  NavMeshError(int polygon, const std::string& what)
      : std::runtime_error(what), polygon_index(polygon) {}
  int polygon_index;
};

// The segment shared by two neighbouring polygons. In NavMesh::gates()
// polygon_a < polygon_b and a_m is on the left, b_m on the right, seen when
// travelling from polygon_a into polygon_b; in a Route the gate is oriented
// along the travel direction (polygon_a is the polygon being left).
struct Gate {
  int polygon_a = -1;
  int polygon_b = -1;
  Vec2 a_m = Vec2::Zero();
  Vec2 b_m = Vec2::Zero();
  Vec2 midpoint() const { return 0.5 * (a_m + b_m); }
  double width_m() const { return (b_m - a_m).norm(); }
  // The same gate oriented for travel out of polygon `from` (which must be
  // polygon_a or polygon_b): polygon_a = from, a_m left, b_m right.
  Gate leaving(int from) const {
    if (from == polygon_a) return *this;
    Gate g;
    g.polygon_a = polygon_b;
    g.polygon_b = polygon_a;
    g.a_m = b_m;
    g.b_m = a_m;
    return g;
  }
};

// Definition 1: the polygons from the ship to the goal and the gates between
// them, plus the pulled-tight path of corner points to aim along.
struct Route {
  bool valid = false;
  std::string reason;              // why invalid (no goal, outside mesh, unreachable)
  Vec2 start_m = Vec2::Zero();
  Vec2 goal_m = Vec2::Zero();
  std::vector<int> polygons;       // polygon indices, ship's first, goal's last
  std::vector<Gate> gates;         // gates[i] joins polygons[i] and polygons[i+1],
                                   // a_m on the left, b_m on the right seen along travel
  std::vector<Vec2> midpoint_path_m;  // start, gate midpoints chosen by A*, goal
  std::vector<Vec2> path_m;        // funnel path: start, corners, goal
  double length_m() const;         // length of path_m
};

class NavMesh {
 public:
  // Geometric tolerance of validation, vertex matching and point location,
  // relative to the mesh size (diagonal of its bounding box): [-] > 0.
  static constexpr double kRelativeTolerance = tol::kMeshRelative;

  NavMesh() = default;
  // Validates (each polygon convex with >= 3 points, counter-clockwise after
  // normalisation, no overlaps, neighbours share exact edge segments) and
  // builds the adjacency graph. Throws NavMeshError naming the polygon.
  explicit NavMesh(std::vector<Polygon> polygons);

  const std::vector<Polygon>& polygons() const { return polygons_; }
  const std::vector<Gate>& gates() const { return gates_; }
  // Gates of one polygon (indices into gates()).
  const std::vector<int>& gates_of(int polygon) const { return gates_of_[polygon]; }
  bool empty() const { return polygons_.empty(); }
  // Absolute tolerance [m] derived from kRelativeTolerance and the mesh size.
  double tolerance_m() const { return eps_m_; }

  // Polygon containing p (boundary counts), -1 if none. Not a linear scan.
  int locate(const Vec2& p) const;

  // Alg. 2-3: A* over gate midpoints plus start and goal, Euclidean cost and
  // heuristic, then the funnel. Invalid route with a reason when start or
  // goal lies outside the mesh or no chain of gates joins them.
  Route plan(const Vec2& start_m, const Vec2& goal_m) const;

  // How far the water reaches from p along dir (any length > 0) [m]: the
  // distance to where the line p + t dir, t >= 0, first leaves the mesh
  // through an edge that is no gate (land, the area's edge, the clearance
  // round either). Independent of how the water is cut into polygons. -1
  // when p lies outside the mesh.
  double water_extent_m(const Vec2& p, const Vec2& dir) const;
  // water_extent_m() walks made on this mesh so far: the most expensive
  // query of a planning cycle, counted so that tests can hold the cycle to
  // a budget that no machine load can make flaky.
  uint64_t water_extent_queries() const { return water_extent_queries_; }

 private:
  std::vector<Polygon> polygons_;
  std::vector<Gate> gates_;
  std::vector<std::vector<int>> gates_of_;
  // Polygons of the point-location cell holding p; nullptr outside the grid.
  const std::vector<int>* cell_of(const Vec2& p) const;
  // Uniform grid for point location.
  Vec2 grid_origin_m_ = Vec2::Zero();
  double cell_m_ = 1.0;
  int grid_nx_ = 0, grid_ny_ = 0;
  std::vector<std::vector<int>> grid_;
  double eps_m_ = 0.0;
  mutable uint64_t water_extent_queries_ = 0;  // instrumentation only (see water_extent_queries)
  // Gate graph for A*: per gate the other gates of its two polygons and the
  // distances between the midpoints (compressed rows: adj_begin_[g] ..
  // adj_begin_[g + 1] index adj_gate_ / adj_len_m_).
  std::vector<Vec2> gate_mid_m_;
  std::vector<int> adj_begin_;
  std::vector<int> adj_gate_;
  std::vector<double> adj_len_m_;
};

}  // namespace helmsman
