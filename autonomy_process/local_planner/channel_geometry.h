// Channel geometry of own's route, the framework's query for "narrow
// channel" (COLREG rule 9) and for the sea room of an encounter
// (rule_module.h SituationConfig::sea_room_m); rule 9 (rules/
// rule09_narrow_channel.h) and rule 18 read it, the framework does too.
//
// The route's polygons are tested one by one: a polygon is a narrow channel
// when its in-gate and its out-gate are narrower than b_gate,max and its
// width is below b_poly,max (thesis ch. 4.2.4.3 "Regel 9", fig. 4.21).
//
// measure_water (off by default): the thesis assumes polygons drawn as
// large as the water allows, so that a gate spans the water from shore to
// shore; the default generated mesh (no Steiner points: every vertex is on
// the shore) keeps to that. A mesh cut finer than the water does not (a
// Steiner grid, NavMeshGenConfig::steiner_spacing_m, cuts open water into
// pieces of a few hundred metres that pass for channels), so there the
// widths are measured in the water instead of the polygon: across x_out
// through the in-gate centre, the out-gate centre and halfway between them,
// out to the first mesh edge on either side that is no gate
// (NavMesh::water_extent_m). x_out runs from gate centre to gate centre,
// which in a generated mesh need not follow the channel (a triangle at a
// mouth): each chord is the shortest of those tilted up to chord_max_tilt_rad
// either way (2 chord_tilt_steps + 1 tries), i.e. across the channel. The in/out "gate" of a section is then that
// water chord: its centre is the channel's centre, its left end the
// port-side limit; the width is the largest of the three chords.
//
// measure_water = 0, the thesis' measure on the polygon: The width is measured across
// x_out, the vector from the in-gate centre to the out-gate centre: the
// chords perpendicular to x_out through the leftmost and through the
// rightmost vertex (relative to x_out) are L_left and L_right; width =
// max(|L_left|, |L_right|). The first route polygon has no in-gate: the
// chord through own position perpendicular to its out-gate's normal (the
// thesis: to x_out, which tilts as own nears the gate) stands in for it;
// the last has no out-gate: the chord through the goal.
//
// Config (keys "rule09.*": the test is the one rule 9 defines, and a scenario
// tunes it there):
//   gate_max_lengths [ship lengths] [0, 1000]: b_gate,max = k l_own; 15.
//   poly_max_lengths [ship lengths] [0, 1000]: b_poly,max = k l_own; 20.
//   measure_water [0/1]: widths of the water (1) or of the polygon (0, default).
//   chord_max_tilt_rad [rad] [0, 1.2]: water chords tilted up to this; 0.6.
//   chord_tilt_steps [-] [0, 20]: tries per side; 4 (0.15 rad apart).
#pragma once

#include "autonomy_process/local_planner/world_view.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace helmsman {

// Which route polygons are narrow channels (see above).
struct ChannelConfig {
  double gate_max_lengths = 15.0;      // [ship lengths] [0, 1000]
  double poly_max_lengths = 20.0;      // [ship lengths] [0, 1000]
  bool measure_water = false;          // [0/1] widths of the water, not of the polygon
  double chord_max_tilt_rad = 0.6;     // [rad] [0, 1.2] water chords tilted up to this either way
  int chord_tilt_steps = 4;            // [-] [0, 20] tilted tries per side

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h. The keys are rule
  // 9's; Rule09Config visits them as its own.
  template <class V>
  void visit(V& v) {
    v(gate_max_lengths, "rule09.gate_max_lengths", 0.0, 1000.0, "ship lengths",
      "narrow channel: both gates narrower than k l_own (300 m for 20 m craft, 2.25 km = 1.2 NM for 150 m "
      "ships)");
    v(poly_max_lengths, "rule09.poly_max_lengths", 0.0, 1000.0, "ship lengths",
      "narrow channel: polygon width across the in->out gate direction below k l_own");
    v(measure_water, "rule09.measure_water", 0.0, 1.0, "0/1",
      "1: gate and polygon widths measured in the water out to the first non-gate mesh edge, for meshes cut "
      "finer than the water (a Steiner grid); 0: on the polygon (the thesis; meshes drawn or generated as large"
      " as the water allows)");
    v(chord_max_tilt_rad, "rule09.chord_max_tilt_rad", 0.0, 1.2, "rad",
      "measure_water: each water chord is the shortest of those tilted up to this either way from across x_out "
      "(across the channel, not the gate-to-gate line)");
    v(chord_tilt_steps, "rule09.chord_tilt_steps", 0.0, 20.0, "-", "measure_water: tilted chords tried per side");
  }
  static ChannelConfig from_params(const std::map<std::string, double>& params);
};
bool operator==(const ChannelConfig& a, const ChannelConfig& b);

