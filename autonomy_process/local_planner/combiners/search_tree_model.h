// The search tree combiner's model of one planning cycle (internal to
// search_tree_combiner.cpp and search_tree_search.cpp): the plan nodes, the
// other ships and the sources as the plan sees them, and Tree, which makes
// the root and the children of a node (validity and cost). The search
// strategies over it are in search_tree_search.h; the reasons behind the
// costs are at the top of search_tree_combiner.cpp.
#pragma once

#include "autonomy_process/local_planner/combiners/plan_support.h"
#include "autonomy_process/local_planner/combiners/search_tree_combiner.h"
#include "autonomy_process/local_planner/planning_tolerances.h"
#include "common/geometry_tolerances.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace helmsman::search_tree {
using plan::kInf;
using plan::PlanState;
using plan::Step;

// Branches: 0..8 = acceleration index ia * 3 + turn index iw, 9 = the
// target-directed step. Order of expansion: target-directed first (the
// plain plan), then keep speed / accelerate / decelerate, each straight,
// starboard, port: ties go to the earlier one.
inline constexpr int kBranchTarget = 9;
inline constexpr int kBranches = 10;
inline constexpr double kTurnSign[3] = {0.0, -1.0, 1.0};  // straight, starboard, port
inline constexpr double kAccelSign[3] = {0.0, 1.0, -1.0};  // keep, a_max, a_min
inline constexpr int kMaxBits = 64;

struct Node {
  int parent = -1;
  int depth = 0;
  int action = -1;          // branch from the parent
  bool leaf = false;
  bool invalid = false;     // a hard constraint failed
  bool pruned = false;      // not expanded: cannot beat the incumbent, or a better node in its cell
  PlanState s;
  Step step;
  Step plain;                // the target-directed step from here (branch kBranchTarget)
  int aim = 0;
  int route_index = -1;
  double penetration = 0.0;  // normalised repulsion (escape rule)
  double g = 0.0;            // [m] costs from the root
  double f = 0.0;            // [m] g + estimate (a lower bound of J below); the score J for a leaf
  double key = 0.0;          // [m] g + w estimate: the order of expansion
  double dtg = 0.0;          // [m] distance to go
  uint64_t passed = 0;       // ships whose closest approach lies behind
  uint64_t crossed = 0;      // ships whose heading line own has crossed
};

// Another ship as the plan sees it, predicted on its speed and turn rate.
struct Other {
  double length_m = 0.0, beam_m = 0.0;
  double speed_mps = 0.0;
  std::vector<Vec2> pos_m;      // at t_k = k dt, k = 0..depth
  std::vector<double> psi_rad;  // unwrapped
  std::vector<Vec2> dir;        // heading_vector(psi_rad[k])
  double reach_m = 0.0;         // half diagonals of both hulls: clearance test cut-off
  double soft_m = 0.0, hard_m = 0.0;
  int hard_depth = 1 << 30;     // the hard clearance holds up to this depth
  double pass_m = 0.0;          // passing-side relevance range
  double ahead_m = 0.0;         // crossing-ahead relevance range
  bool port_side = false;       // must pass with it on own's port side (rules 14, 15 give-way)
  bool no_cross_ahead = false;  // must not cross its track ahead (rule 15 give-way)
  bool no_port_turn = false;    // no port turn while it is ahead and not passed
  uint64_t bit = 0;             // its bit in Node::passed / crossed (0: beyond kMaxBits)
};

enum class Role { repulse, bounds, attract };

// A source with the bounding boxes of its range per depth (culling) and,
// for a movable one, a static copy of it at every depth (the magnitudes
// are the same; it saves moving it again at every probe).
struct Src {
  const PotentialSource* s = nullptr;
  Role role = Role::repulse;
  double range_m = 0.0;
  std::vector<std::array<double, 4>> box;  // min x, min y, max x, max y; one for a static source
  std::vector<PotentialSource> at;         // movable: the source frozen at t_k (kind line / point)
  std::vector<std::array<double, 4>> seg;  // static polyline: the box of each segment's range
  bool line = false;                       // a line or polyline (crossing test)
  double weight = 0.0;                     // attractive: its weight (w_attract or w_lane)
  bool lane = false;                       // from rule 10
};

inline bool in_box(const std::array<double, 4>& b, const Vec2& p) {
  return p.x() >= b[0] && p.y() >= b[1] && p.x() <= b[2] && p.y() <= b[3];
}

