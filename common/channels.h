// Every LCM channel of Helmsman, with its message type: the one table that
// every process, tool and test names channels by (lcmtypes/README.md lists
// who publishes and reads each, and at what rate). The names are the wire
// format: changing one breaks every recorded log and every process of
// another build.
#pragma once

#include <string>

namespace helmsman::channels {

// Run-wide channels.
constexpr const char* kScenario = "SCENARIO";                // scenario_t
constexpr const char* kWorldState = "WORLD_STATE";           // world_state_t
constexpr const char* kEvents = "EVENTS";                    // event_t
constexpr const char* kHeartbeat = "HEARTBEAT";              // heartbeat_t
constexpr const char* kSimControl = "SIM_CONTROL";           // sim_control_t
constexpr const char* kControlHandover = "CONTROL_HANDOVER"; // control_handover_t
constexpr const char* kSimStatus = "SIM_STATUS";             // sim_status_t

// Per-ship channels: <prefix><ship>. Subscribe with channel_regex()
// (common/lcm_guard.h): LCM compiles channel names as regular expressions.
constexpr const char* kCommandPrefix = "COMMAND_";             // command_t
constexpr const char* kRoutePrefix = "ROUTE_";                 // route_t
constexpr const char* kTaskPrefix = "TASK_";                   // task_t
constexpr const char* kPlannerDebugPrefix = "PLANNER_DEBUG_";  // planner_debug_t

inline std::string command(const std::string& ship) { return kCommandPrefix + ship; }
inline std::string route(const std::string& ship) { return kRoutePrefix + ship; }
inline std::string task(const std::string& ship) { return kTaskPrefix + ship; }
inline std::string planner_debug(const std::string& ship) { return kPlannerDebugPrefix + ship; }

// True when `channel` is <prefix><something>.
inline bool has_prefix(const std::string& channel, const char* prefix) {
  return channel.rfind(prefix, 0) == 0;
}

// The table itself, for code that walks every channel (tests, docs).
struct Channel {
  const char* name;  // the channel, or the prefix of a per-ship channel
  const char* type;  // the lcmtypes/ message type on it
  bool per_ship;     // name is a prefix: <name><ship>
};
constexpr Channel kAll[] = {
    {kScenario, "scenario_t", false},
    {kWorldState, "world_state_t", false},
    {kEvents, "event_t", false},
    {kHeartbeat, "heartbeat_t", false},
    {kSimControl, "sim_control_t", false},
    {kControlHandover, "control_handover_t", false},
    {kSimStatus, "sim_status_t", false},
    {kCommandPrefix, "command_t", true},
    {kRoutePrefix, "route_t", true},
    {kTaskPrefix, "task_t", true},
    {kPlannerDebugPrefix, "planner_debug_t", true},
};

}  // namespace helmsman::channels
