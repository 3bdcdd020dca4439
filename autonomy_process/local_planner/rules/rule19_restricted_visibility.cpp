#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"

#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace helmsman {

Rule19Config Rule19Config::from_params(const std::map<std::string, double>& p) {
  Rule19Config c = read_params<Rule19Config>(p);
  c.overtaking_abaft_beam_rad = read_params<Rule13Config>(p).abaft_beam_rad;  // declared by Rule13Config
  return c;
}

bool Rule19Config::restricted(double sight_ratio) const {
  return std::clamp(sight_ratio, 0.0, 1.0) < restricted_sight_ratio;
}

double Rule19Config::visibility_m(double sight_ratio) const {
  return std::clamp(sight_ratio, 0.0, 1.0) * clear_visibility_m;
}

double Rule19Config::close_quarters_m(const WorldView& world, const ShipSnapshot& other) const {
  return std::min(close_quarters_open_water_m(world.own, other), situation.sea_room_m(world, other));
}

bool in_sight(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool was_in_sight) {
  const double r = world.environment.sight_ratio;
  if (cfg.restricted(r)) return false;
  const double limit = cfg.visibility_m(r) * (was_in_sight ? 1.0 + cfg.sight_hysteresis_ratio : 1.0);
  return (other.position_m - world.own.position_m).norm() <= limit;
}

bool past_close_quarters(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  return past_and_clear(world, other, cfg.situation, cfg.close_quarters_m(world, other));
}

double no_close_quarters_limit_m(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                 double achieved_m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double d_cq = cfg.close_quarters_m(world, other);
  const double range = (other.position_m - world.own.position_m).norm();
  if (!(range >= d_cq)) return nan;
  // On present courses: no situation would start with her now (start():
  // CPA below d_cq within the time own needs to act for it).
  if (Rule19RestrictedVisibility(cfg).start(world, other)) return nan;
  // The way back keeps d_cq, and near her the closest approach already
  // made (it stays behind own), fading to d_cq alone as the range opens to
  // end_return_far_ratio x d_cq (as past_and_clear weighs it for a
  // stand-on ship's turn back towards a ship on its port side).
  const SituationConfig& sc = cfg.situation;
  double need_m = d_cq;
  const double far_m = sc.end_return_far_ratio * d_cq;
  if (std::isfinite(achieved_m) && range < far_m) {
    const double f = far_m > achieved_m ? std::clamp((range - achieved_m) / (far_m - achieved_m), 0.0, 1.0) : 1.0;
    need_m = std::max(need_m, (1.0 - f) * (1.0 + sc.end_return_margin) * achieved_m + f * d_cq);
  }
  return way_back_keeps(world, other, sc, need_m) ? need_m : nan;
}

bool no_close_quarters_developing(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                  double achieved_m) {
  return std::isfinite(no_close_quarters_limit_m(world, other, cfg, achieved_m));
}

bool held_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double achieved_m,
                Rule19State& st) {
  // Held while the way back keeps the limit of its start (and d_cq now):
  // as own turns back its present course's CPA moves from the one it held
  // to the way back's, and a situation may seem to start half-way round.
  if (std::isfinite(st.clear_limit_m) &&
      !((other.position_m - world.own.position_m).norm() >= cfg.close_quarters_m(world, other) &&
        way_back_keeps(world, other, cfg.situation, std::max(st.clear_limit_m, cfg.close_quarters_m(world, other)))))
    st.clear_limit_m = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(st.clear_limit_m)) st.clear_limit_m = no_close_quarters_limit_m(world, other, cfg, achieved_m);
  return std::isfinite(st.clear_limit_m);
}

Rule19Turns rule19_forbidden_turns(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  return rule19_forbidden_turns(world, other, cfg, past_close_quarters(world, other, cfg),
                                is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad));
}

bool overtaking_over(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  // Past her: she has left (i)'s forward sector (the abeam sector counts
  // as forward, see the header).
  return std::abs(relative_bearing_rad(world.own, other)) > 0.5 * kPi + cfg.abeam_sector_rad;
}

bool held_overtaking(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                     Rule19State& st) {
  if (!st.overtaking) st.overtaking = is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad);
  if (*st.overtaking && overtaking_over(world, other, cfg)) st.overtaking = false;
  return *st.overtaking;
}

