// Collision detection of the simulator (SPEC section 1, thesis ch. 2.2.4):
// ships are oriented rectangles (length x beam, centred on the pose); two
// ships collide when their rectangles overlap, a ship hits land when a
// coastline segment intersects its rectangle. Leaving the water area counts
// as hitting land. Touching counts as a collision.
#pragma once

#include "common/geometry.h"

#include <cstddef>
#include <vector>

namespace helmsman {

// Axis-aligned box [min, max] for the cheap pre-checks.
struct Aabb {
  Vec2 min_m = Vec2::Zero();
  Vec2 max_m = Vec2::Zero();
  bool overlaps(const Aabb& o) const {
    return min_m.x() <= o.max_m.x() && o.min_m.x() <= max_m.x() && min_m.y() <= o.max_m.y() &&
           o.min_m.y() <= max_m.y();
  }
};

// Box around the rectangle's bounding circle (radius = half its diagonal):
// independent of the heading, so it is never smaller than the exact hull.
Aabb bounding_box(const OrientedRect& r);

// Static land and area border, prepared once for fast queries. Each land
// polygon is split into chunks of consecutive edges, and chunks into groups,
// each with its bounding box: a coastline is spatially coherent, so one box
// test discards a whole group or chunk, and a query costs about
// O(edges / (edges per group) + edges near the ship).
class LandModel {
 public:
  static constexpr std::size_t kEdgesPerChunk = 16;   // [edges] >= 1
  static constexpr std::size_t kChunksPerGroup = 16;  // [chunks] >= 1

  LandModel() = default;
  // area_length_m x area_width_m: water area centred on the origin (> 0; a
  // non-positive extent disables the border test). land: closed polygons.
  LandModel(double area_length_m, double area_width_m, const std::vector<Polygon>& land);

  // True when the rectangle touches or crosses a land edge, or its centre
  // lies inside a land polygon (a hull wholly on land, e.g. placed there).
  // The interior test costs O(edges of the polygon): for initial placement.
  bool hits_land(const OrientedRect& r) const;
  // For a ship that moved since the last check (its centre was at
  // prev_center_m): true when the rectangle touches or crosses a land edge or
  // the centre's path crossed one (a small fast ship cannot tunnel through a
  // thin spit between ticks). No interior test: a hull that was in water
  // cannot get inside land without meeting the coast.
  bool hits_land_moving(const OrientedRect& r, const Vec2& prev_center_m) const;
  // True when a corner of the rectangle lies outside the water area (on the
  // border counts as outside: the hull touches the border).
  bool leaves_area(const OrientedRect& r) const;

  std::size_t num_edges() const { return edges_.size(); }

 private:
  struct Edge {
    Vec2 a_m, b_m;
  };
  struct Range {
    Aabb box;
    std::size_t first = 0, count = 0;  // chunks: into edges_; groups: into chunks_
  };
  struct LandPolygon {
    Aabb box;
    std::size_t poly_index = 0;  // into polygons_
  };
  bool edge_hit(const OrientedRect& r, const Vec2* path_from) const;

  double half_length_m_ = 0.0, half_width_m_ = 0.0;
  std::vector<Polygon> polygons_;
  std::vector<LandPolygon> land_boxes_;
  std::vector<Edge> edges_;
  std::vector<Range> chunks_;
  std::vector<Range> groups_;
};

// A ship-ship contact: indices into the rectangle list, i < j.
struct ShipPair {
  std::size_t i = 0, j = 0;
  bool operator==(const ShipPair& o) const { return i == o.i && j == o.j; }
  bool operator<(const ShipPair& o) const { return i < o.i || (i == o.i && j < o.j); }
};

// All pairs of overlapping rectangles, sorted (i, j) ascending. Sort-and-sweep
// over the bounding boxes along x, exact test by rects_overlap (separating axes).
std::vector<ShipPair> overlapping_pairs(const std::vector<OrientedRect>& rects);

}  // namespace helmsman
