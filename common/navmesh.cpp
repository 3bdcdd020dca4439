// Navigation mesh: validation, gates, point location, A* and funnel
// (SPEC section 2, thesis ch. 4.1.1.4, 4.2.3, alg. 2-3).
//
// Why it is built the way it is:
// - The thesis (alg. 2) finds gates by testing every polygon pair, O(n^2).
//   Here shared vertices are first matched to canonical vertices (within a
//   tolerance relative to the mesh size, so that hand-drawn meshes whose
//   coordinates differ by rounding still join), then gates are the edges
//   that appear in two polygons with opposite directions: O(n log n).
// - Overlap and T-junction checks only look at polygon pairs that share a
//   cell of the point-location grid, so validation stays near-linear.
// - A* (alg. 3) runs on an implicit graph whose nodes are the gate
//   midpoints plus start and goal; the nodes are numbered per query in the
//   order A* discovers them, so a query touches only the part of the mesh it
//   explores instead of initialising per-node state for the whole mesh.
// - The midpoint path zig-zags through gate centres; the funnel ("simple
//   stupid funnel", Mononen 2010) pulls it tight through the same gates so
//   the local planner gets the corner points of the shortest path inside
//   the corridor of route polygons.
#include "common/navmesh.h"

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
#include <unordered_map>
#include <utility>

namespace helmsman {

double Route::length_m() const {
  double l = 0.0;
  for (size_t i = 1; i < path_m.size(); ++i) l += (path_m[i] - path_m[i - 1]).norm();
  return l;
}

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

NavMesh::NavMesh(std::vector<Polygon> polygons) : polygons_(std::move(polygons)) {
  const int n_poly = static_cast<int>(polygons_.size());
  gates_of_.assign(n_poly, {});
  if (n_poly == 0) return;

  // Mesh size -> tolerance. Non-finite points are reported per polygon below.
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const Polygon& poly : polygons_) {
    for (const Vec2& p : poly) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (!(lo.x() <= hi.x())) lo = hi = Vec2::Zero();
  eps_m_ = tol::mesh_tolerance_m((hi - lo).norm());

  // 1. Each polygon on its own; clockwise ones are reversed. orig_index maps
  //    a normalised vertex index back to the user's for error messages.
  std::vector<char> reversed(n_poly, 0);
  for (int i = 0; i < n_poly; ++i) {
    reversed[i] = check_polygon(i, polygons_[i], eps_m_);
    if (reversed[i]) std::reverse(polygons_[i].begin(), polygons_[i].end());
  }
  auto orig_index = [&](int poly, int v) {
    const int n = static_cast<int>(polygons_[poly].size());
    return reversed[poly] ? n - 1 - v : v;
  };

  // 2. Canonical vertices; polygons are snapped onto them so that gate end
  //    points are bit-identical in both neighbours.
  VertexIndex vindex(lo, eps_m_);
  std::vector<std::vector<int>> vid(n_poly);
  for (int i = 0; i < n_poly; ++i) {
    Polygon& poly = polygons_[i];
    const int n = static_cast<int>(poly.size());
    vid[i].resize(n);
    for (int v = 0; v < n; ++v) {
      vid[i][v] = vindex.id_of(poly[v]);
      poly[v] = vindex.point(vid[i][v]);
    }
    std::vector<int> sorted = vid[i];
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      throw NavMeshError(i, polygon_error(i, "not simple (a vertex is used twice)"));
    }
  }