// Separation of two oriented hulls along the line of centres (support
// distances), a lower bound of their distance; negative when they overlap
// along it.
// h, ho: unit heading vectors.
inline double hull_gap(const Vec2& p, const Vec2& h, double l, double b, const Vec2& q, const Vec2& ho, double lo,
                       double bo) {
  const Vec2 r = q - p;
  const double d = r.norm();
  if (d < tol::kLength_m) return -0.5 * (std::min(l, b) + std::min(lo, bo));
  const Vec2 u = r / d;
  const double e_own = 0.5 * l * std::abs(u.dot(h)) + 0.5 * b * std::abs(cross(h, u));
  const double e_other = 0.5 * lo * std::abs(u.dot(ho)) + 0.5 * bo * std::abs(cross(ho, u));
  return d - e_own - e_other;
}

// Largest distance coverable in tau from speed v, accelerating at a up to
// v_top, plus drift: the plan cannot do better (admissible estimate).
inline double reach_bound(double v, double tau, double a, double v_top, double drift) {
  if (tau <= 0.0) return 0.0;
  double s;
  if (v >= v_top || a <= 0.0) {
    s = std::max(v, v_top) * tau;
  } else {
    const double t_acc = (v_top - v) / a;
    s = tau <= t_acc ? v * tau + 0.5 * a * tau * tau : v * t_acc + 0.5 * a * t_acc * t_acc + v_top * (tau - t_acc);
  }
  return s + drift * tau;
}

inline double fade(double x, double range) { return range > 0.0 ? std::clamp(2.0 - x / range, 0.0, 1.0) : 0.0; }

// One planning cycle.
class Tree {
 public:
  Tree(const SearchTreeConfig& cfg, const WorldView& w, const BehaviorData& d, const SpeedLimits& lim, double dt)
      : cfg_(cfg),
        world_(w),
        data_(d),
        ctx_(w, lim, cfg.target, dt, dt / std::max(1, cfg.substeps), combined_turn_limits(d)) {
    dt_ = ctx_.dt_s();
    depth_ = std::max(1, cfg.horizon_steps);
    t_max_ = depth_ * dt_;
    const VesselClass& cls = *w.own_class;
    unit_m_ = std::max(cls.v_max_mps, tol::kSpeedFloor_mps) * dt_;
    v_top_ = std::max(ctx_.v_hi_mps(), 0.0);
    drift_ = ctx_.drift_mps().norm();
  }

  const plan::PlanContext& ctx() const { return ctx_; }
  double dt() const { return dt_; }
  int depth() const { return depth_; }

  // The root from the present state (`memo_aim`: the corner already
  // reached), and what every node shares: the sources' boxes per depth,
  // the other ships' predictions and roles.
  Node make_root(int memo_aim) {
    Node r;
    r.s = {world_.own.position_m, world_.own.heading_rad, world_.own.speed_mps};
    r.route_index = ctx_.route_index_of(r.s.pos_m);
    ctx_.choose_validity(r.s.pos_m, r.s.psi_rad);
    const int n_aims = static_cast<int>(ctx_.aims().size());
    r.aim = ctx_.advance(std::min(memo_aim, std::max(0, n_aims - 1)), r.s.pos_m, r.route_index);
    r.dtg = ctx_.aims().empty() ? 0.0 : ctx_.goal_distance(r.aim, r.s.pos_m);
    root_psi_ = r.s.psi_rad;
    prepare_sources();
    prepare_others(r);
    double pen = 0.0, dummy_b = 0.0, dummy_a = 0.0;
    field(r.s.pos_m, 0, pen, dummy_b, dummy_a);
    r.penetration = pen;
    r.f = estimate(r);
    r.key = cfg_.heuristic_weight * r.f;
    r.plain = plain_step(r);
    return r;
  }

  bool root_is_leaf(const Node& r) const { return ctx_.near_target(r.aim, r.s.pos_m, r.s.v_mps); }

  // Debug (PlanDebug::speed_by): what chose the root's target-directed speed.
  std::string speed_reason(const Node& root) const {
    std::string why;
    plain_step(root, &why);
    return why;
  }

  // Child of p along `branch`; false when the branch does not exist here
  // (saturated speed, or the target-directed step equals a full-rate one).
  // The stages below add to its cost in this order (the order of the sum
  // is part of the result, bit for bit).
  bool child(const Node& p, int branch, Node& c) const {
    Step st;
    if (!branch_step(p, branch, st)) return false;
    c = Node{};
    c.depth = p.depth + 1;
    c.action = branch;
    c.step = st;
    c.s = ctx_.integrate(p.s, st);
    c.passed = p.passed;
    c.crossed = p.crossed;
    const int k = c.depth;

    bool ok = route_valid(p, c);
    double cost = field_cost(p, c, k, ok);
    if (branch != kBranchTarget) cost += deviation_cost(p, st);
    cost += speed_loss_cost(p, c);
    bool port_restricted = false;
    add_other_ship_costs(p, st, k, c, ok, cost, port_restricted);
    if (st.dpsi_rad > 0.0) add_port_turn_cost(p, st, port_restricted, cost);
    finish_child(p, k, ok, cost, c);
    return true;
  }

