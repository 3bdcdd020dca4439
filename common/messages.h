// Conversions between the scenario model and its LCM messages, so that every
// process except the simulator learns the world from the bus alone.
#pragma once

#include "common/scenario.h"

#include "helmsman/polygon_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/task_t.hpp"

#include <cstdint>
#include <string>

namespace helmsman {

// Sim time <-> utime [us] as carried by every message.
inline int64_t to_utime(double t_s) { return static_cast<int64_t>(t_s * 1e6 + (t_s >= 0 ? 0.5 : -0.5)); }
inline double to_seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

polygon_t to_message(const Polygon& poly);
Polygon from_message(const polygon_t& msg);

task_t to_message(const Task& task, const std::string& ship, const std::string& run_id, int64_t utime);
Task from_message(const task_t& msg);

// Everything of the scenario that other processes need (not the run settings
// other than dt, not the expectations).
scenario_t to_message(const Scenario& scenario, const std::string& run_id, int64_t utime);
Scenario from_message(const scenario_t& msg);

}  // namespace helmsman
