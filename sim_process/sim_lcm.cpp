#include "sim_process/sim_lcm.h"

#include "sim_process/sim_channels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace helmsman {

void LcmSimBus::publish(const scenario_t& msg) { lcm_.publish(sim_channels::kScenario, &msg); }
void LcmSimBus::publish(const world_state_t& msg) { lcm_.publish(sim_channels::kWorldState, &msg); }
void LcmSimBus::publish(const event_t& msg) { lcm_.publish(sim_channels::kEvents, &msg); }
void LcmSimBus::publish(const heartbeat_t& msg) { lcm_.publish(sim_channels::kHeartbeat, &msg); }

SimLcmInputs::SimLcmInputs(lcm::LCM& lcm, Simulator& sim) : lcm_(lcm), sim_(sim) {
  subs_.push_back(lcm_.subscribe(sim_channels::kCommandPattern, &SimLcmInputs::on_command, this));
  subs_.push_back(lcm_.subscribe(sim_channels::kSimControl, &SimLcmInputs::on_sim_control, this));
  subs_.push_back(lcm_.subscribe(sim_channels::kControlHandover, &SimLcmInputs::on_handover, this));
  subs_.push_back(lcm_.subscribe(sim_channels::kHeartbeat, &SimLcmInputs::on_heartbeat, this));
  subs_.push_back(lcm_.subscribe(sim_channels::kEvents, &SimLcmInputs::on_event, this));
  for (lcm::Subscription* s : subs_)
    if (s) s->setQueueCapacity(kQueueCapacity);
}

SimLcmInputs::~SimLcmInputs() {
  for (lcm::Subscription* s : subs_)
    if (s) lcm_.unsubscribe(s);
}

namespace {

double wall_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void run_sim_loop(lcm::LCM& lcm, Simulator& sim, const std::function<bool()>& stop_requested) {
  // [ms] longest single wait, so that a signal is noticed promptly even when
  // select() is restarted.
  constexpr int kMaxWaitMs = 100;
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
    const double wait_s = next_s - wall_s();
    const int wait_ms = wait_s <= 0.0 ? 0 : std::min(kMaxWaitMs, static_cast<int>(std::ceil(wait_s * 1e3)));
    // Wait for the first message (or the due time), then take whatever else
    // has arrived so that a tick sees every command already received.
    if (lcm.handleTimeout(wait_ms) > 0)
      for (int n = 0; n < kMaxDrain && lcm.handleTimeout(0) > 0; ++n) {
      }
  }
}

}  // namespace helmsman
