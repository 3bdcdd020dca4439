// Navigation mesh generation with CGAL 5.5 (issue 5; navmesh_generator.h).
//
// Pipeline and why each stage is the way it is:
//  1. Grow every island on its own by the clearance: Minkowski sum with a
//     convex disc polygon (reduced convolution, exact kernel). The disc
//     circumscribes the circle, so the grown land contains every point
//     closer than the clearance: the clearance always holds, at the cost of
//     an overshoot of at most disc_overshoot_ratio at the disc's corners.
//     Growing islands one by one keeps each convolution small; growing the
//     union at once would convolve one huge boundary.
//  2. Union of the grown islands (aggregated join of a Polygon_set_2: one
//     sweep instead of n pairwise unions), and the area shrunk by the
//     clearance (Minkowski sum of a frame around the area whose hole is the
//     area: the frame grows into the area, its hole is the shrunk area; this
//     works for non-convex areas as well). Water = shrunk area \ land.
//  3. The exact water boundary is cleaned (exactly collinear vertices
//     dropped, then rounding noise in double) and rounded to double once.
//     From here on every stage uses the same double points, so neighbouring
//     output polygons share bit-identical vertices.
//  4. Constrained Delaunay triangulation (exact predicates, inexact
//     constructions: the constraints do not cross, so nothing is
//     constructed), faces marked as water by nesting level (odd levels are
//     water: crossing the area boundary enters water, crossing a coastline
//     enters land, and so on).
//  5. Hertel-Mehlhorn: remove diagonals between water triangles whenever
//     the union stays convex, longest diagonals first so that open water
//     becomes few large polygons; at most 4x the optimal number of convex
//     pieces. Every output vertex is a triangulation vertex and every output
//     edge a triangulation edge, so there are no T-junctions.
#include "common/navmesh_generator.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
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

