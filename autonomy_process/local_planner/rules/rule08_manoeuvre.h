// Rule 8 (action to avoid collision): the manoeuvre of a give-way ship,
// thesis ch. 2.1.2 "Regel 8" (the thesis has no module for it: rules 7, 8
// and 16 are guidance the rule modules must follow; SPEC section 3). An
// extension against the defects the thesis measured (ch. 5.2, 6.1):
// manoeuvres started late, were sized by the reach of a potential (60 deg
// and 600 m off track where 320 m of passing distance were needed),
// returned late, and snaked.
//
// Rule text (COLREG 8): any action shall be taken in ample time (a); an
// alteration of course and/or speed shall be large enough to be readily
// apparent, a succession of small alterations should be avoided (b); with
// sea room, alteration of course alone may be most effective (c); action
// shall result in passing at a safe distance, its effectiveness checked
// until the other is finally past and clear (d); if necessary, slacken
// speed (e).
//
// One manoeuvre answers ALL give-way situations of own ship at once (case A
// of the thesis gives way to two ships). It is a small state machine, kept
// by the situation tracker:
//   none   -> alter   when a give-way situation exists: own turns from its
//             base course (the course to its next target when the manoeuvre
//             began) by the smallest alteration that passes every give-way
//             ship at d_pass (SituationConfig::d_pass_m) on the side its
//             rule demands (PassingDemand), without crossing ahead where
//             that is forbidden, without bringing any other ship closer than
//             it would come anyway, and staying inside the route. The
//             alteration is 0 (the base course is clear) or between
//             act_alteration_rad (readily apparent, 8(b)) plus
//             apparent_margin_rad (the heading held is the course only
//             within the heading-keeping accuracy) and max_alteration_rad,
//             in alteration_step_rad; a port alteration
//             of a costs as much as a starboard one of port_penalty x a
//             (starboard is the practice of rules 14, 15 and 17(c)). When
//             no alteration passes at d_pass (the other is closer already,
//             narrow water), the cheapest within 5 % of the best achievable
//             that does not hold own off its course more than hold_ratio
//             times as long as the quickest of those.
//             At full speed; at slow_speed_ratio (8(e)) only when that
//             passes at d_pass or 0.1 of it wider than full speed can, or
//             (nothing passing at d_pass) as wide within 5 % while the
//             full-speed leg would hold own off its course more than
//             hold_ratio times as long.
//   alter  -> resume  once the base course from here passes every give-way
//             ship at d_pass (for a mutual situation, rule 14, also should
//             the other return to its course): the offset that is needed
//             has been opened, own steers its base course again, parallel to
//             its track. Not while that is a turn to port and a ship own
//             stands on for (ManoeuvreDemand::stand_on) is on its port side
//             and still closing (17(c)): the leg is held until she is past.
//             Resumed, own's heading is not drawn to port of its base course
//             (by its goal, off to port once the leg has set it off its
//             track) while such a ship (one that has been on its port side
//             in this manoeuvre) would still close on that course or on the
//             course to its next target: port turns are forbidden then
//             (BehaviorData::turn_restrictions).
//   alter / resume -> re-planned when the present leg would pass a give-way
//             ship closer than d_cpa_max (the situation's start threshold:
//             20 % hysteresis against d_pass), or a new give-way situation
//             joins.
//   any    -> none    when no give-way situation is left (the rules end
//             them once past and clear, rule_module.h common_end()); the
//             combiner then steers back for the route (return to track).
// The prediction: own turns at omega_max to the course and accelerates at
// a_max (or decelerates at |a_min|) to the cruise speed min(v_max, upper
// speed limit of the other modules); other ships keep course and speed;
// the distance is measured to the other's give-way line (SPEC: l_pot = c
// l_other over the ship), so the movable line of the rules stays out of
// range; simulated until the range to every give-way ship opens with own
// steady on the leg (from then on the distances only grow), plus
// stand_on_line_s (the leg's length beyond; the route is checked that far).
// A leg that is back and steady on its base course by the end of the
// prediction, that course passing every demand at its resume distance,
// resolves the encounter too: a ship converging at a fine angle at own's
// speed along its course closes so slowly that the closest approach comes
// after t_max; the straight run's CPA is folded into the distances.
// When no leg passes at d_pass (narrow water, several ships) the leg in
// hand is kept while it holds what it held at first (within 0.1), and on
// re-planning unless another is better by 0.1 of d_pass (8(b): no
// succession of alterations).
// Output, once course or speed has been altered (a clear base course needs
// nothing): an attractive directed line (origin "rule08") from where the leg
// began (abreast of own where its turn onto the leg ends, leg_anchor_m())
// along its course, reaching stand_on_line_s of travel beyond the
// point where the ranges open, of strength attract_strength_lengths l_own;
// plus the upper speed limit of a slow manoeuvre.
//
// Config (keys "rule08.*" and "situation.*"): see Rule08Config.
#pragma once

