#include "autonomy_process/local_planner/rules/rule06_safe_speed.h"

#include "autonomy_process/local_planner/cpa.h"
#include "autonomy_process/local_planner/rule_module.h"
#include "autonomy_process/planner_params.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman {

Rule06Config Rule06Config::from_params(const std::map<std::string, double>& p) {
  Rule06Config c = read_params<Rule06Config>(p);
  c.v_stopped_mps = read_params<SituationConfig>(p).v_stopped_mps;  // declared by SituationConfig
  return c;
}

double visibility_speed_limit_mps(double v_max_mps, double sight_ratio) {
  const double r = std::clamp(sight_ratio, 0.0, 1.0);
  return v_max_mps - (1.0 - r) * (1.0 - r) * v_max_mps;
}

double traffic_density(const WorldView& world, double d_max_m, double v_stopped_mps) {
  if (!(d_max_m > 0.0)) return 0.0;
  const ShipSnapshot& own = world.own;
  constexpr double k45 = 0.25 * kPi, k135 = 0.75 * kPi;
  double sum = 0.0;
  for (const ShipSnapshot& o : world.others) {
    const double d = (o.position_m - own.position_m).norm();
    if (d >= d_max_m) continue;
    bool counts = true;
    if (d >= 0.5 * d_max_m && std::abs(o.speed_mps) >= v_stopped_mps) {
      // Alg. 5: course of the other relative to own heading; moving away to
      // the side it is on leaves it out.
      const double b = relative_bearing_rad(own, o);
      const double a = normalize_angle(o.heading_rad - own.heading_rad);
      if (b > 0.0) counts = !(a > k45 && a < k135);
      else if (b < 0.0) counts = !(a < -k45 && a > -k135);
    }
    if (counts) sum += 1.0 - d / d_max_m;
  }
  return sum;
}

double density_speed_limit_mps(double v_max_mps, double sum, const Rule06Config& cfg) {
  const double v_min = cfg.v_density_min_ratio * v_max_mps;
  if (sum <= cfg.b_lower) return v_max_mps;
  if (sum >= cfg.b_upper || cfg.b_upper <= cfg.b_lower) return v_min;
  return v_min + (1.0 - (sum - cfg.b_lower) / (cfg.b_upper - cfg.b_lower)) * (v_max_mps - v_min);
}

double Rule06SafeSpeed::density_radius_m(const WorldView& world) const {
  const double v_max = world.own_class ? world.own_class->v_max_mps : 0.0;
  return std::max(cfg_.density_horizon_s * v_max, cfg_.density_min_lengths * world.own.length_m);
}

void Rule06SafeSpeed::process(const WorldView& world, BehaviorData& data) {
  if (!world.own_class) return;
  const double v_max = world.own_class->v_max_mps;
  const double v_vis = visibility_speed_limit_mps(v_max, world.environment.sight_ratio);
  const double sum = traffic_density(world, density_radius_m(world), cfg_.v_stopped_mps);
  const double v_traffic = density_speed_limit_mps(v_max, sum, cfg_);
  const double v = std::min(v_vis, v_traffic);
  if (v < v_max)
    data.limit_speed(-std::numeric_limits<double>::infinity(), v,
                     v_vis <= v_traffic ? "rule06: safe speed in the visibility" : "rule06: safe speed in the traffic");
}

}  // namespace helmsman
