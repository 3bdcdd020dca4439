// Planning helpers shared by the combiners (potential_field: alg. 8;
// search_tree: SPEC section 4), moved out of the potential-field combiner
// so that both plan with the same ship model and the same route:
//  - the target-directed step of alg. 8 (aim at the next funnel corner or
//    the goal; ahead / at the side / behind; corner speeds; braking so the
//    goal is not overshot; crab angle against drift), keys "combiner.*";
//  - the simulator's kinematics for one plan step (eq. 2.14-2.19, speed and
//    heading ramping linearly over dt, drift);
//  - the validity test: the hull inside the route polygons (relaxed when
//    the ship already violates it);
//  - the route's aim points (funnel corners moved into their gates, the
//    goal) and the distance to go along them;
//  - sampling the field of the behaviour data (sum, normalised repulsion,
//    strongest repulsive force).
// Everything here is a pure function of one planning cycle's inputs.
#pragma once

#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace helmsman::plan {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Target-directed behaviour of the combiners (keys "combiner.*"), shared by
// the potential field (PotentialFieldConfig::target) and the search tree.
struct TargetParams {
  double ahead_angle_rad = 0.5236;   // [rad] (0, pi]: target "ahead" below this (30 deg, alg. 8)
  double side_angle_rad = 1.0472;    // [rad] [ahead, pi]: "at the side" below this (60 deg)
  // [-] [0, 1]: speed for turning in to a target far to the side or behind,
  // as a fraction of v_max, clipped to the limits (thesis: the lower limit;
  // 0.3 keeps steerage way, turning circle 30 m at 0.1 rad/s for v_max 10).
  double turn_in_speed_frac = 0.3;
  // [turning diameters] [0, 1000]: ... unless the target is farther than
  // this many turning diameters (2 v_max / omega_max); 0: always slow.
  // Nearer, the speed is kept too when the turn at speed fits
  // (PlanContext::turn_in_fits_at_speed: the goal outside the turning
  // circle, open water for a full-speed turn, the turn allowed); 0 still
  // always slows (alg. 8).
  double turn_in_room_diameters = 10.0;
  // [ship lengths] > 0: d_nearTgt; a stopping plan ends within this distance
  // of the goal at speed ~ 0 (= task.arrival_radius_lengths).
  double near_target_lengths = 0.25;
  // [-] (0, 1]: "speed ~ 0" below this fraction of v_max (0.2 m/s at 10 m/s).
  double stopped_speed_frac = 0.02;
  // [ship lengths] >= 0: aim this far from a path corner into the water,
  // along its gate (at most half the gate), not at the coast's vertex.
  double corner_clearance_lengths = 1.5;
  // [ship lengths] > 0: a corner counts as reached within this distance
  // (or once the ship is past its gate); a pass-through goal likewise.
  double corner_reach_lengths = 1.0;
  // [-] > 0: a corner turning through angle theta is taken no faster than
  // omega_max * r with r (1 - cos theta) = frac * gate width, i.e. the turn
  // drifts out by at most frac of the gate (half of it by default).
  double corner_width_frac = 0.5;
  // [ship lengths] >= 0: aim to stop this much short of the goal (braking margin).
  double stop_margin_lengths = 0.05;
  // [-] [0, 1]: plans may go astern down to frac * v_min (0: never astern;
  // the thesis's case C reversed, a defect).
  double astern_speed_frac = 0.0;
  // [rad] [0, pi/2]: drift (wind, current) is compensated by a crab angle up to this.
  double max_crab_rad = 0.7854;

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v(ahead_angle_rad, "combiner.ahead_angle_rad", 0.0, 3.1416, "rad",
      "target within this angle of the heading counts as ahead: go at the upper speed limit (30 deg, alg. 8)");
    v(astern_speed_frac, "combiner.astern_speed_frac", 0.0, 1.0, "-",
      "plans may go astern down to this fraction of v_min (0: never astern)");
    v(corner_clearance_lengths, "combiner.corner_clearance_lengths", 0.0, 100.0, "ship lengths",
      "aim this far from a route corner (a coast vertex) into the water, along its gate, at most half the gate");
    v(corner_reach_lengths, "combiner.corner_reach_lengths", 0.01, 100.0, "ship lengths",
      "a route corner (or pass-through goal) counts as reached within this distance, or once past its gate");
    v(corner_width_frac, "combiner.corner_width_frac", 0.01, 10.0, "-",
      "corner speed limit: a turn through theta drifts out r (1 - cos theta) <= this fraction of the corner's "
      "gate");
    v(max_crab_rad, "combiner.max_crab_rad", 0.0, 1.5708, "rad",
      "largest crab angle used to compensate wind and current drift");
    v(near_target_lengths, "combiner.near_target_lengths", 0.01, 100.0, "ship lengths",
      "d_nearTgt: a stopping plan ends within this distance of the goal at speed ~0 (= "
      "task.arrival_radius_lengths)");
    v(side_angle_rad, "combiner.side_angle_rad", 0.0, 3.1416, "rad",
      "target within this angle (and beyond ahead_angle) is at the side: keep speed while turning in (60 deg)");
    v(stop_margin_lengths, "combiner.stop_margin_lengths", 0.0, 10.0, "ship lengths",
      "brake to stop this much short of the goal");
    v(stopped_speed_frac, "combiner.stopped_speed_frac", 0.0001, 1.0, "-",
      "speed ~0 below this fraction of v_max (0.2 m/s at 10 m/s)");
    v(turn_in_speed_frac, "combiner.turn_in_speed_frac", 0.0, 1.0, "-",
      "speed (fraction of v_max, within the limits) for turning in to a target far to the side or behind");
    v(turn_in_room_diameters, "combiner.turn_in_room_diameters", 0.0, 1000.0, "turning diameters",
      "no slowing to turn in when the target is farther than this many turning diameters (2 v_max / omega_max):"
      " it is reached at full speed after the turn (a 150 m ship turning back after a manoeuvre slowed to 30 % "
      "with 14 km to go); 0: always slow");
  }
  static TargetParams from_params(const std::map<std::string, double>& params);
};