  // The strongest repulsive force at the ship now (safe command), else
  // away from the nearest other ship within the soft clearance.
  std::optional<double> escape_heading() const {
    const Vec2 away = plan::sample_field(data_.sources, world_.own.position_m, 0.0).strongest;
    if (away.norm() > tol::kForce) return std::atan2(away.y(), away.x());
    double best = kInf;
    std::optional<double> h;
    for (const Other& o : others_) {
      const Vec2 r = world_.own.position_m - o.pos_m[0];
      const double gap = r.norm() - o.reach_m;
      if (gap < o.soft_m && gap < best && r.norm() > tol::kLength_m) {
        best = gap;
        h = std::atan2(r.y(), r.x());
      }
    }
    return h;
  }

 private:
  // Child stage 1, the step of `branch` from p; false when the branch does
  // not exist here: a turn the behaviour data forbids (rule 19(d); clamped
  // it would repeat the straight one) or, with skip_saturated, a step equal
  // to another branch's.
  bool branch_step(const Node& p, int branch, Step& st) const {
    if (branch == kBranchTarget) {
      st = p.plain;
      if (cfg_.skip_saturated) {
        for (int b = 0; b < 9; ++b) {
          const Step o = discrete_step(p, b);
          if (std::abs(o.dpsi_rad - st.dpsi_rad) < tol::kAngle_rad &&
              std::abs(o.v_end_mps - st.v_end_mps) < tol::kStepSpeed_mps)
            return false;
        }
      }
      return true;
    }
    const TurnLimits& turns = ctx_.turn_limits();
    if ((kTurnSign[branch % 3] > 0.0 && turns.no_port) || (kTurnSign[branch % 3] < 0.0 && turns.no_starboard))
      return false;
    st = discrete_step(p, branch);
    if (cfg_.skip_saturated && branch / 3 != 0) {
      const Step keep = discrete_step(p, branch % 3);
      if (std::abs(st.v_end_mps - keep.v_end_mps) < tol::kStepSpeed_mps) return false;
    }
    return true;
  }

  // Child stage 2, hard: the route (hull at the node, centre halfway along
  // the chord). Sets c.route_index; true when the node is inside.
  bool route_valid(const Node& p, Node& c) const {
    c.route_index = ctx_.route_index_of(c.s.pos_m);
    bool ok = ctx_.valid(c.s.pos_m, c.s.psi_rad);
    if (ok && ctx_.validity() == plan::Validity::route_hull) ok = ctx_.in_route(0.5 * (p.s.pos_m + c.s.pos_m));
    return ok;
  }

  // Child stage 3, the time-variant field at the node: sets c.penetration,
  // clears ok when the node is deeper in a source's range than allowed and
  // than its parent, and returns the field's cost [m].
  double field_cost(const Node& p, Node& c, int k, bool& ok) const {
    double pen = 0.0, pen_bounds = 0.0, attract = 0.0;
    field(c.s.pos_m, k, pen, pen_bounds, attract);
    // A repulsive line crossed between the nodes counts as being on it:
    // 52 m steps would otherwise hop over a thin line (a TSA's block, a
    // side line) unseen.
    const double crossed = crossings(p.s.pos_m, c.s.pos_m, k);
    pen += crossed;
    c.penetration = pen;
    if (!(pen <= cfg_.force_threshold || pen < p.penetration - tol::kPenetration)) ok = false;
    return unit_m_ * (cfg_.w_field * pen + cfg_.w_route_bounds * pen_bounds + attract +
                      cfg_.w_lane_heading * lane_heading(c.s.pos_m, c.s.psi_rad, k));
  }

  // Child stage 4, deviation from the plain (target-directed) step [m]: a
  // manoeuvre must be worth it, so that near-equal alternatives do not win
  // by noise (no snaking, rule 8 "readily apparent" rather than a string of
  // small ones).
  double deviation_cost(const Node& p, const Step& st) const {
    const double turn = std::abs(normalize_angle(st.dpsi_rad - p.plain.dpsi_rad)) /
                        std::max(ctx_.omega_radps() * dt_, tol::kTurnStepFloor_rad);
    const double speed = std::abs(st.v_end_mps - p.plain.v_end_mps) /
                         std::max(0.5 * (ctx_.a_up_mps2() + ctx_.a_down_mps2()) * dt_, tol::kSpeedStepFloor_mps);
    return unit_m_ * cfg_.w_deviation * std::max(turn, speed);
  }

