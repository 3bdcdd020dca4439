// LCM wiring of the simulator: a SimBus that publishes on LCM, the input
// subscriptions, and the process loop. Kept apart from simulator.h so that
// the stepping can be driven without LCM (tests/sim).
#pragma once

#include "common/lcm_guard.h"
#include "sim_process/simulator.h"

#include <lcm/lcm-cpp.hpp>

#include <functional>

namespace helmsman {

// Publishes the simulator's output on the channels of sim_channels.h.
class LcmSimBus : public SimBus {
 public:
  explicit LcmSimBus(lcm::LCM& lcm) : lcm_(lcm) {}
  void publish(const scenario_t& msg) override;
  void publish(const world_state_t& msg) override;
  void publish(const event_t& msg) override;
  void publish(const heartbeat_t& msg) override;
  void publish(const sim_status_t& msg) override;

 private:
  lcm::LCM& lcm_;
};

// [messages] > 0: receive queue per subscription; LCM's default (30) can
// drop commands when many ships answer one tick at once.
constexpr int kSimQueueCapacity = 1000;

// The simulator's inputs as guarded routes: COMMAND_<ship>, SIM_CONTROL,
// CONTROL_HANDOVER, TASK_<ship>, HEARTBEAT and EVENTS, each decoded and validated before
// it reaches the Simulator's handler (tests feed bytes to guard.handle()).
void add_sim_routes(MessageGuard& guard, Simulator& sim);
// A guard whose drop warnings the simulator publishes as WARNING events.
MessageGuard make_sim_guard(Simulator& sim);

// Subscribes the routes of add_sim_routes on LCM; unsubscribes when destroyed.
class SimLcmInputs {
 public:
  SimLcmInputs(lcm::LCM& lcm, Simulator& sim);
  const MessageGuard& guard() const { return guard_; }

 private:
  MessageGuard guard_;
  GuardedSubscriptions subs_;
};

// Runs the simulator on the monotonic wall clock until it finishes: polls it,
// waits for LCM messages until the next due time, dispatches them. When
// stop_requested (may be empty) returns true, e.g. after SIGINT/SIGTERM, the
// run is ended with reason "stopped by signal".
void run_sim_loop(lcm::LCM& lcm, Simulator& sim, const std::function<bool()>& stop_requested);

}  // namespace helmsman
