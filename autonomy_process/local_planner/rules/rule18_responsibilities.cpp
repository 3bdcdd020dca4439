#include "autonomy_process/local_planner/rules/rule18_responsibilities.h"

#include "autonomy_process/local_planner/rules/rule10_tsa.h"
#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/local_planner/rules/rule15_crossing.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"

namespace helmsman {

Rule18Config Rule18Config::from_params(const std::map<std::string, double>& p) {
  Rule18Config c = read_params<Rule18Config>(p);
  c.phi_threshold_rad = read_params<Rule15Config>(p).phi_threshold_rad;  // declared by Rule15Config
  c.abaft_beam_rad = read_params<Rule13Config>(p).abaft_beam_rad;        // declared by Rule13Config
  c.abeam_sector_rad = read_params<Rule19Config>(p).abeam_sector_rad;    // declared by Rule19Config
  return c;
}

bool gives_way_to(VesselType a, VesselType b) {
  using T = VesselType;
  if (a == b) return false;
  const bool b_privileged = b == T::restricted || b == T::not_under_command;
  switch (a) {
    case T::power_driven:  // row "Maschine" of table 2.1, and 18(d)(i)
      return true;
    case T::sailing:  // row "Segel", and 18(d)(i)
      return b_privileged || b == T::fishing || b == T::constrained_by_draught;
    case T::fishing:  // row "fischend", and 18(d)(i)
      return b_privileged || b == T::constrained_by_draught;
    case T::constrained_by_draught:  // a power-driven vessel for 18(a)(i), (ii)
      return b_privileged;
    case T::restricted:
    case T::not_under_command:
      return false;
  }
  return false;
}

std::optional<Situation> Rule18Responsibilities::start(const WorldView& world, const ShipSnapshot& other) const {
  const ShipSnapshot& own = world.own;
  if (own.type == other.type) return std::nullopt;
  const Encounter e = assess_encounter(world, other, cfg_.situation);
  if (!e.risk()) return std::nullopt;
  bool own_gives_way = gives_way_to(own.type, other.type) || !gives_way_to(other.type, own.type);
  if (own_gives_way && cfg_.lane_priority && own.type == VesselType::power_driven &&
      (other.type == VesselType::sailing || other.type == VesselType::fishing) &&
      (in_narrow_channel(world, cfg_.narrow) || following_tsa_lane(world, cfg_.lane_angle_rad)))
    own_gives_way = false;
  Situation s =
      make_situation(tag(), world, other, role_against(own_gives_way, other, cfg_.situation), e, cfg_.situation);
  // Crossing from forward of the beam and under way: she crosses ahead of
  // own's track, pass astern of her; from the starboard side (the side the
  // fields' starboard bias fences, add_give_way()) by a starboard turn.
  const CrossingGeometry g = crossing_geometry(own, other, cfg_.phi_threshold_rad, cfg_.abaft_beam_rad);
  const bool forward = std::abs(relative_bearing_rad(own, other)) < 0.5 * kPi;
  const bool moving = std::abs(other.speed_mps) >= cfg_.situation.v_stopped_mps;
  // From port only when she converges, her course at most abeam_sector
  // more than 90 deg off own's (at right angles or going own's way: a
  // starboard leg ran alongside her and then crossed ahead); one coming
  // from ahead on the port bow is passed port to port.
  const bool converging =
      std::abs(normalize_angle(other.heading_rad - own.heading_rad)) <= 0.5 * kPi + cfg_.abeam_sector_rad;
  const bool astern = s.role == Role::give_way && moving && g.crossing && forward &&
                      (g.other_on_starboard || converging);
  set_rule_state(s, Rule18State{astern, astern && g.other_on_starboard});
  return s;
}

PassingDemand Rule18Responsibilities::passing_demand(const WorldView&, const ShipSnapshot&,
                                                     const Situation& s) const {
  PassingDemand d;
  const Rule18State* st = rule_state<Rule18State>(s);
  if (s.role == Role::give_way && st) {
    d.starboard_only = st->starboard;
    d.pass_astern = st->pass_astern;
  }
  return d;
}

bool Rule18Responsibilities::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  return common_end(world, other, s, cfg_.situation);
}

void Rule18Responsibilities::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                                     BehaviorData& data) const {
  if (s.role == Role::give_way) {
    const Rule18State* st = rule_state<Rule18State>(s);
    // Crossing from port: passing astern of her leaves her to starboard, so
    // no starboard-bias fence to own's port side (it fought the port leg of
    // the manoeuvre and the heading snaked): her give-way line alone.
    if (st && st->pass_astern && !st->starboard) data.add(give_way_line(tag(), world, other, cfg_.situation));
    else add_give_way_astern(tag(), world, other, s, cfg_.situation, st && st->starboard, false, data);
  } else add_stand_on(tag(), world, other, s, cfg_.situation, data);
}

}  // namespace helmsman
