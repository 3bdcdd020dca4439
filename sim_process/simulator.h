// The simulator application (SPEC section 1, thesis ch. 2.2): a 10 Hz clocked
// world of ships, land and environment. Each tick runs a flat list of phases
// over a per-tick context (thesis fig. 2.2): commands, dynamics, collisions,
// environment changes, publish.
//
// The class knows no transport: inputs arrive through on_*() (from LCM in
// sim_lcm.h, or from a test), outputs leave through a SimBus. Stepping is
// deterministic: step() depends only on the scenario, the commands and the
// control messages received, never on the wall clock. The wall clock enters
// only through poll(now_s), which decides WHEN to start, step, resend, warn
// and end, never what a step computes.
//
// Interface (channels, see sim_channels.h):
//   publishes SCENARIO     scenario_t    at start, then every scenario_period_s (wall)
//             WORLD_STATE  world_state_t every tick (tick 0 = initial state), resent while waiting
//             EVENTS       event_t       collisions, warnings, control changes, RUN_END
//             HEARTBEAT    heartbeat_t   process "sim_process", every heartbeat_period_s (wall)
//             SIM_STATUS   sim_status_t  clock and ships, with every heartbeat and after an accepted control
//   reads     COMMAND_.*   command_t           field ship, tick
//             SIM_CONTROL  sim_control_t       pause, resume, step N, speed factor, stop, remove ship
//             CONTROL_HANDOVER control_handover_t autonomous / manual / course keeping
//             TASK_.*      task_t              a ship's new task (planned by its autonomy; kept for SIM_STATUS)
//             HEARTBEAT    heartbeat_t         autonomy readiness (field ship, READY or RUNNING)
//             EVENTS       event_t             KIND_TASK_DONE marks a ship's task done
// Every message with another run_id is ignored.
//
// Control messages (SIM_CONTROL, CONTROL_HANDOVER, TASK_<ship>) are answered
// at once, in the handler, by one EVENTS CONTROL_ACCEPTED or CONTROL_REJECTED
// naming the request (common/control_ack.h): never after a tick, so the
// answer comes while paused, while lock-step waits for an autonomy, and
// before the first tick. Rejected (nothing changes): an unknown ship, an
// unknown action or mode, STEP of fewer than 1 tick, a speed factor that is
// not > 0 or any speed factor in lock-step, SEEK (helmsman_replay only), a
// task while --no-autonomy, anything after the run ended.
//
// Behaviour in detail:
//  - Startup (both clocks): tick 0 is published once every ship under
//    autonomous control has a READY/RUNNING heartbeat from its autonomy, or
//    after run.startup_timeout_s (a WARNING names the missing ones).
//  - Lock-step: tick k+1 is computed when every autonomous, not collided ship
//    has answered tick k (the first command for a tick counts). A ship whose
//    autonomy process is alive is waited for however slow it is: after
//    waiting_report_s, and again every waiting_report_s, a WARNING "waiting
//    for <ship> since N s" names it. Nothing a slow machine does changes what
//    is computed.
//  - Lost autonomy (both clocks): a driven (autonomous, not collided) ship
//    whose autonomy sent no HEARTBEAT and no command for run.autonomy_lost_s
//    of wall time is lost. run.on_autonomy_lost = end (default): an ERROR
//    event, the run ends (exit_code() 3). = continue: an ERROR event, the ship
//    keeps its last command and is not waited for until its autonomy is heard
//    again; the run is no longer reproducible: RUN_END says so and
//    exit_code() is 4.
//  - Command lag (both clocks): at every step, per driven ship, the tick now
//    minus the tick its latest command answered. Above run.lag_warning_ticks
//    for run.lag_warning_after_s of sim time: a WARNING (once, again after it
//    recovered). At the end one INFO event per ship with the statistics
//    (common/lag_stats.h), before RUN_END.
//  - Paused: WORLD_STATE of the current tick with paused = true at once and
//    every paused_republish_s. ACTION_STEP N (also while running) runs N more
//    ticks and pauses; states produced by a step carry paused = false so that
//    autonomies answer them as usual.
//  - Collided ships stay where they are with speed 0 (no drift either).
#pragma once

#include "common/scenario.h"
#include "sim_process/collision.h"
#include "sim_process/dynamics.h"

