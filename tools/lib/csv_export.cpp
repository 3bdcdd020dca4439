#include "tools/lib/csv_export.h"

#include "common/geometry.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace helmsman {

const char* const kCsvHeader =
    "t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided,"
    "control_mode,commanded_course_rad,commanded_speed_mps";
const char* const kEventsCsvHeader = "t_s,kind,ship,other,rule,source,text,x_m,y_m";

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

std::string control_mode_word(int8_t mode) {
  switch (mode) {
    case ship_state_t::CONTROL_AUTONOMOUS:
    case ship_state_t::CONTROL_MANUAL:
    case ship_state_t::CONTROL_COURSE_KEEPING:
      return to_string(static_cast<ControlMode>(mode));
  }
  return std::to_string(mode);
}

// What commanded_motions tracks of one ship while it walks the ticks.
struct ShipTrack {
  bool seen = false;
  int8_t mode = -1;
  bool first_stretch = true;     // in the mode it started the run in
  int64_t entry_tick = 0;        // first tick of the current mode
  CommandedMotion held;          // course and speed at the mode's entry
  ship_state_t last;             // state of the latest tick so far
  std::map<int64_t, std::pair<double, double>> motion_at;  // tick -> (heading, speed)
  std::map<int64_t, const command_t*> commands;            // first command per answered tick
  std::vector<const LoggedHandover*> handovers;            // to manual, log order
};

}  // namespace

std::string event_kind_name(int8_t kind) {
  switch (kind) {
    case event_t::KIND_INFO: return "info";
    case event_t::KIND_WARNING: return "warning";
    case event_t::KIND_ERROR: return "error";
    case event_t::KIND_COLLISION: return "collision";
    case event_t::KIND_GOAL_REACHED: return "goal_reached";
    case event_t::KIND_SITUATION_START: return "situation_start";
    case event_t::KIND_SITUATION_END: return "situation_end";
    case event_t::KIND_ROUTE_FAILED: return "route_failed";
    case event_t::KIND_TASK_DONE: return "task_done";
    case event_t::KIND_RUN_END: return "run_end";
    case event_t::KIND_NO_VALID_PLAN: return "no_valid_plan";
    case event_t::KIND_SHIP_REMOVED: return "ship_removed";
    case event_t::KIND_CONTROL_CHANGED: return "control_changed";
    case event_t::KIND_CONTROL_ACCEPTED: return "control_accepted";
    case event_t::KIND_CONTROL_REJECTED: return "control_rejected";
  }
  return std::to_string(kind);
}

