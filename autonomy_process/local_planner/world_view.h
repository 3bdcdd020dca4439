// What the local planner knows in one cycle: own ship, the other ships, the
// environment, the static scenario and the route. Built by the autonomy
// process from the bus (scenario_t + world_state_t + its own route).
#pragma once

#include "common/navmesh.h"
#include "common/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace helmsman {

class ChannelSectionCache;

// One ship as seen in a world_state_t.
struct ShipSnapshot {
  std::string name;
  VesselType type = VesselType::power_driven;
  double length_m = 0.0;
  double beam_m = 0.0;
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;         // along the heading
  double turn_rate_radps = 0.0;   // positive = to port
  ControlMode control = ControlMode::course_keeping;
  bool collided = false;

  Vec2 velocity_mps() const { return heading_vector(heading_rad) * speed_mps; }
};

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
