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

// Target-directed behaviour of the combiners (keys "combiner.*"; documented
// in combiners/potential_field_combiner.h, PotentialFieldConfig).
struct TargetParams {
  double ahead_angle_rad = 0.5236;         // [rad] (0, pi]
  double side_angle_rad = 1.0472;          // [rad] [ahead, pi]
  double turn_in_speed_frac = 0.3;         // [-] [0, 1] of v_max
  // [turning diameters] [0, 1000] ... but not when the target is farther than
  // this many turning diameters 2 v_max / omega_max (0: always slow).
  double turn_in_room_diameters = 10.0;
  double near_target_lengths = 0.25;       // [ship lengths] > 0: d_nearTgt
  double stopped_speed_frac = 0.02;        // [-] (0, 1] of v_max: "speed ~ 0"
  double corner_clearance_lengths = 1.5;   // [ship lengths] >= 0
  double corner_reach_lengths = 1.0;       // [ship lengths] > 0
  double corner_width_frac = 0.5;          // [-] > 0
  double stop_margin_lengths = 0.05;       // [ship lengths] >= 0
  double astern_speed_frac = 0.0;          // [-] [0, 1] of v_min
  double max_crab_rad = 0.7854;            // [rad] [0, pi/2]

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
  // goal is within braking distance (plus a step).
  Step target_step(const PlanState& n, int aim, bool in_field, double offset_rad, double hold_heading_rad,
                   bool& approaching) const;
  // Highest speed from which the corners ahead (from aim) and, when
  // stopping, the goal can still be taken with |a_min| (infinite when none
  // limits it). What target_step() keeps to.
  double approach_speed_cap(int aim, const Vec2& pos) const;
  // The simulator's kinematics (eq. 2.14-2.19) for one plan step, commanded
  // as the combiners command the ship: speed and heading ramp linearly over
  // dt, with drift.
  PlanState integrate(const PlanState& n, const Step& s) const;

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
