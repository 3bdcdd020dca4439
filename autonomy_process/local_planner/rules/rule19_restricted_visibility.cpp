#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"

#include "autonomy_process/local_planner/rules/rule06_safe_speed.h"
#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/planning_tolerances.h"
#include "common/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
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

namespace {

// Own's way back to its next target keeps limit_m [m] from her at the
// speed it turns back with (way_back_keeps) and as it speeds up again to
// its safe speed (way_back_keeps_speeding_up, Rule19Config::
// way_back_speed_mps()): slowed by 19(e) or the field, a way back
// predicted at the reduced speed passes ahead of her later and farther off
// than own will once it has its way again (coastal-b300-c030-k1.0-sailing-
// rv: at 2.2 m/s predicted clear of 641 m, own turned back 60 deg to port
// with her 45 deg on the port bow and, back at 3.84 m/s, closed on her to
// 634 m).
bool way_back_keeps_at_safe_speed(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                  double limit_m) {
  return way_back_keeps(world, other, cfg.situation, limit_m) &&
         way_back_keeps_speeding_up(world, other, cfg.situation, limit_m, cfg.way_back_speed_mps(world));
}

}  // namespace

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
  return way_back_keeps_at_safe_speed(world, other, cfg, need_m) ? need_m : nan;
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
        way_back_keeps_at_safe_speed(world, other, cfg, std::max(st.clear_limit_m, cfg.close_quarters_m(world, other)))))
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
  if (!st.overtaking) st.overtook = *(st.overtaking = is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad));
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
  // The abeam sector belongs to both sides of the beam (see the header), so
  // the limits do not swap sides while she is about abeam. Once she is past
  // (below), (ii) is lifted and there is nothing left to swap: (i) binds
  // only for a ship truly forward of the beam, as on the way back
  // (rule19_way_back_turns()). Held over the sector, a ship just abaft the
  // port beam at a steady range, past and clear of own's way back, kept
  // own off it: own's turn back swings her bearing forward into the sector
  // and (i) stopped the turn there, own crawling on at its turn-in speed
  // beside her (thesis-m2-03-rv: 99.7 deg, 1.2 km off, d_cq 400 m, the way
  // back keeping 421 m, for 80 s).
  const bool forward = std::abs(b) < beam + (past ? 0.0 : cfg.abeam_sector_rad);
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

bool past_closest_approach(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  if (!is_approaching(world.own, other)) return true;
  // Closing, but at a steady range: on present courses she never comes
  // within d_cq, and over the time own needs to act for close quarters
  // (start()'s horizon, SituationConfig::act_time_s with d_cq) she comes no
  // closer than the present range less the prediction's margin on d_cq
  // (situation.end_return_margin x d_cq, the margin the way-back tests allow
  // the turn model). She is at her closest approach now, and no
  // close-quarters situation is developing with her. Read on the sign of
  // the range rate alone, a ship beside own at a steady range flipped
  // between "closing" and "past" from cycle to cycle and neither the draw
  // clear nor the fall back was made: own ran on beside her at its turn-in
  // speed (thesis-m2-03-rv: 1206-1209 m abeam to port, -0.04 m/s, d_cq
  // 400 m, for 190 s; coastal-m3-06-rv: 3.2 km, 2000 s). A ship coming up
  // from the quarter at 1.2 m/s to a CPA of 745 m is not at it: a fall back
  // for her took own 90 deg away from its goal (thesis-m2-04-rv at 44.6 s).
  const ShipSnapshot& own = world.own;
  const double d_cq = cfg.close_quarters_m(world, other);
  const Cpa c = compute_cpa(own, other);
  if (!(c.d_cpa_m >= d_cq)) return false;
  const double horizon_s =
      std::clamp(cfg.situation.act_time_s(own, d_cq, own_class_or_default(world)), 0.0, std::max(c.t_cpa_s, 0.0));
  const Vec2 rel_m = other.position_m - own.position_m;
  const Vec2 rel_mps = other.velocity_mps() - own.velocity_mps();
  const double closing_m = rel_m.norm() - (rel_m + rel_mps * horizon_s).norm();
  return closing_m <= cfg.situation.end_return_margin * d_cq;
}

bool draw_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  return draw_clear(world, other, cfg, past_close_quarters(world, other, cfg));
}

