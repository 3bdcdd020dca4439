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

#include "common/planner_params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace helmsman {

PotentialFieldConfig PotentialFieldConfig::from_params(const std::map<std::string, double>& params) {
  PotentialFieldConfig c;
  auto p = [&params](const char* key) { return planner_param(params, key); };
  c.ahead_angle_rad = p("combiner.ahead_angle_rad");
  c.side_angle_rad = std::max(c.ahead_angle_rad, p("combiner.side_angle_rad"));
  c.turn_in_speed_frac = p("combiner.turn_in_speed_frac");
  c.near_target_lengths = p("combiner.near_target_lengths");
  c.stopped_speed_frac = p("combiner.stopped_speed_frac");
  c.corner_clearance_lengths = p("combiner.corner_clearance_lengths");
  c.corner_reach_lengths = p("combiner.corner_reach_lengths");
  c.corner_width_frac = p("combiner.corner_width_frac");
  c.stop_margin_lengths = p("combiner.stop_margin_lengths");
  c.astern_speed_frac = p("combiner.astern_speed_frac");
  c.max_crab_rad = p("combiner.max_crab_rad");
  c.offset_step_rad = p("combiner.offset_step_rad");
  c.offset_count = static_cast<int>(std::lround(p("combiner.offset_count")));
  c.offset_min_goal_lengths = p("combiner.offset_min_goal_lengths");
  c.dt_turn_rad = p("potential_field.dt_turn_rad");
  c.dt_min_s = p("potential_field.dt_min_s");
  c.dt_max_s = std::max(c.dt_min_s, p("potential_field.dt_max_s"));
  c.horizon_steps = static_cast<int>(std::lround(p("potential_field.horizon_steps")));
  c.integration_step_s = p("potential_field.integration_step_s");
  c.n_max = static_cast<int>(std::lround(p("potential_field.n_max")));
  c.potential_gain = p("potential_field.potential_gain");
  c.f_ignore_lengths = p("potential_field.f_ignore_lengths");
  c.force_threshold = p("potential_field.force_threshold");
  c.clear_margin = p("potential_field.clear_margin");
  c.progress_slack = p("potential_field.progress_slack");
  c.head_on_cone_rad = p("potential_field.head_on_cone_rad");
  c.max_nodes = static_cast<int>(std::lround(p("potential_field.max_nodes")));
  return c;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A point to steer at: a path corner (offset into the water) or the goal.
struct Aim {
  Vec2 p_m = Vec2::Zero();
  bool is_goal = false;
  int gate = -1;                 // route gate the corner belongs to (last one with it as an end)
  double rest_m = 0.0;           // path length from p_m to the goal
  double corner_speed_mps = kInf;  // speed limit at this corner
};

// What a step achieves over dt (see the file comment).
struct Step {
  double dpsi_rad = 0.0;
  double v_end_mps = 0.0;
};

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
  bool invalid = false;
};

struct FieldSample {
  Vec2 force = Vec2::Zero();
  double penetration = 0.0;
  Vec2 strongest = Vec2::Zero();  // largest single repulsive force
};

enum class Validity { none, mesh_centre, route_hull };

// One planning cycle: a forest of alg. 8 trees, one per course offset.
class Planner {
 public:
  Planner(const PotentialFieldConfig& cfg, const WorldView& w, const BehaviorData& d, const SpeedLimits& lim)
      : cfg_(cfg), world_(w), data_(d), cls_(*w.own_class) {
    length_m_ = w.own.length_m > 0.0 ? w.own.length_m : cls_.length_m;
    beam_m_ = w.own.beam_m > 0.0 ? w.own.beam_m : cls_.beam_m;
    omega_ = cls_.omega_max_radps;
    a_up_ = cls_.a_max_mps2;
    a_down_ = std::abs(cls_.a_min_mps2);
    dt_ = std::clamp(cfg.dt_turn_rad / std::max(omega_, 1e-9), cfg.dt_min_s, cfg.dt_max_s);
    t_max_ = std::max(1, cfg.horizon_steps) * dt_;
    substeps_ = std::max(1, static_cast<int>(std::ceil(dt_ / std::max(cfg.integration_step_s, 1e-3) - 1e-9)));
    v_hi_ = lim.upper_mps;
    v_lo_ = std::max(lim.lower_mps, cfg.astern_speed_frac * std::min(0.0, cls_.v_min_mps));
    if (v_lo_ > v_hi_) v_lo_ = v_hi_;
    drift_ = w.environment.wind_mps * cls_.tau_wind + w.environment.current_mps * cls_.tau_current;
    d_near_ = cfg.near_target_lengths * length_m_;
    v_stop_ = cfg.stopped_speed_frac * cls_.v_max_mps;
    reach_ = cfg.corner_reach_lengths * length_m_;
    margin_ = cfg.stop_margin_lengths * length_m_;
    f_ignore_ = cfg.f_ignore_lengths * length_m_;
    f_threshold_ = cfg.force_threshold;
    if (w.route && w.route->valid && w.navmesh) {
      for (int p : w.route->polygons)
        if (p >= 0 && p < static_cast<int>(w.navmesh->polygons().size()))
          route_polys_.push_back(&w.navmesh->polygons()[p]);
    }
    build_aims();
  }

