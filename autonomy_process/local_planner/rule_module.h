// The per-other-ship rule contract (EncounterRule; thesis ch. 4.2.4.3,
// alg. 4; SPEC section 3), its variants for ships not in sight
// (VisibilityRule, rule 19) and for the stand-on vessel's last-moment
// action (LastMomentRule, rule 17), and what the encounter rules 12, 13,
// 14, 15, 17 and 18 share:
// the common start test (eq. 4.12-4.16), the common end test (fig. 4.24),
// the give-way and stand-on processing, and their configuration.
//
// An EncounterRule is a pure function of the world and one other ship; the
// state machine (no situation <-> situation, alg. 4) lives in
// situation_tracker.h, which owns at most one encounter situation per other
// ship plus the rule-17 layer.
//
// Sizes: every distance threshold is given in "sizes", the sum of the two
// ships' sizes max(length, beam) (the form of eq. 4.17), so that the same
// configuration fits 20 m craft and 150 m ships; times are in seconds, so
// that distances derived from speeds grow with speed.
//
// World anchoring: what a situation draws "to own's port side" or "along
// own's course" uses own's pose when the situation STARTED (kept in
// Situation::side_anchor_m, start_course_rad), not its present pose. Rebuilt every cycle from the
// present pose (as the thesis describes) such a source rides along with the
// ship and turns with it, so its push never fades: in closed loop the
// head-on case 5.1.9 made a full round turn and a stand-on ship kept the
// course of its last-moment evasion.
#pragma once

#include "autonomy_process/local_planner/behavior.h"
#include "autonomy_process/local_planner/channel_geometry.h"
#include "autonomy_process/local_planner/cpa.h"
#include "autonomy_process/local_planner/world_view.h"

#include <algorithm>
#include <any>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

// [m] size of a ship for distance thresholds: max(length, beam) (eq. 4.17).
inline double ship_size_m(const ShipSnapshot& s) { return std::max(s.length_m, s.beam_m); }

// The own vessel class; VesselClass{} when the world view has none.
const VesselClass& own_class_or_default(const WorldView& world);

// Rules 14 and 15 bind two power-driven vessels. Two vessels of the same
// other non-sailing type (two fishing vessels, two restricted ones...) have
// no rule-18 order between them; both are under power, so they follow the
// power-driven steering rules as well (COLREG rule 3(b)).
inline bool power_driven_pair(VesselType own, VesselType other) {
  return own == other && own != VesselType::sailing;
}

