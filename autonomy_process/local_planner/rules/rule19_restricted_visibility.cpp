#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"

#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

Rule19Turns rule19_forbidden_turns(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  const double b = relative_bearing_rad(world.own, other);  // > 0 port
  const double beam = 0.5 * kPi;
  // The abeam sector belongs to both sides of the beam (see the header).
  const bool forward = std::abs(b) < beam + cfg.abeam_sector_rad;
  const bool abeam_or_abaft = std::abs(b) > beam - cfg.abeam_sector_rad;
  Rule19Turns t;
  // (i): no port alteration for a vessel forward of the beam, other than
  // for a vessel being overtaken (by own).
  if (forward && !is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad)) t.no_port = true;
  // (ii): no alteration towards a vessel abeam or abaft the beam while she
  // closes, or while the turn would lead into close quarters. Once she is
  // past (the range opening, at least d_cq) and own's course back to its
  // next target, reached at its turn rate, keeps d_cq from her as well
  // (past_and_clear with d_cq), that turn heads into no close quarters:
  // forbidding it would hold own on its avoiding course (and slowed) until
  // the range had opened to the situation's end, long after the danger
  // was over.
  const bool past = past_and_clear(world, other, cfg.situation, cfg.close_quarters_m(world, other));
  if (abeam_or_abaft && !past) (b > 0.0 ? t.no_port : t.no_starboard) = true;
  return t;
}

bool draw_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  if (is_approaching(world.own, other)) return false;
  const double b = std::abs(relative_bearing_rad(world.own, other));
  if (!(b > 0.5 * kPi - cfg.abeam_sector_rad)) return false;  // not abeam or abaft: 19(d)(ii) does not bind
  if (past_and_clear(world, other, cfg.situation, cfg.close_quarters_m(world, other))) return false;
  // Own draws ahead of her at v_own - v_along (her speed along own's
  // heading); slowed to steerage way she draws ahead of own at v_along -
  // v_steer. Speed is kept only when it opens the range along the track
  // faster than slowing would: against a ship as fast as own, slowing lets
  // her pass ahead and own go round her stern.
  const double v_own = world.own.speed_mps;
  const double v_along = other.speed_mps * std::cos(normalize_angle(other.heading_rad - world.own.heading_rad));
  return v_own - v_along > v_along - steerage_speed_mps(world, cfg);
}

Rule19Turns rule19_way_back_turns(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg) {
  // (ii) does not bind: the way back keeps close quarters. (i) still does
  // for a ship truly forward of the beam; the abeam sector that counts for
  // both limits is there so they do not swap sides, and (ii) is gone.
  Rule19Turns t;
  const double b = relative_bearing_rad(world.own, other);
  if (std::abs(b) < 0.5 * kPi && !is_overtaking(world.own, other, cfg.overtaking_abaft_beam_rad)) t.no_port = true;
  return t;
}

bool on_way_back(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double achieved_m,
                 Rule19State& st) {
  if (std::isfinite(st.way_back_limit_m) &&
      !way_back_keeps(world, other, cfg.situation, st.way_back_limit_m))
    st.way_back_limit_m = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(st.way_back_limit_m)) {
    const double d_cq = cfg.close_quarters_m(world, other);
    const double limit = std::isfinite(achieved_m) ? std::max(d_cq, achieved_m) : d_cq;
    if (past_and_clear(world, other, cfg.situation, d_cq) && way_back_keeps(world, other, cfg.situation, limit))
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
  return past_and_clear(world, other, s, sc, sc.end_clear_ratio * cfg_.close_quarters_m(world, other));
}

void Rule19RestrictedVisibility::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                                         BehaviorData& data) const {
  // 19(d)(i), (ii); once own is on its way back, as that way allows.
  Rule19State& state = mutable_rule_state<Rule19State>(s);
  const bool back = on_way_back(world, other, cfg_, s.min_range_m, state);

  // 19(d): keep out of close quarters: the give-way line over the other,
  // reaching d_cq; on the way back, the d_cq that way keeps (d_cq's time
  // term grows as own's speed comes back: the line would push own off the
  // way back, a second turn away).
  PotentialSource line = give_way_line(tag(), world, other, cfg_.situation);
  line.strength_m = cfg_.close_quarters_m(world, other);
  if (back) line.strength_m = std::min(line.strength_m, state.way_back_limit_m);
  data.add(std::move(line));

  const Rule19Turns t = back ? rule19_way_back_turns(world, other, cfg_) : rule19_forbidden_turns(world, other, cfg_);
  if (t.no_port || t.no_starboard) data.forbid_turns({tag(), other.name, t.no_port, t.no_starboard});
  // Past her closest approach with the turn back towards her forbidden:
  // keep cruise speed to draw clear (see the header).
  if (!back && draw_clear(world, other, cfg_)) data.limit_speed(own_class_or_default(world).v_max_mps,
                                                       std::numeric_limits<double>::infinity());

  // 19(e): steerage way once close quarters with a vessel forward of the
  // beam cannot be avoided, until the situation ends.
  const bool forward = std::abs(relative_bearing_rad(world.own, other)) < 0.5 * kPi + cfg_.abeam_sector_rad;
  if (forward && close_quarters_unavoidable(world, other, cfg_)) state.steerage = true;
  if (state.steerage)
    data.limit_speed(-std::numeric_limits<double>::infinity(), steerage_speed_mps(world, cfg_));
}

}  // namespace helmsman