  double dt() const { return dt_; }
  double length_m() const { return length_m_; }
  double hold_speed() const { return std::clamp(0.0, v_lo_, v_hi_); }
  const std::vector<Aim>& aims() const { return aims_; }
  std::vector<Node>& nodes() { return nodes_; }
  int expanded() const { return expanded_; }
  bool exhausted() const { return exhausted_; }
  int deepest() const { return deepest_; }
  double stop_time_s(double v) const { return std::abs(v) / std::max(a_down_, 1e-9) + 2.0 * dt_; }

  // The root from the current state; `memo_aim` is the corner already
  // reached. Also fixes the validity mode: the hull in the route; relaxed
  // when the ship already violates it (else every successor would fail and
  // it could never return) to the centre in the mesh, or to nothing when it
  // is off the mesh.
  Node make_root(int memo_aim) {
    Node r;
    r.pos_m = world_.own.position_m;
    r.psi_rad = world_.own.heading_rad;
    r.v_mps = world_.own.speed_mps;
    r.route_index = route_index_of(r.pos_m);
    if (!route_polys_.empty()) {
      mode_ = Validity::route_hull;
      if (!hull_in_route(r.pos_m, r.psi_rad)) mode_ = Validity::mesh_centre;
    } else if (world_.navmesh && !world_.navmesh->empty()) {
      mode_ = Validity::mesh_centre;
    }
    if (mode_ == Validity::mesh_centre && !centre_in_mesh(r.pos_m)) mode_ = Validity::none;
    r.aim = advance(std::min(memo_aim, std::max(0, static_cast<int>(aims_.size()) - 1)), r.pos_m, r.route_index);
    const FieldSample f = field(r.pos_m, 0.0);
    r.penetration = f.penetration;
    r.peak = f.penetration;
    root_heading_ = r.psi_rad;
    return r;
  }

  bool is_leaf(const Node& n) const { return near_target(n); }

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

