#include "autonomy_process/local_planner/rules/rule13_overtaking.h"

#include "autonomy_process/planner_params.h"

namespace helmsman {

Rule13Config Rule13Config::from_params(const std::map<std::string, double>& p) {
  return read_params<Rule13Config>(p);
}

bool is_overtaking(const ShipSnapshot& overtaker, const ShipSnapshot& overtaken, double abaft_beam_rad) {
  // Thesis: v_own > v_other; COLREG: the bearing of the overtaker seen from
  // the overtaken ship's heading.
  return overtaker.speed_mps > overtaken.speed_mps &&
         is_abaft_beam(relative_bearing_rad(overtaken, overtaker), abaft_beam_rad);
}

std::optional<Situation> Rule13Overtaking::start(const WorldView& world, const ShipSnapshot& other) const {
  const Encounter e = assess_encounter(world, other, cfg_.situation);
  if (!e.risk()) return std::nullopt;
  if (is_overtaking(world.own, other, cfg_.abaft_beam_rad))
    return make_situation(tag(), world, other, Role::give_way, e, cfg_.situation);
  if (is_overtaking(other, world.own, cfg_.abaft_beam_rad))
    return make_situation(tag(), world, other, Role::stand_on, e, cfg_.situation);
  return std::nullopt;
}

bool Rule13Overtaking::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  const SituationConfig& sc = cfg_.situation;
  const ShipSnapshot& own = world.own;
  // Being overtaken, own is ahead of the overtaker from the start: fig.
  // 4.24's "left behind" would end the situation at once (and it started
  // again every other cycle, measured in case 5.1.15); past and clear, or
  // the overtaker drawing ahead (below), ends it.
  // Overtaking, own has left her behind (fig. 4.24, common_end's
  // left_behind_end) only once the way back passes her at d_pass, as 13(d)
  // below asks. Asked at the start threshold d_cpa_max itself it ended with
  // her on own's port quarter, converging, the range still closing and the
  // way back passing her at 2078 m: clear of d_cpa_max (1852 m at deep
  // sea), not of d_pass (2222 m); sailed, such a way back comes out at the
  // threshold and the situation begins again (restart12's knife-edge).
  const bool left_behind_clear = s.role == Role::give_way && left_behind(world, other, sc.d_ofs_m(own, other)) &&
                                 no_new_risk_back(world, other, sc, sc.d_pass_m(world, other));
  if (left_behind_clear || past_and_clear(world, other, s, sc)) return true;
  const double d = (other.position_m - own.position_m).norm();
  const bool approaching = is_approaching(own, other);
  if (d > sc.d_max_m(own, other) && !approaching) return true;  // far apart
  const double d_ofs = sc.d_ofs_m(own, other);
  if (s.role == Role::give_way) {
    const double ahead = (own.position_m - other.position_m).dot(heading_vector(other.heading_rad));
    // Own fell back: slower, d_ofs behind the other along its heading, and
    // the range no longer closing. Slower alone is not enough: own held at
    // her speed (the give-way field's speed choice) crosses it by a fraction
    // of a mm/s each way while the courses still converge, and the
    // situation ended and started again every cycle (measured at deep sea:
    // 114 times in 2000 s, own trailing her at her speed all the while).
    if (own.speed_mps < other.speed_mps && -ahead >= d_ofs && !approaching) return true;
    // "Finally past and clear" (13(d)): d_ofs ahead of the other's bow,
    // farther than d_cpa_max away and still the faster ship. Fig. 4.24 alone
    // waits for the target direction too, which never comes when the target
    // lies beside the other's track (scenario 5.1.8); any new risk from here
    // on is a crossing, judged afresh. Not while the way back to the target
    // would not pass her at d_pass (13(d): a later bearing change does not
    // make the overtaking ship a crossing one; she keeps out of the way
    // until finally past and clear, and the way back passes at the
    // distance the manoeuvre aimed at, not at the start threshold itself:
    // no_new_risk_back with d_pass).
    return ahead >= d_ofs && d >= sc.d_cpa_max_m(world, other) && own.speed_mps > other.speed_mps &&
           no_new_risk_back(world, other, sc, sc.d_pass_m(world, other));
  }
  // Being overtaken: the overtaker is d_ofs ahead of own and drawing away.
  const double ahead = (other.position_m - own.position_m).dot(heading_vector(own.heading_rad));
  return ahead >= d_ofs && !approaching;
}

void Rule13Overtaking::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                               BehaviorData& data) const {
  if (s.role == Role::give_way) add_give_way(tag(), world, other, s, cfg_.situation, data);
  else add_stand_on(tag(), world, other, s, cfg_.situation, data);
}

}  // namespace helmsman