bool port_turn_crosses_her_bow(const WorldView& world, const ShipSnapshot& other, double passage_course_rad,
                               const Rule19Config& cfg) {
  const Vec2 along = heading_vector(passage_course_rad);
  const bool starboard_side = cross(along, other.position_m - world.own.position_m) < 0.0;
  return starboard_side && normalize_angle(other.heading_rad - passage_course_rad) > cfg.overtaken_crossing_rad;
}

Rule19Turns rule19_forbidden_turns(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                   bool past, bool overtaking) {
  const double b = relative_bearing_rad(world.own, other);  // > 0 port
  const double beam = 0.5 * kPi;
  // The abeam sector belongs to both sides of the beam (see the header).
  const bool forward = std::abs(b) < beam + cfg.abeam_sector_rad;
  const bool abeam_or_abaft = std::abs(b) > beam - cfg.abeam_sector_rad;
  Rule19Turns t;
  // (i): no port alteration for a vessel forward of the beam, other than
  // for a vessel being overtaken (by own).
  if (forward && !overtaking) t.no_port = true;
  // (ii): no alteration towards a vessel abeam or abaft the beam while she
  // closes, or while the turn would lead into close quarters. Once she is
  // past (the range opening, at least d_cq) and own's course back to its
  // next target, reached at its turn rate, keeps d_cq from her as well
  // (past_and_clear with d_cq), that turn heads into no close quarters:
  // forbidding it would hold own on its avoiding course (and slowed) until
  // the range had opened to the situation's end, long after the danger
  // was over.
  if (abeam_or_abaft && !past) (b > 0.0 ? t.no_port : t.no_starboard) = true;
  return t;
}

bool draw_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  return draw_clear(world, other, cfg, past_close_quarters(world, other, cfg));
}

bool draw_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool past) {
  if (past || is_approaching(world.own, other)) return false;
  const double b = std::abs(relative_bearing_rad(world.own, other));
  if (!(b > 0.5 * kPi - cfg.abeam_sector_rad)) return false;  // not abeam or abaft: 19(d)(ii) does not bind
  // Running on brings own nearer its next target only while that lies
  // forward of own's beam. Once own is abreast of it, speed kept only takes
  // own away from it: with the target on or beyond her track ahead of her
  // (own overtook her), the way back never clears and own ran on at speed
  // to the edge of the area, unable to slow. There the speed is left to the
  // field (19(e) and rule 8(e) allow a speed change at any time).
  const std::optional<Vec2> target = next_target(world);
  if (target && !((*target - world.own.position_m).dot(heading_vector(world.own.heading_rad)) > 0.0)) return false;
  // Own draws ahead of her at v_own - v_along (her speed along own's
  // heading); slowed to steerage way she draws ahead of own at v_along -
  // v_steer. Speed is kept only when it opens the range along the track
  // faster than slowing would: against a ship as fast as own, slowing lets
  // her pass ahead and own go round her stern.
  const double v_own = world.own.speed_mps;
  const double v_along = other.speed_mps * std::cos(normalize_angle(other.heading_rad - world.own.heading_rad));
  return v_own - v_along > v_along - steerage_speed_mps(world, cfg);
}

Rule19Turns rule19_way_back_turns(const WorldView& world, const ShipSnapshot& other, bool overtaking) {
  // (ii) does not bind: the way back keeps close quarters. (i) still does
  // for a ship truly forward of the beam; the abeam sector that counts for
  // both limits is there so they do not swap sides, and (ii) is gone.
  Rule19Turns t;
  const double b = relative_bearing_rad(world.own, other);
  if (std::abs(b) < 0.5 * kPi && !overtaking) t.no_port = true;
  return t;
}

bool on_way_back(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double achieved_m,
                 bool past, Rule19State& st) {
  if (std::isfinite(st.way_back_limit_m) &&
      !way_back_keeps(world, other, cfg.situation, st.way_back_limit_m))
    st.way_back_limit_m = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(st.way_back_limit_m)) {
    const double d_cq = cfg.close_quarters_m(world, other);
    const double limit = std::isfinite(achieved_m) ? std::max(d_cq, achieved_m) : d_cq;
    if (past && way_back_keeps(world, other, cfg.situation, limit))
      st.way_back_limit_m = limit;
  }
  return std::isfinite(st.way_back_limit_m);
}

