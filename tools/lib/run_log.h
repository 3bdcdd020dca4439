// A recorded run read back from a standard LCM log file (the logger's output):
// the scenario, the world state of every tick, routes, events, tasks and the
// local planner's chosen plans. Used by the CSV export, the SVG plot and the
// run summary; everything is in memory, in sim-time order.
//
// Channels read (all others are ignored):
//   SCENARIO            scenario_t       the first one of the run is kept
//   WORLD_STATE         world_state_t    one per tick (republished ticks dropped)
//   ROUTE_<ship>        route_t          all, log order
//   EVENTS              event_t          all, log order
//   TASK_<ship>         task_t           all, log order
//   PLANNER_DEBUG_<ship> planner_debug_t only the chosen plan nodes are kept
//   COMMAND_<ship>      command_t        all, log order
//   CONTROL_HANDOVER    control_handover_t all, log order, with the tick before it
#pragma once

#include "common/scenario.h"

#include "helmsman/command_t.hpp"
#include "helmsman/control_handover_t.hpp"
#include "helmsman/event_t.hpp"
#include "helmsman/route_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman {

// The file is missing, unreadable, not an LCM log, or holds nothing of the
// requested run. what() starts with the file name.
struct LogReadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunLogOptions {
  // Run to read; empty: the run_id of the first SCENARIO message in the file
  // (or, without any SCENARIO, of the first WORLD_STATE message).
  std::string run_id;
  // Decode PLANNER_DEBUG_<ship> and keep the chosen plan of every tick. Off
  // saves the decode time of the largest messages when no plan is needed.
  bool load_plans = true;
};

// One node of a chosen local plan (plan_node_t with chosen = true).
struct PlanPoint {
  double t_s = 0.0;  // [s] offset from the plan's tick
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;
};

// The path the local planner chose at one tick (alg. 8), root first.
struct PlannedPath {
  std::string ship;
  int64_t tick = 0;
  int64_t utime = 0;        // [us]
  bool plan_valid = false;  // false: a fallback command was taken
  std::vector<PlanPoint> points;
};

// A CONTROL_HANDOVER message and where it was in the log: after_tick is the
// highest tick of the run's world states logged before it (-1: none), so the
// simulator applied it on the way from after_tick to the next tick. The
// message's utime is not used by the simulator and says nothing.
struct LoggedHandover {
  control_handover_t msg;
  int64_t after_tick = -1;
};

struct RunLog {
  std::string file;    // path as given
  std::string run_id;  // the run that was read
  // The first SCENARIO of the run, converted with from_message (no ship start
  // poses or run settings other than dt: these are not on the bus).
  std::optional<Scenario> scenario;
  // One per tick, in tick order; the first message of a tick is kept.
  std::vector<world_state_t> world_states;
  std::vector<route_t> routes;  // log order
  std::vector<event_t> events;  // log order
  std::vector<task_t> tasks;    // log order (TASK_<ship> only; initial tasks are in scenario)
  std::vector<PlannedPath> plans;  // log order; empty unless RunLogOptions::load_plans
  std::vector<command_t> commands;           // COMMAND_<ship>, log order (resent ones too)
  std::vector<LoggedHandover> handovers;     // CONTROL_HANDOVER, log order

  // Diagnostics of the read.
  std::vector<std::string> run_ids_seen;  // every run_id met, in order of first appearance
  int64_t num_log_events = 0;             // complete LCM events in the file
  int64_t num_republished_ticks = 0;      // WORLD_STATE messages dropped as repeats
  // Events on a known channel that did not decode or failed validation
  // (common/lcm_guard.h): skipped, the rest of the run is read.
  int64_t num_undecodable = 0;
  int64_t num_skipped_bytes = 0;          // bytes between events that held no event (corrupt header or data)
  int64_t trailing_bytes = 0;             // bytes after the last complete event (truncated log)
  std::map<std::string, int64_t> channel_counts;  // events per channel, all runs

  // Ship names in order of first appearance in the world states.
  std::vector<std::string> ship_names() const;
  // Index into world_states of the tick nearest sim time t_s (the earlier on a
  // tie); -1 if there are no world states.
  int nearest_state_index(double t_s) const;
  // The last route_t of `ship` (with valid_only: the last valid one), or nullptr.
  const route_t* latest_route(const std::string& ship, bool valid_only = false) const;
  // The plan of `ship` with the tick nearest `tick` (the earlier on a tie), or nullptr.
  const PlannedPath* plan_near(const std::string& ship, int64_t tick) const;
  // [s] sim time of the last world state (0 without states).
  double end_time_s() const;
};

// Sim time [s] of a utime [us], computed as utime / 1e6 (correctly rounded),
// the value the CSV prints.
inline double utime_to_s(int64_t utime) { return static_cast<double>(utime) / 1e6; }

// The ship of that name in a world state, or nullptr.
inline const ship_state_t* find_ship(const world_state_t& ws, const std::string& name) {
  for (const ship_state_t& s : ws.ships)
    if (s.name == name) return &s;
  return nullptr;
}

// Reads `path`. A truncated last event (log of a killed run) is tolerated:
// everything before it is read and trailing_bytes says how much was left.
// One bad event never fails the run: an event that does not decode or
// validate is skipped (num_undecodable), a corrupt event header is skipped
// up to the next event's sync word (num_skipped_bytes).
// Throws LogReadError when the file is missing, unreadable or not an LCM log
// (it must start with the LCM event magic 0xEDA1DA01), and when no SCENARIO
// or WORLD_STATE message of the requested run is in it.
RunLog read_run_log(const std::string& path, const RunLogOptions& options = {});

// What a reader should tell the user about the read (cut-off log, skipped
// events, skipped bytes), one line each without the program name; empty for
// a clean log.
std::vector<std::string> read_warnings(const RunLog& log);

}  // namespace helmsman
