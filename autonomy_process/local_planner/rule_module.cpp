#include "autonomy_process/local_planner/rule_module.h"

#include "autonomy_process/planner_params.h"
#include "common/geometry_tolerances.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman {

const VesselClass& own_class_or_default(const WorldView& world) {
  static const VesselClass fallback{};
  return world.own_class ? *world.own_class : fallback;
}

SituationConfig SituationConfig::from_params(const std::map<std::string, double>& p) {
  return read_params<SituationConfig>(p);
}

double SituationConfig::act_time_s(const ShipSnapshot& own, double d_cpa_max, const VesselClass& cls) const {
  // The time own needs to manoeuvre (rule 8(a), 16): turn through the
  // readily apparent alteration at full rate, then open d_cpa_max sideways
  // at that alteration. A ship at rest or slowed down will come up to
  // speed, so at least reaim_speed_ratio v_max counts.
  const double v = std::max(std::abs(own.speed_mps), reaim_speed_ratio * cls.v_max_mps);
  const double s = std::sin(act_alteration_rad);
  if (!(v > tol::kSpeed_mps) || !(cls.omega_max_radps > tol::kRateFloor_radps) || !(s > tol::kSineFloor)) return std::numeric_limits<double>::infinity();
  return act_time_factor * (act_alteration_rad / cls.omega_max_radps + d_cpa_max / (v * s));
}

double SituationConfig::sea_room_m(const WorldView& world, const ShipSnapshot& other) const {
  double room = std::numeric_limits<double>::infinity();
  if (!world.navmesh || !world.route || !world.route->valid) return room;
  const auto& polys = world.navmesh->polygons();
  for (const ChannelSection& c : channel_sections(world, narrow)) {
    if (!c.narrow || c.route_index < 0 || c.route_index >= static_cast<int>(world.route->polygons.size())) continue;
    const int p = world.route->polygons[c.route_index];
    if (p < 0 || p >= static_cast<int>(polys.size())) continue;
    if (point_in_polygon(world.own.position_m, polys[p]) || point_in_polygon(other.position_m, polys[p]))
      room = std::min(room, channel_pass_ratio * c.width_m);
  }
  return room;
}

Encounter assess_encounter(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg) {
  const ShipSnapshot& own = world.own;
  Encounter e;
  e.distance_m = (other.position_m - own.position_m).norm();
  e.d_max_m = cfg.d_max_m(own, other);
  e.approaching = is_approaching(own, other);
  e.cpa = compute_cpa(own, other);
  e.d_cpa_max_m = cfg.d_cpa_max_m(world, other);
  e.act_time_s = cfg.act_time_s(own, e.d_cpa_max_m, own_class_or_default(world));
  e.bearing_rad = relative_bearing_rad(own, other);
  e.own_bearing_rad = relative_bearing_rad(other, own);
  return e;
}

std::vector<Vec2> intended_path(const WorldView& world) {
  const Vec2 own = world.own.position_m;
  std::vector<Vec2> out{own};
  const Route* r = world.route;
  // A route planned for another goal (the task changed) does not count.
  const bool route_ok = r && r->valid && r->path_m.size() >= 2 &&
                        (!world.goal_m || (r->goal_m - *world.goal_m).norm() <= tol::kGoalSame_m);
  if (route_ok) {
    const std::vector<Vec2>& p = r->path_m;
    // The segment nearest own; on a tie (at a corner) the later one.
    size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      const double d = distance_point_segment(own, p[i], p[i + 1]);
      if (d <= best_d) {
        best_d = d;
        best = i;
      }
    }
    for (size_t i = best + 1; i < p.size(); ++i) out.push_back(p[i]);
  } else if (world.goal_m) {
    out.push_back(*world.goal_m);
  } else if (r && r->valid) {
    out.push_back(r->goal_m);
  }
  std::vector<Vec2> dedup;
  for (const Vec2& q : out)
    if (dedup.empty() || (q - dedup.back()).norm() > tol::kPoint_m) dedup.push_back(q);
  return dedup;
}

std::optional<Vec2> next_target(const WorldView& world) {
  const std::vector<Vec2> p = intended_path(world);
  if (p.size() < 2) return std::nullopt;
  return p[1];
}

