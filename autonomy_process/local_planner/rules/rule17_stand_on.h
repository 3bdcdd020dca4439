// Rule 17 (action by the stand-on vessel; the last-moment manoeuvre),
// thesis ch. 4.2.4.3 "Regel 17", alg. 7, eq. 4.17-4.19, fig. 4.28.
//
// Rule text (COLREG 17): the stand-on vessel keeps her course and speed
// (17(a)(i), done by the stand-on processing of rules 12-15 and 18). She may
// act as soon as the give-way vessel is apparently not taking appropriate
// action, and shall act when collision cannot be avoided by the give-way
// vessel alone (17(a)(ii), (b)). In a crossing situation she shall not alter
// course to port for a vessel on her own port side (17(c)).
//
// A layer on top of the encounter situations, for any vessel types and
// regardless of right of way (the tracker runs it for every other ship with
// which own is not already giving way). Start: d < d_max (eq. 4.12),
// approaching, and
//   d_cpa < max(l_own, w_own) + max(l_other, w_other) + d_safety  (eq. 4.17)
//   |x_cpa,own - x_own| <= k r,  r = v_own / omega_max            (eq. 4.18-4.19)
// (the first limited by the sea room of a narrow channel, SituationConfig::
// sea_room_m, where ships pass that close in the normal course of things).
// The second test is v_own t_cpa <= k v_own / omega_max, i.e. t_cpa <= k /
// omega_max; that form is used so that a stopped own ship is covered too.
// The role of the situation is give way (own acts).
// End: common end, or the range opens (the closest point has passed).
// Processing, alg. 7 (all repulsive lines, strength = max(give-way range,
// range_distance_ratio x distance)):
//  both power-driven and crossing (rule 15 geometry):
//   1 same general direction: line along the other's heading (its track);
//   2 opposite: movable line across the other's heading through its bow;
//  else:
//   3 the other moves away (port and heading to port, or starboard and to
//     starboard): movable line over the other ship;
//   4 courses within phi_same_course: line along the other's track;
//   5 x_aux (other's heading line meets the line d_side to port of own)
//     ahead of own: lines own + port offset -> x_aux -> other;
//   6 otherwise: line from own + port offset to the other ship.
// 17(c) guard: for another ship on own's port side no line may push own to
// port at its position; such a line is replaced by a wall d_side to port of
// own along its heading (pushes to starboard only).
//
// Config (keys "rule17.*", "rule15.phi_threshold_rad",
// "rule13.abaft_beam_rad", "situation.*"):
//   d_safety_sizes [sizes] [0, 20]: d_safety of eq. 4.17; default 1.
//   turn_time_factor [-] [0.1, 20]: k of eq. 4.19; default 2 (thesis 1 passed
//     too close, ch. 5.1.11).
//   phi_same_course_rad [rad] [0, pi/2]: alg. 7 case 4; default 15 deg.
//   range_distance_ratio [-] [1, 10]: line range vs distance; default 1.5.
//   not_acting_* and manoeuvre: see Rule17Config.
//
// Beyond the thesis (its stand-on ship acted only at the last moment, and at
// sea scale the alg. 7 lines made a 150 m ship reverse its heading 7 times
// and swing its speed between 3 and 5 m/s):
// - 17(a)(ii) start (start_not_acting): own stands on for the other (a
//   stand-on encounter), the other has had the time to act and to show it
//   (the situation is not_acting_turns x act_alteration / omega_max old:
//   the time for a readily apparent alteration, three times over: to react,
//   to turn, to be seen on radar), has not altered her course by
//   not_acting_course_rad nor her speed by not_acting_speed_frac since the
//   situation began, the risk is still there (d_cpa < d_cpa_max) and
//   t_cpa < not_acting_time_factor x (act_alteration / omega_max + d_cpa_max
//   / (v sin act_alteration)): the time she would need herself for a
//   readily apparent alteration that opens d_cpa_max (own's manoeuvrability
//   stands for hers). From then on she alone can no longer resolve it with
//   a readily apparent alteration. 150 m ships at 10 kn with d_cpa_max 1 NM:
//   52 + 720 = 772 s (1.5 NM at a 90 deg crossing); 40 m craft at 10 m/s:
//   6.5 + 36 = 43 s, but only 20 s after the situation began.
// - manoeuvre = 1: the 17(a)(ii) action is ONE rule-8 manoeuvre
//   (rules/rule08_manoeuvre.h, fed by the situation tracker): an alteration
//   that passes the other at d_pass, never to port for a ship on own's port
//   side (17(c)), at full speed unless no course alone suffices, one leg out
//   and one back; the situation then ends once past and clear (common end),
//   not when the range first opens (which ended the action mid-turn and
//   started it again: the snaking). 0: the alg. 7 lines (thesis). The
//   17(b) action at the last moment keeps the alg. 7 lines: there no leg
//   passes at d_pass any more, and the best achievable one was a 130 deg
//   turn that took the thesis's 5.1.11 ship 100 s off its track.
#pragma once

