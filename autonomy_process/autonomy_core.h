// The autonomy of one ship, without LCM (thesis ch. 4.1.1, fig. 4.2): every
// world state runs task planner -> global planner -> local planner and gives
// the command for that tick, the route when it changed, the local planner's
// debug view and events. It knows the world only from messages (scenario_t,
// world_state_t, task_t), so it can run on another host.
//
// Deterministic: the same sequence of messages gives the same commands, bit
// for bit. A world state of a tick already handled (the simulator resends
// while it waits) returns the cached command without planning again.
#pragma once

#include "autonomy_process/debug_schedule.h"
#include "autonomy_process/global_planner.h"
#include "autonomy_process/local_planner/local_planner.h"
#include "autonomy_process/task_planner/task_planner.h"
#include "common/navmesh.h"
#include "common/scenario.h"

#include "helmsman/command_t.hpp"
#include "helmsman/event_t.hpp"
#include "helmsman/planner_debug_t.hpp"
#include "helmsman/route_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman {

// The scenario cannot be used by this ship (unknown ship, bad navmesh, ...).
struct AutonomyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct AutonomyOutputs {
  std::optional<command_t> command;    // none when the ship is not under autonomous control
  std::optional<route_t> route;        // when the route changed
  std::optional<planner_debug_t> debug;  // when due by the debug schedule
  std::vector<event_t> events;
  bool own_ship_gone = false;          // removed from the world: the process should end
};

class AutonomyCore {
 public:
  AutonomyCore(std::string ship, std::string run_id);

  // The first scenario_t configures everything (throws AutonomyError);
  // republished copies are ignored.
  void on_scenario(const scenario_t& msg);
  bool ready() const { return scenario_ != nullptr; }

  // Replaces the task (task_t on TASK_<ship>). A task that cannot run here
  // (task_problem: unknown kind, no or too many points, a point not finite,
  // outside the area or on land) is rejected and the previous task kept; a
  // WARNING event naming the ship goes out with the next world state.
  void on_task(const task_t& msg);

  // When the debug view is published (default: 1 Hz plus every cycle near
  // closest approaches and situation changes; period 0: every cycle).
  void set_debug_schedule(const DebugScheduleConfig& cfg) { debug_schedule_ = DebugSchedule(cfg); }

  // One cycle for the world state's tick.
  AutonomyOutputs on_world_state(const world_state_t& msg);

  const std::string& ship() const { return ship_; }
  int64_t last_tick() const { return last_tick_; }
  // Name of the combiner in use (vessel class key `combiner`).
  std::string combiner_name() const;
  // Own class's navmesh and local planner (null before the scenario): for
  // the per-cycle query budget of the tests.
  const NavMesh* navmesh() const { return navmesh_.get(); }
  const LocalPlanner* local_planner() const { return local_planner_.get(); }

 private:
  event_t make_event(int8_t kind, int64_t utime, const std::string& text) const;
  route_t route_message(const Route& r, int64_t utime) const;
  // The stages of on_world_state, in order; each adds its events to out.
  // The planners' view of the world state for own ship (own_msg).
  WorldView world_view(const world_state_t& msg, const ship_state_t& own_msg) const;
  // Task planner: sets view.goal_m and view.stop_at_goal; GOAL_REACHED
  // events, TASK_DONE once per task.
  void run_task_planner(WorldView& view, int64_t utime, AutonomyOutputs& out);
  // Global planner: sets view.route (the route to plan along; while holding
  // after a failed route, the goal where it failed); a route_t when the
  // route changed, ROUTE_FAILED when a valid route was lost.
  void run_global_planner(WorldView& view, int64_t utime, AutonomyOutputs& out);
  // Local planner: the command (also kept to answer a resent tick),
  // situation and plan-validity events, the debug view when due.
  void run_local_planner(const WorldView& view, const world_state_t& msg, AutonomyOutputs& out);

  std::string ship_;
  std::string run_id_;
  std::unique_ptr<Scenario> scenario_;
  const VesselClass* own_class_ = nullptr;
  std::unique_ptr<NavMesh> navmesh_;
  std::unique_ptr<GlobalPlanner> global_planner_;
  std::unique_ptr<LocalPlanner> local_planner_;
  TaskPlanner task_planner_;
  bool task_done_reported_ = false;
  std::vector<event_t> pending_events_;  // from on_task, sent with the next outputs
  bool last_plan_valid_ = true;
  bool last_route_valid_ = true;
  int64_t last_tick_ = -1;
  std::optional<command_t> last_command_;
  DebugSchedule debug_schedule_;
};

}  // namespace helmsman
