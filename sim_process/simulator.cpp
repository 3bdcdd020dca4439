#include "sim_process/simulator.h"

#include "common/control_ack.h"
#include "common/lag_stats.h"
#include "common/geometry_tolerances.h"
#include "common/messages.h"
#include "sim_process/sim_channels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace helmsman {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// [s] wall: a gap between two polls longer than this means the simulator
// itself was stalled (poll() is called at least every 0.1 s while it runs).
constexpr double kStallGap_s = 1.0;

bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string format_number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string describe_change(const EnvironmentChange& c) {
  std::string s;
  if (c.wind_mps) s += "wind (" + format_number(c.wind_mps->x()) + ", " + format_number(c.wind_mps->y()) + ") m/s";
  if (c.current_mps)
    s += std::string(s.empty() ? "" : ", ") + "current (" + format_number(c.current_mps->x()) + ", " +
         format_number(c.current_mps->y()) + ") m/s";
  if (c.sight_ratio) s += std::string(s.empty() ? "" : ", ") + "sight ratio " + format_number(*c.sight_ratio);
  return s;
}

void check_class(const VesselClass& c, const std::string& name) {
  const bool finite = std::isfinite(c.length_m) && std::isfinite(c.beam_m) && std::isfinite(c.v_min_mps) &&
                      std::isfinite(c.v_max_mps) && std::isfinite(c.a_max_mps2) && std::isfinite(c.a_min_mps2) &&
                      std::isfinite(c.omega_max_radps) && std::isfinite(c.tau_wind) && std::isfinite(c.tau_current);
  if (!finite) throw SimConfigError("vessel class '" + name + "': non-finite value");
  if (c.length_m <= 0.0 || c.beam_m <= 0.0) throw SimConfigError("vessel class '" + name + "': length and beam must be > 0");
  if (c.v_min_mps > c.v_max_mps) throw SimConfigError("vessel class '" + name + "': v_min_mps > v_max_mps");
  if (c.a_max_mps2 < 0.0 || c.a_min_mps2 > 0.0 || c.omega_max_radps < 0.0)
    throw SimConfigError("vessel class '" + name + "': need a_max_mps2 >= 0, a_min_mps2 <= 0, omega_max_radps >= 0");
}

}  // namespace

// The cycle of thesis fig. 2.2 (process commands, update objects, detect
// collisions, publish), with the timed environment changes before publishing
// so that the state of tick k carries the environment valid from t = k dt on.
const Simulator::PhaseEntry Simulator::kPhases[] = {
    {"commands", &Simulator::phase_commands},       {"dynamics", &Simulator::phase_dynamics},
    {"collisions", &Simulator::phase_collisions},   {"environment", &Simulator::phase_environment},
    {"publish", &Simulator::phase_publish},
};

Simulator::Simulator(Scenario scenario, SimConfig config, SimBus& bus)
    : scenario_(std::move(scenario)), config_(std::move(config)), bus_(bus) {
  const RunSettings& run = scenario_.run;
  if (config_.run_id.empty()) throw SimConfigError("run id must not be empty");
  if (!positive_finite(run.dt_s)) throw SimConfigError("run.dt_s must be > 0, got " + format_number(run.dt_s));
  if (!positive_finite(run.duration_s))
    throw SimConfigError("run.duration_s must be > 0, got " + format_number(run.duration_s));
  if (!positive_finite(run.speed_factor))
    throw SimConfigError("run.speed_factor must be > 0, got " + format_number(run.speed_factor));
  if (!positive_finite(run.autonomy_lost_s)) throw SimConfigError("run.autonomy_lost_s must be > 0");
  if (!positive_finite(run.lag_warning_after_s)) throw SimConfigError("run.lag_warning_after_s must be > 0");
  if (run.lag_warning_ticks < 0) throw SimConfigError("run.lag_warning_ticks must be >= 0");
  if (!positive_finite(config_.waiting_report_s)) throw SimConfigError("waiting_report_s must be > 0");
  if (!positive_finite(run.command_resend_s)) throw SimConfigError("run.command_resend_s must be > 0");
  if (!std::isfinite(run.startup_timeout_s) || run.startup_timeout_s < 0.0)
    throw SimConfigError("run.startup_timeout_s must be >= 0");
  if (!positive_finite(config_.scenario_period_s) || !positive_finite(config_.heartbeat_period_s) ||
      !positive_finite(config_.paused_republish_s) || !positive_finite(config_.realtime_max_lag_s))
    throw SimConfigError("simulator periods must be > 0");
  if (!std::isfinite(config_.lockstep_min_tick_interval_s) || config_.lockstep_min_tick_interval_s < 0.0)
    throw SimConfigError("lockstep_min_tick_interval_s must be >= 0");

  dt_s_ = run.dt_s;
  speed_factor_ = run.speed_factor;
  // Ticks until run.duration_s; the small tolerance keeps 300 s / 0.1 s at
  // 3000 ticks despite rounding.
  final_tick_ = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(run.duration_s / dt_s_ - tol::kCeilSlack)));
  land_ = LandModel(scenario_.area_length_m, scenario_.area_width_m, scenario_.land);

  for (const auto& [name, c] : scenario_.classes) check_class(c, name);
  std::set<std::string> names;
  for (const Ship& sh : scenario_.ships) {
    if (sh.name.empty()) throw SimConfigError("a ship has an empty name");
    if (!names.insert(sh.name).second) throw SimConfigError("duplicate ship name '" + sh.name + "'");
    auto it = scenario_.classes.find(sh.vessel_class);
    if (it == scenario_.classes.end())
      throw SimConfigError("ship '" + sh.name + "': unknown vessel class '" + sh.vessel_class + "'");
    if (!sh.position_m.allFinite() || !std::isfinite(sh.heading_rad) || !std::isfinite(sh.speed_mps))
      throw SimConfigError("ship '" + sh.name + "': non-finite initial state");
    SimShip s;
    s.name = sh.name;
    s.vessel_class = &it->second;
    s.class_name = sh.vessel_class;
    s.kin.position_m = sh.position_m;
    s.kin.heading_rad = normalize_angle(sh.heading_rad);
    s.kin.speed_mps = sh.speed_mps;
    s.control = sh.control;
    s.task = sh.task;
    s.held = hold_command(s.kin.heading_rad, s.kin.speed_mps, it->second);
    ships_.push_back(s);
  }

  environment_ = scenario_.environment;
  std::stable_sort(scenario_.environment_changes.begin(), scenario_.environment_changes.end(),
                   [](const EnvironmentChange& a, const EnvironmentChange& b) { return a.t_s < b.t_s; });
  apply_due_environment_changes(0.0, nullptr);  // changes at t <= 0 are the initial environment
}

