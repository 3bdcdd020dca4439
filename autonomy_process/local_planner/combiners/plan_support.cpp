// Planning helpers shared by the combiners (moved from the potential-field
// combiner, alg. 8; the reasons are kept with the code).
//
// Why it is built the way it is:
// - A step is stored as what the ship achieves over dt (heading change, end
//   speed), so the first step of any plan is exactly a command in the
//   simulator's semantics, and a search tree's branches (turn rate x
//   acceleration) are steps too.
// - The hull, not just the centre, must stay inside the route polygons: the
//   simulator collides rectangles with the coast.
// - Corners: the funnel's corners are the coast's vertices, so the aim is
//   moved along the corner's gate into the water, and the speed is limited
//   before a sharp corner so its turning circle fits the gate (a master
//   mariner slows before a bend; alg. 8 alone would only notice at the
//   wall, when it is too late to brake).
#include "autonomy_process/local_planner/combiners/plan_support.h"

#include "autonomy_process/planner_params.h"
#include "common/geometry_tolerances.h"
#include "common/mesh_tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace helmsman::plan {

TargetParams TargetParams::from_params(const std::map<std::string, double>& params) {
  TargetParams c = read_params<TargetParams>(params);
  c.side_angle_rad = std::max(c.ahead_angle_rad, c.side_angle_rad);
  return c;
}

FieldSample sample_field(const std::vector<PotentialSource>& sources, const Vec2& p, double t) {
  FieldSample f;
  double best = 0.0;
  for (const PotentialSource& s : sources) {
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

PlanContext::PlanContext(const WorldView& w, const SpeedLimits& lim, const TargetParams& tp, double dt_s,
                         double integration_step_s, const TurnLimits& turns)
    : world_(w), cls_(*w.own_class), tp_(tp), turns_(turns) {
  length_m_ = w.own.length_m > 0.0 ? w.own.length_m : cls_.length_m;
  beam_m_ = w.own.beam_m > 0.0 ? w.own.beam_m : cls_.beam_m;
  omega_ = cls_.omega_max_radps;
  a_up_ = cls_.a_max_mps2;
  a_down_ = std::abs(cls_.a_min_mps2);
  dt_ = dt_s;
  substeps_ = std::max(1, static_cast<int>(std::ceil(dt_ / std::max(integration_step_s, tol::kStepFloor_s) - tol::kCeilSlack)));
  v_hi_ = lim.upper_mps;
  v_lo_ = std::max(lim.lower_mps, tp.astern_speed_frac * std::min(0.0, cls_.v_min_mps));
  if (v_lo_ > v_hi_) v_lo_ = v_hi_;
  drift_ = w.environment.wind_mps * cls_.tau_wind + w.environment.current_mps * cls_.tau_current;
  d_near_ = tp.near_target_lengths * length_m_;
  v_stop_ = tp.stopped_speed_frac * cls_.v_max_mps;
  reach_ = tp.corner_reach_lengths * length_m_;
  margin_ = tp.stop_margin_lengths * length_m_;
  if (w.route && w.route->valid && w.navmesh) {
    for (int p : w.route->polygons)
      if (p >= 0 && p < static_cast<int>(w.navmesh->polygons().size()))
        route_polys_.push_back(&w.navmesh->polygons()[p]);
  }
  build_aims();
}

// Route corners (funnel path) and goal; SPEC section 4: "aim inside the
// gate's sector" becomes: aim at the corner moved into the gate.
void PlanContext::build_aims() {
  const Route* r = world_.route;
  std::vector<Vec2> path;
  if (r && r->valid) {
    path = r->path_m.size() >= 2 ? r->path_m : r->midpoint_path_m;
    if (path.size() < 2) path = {world_.own.position_m, r->goal_m};
  } else if (world_.goal_m && (!world_.navmesh || world_.navmesh->empty())) {
    path = {world_.own.position_m, *world_.goal_m};  // no mesh at all: open water
  }
  if (path.size() < 2) return;  // no goal or no route: hold
  const double tol = tol::snap_slack_m(world_.navmesh ? world_.navmesh->tolerance_m() : 0.0);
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
      const double off = std::min(tp_.corner_clearance_lengths * length_m_, 0.5 * width);
      a.p_m = width > 0.0 ? Vec2(c + (other - c) / width * off) : c;
    }
    const Vec2 in = c - path[i - 1], out = path[i + 1] - c;
    const double theta = std::abs(normalize_angle(std::atan2(out.y(), out.x()) - std::atan2(in.y(), in.x())));
    const double bend = 1.0 - std::cos(theta);
    if (std::isfinite(width) && bend > tol::kAngle_rad) a.corner_speed_mps = omega_ * tp_.corner_width_frac * width / bend;
    aims_.push_back(a);
  }
  Aim goal;
  goal.p_m = path.back();
  goal.is_goal = true;
  aims_.push_back(goal);
  for (int k = static_cast<int>(aims_.size()) - 2; k >= 0; --k)
    aims_[k].rest_m = aims_[k + 1].rest_m + (aims_[k + 1].p_m - aims_[k].p_m).norm();
}

