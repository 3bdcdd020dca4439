// Navigation mesh generation with CGAL 5.5 (the contract: navmesh_generator.h).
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
//   double). Rounded cut points can make CGAL snap a later cut to an end
//   point of the cut edge, metres away; every constraint is therefore
//   checked against its input polyline afterwards, and if one moved the
//   water is triangulated again with exact cut points (Epeck; ~3x slower,
//   needed on maps with exactly collinear coasts, e.g. land touching the
//   area's edge). A coarse grid of Steiner points in open water (spacing
//   40 x the clearance, at least 1/16 of the area's diagonal, none without
//   land) keeps the fans that the merge would otherwise make
//   from far vertices, e.g. the area's corners, to every reflex coast
//   corner from reaching across the whole sea. Then Hertel-Mehlhorn:
//   remove diagonals between water triangles whenever the union stays
//   convex (exact orientation test), longest diagonals first so that open
//   water becomes few large polygons; at most 4x the optimal number of
//   convex pieces. Every output vertex is a triangulation vertex and every
//   output edge a triangulation edge, so neighbours share bit-identical
//   vertices. What is thinner than the NavMesh tolerance (slivers between
//   nearly collinear points of different cycles) is repaired at the end:
//   zero-width polygons dropped, T-junctions across them closed.
//   Boundary rings are put in a canonical order before triangulating and
//   vertex ids follow the points' lexicographic order, so the output does
//   not depend on memory addresses (CGAL's boolean operations report rings
//   in address-dependent order).
//
// Partition quality (default scenario, coaster, 34 m): 16-gon disc and no
// grid gave 27 polygons with median minimum width 13.5 m (fans of slivers
// from the area's corner to the island's rounded corners); the 8-gon disc
// and the grid give 23 polygons, median minimum width 690 m, narrowest 23 m.
#include "common/navmesh_generator.h"

#include "common/geometry_tolerances.h"
#include "common/mesh_tolerances.h"
#include "common/navmesh.h"
#include "common/navmesh_repair.h"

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
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <string>
#include <tuple>

