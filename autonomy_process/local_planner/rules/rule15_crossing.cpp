#include "autonomy_process/local_planner/rules/rule15_crossing.h"

#include "autonomy_process/local_planner/rules/rule14_head_on.h"
#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <cmath>

namespace helmsman {

Rule15Config Rule15Config::from_params(const std::map<std::string, double>& p) {
  Rule15Config c = read_params<Rule15Config>(p);
  c.abaft_beam_rad = read_params<Rule13Config>(p).abaft_beam_rad;  // declared by Rule13Config
  c.abeam_sector_rad = read_params<Rule19Config>(p).abeam_sector_rad;  // declared by Rule19Config
  return c;
}

CrossingGeometry crossing_geometry(const ShipSnapshot& own, const ShipSnapshot& other,
                                   double phi_threshold_rad, double abaft_beam_rad) {
  CrossingGeometry g;
  const double b_other = relative_bearing_rad(own, other);
  const double b_own = relative_bearing_rad(other, own);
  g.other_on_starboard = b_other <= 0.0;
  g.own_on_others_starboard = b_own < 0.0;
  g.crossing = !is_head_on(own.heading_rad, other.heading_rad, phi_threshold_rad) &&
               !is_abaft_beam(b_other, abaft_beam_rad) && !is_abaft_beam(b_own, abaft_beam_rad);
  return g;
}

std::optional<Vec2> crossing_helper_point(const ShipSnapshot& own, const ShipSnapshot& other,
                                          const Vec2& anchor_m, double heading0_rad) {
  const Vec2 h0 = heading_vector(heading0_rad);
  double s_other = 0.0;
  const std::optional<Vec2> x =
      line_intersection(anchor_m, h0, other.position_m, heading_vector(other.heading_rad), nullptr, &s_other);
  if (!x || s_other <= 0.0 || (*x - own.position_m).dot(h0) <= 0.0) return std::nullopt;
  return x;
}

bool rule15_passes_astern(const Situation& s) {
  const Rule15State* st = rule_state<Rule15State>(s);
  return st && st->pass_astern;
}

std::optional<Situation> Rule15Crossing::start(const WorldView& world, const ShipSnapshot& other) const {
  if (!power_driven_pair(world.own.type, other.type)) return std::nullopt;
  const CrossingGeometry g = crossing_geometry(world.own, other, cfg_.phi_threshold_rad, cfg_.abaft_beam_rad);
  if (!g.crossing) return std::nullopt;
  const Encounter e = assess_encounter(world, other, cfg_.situation);
  if (!e.risk()) return std::nullopt;
  const bool stopped = std::abs(other.speed_mps) < cfg_.situation.v_stopped_mps;
  if (!g.other_on_starboard && g.own_on_others_starboard && !stopped)
    return make_situation(tag(), world, other, Role::stand_on, e, cfg_.situation);
  Situation s = make_situation(tag(), world, other, Role::give_way, e, cfg_.situation);
  const bool astern = g.other_on_starboard && !stopped;
  const bool abeam_or_abaft = std::abs(relative_bearing_rad(world.own, other)) > 0.5 * kPi - cfg_.abeam_sector_rad;
  set_rule_state(s, Rule15State{astern, astern && abeam_or_abaft});
  return s;
}

bool Rule15Crossing::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  const SituationConfig& sc = cfg_.situation;
  if (left_behind_end(world, other, s, sc)) return true;
  if (!past_and_clear(world, other, s, sc)) return false;
  if (s.role != Role::give_way || !rule15_passes_astern(s)) return true;
  // Rule 15: do not cross ahead. Steering for the target must not take own
  // across the other's track ahead of it: where the course to the target
  // meets the other's track line, the other must already be past.
  const std::optional<Vec2> v = reaim_velocity(world, sc);
  if (!v) return true;
  const Vec2 h = heading_vector(other.heading_rad);
  const double den = cross(h, *v);
  if (std::abs(den) < tol::kSpeedZero_mps) return true;  // parallel: never crosses
  const Vec2 rel = world.own.position_m - other.position_m;
  const double t = -cross(h, rel) / den;
  return t <= 0.0 || (rel + (*v - other.velocity_mps()) * t).dot(h) < 0.0;
}

PassingDemand Rule15Crossing::passing_demand(const WorldView&, const ShipSnapshot&, const Situation& s) const {
  PassingDemand d;
  // The other on the starboard side: alter to starboard and pass astern of
  // it (15(a)); a turn to port would cross ahead. In doubt, either side.
  // Abeam or abaft the starboard beam: to port, away from her.
  if (s.role == Role::give_way && rule15_passes_astern(s)) {
    const Rule15State* st = rule_state<Rule15State>(s);
    (st->turn_away ? d.port_only : d.starboard_only) = true;
    d.pass_astern = true;
  }
  return d;
}

void Rule15Crossing::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                             BehaviorData& data) const {
  const SituationConfig& sc = cfg_.situation;
  if (s.role == Role::stand_on) {
    add_stand_on(tag(), world, other, s, sc, data);
    return;
  }
  const Rule15State* st = rule_state<Rule15State>(s);
  add_give_way_astern(tag(), world, other, s, sc, rule15_passes_astern(s), st && st->turn_away, data);
}

void add_give_way_astern(const char* tag, const WorldView& world, const ShipSnapshot& other, const Situation& s,
                         const SituationConfig& sc, bool pass_astern, bool turn_away, BehaviorData& data) {
  const Vec2 anchor = side_anchor(s, world.own, other, sc);
  const std::optional<Vec2> x_aux =
      pass_astern ? crossing_helper_point(world.own, other, anchor, start_heading(s, world.own)) : std::nullopt;
  if (!x_aux && !turn_away) {
    add_give_way(tag, world, other, s, sc, data);
    return;
  }
  // Turning away to port: the give-way line over her and, while it lies
  // ahead, her track ahead of her; no fence to starboard.
  if (turn_away) data.add(give_way_line(tag, world, other, sc));
  if (!x_aux) return;
  // Fig. 4.27a: the first line keeps own off the water to port of its track
  // up to where the other will cross, the second lies on the other's track
  // ahead of it. Together they leave the way open only astern of the other.
  if (!turn_away) data.add(side_line(tag, world, other, *x_aux, anchor, sc));
  PotentialSource track;
  track.kind = SourceKind::line;
  track.origin = tag;
  track.other_ship = other.name;
  track.strength_m = sc.give_way_range_m(world, other);
  track.points_m = {other.position_m, *x_aux};
  data.add(track);
}

}  // namespace helmsman
