// General module "Zielort" (target, thesis ch. 4.2.4.2): a weak attractive
// point at the goal. The combiner steers to the goal by itself; this source
// only cancels repulsion from sources just behind a goal near a coast (the
// route bounds), so a goal close to land can still be reached.
#pragma once

#include "autonomy_process/local_planner/module.h"

#include <map>
#include <string>

namespace helmsman {

struct TargetConfig {
  // [ship lengths] (0, 100]: |c| of the attractive point, c = -strength_lengths
  // * length. Must exceed the route bounds' strength (0.5 beam + 1.5 lengths)
  // to cancel its push at the goal: 2 lengths = 40 m for a 20 m ship.
  double strength_lengths = 2.0;

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v(strength_lengths, "target.strength_lengths", 0.01, 100.0, "ship lengths",
      "|c| of the weak attractive point at the goal; must exceed the route bound strength to hold a goal near a"
      " coast");
  }
  static TargetConfig from_params(const std::map<std::string, double>& params);
};

class TargetModule : public Module {
 public:
  explicit TargetModule(TargetConfig cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "target"; }
  // Adds one attractive point at world.goal_m (nothing without a goal).
  void process(const WorldView& world, BehaviorData& data) override;
  const TargetConfig& config() const { return cfg_; }

 private:
  TargetConfig cfg_;
};

}  // namespace helmsman
