// Faults of the real processes over loopback, checked from the log and the
// exit codes: a stopped autonomy process (lock-step waits, bit-for-bit the
// same result), a killed one (the run ends, or goes on marked not
// reproducible), one restarted by hand (it rejoins), a killed simulator (the
// others exit by themselves), and real time under CPU load (the command lag
// stays bounded).
#include "process_harness.h"

#include "common/lag_stats.h"
#include "tools/lib/csv_export.h"
#include "tools/lib/run_log.h"
#include "tools/lib/run_summary.h"

#include "helmsman/event_t.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <csignal>
#include <regex>
#include <thread>

using namespace helmsman;
using namespace helmsman::test;

namespace {

const std::string kCase = "scenarios/evaluation/case_5_1_09_rule14.yaml";  // own (autonomous) meets other head-on

RunOptions own_autonomy(std::vector<std::string> sim_args) {
  RunOptions o;
  o.autonomous_ships = {"own"};
  o.sim_args = std::move(sim_args);
  o.timeout = std::chrono::seconds(300);
  return o;
}

std::vector<event_t> events_of(const RunLog& log, int8_t kind) {
  std::vector<event_t> out;
  for (const event_t& e : log.events)
    if (e.kind == kind) out.push_back(e);
  return out;
}

bool any_text(const std::vector<event_t>& events, const std::string& part) {
  for (const event_t& e : events)
    if (e.text.find(part) != std::string::npos) return true;
  return false;
}

std::optional<LagStats> lag_of(const RunLog& log, const std::string& ship) {
  for (const event_t& e : events_of(log, event_t::KIND_INFO))
    if (e.ship == ship && e.source == "sim_process")
      if (auto s = parse_lag_stats(e.text)) return s;
  return std::nullopt;
}

}  // namespace

TEST_CASE("an autonomy process stopped for 7 s is waited for: trajectories are byte-identical",
          "[integration][faults][determinism]") {
  const std::vector<std::string> args{"--duration-s", "40"};
  const RunResult quiet = run_scenario(source(kCase), "sigstop_quiet", own_autonomy(args));
  REQUIRE(quiet.sim_exit == 0);

  RunOptions o = own_autonomy(args);
  int64_t stopped_at = -1;
  o.during = [&](const RunningProcesses& live) {
    stopped_at = wait_for_tick(live.url, live.run_id, 100, std::chrono::seconds(120));
    kill(live.autonomy_pids.at("own"), SIGSTOP);
    std::this_thread::sleep_for(std::chrono::seconds(7));  // longer than the old 5 s command timeout
    kill(live.autonomy_pids.at("own"), SIGCONT);
  };
  const RunResult stopped = run_scenario(source(kCase), "sigstop_stopped", o);
  REQUIRE(stopped_at >= 100);
  REQUIRE(stopped.sim_exit == 0);
  CHECK(stopped.autonomy_exits == std::vector<int>{0});

  const RunLog a = read_run_log(quiet.log_file);
  const RunLog b = read_run_log(stopped.log_file);
  REQUIRE(b.world_states.size() == 401);
  const std::string csv_a = to_csv(a);
  CHECK(csv_a.size() > 10000);
  CHECK(csv_a == to_csv(b));
  // The wait was reported, nothing else went wrong.
  const auto warnings = events_of(b, event_t::KIND_WARNING);
  CHECK(any_text(warnings, "waiting for own since 5 s"));
  CHECK(events_of(b, event_t::KIND_ERROR).empty());
  CHECK(events_of(a, event_t::KIND_WARNING).empty());
  REQUIRE(lag_of(b, "own"));
  CHECK(lag_of(b, "own")->max_ticks == 0);  // lock-step: every command answered the tick it was applied to
}