#include "autonomy_process/local_planner/manoeuvre.h"
#include "autonomy_process/local_planner/rule_module.h"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct Rule08Config {
  SituationConfig situation;
  // [rad] [0.05, pi] largest alteration of course tried; 135 deg (beyond it
  // slowing down is the better answer). Rule 8(c), (e): a course change
  // alone comes before slowing; with 90 deg a ship crossing at 90 deg (the
  // stand-on vessel's 17(a)(ii) action) could only be run parallel to at
  // equal speed, and the manoeuvre slowed to half speed; a turn away that
  // puts her abaft the beam opens the range at full speed.
  double max_alteration_rad = 2.3562;
  // [rad] [0.01, 0.5] resolution of the alterations tried: 5 deg.
  double alteration_step_rad = 0.0873;
  // [rad] [0, 0.1] the smallest alteration tried is act_alteration_rad plus
  // this (the larger ones stay on the alteration_step_rad grid above
  // act_alteration_rad): 1 deg, about the heading-keeping accuracy of an
  // autopilot in calm water. Own steers the leg through the combiner, and
  // the heading it holds is the leg's course only within that accuracy: the
  // directed line pulls towards its end, so a cross-track offset the turn
  // leaves (3 m there: the predicted turn is not the steered one) bends
  // own's heading by offset / remaining length, and the other ships' fields
  // and the goal pull it too. Decided exactly at the readily apparent threshold, the
  // leg was not readily apparent in fact: a 30 deg leg of a 250 m ship held
  // 29.99 deg (deep_sea-b030-c300-k0.5-restricted, rule 8(b)).
  double apparent_margin_rad = 0.01745;
  // [-] [1, 10] a port alteration of a counts like a starboard one of
  // penalty x a (rules 12, 13, 18 prescribe no side).
  double port_penalty = 1.5;
  // [-] [0, 1] rule 8(e): when no alteration suffices at full speed, the
  // same at this fraction of the cruise speed; half speed.
  double slow_speed_ratio = 0.5;
  // [ship lengths] [0, 100] |c| of the directed line of the manoeuvre (as
  // rule10.attract_strength_lengths): stronger than the target's pull over
  // a plan step (200 m for a 40 m coaster).
  double attract_strength_lengths = 5.0;
  // [-] [0, 1] a leg resolves the encounter only when the ranges open
  // (LegPrediction::opens): back on the base course, or steady on the leg
  // with every range growing at least at this fraction of own's speed.
  // 0.25: own's relative course at least 14 deg off the line of sight (a
  // turn away from a ship crossing at 90 deg opens at 0.3 v); diverging
  // 8 deg from a ship of equal speed opens at 0.14 v, and own ran beside a
  // restricted vessel for 25 km (the geometry barely changes).
  double open_rate_frac = 0.25;
  // [-] [0, 10] re-planning during a manoeuvre, a leg whose alteration
  // differs from the present one by d costs change_penalty x d more (rule
  // 8(b): no succession of alterations; the present leg, still good
  // enough, is kept rather than swapped for a smaller one).
  double change_penalty = 1.5;
  // [-] [1, 100] the cheapest leg that passes every demand at d_pass is
  // taken unless it holds own off its course (until it turns back, or the
  // ranges open) longer than this many times the quickest such leg, plus a
  // turn out and back through its alteration: 2. Onto a course 5-10 deg off
  // that of a crossing ship of about own's speed, own ran beside her for
  // 300-1700 s while a larger alteration let her pass in a fraction of it.
  // When no leg passes at d_pass (she is inside it already), the same among
  // the legs near the best achievable score, and between the full-speed
  // and the slow leg (8(e)): the cheapest, 30 deg onto her very course at
  // 0.9 of own's speed, ran beside her for 1000 s.
  double hold_ratio = 2.0;
  // [-] [0, 20] rule 8(c), (e): when a course alteration passes, holding
  // the base course at v_cruise x j / steps (j = steps - 1 .. 1) is weighed
  // against it by the delay in reaching the next target (0, 1: not):
  // 2.5 m/s of 10. A stand-on ship's 17(a)(ii) turn to starboard for a ship
  // crossing from port with the goal beyond her track ran beside her for
  // 100-600 s; slowing lets her cross ahead.
  int slow_speed_steps = 4;

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v(max_alteration_rad, "rule08.max_alteration_rad", 0.05, 3.1416, "rad",
      "largest alteration of course a manoeuvre tries (beyond it, slow down): 135 deg, a turn away that puts "
      "the other abaft the beam comes before slowing (rule 8(c), (e)); 90 deg left a ship crossing at 90 deg "
      "parallel at equal speed");
    v(alteration_step_rad, "rule08.alteration_step_rad", 0.01, 0.5, "rad",
      "resolution of the alterations tried (5 deg)");
    v(apparent_margin_rad, "rule08.apparent_margin_rad", 0.0, 0.1, "rad",
      "the smallest alteration tried is situation.act_alteration_rad plus this (1 deg, about an autopilot's "
      "heading-keeping accuracy in calm water): the heading own holds on a leg differs from its course by that "
      "much (the line's pull from a cross-track offset, the other fields), and a leg decided at exactly the "
      "readily apparent threshold held 29.99 deg");
    v(port_penalty, "rule08.port_penalty", 1.0, 10.0, "-",
      "a port alteration of a counts like a starboard one of penalty x a (rules 12, 13, 18 prescribe no side)");
    v(slow_speed_ratio, "rule08.slow_speed_ratio", 0.0, 1.0, "-",
      "rule 8(e): no alteration suffices at full speed -> the same at this fraction of the cruise speed");
    v(open_rate_frac, "rule08.open_rate_frac", 0.0, 1.0, "-",
      "a leg resolves an encounter only when the ranges open: back on the base course, or steady on the leg "
      "with every range growing at >= this fraction of own's speed (alongside a ship of equal speed it barely "
      "grows)");
    v(change_penalty, "rule08.change_penalty", 0.0, 10.0, "-",
      "re-planning during a manoeuvre: a leg whose alteration differs from the present one by d costs penalty x"
      " d more (rule 8(b): no succession of alterations)");
    v(hold_ratio, "rule08.hold_ratio", 1.0, 100.0, "-",
      "the cheapest leg passing every give-way ship at d_pass is not taken if it keeps own off its course more "
      "than this many times as long as the quickest such leg (plus a turn out and back through its alteration):"
      " a course nearly parallel to a crossing ship of own's speed runs beside her; when none passes at d_pass, "
      "the same among the legs near the best achievable score, and for the full-speed leg against the slow one");
    v(slow_speed_steps, "rule08.slow_speed_steps", 0.0, 20.0, "speeds",
      "rule 8(c), (e): a passing course alteration is weighed against holding the base course at v_cruise x j /"
      " this (j = this - 1 .. 1) by the delay in reaching the next target; the reduction wins when the "
      "alteration's delay is more than hold_ratio times its own plus a turn out and back (0, 1: not weighed)");
    v(attract_strength_lengths, "rule08.attract_strength_lengths", 0.0, 100.0, "ship lengths",
      "|c| of the directed line along the manoeuvre's course");
  }
  static Rule08Config from_params(const std::map<std::string, double>& params);
};

