#include "tools/lib/scale_scenarios.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace helmsman {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Three sea-scale classes. Turning radius about 3.4 lengths at full speed
// (v_max / omega_max), as scenarios/scale/crossing.yaml's 150 m ship.
struct ClassSpec {
  const char* name;
  const char* comment;
  double length_m, beam_m, height_m, v_max_mps, a_max_mps2, a_min_mps2, omega_max_radps;
};
const ClassSpec kClasses[] = {
    {"ship100", "100 m short-sea feeder: 15 kn, turning radius 350 m (3.5 lengths)", 100, 16, 25, 7.72, 0.03, -0.045,
     0.022},
    {"ship150", "150 m coaster: 12 kn, turning radius 510 m (3.4 lengths)", 150, 25, 30, 6.17, 0.02, -0.03, 0.012},
    {"ship200", "200 m bulk carrier: 10 kn, turning radius 680 m (3.4 lengths)", 200, 32, 35, 5.14, 0.015, -0.025,
     0.0076},
};

// The coast setting's strait (x east, y north, metres).
constexpr double kCoastLength_m = 24000, kCoastWidth_m = 16000;
constexpr double kCoastY_m = 5000;     // mean distance of each shore from the centre line
constexpr double kTsaLength_m = 14000, kTsaWidth_m = 4000, kTsaSeparation_m = 800;
constexpr double kClearanceMargin_m = 100;  // auto navmesh: beam / 2 + this from land

// Uniform doubles from mt19937's standard-fixed output sequence.
class Rng {
 public:
  explicit Rng(uint32_t seed) : g_(seed) {}
  double u01() { return static_cast<double>(g_() >> 5) / 134217728.0; }  // [0, 1), 27 bits
  double uniform(double a, double b) { return a + (b - a) * u01(); }
  int index(int n) { return std::min(n - 1, static_cast<int>(u01() * n)); }

 private:
  std::mt19937 g_;
};

struct Pt {
  double x = 0, y = 0;
};
double dist(const Pt& a, const Pt& b) { return std::hypot(a.x - b.x, a.y - b.y); }
bool far_from_all(const Pt& p, const std::vector<Pt>& others, double min_m) {
  for (const Pt& o : others)
    if (dist(p, o) < min_m) return false;
  return true;
}

struct ShipSpec {
  Pt start, goal;
  int cls = 0;
  bool valid = true;  // false: no goal found for this start; draw again
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}
std::string num4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// Shore line y(x) of the north (+1) or south (-1) coast: a few bays and
// headlands, +-500 m about kCoastY_m.
double shore_y(int side, double x) {
  const double bump = 300 * std::sin(x / 1700.0 + (side > 0 ? 0.0 : 2.0)) + 200 * std::sin(x / 900.0 + 1.0);
  return side * (kCoastY_m + bump);
}

constexpr int kMaxTries = 20000;

template <class Draw>
ShipSpec place(Draw draw, const std::vector<ShipSpec>& placed, const ScaleLayout& layout, Rng& rng) {
  std::vector<Pt> starts, goals;
  for (const ShipSpec& s : placed) {
    starts.push_back(s.start);
    goals.push_back(s.goal);
  }
  for (int t = 0; t < kMaxTries; ++t) {
    ShipSpec s = draw(rng);
    if (s.valid && far_from_all(s.start, starts, layout.min_start_spacing_m) &&
        far_from_all(s.goal, goals, layout.min_goal_spacing_m))
      return s;
  }
  throw std::invalid_argument("scale scenario: cannot place ship " + std::to_string(placed.size() + 1) +
                              " with the required start and goal spacing (too many ships for the area)");
}

ShipSpec draw_sea(Rng& rng, const ScaleLayout& l) {
  auto in_disc = [&] {
    const double r = l.sea_radius_m * std::sqrt(rng.u01()), a = rng.uniform(0, 2 * kPi);
    return Pt{r * std::cos(a), r * std::sin(a)};
  };
  ShipSpec s;
  s.cls = rng.index(3);
  s.start = in_disc();
  for (int t = 0; t < 100; ++t) {  // a start near the centre may have no goal far enough: draw again
    s.goal = in_disc();
    const double d = dist(s.start, s.goal);
    if (d >= l.sea_min_route_m && d <= l.sea_max_route_m) return s;
  }
  s.valid = false;
  return s;
}

ShipSpec draw_coast(Rng& rng, const ScaleLayout& l) {
  ShipSpec s;
  s.cls = rng.index(3);
  if (rng.u01() < l.crossing_fraction) {  // across the strait, from near one shore to near the other
    const int side = rng.u01() < 0.5 ? 1 : -1;
    s.start.x = rng.uniform(-9000, 9000);
    s.start.y = side * rng.uniform(3600, 4000);
    s.goal.x = std::max(-10000.0, std::min(10000.0, s.start.x + rng.uniform(-3000, 3000)));
    s.goal.y = -side * rng.uniform(3600, 4000);
  } else {  // through the strait; eastbound on the south side (its TSA lane), westbound on the north
    const int dir = rng.u01() < 0.5 ? 1 : -1;
    s.start.x = dir * rng.uniform(-11000, 2000);
    s.start.y = -dir * rng.uniform(600, 3600);
    s.goal.x = dir * rng.uniform(9500, 11000);
    s.goal.y = -dir * rng.uniform(600, 3600);
  }
  return s;
}