namespace helmsman {

namespace {

using navmesh_repair::find_root;
using navmesh_repair::repair_for_validation;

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
// The constrained triangulation over kernel K: Epick with inexact
// intersection points (fast) or Epeck with exact ones (fallback).
template <class K, class Itag>
struct CdtTypes {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Base = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag>;
  using CDT = CGAL::Constrained_triangulation_plus_2<Base>;
};
using FastCDT = CdtTypes<IK, CGAL::Exact_predicates_tag>::CDT;
using ExactCDT = CdtTypes<EK, CGAL::Exact_intersections_tag>::CDT;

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

int disc_corners(const NavMeshGenConfig& cfg) {
  // Circumscribed m-gon: corner distance r / cos(pi/m) = r (1 + overshoot).
  const double m = kPi / std::acos(1.0 / (1.0 + cfg.disc_overshoot_ratio));
  return std::max(8, 8 * static_cast<int>(std::ceil(m / 8.0 - tol::kCeilSlack)));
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
// line through their neighbours: rounding noise that would make sliver
// triangles, straight-through vertices, and the tips of spurs where the
// cycle runs back along itself. Dropping p changes the winding numbers only
// inside the triangle (prev, p, next), which lies within tol of the line
// (prev, next). Spurs must go: the convolution makes one at every reflex
// corner next to an edge whose normal falls exactly between two disc
// corners (axis-parallel and diagonal coasts), with its tip exactly on the
// line of another edge; a cut point rounded to double nearby then leaves a
// sliver triangle, and CGAL snaps later cuts across it to far end points
// (the T-junction of the default scenario). Fewer than 3 points left: the
// cycle vanishes.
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
      const bool near_line = len > 0.0 && std::abs(cross(chord, p - prev)) / len <= tol_m;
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

template <class Point>
Vec2 to_vec(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

// Winding numbers of every face. First each cycle is walked through the
// triangulation (its polyline, including the vertices where it was cut by
// other cycles): for every edge it runs along, the face on its left gets
// +1 relative to the face on its right. Then one walk from the infinite face
// (winding 0) hands the numbers on across edges.
template <class CDT>
void mark_windings(CDT& cdt, const std::vector<std::pair<typename CDT::Constraint_id, int>>& cycles) {
  using Face_handle = typename CDT::Face_handle;
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = FaceInfo{};
  for (const auto& [id, kind] : cycles) {
    auto it = cdt.vertices_in_constraint_begin(id);
    const auto end = cdt.vertices_in_constraint_end(id);
    if (it == end) continue;
    for (auto next = std::next(it); next != end; ++it, ++next) {
      Face_handle f;
      int i = 0;
      if (*it == *next || !cdt.is_edge(*it, *next, f, i)) continue;
      // (f, i) runs f->vertex(ccw(i)) -> f->vertex(cw(i)) with f on its left.
      const bool f_left = f->vertex(CDT::ccw(i)) == *it;
      Face_handle n = f->neighbor(i);
      const int j = n->index(f);
      f->info().jump[i][kind] += f_left ? -1 : 1;  // entering n from f
      n->info().jump[j][kind] += f_left ? 1 : -1;  // entering f from n
    }
  }
  std::vector<Face_handle> stack{cdt.infinite_face()};
  cdt.infinite_face()->info().seen = true;
  while (!stack.empty()) {
    Face_handle f = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      Face_handle n = f->neighbor(i);
      if (n->info().seen) continue;
      n->info().seen = true;
      for (int k = 0; k < 2; ++k) n->info().w[k] = f->info().w[k] + f->info().jump[i][k];
      stack.push_back(n);
    }
  }
}

// Every constraint's vertex chain (input points plus the vertices where
// other constraints cut it) stays within tol of its input polyline. CGAL's
// Exact_predicates_tag computes cut points in double; when such a point
// falls outside the two triangles beside the cut edge (next to a sliver) it
// snaps the cut to an end point of that edge, which can be metres away and
// would move the water boundary (default scenario, yacht class: 10 m).
template <class CDT>
bool constraints_faithful(const CDT& cdt, const std::vector<std::pair<typename CDT::Constraint_id, int>>& ids,
                          const std::vector<std::vector<Vec2>>& input, double tol_m) {
  for (size_t c = 0; c < ids.size(); ++c) {
    const std::vector<Vec2>& pts = input[c];
    const size_t n = pts.size();
    size_t j = 0;  // on segment pts[j] -> pts[(j + 1) % n]
    auto it = cdt.vertices_in_constraint_begin(ids[c].first);
    const auto end = cdt.vertices_in_constraint_end(ids[c].first);
    if (it == end || to_vec((*it)->point()) != pts[0]) return false;
    for (++it; it != end; ++it) {
      const Vec2 p = to_vec((*it)->point());
      if (j < n && p == pts[(j + 1) % n]) {
        ++j;
        continue;
      }
      if (j >= n || distance_point_segment(p, pts[j], pts[(j + 1) % n]) > tol_m) return false;
    }
    if (j != n) return false;
  }
  return true;
}

// Water triangles of a triangulation, in doubles, canonical (independent of
// storage order and of the kernel).
struct WaterTriangles {
  std::vector<Vec2> vpos;                  // vertex positions in lexicographic order
  std::vector<std::array<int, 3>> tris;    // counter-clockwise vertex ids, sorted
  struct Diagonal {
    double length_m;
    int u, v;    // u -> v is counter-clockwise in triangle ta
    int ta, tb;  // the two water triangles
  };
  std::vector<Diagonal> diagonals;         // edges between two water triangles
  // Per vertex: some triangle (water or not) at it has its opposite edge
  // within the sliver tolerance. Only such vertices can be closer than
  // that to another vertex or to an edge they are not on.
  std::vector<char> near_sliver;
  std::size_t boundary_vertices = 0;
  std::size_t steiner_points = 0;
  bool faithful = true;
};

// Steiner points on a square grid in open water.
struct SteinerGrid {
  double spacing_m = 0.0;  // 0: none
  Vec2 origin_m = Vec2::Zero();
  int nx = 0, ny = 0;
  double keep_off_m = 0.0;  // least distance from every vertex and constrained edge
};

// Grid points in water faces that are at least keep_off from every vertex
// and every constrained edge (a breadth-first search over the faces within
// that distance, which does not cross constrained edges; more than a few
// dozen faces nearby means a busy coast: no point there).
template <class CDT>
std::size_t insert_steiner_points(CDT& cdt, WaterRule rule, const SteinerGrid& g) {
  using Point = typename CDT::Point;
  using Face_handle = typename CDT::Face_handle;
  constexpr int kMaxFaces = 48;
  std::vector<Point> accepted;
  Face_handle hint;
  std::vector<Face_handle> seen;
  auto clear = [&](Face_handle f0, const Vec2& p) {
    seen.clear();
    seen.push_back(f0);
    for (size_t k = 0; k < seen.size(); ++k) {
      if (seen.size() > kMaxFaces) return false;
      Face_handle f = seen[k];
      for (int i = 0; i < 3; ++i) {
        if ((to_vec(f->vertex(i)->point()) - p).norm() < g.keep_off_m) return false;
        const Vec2 a = to_vec(f->vertex(CDT::ccw(i))->point()), b = to_vec(f->vertex(CDT::cw(i))->point());
        if (distance_point_segment(p, a, b) >= g.keep_off_m) continue;
        if (f->is_constrained(i)) return false;
        Face_handle n = f->neighbor(i);
        if (cdt.is_infinite(n)) return false;
        if (std::find(seen.begin(), seen.end(), n) == seen.end()) seen.push_back(n);
      }
    }
    return true;
  };
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int k = 0; k < g.nx; ++k) {
      const int ix = iy % 2 == 0 ? k : g.nx - 1 - k;  // boustrophedon: each locate starts next door
      const Vec2 p = g.origin_m + g.spacing_m * Vec2(ix, iy);
      const Point q(p.x(), p.y());
      Face_handle f = cdt.locate(q, hint);
      hint = f;
      if (cdt.is_infinite(f) || !is_water(f->info(), rule)) continue;
      if (clear(f, p)) accepted.push_back(q);
    }
  }
  hint = Face_handle();
  for (const Point& q : accepted) hint = cdt.insert(q, hint)->face();
  return accepted.size();
}

// Constrained triangulation of the cycles (all points first in spatial
// order, then each cycle as one closed polyline constraint), windings,
// water triangles. faithful = false: the kernel's cut points moved a
// constraint by more than tol (only possible with inexact cut points).
template <class CDT>
WaterTriangles triangulate(const std::vector<std::pair<std::vector<Vec2>, int>>& cycles, WaterRule rule,
                           double tol_m, double sliver_tol_m, const SteinerGrid& grid) {
  using Point = typename CDT::Point;
  using Vertex_handle = typename CDT::Vertex_handle;
  using Face_handle = typename CDT::Face_handle;
  WaterTriangles out;
  CDT cdt;
  std::vector<std::pair<typename CDT::Constraint_id, int>> cycle_ids;
  std::vector<std::vector<Vec2>> inserted;
  {
    std::vector<Point> points;
    for (const auto& [pts, kind] : cycles)
      for (const Vec2& p : pts) points.emplace_back(p.x(), p.y());
    out.boundary_vertices = points.size();
    CGAL::spatial_sort(points.begin(), points.end());
    Face_handle hint;
    for (const Point& p : points) hint = cdt.insert(p, hint)->face();
    for (const auto& [pts, kind] : cycles) {
      std::vector<Point> ring;
      ring.reserve(pts.size());
      for (const Vec2& p : pts) ring.emplace_back(p.x(), p.y());
      const auto id = cdt.insert_constraint(ring.begin(), ring.end(), true);
      if (id == typename CDT::Constraint_id()) continue;
      cycle_ids.emplace_back(id, kind);
      inserted.push_back(pts);
    }
  }
  out.faithful = constraints_faithful(cdt, cycle_ids, inserted, tol_m);
  if (!out.faithful) return out;
  mark_windings(cdt, cycle_ids);
  if (grid.spacing_m > 0.0) {
    out.steiner_points = insert_steiner_points(cdt, rule, grid);
    if (out.steiner_points > 0) mark_windings(cdt, cycle_ids);
  }

  // Vertex ids in lexicographic order of the points.
  std::vector<std::pair<Vec2, Vertex_handle>> vhs;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    vhs.emplace_back(to_vec(v->point()), v);
  std::sort(vhs.begin(), vhs.end(), [](const auto& a, const auto& b) { return lex_less(a.first, b.first); });
  out.vpos.reserve(vhs.size());
  for (auto& [p, v] : vhs) {
    v->info() = static_cast<int>(out.vpos.size());
    out.vpos.push_back(p);
  }
  // Water triangles in canonical order (vertex ids rotated to the
  // smallest, sorted), indexed in that order.
  std::vector<std::pair<std::array<int, 3>, Face_handle>> tris;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!is_water(f->info(), rule)) continue;
    std::array<int, 3> t = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    tris.emplace_back(t, f);
  }
  std::sort(tris.begin(), tris.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  out.tris.reserve(tris.size());
  for (auto& [t, f] : tris) {
    f->info().index = static_cast<int>(out.tris.size());
    out.tris.push_back(t);
  }
  out.near_sliver.assign(out.vpos.size(), 0);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const int w = f->vertex(i)->info();
      if (distance_point_segment(out.vpos[w], out.vpos[f->vertex(CDT::ccw(i))->info()],
                                 out.vpos[f->vertex(CDT::cw(i))->info()]) <= sliver_tol_m)
        out.near_sliver[w] = 1;
    }
  }
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    Face_handle f = e->first;
    const int i = e->second;
    Face_handle n = f->neighbor(i);
    if (f->info().index < 0 || n->info().index < 0) continue;
    const int u = f->vertex(CDT::ccw(i))->info(), v = f->vertex(CDT::cw(i))->info();
    out.diagonals.push_back({(out.vpos[u] - out.vpos[v]).norm(), u, v, f->info().index, n->info().index});
  }
  return out;
}

