#include "sim_process/sim_lcm.h"

#include "sim_process/sim_channels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <sys/select.h>

namespace helmsman {

void LcmSimBus::publish(const scenario_t& msg) { lcm_.publish(sim_channels::kScenario, &msg); }
void LcmSimBus::publish(const world_state_t& msg) { lcm_.publish(sim_channels::kWorldState, &msg); }
void LcmSimBus::publish(const event_t& msg) { lcm_.publish(sim_channels::kEvents, &msg); }
void LcmSimBus::publish(const heartbeat_t& msg) { lcm_.publish(sim_channels::kHeartbeat, &msg); }
void LcmSimBus::publish(const sim_status_t& msg) { lcm_.publish(sim_channels::kSimStatus, &msg); }

void add_sim_routes(MessageGuard& guard, Simulator& sim) {
  Simulator* s = &sim;
  guard.route_per_ship<command_t>(sim_channels::kCommandPrefix, [s](const command_t& m) { s->on_command(m); },
                                  kSimQueueCapacity);
  guard.route<sim_control_t>(sim_channels::kSimControl, [s](const sim_control_t& m) { s->on_sim_control(m); },
                             kSimQueueCapacity);
  guard.route<control_handover_t>(sim_channels::kControlHandover,
                                  [s](const control_handover_t& m) { s->on_handover(m); }, kSimQueueCapacity);
  guard.route_per_ship<task_t>(sim_channels::kTaskPrefix, [s](const task_t& m) { s->on_task(m); },
                               kSimQueueCapacity);
  guard.route<heartbeat_t>(sim_channels::kHeartbeat, [s](const heartbeat_t& m) { s->on_heartbeat(m); },
                           kSimQueueCapacity);
  guard.route<event_t>(sim_channels::kEvents, [s](const event_t& m) { s->on_event(m); }, kSimQueueCapacity);
}

MessageGuard make_sim_guard(Simulator& sim) {
  Simulator* s = &sim;
  return MessageGuard(sim_channels::kProcessName, [s](const std::string&, const std::string& text) {
    s->report_warning(text);
  });
}

SimLcmInputs::SimLcmInputs(lcm::LCM& lcm, Simulator& sim)
    : guard_(make_sim_guard(sim)), subs_(lcm, (add_sim_routes(guard_, sim), guard_)) {}

namespace {

double wall_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Waits up to timeout_s for the LCM socket to become readable (microsecond
// resolution: lcm_handle_timeout only takes whole milliseconds, too coarse
// for lock-step ticks of a fraction of a millisecond). True when readable.
bool wait_readable(lcm::LCM& lcm, double timeout_s) {
  const int fd = lcm.getFileno();
  if (fd < 0) return false;
  fd_set fds;
  FD_ZERO(&fds);
  FD_SET(fd, &fds);
  timeval tv{};
  const double t = std::max(0.0, timeout_s);
  tv.tv_sec = static_cast<time_t>(t);
  tv.tv_usec = static_cast<suseconds_t>((t - static_cast<double>(tv.tv_sec)) * 1e6);
  return select(fd + 1, &fds, nullptr, nullptr, &tv) > 0;
}

}  // namespace

void run_sim_loop(lcm::LCM& lcm, Simulator& sim, const std::function<bool()>& stop_requested) {
  // [s] longest single wait, so that a stop request is noticed promptly.
  constexpr double kMaxWait_s = 0.1;
  // [messages] most messages dispatched between two polls, so a flood
  // cannot starve the clock.
  constexpr int kMaxDrain = 10000;
  while (!sim.finished()) {
    if (stop_requested && stop_requested()) {
      sim.request_stop("stopped by signal");
      break;
    }
    const double next_s = sim.poll(wall_s());
    if (sim.finished()) break;
    // Wait for the first message (or the due time), then take whatever else
    // has arrived so that a tick sees every command already received.
    if (!wait_readable(lcm, std::min(kMaxWait_s, next_s - wall_s()))) continue;
    for (int n = 0; n < kMaxDrain && wait_readable(lcm, 0.0); ++n) lcm.handle();
  }
}

}  // namespace helmsman
