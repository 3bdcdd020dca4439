#include "tools/lib/run_log.h"
#include "common/channels.h"

#include "common/lcm_guard.h"
#include "common/messages.h"

#include "helmsman/planner_debug_t.hpp"
#include "helmsman/scenario_t.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

namespace helmsman {

namespace {

namespace fs = std::filesystem;

using channels::kCommandPrefix;
using channels::kPlannerDebugPrefix;
using channels::kRoutePrefix;
using channels::kTaskPrefix;

bool starts_with(const std::string& s, const char* prefix) {
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

// The LCM C reader (lcm_eventlog_read_next_event) scans for the event magic
// and silently returns "end of log" when it finds none, so a file that is not
// a log at all would read as an empty run. Check the first bytes ourselves to
// give a clear error instead.
void check_log_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw LogReadError(path + ": no such file");
  if (fs::is_directory(st)) throw LogReadError(path + ": is a directory, not an LCM log file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LogReadError(path + ": cannot open for reading: " + std::strerror(errno));
  unsigned char head[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::streamsize n = in.gcount();
  if (n == 0) throw LogReadError(path + ": empty file, not an LCM log");
  static const unsigned char kMagic[4] = {0xED, 0xA1, 0xDA, 0x01};  // big endian 0xEDA1DA01
  if (n < 4 || std::memcmp(head, kMagic, 4) != 0)
    throw LogReadError(path + ": not an LCM log file (no LCM event magic at the start)");
}

// One event of an LCM log file (the eventlog format: magic 0xEDA1DA01,
// event number, timestamp, channel length, data length, all big endian,
// then the channel and the data).
struct LogEvent {
  std::string channel;
  std::vector<uint8_t> data;
};

struct ScanStats {
  int64_t end = 0;            // file offset just after the last complete event
  int64_t skipped_bytes = 0;  // bytes between events that were no event (resynchronised over)
};

// What the scan does after an event: read on after it, stop, or (the event
// was on a known channel but did not decode) look for the next sync word
// inside it.
enum class Next { next, stop, rescan };

// Calls f(event) for every complete event until f returns Next::stop. Reads the
// file itself rather than with lcm_eventlog_read_next_event, which ends the
// whole log at the first event header it does not like: here a bad header
// (channel length outside [1, 1000), data length beyond the end of the
// file) is skipped, and reading goes on at the next sync word (the magic
// that starts every event). A last event cut off by a killed logger is
// the same as a bad header followed by no more sync word: everything before
// it has been delivered.
template <class F>
ScanStats for_each_event(const std::string& path, F&& f) {
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (!fp) throw LogReadError(path + ": cannot open as an LCM log: " + std::strerror(errno));
  struct Closer {
    std::FILE* fp;
    ~Closer() { std::fclose(fp); }
  } closer{fp};
  std::error_code ec;
  const auto file_size = static_cast<int64_t>(fs::file_size(path, ec));
  constexpr uint32_t kMagic = 0xEDA1DA01u;
  constexpr int32_t kMaxChannelLength = 1000;  // the limit lcm_eventlog_read_next_event applies
  constexpr int64_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;
  ScanStats st;
  int64_t pos = 0;  // offset of the next byte to read
  auto read_be = [&](int n, uint64_t& v) {
    v = 0;
    for (int i = 0; i < n; ++i) {
      const int c = std::getc(fp);
      if (c == EOF) return false;
      v = (v << 8) | static_cast<unsigned>(c);
    }
    pos += n;
    return true;
  };
  LogEvent ev;
  uint32_t window = 0;
  int64_t window_bytes = 0;  // bytes in `window` (< 4 right after a resync)
  int64_t gap_start = 0;     // where the bytes that are no event began
  while (true) {
    const int c = std::getc(fp);
    if (c == EOF) break;
    ++pos;
    window = (window << 8) | static_cast<unsigned>(c);
    if (++window_bytes < 4 || window != kMagic) continue;
    const int64_t magic_at = pos - 4;
    st.skipped_bytes += std::max<int64_t>(0, magic_at - gap_start);
    uint64_t eventnum = 0, timestamp = 0, channellen = 0, datalen = 0;  // the first two are not used
    const bool header = read_be(8, eventnum) && read_be(8, timestamp) && read_be(4, channellen) && read_be(4, datalen);
    const auto clen = static_cast<int32_t>(channellen);
    const auto dlen = static_cast<int32_t>(datalen);
    const bool sane = header && clen > 0 && clen < kMaxChannelLength && dlen >= 0 &&
                      magic_at + kHeaderBytes + clen + dlen <= file_size;
    bool complete = false;
    if (sane) {
      ev.channel.resize(static_cast<std::size_t>(clen));
      ev.data.resize(static_cast<std::size_t>(dlen));
      complete = std::fread(&ev.channel[0], 1, ev.channel.size(), fp) == ev.channel.size() &&
                 std::fread(ev.data.data(), 1, ev.data.size(), fp) == ev.data.size();
    }
    if (!complete) {
      // Not an event (or one cut off): look for the next sync word after this one.
      if (std::fseek(fp, static_cast<long>(magic_at + 1), SEEK_SET) != 0) break;
      pos = magic_at + 1;
      gap_start = magic_at;
      window = 0;
      window_bytes = 0;
      continue;
    }
    pos = magic_at + kHeaderBytes + clen + dlen;
    st.end = std::max(st.end, pos);
    gap_start = pos;
    window = 0;
    window_bytes = 0;
    const Next next = f(static_cast<const LogEvent&>(ev));
    if (next == Next::stop) return st;
    if (next == Next::rescan) {
      // Its header may have been corrupt too (a wrong data length swallows
      // the events after it): look for the next sync word inside it.
      if (std::fseek(fp, static_cast<long>(magic_at + 1), SEEK_SET) != 0) break;
      pos = magic_at + 1;
    }
  }
  // Bytes after the last event are trailing_bytes, not skipped ones.
  return st;
}

template <class M>
bool decode(const LogEvent& ev, M& msg) {
  return decode_checked(ev.data.data(), ev.data.size(), msg).empty();
}

// Pass 1: the run_id of the first SCENARIO, else of the first WORLD_STATE;
// empty if the file holds neither. Stops at the first SCENARIO, which the
// simulator publishes first, so this is cheap for real logs.
std::string default_run_id(const std::string& path) {
  std::string from_scenario, from_world_state;
  for_each_event(path, [&](const LogEvent& ev) {
    if (ev.channel == channels::kScenario) {
      scenario_t msg;
      if (decode(ev, msg)) {
        from_scenario = msg.run_id;
        return Next::stop;
      }
    } else if (from_world_state.empty() && ev.channel == channels::kWorldState) {
      world_state_t msg;
      if (decode(ev, msg)) from_world_state = msg.run_id;
    }
    return Next::next;
  });
  return !from_scenario.empty() ? from_scenario : from_world_state;
}

PlannedPath chosen_path(const planner_debug_t& msg) {
  PlannedPath p;
  p.ship = msg.ship;
  p.tick = msg.tick;
  p.utime = msg.utime;
  p.plan_valid = msg.plan_valid;
  for (const plan_node_t& n : msg.nodes) {
    if (!n.chosen) continue;
    PlanPoint q;
    q.t_s = n.t_s;
    q.position_m = Vec2(n.x_m, n.y_m);
    q.heading_rad = n.heading_rad;
    q.speed_mps = n.speed_mps;
    p.points.push_back(q);
  }
  // The chosen nodes form one chain from the root; ordering by time offset
  // gives root-first without relying on the node order of the tree.
  std::stable_sort(p.points.begin(), p.points.end(),
                   [](const PlanPoint& a, const PlanPoint& b) { return a.t_s < b.t_s; });
  return p;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "'" : ", '") + x + "'";
  return s.empty() ? "none" : s;
}

}  // namespace

std::vector<std::string> RunLog::ship_names() const {
  std::vector<std::string> names;
  for (const world_state_t& ws : world_states)
    for (const ship_state_t& s : ws.ships)
      if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
  return names;
}

int RunLog::nearest_state_index(double t_s) const {
  if (world_states.empty()) return -1;
  const auto it = std::lower_bound(
      world_states.begin(), world_states.end(), t_s,
      [](const world_state_t& ws, double t) { return utime_to_s(ws.utime) < t; });
  if (it == world_states.begin()) return 0;
  if (it == world_states.end()) return static_cast<int>(world_states.size()) - 1;
  const double after = utime_to_s(it->utime) - t_s;
  const double before = t_s - utime_to_s(std::prev(it)->utime);
  const auto i = static_cast<int>(it - world_states.begin());
  return before <= after ? i - 1 : i;
}

const route_t* RunLog::latest_route(const std::string& ship, bool valid_only) const {
  for (auto it = routes.rbegin(); it != routes.rend(); ++it)
    if (it->ship == ship && (it->valid || !valid_only)) return &*it;
  return nullptr;
}

const PlannedPath* RunLog::plan_near(const std::string& ship, int64_t tick) const {
  const PlannedPath* best = nullptr;
  int64_t best_d = 0;
  for (const PlannedPath& p : plans) {
    if (p.ship != ship) continue;
    const int64_t d = p.tick > tick ? p.tick - tick : tick - p.tick;
    if (!best || d < best_d || (d == best_d && p.tick < best->tick)) {
      best = &p;
      best_d = d;
    }
  }
  return best;
}

double RunLog::end_time_s() const {
  return world_states.empty() ? 0.0 : utime_to_s(world_states.back().utime);
}

RunLog read_run_log(const std::string& path, const RunLogOptions& options) {
  check_log_file(path);
  RunLog log;
  log.file = path;
  log.run_id = options.run_id.empty() ? default_run_id(path) : options.run_id;
  if (log.run_id.empty())
    throw LogReadError(path + ": no SCENARIO or WORLD_STATE message in the file");

  auto note_run = [&log](const std::string& id) {
    if (std::find(log.run_ids_seen.begin(), log.run_ids_seen.end(), id) == log.run_ids_seen.end())
      log.run_ids_seen.push_back(id);
  };
  // Ticks keyed for dedup and ordering: in lock-step mode the simulator
  // republishes the current tick while it waits for commands, and a
  // restarted publisher may repeat older ticks; the first copy is kept.
  std::map<int64_t, world_state_t> states;

  const ScanStats scan = for_each_event(path, [&](const LogEvent& ev) {
    ++log.num_log_events;
    bool bad = false;
    ++log.channel_counts[ev.channel];
    const std::string& ch = ev.channel;
    if (ch == channels::kScenario) {
      scenario_t msg;
      if (!decode(ev, msg)) {
        bad = true;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id && !log.scenario) log.scenario = from_message(msg);
      }
    } else if (ch == channels::kWorldState) {
      world_state_t msg;
      if (!decode(ev, msg)) {
        bad = true;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id) {
          if (states.count(msg.tick))
            ++log.num_republished_ticks;
          else
            states.emplace(msg.tick, std::move(msg));
        }
      }
    } else if (ch == channels::kEvents) {
      event_t msg;
      if (!decode(ev, msg)) {
        bad = true;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id) log.events.push_back(std::move(msg));
      }
    } else if (starts_with(ch, kRoutePrefix)) {
      route_t msg;
      if (!decode(ev, msg)) {
        bad = true;
      } else {
        note_run(msg.run_id);
        if (msg.ship.empty()) msg.ship = ch.substr(std::strlen(kRoutePrefix));
        if (msg.run_id == log.run_id) log.routes.push_back(std::move(msg));
      }
    } else if (starts_with(ch, kTaskPrefix)) {
      task_t msg;
      if (!decode(ev, msg)) {
        bad = true;
      } else {
        note_run(msg.run_id);
        if (msg.ship.empty()) msg.ship = ch.substr(std::strlen(kTaskPrefix));
        if (msg.run_id == log.run_id) log.tasks.push_back(std::move(msg));
      }
    } else if (options.load_plans && starts_with(ch, kPlannerDebugPrefix)) {
      planner_debug_t msg;
      if (!decode(ev, msg)) {
        bad = true;
      } else {
        note_run(msg.run_id);
        if (msg.ship.empty()) msg.ship = ch.substr(std::strlen(kPlannerDebugPrefix));
        if (msg.run_id == log.run_id) log.plans.push_back(chosen_path(msg));
      }
    } else if (starts_with(ch, kCommandPrefix)) {
      command_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.ship.empty()) msg.ship = ch.substr(std::strlen(kCommandPrefix));
        if (msg.run_id == log.run_id) log.commands.push_back(std::move(msg));
      }
    } else if (ch == channels::kControlHandover) {
      control_handover_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id)
          log.handovers.push_back({std::move(msg), states.empty() ? -1 : states.rbegin()->first});
      }
    }
    if (!bad) return Next::next;
    ++log.num_undecodable;
    return Next::rescan;
  });

  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!ec && static_cast<int64_t>(size) > scan.end) log.trailing_bytes = static_cast<int64_t>(size) - scan.end;
  log.num_skipped_bytes = scan.skipped_bytes;

  log.world_states.reserve(states.size());
  for (auto& [tick, ws] : states) log.world_states.push_back(std::move(ws));

  if (!log.scenario && log.world_states.empty())
    throw LogReadError(path + ": no SCENARIO or WORLD_STATE message of run '" + log.run_id +
                       "' (runs in the file: " + join(log.run_ids_seen) + ")");
  return log;
}

std::vector<std::string> read_warnings(const RunLog& log) {
  std::vector<std::string> w;
  if (log.trailing_bytes > 0)
    w.push_back(log.file + ": " + std::to_string(log.trailing_bytes) +
                " bytes after the last complete event ignored (log cut off?)");
  if (log.num_undecodable > 0)
    w.push_back(log.file + ": " + std::to_string(log.num_undecodable) +
                " events skipped: they did not decode or failed validation (malformed or other message types)");
  if (log.num_skipped_bytes > 0)
    w.push_back(log.file + ": " + std::to_string(log.num_skipped_bytes) +
                " bytes between events skipped (corrupt event header or data)");
  return w;
}

}  // namespace helmsman