bool draw_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool past) {
  if (past || !past_closest_approach(world, other, cfg)) return false;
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

bool let_her_draw_ahead(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool past) {
  if (past || !past_closest_approach(world, other, cfg)) return false;
  const double b = relative_bearing_rad(world.own, other);  // > 0 port
  if (!(std::abs(b) > 0.5 * kPi - cfg.abeam_sector_rad)) return false;  // forward of the beam: (ii) does not bind
  // At any range while she holds own off its way back (not past, not
  // held_clear: the caller's past): a ship beside own at a steady range
  // with no close quarters developing is held_clear() and frees the way
  // back (thesis-m2-11-rv, 1269 m off, d_cq 400 m), and choose_fall_back()
  // weighs holding course and speed with the rest, so a fall back is taken
  // only when it gets own back on passage sooner. Gated to the situation's
  // end distance (end_clear_ratio x d_cq), own ran on beside a slower ship
  // on its port quarter 2-3 d_cq off, the range opening at 1.2 m/s, for
  // 300 s before the straight way back cleared her bow (thesis-m3-04-rv:
  // 340 m short at the end).
  const std::optional<Vec2> target = next_target(world);
  if (!target) return false;
  // The turn back for the target is towards her: (ii) forbids it.
  const double to_target = normalize_angle(
      std::atan2((*target - world.own.position_m).y(), (*target - world.own.position_m).x()) - world.own.heading_rad);
  if ((to_target > 0.0) != (b > 0.0)) return false;
  // Slowing lets her draw ahead faster than running on draws own ahead
  // (draw_clear()'s comparison the other way), and she does draw ahead.
  const double v_own = world.own.speed_mps;
  const double v_steer = steerage_speed_mps(world, cfg);
  const double v_along = other.speed_mps * std::cos(normalize_angle(other.heading_rad - world.own.heading_rad));
  if (!(v_along > v_steer + tol::kSpeedFloor_mps)) return false;
  if (v_own - v_along > v_along - v_steer) return false;
  // Own's turn away has settled (the runaway holds a heading): at its
  // present rate own would turn less than the abeam sector in the time it
  // needs for the largest alteration. Mid-turn the heading it will hold is
  // not yet known.
  const double omega = own_class_or_default(world).omega_max_radps;
  if (omega > tol::kRateFloor_radps &&
      !(std::abs(world.own.turn_rate_radps) * cfg.avoid_alteration_rad / omega < cfg.abeam_sector_rad))
    return false;
  for (const ShipSnapshot& o : world.others)
    if (o.name != other.name && Rule19RestrictedVisibility(cfg).start(world, o)) return false;
  return true;
}

bool fall_back_over(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool lifted,
                    double fall_back_mps, double fall_back_rad) {
  if (lifted || !next_target(world)) return true;
  if (!(other.speed_mps > steerage_speed_mps(world, cfg) + tol::kSpeedFloor_mps)) return true;
  // She no longer draws ahead along her course of own at the fall back's
  // speed on the fall back's heading (she slowed, or own's speed is held
  // above hers on about her course): holding it would only keep own beside
  // her. Own's present heading only when the fall back keeps it: chosen
  // with own mid-swing, or before the turn away, the present heading lies
  // near hers and the test ended the fall back in the cycle it began
  // (thesis-m3-09-rv at 215 s: own on -96 deg at 5.3 m/s, she on -104 deg
  // at 3.85 m/s 985 m off; the fall back 90 deg to starboard at 4.5 m/s,
  // chosen afresh and ended each cycle, and own ran on beside her for 340 s).
  const double psi = std::isfinite(fall_back_rad) ? fall_back_rad : world.own.heading_rad;
  const double own_along_her = fall_back_mps * std::cos(normalize_angle(psi - other.heading_rad));
  if (!(other.speed_mps > own_along_her + tol::kSpeedFloor_mps)) return true;
  for (const ShipSnapshot& o : world.others)
    if (o.name != other.name && Rule19RestrictedVisibility(cfg).start(world, o)) return true;
  return false;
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
      !way_back_keeps_at_safe_speed(world, other, cfg, st.way_back_limit_m))
    st.way_back_limit_m = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(st.way_back_limit_m)) {
    const double d_cq = cfg.close_quarters_m(world, other);
    // The closest approach made, up to the situation's end distance (see
    // leg_way_back_limit_m()).
    const double limit =
        std::isfinite(achieved_m) ? std::max(d_cq, std::min(achieved_m, cfg.way_back_clear_m(world, other))) : d_cq;
    if (past && way_back_keeps_at_safe_speed(world, other, cfg, limit))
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

// Own, running straight from p_m for target_m at v_mps, crosses her track
// (she at q_m with velocity u_mps, the line through her along it, ahead of
// her and astern) before it reaches the target. Not a way back that runs
// beside her track, or away from it on the side own is already on.
bool crosses_her_track(const Vec2& p_m, const Vec2& target_m, const Vec2& q_m, const Vec2& u_mps) {
  const double her_speed = u_mps.norm();
  if (!(her_speed > tol::kSpeedFloor_mps)) return true;  // stopped: no track to keep beside
  const Vec2 f = u_mps / her_speed;
  // Own and the target on opposite sides of her track (or own on it).
  return cross(f, p_m - q_m) * cross(f, target_m - q_m) <= 0.0;
}

// [m] What the straight way back from a rule-19 leg keeps from her: the
// field's reach (d_cq beyond the line over her) and the closest approach
// already made (achieved_m; NaN: none): the turn back, to port towards a
// ship that passed on the port side and is now abaft the beam, must not
// lead into a second, closer approach (19(d)(ii): no alteration towards a
// vessel abeam or abaft the beam; the first approach stays the closest).
// Except for a ship own overtook at the situation's start (`overtaking`:
// Rule19State::overtook) when the way back does not cross her track: own,
// faster, comes up on a near-parallel course and passes her on the side it
// is already on, as any overtaking ship keeps out of her way (rule 13's
// practice; 19(d)(i) excepts a vessel being overtaken), and d_cq, close
// quarters (19(d)), is what that passage keeps. Held to the closest
// approach made, a 45 deg leg that passed her at 601 m ran on until the
// way back kept 601 m (thesis-b345-c030-k0.5-restricted-rv: back 151 s
// after the closest approach, 122 s allowed). A crossing ship is not
// excepted: letting the way back come closer than the first pass turned
// own back towards her on her quarter and made the second approach the
// closest (thesis-b015-c270-k0.5-power-rv: 572 m, then 496 m; b075-c300:
// 754 m, then 523 m astern of her).
// The closest approach made counts only up to clear_m, the situation's end
// distance (Rule19Config::way_back_clear_m: end_clear_ratio x d_cq): 19(d)
// asks a vessel to avoid close quarters, and a way back that passes her at
// the distance at which rule 19 holds her past and clear is no close-quarters
// situation developing, ahead of her or astern, whatever range own's first
// alteration happened to open. Held to a closest approach far beyond it,
// own ran on its leg long after she was past (thesis-b015-c300-k0.5-power-rv:
// 45 deg to starboard for 318 s, back 244 s after passing her at 638 m,
// d_cq 400 m; b075-c300-k1.5-restricted-rv: the 754 m "made" in the first
// 15 s, the range before own's 90 deg turn had taken effect, held own on
// the leg for 150 s).
double leg_way_back_limit_m(const Vec2& p_m, const Vec2& target_m, const Vec2& q_m, const Vec2& u_mps,
                            double reach_m, double achieved_m, double clear_m, bool overtaking) {
  if (!std::isfinite(achieved_m) || (overtaking && !crosses_her_track(p_m, target_m, q_m, u_mps))) return reach_m;
  return std::max(reach_m, std::min(achieved_m, clear_m));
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

bool fall_back_way_back_free(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  const std::optional<Vec2> target = next_target(world);
  if (!target) return true;
  if (is_approaching(world.own, other)) return false;
  // choose_fall_back()'s end of the fall back: she opens beyond the field's
  // reach, and the straight way back keeps that reach; at the speed own
  // will sail it (rule 6's, way_back_speed_mps()).
  const double reach = cfg.field_reach_m(world, other);
  if (!((other.position_m - world.own.position_m).norm() >= reach)) return false;
  return straight_min_range_m(world.own.position_m, cfg.way_back_speed_mps(world), *target, other.position_m,
                              other.velocity_mps()) >= reach;
}

Rule19FallBack choose_fall_back(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  Rule19FallBack best;
  const std::optional<Vec2> target = next_target(world);
  const VesselClass& cls = own_class_or_default(world);
  const double omega = cls.omega_max_radps;
  const double a_dec = -cls.a_min_mps2;
  const double a_acc = cls.a_max_mps2;
  const double v0 = world.own.speed_mps;
  const double v_steer = steerage_speed_mps(world, cfg);
  if (!target || !(omega > tol::kRateFloor_radps) || !(a_dec > 0.0) || !(a_acc > 0.0)) return best;
  const double reach = cfg.field_reach_m(world, other);
  // She is near already (the runaway begins about d_cq off): no candidate
  // may keep d_cq, and 19(e)'s close quarters cannot be avoided. The
  // candidates that keep the clear-weather CPA limit (d_cpa_max, no risk of
  // collision, rule 8(d)) are alike; below it the larger closest approach
  // wins.
  const double keep_m = std::min(reach, cfg.situation.d_cpa_max_m(world, other));
  // Away from the side of the next target, where she is (let_her_draw_ahead):
  // her bearing's sign flips about dead astern, the target's side does not.
  const Vec2 to_t = *target - world.own.position_m;
  const double away = normalize_angle(std::atan2(to_t.y(), to_t.x()) - world.own.heading_rad) > 0.0 ? -1.0 : 1.0;
  const double psi0 = world.own.heading_rad;
  const double dt = cfg.avoid_alteration_rad / omega / std::max(1, cfg.first_sim_steps);
  const double dist0 = (*target - world.own.position_m).norm();
  const double v_ref = std::max(v0, v_steer + tol::kSpeedFloor_mps);
  const double t_max = std::max(2.0 * dist0 / v_ref, 4.0 * cfg.avoid_alteration_rad / omega);
  const Vec2 u = other.velocity_mps();
  const int n_turn = std::max(1, cfg.first_turn_steps);
  const int n_speed = std::max(1, cfg.first_speed_steps);
  double best_cost = std::numeric_limits<double>::infinity();
  bool any = false;
  for (int j = 0; j <= n_turn; ++j) {
    const double psi_f = psi0 + away * cfg.avoid_alteration_rad * j / n_turn;
    // k = n_speed, on own's heading only: holding course and speed.
    for (int k = 0; k < n_speed || (j == 0 && k == n_speed); ++k) {
      const double v_s = v_steer + (v0 - v_steer) * k / n_speed;
      Vec2 p = world.own.position_m;
      Vec2 q = other.position_m;
      double psi = psi0;
      double v = v0;
      double achieved = (q - p).norm();
      double back = std::numeric_limits<double>::infinity();
      double arrival = back;
      for (double t = 0.0; t < t_max; t += dt) {
        psi = away < 0.0 ? std::max(psi_f, psi - omega * dt) : std::min(psi_f, psi + omega * dt);
        v = std::max(v_s, v - a_dec * dt);
        p += heading_vector(psi) * (v * dt);
        q += u * dt;
        const double range = (q - p).norm();
        achieved = std::min(achieved, range);
        const bool opening = range_rate_mps(p, heading_vector(psi) * v, q, u) > 0.0;
        if (opening && range >= reach && straight_min_range_m(p, v0, *target, q, u) >= std::max(reach, achieved)) {
          back = t + dt;
          arrival = back + time_to_target_s(p, psi, v, *target, v0, omega, a_acc);
          break;
        }
      }
      if (!std::isfinite(back)) continue;
      const double kept = std::min(achieved, keep_m);
      const double cost = back + arrival;
      if (!any || kept > best.min_range_m + tol::kDistanceFloor_m ||
          (kept > best.min_range_m - tol::kDistanceFloor_m && cost < best_cost)) {
        any = true;
        best.hold_on = k == n_speed;
        best.heading_rad = best.hold_on ? std::numeric_limits<double>::quiet_NaN() : normalize_angle(psi_f);
        best.speed_mps = v_s;
        best.min_range_m = kept;
        best.back_s = back;
        best.side = -away;
        best_cost = cost;
      }
    }
  }
  return best;
}

double Rule19Config::field_reach_m(const WorldView& world, const ShipSnapshot& other) const {
  return close_quarters_m(world, other) + 0.5 * situation.give_way_line_factor * other.length_m;
}

double Rule19Config::way_back_clear_m(const WorldView& world, const ShipSnapshot& other) const {
  return situation.end_clear_ratio * close_quarters_m(world, other);
}

double Rule19Config::way_back_speed_mps(const WorldView& world) const {
  const double v_max = own_class_or_default(world).v_max_mps;
  return std::min(v_max, visibility_speed_limit_mps(v_max, world.environment.sight_ratio));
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
                 double cruise_mps, double achieved_m, bool overtaking, bool overtaken_ahead) {
  const std::optional<Vec2> target = next_target(world);
  if (!target) return true;
  // The leg was predicted with her alone: not while another ship not in
  // sight closes into close quarters too (the field weighs them all).
  for (const ShipSnapshot& o : world.others)
    if (o.name != other.name && Rule19RestrictedVisibility(cfg).start(world, o)) return true;
  const Vec2& p = world.own.position_m;
  const Vec2 u = other.velocity_mps();
  const double reach = overtaken_ahead ? cfg.close_quarters_m(world, other) : cfg.field_reach_m(world, other);
  if (leg_may_turn_back(p, world.own.heading_rad, cruise_mps, *target, other.position_m, u, cfg,
                        leg_way_back_limit_m(p, *target, other.position_m, u, reach, achieved_m,
                                             cfg.way_back_clear_m(world, other), overtaking)))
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
  // Fine on the bow on about own's course (within overtaken_crossing_rad,
  // no crossing either way) and being overtaken: 19(d)(i) excepts her, and
  // the overtaking ship passes her on either side at the passing distance,
  // then crosses back ahead of her once that keeps it. The field alone
  // answered her at its edge, braking against the line over her, and came
  // up abreast of a goal on her track too late to cross ahead of her
  // (coastal-b000-c000-k0.5-power-rv: 2.3 m/s of 3.84 for 500 s, then
  // 19(d)(ii) held the turn back, 161 m short at the end).
  const bool overtaken_ahead =
      forward0 && !from_port && !from_starboard && is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad) &&
      std::abs(normalize_angle(other.heading_rad - psi0)) <= cfg.overtaken_crossing_rad;
  if (!from_port && !from_starboard_quarter && !overtaken_from_starboard && !overtaken_ahead) return m;
  // The legs turn to starboard, or to port (away from her) for a ship abaft
  // the starboard beam.
  const double away = from_starboard_quarter ? 1.0 : -1.0;
  const double d_cq = cfg.field_reach_m(world, other);
  // The legs' way back keeps the closest approach made on them in full
  // here, not only up to way_back_clear_m() as the leg carried out does
  // (leg_may_end()): the choice between a speed reduction and a leg stays
  // as measured in rounds four to seven (with the cap, three thesis
  // restricted-visibility cases that let a slow ship cross ahead by
  // slowing to 2 m/s chose a 90 deg leg instead, and three first-manoeuvre
  // unit tests, deep_sea-m3-06-rv's among them, chose otherwise). The leg
  // chosen then ends no later than predicted.
  const double clear_m = std::numeric_limits<double>::infinity();
  const double dt = cfg.avoid_alteration_rad / omega / std::max(1, cfg.first_sim_steps);
  // Into close quarters with her, for the stop: within d_cq of the
  // give-way line laid over her (give_way_line(), half give_way_line_factor
  // x her length either side of her centre along her heading), the
  // distance the 19(d) field measures its reach from. Stopped, own sees her
  // cross ahead and is closest with her abeam of her track, where her line
  // is no nearer than her centre (thesis-b030-c240-k1.0-nuc-rv: 407 m, d_cq
  // 400 m); d_cq from her centre plus the half line (field_reach_m, 460 m
  // there) is that distance off her bow or stern, and stays the test of
  // the candidates under way, as measured (with the line's distance a
  // starboard leg became clear in thesis-m3-04-rv, where none is taken).
  const Vec2 her_half_line =
      heading_vector(other.heading_rad) * (0.5 * cfg.situation.give_way_line_factor * other.length_m);
  const double d_cq_line = cfg.close_quarters_m(world, other);
  const double dist0 = (*target - world.own.position_m).norm();
  // The other ships not in sight, outside their own reach now, each
  // holding course and speed: a candidate that takes own into close
  // quarters with one of them is out as well (a speed reduction for her
  // left own at steerage way with two ships meeting it nearly head-on,
  // deep_sea-m3-06-rv: 845 m between the hulls, 926 m asked).
  struct Third {
    std::string name;
    Vec2 q, u;
    double reach_m;
    double floor_m;  // clear weather's risk limit (d_cpa_max): the fallback's yardstick
  };
  std::vector<Third> thirds;
  for (const ShipSnapshot& o : world.others) {
    if (o.name == other.name || helmsman::in_sight(world, o, cfg, false)) continue;
    const double reach = cfg.field_reach_m(world, o);
    if ((o.position_m - world.own.position_m).norm() >= reach)
      thirds.push_back({o.name, o.position_m, o.velocity_mps(), reach, cfg.situation.d_cpa_max_m(world, o)});
  }
  // The fallback's yardstick for her (see Rule19Fallback).
  const double floor_other = cfg.situation.d_cpa_max_m(world, other);
  // Horizon: twice the straight passage, at least a few turning times.
  const double t_max = std::max(2.0 * dist0 / v0, 4.0 * cfg.avoid_alteration_rad / omega);

  // Every candidate once: whether it keeps out of close quarters with every
  // ship weighed (`clear`: the choice below as before), and for the fallback
  // the closest it comes to each, as a fraction of that ship's d_cpa_max,
  // on its way out and its straight way back (`worst`, `worst_ship`).
  struct Candidate {
    bool by_speed = false;
    bool all_way_off = false;  // the speed reduction to a stop (19(e))
    bool from_line = false;    // close quarters measured from the line over her (all_way_off's test)
    double speed_mps = 0.0;
    double leg_rad = 0.0;
    bool clear = true;
    double back_s = std::numeric_limits<double>::infinity();
    double arrival_s = std::numeric_limits<double>::infinity();
    double worst = std::numeric_limits<double>::infinity();
    std::string worst_ship;
  };
  std::vector<Candidate> cands;
  auto note_range = [](Candidate& c, double range_m, double floor_m, const std::string& name) {
    const double r = range_m / std::max(floor_m, tol::kDistanceFloor_m);
    if (r < c.worst) {
      c.worst = r;
      c.worst_ship = name;
    }
  };
  auto note_step = [&](Candidate& c, const Vec2& p, const Vec2& q, double t) {
    const double range = (q - p).norm();
    if (c.all_way_off || c.from_line ? distance_point_segment(p, q - her_half_line, q + her_half_line) < d_cq_line
                                     : range < d_cq)
      c.clear = false;
    note_range(c, range, floor_other, other.name);
    for (const Third& o : thirds) {
      const double r = (o.q + o.u * t - p).norm();
      if (r < o.reach_m) c.clear = false;
      note_range(c, r, o.floor_m, o.name);
    }
  };
  // The straight way back from p at time t, against the other ships
  // (against her it keeps d_cq by the test that ends the candidate).
  auto note_way_back = [&](Candidate& c, const Vec2& p, double t) {
    for (const Third& o : thirds)
      note_range(c, straight_min_range_m(p, v0, *target, o.q + o.u * t, o.u), o.floor_m, o.name);
  };

  // Hold course, reduce to v_s, resume v0 once that keeps d_cq. j = -1:
  // take all way off (19(e): "if necessary take all her way off"; weighed
  // below only when it is necessary).
  for (int j = -1; j < cfg.first_speed_steps; ++j) {
    Candidate c;
    c.by_speed = true;
    c.all_way_off = j < 0;
    c.speed_mps = c.all_way_off ? 0.0 : v_steer + (v0 - v_steer) * j / cfg.first_speed_steps;
    Vec2 p = world.own.position_m;
    Vec2 q = other.position_m;
    double v = v0;
    for (double t = 0.0; t < t_max; t += dt) {
      v = std::max(c.speed_mps, v - a_dec * dt);
      p += heading_vector(psi0) * (v * dt);
      q += u * dt;
      note_step(c, p, q, t + dt);
      if (!c.clear && thirds.empty()) break;  // into close quarters with her alone: out
      if (straight_min_range_m(p, v0, *target, q, u) >= d_cq) {
        c.back_s = t + dt;
        c.arrival_s = c.back_s + time_to_target_s(p, psi0, v, *target, v0, omega, a_acc);
        note_way_back(c, p, t + dt);
        break;
      }
    }
    cands.push_back(c);
  }
  // Alter away from her at v0, turn back once 19(d)(i), (ii) allow it and
  // the straight way back keeps d_cq. For a ship own overtakes on the port
  // side crossing towards starboard, to port as well: 19(d)(i) excepts her,
  // and rule 13 lets the overtaking ship keep out of the way on either side;
  // a port leg passes astern of a slow ship crossing ahead towards
  // starboard, where the starboard legs run with her and slowing waits for
  // her to cross. (Not for one crossing from the starboard bow: a port turn
  // would cross her bow.)
  // Own overtakes her (held_overtaking() on the first cycle, without the
  // bow-crossing limit on its port turns): the way back may pass her as an
  // overtaking ship (leg_way_back_limit_m).
  const bool overtakes = is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad);
  const int n_turn = std::max(1, cfg.first_turn_steps);
  const bool both_ways = (overtaking && from_port) || overtaken_ahead;
  // Her track (the line through her along her course), for a ship
  // overtaken ahead: the leg turns out until own is d_cq off her track on
  // its side (abeam, the line over her is no nearer), then steers her course (parallel_rad)
  // until the way back may start; one alteration out, one to the parallel
  // course and the turn back, all on the side away from her.
  const Vec2 her_f = heading_vector(other.heading_rad);
  auto leg_candidate = [&](double psi_leg, double dir) {
    Candidate c;
    c.leg_rad = normalize_angle(psi_leg);
    c.from_line = overtaken_ahead;
    Vec2 p = world.own.position_m;
    Vec2 q = other.position_m;
    double psi = psi0;
    double psi_cmd = psi_leg;
    double achieved = (q - p).norm();  // the closest approach so far
    for (double t = 0.0; t < t_max; t += dt) {
      if (overtaken_ahead && psi_cmd == psi_leg && dir * cross(her_f, p - q) >= d_cq_line) {
        psi_cmd = other.heading_rad;
        // The turn onto her course is towards her: made with her abeam,
        // 19(d)(ii) forbids it and own runs on out on the leg (thesis scale,
        // seed 2027, b000-c000-k0.5-power-rv: the 17 deg leg 814 m off her
        // track, then a fall back). The leg must open d_cq while she is
        // still forward of the abeam sector.
        if (!(std::abs(relative_bearing_rad(p, psi, q)) < 0.5 * kPi - cfg.abeam_sector_rad)) c.clear = false;
      }
      if (psi_cmd == psi_leg)
        psi = dir < 0.0 ? std::max(psi_leg, psi - omega * dt) : std::min(psi_leg, psi + omega * dt);
      else
        psi += std::clamp(normalize_angle(psi_cmd - psi), -omega * dt, omega * dt);
      p += heading_vector(psi) * (v0 * dt);
      q += u * dt;
      const double range = (q - p).norm();
      note_step(c, p, q, t + dt);
      if (!c.clear && thirds.empty()) break;
      achieved = std::min(achieved, range);
      if (!leg_may_turn_back(p, psi, v0, *target, q, u, cfg,
                             leg_way_back_limit_m(p, *target, q, u, overtaken_ahead ? d_cq_line : d_cq, achieved,
                                                  clear_m, overtakes)))
        continue;
      c.back_s = t + dt;
      c.arrival_s = c.back_s + time_to_target_s(p, psi, v0, *target, v0, omega, a_acc);
      note_way_back(c, p, t + dt);
      break;
    }
    return c;
  };
  for (int j = -n_turn; j <= n_turn; ++j) {
    if (j == 0 || (j > 0 && !both_ways)) continue;
    const double dir = j < 0 ? away : -away;  // j < 0: away from her; j > 0: the other way
    cands.push_back(leg_candidate(psi0 + dir * cfg.avoid_alteration_rad * std::abs(j) / n_turn, dir));
  }
  // For a ship overtaken ahead, on each side also the least alteration
  // whose leg keeps d_cq from the line over her (halved down to the heading own turns
  // in one prediction step): the passing distance opened without a wider
  // detour than it needs, the goal beyond her on her track reached before
  // she comes up to it.
  if (overtaken_ahead)
    for (const double dir : {away, -away}) {
      double lo = 0.0;
      double hi = cfg.avoid_alteration_rad / n_turn;
      while (hi <= cfg.avoid_alteration_rad && !leg_candidate(psi0 + dir * hi, dir).clear) {
        lo = hi;
        hi += cfg.avoid_alteration_rad / n_turn;
      }
      if (!(hi <= cfg.avoid_alteration_rad)) continue;
      while (hi - lo > omega * dt) {
        const double mid = 0.5 * (lo + hi);
        (leg_candidate(psi0 + dir * mid, dir).clear ? hi : lo) = mid;
      }
      cands.push_back(leg_candidate(psi0 + dir * hi, dir));
    }
  // As before: the clear candidate back on passage and at the target
  // soonest, a speed reduction against a leg.
  for (const Candidate& c : cands) {
    if (!c.clear || !std::isfinite(c.back_s) || c.all_way_off) continue;
    if (c.by_speed && c.back_s + c.arrival_s < m.back_speed_s + m.arrival_speed_s) {
      m.back_speed_s = c.back_s;
      m.arrival_speed_s = c.arrival_s;
      m.speed_mps = c.speed_mps;
    } else if (!c.by_speed && c.back_s + c.arrival_s < m.back_turn_s + m.arrival_turn_s) {
      m.back_turn_s = c.back_s;
      m.arrival_turn_s = c.arrival_s;
      m.leg_rad = c.leg_rad;
      if (overtaken_ahead) {
        m.parallel_rad = other.heading_rad;
        m.parallel_offset_m = d_cq_line;
        m.overtaken_ahead = true;
      }
    }
  }
  // 19(e): take all way off when it is necessary: no reduction that keeps
  // steerage way lets her pass clear, and the legs clear of close quarters
  // run with her so long that stopped, own would be at its target sooner
  // by more than the time it needs to turn through the largest alteration
  // (avoid_alteration_rad / omega_max; less than that a leg, which keeps
  // own's way and its steering, is as good). A ship as fast as own crossing
  // from the port bow on a course 120 deg across own's: steerage way leaves
  // own in her path and every starboard leg runs with her; stopped, own
  // lets her cross ahead at about the range she bore when it stopped
  // (thesis-b030-c240-k1.0-nuc-rv: 407 m, d_cq 400 m, the goal at 394 s;
  // the 90 deg leg, the one clear starboard leg, held own beside her for
  // 258 s and it ended 976 m short at 470 s). With no leg clear either the
  // fallback below stays as measured. Her alone: stopped, own could not get
  // out of the way of another ship unseen in fog that alters (with two
  // trawlers nearly head-on, deep_sea-m3-06-rv's start, the 90 deg leg
  // stays the choice). For a ship forward of the beam, as 19(e) says: for
  // a faster ship from abaft the starboard beam the turn away keeps more
  // (thesis-b240-c030-k1.5-power-rv: stopped 407 m and the goal 17 s
  // later than after the 90 deg leg's 546 m).
  if (!std::isfinite(m.back_speed_s) && std::isfinite(m.back_turn_s) && thirds.empty() && forward0) {
    const double turn_s = cfg.avoid_alteration_rad / omega;
    for (const Candidate& c : cands)
      if (c.all_way_off && c.clear && std::isfinite(c.back_s) && c.arrival_s + turn_s < m.arrival_turn_s) {
        m.back_speed_s = c.back_s;
        m.arrival_speed_s = c.arrival_s;
        m.speed_mps = c.speed_mps;
      }
  }
  // The fallback (see the header): with other ships weighed
  // and no candidate clear of them all.
  if (!std::isfinite(m.back_speed_s) && !std::isfinite(m.back_turn_s) && !thirds.empty()) {
    // 19(e): a reduction (holding course) with a way back that keeps every
    // ship at d_cpa_max or more, the one keeping them farthest. No leg, and
    // no reduction that comes closer (see the header: both were measured
    // worse than the field's own answer).
    const Candidate* best = nullptr;
    for (const Candidate& c : cands)
      if (c.by_speed && !c.all_way_off && std::isfinite(c.back_s) && c.worst >= 1.0 &&
          (!best || c.worst > best->worst))
        best = &c;
    if (best) {
      m.fallback = true;
      m.worst_ratio = best->worst;
      m.worst_ship = best->worst_ship;
      m.back_speed_s = best->back_s;
      m.arrival_speed_s = best->arrival_s;
      m.speed_mps = best->speed_mps;
    }
  }
  m.by_speed = m.back_speed_s + m.arrival_speed_s < m.back_turn_s + m.arrival_turn_s;
  m.cruise_mps = v0;
  return m;
}

