// CSV export of a recorded run.
//
// Trajectories (trajectories.csv): one row per ship per tick, ships in
// world-state order, header
//   t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided,
//   control_mode,commanded_course_rad,commanded_speed_mps
// t_s = utime / 1e6; type is the word of to_string(VesselType); collided 0/1;
// control_mode the word of to_string(ControlMode). The last three columns came
// later than the others and stay last, so readers of the first ten keep
// working. commanded_* is what the simulator steers the ship towards from this
// tick on (see commanded_at), course in the heading's convention (0 = east,
// counter-clockwise, (-pi, pi]), speed clamped to the class limits as the
// dynamics clamp it.
//
// Events (events.csv): one row per EVENTS message of the run, log order,
// header
//   t_s,kind,ship,other,rule,source,text,x_m,y_m
// kind is the word of event_kind_name.
//
// Numbers are printed in the shortest form that parses back to the same
// double, so two identical runs give byte-identical files. Text fields with a
// comma, quote or line break are quoted as RFC 4180 says.
#pragma once

#include "tools/lib/run_log.h"

#include <ostream>
#include <string>
#include <vector>

namespace helmsman {

// The header lines, without the newline.
extern const char* const kCsvHeader;
extern const char* const kEventsCsvHeader;

// Shortest text that round-trips to exactly `v` (std::to_chars): positional
// ("0.1", "1234.5", "100000") for 1e-4 <= |v| < 1e15 and zero, scientific
// ("1e-07", "2.5e+20") otherwise; "nan", "inf", "-inf" for non-finite values.
std::string format_double(double v);

// Lower-case word of an event_t::KIND_* ("collision", "situation_start",
// "control_changed", ...); the number for an unknown kind.
std::string event_kind_name(int8_t kind);

// The course and speed the simulator steers one ship towards at one tick.
struct CommandedMotion {
  double course_rad = 0.0;  // [rad] normalized to (-pi, pi]
  double speed_mps = 0.0;   // [m/s] clamped to the class limits
};

// Per row of world_states[i].ships[j] (same shape), the commanded motion, as
// the simulator works it out (sim_process/simulator.cpp):
//  - autonomous: the latest COMMAND_<ship> answering a tick <= this one and
//    not older than the tick the ship entered autonomous control; before
//    one arrives, the course and speed the ship had when it entered the mode;
//  - manual: the last CONTROL_HANDOVER to manual logged before the next
//    tick's state, i.e. the order the simulator applies from this tick on (a
//    NaN course or speed: the one the ship had then); a ship manual from the
//    start holds its initial course and speed until the first order. An order
//    that starts manual control shows from the first manual row on;
//  - course keeping: the course and speed the ship had when it entered the
//    mode (its state at the tick before, or its first state).
// Ship speeds are clamped with the scenario's class limits when the log has
// the scenario and the class; otherwise unclamped.
std::vector<std::vector<CommandedMotion>> commanded_motions(const RunLog& log);

// Writes the header and all rows, "\n" line ends.
void write_csv(const RunLog& log, std::ostream& out);
std::string to_csv(const RunLog& log);

void write_events_csv(const RunLog& log, std::ostream& out);
std::string to_events_csv(const RunLog& log);

}  // namespace helmsman
