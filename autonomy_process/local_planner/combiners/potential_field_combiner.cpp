// Potential-field combiner (thesis ch. 4.1.1.5, 4.2.4.4, alg. 8).
//
// Why it is built the way it is:
// - A step is stored as what the ship achieves over dt: the heading change
//   dpsi in [-omega_max dt, +omega_max dt] and the end speed within the
//   acceleration limits. The mirrored alternative of the backtracking
//   (-dpsi, -dv relative to the target-directed step, thesis fig. 4.15) is
//   then well defined, and the first step is exactly a command
//   (psi + dpsi, v_end) in the simulator's semantics.
// - improveByPotential (thesis fig. 4.12) shifts the candidate state by
//   gain * F (the force is in metres) and re-derives the step from the
//   shift: its part across the step's mean heading turns (the chord of a
//   turn has half the turn's angle, hence 2 atan), its part along it changes
//   the mean speed. The heading frame, not the chord, because drift moves the
//   chord but not what the helm controls. Re-stepping the kinematics keeps
//   every state reachable.
// - Validity is checked after the improvement, not before (alg. 8 checks the
//   raw target-directed state first): a target-directed step that grazes
//   the route edge is exactly what the route bounds' force corrects.
// - The alternative is only tried when the field changed the step; with an
//   unchanged step it would repeat the failed one.
// - The hull, not just the centre, must stay inside the route polygons: the
//   simulator collides rectangles with the coast.
// - Corners: the funnel's corners are the coast's vertices, so the aim is
//   moved along the corner's gate into the water, and the speed is limited
//   before a sharp corner so its turning circle fits the gate (a master
//   mariner slows before a bend; alg. 8 alone would only notice at the
//   wall, when it is too late to brake).
// - A search that runs out of budget or finds no complete plan still takes
//   its deepest valid branch when that branch is longer than the time to
//   stop: from there braking remains possible, and stopping dead in a
//   conflict was the thesis's main defect. Only shorter branches fall back
//   to the safe command.
#include "autonomy_process/local_planner/combiners/potential_field_combiner.h"

#include "autonomy_process/local_planner/combiners/plan_support.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/planning_tolerances.h"
#include "common/geometry_tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace helmsman {

PotentialFieldConfig PotentialFieldConfig::from_params(const std::map<std::string, double>& params) {
  PotentialFieldConfig c = read_params<PotentialFieldConfig>(params);
  c.dt_max_s = std::max(c.dt_min_s, c.dt_max_s);
  return c;
}

namespace {

using plan::kInf;
using plan::Step;

double plan_dt(const PotentialFieldConfig& cfg, const VesselClass& cls) {
  return std::clamp(cfg.dt_turn_rad / std::max(cls.omega_max_radps, tol::kRateFloor_radps), cfg.dt_min_s, cfg.dt_max_s);
}

struct Node {
  int parent = -1;
  double t_s = 0.0;
  Vec2 pos_m = Vec2::Zero();
  double psi_rad = 0.0;
  double v_mps = 0.0;
  int aim = 0;
  int route_index = -1;          // largest route polygon index containing the centre
  Step step;                     // from the parent
  double penetration = 0.0;      // summed |F_i| / |c_i| of the repulsive sources (not route bounds)
  double peak = 0.0;             // max penetration from the root to here
  bool held = false;             // an attractive source (a rule's course line) acts here
  bool invalid = false;
};

// One planning cycle: a forest of alg. 8 trees, one per course offset. The
// ship model, route, aims and target-directed step are plan::PlanContext's.
class Planner {
 public:
  Planner(const PotentialFieldConfig& cfg, const WorldView& w, const BehaviorData& d, const SpeedLimits& lim)
      : cfg_(cfg),
        world_(w),
        data_(d),
        ctx_(w, lim, cfg.target, plan_dt(cfg, *w.own_class), cfg.integration_step_s,
             combined_turn_limits(d)) {
    dt_ = ctx_.dt_s();
    t_max_ = std::max(1, cfg.horizon_steps) * dt_;
    f_ignore_ = cfg.f_ignore_lengths * ctx_.length_m();
    f_threshold_ = cfg.force_threshold;
  }

