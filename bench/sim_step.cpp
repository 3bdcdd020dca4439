// Benchmark (never run by the tests): wall time of one simulator tick for
// many ships and long coastlines, to check that the collision pre-checks
// keep the 10 Hz cycle cheap. Prints one line per configuration.
//   usage: helmsman_bench_sim_step [ticks]
#include "common/cli.h"
#include "sim_process/simulator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace helmsman;

namespace {

class NullBus : public SimBus {
 public:
  void publish(const scenario_t&) override {}
  void publish(const world_state_t& m) override { ships += m.num_ships; }
  void publish(const event_t&) override { ++events; }
  void publish(const heartbeat_t&) override {}
  long ships = 0, events = 0;
};

// A 20 km x 20 km area with an island whose wavy coast has `edges` edges
// and `n` course-keeping ships on a grid around it.
Scenario make(int n, int edges) {
  Scenario sc;
  sc.name = "bench";
  sc.area_length_m = 20000.0;
  sc.area_width_m = 20000.0;
  VesselClass c;
  c.name = "coaster";
  c.length_m = 40.0;
  c.beam_m = 8.0;
  sc.classes[c.name] = c;
  Polygon coast;
  for (int i = 0; i < edges; ++i) {
    const double phi = 2.0 * kPi * i / edges;
    const double r = 2000.0 + 100.0 * std::sin(40.0 * phi);
    coast.emplace_back(r * std::cos(phi), r * std::sin(phi));
  }
  sc.land.push_back(coast);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (int i = 0; i < n; ++i) {
    Ship s;
    s.name = "s" + std::to_string(i);
    s.vessel_class = c.name;
    // Ring of ships outside the island, 150 m apart.
    const double a = 2.0 * kPi * (i % side) / side;
    const double r = 2300.0 + 150.0 * (i / side);
    s.position_m = Vec2(r * std::cos(a), r * std::sin(a));
    s.heading_rad = a + 0.5 * kPi;  // circling the island
    s.speed_mps = 5.0;
    s.control = ControlMode::course_keeping;
    sc.ships.push_back(s);
  }
  sc.run.duration_s = 1e6;
  return sc;
}

}  // namespace

const char* const kUsage =
    "usage: helmsman_bench_sim_step [TICKS]\n"
    "\n"
    "Wall time of one simulator tick (no LCM) for 10, 100 and 500 ships and coasts\n"
    "of 100, 10000 and 100000 edges, TICKS ticks each (default 1000). Prints CSV:\n"
    "  ships,coast_edges,ticks,us_per_tick,collision_events\n"
    "  -h, --help  this text\n";

int main(int argc, char** argv) {
  int ticks = 1000;
  try {
    const CliArgs args(argc, argv, CliSpec{{}, {"--help"}, {{"-h", "--help"}}, false, true});
    if (args.flag("--help")) {
      std::printf("%s", kUsage);
      return 0;
    }
    if (args.positional().size() > 1) throw UsageError("expected at most one argument, TICKS");
    if (!args.positional().empty()) {
      char* end = nullptr;
      const long n = std::strtol(args.positional()[0].c_str(), &end, 10);
      if (*end != '\0' || n < 1) throw UsageError("TICKS: expected a whole number >= 1, got '" + args.positional()[0] + "'");
      ticks = static_cast<int>(n);
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "helmsman_bench_sim_step: %s\n%s", e.what(), kUsage);
    return 2;
  }
  std::printf("ships,coast_edges,ticks,us_per_tick,collision_events\n");
  for (int n : {10, 100, 500}) {
    for (int edges : {100, 10000, 100000}) {
      NullBus bus;
      SimConfig cfg;
      cfg.run_id = "bench";
      Simulator sim(make(n, edges), cfg, bus);
      sim.start();
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < ticks; ++k) sim.step();
      const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%d,%d,%d,%.1f,%ld\n", n, edges, ticks, us / ticks, bus.events);
    }
  }
  return 0;
}
