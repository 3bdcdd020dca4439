// Rule 9 (narrow channels), thesis ch. 4.2.4.3 "Regel 9", fig. 4.21.
//
// Rule text (COLREG 9(a)): a vessel proceeding along the course of a narrow
// channel or fairway keeps as near to the outer limit of the channel which
// lies on her starboard side as is safe and practicable. (9(b)-(d): sailing
// vessels, vessels under 20 m and fishing vessels shall not impede vessels
// that can navigate only inside the channel; see rule 18's lane_priority.)
//
// A whole-world module (module.h Module). Which route polygons are narrow
// channels, and how wide, is the framework's channel test
// (channel_geometry.h, config ChannelConfig, keys "rule09.*").
// For a narrow polygon a repulsive line joins the points halfway between
// each gate's left end (seen along travel) and its centre, so the ship is
// pushed into the starboard half; its range is strength_width_ratio x the
// mean gate width (fading at the middle of the starboard half); with
// measure_water x the narrower of the two chords (a mouth that opens into a
// basin would otherwise push past the middle of the starboard half at its
// narrow end, into the route bounds: the ship stopped there, case 5.1.4).
//
// Config (keys "rule09.*"): the channel test's (channel_geometry.h) and
//   strength_width_ratio [-] [0, 2]: range of the line; 0.5.
#pragma once

#include "autonomy_process/local_planner/channel_geometry.h"
#include "autonomy_process/local_planner/module.h"

#include <map>
#include <string>

namespace helmsman {

// The channel test's config (ChannelConfig) plus the line's range.
struct Rule09Config : ChannelConfig {
  double strength_width_ratio = 0.5;   // [-] [0, 2]

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    ChannelConfig::visit(v);  // the channel test's keys, rule09.*
    v(strength_width_ratio, "rule09.strength_width_ratio", 0.0, 2.0, "-",
      "range of the keep-to-starboard line = ratio mean gate width: it fades at the middle of the starboard "
      "half");
  }
  static Rule09Config from_params(const std::map<std::string, double>& params);
};
bool operator==(const Rule09Config& a, const Rule09Config& b);

class Rule09NarrowChannel : public Module {
 public:
  explicit Rule09NarrowChannel(Rule09Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule09"; }
  // One repulsive line per narrow route polygon.
  void process(const WorldView& world, BehaviorData& data) override;
  const Rule09Config& config() const { return cfg_; }

 private:
  Rule09Config cfg_;
};

}  // namespace helmsman