// What a plan step achieves over dt: the heading change dpsi in
// [-omega_max dt, +omega_max dt] and the end speed within the acceleration
// limits. The first step of a plan is exactly a command (psi + dpsi, v_end).
struct Step {
  double dpsi_rad = 0.0;
  double v_end_mps = 0.0;
};

// Kinematic state of a plan node.
struct PlanState {
  Vec2 pos_m = Vec2::Zero();
  double psi_rad = 0.0;
  double v_mps = 0.0;
};

// A point to steer at: a path corner (offset into the water) or the goal.
struct Aim {
  Vec2 p_m = Vec2::Zero();
  bool is_goal = false;
  int gate = -1;                   // route gate the corner belongs to (last one with it as an end)
  double rest_m = 0.0;             // path length from p_m to the goal
  double corner_speed_mps = kInf;  // speed limit at this corner
};

// Field of the behaviour data at one point and time offset.
struct FieldSample {
  Vec2 force = Vec2::Zero();      // [m] sum of all sources (eq. 4.10)
  double penetration = 0.0;       // [-] sum |F_i| / |c_i| of the repulsive sources but the route bounds
  Vec2 strongest = Vec2::Zero();  // [m] largest single repulsive force
};
// Sources that do not give a finite force are ignored.
FieldSample sample_field(const std::vector<PotentialSource>& sources, const Vec2& p_m, double t_s);

// What a planned state must satisfy: the hull inside the route polygons
// (route_hull), only the centre inside the mesh (mesh_centre: the ship
// already violates the route), or nothing (off the mesh).
enum class Validity { none, mesh_centre, route_hull };