// Shared tunables of the encounter rules, keys "situation.<field>".
struct SituationConfig {
  // [s] [10, 7200] eq. 4.12: only ships closer than d_max = (v_own + v_other)
  // t_max are considered. An outer bound only: when a situation starts is
  // decided by the time own needs to manoeuvre (act_time_s). 30 min: two
  // 10 kn ships are seen from 10 NM.
  double t_max_s = 1800.0;
  // [sizes] [0.5, 50] risk of collision when d_cpa < d_cpa_max = k (size_own
  // + size_other): two 30 m craft 180 m (6 lengths), two 150 m ships 900 m
  // (0.5 NM, a coastal CPA limit; 6-8 for the open ocean). 4 sizes made
  // the thesis-scale ships pass at ~10 lengths (d_pass 290 m for 30 m),
  // three times what the thesis's expected paths show, and kept them off
  // goals beside another's track (5.1.8, 5.1.15).
  double d_cpa_max_sizes = 3.0;
  // [m] [0, 20000] open water, deep-sea ships: own ships at least
  // deep_sea_length_m long keep d_cpa_max at least this (1 NM, the CPA limit
  // deep-sea masters set in open water when sea room allows). With 3 sizes
  // alone two 150 m ships passed 0.5 NM apart (0.4 NM astern in a
  // crossing), which no master signs off; small craft (the thesis's 20-40 m
  // ships) keep the sized distance. A narrow channel still limits it
  // (sea_room_m). Per vessel class, like every key.
  double deep_sea_cpa_m = 1852.0;
  // [m] [0, 1000] ... "deep-sea" means at least this long (100 m: feeders
  // and larger; coasters of tens of metres pass at sizes).
  double deep_sea_length_m = 100.0;
  // [rad] [0.05, 1.5] the smallest alteration of course that is readily
  // apparent to another vessel (rule 8(b)): 30 deg. Sets the time own needs
  // to manoeuvre (act_time_s) and the smallest alteration of a manoeuvre
  // (rules/rule08_manoeuvre.h).
  double act_alteration_rad = 0.5236;
  // [-] [0.5, 10] a situation starts once t_cpa < act_time_factor x the time
  // own needs to manoeuvre: turning through act_alteration at omega_max plus
  // opening d_cpa_max sideways at that alteration, t = phi / omega_max +
  // d_cpa_max / (v sin phi) (rule 8(a) "in ample time", rule 16 "early and
  // substantial action"). Factor 2: ~1.8 min for two 30 m craft at 10 m/s,
  // ~17 min for two 150 m ships at 10 kn.
  double act_time_factor = 2.0;
  // [sizes] [0, 20] fig. 4.24 end: own has left the other behind by d_ofs =
  // k (size_own + size_other) along its heading and towards its next target
  // (about two ship lengths clear).
  double d_ofs_sizes = 1.0;
  // [-] [1, 10] "past and clear" (rule 8(d)): the range is opening, the
  // other is at least ratio x d_cpa_max away, and steering for the next
  // target from here would not bring it closer than that again. Also the
  // passing distance a manoeuvre aims at (rule 8(d) "safe distance"):
  // 20 % above the start threshold, so that a finished manoeuvre does not
  // start the situation again.
  double end_clear_ratio = 1.2;
  // [-] [0, 1] speed assumed for the course to the target in that test and
  // for the manoeuvre time of a slow ship: max(v_own, ratio x v_max) (a ship
  // that slowed down will speed up again).
  double reaim_speed_ratio = 0.5;
  // [-] [0, 1] past and clear, the closest approach already made (rule 8(d),
  // 17(c)): the way back to the target, turning at omega_max and then
  // straight, must not bring own closer than (1 + margin) x the CPA achieved
  // in the situation. Turning back while she is still on own's quarter,
  // closing, made the real closest approach come after the turn (a turn to
  // port towards a ship on the port side: 371 m achieved, 269 m on the way
  // back). The margin is the turn model's error: it turns at the target
  // speed, the combiner slows down in the turn (at a_min, 10 -> 8 m/s for
  // the thesis's 40 m craft), which lets her come ~10 % closer. The demand
  // fades linearly with the range opening beyond that CPA, to d_pass alone
  // at end_return_far_ratio x d_pass: a large turn away (a stand-on ship's
  // 17(a)(ii) action) passes far wider than the safe distance, and 1.1 x
  // that, asked up to the far range, held own on its leg away from the
  // passage long after she was past.
  double end_return_margin = 0.1;
  // [-] [1, 20] ... unless she is at least this many passing distances
  // d_pass away: then the way back need only keep d_pass (a situation
  // cannot last for ever, and an achieved CPA far above d_pass asks nothing).
  double end_return_far_ratio = 3.0;
  // [m/s] [0, 5] another ship slower than this (0.5 kn) is stopped: it cannot
  // keep out of the way, so own gives way instead of standing on.
  double v_stopped_mps = 0.25;
  // [sizes] [0, 20] lateral offset of the lines laid to own's port side
  // (the d_offset of rules 14, 15 and alg. 7): k (size_own + size_other).
  // The side lines of rules 12-15 and 18 reach exactly this far: they are a
  // fence against passing on the wrong side, not a push (the size of the
  // alteration is the manoeuvre's, rule 8).
  double d_side_sizes = 1.0;
  // [-] [0.5, 20] c of l_pot = c l_other (SPEC): the movable give-way line
  // covers the other's hull and one of its lengths ahead and astern.
  double give_way_line_factor = 3.0;
  // [sizes] [0.5, 50] strength = range of the give-way sources, k (size_own +
  // size_other): the field reaches out to the safe passing distance d_cpa_max.
  double give_way_range_sizes = 3.0;
  // [0/1] 1: a give-way without a prescribed side (rules 12, 13, 18) also
  // lays a line from the other ship to own's port side, so that own alters
  // to starboard (rule 8 practice) and a field straight against the heading
  // cannot stall it (thesis case C); 0: only the movable line (thesis).
  bool starboard_bias = true;
  // [s] [1, 1800] stand-on (rule 17 keep course): directed line along the
  // course at the start, of length max(v_own t, min_lengths l_own)...
  double stand_on_line_s = 60.0;
  // [ship lengths] [0, 100] ... at least this long.
  double stand_on_line_min_lengths = 2.0;
  // [sizes] [0, 50] |c| of that attractive line, k (size_own + size_other):
  // holds the course against weak fields; yields to give-way-sized ones.
  double stand_on_strength_sizes = 2.0;
  // [-] [0.05, 1] rule 8(c), 9(a): in a narrow channel (rule 9's test, on a
  // polygon of own's route holding own or the other ship) there is no sea
  // room for d_cpa_max; the passing distance of the encounter rules (and the
  // reach of their fields) is then at most this fraction of the channel's
  // width. 0.4: two ships each in the middle of her starboard half pass
  // half the width apart, no risk; one in the middle of the channel is.
  double channel_pass_ratio = 0.4;
  // Which polygons are narrow (channel_geometry.h, keys rule09.*).
  ChannelConfig narrow;

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(narrow);
    v(t_max_s, "situation.t_max_s", 10.0, 7200.0, "s",
      "eq. 4.12 outer bound, d_max = (v_own + v_other) t_max (30 min: two 10 kn ships from 10 NM); when a "
      "situation starts is set by act_time_factor");
    v(d_cpa_max_sizes, "situation.d_cpa_max_sizes", 0.5, 50.0, "sizes",
      "risk of collision when d_cpa < k sizes: two 30 m craft 180 m (6 lengths), two 150 m ships 900 m (0.5 NM,"
      " coastal CPA limit; 6-8 for open ocean)");
    v(deep_sea_cpa_m, "situation.deep_sea_cpa_m", 0.0, 20000.0, "m",
      "open water: an own ship at least deep_sea_length_m long keeps d_cpa_max >= this (1 NM, the deep-sea "
      "master's CPA limit when sea room allows); a narrow channel still limits it");
    v(deep_sea_length_m, "situation.deep_sea_length_m", 0.0, 1000.0, "m",
      "own ships at least this long are deep-sea ships for deep_sea_cpa_m (the thesis's 20-40 m craft pass at "
      "d_cpa_max_sizes)");
    v(act_alteration_rad, "situation.act_alteration_rad", 0.05, 1.5, "rad",
      "smallest readily apparent alteration (rule 8(b)), 30 deg: the smallest alteration of a manoeuvre, and it"
      " sets the time own needs to manoeuvre");
    v(act_time_factor, "situation.act_time_factor", 0.5, 10.0, "-",
      "a situation starts once t_cpa < factor x (act_alteration / omega_max + d_cpa_max / (v sin "
      "act_alteration)), v >= reaim_speed_ratio v_max: ~1.8 min for 30 m craft at 10 m/s, ~17 min for 150 m "
      "ships at 10 kn");
    v(d_ofs_sizes, "situation.d_ofs_sizes", 0.0, 20.0, "sizes",
      "fig. 4.24 end: own has left the other behind by k sizes along its heading and towards its target (about "
      "two ship lengths clear)");
    v(end_clear_ratio, "situation.end_clear_ratio", 1.0, 10.0, "-",
      "past and clear: range opening, >= ratio d_cpa_max away and the course to the target passes that far too;"
      " also the passing distance d_pass of a manoeuvre (20% hysteresis to the start)");
    v(reaim_speed_ratio, "situation.reaim_speed_ratio", 0.0, 1.0, "-",
      "speed assumed for the course to the target in the early-end test: max(v_own, ratio v_max), a slowed ship"
      " speeds up again");
    v(end_return_margin, "situation.end_return_margin", 0.0, 1.0, "-",
      "past and clear: the way back to the target (turn at omega_max, then straight) passes at least (1 + margin)"
      " x the CPA achieved, so the closest approach stays the one made (margin: the combiner slows in the turn);"
      " fading to d_pass as the range opens to end_return_far_ratio x d_pass");
    v(end_return_far_ratio, "situation.end_return_far_ratio", 1.0, 20.0, "-",
      "... unless the other is at least ratio x d_pass away: then the way back need only pass at d_pass");
    v(v_stopped_mps, "situation.v_stopped_mps", 0.0, 5.0, "m/s",
      "another ship slower than this (0.5 kn) is stopped and cannot keep out of the way: own gives way instead "
      "of standing on");
    v(d_side_sizes, "situation.d_side_sizes", 0.0, 20.0, "sizes",
      "offset of the rule 14/15/17 lines to own's port side (thesis d_offset), and the reach of the side lines "
      "(a fence against passing on the wrong side)");
    v(give_way_line_factor, "situation.give_way_line_factor", 0.5, 20.0, "-",
      "c of l_pot = c l_other: the movable give-way line covers the other's hull and one of its lengths ahead "
      "and astern");
    v(give_way_range_sizes, "situation.give_way_range_sizes", 0.5, 50.0, "sizes",
      "strength = range of the give-way sources: the field reaches the safe passing distance d_cpa_max");
    v(starboard_bias, "situation.starboard_bias", 0.0, 1.0, "0/1",
      "1: give-way without a prescribed side (rules 12, 13, 18) also lays a line to own's port side, alter to "
      "starboard (rule 8 practice, no stall in case C); 0: thesis");
    v(stand_on_line_s, "situation.stand_on_line_s", 1.0, 1800.0, "s",
      "stand-on directed line along the course at the start is v_own t long: one minute of keeping course ahead");
    v(stand_on_line_min_lengths, "situation.stand_on_line_min_lengths", 0.0, 100.0, "ship lengths",
      "minimum length of the stand-on line (slow or stopped own ship)");
    v(stand_on_strength_sizes, "situation.stand_on_strength_sizes", 0.0, 50.0, "sizes",
      "|c| of the stand-on line: holds course against weak fields, yields to give-way-sized ones; 0 disables it");
    v(channel_pass_ratio, "situation.channel_pass_ratio", 0.05, 1.0, "-",
      "in a narrow channel (rule 9) the passing distance (and the reach of the encounter fields) is at most "
      "this fraction of its width: each in her starboard half is no risk");
  }
  static SituationConfig from_params(const std::map<std::string, double>& params);

  double sizes_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    return ship_size_m(own) + ship_size_m(other);
  }
  // eq. 4.12
  double d_max_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    return (std::abs(own.speed_mps) + std::abs(other.speed_mps)) * t_max_s;
  }
  double d_cpa_max_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    const double floor_m = own.length_m >= deep_sea_length_m ? deep_sea_cpa_m : 0.0;
    return std::max(d_cpa_max_sizes * sizes_m(own, other), floor_m);
  }
  // [m] the passing distance "past and clear" and a manoeuvre aim at.
  double d_pass_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    return end_clear_ratio * d_cpa_max_m(own, other);
  }
  double d_ofs_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    return d_ofs_sizes * sizes_m(own, other);
  }
  double d_side_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    return d_side_sizes * sizes_m(own, other);
  }
  double give_way_range_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    return give_way_range_sizes * sizes_m(own, other);
  }
  // [m] the sea room of an encounter: channel_pass_ratio x the width of the
  // narrowest narrow-channel polygon of own's route that holds own or the
  // other ship; infinite in open water.
  double sea_room_m(const WorldView& world, const ShipSnapshot& other) const;
  // The same distances, limited by the sea room (what the rules use).
  double d_cpa_max_m(const WorldView& world, const ShipSnapshot& other) const {
    return std::min(d_cpa_max_m(world.own, other), sea_room_m(world, other));
  }
  double d_pass_m(const WorldView& world, const ShipSnapshot& other) const {
    return end_clear_ratio * d_cpa_max_m(world, other);
  }
  double give_way_range_m(const WorldView& world, const ShipSnapshot& other) const {
    return std::min(give_way_range_m(world.own, other), sea_room_m(world, other));
  }
  // [s] act_time_factor x (phi / omega_max + d_cpa_max / (v sin phi)),
  // phi = act_alteration_rad, v = max(|v_own|, reaim_speed_ratio v_max) (see
  // act_time_factor). Infinite when the ship cannot move or turn.
  // d_cpa_max_m: the encounter's (limited by the sea room).
  double act_time_s(const ShipSnapshot& own, double d_cpa_max_m, const VesselClass& cls) const;
};