// ---------------------------------------------------------------- inputs

void Simulator::on_command(const command_t& m) {
  if (m.run_id != config_.run_id || phase_ == Phase::finished) return;
  SimShip* s = find_ship_mut(m.ship);
  if (!s) {
    if (warned_unknown_ships_.insert(m.ship).second)
      publish_event(event_t::KIND_WARNING, m.ship, "", "command for unknown ship '" + m.ship + "' ignored");
    return;
  }
  s->heard = true;  // its autonomy is alive, whatever it sent
  const ShipCommand u{m.v_target_mps, m.a_mps2, m.psi_target_rad, m.omega_radps};
  if (!is_finite(u)) {
    if (!s->bad_command_warned)
      publish_event(event_t::KIND_WARNING, s->name, "",
                    "non-finite command for tick " + std::to_string(m.tick) + " ignored", s->kin.position_m);
    s->bad_command_warned = true;
    return;
  }
  s->bad_command_warned = false;
  if (scenario_.run.clock == ClockMode::lockstep) {
    // Tick k+1 is computed from the commands answering tick k. Duplicates
    // (the autonomy answers every resend) are idempotent: the first counts.
    if (m.tick == tick_ && s->last_command_tick != tick_) {
      s->last_command = u;
      s->last_command_tick = tick_;
    }
  } else {
    // Real time: the latest command wins.
    if (m.tick >= s->last_command_tick && m.tick <= tick_) {
      s->last_command = u;
      s->last_command_tick = m.tick;
    }
  }
}

void Simulator::on_sim_control(const sim_control_t& m) {
  if (m.run_id != config_.run_id) return;
  const std::string action = sim_control_action_name(m.action);
  auto accept = [&](const std::string& ship, const std::string& detail) {
    answer(true, action, m.request_id, m.sender, ship, detail);
  };
  auto reject = [&](const std::string& ship, const std::string& why) {
    answer(false, action, m.request_id, m.sender, ship, why);
  };
  if (phase_ == Phase::finished) return reject(m.ship, "the run has ended");
  const std::string at_tick = " at tick " + std::to_string(tick_);
  switch (m.action) {
    case sim_control_t::ACTION_PAUSE:
      paused_ = true;
      pending_steps_ = 0;
      next_paused_publish_s_ = -kInf;
      return accept("", "paused" + at_tick);
    case sim_control_t::ACTION_RESUME:
      paused_ = false;
      pending_steps_ = 0;
      reset_wait_ = true;
      return accept("", "resumed" + at_tick);
    case sim_control_t::ACTION_STEP:
      if (m.steps < 1) return reject("", "steps must be >= 1, got " + std::to_string(m.steps));
      paused_ = true;
      pending_steps_ += m.steps;
      reset_wait_ = true;
      return accept("", "stepping " + std::to_string(m.steps) + " ticks from tick " + std::to_string(tick_) +
                            ", then paused");
    case sim_control_t::ACTION_SET_SPEED_FACTOR:
      if (!positive_finite(m.speed_factor))
        return reject("", "speed factor must be > 0, got " + format_number(m.speed_factor));
      if (scenario_.run.clock == ClockMode::lockstep)
        return reject("", "a lock-step run has no speed factor: it runs as fast as every autonomy answers "
                          "(run.clock: lockstep)");
      speed_factor_ = m.speed_factor;
      reset_wait_ = true;
      return accept("", "speed factor " + format_number(speed_factor_) + at_tick);
    case sim_control_t::ACTION_STOP:
      accept("", "stopping" + at_tick);  // before RUN_END, so the sender hears it
      request_stop("stopped by SIM_CONTROL");
      return;
    case sim_control_t::ACTION_REMOVE_SHIP: {
      auto it = std::find_if(ships_.begin(), ships_.end(), [&](const SimShip& s) { return s.name == m.ship; });
      if (it == ships_.end()) return reject(m.ship, "unknown ship '" + m.ship + "'");
      const Vec2 where = it->kin.position_m;
      ships_.erase(it);
      auto& sc_ships = scenario_.ships;
      sc_ships.erase(std::remove_if(sc_ships.begin(), sc_ships.end(), [&](const Ship& s) { return s.name == m.ship; }),
                     sc_ships.end());
      reset_wait_ = true;
      accept(m.ship, "removed" + at_tick);
      publish_event(event_t::KIND_SHIP_REMOVED, m.ship, "", "removed" + at_tick, where);
      return;
    }
    case sim_control_t::ACTION_SEEK:
      return reject("", "seek works in helmsman_replay only; a live run cannot jump in time");
    default:
      return reject("", "unknown SIM_CONTROL action " + std::to_string(m.action));
  }
}

