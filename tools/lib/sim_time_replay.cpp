#include "tools/lib/sim_time_replay.h"
#include "common/channels.h"

#include "common/control_ack.h"

#include "helmsman/event_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/world_state_t.hpp"
#include "common/messages.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace helmsman {

namespace {
using channels::kRoutePrefix;
using channels::kScenario;
using channels::kSimControl;
using channels::kWorldState;
using channels::kEvents;
const char* const kReplaySource = "helmsman_replay";

// For the answers' texts: "2" (a factor), "12.3 s" (a utime).
std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
std::string format_seconds(int64_t utime) { return format_number(to_seconds(utime)) + " s"; }

template <typename T>
bool decode_event(const lcm::LogEvent& ev, T& msg) {
  return ev.datalen > 0 && msg.decode(ev.data, 0, ev.datalen) == ev.datalen;
}
}  // namespace

ReplayLog load_replay_log(const std::string& path, const std::string& run_id) {
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
    unsigned char head[4] = {0, 0, 0, 0};
    in.read(reinterpret_cast<char*>(head), 4);
    if (in.gcount() != 4 || head[0] != 0xED || head[1] != 0xA1 || head[2] != 0xDA || head[3] != 0x01)
      throw std::runtime_error(path + ": not an LCM log file (no LCM event magic at the start)");
  }
  lcm::LogFile file(path, "r");
  if (!file.good()) throw std::runtime_error(path + ": cannot open as an LCM log");
  ReplayLog log;
  log.run_id = run_id;
  std::string first_world_run;
  std::vector<std::pair<std::string, int64_t>> world_runs;  // per event: run of a WORLD_STATE, utime
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel == kSimControl) continue;
    ReplayEvent e;
    e.channel = ev->channel;
    const auto* bytes = static_cast<const uint8_t*>(ev->data);
    e.data.assign(bytes, bytes + std::max<int32_t>(ev->datalen, 0));
    std::pair<std::string, int64_t> world{"", -1};
    if (e.channel == kWorldState) {
      world_state_t m;
      if (decode_event(*ev, m)) {
        world = {m.run_id, m.utime};
        e.tick = m.tick;
        if (first_world_run.empty()) first_world_run = m.run_id;
      }
    } else if (e.channel == kScenario && log.run_id.empty()) {
      scenario_t m;
      if (decode_event(*ev, m)) log.run_id = m.run_id;
    }
    world_runs.push_back(world);
    log.events.push_back(std::move(e));
  }
  if (log.run_id.empty()) log.run_id = first_world_run;
  // Sim time of each event: its own (world state of the run) or the last one before it.
  int64_t now = -1;
  bool any = false;
  for (size_t i = 0; i < log.events.size(); ++i) {
    ReplayEvent& e = log.events[i];
    if (world_runs[i].second >= 0 && world_runs[i].first == log.run_id) {
      now = world_runs[i].second;
      if (!any) log.first_utime = now;
      any = true;
      log.last_utime = std::max(log.last_utime, now);
    } else {
      e.tick = -1;  // a world state of another run paces nothing
    }
    e.sim_utime = std::max<int64_t>(now, 0);
  }
  if (!any)
    throw std::runtime_error(path + ": no WORLD_STATE" + (log.run_id.empty() ? "" : " of run '" + log.run_id + "'") +
                             " in the log");
  return log;
}

std::vector<const ReplayEvent*> ReplayCursor::seek(int64_t utime) {
  const ReplayEvent* scenario = nullptr;  // the first of the log: the scenario does not change
  const ReplayEvent* world = nullptr;
  std::map<std::string, const ReplayEvent*> routes;
  size_t i = 0;
  for (const ReplayEvent& e : log_.events) {
    if (e.channel == kScenario) {
      scenario = &e;
      break;
    }
  }
  for (; i < log_.events.size() && log_.events[i].sim_utime <= utime; ++i) {
    const ReplayEvent& e = log_.events[i];
    if (e.channel.compare(0, std::strlen(kRoutePrefix), kRoutePrefix) == 0) routes[e.channel] = &e;
    if (e.tick >= 0) world = &e;
  }
  next_ = i;
  last_world_ = world;
  std::vector<const ReplayEvent*> out;
  if (scenario) out.push_back(scenario);
  for (const auto& kv : routes) out.push_back(kv.second);
  if (world) out.push_back(world);
  return out;
}

std::vector<const ReplayEvent*> ReplayCursor::advance(int64_t utime, int max_world_states) {
  std::vector<const ReplayEvent*> out;
  int worlds = 0;
  while (next_ < log_.events.size()) {
    const ReplayEvent& e = log_.events[next_];
    if (e.sim_utime > utime) break;
    if (e.tick >= 0) {
      if (max_world_states >= 0 && worlds >= max_world_states) break;
      ++worlds;
      last_world_ = &e;
    }
    out.push_back(&e);
    ++next_;
  }
  return out;
}

int64_t ReplayCursor::next_utime() const {
  return next_ < log_.events.size() ? log_.events[next_].sim_utime : log_.last_utime;
}

