// Rule 14 (head-on situation), thesis ch. 4.2.4.3 "Regel 14", fig. 4.26.
//
// Rule text (COLREG 14): when two power-driven vessels meet on reciprocal or
// nearly reciprocal courses with risk of collision, each alters course to
// starboard so that each passes on the port side of the other. In doubt a
// vessel assumes a head-on situation.
//
// Applies to two power-driven vessels (or two of the same non-sailing type,
// power_driven_pair()) when the other is under way (not stopped). Start:
// |norm(psi_own - norm(psi_other + pi))| < phi_threshold, then the common
// start (eq. 4.12-4.16). Role: always give way (both alter). End: common end.
// Processing: a repulsive line from the other ship's position to own position
// shifted d_side to port -> own turns to starboard and passes port to port.
// The shifted point is fixed in the world when the situation starts
// (side_line(): rebuilt from own's present pose it makes the ship circle).
// The line reaches d_side, so it fences off the port side rather than
// pushing (pushed by a line of range d_cpa_max the thesis's ships, and this
// one, ran 60 deg and 600 m off track where 320 m of passing distance were
// needed); the alteration itself is the rule-8 manoeuvre's
// (rules/rule08_manoeuvre.h), demanded to starboard. A movable give-way line
// over the other ship (range d_cpa_max) keeps own out of its way should the
// other do something unexpected.
//
// Config (keys "rule14.*" and "situation.*"):
//   phi_threshold_rad [rad] [0, 1]: reciprocal cone; default 15 deg (lights
//     nearly in line; in doubt head-on). The thesis case 5.1.9 meets at 8 deg.
#pragma once

#include "autonomy_process/local_planner/rule_module.h"

namespace helmsman {

struct Rule14Config {
  SituationConfig situation;
  double phi_threshold_rad = 0.2618;  // [rad] [0, 1] 15 deg

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v(phi_threshold_rad, "rule14.phi_threshold_rad", 0.0, 1.0, "rad",
      "head-on when the headings are reciprocal within 15 deg (masthead lights nearly in line; in doubt assume "
      "head-on, 14(c))");
  }
  static Rule14Config from_params(const std::map<std::string, double>& params);
};

// Reciprocal within phi: |norm(psi_own - norm(psi_other + pi))| < phi.
bool is_head_on(double own_heading_rad, double other_heading_rad, double phi_threshold_rad);

// An encounter rule (rule_module.h EncounterRule).
class Rule14HeadOn : public EncounterRule {
 public:
  explicit Rule14HeadOn(Rule14Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule14"; }
  const char* phrase(const Situation&) const override { return "head-on with"; }
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override;
  bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const override;
  void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
               BehaviorData& data) const override;
  // Starboard only; mutual (the other alters as well).
  PassingDemand passing_demand(const WorldView& world, const ShipSnapshot& other,
                               const Situation& s) const override;
  const Rule14Config& config() const { return cfg_; }

 private:
  Rule14Config cfg_;
};

}  // namespace helmsman
