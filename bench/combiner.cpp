// helmsman_bench_combiner: cycle time of the combiners (the target: the
// thesis's full search tree of 9^5 nodes, dt = 5 s, t_max = 25 s, took
// ~10 s; the helmsman runs at 10 Hz, so a cycle must fit well inside
// 100 ms on one core, aim < 5 ms). Never run by the tests.
//
// Open water (6 x 4 km), own ship of the evaluation's "machine" class (30 x
// 8 m, 10 m/s, a 0.5 / -1.0 m/s^2, 0.1 rad/s) heading east for a goal
// 1.5 km ahead, with 1, 5 and 20 other ships placed deterministically
// (SplitMix64) 300-1500 m away on courses that close with own. Every cycle
// the behaviour data is what the planner's modules give: the route bounds,
// the target point and, per other ship, a give-way movable line as the rule
// modules make it (rule_module.h give_way_line, tagged rule15 so that the
// COLREG terms are active too). Own ship and the others then move 0.1 s
// along the command / their course, so consecutive cycles are what the
// helmsman sees (and the warm start works as in a run).
//
// Configurations:
//   thesis_9^5     search tree, exhaustive, b = 9, dt 5 s, 5 steps, no pruning
//   thesis_9^5_mt  the same over 2 threads (the root's branches)
//   search_tree    the default: best-first branch and bound, dt 5.2 s, 8 steps
//   st_cold        the default without warm start
//   potential      the potential-field combiner (alg. 8 + course offsets)
//   planner_clear  the whole local planner (every rule module, the situation
//                  tracker, the default potential-field combiner) in clear
//                  weather: the other ships in sight, rules 13-18 and 8
//   planner_fog    the same at sight ratio 0.4: no ship in sight, rule 19
//                  for each (its first-manoeuvre choice, way back and
//                  19(d)/(e) limits)
// Reported per configuration and ship count: cycles, median and worst wall
// time, median and worst CPU time of the thread, median nodes.
//
//   helmsman_bench_combiner [--cycles N] [--thesis-cycles N] [--ships 1,5,20] [--config NAME]
#include "autonomy_process/local_planner/combiners/potential_field_combiner.h"
#include "autonomy_process/local_planner/combiners/search_tree_combiner.h"
#include "autonomy_process/local_planner/modules/route_bounds.h"
#include "autonomy_process/local_planner/modules/target.h"
#include "autonomy_process/local_planner/rule_module.h"
#include "common/splitmix64.h"
#include "tests/autonomy/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace helmsman;