void Simulator::on_handover(const control_handover_t& m) {
  if (m.run_id != config_.run_id) return;
  auto reject = [&](const std::string& why) { answer(false, kHandoverActionName, m.request_id, m.sender, m.ship, why); };
  if (phase_ == Phase::finished) return reject("the run has ended");
  SimShip* s = find_ship_mut(m.ship);
  if (!s) return reject("unknown ship '" + m.ship + "'");
  if (m.mode != ship_state_t::CONTROL_AUTONOMOUS && m.mode != ship_state_t::CONTROL_MANUAL &&
      m.mode != ship_state_t::CONTROL_COURSE_KEEPING)
    return reject("unknown mode " + std::to_string(m.mode));
  if (std::isinf(m.course_rad) || std::isinf(m.speed_mps)) return reject("course and speed must be finite");
  // Manual without an ordered course or speed (NaN, as `helmsman_ctl handover
  // SHIP manual` sends): keep the current one.
  const double course = std::isfinite(m.course_rad) ? m.course_rad : s->kin.heading_rad;
  const double speed = std::isfinite(m.speed_mps) ? m.speed_mps : s->kin.speed_mps;
  const std::string text = set_control(*s, static_cast<ControlMode>(m.mode), course, speed);
  answer(true, kHandoverActionName, m.request_id, m.sender, s->name, text);
}

void Simulator::on_task(const task_t& m) {
  if (m.run_id != config_.run_id) return;
  auto reject = [&](const std::string& why) { answer(false, kTaskActionName, m.request_id, m.sender, m.ship, why); };
  if (phase_ == Phase::finished) return reject("the run has ended");
  SimShip* s = find_ship_mut(m.ship);
  if (!s) return reject("unknown ship '" + m.ship + "'");
  if (config_.no_autonomy) return reject("no autonomy process plans tasks in this run (--no-autonomy)");
  s->task = from_message(m);
  s->task_done = false;
  std::string text = describe_task(s->task);
  if (s->control != ControlMode::autonomous)
    text += " (planned once " + s->name + " is autonomous again; now " + to_string(s->control) + ")";
  answer(true, kTaskActionName, m.request_id, m.sender, s->name, text);
}

std::string Simulator::set_control(SimShip& s, ControlMode mode, double course_rad, double speed_mps) {
  const VesselClass& c = *s.vessel_class;
  std::string text = std::string("control: ") + to_string(mode);
  switch (mode) {
    case ControlMode::manual: {
      // The ordered course and speed, reached within the class limits.
      const double v = std::clamp(speed_mps, c.v_min_mps, c.v_max_mps);
      const double psi = normalize_angle(course_rad);
      s.held = hold_command(psi, v, c);
      text += " (course " + format_nautical_course(psi) + ", speed " + format_number(v) + " m/s";
      if (v != speed_mps) text += ", ordered " + format_number(speed_mps) + " m/s: the class limit";
      text += ")";
      break;
    }
    case ControlMode::course_keeping:
      s.held = hold_command(s.kin.heading_rad, s.kin.speed_mps, c);
      break;
    case ControlMode::autonomous:
      // Until the autonomy answers, hold what the ship does now; a command
      // older than the current tick was computed for another situation.
      s.held = hold_command(s.kin.heading_rad, s.kin.speed_mps, c);
      if (s.last_command_tick != tick_) {
        s.last_command.reset();
        s.last_command_tick = -1;
      }
      s.lost = false;
      s.heard = true;  // the lost-autonomy clock starts now
      s.driven_since_tick = tick_;
      s.lag_high_since_tick = -1;
      s.lag_warned = false;
      if (config_.no_autonomy) text += " (--no-autonomy: keeps course and speed)";
      break;
  }
  s.control = mode;
  for (Ship& sh : scenario_.ships)
    if (sh.name == s.name) sh.control = mode;
  reset_wait_ = true;
  publish_event(event_t::KIND_CONTROL_CHANGED, s.name, "", text, s.kin.position_m);
  return text;
}