 private:
  // Alg. 8, expand(): depth first, the improved target-directed successor
  // first, then the mirrored alternative.
  bool expand(int i) {
    const Node n = nodes_[i];
    if (n.t_s >= t_max_ - 1e-9 || (n.parent >= 0 && near_target(n))) {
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
    if (std::abs(dpsi) < 1e-6 && std::abs(dv) < 1e-6) return false;
    if (static_cast<int>(nodes_.size()) >= budget_end_) {
      exhausted_ = true;
      return false;
    }
    Step alt = clamp_step(n, td.dpsi_rad - dpsi, td.v_end_mps - dv);
    if (approaching) alt.v_end_mps = std::min(alt.v_end_mps, td.v_end_mps);  // never overshoot the goal
    return try_child(i, integrate(n, alt));
  }

  // Adds x as a child of `parent`; expands it when valid.
  bool try_child(int parent, Node x) {
    const Node& p = nodes_[parent];
    x.parent = parent;
    x.route_index = route_index_of(x.pos_m);
    x.aim = advance(p.aim, x.pos_m, x.route_index);
    const FieldSample f = field(x.pos_m, x.t_s);
    x.penetration = f.penetration;
    x.peak = std::max(p.peak, f.penetration);
    const bool force_ok = x.penetration <= f_threshold_ || x.penetration < p.penetration - 1e-9;
    x.invalid = !(force_ok && valid(x));
    nodes_.push_back(x);
    const int c = static_cast<int>(nodes_.size()) - 1;
    if (x.invalid) return false;
    if (x.t_s > nodes_[deepest_].t_s) deepest_ = c;
    if (expand(c)) return true;
    nodes_[c].invalid = true;
    return false;
  }

  // Route corners (funnel path) and goal; SPEC section 4: "aim inside the
  // gate's sector" becomes: aim at the corner moved into the gate.
  void build_aims() {
    const Route* r = world_.route;
    std::vector<Vec2> path;
    if (r && r->valid) {
      path = r->path_m.size() >= 2 ? r->path_m : r->midpoint_path_m;
      if (path.size() < 2) path = {world_.own.position_m, r->goal_m};
    } else if (world_.goal_m && (!world_.navmesh || world_.navmesh->empty())) {
      path = {world_.own.position_m, *world_.goal_m};  // no mesh at all: open water
    }
    if (path.size() < 2) return;  // no goal or no route: hold
    const double tol = std::max(1e-6, world_.navmesh ? 1e3 * world_.navmesh->tolerance_m() : 0.0);
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      Aim a;
      const Vec2 c = path[i];
      a.p_m = c;
      double width = kInf;
      for (size_t g = 0; r && g < r->gates.size(); ++g) {
        const Gate& gate = r->gates[g];
        const bool at_a = (gate.a_m - c).norm() <= tol, at_b = (gate.b_m - c).norm() <= tol;
        if (!at_a && !at_b) continue;
        a.gate = static_cast<int>(g);
        width = gate.width_m();
        const Vec2 other = at_a ? gate.b_m : gate.a_m;
        const double off = std::min(cfg_.corner_clearance_lengths * length_m_, 0.5 * width);
        a.p_m = width > 0.0 ? Vec2(c + (other - c) / width * off) : c;
      }
      const Vec2 in = c - path[i - 1], out = path[i + 1] - c;
      const double theta = std::abs(normalize_angle(std::atan2(out.y(), out.x()) - std::atan2(in.y(), in.x())));
      const double bend = 1.0 - std::cos(theta);
      if (std::isfinite(width) && bend > 1e-9) a.corner_speed_mps = omega_ * cfg_.corner_width_frac * width / bend;
      aims_.push_back(a);
    }
    Aim goal;
    goal.p_m = path.back();
    goal.is_goal = true;
    aims_.push_back(goal);
    for (int k = static_cast<int>(aims_.size()) - 2; k >= 0; --k)
      aims_[k].rest_m = aims_[k + 1].rest_m + (aims_[k + 1].p_m - aims_[k].p_m).norm();
  }

  int route_index_of(const Vec2& p) const {
    for (int k = static_cast<int>(route_polys_.size()) - 1; k >= 0; --k)
      if (point_in_polygon(p, *route_polys_[k])) return k;
    return -1;
  }

  bool in_route(const Vec2& p) const {
    for (const Polygon* poly : route_polys_)
      if (point_in_polygon(p, *poly)) return true;
    return false;
  }

  bool hull_in_route(const Vec2& c, double psi) const {
    if (!in_route(c)) return false;
    OrientedRect hull{c, psi, length_m_, beam_m_};
    for (const Vec2& q : hull.corners())
      if (!in_route(q)) return false;
    return true;
  }

  bool centre_in_mesh(const Vec2& p) const {
    if (in_route(p)) return true;
    return world_.navmesh && !world_.navmesh->empty() && world_.navmesh->locate(p) >= 0;
  }

  bool valid(const Node& x) const {
    switch (mode_) {
      case Validity::none: return true;
      case Validity::mesh_centre: return centre_in_mesh(x.pos_m);
      case Validity::route_hull: return hull_in_route(x.pos_m, x.psi_rad);
    }
    return true;
  }

