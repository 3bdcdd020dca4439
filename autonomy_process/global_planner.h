// Global planner (SPEC section 2, thesis ch. 4.1.1.4, alg. 3): keeps the route
// from the ship's polygon to the goal. Replans when the goal changes or the
// ship has moved into another polygon than at the last plan. An unreachable
// goal yields an invalid route with the reason; the local planner then holds
// the ship inside its polygon (and still avoids others there).
#pragma once

#include "common/navmesh.h"

#include <optional>

namespace helmsman {

class GlobalPlanner {
 public:
  explicit GlobalPlanner(const NavMesh* mesh) : mesh_(mesh) {}

  // Returns true when the route changed (and should be published).
  bool update(const Vec2& own_m, const std::optional<Vec2>& goal_m);
  const Route& route() const { return route_; }
  // What the local planner plans on: the route, or, when it is invalid (no
  // goal reachable), a one-polygon "hold" route in the ship's polygon whose
  // goal is the point where the ship was when the route failed: the ship
  // stops there and still avoids others inside that polygon (the thesis had
  // no behaviour without a route). Null when the ship is outside the mesh.
  const Route* planning_route() const { return route_.valid ? &route_ : (hold_.valid ? &hold_ : nullptr); }
  bool holding() const { return !route_.valid && hold_.valid; }
  // Polygon of the ship at the last update (-1: outside the mesh).
  int own_polygon() const { return own_polygon_; }

 private:
  const NavMesh* mesh_;
  Route route_;
  Route hold_;
  std::optional<Vec2> planned_goal_;
  int own_polygon_ = -2;  // -2: never planned
};

}  // namespace helmsman