#include "autonomy_process/local_planner/rule_module.h"

#include <string>

namespace helmsman {

struct Rule17Config {
  SituationConfig situation;
  double d_safety_sizes = 1.0;         // [sizes] [0, 20]
  double turn_time_factor = 2.0;       // [-] [0.1, 20]
  double phi_same_course_rad = 0.2618; // [rad] [0, 1.5708]
  // [-] [1, 10] strength = range of the alg. 7 lines: max(give-way range,
  // ratio x present distance), so that they reach own at once however
  // late the action starts (at t_cpa = 20 s two 10 m/s ships are 340 m
  // apart, beyond the give-way range).
  double range_distance_ratio = 1.5;
  // [-] [0, 20] 17(a)(ii): the other has had her chance once the stand-on
  // situation is this many times act_alteration / omega_max old (see above).
  double not_acting_turns = 3.0;
  // [-] [0, 10] 17(a)(ii) once t_cpa < factor x her time for a readily
  // apparent alteration that opens d_cpa_max; 0 disables 17(a)(ii).
  double not_acting_time_factor = 1.0;
  // [rad] [0, pi/2] she counts as acting once her course differs by this
  // from its value at the situation's start (10 deg) ...
  double not_acting_course_rad = 0.1745;
  // [-] [0, 1] ... or her speed by this fraction of it.
  double not_acting_speed_frac = 0.25;
  // [0/1] 1: the 17(a)(ii) action is one rule-8 manoeuvre; 0: alg. 7
  // lines (thesis), as for 17(b) always.
  bool manoeuvre = true;
  double phi_head_on_rad = 0.2618;     // [rad] rule15.phi_threshold_rad
  double abaft_beam_rad = 0.3927;      // [rad] rule13.abaft_beam_rad

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v(d_safety_sizes, "rule17.d_safety_sizes", 0.0, 20.0, "sizes",
      "eq. 4.17 d_cpa < size_own + size_other + d_safety, d_safety = k sizes: the hulls would pass within one "
      "more pair of ship sizes");
    v(turn_time_factor, "rule17.turn_time_factor", 0.1, 20.0, "-",
      "eq. 4.19 |x_cpa,own - x_own| <= k v / omega_max, i.e. t_cpa <= k / omega_max: room for a full-rudder "
      "turn of k rad (1 = thesis, passed too close)");
    v(range_distance_ratio, "rule17.range_distance_ratio", 1.0, 10.0, "-",
      "range of the alg. 7 lines = max(give-way range, ratio x distance): they reach own at once, however late "
      "the action starts");
    v(not_acting_turns, "rule17.not_acting_turns", 0.0, 20.0, "-",
      "17(a)(ii) only once the stand-on situation is k x act_alteration / omega_max old: time for her to react,"
      " to alter 30 deg and to be seen doing it (157 s for 150 m ships, 20 s for 40 m craft)");
    v(not_acting_time_factor, "rule17.not_acting_time_factor", 0.0, 10.0, "-",
      "17(a)(ii) once t_cpa < k x (act_alteration / omega_max + d_cpa_max / (v sin act_alteration)), her own "
      "time for a readily apparent alteration that opens d_cpa_max (772 s for 150 m ships at 10 kn, 43 s for 40"
      " m craft); 0 disables 17(a)(ii)");
    v(not_acting_course_rad, "rule17.not_acting_course_rad", 0.0, 1.5708, "rad",
      "17(a)(ii): she has acted once her course differs by 10 deg from its value at the situation's start ...");
    v(not_acting_speed_frac, "rule17.not_acting_speed_frac", 0.0, 1.0, "-", "... or her speed by this fraction");
    v(manoeuvre, "rule17.manoeuvre", 0.0, 1.0, "0/1",
      "1: the stand-on vessel's 17(a)(ii) action is one rule-8 manoeuvre (one leg out, one back, never to port "
      "for a ship on own's port side); 0: alg. 7 lines (thesis, and always for 17(b))");
    v(phi_same_course_rad, "rule17.phi_same_course_rad", 0.0, 1.5708, "rad",
      "alg. 7 case 4: courses within 15 deg count as the same course");
  }
  static Rule17Config from_params(const std::map<std::string, double>& params);
};

