// One other or own ship as the autonomy sees it in a world_state_t: what the
// task planner and the local planner (world_view.h) share, so that neither
// reaches into the other.
#pragma once

#include "common/geometry.h"
#include "common/scenario.h"

#include <string>

namespace helmsman {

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

}  // namespace helmsman
