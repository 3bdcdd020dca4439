// Rule 13 (overtaking), thesis ch. 4.2.4.3 "Regel 13".
//
// Rule text (COLREG 13): notwithstanding rules 4-18, any vessel overtaking
// another keeps out of the way of the vessel being overtaken. A vessel is
// overtaking when coming up with another from a direction more than 22.5 deg
// abaft her beam (bearing of the overtaker from the other's heading in
// [112.5, 247.5] deg). In doubt she assumes she is overtaking; a later change
// of bearing does not make her a crossing vessel until she is past and clear.
//
// Applies to any vessel types (so the tracker tries it first). Two cases:
//  - own overtakes: own lies in the other's astern sector, own is faster and
//    the common start holds (eq. 4.12-4.16) -> give way (thesis);
//  - own is being overtaken (missed by the thesis): the other lies in own's
//    astern sector, is faster, common start -> stand on (keep course and
//    speed, rule 17(a)(i)).
// End: common end, its "left behind" asking the way back to pass her at
// d_pass as 13(d) below (overtaken: only past and clear, since it is ahead
// of the overtaker from the start); also when far apart (beyond d_max and opening); for the
// overtaker also when it became slower and lies d_ofs behind the other along
// the other's heading (gave up), or when it is past and clear: d_ofs ahead
// along the other's heading, beyond d_cpa_max and still faster, the way
// back to the target passing her at d_pass (13(d));
// for the overtaken also when the overtaker is d_ofs ahead along own heading
// and the range opens (passed).
// Processing: give way -> movable line over the other (+ starboard bias:
// overtake leaving it to port); stand on -> directed line along own heading.
//
// Config (keys "rule13.*" and "situation.*"):
//   abaft_beam_rad [rad] [0, pi/2]: 22.5 deg (COLREG, thesis fig. 2.1).
#pragma once

#include "autonomy_process/local_planner/rule_module.h"

namespace helmsman {

struct Rule13Config {
  SituationConfig situation;
  double abaft_beam_rad = 0.3927;  // [rad] [0, 1.5708] 22.5 deg

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v(abaft_beam_rad, "rule13.abaft_beam_rad", 0.0, 1.5708, "rad",
      "COLREG 13(b): overtaking when coming up from more than 22.5 deg abaft the beam");
  }
  static Rule13Config from_params(const std::map<std::string, double>& params);
};

// Geometry and speed of rule 13 (no risk test): `overtaker` lies more than
// abaft_beam_rad abaft `overtaken`'s beam and is the faster of the two.
bool is_overtaking(const ShipSnapshot& overtaker, const ShipSnapshot& overtaken, double abaft_beam_rad);

// An encounter rule (rule_module.h EncounterRule).
class Rule13Overtaking : public EncounterRule {
 public:
  explicit Rule13Overtaking(Rule13Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule13"; }
  const char* phrase(const Situation& s) const override {
    return s.role == Role::stand_on ? "being overtaken by" : "overtaking";
  }
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override;
  bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const override;
  void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
               BehaviorData& data) const override;
  const Rule13Config& config() const { return cfg_; }

 private:
  Rule13Config cfg_;
};

}  // namespace helmsman