void Simulator::on_heartbeat(const heartbeat_t& m) {
  if (m.run_id == config_.run_id && m.process == "logger") {
    logger_ready_ = true;
    logger_tick_ = std::max(logger_tick_, m.tick);
    return;
  }
  if (m.run_id != config_.run_id || m.ship.empty() || m.process == sim_channels::kProcessName) return;
  if (m.state != heartbeat_t::STATE_READY && m.state != heartbeat_t::STATE_RUNNING) return;
  if (SimShip* s = find_ship_mut(m.ship)) {
    s->autonomy_ready = true;
    s->heard = true;
  }
}

void Simulator::on_event(const event_t& m) {
  if (m.run_id != config_.run_id || m.kind != event_t::KIND_TASK_DONE) return;
  if (m.source == sim_channels::kProcessName) return;
  if (SimShip* s = find_ship_mut(m.ship)) s->task_done = true;
}

void Simulator::answer(bool accepted, const std::string& action, int64_t request_id, const std::string& sender,
                       const std::string& ship, const std::string& detail) {
  const SimShip* s = find_ship(ship);
  publish_event(accepted ? event_t::KIND_CONTROL_ACCEPTED : event_t::KIND_CONTROL_REJECTED, ship, sender,
                format_control_ack_text(action, request_id, detail), s ? s->kin.position_m : Vec2::Zero());
  if (accepted) publish_status();
}

// ---------------------------------------------------------------- wall-clock driver

double Simulator::poll(double now_s) {
  if (phase_ == Phase::finished) return now_s;
  // The process itself was not running for a while (stopped, suspended): it
  // could hear nobody meanwhile, so that time does not count as silence of
  // the autonomy processes (their heartbeats are still queued).
  if (polled_ && now_s - last_poll_s_ > kStallGap_s)
    for (SimShip& s : ships_) s.last_heard_s += now_s - last_poll_s_;
  last_poll_s_ = now_s;
  if (!polled_) {
    polled_ = true;
    startup_begin_s_ = now_s;
    next_scenario_s_ = now_s;
    next_heartbeat_s_ = now_s;
  }
  if (now_s >= next_scenario_s_) {
    bus_.publish(to_message(scenario_, config_.run_id, to_utime(time_s())));
    next_scenario_s_ = now_s + config_.scenario_period_s;
  }
  if (now_s >= next_heartbeat_s_) publish_heartbeat(heartbeat_state_);  // also reschedules

  if (phase_ == Phase::starting) {
    if (config_.wait_for_logger && !logger_ready_) {
      if (now_s - startup_begin_s_ < scenario_.run.startup_timeout_s)
        return std::min({next_scenario_s_, next_heartbeat_s_, startup_begin_s_ + scenario_.run.startup_timeout_s});
      logger_lost_ = true;
      publish_event(event_t::KIND_WARNING, "", "logger",
                    "startup: no READY heartbeat from the logger within " +
                        format_number(scenario_.run.startup_timeout_s) + " s; not waiting for it");
    }
    const std::vector<std::string> missing = not_ready_ships();
    if (!missing.empty()) {
      if (now_s - startup_begin_s_ < scenario_.run.startup_timeout_s)
        return std::min({next_scenario_s_, next_heartbeat_s_, startup_begin_s_ + scenario_.run.startup_timeout_s});
      publish_event(event_t::KIND_WARNING, "", "",
                    "startup: no READY heartbeat from the autonomy of " + join(missing) + " within " +
                        format_number(scenario_.run.startup_timeout_s) + " s; starting anyway");
    }
    start();
    for (SimShip& s : ships_) {
      s.last_heard_s = now_s;  // every autonomy gets the full autonomy_lost_s from tick 0 on
      s.heard = false;
    }
    last_world_publish_s_ = now_s;
    wait_begin_s_ = now_s;
    next_wait_report_s_ = now_s + config_.waiting_report_s;
    next_tick_due_s_ = now_s + dt_s_ / speed_factor_;
    next_paused_publish_s_ = now_s + config_.paused_republish_s;
    reset_wait_ = false;
  }

  if (auto reason = end_condition()) {
    end_run(*reason);
    return now_s;
  }
  if (!check_autonomy_alive(now_s)) return now_s;
  const double next = scenario_.run.clock == ClockMode::lockstep ? poll_lockstep(now_s) : poll_realtime(now_s);
  if (auto reason = end_condition()) {
    end_run(*reason);
    return now_s;
  }
  return std::min({next, next_scenario_s_, next_heartbeat_s_});
}

