// CSV export of a run's ship tracks: one row per ship per tick, ships in
// world-state order, header
//   t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided
// t_s = utime / 1e6; type is the word of to_string(VesselType); collided 0/1.
// Numbers are printed in the shortest form that parses back to the same
// double, so two identical runs give byte-identical files.
#pragma once

#include "tools/lib/run_log.h"

#include <ostream>
#include <string>

namespace helmsman {

// The header line, without the newline.
extern const char* const kCsvHeader;

// Shortest text that round-trips to exactly `v` (std::to_chars): positional
// ("0.1", "1234.5", "100000") for 1e-4 <= |v| < 1e15 and zero, scientific
// ("1e-07", "2.5e+20") otherwise; "nan", "inf", "-inf" for non-finite values.
std::string format_double(double v);

// Writes the header and all rows, "\n" line ends.
void write_csv(const RunLog& log, std::ostream& out);
std::string to_csv(const RunLog& log);

}  // namespace helmsman