bool close_quarters_unavoidable(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  if (!is_approaching(world.own, other)) return false;
  const double d_cq = cfg.close_quarters_m(world, other);
  const Cpa c = compute_cpa(world.own, other);
  if (!(c.d_cpa_m < d_cq)) return false;
  const double range = (other.position_m - world.own.position_m).norm();
  if (range < d_cq) return true;
  // Outside d_cq the alteration of 19(d), made at speed, is the avoiding
  // action: slowing to steerage way first takes away the way that makes
  // the turn open the CPA (at 0.2 v_max a 60 deg turn moves own a fifth
  // as far off her track). Close quarters cannot be avoided before she is
  // within d_cq only when she arrives before own has even turned through
  // the largest alteration it would make at full rate.
  const VesselClass& cls = own_class_or_default(world);
  if (!(cls.omega_max_radps > tol::kRateFloor_radps)) return true;
  return c.t_cpa_s < cfg.avoid_alteration_rad / cls.omega_max_radps;
}

double steerage_speed_mps(const WorldView& world, const Rule19Config& cfg) {
  return cfg.steerage_speed_frac * own_class_or_default(world).v_max_mps;
}

namespace {

// [m] The closest own comes to her running straight from p_m for target_m at
// v_mps (she at q_m with velocity u_mps), until it reaches the target.
double straight_min_range_m(const Vec2& p_m, double v_mps, const Vec2& target_m, const Vec2& q_m,
                            const Vec2& u_mps) {
  const Vec2 to_target = target_m - p_m;
  const double dist = to_target.norm();
  if (!(dist > tol::kDistanceFloor_m) || !(v_mps > tol::kSpeedFloor_mps)) return (q_m - p_m).norm();
  const Vec2 vel = to_target / dist * v_mps;
  const Cpa c = compute_cpa(p_m, vel, q_m, u_mps);
  const double t = std::clamp(c.t_cpa_s, 0.0, dist / v_mps);
  return ((q_m + u_mps * t) - (p_m + vel * t)).norm();
}

// [s] From p_m heading psi_rad at v_mps: turn for the target at omega, run
// there at cruise v0_mps, and what regaining v0 from v costs (accelerating
// at a_mps2 loses (v0 - v)^2 / (2 a) of run).
double time_to_target_s(const Vec2& p_m, double psi_rad, double v_mps, const Vec2& target_m, double v0_mps,
                        double omega_radps, double a_mps2) {
  const Vec2 d = target_m - p_m;
  const double turn = std::abs(normalize_angle(std::atan2(d.y(), d.x()) - psi_rad)) / omega_radps;
  const double regain = v0_mps > v_mps ? (v0_mps - v_mps) * (v0_mps - v_mps) / (2.0 * a_mps2 * v0_mps) : 0.0;
  return turn + d.norm() / v0_mps + regain;
}

// The way back of a starboard leg may start (the prediction's test, the
// same for choose_first_manoeuvre() and the leg carried out by process()):
// own at p heading psi, running straight for the target at v, keeps `reach`
// from her (at q, velocity u), 19(d)(i) does not forbid it (no port turn
// back for a ship forward of the beam) and 19(d)(ii) does not (no turn back
// towards a ship abeam or abaft the beam while the range still closes).
bool leg_may_turn_back(const Vec2& p, double psi, double v, const Vec2& target_m, const Vec2& q, const Vec2& u,
                       const Rule19Config& cfg, double reach_m) {
  if (!(straight_min_range_m(p, v, target_m, q, u) >= reach_m)) return false;
  const double b = relative_bearing_rad(p, psi, q);  // > 0 port
  const Vec2 d = target_m - p;
  const bool back_to_port = normalize_angle(std::atan2(d.y(), d.x()) - psi) > 0.0;
  const bool forward = std::abs(b) < 0.5 * kPi + cfg.abeam_sector_rad;
  const bool abeam_or_abaft = std::abs(b) > 0.5 * kPi - cfg.abeam_sector_rad;
  const bool opening = range_rate_mps(p, heading_vector(psi) * v, q, u) > 0.0;
  if (forward && back_to_port) return false;                                    // 19(d)(i)
  if (abeam_or_abaft && !opening && (back_to_port == (b > 0.0))) return false;  // 19(d)(ii)
  return true;
}

}  // namespace

double Rule19Config::field_reach_m(const WorldView& world, const ShipSnapshot& other) const {
  return close_quarters_m(world, other) + 0.5 * situation.give_way_line_factor * other.length_m;
}

