// Navigation mesh queries: point location, A* and funnel, water extent
// (SPEC section 2, thesis ch. 4.1.1.4, 4.2.3, alg. 2-3). Validation and the
// build of the gates are in navmesh_build.cpp.
//
// Why it is built the way it is:
// - A* (alg. 3) runs on an implicit graph whose nodes are the gate
//   midpoints plus start and goal; the nodes are numbered per query in the
//   order A* discovers them, so a query touches only the part of the mesh it
//   explores instead of initialising per-node state for the whole mesh.
// - The midpoint path zig-zags through gate centres; the funnel ("simple
//   stupid funnel", Mononen 2010) pulls it tight through the same gates so
//   the local planner gets the corner points of the shortest path inside
//   the corridor of route polygons.
#include "common/navmesh.h"
#include "common/geometry_tolerances.h"

#include <boost/graph/astar_search.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>
#include <boost/property_map/vector_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <utility>

namespace helmsman {

double Route::length_m() const {
  double l = 0.0;
  for (size_t i = 1; i < path_m.size(); ++i) l += (path_m[i] - path_m[i - 1]).norm();
  return l;
}

namespace {

// Point in convex CCW polygon, boundary (widened by eps) counts.
bool convex_contains(const Polygon& poly, const Vec2& p, double eps_m) {
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    if (cross(e, p - a) < -eps_m * e.norm()) return false;
  }
  return true;
}

}  // namespace

const std::vector<int>* NavMesh::cell_of(const Vec2& p) const {
  if (polygons_.empty() || !std::isfinite(p.x()) || !std::isfinite(p.y())) return nullptr;
  const double fx = std::floor((p.x() - grid_origin_m_.x()) / cell_m_);
  const double fy = std::floor((p.y() - grid_origin_m_.y()) / cell_m_);
  if (fx < 0.0 || fy < 0.0 || fx >= grid_nx_ || fy >= grid_ny_) return nullptr;
  return &grid_[static_cast<size_t>(fy) * grid_nx_ + static_cast<size_t>(fx)];
}

int NavMesh::locate(const Vec2& p) const {
  const std::vector<int>* cell = cell_of(p);
  if (!cell) return -1;
  for (int i : *cell) {
    if (convex_contains(polygons_[i], p, eps_m_)) return i;
  }
  return -1;
}

namespace {

// Parameter interval [t_in, t_out] of the line p + t d (d a unit vector)
// inside the convex counter-clockwise polygon; false when the line misses it.
bool line_span(const Polygon& poly, const Vec2& p, const Vec2& d, double eps_m, double* t_in,
               double* t_out) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    const Vec2 out = Vec2(e.y(), -e.x()).normalized();  // outward normal (CCW)
    const double h = out.dot(p - a);                    // > 0: p outside this edge
    const double s = out.dot(d);
    if (std::abs(s) < tol::kParallel) {
      if (h > eps_m) return false;
      continue;
    }
    const double t = -h / s;
    if (s > 0.0) hi = std::min(hi, t);
    else lo = std::max(lo, t);
  }
  *t_in = lo;
  *t_out = hi;
  return hi > lo;
}

bool strictly_inside(const Polygon& poly, const Vec2& x, double eps_m) {
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    if (cross(e, x - a) / e.norm() <= eps_m) return false;  // on or right of a CCW edge
  }
  return true;
}

}  // namespace

double NavMesh::water_extent_m(const Vec2& p, const Vec2& dir) const {
  ++water_extent_queries_;
  if (locate(p) < 0 || !(dir.norm() > 0.0)) return -1.0;
  const Vec2 d = dir.normalized();
  const double eps = 10.0 * eps_m_;
  // The open water is the interior of the polygons' union: inside a
  // polygon, or on a gate. A piece of the line through polygon q counts
  // when its middle is strictly inside q; a piece along an edge of q only
  // as far as a gate on it reaches (a gate's line at a channel's mouth goes
  // on along the coast that turns away there: not water).
  // From x = p + t d on: the polygon (of the point-location cell at x) whose
  // water piece reaches furthest; t itself when none goes on.
  auto next_end = [&](double t) {
    const Vec2 x = p + t * d;
    double best = t;
    const std::vector<int>* cell = cell_of(x);
    if (!cell) return best;
    for (int q : *cell) {
      double t_in = 0.0, t_out = 0.0;
      if (!line_span(polygons_[q], p, d, eps, &t_in, &t_out)) continue;
      if (t_in > t + eps || t_out <= best + eps) continue;
      if (strictly_inside(polygons_[q], p + 0.5 * (t + t_out) * d, eps)) {
        best = t_out;
        continue;
      }
      // The line runs along an edge of q: water only as far as a gate on
      // that edge reaches from x (the rest of the edge may be coast).
      for (int g : gates_of_[q]) {
        const Gate& gate = gates_[g];
        if (distance_point_segment(x, gate.a_m, gate.b_m) > eps) continue;
        if (std::abs(cross(d, gate.a_m - p)) > eps || std::abs(cross(d, gate.b_m - p)) > eps) continue;
        const double far = std::max(d.dot(gate.a_m - p), d.dot(gate.b_m - p));
        if (far > best + eps) best = far;
      }
    }
    return best;
  };
  // Each step ends in a polygon further along the line; a convex polygon is
  // crossed once, so the walk ends within the polygon count.
  double t = 0.0;
  for (size_t step = 0; step <= polygons_.size(); ++step) {
    const double t_next = next_end(t);
    if (!(t_next > t)) break;
    t = t_next;
  }
  return t;
}

