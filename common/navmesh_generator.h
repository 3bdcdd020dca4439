// Navigation mesh generation from coastlines with CGAL, so that a scenario
// or an imported real coast needs no hand-drawn mesh and each vessel class
// gets a mesh of its own clearance (the thesis draws meshes by hand and names
// automatic, ship-specific generation as future work in ch. 4.1.1.4, 4.3 and 6).
//
// Water = area shrunk by the clearance minus the land grown by the
// clearance (Minkowski sums with a disc polygon); it is triangulated
// (constrained Delaunay, exact predicates) and the triangles are merged into
// convex polygons (Hertel-Mehlhorn). The result passes NavMesh validation:
// convex counter-clockwise polygons that share bit-identical vertices along
// their gates, no T-junctions, no overlaps. Deterministic.
//
// Implemented in common/cgal_navmesh_generate.cpp (library
// helmsman_navmesh_gen); only that translation unit includes CGAL.
#pragma once

#include "common/geometry.h"
#include "common/scenario.h"

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace helmsman {

struct NavMeshGenError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Order in which the Hertel-Mehlhorn merge removes diagonals.
enum class MergeOrder { longest_first, fattest_first };

struct NavMeshGenConfig {
  // [m] >= 0: every point of the mesh keeps at least this distance from land
  // and from the edge of the area. Per vessel class: clearance_for() below.
  double clearance_m = 0.0;
  // [-] 0 (no cap) or >= 3: largest vertex count of a merged polygon.
  int max_polygon_vertices = 0;
  // [-] in (0, 0.5]: the disc the land is grown by is a regular polygon
  // circumscribing the clearance circle (so the clearance always holds); its
  // corners overshoot the clearance by at most this fraction. 0.1 -> 8
  // corners (8.2 %: 2.8 m at a coaster's 34 m), 0.02 -> 16 corners.
  // Every disc corner a coast corner turns through is a reflex corner of
  // the water and needs its own cut: 16 corners give twice the thin fans
  // (and polygons) at convex coast corners for 6 % less overshoot. Default
  // 0.02 (16 corners): with 8, the rounder corners of channel mouths gave
  // evaluation case 5.1.4 a weave at the mouth (3 turn reversals, 2 allowed).
  double disc_overshoot_ratio = 0.02;
  // [-] > 0, relative to the diagonal of the area: after the exact boolean
  // operations are rounded to double, boundary vertices closer than this to
  // their predecessor or to the line through their neighbours are dropped
  // (rounding noise that would make sliver triangles). 1e-8 of a 10 km sea
  // is 0.1 mm; it must stay above NavMesh::kRelativeTolerance.
  double cleanup_ratio = 1e-8;
  // false (default): unions and the clip by winding numbers of the
  // convolution cycles inside the triangulation (~1 us per coastline
  // vertex). true: exact CGAL Minkowski sums and boolean operations before
  // triangulating (the reference; ~25 us per coastline vertex). Both give
  // the same water up to double rounding.
  bool exact_booleans = false;
  // [m] Steiner points on a square grid of this spacing in open water, and
  // cycle edges cut to at most this length: < 0 derives it from the
  // clearance (steiner_clearance_ratio x clearance_m, at least 1/16 of the
  // area's diagonal; none when the clearance is 0 or there is no land),
  // 0 (default): none, > 0: this spacing.
  // Default none: without Steiner points every vertex lies on the shore, so
  // every gate spans the water from shore to shore, which rule 9's test of
  // a narrow channel (the thesis' gate widths) and rule 8's "stay in the
  // route" rely on. With the grid, open water is cut into pieces a few
  // hundred metres wide that rule 9 took for channels (evaluation 5.1.5,
  // 5.1.6, 5.1.13 snaked); rule09.measure_water = 1 fixes that but leaves
  // 5.1.4 weaving at the channel mouth (measured, see README). The price of
  // no grid: thin fans from far coast vertices (median polygon width on the
  // default map 14 m instead of > 300 m).
  double steiner_spacing_m = 0.0;
  // [-] > 0: grid spacing / clearance for steiner_spacing_m < 0.
  // 40: 1.4 km for a coaster's 34 m. Rule 9 takes a route polygon for a
  // narrow channel when both its gates are narrower than 15 ship lengths and
  // it is narrower than 20 (SPEC section 3): open-water pieces must be a
  // few km for large ships, so the grid is coarse; it only keeps fans from
  // far vertices from reaching across the whole sea.
  double steiner_clearance_ratio = 40.0;
  // [-] (0, 1): a grid point is used only when it is at least this fraction
  // of the spacing away from every vertex and constrained edge.
  double steiner_keep_off_ratio = 0.35;
  MergeOrder merge_order = MergeOrder::longest_first;
};

// What generate_navmesh did (optional output; for tools and benchmarks).
struct NavMeshGenStats {
  std::size_t boundary_vertices = 0;  // vertices of the water boundary
  std::size_t triangles = 0;          // water triangles before merging
  std::size_t polygons = 0;           // convex polygons after merging
  double water_area_m2 = 0.0;         // area of the water triangles
  // true: the fast triangulation (cut points of crossing cycles rounded to
  // double) moved a cycle by more than the cleanup tolerance, so the water
  // was triangulated again with exact cut points (slower, same result).
  bool exact_triangulation = false;
  std::size_t steiner_points = 0;     // grid points inserted in open water
  std::size_t dropped_slivers = 0;    // water polygons thinner than the NavMesh tolerance, dropped
};

// Clearance of a vessel class: half its beam plus its margin, so a large
// ship gets a narrower mesh than a small one and no route takes a hull
// closer to land than its margin.
inline double clearance_for(const VesselClass& c) { return 0.5 * c.beam_m + c.clearance_margin_m; }

// The disc polygon the land is grown by: counter-clockwise, centred on the
// origin, circumscribing the circle of radius r (its edges touch the
// circle), symmetric to both axes and both diagonals; the corner count m is
// a multiple of 8 chosen from cfg.disc_overshoot_ratio; corner k lies at
// angle (k + 1/2) 2 pi / m.
Polygon clearance_disc(double r_m, const NavMeshGenConfig& cfg);

// Convex polygons covering the water of `area` (a simple polygon, any
// orientation) minus `land` (simple polygons, any orientation, may overlap
// each other and the area's edge), both grown/shrunk by cfg.clearance_m.
// Deterministic. An empty result means no water is left. Throws
// NavMeshGenError on invalid input (area with < 3 points, negative
// clearance, bad config).
std::vector<Polygon> generate_navmesh(const Polygon& area, const std::vector<Polygon>& land,
                                      const NavMeshGenConfig& cfg, NavMeshGenStats* stats = nullptr);

}  // namespace helmsman
