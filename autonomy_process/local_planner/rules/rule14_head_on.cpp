#include "autonomy_process/local_planner/rules/rule14_head_on.h"

#include "autonomy_process/planner_params.h"

#include <cmath>

namespace helmsman {

Rule14Config Rule14Config::from_params(const std::map<std::string, double>& p) {
  return read_params<Rule14Config>(p);
}

bool is_head_on(double own_heading_rad, double other_heading_rad, double phi_threshold_rad) {
  return std::abs(normalize_angle(own_heading_rad - normalize_angle(other_heading_rad + kPi))) <
         phi_threshold_rad;
}

std::optional<Situation> Rule14HeadOn::start(const WorldView& world, const ShipSnapshot& other) const {
  if (!power_driven_pair(world.own.type, other.type)) return std::nullopt;
  // A stopped ship has a heading but no course to be reciprocal to.
  if (std::abs(other.speed_mps) < cfg_.situation.v_stopped_mps) return std::nullopt;
  if (!is_head_on(world.own.heading_rad, other.heading_rad, cfg_.phi_threshold_rad)) return std::nullopt;
  const Encounter e = assess_encounter(world, other, cfg_.situation);
  if (!e.risk()) return std::nullopt;
  return make_situation(tag(), world, other, Role::give_way, e, cfg_.situation);
}

bool Rule14HeadOn::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  return common_end(world, other, s, cfg_.situation);
}

void Rule14HeadOn::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                           BehaviorData& data) const {
  // Fig. 4.26: the line runs from the other ship to a point d_side to port
  // of own ship (anchored where own was at the start, see side_line()), so
  // it lies on own's port side and the force at and ahead of own points to
  // starboard until own is its range away.
  data.add(side_line(tag(), world, other, other.position_m, side_anchor(s, world.own, other, cfg_.situation),
                     cfg_.situation));
  data.add(give_way_line(tag(), world, other, cfg_.situation));
}

PassingDemand Rule14HeadOn::passing_demand(const WorldView&, const ShipSnapshot&, const Situation&) const {
  PassingDemand d;
  d.starboard_only = true;  // 14(a): each alters to starboard
  d.mutual = true;          // ... so the other does as well
  return d;
}

}  // namespace helmsman