  // 3. Point-location grid: about two cells per polygon over the bounding
  //    box; each polygon is entered in every cell its (eps-widened) outline
  //    touches, row by row from the polygon's x extent within the row.
  {
    const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(eps_m_));
    const double target_cells = 2.0 * n_poly;
    cell_m_ = std::sqrt(size.x() * size.y() / target_cells);
    constexpr int kMaxCellsPerAxis = 4096;
    cell_m_ = std::max({cell_m_, size.x() / kMaxCellsPerAxis, size.y() / kMaxCellsPerAxis, eps_m_});
    grid_origin_m_ = lo - Vec2::Constant(2.0 * eps_m_);
    grid_nx_ = std::max(1, static_cast<int>(std::ceil((size.x() + 4.0 * eps_m_) / cell_m_)));
    grid_ny_ = std::max(1, static_cast<int>(std::ceil((size.y() + 4.0 * eps_m_) / cell_m_)));
    grid_.assign(static_cast<size_t>(grid_nx_) * grid_ny_, {});
    auto clamp_ix = [&](double x) {
      return std::clamp(static_cast<int>(std::floor((x - grid_origin_m_.x()) / cell_m_)), 0, grid_nx_ - 1);
    };
    auto clamp_iy = [&](double y) {
      return std::clamp(static_cast<int>(std::floor((y - grid_origin_m_.y()) / cell_m_)), 0, grid_ny_ - 1);
    };
    for (int i = 0; i < n_poly; ++i) {
      const Polygon& poly = polygons_[i];
      double y_min = poly[0].y(), y_max = poly[0].y();
      for (const Vec2& p : poly) y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
      const int iy0 = clamp_iy(y_min - eps_m_), iy1 = clamp_iy(y_max + eps_m_);
      const size_t n = poly.size();
      for (int iy = iy0; iy <= iy1; ++iy) {
        const double s0 = grid_origin_m_.y() + iy * cell_m_ - eps_m_;
        const double s1 = s0 + cell_m_ + 2.0 * eps_m_;
        double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
        for (size_t k = 0; k < n; ++k) {
          const Vec2& a = poly[k];
          const Vec2& b = poly[(k + 1) % n];
          // Clip edge [a, b] to the slab s0 <= y <= s1.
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
        if (x_min > x_max) continue;
        const int ix0 = clamp_ix(x_min - eps_m_), ix1 = clamp_ix(x_max + eps_m_);
        for (int ix = ix0; ix <= ix1; ++ix) grid_[static_cast<size_t>(iy) * grid_nx_ + ix].push_back(i);
      }
    }
  }