bool resume_keeps_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                        double cruise_mps) {
  const std::optional<Vec2> target = next_target(world);
  if (!target) return true;
  const double reach = cfg.field_reach_m(world, other);
  const Vec2& p = world.own.position_m;
  if (straight_min_range_m(p, cruise_mps, *target, other.position_m, other.velocity_mps()) >= reach) return true;
  // On the heading own holds (a turn back for the target may be one
  // 19(d)(i) forbids, and the field holds the heading it has), as far as
  // the target.
  const Vec2 ahead = p + heading_vector(world.own.heading_rad) * (*target - p).norm();
  return straight_min_range_m(p, cruise_mps, ahead, other.position_m, other.velocity_mps()) >= reach;
}

bool leg_may_end(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double leg_rad,
                 double cruise_mps, double achieved_m) {
  const std::optional<Vec2> target = next_target(world);
  if (!target) return true;
  // The leg was predicted with her alone: not while another ship not in
  // sight closes into close quarters too (the field weighs them all).
  for (const ShipSnapshot& o : world.others)
    if (o.name != other.name && Rule19RestrictedVisibility(cfg).start(world, o)) return true;
  const Vec2& p = world.own.position_m;
  const Vec2 u = other.velocity_mps();
  const double reach = cfg.field_reach_m(world, other);
  if (leg_may_turn_back(p, world.own.heading_rad, cruise_mps, *target, other.position_m, u, cfg,
                        std::isfinite(achieved_m) ? std::max(reach, achieved_m) : reach))
    return true;
  const Cpa c = compute_cpa(p, heading_vector(leg_rad) * cruise_mps, other.position_m, u);
  return c.t_cpa_s > 0.0 && c.d_cpa_m < cfg.close_quarters_m(world, other);
}

