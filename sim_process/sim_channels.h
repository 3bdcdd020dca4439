// The LCM channels the simulator reads and writes (see simulator.h): names
// from the shared table common/channels.h.
#pragma once

#include "common/channels.h"

namespace helmsman::sim_channels {

using channels::kCommandPrefix;    // in: command_t on COMMAND_<ship>
using channels::kControlHandover;  // in: control_handover_t
using channels::kEvents;           // out and in: event_t
using channels::kHeartbeat;        // out and in: heartbeat_t
using channels::kScenario;         // out: scenario_t
using channels::kSimControl;       // in: sim_control_t
using channels::kWorldState;       // out: world_state_t
using channels::kTaskPrefix;      // in: task_t on TASK_<ship>
using channels::kSimStatus;       // out: sim_status_t

// Process name in heartbeats and event sources.
constexpr const char* kProcessName = "sim_process";

}  // namespace helmsman::sim_channels
