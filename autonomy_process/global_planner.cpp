#include "autonomy_process/global_planner.h"

namespace helmsman {

bool GlobalPlanner::update(const Vec2& own_m, const std::optional<Vec2>& goal_m) {
  const int polygon = mesh_ ? mesh_->locate(own_m) : -1;
  const bool goal_changed = goal_m.has_value() != planned_goal_.has_value() ||
                            (goal_m && (*goal_m - *planned_goal_).norm() > 0.0);
  // alg. 3: replan on a new goal or a new polygon. Outside the mesh (the ship
  // was pushed off it) keep the last route rather than planning every tick.
  if (!goal_changed && (polygon == own_polygon_ || polygon < 0) && own_polygon_ != -2) return false;
  own_polygon_ = polygon;
  planned_goal_ = goal_m;
  if (!goal_m) {
    route_ = Route{};
    route_.start_m = own_m;
    route_.reason = "no goal";
    hold_ = Route{};
    if (polygon >= 0) {
      hold_ = mesh_->plan(own_m, own_m);
      hold_.reason = "holding: no goal";
    }
    return true;
  }
  if (!mesh_ || mesh_->empty()) {
    route_ = Route{};
    route_.start_m = own_m;
    route_.goal_m = *goal_m;
    route_.reason = "no navmesh";
    return true;
  }
  route_ = mesh_->plan(own_m, *goal_m);
  hold_ = Route{};
  if (!route_.valid && polygon >= 0) {
    hold_ = mesh_->plan(own_m, own_m);  // same polygon: valid, that polygon only
    hold_.reason = "holding: " + route_.reason;
  }
  return true;
}

}  // namespace helmsman