std::vector<std::vector<CommandedMotion>> commanded_motions(const RunLog& log) {
  std::map<std::string, ShipTrack> tracks;
  for (const command_t& c : log.commands) tracks[c.ship].commands.emplace(c.tick, &c);
  for (const LoggedHandover& h : log.handovers)
    if (h.msg.mode == ship_state_t::CONTROL_MANUAL) tracks[h.msg.ship].handovers.push_back(&h);

  auto clamped = [&log](const ship_state_t& s, double course_rad, double speed_mps) {
    CommandedMotion m;
    m.course_rad = normalize_angle(course_rad);
    m.speed_mps = speed_mps;
    if (log.scenario) {
      const auto c = log.scenario->classes.find(s.vessel_class);
      if (c != log.scenario->classes.end())
        m.speed_mps = std::clamp(speed_mps, c->second.v_min_mps, c->second.v_max_mps);
    }
    return m;
  };

  std::vector<std::vector<CommandedMotion>> out;
  out.reserve(log.world_states.size());
  // A command answering the last state is never applied (the run ends), and
  // whether it is in the log at all is a race with RUN_END: the last row
  // shows the command in force before it, so lock-step runs give the same
  // file every time.
  const int64_t last_tick = log.world_states.empty() ? 0 : log.world_states.back().tick;
  for (const world_state_t& ws : log.world_states) {
    std::vector<CommandedMotion>& row = out.emplace_back();
    for (const ship_state_t& s : ws.ships) {
      ShipTrack& t = tracks[s.name];
      if (!t.seen || s.control_mode != t.mode) {
        // The simulator holds what the ship did when the mode changed: the
        // state it had published last, or its first state.
        const ship_state_t& base = t.seen ? t.last : s;
        t.first_stretch = !t.seen;
        t.held = clamped(s, base.heading_rad, base.speed_mps);
        t.entry_tick = ws.tick;
        t.mode = s.control_mode;
        t.seen = true;
      }
      CommandedMotion m = t.held;
      if (s.control_mode == ship_state_t::CONTROL_AUTONOMOUS) {
        // A command answering the tick before the handover is still taken.
        const int64_t oldest = t.first_stretch ? std::numeric_limits<int64_t>::min() : t.entry_tick - 1;
        const auto it = t.commands.upper_bound(ws.tick == last_tick ? ws.tick - 1 : ws.tick);
        if (it != t.commands.begin() && std::prev(it)->first >= oldest) {
          const command_t& c = *std::prev(it)->second;
          m = clamped(s, c.psi_target_rad, c.v_target_mps);
        }
      } else if (s.control_mode == ship_state_t::CONTROL_MANUAL) {
        const LoggedHandover* last = nullptr;
        for (const LoggedHandover* h : t.handovers)
          if (h->after_tick <= ws.tick) last = h;
        // The handover that started this stretch came after the state before it;
        // one logged after this tick's state steers from this tick on.
        if (last && last->after_tick >= t.entry_tick - 1) {
          const auto then = t.motion_at.find(last->after_tick);
          const double heading = then != t.motion_at.end() ? then->second.first : s.heading_rad;
          const double speed = then != t.motion_at.end() ? then->second.second : s.speed_mps;
          m = clamped(s, std::isfinite(last->msg.course_rad) ? last->msg.course_rad : heading,
                      std::isfinite(last->msg.speed_mps) ? last->msg.speed_mps : speed);
        }
      }
      row.push_back(m);
      t.last = s;
      t.motion_at[ws.tick] = {s.heading_rad, s.speed_mps};
    }
  }
  return out;
}

void write_csv(const RunLog& log, std::ostream& out) {
  out << kCsvHeader << '\n';
  const auto commanded = commanded_motions(log);
  for (size_t i = 0; i < log.world_states.size(); ++i) {
    const world_state_t& ws = log.world_states[i];
    const std::string t = format_double(utime_to_s(ws.utime));
    for (size_t j = 0; j < ws.ships.size(); ++j) {
      const ship_state_t& s = ws.ships[j];
      out << t << ',' << csv_field(s.name) << ',' << format_double(s.x_m) << ','
          << format_double(s.y_m) << ',' << format_double(s.heading_rad) << ','
          << format_double(s.speed_mps) << ',' << to_string(static_cast<VesselType>(s.type)) << ','
          << format_double(s.length_m) << ',' << format_double(s.beam_m) << ','
          << (s.collided ? '1' : '0') << ',' << control_mode_word(s.control_mode) << ',';
      const CommandedMotion& m = commanded[i][j];
      out << format_double(m.course_rad) << ',' << format_double(m.speed_mps) << '\n';
    }
  }
}

void write_events_csv(const RunLog& log, std::ostream& out) {
  out << kEventsCsvHeader << '\n';
  for (const event_t& e : log.events) {
    out << format_double(utime_to_s(e.utime)) << ',' << event_kind_name(e.kind) << ',' << csv_field(e.ship) << ','
        << csv_field(e.other) << ',' << csv_field(e.rule) << ',' << csv_field(e.source) << ','
        << csv_field(e.text) << ',' << format_double(e.x_m) << ',' << format_double(e.y_m) << '\n';
  }
}

std::string to_events_csv(const RunLog& log) {
  std::ostringstream out;
  write_events_csv(log, out);
  return out.str();
}

std::string to_csv(const RunLog& log) {
  std::ostringstream out;
  write_csv(log, out);
  return out.str();
}

}  // namespace helmsman
