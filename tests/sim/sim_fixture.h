// Shared helpers of the simulator tests: a small scenario built in code (no
// loader, no files) and a SimBus that records what the simulator publishes.
#pragma once

#include "common/scenario.h"
#include "sim_process/simulator.h"
#include "message_builders.h"

#include <string>
#include <vector>

namespace helmsman::test {

// 20 m x 5 m power-driven ship: v in [-2, 10] m/s, a_max 0.5, a_min -0.5,
// omega_max 0.1 rad/s, no wind, full current.
inline VesselClass test_class() {
  VesselClass c;
  c.name = "coaster";
  c.type = VesselType::power_driven;
  c.length_m = 20.0;
  c.beam_m = 5.0;
  c.v_min_mps = -2.0;
  c.v_max_mps = 10.0;
  c.a_max_mps2 = 0.5;
  c.a_min_mps2 = -0.5;
  c.omega_max_radps = 0.1;
  c.tau_wind = 0.0;
  c.tau_current = 1.0;
  return c;
}

inline Ship make_ship(const std::string& name, Vec2 p, double psi, double v, ControlMode mode) {
  Ship s;
  s.name = name;
  s.vessel_class = "coaster";
  s.position_m = p;
  s.heading_rad = psi;
  s.speed_mps = v;
  s.control = mode;
  return s;
}

// Open water 4000 m x 4000 m, lock-step, dt 0.1 s, 300 s.
inline Scenario open_water(std::vector<Ship> ships) {
  Scenario sc;
  sc.name = "test";
  sc.area_length_m = 4000.0;
  sc.area_width_m = 4000.0;
  sc.classes["coaster"] = test_class();
  sc.ships = std::move(ships);
  sc.run.clock = ClockMode::lockstep;
  sc.run.dt_s = 0.1;
  sc.run.duration_s = 300.0;
  return sc;
}

inline SimConfig test_config(bool no_autonomy = false) {
  SimConfig c;
  c.run_id = "run1";
  c.no_autonomy = no_autonomy;
  return c;
}

// A HEARTBEAT of the autonomy process of ship in run "run1".
inline heartbeat_t autonomy_heartbeat(const std::string& ship, int8_t state) {
  heartbeat_t h;
  h.run_id = "run1";
  h.process = "autonomy_process";
  h.ship = ship;
  h.state = state;
  return h;
}

inline command_t make_command(const std::string& ship, int64_t tick, double v, double a, double psi, double omega,
                              const std::string& run_id = "run1") {
  return test::command_msg(run_id, ship, tick, v, a, psi, omega);
}

class RecordingBus : public SimBus {
 public:
  void publish(const scenario_t& m) override {
    scenarios.push_back(m);
    order.push_back("SCENARIO");
  }
  void publish(const world_state_t& m) override {
    states.push_back(m);
    order.push_back("WORLD_STATE");
  }
  void publish(const event_t& m) override {
    events.push_back(m);
    order.push_back("EVENTS");
  }
  void publish(const heartbeat_t& m) override {
    heartbeats.push_back(m);
    order.push_back("HEARTBEAT");
  }
  void publish(const sim_status_t& m) override {
    statuses.push_back(m);
    order.push_back("SIM_STATUS");
  }
  std::vector<event_t> events_of_kind(int8_t kind) const {
    std::vector<event_t> r;
    for (const event_t& e : events)
      if (e.kind == kind) r.push_back(e);
    return r;
  }
  void clear() {
    scenarios.clear();
    states.clear();
    events.clear();
    heartbeats.clear();
    statuses.clear();
    order.clear();
  }

  std::vector<scenario_t> scenarios;
  std::vector<world_state_t> states;
  std::vector<event_t> events;
  std::vector<heartbeat_t> heartbeats;
  std::vector<sim_status_t> statuses;
  std::vector<std::string> order;
};

}  // namespace helmsman::test
