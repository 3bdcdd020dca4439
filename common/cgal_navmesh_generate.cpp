// Navigation mesh generation with CGAL 5.5 (issue 5; navmesh_generator.h).
//
// Water = (area shrunk by r) \ (land grown by r), r = clearance. Growing is
// the Minkowski sum with a disc polygon D that circumscribes the circle of
// radius r, so the grown land contains every point closer than r: the
// clearance always holds, at the cost of an overshoot of at most
// disc_overshoot_ratio at the disc's corners. Shrinking the area is growing
// a frame around it (a big box with the area as its hole) and keeping the
// hole; this works for non-convex areas too.
//
// Two ways to evaluate that set (NavMeshGenConfig::exact_booleans):
//
// Exact booleans (reference): per island an exact Minkowski sum (reduced
//   convolution, CGAL Epeck), exact union of the grown islands whose
//   bounding boxes overlap, exact difference for land near the area's edge.
//   The exact water boundary is rounded to double once and triangulated;
//   water is where the winding number of the boundary rings is 1.
//   Measured: ~25 us per coastline vertex for the Minkowski sums alone, so
//   100k vertices take several seconds.
//
// Convolution windings (default): for a simple polygon P and a convex D the
//   convolution cycle P * D (every edge of P translated by D's vertex that
//   is extreme along the edge's outward normal, joined at P's vertices by
//   arcs of D's edges, forward at left turns and backward at right turns)
//   has winding number w(x) = number of connected components of
//   P n (x - D) >= 0, so x lies in P + D exactly when w(x) > 0 (Guibas,
//   Ramshaw, Stolfi 1983; Kaul, O'Connor, Srinivasan 1991). The cycles are
//   built in double (O(n + m) per island), inserted uncut into a
//   constrained triangulation that keeps every input polyline
//   (Constrained_triangulation_plus_2 records which cycles cover each
//   triangulation edge and in which direction), and every face gets the
//   winding numbers by one walk from the infinite face. With w_a the
//   winding of the area's frame hole (the area ring reversed) and w_l the
//   sum over the islands: water <=> w_a == -1 (inside the shrunk area) and
//   w_l == 0 (outside every grown island). Unions and the clip are thereby
//   free: overlapping grown islands just add windings. ~20x faster.
//
// Both: constrained Delaunay triangulation with exact predicates (Epick;
//   crossing convolution cycles get intersection vertices computed in
//   double), then Hertel-Mehlhorn: remove diagonals between water triangles
//   whenever the union stays convex (exact orientation test), longest
//   diagonals first so that open water becomes few large polygons; at most
//   4x the optimal number of convex pieces. Every output vertex is a
//   triangulation vertex and every output edge a triangulation edge, so
//   neighbours share bit-identical vertices and there are no T-junctions.
//   Boundary rings are put in a canonical order before triangulating and
//   vertex ids follow the points' lexicographic order, so the output does
//   not depend on memory addresses (CGAL's boolean operations report rings
//   in address-dependent order).
#include "common/navmesh_generator.h"

// GCC 12 reports -Wmaybe-uninitialized inside CGAL's Epic_converter when the
// TU is built with -fsanitize=address,undefined (std::pair of a kernel
// object and a flag); CGAL initialises the object before it is read.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/minkowski_sum_2.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