#include "helmsman/command_t.hpp"
#include "helmsman/control_handover_t.hpp"
#include "helmsman/event_t.hpp"
#include "helmsman/heartbeat_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/sim_status_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace helmsman {

// Where the simulator's output goes (LCM in the process, a recorder in tests).
class SimBus {
 public:
  virtual ~SimBus() = default;
  virtual void publish(const scenario_t& msg) = 0;
  virtual void publish(const world_state_t& msg) = 0;
  virtual void publish(const event_t& msg) = 0;
  virtual void publish(const heartbeat_t& msg) = 0;
  // For people and tools only; a bus that has no use for it drops it.
  virtual void publish(const sim_status_t&) {}
};

// Process-level settings; the run settings (dt, duration, clock, timeouts)
// come from Scenario::run, with command-line overrides applied by main.
struct SimConfig {
  std::string run_id;                 // non-empty; stamped on and required in every message
  bool no_autonomy = false;           // no autonomy processes: autonomous ships keep course and speed
  double scenario_period_s = 1.0;     // [s] wall, > 0: SCENARIO republish period
  double heartbeat_period_s = 1.0;    // [s] wall, > 0: HEARTBEAT period
  double paused_republish_s = 1.0;    // [s] wall, > 0: WORLD_STATE (paused = true) period while paused
  double realtime_max_lag_s = 1.0;    // [s] wall, > 0: real-time mode drops a backlog larger than this
                                      //     instead of catching up in a burst
  // [s] wall, >= 0: lock-step mode computes at most one tick per this
  // interval. Nothing answers WORLD_STATE over UDP to slow the simulator
  // down, so without a floor a run with nobody to wait for (--no-autonomy)
  // bursts thousands of states into the loggers' receive queues, which drop
  // them. Never changes what is computed.
  double lockstep_min_tick_interval_s = 0.0005;
  // Lock-step flow control with the logger (sim_process --wait-for-logger,
  // helmsman_logger --ack-run-id): tick 0 waits for the logger's READY
  // heartbeat (within run.startup_timeout_s), and no tick is computed more
  // than logger_window_ticks ahead of the last WORLD_STATE the logger
  // acknowledged, so the log is complete however fast the run goes. A
  // logger silent for logger_timeout_s [s] wall is no longer waited for
  // (WARNING). Never changes what is computed.
  bool wait_for_logger = false;
  int64_t logger_window_ticks = 20;  // [ticks] >= 0
  double logger_timeout_s = 5.0;     // [s] wall, > 0
  // [s] wall, > 0: lock-step reports "waiting for <ship> since N s" once the
  // wait for one tick has lasted this long, and again every this long.
  double waiting_report_s = 5.0;
};

// sim_process exit codes beyond 0 (run completed) and 2 (bad option or scenario).
inline constexpr int kExitAutonomyLost = 3;     // run ended because an autonomy process was lost
inline constexpr int kExitNotReproducible = 4;  // run completed without a lost ship (on_autonomy_lost: continue)

// A bad scenario or configuration for the simulator (main: message, exit 2).
struct SimConfigError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// One ship as the simulator holds it.
struct SimShip {
  std::string name;
  std::string class_name;                     // key into Scenario::classes
  const VesselClass* vessel_class = nullptr;  // into the simulator's scenario (stable)
  ShipKinematics kin;
  ControlMode control = ControlMode::autonomous;
  bool collided = false;   // dynamics stopped for good (thesis ch. 2.2.4)
  bool task_done = false;  // KIND_TASK_DONE received (for the current task)
  Task task;               // the scenario's, then the latest accepted TASK_<ship>
  // Command used when the ship is not steered by its autonomy: course keeping,
  // manual (the ordered course and speed), --no-autonomy, or an autonomous
  // ship before its first command (initial course and speed).
  ShipCommand held;
  // Autonomous: the latest accepted command and the tick it answers (-1: none).
  std::optional<ShipCommand> last_command;
  int64_t last_command_tick = -1;
  // Its autonomy process is lost (on_autonomy_lost: continue): not waited for
  // until it is heard again.
  bool lost = false;
  bool heard = false;          // a heartbeat or command since the last poll()
  double last_heard_s = 0.0;   // [s] wall: when its autonomy was last heard (set by poll())
  // Command lag per step (common/lag_stats.h) and the warning state.
  std::vector<int32_t> lag_ticks;
  int32_t max_lag_ticks = -1;      // [ticks] largest of lag_ticks, -1 while empty
  int64_t driven_since_tick = 0;   // tick its autonomy took over (start, handover)
  int64_t lag_high_since_tick = -1;
  bool lag_warned = false;
  // Its autonomy process reported READY or RUNNING.
  bool autonomy_ready = false;
  // A rejected (non-finite) command was already warned about.
  bool bad_command_warned = false;
};