struct FaceInfo {
  int nesting_level = -1;
  int index = -1;  // water triangle index, -1 for land/outside
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, IK>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, IK>;
using Fb = CGAL::Constrained_triangulation_face_base_2<IK, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<IK, Tds, CGAL::Exact_predicates_tag>;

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
std::vector<EPoint> drop_exact_collinear(const EPolygon& ring) {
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
  return pts;
}

// Rounds to double and drops vertices closer than tol to the previous kept
// vertex or to the line through their neighbours (rounding noise; a spike
// folding back is dropped too). Fewer than 3 points left: the ring vanishes.
std::vector<Vec2> round_and_clean(const std::vector<EPoint>& exact, double tol_m) {
  std::vector<Vec2> pts;
  pts.reserve(exact.size());
  for (const EPoint& p : exact) pts.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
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
      const bool near_prev = (p - prev).norm() <= tol_m;
      const Vec2 chord = next - prev;
      const double len = chord.norm();
      const bool near_line =
          len > 0.0 && std::abs(cross(chord, p - prev)) / len <= tol_m && (p - prev).dot(next - p) >= 0.0;
      const bool spike = len <= tol_m;  // next comes back to prev
      if (near_prev || near_line || spike) {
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

// BFS over faces without crossing constraints (CGAL's polygon
// triangulation example, "mark_domains").
void mark_domain(CDT& cdt, CDT::Face_handle start, int level, std::vector<CDT::Edge>& border) {
  if (start->info().nesting_level != -1) return;
  std::vector<CDT::Face_handle> queue{start};
  while (!queue.empty()) {
    CDT::Face_handle f = queue.back();
    queue.pop_back();
    if (f->info().nesting_level != -1) continue;
    f->info().nesting_level = level;
    for (int i = 0; i < 3; ++i) {
      CDT::Face_handle n = f->neighbor(i);
      if (n->info().nesting_level != -1) continue;
      if (cdt.is_constrained(CDT::Edge(f, i))) border.emplace_back(f, i);
      else queue.push_back(n);
    }
  }
}

void mark_domains(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting_level = -1;
  std::vector<CDT::Edge> border;
  mark_domain(cdt, cdt.infinite_face(), 0, border);
  for (size_t k = 0; k < border.size(); ++k) {  // border grows while we walk it
    const CDT::Edge e = border[k];
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting_level == -1) mark_domain(cdt, n, e.first->info().nesting_level + 1, border);
  }
}

bool lex_less(const Vec2& a, const Vec2& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

Polygon clearance_disc(double r_m, const NavMeshGenConfig& cfg) {
  const int m = disc_corners(cfg);
  const double R = r_m / std::cos(kPi / m);
  // First octant, then mirrored exactly, so that axis-parallel and diagonal
  // coastline edges meet exactly parallel disc edges (exactly collinear
  // convolution edges instead of rounding slivers).
  std::vector<Vec2> oct;
  for (int k = 0; k < m / 8; ++k) {
    const double a = (k + 0.5) * 2.0 * kPi / m;
    oct.emplace_back(R * std::cos(a), R * std::sin(a));
  }
  std::vector<Vec2> pts;
  for (const Vec2& p : oct) {
    const double c = p.x(), s = p.y();
    for (const Vec2& q : {Vec2(c, s), Vec2(s, c), Vec2(-s, c), Vec2(-c, s), Vec2(-c, -s), Vec2(-s, -c),
                          Vec2(s, -c), Vec2(c, -s)})
      pts.push_back(q);
  }
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return std::atan2(a.y(), a.x()) < std::atan2(b.y(), b.x());
  });
  return pts;
}

std::vector<Polygon> generate_navmesh(const Polygon& area_in, const std::vector<Polygon>& land_in,
                                      const NavMeshGenConfig& cfg, NavMeshGenStats* stats) {
  if (!(cfg.clearance_m >= 0.0) || !std::isfinite(cfg.clearance_m))
    throw NavMeshGenError("navmesh generation: clearance_m must be >= 0, got " + std::to_string(cfg.clearance_m));
  if (cfg.max_polygon_vertices != 0 && cfg.max_polygon_vertices < 3)
    throw NavMeshGenError("navmesh generation: max_polygon_vertices must be 0 or >= 3");
  if (!(cfg.disc_overshoot_ratio > 0.0 && cfg.disc_overshoot_ratio <= 0.5))
    throw NavMeshGenError("navmesh generation: disc_overshoot_ratio must be in (0, 0.5]");
  if (!(cfg.cleanup_ratio > 0.0))
    throw NavMeshGenError("navmesh generation: cleanup_ratio must be > 0");
  if (stats) *stats = NavMeshGenStats{};

  auto check_ring = [](const Polygon& p, const std::string& what) {
    if (p.size() < 3) throw NavMeshGenError("navmesh generation: " + what + " has fewer than 3 points");
    for (const Vec2& v : p)
      if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
        throw NavMeshGenError("navmesh generation: " + what + " has a non-finite coordinate");
    EPolygon e = to_exact(p);
    if (!e.is_simple()) throw NavMeshGenError("navmesh generation: " + what + " is not simple");
    if (e.orientation() == CGAL::COLLINEAR) throw NavMeshGenError("navmesh generation: " + what + " has zero area");
    if (e.orientation() == CGAL::CLOCKWISE) e.reverse_orientation();
    return e;
  };
  const EPolygon area = check_ring(area_in, "the area");
  std::vector<EPolygon> land;
  land.reserve(land_in.size());
  for (size_t i = 0; i < land_in.size(); ++i) land.push_back(check_ring(land_in[i], "land polygon " + std::to_string(i)));

  double x_lo = area_in[0].x(), x_hi = x_lo, y_lo = area_in[0].y(), y_hi = y_lo;
  for (const Vec2& v : area_in) {
    x_lo = std::min(x_lo, v.x()), x_hi = std::max(x_hi, v.x());
    y_lo = std::min(y_lo, v.y()), y_hi = std::max(y_hi, v.y());
  }
  const double diag_m = std::hypot(x_hi - x_lo, y_hi - y_lo);
  const double tol_m = cfg.cleanup_ratio * std::max(diag_m, 1.0);
  const double r = cfg.clearance_m;

  // 1.-2. Exact water region.
  EPolygonSet water;
  EPolygonSet land_set;
  if (r > 0.0) {
    const Polygon disc_d = clearance_disc(r, cfg);
    const EPolygon disc = to_exact(disc_d);
    std::vector<EPwh> grown;
    grown.reserve(land.size());
    for (const EPolygon& island : land) grown.push_back(CGAL::minkowski_sum_by_reduced_convolution_2(island, disc));
    if (!grown.empty()) land_set.join(grown.begin(), grown.end());

    const double pad = 4.0 * r * 1.1 + 1.0;
    EPolygon outer;
    outer.push_back(EPoint(x_lo - pad, y_lo - pad));
    outer.push_back(EPoint(x_hi + pad, y_lo - pad));
    outer.push_back(EPoint(x_hi + pad, y_hi + pad));
    outer.push_back(EPoint(x_lo - pad, y_hi + pad));
    EPolygon hole = area;
    hole.reverse_orientation();
    const EPwh frame(outer, &hole, &hole + 1);
    const EPwh frame_grown = CGAL::minkowski_sum_by_reduced_convolution_2(frame, disc);
    std::vector<EPwh> pieces;
    for (auto h = frame_grown.holes_begin(); h != frame_grown.holes_end(); ++h) {
      EPolygon piece = *h;
      if (piece.orientation() == CGAL::CLOCKWISE) piece.reverse_orientation();
      pieces.emplace_back(piece);
    }
    if (!pieces.empty()) water.join(pieces.begin(), pieces.end());
  } else {
    if (!land.empty()) land_set.join(land.begin(), land.end());
    water.insert(area);
  }
  water.difference(land_set);
  std::vector<EPwh> water_pwh;
  water.polygons_with_holes(std::back_inserter(water_pwh));

  // 3. Rings in double. The boolean operations report rings in an order
  //    (and from a start vertex) that depends on memory addresses, so the
  //    rings are put in a canonical order: each starts at its
  //    lexicographically smallest point, rings sorted lexicographically.
  std::vector<std::vector<Vec2>> rings;
  EK::FT water_area(0);
  auto keep_ring = [&](const EPolygon& ring) {
    std::vector<Vec2> pts = round_and_clean(drop_exact_collinear(ring), tol_m);
    if (pts.empty()) return false;
    std::rotate(pts.begin(), std::min_element(pts.begin(), pts.end(), lex_less), pts.end());
    rings.push_back(std::move(pts));
    return true;
  };
  for (const EPwh& pwh : water_pwh) {
    if (!keep_ring(pwh.outer_boundary())) continue;
    water_area += pwh.outer_boundary().area();
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) {
      water_area += h->area();  // negative: holes are clockwise
      keep_ring(*h);
    }
  }
  std::sort(rings.begin(), rings.end(), [](const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), lex_less);
  });
  if (stats) stats->water_area_m2 = CGAL::to_double(water_area);
  if (rings.empty()) return {};

  // 4. Constrained Delaunay triangulation of all rings; vertices inserted in
  //    spatial order (fast), constraints by vertex handle.
  std::vector<IPoint> points;
  std::vector<std::pair<size_t, size_t>> segments;
  for (const auto& ring : rings) {
    const size_t base = points.size();
    for (const Vec2& p : ring) points.emplace_back(p.x(), p.y());
    for (size_t i = 0; i < ring.size(); ++i) segments.emplace_back(base + i, base + (i + 1) % ring.size());
  }
  if (stats) stats->boundary_vertices = points.size();
  CDT cdt;
  {
    std::vector<size_t> order(points.size());
    std::iota(order.begin(), order.end(), size_t{0});
    CGAL::spatial_sort(order.begin(), order.end(),
                       CGAL::Spatial_sort_traits_adapter_2<IK, CGAL::Pointer_property_map<IPoint>::const_type>(
                           CGAL::make_property_map(static_cast<const std::vector<IPoint>&>(points))));
    std::vector<CDT::Vertex_handle> handles(points.size());
    CDT::Face_handle hint;
    for (size_t i : order) {
      handles[i] = cdt.insert(points[i], hint);
      hint = handles[i]->face();
    }
    for (const auto& [a, b] : segments) {
      if (handles[a] != handles[b]) cdt.insert_constraint(handles[a], handles[b]);
    }
  }
  mark_domains(cdt);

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
  std::vector<std::vector<int>> poly;  // per water triangle, CCW vertex ids
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting_level % 2 != 1) continue;
    f->info().index = static_cast<int>(poly.size());
    poly.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  if (stats) stats->triangles = poly.size();

  // 5. Hertel-Mehlhorn merge over the diagonals (unconstrained edges
  //    between two water triangles), longest first; ties by vertex ids.
  struct Diagonal {
    double length_m;
    int u, v;      // u -> v is counter-clockwise in face fa
    int fa, fb;
  };
  std::vector<Diagonal> diagonals;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    CDT::Face_handle f = e->first;
    const int i = e->second;
    CDT::Face_handle n = f->neighbor(i);
    if (f->info().index < 0 || n->info().index < 0 || cdt.is_constrained(*e)) continue;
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
    const int a = find_root(parent, d.fa), b = find_root(parent, d.fb);
    if (a == b) continue;
    std::vector<int>& A = poly[a];
    std::vector<int>& B = poly[b];
    if (A.size() + B.size() - 2 > cap) continue;
    const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
    const int ia = static_cast<int>(std::find(A.begin(), A.end(), d.u) - A.begin());
    const int ib = static_cast<int>(std::find(B.begin(), B.end(), d.v) - B.begin());
    if (ia == na || ib == nb || A[(ia + 1) % na] != d.v || B[(ib + 1) % nb] != d.u) continue;  // not adjacent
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
