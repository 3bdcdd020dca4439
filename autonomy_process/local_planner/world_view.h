// What the local planner knows in one cycle: own ship, the other ships, the
// environment, the static scenario and the route. Built by the autonomy
// process from the bus (scenario_t + world_state_t + its own route).
#pragma once

#include "autonomy_process/ship_snapshot.h"
#include "common/navmesh.h"
#include "common/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace helmsman {

class ChannelSectionCache;

// Read-only inputs of one planning cycle.
struct WorldView {
  double t_s = 0.0;                    // sim time
  const Scenario* scenario = nullptr;  // static world (from scenario_t)
  const VesselClass* own_class = nullptr;
  const NavMesh* navmesh = nullptr;    // own class's navmesh
  ShipSnapshot own;
  std::vector<ShipSnapshot> others;
  Environment environment;
  const Route* route = nullptr;        // may be invalid (no goal, unreachable)
  std::optional<Vec2> goal_m;          // current goal of the task planner
  bool stop_at_goal = true;            // false: pass through (waypoint), true: stop on it
  // Memo of the route's channel sections across cycles (owned by the local
  // planner; null: computed afresh). Changes no result, only the cost.
  ChannelSectionCache* channel_cache = nullptr;
};

}  // namespace helmsman
