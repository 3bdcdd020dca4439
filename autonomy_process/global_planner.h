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
  // Polygon of the ship at the last update (-1: outside the mesh).
  int own_polygon() const { return own_polygon_; }

 private:
  const NavMesh* mesh_;
  Route route_;
  std::optional<Vec2> planned_goal_;
  int own_polygon_ = -2;  // -2: never planned
};

}  // namespace helmsman