  // Child stage 5, speed loss (rule 8) [m]: below what the step could reach
  // within the limit, the corners ahead and a stopping goal.
  double speed_loss_cost(const Node& p, const Node& c) const {
    if (ctx_.aims().empty()) return cfg_.w_speed_loss * std::abs(c.s.v_mps - ctx_.hold_speed()) * dt_;
    double v_ref =
        std::min({ctx_.v_hi_mps(), ctx_.approach_speed_cap(p.aim, c.s.pos_m), p.s.v_mps + ctx_.a_up_mps2() * dt_});
    // A stopping goal not ahead (abeam or astern, close by): no hurry.
    // Speed would only buy a loop round it (measured in 5.1.8: 7.6 m from
    // the goal at 0.31 m/s, the tree sped up to 1.8 m/s round a circle);
    // slow, the ship turns towards it nearly on the spot.
    const Vec2 to_goal = ctx_.aims()[p.aim].p_m - c.s.pos_m;
    if (ctx_.aims()[p.aim].is_goal && ctx_.world().stop_at_goal &&
        to_goal.norm() < cfg_.slow_turn_goal_lengths * ctx_.length_m() && to_goal.norm() > tol::kLength_m)
      v_ref *= std::max(0.0, heading_vector(c.s.psi_rad).dot(to_goal.normalized()));
    return cfg_.w_speed_loss * std::max(0.0, v_ref - c.s.v_mps) * dt_;
  }

  // Child stage 6, other ships over the step p -> c: clearance (hard limit
  // clears ok, soft range costs), passing side, crossing ahead; marks the
  // ships passed or crossed in c and whether a port turn is restricted.
  // Adds to cost ship by ship.
  void add_other_ship_costs(const Node& p, const Step& st, int k, Node& c, bool& ok, double& cost,
                            bool& port_restricted) const {
    const Vec2 p0 = p.s.pos_m, p1 = c.s.pos_m;
    const Vec2 h0 = heading_vector(p.s.psi_rad), h1 = heading_vector(c.s.psi_rad);
    for (const Other& o : others_) {
      const Vec2& q0 = o.pos_m[k - 1];
      const Vec2& q1 = o.pos_m[k];
      const Vec2 r0 = q0 - p0;
      const Vec2 dr = (q1 - q0) - (p1 - p0);
      const double dd = dr.squaredNorm();
      const double tau_u = dd > tol::kLengthSq_m2 ? -r0.dot(dr) / dd : 0.0;  // closest approach within the step
      const double tau = std::clamp(tau_u, 0.0, 1.0);
      const Vec2 rt = r0 + tau * dr;
      const double dist2 = rt.squaredNorm();
      if (dist2 < (o.soft_m + o.reach_m) * (o.soft_m + o.reach_m)) {
        // Headings at tau interpolated between the unit vectors (turns of
        // at most omega_max dt ~ 30 deg: close enough, and no trigonometry).
        const Vec2 h_t = (h0 + tau * (h1 - h0)).normalized();
        const Vec2 g_t = (o.dir[k - 1] + tau * (o.dir[k] - o.dir[k - 1])).normalized();
        const double gap =
            std::min(hull_gap(p0 + tau * (p1 - p0), h_t, ctx_.length_m(), ctx_.beam_m(), q0 + tau * (q1 - q0), g_t,
                              o.length_m, o.beam_m),
                     hull_gap(p1, h1, ctx_.length_m(), ctx_.beam_m(), q1, o.dir[k], o.length_m, o.beam_m));
        if (gap < o.hard_m && k <= o.hard_depth) ok = false;
        if (o.soft_m > o.hard_m)
          cost += unit_m_ * cfg_.w_clearance * std::clamp((o.soft_m - gap) / (o.soft_m - o.hard_m), 0.0, 1.0);
      }
      if (!o.bit) continue;
      if (o.no_port_turn && !(p.passed & o.bit) && r0.dot(h0) > 0.0) port_restricted = true;
      if (!(c.passed & o.bit) && tau_u < 1.0) {
        c.passed |= o.bit;
        if (o.port_side && tau_u >= 0.0 && cross(heading_vector(p.s.psi_rad + tau * st.dpsi_rad), rt) < 0.0)
          cost += unit_m_ * cfg_.w_wrong_side * fade(std::sqrt(dist2), o.pass_m);
      }
      if (o.no_cross_ahead && !(c.crossed & o.bit)) {
        const Vec2& g0 = o.dir[k - 1];
        const Vec2& g1 = o.dir[k];
        const double y0 = cross(g0, p0 - q0), y1 = cross(g1, p1 - q1);
        if ((y0 > 0.0) != (y1 > 0.0) && y0 != y1) {
          c.crossed |= o.bit;
          const double lam = y0 / (y0 - y1);
          const Vec2 x = p0 + lam * (p1 - p0), q = q0 + lam * (q1 - q0);
          const double ahead = (x - q).dot((g0 + lam * (g1 - g0)).normalized());
          if (ahead > 0.0) cost += unit_m_ * cfg_.w_cross_ahead * fade(ahead, o.ahead_m);
        }
      }
    }
  }