// What to predict: own turns to `course_rad` and runs at `v_cruise_mps`;
// with `resume`, it turns back to `base_course_rad` as soon as that course
// (straight, constant velocities) would pass every demand at resume_m[i]
// and not cross ahead where that is forbidden, as the manoeuvre does.
struct LegQuery {
  double course_rad = 0.0;
  double base_course_rad = 0.0;
  double v_cruise_mps = 0.0;
  std::vector<double> required_m;  // per demand: the distance the score measures against
  bool resume = false;
  std::vector<double> resume_m;    // per demand (with resume)
  const std::vector<const ShipSnapshot*>* others = nullptr;  // ships that are no demand
  std::vector<double> others_required_m;                    // per other ship
  // With a target: when own could steer for it at v_target_mps, the course
  // from its predicted position passing every demand at free_m[i] (and not
  // ahead of one it must pass astern of), and when it would arrive
  // (LegPrediction::t_free_s, t_arrive_s). The prediction runs on until
  // then (t_max_s at most); its other outputs are for the leg as usual.
  std::optional<Vec2> target_m;
  double v_target_mps = 0.0;
  std::vector<double> free_m;  // per demand (with a target)
};

// Prediction of one manoeuvre leg.
struct LegPrediction {
  bool in_route = true;       // the hull stays inside the route polygons
  double score = std::numeric_limits<double>::infinity();  // min over ships of distance / required
  double t_open_s = 0.0;      // time until own is steady and every give-way range opens
  // The ranges open within the prediction (t_max_s). A leg on which they
  // never do (a course parallel to a ship of equal speed: the geometry
  // freezes, own runs alongside her) resolves nothing, however wide it passes.
  bool opens = false;
  double t_resume_s = -1.0;   // when it turned back to the base course (-1: not)
  std::vector<double> min_distance_m;  // per demand, to the other's give-way line
  std::vector<bool> crossed_ahead;     // per demand: own crossed its track ahead of it
  std::vector<double> others_min_distance_m;  // per other ship
  // With LegQuery::target_m: when the course to the target first passes
  // every demand (-1: not within t_max_s), and the arrival there: t_free_s,
  // the straight run from there at v_target_mps, and the time lost speeding
  // up to it (never free within t_max_s: t_max_s plus that run, or
  // infinite, not predicted, when own is then held ahead of a ship it must
  // pass astern of, its target beyond her track).
  double t_free_s = -1.0;
  double t_arrive_s = std::numeric_limits<double>::infinity();
};