double Simulator::poll_lockstep(double now_s) {
  if (reset_wait_) {
    wait_begin_s_ = now_s;  // a pause or handover must not count towards the wait
    next_wait_report_s_ = now_s + config_.waiting_report_s;
    reset_wait_ = false;
  }
  if (paused_ && pending_steps_ == 0) {
    if (now_s >= next_paused_publish_s_) {
      publish_world_state(true, now_s);
      next_paused_publish_s_ = now_s + config_.paused_republish_s;
    }
    return next_paused_publish_s_;
  }
  const bool due = commands_complete();
  if (!due) report_waiting(now_s);
  if (due && logger_behind(now_s)) return now_s + 0.001;
  if (due && now_s < last_step_s_ + config_.lockstep_min_tick_interval_s)
    return last_step_s_ + config_.lockstep_min_tick_interval_s;
  if (!due) {
    // UDP may drop a world state or a command; the autonomy answers a resend
    // of the same tick with the same command.
    if (now_s - last_world_publish_s_ >= scenario_.run.command_resend_s) publish_world_state(false, now_s);
    return std::min(last_world_publish_s_ + scenario_.run.command_resend_s, next_wait_report_s_);
  }
  step();
  last_world_publish_s_ = now_s;
  last_step_s_ = now_s;
  wait_begin_s_ = now_s;
  next_wait_report_s_ = now_s + config_.waiting_report_s;
  if (paused_ && pending_steps_ > 0 && --pending_steps_ == 0) next_paused_publish_s_ = now_s;
  return now_s + config_.lockstep_min_tick_interval_s;
}

void Simulator::report_waiting(double now_s) {
  if (now_s < next_wait_report_s_) return;
  next_wait_report_s_ = now_s + config_.waiting_report_s;
  const std::string since = std::to_string(static_cast<long long>(std::floor(now_s - wait_begin_s_)));
  for (const std::string& name : missing_commands()) {
    const SimShip* s = find_ship(name);
    publish_event(event_t::KIND_WARNING, name, "",
                  "waiting for " + name + " since " + since + " s (its command for tick " + std::to_string(tick_) +
                      "); lock-step waits while its autonomy is alive (lost after run.autonomy_lost_s " +
                      format_number(scenario_.run.autonomy_lost_s) + " s without a heartbeat)",
                  s->kin.position_m);
  }
}

bool Simulator::check_autonomy_alive(double now_s) {
  for (SimShip& s : ships_) {
    if (!s.heard) continue;
    s.heard = false;
    s.last_heard_s = now_s;
    if (s.lost) {
      s.lost = false;
      reset_wait_ = true;
      publish_event(event_t::KIND_INFO, s.name, "",
                    "the autonomy of " + s.name + " is heard again at tick " + std::to_string(tick_) +
                        "; waited for again (the run stays not reproducible)",
                    s.kin.position_m);
    }
  }
  const double lost_s = scenario_.run.autonomy_lost_s;
  for (SimShip& s : ships_) {
    if (!autonomy_drives(s) || s.collided || s.lost || now_s - s.last_heard_s < lost_s) continue;
    const std::string what = "the autonomy process of " + s.name + " is lost: no heartbeat or command for " +
                             format_number(std::floor(now_s - s.last_heard_s)) + " s (run.autonomy_lost_s " +
                             format_number(lost_s) + " s) at tick " + std::to_string(tick_);
    if (scenario_.run.on_autonomy_lost == AutonomyLostPolicy::end_run) {
      publish_event(event_t::KIND_ERROR, s.name, "", what + "; ending the run", s.kin.position_m);
      exit_code_ = kExitAutonomyLost;
      end_run("the autonomy of " + s.name + " was lost");
      return false;
    }
    publish_event(event_t::KIND_ERROR, s.name, "",
                  what + "; continuing without it (run.on_autonomy_lost: continue): it keeps its last command and "
                         "this run is no longer reproducible",
                  s.kin.position_m);
    s.lost = true;
    if (std::find(lost_ships_.begin(), lost_ships_.end(), s.name) == lost_ships_.end()) lost_ships_.push_back(s.name);
    exit_code_ = kExitNotReproducible;
    reset_wait_ = true;
  }
  return true;
}

void Simulator::measure_lag() {
  const RunSettings& run = scenario_.run;
  const int64_t after_ticks = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(run.lag_warning_after_s / dt_s_ - tol::kCeilSlack)));
  for (SimShip& s : ships_) {
    if (!autonomy_drives(s) || s.collided) continue;
    const int64_t answered = s.last_command_tick >= 0 ? s.last_command_tick : s.driven_since_tick;
    const int64_t lag = current_lag(s);
    s.lag_ticks.push_back(static_cast<int32_t>(std::min<int64_t>(lag, std::numeric_limits<int32_t>::max())));
    s.max_lag_ticks = std::max(s.max_lag_ticks, s.lag_ticks.back());
    if (lag > run.lag_warning_ticks) {
      if (s.lag_high_since_tick < 0) s.lag_high_since_tick = tick_;
      if (!s.lag_warned && tick_ - s.lag_high_since_tick >= after_ticks) {
        s.lag_warned = true;
        publish_event(event_t::KIND_WARNING, s.name, "",
                      "command lag of " + s.name + ": " + std::to_string(lag) + " ticks (its latest command answers tick " +
                          std::to_string(answered) + "), above run.lag_warning_ticks " +
                          std::to_string(run.lag_warning_ticks) + " for " + format_number(run.lag_warning_after_s) +
                          " s: its autonomy cannot keep up with this clock",
                      s.kin.position_m);
      }
    } else {
      if (s.lag_warned)
        publish_event(event_t::KIND_INFO, s.name, "",
                      "command lag of " + s.name + " back to " + std::to_string(lag) + " ticks", s.kin.position_m);
      s.lag_high_since_tick = -1;
      s.lag_warned = false;
    }
  }
}

