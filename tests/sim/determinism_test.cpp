// Bit-for-bit determinism: identical inputs give identical world states.
#include "sim_fixture.h"
#include "sim_process/simulator.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace helmsman;
using namespace helmsman::test;

namespace {

Scenario busy_scenario() {
  Scenario sc = open_water({make_ship("alpha", {-500, 0}, 0.0, 5.0, ControlMode::autonomous),
                            make_ship("bravo", {500, 30}, kPi, 6.0, ControlMode::autonomous),
                            make_ship("charlie", {0, -400}, 1.2, 4.0, ControlMode::course_keeping)});
  sc.classes["coaster"].tau_wind = 0.03;
  sc.environment.wind_mps = Vec2(1.0, -3.0);
  sc.environment.current_mps = Vec2(0.2, 0.1);
  sc.land.push_back({{-100, 300}, {100, 300}, {0, 450}});
  EnvironmentChange ch;
  ch.t_s = 20.0;
  ch.current_mps = Vec2(-0.3, 0.05);
  sc.environment_changes.push_back(ch);
  return sc;
}

// A stand-in autonomy: weaves towards a point ahead, changes speed; the
// command depends only on the state of the tick it answers.
command_t pseudo_autonomy(const ship_state_t& s, int64_t tick, double perturb) {
  const double phase = 0.01 * static_cast<double>(tick) + (s.name == "alpha" ? 0.0 : 1.3);
  return make_command(s.name, tick, 6.0 + 3.0 * std::sin(phase) + perturb, 0.4,
                      s.heading_rad + 0.8 * std::sin(3.0 * phase), 0.08);
}

// Runs 1000 lock-step ticks; returns the encoded world state of every tick.
std::vector<std::vector<uint8_t>> run(double perturb) {
  RecordingBus bus;
  Simulator sim(busy_scenario(), test_config(), bus);
  sim.start();
  for (int k = 0; k < 1000; ++k) {
    const world_state_t ws = bus.states.back();
    for (const ship_state_t& s : ws.ships)
      if (s.control_mode == ship_state_t::CONTROL_AUTONOMOUS)
        sim.on_command(pseudo_autonomy(s, ws.tick, k == 500 ? perturb : 0.0));
    REQUIRE(sim.commands_complete());
    sim.step();
  }
  std::vector<std::vector<uint8_t>> out;
  for (const world_state_t& ws : bus.states) {
    std::vector<uint8_t> bytes(static_cast<std::size_t>(ws.getEncodedSize()));
    ws.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    out.push_back(std::move(bytes));
  }
  return out;
}

}  // namespace

TEST_CASE("two identical step sequences give bit-identical states", "[sim][determinism]") {
  const auto a = run(0.0);
  const auto b = run(0.0);
  REQUIRE(a.size() == 1001);
  CHECK(a == b);
  SECTION("and the comparison can fail: a 1e-9 m/s change at tick 500 shows") {
    const auto c = run(1e-9);
    REQUIRE(c.size() == a.size());
    CHECK(std::equal(a.begin(), a.begin() + 501, c.begin()));
    CHECK(a.back() != c.back());
  }
}
