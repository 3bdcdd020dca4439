#include "tools/lib/run_log.h"

#include "common/messages.h"

#include "helmsman/planner_debug_t.hpp"
#include "helmsman/scenario_t.hpp"

#include <lcm/lcm-cpp.hpp>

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

const char* const kScenarioChannel = "SCENARIO";
const char* const kWorldStateChannel = "WORLD_STATE";
const char* const kEventsChannel = "EVENTS";
const char* const kRoutePrefix = "ROUTE_";
const char* const kTaskPrefix = "TASK_";
const char* const kPlannerDebugPrefix = "PLANNER_DEBUG_";
const char* const kCommandPrefix = "COMMAND_";
const char* const kHandoverChannel = "CONTROL_HANDOVER";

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

// Calls f(event, end_offset) for every complete event until f returns false;
// end_offset is the file position just after the event. Returns the end
// offset of the last complete event that was read.
template <class F>
int64_t for_each_event(const std::string& path, F&& f) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw LogReadError(path + ": cannot open as an LCM log: " + std::strerror(errno));
  FILE* fp = log.getFilePtr();
  int64_t end = 0;
  // readNextEvent returns NULL at the end of the file and also on a short
  // read, i.e. a last event cut off by a killed logger: everything before it
  // has been delivered by then, which is the tolerance we want.
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    end = static_cast<int64_t>(std::ftell(fp));
    if (!f(*ev)) break;
  }
  return end;
}

template <class M>
bool decode(const lcm::LogEvent& ev, M& msg) {
  return ev.datalen >= 0 && msg.decode(ev.data, 0, ev.datalen) >= 0;
}

// Pass 1: the run_id of the first SCENARIO, else of the first WORLD_STATE;
// empty if the file holds neither. Stops at the first SCENARIO, which the
// simulator publishes first, so this is cheap for real logs.
std::string default_run_id(const std::string& path) {
  std::string from_scenario, from_world_state;
  for_each_event(path, [&](const lcm::LogEvent& ev) {
    if (ev.channel == kScenarioChannel) {
      scenario_t msg;
      if (decode(ev, msg)) {
        from_scenario = msg.run_id;
        return false;
      }
    } else if (from_world_state.empty() && ev.channel == kWorldStateChannel) {
      world_state_t msg;
      if (decode(ev, msg)) from_world_state = msg.run_id;
    }
    return true;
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

  const int64_t end = for_each_event(path, [&](const lcm::LogEvent& ev) {
    ++log.num_log_events;
    ++log.channel_counts[ev.channel];
    const std::string& ch = ev.channel;
    if (ch == kScenarioChannel) {
      scenario_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id && !log.scenario) log.scenario = from_message(msg);
      }
    } else if (ch == kWorldStateChannel) {
      world_state_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id) {
          if (states.count(msg.tick))
            ++log.num_republished_ticks;
          else
            states.emplace(msg.tick, std::move(msg));
        }
      }
    } else if (ch == kEventsChannel) {
      event_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id) log.events.push_back(std::move(msg));
      }
    } else if (starts_with(ch, kRoutePrefix)) {
      route_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.ship.empty()) msg.ship = ch.substr(std::strlen(kRoutePrefix));
        if (msg.run_id == log.run_id) log.routes.push_back(std::move(msg));
      }
    } else if (starts_with(ch, kTaskPrefix)) {
      task_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.ship.empty()) msg.ship = ch.substr(std::strlen(kTaskPrefix));
        if (msg.run_id == log.run_id) log.tasks.push_back(std::move(msg));
      }
    } else if (options.load_plans && starts_with(ch, kPlannerDebugPrefix)) {
      planner_debug_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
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
    } else if (ch == kHandoverChannel) {
      control_handover_t msg;
      if (!decode(ev, msg)) {
        ++log.num_undecodable;
      } else {
        note_run(msg.run_id);
        if (msg.run_id == log.run_id)
          log.handovers.push_back({std::move(msg), states.empty() ? -1 : states.rbegin()->first});
      }
    }
    return true;
  });

  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!ec && static_cast<int64_t>(size) > end) log.trailing_bytes = static_cast<int64_t>(size) - end;

  log.world_states.reserve(states.size());
  for (auto& [tick, ws] : states) log.world_states.push_back(std::move(ws));

  if (!log.scenario && log.world_states.empty())
    throw LogReadError(path + ": no SCENARIO or WORLD_STATE message of run '" + log.run_id +
                       "' (runs in the file: " + join(log.run_ids_seen) + ")");
  return log;
}

}  // namespace helmsman
