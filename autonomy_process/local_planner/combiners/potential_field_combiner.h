// Combiner "potential_field" (thesis ch. 4.1.1.5 "Kombinationsansatz:
// Potentialfeld", ch. 4.2.4.4, alg. 8; SPEC section 4).
//
// Every cycle it plans from the current state in steps of dt up to t_max:
//  1. target-directed step: aim at the next not yet reached corner of the
//     route's funnel path (offset into the water along its gate), or the
//     goal; target ahead (< ahead_angle) -> upper speed limit, at the side
//     (< side_angle) -> keep speed (at least the turn-in speed), else slow to
//     the turn-in speed unless the turn at speed reaches the target in the
//     water the plan may use (PlanContext::turn_in_fits_at_speed); brake so the goal is not overshot (v^2 = 2 |a_min|
//     d) and so a sharp corner is taken at a speed whose turning circle fits
//     its gate;
//  2. step the kinematics (the simulator's model, eq. 2.14-2.19, with drift);
//  3. improveByPotential: move the new state along the field force
//     F((i+1) dt, x) within the turn-rate and acceleration limits, iterating
//     until n_max, |F| < F_ignore or both limits saturate;
//  4. the new state is invalid when the ship's hull leaves the route
//     polygons or the summed (normalised) repulsive strength exceeds the
//     threshold (unless it is lower than at the parent: escaping is allowed);
//  5. backtracking: when a successor fails, the mirrored alternative
//     (-dpsi, -dv relative to the target-directed step) is tried; when both
//     fail the node is invalid and its parent tries its own alternative.
// A leaf at t_max, or near the goal (distance < d_nearTgt, speed ~ 0), ends
// the plan; the command is the plan's first step, at the step's own rates
// (a = |dv| / dt, omega = |dpsi| / dt: what the plan assumed, so replanning
// every 0.1 s does not turn small corrections into full-rate manoeuvres).
// Without a complete plan, the deepest valid branch is still taken when it
// lasts longer than the time to stop plus two steps; otherwise the command
// slows to zero (or the lower limit) at full deceleration and turns away from
// the strongest repulsive force (PlanDebug::plan_valid = false).
//
// Extension (SPEC section 5: the thesis's manoeuvres start late and stall):
// alg. 8 only reacts inside a source's range, and its first valid plan is the
// one that swerves last. So the plan is searched for a few target-directed
// course offsets as well (0 first, then 15, 30, ... deg, starboard before
// port; not within offset_min_goal_lengths of a stopping goal). A plan is
// "clear" when it never gets deeper into a repulsive source's range (other
// than the route bounds, which the hull check guards) than the ship is now
// (within clear_margin). Of the clear plans the first in that order wins
// whose progress towards the goal is within progress_slack of the best
// clear plan's (so that a plan stalling at the edge of a range loses).
// Without a clear plan the valid plan with the smallest peak repulsion wins.
// The effect is early, substantial course changes (rule 8, 16) that end as
// soon as the plain course is clear again. offset_count = 0 is alg. 8 alone.
//
// Turn restrictions of the behaviour data (rule 19(d), combiner.h) hold for
// every step of every plan (a step turning the forbidden way keeps its
// heading), and the offsets in a forbidden direction are not tried.
//
// Also beyond the thesis, for its other defects: inside a source's range the
// "target far to the side" case keeps speed instead of slowing (it is going
// round, not turning in), and a field straight against the heading is
// deflected to starboard (head_on_cone_rad) instead of only braking.
//
// Stateful only in one respect: it remembers which path corner the ship has
// reached, so the aim does not jump back when the ship swings wide of it.
#pragma once

#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/combiners/plan_support.h"

#include <map>
#include <string>
#include <vector>

namespace helmsman {

// Keys "combiner.*" (the target-directed behaviour, meant to be shared with
// other combiners) and "potential_field.*" (alg. 8 itself); defaults for
// ships of tens of metres at ~10 m/s, expressed in ship lengths, turn
// angles and seconds so they scale.
struct PotentialFieldConfig {
  // --- target-directed step (combiner.*, shared with the search tree) ---
  plan::TargetParams target;
  // Course offsets (extension of alg. 8, see the class comment): besides the
  // plain plan, plans whose target-directed course is offset by k * step,
  // k = 1..offset_count, starboard before port. 15 deg steps up to 60 deg;
  // offset_count 0 is alg. 8 alone.
  double offset_step_rad = 0.2618;  // [rad] (0, pi/2]
  int offset_count = 4;             // [-] [0, 12]
  // [ship lengths] >= 0: no offsets within this distance of a stopping goal
  // (an offset course would only lead past it): 10 L = 200 m for 20 m.
  double offset_min_goal_lengths = 10.0;