// The geometry every encounter start test needs (ch. 4.2.4.3, eq. 4.12-4.16).
// d_cpa_max_m is limited by the sea room (SituationConfig::sea_room_m).
struct Encounter {
  double distance_m = 0.0;
  double d_max_m = 0.0;      // eq. 4.12
  bool approaching = false;  // the range decreases
  Cpa cpa;                   // own = ship 1, other = ship 2
  double d_cpa_max_m = 0.0;
  double act_time_s = 0.0;         // SituationConfig::act_time_s
  double bearing_rad = 0.0;        // of the other from own's bow (> 0 port)
  double own_bearing_rad = 0.0;    // of own from the other's bow

  // Common start (eq. 4.12): d < d_max, approaching, d_cpa < d_cpa_max,
  // and no more time to the CPA than own needs to manoeuvre (act_time_s):
  // earlier the situation is not yet "developing" and a manoeuvre would
  // only take own far off its track.
  bool risk() const {
    return distance_m < d_max_m && approaching && cpa.d_cpa_m < d_cpa_max_m && cpa.t_cpa_s < act_time_s;
  }
};
Encounter assess_encounter(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg);

// The intended path of own ship from where it is now: own position, then
// the route's funnel path (route.path_m: corners and goal) from the segment
// nearest own onwards; own -> goal without a valid route for that goal; only
// own position without a goal. Consecutive duplicates are dropped.
std::vector<Vec2> intended_path(const WorldView& world);

