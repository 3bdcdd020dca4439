// Combiner "search_tree" (thesis ch. 4.1.1.5 "Kombinationsansatz:
// Suchbaum (verworfen)", ch. 6.1-6.2; SPEC section 4), the approach the
// thesis designed, dropped for its run time (~10 s for 9^5 nodes) and
// recommended as future work.
//
// From the current state the tree branches every dt over the nine commands
// a in {a_min, 0, a_max} x omega in {-omega_max, 0, +omega_max} (b = 9),
// held for one step; dt = dt_turn_rad / omega_max, so that one step turns
// about 30 deg (5.2 s at 0.1 rad/s; 26 s for a 150 m ship at 0.02 rad/s).
// Branches that cannot change the speed any more (at a limit) are dropped,
// as in the thesis. A tenth branch, the alg. 8 target-directed step
// (plan_support.h: aim at the next funnel corner or the goal, brake for the
// goal and the corners) gives the tree the exact approach and stop that
// full-rate steps cannot (target_branch; off for the thesis's tree).
//
// A plan's score J [m] (lower is better) is
//   the route-aware distance to go at its leaf (eq. 4.6, on the funnel path)
//   + at every node: the time-variant field F(t_k, x_k) of the behaviour
//     data (normalised repulsion, a repulsive line crossed since the
//     parent, the route bounds, the distance from attractive sources:
//     stand-on course, manoeuvre lines, rule 10's lanes weighted w_lane),
//     hull-to-hull clearance to the other ships predicted on their present
//     speed and turn rate, the deviation from the plain target-directed
//     step (manoeuvres must be worth it: no snaking), speed loss (rule 8:
//     course changes before speed changes), port turns where COLREG
//     forbids them (rule 14 head-on, rule 17(c));
//   + once per other ship: passing it on the wrong side (give-way in rule
//     14 / 15: the other must pass on own's port side) and crossing ahead of
//     a stand-on vessel (give-way in rule 15), along the plan and, beyond the
//     horizon, on the leaf's course;
//   + at the leaf: speed that cannot be stopped before a stopping goal.
// Every cost is in metres (a weight times the length of a full-speed step
// v_max dt), so the weights read as "worth so many steps of detour".
// Hard constraints (a node is invalid): the hull leaves the route polygons
// (plan_support.h), the normalised repulsion exceeds force_threshold, or a
// hull comes closer to another's than clearance_hard_lengths (both unless
// the plan escapes: less than at the parent / than now).
// Roles come from the behaviour data (rule_module.h): a repulsive source of
// origin "rule14" about ship X makes own the give-way vessel in a head-on
// situation with X, one of "rule15" in a crossing; an attractive directed
// line of an encounter rule (12-15, 18) without a repulsive one makes own
// the stand-on vessel: it keeps course and speed (no clearance cost, the
// hard clearance only within the rule-17 window) until "rule17" sources
// appear; never to port for a ship on its port side (17(c)).
// Turn restrictions of the behaviour data (rule 19(d), combiner.h) are hard:
// no branch turns a forbidden way, and the target-directed step is held
// straight instead.
//
// Search (search = 0, default): beam search. Depth by depth the
// beam_width best nodes by g + h (h = the distance to go that even full
// acceleration straight at the goal cannot remove: a lower bound, every
// cost is >= 0), at most one per cell of (position, heading, speed)
// (dedup_*), are expanded; children whose bound cannot beat the best leaf
// found are dropped. The cycle costs at most depth x beam_width x branches
// nodes (~3700 by default). Warm start: before the search, the previous
// cycle's best plan (re-simulated from the present state, as it is and
// shifted by one step) and the plain target-directed chain are scored; the
// best of them is the first incumbent and their nodes are candidates of the
// beam, so a plan found once is not lost to the beam's width.
// search = 2: best-first branch and bound on the same bound; with
// heuristic_weight 1 and no dedup it returns the tree's optimum (the test
// oracle), but from rest among many near-equal early alternatives it needs
// far more nodes than the beam (budget max_nodes).
// search = 1: the exhaustive tree (every branch to the horizon, no bound,
// no dedup), optionally in parallel over the root's branches (threads);
// the thesis's 9^5 benchmark.
//
// The command is the first step of the best plan: v_target = its end speed
// at a = |dv| / dt, psi_target = the heading at its end at omega = |dpsi| /
// dt (the simulator approaches both at those rates); a ship faster than the
// upper speed limit (or slower than the lower one) changes speed at the full
// rate instead. Without a complete plan the deepest valid branch is taken
// when it lasts longer than the time to stop plus two steps; otherwise the command slows down at full
// deceleration and turns away from the strongest repulsion (or the nearest
// ship), PlanDebug::plan_valid = false. Never NaN.
//
// Deterministic: fixed branch order (target-directed, then straight,
// starboard, port; keep, accelerate, decelerate), ties broken by creation
// order, the parallel search merged in branch order. State kept between
// cycles: the previous best plan (warm start) and the path corner reached.
#pragma once