  // --- alg. 8 (potential_field.*) ---
  // [rad] > 0: plan step dt = dt_turn_rad / omega_max (2 s at 0.1 rad/s;
  // 10 s for a 150 m ship at 0.02 rad/s), so one step turns about 11 deg.
  double dt_turn_rad = 0.2;
  double dt_min_s = 0.5;              // [s] > 0: ... but at least
  double dt_max_s = 10.0;             // [s] >= dt_min_s: ... and at most
  int horizon_steps = 30;             // [-] >= 1: t_max = horizon_steps * dt (60 s, 600 m at 10 m/s)
  double integration_step_s = 0.25;   // [s] > 0: sub-step of the kinematics within dt
  int n_max = 5;                      // [-] >= 0: improveByPotential iterations
  // [-] (0, 2): the state moves by gain * F per iteration (F is in metres).
  double potential_gain = 0.5;
  // [ship lengths] >= 0: |F_ignore|; weaker fields do not move the state (1 m for 20 m).
  double f_ignore_lengths = 0.05;
  // [-] > 0: F_threshold on the summed strength of the repulsive sources,
  // each normalised by its own strength, sum |F_i| / |c_i| (0 at the edge of
  // a source's range, 1 on the source); above it a state is invalid (unless
  // it is lower than at the parent: escaping is allowed). Normalised so that
  // modules may choose any range: 0.8 = the inner fifth of a range, 48 m of
  // a give-way line of range 240 m. The route bounds are left out: the hull
  // check guards the route, and a ship near a bank is not in danger.
  double force_threshold = 0.8;
  // [-] >= 0: a plan is "clear" (see the class comment) when its peak
  // normalised repulsion exceeds the ship's present one by at most this.
  double clear_margin = 0.05;
  // [-] [0, 1]: among clear plans the first in offset order (0, starboard,
  // port, growing) wins whose progress towards the goal over the horizon is
  // at least (1 - slack) of the best clear plan's: small offsets are
  // preferred, but a plan that stalls at a range's edge is not "clear enough".
  double progress_slack = 0.2;
  // [rad] [0, pi/2]: a field pushing within this angle of straight against
  // the motion is deflected to starboard by at least this angle (the thesis's
  // "force against the heading only brakes" defect; rule 8/14/17: starboard).
  double head_on_cone_rad = 0.2618;
  int max_nodes = 4000;               // [-] >= 1: search budget per cycle (nodes created)

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(target);
    v(offset_count, "combiner.offset_count", 0.0, 12.0, "offsets per side",
      "course offsets tried besides the plain plan (0: alg. 8 alone), starboard first");
    v(offset_min_goal_lengths, "combiner.offset_min_goal_lengths", 0.0, 1000.0, "ship lengths",
      "no course offsets within this distance of a stopping goal (they would only lead past it)");
    v(offset_step_rad, "combiner.offset_step_rad", 0.01, 1.5708, "rad", "step between course offsets (15 deg)");
    v(dt_max_s, "potential_field.dt_max_s", 0.01, 600.0, "s", "upper bound of the plan step dt");
    v(dt_min_s, "potential_field.dt_min_s", 0.01, 600.0, "s", "lower bound of the plan step dt");
    v(dt_turn_rad, "potential_field.dt_turn_rad", 0.001, 3.1416, "rad",
      "plan step dt = this / omega_max (2 s at 0.1 rad/s: one step turns ~11 deg)");
    v(f_ignore_lengths, "potential_field.f_ignore_lengths", 0.0, 100.0, "ship lengths",
      "|F_ignore|: a weaker field does not move a planned state (1 m for a 20 m ship)");
    v(clear_margin, "potential_field.clear_margin", 0.0, 10.0, "-",
      "a plan is clear when its peak normalised repulsion exceeds the present one by at most this");
    v(force_threshold, "potential_field.force_threshold", 0.001, 100.0, "-",
      "F_threshold on sum |F_i|/|c_i| of the repulsive sources but the route bounds: above it a planned state "
      "is invalid (unless escaping)");
    v(head_on_cone_rad, "potential_field.head_on_cone_rad", 0.0, 1.5708, "rad",
      "a field pushing within this angle of straight against the motion is deflected to starboard by this angle");
    v(horizon_steps, "potential_field.horizon_steps", 1.0, 1000.0, "steps",
      "t_max = horizon_steps * dt (60 s at dt 2 s)");
    v(integration_step_s, "potential_field.integration_step_s", 0.001, 60.0, "s",
      "sub-step of the kinematics inside one plan step");
    v(max_nodes, "potential_field.max_nodes", 1.0, 1000000.0, "nodes", "search budget per cycle (backtracking)");
    v(n_max, "potential_field.n_max", 0.0, 100.0, "iterations", "n_max: iterations of improveByPotential per step");
    v(progress_slack, "potential_field.progress_slack", 0.0, 1.0, "-",
      "the first clear plan (offset order) wins whose progress to the goal is >= (1 - slack) of the best clear "
      "one");
    v(potential_gain, "potential_field.potential_gain", 0.0, 2.0, "-",
      "a planned state moves by gain * F [m] per iteration of improveByPotential");
  }
  static PotentialFieldConfig from_params(const std::map<std::string, double>& params);
};

class PotentialFieldCombiner : public Combiner {
 public:
  explicit PotentialFieldCombiner(PotentialFieldConfig cfg = {}) : cfg_(cfg) {}
  const char* name() const override { return "potential_field"; }
  Command combine(const WorldView& world, const BehaviorData& data, PlanDebug* debug) override;
  const PotentialFieldConfig& config() const { return cfg_; }

 private:
  PotentialFieldConfig cfg_;
  // Corner memory: index of the aim point reached along this path.
  std::vector<Vec2> memo_path_m_;
  int memo_aim_ = 0;
};

}  // namespace helmsman