// ---------------------------------------------------------------------------
// A* (alg. 3) on an implicit Boost graph. Global node ids: gates 0..G-1,
// start G, goal G+1. Local ids (the Boost vertex descriptors) are handed out
// in discovery order; per-vertex state lives in vectors grown alongside.
namespace navmesh_detail {

struct QueryEdge {
  int source = -1, target = -1;
  double length_m = 0.0;
  bool operator==(const QueryEdge& o) const { return source == o.source && target == o.target; }
  bool operator!=(const QueryEdge& o) const { return !(*this == o); }
};

struct QueryState {
  const std::vector<Gate>* gates = nullptr;
  const std::vector<std::vector<int>>* gates_of = nullptr;
  const std::vector<Vec2>* gate_mid = nullptr;
  const std::vector<int>* adj_begin = nullptr;
  const std::vector<int>* adj_gate = nullptr;
  const std::vector<double>* adj_len = nullptr;
  int start_polygon = -1, goal_polygon = -1;
  Vec2 start_m, goal_m;
  std::vector<int> local_of;  // global -> local, -1 until discovered
  std::vector<int> global_of;
  std::vector<Vec2> position;
  // Out-edges of the vertex being expanded. Boost's breadth_first_visit
  // walks one vertex's out-edges completely before asking for the next
  // vertex's, so one buffer suffices.
  std::vector<QueryEdge> scratch;
  // A* state, one entry per local vertex.
  std::vector<double> distance, cost;
  std::vector<int> predecessor;
  std::vector<boost::default_color_type> color;

  int start_global() const { return static_cast<int>(gates->size()); }
  int goal_global() const { return static_cast<int>(gates->size()) + 1; }

  int local(int global) {
    int& id = local_of[global];
    if (id >= 0) return id;
    id = static_cast<int>(global_of.size());
    global_of.push_back(global);
    position.push_back(global == start_global()  ? start_m
                       : global == goal_global() ? goal_m
                                                 : (*gate_mid)[global]);
    distance.push_back(std::numeric_limits<double>::infinity());
    cost.push_back(std::numeric_limits<double>::infinity());
    predecessor.push_back(id);
    color.push_back(boost::white_color);
    return id;
  }

  // Edges = node pairs within one polygon (a gate belongs to two); the
  // gate-to-gate part is precomputed in the mesh.
  const std::vector<QueryEdge>& out_edges(int u) {
    scratch.clear();
    const int g = global_of[u];
    if (g == start_global()) {
      for (int h : (*gates_of)[start_polygon]) {
        const int v = local(h);
        scratch.push_back({u, v, (position[v] - position[u]).norm()});
      }
    } else if (g != goal_global()) {
      for (int k = (*adj_begin)[g]; k < (*adj_begin)[g + 1]; ++k)
        scratch.push_back({u, local((*adj_gate)[k]), (*adj_len)[k]});
      const Gate& gate = (*gates)[g];
      if (gate.polygon_a == goal_polygon || gate.polygon_b == goal_polygon) {
        const int v = local(goal_global());
        scratch.push_back({u, v, (position[v] - position[u]).norm()});
      }
    }
    return scratch;
  }
};

// The graph handle Boost copies around; all state is behind the pointer.
struct QueryGraph {
  QueryState* state;
};

// Property maps over QueryState vectors (indexed by local id, stable while
// the vectors grow because they are looked up through the state).
template <class T, std::vector<T> QueryState::*Member>
struct StateMap {
  using key_type = int;
  using value_type = T;
  using reference = T&;
  using category = boost::lvalue_property_map_tag;
  QueryState* state;
  T& operator[](int k) const { return (state->*Member)[k]; }
};
template <class T, std::vector<T> QueryState::*Member>
T& get(const StateMap<T, Member>& m, int k) { return m[k]; }
template <class T, std::vector<T> QueryState::*Member>
void put(const StateMap<T, Member>& m, int k, const T& v) { m[k] = v; }

struct LengthMap {
  using key_type = QueryEdge;
  using value_type = double;
  using reference = double;
  using category = boost::readable_property_map_tag;
};
inline double get(const LengthMap&, const QueryEdge& e) { return e.length_m; }

}  // namespace navmesh_detail
}  // namespace helmsman

