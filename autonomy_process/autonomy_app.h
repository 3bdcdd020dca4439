// The autonomy process's LCM side: subscribes SCENARIO, WORLD_STATE,
// TASK_<ship>, EVENTS, SIM_CONTROL and HEARTBEAT; publishes COMMAND_<ship>
// (one per planned world state), ROUTE_<ship> (when it changes),
// PLANNER_DEBUG_<ship> (by the debug schedule:
// 1 Hz and every tick near closest approaches), EVENTS and HEARTBEAT (every
// second and on state changes). Messages of other runs are ignored.
//
// Newest state only: the handlers just keep the newest WORLD_STATE; run()
// takes every message already received, then plans once on that newest
// state, so a slow cycle (real time on a loaded machine) drops the states it
// missed instead of answering a growing backlog. In lock-step there is only
// ever one new state at a time, so nothing is dropped and the commands are
// the same, bit for bit.
//
// Ends on the simulator's RUN_END event, a stop command, removal of its ship,
// SIGINT / SIGTERM (exit 0), or, exit 1 with an ERROR event, when planning
// fails or when the simulator's HEARTBEAT, once seen, has been missing for
// sim_lost_s of wall time (the simulator was killed: nobody would ever send
// RUN_END).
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
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct AutonomyAppOptions {
  std::string ship;
  std::string run_id;
  bool publish_debug = true;  // PLANNER_DEBUG_<ship> at all
  DebugScheduleConfig debug;  // when (--debug-period-s, --debug-window-s, --full-debug)
  // [s] wall, >= 0 (0: never): exit 1 when sim_process's heartbeat, once
  // seen, has been missing this long (--sim-lost-s).
  double sim_lost_s = 30.0;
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
  void on_heartbeat(const heartbeat_t& msg);

  // Handles messages until the run ends or should_stop() says so. Returns the
  // process exit code: 0 after a normal end, 1 after an error (reported as an
  // ERROR event first).
  int run(const std::function<bool()>& should_stop);
  // Plans once on the newest world state received and not planned yet (run()
  // calls it after each batch of messages). False when there is none.
  bool plan_pending();

 private:
  void publish_heartbeat(int8_t state);
  void fail(const std::string& what);
  void plan(const world_state_t& msg);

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
  std::optional<world_state_t> newest_;  // newest WORLD_STATE not planned on yet
  int64_t stale_dropped_ = 0;            // states replaced by a newer one before planning
  int64_t sim_heartbeats_ = 0;           // sim_process heartbeats of this run seen
};

}  // namespace helmsman
