// LCM channel names the simulator reads and writes (see simulator.h).
#pragma once

namespace helmsman::sim_channels {

constexpr const char* kScenario = "SCENARIO";                // out: scenario_t
constexpr const char* kWorldState = "WORLD_STATE";           // out: world_state_t
constexpr const char* kEvents = "EVENTS";                    // out and in: event_t
constexpr const char* kHeartbeat = "HEARTBEAT";              // out and in: heartbeat_t
constexpr const char* kCommandPrefix = "COMMAND_";           // in: command_t on COMMAND_<ship>
constexpr const char* kSimControl = "SIM_CONTROL";           // in: sim_control_t
constexpr const char* kControlHandover = "CONTROL_HANDOVER"; // in: control_handover_t
constexpr const char* kTaskPrefix = "TASK_";                 // in: task_t on TASK_<ship>
constexpr const char* kSimStatus = "SIM_STATUS";             // out: sim_status_t

// Process name in heartbeats and event sources.
constexpr const char* kProcessName = "sim_process";

}  // namespace helmsman::sim_channels