Rule19FirstManoeuvre choose_first_manoeuvre(const WorldView& world, const ShipSnapshot& other,
                                            const Rule19Config& cfg, bool overtaking) {
  const double inf = std::numeric_limits<double>::infinity();
  Rule19FirstManoeuvre m;
  m.arrival_speed_s = m.back_speed_s = inf;
  m.arrival_turn_s = m.back_turn_s = inf;
  const std::optional<Vec2> target = next_target(world);
  const VesselClass& cls = own_class_or_default(world);
  const double v0 = world.own.speed_mps;
  const double v_steer = steerage_speed_mps(world, cfg);
  const double omega = cls.omega_max_radps;
  const double a_acc = cls.a_max_mps2;
  const double a_dec = -cls.a_min_mps2;
  const double b0 = relative_bearing_rad(world.own, other);
  // With a target, a speed above steerage way and a turn rate. Also for a
  // ship own overtakes: 19(d)(i) then allows a port turn too, but an
  // overtaking ship keeps out of the way of the one overtaken (rule 13) by
  // any means, and letting a slower ship cross ahead by slowing is one of
  // them (19(e)); the starboard legs weighed against it are allowed as well.
  if (!target || !(omega > tol::kRateFloor_radps) || !(a_acc > 0.0) || !(a_dec > 0.0) ||
      !(v0 > v_steer + tol::kSpeedFloor_mps) || cfg.first_speed_steps <= 0)
    return m;
  // Only for a ship whose track crosses ahead of own from the side she is
  // on. On the port side, crossing towards starboard: 19(d)(i) leaves own
  // no port turn for her while she is forward of the beam, its starboard
  // turn runs with her, and the way back to the target crosses her track
  // (the reduction lets her cross ahead instead). Abaft the starboard beam,
  // crossing towards port: 19(d)(ii) leaves no starboard turn, and the turn
  // away from her is to port. A ship abaft the beam comes up from the
  // quarter: the field's repulsion reaches her only at about d_cq, too late
  // for a ship that needs minutes to turn or stop, so she is answered from
  // the first cycle as well ("in ample time", 19(d)). Forward of the
  // starboard beam, crossing towards port: a ship crossing at a speed of
  // her own is passed round her stern by the field's starboard turn; one
  // own overtakes crosses slowly, and the field, with no port turn across
  // her bow (port_turn_crosses_her_bow()), settled behind her at about her
  // speed and wandered: she too is answered by a speed reduction or a
  // starboard leg round her stern.
  const Vec2 u = other.velocity_mps();
  const double psi0 = world.own.heading_rad;
  const double across = cross(heading_vector(psi0), u);  // > 0: she moves towards own's port side
  const bool forward0 = std::abs(b0) < 0.5 * kPi + cfg.abeam_sector_rad;
  const bool from_port = b0 > 0.0 && across < 0.0;
  const bool from_starboard = b0 < 0.0 && across > 0.0;
  const bool from_starboard_quarter = from_starboard && !forward0;
  const bool overtaken_from_starboard = from_starboard && forward0 &&
                                        is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad) &&
                                        port_turn_crosses_her_bow(world, other, intended_course(world), cfg);
  if (!from_port && !from_starboard_quarter && !overtaken_from_starboard) return m;
  // The legs turn to starboard, or to port (away from her) for a ship abaft
  // the starboard beam.
  const double away = from_starboard_quarter ? 1.0 : -1.0;
  const double d_cq = cfg.field_reach_m(world, other);
  const double dt = cfg.avoid_alteration_rad / omega / std::max(1, cfg.first_sim_steps);
  const double dist0 = (*target - world.own.position_m).norm();
  // The other ships not in sight, outside their own reach now, each
  // holding course and speed: a candidate that takes own into close
  // quarters with one of them is out as well (a speed reduction for her
  // left own at steerage way with two ships meeting it nearly head-on,
  // deep_sea-m3-06-rv: 845 m between the hulls, 926 m asked).
  struct Third {
    Vec2 q, u;
    double reach_m;
  };
  std::vector<Third> thirds;
  for (const ShipSnapshot& o : world.others) {
    if (o.name == other.name || helmsman::in_sight(world, o, cfg, false)) continue;
    const double reach = cfg.field_reach_m(world, o);
    if ((o.position_m - world.own.position_m).norm() >= reach)
      thirds.push_back({o.position_m, o.velocity_mps(), reach});
  }
  auto thirds_clear = [&](const Vec2& p, double t) {
    for (const Third& o : thirds)
      if ((o.q + o.u * t - p).norm() < o.reach_m) return false;
    return true;
  };
  // Horizon: twice the straight passage, at least a few turning times.
  const double t_max = std::max(2.0 * dist0 / v0, 4.0 * cfg.avoid_alteration_rad / omega);

  // Hold course, reduce to v_s, resume v0 once that keeps d_cq.
  for (int j = 0; j < cfg.first_speed_steps; ++j) {
    const double v_s = v_steer + (v0 - v_steer) * j / cfg.first_speed_steps;
    Vec2 p = world.own.position_m;
    Vec2 q = other.position_m;
    double v = v0;
    for (double t = 0.0; t < t_max; t += dt) {
      v = std::max(v_s, v - a_dec * dt);
      p += heading_vector(psi0) * (v * dt);
      q += u * dt;
      if ((q - p).norm() < d_cq || !thirds_clear(p, t + dt)) break;  // into close quarters: out
      if (straight_min_range_m(p, v0, *target, q, u) >= d_cq) {
        const double back = t + dt;
        const double arrival = back + time_to_target_s(p, psi0, v, *target, v0, omega, a_acc);
        if (back + arrival < m.back_speed_s + m.arrival_speed_s) {
          m.back_speed_s = back;
          m.arrival_speed_s = arrival;
          m.speed_mps = v_s;
        }
        break;
      }
    }
  }
  // Alter away from her at v0, turn back once 19(d)(i), (ii) allow it and
  // the straight way back keeps d_cq. For a ship own overtakes on the port
  // side crossing towards starboard, to port as well: 19(d)(i) excepts her,
  // and rule 13 lets the overtaking ship keep out of the way on either side;
  // a port leg passes astern of a slow ship crossing ahead towards
  // starboard, where the starboard legs run with her and slowing waits for
  // her to cross. (Not for one crossing from the starboard bow: a port turn
  // would cross her bow.)
  const int n_turn = std::max(1, cfg.first_turn_steps);
  const bool both_ways = overtaking && from_port;
  for (int j = -n_turn; j <= n_turn; ++j) {
    if (j == 0 || (j > 0 && !both_ways)) continue;
    const double dir = j < 0 ? away : -away;  // j < 0: away from her; j > 0: the other way
    const double psi_leg = psi0 + dir * cfg.avoid_alteration_rad * std::abs(j) / n_turn;
    Vec2 p = world.own.position_m;
    Vec2 q = other.position_m;
    double psi = psi0;
    double achieved = (q - p).norm();  // the closest approach so far
    for (double t = 0.0; t < t_max; t += dt) {
      psi = dir < 0.0 ? std::max(psi_leg, psi - omega * dt) : std::min(psi_leg, psi + omega * dt);
      p += heading_vector(psi) * (v0 * dt);
      q += u * dt;
      const double range = (q - p).norm();
      if (range < d_cq || !thirds_clear(p, t + dt)) break;
      achieved = std::min(achieved, range);
      if (!leg_may_turn_back(p, psi, v0, *target, q, u, cfg, std::max(d_cq, achieved))) continue;
      const double back = t + dt;
      const double arrival = back + time_to_target_s(p, psi, v0, *target, v0, omega, a_acc);
      if (back + arrival < m.back_turn_s + m.arrival_turn_s) {
        m.back_turn_s = back;
        m.arrival_turn_s = arrival;
        m.leg_rad = normalize_angle(psi_leg);
      }
      break;
    }
  }
  m.by_speed = m.back_speed_s + m.arrival_speed_s < m.back_turn_s + m.arrival_turn_s;
  m.cruise_mps = v0;
  return m;
}

