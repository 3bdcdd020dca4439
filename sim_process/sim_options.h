// Command line of sim_process (parsed here so that main.cpp only wires and
// the parser can be tested).
#pragma once

#include "common/scenario.h"
#include "sim_process/simulator.h"

#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct SimCliOptions {
  std::string scenario_path;               // --scenario FILE (required)
  std::string lcm_url;                     // --lcm-url URL; default $LCM_DEFAULT_URL, empty = LCM's default
  std::string run_id;                      // --run-id ID (required, non-empty)
  bool no_autonomy = false;                // --no-autonomy
  bool wait_for_logger = false;            // --wait-for-logger: lock-step never outruns the logger
  bool exit_with_parent = false;           // --exit-with-parent: SIGTERM when the launcher dies
  std::optional<ClockMode> clock;          // --clock lockstep|realtime (overrides run.clock)
  std::optional<double> speed_factor;      // --speed-factor X, > 0 (overrides run.speed_factor)
  std::optional<double> duration_s;        // --duration-s S [s], > 0 (overrides run.duration_s)
  std::optional<double> autonomy_lost_s;   // --autonomy-lost-s S [s] wall, > 0 (overrides run.autonomy_lost_s)
  std::optional<AutonomyLostPolicy> on_autonomy_lost;  // --on-autonomy-lost end|continue (overrides run.on_autonomy_lost)
};

struct SimCliParse {
  bool help = false;    // --help given: print sim_help_text(), exit 0
  std::string error;    // one line naming the option and what is wrong; empty = ok
  SimCliOptions options;
};

// args: argv[1..]; accepts "--opt value" and "--opt=value". env_lcm_url: the
// value of $LCM_DEFAULT_URL (may be null), used when --lcm-url is absent.
SimCliParse parse_sim_options(const std::vector<std::string>& args, const char* env_lcm_url);

// --help: usage, an example and the channels read and written.
std::string sim_help_text();

// Applies --clock, --speed-factor, --duration-s and --on-autonomy-lost to scenario.run.
void apply_overrides(const SimCliOptions& options, Scenario& scenario);

// The effective run settings in one line (logged at start).
std::string describe_run(const Scenario& scenario, const SimConfig& config, const std::string& lcm_url);

}  // namespace helmsman
