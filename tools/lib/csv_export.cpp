#include "tools/lib/csv_export.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace helmsman {

const char* const kCsvHeader = "t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided";

std::string format_double(double v) {
  // Plain shortest to_chars picks scientific whenever it is shorter, which
  // prints 100000 m as "1e+05"; positions and times read better positional.
  // Both forms are shortest round-trip, so the choice only affects looks.
  // 24 chars hold any scientific double; the positional range below needs at
  // most 15 integer digits + '.' + 21 fraction digits + sign.
  char buf[64];
  const double a = std::fabs(v);
  const bool positional = v == 0.0 || (std::isfinite(v) && a >= 1e-4 && a < 1e15);
  const auto res = positional ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                              : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace {

// Ship names are identifiers in every scenario we write, but a name with a
// comma or quote would break the columns: quote it as RFC 4180 says.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace

void write_csv(const RunLog& log, std::ostream& out) {
  out << kCsvHeader << '\n';
  for (const world_state_t& ws : log.world_states) {
    const std::string t = format_double(utime_to_s(ws.utime));
    for (const ship_state_t& s : ws.ships) {
      out << t << ',' << csv_field(s.name) << ',' << format_double(s.x_m) << ','
          << format_double(s.y_m) << ',' << format_double(s.heading_rad) << ','
          << format_double(s.speed_mps) << ',' << to_string(static_cast<VesselType>(s.type)) << ','
          << format_double(s.length_m) << ',' << format_double(s.beam_m) << ','
          << (s.collided ? '1' : '0') << '\n';
    }
  }
}

std::string to_csv(const RunLog& log) {
  std::ostringstream out;
  write_csv(log, out);
  return out.str();
}

}  // namespace helmsman