bool left_behind(const WorldView& world, const ShipSnapshot& other, double d_ofs_m) {
  const ShipSnapshot& own = world.own;
  const Vec2 away = own.position_m - other.position_m;  // from the other to own
  // d_hdg of fig. 4.24: how far own is ahead of the other along own heading.
  if (away.dot(heading_vector(own.heading_rad)) < d_ofs_m) return false;
  const std::optional<Vec2> tgt = next_target(world);
  if (!tgt) return true;
  const Vec2 to_tgt = *tgt - own.position_m;
  const double n = to_tgt.norm();
  // At the target there is no direction: the heading test decides alone.
  if (n < tol::kPoint_m) return true;
  // d_tgt of fig. 4.24: the same along the direction to the next target.
  return away.dot(to_tgt / n) >= d_ofs_m;
}

std::optional<Vec2> reaim_velocity(const WorldView& world, const SituationConfig& cfg) {
  const std::optional<Vec2> tgt = next_target(world);
  if (!tgt) return std::nullopt;
  const Vec2 to_tgt = *tgt - world.own.position_m;
  if (to_tgt.norm() < tol::kPoint_m) return std::nullopt;
  const double v = std::max(std::abs(world.own.speed_mps),
                            cfg.reaim_speed_ratio * own_class_or_default(world).v_max_mps);
  return to_tgt.normalized() * v;
}

double closest_on_turn_m(const Vec2& p0_m, double psi0_rad, double omega_radps, const Vec2& v_own,
                         double turn_speed_mps, const Vec2& q0_m, const Vec2& vq_mps) {
  const double speed = v_own.norm();
  const double turn_speed = std::min(speed, std::max(turn_speed_mps, 0.0));
  const double course = std::atan2(v_own.y(), v_own.x());
  Vec2 p = p0_m;
  Vec2 q = q0_m;
  double closest = (p - q).norm();
  double psi = psi0_rad;
  if (omega_radps > tol::kRateFloor_radps && turn_speed > tol::kSpeedZero_mps) {
    const double dt = std::clamp(0.1 / omega_radps, 0.25, 2.0);
    for (int i = 0; i < 4000; ++i) {
      const double left = normalize_angle(course - psi);
      if (std::abs(left) < tol::kTurnDone_rad) break;
      const double turn = std::clamp(left, -omega_radps * dt, omega_radps * dt);
      p += heading_vector(psi + 0.5 * turn) * (turn_speed * dt);
      q += vq_mps * dt;
      psi = normalize_angle(psi + turn);
      closest = std::min(closest, (p - q).norm());
    }
  } else {
    psi = course;
  }
  const Cpa c = compute_cpa(p, heading_vector(psi) * speed, q, vq_mps);
  return c.t_cpa_s <= 0.0 ? std::min(closest, (p - q).norm()) : std::min(closest, c.d_cpa_m);
}

namespace {

// The closest range to `other` (present motion) of a ship that, from own's
// position, first turns at omega_max from its heading to the course of
// v_own (as the combiner will steer it, within the ship's
// manoeuvrability), then runs straight: the turn of a 150 m ship through
// 90 deg takes 157 s and carries it 800 m on, which an instant course change
// leaves out (the situation ended, the turn brought the other within
// d_cpa_max again, and it started anew). The range now when it only opens.
// turn_speed_mps: own's speed through the turn (the combiner may slow down
// to turn tighter), v_own's after it.
double closest_after_turn(const WorldView& world, const Vec2& v_own, const ShipSnapshot& other,
                          double turn_speed_mps) {
  return closest_on_turn_m(world.own.position_m, world.own.heading_rad, own_class_or_default(world).omega_max_radps,
                           v_own, turn_speed_mps, other.position_m, other.velocity_mps());
}

// The closest range to `other` (present motion) of own steering back for
// the course `course_rad`: turning at omega_max from its heading while it
// speeds up from its present speed to v_cruise_mps at a_max, then straight
// at that speed (the CPA of the rest). A ship slowed for the manoeuvre
// (rule 8(e)) speeds up again once the situation is over; predicted at its
// slow speed throughout, the way back of a 250 m ship (0.008 m/s^2: 460 s
// from 3.8 to 7.5 m/s) passed ahead of her at 2200 m and took own within
// 1000 m of her bow.
double closest_speeding_up(const WorldView& world, double course_rad, double v_cruise_mps, const ShipSnapshot& other) {
  const ShipSnapshot& own = world.own;
  const VesselClass& cls = own_class_or_default(world);
  const double omega = std::max(cls.omega_max_radps, tol::kRateFloor_radps);
  const double a_up = std::max(cls.a_max_mps2, tol::kAccelFloor_mps2);
  const double dt = std::clamp(0.1 / omega, 0.25, 2.0);
  Vec2 p = own.position_m;
  Vec2 q = other.position_m;
  const Vec2 vq = other.velocity_mps();
  double closest = (p - q).norm();
  double psi = own.heading_rad;
  double v = std::max(0.0, own.speed_mps);
  // Until steady on the course at cruise speed (bounded: 4000 steps).
  for (int i = 0; i < 4000; ++i) {
    const double left = normalize_angle(course_rad - psi);
    if (std::abs(left) < tol::kTurnDone_rad && v >= v_cruise_mps - tol::kSpeed_mps) break;
    const double turn = std::clamp(left, -omega * dt, omega * dt);
    const double v1 = std::min(v_cruise_mps, v + a_up * dt);
    p += heading_vector(psi + 0.5 * turn) * (0.5 * (v + v1) * dt);
    q += vq * dt;
    psi = normalize_angle(psi + turn);
    v = v1;
    closest = std::min(closest, (p - q).norm());
  }
  const Cpa c = compute_cpa(p, heading_vector(psi) * v, q, vq);
  return c.t_cpa_s <= 0.0 ? std::min(closest, (p - q).norm()) : std::min(closest, c.d_cpa_m);
}

// way_back_passes, the slow turn only when slow_turn is set, own speeding
// up to v_max on the way back only when speed_up is set.
bool way_back_clear(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double limit_m,
                    bool slow_turn, bool speed_up = false) {
  const std::optional<Vec2> v = reaim_velocity(world, cfg);
  if (!v) return true;
  if (closest_after_turn(world, *v, other, v->norm()) < limit_m) return false;
  // The combiner may take the turn slowly (tighter, she comes on meanwhile):
  // also at the slowest speed it steers back with.
  const double v_max = own_class_or_default(world).v_max_mps;
  const double v_slow = cfg.reaim_speed_ratio * v_max;
  if (slow_turn && closest_after_turn(world, *v, other, v_slow) < limit_m) return false;
  // Slowed below its cruise speed, own speeds up again on the way back.
  if (speed_up && v->norm() < v_max - tol::kSpeed_mps &&
      closest_speeding_up(world, std::atan2(v->y(), v->x()), v_max, other) < limit_m)
    return false;
  return true;
}

}  // namespace

