// Rule 18 (responsibilities between vessels), thesis ch. 4.2.4.3
// "Regel 18", table 2.1, fig. 4.25.
//
// Rule text (COLREG 18): except where rules 9, 10 and 13 otherwise require,
// a power-driven vessel keeps out of the way of a vessel not under command,
// one restricted in her ability to manoeuvre, one engaged in fishing and a
// sailing vessel; a sailing vessel keeps out of the way of NUC, restricted
// and fishing vessels; a fishing vessel of NUC and restricted ones (table
// 2.1). Any vessel other than NUC or restricted avoids impeding a vessel
// constrained by her draught (18(d)), which itself is power-driven.
//
// Applies when the two types differ. Start: common start (eq. 4.12-4.16);
// role from gives_way_to() (table 2.1 plus the draught row); a pair the table
// does not order (restricted vs not under command) gives way (doubt).
// Rules 9 and 10 "otherwise require": with lane_priority, a power-driven own
// ship in a narrow channel (rule 9 test) or following a TSA lane stands on
// against sailing and fishing vessels, which shall not impede it (9(b,c),
// 10(i,j)). Rule 13 precedes this rule in the tracker.
// End: common end. Processing as rule 12: give way -> movable line over the
// other (+ starboard bias); stand on -> directed line along own heading.
// Passing demand of the give-way manoeuvre (rule 8): with the other forward
// of own's starboard beam at the start, under way and crossing (rule 15's
// geometry: outside the head-on cone, neither abaft the other's beam),
// alter to starboard and pass astern of her, as rule 15(a) asks of a
// power-driven pair: the fields say the same, and a port leg (running
// parallel to her course, the cheapest by cost when she converges at a
// fine angle) fought them and was replaced mid-manoeuvre by a starboard
// one. The fields are then rule 15's pass-astern fences (fig. 4.27a,
// add_give_way_astern()): the starboard bias line from her to own's port
// side lay along the track of a large starboard alteration, and own
// stopped inside its reach. Forward of the port beam, crossing and
// converging (her course at most 90 deg + rule19.abeam_sector_rad off
// own's): pass astern of her too, either side. A starboard leg ran
// alongside her (own 25 km beside a restricted vessel at sea scale) and
// crossed ahead of her on resuming; passing astern of her leaves her to
// starboard, so the fields are her give-way line alone, without the bias
// fence to own's port side (it fought the port leg: snaking). Else no side
// is prescribed (starboard preferred) and the fields are rule 12's.
//
// Config (keys "rule18.*", "rule09.*" for the channel test, "situation.*"):
//   lane_priority [0/1]: default 1.
//   lane_angle_rad [rad] [0, pi/2]: following a lane = heading within this of
//     the lane direction; default 45 deg.
#pragma once

#include "autonomy_process/local_planner/channel_geometry.h"
#include "autonomy_process/local_planner/rule_module.h"

namespace helmsman {

struct Rule18Config {
  SituationConfig situation;
  ChannelConfig narrow;         // narrow-channel test of rule 9 (channel_geometry.h)
  bool lane_priority = true;    // [0/1]
  double lane_angle_rad = 0.7854;  // [rad] [0, 1.5708]
  // The crossing test of the pass-astern demand (crossing_geometry()), read
  // from the keys that declare them: rule15.phi_threshold_rad (head-on
  // cone), rule13.abaft_beam_rad, and rule19.abeam_sector_rad (a course
  // "at right angles" to own's, for a ship converging from port).
  double phi_threshold_rad = 0.2618;  // [rad] [0, 1]
  double abaft_beam_rad = 0.3927;     // [rad] [0, 1.5708]
  double abeam_sector_rad = 0.1745;   // [rad] [0, 0.7854]

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v.nested(narrow);
    v(lane_priority, "rule18.lane_priority", 0.0, 1.0, "0/1",
      "rules 9(b,c), 10(i,j): a power-driven own ship in a narrow channel or following a TSA lane stands on "
      "against sailing and fishing vessels");
    v(lane_angle_rad, "rule18.lane_angle_rad", 0.0, 1.5708, "rad",
      "following a TSA lane: heading within 45 deg of the lane direction");
  }
  static Rule18Config from_params(const std::map<std::string, double>& params);
};

// What a rule-18 situation keeps: the passing demand fixed at its start
// (see above).
struct Rule18State {
  bool pass_astern = false;  // crossing from forward of the beam: never cross ahead of her
  bool starboard = false;    // ... from the starboard side: starboard only, rule 15's fences
};

// Table 2.1 (+ rule 18(d)): true when a vessel of type `a` keeps out of the
// way of one of type `b`. False for equal types.
bool gives_way_to(VesselType a, VesselType b);

// An encounter rule (rule_module.h EncounterRule).
class Rule18Responsibilities : public EncounterRule {
 public:
  explicit Rule18Responsibilities(Rule18Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule18"; }
  const char* phrase(const Situation&) const override { return "responsibilities towards"; }
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override;
  bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const override;
  void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
               BehaviorData& data) const override;
  PassingDemand passing_demand(const WorldView& world, const ShipSnapshot& other,
                               const Situation& s) const override;
  const Rule18Config& config() const { return cfg_; }

 private:
  Rule18Config cfg_;
};

}  // namespace helmsman
