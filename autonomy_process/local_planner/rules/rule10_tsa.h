// Rule 10 (traffic separation schemes), thesis ch. 4.2.4.3 "Regel 10",
// alg. 6, fig. 4.22-4.23.
//
// Rule text (COLREG 10): a vessel using a TSA proceeds in the traffic lane in
// the general direction of traffic flow for that lane, keeps clear of the
// separation zone, joins or leaves at the end of the lane or from the side at
// as small an angle as practicable (10(b)); avoids crossing lanes, but when
// obliged to cross does so on a heading as nearly as practicable at right
// angles to the general direction of traffic flow (10(c)); a vessel not
// using a TSA keeps as wide a margin from it as practicable (10(h)).
//
// A whole-world module (module.h Module). Lanes (scenario.h Tsa): lane 1
// lies to the right of the centre line seen along angle_rad and carries
// traffic along angle_rad,
// lane 2 the other side, traffic along angle_rad + pi; the separation zone of
// separation_width_m lies between them.
// First, per TSA, whether it concerns own ship at all: its intended path
// (intended_path(): own position, the funnel corners, the goal) enters or
// crosses the TSA, or own is in it. The thesis asks only whether the route
// POLYGONS contain the TSA; a generated mesh has a few huge polygons that
// contain every TSA, and even the hand-drawn grid of the default scenario
// drew a ship whose straight path ran 800 m north of a TSA down into its
// lane and out south of it (a 1 km detour). A TSA that own's path does not
// enter is ignored, unless own or its path comes within margin_m of it
// (margin_lengths l_own + margin_radii turning radii v_max / omega_max);
// such a TSA close by is used by choice (the thesis prefers using a TSA to
// passing it): joined at its entry when the path runs along it, own has not
// come alongside it yet and the way in is not obstructed by a ship that does
// not proceed with its flow; else own's path, which does not enter it, keeps
// clear of it (rule 10(h)) and it is ignored (a block's field would only
// push the ship off its path, or off a goal beside the TSA). Once own has
// begun to join a lane by choice it keeps joining it for the same goal when
// it comes alongside before it is in (a search-tree plan that ran up to the
// lane's edge 4 m short of it dropped the lane there: evaluation 5.1.5);
// an obstruction still ends it. Then, against the navigable water (the
// navmesh; the thesis: the route polygons, which a generated mesh splits)
// (ch. 4.2.4.3):
//  - outside: ignored;
//  - partly inside: a block (repulsive lines on its four sides);
//  - inside: the signed distance of alg. 6 (0 with own inside; negative when
//    the TSA lies behind the ship relative to its next target -> block).
// A TSA own ship is inside always counts as inside (never blocked round it).
// Only the nearest TSA of distance >= 0 is processed:
//  - through passage (intended direction: where the path enters -> leaves
//    the TSA; own -> goal when it does not enter it; within
//    through_max_angle of a lane's direction): attractive directed lines own
//    -> lane entry -> lane exit on the lane's centre line; coming from far
//    off to the side (the entry more than join_angle off the lane's
//    direction) via a lead-in point approach_radii turning radii (v_max /
//    omega_max) before the entry on a leg at join_angle, so the ship enters
//    lined up; once own is past
//    the entry (alongside or inside) a helper point on the centre line ahead
//    of it, reached at join_angle, replaces the entry; for a target beside
//    the lane (not beyond its end) the exit is where a leg at join_angle from
//    the centre line reaches the target; a repulsive multi-line
//    round the forbidden part (separation zone + opposite lane, unless own is
//    in it) keeps it in its lane.
//  - crossing: where own -> goal meets the TSA axis; when that is near or
//    beyond the ends, or going round is at most go_round_ratio x as long, go
//    round (block); else directed lines own -> a point approach_radii turning
//    radii outside the near edge -> straight across to the far edge, so the
//    ship is lined up at right angles before it enters (the thesis turned in
//    late and crossed at an angle, ch. 5.1.6). Inside or close to the edge:
//    straight across from where it is.
//
// Config (keys "rule10.*"): through_max_angle_rad (45 deg), join_angle_rad
// (30 deg), go_round_ratio (1.25), attract_strength_lengths (5 l_own),
// repulse_lane_ratio (0.5 lane width), block_strength_lengths (2 l_own),
// approach_radii (1), end_margin_lengths (2 l_own), margin_lengths (2 l_own),
// margin_radii (1 turning radius); see the registry.
#pragma once

