// General module "Routengrenzen" (route bounds, thesis ch. 4.2.4.2,
// fig. 4.20): the edges of the route polygons that are not gates repel the
// ship (gates of the route, and every other edge shared with a mesh
// polygon: water on both sides; the thesis: gates of the route), as one
// multi-line per connected stretch of boundary
// (one in the usual case: the outline of the route corridor). Only polygons
// within lookahead_s x current speed (at least min_distance_lengths ship
// lengths) of the ship are used, so long routes stay cheap.
#pragma once

#include "autonomy_process/local_planner/module.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace helmsman {

struct RouteBoundsConfig {
  // [s] [0, 3600]: polygons within lookahead_s x |v| of the ship are used;
  // default = the potential-field combiner's horizon (30 steps of 2 s), so
  // every force the plan probes exists.
  double lookahead_s = 60.0;
  // [ship lengths] [0, 1000]: ... but at least this far (ship stopped).
  double min_distance_lengths = 5.0;
  // Strength c (= range) of the boundary, derived from the ship size:
  // c = strength_beams * beam + strength_lengths * length, i.e. half a beam
  // (where the side touches the edge) plus 1.5 lengths of room to turn away.
  // 20 m x 5 m: 32.5 m; 150 m x 25 m: 237.5 m.
  double strength_beams = 0.5;    // [beams] [0, 100]
  double strength_lengths = 1.5;  // [ship lengths] [0, 100]; beams + lengths > 0

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v(lookahead_s, "route_bounds.lookahead_s", 0.0, 3600.0, "s",
      "route polygons within lookahead x current speed of the ship repel (default = the combiner's horizon)");
    v(min_distance_lengths, "route_bounds.min_distance_lengths", 0.0, 1000.0, "ship lengths",
      "... but at least within this distance");
    v(strength_beams, "route_bounds.strength_beams", 0.0, 100.0, "beams",
      "route bound strength (= range) c = strength_beams * beam + strength_lengths * length");
    v(strength_lengths, "route_bounds.strength_lengths", 0.0, 100.0, "ship lengths",
      "see route_bounds.strength_beams (32.5 m for 20 x 5 m)");
  }
  static RouteBoundsConfig from_params(const std::map<std::string, double>& params);
  double strength_m(double length_m, double beam_m) const {
    return strength_beams * beam_m + strength_lengths * length_m;
  }
};

// Boundary of the route polygons route.polygons[k] for k in `route_indices`
// (indices into route.polygons): every part of their edges not covered by a
// gate of the route, chained into polylines along the polygons' counter-
// clockwise order (water on the left); a closed loop repeats its first
// point at the end. Deterministic order. Empty for an invalid route.
std::vector<std::vector<Vec2>> route_boundary(const NavMesh& mesh, const Route& route,
                                              const std::vector<int>& route_indices);
// All route polygons.
std::vector<std::vector<Vec2>> route_boundary(const NavMesh& mesh, const Route& route);

// Distance [m] from p to a convex polygon, 0 inside or on it.
double distance_to_polygon(const Vec2& p, const Polygon& poly);

class RouteBoundsModule : public Module {
 public:
  explicit RouteBoundsModule(RouteBoundsConfig cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "route_bounds"; }
  // Adds one repulsive multi_line per boundary polyline (origin "route_bounds").
  void process(const WorldView& world, BehaviorData& data) override;
  const RouteBoundsConfig& config() const { return cfg_; }

 private:
  RouteBoundsConfig cfg_;
};

}  // namespace helmsman
