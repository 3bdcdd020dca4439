// Navigation mesh build: NavMesh::NavMesh as a list of named stages
// (validate and orient, canonical vertices, locator grid, shared edges,
// overlap and T-junction check, gates, gate graph); the queries are in
// navmesh.cpp. Why it is built this way:
// - The thesis (alg. 2) finds gates by testing every polygon pair, O(n^2).
//   Here shared vertices are first matched to canonical vertices (within a
//   tolerance relative to the mesh size, so that hand-drawn meshes whose
//   coordinates differ by rounding still join), then gates are the edges
//   that appear in two polygons with opposite directions: O(n log n).
// - Overlap and T-junction checks only look at polygon pairs that share a
//   cell of the point-location grid, so validation stays near-linear.
#include "common/navmesh.h"

#include "common/mesh_tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace helmsman {

namespace {

std::string polygon_error(int i, const std::string& reason) {
  std::ostringstream os;
  os << "navmesh polygon " << i << ": " << reason;
  return os.str();
}

std::string pair_error(int i, int j, const std::string& reason) {
  std::ostringstream os;
  os << "navmesh polygons " << i << " and " << j << reason;
  return os.str();
}

// Distance of p from the infinite line through a and b (a != b).
double distance_to_line(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len = ab.norm();
  return len > 0.0 ? std::abs(cross(ab, p - a)) / len : (p - a).norm();
}

// Per-polygon checks on the raw input (indices as the user wrote them).
// Returns true when the polygon is clockwise and must be reversed.
bool check_polygon(int index, const Polygon& poly, double eps_m) {
  const int n = static_cast<int>(poly.size());
  if (n < 3) {
    throw NavMeshError(index, polygon_error(index, "fewer than 3 points (" + std::to_string(n) + ")"));
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(poly[i].x()) || !std::isfinite(poly[i].y())) {
      throw NavMeshError(index, polygon_error(index, "non-finite coordinate at vertex " + std::to_string(i)));
    }
  }
  double max_edge_m = 0.0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double len = (poly[j] - poly[i]).norm();
    if (len <= eps_m) {
      throw NavMeshError(index, polygon_error(index, "vertices " + std::to_string(i) + " and " +
                                                          std::to_string(j) + " coincide"));
    }
    max_edge_m = std::max(max_edge_m, len);
  }
  const double area = signed_area(poly);
  // 2 A / longest edge bounds the polygon's width from below (up to a
  // factor 2): a sliver thinner than the tolerance is degenerate.
  if (2.0 * std::abs(area) / max_edge_m <= eps_m) {
    throw NavMeshError(index, polygon_error(index, "degenerate (zero area)"));
  }
  const double s = area > 0.0 ? 1.0 : -1.0;
  double turning_rad = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2& prev = poly[(i + n - 1) % n];
    const Vec2& p = poly[i];
    const Vec2& next = poly[(i + 1) % n];
    const Vec2 e1 = p - prev, e2 = next - p;
    const double c = s * cross(e1, e2);
    const double off_m = distance_to_line(p, prev, next);
    if (e1.dot(e2) < 0.0 && off_m <= eps_m) {
      throw NavMeshError(index, polygon_error(index, "edge folds back at vertex " + std::to_string(i)));
    }
    // A reflex corner deeper than the tolerance; flatter ones are rounding
    // noise of collinear points (which are allowed).
    if (c < 0.0 && off_m > eps_m) {
      throw NavMeshError(index, polygon_error(index, "not convex at vertex " + std::to_string(i)));
    }
    turning_rad += std::atan2(c, e1.dot(e2));
  }
  // All turns agree, so the boundary is simple exactly when it turns once.
  if (turning_rad > 3.0 * kPi) {
    throw NavMeshError(index, polygon_error(index, "not simple (its boundary winds around more than once)"));
  }
  return area < 0.0;
}