  double dt() const { return dt_; }
  double length_m() const { return ctx_.length_m(); }
  double hold_speed() const { return ctx_.hold_speed(); }
  const std::vector<plan::Aim>& aims() const { return ctx_.aims(); }
  std::vector<Node>& nodes() { return nodes_; }
  int expanded() const { return expanded_; }
  bool exhausted() const { return exhausted_; }
  int deepest() const { return deepest_; }
  double stop_time_s(double v) const { return ctx_.stop_time_s(v); }

  // The root from the current state; `memo_aim` is the corner already
  // reached. Also fixes the validity mode (plan::PlanContext::choose_validity).
  Node make_root(int memo_aim) {
    Node r;
    r.pos_m = world_.own.position_m;
    r.psi_rad = world_.own.heading_rad;
    r.v_mps = world_.own.speed_mps;
    r.route_index = ctx_.route_index_of(r.pos_m);
    ctx_.choose_validity(r.pos_m, r.psi_rad);
    r.aim = ctx_.advance(std::min(memo_aim, std::max(0, static_cast<int>(ctx_.aims().size()) - 1)), r.pos_m,
                         r.route_index);
    const plan::FieldSample f = field(r.pos_m, 0.0);
    r.penetration = f.penetration;
    r.peak = f.penetration;
    r.held = held(r.pos_m, 0.0);
    root_heading_ = r.psi_rad;
    return r;
  }

  bool is_leaf(const Node& n) const { return near_target(n); }

  // Debug (PlanDebug::speed_by): what chose the root's target-directed speed.
  std::string speed_reason(const Node& root) const {
    bool approaching = false;
    std::string why;
    ctx_.target_step(state(root), root.aim, root.penetration > 0.0 || root.held, 0.0, root_heading_, approaching,
                     &why);
    return why;
  }

  // One alg. 8 tree from a copy of `root` with the target-directed course
  // offset by `offset_rad` (0: alg. 8 itself), within `budget` new nodes.
  // Returns the leaf index or -1.
  int search(const Node& root, double offset_rad, int budget) {
    offset_ = offset_rad;
    budget_end_ = std::min(cfg_.max_nodes, static_cast<int>(nodes_.size()) + std::max(1, budget));
    nodes_.push_back(root);
    const int r = static_cast<int>(nodes_.size()) - 1;
    nodes_[r].parent = -1;
    leaf_ = -1;
    if (deepest_ < 0) deepest_ = r;
    return expand(r) ? leaf_ : -1;
  }

  // Safe command ingredients: the strongest repulsive force at the ship now.
  Vec2 strongest_repulsion() const { return field(world_.own.position_m, 0.0).strongest; }

  // Path distance from n to the goal via the remaining aims (infinite without a goal).
  double goal_distance(const Node& n) const { return ctx_.goal_distance(n.aim, n.pos_m); }

 private:
  // Alg. 8, expand(): depth first, the improved target-directed successor
  // first, then the mirrored alternative.
  bool expand(int i) {
    const Node n = nodes_[i];
    if (n.t_s >= t_max_ - tol::kTime_s || (n.parent >= 0 && near_target(n))) {
      leaf_ = i;
      return true;
    }
    if (static_cast<int>(nodes_.size()) >= budget_end_) {
      exhausted_ = true;
      return false;
    }
    ++expanded_;
    bool approaching = false;
    const Step td = target_step(n, approaching);
    Step st = td;
    Node x = integrate(n, st);
    improve(n, td, approaching, st, x);
    if (try_child(i, x)) return true;

    // Backtracking (alg. 8, "alternativer Folgezustand").
    const double dpsi = st.dpsi_rad - td.dpsi_rad;
    const double dv = st.v_end_mps - td.v_end_mps;
    if (std::abs(dpsi) < tol::kStepTurn_rad && std::abs(dv) < tol::kSpeed_mps) return false;
    if (static_cast<int>(nodes_.size()) >= budget_end_) {
      exhausted_ = true;
      return false;
    }
    Step alt = ctx_.clamp_step(n.v_mps, td.dpsi_rad - dpsi, td.v_end_mps - dv);
    if (approaching) alt.v_end_mps = std::min(alt.v_end_mps, td.v_end_mps);  // never overshoot the goal
    return try_child(i, integrate(n, alt));
  }