#include "autonomy_process/local_planner/module.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct Rule10Config {
  double through_max_angle_rad = 0.7854;  // [rad] [0, 1.5708]
  double join_angle_rad = 0.5236;         // [rad] [0.05, 1.5]
  double go_round_ratio = 1.25;           // [-] [1, 10]
  double attract_strength_lengths = 5.0;  // [ship lengths] [0, 100]
  double repulse_lane_ratio = 0.5;        // [-] [0, 2]
  double block_strength_lengths = 2.0;    // [ship lengths] [0, 100]
  double approach_radii = 1.0;            // [turning radii] [0, 20]
  double end_margin_lengths = 2.0;        // [ship lengths] [0, 100]
  // A TSA off own's path still counts (as a block) within margin_lengths
  // l_own + margin_radii v_max / omega_max of own or its path: the room to
  // turn away from it at full speed plus two lengths (250 m for a 40 m
  // coaster at 10 m/s and 0.06 rad/s, 1.0 km for a 150 m ship at 7 m/s and
  // 0.01 rad/s).
  double margin_lengths = 2.0;            // [ship lengths] [0, 100]
  double margin_radii = 1.0;              // [turning radii] [0, 20]
  // A lane close to (not on) the path is not joined when a ship that is not
  // proceeding with its flow lies within obstruction_sizes (size_own +
  // size_other) of the way in (own -> join point -> exit): d_cpa_max.
  double obstruction_sizes = 4.0;         // [sizes] [0, 50]
  // [m/s] a ship slower than this does not proceed with the flow
  // (situation.v_stopped_mps).
  double stopped_mps = 0.25;

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v(through_max_angle_rad, "rule10.through_max_angle_rad", 0.0, 1.5708, "rad",
      "intended direction within 45 deg of a lane direction: pass through the lane, else cross");
    v(join_angle_rad, "rule10.join_angle_rad", 0.05, 1.5, "rad",
      "rule 10(b)(iii): join a lane from the side at no more than 30 deg to its direction");
    v(go_round_ratio, "rule10.go_round_ratio", 1.0, 10.0, "-",
      "rule 10(c) avoid crossing: go round the TSA when that path is at most 1.25 x the crossing path");
    v(attract_strength_lengths, "rule10.attract_strength_lengths", 0.0, 100.0, "ship lengths",
      "|c| of the attractive directed lines into / through the lane or across the TSA");
    v(repulse_lane_ratio, "rule10.repulse_lane_ratio", 0.0, 2.0, "-",
      "range of the lines round the separation zone and opposite lane = ratio lane width: they fade at the lane"
      " centre");
    v(block_strength_lengths, "rule10.block_strength_lengths", 0.0, 100.0, "ship lengths",
      "range of the four lines round a blocked TSA (partly in the route, or behind the ship)");
    v(approach_radii, "rule10.approach_radii", 0.0, 20.0, "turning radii",
      "crossing: be lined up at right angles this many turning radii (v/omega_max) before the edge");
    v(end_margin_lengths, "rule10.end_margin_lengths", 0.0, 100.0, "ship lengths",
      "crossing point at least this far inside the TSA ends, else go round");
    v(margin_lengths, "rule10.margin_lengths", 0.0, 100.0, "ship lengths",
      "a TSA the intended path does not enter is ignored unless own or its path comes within margin_lengths "
      "l_own + margin_radii v_max/omega_max of it (then joined along it by choice, or kept clear of)");
    v(margin_radii, "rule10.margin_radii", 0.0, 20.0, "turning radii",
      "see rule10.margin_lengths (250 m for a 40 m coaster at 10 m/s, 0.06 rad/s)");
    v(obstruction_sizes, "rule10.obstruction_sizes", 0.0, 50.0, "sizes",
      "a lane close to (not on) the path is not joined when a ship not proceeding with its flow is within k "
      "(size_own + size_other) of the way in");
  }
  static Rule10Config from_params(const std::map<std::string, double>& params);
};

// A TSA in its own frame: s along angle_rad from the centre, l to the left.
struct TsaFrame {
  explicit TsaFrame(const Tsa& tsa);
  Vec2 center = Vec2::Zero();
  Vec2 u = Vec2::UnitX();  // along angle_rad
  Vec2 n = Vec2::UnitY();  // left of u
  double half_length_m = 0.0, half_width_m = 0.0, half_separation_m = 0.0;
  double lane_width_m = 0.0;

