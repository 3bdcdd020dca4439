// Route bounds (thesis ch. 4.2.4.2).
//
// Why it is built the way it is:
// - Gates may cover only part of an edge (a neighbour can share a piece of a
//   longer edge), so each edge keeps whatever the route's gates leave of it
//   instead of being dropped or kept whole.
// - Edges shared with polygons outside the route stay bounds: the thesis
//   forbids leaving the route (it may end at a coast), and the combiner's
//   validity check uses the same polygons.
// - The pieces are chained into polylines so that the multi-line's minimum-
//   distance rule (potential.cpp) sees one outline and a corner of the
//   corridor pushes once, not twice.
#include "autonomy_process/local_planner/modules/route_bounds.h"

#include "autonomy_process/planner_params.h"
#include "common/mesh_tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman {

RouteBoundsConfig RouteBoundsConfig::from_params(const std::map<std::string, double>& params) {
  return read_params<RouteBoundsConfig>(params);
}

double distance_to_polygon(const Vec2& p, const Polygon& poly) {
  if (poly.empty()) return std::numeric_limits<double>::infinity();
  if (point_in_polygon(p, poly)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, distance_point_segment(p, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

namespace {

struct Piece {
  Vec2 a, b;
};

// Parts of edge [p, q] not covered by any of the gates (collinear overlap).
void subtract_gates(const Vec2& p, const Vec2& q, const std::vector<const Gate*>& gates, double tol,
                    std::vector<Piece>& out) {
  const Vec2 pq = q - p;
  const double len = pq.norm();
  if (len <= tol) return;
  const Vec2 u = pq / len;
  std::vector<std::pair<double, double>> covered;  // [s0, s1] in metres along the edge
  for (const Gate* g : gates) {
    if (std::abs(cross(u, g->a_m - p)) > tol || std::abs(cross(u, g->b_m - p)) > tol) continue;
    double s0 = (g->a_m - p).dot(u), s1 = (g->b_m - p).dot(u);
    if (s0 > s1) std::swap(s0, s1);
    s0 = std::max(s0, 0.0);
    s1 = std::min(s1, len);
    if (s1 - s0 > tol) covered.emplace_back(s0, s1);
  }
  std::sort(covered.begin(), covered.end());
  double s = 0.0;
  for (const auto& [c0, c1] : covered) {
    if (c0 - s > tol) out.push_back({p + u * s, p + u * c0});
    s = std::max(s, c1);
  }
  if (len - s > tol) out.push_back({p + u * s, q});
}

}  // namespace

std::vector<std::vector<Vec2>> route_boundary(const NavMesh& mesh, const Route& route,
                                              const std::vector<int>& route_indices) {
  std::vector<std::vector<Vec2>> chains;
  if (!route.valid) return chains;
  const double tol = tol::snap_slack_m(mesh.tolerance_m());
  const int n = static_cast<int>(route.polygons.size());
  std::vector<Piece> pieces;
  for (int k : route_indices) {
    if (k < 0 || k >= n) continue;
    const int poly_index = route.polygons[k];
    if (poly_index < 0 || poly_index >= static_cast<int>(mesh.polygons().size())) continue;
    const Polygon& poly = mesh.polygons()[poly_index];
    // Every edge shared with another mesh polygon is water on both sides,
    // not only the route's own gates: a wall on an edge to a polygon off
    // the route would push the ship each time the route is planned afresh
    // from the polygon it has just entered (the edge behind it is then no
    // gate of the new route; measured in case 5.1.13). The combiner keeps
    // the plan inside the route polygons anyway.
    std::vector<const Gate*> gates;
    if (k > 0 && k - 1 < static_cast<int>(route.gates.size())) gates.push_back(&route.gates[k - 1]);
    if (k < static_cast<int>(route.gates.size())) gates.push_back(&route.gates[k]);
    for (int g : mesh.gates_of(poly_index))
      if (g >= 0 && g < static_cast<int>(mesh.gates().size())) gates.push_back(&mesh.gates()[g]);
    for (size_t i = 0; i < poly.size(); ++i) subtract_gates(poly[i], poly[(i + 1) % poly.size()], gates, tol, pieces);
  }

  // Chain head-to-tail; first unused piece starts a chain, deterministic scan.
  std::vector<bool> used(pieces.size(), false);
  auto near = [tol](const Vec2& x, const Vec2& y) { return (x - y).norm() <= tol; };
  for (size_t start = 0; start < pieces.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<Vec2> chain = {pieces[start].a, pieces[start].b};
    for (bool grown = true; grown;) {
      grown = false;
      for (size_t j = 0; j < pieces.size(); ++j) {
        if (used[j]) continue;
        if (near(pieces[j].a, chain.back())) {
          chain.push_back(pieces[j].b);
        } else if (near(pieces[j].b, chain.front())) {
          chain.insert(chain.begin(), pieces[j].a);
        } else {
          continue;
        }
        used[j] = true;
        grown = true;
      }
    }
    if (chain.size() > 2 && near(chain.front(), chain.back())) chain.back() = chain.front();
    chains.push_back(std::move(chain));
  }
  return chains;
}

std::vector<std::vector<Vec2>> route_boundary(const NavMesh& mesh, const Route& route) {
  std::vector<int> all(route.polygons.size());
  for (size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  return route_boundary(mesh, route, all);
}

void RouteBoundsModule::process(const WorldView& world, BehaviorData& data) {
  if (!world.navmesh || !world.route || !world.route->valid) return;
  const double length = world.own.length_m > 0.0 ? world.own.length_m
                        : world.own_class    ? world.own_class->length_m
                                             : 0.0;
  const double beam = world.own.beam_m > 0.0 ? world.own.beam_m : world.own_class ? world.own_class->beam_m : 0.0;
  const double strength = cfg_.strength_m(length, beam);
  if (!(strength > 0.0)) return;
  const double reach = cfg_.lookahead_s * std::abs(world.own.speed_mps) + cfg_.min_distance_lengths * length;
  std::vector<int> used;
  const auto& polys = world.navmesh->polygons();
  for (size_t k = 0; k < world.route->polygons.size(); ++k) {
    const int p = world.route->polygons[k];
    if (p < 0 || p >= static_cast<int>(polys.size())) continue;
    if (distance_to_polygon(world.own.position_m, polys[p]) <= reach) used.push_back(static_cast<int>(k));
  }
  for (auto& chain : route_boundary(*world.navmesh, *world.route, used)) {
    PotentialSource s;
    s.kind = SourceKind::multi_line;
    s.origin = tag();
    s.strength_m = strength;
    s.points_m = std::move(chain);
    data.add(std::move(s));
  }
}

}  // namespace helmsman