// One planning cycle's ship, limits, route and aims.
class PlanContext {
 public:
  // dt_s: plan step; integration_step_s: kinematic sub-step inside it;
  // turns: the directions no step may turn (clamp_step). world.own_class
  // must be set.
  PlanContext(const WorldView& world, const SpeedLimits& lim, const TargetParams& tp, double dt_s,
              double integration_step_s, const TurnLimits& turns = {});

  const WorldView& world() const { return world_; }
  const TargetParams& params() const { return tp_; }
  double length_m() const { return length_m_; }
  double beam_m() const { return beam_m_; }
  double omega_radps() const { return omega_; }
  double a_up_mps2() const { return a_up_; }
  double a_down_mps2() const { return a_down_; }  // > 0
  double dt_s() const { return dt_; }
  int substeps() const { return substeps_; }
  double v_lo_mps() const { return v_lo_; }      // plan's speed range: limits, astern_speed_frac
  double v_hi_mps() const { return v_hi_; }
  const Vec2& drift_mps() const { return drift_; }
  double reach_m() const { return reach_; }
  double near_m() const { return d_near_; }
  double stopped_mps() const { return v_stop_; }
  double margin_m() const { return margin_; }
  // Speed of a ship holding position (no goal): 0 within the limits.
  double hold_speed() const { return std::clamp(0.0, v_lo_, v_hi_); }
  // Time to stop from v plus two steps.
  double stop_time_s(double v) const { return std::abs(v) / std::max(a_down_, tol::kAccelFloor_mps2) + 2.0 * dt_; }

  // --- route and validity ---
  bool has_route_polygons() const { return !route_polys_.empty(); }
  // Largest route polygon index (into route.polygons) containing p, -1 if none.
  int route_index_of(const Vec2& p) const;
  bool in_route(const Vec2& p) const;
  bool hull_in_route(const Vec2& c, double psi) const;
  bool centre_in_mesh(const Vec2& p) const;
  // Fixes the validity mode from the root: the hull in the route; relaxed
  // when the ship already violates it (else every successor would fail and
  // it could never return) to the centre in the mesh, or to nothing when it
  // is off the mesh.
  void choose_validity(const Vec2& pos, double psi);
  Validity validity() const { return mode_; }
  bool valid(const Vec2& pos, double psi) const;

  // --- aims ---
  const std::vector<Aim>& aims() const { return aims_; }
  // Next aim not yet reached, starting from k: within reach, or past its
  // gate (or, for a corner without gate, past the perpendicular towards the
  // next aim).
  int advance(int k, const Vec2& pos, int route_index) const;
  // Path distance from pos to the goal via aims[aim..] (infinite without a goal).
  double goal_distance(int aim, const Vec2& pos) const;
  // The plan may end here: holding and stopped, or at the goal (stopped
  // within d_nearTgt when stopping, within reach when passing through).
  bool near_target(int aim, const Vec2& pos, double v) const;