void write_classes(std::ostringstream& o, ScaleSetting setting) {
  o << "vessel_classes:\n";
  for (const ClassSpec& c : kClasses) {
    o << "  " << c.name << ":                # " << c.comment << "\n"
      << "    type: power_driven\n"
      << "    length_m: " << num(c.length_m) << "\n"
      << "    beam_m: " << num(c.beam_m) << "\n"
      << "    height_m: " << num(c.height_m) << "\n"
      << "    v_min_mps: -1.5\n"
      << "    v_max_mps: " << c.v_max_mps << "\n"
      << "    a_max_mps2: " << c.a_max_mps2 << "\n"
      << "    a_min_mps2: " << c.a_min_mps2 << "\n"
      << "    omega_max_radps: " << c.omega_max_radps << "\n"
      << "    tau_wind: 0.0\n"
      << "    tau_current: 1.0\n";
    if (setting == ScaleSetting::coast) o << "    clearance_margin_m: " << num(kClearanceMargin_m) << "\n";
  }
}

}  // namespace

const char* to_string(ScaleSetting s) { return s == ScaleSetting::sea ? "sea" : "coast"; }

uint32_t scale_scenario_seed(ScaleSetting setting, int ships, uint32_t base) {
  return base + (setting == ScaleSetting::sea ? 0u : 1000u) + static_cast<uint32_t>(ships);
}

std::string scale_scenario_file_name(ScaleSetting setting, int ships) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%02d.yaml", to_string(setting), ships);
  return buf;
}

std::string scale_scenario_yaml(ScaleSetting setting, int ships, uint32_t seed, const ScaleLayout& layout) {
  if (ships < 1) throw std::invalid_argument("scale scenario: ships must be >= 1, got " + std::to_string(ships));
  Rng rng(seed);
  std::vector<ShipSpec> placed;
  for (int i = 0; i < ships; ++i) {
    if (setting == ScaleSetting::sea)
      placed.push_back(place([&](Rng& r) { return draw_sea(r, layout); }, placed, layout, rng));
    else
      placed.push_back(place([&](Rng& r) { return draw_coast(r, layout); }, placed, layout, rng));
  }

  std::ostringstream o;
  const std::string name = std::string("scale_") + to_string(setting) + "_" + (ships < 10 ? "0" : "") +
                           std::to_string(ships);
  o << "# Generated by build/bin/helmsman_scale_scenarios (tools/lib/scale_scenarios.cpp), seed " << seed
    << ";\n# do not edit by hand: change the generator and write the files again.\n"
    << "# Scale benchmark (tools/helmsman-bench-scale): " << ships << " autonomous sea-scale ship"
    << (ships == 1 ? "" : "s") << ", 100-200 m at 10-15 kn,\n";
  if (setting == ScaleSetting::sea)
    o << "# in open sea; starts and goals anywhere in a 16 km disc, routes 9-16 km long, so\n"
         "# that the tracks cross all over the disc at different times.\n";
  else
    o << "# in a 10 km wide strait with a traffic separation scheme along it; " << num(layout.crossing_fraction * 100)
      << " % of\n# the ships cross the strait, the others pass through it, starting anywhere along it.\n";
  o << "name: " << name << "\n"
    << "description: " << ships << " autonomous 100-200 m ships at 10-15 kn "
    << (setting == ScaleSetting::sea ? "in open sea (20 km x 20 km)" : "in a strait with a TSA (24 km x 16 km)")
    << ", goals across the area.\n"
    << "map:\n";
  if (setting == ScaleSetting::sea) {
    o << "  area: {length_m: 20000, width_m: 20000}\n"
      << "  # Open sea: one convex polygon 500 m inside the area.\n"
      << "  navmesh:\n"
      << "    - [[-9500, -9500], [9500, -9500], [9500, 9500], [-9500, 9500]]\n";
  } else {
    o << "  area: {length_m: " << num(kCoastLength_m) << ", width_m: " << num(kCoastWidth_m) << "}\n"
      << "  land:\n";
    for (int side : {1, -1}) {
      o << "    - [";
      for (double x = -kCoastLength_m / 2; x <= kCoastLength_m / 2 + 1; x += 1000)
        o << "[" << num(x) << ", " << num(shore_y(side, x)) << "], ";
      o << "[" << num(kCoastLength_m / 2) << ", " << num(side * kCoastWidth_m / 2) << "], [" << num(-kCoastLength_m / 2)
        << ", " << num(side * kCoastWidth_m / 2) << "]]\n";
    }
    o << "  navmesh: auto\n"
      << "tsas:\n"
      << "  - {name: tss_strait, center_m: [0, 0], angle_rad: 0.0, length_m: " << num(kTsaLength_m)
      << ", width_m: " << num(kTsaWidth_m) << ", separation_width_m: " << num(kTsaSeparation_m) << "}\n";
  }
  write_classes(o, setting);
  o << "ships:\n";
  for (size_t i = 0; i < placed.size(); ++i) {
    const ShipSpec& s = placed[i];
    const ClassSpec& c = kClasses[s.cls];
    char nm[24];
    std::snprintf(nm, sizeof nm, "s%02zu", i + 1);
    o << "  - {name: " << nm << ", class: " << c.name << ", position_m: [" << num(s.start.x) << ", " << num(s.start.y)
      << "], heading_rad: " << num4(std::atan2(s.goal.y - s.start.y, s.goal.x - s.start.x))
      << ", speed_mps: " << c.v_max_mps << ", control: autonomous, task: {goal: [" << num(s.goal.x) << ", "
      << num(s.goal.y) << "]}}\n";
  }
  o << "run:\n"
    << "  duration_s: " << num(layout.duration_s) << "\n"
    << "  stop_when_goals_reached: true\n";
  return o.str();
}

}  // namespace helmsman