namespace {


double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

VesselClass machine() {
  VesselClass c;
  c.name = "machine";
  c.length_m = 30.0;
  c.beam_m = 8.0;
  c.v_min_mps = -2.0;
  c.v_max_mps = 10.0;
  c.a_max_mps2 = 0.5;
  c.a_min_mps2 = -1.0;
  c.omega_max_radps = 0.1;
  return c;
}

std::vector<ShipSnapshot> make_traffic(int n, const Vec2& own, uint64_t seed) {
  SplitMix64 rng{seed};
  std::vector<ShipSnapshot> out;
  for (int i = 0; i < n; ++i) {
    ShipSnapshot s;
    s.name = "ship" + std::to_string(i);
    s.length_m = 30.0;
    s.beam_m = 8.0;
    const double bearing = rng.uniform(-2.0, 2.0);  // mostly ahead
    const double range = rng.uniform(300.0, 1500.0);
    s.position_m = own + range * heading_vector(bearing);
    // A course towards a point near own's track ahead: the ships close.
    const Vec2 aim = own + Vec2(rng.uniform(0.0, 800.0), rng.uniform(-150.0, 150.0));
    const Vec2 d = aim - s.position_m;
    s.heading_rad = std::atan2(d.y(), d.x()) + rng.uniform(-0.2, 0.2);
    s.speed_mps = rng.uniform(3.0, 10.0);
    out.push_back(s);
  }
  return out;
}

struct Result {
  std::string config;
  int ships = 0;
  int cycles = 0;
  double wall_med_ms = 0, wall_max_ms = 0, cpu_med_ms = 0, cpu_max_ms = 0;
  long nodes_med = 0;
  int invalid = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Result run(const std::string& name, const std::function<std::unique_ptr<Combiner>()>& make, int ships, int cycles,
           bool multi_thread) {
  const NavMesh mesh({{{-3000, -2000}, {3000, -2000}, {3000, 2000}, {-3000, 2000}}});
  const VesselClass cls = machine();
  const Vec2 goal(1500, 0);
  test::TestShip own;
  own.v = 8.0;
  std::vector<ShipSnapshot> others = make_traffic(ships, own.pos, 0xC0FFEEULL + static_cast<uint64_t>(ships));
  std::unique_ptr<Combiner> comb = make();
  const SituationConfig sit;
  Result r;
  r.config = name;
  r.ships = ships;
  r.cycles = cycles;
  std::vector<double> wall, cpu, nodes;
  Route route = mesh.plan(own.pos, goal);
  for (int k = 0; k < cycles; ++k) {
    WorldView w = test::single_view(&mesh, &route, cls, own.pos, own.psi, own.v, goal);
    w.t_s = 0.1 * k;
    w.others = others;
    BehaviorData data;
    RouteBoundsModule().process(w, data);
    TargetModule().process(w, data);
    for (const ShipSnapshot& o : others) data.add(give_way_line("rule15", w, o, sit));
    PlanDebug dbg;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = multi_thread ? process_cpu_s() : thread_cpu_s();
    const Command u = comb->combine(w, data, &dbg);
    const double c1 = multi_thread ? process_cpu_s() : thread_cpu_s();
    const auto t1 = std::chrono::steady_clock::now();
    wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    cpu.push_back(1e3 * (c1 - c0));
    nodes.push_back(dbg.nodes_expanded);
    if (!dbg.plan_valid) ++r.invalid;
    // 0.1 s of the simulator's kinematics (SPEC section 1), as the
    // combiners' closed-loop tests step it.
    const double dt = 0.1;
    own = test::step(own, u, cls, Environment{}, dt);
    for (ShipSnapshot& o : others) o.position_m += o.velocity_mps() * dt;
  }
  r.wall_med_ms = median(wall);
  r.wall_max_ms = *std::max_element(wall.begin(), wall.end());
  r.cpu_med_ms = median(cpu);
  r.cpu_max_ms = *std::max_element(cpu.begin(), cpu.end());
  r.nodes_med = static_cast<long>(median(nodes));
  return r;
}

// The whole local planner, as the autonomy process runs it each cycle.
Result run_planner(const std::string& name, double sight_ratio, int ships, int cycles) {
  const NavMesh mesh({{{-3000, -2000}, {3000, -2000}, {3000, 2000}, {-3000, 2000}}});
  VesselClass cls = machine();
  cls.combiner = "potential_field";
  const Vec2 goal(1500, 0);
  test::TestShip own;
  own.v = 8.0;
  std::vector<ShipSnapshot> others = make_traffic(ships, own.pos, 0xC0FFEEULL + static_cast<uint64_t>(ships));
  LocalPlanner planner(cls);
  Result r;
  r.config = name;
  r.ships = ships;
  r.cycles = cycles;
  std::vector<double> wall, cpu;
  Route route = mesh.plan(own.pos, goal);
  for (int k = 0; k < cycles; ++k) {
    WorldView w = test::single_view(&mesh, &route, cls, own.pos, own.psi, own.v, goal);
    w.t_s = 0.1 * k;
    w.environment.sight_ratio = sight_ratio;
    w.others = others;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_s();
    const LocalPlanResult p = planner.plan(w);
    const double c1 = thread_cpu_s();
    const auto t1 = std::chrono::steady_clock::now();
    wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    cpu.push_back(1e3 * (c1 - c0));
    if (!p.debug.plan_valid) ++r.invalid;
    const double dt = 0.1;
    own = test::step(own, p.command, cls, Environment{}, dt);
    for (ShipSnapshot& o : others) o.position_m += o.velocity_mps() * dt;
  }
  r.wall_med_ms = median(wall);
  r.wall_max_ms = *std::max_element(wall.begin(), wall.end());
  r.cpu_med_ms = median(cpu);
  r.cpu_max_ms = *std::max_element(cpu.begin(), cpu.end());
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int cycles = 300, thesis_cycles = 20;
  std::vector<int> ship_counts = {1, 5, 20};
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cycles" && i + 1 < argc) {
      cycles = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--thesis-cycles" && i + 1 < argc) {
      thesis_cycles = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--config" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--ships" && i + 1 < argc) {
      ship_counts.clear();
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ',')) ship_counts.push_back(std::atoi(item.c_str()));
    } else {
      std::printf("usage: %s [--cycles N] [--thesis-cycles N] [--ships 1,5,20] [--config NAME]\n", argv[0]);
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  SearchTreeConfig thesis;
  thesis.search = 1;
  thesis.target_branch = false;
  thesis.skip_saturated = false;
  thesis.dt_turn_rad = 0.5;  // dt = 5 s at 0.1 rad/s
  thesis.horizon_steps = 5;
  thesis.debug_nodes = 0;
  SearchTreeConfig thesis_mt = thesis;
  thesis_mt.threads = 2;
  SearchTreeConfig def;
  SearchTreeConfig cold = def;
  cold.warm_start = false;

  struct Config {
    const char* name;
    std::function<std::unique_ptr<Combiner>()> make;
    bool thesis;
    bool mt;
  };
  const std::vector<Config> configs = {
      {"thesis_9^5", [&] { return std::make_unique<SearchTreeCombiner>(thesis); }, true, false},
      {"thesis_9^5_mt2", [&] { return std::make_unique<SearchTreeCombiner>(thesis_mt); }, true, true},
      {"search_tree", [&] { return std::make_unique<SearchTreeCombiner>(def); }, false, false},
      {"st_cold", [&] { return std::make_unique<SearchTreeCombiner>(cold); }, false, false},
      {"potential", [] { return std::make_unique<PotentialFieldCombiner>(); }, false, false},
  };
  auto print = [](const Result& r) {
    std::printf("%-15s %5d %6d %10.3f %10.3f %10.3f %10.3f %9ld %7d\n", r.config.c_str(), r.ships, r.cycles,
                r.wall_med_ms, r.wall_max_ms, r.cpu_med_ms, r.cpu_max_ms, r.nodes_med, r.invalid);
    std::fflush(stdout);
  };
  std::printf("%-15s %5s %6s %10s %10s %10s %10s %9s %7s\n", "config", "ships", "cycles", "wall_med", "wall_max",
              "cpu_med", "cpu_max", "nodes_med", "invalid");
  std::printf("%-15s %5s %6s %10s %10s %10s %10s %9s %7s\n", "", "", "", "ms", "ms", "ms", "ms", "", "");
  for (const Config& c : configs) {
    if (!only.empty() && only != c.name) continue;
    for (int n : ship_counts) {
      print(run(c.name, c.make, n, c.thesis ? thesis_cycles : cycles, c.mt));
    }
  }
  for (const auto& [name, sight] : {std::pair<const char*, double>{"planner_clear", 1.0}, {"planner_fog", 0.4}}) {
    if (!only.empty() && only != name) continue;
    for (int n : ship_counts) print(run_planner(name, sight, n, cycles));
  }
  return 0;
}