  // Adds x as a child of `parent`; expands it when valid.
  bool try_child(int parent, Node x) {
    const Node& p = nodes_[parent];
    x.parent = parent;
    x.route_index = ctx_.route_index_of(x.pos_m);
    x.aim = ctx_.advance(p.aim, x.pos_m, x.route_index);
    const plan::FieldSample f = field(x.pos_m, x.t_s);
    x.penetration = f.penetration;
    x.peak = std::max(p.peak, f.penetration);
    x.held = held(x.pos_m, x.t_s);
    const bool force_ok = x.penetration <= f_threshold_ || x.penetration < p.penetration - tol::kPenetration;
    x.invalid = !(force_ok && ctx_.valid(x.pos_m, x.psi_rad));
    nodes_.push_back(x);
    const int c = static_cast<int>(nodes_.size()) - 1;
    if (x.invalid) return false;
    if (x.t_s > nodes_[deepest_].t_s) deepest_ = c;
    if (expand(c)) return true;
    nodes_[c].invalid = true;
    return false;
  }

  bool near_target(const Node& n) const { return ctx_.near_target(n.aim, n.pos_m, n.v_mps); }

  static plan::PlanState state(const Node& n) { return {n.pos_m, n.psi_rad, n.v_mps}; }

  // Alg. 8: targetAhead / targetAtSide / else, adjustSpeedToApproachingTarget,
  // isApproachingTarget, angleToTarget.
  Step target_step(const Node& n, bool& approaching) const {
    // Inside a repulsive range, or held on a course by a rule's attractive
    // line (rule 8 manoeuvre, rule 10 lane, stand-on): keep speed even with
    // the target far to the side, the ship is going round, not turning in.
    return ctx_.target_step(state(n), n.aim, n.penetration > 0.0 || n.held, offset_, root_heading_ + offset_,
                            approaching);
  }

  // True when an attractive source other than the weak goal point ("target",
  // which only holds a ship near its goal) pulls at p.
  bool held(const Vec2& p, double t) const {
    for (const PotentialSource& s : data_.sources)
      if (s.strength_m < 0.0 && s.origin != "target" && source_force(s, p, t).squaredNorm() > tol::kForceSq)
        return true;
    return false;
  }

  // One plan step of the simulator's kinematics (plan::PlanContext::integrate).
  Node integrate(const Node& n, const Step& s) const {
    Node x = n;
    const plan::PlanState e = ctx_.integrate(state(n), s);
    x.pos_m = e.pos_m;
    x.psi_rad = e.psi_rad;
    x.v_mps = e.v_mps;
    x.t_s = n.t_s + dt_;
    x.step = s;
    return x;
  }

  plan::FieldSample field(const Vec2& p, double t) const { return plan::sample_field(data_.sources, p, t); }

  // improveByPotential (ch. 4.2.4.4, fig. 4.12).
  void improve(const Node& n, const Step& td, bool approaching, Step& st, Node& x) const {
    double last_turn = 0.0;  // previous iteration's change of dpsi
    for (int j = 0; j < cfg_.n_max; ++j) {
      const Vec2 force = field(x.pos_m, x.t_s).force;
      if (force.norm() < f_ignore_) return;
      // In the frame of what is steered: the step's mean heading and its
      // length through the water (drift moves the chord, not the control).
      const Vec2 u = heading_vector(n.psi_rad + 0.5 * st.dpsi_rad);
      const double len = std::abs(0.5 * (n.v_mps + st.v_end_mps)) * dt_;
      Vec2 f = force * cfg_.potential_gain;
      const double half_length = 0.5 * ctx_.length_m();
      const double cap = std::max(len, half_length);
      if (f.norm() > cap) f *= cap / f.norm();
      double lat = cross(u, f), lon = u.dot(f);
      // Pushed (nearly) straight back: deflect to starboard (negative = right).
      if (lon < 0.0 && std::abs(lat) < -lon * std::tan(cfg_.head_on_cone_rad)) lat = lon * std::tan(cfg_.head_on_cone_rad);
      Step next = ctx_.clamp_step(n.v_mps, st.dpsi_rad + 2.0 * std::atan2(lat, std::max(len, half_length)),
                                  st.v_end_mps + 2.0 * lon / dt_);
      if (approaching) next.v_end_mps = std::min(next.v_end_mps, std::max(td.v_end_mps, st.v_end_mps));
      if (std::abs(next.dpsi_rad - st.dpsi_rad) < tol::kStepTurn_rad &&
          std::abs(next.v_end_mps - st.v_end_mps) < tol::kSpeed_mps)
        return;  // both limits saturated: the turn rate cannot follow the force
      // The correction turned back on itself: the state oscillates about the
      // balance of two fields (a bank and rule 9's line, a range's edge),
      // and which side the last of n_max iterations ends on is chance; from
      // cycle to cycle the first step then swapped sides and the helm
      // chattered. Take the middle and stop.
      const double turn = next.dpsi_rad - st.dpsi_rad;
      if (j > 0 && turn * last_turn < 0.0) {
        next = ctx_.clamp_step(n.v_mps, 0.5 * (st.dpsi_rad + next.dpsi_rad), 0.5 * (st.v_end_mps + next.v_end_mps));
        st = next;
        x = integrate(n, st);
        return;
      }
      last_turn = turn;
      st = next;
      x = integrate(n, st);
    }
  }