// Merges convex polygons A and B across their common edge u -> v (counter-
// clockwise in A) when the union is convex (exact orientation test on the
// double coordinates the output will have) and has at most cap vertices.
// The whole boundary chain the two share is removed: with Steiner points
// the triangles around an interior vertex can end up in two polygons that
// share both of its edges, and merging them removes the vertex.
bool try_merge(const std::vector<int>& A, const std::vector<int>& B, int u, int v, std::size_t cap,
               const std::vector<Vec2>& vpos, std::vector<int>* merged) {
  const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
  const int ia = static_cast<int>(std::find(A.begin(), A.end(), u) - A.begin());
  const int ib = static_cast<int>(std::find(B.begin(), B.end(), v) - B.begin());
  if (ia == na || ib == nb || A[(ia + 1) % na] != v || B[(ib + 1) % nb] != u) return false;
  auto at = [](const std::vector<int>& P, int k) {
    const int n = static_cast<int>(P.size());
    return P[((k % n) + n) % n];
  };
  // The shared chain is A[s] .. A[s + len]; B runs it backwards from B[j].
  int s = ia, len = 1, j = ib;
  while (len + 2 < std::min(na, nb) && at(A, s + len + 1) == at(B, j - 1)) ++len, --j;
  while (len + 2 < std::min(na, nb) && at(A, s - 1) == at(B, j + len + 1)) --s, ++len;
  const int merged_size = na + nb - 2 * len;
  if (merged_size < 3 || static_cast<std::size_t>(merged_size) > cap) return false;
  const int first = at(A, s), last = at(A, s + len);
  const int a_prev = at(A, s - 1), a_next = at(A, s + len + 1);
  const int b_prev = at(B, j - 1), b_next = at(B, j + len + 1);
  if (a_prev == b_next || b_prev == a_next) return false;
  auto ipt = [&](int id) { return IPoint(vpos[id].x(), vpos[id].y()); };
  // Convex (or flat) at both ends of the removed chain.
  if (CGAL::orientation(ipt(a_prev), ipt(first), ipt(b_next)) == CGAL::RIGHT_TURN) return false;
  if (CGAL::orientation(ipt(b_prev), ipt(last), ipt(a_next)) == CGAL::RIGHT_TURN) return false;
  merged->clear();
  merged->reserve(merged_size);
  for (int k = 0; k <= na - len; ++k) merged->push_back(at(A, s + len + k));  // last ... first
  for (int k = len + 1; k < nb; ++k) merged->push_back(at(B, j + k));        // after first ... before last
  return true;
}