int PlanContext::route_index_of(const Vec2& p) const {
  for (int k = static_cast<int>(route_polys_.size()) - 1; k >= 0; --k)
    if (point_in_polygon(p, *route_polys_[k])) return k;
  return -1;
}

bool PlanContext::in_route(const Vec2& p) const {
  for (const Polygon* poly : route_polys_)
    if (point_in_polygon(p, *poly)) return true;
  return false;
}

bool PlanContext::hull_in_route(const Vec2& c, double psi) const {
  // Fast path (a sufficient condition, so the result is the corner test's):
  // navmesh polygons are convex and counter-clockwise, so a centre at least
  // half the hull's diagonal inside every edge of one of them has the whole
  // hull inside it.
  const double half_diag = 0.5 * std::hypot(length_m_, beam_m_);
  for (const Polygon* poly : route_polys_) {
    const size_t n = poly->size();
    bool deep = n >= 3;
    for (size_t i = 0; deep && i < n; ++i) {
      const Vec2& a = (*poly)[i];
      const Vec2 e = (*poly)[(i + 1) % n] - a;
      const double len = e.norm();
      deep = len > 0.0 && cross(e, c - a) >= half_diag * len;
    }
    if (deep) return true;
  }
  if (!in_route(c)) return false;
  OrientedRect hull{c, psi, length_m_, beam_m_};
  for (const Vec2& q : hull.corners())
    if (!in_route(q)) return false;
  return true;
}

bool PlanContext::centre_in_mesh(const Vec2& p) const {
  if (in_route(p)) return true;
  return world_.navmesh && !world_.navmesh->empty() && world_.navmesh->locate(p) >= 0;
}

void PlanContext::choose_validity(const Vec2& pos, double psi) {
  mode_ = Validity::none;
  if (!route_polys_.empty()) {
    mode_ = Validity::route_hull;
    if (!hull_in_route(pos, psi)) mode_ = Validity::mesh_centre;
  } else if (world_.navmesh && !world_.navmesh->empty()) {
    mode_ = Validity::mesh_centre;
  }
  if (mode_ == Validity::mesh_centre && !centre_in_mesh(pos)) mode_ = Validity::none;
}

bool PlanContext::valid(const Vec2& pos, double psi) const {
  switch (mode_) {
    case Validity::none: return true;
    case Validity::mesh_centre: return centre_in_mesh(pos);
    case Validity::route_hull: return hull_in_route(pos, psi);
  }
  return true;
}

