// The scale family of scenarios (scenarios/scale/sea_NN.yaml, coast_NN.yaml):
// N autonomous sea-scale ships (100-200 m, 10-15 kn) with goals across the
// area, so that they meet in traffic, for the scale benchmark
// (tools/helmsman-bench-scale). Generated from a seed, deterministically:
// the random numbers come from std::mt19937, whose output sequence the C++
// standard fixes, turned into doubles by our own arithmetic (the standard
// distributions may differ between library versions).
//
// Settings:
//  - sea: a 20 km x 20 km open sea (one convex navmesh polygon). Starts
//    anywhere in a disc of radius ScaleLayout::sea_radius_m, goals in the
//    same disc 9-16 km from the start, so the tracks cross all over the disc
//    at different times instead of all at its centre.
//  - coast: a 10 km wide strait between two coasts (land polygons, navmesh
//    auto) with a traffic separation scheme along it. Most ships pass
//    through the strait (east- or westbound, starting anywhere along it on
//    their side of the scheme), the others cross it from coast to coast.
#pragma once

#include <cstdint>
#include <string>

namespace helmsman {

enum class ScaleSetting { sea, coast };
const char* to_string(ScaleSetting s);

struct ScaleLayout {
  double duration_s = 3600.0;         // [s] > 0: run.duration_s (the run ends earlier when all goals are reached)
  double sea_radius_m = 8000.0;       // [m] sea: starts and goals within this disc
  double sea_min_route_m = 9000.0;    // [m] sea: shortest start-goal distance
  double sea_max_route_m = 16000.0;   // [m] sea: longest start-goal distance
  double min_start_spacing_m = 800.0; // [m] between any two starts (4 lengths of the largest ship)
  double min_goal_spacing_m = 400.0;  // [m] between any two goals (ships stop there)
  double crossing_fraction = 0.3;     // [0, 1] coast: share of ships crossing the strait
};

// The YAML text of one scenario: `ships` autonomous ships (>= 1), the seed
// chooses the layout. Throws std::invalid_argument for ships < 1 or when the
// spacing constraints cannot be met (too many ships for the area).
std::string scale_scenario_yaml(ScaleSetting setting, int ships, uint32_t seed, const ScaleLayout& layout = {});

// The seed of the committed file of (setting, ships): base + 1000 * setting
// (sea 0, coast 1) + ships; helmsman_scale_scenarios's default base is 2026.
inline constexpr uint32_t kScaleSeedBase = 2026;
uint32_t scale_scenario_seed(ScaleSetting setting, int ships, uint32_t base = kScaleSeedBase);

// The file name of the scenario in scenarios/scale/: "sea_10.yaml".
std::string scale_scenario_file_name(ScaleSetting setting, int ships);

}  // namespace helmsman