TEST_CASE("kill -9 of an autonomy process ends the run with an ERROR and exit code 3",
          "[integration][faults]") {
  RunOptions o = own_autonomy({"--autonomy-lost-s", "3"});
  o.during = [](const RunningProcesses& live) {
    REQUIRE(wait_for_tick(live.url, live.run_id, 50, std::chrono::seconds(120)) >= 50);
    kill(live.autonomy_pids.at("own"), SIGKILL);
  };
  const RunResult r = run_scenario(source(kCase), "autonomy_killed", o);
  CHECK(r.sim_exit == 3);
  CHECK(r.autonomy_exits == std::vector<int>{128 + SIGKILL});
  CHECK(r.logger_exit == 0);
  const RunLog log = read_run_log(r.log_file);
  const auto errors = events_of(log, event_t::KIND_ERROR);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].ship == "own");
  CHECK(errors[0].text.find("the autonomy process of own is lost") != std::string::npos);
  const auto ends = events_of(log, event_t::KIND_RUN_END);
  REQUIRE(ends.size() == 1);
  CHECK(ends[0].text.find("the autonomy of own was lost") != std::string::npos);
  CHECK(log.world_states.back().tick < 3000);
}

TEST_CASE("with --on-autonomy-lost continue the run goes on and says it is not reproducible (exit 4)",
          "[integration][faults]") {
  RunOptions o = own_autonomy({"--autonomy-lost-s", "3", "--on-autonomy-lost", "continue", "--duration-s", "30"});
  o.during = [](const RunningProcesses& live) {
    REQUIRE(wait_for_tick(live.url, live.run_id, 50, std::chrono::seconds(120)) >= 50);
    kill(live.autonomy_pids.at("own"), SIGKILL);
  };
  const RunResult r = run_scenario(source(kCase), "autonomy_killed_continue", o);
  CHECK(r.sim_exit == 4);
  const RunLog log = read_run_log(r.log_file);
  CHECK(log.world_states.back().tick == 300);
  const RunSummary s = summarize(log);
  CHECK_FALSE(s.reproducible);
  const std::string text = format_summary(s);
  CHECK(text.find("NOT REPRODUCIBLE: ") != std::string::npos);
  CHECK(text.find("ERROR at ") != std::string::npos);
}

TEST_CASE("an autonomy process restarted by hand for a running ship rejoins the run",
          "[integration][faults]") {
  RunOptions o = own_autonomy({"--duration-s", "40"});
  std::vector<ChildProcess> restarted;
  o.during = [&](const RunningProcesses& live) {
    REQUIRE(wait_for_tick(live.url, live.run_id, 100, std::chrono::seconds(120)) >= 100);
    kill(live.autonomy_pids.at("own"), SIGTERM);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    restarted.emplace_back(std::vector<std::string>{bin("autonomy_process"), "--ship", "own", "--run-id", live.run_id,
                                                    "--lcm-url", live.url},
                           fresh_run_dir("rejoin_restarted") + "/autonomy_own.log");
  };
  const RunResult r = run_scenario(source(kCase), "rejoin", o);
  CHECK(r.sim_exit == 0);
  CHECK(r.autonomy_exits == std::vector<int>{0});
  REQUIRE(restarted.size() == 1);
  CHECK(restarted[0].wait(std::chrono::seconds(10)) == 0);  // it took part until RUN_END
  const RunLog log = read_run_log(r.log_file);
  REQUIRE(log.world_states.size() == 401);
  for (size_t i = 0; i < log.world_states.size(); ++i) REQUIRE(log.world_states[i].tick == static_cast<int64_t>(i));
  CHECK(events_of(log, event_t::KIND_ERROR).empty());
  // Lock-step could only complete the run with the new process's commands:
  // each tick was applied with the command that answered it.
  REQUIRE(lag_of(log, "own"));
  CHECK(lag_of(log, "own")->samples == 400);
  CHECK(lag_of(log, "own")->max_ticks == 0);
}