std::string first_manoeuvre_note(const Rule19FirstManoeuvre& m, const std::string& her, double heading_rad) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(0);
  os << "first manoeuvre for " << her << ": ";
  if (m.by_speed && !(m.speed_mps > 0.0)) {
    os << "hold course and take all way off (19(e))";
  } else if (m.by_speed) {
    os.precision(1);
    os << "hold course at " << m.speed_mps << " m/s";
    os.precision(0);
  } else if (std::isfinite(m.leg_rad)) {
    const double alt = normalize_angle(m.leg_rad - heading_rad);
    os << std::abs(alt) * 180.0 / kPi << " deg to " << (alt < 0.0 ? "starboard" : "port") << " and hold the leg";
  } else {
    return "";
  }
  if (m.fallback) {
    os.precision(2);
    os << "; no candidate keeps d_cq from every ship not in sight; 19(e): holding course slowed keeps "
       << m.worst_ratio << " x d_cpa_max, decided by " << m.worst_ship;
  }
  return os.str();
}

std::string fall_back_note(const Rule19FallBack& f, const std::string& her, double heading_rad) {
  if (f.hold_on) return "hold course and speed for " + her + ": she passes clear of own sooner than by a fall back";
  if (!std::isfinite(f.heading_rad)) return "";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(0);
  const double alt = normalize_angle(f.heading_rad - heading_rad);
  os << "fall back for " << her << " so she draws ahead: ";
  if (std::abs(alt) > tol::kTurnDone_rad)
    os << std::abs(alt) * 180.0 / kPi << " deg to " << (alt < 0.0 ? "starboard" : "port") << " at ";
  else
    os << "hold course at ";
  os.precision(1);
  os << f.speed_mps << " m/s";
  os.precision(0);
  os << ", predicted " << f.min_range_m << " m at the closest, the way back free in " << f.back_s << " s";
  return os.str();
}

