// Rule 12 (sailing vessels), thesis ch. 4.2.4.3 "Regel 12", fig. 4.25.
//
// Rule text (COLREG 12(a)): when two sailing vessels approach with risk of
// collision, (i) if they have the wind on different sides, the vessel with
// the wind on the port side keeps out of the way; (ii) on the same side, the
// windward vessel keeps out of the way of the leeward one; (iii) a vessel
// with the wind on the port side that cannot tell on which side a vessel to
// windward has the wind keeps out of the way.
//
// Applies when own ship and the other are both sailing. Start: common start
// (eq. 4.12-4.16), then the wind decides the role for the whole situation.
// The wind is world.environment.wind_mps, the velocity of the air (the
// direction it moves towards, SPEC section 1): it comes from -wind_mps.
// Without sails in the model the tack is the side the true wind comes over;
// near dead ahead / astern, or in a calm, it cannot be told: give way.
// End: common end (fig. 4.24 or past and clear). Processing: give way ->
// movable line over the other (+ starboard bias); stand on -> directed line
// along own heading (rule 17 keep course).
//
// Config (keys "rule12.*" and the shared "situation.*"):
//   phi_wind_unknown_rad [rad] [0, pi/4]: tack unknown within this of the
//     wind dead ahead or dead astern; default 5 deg.
//   wind_min_mps [m/s] [0, 20]: no wind side below this; default 0.5 (1 kn).
#pragma once

#include "autonomy_process/local_planner/rule_module.h"

namespace helmsman {

struct Rule12Config {
  SituationConfig situation;
  double phi_wind_unknown_rad = 0.0873;  // [rad] [0, 0.7854]
  double wind_min_mps = 0.5;             // [m/s] [0, 20]

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v(phi_wind_unknown_rad, "rule12.phi_wind_unknown_rad", 0.0, 0.7854, "rad",
      "wind within 5 deg of dead ahead or astern: the tack cannot be told, give way (rule 12(a)(iii))");
    v(wind_min_mps, "rule12.wind_min_mps", 0.0, 20.0, "m/s",
      "below 1 kn of wind there is no windward side: give way");
  }
  static Rule12Config from_params(const std::map<std::string, double>& params);
};

enum class Tack : int8_t { unknown = 0, port = 1, starboard = 2 };
const char* to_string(Tack t);

// The side the wind comes over for a sailing vessel heading heading_rad in
// the wind wind_mps (velocity of the air): port tack when it comes over the
// port side.
Tack tack_of(double heading_rad, const Vec2& wind_mps, const Rule12Config& cfg);

// Rule 12(a) (i)-(iii): true when own must keep out of the way of other.
bool rule12_own_gives_way(const ShipSnapshot& own, const ShipSnapshot& other, const Vec2& wind_mps,
                          const Rule12Config& cfg);

// What a rule-12 situation keeps (Situation::rule_state): the tacks at its
// start, which fixed the role.
struct Rule12State {
  Tack own_tack = Tack::unknown;
  Tack other_tack = Tack::unknown;
};

// An encounter rule (rule_module.h EncounterRule).
class Rule12Sailing : public EncounterRule {
 public:
  explicit Rule12Sailing(Rule12Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule12"; }
  const char* phrase(const Situation&) const override { return "sailing vessels"; }
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override;
  bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const override;
  void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
               BehaviorData& data) const override;
  const Rule12Config& config() const { return cfg_; }

 private:
  Rule12Config cfg_;
};

}  // namespace helmsman