// Predicts a leg (see the file comment): own at omega_max, a_max / |a_min|;
// the others at constant velocity, a mutual demand's other also as if on
// the reciprocal of the base course (it may return to its course any time);
// until own is steady and every demand's range opens, plus stand_on_line_s.
LegPrediction predict_leg(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, const LegQuery& q,
                          const Rule08Config& cfg);

// Where a leg on `course_rad` begins: abreast of own on the line own is on
// once it has turned from its heading to that course at omega_max, at its
// present speed (the prediction's turn). The manoeuvre's directed line is
// laid from there, so that it pulls own along the course once the turn is
// done rather than across it (rule 8(b): no succession of alterations).
Vec2 leg_anchor_m(const ShipSnapshot& own, double course_rad, double omega_max_radps);

// The manoeuvre rule (manoeuvre.h ManoeuvreRule).
class Rule08Manoeuvre : public ManoeuvreRule {
 public:
  explicit Rule08Manoeuvre(Rule08Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule08"; }
  // One cycle: updates the manoeuvre for the give-way `demands` (empty:
  // none) and adds its line and speed limit to `data`. data.v_upper_mps
  // (the other modules' limit) sets the cruise speed of the prediction.
  void process(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, BehaviorData& data) override;
  const ManoeuvreState& state() const override { return state_; }
  const Rule08Config& config() const { return cfg_; }
  void clear() override { state_ = {}; }

  // Hysteresis of the choice between legs, in units of the score (predicted
  // distance / required distance, 1 = passes at the required distance):
  // When no leg passes at d_pass, a new leg replaces the one in hand, and a
  // slow leg a full-speed one, only when it scores this much more; a leg that
  // was only the best achievable is kept while it holds what it held at its
  // first check less this. 0.1 of d_pass: about one alteration step's worth
  // of passing distance, so that no new "best" is taken every cycle (rule
  // 8(b): no succession of alterations).
  static constexpr double kScoreHysteresis = 0.1;
  // When no leg passes at d_pass: the cheapest leg scoring at least this
  // fraction of the best achievable score is taken (the alteration that is
  // needed, not the largest that scores a little better).
  static constexpr double kNearBestFrac = 0.95;
  // Ships that are no demand must not come closer than on the base course:
  // their required distance is this fraction of that distance (just below
  // it, so that the base course itself scores at least 1 for them).
  static constexpr double kOthersNoCloserRatio = 0.999;

 private:
  struct Candidate {
    double alteration;  // [rad] signed, < 0 to starboard
    double cost;        // [rad] alteration, penalties included
  };
  struct LegChoice {
    bool found = false;     // some leg stays inside the route
    bool feasible = false;  // it passes every demand at d_pass and opens
    double alteration = 0.0, speed = 0.0, score = -1.0, t_open = 0.0;
    std::vector<double> min_m;
    bool opens = false;
    double hold_s = 0.0;  // off its course: until it turns back, or the ranges open
  };
  // The re-plan in stages: the query (required distances, the other ships'
  // distances on the base course), the candidate alterations by cost, the
  // search at one speed ratio, keeping the present leg when nothing passes
  // at d_pass, and starting the chosen leg.
  void plan(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, double v_cruise);
  LegQuery plan_query(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, double base,
                      double v_cruise, const std::vector<const ShipSnapshot*>& others) const;
  std::vector<Candidate> plan_candidates(bool port_ok, bool starboard_ok) const;
  LegChoice search_legs(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                        const std::vector<Candidate>& cands, LegQuery& q, double v_cruise, double ratio) const;
  // True (and the state updated) when the present leg is kept.
  bool keep_present_leg(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, const LegQuery& q,
                        double v_cruise, const LegChoice& best);
  void start_leg(const WorldView& world, double base, double v_cruise, const LegChoice& best);
  // Own's delay in reaching its next target on a leg (alteration, speed
  // ratio; turning for the target once its course passes every demand at
  // d_pass) against the straight run at cruise speed.
  // freed (when given): whether the course to the target frees within the
  // prediction.
  double arrival_s(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, const LegQuery& q,
                   double v_cruise, double alteration, double ratio, bool* freed = nullptr) const;
  // The full-speed leg `full` passes: the base course held at a reduced
  // speed (v_cruise x j / slow_speed_steps, j = steps - 1 .. 1) that passes
  // too and delays own's arrival least, if that beats `full` by the margin
  // plan() states (not found: none). When `full` never frees own's course
  // to the target (held ahead of her), its alteration at a reduced speed
  // first, then the base course.
  LegChoice quicker_leg(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, LegQuery q,
                        double v_cruise, const LegChoice& full) const;
  // True when, own steady on its base course or on the course to its next
  // target, the range to a ship it stands on for (ManoeuvreDemand::stand_on)
  // that has been on its port side in this manoeuvre
  // (ManoeuvreState::port_stand_on) would close.
  bool port_ship_closes_on_return(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                                double v_cruise) const;
  // 17(c): no turn to port of the base course while such a ship would close
  // on it (a TurnRestriction in `data`, see the file comment).
  void hold_port_of_base(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, double v_cruise,
                         BehaviorData& data) const;
  // Per demand: d_pass plus the swing of turning back through the
  // alteration at speed v (where the prediction resumes the base course).
  std::vector<double> resume_distances(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                                       double alteration_rad, double v_mps) const;

  Rule08Config cfg_;
  ManoeuvreState state_;
};

}  // namespace helmsman