// Canonical vertices: input points closer than eps are one vertex (the
// first one seen). A hash grid of cell eps finds candidates in the 3x3 cells
// around a point; lookups only, so the result does not depend on hashing.
class VertexIndex {
 public:
  VertexIndex(const Vec2& origin, double eps_m) : origin_(origin), eps_m_(eps_m) {}
  int id_of(const Vec2& p) {
    const int64_t cx = cell(p.x() - origin_.x()), cy = cell(p.y() - origin_.y());
    int best = -1;
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int v : it->second) {
          if ((points_[v] - p).norm() <= eps_m_ && (best < 0 || v < best)) best = v;
        }
      }
    }
    if (best >= 0) return best;
    points_.push_back(p);
    cells_[key(cx, cy)].push_back(static_cast<int>(points_.size()) - 1);
    return static_cast<int>(points_.size()) - 1;
  }
  const Vec2& point(int id) const { return points_[id]; }

 private:
  int64_t cell(double d) const { return static_cast<int64_t>(std::floor(d / eps_m_)); }
  static uint64_t key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) << 32) ^ (static_cast<uint64_t>(y) & 0xffffffffULL);
  }
  Vec2 origin_;
  double eps_m_;
  std::vector<Vec2> points_;
  std::unordered_map<uint64_t, std::vector<int>> cells_;
};

// Interiors of two convex counter-clockwise polygons overlap by more than
// eps: no edge normal of either separates them (separating axis theorem).
bool convex_interiors_overlap(const Polygon& a, const Polygon& b, double eps_m) {
  auto separated_by_edges_of = [eps_m](const Polygon& p, const Polygon& q) {
    const size_t n = p.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 e = p[(i + 1) % n] - p[i];
      const Vec2 normal = Vec2(e.y(), -e.x()) / e.norm();  // outward for CCW
      const double p_max = normal.dot(p[i]);
      double q_min = std::numeric_limits<double>::infinity();
      for (const Vec2& v : q) q_min = std::min(q_min, normal.dot(v));
      if (q_min >= p_max - eps_m) return true;
    }
    return false;
  };
  return !separated_by_edges_of(a, b) && !separated_by_edges_of(b, a);
}

// The build stages of NavMesh::NavMesh, in order. Each one relies on what
// the stages before it guarantee and says what it guarantees in turn; the
// first stage that finds a fault throws, so a mesh with several faults
// reports the same one every time.

struct Bounds {
  Vec2 lo_m = Vec2::Zero();
  Vec2 hi_m = Vec2::Zero();
};

// Stage 0, mesh size: the bounding box of the finite input points (non-finite
// ones are reported per polygon by stage 1); a zero box when there is none.
Bounds finite_bounds(const std::vector<Polygon>& polygons) {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const Polygon& poly : polygons) {
    for (const Vec2& p : poly) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (!(lo.x() <= hi.x())) lo = hi = Vec2::Zero();
  return {lo, hi};
}

// Stage 1, validate and normalise each polygon on its own: afterwards every
// polygon has >= 3 finite points, no coincident neighbours, is convex,
// simple and counter-clockwise. Returns per polygon whether it was reversed
// (to map vertex indices back to the user's in error messages).
std::vector<char> validate_and_orient(std::vector<Polygon>& polygons, double eps_m) {
  std::vector<char> reversed(polygons.size(), 0);
  for (size_t i = 0; i < polygons.size(); ++i) {
    reversed[i] = check_polygon(static_cast<int>(i), polygons[i], eps_m);
    if (reversed[i]) std::reverse(polygons[i].begin(), polygons[i].end());
  }
  return reversed;
}