int PlanContext::advance(int k, const Vec2& pos, int route_index) const {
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

double PlanContext::goal_distance(int aim, const Vec2& pos) const {
  if (aims_.empty()) return kInf;
  const Aim& a = aims_[aim];
  return (a.p_m - pos).norm() + a.rest_m;
}

bool PlanContext::near_target(int aim, const Vec2& pos, double v) const {
  if (aims_.empty()) return std::abs(v) < v_stop_;  // holding: done once stopped
  if (!aims_[aim].is_goal) return false;
  const double d = goal_distance(aim, pos);
  if (world_.stop_at_goal) return d < d_near_ && std::abs(v) < v_stop_;
  return d < reach_;
}

Step PlanContext::clamp_step(double v0, double dpsi, double v) const {
  Step s;
  s.dpsi_rad = std::clamp(dpsi, turns_.no_starboard ? 0.0 : -omega_ * dt_, turns_.no_port ? 0.0 : omega_ * dt_);
  s.v_end_mps = std::clamp(std::clamp(v, v_lo_, v_hi_), v0 - a_down_ * dt_, v0 + a_up_ * dt_);
  return s;
}

// End speed of one step of dt from speed v0 such that the end state lies
// on the braking curve v^2 = 2 |a_min| (d - travelled), travelled = (v0 +
// v) dt / 2 (linear ramp): v^2 + b dt v + (b dt v0 - 2 b d) = 0.
double PlanContext::braking_speed(double v0, double d) const {
  const double b = std::max(a_down_, tol::kAccelFloor_mps2);
  if (d <= 0.0) return 0.0;
  const double q = b * dt_ * v0 - 2.0 * b * d;
  const double disc = b * b * dt_ * dt_ - 4.0 * q;
  if (disc <= 0.0) return 0.0;
  return std::max(0.0, 0.5 * (-b * dt_ + std::sqrt(disc)));
}

double PlanContext::crab(double course, double v) const {
  if (drift_.norm() < tol::kSpeedZero_mps || v <= tol::kSpeed_mps) return course;
  const double w_left = cross(heading_vector(course), drift_);
  const double s = std::clamp(-w_left / v, -std::sin(tp_.max_crab_rad), std::sin(tp_.max_crab_rad));
  return course + std::asin(s);
}

Step PlanContext::target_step(const PlanState& n, int aim, bool in_field, double offset_rad,
                              double hold_heading_rad, bool& approaching, std::string* why) const {
  std::string reason;
  if (aims_.empty()) {  // hold: stop, keep the heading (or the offset one)
    approaching = true;
    if (why) *why = "holding: stopping";
    return clamp_step(n.v_mps, normalize_angle(hold_heading_rad - n.psi_rad), hold_speed());
  }
  const Aim& a = aims_[aim];
  const Vec2 to = a.p_m - n.pos_m;
  const double d_aim = to.norm();
  const double course = (d_aim > tol::kLength_m ? std::atan2(to.y(), to.x()) : n.psi_rad) + offset_rad;
  const double psi_des = crab(course, n.v_mps);
  const double rel = std::abs(normalize_angle(psi_des - n.psi_rad));
  // Keep speed at the side, but not below the turn-in speed: a ship slowed
  // by the field at the edge of a range would otherwise creep for ever.
  const double v_turn = std::clamp(tp_.turn_in_speed_frac * cls_.v_max_mps, v_lo_, v_hi_);
  double v_des;
  if (rel < tp_.ahead_angle_rad) {
    v_des = v_hi_;
  } else if (rel < tp_.side_angle_rad || in_field) {
    reason = "speed kept, the target at the side";
    // (Also far to the side while inside a source's range: the field holds
    // the ship off and it goes round; slowing to turn in would not help
    // and is the thesis's "speed drops where a course change would do".)
    v_des = std::clamp(std::max(n.v_mps, v_turn), v_lo_, v_hi_);
  } else if (tp_.turn_in_room_diameters > 0.0 && cls_.omega_max_radps > tol::kRateFloor_radps &&
             d_aim > tp_.turn_in_room_diameters * 2.0 * cls_.v_max_mps / cls_.omega_max_radps) {
    // Far beyond the turning circle: turning in at speed costs nothing
    // (slowing is for a target within a few turning circles, thesis 5.1.2).
    v_des = std::clamp(std::max(n.v_mps, v_turn), v_lo_, v_hi_);
    reason = "speed kept, the target far to the side";
  } else if (tp_.turn_in_room_diameters > 0.0 && aims_.size() == 1 && a.is_goal &&
             turn_in_fits_at_speed(n, normalize_angle(psi_des - n.psi_rad), a.p_m)) {
    // Within those diameters, but the turn at speed reaches the goal in the
    // water it has (thesis-b015-c210-k1.0-restricted-rv: the 120 deg turn
    // back from a rule-19 leg, 1.7 km from the goal, slowed to 3 m/s and
    // arrived 0.4 s late). Only for the goal as the route's one aim (no
    // corner: the test sees one turn, not the legs and gates of a route).
    v_des = std::clamp(std::max(n.v_mps, v_turn), v_lo_, v_hi_);
    reason = "speed kept, the turn in at speed fits";
  } else {
    v_des = v_turn;
    reason = "turn-in speed, the target far to the side";
  }
  // Corners ahead: arrive at each no faster than its corner speed.
  double along = d_aim;
  const double b = std::max(a_down_, tol::kAccelFloor_mps2);
  for (size_t k = aim; k + 1 < aims_.size(); ++k) {
    if (k > static_cast<size_t>(aim)) along += (aims_[k].p_m - aims_[k - 1].p_m).norm();
    const double vc = aims_[k].corner_speed_mps;
    const double v_corner = std::isfinite(vc) ? std::sqrt(vc * vc + 2.0 * b * std::max(0.0, along - reach_)) : kInf;
    if (v_corner < v_des) {
      v_des = v_corner;
      reason = "corner speed";
    }
  }
  double dpsi = normalize_angle(psi_des - n.psi_rad);
  approaching = false;
  if (world_.stop_at_goal) {
    const double d_goal = d_aim + a.rest_m - margin_;
    const double v_brake = braking_speed(std::max(0.0, n.v_mps), d_goal);
    if (v_brake < v_des) {
      v_des = v_brake;
      reason = "braking for the goal";
    }
    approaching = d_goal <= n.v_mps * n.v_mps / (2.0 * b) + std::abs(n.v_mps) * dt_;
    // At the goal but it is not ahead (overshot, drifted): stop, don't circle.
    if (a.is_goal && d_aim < d_near_ && rel >= tp_.ahead_angle_rad) {
      v_des = 0.0;
      dpsi = 0.0;
      reason = "at the goal, not ahead: stopping";
    }
  }
  if (why) {
    *why = v_des < v_hi_ - tol::kSpeed_mps ? reason : std::string();
    // A turn the restrictions hold straight (clamp_step below).
    if (!why->empty() && ((dpsi > tol::kStepTurn_rad && turns_.no_port) || (dpsi < -tol::kStepTurn_rad && turns_.no_starboard)))
      *why += dpsi > 0.0 ? ", the turn to port held" : ", the turn to starboard held";
  }
  return clamp_step(n.v_mps, dpsi, v_des);
}

bool PlanContext::turn_in_fits_at_speed(const PlanState& n, double dpsi_rad, const Vec2& target_m) const {
  if (!(omega_ > tol::kRateFloor_radps) || !(n.v_mps > tol::kSpeed_mps)) return false;
  // A rule forbids the turn (19(d)(ii) towards a ship abeam, ...): own
  // runs on until it may turn; at speed that would take it away at speed
  // (thesis-m2-06-rv: held heading away from the goal at 6.4 m/s, 4.3 km
  // short; slowed, the ship abaft the beam draws clear and the turn is free).
  if (dpsi_rad > 0.0 ? turns_.no_port : turns_.no_starboard) return false;
  const double r = n.v_mps / omega_;
  const double side = dpsi_rad > 0.0 ? 1.0 : -1.0;  // port: the circle's centre to port
  const Vec2 c = n.pos_m + heading_vector(n.psi_rad + side * 0.5 * kPi) * r;
  if (!((target_m - c).norm() > r)) return false;  // inside the circle: at speed own circles round it
  // Open water on that side: the whole turning circle at full speed
  // (radius v_max / omega_max, through own's position), at the hull's
  // positions and headings on it, lies in the water the plan may use. Not
  // just the arc at the node's speed: in thesis case 5.1.4's channel (198 m
  // wide, the circle 200 m) that arc fitted at 5 m/s and the plans turned
  // in at speed and swung wide (3 turn reversals).
  const double r_room = cls_.v_max_mps / omega_;
  const Vec2 c_room = n.pos_m + heading_vector(n.psi_rad + side * 0.5 * kPi) * r_room;
  constexpr int kCircleSamples = 16;  // samples of the circle (a discretisation, not a threshold)
  for (int k = 1; k < kCircleSamples; ++k) {
    const double psi = n.psi_rad + side * 2.0 * kPi * k / kCircleSamples;
    if (!valid(c_room + heading_vector(psi - side * 0.5 * kPi) * r_room, psi)) return false;
  }
  return true;
}

double PlanContext::approach_speed_cap(int aim, const Vec2& pos) const {
  if (aims_.empty()) return kInf;
  const double b = std::max(a_down_, tol::kAccelFloor_mps2);
  double cap = kInf;
  double along = (aims_[aim].p_m - pos).norm();
  for (size_t k = aim; k + 1 < aims_.size(); ++k) {
    if (k > static_cast<size_t>(aim)) along += (aims_[k].p_m - aims_[k - 1].p_m).norm();
    const double vc = aims_[k].corner_speed_mps;
    if (std::isfinite(vc)) cap = std::min(cap, std::sqrt(vc * vc + 2.0 * b * std::max(0.0, along - reach_)));
  }
  if (world_.stop_at_goal) cap = std::min(cap, std::sqrt(2.0 * b * std::max(0.0, goal_distance(aim, pos) - margin_)));
  return cap;
}

PlanState PlanContext::integrate(const PlanState& n, const Step& s) const {
  PlanState x = n;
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
  return x;
}

WorldView with_own_class(const WorldView& world) {
  static const VesselClass fallback_class;
  WorldView w = world;
  if (!w.own_class) w.own_class = &fallback_class;
  return w;
}

void keep_corner_memo(const WorldView& w, std::vector<Vec2>& memo_path_m, int& memo_aim) {
  const std::vector<Vec2> path = (w.route && w.route->valid) ? w.route->path_m : std::vector<Vec2>{};
  if (path != memo_path_m) {
    memo_path_m = path;
    memo_aim = 0;
  }
}

void command_first_step(Command& cmd, const Step& first, const ShipSnapshot& own, double dt_s) {
  cmd.v_target_mps = first.v_end_mps;
  cmd.psi_target_rad = normalize_angle(own.heading_rad + first.dpsi_rad);
  cmd.a_mps2 = std::abs(first.v_end_mps - own.speed_mps) / dt_s;
  cmd.omega_radps = std::abs(first.dpsi_rad) / dt_s;
}

void command_full_rate(Command& cmd, const ShipSnapshot& own, const VesselClass& cls) {
  cmd.a_mps2 = cmd.v_target_mps > own.speed_mps ? cls.a_max_mps2 : std::abs(cls.a_min_mps2);
}

void sanitize_command(Command& cmd, const ShipSnapshot& own) {
  if (!std::isfinite(cmd.v_target_mps)) cmd.v_target_mps = 0.0;
  if (!std::isfinite(cmd.a_mps2)) cmd.a_mps2 = 0.0;
  if (!std::isfinite(cmd.omega_radps)) cmd.omega_radps = 0.0;
  if (!std::isfinite(cmd.psi_target_rad)) cmd.psi_target_rad = std::isfinite(own.heading_rad) ? own.heading_rad : 0.0;
}

std::string partial_plan_reason(double valid_s, bool exhausted) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "partial plan, valid for %.1f s%s", valid_s,
                exhausted ? " (node budget exhausted)" : "");
  return buf;
}

std::string no_plan_reason(bool exhausted) {
  return exhausted ? "no valid plan (node budget exhausted)" : "no valid plan";
}

void begin_plan_debug(PlanDebug& debug, const char* combiner, bool valid, const std::string& reason,
                      const SpeedLimits& lim, int nodes_expanded) {
  debug.combiner = combiner;
  debug.plan_valid = valid;
  debug.reason = reason;
  debug.v_lower_mps = lim.lower_mps;
  debug.v_upper_mps = lim.upper_mps;
  debug.nodes_expanded = nodes_expanded;
  debug.speed_by.clear();
  debug.nodes.clear();
}

PlanNode plan_node(int parent, double t_s, const PlanState& s, bool invalid, bool chosen) {
  PlanNode p;
  p.parent = parent;
  p.t_s = t_s;
  p.x_m = s.pos_m.x();
  p.y_m = s.pos_m.y();
  p.heading_rad = s.psi_rad;
  p.speed_mps = s.v_mps;
  p.chosen = chosen;
  p.invalid = invalid;
  return p;
}

}  // namespace helmsman::plan