// Per-tick scratch of the phases, rebuilt by every step().
struct TickContext {
  int64_t tick = 0;                    // tick being computed
  double t_s = 0.0;                    // [s] its sim time = tick * dt
  double dt_s = 0.0;                   // [s]
  Environment environment;             // environment the dynamics use (that of the previous tick)
  std::vector<ShipCommand> commands;   // effective command per ship (commands phase)
  std::vector<char> moving;            // per ship: dynamics active (not collided)
  std::vector<Vec2> prev_position_m;   // per ship: [m] centre before the dynamics; empty at tick 0
  std::vector<event_t> events;         // published after the world state (publish phase)
};

class Simulator {
 public:
  enum class Phase { starting, running, finished };

  // Throws SimConfigError for an inconsistent scenario or config (dt <= 0,
  // duration <= 0, speed factor <= 0, timeouts <= 0, a ship of an unknown class,
  // duplicate ship names, empty run_id).
  Simulator(Scenario scenario, SimConfig config, SimBus& bus);

  // ---- inputs (any order, between ticks) ----
  void on_command(const command_t& msg);
  void on_sim_control(const sim_control_t& msg);
  // MANUAL: steer to course_rad / speed_mps (speed clamped to the class
  // limits); a non-finite course or speed keeps the current one.
  void on_handover(const control_handover_t& msg);
  // A ship's new task (TASK_<ship>): answered, and kept for the status; the
  // ship's autonomy process reads and plans it itself.
  void on_task(const task_t& msg);
  void on_heartbeat(const heartbeat_t& msg);
  void on_event(const event_t& msg);
  // Publishes a WARNING event from outside the handlers (the input guard's
  // report of dropped messages), stamped with the current sim time.
  void report_warning(const std::string& text) { publish_event(event_t::KIND_WARNING, "", "", text); }

  // ---- wall-clock driver ----
  // Does whatever is due at wall time now_s [s] (monotonic, any origin, never
  // decreasing): the startup wait, one tick (lock-step: when all commands are
  // in or the timeout expired; real-time: when the tick is due), resending,
  // heartbeats, the scenario, and ending the run. Returns the wall time [s] by
  // which poll() wants to be called again (== now_s: call again at once).
  double poll(double now_s);
  // Ends the run at once with this reason (publishes RUN_END and a STOPPING
  // heartbeat). No-op once finished.
  void request_stop(const std::string& reason);

  // ---- deterministic core (no wall clock) ----
  // Leaves the startup phase: publishes WORLD_STATE for tick 0. poll() calls
  // it once the autonomy processes are ready (or the startup wait timed out).
  void start();
  // Lock-step: every ship waited for (autonomous, its autonomy running, not
  // collided, not lost) has sent its command for tick().
  bool commands_complete() const;
  // Ships whose command for tick() is still missing (lock-step).
  std::vector<std::string> missing_commands() const;
  // Computes tick() + 1 through the phases and publishes it. Uses the latest
  // command of each autonomous ship.
  void step();
  // Why the run is over by now (duration reached, all tasks done), if it is.
  std::optional<std::string> end_condition() const;