  const PotentialFieldConfig& cfg_;
  const WorldView& world_;
  const BehaviorData& data_;
  plan::PlanContext ctx_;
  double dt_ = 1, t_max_ = 1;
  double f_ignore_ = 0, f_threshold_ = 0;
  std::vector<Node> nodes_;
  double root_heading_ = 0.0;
  double offset_ = 0.0;
  int budget_end_ = 0;
  int expanded_ = 0;
  bool exhausted_ = false;
  int deepest_ = -1;
  int leaf_ = -1;
};

// Course offsets to plan (see the header): 0 (alg. 8 itself), then
// starboard before port, growing. None close to a stopping goal: an offset
// course would only lead past it (there is no room left to come back to the
// track). A forbidden direction (rule 19(d)) has none: its steps would be
// held straight, the plain plan again.
std::vector<double> course_offsets(const PotentialFieldConfig& cfg, const Planner& planner, const Node& root,
                                   const WorldView& w, const BehaviorData& data) {
  std::vector<double> offsets = {0.0};
  const bool room =
      !w.stop_at_goal || !(planner.goal_distance(root) < cfg.offset_min_goal_lengths * planner.length_m());
  const TurnLimits turns = combined_turn_limits(data);
  for (int k = 1; room && k <= cfg.offset_count; ++k) {
    if (!turns.no_starboard) offsets.push_back(-k * cfg.offset_step_rad);
    if (!turns.no_port) offsets.push_back(k * cfg.offset_step_rad);
  }
  return offsets;
}

// A planned course offset: its leaf, the peak penetration on the way and
// the progress towards the goal [m].
struct Candidate {
  double offset;
  int leaf;
  double peak;
  double progress;
};

// Plans every offset, each within an equal share of the node budget; the
// offsets that found a leaf, in offset order.
std::vector<Candidate> plan_offsets(const PotentialFieldConfig& cfg, Planner& planner, const Node& root,
                                    const std::vector<double>& offsets) {
  const int budget = std::max(1, cfg.max_nodes / static_cast<int>(offsets.size()));
  std::vector<Candidate> found;
  const double d0 = planner.goal_distance(root);
  for (double off : offsets) {
    const int l = planner.search(root, off, budget);
    if (l < 0) continue;
    const Node& n = planner.nodes()[l];
    const double progress = std::isfinite(d0) ? d0 - planner.goal_distance(n) : 0.0;
    found.push_back({off, l, n.peak, progress});
  }
  return found;
}

// The choice (see the header): among the clear plans (never deeper in a
// source's range than now, within clear_margin) the first in offset order
// whose progress is within progress_slack of the best clear one; without a
// clear plan the smallest peak. Returns the chosen leaf (-1: none) and its
// offset.
int choose_candidate(const PotentialFieldConfig& cfg, const std::vector<Candidate>& found, double root_penetration,
                     double& offset_rad) {
  offset_rad = 0.0;
  double best_progress = -kInf;
  for (const Candidate& c : found)
    if (c.peak <= root_penetration + cfg.clear_margin) best_progress = std::max(best_progress, c.progress);
  if (std::isfinite(best_progress)) {
    const double need = best_progress - cfg.progress_slack * std::max(0.0, best_progress);
    for (const Candidate& c : found) {
      if (c.peak <= root_penetration + cfg.clear_margin && c.progress >= need - tol::kLength_m) {
        offset_rad = c.offset;
        return c.leaf;
      }
    }
    return -1;
  }
  int leaf = -1;
  double best_peak = kInf;
  for (const Candidate& c : found) {
    if (c.peak < best_peak - tol::kPenetration) {
      best_peak = c.peak;
      leaf = c.leaf;
      offset_rad = c.offset;
    }
  }
  return leaf;
}

// What a cycle chose: the node whose chain from the root is the plan (-1:
// none), whether it is a usable plan, and why.
struct Choice {
  int leaf = -1;
  bool valid = false;
  std::string reason;
};

// Plans the offsets and chooses; without a full plan a partial one that
// reaches at least the stopping time; else none, and cmd becomes the
// fallback: slow down, turn away from the strongest repulsion.
Choice plan_and_choose(const PotentialFieldConfig& cfg, Planner& planner, const Node& root, const WorldView& w,
                       const BehaviorData& data, Command& cmd) {
  const std::vector<Candidate> found = plan_offsets(cfg, planner, root, course_offsets(cfg, planner, root, w, data));
  double offset_rad = 0.0;
  const int leaf = choose_candidate(cfg, found, root.penetration, offset_rad);
  if (leaf >= 0) {
    Choice ch{leaf, true, ""};
    if (offset_rad != 0.0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "course offset %.0f deg", offset_rad * 180.0 / kPi);
      ch.reason = buf;
    }
    return ch;
  }
  const int deep = planner.deepest();
  if (deep >= 0 && planner.nodes()[deep].parent >= 0 &&
      planner.nodes()[deep].t_s >= planner.stop_time_s(w.own.speed_mps))
    return {deep, true, plan::partial_plan_reason(planner.nodes()[deep].t_s, planner.exhausted())};
  Choice ch;
  ch.reason = plan::no_plan_reason(planner.exhausted());
  cmd.v_target_mps = planner.hold_speed();
  const Vec2 away = planner.strongest_repulsion();
  if (away.norm() > tol::kForce) cmd.psi_target_rad = std::atan2(away.y(), away.x());
  return ch;
}