  // Next aim not yet reached: within reach, or past its gate (or, for a
  // corner without gate, past the perpendicular towards the next aim).
  int advance(int k, const Vec2& pos, int route_index) const {
    const int last = static_cast<int>(aims_.size()) - 1;
    while (k < last) {
      const Aim& a = aims_[k];
      bool reached = (pos - a.p_m).norm() < reach_;
      if (!reached && a.gate >= 0) reached = route_index > a.gate;
      if (!reached && a.gate < 0) reached = (pos - a.p_m).dot(aims_[k + 1].p_m - a.p_m) > 0.0;
      if (!reached) break;
      ++k;
    }
    return std::max(k, 0);
  }

  // Path distance from n to the goal via the remaining aims (infinite without a goal).
 public:
  double goal_distance(const Node& n) const {
    if (aims_.empty()) return kInf;
    const Aim& a = aims_[n.aim];
    return (a.p_m - n.pos_m).norm() + a.rest_m;
  }

 private:

  bool near_target(const Node& n) const {
    if (aims_.empty()) return std::abs(n.v_mps) < v_stop_;  // holding: done once stopped
    if (!aims_[n.aim].is_goal) return false;
    const double d = goal_distance(n);
    if (world_.stop_at_goal) return d < d_near_ && std::abs(n.v_mps) < v_stop_;
    return d < reach_;
  }

  Step clamp_step(const Node& n, double dpsi, double v) const {
    Step s;
    s.dpsi_rad = std::clamp(dpsi, -omega_ * dt_, omega_ * dt_);
    s.v_end_mps = std::clamp(std::clamp(v, v_lo_, v_hi_), n.v_mps - a_down_ * dt_, n.v_mps + a_up_ * dt_);
    return s;
  }

  // End speed of one step of dt from speed v0 such that the end state lies
  // on the braking curve v^2 = 2 |a_min| (d - travelled), travelled = (v0 +
  // v) dt / 2 (linear ramp): v^2 + b dt v + (b dt v0 - 2 b d) = 0.
  double braking_speed(double v0, double d) const {
    const double b = std::max(a_down_, 1e-9);
    if (d <= 0.0) return 0.0;
    const double q = b * dt_ * v0 - 2.0 * b * d;
    const double disc = b * b * dt_ * dt_ - 4.0 * q;
    if (disc <= 0.0) return 0.0;
    return std::max(0.0, 0.5 * (-b * dt_ + std::sqrt(disc)));
  }

  // Heading whose ground track (with drift) points along `course`.
  double crab(double course, double v) const {
    if (drift_.norm() < 1e-9 || v <= 1e-6) return course;
    const double w_left = cross(heading_vector(course), drift_);
    const double s = std::clamp(-w_left / v, -std::sin(cfg_.max_crab_rad), std::sin(cfg_.max_crab_rad));
    return course + std::asin(s);
  }

  // Alg. 8: targetAhead / targetAtSide / else, adjustSpeedToApproachingTarget,
  // isApproachingTarget, angleToTarget.
  Step target_step(const Node& n, bool& approaching) const {
    if (aims_.empty()) {  // hold: stop, keep the heading (or the offset one)
      approaching = true;
      return clamp_step(n, normalize_angle(root_heading_ + offset_ - n.psi_rad), hold_speed());
    }
    const Aim& a = aims_[n.aim];
    const Vec2 to = a.p_m - n.pos_m;
    const double d_aim = to.norm();
    const double course = (d_aim > 1e-9 ? std::atan2(to.y(), to.x()) : n.psi_rad) + offset_;
    const double psi_des = crab(course, n.v_mps);
    const double rel = std::abs(normalize_angle(psi_des - n.psi_rad));
    // Keep speed at the side, but not below the turn-in speed: a ship slowed
    // by the field at the edge of a range would otherwise creep for ever.
    const double v_turn = std::clamp(cfg_.turn_in_speed_frac * cls_.v_max_mps, v_lo_, v_hi_);
    double v_des;
    if (rel < cfg_.ahead_angle_rad) {
      v_des = v_hi_;
    } else if (rel < cfg_.side_angle_rad || n.penetration > 0.0) {
      // (Also far to the side while inside a source's range: the field holds
      // the ship off and it goes round; slowing to turn in would not help
      // and is the thesis's "speed drops where a course change would do".)
      v_des = std::clamp(std::max(n.v_mps, v_turn), v_lo_, v_hi_);
    } else {
      v_des = v_turn;
    }
    // Corners ahead: arrive at each no faster than its corner speed.
    double along = d_aim;
    const double b = std::max(a_down_, 1e-9);
    for (size_t k = n.aim; k + 1 < aims_.size(); ++k) {
      if (k > static_cast<size_t>(n.aim)) along += (aims_[k].p_m - aims_[k - 1].p_m).norm();
      const double vc = aims_[k].corner_speed_mps;
      if (std::isfinite(vc)) v_des = std::min(v_des, std::sqrt(vc * vc + 2.0 * b * std::max(0.0, along - reach_)));
    }
    double dpsi = normalize_angle(psi_des - n.psi_rad);
    approaching = false;
    if (world_.stop_at_goal) {
      const double d_goal = d_aim + a.rest_m - margin_;
      v_des = std::min(v_des, braking_speed(std::max(0.0, n.v_mps), d_goal));
      approaching = d_goal <= n.v_mps * n.v_mps / (2.0 * b) + std::abs(n.v_mps) * dt_;
      // At the goal but it is not ahead (overshot, drifted): stop, don't circle.
      if (a.is_goal && d_aim < d_near_ && rel >= cfg_.ahead_angle_rad) {
        v_des = 0.0;
        dpsi = 0.0;
      }
    }
    return clamp_step(n, dpsi, v_des);
  }