// Isoperimetric quotient 4 pi area / perimeter^2: 1 for a disc, 0.785 for
// a square, 0.6 for an equilateral triangle, -> 0 for slivers.
double fatness(const std::vector<int>& ids, const std::vector<Vec2>& vpos) {
  double area2 = 0.0, perimeter = 0.0;
  for (size_t k = 0; k < ids.size(); ++k) {
    const Vec2& a = vpos[ids[k]];
    const Vec2& b = vpos[ids[(k + 1) % ids.size()]];
    area2 += cross(a, b);
    perimeter += (b - a).norm();
  }
  return perimeter > 0.0 ? 2.0 * kPi * area2 / (perimeter * perimeter) : 0.0;
}

// Hertel-Mehlhorn: remove diagonals between water triangles whenever the
// union stays convex; whatever the order, at most 4x the optimal number of
// convex pieces (a diagonal that cannot go cannot go later either, as
// polygons only grow). Order longest_first: longest diagonals first, ties
// by vertex ids. Order fattest_first: always the merge whose result has the
// largest isoperimetric quotient (a heap; entries whose polygons changed
// since are re-scored when they come up). Returns CCW vertex id lists.
std::vector<std::vector<int>> merge_convex(const WaterTriangles& wt, std::size_t cap, MergeOrder order) {
  std::vector<std::vector<int>> poly;
  poly.reserve(wt.tris.size());
  for (const auto& t : wt.tris) poly.emplace_back(t.begin(), t.end());
  std::vector<int> parent(poly.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> merged;
  if (order == MergeOrder::longest_first) {
    // Lengths equal to 1e-9 (grid edges differ by rounding) are ties;
    // among them steeper diagonals first, so that Steiner grid squares
    // merge into rows that then stack (random tie order leaves a
    // patchwork of rectangles that cannot merge), then vertex ids.
    struct Key {
      int64_t length;
      double flatness;
      int u, v;
      size_t k;
    };
    std::vector<Key> keys;
    keys.reserve(wt.diagonals.size());
    double longest = 0.0;
    for (const auto& d : wt.diagonals) longest = std::max(longest, d.length_m);
    const double quantum = std::max(longest, 1.0) * tol::kRelativeTie;
    for (size_t k = 0; k < wt.diagonals.size(); ++k) {
      const auto& d = wt.diagonals[k];
      const Vec2 e = wt.vpos[d.v] - wt.vpos[d.u];
      keys.push_back({std::llround(d.length_m / quantum), std::abs(e.y()) > 0.0 ? std::abs(e.x() / e.y()) : 1e300,
                      d.u, d.v, k});
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
      return std::tie(b.length, a.flatness, a.u, a.v) < std::tie(a.length, b.flatness, b.u, b.v);
    });
    std::vector<WaterTriangles::Diagonal> diagonals;
    diagonals.reserve(keys.size());
    for (const Key& key : keys) diagonals.push_back(wt.diagonals[key.k]);
    for (const auto& d : diagonals) {
      const int a = find_root(parent, d.ta), b = find_root(parent, d.tb);
      if (a == b || !try_merge(poly[a], poly[b], d.u, d.v, cap, wt.vpos, &merged)) continue;
      poly[a].swap(merged);
      poly[b].clear();
      parent[b] = a;
    }
  } else {
    struct Item {
      double score;
      int diagonal;
      int version_a, version_b;
      bool operator<(const Item& o) const {  // max-heap: best score, then smallest diagonal index
        return score < o.score || (score == o.score && diagonal > o.diagonal);
      }
    };
    std::vector<int> version(poly.size(), 0);
    std::priority_queue<Item> heap;
    for (size_t k = 0; k < wt.diagonals.size(); ++k) {
      const auto& d = wt.diagonals[k];
      if (try_merge(poly[d.ta], poly[d.tb], d.u, d.v, cap, wt.vpos, &merged))
        heap.push({fatness(merged, wt.vpos), static_cast<int>(k), 0, 0});
    }
    while (!heap.empty()) {
      const Item it = heap.top();
      heap.pop();
      const auto& d = wt.diagonals[it.diagonal];
      const int a = find_root(parent, d.ta), b = find_root(parent, d.tb);
      if (a == b) continue;
      // The diagonal runs u -> v counter-clockwise in the polygon of ta.
      if (!try_merge(poly[a], poly[b], d.u, d.v, cap, wt.vpos, &merged)) continue;
      if (version[a] != it.version_a || version[b] != it.version_b) {
        heap.push({fatness(merged, wt.vpos), it.diagonal, version[a], version[b]});
        continue;
      }
      poly[a].swap(merged);
      poly[b].clear();
      parent[b] = a;
      ++version[a];
    }
  }
  std::vector<std::vector<int>> out;
  for (size_t i = 0; i < poly.size(); ++i)
    if (parent[i] == static_cast<int>(i) && !poly[i].empty()) out.push_back(std::move(poly[i]));
  return out;
}

