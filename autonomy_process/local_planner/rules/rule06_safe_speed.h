// Rule 6 (safe speed), thesis ch. 4.2.4.3 "Regel 6", eq. 4.11, alg. 5.
//
// Rule text (COLREG 6): every vessel proceeds at all times at a safe speed,
// so that she can take proper and effective action to avoid collision and be
// stopped within a distance appropriate to the prevailing circumstances,
// considering visibility, traffic density, manoeuvrability, background
// light, wind, sea and current, and draught versus depth.
//
// A whole-world module (module.h Module), the only one that limits the
// speed (upper bound):
//  - visibility r in [0, 1] (world.environment.sight_ratio), eq. 4.11:
//      v_limit = v_max - (1 - r)^2 v_max
//    (scenario 5.1.3: v_max 10 -> 7.5 m/s at r = 0.5, 4.375 m/s at r = 0.25);
//  - traffic density, alg. 5: every other ship within d_max counts with
//    weight (1 - d / d_max); in the outer half (d >= d_max / 2) only when it
//    does not move away (a ship on the port side whose course relative to
//    own heading lies in (45, 135) deg moves away to port, likewise to
//    starboard in (-135, -45) deg; a stopped ship counts). For a weighted sum
//    above b_lower the limit falls linearly from v_max to v_b,min at b_upper:
//      v_limit = v_b,min + (1 - (sum - b_lower) / (b_upper - b_lower)) (v_max - v_b,min).
// The smaller of the two limits is the upper speed limit.
//
// Config (keys "rule06.*", "situation.v_stopped_mps"):
//   density_horizon_s [s] [0, 3600], density_min_lengths [ship lengths]:
//     d_max = max(t v_max, k l_own); defaults 180 s, 20 lengths.
//   b_lower, b_upper [-]: 2 and 7 (thesis).
//   v_density_min_ratio [-] [0, 1]: v_b,min = ratio v_max; 0.5.
#pragma once

#include "autonomy_process/local_planner/module.h"

#include <map>
#include <string>

namespace helmsman {

struct Rule06Config {
  double density_horizon_s = 180.0;    // [s] [0, 3600]
  double density_min_lengths = 20.0;   // [ship lengths] [0, 1000]
  double b_lower = 2.0;                // [-] [0, 100]
  double b_upper = 7.0;                // [-] [0, 100], > b_lower
  double v_density_min_ratio = 0.5;    // [-] [0, 1]
  double v_stopped_mps = 0.25;         // [m/s] situation.v_stopped_mps

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v(density_horizon_s, "rule06.density_horizon_s", 0.0, 3600.0, "s",
      "alg. 5 traffic-density radius d_max = max(t v_max, min_lengths l_own): ships within 3 min of own travel "
      "count");
    v(density_min_lengths, "rule06.density_min_lengths", 0.0, 1000.0, "ship lengths",
      "alg. 5 radius at least this many own lengths (400 m for 20 m craft, 3 km for 150 m ships)");
    v(b_lower, "rule06.b_lower", 0.0, 100.0, "-",
      "alg. 5 weighted ship count above which the speed limit starts to drop (thesis value)");
    v(b_upper, "rule06.b_upper", 0.0, 100.0, "-",
      "alg. 5 weighted ship count at which the limit reaches v_b,min (thesis value); must exceed b_lower");
    v(v_density_min_ratio, "rule06.v_density_min_ratio", 0.0, 1.0, "-",
      "alg. 5 v_b,min = ratio v_max: half speed in the densest traffic still leaves steerage way");
  }
  static Rule06Config from_params(const std::map<std::string, double>& params);
};

// eq. 4.11 (r clamped to [0, 1]).
double visibility_speed_limit_mps(double v_max_mps, double sight_ratio);

// Alg. 5 weighted count of the ships around own within d_max_m.
double traffic_density(const WorldView& world, double d_max_m, double v_stopped_mps);

// Alg. 5 limit for a weighted count (v_max when sum <= b_lower).
double density_speed_limit_mps(double v_max_mps, double sum, const Rule06Config& cfg);

class Rule06SafeSpeed : public Module {
 public:
  explicit Rule06SafeSpeed(Rule06Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule06"; }
  // Upper speed limit min(eq. 4.11, alg. 5); needs world.own_class (v_max).
  void process(const WorldView& world, BehaviorData& data) override;
  const Rule06Config& config() const { return cfg_; }
  // [m] alg. 5 radius for this world.
  double density_radius_m(const WorldView& world) const;

 private:
  Rule06Config cfg_;
};

}  // namespace helmsman