  // The simulator's kinematics (eq. 2.14-2.19) for one plan step, commanded
  // as the combiner commands the ship: speed and heading ramp linearly over
  // dt (a = dv / dt, omega = dpsi / dt, both within the limits by
  // clamp_step), so the plan is what the ship does between two replans.
  Node integrate(const Node& n, const Step& s) const {
    Node x = n;
    const double h = dt_ / substeps_;
    double psi = n.psi_rad;  // unwrapped within the step
    for (int k = 1; k <= substeps_; ++k) {
      const double f = static_cast<double>(k) / substeps_;
      const double v0 = x.v_mps;
      const double v1 = n.v_mps + (s.v_end_mps - n.v_mps) * f;
      const double psi1 = n.psi_rad + s.dpsi_rad * f;
      x.pos_m += (heading_vector(0.5 * (psi + psi1)) * (0.5 * (v0 + v1)) + drift_) * h;
      x.v_mps = v1;
      psi = psi1;
    }
    x.psi_rad = normalize_angle(psi);
    x.t_s = n.t_s + dt_;
    x.step = s;
    return x;
  }

  FieldSample field(const Vec2& p, double t) const {
    FieldSample f;
    double best = 0.0;
    for (const PotentialSource& s : data_.sources) {
      const Vec2 fi = source_force(s, p, t);
      if (!std::isfinite(fi.x()) || !std::isfinite(fi.y())) continue;  // a broken source is ignored
      f.force += fi;
      if (s.strength_m > 0.0) {
        const double m = fi.norm();
        if (s.origin != "route_bounds") f.penetration += m / s.strength_m;
        if (m > best) {
          best = m;
          f.strongest = fi;
        }
      }
    }
    return f;
  }

  // improveByPotential (ch. 4.2.4.4, fig. 4.12).
  void improve(const Node& n, const Step& td, bool approaching, Step& st, Node& x) const {
    for (int j = 0; j < cfg_.n_max; ++j) {
      const Vec2 force = field(x.pos_m, x.t_s).force;
      if (force.norm() < f_ignore_) return;
      // In the frame of what is steered: the step's mean heading and its
      // length through the water (drift moves the chord, not the control).
      const Vec2 u = heading_vector(n.psi_rad + 0.5 * st.dpsi_rad);
      const double len = std::abs(0.5 * (n.v_mps + st.v_end_mps)) * dt_;
      Vec2 f = force * cfg_.potential_gain;
      const double cap = std::max(len, 0.5 * length_m_);
      if (f.norm() > cap) f *= cap / f.norm();
      double lat = cross(u, f), lon = u.dot(f);
      // Pushed (nearly) straight back: deflect to starboard (negative = right).
      if (lon < 0.0 && std::abs(lat) < -lon * std::tan(cfg_.head_on_cone_rad)) lat = lon * std::tan(cfg_.head_on_cone_rad);
      Step next = clamp_step(n, st.dpsi_rad + 2.0 * std::atan2(lat, std::max(len, 0.5 * length_m_)),
                             st.v_end_mps + 2.0 * lon / dt_);
      if (approaching) next.v_end_mps = std::min(next.v_end_mps, std::max(td.v_end_mps, st.v_end_mps));
      if (std::abs(next.dpsi_rad - st.dpsi_rad) < 1e-6 && std::abs(next.v_end_mps - st.v_end_mps) < 1e-6)
        return;  // both limits saturated: the turn rate cannot follow the force
      st = next;
      x = integrate(n, st);
    }
  }