// The stages of generate_navmesh, in order.

// Stage 1, the config: throws NavMeshGenError on a value out of range.
void check_config(const NavMeshGenConfig& cfg) {
  if (!(cfg.clearance_m >= 0.0) || !std::isfinite(cfg.clearance_m))
    throw NavMeshGenError("navmesh generation: clearance_m must be >= 0, got " + std::to_string(cfg.clearance_m));
  if (cfg.max_polygon_vertices != 0 && cfg.max_polygon_vertices < 3)
    throw NavMeshGenError("navmesh generation: max_polygon_vertices must be 0 or >= 3");
  if (!(cfg.disc_overshoot_ratio > 0.0 && cfg.disc_overshoot_ratio <= 0.5))
    throw NavMeshGenError("navmesh generation: disc_overshoot_ratio must be in (0, 0.5]");
  if (!(cfg.cleanup_ratio > 0.0)) throw NavMeshGenError("navmesh generation: cleanup_ratio must be > 0");
}

// Stage 2, the input rings: guarantees a simple ring (exact predicates)
// of >= 3 finite points with non-zero area, counter-clockwise; throws
// NavMeshGenError naming `what` otherwise.
Polygon checked_ring(const Polygon& p, const std::string& what) {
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
}

// Boundary cycles with their kind, as triangulate() takes them.
using KindedCycles = std::vector<std::pair<std::vector<Vec2>, int>>;