  // Child stage 7, a port turn (st.dpsi_rad > 0): the restricted-port cost,
  // then the bias, added to cost in that order. The bias only for turning
  // away to port: a turn back towards the aim (returning after a starboard
  // evasion) is free, else it would make the port evasion, which returns by
  // starboard turns, the cheaper one.
  void add_port_turn_cost(const Node& p, const Step& st, bool port_restricted, double& cost) const {
    const double full = std::max(ctx_.omega_radps() * dt_, tol::kTurnStepFloor_rad);
    cost += unit_m_ * st.dpsi_rad / full * (port_restricted ? cfg_.w_port_turn : 0.0);
    double to_aim = 0.0;
    if (!ctx_.aims().empty()) {
      const Vec2 d = ctx_.aims()[p.aim].p_m - p.s.pos_m;
      if (d.norm() > tol::kLength_m) to_aim = std::max(0.0, normalize_angle(std::atan2(d.y(), d.x()) - p.s.psi_rad));
    }
    cost += unit_m_ * std::max(0.0, st.dpsi_rad - to_aim) / full * cfg_.port_turn_bias;
  }

  // Child stage 8, the node's bookkeeping: validity, costs from the root,
  // the corner it aims at, whether it is a leaf, its plain step, the bound
  // f and the expansion key.
  void finish_child(const Node& p, int k, bool ok, double cost, Node& c) const {
    c.invalid = !ok;
    c.g = p.g + cost;
    c.aim = ctx_.advance(p.aim, c.s.pos_m, c.route_index);
    c.dtg = ctx_.aims().empty() ? 0.0 : ctx_.goal_distance(c.aim, c.s.pos_m);
    c.leaf = k >= depth_ || ctx_.near_target(c.aim, c.s.pos_m, c.s.v_mps);
    if (!c.leaf && ok) c.plain = plain_step(c);
    const double h = c.leaf ? leaf_cost(c, k) : estimate(c);
    c.f = c.g + h;
    c.key = c.leaf ? c.f : c.g + cfg_.heuristic_weight * h;
  }

  Step plain_step(const Node& n, std::string* why = nullptr) const {
    bool approaching = false;
    return ctx_.target_step(n.s, n.aim, n.penetration > 0.0, 0.0, root_psi_, approaching, why);
  }

  Step discrete_step(const Node& p, int b) const {
    const double a = kAccelSign[b / 3] > 0.0 ? ctx_.a_up_mps2() : kAccelSign[b / 3] < 0.0 ? -ctx_.a_down_mps2() : 0.0;
    return ctx_.clamp_step(p.s.v_mps, kTurnSign[b % 3] * ctx_.omega_radps() * dt_, p.s.v_mps + a * dt_);
  }

  // Optimistic distance to go at the horizon (see reach_bound).
  double estimate(const Node& n) const {
    const double rest = t_max_ - n.depth * dt_;
    return std::max(0.0, n.dtg - reach_bound(std::max(0.0, n.s.v_mps), rest, ctx_.a_up_mps2(), v_top_, drift_));
  }