bool Simulator::logger_behind(double now_s) {
  if (!config_.wait_for_logger || logger_lost_ || tick_ - logger_tick_ <= config_.logger_window_ticks) {
    logger_wait_begin_s_ = now_s;
    return false;
  }
  if (now_s - logger_wait_begin_s_ < config_.logger_timeout_s) return true;
  logger_lost_ = true;
  publish_event(event_t::KIND_WARNING, "", "logger",
                "the logger acknowledged no world state after tick " + std::to_string(logger_tick_) + " within " +
                    format_number(config_.logger_timeout_s) + " s; no longer waiting for it");
  return false;
}

double Simulator::poll_realtime(double now_s) {
  const double period_s = dt_s_ / speed_factor_;
  if (reset_wait_) {
    next_tick_due_s_ = now_s + period_s;
    reset_wait_ = false;
  }
  if (paused_ && pending_steps_ == 0) {
    if (now_s >= next_paused_publish_s_) {
      publish_world_state(true, now_s);
      next_paused_publish_s_ = now_s + config_.paused_republish_s;
    }
    return next_paused_publish_s_;
  }
  if (now_s < next_tick_due_s_) return next_tick_due_s_;
  step();
  last_world_publish_s_ = now_s;
  if (paused_ && pending_steps_ > 0 && --pending_steps_ == 0) next_paused_publish_s_ = now_s;
  next_tick_due_s_ += period_s;
  // A process that fell behind (suspended, overloaded) resumes at the normal
  // rate rather than racing through the backlog.
  if (now_s - next_tick_due_s_ > config_.realtime_max_lag_s) next_tick_due_s_ = now_s + period_s;
  return next_tick_due_s_;
}

void Simulator::request_stop(const std::string& reason) { end_run(reason); }

void Simulator::end_run(const std::string& reason) {
  if (phase_ == Phase::finished) return;
  end_reason_ = reason;
  if (!lost_ships_.empty())
    end_reason_ += "; NOT REPRODUCIBLE: continued without the autonomy of " + join(lost_ships_);
  for (const SimShip& s : ships_)
    if (!s.lag_ticks.empty())
      publish_event(event_t::KIND_INFO, s.name, "", format_lag_stats(lag_stats_of(s.lag_ticks)), s.kin.position_m);
  publish_event(event_t::KIND_RUN_END, "", "",
                end_reason_ + "; final tick " + std::to_string(tick_) + " (t = " + format_number(time_s()) + " s)");
  phase_ = Phase::finished;
  publish_heartbeat(heartbeat_t::STATE_STOPPING);
}

// ---------------------------------------------------------------- deterministic core

void Simulator::start() {
  if (phase_ != Phase::starting) return;
  phase_ = Phase::running;
  if (config_.no_autonomy) {
    std::vector<std::string> names;
    for (const SimShip& s : ships_)
      if (s.control == ControlMode::autonomous) names.push_back(s.name);
    if (!names.empty())
      publish_event(event_t::KIND_INFO, "", "",
                    "--no-autonomy: autonomous ships " + join(names) + " keep their initial course and speed");
  }
  // Tick 0 is the initial state; ships placed touching land or each other
  // are reported at once.
  TickContext ctx;
  ctx.tick = 0;
  ctx.t_s = 0.0;
  ctx.dt_s = dt_s_;
  ctx.environment = environment_;
  ctx.moving.assign(ships_.size(), 1);
  phase_collisions(ctx);
  phase_publish(ctx);
  publish_heartbeat(heartbeat_t::STATE_RUNNING);
}

bool Simulator::autonomy_drives(const SimShip& s) const {
  return s.control == ControlMode::autonomous && !config_.no_autonomy;
}

bool Simulator::waits_for(const SimShip& s) const {
  return scenario_.run.clock == ClockMode::lockstep && autonomy_drives(s) && !s.collided && !s.lost;
}

bool Simulator::commands_complete() const {
  for (const SimShip& s : ships_)
    if (waits_for(s) && s.last_command_tick != tick_) return false;
  return true;
}

std::vector<std::string> Simulator::missing_commands() const {
  std::vector<std::string> names;
  for (const SimShip& s : ships_)
    if (waits_for(s) && s.last_command_tick != tick_) names.push_back(s.name);
  return names;
}

std::vector<std::string> Simulator::not_ready_ships() const {
  std::vector<std::string> names;
  for (const SimShip& s : ships_)
    if (autonomy_drives(s) && !s.autonomy_ready) names.push_back(s.name);
  return names;
}

void Simulator::step() {
  if (phase_ == Phase::finished) return;
  if (phase_ == Phase::starting) start();
  measure_lag();
  TickContext ctx;
  ctx.tick = tick_ + 1;
  ctx.t_s = static_cast<double>(ctx.tick) * dt_s_;  // never accumulated: no drift
  ctx.dt_s = dt_s_;
  ctx.environment = environment_;
  for (const PhaseEntry& p : kPhases) (this->*p.run)(ctx);
}