#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/combiners/plan_support.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace helmsman {

// Keys "search_tree.*" (and "combiner.*" for the target-directed step,
// shared with the potential-field combiner). Defaults for ships of tens of
// metres at ~10 m/s, in steps, ship lengths, sizes (size_own + size_other,
// size = max(length, beam), as rule_module.h) and seconds so they scale.
struct SearchTreeConfig {
  plan::TargetParams target;  // combiner.*

  // --- tree ---
  // [rad] (0, pi]: dt = dt_turn_rad / omega_max: one step turns ~30 deg at
  // full rate (thesis ch. 4.1.1.5); 5.2 s at 0.1 rad/s.
  double dt_turn_rad = 0.52;
  double dt_min_s = 0.5;              // [s] > 0: ... but at least
  double dt_max_s = 30.0;             // [s] >= dt_min_s: ... and at most
  // [steps] [1, 20]: t_max = horizon_steps dt; 8 steps = 41.6 s, 420 m at 10 m/s:
  // two 10 m/s ships closing head-on from 830 m meet within the horizon.
  int horizon_steps = 8;
  // [-] [1, 100]: kinematic sub-steps per plan step; 2: each turns at most
  // 15 deg, the chord of a full-rate step is then 0.3 % (0.15 m of 52 m) short.
  int substeps = 2;
  bool target_branch = true;          // [0/1] the alg. 8 target-directed step as a 10th branch
  // [0/1] drop the accelerate / decelerate branch when the speed limit
  // makes it equal to keeping speed (thesis); 0: the full b^d tree.
  bool skip_saturated = true;
  int search = 0;                     // [-] 0 beam, 1 exhaustive, 2 best-first branch and bound
  // [-] [1, 10000]: beam search: nodes kept per depth. 48 x 8 steps x ~9.5
  // branches ~ 3700 nodes per cycle.
  int beam_width = 48;
  int max_nodes = 20000;              // [-] >= 11: budget per cycle (nodes created), beam and best-first
  // [-] [1, 5]: f = g + w h; 1 keeps the bound admissible (the optimum of
  // the tree), larger finds a good plan with fewer nodes.
  double heuristic_weight = 1.0;
  // [-] [0, 10]: dedup cell size as a fraction of a full-speed step v_max dt
  // (0 switches dedup off); heading bin [rad] (0, pi]; speed bin as a
  // fraction of a_max dt (0, 10].
  double dedup_cell_frac = 0.2;
  double dedup_heading_rad = 0.15;
  double dedup_speed_frac = 0.5;
  bool warm_start = true;             // [0/1] score the previous plan first (incumbent)
  int threads = 1;                    // [-] [1, 64]: exhaustive search: threads over the root's branches
  int debug_nodes = 400;              // [-] >= 0: explored nodes sampled into PlanDebug (besides the plan)

