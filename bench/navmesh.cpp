// helmsman_bench_navmesh: navmesh generation and route query benchmark
// (targets: 100k coastline vertices meshed with clearance in < 2 s, so a
// real coast loads at scenario start without a wait, and a route query in
// < 1 ms, so replanning fits in a 10 Hz cycle). Never run by the tests.
//
// Synthetic seas: star-shaped islands of 100 vertices each (radius a sum of
// a few harmonics plus jitter, seeded deterministically) on a jittered grid
// with 1 km spacing, so neighbouring islands sometimes overlap and merge.
// For 1k, 10k and 100k coastline vertices, without and with clearance:
// generation time, polygon count, NavMesh construction (validation + grid)
// time and the median / 95th percentile of plan() (locate + A* + funnel)
// over random start/goal pairs in the water. Scenario files (--scenario,
// repeatable): the same for their area and land, without clearance and with
// the clearance of each vessel class.
//
// Shape columns: the minimum width of each polygon (smallest distance
// between two parallel lines enclosing it; rule 9 infers narrow channels
// from polygon widths), minimum / 10th percentile / median over the mesh,
// and the share of the water area in polygons narrower than --narrow M.
//
//   helmsman_bench_navmesh [--queries N] [--sizes 1000,10000,100000] [--clearance M]
//                          [--scenario FILE]... [--narrow M]
#include "common/navmesh.h"
#include "common/navmesh_generator.h"
#include "autonomy_process/planner_params.h"
#include "common/scenario_loader.h"
#include "common/splitmix64.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace helmsman;

namespace {


struct Sea {
  Polygon area;
  std::vector<Polygon> land;
};

constexpr int kVerticesPerIsland = 100;
constexpr double kSpacing_m = 1000.0;

Sea make_sea(int total_vertices, uint64_t seed) {
  SplitMix64 rng{seed};
  const int islands = std::max(1, total_vertices / kVerticesPerIsland);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(islands))));
  Sea sea;
  const double half = 0.5 * side * kSpacing_m;
  sea.area = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  for (int k = 0; k < islands; ++k) {
    const int gx = k % side, gy = k / side;
    const Vec2 c(-half + (gx + 0.5) * kSpacing_m + rng.uniform(-150, 150),
                 -half + (gy + 0.5) * kSpacing_m + rng.uniform(-150, 150));
    const double r0 = rng.uniform(150, 320);
    double amp[3], phase[3];
    for (int h = 0; h < 3; ++h) {
      amp[h] = rng.uniform(0.0, 0.18);
      phase[h] = rng.uniform(0.0, 2.0 * kPi);
    }
    Polygon p;
    for (int i = 0; i < kVerticesPerIsland; ++i) {
      const double a = 2.0 * kPi * i / kVerticesPerIsland;
      double f = 1.0 + amp[0] * std::sin(2 * a + phase[0]) + amp[1] * std::sin(5 * a + phase[1]) +
                 amp[2] * std::sin(11 * a + phase[2]);
      f *= rng.uniform(0.93, 1.0);  // ragged coast
      p.push_back(c + r0 * f * heading_vector(a));
    }
    sea.land.push_back(std::move(p));
  }
  return sea;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of this thread [s]: the machine is shared, so wall time mostly
// measures the neighbours; both are printed.
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Minimum width of a convex polygon: for a convex polygon the narrowest
// strip is perpendicular to one of its edges.
double min_width(const Polygon& p) {
  double w = std::numeric_limits<double>::infinity();
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e = p[(i + 1) % n] - p[i];
    const double len = e.norm();
    if (len <= 0.0) continue;
    double h = 0.0;
    for (const Vec2& v : p) h = std::max(h, std::abs(cross(e, v - p[i])) / len);
    w = std::min(w, h);
  }
  return w;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1))];
}

struct Options {
  int queries = 2000;
  double narrow_m = 100.0;
  double steiner_m = -1.0;  // < 0: the generator's default
  int merge_order = -1;     // < 0: the generator's default
  double overshoot = -1.0;  // < 0: the generator's default
};

void print_header() {
  std::printf("%-22s %6s %7s %7s %8s %9s %8s %7s %9s %9s %8s %8s %8s %6s\n", "map", "clr_m", "gen_s", "gen_cpu",
              "bound_v", "triangles", "polygons", "mesh_s", "route_med", "route_p95", "w_min_m", "w_p10_m",
              "w_med_m", "narrow");
  std::printf("%-22s %6s %7s %7s %8s %9s %8s %7s %9s %9s %8s %8s %8s %6s\n", "", "", "wall", "cpu", "", "", "",
              "cpu", "cpu us", "cpu us", "", "", "", "area%");
}