bool Rule19RestrictedVisibility::in_sight(const WorldView& world, const ShipSnapshot& other,
                                          bool was_in_sight) const {
  return helmsman::in_sight(world, other, cfg_, was_in_sight);
}

std::optional<Situation> Rule19RestrictedVisibility::start(const WorldView& world, const ShipSnapshot& other) const {
  if (helmsman::in_sight(world, other, cfg_, false)) return std::nullopt;
  const SituationConfig& sc = cfg_.situation;
  Encounter e = assess_encounter(world, other, sc);
  // Close quarters, not the clear-weather CPA limit, decide (19(d)).
  e.d_cpa_max_m = cfg_.close_quarters_m(world, other);
  e.act_time_s = sc.act_time_s(world.own, e.d_cpa_max_m, own_class_or_default(world));
  if (!e.risk()) return std::nullopt;
  return make_situation(tag(), world, other, Role::give_way, e, sc);
}

bool Rule19RestrictedVisibility::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  // Past and clear of close quarters. Not "left behind" (fig. 4.24): a
  // vessel coming up from astern is left behind from the start, and the
  // situation ended before it began.
  const SituationConfig& sc = cfg_.situation;
  // Not while own keeps clear only by its speed reduction (the first
  // manoeuvre): slowed, the range opens, but back at speed it would close
  // into close quarters again; the danger is not over.
  const Rule19State* st = rule_state<Rule19State>(s);
  if (st && st->slow_mps > 0.0 && !resume_keeps_clear(world, other, cfg_, st->cruise_mps)) return false;
  // Nor while own is held on its first manoeuvre's leg: the way back from
  // it would bring own closer to her than it has been (leg_may_end), a
  // second closest approach after the turn back to port.
  if (st && std::isfinite(st->leg_rad) && world.t_s < st->leg_until_s &&
      !leg_may_end(world, other, cfg_, st->leg_rad, st->cruise_mps, s.min_range_m))
    return false;
  return past_and_clear(world, other, s, sc, sc.end_clear_ratio * cfg_.close_quarters_m(world, other));
}

