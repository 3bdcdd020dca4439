#include "autonomy_process/local_planner/rules/rule17_stand_on.h"

#include "autonomy_process/local_planner/planning_tolerances.h"
#include "autonomy_process/local_planner/rules/rule15_crossing.h"
#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/rules/rule17_not_acting_time.h"
#include "common/geometry_tolerances.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace helmsman {

Rule17Config Rule17Config::from_params(const std::map<std::string, double>& p) {
  Rule17Config c = read_params<Rule17Config>(p);
  c.phi_head_on_rad = read_params<Rule15Config>(p).phi_threshold_rad;  // declared by Rule15Config
  c.abaft_beam_rad = read_params<Rule13Config>(p).abaft_beam_rad;  // declared by Rule13Config
  return c;
}

double rule17_d_cpa_limit_m(const ShipSnapshot& own, const ShipSnapshot& other, const Rule17Config& cfg) {
  return ship_size_m(own) + ship_size_m(other) + cfg.d_safety_sizes * cfg.situation.sizes_m(own, other);
}

std::optional<Situation> Rule17StandOn::start(const WorldView& world, const ShipSnapshot& other) const {
  const Encounter e = assess_encounter(world, other, cfg_.situation);
  if (!(e.distance_m < e.d_max_m && e.approaching)) return std::nullopt;
  // In a narrow channel the hulls pass closer than eq. 4.17 in the normal
  // course of things (each in her starboard half): no last moment then.
  const double limit = std::min(rule17_d_cpa_limit_m(world.own, other, cfg_), cfg_.situation.sea_room_m(world, other));
  if (!(e.cpa.d_cpa_m < limit)) return std::nullopt;
  // eq. 4.18-4.19 in time form (see header): within k radians of full-rudder
  // turning the ships meet.
  const double omega = std::max(own_class_or_default(world).omega_max_radps, tol::kRateFloor_radps);
  if (e.cpa.t_cpa_s > cfg_.turn_time_factor / omega) return std::nullopt;
  Situation s = make_situation(tag(), world, other, Role::give_way, e, cfg_.situation);
  set_rule_state(s, Rule17State{Rule17State::Start::last_moment});
  return s;
}

double Rule17StandOn::not_acting_wait_s(const WorldView& world) const {
  const double omega = own_class_or_default(world).omega_max_radps;
  if (!(omega > tol::kRateFloor_radps)) return std::numeric_limits<double>::infinity();
  return cfg_.not_acting_turns * cfg_.situation.act_alteration_rad / omega;
}

double Rule17StandOn::not_acting_tcpa_s(const WorldView& world, const ShipSnapshot& other) const {
  const SituationConfig& sc = cfg_.situation;
  const VesselClass& cls = own_class_or_default(world);
  // Her time for a readily apparent alteration that opens d_cpa_max, once
  // (act_time_s is act_time_factor times it); a slowed ship counts at
  // reaim_speed_ratio v_max as act_time_s does.
  const double v = std::max(std::abs(world.own.speed_mps), sc.reaim_speed_ratio * cls.v_max_mps);
  return rule17_not_acting_tcpa_s(cfg_.not_acting_time_factor, sc.act_alteration_rad, cls.omega_max_radps, v,
                                  sc.d_cpa_max_m(world, other));
}