// Phase 1 (thesis fig. 2.2 "Verarbeitung von Kommandos"): the command each
// ship follows during this step.
void Simulator::phase_commands(TickContext& ctx) {
  ctx.commands.resize(ships_.size());
  ctx.moving.resize(ships_.size());
  ctx.prev_position_m.resize(ships_.size());
  for (std::size_t i = 0; i < ships_.size(); ++i) {
    const SimShip& s = ships_[i];
    ctx.moving[i] = !s.collided;
    ctx.prev_position_m[i] = s.kin.position_m;
    ctx.commands[i] = autonomy_drives(s) && s.last_command ? *s.last_command : s.held;
  }
}

// Phase 2: eq. 2.14-2.19 for every ship whose dynamics still run.
void Simulator::phase_dynamics(TickContext& ctx) {
  for (std::size_t i = 0; i < ships_.size(); ++i) {
    if (!ctx.moving[i]) continue;
    SimShip& s = ships_[i];
    s.kin = step_ship(s.kin, ctx.commands[i], *s.vessel_class, ctx.environment, ctx.dt_s);
  }
  tick_ = ctx.tick;
}

// Phase 3 (thesis ch. 2.2.4): ship-land (and area border), ship-ship. The
// ships involved stop for good so that the situation stays visible; each
// new pair is reported once.
void Simulator::phase_collisions(TickContext& ctx) {
  std::vector<OrientedRect> rects(ships_.size());
  for (std::size_t i = 0; i < ships_.size(); ++i) {
    const SimShip& s = ships_[i];
    rects[i] = OrientedRect{s.kin.position_m, s.kin.heading_rad, s.vessel_class->length_m, s.vessel_class->beam_m};
  }
  std::vector<char> hit(ships_.size(), 0);
  for (std::size_t i = 0; i < ships_.size(); ++i) {
    if (!ctx.moving[i]) continue;  // a stopped ship cannot newly touch static land
    const SimShip& s = ships_[i];
    const bool left_area = land_.leaves_area(rects[i]);
    // Tick 0: the full test (a ship may be placed on land); later the
    // cheaper moving test (edges and the path since the last tick).
    const bool aground = !left_area && (ctx.prev_position_m.empty()
                                            ? land_.hits_land(rects[i])
                                            : land_.hits_land_moving(rects[i], ctx.prev_position_m[i]));
    if (!left_area && !aground) continue;
    hit[i] = 1;
    if (reported_collisions_.insert({s.name, "land"}).second)
      ctx.events.push_back(make_event(event_t::KIND_COLLISION, s.name, "land",
                                      left_area ? "left the water area (area border) at tick " + std::to_string(ctx.tick)
                                                : "ran aground at tick " + std::to_string(ctx.tick),
                                      s.kin.position_m, ctx.t_s));
  }
  for (const ShipPair& p : overlapping_pairs(rects)) {
    if (!ctx.moving[p.i] && !ctx.moving[p.j]) continue;  // both stopped: nothing new
    hit[p.i] = hit[p.j] = 1;
    const SimShip& a = ships_[p.i];
    const SimShip& b = ships_[p.j];
    if (reported_collisions_.insert({a.name, b.name}).second)
      ctx.events.push_back(make_event(event_t::KIND_COLLISION, a.name, b.name,
                                      "collision with " + b.name + " at tick " + std::to_string(ctx.tick),
                                      0.5 * (a.kin.position_m + b.kin.position_m), ctx.t_s));
  }
  for (std::size_t i = 0; i < ships_.size(); ++i) {
    if (!hit[i]) continue;
    SimShip& s = ships_[i];
    s.collided = true;
    s.kin.speed_mps = 0.0;
    s.kin.turn_rate_radps = 0.0;
  }
}

// Phase 4: scenario.environment_changes whose time has come (t_s <= tick dt).
void Simulator::phase_environment(TickContext& ctx) {
  std::string what;
  if (apply_due_environment_changes(ctx.t_s, &what))
    ctx.events.push_back(make_event(event_t::KIND_INFO, "", "", "environment: " + what, Vec2::Zero(), ctx.t_s));
}

bool Simulator::apply_due_environment_changes(double t_s, std::string* what) {
  const auto& changes = scenario_.environment_changes;
  const double tolerance_s = tol::kCeilSlack * dt_s_;  // a change at 1.0 s is due at tick 10 despite 10 * 0.1 != 1.0
  bool any = false;
  while (next_env_change_ < changes.size() && changes[next_env_change_].t_s <= t_s + tolerance_s) {
    const EnvironmentChange& c = changes[next_env_change_++];
    if (c.wind_mps) environment_.wind_mps = *c.wind_mps;
    if (c.current_mps) environment_.current_mps = *c.current_mps;
    if (c.sight_ratio) environment_.sight_ratio = *c.sight_ratio;
    if (what) *what += (what->empty() ? "" : "; ") + describe_change(c);
    any = true;
  }
  return any;
}

// Phase 5: the new world state, then the events of this tick.
void Simulator::phase_publish(TickContext& ctx) {
  bus_.publish(world_state(false));
  for (const event_t& e : ctx.events) bus_.publish(e);
}