  // --- steps ---
  // dpsi within the turn rate and the turn limits (a forbidden direction
  // gives 0), v within the plan's range and the accelerations.
  Step clamp_step(double v0, double dpsi, double v) const;
  const TurnLimits& turn_limits() const { return turns_; }
  // End speed of one step from v0 that lies on the braking curve for d.
  double braking_speed(double v0, double d) const;
  // Heading whose ground track (with drift) points along `course`.
  double crab(double course, double v) const;
  // Alg. 8 target-directed step (targetAhead / targetAtSide / else,
  // adjustSpeedToApproachingTarget). `in_field`: the state is inside a
  // repulsive source's range (keep speed instead of slowing to turn in);
  // `offset_rad`: course offset added to the aim's direction; holding (no
  // aims): stop on `hold_heading_rad`. `approaching` receives whether the
  // goal is within braking distance (plus a step). `why` (when given)
  // receives what chose the step's speed below the upper limit (debug:
  // "turn-in speed", "kept at the side", ...; "" when it is the limit).
  Step target_step(const PlanState& n, int aim, bool in_field, double offset_rad, double hold_heading_rad,
                   bool& approaching, std::string* why = nullptr) const;
  // Highest speed from which the corners ahead (from aim) and, when
  // stopping, the goal can still be taken with |a_min| (infinite when none
  // limits it). What target_step() keeps to.
  double approach_speed_cap(int aim, const Vec2& pos) const;
  // The simulator's kinematics (eq. 2.14-2.19) for one plan step, commanded
  // as the combiners command the ship: speed and heading ramp linearly over
  // dt, with drift.
  PlanState integrate(const PlanState& n, const Step& s) const;
  // The turn in for target_m, dpsi_rad (> 0 port) from n's heading, can be
  // made at n's speed: in the kinematic model (eq. 2.15) the turn rate
  // omega_max does not depend on speed, so slowing only shrinks the turning
  // circle (radius v / omega_max). It is needed only when the target lies
  // inside the circle on the side of the turn (at speed own would circle
  // round it), when there is no open water for it (the whole turning circle
  // at full speed on that side in the water the plan may use, valid(): a
  // channel's banks), or when a rule forbids the turn (the turn limits).
  bool turn_in_fits_at_speed(const PlanState& n, double dpsi_rad, const Vec2& target_m) const;

 private:
  void build_aims();

  const WorldView& world_;
  const VesselClass& cls_;
  TargetParams tp_;
  double length_m_ = 0, beam_m_ = 0, omega_ = 0, a_up_ = 0, a_down_ = 0;
  double dt_ = 1;
  int substeps_ = 1;
  double v_lo_ = 0, v_hi_ = 0;
  Vec2 drift_ = Vec2::Zero();
  double d_near_ = 0, v_stop_ = 0, reach_ = 0, margin_ = 0;
  std::vector<const Polygon*> route_polys_;
  std::vector<Aim> aims_;
  Validity mode_ = Validity::none;
  TurnLimits turns_;
};

// The start of a planning cycle, the same for both combiners.

// The world with an own class: world's, or (a contract violation: plan
// with defaults, never crash) a default VesselClass.
WorldView with_own_class(const WorldView& world);
// The corner memory (memo_aim, the aim already reached) survives only while
// the route's path is the same: a new path (kept in memo_path_m) resets it.
void keep_corner_memo(const WorldView& w, std::vector<Vec2>& memo_path_m, int& memo_aim);

// The tail of a planning cycle, the same for both combiners: from the
// chosen plan to the Command and the debug output.

// Flies a plan's first step at its own rates: the simulator approaches the
// step's end heading and speed at what the plan assumed, so a plan that
// eases off by 0.03 m/s over dt does not brake at |a_min| every 0.1 s tick.
void command_first_step(Command& cmd, const Step& first, const ShipSnapshot& own, double dt_s);
// Without a step to fly (holding, or the fallback): full rate towards
// cmd.v_target_mps.
void command_full_rate(Command& cmd, const ShipSnapshot& own, const VesselClass& cls);
// Never NaN (Combiner::combine's contract): a non-finite speed, rate or
// acceleration becomes 0, a non-finite heading the ship's own (or 0).
void sanitize_command(Command& cmd, const ShipSnapshot& own);
// The reasons of a partial plan (valid for valid_s [s]) and of none.
std::string partial_plan_reason(double valid_s, bool exhausted);
std::string no_plan_reason(bool exhausted);
// Resets debug and fills what does not depend on the plan tree's shape.
void begin_plan_debug(PlanDebug& debug, const char* combiner, bool valid, const std::string& reason,
                      const SpeedLimits& lim, int nodes_expanded);
// One debug node: the state t_s [s] into the plan.
PlanNode plan_node(int parent, double t_s, const PlanState& s, bool invalid, bool chosen);

}  // namespace helmsman::plan
