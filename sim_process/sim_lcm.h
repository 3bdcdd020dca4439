// LCM wiring of the simulator: a SimBus that publishes on LCM, the input
// subscriptions, and the process loop. Kept apart from simulator.h so that
// the stepping can be driven without LCM (tests/sim).
#pragma once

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

 private:
  lcm::LCM& lcm_;
};

// Subscribes COMMAND_.*, SIM_CONTROL, CONTROL_HANDOVER, HEARTBEAT and EVENTS
// and forwards them to the simulator; unsubscribes when destroyed.
class SimLcmInputs {
 public:
  // [messages] > 0: receive queue per subscription; LCM's default (30) can
  // drop commands when many ships answer one tick at once.
  static constexpr int kQueueCapacity = 1000;

  SimLcmInputs(lcm::LCM& lcm, Simulator& sim);
  ~SimLcmInputs();
  SimLcmInputs(const SimLcmInputs&) = delete;
  SimLcmInputs& operator=(const SimLcmInputs&) = delete;

 private:
  lcm::LCM& lcm_;
  Simulator& sim_;
  std::vector<lcm::Subscription*> subs_;
};

// Runs the simulator on the monotonic wall clock until it finishes: polls it,
// waits for LCM messages until the next due time, dispatches them. When
// stop_requested (may be empty) returns true, e.g. after SIGINT/SIGTERM, the
// run is ended with reason "stopped by signal".
void run_sim_loop(lcm::LCM& lcm, Simulator& sim, const std::function<bool()>& stop_requested);

}  // namespace helmsman