double closest_on_turn_to_m(const WorldView& world, const Vec2& v_own, const ShipSnapshot& other) {
  return closest_after_turn(world, v_own, other, v_own.norm());
}

bool past_and_clear(const WorldView& world, const ShipSnapshot& other, const Situation& s,
                    const SituationConfig& cfg) {
  return past_and_clear(world, other, s, cfg, cfg.d_pass_m(world, other));
}

bool past_and_clear(const WorldView& world, const ShipSnapshot& other, const Situation& s,
                    const SituationConfig& cfg, double limit_m) {
  const ShipSnapshot& own = world.own;
  if (is_approaching(own, other)) return false;
  const double range = (other.position_m - own.position_m).norm();
  if (range < limit_m) return false;
  // The combiner steers for the target once the situation is gone, at about
  // its cruise speed: that course, reached at own's turn rate, must be clear
  // as well, else the situation would just start again. Nor may it close on
  // her below the CPA already achieved (while she is near): the closest
  // approach must stay behind own, not come after the turn back.
  // The CPA achieved counts for the stand-on ship's own action (rule 17,
  // and its rule-15 encounter): the turn back would be towards a ship on
  // own's port side (17(c)). For a give-way ship's manoeuvre only d_pass
  // (at cruise speed) is asked: the thesis's case B must head for its goal
  // within 30 s of passing. Slowed for the manoeuvre (rule 8(e)), the
  // give-way ship speeds up on its way back as well: predicted at its slow
  // speed, the way back of a 250 m ship slowed to 5.5 m/s on a 45 deg leg
  // passed at d_pass; back at 7.5 m/s it closed on her again, the
  // situation began anew 110 s after it ended and own made a second leg
  // (deep_sea-b045-c330-k0.5-fishing). Not for rule 19 here: it speeds up
  // to its safe speed in fog, not v_max (Rule19RestrictedVisibility::end(),
  // way_back_keeps_speeding_up; resume_keeps_clear at d_cq).
  const bool stand_on_action = s.role == Role::stand_on || s.rule == "rule17";
  if (!stand_on_action) return way_back_clear(world, other, cfg, limit_m, false, s.rule != "rule19");
  // The CPA achieved weighs fully while she is near it and fades as the
  // range opens, to d_pass alone at end_return_far_ratio x d_pass (where
  // the far fallback asks d_pass only): the margin covers the turn model's
  // error near her, a CPA far beyond d_pass raises no safe distance once
  // she is well past. A step at the far range held a stand-on ship that
  // had turned 105 deg away (541 m achieved for 288 m) on its leg away from
  // the passage until 3 d_pass, a minute after she was past and clear.
  double need_m = limit_m;
  const double far_m = cfg.end_return_far_ratio * limit_m;
  if (std::isfinite(s.min_range_m) && range < far_m) {
    const double achieved_m = (1.0 + cfg.end_return_margin) * s.min_range_m;
    const double f = far_m > s.min_range_m ? std::clamp((range - s.min_range_m) / (far_m - s.min_range_m), 0.0, 1.0)
                                           : 1.0;
    need_m = std::max(need_m, (1.0 - f) * achieved_m + f * limit_m);
  }
  return way_back_clear(world, other, cfg, need_m, true, true);
}