std::optional<Situation> Rule17StandOn::start_not_acting(const WorldView& world, const ShipSnapshot& other,
                                                         const Situation& stand_on, double other_heading0_rad,
                                                         double other_speed0_mps, std::string* why) const {
  if (stand_on.role != Role::stand_on || !(cfg_.not_acting_time_factor > 0.0)) return std::nullopt;
  const double age = world.t_s - stand_on.start_t_s;
  if (!(age >= not_acting_wait_s(world))) return std::nullopt;
  const Encounter e = assess_encounter(world, other, cfg_.situation);
  if (!(e.distance_m < e.d_max_m && e.approaching && e.cpa.d_cpa_m < e.d_cpa_max_m)) return std::nullopt;
  const double t_limit = not_acting_tcpa_s(world, other);
  if (!(e.cpa.t_cpa_s < t_limit)) return std::nullopt;
  // 17(a)(ii) is the window before 17(b): at the last moment (or after a
  // 17(b) action, as the range opens) it has nothing to add.
  const double omega = std::max(own_class_or_default(world).omega_max_radps, tol::kRateFloor_radps);
  if (!(e.cpa.t_cpa_s > cfg_.turn_time_factor / omega)) return std::nullopt;
  // Has she acted? A course or speed change since the situation began.
  const double dpsi = std::isfinite(other_heading0_rad) ? std::abs(normalize_angle(other.heading_rad - other_heading0_rad)) : 0.0;
  const double dv = std::isfinite(other_speed0_mps) ? std::abs(other.speed_mps - other_speed0_mps) : 0.0;
  if (dpsi >= cfg_.not_acting_course_rad || dv > cfg_.not_acting_speed_frac * std::abs(other_speed0_mps))
    return std::nullopt;
  Situation s = make_situation(tag(), world, other, Role::give_way, e, cfg_.situation);
  set_rule_state(s, Rule17State{Rule17State::Start::not_acting});
  if (why) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "17(a)(ii): %s has not acted in %.0f s (course %+.0f deg, speed %+.1f m/s), d_cpa %.0f m < %.0f m, "
                  "t_cpa %.0f s < %.0f s",
                  other.name.c_str(), age, dpsi * 180.0 / kPi, other.speed_mps - other_speed0_mps, e.cpa.d_cpa_m,
                  e.d_cpa_max_m, e.cpa.t_cpa_s, t_limit);
    *why = buf;
  }
  return s;
}

bool Rule17StandOn::by_manoeuvre(const Situation& s) const {
  const Rule17State* st = rule_state<Rule17State>(s);
  return cfg_.manoeuvre && st && st->start == Rule17State::Start::not_acting;
}

const char* Rule17StandOn::clause(const Situation& s) const {
  const Rule17State* st = rule_state<Rule17State>(s);
  return st && st->start == Rule17State::Start::not_acting ? "rule 17(a)(ii)" : "rule 17(b)";
}

bool Rule17StandOn::closes_on_passage(const WorldView& world, const ShipSnapshot& other) {
  // Own at its present speed on the course to its next target (where it
  // steers once the action ends): does the range close again?
  const ShipSnapshot& own = world.own;
  const std::optional<Vec2> tgt = next_target(world);
  if (!tgt) return false;
  const Vec2 d = *tgt - own.position_m;
  if (d.norm() < tol::kPoint_m) return false;
  const Vec2 v_own = d.normalized() * std::abs(own.speed_mps);
  return range_rate_mps(own.position_m, v_own, other.position_m, other.velocity_mps()) < -tol::kSpeed_mps;
}

bool Rule17StandOn::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  // "Left behind" (fig. 4.24: own ahead of the other by d_ofs) ends the
  // danger only once the range opens. A faster ship closing from astern or
  // the quarter is "behind" own all the way to the CPA: that test ended the
  // 17(a)(ii) action the cycle it began, and let 17(b) start only with her
  // within d_ofs of own's stern, where own's turn left 1-1.6 lengths.
  const bool approaching = is_approaching(world.own, other);
  const bool clear = past_and_clear(world, other, s, cfg_.situation) ||
                     (!approaching && left_behind(world, other, cfg_.situation.d_ofs_m(world.own, other)) &&
                      !(by_manoeuvre(s) && closes_on_passage(world, other)));
  // One manoeuvre: it lasts until past and clear; ended when the range
  // first opened, own steered back at once and the action began again.
  if (by_manoeuvre(s)) return clear;
  return !approaching || clear;
}

namespace {

PotentialSource line(const char* tag, const ShipSnapshot& other, double strength, const Vec2& a,
                     const Vec2& b) {
  PotentialSource s;
  s.kind = SourceKind::line;
  s.origin = tag;
  s.other_ship = other.name;
  s.strength_m = strength;
  s.points_m = {a, b};
  return s;
}

// True when the repulsive segment [a, b] pushes own (at its position) to
// port: the direction from the segment's closest point to own has a port
// component. A segment through own's position pushes nowhere in particular.
bool pushes_to_port(const ShipSnapshot& own, const Vec2& a, const Vec2& b) {
  const Vec2 q = closest_point_on_segment(own.position_m, a, b);
  const Vec2 f = own.position_m - q;
  if (f.norm() < tol::kLength_m) return false;
  return f.normalized().dot(port_vector(own.heading_rad)) > tol::kUnitComponent;
}

}  // namespace