namespace boost {
template <>
struct graph_traits<helmsman::navmesh_detail::QueryGraph> {
  using vertex_descriptor = int;
  using edge_descriptor = helmsman::navmesh_detail::QueryEdge;
  using out_edge_iterator = std::vector<helmsman::navmesh_detail::QueryEdge>::const_iterator;
  using directed_category = directed_tag;
  using edge_parallel_category = disallow_parallel_edge_tag;
  using traversal_category = incidence_graph_tag;
  using degree_size_type = std::size_t;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  // Unused by A*; present for completeness of the traits.
  using adjacency_iterator = void;
  using in_edge_iterator = void;
  using vertex_iterator = void;
  using edge_iterator = void;
  static vertex_descriptor null_vertex() { return -1; }
};
}  // namespace boost

namespace helmsman {
namespace navmesh_detail {

inline std::pair<std::vector<QueryEdge>::const_iterator, std::vector<QueryEdge>::const_iterator>
out_edges(int u, const QueryGraph& g) {
  const std::vector<QueryEdge>& e = g.state->out_edges(u);
  return {e.begin(), e.end()};
}
inline std::size_t out_degree(int u, const QueryGraph& g) { return g.state->out_edges(u).size(); }
inline int source(const QueryEdge& e, const QueryGraph&) { return e.source; }
inline int target(const QueryEdge& e, const QueryGraph&) { return e.target; }

struct Heuristic : boost::astar_heuristic<QueryGraph, double> {
  explicit Heuristic(QueryState* s) : state(s) {}
  // Eq. 4.8: Euclidean distance to the goal, admissible and consistent.
  double operator()(int u) const { return (state->position[u] - state->goal_m).norm(); }
  QueryState* state;
};

struct GoalFound {};

struct GoalVisitor : boost::default_astar_visitor {
  explicit GoalVisitor(QueryState* s) : state(s) {}
  void examine_vertex(int u, const QueryGraph&) const {
    if (state->global_of[u] == state->goal_global()) throw GoalFound{};
  }
  QueryState* state;
};

// Simple stupid funnel over portals (left, right as seen along travel);
// the first and last portal are the start and the goal (zero width).
std::vector<Vec2> pull_funnel(const std::vector<std::pair<Vec2, Vec2>>& portals) {
  std::vector<Vec2> path;
  if (portals.empty()) return path;
  Vec2 apex = portals[0].first, left = portals[0].first, right = portals[0].second;
  size_t apex_i = 0, left_i = 0, right_i = 0;
  // A corner can repeat when a portal end coincides with the apex (the
  // funnel side is then a point); keep each corner once.
  auto add_corner = [&path](const Vec2& c) {
    if (path.empty() || path.back() != c) path.push_back(c);
  };
  add_corner(apex);
  for (size_t i = 1; i < portals.size(); ++i) {
    const Vec2& nl = portals[i].first;
    const Vec2& nr = portals[i].second;
    // Right edge: move it in when nr is not right of the ray apex->right.
    if (cross(right - apex, nr - apex) >= 0.0) {
      if (apex == right || cross(left - apex, nr - apex) < 0.0) {
        right = nr;
        right_i = i;
      } else {  // crosses the left edge: the left point is a corner
        add_corner(left);
        apex = left;
        apex_i = left_i;
        right = left;
        right_i = left_i;
        i = apex_i;
        continue;
      }
    }
    // Left edge: move it in when nl is not left of the ray apex->left.
    if (cross(left - apex, nl - apex) <= 0.0) {
      if (apex == left || cross(right - apex, nl - apex) > 0.0) {
        left = nl;
        left_i = i;
      } else {  // crosses the right edge: the right point is a corner
        add_corner(right);
        apex = right;
        apex_i = right_i;
        left = right;
        left_i = right_i;
        i = apex_i;
        continue;
      }
    }
  }
  const Vec2& goal = portals.back().first;
  add_corner(goal);
  return path;
}

}  // namespace navmesh_detail

Route NavMesh::plan(const Vec2& start_m, const Vec2& goal_m) const {
  using namespace navmesh_detail;
  Route r;
  r.start_m = start_m;
  r.goal_m = goal_m;
  auto fmt = [](const Vec2& p) {
    std::ostringstream os;
    os << "(" << p.x() << ", " << p.y() << ")";
    return os.str();
  };
  if (polygons_.empty()) {
    r.reason = "the navmesh is empty";
    return r;
  }
  const int ps = locate(start_m);
  if (ps < 0) {
    r.reason = "start " + fmt(start_m) + " is outside the navmesh";
    return r;
  }
  const int pg = locate(goal_m);
  if (pg < 0) {
    r.reason = "goal " + fmt(goal_m) + " is outside the navmesh";
    return r;
  }
  if (ps == pg) {  // alg. 3: same polygon -> the route is that polygon
    r.valid = true;
    r.polygons = {ps};
    r.midpoint_path_m = {start_m, goal_m};
    r.path_m = {start_m, goal_m};
    return r;
  }

  QueryState st;
  st.gates = &gates_;
  st.gates_of = &gates_of_;
  st.gate_mid = &gate_mid_m_;
  st.adj_begin = &adj_begin_;
  st.adj_gate = &adj_gate_;
  st.adj_len = &adj_len_m_;
  st.local_of.assign(gates_.size() + 2, -1);
  st.start_polygon = ps;
  st.goal_polygon = pg;
  st.start_m = start_m;
  st.goal_m = goal_m;
  const int s = st.local(st.start_global());
  QueryGraph graph{&st};
  StateMap<double, &QueryState::distance> dist{&st};
  StateMap<double, &QueryState::cost> cost{&st};
  StateMap<int, &QueryState::predecessor> pred{&st};
  StateMap<boost::default_color_type, &QueryState::color> color{&st};
  Heuristic h(&st);
  st.distance[s] = 0.0;
  st.cost[s] = h(s);
  bool found = false;
  try {
    boost::astar_search_no_init(graph, s, h, GoalVisitor(&st), pred, cost, dist, LengthMap{}, color,
                                boost::identity_property_map(), std::less<double>(),
                                std::plus<double>(), std::numeric_limits<double>::infinity(), 0.0);
  } catch (const GoalFound&) {
    found = true;
  }
  if (!found) {
    r.reason = "goal polygon " + std::to_string(pg) + " is not reachable from start polygon " +
               std::to_string(ps) + " through the navmesh gates";
    return r;
  }

  // Node chain start .. goal from the predecessor tree.
  std::vector<int> chain;
  for (int v = st.local_of[st.goal_global()];; v = st.predecessor[v]) {
    chain.push_back(v);
    if (v == s) break;
  }
  std::reverse(chain.begin(), chain.end());
  for (int v : chain) r.midpoint_path_m.push_back(st.position[v]);

  // Polygon of each A* edge; the route's polygons are their sequence with
  // repeats dropped (a gate only touched, not crossed, adds nothing).
  auto polygon_of_edge = [&](int gu, int gv) {
    if (gu == st.start_global()) return ps;
    if (gv == st.goal_global()) return pg;
    const Gate& a = gates_[gu];
    const Gate& b = gates_[gv];
    return (a.polygon_a == b.polygon_a || a.polygon_a == b.polygon_b) ? a.polygon_a : a.polygon_b;
  };
  r.polygons.push_back(ps);
  for (size_t k = 0; k + 1 < chain.size(); ++k) {
    const int gu = st.global_of[chain[k]], gv = st.global_of[chain[k + 1]];
    const int p = polygon_of_edge(gu, gv);
    if (p != r.polygons.back()) {
      r.gates.push_back(gates_[gu].leaving(r.polygons.back()));
      r.polygons.push_back(p);
    }
  }

  std::vector<std::pair<Vec2, Vec2>> portals;
  portals.reserve(r.gates.size() + 2);
  portals.emplace_back(start_m, start_m);
  for (const Gate& g : r.gates) portals.emplace_back(g.a_m, g.b_m);
  portals.emplace_back(goal_m, goal_m);
  r.path_m = pull_funnel(portals);
  r.valid = true;
  return r;
}

}  // namespace helmsman
