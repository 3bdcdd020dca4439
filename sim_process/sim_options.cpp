#include "sim_process/sim_options.h"

#include "common/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace helmsman {

namespace {

// A positive finite number filling the whole string.
std::optional<double> parse_positive(const std::string& s) {
  if (s.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(x) || x <= 0.0) return std::nullopt;
  return x;
}

}  // namespace

SimCliParse parse_sim_options(const std::vector<std::string>& args, const char* env_lcm_url) {
  SimCliParse r;
  SimCliOptions& o = r.options;
  auto fail = [&](const std::string& msg) {
    r.error = msg;
    return r;
  };
  CliSpec spec;
  spec.valued = {"--scenario", "--lcm-url",      "--run-id",         "--clock",
                 "--speed-factor", "--duration-s", "--on-autonomy-lost", "--autonomy-lost-s"};
  spec.flags = {"--help", "--no-autonomy", "--exit-with-parent", "--wait-for-logger"};
  spec.aliases = {{"-h", "--help"}};
  spec.once = true;
  std::optional<CliArgs> parsed;
  try {
    parsed.emplace(args, spec);
  } catch (const UsageError& e) {
    // --help anywhere wins over a mistake elsewhere on the line.
    for (const std::string& a : args)
      if (a == "--help" || a == "-h") {
        r.help = true;
        return r;
      }
    return fail(e.what());
  }
  const CliArgs& cli = *parsed;
  if (cli.flag("--help")) {
    r.help = true;
    return r;
  }
  if (!cli.positional().empty())
    return fail("unexpected argument '" + cli.positional().front() + "' (options start with --; see --help)");
  o.no_autonomy = cli.flag("--no-autonomy");
  o.wait_for_logger = cli.flag("--wait-for-logger");
  o.exit_with_parent = cli.flag("--exit-with-parent");
  // The checks in command-line order, so the first mistake is the one named.
  for (const std::string& name : cli.given()) {
    if (!cli.has(name)) continue;  // a flag
    const std::string v = cli.get(name, "");
    if (name == "--scenario") {
      if (v.empty()) return fail("--scenario: expected a file name, got ''");
      o.scenario_path = v;
    } else if (name == "--lcm-url") {
      if (v.empty()) return fail("--lcm-url: expected a URL such as udpm://239.255.76.67:7667?ttl=0, got ''");
      o.lcm_url = v;
    } else if (name == "--run-id") {
      if (v.empty()) return fail("--run-id: expected a non-empty id, got ''");
      o.run_id = v;
    } else if (name == "--clock") {
      if (v == "lockstep") o.clock = ClockMode::lockstep;
      else if (v == "realtime") o.clock = ClockMode::realtime;
      else return fail("--clock: expected 'lockstep' or 'realtime', got '" + v + "'");
    } else if (name == "--speed-factor") {
      o.speed_factor = parse_positive(v);
      if (!o.speed_factor) return fail("--speed-factor: expected a positive number, got '" + v + "'");
    } else if (name == "--autonomy-lost-s") {
      o.autonomy_lost_s = parse_positive(v);
      if (!o.autonomy_lost_s) return fail("--autonomy-lost-s: expected a positive number of seconds, got '" + v + "'");
    } else if (name == "--on-autonomy-lost") {
      if (v == "end") o.on_autonomy_lost = AutonomyLostPolicy::end_run;
      else if (v == "continue") o.on_autonomy_lost = AutonomyLostPolicy::continue_run;
      else return fail("--on-autonomy-lost: expected 'end' or 'continue', got '" + v + "'");
    } else if (name == "--duration-s") {
      o.duration_s = parse_positive(v);
      if (!o.duration_s) return fail("--duration-s: expected a positive number of seconds, got '" + v + "'");
    }
  }
  if (o.scenario_path.empty()) return fail("--scenario: required option missing (see --help)");
  if (o.run_id.empty()) return fail("--run-id: required option missing (see --help)");
  if (!cli.has("--lcm-url") && env_lcm_url) o.lcm_url = env_lcm_url;
  return r;
}

