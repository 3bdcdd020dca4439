// The planning cycle's budget, held by counting its most expensive query
// (NavMesh::water_extent_m walks) instead of timing it, so that no load on
// a shared machine can make the check flaky. The simulator and one
// AutonomyCore per autonomous ship run in-process in lock-step on the
// README's default scenario (whose coasters measure rule 9 in the water).
#include "autonomy_process/autonomy_core.h"
#include "autonomy_process/local_planner/channel_geometry.h"
#include "autonomy_process/planner_params.h"
#include "common/messages.h"
#include "common/scenario_options.h"
#include "sim_process/simulator.h"

#include <catch2/catch.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace helmsman;

namespace {

class LastStateBus : public SimBus {
 public:
  void publish(const scenario_t&) override {}
  void publish(const world_state_t& m) override { last = m; }
  void publish(const event_t&) override {}
  void publish(const heartbeat_t&) override {}
  world_state_t last{};
};

struct ShipCount {
  uint64_t cycles = 0;
  uint64_t queries = 0;
  ChannelSectionCache::Stats cache;
  int chord_tilt_steps = 0;
};

// Runs `ticks` lock-step ticks with every autonomous ship planned by its
// own AutonomyCore; returns the counts per ship.
std::map<std::string, ShipCount> run_closed_loop(const std::string& scenario_path, int ticks) {
  Scenario sc = load_scenario(scenario_path, with_planner_params(scenario_load_options()));
  const std::string run_id = "budget";
  const scenario_t sc_msg = to_message(sc, run_id, 0);
  std::vector<std::unique_ptr<AutonomyCore>> cores;
  for (const Ship& s : sc.ships)
    if (s.control == ControlMode::autonomous) {
      cores.push_back(std::make_unique<AutonomyCore>(s.name, run_id));
      cores.back()->on_scenario(sc_msg);
    }
  SimConfig cfg;
  cfg.run_id = run_id;
  LastStateBus bus;
  Simulator sim(sc, cfg, bus);
  for (const auto& c : cores) {
    heartbeat_t h{};
    h.run_id = run_id;
    h.process = "autonomy_process";
    h.ship = c->ship();
    h.state = heartbeat_t::STATE_READY;
    sim.on_heartbeat(h);
  }
  sim.start();
  std::map<std::string, uint64_t> q0;
  for (const auto& c : cores) q0[c->ship()] = c->navmesh()->water_extent_queries();
  std::map<std::string, ShipCount> out;
  for (int k = 0; k < ticks && !sim.finished(); ++k) {
    const world_state_t state = bus.last;
    for (const auto& c : cores) {
      const AutonomyOutputs o = c->on_world_state(state);
      if (o.command) sim.on_command(*o.command);
      ++out[c->ship()].cycles;
    }
    sim.step();
  }
  for (const auto& c : cores) {
    ShipCount& n = out[c->ship()];
    n.queries = c->navmesh()->water_extent_queries() - q0[c->ship()];
    n.cache = c->local_planner()->channel_cache().stats();
    const Ship* own = nullptr;
    for (const Ship& s : sc.ships)
      if (s.name == c->ship()) own = &s;
    n.chord_tilt_steps = ChannelConfig::from_params(sc.classes.at(own->vessel_class).params).chord_tilt_steps;
  }
  return out;
}

}  // namespace

TEST_CASE("Planning cycle budget: rule 9's water measure walks the mesh for one section per cycle", "[budget]") {
  // 120 s of the default scenario: alpha and bravo close in head-on, echo
  // leaves the port round the headland; every cycle asks for the channel
  // sections several times (rule 9, rule 18 and the sea room per encounter).
  const auto counts = run_closed_loop(std::string(HELMSMAN_SOURCE_DIR) + "/scenarios/default.yaml", 1200);
  REQUIRE(counts.size() == 3);
  for (const auto& [ship, n] : counts) {
    INFO(ship << ": " << n.cycles << " cycles, " << n.queries << " water_extent_m walks, "
              << n.cache.route_builds << " route builds, " << n.cache.head_builds << " first-section builds, "
              << n.cache.hits << " hits");
    REQUIRE(n.cycles == 1200);
    // One water chord: 2 directions x (2 steps + 1) tilts; one section:
    // 3 chords (in-gate, out-gate, middle).
    const uint64_t per_section = 3 * 2 * (2 * static_cast<uint64_t>(n.chord_tilt_steps) + 1);
    // Routes change seldom: a new route or goal, not every cycle.
    CHECK(n.cache.route_builds <= 20);
    // The first section (own position) at most once per cycle, however
    // many rules ask.
    CHECK(n.cache.head_builds <= n.cycles);
    CHECK(n.cache.hits > 0);
    // Budget: one section per cycle, plus a whole route (up to 64
    // sections) per route build.
    CHECK(n.queries <= per_section * (n.cycles + 64 * n.cache.route_builds));
  }
}
