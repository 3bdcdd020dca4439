// The autonomy process's LCM side: subscribes SCENARIO, WORLD_STATE,
// TASK_<ship>, EVENTS and SIM_CONTROL; publishes COMMAND_<ship> (one per
// world state), ROUTE_<ship> (when it changes), PLANNER_DEBUG_<ship> (by the
// debug schedule: 1 Hz and every tick near closest approaches), EVENTS and HEARTBEAT (every second and on state changes). Messages of
// other runs are ignored. Ends on the simulator's RUN_END event, a stop
// command, removal of its ship, or SIGINT / SIGTERM.
#pragma once

#include "autonomy_process/autonomy_core.h"
#include "common/lcm_guard.h"

#include "helmsman/event_t.hpp"
#include "helmsman/heartbeat_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace helmsman {

struct AutonomyAppOptions {
  std::string ship;
  std::string run_id;
  bool publish_debug = true;  // PLANNER_DEBUG_<ship> at all
  DebugScheduleConfig debug;  // when (--debug-period-s, --debug-window-s, --full-debug)
};

class AutonomyApp {
 public:
  AutonomyApp(lcm::LCM& lcm, AutonomyAppOptions options);
  ~AutonomyApp();
  AutonomyApp(const AutonomyApp&) = delete;
  AutonomyApp& operator=(const AutonomyApp&) = delete;

  // Every input goes through here (the subscriptions; tests call
  // guard().handle(channel, bytes) directly).
  MessageGuard& guard() { return guard_; }

  // Message handlers (called by the guard).
  void on_scenario(const scenario_t& msg);
  void on_world_state(const world_state_t& msg);
  void on_task(const task_t& msg);
  void on_event(const event_t& msg);
  void on_sim_control(const sim_control_t& msg);

  // Handles messages until the run ends or should_stop() says so. Returns the
  // process exit code: 0 after a normal end, 1 after an error (reported as an
  // ERROR event first).
  int run(const std::function<bool()>& should_stop);

 private:
  void publish_heartbeat(int8_t state);
  void fail(const std::string& what);

  lcm::LCM& lcm_;
  AutonomyAppOptions opt_;
  MessageGuard guard_;  // decodes and validates every input (routes set up in the constructor)
  std::unique_ptr<GuardedSubscriptions> subs_;
  AutonomyCore core_;
  int8_t state_ = heartbeat_t::STATE_STARTING;
  bool done_ = false;
  std::vector<double> cycle_ms_;   // [ms] wall time of each planned cycle (report at exit)
  std::size_t others_seen_ = 0;    // most other ships in one world state
  int exit_code_ = 0;
};

}  // namespace helmsman