// [m] eq. 4.17 threshold: max(l_own, w_own) + max(l_other, w_other) + d_safety.
double rule17_d_cpa_limit_m(const ShipSnapshot& own, const ShipSnapshot& other, const Rule17Config& cfg);

// What a rule-17 situation keeps (Situation::rule_state).
struct Rule17State {
  enum class Start : int8_t { last_moment, not_acting };
  Start start = Start::last_moment;  // 17(b), or 17(a)(ii)
  int alg7_case = 0;                 // alg. 7 case (1..6) of the last process(), 0 before
};

// The last-moment rule (rule_module.h LastMomentRule).
class Rule17StandOn : public LastMomentRule {
 public:
  explicit Rule17StandOn(Rule17Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule17"; }
  const char* phrase(const Situation&) const override { return "last-moment action for"; }
  const char* clause(const Situation& s) const override;
  // 17(b) (eq. 4.17-4.19); Rule17State::start = last_moment.
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override;
  // 17(a)(ii) (see above) for the stand-on encounter `stand_on`, the other's
  // heading and speed when it began; Rule17State::start = not_acting; *why says why.
  std::optional<Situation> start_not_acting(const WorldView& world, const ShipSnapshot& other,
                                            const Situation& stand_on, double other_heading0_rad,
                                            double other_speed0_mps, std::string* why) const override;
  // [s] t_cpa below which 17(a)(ii) applies (infinite: cannot move or turn):
  // rule17_not_acting_tcpa_s (rules/rule17_not_acting_time.h), the function
  // the encounter sweep's stand-on expectation uses too.
  double not_acting_tcpa_s(const WorldView& world, const ShipSnapshot& other) const;
  // [s] how old a stand-on situation must be before 17(a)(ii).
  double not_acting_wait_s(const WorldView& world) const;
  // True when `s` is acted on by the rule-8 manoeuvre (a 17(a)(ii) action
  // with `manoeuvre` set), false for the alg. 7 lines.
  bool by_manoeuvre(const Situation& s) const override;
  // A 17(a)(ii) action (by_manoeuvre) lasts until past and clear; "left
  // behind" (the range no longer closes with own ahead of her) ends it only
  // when the range would not close again with own back on the course to its
  // next target: turned away from a faster ship coming up from astern, the
  // range stops closing for a while, and ending then brought own back
  // towards her and 17(b) on and off every few seconds.
  bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const override;
  // True when own, at its present speed on the course to its next target,
  // would close the range to `other` again.
  static bool closes_on_passage(const WorldView& world, const ShipSnapshot& other);
  // Rule17State::alg7_case receives the alg. 7 case (1..6) used this cycle.
  void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
               BehaviorData& data) const override;
  const Rule17Config& config() const { return cfg_; }

 private:
  Rule17Config cfg_;
};

}  // namespace helmsman