  const PotentialFieldConfig& cfg_;
  const WorldView& world_;
  const BehaviorData& data_;
  const VesselClass& cls_;
  double length_m_ = 0, beam_m_ = 0, omega_ = 0, a_up_ = 0, a_down_ = 0;
  double dt_ = 1, t_max_ = 1;
  int substeps_ = 1;
  double v_lo_ = 0, v_hi_ = 0;
  Vec2 drift_ = Vec2::Zero();
  double d_near_ = 0, v_stop_ = 0, reach_ = 0, margin_ = 0, f_ignore_ = 0, f_threshold_ = 0;
  std::vector<const Polygon*> route_polys_;
  std::vector<Aim> aims_;
  Validity mode_ = Validity::none;
  std::vector<Node> nodes_;
  double root_heading_ = 0.0;
  double offset_ = 0.0;
  int budget_end_ = 0;
  int expanded_ = 0;
  bool exhausted_ = false;
  int deepest_ = -1;
  int leaf_ = -1;
};

}  // namespace

Command PotentialFieldCombiner::combine(const WorldView& world, const BehaviorData& data, PlanDebug* debug) {
  const VesselClass fallback_class;
  WorldView w = world;
  if (!w.own_class) w.own_class = &fallback_class;  // contract violation: plan with defaults, never crash
  const VesselClass& cls = *w.own_class;
  const SpeedLimits lim = combined_speed_limits(data, cls);

  Planner planner(cfg_, w, data, lim);
  // Corner memory survives only while the path is the same.
  const std::vector<Vec2> path = (w.route && w.route->valid) ? w.route->path_m : std::vector<Vec2>{};
  if (path != memo_path_m_) {
    memo_path_m_ = path;
    memo_aim_ = 0;
  }
  const Node root = planner.make_root(memo_aim_);
  memo_aim_ = root.aim;

  Command cmd;
  cmd.omega_radps = cls.omega_max_radps;
  cmd.psi_target_rad = w.own.heading_rad;
  std::string reason;
  bool valid = false;
  int leaf = -1;
  if (planner.is_leaf(root)) {
    planner.nodes().push_back(root);
    valid = true;
    reason = planner.aims().empty() ? "no goal: holding" : "at the goal";
    cmd.v_target_mps = planner.hold_speed();
  } else {
    // Course offsets: 0 (alg. 8 itself), then starboard before port, growing.
    // Not close to a stopping goal: an offset course would only lead past it
    // (there is no room left to come back to the track).
    std::vector<double> offsets = {0.0};
    const bool room = !w.stop_at_goal || !(planner.goal_distance(root) < cfg_.offset_min_goal_lengths * planner.length_m());
    for (int k = 1; room && k <= cfg_.offset_count; ++k) {
      offsets.push_back(-k * cfg_.offset_step_rad);
      offsets.push_back(k * cfg_.offset_step_rad);
    }
    const int budget = std::max(1, cfg_.max_nodes / static_cast<int>(offsets.size()));
    // Every candidate is planned; the choice (see the header): among the
    // clear plans (never deeper in a source's range than now) the first in
    // offset order whose progress towards the goal is within progress_slack
    // of the best clear one; without a clear plan the smallest peak.
    struct Candidate {
      double offset;
      int leaf;
      double peak;
      double progress;
    };
    std::vector<Candidate> found;
    const double d0 = planner.goal_distance(root);
    for (double off : offsets) {
      const int l = planner.search(root, off, budget);
      if (l < 0) continue;
      const Node& n = planner.nodes()[l];
      const double progress = std::isfinite(d0) ? d0 - planner.goal_distance(n) : 0.0;
      found.push_back({off, l, n.peak, progress});
    }
    double best_progress = -kInf;
    for (const Candidate& c : found)
      if (c.peak <= root.penetration + cfg_.clear_margin) best_progress = std::max(best_progress, c.progress);
    double best_offset = 0.0;
    if (std::isfinite(best_progress)) {
      const double need = best_progress - cfg_.progress_slack * std::max(0.0, best_progress);
      for (const Candidate& c : found) {
        if (c.peak <= root.penetration + cfg_.clear_margin && c.progress >= need - 1e-9) {
          leaf = c.leaf;
          best_offset = c.offset;
          break;
        }
      }
    } else {
      double best_peak = kInf;
      for (const Candidate& c : found) {
        if (c.peak < best_peak - 1e-9) {
          best_peak = c.peak;
          leaf = c.leaf;
          best_offset = c.offset;
        }
      }
    }
    if (leaf >= 0) {
      valid = true;
      if (best_offset != 0.0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "course offset %.0f deg", best_offset * 180.0 / kPi);
        reason = buf;
      }
    } else {
      const int deep = planner.deepest();
      if (deep >= 0 && planner.nodes()[deep].parent >= 0 &&
          planner.nodes()[deep].t_s >= planner.stop_time_s(w.own.speed_mps)) {
        valid = true;
        leaf = deep;
        char buf[96];
        std::snprintf(buf, sizeof buf, "partial plan, valid for %.1f s%s", planner.nodes()[deep].t_s,
                      planner.exhausted() ? " (node budget exhausted)" : "");
        reason = buf;
      } else {
        // No usable plan: slow down, turn away from the strongest repulsion.
        reason = planner.exhausted() ? "no valid plan (node budget exhausted)" : "no valid plan";
        cmd.v_target_mps = planner.hold_speed();
        const Vec2 away = planner.strongest_repulsion();
        if (away.norm() > 1e-9) cmd.psi_target_rad = std::atan2(away.y(), away.x());
      }
    }
  }
  auto& nodes = planner.nodes();
  if (leaf >= 0 && nodes[leaf].parent >= 0) {
    int first = leaf;
    for (int k = leaf; nodes[k].parent >= 0; k = nodes[k].parent) {
      nodes[k].invalid = false;  // on the plan (a partial plan's ancestors were marked on backtracking)
      first = k;
    }
    // The first step at its own rates (see integrate()): a plan that eases
    // off by 0.03 m/s over dt must not brake at |a_min| every 0.1 s tick.
    const Node& n1 = nodes[first];
    cmd.v_target_mps = n1.step.v_end_mps;
    cmd.psi_target_rad = normalize_angle(w.own.heading_rad + n1.step.dpsi_rad);
    cmd.a_mps2 = std::abs(n1.step.v_end_mps - w.own.speed_mps) / planner.dt();
    cmd.omega_radps = std::abs(n1.step.dpsi_rad) / planner.dt();
  } else {
    cmd.a_mps2 = cmd.v_target_mps > w.own.speed_mps ? cls.a_max_mps2 : std::abs(cls.a_min_mps2);
  }
  if (!std::isfinite(cmd.v_target_mps)) cmd.v_target_mps = 0.0;
  if (!std::isfinite(cmd.psi_target_rad)) cmd.psi_target_rad = std::isfinite(w.own.heading_rad) ? w.own.heading_rad : 0.0;

  if (debug) {
    debug->combiner = name();
    debug->plan_valid = valid;
    debug->reason = reason;
    debug->v_lower_mps = lim.lower_mps;
    debug->v_upper_mps = lim.upper_mps;
    debug->nodes_expanded = planner.expanded();
    debug->nodes.clear();
    debug->nodes.reserve(nodes.size());
    for (const Node& n : nodes) {
      PlanNode p;
      p.parent = n.parent;
      p.t_s = n.t_s;
      p.x_m = n.pos_m.x();
      p.y_m = n.pos_m.y();
      p.heading_rad = n.psi_rad;
      p.speed_mps = n.v_mps;
      p.invalid = n.invalid;
      debug->nodes.push_back(p);
    }
    for (int k = leaf; k >= 0; k = nodes[k].parent) debug->nodes[k].chosen = true;
    if (leaf < 0 && !debug->nodes.empty()) debug->nodes[0].chosen = true;  // the fallback starts here
  }
  return cmd;
}

}  // namespace helmsman