TEST_CASE("after kill -9 of the simulator the autonomy process and the logger exit by themselves",
          "[integration][faults]") {
  RunOptions o = own_autonomy({"--duration-s", "200"});
  o.autonomy_args = {"--sim-lost-s", "2"};
  o.logger_args = {"--sim-lost-s", "4"};  // longer than the autonomy's: its ERROR event is logged
  o.after_sim_wait = std::chrono::milliseconds(30000);
  o.during = [](const RunningProcesses& live) {
    REQUIRE(wait_for_tick(live.url, live.run_id, 50, std::chrono::seconds(120)) >= 50);
    kill(live.sim_pid, SIGKILL);
  };
  const RunResult r = run_scenario(source(kCase), "sim_killed", o);
  CHECK(r.sim_exit == 128 + SIGKILL);
  CHECK(r.autonomy_exits == std::vector<int>{1});
  CHECK(r.logger_exit == 1);
  CHECK(read_file(r.dir + "/autonomy_own.log").find("no heartbeat from sim_process") != std::string::npos);
  CHECK(read_file(r.dir + "/logger.log").find("no heartbeat from sim_process") != std::string::npos);
  const RunLog log = read_run_log(r.log_file);
  CHECK(log.trailing_bytes == 0);
  CHECK(log.world_states.size() >= 50);
  CHECK(any_text(events_of(log, event_t::KIND_ERROR), "no heartbeat from sim_process"));
}

TEST_CASE("real time under CPU load: the autonomy plans on the newest state, the lag stays bounded",
          "[integration][faults][realtime]") {
  // Two busy loops (one per core of the CI machine), bounded by `timeout`
  // should the test die, stopped by the test after the run.
  std::vector<ChildProcess> load;
  const std::string dir = fresh_run_dir("realtime_load");
  for (int i = 0; i < 2; ++i)
    load.emplace_back(std::vector<std::string>{"/usr/bin/timeout", "120", "/bin/sh", "-c", "while :; do :; done"},
                      dir + "/load.log");
  // The default scenario's three autonomous ships at 4x: a loaded cycle of
  // theirs takes longer than the 25 ms of wall time per tick.
  const double speed_factor = 4.0;
  RunOptions o;
  o.autonomous_ships = {"alpha", "bravo", "echo"};
  o.sim_args = {"--clock", "realtime", "--speed-factor", "4", "--duration-s", "60"};
  const RunResult r = run_scenario(source("scenarios/default.yaml"), "realtime_load", o);
  for (ChildProcess& l : load) l.terminate();
  REQUIRE(r.sim_exit == 0);
  const RunLog log = read_run_log(r.log_file);
  for (const std::string& ship : o.autonomous_ships) {
    const std::optional<LagStats> lag = lag_of(log, ship);
    REQUIRE(lag);
    // The bound from the autonomy's own worst cycle: a command answers a
    // state at most one cycle old, computed in at most one cycle, plus slack
    // for delivery. A backlog (answering every queued state in order) grows
    // with the run instead, to hundreds of ticks by the last quarter. The
    // mean over the last quarter is checked: on a machine this loaded one
    // process may not be scheduled for a second or two, a spike the maximum
    // shows but a backlog does not need.
    const std::string out = read_file(r.dir + "/autonomy_" + ship + ".log");
    std::smatch m;
    REQUIRE(std::regex_search(out, m, std::regex("worst ([0-9.]+) ms")));
    const double worst_ms = std::stod(m[1]);
    const double tick_ms = 100.0 / speed_factor;
    const int64_t bound = 2 * static_cast<int64_t>(std::ceil(worst_ms / tick_ms)) + 10;
    INFO(ship << " lag: mean " << lag->mean_ticks << ", p95 " << lag->p95_ticks << ", max " << lag->max_ticks
              << ", last quarter mean " << lag->last_quarter_mean_ticks << " max " << lag->last_quarter_max_ticks
              << " ticks; worst cycle " << worst_ms
              << " ms; bound " << bound);
    CHECK(lag->samples > 400);
    CHECK(lag->last_quarter_mean_ticks <= static_cast<double>(bound));
  }
}