void Rule19RestrictedVisibility::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                                         BehaviorData& data) const {
  // 19(d)(i), (ii); once own is on its way back, as that way allows.
  Rule19State& state = mutable_rule_state<Rule19State>(s);
  // (i)'s exemption for a ship being overtaken, not across her bow (against
  // the situation's start course: own's manoeuvre does not swing it).
  const double passage = s.start_course_rad.value_or(intended_course(world));
  const bool overtaking =
      held_overtaking(world, other, cfg_, state) && !port_turn_crosses_her_bow(world, other, passage, cfg_);
  // No close quarters developing with her (a ship beside own at a steady
  // range, never past by the range rate): 19(d)'s limits on the avoiding
  // action do not bind the way back (see the header).
  const bool clear = held_clear(world, other, cfg_, s.min_range_m, state);
  const bool past = clear || past_close_quarters(world, other, cfg_);
  const bool back = on_way_back(world, other, cfg_, s.min_range_m, past, state);

  // 19(d): keep out of close quarters: the give-way line over the other,
  // reaching d_cq; on the way back, the d_cq that way keeps (d_cq's time
  // term grows as own's speed comes back: the line would push own off the
  // way back, a second turn away).
  PotentialSource line = give_way_line(tag(), world, other, cfg_.situation);
  line.strength_m = cfg_.close_quarters_m(world, other);
  if (back) line.strength_m = std::min(line.strength_m, state.way_back_limit_m);
  // No close quarters developing (held_clear): no avoiding action is asked,
  // and the line would push own off the way back that keeps d_cq (a second
  // turn away, snaking).
  if (!clear) data.add(std::move(line));

  const Rule19Turns t = clear  ? Rule19Turns{}
                        : back ? rule19_way_back_turns(world, other, overtaking)
                               : rule19_forbidden_turns(world, other, cfg_, past, overtaking);
  if (t.no_port || t.no_starboard) data.forbid_turns({tag(), other.name, t.no_port, t.no_starboard});
  // Past her closest approach with the turn back towards her forbidden:
  // keep cruise speed to draw clear (see the header).
  if (!back && draw_clear(world, other, cfg_, past)) data.limit_speed(own_class_or_default(world).v_max_mps,
                                                       std::numeric_limits<double>::infinity());

  // The first manoeuvre: a speed reduction when it gets own back on passage
  // sooner than a turn (choose_first_manoeuvre), held until resuming speed
  // keeps d_cq.
  if (!state.chosen) {
    state.chosen = true;
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(world, other, cfg_, overtaking);
    if (m.by_speed) {
      state.slow_mps = m.speed_mps;
      state.cruise_mps = m.cruise_mps;
    } else if (std::isfinite(m.leg_rad)) {
      state.leg_rad = m.leg_rad;
      state.cruise_mps = m.cruise_mps;
      // At the latest a turning time (through the largest alteration)
      // after the prediction turned back: the leg is not held for ever
      // should she not do what the prediction assumed.
      state.leg_until_s = world.t_s + m.back_turn_s +
                          cfg_.avoid_alteration_rad / std::max(own_class_or_default(world).omega_max_radps,
                                                               tol::kRateFloor_radps);
    }
  }
  // A turn that won: own is held on its leg (a course line, as a stand-on
  // ship on its course) until the prediction would turn back.
  if (std::isfinite(state.leg_rad)) {
    if (!(world.t_s < state.leg_until_s) ||
        leg_may_end(world, other, cfg_, state.leg_rad, state.cruise_mps, s.min_range_m)) {
      state.leg_rad = std::numeric_limits<double>::quiet_NaN();
    } else {
      // Not cut at a stopping goal (stand_on_line's stop_goal_m): the leg
      // runs off the course to the goal by design, and ends by the test
      // above, not by the goal.
      data.add(stand_on_line(tag(), world.own, other, state.leg_rad, cfg_.situation, std::nullopt));
    }
  }
  if (state.slow_mps > 0.0) {
    if (resume_keeps_clear(world, other, cfg_, state.cruise_mps))
      state.slow_mps = 0.0;
    else
      data.limit_speed(-std::numeric_limits<double>::infinity(), state.slow_mps);
  }

  // 19(e): steerage way once close quarters with a vessel forward of the
  // beam cannot be avoided, until the danger of collision is over: until
  // close quarters can be avoided again, i.e. resuming the speed own had
  // (on the course to its target, or on the heading it holds) keeps d_cq
  // from her (resume_keeps_clear, as for the first manoeuvre's speed
  // reduction). Held to the situation's end, own crawled on at steerage way
  // away from its passage for 100 s and more after she had crossed ahead,
  // with the range opening and nothing left to avoid.
  const bool forward = std::abs(relative_bearing_rad(world.own, other)) < 0.5 * kPi + cfg_.abeam_sector_rad;
  if (forward && close_quarters_unavoidable(world, other, cfg_)) {
    if (!state.steerage && !(state.cruise_mps > 0.0)) state.cruise_mps = world.own.speed_mps;
    state.steerage = true;
  } else if (state.steerage && resume_keeps_clear(world, other, cfg_, state.cruise_mps)) {
    state.steerage = false;
  }
  if (state.steerage)
    data.limit_speed(-std::numeric_limits<double>::infinity(), steerage_speed_mps(world, cfg_));
}

}  // namespace helmsman