// Stage 4, canonical cycles: cleaned (tolerance tol_m), empty ones
// dropped, each starting at its lexicographically smallest point. Moves
// the points out of `cycles`.
KindedCycles canonical_cycles(Cycles& cycles, double tol_m) {
  KindedCycles sorted;
  for (size_t c = 0; c < cycles.points.size(); ++c) {
    std::vector<Vec2> pts = clean_cycle(std::move(cycles.points[c]), tol_m);
    if (pts.empty()) continue;
    std::rotate(pts.begin(), std::min_element(pts.begin(), pts.end(), lex_less), pts.end());
    sorted.emplace_back(std::move(pts), cycles.kind[c]);
  }
  return sorted;
}

// Stage 5, the Steiner grid spacing [m] (0: none) for the area's bounding
// box [lo, hi]. Auto spacing: none without land (the fans come from land;
// open water stays one polygon), else steiner_clearance_ratio x the
// clearance but at least 1/16 of the area's diagonal: a small clearance (a
// 4 m margin-free beam) must not chop a sea into pieces that rule 9 would
// take for narrow channels (evaluation case 5.1.8 did with a 160 m grid).
// At most kMaxSteinerPoints grid points: a coarser grid on huge areas.
double steiner_spacing_m(const NavMeshGenConfig& cfg, bool no_land, const Vec2& lo, const Vec2& hi) {
  const double r = cfg.clearance_m;
  double spacing_m = cfg.steiner_spacing_m;
  if (spacing_m < 0.0)
    spacing_m = no_land || r <= 0.0 ? 0.0 : std::max(cfg.steiner_clearance_ratio * r, (hi - lo).norm() / 16.0);
  if (spacing_m > 0.0) {
    constexpr double kMaxSteinerPoints = 262144.0;
    spacing_m = std::max(spacing_m, std::sqrt((hi.x() - lo.x()) * (hi.y() - lo.y()) / kMaxSteinerPoints));
  }
  return spacing_m;
}

// Stage 6, with a Steiner grid: cycle edges longer than its spacing are
// cut into equal pieces no longer than it, so that open water next to long
// straight coasts and the area's edge gets the grid's piece size too.
void split_long_edges(KindedCycles& cycles, double spacing_m) {
  for (auto& [pts, kind] : cycles) {
    std::vector<Vec2> split;
    split.reserve(pts.size());
    for (size_t k = 0; k < pts.size(); ++k) {
      const Vec2& a = pts[k];
      const Vec2& b = pts[(k + 1) % pts.size()];
      split.push_back(a);
      const int pieces = static_cast<int>(std::ceil((b - a).norm() / spacing_m - tol::kCeilSlack));
      for (int q = 1; q < pieces; ++q) split.push_back(a + (b - a) * (static_cast<double>(q) / pieces));
    }
    pts.swap(split);
  }
}

