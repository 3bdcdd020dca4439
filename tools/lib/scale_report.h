// The scale benchmark's figures (tools/helmsman-bench-scale): one row per
// scenario run, read from and written to CSV, printed as a Markdown table and
// drawn as line charts against the number of ships (svg_plot.h).
//
// What the raw fields are, as the benchmark measures them:
//  - ticks, sim_s, wall_s: from the run's LCM log (log_run_stats): the
//    first and the last WORLD_STATE tick and the wall-clock receive times
//    the logger stamped on them, so start-up (scenario load, navmesh
//    generation, waiting for the autonomies) and the export after the run
//    are not counted.
//  - CPU: user + system seconds of each process over its whole life
//    (start-up included), summed over the autonomy processes.
//  - cycle p50 / p99: each autonomy prints its own at exit; p50 is the
//    median of the ships' medians, p99 the largest of the ships' p99s.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace helmsman {

struct ScaleRow {
  std::string setting;       // "sea" or "coast"
  int ships = 0;             // autonomous ships (= autonomy processes)
  long ticks = 0;            // lock-step ticks in the measured span
  double sim_s = 0;          // [s] sim time of the span
  double wall_s = 0;         // [s] wall time of the span
  double cycle_p50_ms = 0;   // [ms] median over ships of each ship's median cycle
  double cycle_p99_ms = 0;   // [ms] largest per-ship p99 cycle
  double cpu_autonomy_s = 0; // [s] user + sys of all autonomy processes
  double cpu_sim_s = 0;      // [s] user + sys of sim_process
  double cpu_logger_s = 0;   // [s] user + sys of the logger
  double log_bytes = 0;      // [B] size of run.lcmlog
  double pingpong_rtps = 0;  // [1/s] ping-pong round trips per second, same world-state size, same bus
  long world_state_bytes = 0;
  long command_bytes = 0;
  double cores = 2;          // CPU cores of the machine (for the CPU bound)

  double sim_per_wall() const { return wall_s > 0 ? sim_s / wall_s : 0; }
  double ticks_per_s() const { return wall_s > 0 ? ticks / wall_s : 0; }
  // [ms] CPU per tick: per autonomy process, and of the simulator / logger
  double autonomy_ms_per_ship_tick() const { return ships > 0 && ticks > 0 ? 1000 * cpu_autonomy_s / ships / ticks : 0; }
  double sim_ms_per_tick() const { return ticks > 0 ? 1000 * cpu_sim_s / ticks : 0; }
  double logger_ms_per_tick() const { return ticks > 0 ? 1000 * cpu_logger_s / ticks : 0; }
  // [1/s] the tick rate if every core were busy with this run and nothing else
  double cpu_bound_ticks_per_s() const;
  double log_mb_per_sim_hour() const { return sim_s > 0 ? log_bytes / 1e6 * 3600 / sim_s : 0; }
};

// CSV with a header line of the field names above, in that order.
std::string scale_csv(const std::vector<ScaleRow>& rows);
// Parses scale_csv's output (extra columns ignored). Throws
// std::invalid_argument naming the line and column on bad input.
std::vector<ScaleRow> parse_scale_csv(const std::string& text);

// A Markdown table: one row per run, the derived figures with units.
std::string scale_table(const std::vector<ScaleRow>& rows);

// Two charts against the number of ships, one series per setting: lock-step
// ticks per second (and each setting's ping-pong limit as a series of its own) and
// autonomy CPU per ship per tick. A standalone SVG document.
std::string scale_svg(const std::vector<ScaleRow>& rows, const std::string& title);

// The measured span of a run's LCM log: WORLD_STATE ticks, sim time and the
// wall time between the logger's receive stamps; bytes of the whole log and
// of PLANNER_DEBUG_* messages; counts of EVENTS warnings (e.g. a command
// timeout, which stalls a lock-step run), collisions and goals reached. Throws std::runtime_error when the file cannot
// be read or holds no WORLD_STATE.
struct LogRunStats {
  long first_tick = 0, last_tick = 0;
  double sim_s = 0, wall_s = 0;
  double bytes = 0, planner_debug_bytes = 0;
  long warnings = 0, collisions = 0, goals_reached = 0;
};
LogRunStats log_run_stats(const std::string& path);

}  // namespace helmsman