// The next target of own ship: the next point of its intended path (a
// funnel corner or the goal); none without one. The thesis uses the next
// gate's midpoint (ch. 4.2.4.3, Situationsende), which for the large
// polygons of a generated mesh can lie far off the way the ship actually
// goes (and then an end test "towards the target" looks in the wrong
// direction); the funnel corner is where the combiner steers.
std::optional<Vec2> next_target(const WorldView& world);

// Fig. 4.24: own has left `other` behind by d_ofs_m along its heading and
// along the direction to its next target (only the heading without one).
bool left_behind(const WorldView& world, const ShipSnapshot& other, double d_ofs_m);

// "Past and clear" (SituationConfig::end_clear_ratio): the range is opening
// (present velocities), the other is at least d_pass away, and steering for
// the next target (turn at omega_max, then straight) would not bring own
// closer than d_pass in the future. For the stand-on ship's own action
// (s.role stand_on, or a rule17 situation) also not closer than (1 +
// end_return_margin) x the situation's CPA achieved (s.min_range_m),
// fading linearly to d_pass as the range opens from it to
// end_return_far_ratio x d_pass, with the turn predicted at
// cruise speed and at reaim_speed_ratio v_max, and (own slower than its
// v_max, e.g. slowed by the manoeuvre) speeding up at a_max to v_max on the
// way back: the closest approach is the one already made, own does not
// turn back towards a ship still closing on its quarter or crossing ahead
// of it (17(c)). A give-way ship's manoeuvre keeps the d_pass test at
// cruise speed (thesis case B heads for its goal within 30 s of passing).
bool past_and_clear(const WorldView& world, const ShipSnapshot& other, const Situation& s,
                    const SituationConfig& cfg);