Rule19Departure choose_departure(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                 const Rule19Turns& turns) {
  Rule19Departure best;
  const VesselClass& cls = own_class_or_default(world);
  const double omega = cls.omega_max_radps;
  const double a_dec = -cls.a_min_mps2;
  const double a_acc = cls.a_max_mps2;
  if (!(omega > tol::kRateFloor_radps) || !(a_dec > 0.0) || !(a_acc > 0.0)) return best;
  // She is forward of the beam, closing into close quarters.
  if (!(std::abs(relative_bearing_rad(world.own, other)) < 0.5 * kPi) || !is_approaching(world.own, other))
    return best;
  const Cpa c0 = compute_cpa(world.own, other);
  if (!(c0.d_cpa_m < cfg.close_quarters_m(world, other))) return best;
  // Every alteration forbidden: hers and those of the other ships closing.
  Rule19Turns all = turns;
  // The ships whose limits forbid each side (the note names them).
  std::string forbids_port = turns.no_port ? other.name : "";
  std::string forbids_starboard = turns.no_starboard ? other.name : "";
  auto named = [](std::string& list, const std::string& name) { list += (list.empty() ? "" : ", ") + name; };
  const double sc_end = cfg.situation.end_clear_ratio;
  for (const ShipSnapshot& o : world.others) {
    if (o.name == other.name || helmsman::in_sight(world, o, cfg, false)) continue;
    const bool closing = is_approaching(world.own, o) &&
                         (o.position_m - world.own.position_m).norm() < sc_end * cfg.close_quarters_m(world, o);
    if (!closing && !Rule19RestrictedVisibility(cfg).start(world, o)) continue;
    // The immediate danger first: one departure, for the ship ahead that
    // comes into close quarters soonest (its prediction weighs them all);
    // not a second for a ship met later.
    if (std::abs(relative_bearing_rad(world.own, o)) < 0.5 * kPi) {
      const Cpa co = compute_cpa(world.own, o);
      if (co.t_cpa_s > 0.0 && co.t_cpa_s < c0.t_cpa_s && co.d_cpa_m < cfg.close_quarters_m(world, o)) return best;
    }
    const Rule19Turns t = rule19_forbidden_turns(world, o, cfg);
    if (t.no_port) named(forbids_port, o.name);
    if (t.no_starboard) named(forbids_starboard, o.name);
    all.no_port = all.no_port || t.no_port;
    all.no_starboard = all.no_starboard || t.no_starboard;
  }
  if (!all.no_port || !all.no_starboard) return best;

  // The ships weighed: her and every other not in sight.
  struct Ship {
    std::string name;
    Vec2 q, u;
    double d_cq_m;
  };
  std::vector<Ship> ships{{other.name, other.position_m, other.velocity_mps(), cfg.close_quarters_m(world, other)}};
  for (const ShipSnapshot& o : world.others)
    if (o.name != other.name && !helmsman::in_sight(world, o, cfg, false))
      ships.push_back({o.name, o.position_m, o.velocity_mps(), cfg.close_quarters_m(world, o)});
  const double turn_s = cfg.avoid_alteration_rad / omega;
  const double dt = turn_s / std::max(1, cfg.first_sim_steps);
  const double t_max = std::max(4.0 * turn_s, 1.5 * c0.t_cpa_s);
  const double psi0 = world.own.heading_rad;
  const double v0 = world.own.speed_mps;
  const double v_leg = std::max(v0, steerage_speed_mps(world, cfg));
  struct Outcome {
    double score = 1.0;
    std::string worst;
    double t_her_s = 0.0;  // her closest approach
    double her_m = 0.0;    // [m] and its range
  };
  // dir: 0 the stop, else the leg's side (+1 port) and alteration.
  auto predict = [&](double dir, double alteration_rad) {
    Outcome out;
    Vec2 p = world.own.position_m;
    double psi = psi0;
    double v = v0;
    const double psi_leg = psi0 + dir * alteration_rad;
    double her_min = std::numeric_limits<double>::infinity();
    for (double t = 0.0; t < t_max; t += dt) {
      if (dir == 0.0) {
        v = std::max(0.0, v - a_dec * dt);
      } else {
        psi = dir < 0.0 ? std::max(psi_leg, psi - omega * dt) : std::min(psi_leg, psi + omega * dt);
        v = std::min(v_leg, v + a_acc * dt);
      }
      p += heading_vector(psi) * (v * dt);
      for (const Ship& sh : ships) {
        const double r = (sh.q + sh.u * (t + dt) - p).norm();
        if (sh.name == other.name && r < her_min) {
          out.her_m = her_min = r;
          out.t_her_s = t + dt;
        }
        const double f = r / std::max(sh.d_cq_m, tol::kDistanceFloor_m);
        if (f < out.score) {
          out.score = f;
          out.worst = sh.name;
        }
      }
    }
    return out;
  };
  const Outcome stop = predict(0.0, 0.0);
  // Immediate danger (rule 2(b)): stopped, own would still have her hull
  // pass within departure_hull_frac of the passing distance (d_cpa_max) of
  // its own (the hull distance as the range less half the two lengths), not
  // only within d_cq. Short of it 19(e) and (d) suffice.
  const double stop_hull_m = stop.her_m - 0.5 * (world.own.length_m + other.length_m);
  if (stop.score >= 1.0 || !(stop_hull_m < cfg.departure_hull_frac * cfg.situation.d_cpa_max_m(world, other)))
    return best;
  const int n = std::max(1, cfg.first_turn_steps);
  Outcome won;
  double won_alt = 0.0, won_dir = 0.0;
  // The side 19(d) allows for her first (for a ship ahead, starboard: the
  // alteration she expects of a vessel in fog), then the other: the
  // departure is from the other ships' limits when that does as well, and
  // from hers only when it keeps every ship clearly farther off.
  const double own_side = turns.no_port ? -1.0 : 1.0;
  for (const double dir : {own_side, -own_side}) {
    for (int j = 1; j <= n; ++j) {
      const double alt = cfg.avoid_alteration_rad * j / n;
      const Outcome o = predict(dir, alt);
      if (won_dir == 0.0 || o.score > won.score + tol::kCostTie) {
        won = o;
        won_alt = alt;
        won_dir = dir;
      }
    }
  }
  best.stop_score = stop.score;
  if (won_dir == 0.0 || !(won.score >= stop.score + cfg.departure_min_gain)) return best;
  best.leg_rad = normalize_angle(psi0 + won_dir * won_alt);
  best.speed_mps = v_leg;
  best.hold_s = won.t_her_s + turn_s;
  best.score = won.score;
  best.worst_ship = won.worst.empty() ? other.name : won.worst;
  best.forbidder = won_dir > 0.0 ? forbids_port : forbids_starboard;
  return best;
}