std::string sim_help_text() {
  return R"(sim_process: the Helmsman maritime traffic simulator (10 Hz, thesis ch. 2.2).

Usage: sim_process --scenario FILE --run-id ID [options]
  --scenario FILE        scenario YAML (scenarios/FORMAT.md)                  (required)
  --run-id ID            id stamped on every message; others are ignored      (required)
  --lcm-url URL          LCM provider URL (default: $LCM_DEFAULT_URL, else LCM's default)
  --no-autonomy          no autonomy processes: autonomous ships keep their initial course and speed
  --clock MODE           lockstep | realtime (overrides run.clock)
  --speed-factor X       sim seconds per wall second in realtime mode, > 0 (overrides run.speed_factor)
  --duration-s S         run length in sim seconds, > 0 (overrides run.duration_s)
  --autonomy-lost-s S    wall seconds without a HEARTBEAT after which an autonomy process is
                         lost, > 0 (overrides run.autonomy_lost_s)
  --on-autonomy-lost P   end | continue: what a lost autonomy process does to the run
                         (overrides run.on_autonomy_lost; continue marks the run not reproducible)
  --wait-for-logger      lock-step: never run more than 20 ticks ahead of the logger's acks
                         (helmsman_logger --ack-run-id), so the log is complete
  --exit-with-parent     stop (as on SIGTERM) when the starting process dies (the launcher uses it)
  --help                 this text

Example:
  sim_process --scenario scenarios/default.yaml --run-id r1 \
      --lcm-url 'udpm://239.255.76.67:24567?ttl=0' --clock lockstep

Clock: lockstep computes tick k+1 once every autonomous ship has sent its command
for tick k, however long that takes while its autonomy process is alive
(resending WORLD_STATE every run.command_resend_s, a WARNING "waiting for SHIP
since N s" every 5 s); realtime ticks every dt/speed_factor wall seconds.
Either clock: an autonomy process with no HEARTBEAT for run.autonomy_lost_s
(wall) is lost: an ERROR event, then the run ends (run.on_autonomy_lost: end)
or goes on without it, not reproducible any more (continue). Each ship's
command lag is measured every tick (WARNING above run.lag_warning_ticks for
run.lag_warning_after_s; statistics in an INFO event at the end).

Publishes:
  SCENARIO          scenario_t     at start and every second (wall)
  WORLD_STATE       world_state_t  every tick (tick 0 = initial state; utime = tick * dt)
  EVENTS            event_t        collisions, warnings, control changes, RUN_END, and the
                                   answer to every control message (CONTROL_ACCEPTED / _REJECTED)
  HEARTBEAT         heartbeat_t    process "sim_process", every second (wall)
  SIM_STATUS        sim_status_t   clock, ships' control, task and lag; with every heartbeat
Reads:
  COMMAND_<ship>    command_t           steering command answering a tick
  SIM_CONTROL       sim_control_t       pause, resume, step N, speed factor, stop, remove ship
  CONTROL_HANDOVER  control_handover_t  autonomous / manual / course keeping
  TASK_<ship>       task_t              a ship's new task (answered; its autonomy plans it)
  HEARTBEAT         heartbeat_t         READY/RUNNING of each ship's autonomy (before tick 0)
  EVENTS            event_t             KIND_TASK_DONE from an autonomy process

Exit status: 0 at the end of a run (duration, all tasks done, SIM_CONTROL stop,
SIGINT/SIGTERM), 2 on a bad option or scenario (or an --lcm-url whose port another
socket holds), 3 when the run ended because an autonomy process was lost, 4 when
it completed without a lost autonomy (--on-autonomy-lost continue: not
reproducible).
)";
}

void apply_overrides(const SimCliOptions& o, Scenario& sc) {
  if (o.clock) sc.run.clock = *o.clock;
  if (o.speed_factor) sc.run.speed_factor = *o.speed_factor;
  if (o.duration_s) sc.run.duration_s = *o.duration_s;
  if (o.autonomy_lost_s) sc.run.autonomy_lost_s = *o.autonomy_lost_s;
  if (o.on_autonomy_lost) sc.run.on_autonomy_lost = *o.on_autonomy_lost;
}

std::string describe_run(const Scenario& sc, const SimConfig& cfg, const std::string& lcm_url) {
  std::ostringstream os;
  const RunSettings& r = sc.run;
  os << "sim_process: scenario '" << sc.name << "' (" << sc.ships.size() << " ships), run_id " << cfg.run_id
     << ", lcm " << (lcm_url.empty() ? "(default)" : lcm_url) << ", clock "
     << (r.clock == ClockMode::lockstep ? "lockstep" : "realtime") << ", dt_s " << r.dt_s << ", duration_s "
     << r.duration_s << ", speed_factor " << r.speed_factor << ", stop_when_goals_reached "
     << (r.stop_when_goals_reached ? "true" : "false") << ", autonomy_lost_s " << r.autonomy_lost_s << ", on_autonomy_lost "
     << (r.on_autonomy_lost == AutonomyLostPolicy::end_run ? "end" : "continue")
     << ", command_resend_s " << r.command_resend_s << ", startup_timeout_s " << r.startup_timeout_s
     << (cfg.no_autonomy ? ", no autonomy" : "");
  return os.str();
}

}  // namespace helmsman