// The same for another passing distance limit_m [m] (rule 19: close quarters).
bool past_and_clear(const WorldView& world, const ShipSnapshot& other, const Situation& s,
                    const SituationConfig& cfg, double limit_m);
// The give-way ship's test for limit_m [m] without a situation (the range
// opening and at least limit_m, the way back at cruise speed keeps it):
// rule 19(d)(ii) asks it to lift its turn limit once she is past.
bool past_and_clear(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double limit_m);

// True when steering for the next target (reaim_velocity: turn at
// omega_max, at that speed and at reaim_speed_ratio v_max, then straight)
// keeps own at least limit_m [m] from `other` (present motion); true
// without a target.
bool way_back_passes(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double limit_m);
// The closest range [m] to `other` (present motion) of own turning at
// omega_max from its heading to the course of v_own (at that speed), then
// straight; the range now when it only opens.
double closest_on_turn_to_m(const WorldView& world, const Vec2& v_own, const ShipSnapshot& other);
// The same for any state: a ship at p0_m heading psi0_rad, turning at
// omega_radps (at turn_speed_mps, at most |v_own|) to the course of v_own,
// then straight at |v_own|; the other from q0_m at vq_mps (rule 8's
// prediction asks it of own's predicted state).
double closest_on_turn_m(const Vec2& p0_m, double psi0_rad, double omega_radps, const Vec2& v_own,
                         double turn_speed_mps, const Vec2& q0_m, const Vec2& vq_mps);
