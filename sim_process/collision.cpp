#include "sim_process/collision.h"

#include <algorithm>
#include <numeric>

namespace helmsman {

Aabb bounding_box(const OrientedRect& r) {
  const double radius = 0.5 * std::hypot(r.length_m, r.beam_m);
  const Vec2 half(radius, radius);
  return {r.center_m - half, r.center_m + half};
}

namespace {
Aabb box_of(const Vec2& a, const Vec2& b) { return {a.cwiseMin(b), a.cwiseMax(b)}; }
Aabb merge(const Aabb& x, const Aabb& y) { return {x.min_m.cwiseMin(y.min_m), x.max_m.cwiseMax(y.max_m)}; }
}  // namespace

LandModel::LandModel(double area_length_m, double area_width_m, const std::vector<Polygon>& land)
    : half_length_m_(0.5 * area_length_m), half_width_m_(0.5 * area_width_m) {
  for (const Polygon& poly : land) {
    if (poly.size() < 2) continue;
    const std::size_t poly_index = polygons_.size();
    polygons_.push_back(poly);
    const std::size_t first_chunk = chunks_.size();
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; k += kEdgesPerChunk) {
      Range chunk;
      chunk.first = edges_.size();
      chunk.box = box_of(poly[k], poly[k]);
      for (std::size_t e = k; e < std::min(n, k + kEdgesPerChunk); ++e) {
        const Vec2& a = poly[e];
        const Vec2& b = poly[(e + 1) % n];  // the closing edge too
        edges_.push_back({a, b});
        chunk.box = merge(chunk.box, box_of(a, b));
      }
      chunk.count = edges_.size() - chunk.first;
      chunks_.push_back(chunk);
    }
    // Groups never span two polygons, so a group box stays tight.
    Aabb poly_box = chunks_[first_chunk].box;
    for (std::size_t c = first_chunk; c < chunks_.size(); c += kChunksPerGroup) {
      Range group;
      group.first = c;
      group.count = std::min(kChunksPerGroup, chunks_.size() - c);
      group.box = chunks_[c].box;
      for (std::size_t i = c; i < c + group.count; ++i) group.box = merge(group.box, chunks_[i].box);
      poly_box = merge(poly_box, group.box);
      groups_.push_back(group);
    }
    land_boxes_.push_back({poly_box, poly_index});
  }
}

bool LandModel::edge_hit(const OrientedRect& r, const Vec2* path_from) const {
  Aabb query = bounding_box(r);
  if (path_from) query = merge(query, box_of(*path_from, r.center_m));
  for (const Range& group : groups_) {
    if (!group.box.overlaps(query)) continue;
    for (std::size_t c = group.first; c < group.first + group.count; ++c) {
      const Range& chunk = chunks_[c];
      if (!chunk.box.overlaps(query)) continue;
      for (std::size_t e = chunk.first; e < chunk.first + chunk.count; ++e) {
        const Edge& edge = edges_[e];
        if (!box_of(edge.a_m, edge.b_m).overlaps(query)) continue;
        if (segment_intersects_rect(edge.a_m, edge.b_m, r)) return true;
        if (path_from && segments_intersect(*path_from, r.center_m, edge.a_m, edge.b_m)) return true;
      }
    }
  }
  return false;
}

bool LandModel::hits_land(const OrientedRect& r) const {
  if (edge_hit(r, nullptr)) return true;
  // No edge touches the hull: it is either wholly in water or wholly inside
  // one polygon; the centre decides.
  const Vec2& c = r.center_m;
  for (const LandPolygon& lp : land_boxes_) {
    if (c.x() < lp.box.min_m.x() || c.x() > lp.box.max_m.x() || c.y() < lp.box.min_m.y() ||
        c.y() > lp.box.max_m.y())
      continue;
    if (point_in_polygon(c, polygons_[lp.poly_index])) return true;
  }
  return false;
}

bool LandModel::hits_land_moving(const OrientedRect& r, const Vec2& prev_center_m) const {
  return edge_hit(r, &prev_center_m);
}

bool LandModel::leaves_area(const OrientedRect& r) const {
  if (half_length_m_ <= 0.0 || half_width_m_ <= 0.0) return false;
  for (const Vec2& p : r.corners())
    if (std::abs(p.x()) >= half_length_m_ || std::abs(p.y()) >= half_width_m_) return true;
  return false;
}

std::vector<ShipPair> overlapping_pairs(const std::vector<OrientedRect>& rects) {
  const std::size_t n = rects.size();
  std::vector<Aabb> boxes(n);
  for (std::size_t i = 0; i < n; ++i) boxes[i] = bounding_box(rects[i]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Ties broken by index so the sweep order (and nothing else) is deterministic.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return boxes[a].min_m.x() < boxes[b].min_m.x() || (boxes[a].min_m.x() == boxes[b].min_m.x() && a < b);
  });
  std::vector<ShipPair> pairs;
  for (std::size_t oi = 0; oi < n; ++oi) {
    const std::size_t a = order[oi];
    for (std::size_t oj = oi + 1; oj < n; ++oj) {
      const std::size_t b = order[oj];
      if (boxes[b].min_m.x() > boxes[a].max_m.x()) break;  // sorted: no later box reaches back
      if (!boxes[a].overlaps(boxes[b])) continue;
      if (rects_overlap(rects[a], rects[b])) pairs.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace helmsman