std::optional<std::string> Simulator::end_condition() const {
  if (phase_ != Phase::running) return std::nullopt;
  if (tick_ >= final_tick_) return "duration " + format_number(scenario_.run.duration_s) + " s reached";
  if (scenario_.run.stop_when_goals_reached) {
    bool any = false, all_done = true;
    for (const SimShip& s : ships_) {
      if (!autonomy_drives(s)) continue;
      any = true;
      // A collided ship will never finish its task: it does not hold the run open.
      all_done = all_done && (s.task_done || s.collided);
    }
    if (any && all_done) return std::string("every autonomous ship finished its task (or collided)");
  }
  return std::nullopt;
}

// ---------------------------------------------------------------- messages

world_state_t Simulator::world_state(bool paused_flag) const {
  world_state_t m;
  m.utime = to_utime(time_s());
  m.run_id = config_.run_id;
  m.tick = tick_;
  m.paused = paused_flag;
  m.environment.wind_x_mps = environment_.wind_mps.x();
  m.environment.wind_y_mps = environment_.wind_mps.y();
  m.environment.current_x_mps = environment_.current_mps.x();
  m.environment.current_y_mps = environment_.current_mps.y();
  m.environment.sight_ratio = environment_.sight_ratio;
  for (const SimShip& s : ships_) {
    ship_state_t st;
    st.name = s.name;
    st.vessel_class = s.class_name;
    st.type = static_cast<int8_t>(s.vessel_class->type);
    st.length_m = s.vessel_class->length_m;
    st.beam_m = s.vessel_class->beam_m;
    st.x_m = s.kin.position_m.x();
    st.y_m = s.kin.position_m.y();
    st.heading_rad = s.kin.heading_rad;
    st.speed_mps = s.kin.speed_mps;
    st.turn_rate_radps = s.kin.turn_rate_radps;
    st.control_mode = static_cast<int8_t>(s.control);
    st.collided = s.collided;
    m.ships.push_back(st);
  }
  m.num_ships = static_cast<int32_t>(m.ships.size());
  return m;
}

void Simulator::publish_world_state(bool paused_flag, double now_s) {
  bus_.publish(world_state(paused_flag));
  last_world_publish_s_ = now_s;
}

event_t Simulator::make_event(int8_t kind, const std::string& ship, const std::string& other,
                              const std::string& text, const Vec2& where, double t_s) const {
  event_t e;
  e.utime = to_utime(t_s);
  e.run_id = config_.run_id;
  e.kind = kind;
  e.source = sim_channels::kProcessName;
  e.ship = ship;
  e.other = other;
  e.text = text;
  e.x_m = where.x();
  e.y_m = where.y();
  return e;
}

void Simulator::publish_event(int8_t kind, const std::string& ship, const std::string& other,
                              const std::string& text, const Vec2& where) {
  bus_.publish(make_event(kind, ship, other, text, where, time_s()));
}

void Simulator::publish_heartbeat(int8_t state) {
  heartbeat_state_ = state;
  heartbeat_t h;
  h.utime = to_utime(time_s());
  h.run_id = config_.run_id;
  h.process = sim_channels::kProcessName;
  h.state = state;
  h.tick = tick_;
  bus_.publish(h);
  next_heartbeat_s_ = last_poll_s_ + config_.heartbeat_period_s;
  publish_status();
}

void Simulator::publish_status() { bus_.publish(status()); }

int64_t Simulator::current_lag(const SimShip& s) const {
  const int64_t answered = s.last_command_tick >= 0 ? s.last_command_tick : s.driven_since_tick;
  return std::max<int64_t>(0, tick_ - answered);
}

sim_status_t Simulator::status() const {
  sim_status_t m{};
  m.utime = to_utime(time_s());
  m.run_id = config_.run_id;
  m.tick = tick_;
  m.clock_mode = scenario_.run.clock == ClockMode::lockstep ? sim_status_t::CLOCK_MODE_LOCKSTEP : sim_status_t::CLOCK_MODE_REALTIME;
  m.phase = phase_ == Phase::starting  ? sim_status_t::PHASE_STARTING
            : phase_ == Phase::running ? sim_status_t::PHASE_RUNNING
                                       : sim_status_t::PHASE_FINISHED;
  m.paused = paused_;
  m.speed_factor = speed_factor_;
  for (const SimShip& s : ships_) {
    ship_status_t st{};
    st.name = s.name;
    st.control_mode = static_cast<int8_t>(s.control);
    st.collided = s.collided;
    st.task = to_message(s.task, s.name, config_.run_id, m.utime);
    st.task_done = s.task_done;
    const bool driven = autonomy_drives(s) && phase_ != Phase::starting;
    st.lag_ticks = driven ? static_cast<int32_t>(std::min<int64_t>(current_lag(s), INT32_MAX)) : -1;
    st.max_lag_ticks = driven ? s.max_lag_ticks : -1;
    m.ships.push_back(st);
  }
  m.num_ships = static_cast<int32_t>(m.ships.size());
  return m;
}

SimShip* Simulator::find_ship_mut(const std::string& name) {
  for (SimShip& s : ships_)
    if (s.name == name) return &s;
  return nullptr;
}

const SimShip* Simulator::find_ship(const std::string& name) const {
  for (const SimShip& s : ships_)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace helmsman