  // 4. Shared edges: an undirected edge used by two polygons in opposite
  //    directions (more uses, or the same direction, is an overlap).
  struct EdgeUse {
    int lo, hi, polygon, edge;
    bool operator<(const EdgeUse& o) const {
      return std::tie(lo, hi, polygon, edge) < std::tie(o.lo, o.hi, o.polygon, o.edge);
    }
  };
  std::vector<EdgeUse> uses;
  for (int i = 0; i < n_poly; ++i) {
    const int n = static_cast<int>(vid[i].size());
    for (int e = 0; e < n; ++e) {
      const int u = vid[i][e], v = vid[i][(e + 1) % n];
      uses.push_back({std::min(u, v), std::max(u, v), i, e});
    }
  }
  std::sort(uses.begin(), uses.end());
  // (polygon_a, polygon_b) -> shared edges of polygon_a (as edge indices).
  std::vector<std::pair<std::pair<int, int>, int>> shared;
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
  // 5. Pairs that share a grid cell: overlap (SAT) and T-junctions (a vertex
  //    of one polygon strictly inside an edge of the other). Two convex
  //    polygons that share an edge in opposite directions lie on the two
  //    sides of its line and cannot overlap; bounding boxes reject most of
  //    the rest cheaply.
  std::vector<std::pair<int, int>> neighbours;
  for (const auto& sh : shared) neighbours.push_back(sh.first);
  std::sort(neighbours.begin(), neighbours.end());
  std::vector<Vec2> box_lo(n_poly), box_hi(n_poly);
  for (int i = 0; i < n_poly; ++i) {
    box_lo[i] = box_hi[i] = polygons_[i][0];
    for (const Vec2& p : polygons_[i]) box_lo[i] = box_lo[i].cwiseMin(p), box_hi[i] = box_hi[i].cwiseMax(p);
  }
  std::vector<std::pair<int, int>> pairs;
  for (const std::vector<int>& cell : grid_) {
    for (size_t a = 0; a < cell.size(); ++a) {
      for (size_t b = a + 1; b < cell.size(); ++b) pairs.emplace_back(cell[a], cell[b]);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const auto& [i, j] : pairs) {
    const bool boxes_overlap = box_lo[i].x() < box_hi[j].x() - eps_m_ && box_lo[j].x() < box_hi[i].x() - eps_m_ &&
                               box_lo[i].y() < box_hi[j].y() - eps_m_ && box_lo[j].y() < box_hi[i].y() - eps_m_;
    if (boxes_overlap && !std::binary_search(neighbours.begin(), neighbours.end(), std::make_pair(i, j)) &&
        convex_interiors_overlap(polygons_[i], polygons_[j], eps_m_)) {
      throw NavMeshError(i, pair_error(i, j, " overlap"));
    }
    auto check_t = [&](int p, int q) {
      const Polygon& pv = polygons_[p];
      const Polygon& qe = polygons_[q];
      const int nq = static_cast<int>(qe.size());
      const Vec2 qlo = box_lo[q] - Vec2::Constant(eps_m_), qhi = box_hi[q] + Vec2::Constant(eps_m_);
      for (int v = 0; v < static_cast<int>(pv.size()); ++v) {
        if (pv[v].x() < qlo.x() || pv[v].y() < qlo.y() || pv[v].x() > qhi.x() || pv[v].y() > qhi.y()) continue;
        for (int e = 0; e < nq; ++e) {
          const int e1 = (e + 1) % nq;
          if (vid[p][v] == vid[q][e] || vid[p][v] == vid[q][e1]) continue;
          if (distance_point_segment(pv[v], qe[e], qe[e1]) > eps_m_) continue;
          if ((pv[v] - qe[e]).norm() <= eps_m_ || (pv[v] - qe[e1]).norm() <= eps_m_) continue;
          std::ostringstream os;
          os << ": vertex " << orig_index(p, v) << " of polygon " << p << " lies inside edge "
             << orig_index(q, e) << "-" << orig_index(q, e1) << " of polygon " << q
             << " (T-junction: neighbours must share whole edges)";
          throw NavMeshError(std::min(p, q), pair_error(i, j, os.str()));
        }
      }
    };
    check_t(i, j);
    check_t(j, i);
  }

  // 6. Gates, one per neighbour pair.
  std::sort(shared.begin(), shared.end());
  for (size_t k = 0; k < shared.size();) {
    size_t m = k;
    const auto key = shared[k].first;
    // Two convex polygons share one boundary segment; several edges of a
    // pair are collinear pieces of it (split by a flat vertex): merge them.
    const Polygon& pa = polygons_[key.first];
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
    const int gi = static_cast<int>(gates_.size());
    gates_.push_back(g);
    gates_of_[g.polygon_a].push_back(gi);
    gates_of_[g.polygon_b].push_back(gi);
    k = m;
  }

  // 7. Gate graph (alg. 3's edges between the gates of one polygon).
  const int n_gates = static_cast<int>(gates_.size());
  gate_mid_m_.resize(n_gates);
  for (int g = 0; g < n_gates; ++g) gate_mid_m_[g] = gates_[g].midpoint();
  adj_begin_.assign(n_gates + 1, 0);
  for (int g = 0; g < n_gates; ++g) {
    adj_begin_[g + 1] = adj_begin_[g];
    for (int p : {gates_[g].polygon_a, gates_[g].polygon_b})
      for (int h : gates_of_[p])
        if (h != g) {
          adj_gate_.push_back(h);
          adj_len_m_.push_back((gate_mid_m_[h] - gate_mid_m_[g]).norm());
          ++adj_begin_[g + 1];
        }
  }
}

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
    if (std::abs(s) < 1e-12) {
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