  // Leaf: distance to go, speed that cannot be stopped before a stopping
  // goal, and what the leaf's course leads to beyond the horizon.
  double leaf_cost(const Node& c, int k) const {
    double j = c.dtg;
    if (world_.stop_at_goal && !ctx_.aims().empty()) {
      const double stop = c.s.v_mps * c.s.v_mps / (2.0 * std::max(ctx_.a_down_mps2(), tol::kAccelFloor_mps2));
      j += cfg_.w_overshoot * std::max(0.0, stop - std::max(0.0, c.dtg - ctx_.margin_m()));
    }
    if (cfg_.extrapolate_s <= 0.0) return j;
    const Vec2 hp = heading_vector(c.s.psi_rad);
    const Vec2 vp = hp * c.s.v_mps + ctx_.drift_mps();
    for (const Other& o : others_) {
      if (!o.bit) continue;
      const bool side = o.port_side && !(c.passed & o.bit);
      const bool ahead = o.no_cross_ahead && !(c.crossed & o.bit);
      if (!side && !ahead) continue;
      const Vec2& ho = o.dir[k];
      const Vec2 vo = ho * o.speed_mps;
      const Vec2 r = o.pos_m[k] - c.s.pos_m;
      const Vec2 dv = vo - vp;
      if (side && dv.squaredNorm() > tol::kSpeedSq_m2ps2) {
        const double tc = -r.dot(dv) / dv.squaredNorm();
        if (tc > 0.0 && tc <= cfg_.extrapolate_s) {
          const Vec2 rc = r + tc * dv;
          if (cross(hp, rc) < 0.0) j += unit_m_ * cfg_.w_wrong_side * fade(rc.norm(), o.pass_m);
        }
      }
      if (ahead) {
        const double y0 = cross(ho, -r);
        const double y1 = cross(ho, vp);  // d/dt of own's offset from the other's line
        if (std::abs(y1) > tol::kClosingSpeed_mps) {
          const double tc = -y0 / y1;
          if (tc > 0.0 && tc <= cfg_.extrapolate_s) {
            const double m = (-r - tc * dv).dot(ho);
            if (m > 0.0) j += unit_m_ * cfg_.w_cross_ahead * fade(m, o.ahead_m);
          }
        }
      }
    }
    return j;
  }

  // Repulsive line sources (not the route bounds: the hull test guards
  // them) whose segments the chord a -> b crosses, at depth k.
  double crossings(const Vec2& a, const Vec2& b, int k) const {
    const std::array<double, 4> chord = {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
                                         std::max(a.y(), b.y())};
    double n = 0.0;
    for (const Src& src : srcs_) {
      if (src.role != Role::repulse || !src.line) continue;
      const auto& bx = src.box[src.box.size() == 1 ? 0 : k];
      // The box holds the range around the points; the chord must touch it.
      if (chord[2] < bx[0] || chord[3] < bx[1] || chord[0] > bx[2] || chord[1] > bx[3]) continue;
      const std::vector<Vec2>& pts = src.at.empty() ? src.s->points_m : src.at[k].points_m;
      for (size_t i = 0; i + 1 < pts.size(); ++i)
        if (segments_intersect(a, b, pts[i], pts[i + 1])) {
          n += 1.0;
          break;
        }
    }
    return n;
  }

  // Normalised repulsion (sources but the route bounds), the route bounds'
  // and the weighted attractive cost at p, depth k.
  void field(const Vec2& p, int k, double& pen, double& pen_bounds, double& attract) const {
    const double t = k * dt_;
    for (const Src& src : srcs_) {
      bool near = in_box(src.box[src.box.size() == 1 ? 0 : k], p);
      if (near && !src.seg.empty())
        near = std::any_of(src.seg.begin(), src.seg.end(), [&p](const std::array<double, 4>& b) { return in_box(b, p); });
      const PotentialSource& at = src.at.empty() ? *src.s : src.at[k];
      const double ta = src.at.empty() ? t : 0.0;
      // A directed line the ship is past (beyond the perpendicular through
      // its end, potential.h) has done its job, near or far: no cost.
      if (src.role == Role::attract && at.kind == SourceKind::directed_line && at.points_m.size() >= 2 &&
          (p - at.points_m[1]).dot(at.points_m[1] - at.points_m[0]) > 0.0)
        continue;
      if (!near) {
        if (src.role == Role::attract) attract += src.weight;
        continue;
      }
      const Vec2 f = source_force(at, p, ta);
      if (!std::isfinite(f.x()) || !std::isfinite(f.y())) continue;
      const double m = f.norm() / src.range_m;
      switch (src.role) {
        case Role::repulse: pen += m; break;
        case Role::bounds: pen_bounds += m; break;
        case Role::attract:
          // No pull: out of range (1), or on the source (arrived: 0).
          if (m > 0.0) attract += src.weight * (1.0 - std::min(m, 1.0));
          else attract += source_distance(at, p, ta) < src.range_m ? 0.0 : src.weight;
          break;
      }
    }
  }