  Vec2 local(const Vec2& p) const { return {(p - center).dot(u), (p - center).dot(n)}; }
  Vec2 world(double s, double l) const { return center + s * u + l * n; }
  bool inside(const Vec2& p) const;
  // 1 or 2 for a lane, 0 for the separation zone, -1 outside.
  int lane_of(const Vec2& p) const;
  // Direction of traffic in lane 1 or 2.
  Vec2 lane_direction(int lane) const { return lane == 2 ? Vec2(-u) : u; }
};

enum class TsaRelation : int8_t { outside = 0, partly_inside = 1, inside = 2 };
const char* to_string(TsaRelation r);
// The TSA rectangle against the union of the route polygons.
TsaRelation tsa_route_relation(const Tsa& tsa, const NavMesh& mesh, const Route& route);
// The same against the whole navmesh (the class's navigable water): what
// process() uses, since a generated mesh splits a TSA among polygons the
// route does not visit.
TsaRelation tsa_mesh_relation(const Tsa& tsa, const NavMesh& mesh);

// The part of a path (polyline) inside a TSA rectangle: where it first
// enters and where it last leaves, and the index of the path point that
// follows the leaving segment. None when the path never touches it.
struct TsaPathClip {
  Vec2 entry_m = Vec2::Zero();
  Vec2 exit_m = Vec2::Zero();
  size_t after_exit = 0;
};
std::optional<TsaPathClip> clip_path_to_tsa(const std::vector<Vec2>& path, const Tsa& tsa);
// [m] distance from a path (polyline; a single point counts) to the TSA
// rectangle, 0 when it touches or enters it.
double path_tsa_distance(const std::vector<Vec2>& path, const Tsa& tsa);

// Alg. 6: 0 with own inside; negative when the TSA ends lie behind own
// relative to the direction to its next target; else the distance to it.
double tsa_distance(const Vec2& own_m, const Vec2& target_m, const Tsa& tsa);

// True when own ship is in a lane of a TSA heading within max_angle_rad of
// that lane's direction of traffic (rule 18 lane priority).
bool following_tsa_lane(const WorldView& world, double max_angle_rad);

enum class TsaAction : int8_t { ignore = 0, block = 1, through = 2, cross = 3, go_round = 4 };
const char* to_string(TsaAction a);

struct TsaDecision {
  int tsa_index = -1;  // into Scenario::tsas
  bool on_path = false;  // own's intended path enters it, or own is in it
  double path_distance_m = 0.0;  // from own's intended path (0 on the path)
  TsaRelation relation = TsaRelation::outside;
  double distance_m = 0.0;  // alg. 6 (inside TSAs only)
  TsaAction action = TsaAction::ignore;
  int lane = 0;  // through passage: 1 or 2
};

class Rule10Tsa : public Module {
 public:
  explicit Rule10Tsa(Rule10Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule10"; }
  void process(const WorldView& world, BehaviorData& data) override;
  // What the last process() decided per TSA (debug view, tests).
  const std::vector<TsaDecision>& decisions() const { return decisions_; }
  const Rule10Config& config() const { return cfg_; }

 private:
  void add_block(const WorldView& world, const Tsa& tsa, BehaviorData& data) const;
  // Where a through passage joins the lane's centre line and leaves it
  // (`beyond`: the path point after the TSA, or the goal); leaving: own is
  // past the exit.
  struct ThroughLegs {
    std::optional<Vec2> pre_m;  // lead-in point before the entry (from far off to the side)
    Vec2 join_m = Vec2::Zero();
    Vec2 exit_m = Vec2::Zero();
    bool leaving = false;
    bool before_entry = false;  // own has not come alongside the lane yet
  };
  ThroughLegs through_legs(const WorldView& world, const Tsa& tsa, int lane, const Vec2& beyond) const;
  void add_through(const WorldView& world, const Tsa& tsa, int lane, const Vec2& beyond, BehaviorData& data) const;
  // Another ship not proceeding with the lane's flow near the way in.
  bool obstructed(const WorldView& world, const Tsa& tsa, int lane, const ThroughLegs& legs) const;
  // [m] see margin_lengths.
  double margin_m(const WorldView& world) const;
  // False when the intended track does not cross the TSA at all.
  bool add_crossing(const WorldView& world, const Tsa& tsa, const Vec2& goal, BehaviorData& data,
                    TsaAction* action) const;

  Rule10Config cfg_;
  std::vector<TsaDecision> decisions_;
  // TSAs (index) own began to join by choice, with the goal it joined for.
  std::map<int, Vec2> joining_;
};

}  // namespace helmsman