  // --- scores (weights in full-speed steps v_max dt per unit) ---
  // [steps] >= 0 per node x sum |F_i| / |c_i| of the repulsive sources but the
  // route bounds (a line crossed between two nodes counts 1): crossing a
  // point source's range through its centre costs about one range of
  // detour. More keeps wider off, but in narrow water (rule 9 channel with
  // traffic) and when overtaking the ship then waits outside the ranges.
  double w_field = 1.0;
  double w_route_bounds = 1.0;        // [steps] >= 0 per node x the route bounds' sum |F_i| / |c_i|
  // [steps] >= 0 per node x min(d / |c|, 1) for each attractive source (0 past
  // a directed line's end): being away from a stand-on line, a manoeuvre
  // line or the goal costs this much per step.
  double w_attract = 0.5;
  // [steps] >= 0 the same for rule 10's lines (lane entry -> exit, crossing at
  // right angles): they prescribe the track (rule 10(b), (c)).
  double w_lane = 3.0;
  // [steps] >= 0 per node x |sin| of the angle between own's heading and the
  // first rule-10 directed line within its range (not past its end; the
  // lines are a chain, lead-in -> entry -> along the lane): rule 10 sets
  // headings as well as tracks (join at a small angle, 10(b)(iii); cross at
  // right angles, 10(c)). Without it the tree held a 40 deg course across a
  // 30 deg join line and entered the lane at 37 deg (evaluation 5.1.5; 3
  // was too weak there, 10 to 100 pass). 10: a heading 10 deg off costs 1.7
  // steps per node, more than the detour of turning onto the line.
  double w_lane_heading = 10.0;
  // [-] > 0: hard limit on the normalised repulsion (as alg. 8's
  // F_threshold): above it a node is invalid unless lower than its parent's.
  double force_threshold = 0.8;
  // [-] >= 0 per metre of progress lost below the reference speed (upper
  // limit, or what the corners and a stopping goal allow): on top of the
  // distance to go, so that a course change is cheaper than slowing (rule 8).
  double w_speed_loss = 0.5;
  // [ship lengths] >= 0: within this of a stopping goal the speed-loss
  // reference is scaled by cos(bearing of the goal), floored at 0: with the
  // goal abeam or astern the ship turns towards it slowly instead of a loop
  // round it at speed (evaluation 5.1.8). 3 L: about the turning circle's
  // diameter at the approach speeds there.
  double slow_turn_goal_lengths = 3.0;
  // [steps] >= 0 per node x the step's deviation from the plain target-directed
  // step (the larger of turn / full-rate turn and speed change / full-rate
  // change, in [0, 2]): a manoeuvre must be worth more than this, so that
  // nearly equal plans do not alternate (snaking) and the plain plan wins
  // where nothing is in the way.
  double w_deviation = 0.1;
  // Hull-to-hull clearance to every other ship (predicted on its present
  // speed and turn rate): cost w_clearance per node, linear from 0 at
  // clearance_soft_lengths to w at clearance_hard_lengths x the longer
  // ship's length; closer is invalid unless it is closer now already.
  double w_clearance = 4.0;               // [steps] >= 0
  double clearance_soft_lengths = 3.0;    // [ship lengths] >= hard
  double clearance_hard_lengths = 1.0;    // [ship lengths] >= 0
  // [steps] >= 0 once per ship, for passing a give-way rule 14 / 15 ship on
  // own's starboard side (CPA within passing_range_sizes sizes, fading out
  // to twice that).
  double w_wrong_side = 10.0;
  double passing_range_sizes = 4.0;       // [sizes] > 0 (= situation.d_cpa_max_sizes)
  // [steps] >= 0 once per ship, for crossing a rule-15 stand-on vessel's track
  // ahead of it, by less than max(cross_ahead_min_sizes sizes, its speed x
  // cross_ahead_time_s), fading out to twice that.
  double w_cross_ahead = 10.0;
  double cross_ahead_time_s = 60.0;       // [s] >= 0
  double cross_ahead_min_sizes = 4.0;     // [sizes] >= 0
  // [steps] >= 0 per node x (dpsi / omega_max dt) turned to port while a
  // head-on give-way ship (rule 14) or a rule-17 ship on own's port side
  // (17(c)) is still ahead of own's beam and not passed.
  double w_port_turn = 1.0;
  // [steps] >= 0 per node x (dpsi / omega_max dt) to port, always: breaks
  // symmetric ties to starboard (rules 8, 14, 17 practice).
  double port_turn_bias = 0.05;
  // [-] >= 0 per metre that the leaf's speed cannot be stopped before a
  // stopping goal (v^2 / 2 |a_min| beyond the distance to go).
  double w_overshoot = 1.0;
  // [s] >= 0: passing side and crossing ahead are also judged on the leaf's
  // course (both ships straight on) up to this long after the horizon.
  double extrapolate_s = 120.0;
  // [-] [0.1, 20] (= rule17.turn_time_factor): a stand-on ship keeps course
  // and speed (rule 17(a)(i)): no clearance cost for the ship it stands on
  // for, and the hard clearance only within this / omega_max of now (the
  // last-moment window of rule 17, where that layer takes over).
  double stand_on_guard_factor = 2.0;

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(target);
    v(dt_turn_rad, "search_tree.dt_turn_rad", 0.001, 3.1416, "rad",
      "plan step dt = this / omega_max: one step turns ~30 deg at full rate (5.2 s at 0.1 rad/s)");
    v(dt_min_s, "search_tree.dt_min_s", 0.01, 600.0, "s", "lower bound of the plan step dt");
    v(dt_max_s, "search_tree.dt_max_s", 0.01, 600.0, "s", "upper bound of the plan step dt");
    v(horizon_steps, "search_tree.horizon_steps", 1.0, 20.0, "steps",
      "t_max = horizon_steps * dt (41.6 s at dt 5.2 s)");
    v(substeps, "search_tree.substeps", 1.0, 100.0, "sub-steps",
      "kinematic sub-steps per plan step (2: each turns at most 15 deg)");
    v(target_branch, "search_tree.target_branch", 0.0, 1.0, "0/1",
      "the alg. 8 target-directed step as a 10th branch (exact stop at the goal, corner speeds); 0: the "
      "thesis's b = 9");
    v(skip_saturated, "search_tree.skip_saturated", 0.0, 1.0, "0/1",
      "drop accelerate/decelerate branches that the speed limits make equal to keeping speed (thesis); 0: the "
      "full b^d tree");
    v(search, "search_tree.search", 0.0, 2.0, "mode",
      "0 beam search (default), 1 exhaustive tree (benchmark), 2 best-first branch and bound (the tree's "
      "optimum; test oracle)");
    v(beam_width, "search_tree.beam_width", 1.0, 10000.0, "nodes",
      "beam search: nodes kept per depth (48 x 8 steps x ~9.5 branches ~ 3700 nodes)");
    v(max_nodes, "search_tree.max_nodes", 11.0, 10000000.0, "nodes",
      "budget per cycle (nodes created), beam and best-first");
    v(heuristic_weight, "search_tree.heuristic_weight", 1.0, 5.0, "-",
      "f = g + w h; 1 keeps the estimate optimistic (the tree's optimum), more finds a good plan with fewer "
      "nodes");
    v(dedup_cell_frac, "search_tree.dedup_cell_frac", 0.0, 10.0, "-",
      "of a full-speed step v_max dt: nodes of one depth in one cell (with heading and speed bins) keep only "
      "the better; 0: off");
    v(dedup_heading_rad, "search_tree.dedup_heading_rad", 0.001, 3.1416, "rad", "heading bin of the dedup cells");
    v(dedup_speed_frac, "search_tree.dedup_speed_frac", 0.001, 10.0, "-",
      "speed bin of the dedup cells, as a fraction of a_max dt");
    v(warm_start, "search_tree.warm_start", 0.0, 1.0, "0/1",
      "score the previous best plan (as it is and shifted by one step) first, as the incumbent of the bound");
    v(threads, "search_tree.threads", 1.0, 64.0, "threads", "exhaustive search: threads over the root's branches");
    v(debug_nodes, "search_tree.debug_nodes", 0.0, 100000.0, "nodes",
      "explored nodes sampled into the debug message besides the plan");
    v(w_field, "search_tree.w_field", 0.0, 1000.0, "steps",
      "per node x sum |F_i|/|c_i| of the repulsive sources but the route bounds (through a point's centre ~1 "
      "range)");
    v(w_route_bounds, "search_tree.w_route_bounds", 0.0, 1000.0, "steps",
      "per node x the route bounds' sum |F_i|/|c_i|");
    v(w_attract, "search_tree.w_attract", 0.0, 1000.0, "steps",
      "per node x min(d/|c|, 1) for each attractive source (0 past a directed line's end): stand-on line, "
      "manoeuvre line, goal");
    v(w_lane, "search_tree.w_lane", 0.0, 1000.0, "steps",
      "the same for rule 10's lines (lane entry -> exit, crossing at right angles): they prescribe the track");
    v(w_lane_heading, "search_tree.w_lane_heading", 0.0, 1000.0, "steps",
      "per node x |sin| of own's heading against a rule-10 directed line in range: join at a small angle, cross"
      " at right angles");
    v(force_threshold, "search_tree.force_threshold", 0.001, 100.0, "-",
      "hard limit on the normalised repulsion of a node (as alg. 8's F_threshold), unless lower than at its "
      "parent");
    v(slow_turn_goal_lengths, "search_tree.slow_turn_goal_lengths", 0.0, 100.0, "ship lengths",
      "within this of a stopping goal the speed-loss reference x cos(goal bearing), >= 0: turn towards a goal "
      "abeam slowly, no loop");
    v(w_speed_loss, "search_tree.w_speed_loss", 0.0, 1000.0, "-",
      "per metre of progress lost below the reachable reference speed, on top of the distance to go (rule 8)");
    v(w_deviation, "search_tree.w_deviation", 0.0, 1000.0, "steps",
      "per node x the step's deviation from the plain target-directed step (full-rate turn = 1): manoeuvres "
      "must be worth it");
    v(w_clearance, "search_tree.w_clearance", 0.0, 1000.0, "steps",
      "per node, linear from 0 at the soft to this at the hard hull-to-hull clearance to a predicted other ship");
    v(clearance_soft_lengths, "search_tree.clearance_soft_lengths", 0.0, 100.0, "ship lengths",
      "soft hull-to-hull clearance (longer ship's length)");
    v(clearance_hard_lengths, "search_tree.clearance_hard_lengths", 0.0, 100.0, "ship lengths",
      "closer is invalid (unless closer now already: then 0.8 of the present clearance)");
    v(w_wrong_side, "search_tree.w_wrong_side", 0.0, 1000.0, "steps",
      "once per ship: a give-way rule 14/15 ship passed on own's starboard side (CPA within the passing range)");
    v(passing_range_sizes, "search_tree.passing_range_sizes", 0.01, 100.0, "sizes",
      "passing side counts fully at a CPA within this (= situation.d_cpa_max_sizes), fading out at twice");
    v(w_cross_ahead, "search_tree.w_cross_ahead", 0.0, 1000.0, "steps",
      "once per ship: crossing a rule-15 stand-on vessel's track ahead of it");
    v(cross_ahead_time_s, "search_tree.cross_ahead_time_s", 0.0, 3600.0, "s",
      "crossing ahead counts fully within max(min sizes, its speed x this) ahead of it, fading out at twice");
    v(cross_ahead_min_sizes, "search_tree.cross_ahead_min_sizes", 0.0, 100.0, "sizes",
      "see search_tree.cross_ahead_time_s");
    v(w_port_turn, "search_tree.w_port_turn", 0.0, 1000.0, "steps",
      "per full-rate port step while a rule-14 ship, a rule-17 ship on the port side or (restricted visibility)"
      " any ship is ahead");
    v(port_turn_bias, "search_tree.port_turn_bias", 0.0, 100.0, "steps",
      "per full-rate port step, always: symmetric ties go to starboard");
    v(w_overshoot, "search_tree.w_overshoot", 0.0, 1000.0, "-",
      "per metre a leaf's stopping distance exceeds the distance to a stopping goal");
    v(extrapolate_s, "search_tree.extrapolate_s", 0.0, 3600.0, "s",
      "passing side and crossing ahead are also judged on the leaf's course (both straight on) up to this "
      "beyond the horizon");
  }
  static SearchTreeConfig from_params(const std::map<std::string, double>& params);
};

class SearchTreeCombiner : public Combiner {
 public:
  explicit SearchTreeCombiner(SearchTreeConfig cfg = {}) : cfg_(cfg) {}
  const char* name() const override { return "search_tree"; }
  Command combine(const WorldView& world, const BehaviorData& data, PlanDebug* debug) override;
  const SearchTreeConfig& config() const { return cfg_; }
  // Forgets the previous plan and the corner reached (e.g. a new run).
  void reset() {
    memo_actions_.clear();
    memo_path_m_.clear();
    memo_aim_ = 0;
  }

 private:
  SearchTreeConfig cfg_;
  // Warm start: the previous cycle's best plan as branch indices, when made.
  std::vector<int8_t> memo_actions_;
  double memo_t_s_ = 0.0;
  double memo_dt_s_ = 0.0;
  // Corner memory: index of the aim point reached along this path.
  std::vector<Vec2> memo_path_m_;
  int memo_aim_ = 0;
};

}  // namespace helmsman