void bench_one(const std::string& label, const Polygon& area, const std::vector<Polygon>& land, double clr,
               const Options& opt) {
  NavMeshGenConfig cfg;
  cfg.clearance_m = clr;
  if (opt.steiner_m >= 0.0) cfg.steiner_spacing_m = opt.steiner_m;
  if (opt.overshoot > 0.0) cfg.disc_overshoot_ratio = opt.overshoot;
  if (opt.merge_order >= 0) cfg.merge_order = static_cast<MergeOrder>(opt.merge_order);
  NavMeshGenStats st;
  auto t0 = std::chrono::steady_clock::now();
  double c0 = cpu_s();
  std::vector<Polygon> polys = generate_navmesh(area, land, cfg, &st);
  const double gen_s = seconds_since(t0), gen_cpu_s = cpu_s() - c0;
  std::vector<double> widths;
  double narrow_area = 0.0, total_area = 0.0;
  for (const Polygon& p : polys) {
    const double w = min_width(p), a = signed_area(p);
    widths.push_back(w);
    total_area += a;
    if (w < opt.narrow_m) narrow_area += a;
  }
  c0 = cpu_s();
  const NavMesh mesh(std::move(polys));
  const double mesh_s = cpu_s() - c0;

  SplitMix64 rng{42};
  Vec2 lo = area[0], hi = area[0];
  for (const Vec2& v : area) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  auto water_point = [&]() {
    for (int tries = 0; tries < 10000; ++tries) {
      const Vec2 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
      if (mesh.locate(p) >= 0) return p;
    }
    return Vec2(Vec2::Zero());
  };
  std::vector<double> times_us;
  int valid = 0;
  for (int q = 0; q < opt.queries && !mesh.empty(); ++q) {
    const Vec2 s = water_point(), g = water_point();
    const double q0 = cpu_s();
    const Route r = mesh.plan(s, g);
    times_us.push_back((cpu_s() - q0) * 1e6);
    valid += r.valid ? 1 : 0;
  }
  std::printf("%-22s %6.1f %7.3f %7.3f %8zu %9zu %8zu %7.3f %9.1f %9.1f %8.2f %8.1f %8.1f %6.2f%s%s\n",
              label.c_str(), clr, gen_s, gen_cpu_s, st.boundary_vertices, st.triangles, st.polygons, mesh_s,
              percentile(times_us, 0.5), percentile(times_us, 0.95), widths.empty() ? 0.0 : percentile(widths, 0.0),
              percentile(widths, 0.1), percentile(widths, 0.5),
              total_area > 0.0 ? 100.0 * narrow_area / total_area : 0.0, st.exact_triangulation ? " exact" : "",
              valid == static_cast<int>(times_us.size()) ? "" : " (unreachable pairs)");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::vector<int> sizes = {1000, 10000, 100000};
  std::vector<std::string> scenarios;
  double clearance_m = 15.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--queries" && i + 1 < argc) {
      opt.queries = std::atoi(argv[++i]);
    } else if (a == "--clearance" && i + 1 < argc) {
      clearance_m = std::atof(argv[++i]);
    } else if (a == "--narrow" && i + 1 < argc) {
      opt.narrow_m = std::atof(argv[++i]);
    } else if (a == "--overshoot" && i + 1 < argc) {
      opt.overshoot = std::atof(argv[++i]);
    } else if (a == "--merge" && i + 1 < argc) {
      const std::string m = argv[++i];
      opt.merge_order = m == "fattest" ? 1 : 0;
    } else if (a == "--steiner" && i + 1 < argc) {
      opt.steiner_m = std::atof(argv[++i]);
    } else if (a == "--scenario" && i + 1 < argc) {
      scenarios.push_back(argv[++i]);
    } else if (a == "--sizes" && i + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ',')) sizes.push_back(std::atoi(item.c_str()));
    } else {
      std::printf(
          "usage: %s [--queries N] [--sizes 1000,10000,100000] [--clearance M] [--scenario FILE]... "
          "[--narrow M] [--steiner M] [--merge longest|fattest]\n"
          "       [--overshoot R]\n",
          argv[0]);
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }

  print_header();
  for (int n : sizes) {
    const Sea sea = make_sea(n, 0x5EA5EED0ULL + static_cast<uint64_t>(n));
    const std::string label = "sea " + std::to_string(n) + " (" + std::to_string(sea.land.size()) + " isl)";
    for (double clr : {0.0, clearance_m}) bench_one(label, sea.area, sea.land, clr, opt);
  }
  for (const std::string& path : scenarios) {
    // Load without generating: the stub hands back one triangle (the loader
    // validates it) and records the clearance of every class.
    std::vector<double> clearances;
    LoadOptions lo = with_planner_params({});
    lo.navmesh_generator = [&clearances](const Polygon& area, const std::vector<Polygon>&, double c) {
      clearances.push_back(c);
      return std::vector<Polygon>{{area[0], area[1], area[2]}};
    };
    Scenario sc;
    try {
      sc = load_scenario(path, lo);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
    std::sort(clearances.begin(), clearances.end());
    clearances.erase(std::unique(clearances.begin(), clearances.end()), clearances.end());
    size_t coast_v = 0;
    for (const Polygon& p : sc.land) coast_v += p.size();
    const std::string label = sc.name + " (" + std::to_string(coast_v) + " v)";
    bench_one(label, sc.area_polygon(), sc.land, 0.0, opt);
    for (double c : clearances) bench_one(label, sc.area_polygon(), sc.land, c, opt);
  }
  return 0;
}