bool past_and_clear(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double limit_m) {
  if (is_approaching(world.own, other)) return false;
  if ((other.position_m - world.own.position_m).norm() < limit_m) return false;
  return way_back_clear(world, other, cfg, limit_m, false);
}

bool way_back_passes(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double limit_m) {
  return way_back_clear(world, other, cfg, limit_m, true);
}

bool way_back_keeps(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double limit_m) {
  return way_back_clear(world, other, cfg, limit_m, false);
}

bool way_back_keeps_speeding_up(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg,
                                double limit_m, double v_cruise_mps) {
  const std::optional<Vec2> v = reaim_velocity(world, cfg);
  if (!v || !(v->norm() < v_cruise_mps - tol::kSpeed_mps)) return true;
  return closest_speeding_up(world, std::atan2(v->y(), v->x()), v_cruise_mps, other) >= limit_m;
}

bool no_new_risk_back(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg) {
  const double range = (other.position_m - world.own.position_m).norm();
  if (range >= cfg.end_return_far_ratio * cfg.d_pass_m(world, other)) return true;
  // Within d_cpa_max already (left behind close by): the way back must only
  // keep the range opening.
  return way_back_clear(world, other, cfg, std::min(cfg.d_cpa_max_m(world, other), range), false);
}

bool no_new_risk_back(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double pass_m) {
  const double range = (other.position_m - world.own.position_m).norm();
  if (range >= cfg.end_return_far_ratio * cfg.d_pass_m(world, other)) return true;
  return way_back_clear(world, other, cfg, std::min(pass_m, range), false, true);
}

bool left_behind_end(const WorldView& world, const ShipSnapshot& other, const Situation& s, const SituationConfig& cfg) {
  if (!(left_behind(world, other, cfg.d_ofs_m(world.own, other)) && no_new_risk_back(world, other, cfg))) return false;
  // A stand-on ship (17(c)) that left her behind on its port quarter: the
  // way back to the target must not close on her again while she is within
  // the far range, as past_and_clear asks of its own action (the closest
  // approach is the one already made). deep_sea-m3-01: own ahead of t1 by
  // more than d_ofs, 2578 m off, turned 6.9 deg to port for its goal, and
  // she came on to 2529 m.
  const bool stand_on = s.role == Role::stand_on || s.rule == "rule17";
  const double range = (other.position_m - world.own.position_m).norm();
  return !stand_on || range >= cfg.end_return_far_ratio * cfg.d_pass_m(world, other) ||
         way_back_clear(world, other, cfg, range, false);
}

bool common_end(const WorldView& world, const ShipSnapshot& other, const Situation& s, const SituationConfig& cfg) {
  return left_behind_end(world, other, s, cfg) || past_and_clear(world, other, s, cfg);
}

double intended_course(const WorldView& world) {
  const std::optional<Vec2> tgt = next_target(world);
  if (!tgt) return world.own.heading_rad;
  const Vec2 d = *tgt - world.own.position_m;
  // Within a ship length of its target the bearing means nothing.
  if (d.norm() < std::max(world.own.length_m, 1.0)) return world.own.heading_rad;
  return std::atan2(d.y(), d.x());
}

Situation make_situation(const char* tag, const WorldView& world, const ShipSnapshot& other, Role role,
                         const Encounter& e, const SituationConfig& cfg) {
  Situation s;
  s.rule = tag;
  s.other_ship = other.name;
  s.role = role;
  s.start_t_s = world.t_s;
  s.t_cpa_s = e.cpa.t_cpa_s;
  s.d_cpa_m = e.cpa.d_cpa_m;
  s.min_range_m = e.distance_m;
  const double course = intended_course(world);
  const Vec2 a = world.own.position_m + port_vector(course) * cfg.d_side_m(world.own, other);
  s.side_anchor_m = a;
  s.start_course_rad = course;
  return s;
}

