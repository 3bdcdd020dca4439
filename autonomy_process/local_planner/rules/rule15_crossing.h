// Rule 15 (crossing situation), thesis ch. 4.2.4.3 "Regel 15", fig. 4.27.
//
// Rule text (COLREG 15): when two power-driven vessels are crossing so as to
// involve risk of collision, the vessel which has the other on her own
// starboard side keeps out of the way and shall, if the circumstances admit,
// avoid crossing ahead of the other vessel.
//
// Applies to two power-driven vessels (power_driven_pair()). Start: outside
// the head-on cone (|norm(psi_own - norm(psi_other + pi))| >= phi_threshold),
// neither ship more than 22.5 deg abaft the other's beam (that is rule 13's
// sector), common start (eq. 4.12-4.16). Role, fixed for the situation:
//  - other on own's starboard side (or dead ahead): give way, pass astern;
//  - other on own's port side and own on the other's starboard side: stand on;
//  - other on own's port side and own on its port side (neither has the other
//    to starboard) or the other stopped: give way without a side (doubt).
// End: common end; the early "past and clear" end of a give-way ship also
// needs the course to the target to pass astern of the other.
// Processing, give way: helper point x_aux = intersection of the other's
// heading line with the line d_side to port of own along own heading; two
// repulsive lines (own + port offset -> x_aux) and (other -> x_aux) fence off
// the water ahead of the other, so own turns to starboard and passes astern.
// The port-offset line is the one at the situation's start (side anchor and
// start heading), fixed in the world: drawn from own's present pose it turns
// with own and keeps pushing it round. When x_aux does not lie ahead of both
// ships the generic give-way is used.
// A give-way ship with the other abeam or abaft her starboard beam (a
// faster ship coming up from the starboard quarter on a course converging
// from starboard, within rule 15's sector): an alteration to starboard
// would turn towards her, and from there a ship crossing ahead at a fine
// angle and a higher speed can only be passed astern by turning across her
// bow. The seamanlike action is a substantial, readily apparent alteration
// away, to port, that lets her pass ahead (the same practice rule 19(d)(ii)
// makes a rule in fog: no alteration towards a ship abeam or abaft the
// beam); a clear reduction of speed only when no course change opens the
// passing (the rule-8 manoeuvre's 8(e) fallback). So such a situation
// demands a port alteration (PassingDemand::port_only, still not crossing
// ahead of her), and its fences follow that side: the give-way line over
// her and the line on her track ahead of her, no port-offset line (that
// pushes to starboard and fought the manoeuvre's port turn). "Abeam" is
// rule 19's sector (rule19.abeam_sector_rad, 10 deg about the beam), fixed
// at the situation's start.
// Stand on: directed line along own heading.
//
// Config (keys "rule15.*", "rule13.abaft_beam_rad", "situation.*"):
//   phi_threshold_rad [rad] [0, 1]: head-on cone excluded; default 15 deg,
//     equal to rule 14's so that no geometry falls between the two.
//   abaft_beam_rad [rad]: 22.5 deg, shared with rule 13.
//   abeam_sector_rad [rad]: 10 deg, shared with rule 19 (rule19.abeam_sector_rad).
#pragma once

#include "autonomy_process/local_planner/rule_module.h"

namespace helmsman {

struct Rule15Config {
  SituationConfig situation;
  double phi_threshold_rad = 0.2618;  // [rad] [0, 1]
  double abaft_beam_rad = 0.3927;     // [rad] [0, 1.5708] (rule13.abaft_beam_rad)
  double abeam_sector_rad = 0.1745;   // [rad] [0, 0.7854] (rule19.abeam_sector_rad)

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v(phi_threshold_rad, "rule15.phi_threshold_rad", 0.0, 1.0, "rad",
      "crossing only outside this reciprocal cone; keep equal to rule14.phi_threshold_rad so no geometry falls "
      "between");
  }
  static Rule15Config from_params(const std::map<std::string, double>& params);
};

// Crossing geometry of ch. 4.2.4.3 (no risk or type test).
struct CrossingGeometry {
  bool crossing = false;            // outside the head-on cone, neither abaft the other's beam
  bool other_on_starboard = false;  // other's bearing from own bow <= 0
  bool own_on_others_starboard = false;
};
CrossingGeometry crossing_geometry(const ShipSnapshot& own, const ShipSnapshot& other,
                                   double phi_threshold_rad, double abaft_beam_rad);

// x_aux of fig. 4.27: where the other's heading line meets the line through
// `anchor_m` along `heading0_rad` (own's port offset line at the start);
// none unless it lies ahead of own's present position along that line and
// ahead of the other ship.
std::optional<Vec2> crossing_helper_point(const ShipSnapshot& own, const ShipSnapshot& other,
                                          const Vec2& anchor_m, double heading0_rad);

// What a give-way rule-15 situation keeps (Situation::rule_state).
struct Rule15State {
  // true: the other on the starboard side, pass astern of her (helper-point
  // lines); false: doubt, the generic give-way.
  bool pass_astern = false;
  // With pass_astern: she was abeam or abaft the starboard beam at the
  // start; alter to port, away from her (see the file comment).
  bool turn_away = false;
};
// True for a give-way situation that passes astern (Rule15State).
bool rule15_passes_astern(const Situation& s);

// The give-way fields of a crossing (see the file comment): with
// pass_astern the fences of fig. 4.27a that leave the way open only astern
// of the other (turn_away: her give-way line and her track ahead, no
// port-offset line); else, or when her track does not cross ahead of both,
// the generic give-way (add_give_way()). Rule 18 uses the same for a ship
// forward of own's starboard beam.
void add_give_way_astern(const char* tag, const WorldView& world, const ShipSnapshot& other, const Situation& s,
                         const SituationConfig& sc, bool pass_astern, bool turn_away, BehaviorData& data);

// An encounter rule (rule_module.h EncounterRule).
class Rule15Crossing : public EncounterRule {
 public:

  explicit Rule15Crossing(Rule15Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule15"; }
  const char* phrase(const Situation&) const override { return "crossing with"; }
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override;
  bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const override;
  void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
               BehaviorData& data) const override;
  // Pass astern (other on starboard): starboard only, never ahead of it.
  PassingDemand passing_demand(const WorldView& world, const ShipSnapshot& other,
                               const Situation& s) const override;
  const Rule15Config& config() const { return cfg_; }

 private:
  Rule15Config cfg_;
};

}  // namespace helmsman