  // |sin| of the angle between heading psi and the first of rule 10's
  // directed lines within range of p and not past its end; 0 without one.
  double lane_heading(const Vec2& p, double psi, int k) const {
    for (const Src& src : srcs_) {
      if (!src.lane || src.role != Role::attract) continue;
      const PotentialSource& at = *src.s;
      if (at.kind != SourceKind::directed_line || at.points_m.size() < 2) continue;
      if (!in_box(src.box[src.box.size() == 1 ? 0 : k], p)) continue;
      const Vec2 d = at.points_m[1] - at.points_m[0];
      if (!(d.norm() > tol::kLength_m) || (p - at.points_m[1]).dot(d) > 0.0) continue;
      if (source_distance(at, p, k * dt_) >= src.range_m) continue;
      // The first leg of rule 10's chain that is not done yet (lead-in ->
      // entry -> along the lane) sets the heading; the next ones follow.
      return std::abs(cross(heading_vector(psi), d.normalized()));
    }
    return 0.0;
  }

  void prepare_sources() {
    srcs_.clear();
    for (const PotentialSource& s : data_.sources) {
      if (!(std::abs(s.strength_m) > 0.0) || !std::isfinite(s.strength_m) || s.points_m.empty()) continue;
      Src src;
      src.s = &s;
      src.range_m = std::abs(s.strength_m);
      if (s.origin == "route_bounds") src.role = Role::bounds;
      else if (s.strength_m > 0.0) src.role = Role::repulse;
      else src.role = Role::attract;
      // Rule 10's lane and crossing lines prescribe the track (10(b), (c)),
      // the others (stand-on course, manoeuvre lines, target) guide.
      src.lane = s.origin == "rule10";
      src.weight = src.lane ? cfg_.w_lane : cfg_.w_attract;
      src.line = s.points_m.size() >= 2 && s.kind != SourceKind::point && s.kind != SourceKind::movable_point &&
                 s.kind != SourceKind::directed_line;
      const bool movable = s.kind == SourceKind::movable_point || s.kind == SourceKind::movable_line;
      if (!movable && s.points_m.size() >= 3) {
        for (size_t i = 0; i + 1 < s.points_m.size(); ++i) {
          const Vec2& a = s.points_m[i];
          const Vec2& b = s.points_m[i + 1];
          src.seg.push_back({std::min(a.x(), b.x()) - src.range_m, std::min(a.y(), b.y()) - src.range_m,
                             std::max(a.x(), b.x()) + src.range_m, std::max(a.y(), b.y()) + src.range_m});
        }
      }
      for (int k = 0; k <= (movable ? depth_ : 0); ++k) {
        const std::vector<Vec2> pts = source_points_at(s, k * dt_);
        std::array<double, 4> b = {kInf, kInf, -kInf, -kInf};
        for (const Vec2& q : pts) {
          b[0] = std::min(b[0], q.x());
          b[1] = std::min(b[1], q.y());
          b[2] = std::max(b[2], q.x());
          b[3] = std::max(b[3], q.y());
        }
        b[0] -= src.range_m;
        b[1] -= src.range_m;
        b[2] += src.range_m;
        b[3] += src.range_m;
        src.box.push_back(b);
        if (movable) {
          PotentialSource frozen = s;
          frozen.kind = s.kind == SourceKind::movable_point ? SourceKind::point : SourceKind::multi_line;
          if (frozen.kind == SourceKind::multi_line && pts.size() == 2) frozen.kind = SourceKind::line;
          frozen.points_m = pts;
          frozen.speed_mps = frozen.accel_mps2 = frozen.turn_rate_radps = 0.0;
          frozen.heading_rad = source_heading_at(s, k * dt_);
          src.at.push_back(std::move(frozen));
        }
      }
      srcs_.push_back(std::move(src));
    }
  }