Vec2 side_anchor(const Situation& s, const ShipSnapshot& own, const ShipSnapshot& other,
                 const SituationConfig& cfg) {
  if (s.side_anchor_m && s.side_anchor_m->allFinite()) return *s.side_anchor_m;
  return own.position_m + port_vector(own.heading_rad) * cfg.d_side_m(own, other);
}

double start_heading(const Situation& s, const ShipSnapshot& own) {
  return s.start_course_rad && std::isfinite(*s.start_course_rad) ? *s.start_course_rad : own.heading_rad;
}

Role role_against(bool own_gives_way, const ShipSnapshot& other, const SituationConfig& cfg) {
  if (own_gives_way) return Role::give_way;
  return std::abs(other.speed_mps) < cfg.v_stopped_mps ? Role::give_way : Role::stand_on;
}

PotentialSource give_way_line(const char* tag, const WorldView& world, const ShipSnapshot& other,
                              const SituationConfig& cfg) {
  PotentialSource s;
  s.kind = SourceKind::movable_line;
  s.origin = tag;
  s.other_ship = other.name;
  s.strength_m = cfg.give_way_range_m(world, other);
  const Vec2 half = heading_vector(other.heading_rad) * (0.5 * cfg.give_way_line_factor * other.length_m);
  s.points_m = {other.position_m - half, other.position_m + half};
  s.speed_mps = other.speed_mps;
  s.accel_mps2 = 0.0;
  s.heading_rad = other.heading_rad;
  s.turn_rate_radps = other.turn_rate_radps;
  return s;
}

PotentialSource side_line(const char* tag, const WorldView& world, const ShipSnapshot& other,
                          const Vec2& from_m, const Vec2& anchor_m, const SituationConfig& cfg) {
  PotentialSource s;
  s.kind = SourceKind::line;
  s.origin = tag;
  s.other_ship = other.name;
  s.strength_m = std::min(cfg.d_side_m(world.own, other), cfg.sea_room_m(world, other));
  s.points_m = {from_m, anchor_m};
  return s;
}

PotentialSource stand_on_line(const char* tag, const ShipSnapshot& own, const ShipSnapshot& other,
                              double course_rad, const SituationConfig& cfg, const std::optional<Vec2>& stop_goal_m) {
  PotentialSource s;
  s.kind = SourceKind::directed_line;
  s.origin = tag;
  s.other_ship = other.name;
  s.strength_m = -cfg.stand_on_strength_sizes * cfg.sizes_m(own, other);
  double len = std::max(std::abs(own.speed_mps) * cfg.stand_on_line_s, cfg.stand_on_line_min_lengths * own.length_m);
  // Keeping course does not mean sailing past a goal where own stops.
  // At (or past) that goal there is no course to keep: no line (points
  // coincide, the framework drops it).
  if (stop_goal_m) len = std::min(len, std::max(0.0, (*stop_goal_m - own.position_m).dot(heading_vector(course_rad))));
  s.points_m = {own.position_m, own.position_m + heading_vector(course_rad) * len};
  return s;
}

void add_give_way(const char* tag, const WorldView& world, const ShipSnapshot& other, const Situation& s,
                  const SituationConfig& cfg, BehaviorData& data) {
  data.add(give_way_line(tag, world, other, cfg));
  // Without a prescribed side a lone line over the other ship can sit
  // straight across own's track: its force then only brakes (thesis case C,
  // ch. 5.1.16). Seamanship resolves the doubt by altering to starboard and
  // leaving the other to port, as rules 14 and 15 do; a line from the other
  // ship to own's port side says exactly that. Only for ships forward of the
  // beam: one abaft the beam is not in the way ahead.
  if (cfg.starboard_bias && std::abs(relative_bearing_rad(world.own, other)) < 0.5 * kPi)
    data.add(side_line(tag, world, other, other.position_m, side_anchor(s, world.own, other, cfg), cfg));
}

void add_stand_on(const char* tag, const WorldView& world, const ShipSnapshot& other, const Situation& s,
                  const SituationConfig& cfg, BehaviorData& data) {
  if (cfg.stand_on_strength_sizes <= 0.0) return;
  std::optional<Vec2> stop_goal;
  if (world.stop_at_goal && world.goal_m) stop_goal = world.goal_m;
  PotentialSource line = stand_on_line(tag, world.own, other, start_heading(s, world.own), cfg, stop_goal);
  if ((line.points_m[1] - line.points_m[0]).norm() > tol::kPoint_m) data.add(std::move(line));
}

}  // namespace helmsman
