#include "autonomy_process/local_planner/rules/rule12_sailing.h"

#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <cmath>

namespace helmsman {

Rule12Config Rule12Config::from_params(const std::map<std::string, double>& p) {
  return read_params<Rule12Config>(p);
}

const char* to_string(Tack t) {
  switch (t) {
    case Tack::unknown: return "unknown";
    case Tack::port: return "port";
    case Tack::starboard: return "starboard";
  }
  return "unknown";
}

Tack tack_of(double heading_rad, const Vec2& wind_mps, const Rule12Config& cfg) {
  if (wind_mps.norm() < std::max(cfg.wind_min_mps, tol::kSpeedZero_mps)) return Tack::unknown;
  const Vec2 from = -wind_mps;  // where the wind comes from
  const double a = normalize_angle(std::atan2(from.y(), from.x()) - heading_rad);
  // In irons or dead before the wind the boom may be on either side.
  if (std::abs(a) <= cfg.phi_wind_unknown_rad || std::abs(a) >= kPi - cfg.phi_wind_unknown_rad)
    return Tack::unknown;
  return a > 0.0 ? Tack::port : Tack::starboard;
}

bool rule12_own_gives_way(const ShipSnapshot& own, const ShipSnapshot& other, const Vec2& wind_mps,
                          const Rule12Config& cfg) {
  const Tack t_own = tack_of(own.heading_rad, wind_mps, cfg);
  const Tack t_other = tack_of(other.heading_rad, wind_mps, cfg);
  // (iii) and its mirror: whenever a tack cannot be told, keeping out of the
  // way is the only safe reading.
  if (t_own == Tack::unknown || t_other == Tack::unknown) return true;
  // (i) different sides: the port-tack vessel gives way.
  if (t_own != t_other) return t_own == Tack::port;
  // (ii) same side: the windward vessel (further up into the wind) gives way;
  // exactly level cannot be told either.
  const Vec2 from = -wind_mps.normalized();
  const double up = (own.position_m - other.position_m).dot(from);
  return up >= 0.0;
}

std::optional<Situation> Rule12Sailing::start(const WorldView& world, const ShipSnapshot& other) const {
  if (world.own.type != VesselType::sailing || other.type != VesselType::sailing) return std::nullopt;
  const Encounter e = assess_encounter(world, other, cfg_.situation);
  if (!e.risk()) return std::nullopt;
  const bool give_way = rule12_own_gives_way(world.own, other, world.environment.wind_mps, cfg_);
  Situation s = make_situation(tag(), world, other, role_against(give_way, other, cfg_.situation), e, cfg_.situation);
  set_rule_state(s, Rule12State{tack_of(world.own.heading_rad, world.environment.wind_mps, cfg_),
                                tack_of(other.heading_rad, world.environment.wind_mps, cfg_)});
  return s;
}

bool Rule12Sailing::end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const {
  return common_end(world, other, s, cfg_.situation);
}

void Rule12Sailing::process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                            BehaviorData& data) const {
  if (s.role == Role::give_way) add_give_way(tag(), world, other, s, cfg_.situation, data);
  else add_stand_on(tag(), world, other, s, cfg_.situation, data);
}

}  // namespace helmsman