// One route polygon as the narrow-channel test sees it.
struct ChannelSection {
  int route_index = -1;  // index into Route::polygons
  Vec2 in_left_m = Vec2::Zero();    // left end of the in-gate (or stand-in chord)
  Vec2 in_center_m = Vec2::Zero();
  double in_width_m = 0.0;
  Vec2 out_left_m = Vec2::Zero();
  Vec2 out_center_m = Vec2::Zero();
  double out_width_m = 0.0;
  double width_m = 0.0;  // polygon width across in-centre -> out-centre
  bool narrow = false;
};

// End points of the chord of the convex polygon on the line p + t dir
// (ordered along dir); none when the line misses the polygon.
std::optional<std::pair<Vec2, Vec2>> polygon_chord(const Polygon& poly, const Vec2& p_m, const Vec2& dir);

// Width of a convex polygon across the direction from -> to, as described
// above (max of the chords through the leftmost and rightmost vertex).
double polygon_width_across(const Polygon& poly, const Vec2& from_m, const Vec2& to_m);

// The water across the direction of travel through p: from the first
// non-gate mesh edge on the starboard side to the first on the port side;
// the shortest such chord with the cross direction tilted by up to
// max_tilt_rad either way in tilt_steps steps per side.
struct WaterChord {
  Vec2 left_m = Vec2::Zero();    // port-side end, seen along travel
  Vec2 center_m = Vec2::Zero();  // middle of the chord
  double width_m = 0.0;
};
// None when p lies outside the mesh or travel is zero.
std::optional<WaterChord> water_chord(const NavMesh& mesh, const Vec2& p_m, const Vec2& travel,
                                     double max_tilt_rad = 0.0, int tilt_steps = 0);

// Sections of every route polygon, in route order; `own_m` stands in for the
// missing in-gate of the first polygon. Empty for an invalid route.
std::vector<ChannelSection> channel_sections(const NavMesh& mesh, const Route& route, const Vec2& own_m,
                                             double own_length_m, const ChannelConfig& cfg);

// Memo of channel_sections() for one ship across cycles (the local planner
// owns one and lends it through WorldView::channel_cache). Every section but
// the first depends only on the mesh, the route and the config, so those are
// computed once per route; the first (its in-gate is the chord through own
// position) once per own position, i.e. once per cycle however many callers
// ask (rule 9, rule 18 per encounter, the sea room of every encounter). The
// memo returns exactly what channel_sections() would: trajectories do not
// change, only the number of NavMesh::water_extent_m walks.
class ChannelSectionCache {
 public:
  struct Stats {
    uint64_t route_builds = 0;  // routes (or configs) seen: all sections computed
    uint64_t head_builds = 0;   // first section recomputed for a new own position
    uint64_t hits = 0;          // answered from the memo alone
  };
  const std::vector<ChannelSection>& sections(const NavMesh& mesh, const Route& route, const Vec2& own_m,
                                              double own_length_m, const ChannelConfig& cfg);
  const Stats& stats() const { return stats_; }

 private:
  struct Entry {
    ChannelConfig cfg;
    double own_length_m = 0.0;
    const NavMesh* mesh = nullptr;
    Route route;  // the inputs the sections were computed from (no paths)
    bool route_built = false;
    bool head_present = false;  // route polygon 0 is in the mesh: sections[0] is its section
    bool head_built = false;
    Vec2 own_m = Vec2::Zero();
    std::vector<ChannelSection> sections;
    bool same_route(const NavMesh& mesh, const Route& route) const;
  };
  // One entry per config in use; rules that read the rule-9 keys all build
  // the same config, so one entry is the normal case.
  static constexpr size_t kMaxEntries = 4;
  std::vector<Entry> entries_;
  Stats stats_;
};

// channel_sections() of the world's mesh, route and own ship, through
// world.channel_cache when there is one.
std::vector<ChannelSection> channel_sections(const WorldView& world, const ChannelConfig& cfg);

// True when own ship is inside a route polygon that is a narrow channel.
bool in_narrow_channel(const WorldView& world, const ChannelConfig& cfg);

}  // namespace helmsman