// The debug tree: every node of the forest in creation order, the plan
// marked chosen (just the root without a plan: the fallback starts there).
void write_debug(const std::vector<Node>& nodes, int leaf, PlanDebug& debug) {
  debug.nodes.reserve(nodes.size());
  for (const Node& n : nodes)
    debug.nodes.push_back(plan::plan_node(n.parent, n.t_s, {n.pos_m, n.psi_rad, n.v_mps}, n.invalid, false));
  for (int k = leaf; k >= 0; k = nodes[k].parent) debug.nodes[k].chosen = true;
  if (leaf < 0 && !debug.nodes.empty()) debug.nodes[0].chosen = true;
}

}  // namespace

Command PotentialFieldCombiner::combine(const WorldView& world, const BehaviorData& data, PlanDebug* debug) {
  const WorldView w = plan::with_own_class(world);
  const VesselClass& cls = *w.own_class;
  const SpeedLimits lim = combined_speed_limits(data, cls);

  Planner planner(cfg_, w, data, lim);
  plan::keep_corner_memo(w, memo_path_m_, memo_aim_);
  const Node root = planner.make_root(memo_aim_);
  memo_aim_ = root.aim;

  Command cmd;
  cmd.omega_radps = cls.omega_max_radps;
  cmd.psi_target_rad = w.own.heading_rad;
  Choice choice;
  if (planner.is_leaf(root)) {
    planner.nodes().push_back(root);
    choice.valid = true;
    choice.reason = planner.aims().empty() ? "no goal: holding" : "at the goal";
    cmd.v_target_mps = planner.hold_speed();
  } else {
    choice = plan_and_choose(cfg_, planner, root, w, data, cmd);
  }

  auto& nodes = planner.nodes();
  const int leaf = choice.leaf;
  if (leaf >= 0 && nodes[leaf].parent >= 0) {
    int first = leaf;
    for (int k = leaf; nodes[k].parent >= 0; k = nodes[k].parent) {
      nodes[k].invalid = false;  // on the plan (a partial plan's ancestors were marked on backtracking)
      first = k;
    }
    plan::command_first_step(cmd, nodes[first].step, w.own, planner.dt());
  } else {
    plan::command_full_rate(cmd, w.own, cls);
  }
  plan::sanitize_command(cmd, w.own);

  if (debug) {
    plan::begin_plan_debug(*debug, name(), choice.valid, choice.reason, lim, planner.expanded());
    debug->speed_by = planner.speed_reason(root);
    write_debug(nodes, leaf, *debug);
  }
  return cmd;
}

}  // namespace helmsman