void Rule17StandOn::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                            BehaviorData& data) const {
  const ShipSnapshot& own = world.own;
  const SituationConfig& sc = cfg_.situation;
  const double c = std::max(sc.give_way_range_m(world, other),
                            cfg_.range_distance_ratio * (other.position_m - own.position_m).norm());
  const Vec2 anchor = side_anchor(s, own, other, sc);
  const Vec2 h0 = heading_vector(start_heading(s, own));
  const Cpa cpa = compute_cpa(own, other);
  const double t_cpa = std::max(cpa.t_cpa_s, 0.0);
  const Vec2 h_own = heading_vector(own.heading_rad);
  const Vec2 h_other = heading_vector(other.heading_rad);
  // The other's track as far as its CPA position plus one of its lengths
  // (at least the give-way line length, so a slow ship still has one).
  const double track_len = std::max(std::abs(other.speed_mps) * t_cpa + other.length_m,
                                    sc.give_way_line_factor * other.length_m);

  std::vector<PotentialSource> out;
  int kase = 0;
  if (power_driven_pair(own.type, other.type) &&
      crossing_geometry(own, other, cfg_.phi_head_on_rad, cfg_.abaft_beam_rad).crossing) {
    if (h_own.dot(h_other) >= 0.0) {
      kase = 1;  // same general direction: keep off the other's track
      out.push_back(line(tag(), other, c, other.position_m, other.position_m + h_other * track_len));
    } else {
      kase = 2;  // opposite: a wall across the other's bow, moving with it;
      // its force points along the other's heading (away from own's bow and
      // to the side the other is heading for).
      const Vec2 half = port_vector(other.heading_rad) * (0.5 * sc.give_way_line_factor * other.length_m);
      PotentialSource w = line(tag(), other, c, other.position_m - half, other.position_m + half);
      w.kind = SourceKind::movable_line;
      w.speed_mps = other.speed_mps;
      w.heading_rad = other.heading_rad;
      w.turn_rate_radps = other.turn_rate_radps;
      out.push_back(w);
    }
  } else {
    const double b = relative_bearing_rad(own, other);
    const double dphi = normalize_angle(other.heading_rad - own.heading_rad);
    // Moving to the side it is on, by more than the same-course tolerance
    // (a reciprocal course has no side).
    const double side = std::sin(cfg_.phi_same_course_rad);
    const bool moves_away = (b > 0.0 && std::sin(dphi) > side) || (b < 0.0 && std::sin(dphi) < -side);
    const std::optional<Vec2> x_aux = line_intersection(anchor, h0, other.position_m, h_other);
    if (moves_away) {
      kase = 3;
      out.push_back(give_way_line(tag(), world, other, sc));
    } else if (std::abs(dphi) < cfg_.phi_same_course_rad) {
      kase = 4;
      out.push_back(line(tag(), other, c, other.position_m, other.position_m + h_other * track_len));
    } else if (x_aux && (*x_aux - own.position_m).dot(h0) > 0.0) {
      kase = 5;
      out.push_back(side_line(tag(), world, other, *x_aux, anchor, sc));
      out.push_back(line(tag(), other, c, *x_aux, other.position_m));
    } else {
      kase = 6;
      out.push_back(side_line(tag(), world, other, other.position_m, anchor, sc));
    }
  }

  // 17(c): never to port for a vessel on own's port side.
  if (relative_bearing_rad(own, other) > 0.0) {
    bool bad = false;
    for (const PotentialSource& p : out)
      if (p.points_m.size() >= 2 && pushes_to_port(own, p.points_m[0], p.points_m[1])) bad = true;
    if (bad) {
      // From the side anchor along the start heading, past the CPA point.
      const double len = std::max((cpa.own_at_cpa_m - anchor).dot(h0), 0.0) + 2.0 * own.length_m;
      out = {line(tag(), other, c, anchor, anchor + h0 * len)};
    }
  }
  mutable_rule_state<Rule17State>(s).alg7_case = kase;
  for (PotentialSource& p : out) data.add(std::move(p));
}

}  // namespace helmsman