  void prepare_others(Node& root) {
    others_.clear();
    const ShipSnapshot& own = world_.own;
    const double size_own = std::max(ctx_.length_m(), ctx_.beam_m());
    int bits = 0;
    for (const ShipSnapshot& s : world_.others) {
      if (s.name == own.name && !s.name.empty()) continue;
      Other o;
      o.length_m = s.length_m;
      o.beam_m = s.beam_m;
      o.speed_mps = s.speed_mps;
      // Straight on with the present speed and turn rate (the closed form
      // of a movable source, potential.h).
      PotentialSource track;
      track.kind = SourceKind::movable_point;
      track.points_m = {s.position_m};
      track.speed_mps = s.speed_mps;
      track.heading_rad = s.heading_rad;
      track.turn_rate_radps = s.collided ? 0.0 : s.turn_rate_radps;
      if (s.collided) track.speed_mps = 0.0;
      for (int k = 0; k <= depth_; ++k) {
        o.pos_m.push_back(source_points_at(track, k * dt_)[0]);
        o.psi_rad.push_back(source_heading_at(track, k * dt_));
        o.dir.push_back(heading_vector(o.psi_rad.back()));
      }
      if (s.collided) o.speed_mps = 0.0;
      o.reach_m = 0.5 * std::hypot(ctx_.length_m(), ctx_.beam_m()) + 0.5 * std::hypot(s.length_m, s.beam_m);
      const double longer = std::max(ctx_.length_m(), s.length_m);
      o.soft_m = cfg_.clearance_soft_lengths * longer;
      o.hard_m = cfg_.clearance_hard_lengths * longer;
      const double gap0 = hull_gap(own.position_m, heading_vector(own.heading_rad), ctx_.length_m(), ctx_.beam_m(),
                                   s.position_m, o.dir[0], s.length_m, s.beam_m);
      // Already too close: the plan may not get much closer (escape).
      if (gap0 < o.hard_m) o.hard_m = gap0 > 0.0 ? 0.8 * gap0 : -kInf;
      const double sizes = size_own + std::max(s.length_m, s.beam_m);
      o.pass_m = cfg_.passing_range_sizes * sizes;
      o.ahead_m = std::max(cfg_.cross_ahead_min_sizes * sizes, std::abs(s.speed_mps) * cfg_.cross_ahead_time_s);
      const bool moving = std::abs(o.speed_mps) >= ctx_.stopped_mps();
      bool keep_course = false, give_way = false, last_moment = false;
      const bool on_port = relative_bearing(own, s.position_m) > 0.0;
      for (const PotentialSource& src : data_.sources) {
        if (src.other_ship != s.name || s.name.empty()) continue;
        const bool encounter = src.origin == "rule12" || src.origin == "rule13" || src.origin == "rule14" ||
                               src.origin == "rule15" || src.origin == "rule18";
        if (src.origin == "rule17") last_moment = true;
        if (!(src.strength_m > 0.0)) {
          // The stand-on processing of an encounter rule: keep course.
          if (encounter && src.kind == SourceKind::directed_line) keep_course = true;
          continue;
        }
        if (encounter) give_way = true;
        if (src.origin == "rule14") o.port_side = o.no_port_turn = true;
        if (src.origin == "rule15" && moving) o.port_side = o.no_cross_ahead = true;
        // Rule 19(d): its keep-out reaches the close-quarters distance (centre
        // to centre); the clearance cost starts there.
        if (src.origin == "rule19") o.soft_m = std::max(o.soft_m, src.strength_m - o.reach_m);
      }
      const bool stand_on = keep_course && !give_way;
      // Stand-on (rule 17(a)(i)): keep course and speed, so the predicted
      // clearance does not make it act early (only the hard limit holds);
      // the last-moment layer (rule17 sources) decides when it acts. Never
      // to port for a vessel on its own port side (17(c)).
      if (stand_on && !last_moment) {
        o.soft_m = o.hard_m;
        o.hard_depth = static_cast<int>(std::ceil(
            cfg_.stand_on_guard_factor / std::max(ctx_.omega_radps(), tol::kRateFloor_radps) / dt_ - tol::kCeilSlack));
      }
      if ((stand_on || last_moment) && on_port) o.no_port_turn = true;
      if (bits < kMaxBits) {
        o.bit = uint64_t{1} << bits;
        ++bits;
        // Range opening now: its closest approach lies behind.
        const Vec2 dv = s.velocity_mps() - own.velocity_mps();
        if ((s.position_m - own.position_m).dot(dv) >= 0.0) root.passed |= o.bit;
      }
      others_.push_back(std::move(o));
    }
  }

  static double relative_bearing(const ShipSnapshot& own, const Vec2& p) {
    const Vec2 r = p - own.position_m;
    if (r.norm() < tol::kLength_m) return 0.0;
    return normalize_angle(std::atan2(r.y(), r.x()) - own.heading_rad);
  }

  const SearchTreeConfig& cfg_;
  const WorldView& world_;
  const BehaviorData& data_;
  plan::PlanContext ctx_;
  double dt_ = 1.0, t_max_ = 1.0, unit_m_ = 1.0, v_top_ = 0.0, drift_ = 0.0;
  int depth_ = 1;
  double root_psi_ = 0.0;
  std::vector<Src> srcs_;
  std::vector<Other> others_;
};

}  // namespace helmsman::search_tree
