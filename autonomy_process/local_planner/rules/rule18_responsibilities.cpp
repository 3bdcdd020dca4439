#include "autonomy_process/local_planner/rules/rule18_responsibilities.h"

#include "autonomy_process/local_planner/rules/rule10_tsa.h"
#include "autonomy_process/planner_params.h"

namespace helmsman {

Rule18Config Rule18Config::from_params(const std::map<std::string, double>& p) {
  return read_params<Rule18Config>(p);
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
  return make_situation(tag(), world, other, role_against(own_gives_way, other, cfg_.situation), e,
                        cfg_.situation);
}

bool Rule18Responsibilities::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  return common_end(world, other, s, cfg_.situation);
}

void Rule18Responsibilities::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                                     BehaviorData& data) const {
  if (s.role == Role::give_way) add_give_way(tag(), world, other, s, cfg_.situation, data);
  else add_stand_on(tag(), world, other, s, cfg_.situation, data);
}

}  // namespace helmsman