// The same at the speed of the way back only (the give-way ship's test of
// past_and_clear, without its range and range-rate tests).
bool way_back_keeps(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double limit_m);
// The same with own speeding up on that way back, from its present speed to
// v_cruise_mps at a_max while it turns at omega_max, then straight at
// v_cruise_mps: the way back as own sails it once the speed reduction of a
// manoeuvre is over. A way back predicted at the reduced speed passes ahead
// of her later and farther off; back at cruise speed own closes on her
// again, the situation starts anew and own makes a second alteration
// (coastal-b315-c030-k0.5-restricted-rv-: ended at 2.97 m/s predicting
// 1035 m, back at 3.84 m/s 790 m, two more reversals). True without a
// target, or when own is already as fast as v_cruise_mps.
bool way_back_keeps_speeding_up(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg,
                                double limit_m, double v_cruise_mps);
// The end of a situation by geometry alone (left behind, rule 13(d) finally
// past): the way back to the target does not bring own within d_cpa_max of
// her (closer than now, when she is nearer already), i.e. does not start a
// new risk of collision with the same ship (it
// did: overtaking a slow ship converging from port, the turn back crossed
// her bow, a rule-15 situation began and own acted again). Not asked once
// she is end_return_far_ratio x d_pass away (a new situation then is a
// new encounter).
bool no_new_risk_back(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg);
// The same asking the way back to pass her at pass_m (or, nearer already,
// not to close on her), own speeding up to v_max on it as past_and_clear
// has a give-way ship's way back: the overtaking ship finally past and
// clear (rule 13(d)) asks d_pass, end_clear_ratio above the start
// threshold. Asked at d_cpa_max itself, a way back predicted at 1852 m
// for a 1852 m threshold came out at 1851 m as sailed (the heading settles
// on the goal course more slowly than the turn model's omega_max): rule 18
// began with the same ship 57 s after rule 13 ended, a second turn out and
// back (deep_sea-b015-c330-k0.5-fishing, -b030-c330-k0.5-restricted).
bool no_new_risk_back(const WorldView& world, const ShipSnapshot& other, const SituationConfig& cfg, double pass_m);

// Velocity own would take to steer straight for its next target at
// max(v_own, reaim_speed_ratio v_max); none without a target (or on it).
std::optional<Vec2> reaim_velocity(const WorldView& world, const SituationConfig& cfg);

// Left behind (d_ofs) with no_new_risk_back; for a stand-on situation
// (s.role stand_on, or a rule17 one) also, while she is within
// end_return_far_ratio x d_pass, the way back at cruise speed does not
// bring her closer than she is now (17(c): no closer approach after a turn
// back towards a ship on own's port quarter).
bool left_behind_end(const WorldView& world, const ShipSnapshot& other, const Situation& s, const SituationConfig& cfg);

// The end test the rules share: left_behind_end,
// or past_and_clear. Never
// before the closest point of approach: a manoeuvre that ended early would
// let both ships steer back for their tracks at once, into a new situation
// (the thesis's snaking).
bool common_end(const WorldView& world, const ShipSnapshot& other, const Situation& s, const SituationConfig& cfg);

// The course own intends: towards its next target (own's heading without
// one, or within a ship length of it). While own turns towards its target
// (from rest, round a corner) its heading is not its course.
double intended_course(const WorldView& world);

// A new situation of rule `tag` with `other` (start time, CPA at start,
// side anchor = own position + d_side to port of its intended course, and
// that course, fixed in the world for the situation's life: what "keep
// course" and "to own's port side" refer to).
Situation make_situation(const char* tag, const WorldView& world, const ShipSnapshot& other, Role role,
                         const Encounter& e, const SituationConfig& cfg);