namespace helmsman {

namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using EPoint = EK::Point_2;
using EPolygon = CGAL::Polygon_2<EK>;
using EPwh = CGAL::Polygon_with_holes_2<EK>;
using EPolygonSet = CGAL::Polygon_set_2<EK>;

using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using IPoint = IK::Point_2;
using IPolygon = CGAL::Polygon_2<IK>;

struct FaceInfo {
  bool seen = false;
  int w[2] = {0, 0};  // winding numbers of the two cycle kinds
  int jump[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // change of w entering neighbor(i)
  int index = -1;     // water triangle index, -1 for land/outside
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, IK>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, IK>;
using Fb = CGAL::Constrained_triangulation_face_base_2<IK, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDTBase = CGAL::Constrained_Delaunay_triangulation_2<IK, Tds, CGAL::Exact_predicates_tag>;
using CDT = CGAL::Constrained_triangulation_plus_2<CDTBase>;

// Closed cycles handed to the triangulation, each of kind 0 or 1, and the
// rule that tells water from the two winding numbers.
struct Cycles {
  std::vector<std::vector<Vec2>> points;
  std::vector<int> kind;
  void add(std::vector<Vec2> p, int k) {
    points.push_back(std::move(p));
    kind.push_back(k);
  }
};
enum class WaterRule { winding_one, shrunk_area_minus_land };

bool lex_less(const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

int disc_corners(const NavMeshGenConfig& cfg) {
  // Circumscribed m-gon: corner distance r / cos(pi/m) = r (1 + overshoot).
  const double m = kPi / std::acos(1.0 / (1.0 + cfg.disc_overshoot_ratio));
  return std::max(8, 8 * static_cast<int>(std::ceil(m / 8.0 - 1e-9)));
}

EPolygon to_exact(const Polygon& p) {
  EPolygon e;
  for (const Vec2& v : p) e.push_back(EPoint(v.x(), v.y()));
  return e;
}

// Drops vertices that are exactly collinear with their neighbours (the
// boolean operations leave them where edges of different origins meet).
std::vector<Vec2> round_without_collinear(const EPolygon& ring) {
  std::vector<EPoint> pts(ring.vertices_begin(), ring.vertices_end());
  bool changed = true;
  while (changed && pts.size() >= 3) {
    changed = false;
    std::vector<EPoint> kept;
    kept.reserve(pts.size());
    const size_t n = pts.size();
    for (size_t i = 0; i < n; ++i) {
      const EPoint& prev = kept.empty() ? pts[(i + n - 1) % n] : kept.back();
      if (CGAL::collinear(prev, pts[i], pts[(i + 1) % n])) {
        changed = true;
        continue;
      }
      kept.push_back(pts[i]);
    }
    pts.swap(kept);
  }
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const EPoint& p : pts) out.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  return out;
}

// Drops vertices closer than tol to the previous kept vertex or to the
// line through their neighbours (rounding noise that would make sliver
// triangles); a fold straight back (next within tol of prev) goes too.
// Fewer than 3 points left: the cycle vanishes.
std::vector<Vec2> clean_cycle(std::vector<Vec2> pts, double tol_m) {
  bool changed = true;
  while (changed && pts.size() >= 3) {
    changed = false;
    std::vector<Vec2> kept;
    kept.reserve(pts.size());
    const size_t n = pts.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& prev = kept.empty() ? pts[(i + n - 1) % n] : kept.back();
      const Vec2& next = pts[(i + 1) % n];
      const Vec2& p = pts[i];
      const Vec2 chord = next - prev;
      const double len = chord.norm();
      const bool near_prev = (p - prev).norm() <= tol_m;
      const bool near_line =
          len > 0.0 && std::abs(cross(chord, p - prev)) / len <= tol_m && (p - prev).dot(next - p) >= 0.0;
      if (near_prev || near_line || len <= tol_m) {
        changed = true;
        continue;
      }
      kept.push_back(p);
    }
    pts.swap(kept);
  }
  if (pts.size() < 3) pts.clear();
  return pts;
}

// Disc corners in index order: corner k at angle (k + 1/2) 2 pi / m is the
// support point for outward normals with angles in [k, k + 1] 2 pi / m.
std::vector<Vec2> disc_in_index_order(double r_m, const NavMeshGenConfig& cfg) {
  const int m = disc_corners(cfg);
  const double R = r_m / std::cos(kPi / m);
  // First octant, mirrored exactly, so that axis-parallel and diagonal
  // coastline edges meet exactly parallel disc edges.
  std::vector<Vec2> pts(m);
  for (int k = 0; k < m / 8; ++k) {
    const double a = (k + 0.5) * 2.0 * kPi / m;
    const double c = R * std::cos(a), s = R * std::sin(a);
    const int q = m / 4, h = m / 2;
    pts[k] = {c, s};                 // angle a
    pts[q - 1 - k] = {s, c};         // pi/2 - a
    pts[q + k] = {-s, c};            // pi/2 + a
    pts[h - 1 - k] = {-c, s};        // pi - a
    pts[h + k] = {-c, -s};           // pi + a
    pts[h + q - 1 - k] = {-s, -c};   // 3pi/2 - a
    pts[h + q + k] = {s, -c};        // 3pi/2 + a
    pts[m - 1 - k] = {c, -s};        // 2pi - a
  }
  return pts;
}

// The convolution cycle of a ring (region on its left) with the disc
// (corners in index order), see the file comment. Turn directions and
// support corners both come from the same edge angles, so they agree.
std::vector<Vec2> convolve(const Polygon& ring, const std::vector<Vec2>& disc) {
  const int n = static_cast<int>(ring.size());
  const int m = static_cast<int>(disc.size());
  const double bin = 2.0 * kPi / m;
  std::vector<double> theta(n);
  std::vector<int> support(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 t = ring[(i + 1) % n] - ring[i];
    theta[i] = std::atan2(t.y(), t.x());
    double phi = theta[i] - 0.5 * kPi;  // right-hand (outward) normal
    if (phi < 0.0) phi += 2.0 * kPi;
    support[i] = std::clamp(static_cast<int>(std::floor(phi / bin)), 0, m - 1);
  }
  std::vector<Vec2> out;
  out.reserve(static_cast<size_t>(n) * 3);
  for (int i = 0; i < n; ++i) {
    const int prev = (i + n - 1) % n;
    const int a = support[prev], b = support[i];
    const double turn = normalize_angle(theta[i] - theta[prev]);
    out.push_back(ring[i] + disc[a]);
    int steps = 0, dir = 0;
    if (turn > 0.0) steps = (b - a + m) % m, dir = 1;
    if (turn < 0.0) steps = (a - b + m) % m, dir = -1;
    // A turn below pi crosses at most m/2 + 1 bins; more means the two
    // angles straddle a bin boundary by rounding: the arc is one disc edge
    // parallel to the ring's edges, a zero-area fold, drawn directly.
    if (steps > m / 2 + 1) steps = 0;
    for (int k = 1; k <= steps; ++k) out.push_back(ring[i] + disc[((a + dir * k) % m + m) % m]);
    if (steps == 0 && a != b) out.push_back(ring[i] + disc[b]);
  }
  return out;
}

// Exact reference pipeline (see the file comment). Rings of kind 0, water
// where their winding number is 1.
void exact_cycles(const Polygon& area_in, const std::vector<Polygon>& land_in, double r,
                  const std::vector<Vec2>& disc_pts, const Vec2& lo, const Vec2& hi, Cycles& out) {
  const EPolygon area = to_exact(area_in);
  EPolygon disc;
  for (const Vec2& p : disc_pts) disc.push_back(EPoint(p.x(), p.y()));

  std::vector<EPwh> grown;
  grown.reserve(land_in.size());
  for (const Polygon& island : land_in)
    grown.push_back(r > 0.0 ? CGAL::minkowski_sum_by_reduced_convolution_2(to_exact(island), disc)
                            : EPwh(to_exact(island)));

  std::vector<EPolygon> pieces;  // the area shrunk by r
  if (r > 0.0) {
    const double pad = 4.0 * r * 1.1 + 1.0;
    EPolygon outer;
    outer.push_back(EPoint(lo.x() - pad, lo.y() - pad));
    outer.push_back(EPoint(hi.x() + pad, lo.y() - pad));
    outer.push_back(EPoint(hi.x() + pad, hi.y() + pad));
    outer.push_back(EPoint(lo.x() - pad, hi.y() + pad));
    EPolygon hole = area;
    hole.reverse_orientation();
    const EPwh frame(outer, &hole, &hole + 1);
    const EPwh frame_grown = CGAL::minkowski_sum_by_reduced_convolution_2(frame, disc);
    for (auto h = frame_grown.holes_begin(); h != frame_grown.holes_end(); ++h) {
      EPolygon piece = *h;
      if (piece.orientation() == CGAL::CLOCKWISE) piece.reverse_orientation();
      pieces.push_back(piece);
    }
  } else {
    pieces.push_back(area);
  }
  if (pieces.empty()) return;

  // Union only where grown islands can meet: components of overlapping (or
  // touching) bounding boxes, found by a sweep over x.
  const size_t n_land = grown.size();
  std::vector<CGAL::Bbox_2> box(n_land);
  for (size_t i = 0; i < n_land; ++i) box[i] = grown[i].outer_boundary().bbox();
  std::vector<int> comp(n_land);
  std::iota(comp.begin(), comp.end(), 0);
  {
    std::vector<size_t> by_x(n_land);
    std::iota(by_x.begin(), by_x.end(), size_t{0});
    std::sort(by_x.begin(), by_x.end(), [&](size_t a, size_t b) {
      return std::make_pair(box[a].xmin(), a) < std::make_pair(box[b].xmin(), b);
    });
    std::vector<size_t> active;
    for (size_t k : by_x) {
      active.erase(std::remove_if(active.begin(), active.end(), [&](size_t a) { return box[a].xmax() < box[k].xmin(); }),
                   active.end());
      for (size_t a : active) {
        if (box[a].ymin() <= box[k].ymax() && box[k].ymin() <= box[a].ymax()) {
          const int ra = find_root(comp, static_cast<int>(a)), rk = find_root(comp, static_cast<int>(k));
          if (ra != rk) comp[std::max(ra, rk)] = std::min(ra, rk);
        }
      }
      active.push_back(k);
    }
  }
  std::vector<std::vector<size_t>> members(n_land);
  for (size_t i = 0; i < n_land; ++i) members[find_root(comp, static_cast<int>(i))].push_back(i);
  std::vector<EPwh> land_pwh;
  for (size_t c = 0; c < n_land; ++c) {
    if (members[c].empty()) continue;
    if (members[c].size() == 1) {
      land_pwh.push_back(grown[members[c][0]]);
      continue;
    }
    std::vector<EPwh> group;
    for (size_t i : members[c]) group.push_back(grown[i]);
    EPolygonSet u;
    u.join(group.begin(), group.end());
    u.polygons_with_holes(std::back_inserter(land_pwh));
  }

  // Land strictly inside a convex piece of the shrunk area (its bounding
  // box corners strictly inside) stays as it is; only the rest takes part
  // in an exact difference with the area.
  std::vector<char> piece_convex(pieces.size());
  for (size_t k = 0; k < pieces.size(); ++k) piece_convex[k] = pieces[k].is_convex();
  auto strictly_inside = [&](const CGAL::Bbox_2& b) {
    const EPoint corners[4] = {EPoint(b.xmin(), b.ymin()), EPoint(b.xmax(), b.ymin()), EPoint(b.xmax(), b.ymax()),
                               EPoint(b.xmin(), b.ymax())};
    for (size_t k = 0; k < pieces.size(); ++k) {
      if (!piece_convex[k]) continue;
      bool all = true;
      for (const EPoint& c : corners) all = all && pieces[k].bounded_side(c) == CGAL::ON_BOUNDED_SIDE;
      if (all) return true;
    }
    return false;
  };
  std::vector<EPwh> inner_land, edge_land;
  for (EPwh& l : land_pwh) (strictly_inside(l.outer_boundary().bbox()) ? inner_land : edge_land).push_back(std::move(l));
  EPolygonSet water;
  water.join(pieces.begin(), pieces.end());
  if (!edge_land.empty()) {
    EPolygonSet edge_set;
    edge_set.join(edge_land.begin(), edge_land.end());
    water.difference(edge_set);
  }
  std::vector<EPwh> water_pwh;
  water.polygons_with_holes(std::back_inserter(water_pwh));
  if (water_pwh.empty()) return;

  // Winding 1 in water: water outer rings counter-clockwise, their holes
  // clockwise (as CGAL reports them); inner land reversed.
  auto add_pwh = [&](const EPwh& pwh, bool reverse) {
    std::vector<Vec2> outer = round_without_collinear(pwh.outer_boundary());
    if (reverse) std::reverse(outer.begin(), outer.end());
    out.add(std::move(outer), 0);
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) {
      std::vector<Vec2> ring = round_without_collinear(*h);
      if (reverse) std::reverse(ring.begin(), ring.end());
      out.add(std::move(ring), 0);
    }
  };
  for (const EPwh& pwh : water_pwh) add_pwh(pwh, false);
  for (const EPwh& pwh : inner_land) add_pwh(pwh, true);
}

// Convolution pipeline (see the file comment): kind 0 = the area ring
// reversed (the frame's hole) convolved, kind 1 = each island convolved.
void convolution_cycles(const Polygon& area, const std::vector<Polygon>& land, double r,
                        const std::vector<Vec2>& disc, Cycles& out) {
  Polygon hole(area.rbegin(), area.rend());
  out.add(r > 0.0 ? convolve(hole, disc) : hole, 0);
  for (const Polygon& island : land) out.add(r > 0.0 ? convolve(island, disc) : island, 1);
}

bool is_water(const FaceInfo& f, WaterRule rule) {
  if (rule == WaterRule::winding_one) return f.w[0] == 1;
  return f.w[0] == -1 && f.w[1] == 0;
}

// Winding numbers of every face by one walk from the infinite face: across
// a constrained edge each covering cycle changes its kind's winding by one,
// by +1 when the cycle runs with the entered face on its left.
// Winding numbers of every face. First each cycle is walked through the
// triangulation (its polyline, including the vertices where it was cut by
// other cycles): for every edge it runs along, the face on its left gets
// +1 relative to the face on its right. Then one walk from the infinite face
// (winding 0) hands the numbers on across edges.
void mark_windings(CDT& cdt, const std::vector<std::pair<CDT::Constraint_id, int>>& cycles) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = FaceInfo{};
  for (const auto& [id, kind] : cycles) {
    auto it = cdt.vertices_in_constraint_begin(id);
    const auto end = cdt.vertices_in_constraint_end(id);
    if (it == end) continue;
    for (auto next = std::next(it); next != end; ++it, ++next) {
      CDT::Face_handle f;
      int i = 0;
      if (*it == *next || !cdt.is_edge(*it, *next, f, i)) continue;
      // (f, i) runs f->vertex(ccw(i)) -> f->vertex(cw(i)) with f on its left.
      const bool f_left = f->vertex(CDT::ccw(i)) == *it;
      CDT::Face_handle n = f->neighbor(i);
      const int j = n->index(f);
      f->info().jump[i][kind] += f_left ? -1 : 1;  // entering n from f
      n->info().jump[j][kind] += f_left ? 1 : -1;  // entering f from n
    }
  }
  std::vector<CDT::Face_handle> stack{cdt.infinite_face()};
  cdt.infinite_face()->info().seen = true;
  while (!stack.empty()) {
    CDT::Face_handle f = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      CDT::Face_handle n = f->neighbor(i);
      if (n->info().seen) continue;
      n->info().seen = true;
      for (int k = 0; k < 2; ++k) n->info().w[k] = f->info().w[k] + f->info().jump[i][k];
      stack.push_back(n);
    }
  }
}

}  // namespace