Replayer::Replayer(const ReplayLog& log, double speed, Publish publish)
    : log_(log), cursor_(log), publish_(std::move(publish)), speed_(speed) {}

void Replayer::send(const std::vector<const ReplayEvent*>& events) {
  for (const ReplayEvent* e : events) publish_(e->channel, e->data);
}

void Replayer::rebase(double now_s) {
  anchor_wall_s_ = now_s;
  anchor_utime_ = position_utime_;
}

void Replayer::start(int64_t utime, bool paused, double now_s) {
  position_utime_ = std::clamp(utime, log_.first_utime, log_.last_utime);
  send(cursor_.seek(position_utime_));
  paused_ = paused;
  rebase(now_s);
  next_paused_publish_s_ = now_s;
}

void Replayer::republish_paused() {
  const ReplayEvent* w = cursor_.last_world();
  if (!w) return;
  world_state_t m;
  if (m.decode(w->data.data(), 0, static_cast<int>(w->data.size())) < 0) return;
  m.paused = true;
  std::vector<uint8_t> bytes(static_cast<size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  publish_(kWorldState, bytes);
}

void Replayer::on_control(const sim_control_t& m, double now_s) {
  if (m.run_id != log_.run_id) return;
  auto accept = [&](const std::string& detail) { answer(m, true, detail); };
  auto reject = [&](const std::string& why) { answer(m, false, why); };
  const std::string at = " at sim time " + format_seconds(position_utime_);
  switch (m.action) {
    case sim_control_t::ACTION_PAUSE:
      paused_ = true;
      pending_steps_ = 0;
      next_paused_publish_s_ = now_s;
      return accept("paused" + at);
    case sim_control_t::ACTION_RESUME:
      paused_ = false;
      pending_steps_ = 0;
      rebase(now_s);
      return accept("resumed" + at);
    case sim_control_t::ACTION_STEP:
      if (m.steps < 1) return reject("steps must be >= 1, got " + std::to_string(m.steps));
      paused_ = true;
      pending_steps_ += m.steps;
      return accept("stepping " + std::to_string(m.steps) + " world states, then paused");
    case sim_control_t::ACTION_SET_SPEED_FACTOR:
      if (!(m.speed_factor > 0) || !std::isfinite(m.speed_factor))
        return reject("speed factor must be > 0, got " + format_number(m.speed_factor));
      if (!paused_) position_utime_ = anchor_utime_ + std::llround((now_s - anchor_wall_s_) * speed_ * 1e6);
      speed_ = m.speed_factor;
      rebase(now_s);
      return accept("speed factor " + format_number(speed_));
    case sim_control_t::ACTION_SEEK:
      start(m.utime, paused_, now_s);
      return accept("at sim time " + format_seconds(position_utime_));
    case sim_control_t::ACTION_STOP:
      stopped_ = true;
      return accept("stopping" + at);
    case sim_control_t::ACTION_REMOVE_SHIP: return reject("a replay cannot remove a ship");
    default: return reject("unknown SIM_CONTROL action " + std::to_string(m.action));
  }
}

void Replayer::answer(const sim_control_t& m, bool accepted, const std::string& detail) {
  event_t e{};
  e.utime = position_utime_;
  e.run_id = log_.run_id;
  e.kind = accepted ? event_t::KIND_CONTROL_ACCEPTED : event_t::KIND_CONTROL_REJECTED;
  e.source = kReplaySource;
  e.ship = m.action == sim_control_t::ACTION_REMOVE_SHIP ? m.ship : "";
  e.other = m.sender;
  e.text = format_control_ack_text(sim_control_action_name(m.action), m.request_id, detail);
  std::vector<uint8_t> bytes(static_cast<size_t>(e.getEncodedSize()));
  e.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  publish_(kEvents, bytes);
}

void Replayer::update(double now_s) {
  if (pending_steps_ > 0) {
    // the next world state and what follows it up to the one after
    send(cursor_.advance(INT64_MAX, 1));
    if (cursor_.last_world()) position_utime_ = cursor_.last_world()->sim_utime;
    --pending_steps_;
    rebase(now_s);
    next_paused_publish_s_ = now_s + kPausedRepublishS;
    return;
  }
  if (paused_) {
    if (now_s >= next_paused_publish_s_) {
      republish_paused();
      next_paused_publish_s_ = now_s + kPausedRepublishS;
    }
    return;
  }
  position_utime_ = std::min<int64_t>(anchor_utime_ + std::llround((now_s - anchor_wall_s_) * speed_ * 1e6), log_.last_utime);
  send(cursor_.advance(position_utime_));
}

double Replayer::wait_s(double now_s) const {
  if (pending_steps_ > 0) return 0.0;
  if (paused_) return std::clamp(next_paused_publish_s_ - now_s, 0.0, 0.1);
  const double due_s = to_seconds(cursor_.next_utime() - position_utime_) / speed_;
  return std::clamp(due_s, 0.0, 0.05);
}

void Replayer::pause_at_end(double now_s) {
  if (!cursor_.done() || paused_) return;
  paused_ = true;
  next_paused_publish_s_ = now_s;
}

}  // namespace helmsman