  // ---- observers ----
  Phase phase() const { return phase_; }
  bool finished() const { return phase_ == Phase::finished; }
  int64_t tick() const { return tick_; }
  double time_s() const { return static_cast<double>(tick_) * dt_s_; }
  int64_t final_tick() const { return final_tick_; }
  bool paused() const { return paused_; }
  double speed_factor() const { return speed_factor_; }
  const std::vector<SimShip>& ships() const { return ships_; }
  const SimShip* find_ship(const std::string& name) const;
  const Environment& environment() const { return environment_; }
  const Scenario& scenario() const { return scenario_; }
  const std::string& end_reason() const { return end_reason_; }
  // Process exit code for the run so far: 0, kExitAutonomyLost or kExitNotReproducible.
  int exit_code() const { return exit_code_; }
  // False once the run went on without a lost ship's autonomy.
  bool reproducible() const { return lost_ships_.empty(); }
  world_state_t world_state(bool paused_flag) const;
  sim_status_t status() const;

 private:
  struct PhaseEntry {
    const char* name;
    void (Simulator::*run)(TickContext&);
  };
  static const PhaseEntry kPhases[];

  void phase_commands(TickContext& ctx);
  void phase_dynamics(TickContext& ctx);
  void phase_collisions(TickContext& ctx);
  void phase_environment(TickContext& ctx);
  void phase_publish(TickContext& ctx);

  SimShip* find_ship_mut(const std::string& name);
  bool waits_for(const SimShip& s) const;
  bool autonomy_drives(const SimShip& s) const;
  std::vector<std::string> not_ready_ships() const;
  bool apply_due_environment_changes(double t_s, std::string* what);
  // Returns the text of its CONTROL_CHANGED event.
  std::string set_control(SimShip& s, ControlMode mode, double course_rad, double speed_mps);
  event_t make_event(int8_t kind, const std::string& ship, const std::string& other, const std::string& text,
                     const Vec2& where, double t_s) const;
  void publish_event(int8_t kind, const std::string& ship, const std::string& other, const std::string& text,
                     const Vec2& where = Vec2::Zero());
  void publish_heartbeat(int8_t state);
  // The answer to one control message (common/control_ack.h).
  void answer(bool accepted, const std::string& action, int64_t request_id, const std::string& sender,
              const std::string& ship, const std::string& detail);
  void publish_status();
  // [ticks] tick() minus the tick its latest command answered (driven ships).
  int64_t current_lag(const SimShip& s) const;
  void publish_world_state(bool paused_flag, double now_s);
  void end_run(const std::string& reason);
  double poll_lockstep(double now_s);
  double poll_realtime(double now_s);
  bool logger_behind(double now_s);
  bool check_autonomy_alive(double now_s);
  void report_waiting(double now_s);
  void measure_lag();

  Scenario scenario_;
  SimConfig config_;
  bool logger_ready_ = false;       // READY/RUNNING heartbeat from the logger seen
  bool logger_lost_ = false;        // timed out: no longer waited for
  int64_t logger_tick_ = -1;        // last WORLD_STATE tick the logger acknowledged
  double logger_wait_begin_s_ = 0;  // [s] wall: since when the logger gate is closed
  SimBus& bus_;
  LandModel land_;
  std::vector<SimShip> ships_;
  Environment environment_;
  std::size_t next_env_change_ = 0;
  std::set<std::pair<std::string, std::string>> reported_collisions_;
  std::set<std::string> warned_unknown_ships_;

  double dt_s_ = 0.1;
  int64_t tick_ = 0;
  int64_t final_tick_ = 0;
  Phase phase_ = Phase::starting;
  std::string end_reason_;
  bool paused_ = false;
  int64_t pending_steps_ = 0;  // ticks still to run in paused mode (ACTION_STEP)
  double speed_factor_ = 1.0;
  int8_t heartbeat_state_ = heartbeat_t::STATE_STARTING;

  // Wall-clock bookkeeping of poll().
  bool polled_ = false;
  double last_poll_s_ = 0.0;
  double startup_begin_s_ = 0.0;
  double next_scenario_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  double last_world_publish_s_ = 0.0;
  double wait_begin_s_ = 0.0;         // lock-step: when waiting for tick_'s commands began
  double last_step_s_ = -1e300;       // lock-step: wall time of the last step
  double next_tick_due_s_ = 0.0;      // real-time
  double next_paused_publish_s_ = 0.0;
  double next_wait_report_s_ = 0.0;   // lock-step: next "waiting for" report
  int exit_code_ = 0;
  std::vector<std::string> lost_ships_;  // continued without them (in order lost)
  bool reset_wait_ = false;           // a handler changed what poll() waits for
};

}  // namespace helmsman