bool departure_over(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double speed_mps) {
  if (!is_approaching(world.own, other)) return true;
  const std::optional<Vec2> target = next_target(world);
  if (!target) return true;
  // The straight way to the target keeps her field's reach: 19(d) and its
  // way back answer her again.
  return straight_min_range_m(world.own.position_m, std::max(speed_mps, tol::kSpeedFloor_mps), *target,
                              other.position_m, other.velocity_mps()) >= cfg.field_reach_m(world, other);
}

std::string departure_note(const Rule19Departure& d, const std::string& her, double heading_rad) {
  if (!std::isfinite(d.leg_rad)) return "";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(0);
  const double alt = normalize_angle(d.leg_rad - heading_rad);
  os << "rule 2(b) departure for " << her << ": " << std::abs(alt) * 180.0 / kPi << " deg to "
     << (alt < 0.0 ? "starboard" : "port") << " keeping ";
  os.precision(1);
  os << d.speed_mps << " m/s, departing from 19(d) for " << d.forbidder
     << " (every alteration forbidden, and all way off leaves " << her << " at ";
  os.precision(2);
  os << d.stop_score << " x d_cq); the leg keeps " << d.score << " x d_cq, decided by " << d.worst_ship;
  return os.str();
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
  if (st && st->slowed && !resume_keeps_clear(world, other, cfg_, st->cruise_mps)) return false;
  // Nor while own is held on its first manoeuvre's leg: the way back from
  // it would bring own closer to her than it has been (leg_may_end), a
  // second closest approach after the turn back to port.
  if (st && std::isfinite(st->leg_rad) && world.t_s < st->leg_until_s &&
      !leg_may_end(world, other, cfg_, st->leg_rad, st->cruise_mps, s.min_range_m, st->overtook,
                   st->overtaken_ahead))
    return false;
  // Past and clear also with own back at its safe speed on the way back:
  // slowed (19(e), the field), the way back passes ahead of her later and
  // farther off than it will once own has its way again.
  const double limit_m = cfg_.way_back_clear_m(world, other);
  return past_and_clear(world, other, s, sc, limit_m) &&
         way_back_keeps_speeding_up(world, other, sc, limit_m, cfg_.way_back_speed_mps(world));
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
  // The limit is measured from her centre; the line reaches its strength
  // beyond its ends as well, half the line further along her track.
  if (back)
    state.way_back_reach_m = std::max(0.0, state.way_back_limit_m -
                                               0.5 * cfg_.situation.give_way_line_factor * other.length_m);
  if (std::isfinite(state.way_back_reach_m)) line.strength_m = std::min(line.strength_m, state.way_back_reach_m);
  // No close quarters developing (held_clear): no avoiding action is asked,
  // and the line would push own off the way back that keeps d_cq (a second
  // turn away, snaking).
  if (!clear) data.add(std::move(line));

  Rule19Turns t = clear  ? Rule19Turns{}
                  : back ? rule19_way_back_turns(world, other, overtaking)
                         : rule19_forbidden_turns(world, other, cfg_, past, overtaking);
  // Falling back with her about dead astern (within the abeam sector of
  // it): her bearing's sign flips from cycle to cycle, and with it the side
  // (ii) forbids; a turn either way is as much towards her. The side is
  // held from the fall back's start: hers, the side of own's way back.
  // Held too while own turns away onto the fall back's heading: that turn
  // itself swings her bearing from about dead astern onto the quarter on
  // the side own turns to, where (ii), read on the bearing, forbade the rest
  // of the turn as one towards her. Own then came round only as fast as her
  // bearing drew aft (thesis-m2-12-rv: about 0.5 deg/s of omega_max's 5.7,
  // 54 deg of the 90 deg turn when the fall back timed out). The turn, off
  // her track and chosen to keep her at the predicted closest approach
  // (choose_fall_back()), is one manoeuvre away from her.
  const bool turning_away =
      state.fall_back && normalize_angle(state.fall_back_rad - world.own.heading_rad) * state.fall_back_side <
                             -tol::kTurnDone_rad;
  if (state.fall_back && !clear && !back &&
      (turning_away || std::abs(relative_bearing_rad(world.own, other)) > kPi - cfg_.abeam_sector_rad)) {
    t.no_port = t.no_port && state.fall_back_side > 0.0;
    t.no_starboard = t.no_starboard && state.fall_back_side < 0.0;
    (state.fall_back_side > 0.0 ? t.no_port : t.no_starboard) = true;
  }
  if (t.no_port || t.no_starboard) data.forbid_turns({tag(), other.name, t.no_port, t.no_starboard});
  // Past her closest approach with the turn back towards her forbidden:
  // keep cruise speed to draw clear (see the header).
  const std::string by = std::string(tag()) + " " + other.name + ": ";
  if (!back && draw_clear(world, other, cfg_, past))
    data.limit_speed(own_class_or_default(world).v_max_mps, std::numeric_limits<double>::infinity(),
                     by + "cruise speed to draw clear");
  // Or, when running on does not draw own clear, slow so she draws ahead
  // (the runaway; let_her_draw_ahead), held until the way back is free.
  // Held until its own end (fall_back_way_back_free()), not past close
  // quarters alone: the fall back is taken with her about d_cq off the way
  // back, where past_close_quarters() flips with own's first few degrees of
  // turn and first tenths of a m/s of slowing (thesis-m3-09-rv at 215.4 s:
  // ended in the cycle after it began, again at 261 s half-way round).
  const bool fall_back_lifted = clear || back || fall_back_way_back_free(world, other, cfg_);
  // Whether she draws ahead is read on the fall back's heading while own
  // comes round to it or holds it; on own's present heading when own does
  // not (another ship's limits hold the turn: thesis-m3-02-rv at 95 s, the
  // fall back 90 deg to port for t1 while 19(d)(i) for t3 forbade any port
  // turn, own ran on beside t1).
  const double to_fall_back =
      state.fall_back ? normalize_angle(state.fall_back_rad - world.own.heading_rad) : 0.0;
  const bool coming_round = std::abs(to_fall_back) < tol::kTurnDone_rad ||
                            to_fall_back * world.own.turn_rate_radps > tol::kRateFloor_radps;
  if (state.fall_back &&
      (fall_back_over(world, other, cfg_, fall_back_lifted, state.fall_back_mps,
                      coming_round ? state.fall_back_rad : std::numeric_limits<double>::quiet_NaN()) ||
       !(world.t_s < state.fall_back_until_s))) {
    state.fall_back = false;
  } else if (!state.fall_back && !back && state.chosen && !std::isfinite(state.leg_rad) &&
             let_her_draw_ahead(world, other, cfg_, past)) {
    const Rule19FallBack f = choose_fall_back(world, other, cfg_);
    // Reported once per kind: a fall back that ends at once (she does not
    // draw ahead at its speed, fall_back_over()) is chosen afresh each
    // cycle, with figures that change as own slows.
    const std::string note = fall_back_note(f, other.name, world.own.heading_rad);
    const bool noted = s.note.rfind(f.hold_on ? "hold course and speed for " : "fall back for ", 0) == 0;
    if (!note.empty() && !noted) s.note = note;
    if (std::isfinite(f.heading_rad)) {
      state.fall_back = true;
      state.fall_back_rad = f.heading_rad;
      state.fall_back_mps = f.speed_mps;
      state.fall_back_side = f.side;
      state.fall_back_until_s =
          world.t_s + f.back_s +
          cfg_.avoid_alteration_rad / std::max(own_class_or_default(world).omega_max_radps, tol::kRateFloor_radps);
    }
  }
  if (state.fall_back) {
    data.limit_speed(-std::numeric_limits<double>::infinity(), state.fall_back_mps, by + "the fall back's speed");
    data.add(stand_on_line(tag(), world.own, other, state.fall_back_rad, cfg_.situation, std::nullopt));
  }

  // The first manoeuvre: a speed reduction when it gets own back on passage
  // sooner than a turn (choose_first_manoeuvre), held until resuming speed
  // keeps d_cq.
  if (!state.chosen) {
    state.chosen = true;
    const Rule19FirstManoeuvre m = choose_first_manoeuvre(world, other, cfg_, overtaking);
    state.fallback = m.fallback;
    s.note = first_manoeuvre_note(m, other.name, world.own.heading_rad);
    if (m.by_speed) {
      state.slowed = true;
      state.slow_mps = m.speed_mps;
      state.cruise_mps = m.cruise_mps;
    } else if (std::isfinite(m.leg_rad)) {
      state.leg_rad = m.leg_rad;
      state.cruise_mps = m.cruise_mps;
      state.parallel_rad = m.parallel_rad;
      state.parallel_offset_m = m.parallel_offset_m;
      state.overtaken_ahead = m.overtaken_ahead;
      state.leg_side = normalize_angle(m.leg_rad - world.own.heading_rad) > 0.0 ? 1.0 : -1.0;
      // At the latest a turning time (through the largest alteration)
      // after the prediction turned back: the leg is not held for ever
      // should she not do what the prediction assumed.
      state.leg_until_s = world.t_s + m.back_turn_s +
                          cfg_.avoid_alteration_rad / std::max(own_class_or_default(world).omega_max_radps,
                                                               tol::kRateFloor_radps);
    }
  }
  // Rule 2(b): every alteration forbidden and stopping leaves her within
  // d_cq (choose_departure): the departure, decided once while own still
  // has way, held as a course line along its leg with its side allowed and
  // its way kept until she is past (the range opening) or the predicted
  // closest approach plus a turning time.
  if (!state.departed && !clear && !back && !past) {
    const Rule19Departure d = choose_departure(world, other, cfg_, t);
    if (std::isfinite(d.leg_rad)) {
      state.departed = true;
      state.departure_rad = d.leg_rad;
      state.departure_mps = d.speed_mps;
      state.departure_until_s = world.t_s + d.hold_s;
      state.departure_port = normalize_angle(d.leg_rad - world.own.heading_rad) > 0.0;
      const std::string dn = departure_note(d, other.name, world.own.heading_rad);
      s.note = s.note.empty() ? dn : s.note + "; then " + dn;
    }
  }
  if (std::isfinite(state.departure_rad)) {
    if (!(world.t_s < state.departure_until_s) || departure_over(world, other, cfg_, state.departure_mps)) {
      state.departure_rad = std::numeric_limits<double>::quiet_NaN();
    } else {
      data.add(stand_on_line(tag(), world.own, other, state.departure_rad, cfg_.situation, std::nullopt));
      data.depart({tag(), other.name, state.departure_port, !state.departure_port, state.departure_mps});
    }
  }
  // A turn that won: own is held on its leg (a course line, as a stand-on
  // ship on its course) until the prediction would turn back.
  // The overtaking leg: out to d_cq off her track, then her
  // course (as choose_first_manoeuvre() predicted it).
  if (std::isfinite(state.leg_rad) && std::isfinite(state.parallel_rad) &&
      state.leg_side * cross(heading_vector(other.heading_rad), world.own.position_m - other.position_m) >=
          state.parallel_offset_m) {
    state.leg_rad = state.parallel_rad;
    state.parallel_rad = std::numeric_limits<double>::quiet_NaN();
  }
  if (std::isfinite(state.leg_rad)) {
    if (!(world.t_s < state.leg_until_s) ||
        leg_may_end(world, other, cfg_, state.leg_rad, state.cruise_mps, s.min_range_m, state.overtook,
                    state.overtaken_ahead)) {
      state.leg_rad = std::numeric_limits<double>::quiet_NaN();
    } else {
      // Not cut at a stopping goal (stand_on_line's stop_goal_m): the leg
      // runs off the course to the goal by design, and ends by the test
      // above, not by the goal.
      data.add(stand_on_line(tag(), world.own, other, state.leg_rad, cfg_.situation, std::nullopt));
    }
  }
  if (state.slowed) {
    if (resume_keeps_clear(world, other, cfg_, state.cruise_mps))
      state.slowed = false;
    else
      data.limit_speed(-std::numeric_limits<double>::infinity(), state.slow_mps,
                       by + "the first manoeuvre's speed reduction");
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
    data.limit_speed(-std::numeric_limits<double>::infinity(), steerage_speed_mps(world, cfg_),
                     by + "19(e) steerage way");
}

}  // namespace helmsman