// Stage 2, canonical vertices: snaps every point onto the first input point
// within eps, so that gate end points are bit-identical in both neighbours.
// Returns per polygon the canonical vertex id of each vertex; no polygon
// uses an id twice.
std::vector<std::vector<int>> snap_to_canonical_vertices(std::vector<Polygon>& polygons, const Vec2& lo_m,
                                                         double eps_m) {
  VertexIndex vindex(lo_m, eps_m);
  std::vector<std::vector<int>> vid(polygons.size());
  for (size_t i = 0; i < polygons.size(); ++i) {
    Polygon& poly = polygons[i];
    const int n = static_cast<int>(poly.size());
    vid[i].resize(n);
    for (int v = 0; v < n; ++v) {
      vid[i][v] = vindex.id_of(poly[v]);
      poly[v] = vindex.point(vid[i][v]);
    }
    std::vector<int> sorted = vid[i];
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      const int index = static_cast<int>(i);
      throw NavMeshError(index, polygon_error(index, "not simple (a vertex is used twice)"));
    }
  }
  return vid;
}

// The uniform point-location grid (row-major cells of polygon indices).
struct LocatorGrid {
  Vec2 origin_m = Vec2::Zero();
  double cell_m = 1.0;
  int nx = 0, ny = 0;
  std::vector<std::vector<int>> cells;
};

// The x extent [x_min, x_max] of the part of the polygon's outline inside
// the horizontal slab s0 <= y <= s1; x_min > x_max when it misses the slab.
std::pair<double, double> outline_x_extent_in_slab(const Polygon& poly, double s0, double s1) {
  const size_t n = poly.size();
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (size_t k = 0; k < n; ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % n];
    // Clip edge [a, b] to the slab.
    double t0 = 0.0, t1 = 1.0;
    const double dy = b.y() - a.y();
    if (dy == 0.0) {
      if (a.y() < s0 || a.y() > s1) continue;
    } else {
      double ta = (s0 - a.y()) / dy, tb = (s1 - a.y()) / dy;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) continue;
    }
    const double xa = a.x() + t0 * (b.x() - a.x()), xb = a.x() + t1 * (b.x() - a.x());
    x_min = std::min({x_min, xa, xb});
    x_max = std::max({x_max, xa, xb});
  }
  return {x_min, x_max};
}

// Stage 3, locator index: about two cells per polygon over the bounding box
// (at most 4096 per axis, none smaller than eps). Guarantees every polygon
// is listed, in increasing index order, in every cell its eps-widened
// outline touches, so a point within eps of a polygon finds it in its cell.
LocatorGrid build_locator_grid(const std::vector<Polygon>& polygons, const Bounds& box, double eps_m) {
  LocatorGrid grid;
  const int n_poly = static_cast<int>(polygons.size());
  const Vec2 size = (box.hi_m - box.lo_m).cwiseMax(Vec2::Constant(eps_m));
  const double target_cells = 2.0 * n_poly;
  grid.cell_m = std::sqrt(size.x() * size.y() / target_cells);
  constexpr int kMaxCellsPerAxis = 4096;
  grid.cell_m = std::max({grid.cell_m, size.x() / kMaxCellsPerAxis, size.y() / kMaxCellsPerAxis, eps_m});
  grid.origin_m = box.lo_m - Vec2::Constant(2.0 * eps_m);
  grid.nx = std::max(1, static_cast<int>(std::ceil((size.x() + 4.0 * eps_m) / grid.cell_m)));
  grid.ny = std::max(1, static_cast<int>(std::ceil((size.y() + 4.0 * eps_m) / grid.cell_m)));
  grid.cells.assign(static_cast<size_t>(grid.nx) * grid.ny, {});
  auto clamp_ix = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - grid.origin_m.x()) / grid.cell_m)), 0, grid.nx - 1);
  };
  auto clamp_iy = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((y - grid.origin_m.y()) / grid.cell_m)), 0, grid.ny - 1);
  };
  // Row by row, from the polygon's x extent within the row.
  for (int i = 0; i < n_poly; ++i) {
    const Polygon& poly = polygons[i];
    double y_min = poly[0].y(), y_max = poly[0].y();
    for (const Vec2& p : poly) y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
    const int iy0 = clamp_iy(y_min - eps_m), iy1 = clamp_iy(y_max + eps_m);
    for (int iy = iy0; iy <= iy1; ++iy) {
      const double s0 = grid.origin_m.y() + iy * grid.cell_m - eps_m;
      const double s1 = s0 + grid.cell_m + 2.0 * eps_m;
      const auto [x_min, x_max] = outline_x_extent_in_slab(poly, s0, s1);
      if (x_min > x_max) continue;
      const int ix0 = clamp_ix(x_min - eps_m), ix1 = clamp_ix(x_max + eps_m);
      for (int ix = ix0; ix <= ix1; ++ix) grid.cells[static_cast<size_t>(iy) * grid.nx + ix].push_back(i);
    }
  }
  return grid;
}