// The side anchor of `s` (computed from own's present pose when `s` has
// none, e.g. a hand-made situation).
Vec2 side_anchor(const Situation& s, const ShipSnapshot& own, const ShipSnapshot& other,
                 const SituationConfig& cfg);
// Own's (intended) course at the start of `s` (present heading when it has none).
double start_heading(const Situation& s, const ShipSnapshot& own);
// The state of type T a rule keeps in `s` (Situation::rule_state); null
// when it holds none or another type (e.g. a hand-made situation).
template <class T>
const T* rule_state(const Situation& s) {
  return std::any_cast<T>(&s.rule_state);
}
// The same for writing: a default T is created when `s` holds none.
template <class T>
T& mutable_rule_state(Situation& s) {
  if (!std::any_cast<T>(&s.rule_state)) s.rule_state = T{};
  return *std::any_cast<T>(&s.rule_state);
}
template <class T>
void set_rule_state(Situation& s, T state) {
  s.rule_state = std::move(state);
}

// Role helper of the start tests: a stopped other ship cannot keep out of
// the way, so "stand on" becomes "give way" when other.speed < v_stopped.
Role role_against(bool own_gives_way, const ShipSnapshot& other, const SituationConfig& cfg);

// --- Processing building blocks (all sources carry origin = tag, other_ship).

// SPEC give-way: a movable repulsive line of length c l_other laid over the
// other ship along its heading, moving with its speed, heading, turn rate.
PotentialSource give_way_line(const char* tag, const WorldView& world, const ShipSnapshot& other,
                              const SituationConfig& cfg);
// Repulsive line from `from` to the situation's side anchor (rule 14's line
// of fig. 4.26, alg. 7 case 6): lies on own's port side and pushes own to
// starboard of it. The thesis drew it to own's present position + d_side
// to port; rebuilt every cycle that end rides along with own and turns with
// its heading, so the push to starboard never fades and the ship goes round
// in circles (measured in closed loop, scenario 5.1.9). Anchored in the
// world at the start, the push fades once own is the line's range away.
// Its range is d_side (a fence: zero where own stood at the start, a push
// back only when own strays to port of its start track); the size of the
// alteration is the manoeuvre's (rule 8, rules/rule08_manoeuvre.h).
PotentialSource side_line(const char* tag, const WorldView& world, const ShipSnapshot& other,
                          const Vec2& from_m, const Vec2& anchor_m, const SituationConfig& cfg);
// Stand-on (rule 17 keep course): attractive directed line from own
// position along `course_rad`, the course own steered when the situation
// started (keep THAT course; after a last-moment action it leads back); no
// longer than the way to a goal ahead where own stops.
PotentialSource stand_on_line(const char* tag, const ShipSnapshot& own, const ShipSnapshot& other,
                              double course_rad, const SituationConfig& cfg,
                              const std::optional<Vec2>& stop_goal_m = std::nullopt);

// The give-way processing of rules 12, 13, 18: give_way_line, plus the
// starboard-bias side_line from the other ship to the side anchor while the
// other is forward of own's beam and cfg.starboard_bias is set.
void add_give_way(const char* tag, const WorldView& world, const ShipSnapshot& other, const Situation& s,
                  const SituationConfig& cfg, BehaviorData& data);
// The stand-on processing: stand_on_line along start_heading(s).
void add_stand_on(const char* tag, const WorldView& world, const ShipSnapshot& other, const Situation& s,
                  const SituationConfig& cfg, BehaviorData& data);

// What a give-way situation asks of the manoeuvre that resolves it (rule 8,
// rules/rule08_manoeuvre.h): on which side own may pass and whether it must
// not cross ahead of the other.
struct PassingDemand {
  // Only alterations to starboard (rule 14; rule 15 with the other on the
  // starboard side). Else both sides, starboard preferred.
  bool starboard_only = false;
  // Only alterations to port: never turn towards a ship abaft the starboard
  // beam (rule 15 with her coming up from the starboard quarter: turning
  // away lets her pass ahead). A demand's starboard_only wins over another's
  // port_only (the ship forward of the beam is the one in the way).
  bool port_only = false;
  // Own must not cross the other's track ahead of it (rule 15(a)).
  bool pass_astern = false;
  // The other has to manoeuvre as well (rule 14) and will return to its
  // course: own may only resume its own course when that would still pass
  // clear of the other on the reciprocal of own's course.
  bool mutual = false;
};