// Stage 7, the Steiner grid of that spacing (none at 0), centred in the
// area's bounding box.
SteinerGrid steiner_grid(const NavMeshGenConfig& cfg, double spacing_m, const Vec2& lo, const Vec2& hi) {
  SteinerGrid grid;
  if (spacing_m > 0.0) {
    grid.spacing_m = spacing_m;
    grid.nx = static_cast<int>(std::floor((hi.x() - lo.x()) / grid.spacing_m));
    grid.ny = static_cast<int>(std::floor((hi.y() - lo.y()) / grid.spacing_m));
    grid.origin_m = 0.5 * (lo + hi) - 0.5 * grid.spacing_m * Vec2(grid.nx - 1, grid.ny - 1);
    grid.keep_off_m = cfg.steiner_keep_off_ratio * grid.spacing_m;
  }
  return grid;
}

// Stage 10, canonical output: each polygon starts at its smallest vertex
// id, polygons sorted by their id sequences, ids replaced by points.
std::vector<Polygon> canonical_polygons(std::vector<std::vector<int>> merged, const std::vector<Vec2>& vpos) {
  for (std::vector<int>& ids : merged) std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
  std::sort(merged.begin(), merged.end());
  std::vector<Polygon> out;
  out.reserve(merged.size());
  for (const std::vector<int>& ids : merged) {
    Polygon p;
    p.reserve(ids.size());
    for (int id : ids) p.push_back(vpos[id]);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

Polygon clearance_disc(double r_m, const NavMeshGenConfig& cfg) { return disc_in_index_order(r_m, cfg); }

std::vector<Polygon> generate_navmesh(const Polygon& area_in, const std::vector<Polygon>& land_in,
                                      const NavMeshGenConfig& cfg, NavMeshGenStats* stats) {
  check_config(cfg);
  if (stats) *stats = NavMeshGenStats{};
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

  // Stage 3, the boundary cycles of the water.
  Cycles cycles;
  WaterRule rule;
  if (cfg.exact_booleans) {
    exact_cycles(area, land, r, disc, lo, hi, cycles);
    rule = WaterRule::winding_one;
  } else {
    convolution_cycles(area, land, r, disc, cycles);
    rule = WaterRule::shrunk_area_minus_land;
  }
  KindedCycles sorted = canonical_cycles(cycles, tol_m);
  const double spacing_m = steiner_spacing_m(cfg, land.empty(), lo, hi);
  if (spacing_m > 0.0) split_long_edges(sorted, spacing_m);
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    if (a.second != b.second) return a.second < b.second;
    return std::lexicographical_compare(a.first.begin(), a.first.end(), b.first.begin(), b.first.end(), lex_less);
  });
  if (sorted.empty()) return {};

  // Stage 8, fast triangulation; exact cut points when it moved a
  // constraint.
  const SteinerGrid grid = steiner_grid(cfg, spacing_m, lo, hi);
  // The NavMesh tolerance of any mesh inside the area is at most this.
  const double sliver_tol_m = tol::mesh_tolerance_m((hi - lo).norm());
  WaterTriangles wt = triangulate<FastCDT>(sorted, rule, tol_m, sliver_tol_m, grid);
  const bool exact = !wt.faithful;
  if (exact) wt = triangulate<ExactCDT>(sorted, rule, tol_m, sliver_tol_m, grid);
  double water_area = 0.0;
  for (const auto& t : wt.tris)
    water_area += 0.5 * cross(wt.vpos[t[1]] - wt.vpos[t[0]], wt.vpos[t[2]] - wt.vpos[t[0]]);
  if (stats) {
    stats->boundary_vertices = wt.boundary_vertices;
    stats->triangles = wt.tris.size();
    stats->water_area_m2 = water_area;
    stats->exact_triangulation = exact;
    stats->steiner_points = wt.steiner_points;
  }
  if (wt.tris.empty()) return {};

  // Stage 9, convex merge and repair for validation.
  const size_t cap = cfg.max_polygon_vertices > 0 ? static_cast<size_t>(cfg.max_polygon_vertices) : SIZE_MAX;
  std::vector<std::vector<int>> merged = repair_for_validation(merge_convex(wt, cap, cfg.merge_order), wt.vpos,
                                                               wt.near_sliver, stats ? &stats->dropped_slivers : nullptr);
  std::vector<Polygon> out = canonical_polygons(std::move(merged), wt.vpos);
  if (stats) stats->polygons = out.size();
  return out;
}

}  // namespace helmsman