// ((polygon_a, polygon_b), edge index in polygon_a) with polygon_a < polygon_b.
using SharedEdge = std::pair<std::pair<int, int>, int>;

// Stage 4, adjacency: the undirected canonical edges used by exactly two
// polygons in opposite directions. Any other reuse (three uses, or two in
// the same direction) is an overlap and throws. Returns the shared edges in
// the order of their canonical vertex ids.
std::vector<SharedEdge> find_shared_edges(const std::vector<std::vector<int>>& vid) {
  struct EdgeUse {
    int lo, hi, polygon, edge;
    bool operator<(const EdgeUse& o) const {
      return std::tie(lo, hi, polygon, edge) < std::tie(o.lo, o.hi, o.polygon, o.edge);
    }
  };
  std::vector<EdgeUse> uses;
  for (size_t i = 0; i < vid.size(); ++i) {
    const int n = static_cast<int>(vid[i].size());
    for (int e = 0; e < n; ++e) {
      const int u = vid[i][e], v = vid[i][(e + 1) % n];
      uses.push_back({std::min(u, v), std::max(u, v), static_cast<int>(i), e});
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<SharedEdge> shared;
  for (size_t k = 0; k < uses.size();) {
    size_t m = k + 1;
    while (m < uses.size() && uses[m].lo == uses[k].lo && uses[m].hi == uses[k].hi) ++m;
    if (m - k > 2) {
      throw NavMeshError(uses[k].polygon, pair_error(uses[k].polygon, uses[k + 1].polygon, " overlap"));
    }
    if (m - k == 2) {
      const EdgeUse& a = uses[k];
      const EdgeUse& b = uses[k + 1];
      if (vid[a.polygon][a.edge] == vid[b.polygon][b.edge]) {  // same direction
        throw NavMeshError(a.polygon, pair_error(a.polygon, b.polygon, " overlap"));
      }
      shared.push_back({{a.polygon, b.polygon}, a.edge});  // a.polygon < b.polygon by sort order
    }
    k = m;
  }
  return shared;
}

// What the pairwise checks need besides the polygons.
struct PairCheckInput {
  const std::vector<Polygon>& polygons;
  const std::vector<std::vector<int>>& vid;  // canonical vertex ids (stage 2)
  const std::vector<char>& reversed;         // stage 1's reversals, for messages
  const std::vector<Vec2>& box_lo_m;
  const std::vector<Vec2>& box_hi_m;
  double eps_m;
  // The user's index of vertex v of (normalised) polygon poly.
  int orig_index(int poly, int v) const {
    const int n = static_cast<int>(polygons[poly].size());
    return reversed[poly] ? n - 1 - v : v;
  }
};

// Throws when a vertex of polygon p lies strictly inside (farther than eps
// from both ends) an edge of polygon q: neighbours must share whole edges.
// (i, j) is the pair as the error message names it.
void check_t_junctions(const PairCheckInput& in, int p, int q, int i, int j) {
  const double eps_m = in.eps_m;
  const Polygon& pv = in.polygons[p];
  const Polygon& qe = in.polygons[q];
  const int nq = static_cast<int>(qe.size());
  const Vec2 qlo = in.box_lo_m[q] - Vec2::Constant(eps_m), qhi = in.box_hi_m[q] + Vec2::Constant(eps_m);
  for (int v = 0; v < static_cast<int>(pv.size()); ++v) {
    if (pv[v].x() < qlo.x() || pv[v].y() < qlo.y() || pv[v].x() > qhi.x() || pv[v].y() > qhi.y()) continue;
    for (int e = 0; e < nq; ++e) {
      const int e1 = (e + 1) % nq;
      if (in.vid[p][v] == in.vid[q][e] || in.vid[p][v] == in.vid[q][e1]) continue;
      if (distance_point_segment(pv[v], qe[e], qe[e1]) > eps_m) continue;
      if ((pv[v] - qe[e]).norm() <= eps_m || (pv[v] - qe[e1]).norm() <= eps_m) continue;
      std::ostringstream os;
      os << ": vertex " << in.orig_index(p, v) << " of polygon " << p << " lies inside edge "
         << in.orig_index(q, e) << "-" << in.orig_index(q, e1) << " of polygon " << q
         << " (T-junction: neighbours must share whole edges)";
      throw NavMeshError(std::min(p, q), pair_error(i, j, os.str()));
    }
  }
}

// Stage 5, overlap check: for the polygon pairs that share a locator cell,
// no two interiors overlap by more than eps (SAT) and no vertex of one lies
// inside an edge of the other (T-junction). Two convex polygons that share
// an edge in opposite directions lie on the two sides of its line and
// cannot overlap; bounding boxes reject most of the rest cheaply. Throws on
// the first fault in (i, j) order.
void check_pairs(const std::vector<Polygon>& polygons, const std::vector<std::vector<int>>& vid,
                 const std::vector<char>& reversed, const std::vector<std::vector<int>>& cells,
                 const std::vector<SharedEdge>& shared, double eps_m) {
  const int n_poly = static_cast<int>(polygons.size());
  std::vector<std::pair<int, int>> neighbours;
  for (const auto& sh : shared) neighbours.push_back(sh.first);
  std::sort(neighbours.begin(), neighbours.end());
  std::vector<Vec2> box_lo(n_poly), box_hi(n_poly);
  for (int i = 0; i < n_poly; ++i) {
    box_lo[i] = box_hi[i] = polygons[i][0];
    for (const Vec2& p : polygons[i]) box_lo[i] = box_lo[i].cwiseMin(p), box_hi[i] = box_hi[i].cwiseMax(p);
  }
  std::vector<std::pair<int, int>> pairs;
  for (const std::vector<int>& cell : cells) {
    for (size_t a = 0; a < cell.size(); ++a) {
      for (size_t b = a + 1; b < cell.size(); ++b) pairs.emplace_back(cell[a], cell[b]);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  const PairCheckInput in{polygons, vid, reversed, box_lo, box_hi, eps_m};
  for (const auto& [i, j] : pairs) {
    const bool boxes_overlap = box_lo[i].x() < box_hi[j].x() - eps_m && box_lo[j].x() < box_hi[i].x() - eps_m &&
                               box_lo[i].y() < box_hi[j].y() - eps_m && box_lo[j].y() < box_hi[i].y() - eps_m;
    if (boxes_overlap && !std::binary_search(neighbours.begin(), neighbours.end(), std::make_pair(i, j)) &&
        convex_interiors_overlap(polygons[i], polygons[j], eps_m)) {
      throw NavMeshError(i, pair_error(i, j, " overlap"));
    }
    check_t_junctions(in, i, j, i, j);
    check_t_junctions(in, j, i, i, j);
  }
}

// Stage 6, gates: one per neighbour pair, in (polygon_a, polygon_b) order,
// polygon_a < polygon_b, a_m on the left seen from polygon_a. Two convex
// polygons share one boundary segment; several shared edges of a pair are
// collinear pieces of it (split by a flat vertex) and are merged. Sorts
// `shared`.
std::vector<Gate> make_gates(const std::vector<Polygon>& polygons, std::vector<SharedEdge>& shared) {
  std::vector<Gate> gates;
  std::sort(shared.begin(), shared.end());
  for (size_t k = 0; k < shared.size();) {
    size_t m = k;
    const auto key = shared[k].first;
    const Polygon& pa = polygons[key.first];
    const int n = static_cast<int>(pa.size());
    const Vec2 dir = pa[(shared[k].second + 1) % n] - pa[shared[k].second];
    Vec2 right = pa[shared[k].second], left = pa[(shared[k].second + 1) % n];
    while (m < shared.size() && shared[m].first == key) {
      const Vec2& u = pa[shared[m].second];
      const Vec2& v = pa[(shared[m].second + 1) % n];
      if (dir.dot(u - right) < 0.0) right = u;
      if (dir.dot(v - left) > 0.0) left = v;
      ++m;
    }
    Gate g;
    g.polygon_a = key.first;
    g.polygon_b = key.second;
    // Leaving counter-clockwise polygon_a through its edge u -> v, the end
    // v is on the left and u on the right.
    g.a_m = left;
    g.b_m = right;
    gates.push_back(g);
    k = m;
  }
  return gates;
}

// The gate graph of alg. 3 in compressed rows: gate g's neighbours (the
// other gates of its two polygons) are adj_gate[adj_begin[g] ..
// adj_begin[g + 1]), with the distances between midpoints in adj_len_m.
struct GateGraph {
  std::vector<Vec2> mid_m;
  std::vector<int> adj_begin;
  std::vector<int> adj_gate;
  std::vector<double> adj_len_m;
};

// Stage 7, gate graph: guarantees every gate lists each other gate of
// polygon_a, then of polygon_b, in the order of gates_of.
GateGraph build_gate_graph(const std::vector<Gate>& gates, const std::vector<std::vector<int>>& gates_of) {
  GateGraph graph;
  const int n_gates = static_cast<int>(gates.size());
  graph.mid_m.resize(n_gates);
  for (int g = 0; g < n_gates; ++g) graph.mid_m[g] = gates[g].midpoint();
  graph.adj_begin.assign(n_gates + 1, 0);
  for (int g = 0; g < n_gates; ++g) {
    graph.adj_begin[g + 1] = graph.adj_begin[g];
    for (int p : {gates[g].polygon_a, gates[g].polygon_b})
      for (int h : gates_of[p])
        if (h != g) {
          graph.adj_gate.push_back(h);
          graph.adj_len_m.push_back((graph.mid_m[h] - graph.mid_m[g]).norm());
          ++graph.adj_begin[g + 1];
        }
  }
  return graph;
}

}  // namespace

NavMesh::NavMesh(std::vector<Polygon> polygons) : polygons_(std::move(polygons)) {
  const int n_poly = static_cast<int>(polygons_.size());
  gates_of_.assign(n_poly, {});
  if (n_poly == 0) return;

  const Bounds box = finite_bounds(polygons_);
  eps_m_ = tol::mesh_tolerance_m((box.hi_m - box.lo_m).norm());
  const std::vector<char> reversed = validate_and_orient(polygons_, eps_m_);
  const std::vector<std::vector<int>> vid = snap_to_canonical_vertices(polygons_, box.lo_m, eps_m_);

  LocatorGrid grid = build_locator_grid(polygons_, box, eps_m_);
  grid_origin_m_ = grid.origin_m;
  cell_m_ = grid.cell_m;
  grid_nx_ = grid.nx;
  grid_ny_ = grid.ny;
  grid_ = std::move(grid.cells);

  std::vector<SharedEdge> shared = find_shared_edges(vid);
  check_pairs(polygons_, vid, reversed, grid_, shared, eps_m_);

  gates_ = make_gates(polygons_, shared);
  for (int gi = 0; gi < static_cast<int>(gates_.size()); ++gi) {
    gates_of_[gates_[gi].polygon_a].push_back(gi);
    gates_of_[gates_[gi].polygon_b].push_back(gi);
  }
  GateGraph graph = build_gate_graph(gates_, gates_of_);
  gate_mid_m_ = std::move(graph.mid_m);
  adj_begin_ = std::move(graph.adj_begin);
  adj_gate_ = std::move(graph.adj_gate);
  adj_len_m_ = std::move(graph.adj_len_m);
}

}  // namespace helmsman