// CONTRACT of an encounter rule (rules 12, 13, 14, 15, 18; with the
// variants below rules 17 and 19): the three steps of ch. 4.2.4.3 for own
// ship and one other ship.
// - Called by the situation tracker (situation_tracker.h), every cycle, for
//   every other ship: start() while the ship has no situation (rules tried
//   in the priority order of rules/rule_set.cpp, the first that starts one
//   owns it for its whole life); end() and then process() while it has one
//   this rule started.
// - Gets the cycle's world (world_view.h), the other ship, and the
//   situation it started.
// - Returns: start() the new situation (make_situation(): role fixed, own's
//   pose at the start), end() whether it is over, process() adds sources,
//   speed limits and turn restrictions to `data` (BehaviorData) and never
//   removes any; a give-way situation also says what passing it demands of
//   the one rule-8 manoeuvre (passing_demand()).
// - Keeps no state between calls: what a situation must remember is the
//   rule's own struct in Situation::rule_state (rule_state<T>()).
// - Registered by one line in rules/rule_set.cpp (standard_rule_set()).
class EncounterRule {
 public:
  virtual ~EncounterRule() = default;
  // "rule14": file, class and log tag carry the rule number.
  virtual const char* tag() const = 0;
  // What the event text calls the situation before the other's name, e.g.
  // "head-on with" ("rule14 head-on with bravo: give_way, ...").
  virtual const char* phrase(const Situation& s) const {
    (void)s;
    return "situation with";
  }
  // Situationsbeginn: the new situation (role fixed for its whole life) when
  // the rule applies to `other` now, else none.
  virtual std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const = 0;
  // Situationsende for a situation this rule started.
  virtual bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const = 0;
  // Verarbeitung: add this cycle's sources (and limits) for the situation.
  virtual void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
                       BehaviorData& data) const = 0;
  // For a give-way situation: the passing it demands (default: either side,
  // starboard preferred).
  virtual PassingDemand passing_demand(const WorldView& world, const ShipSnapshot& other,
                                       const Situation& s) const {
    (void)world;
    (void)other;
    (void)s;
    return {};
  }
};

// CONTRACT of the visibility rule (rule 19,
// rules/rule19_restricted_visibility.h): an encounter rule for ships NOT in
// sight of one another that also decides which pairs are in sight. Called
// each cycle per other ship: in_sight() first; the tracker applies the
// encounter rules 12-18 and the last-moment rule (section II: vessels in
// sight of one another) only to pairs in sight, and this rule's start / end
// / process only to the others. Its situations shape no rule-8 manoeuvre.
class VisibilityRule : public EncounterRule {
 public:
  // Own and `other` are in sight of one another now; `was_in_sight`: the
  // answer of the last cycle (for hysteresis), false for a new ship.
  virtual bool in_sight(const WorldView& world, const ShipSnapshot& other, bool was_in_sight) const = 0;
};

// CONTRACT of the last-moment rule (rule 17, rules/rule17_stand_on.h): an
// encounter rule run as a layer on top of the encounter situations, per
// other ship in sight while own is not the give-way ship for it (a second
// situation beside the encounter; while it is active the encounter's
// stand-on processing pauses). start() is the last-moment start (17(b));
// start_not_acting() the earlier one for a stand-on encounter whose
// give-way ship is not acting (17(a)(ii)), given that encounter and the
// other's heading and speed when it began. A situation for which
// by_manoeuvre() holds is resolved by the rule-8 manoeuvre (a demand, never
// to port for a ship on own's port side) instead of its process().
class LastMomentRule : public EncounterRule {
 public:
  virtual std::optional<Situation> start_not_acting(const WorldView& world, const ShipSnapshot& other,
                                                    const Situation& stand_on, double other_heading0_rad,
                                                    double other_speed0_mps, std::string* why) const = 0;
  virtual bool by_manoeuvre(const Situation& s) const = 0;
  // The clause the action answers, for the decision text ("rule 17(b)").
  virtual const char* clause(const Situation& s) const = 0;
};

}  // namespace helmsman