Polygon clearance_disc(double r_m, const NavMeshGenConfig& cfg) { return disc_in_index_order(r_m, cfg); }

std::vector<Polygon> generate_navmesh(const Polygon& area_in, const std::vector<Polygon>& land_in,
                                      const NavMeshGenConfig& cfg, NavMeshGenStats* stats) {
  if (!(cfg.clearance_m >= 0.0) || !std::isfinite(cfg.clearance_m))
    throw NavMeshGenError("navmesh generation: clearance_m must be >= 0, got " + std::to_string(cfg.clearance_m));
  if (cfg.max_polygon_vertices != 0 && cfg.max_polygon_vertices < 3)
    throw NavMeshGenError("navmesh generation: max_polygon_vertices must be 0 or >= 3");
  if (!(cfg.disc_overshoot_ratio > 0.0 && cfg.disc_overshoot_ratio <= 0.5))
    throw NavMeshGenError("navmesh generation: disc_overshoot_ratio must be in (0, 0.5]");
  if (!(cfg.cleanup_ratio > 0.0)) throw NavMeshGenError("navmesh generation: cleanup_ratio must be > 0");
  if (stats) *stats = NavMeshGenStats{};

  // Simple rings (exact predicates), counter-clockwise.
  auto checked_ring = [](const Polygon& p, const std::string& what) {
    if (p.size() < 3) throw NavMeshGenError("navmesh generation: " + what + " has fewer than 3 points");
    for (const Vec2& v : p)
      if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
        throw NavMeshGenError("navmesh generation: " + what + " has a non-finite coordinate");
    IPolygon e;
    for (const Vec2& v : p) e.push_back(IPoint(v.x(), v.y()));
    if (!e.is_simple()) throw NavMeshGenError("navmesh generation: " + what + " is not simple");
    const CGAL::Orientation o = e.orientation();
    if (o == CGAL::COLLINEAR) throw NavMeshGenError("navmesh generation: " + what + " has zero area");
    return o == CGAL::CLOCKWISE ? Polygon(p.rbegin(), p.rend()) : p;
  };
  const Polygon area = checked_ring(area_in, "the area");
  std::vector<Polygon> land;
  land.reserve(land_in.size());
  for (size_t i = 0; i < land_in.size(); ++i) land.push_back(checked_ring(land_in[i], "land polygon " + std::to_string(i)));

  Vec2 lo = area[0], hi = area[0];
  for (const Vec2& v : area) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double tol_m = cfg.cleanup_ratio * std::max((hi - lo).norm(), 1.0);
  const double r = cfg.clearance_m;
  // No translate of the disc (axis widths 2 r) fits into an area narrower
  // than 2 r: nothing is left (and the winding rule needs a disc that cannot
  // swallow the whole area).
  if (hi.x() - lo.x() <= 2.0 * r || hi.y() - lo.y() <= 2.0 * r) return {};
  const std::vector<Vec2> disc = disc_in_index_order(r, cfg);

  Cycles cycles;
  WaterRule rule;
  if (cfg.exact_booleans) {
    exact_cycles(area, land, r, disc, lo, hi, cycles);
    rule = WaterRule::winding_one;
  } else {
    convolution_cycles(area, land, r, disc, cycles);
    rule = WaterRule::shrunk_area_minus_land;
  }

  // Canonical cycles: cleaned, each starting at its lexicographically
  // smallest point, sorted.
  std::vector<std::pair<std::vector<Vec2>, int>> sorted;
  for (size_t c = 0; c < cycles.points.size(); ++c) {
    std::vector<Vec2> pts = clean_cycle(std::move(cycles.points[c]), tol_m);
    if (pts.empty()) continue;
    std::rotate(pts.begin(), std::min_element(pts.begin(), pts.end(), lex_less), pts.end());
    sorted.emplace_back(std::move(pts), cycles.kind[c]);
  }
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    if (a.second != b.second) return a.second < b.second;
    return std::lexicographical_compare(a.first.begin(), a.first.end(), b.first.begin(), b.first.end(), lex_less);
  });
  if (sorted.empty()) return {};

  // Constrained triangulation: all points first in spatial order (fast),
  // then each cycle as one polyline constraint.
  CDT cdt;
  std::vector<std::pair<CDT::Constraint_id, int>> cycle_ids;
  {
    std::vector<IPoint> points;
    for (const auto& [pts, kind] : sorted)
      for (const Vec2& p : pts) points.emplace_back(p.x(), p.y());
    if (stats) stats->boundary_vertices = points.size();
    CGAL::spatial_sort(points.begin(), points.end());
    CDT::Face_handle hint;
    for (const IPoint& p : points) hint = cdt.insert(p, hint)->face();
    for (const auto& [pts, kind] : sorted) {
      std::vector<IPoint> ring;
      ring.reserve(pts.size());
      for (const Vec2& p : pts) ring.emplace_back(p.x(), p.y());
      const CDT::Constraint_id id = cdt.insert_constraint(ring.begin(), ring.end(), true);
      if (id != CDT::Constraint_id()) cycle_ids.emplace_back(id, kind);
    }
  }
  mark_windings(cdt, cycle_ids);

  // Vertex ids in lexicographic order of the points, independent of the
  // triangulation's storage order.
  std::vector<CDT::Vertex_handle> vhs;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) vhs.push_back(v);
  std::sort(vhs.begin(), vhs.end(), [](CDT::Vertex_handle a, CDT::Vertex_handle b) {
    return lex_less(Vec2(a->point().x(), a->point().y()), Vec2(b->point().x(), b->point().y()));
  });
  std::vector<Vec2> vpos;
  vpos.reserve(vhs.size());
  for (CDT::Vertex_handle v : vhs) {
    v->info() = static_cast<int>(vpos.size());
    vpos.emplace_back(v->point().x(), v->point().y());
  }
  // Water triangles in canonical order (vertex ids rotated to the
  // smallest, sorted), indexed in that order.
  std::vector<std::pair<std::vector<int>, CDT::Face_handle>> tris;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!is_water(f->info(), rule)) continue;
    std::vector<int> t = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    tris.emplace_back(std::move(t), f);
  }
  std::sort(tris.begin(), tris.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<int>> poly;  // per water triangle, CCW vertex ids
  poly.reserve(tris.size());
  double water_area = 0.0;
  for (auto& [t, f] : tris) {
    f->info().index = static_cast<int>(poly.size());
    water_area += 0.5 * cross(vpos[t[1]] - vpos[t[0]], vpos[t[2]] - vpos[t[0]]);
    poly.push_back(std::move(t));
  }
  if (stats) {
    stats->triangles = poly.size();
    stats->water_area_m2 = water_area;
  }
  if (poly.empty()) return {};

  // Hertel-Mehlhorn merge over the diagonals (edges between two water
  // triangles, constrained or not), longest first; ties by vertex ids.
  struct Diagonal {
    double length_m;
    int u, v;  // u -> v is counter-clockwise in triangle ta
    int ta, tb;
  };
  std::vector<Diagonal> diagonals;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    CDT::Face_handle f = e->first;
    const int i = e->second;
    CDT::Face_handle n = f->neighbor(i);
    if (f->info().index < 0 || n->info().index < 0) continue;
    const int u = f->vertex(CDT::ccw(i))->info(), v = f->vertex(CDT::cw(i))->info();
    diagonals.push_back({(vpos[u] - vpos[v]).norm(), u, v, f->info().index, n->info().index});
  }
  std::sort(diagonals.begin(), diagonals.end(), [](const Diagonal& a, const Diagonal& b) {
    return std::tie(b.length_m, a.u, a.v) < std::tie(a.length_m, b.u, b.v);
  });
  auto ipt = [&](int id) { return IPoint(vpos[id].x(), vpos[id].y()); };
  std::vector<int> parent(poly.size());
  std::iota(parent.begin(), parent.end(), 0);
  const size_t cap = cfg.max_polygon_vertices > 0 ? static_cast<size_t>(cfg.max_polygon_vertices) : SIZE_MAX;
  for (const Diagonal& d : diagonals) {
    const int a = find_root(parent, d.ta), b = find_root(parent, d.tb);
    if (a == b) continue;
    std::vector<int>& A = poly[a];
    std::vector<int>& B = poly[b];
    if (A.size() + B.size() - 2 > cap) continue;
    const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
    const int ia = static_cast<int>(std::find(A.begin(), A.end(), d.u) - A.begin());
    const int ib = static_cast<int>(std::find(B.begin(), B.end(), d.v) - B.begin());
    if (ia == na || ib == nb || A[(ia + 1) % na] != d.v || B[(ib + 1) % nb] != d.u) continue;
    const int a_prev = A[(ia + na - 1) % na], a_next = A[(ia + 2) % na];
    const int b_prev = B[(ib + nb - 1) % nb], b_next = B[(ib + 2) % nb];
    // Convex (or flat) at both ends of the removed diagonal.
    if (CGAL::orientation(ipt(a_prev), ipt(d.u), ipt(b_next)) == CGAL::RIGHT_TURN) continue;
    if (CGAL::orientation(ipt(b_prev), ipt(d.v), ipt(a_next)) == CGAL::RIGHT_TURN) continue;
    std::vector<int> merged;
    merged.reserve(A.size() + B.size() - 2);
    for (int k = 0; k < na; ++k) merged.push_back(A[(ia + 1 + k) % na]);  // v ... u
    for (int k = 2; k < nb; ++k) merged.push_back(B[(ib + k) % nb]);      // after u ... before v
    A.swap(merged);
    B.clear();
    parent[b] = a;
  }

  // Canonical output: each polygon starts at its smallest vertex id,
  // polygons sorted by their id sequences.
  std::vector<std::vector<int>> merged;
  for (size_t i = 0; i < poly.size(); ++i) {
    if (parent[i] != static_cast<int>(i) || poly[i].empty()) continue;
    std::vector<int>& ids = poly[i];
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    merged.push_back(std::move(ids));
  }
  std::sort(merged.begin(), merged.end());
  std::vector<Polygon> out;
  out.reserve(merged.size());
  for (const std::vector<int>& ids : merged) {
    Polygon p;
    p.reserve(ids.size());
    for (int id : ids) p.push_back(vpos[id]);
    out.push_back(std::move(p));
  }
  if (stats) stats->polygons = out.size();
  return out;
}

}  // namespace helmsman
