// Rule 19 (conduct of vessels in restricted visibility). The thesis has no
// module for it (SPEC section 3); this one is new.
//
// Rule text (COLREG 19): (a) applies to vessels NOT IN SIGHT of one another
// when navigating in or near an area of restricted visibility. (d) A vessel
// which detects by radar alone the presence of another vessel determines
// whether a close-quarters situation is developing and/or risk of collision
// exists; if so she takes avoiding action in ample time, which, so far as
// possible, avoids (i) an alteration of course to port for a vessel forward
// of the beam, other than for a vessel being overtaken; (ii) an alteration
// of course towards a vessel abeam or abaft the beam. (e) Except where it has
// been determined that a risk of collision does not exist, every vessel which
// cannot avoid a close-quarters situation with another vessel forward of her
// beam reduces her speed to the minimum at which she can be kept on her
// course, and navigates with extreme caution until danger of collision is
// over. Rules 11-18 (section II) apply only to vessels in sight of one
// another (rule 11): there is no give-way or stand-on vessel in fog; each
// keeps clear by herself.
//
// In sight (in_sight()): visibility is restricted when the sight ratio r is
// below restricted_sight_ratio; then no pair is in sight (the simplification
// of a scenario-wide sight ratio: the ships see each other on radar alone).
// Otherwise the visibility distance is r x clear_visibility_m and a pair is
// in sight while the range is within it; once in sight, sight is lost only
// beyond (1 + sight_hysteresis_ratio) x that distance, so a ship on the edge
// does not flip between rule sets every cycle. clear_visibility_m is 6 NM,
// the range at which the masthead light of a vessel of 50 m or more must be
// visible (COLREG 22(a)): what a lookout sees in clear weather; with the
// default threshold 0.5 visibility is restricted below 3 NM, where a master
// calls for fog routines (radar plotting, sound signals). In clear weather
// (r = 1) every pair within 6 NM is in sight, which covers every encounter of
// the evaluation's scale, so this rule changes nothing there.
//
// The situation tracker (situation_tracker.h) asks in_sight() per other ship:
// in sight -> rules 12-18 and the rule-17 layer as before; not in sight ->
// this rule instead, and a situation of the other set ends ("not in sight" /
// "in sight"). Role: give way (every vessel takes avoiding action, 19(d));
// rule 19 is not fed to the rule-8 manoeuvre, whose alterations do not know
// the limits below.
//
// Start: not in sight, approaching, d < d_max (eq. 4.12), CPA below the
// close-quarters distance d_cq and t_cpa within the time own needs to
// manoeuvre for it (SituationConfig::act_time_s with d_cq: "in ample time",
// from own's turn rate and speed). d_cq = max(close_quarters_sizes x (size_own
// + size_other), close_quarters_time_s x |v_own - v_other|), no more than the
// sea room of a narrow channel (SituationConfig::sea_room_m).
// End: past and clear of close quarters (range opening, >= end_clear_ratio
// d_cq away, the course to the next target passes that far too, also with
// own speeding up to its safe speed on it: way_back_speed_mps()). Not the
// "left behind" of fig. 4.24, which a vessel coming up from astern is from
// the start.
// Processing, per cycle:
//  - 19(d) avoid close quarters: a movable repulsive line over the other
//    (as the give-way line, rule_module.h) whose range is d_cq, not d_cpa_max;
//  - 19(d)(i), (ii): a TurnRestriction (behaviour data, behavior.h) that both
//    combiners honour for the whole plan: no port alteration while the other
//    is forward of the beam (unless own is overtaking her, the rule-13 test
//    with rule13.abaft_beam_rad made on the situation's first cycle and held
//    until own is past her: held_overtaking(); and not across her bow:
//    port_turn_crosses_her_bow()), no alteration
//    towards her (to her side)
//    while she is abeam or abaft and not yet past (past: the range opening
//    and at least d_cq, and own's course back to its next target keeps d_cq
//    from her too: that turn heads into no close quarters). "Abeam" is the sector of +-abeam_sector_rad
//    about the beam, where both limits hold: a ship about abeam counts as
//    forward of it and as abeam, so the limits do not swap sides in one
//    cycle, and own is left with a speed change; once she is past, (ii) is
//    lifted and (i) binds only for a ship truly forward of the beam;
//  - no close quarters developing with her (no_close_quarters_developing():
//    at least d_cq off, no situation would start on present courses, the
//    way back keeps d_cq and, near her, the closest approach made; held
//    as one turn back, held_clear()): no turn limit and no line (19(d)
//    asks no avoiding action; the line pushed own off that way back, a
//    second turn away); a ship beside own at a steady range is never past;
//  - the way back (on_way_back()): once (ii) first lets own turn back,
//    the turn is one decisive manoeuvre: (ii) stays lifted, and the line
//    reaches the d_cq of that moment, while the way back's predicted
//    closest approach keeps that d_cq, not while the instant range rate
//    and today's d_cq say so; (i) binds only for a ship truly forward of
//    the beam;
//  - past her closest approach, she abeam or abaft and the turn back
//    forbidden by (ii): a lower speed limit of v_max (so the cruise speed the
//    upper limits leave) while that draws own clear of her faster than
//    slowing would and the next target is still ahead (draw_clear());
//  - the runaway (let_her_draw_ahead()): past her closest approach,
//    at any range while she holds own off its way back, she abeam or abaft on the side of
//    own's next target and running on not drawing own clear (the other half
//    of draw_clear()'s comparison): own falls back (choose_fall_back(): a
//    predicted heading away from her and a reduced speed, held as a course
//    line and an upper speed limit) so she draws ahead, until the way back
//    astern of her is free (fall_back_over()); (ii) is held on her side
//    from the fall back's start while she is about dead astern or own is
//    still turning onto the fall back's heading (the turn swings her
//    bearing onto the quarter on the side own turns to); no fall back when
//    holding course and speed clears her as soon (Rule19FallBack::hold_on);
//  - the first manoeuvre (choose_first_manoeuvre(), situation's first
//    cycle, a ship on the port side crossing towards starboard): a speed
//    reduction that wins is an upper speed limit until resuming keeps d_cq;
//    a starboard leg that wins is a course line (stand_on_line) along it
//    until the prediction's test for the way back holds for own now
//    (leg_may_end()); the situation does not end while either holds;
//    for a ship own overtakes fine on the bow on about own's course
//    (within overtaken_crossing_rad), legs on either side (19(d)(i)
//    excepts her), among them the least alteration that opens d_cq from
//    the line over her: out until own is d_cq off her track (with her
//    still forward of the abeam sector, so the turn onto her course is
//    not one towards a ship abeam, (ii)), then her course, and the turn
//    back across ahead of her once the straight way back keeps d_cq;
//  - 19(e): once close quarters cannot be avoided with the other forward of
//    the beam (CPA below d_cq and the range already below d_cq, or t_cpa
//    shorter than the time own needs to turn through the largest
//    alteration it would make, avoid_alteration_rad at omega_max: outside
//    d_cq the 19(d) turn made at speed is the avoiding action, and slowing
//    first would take the way off that makes it work), the upper speed
//    limit is steerage way,
//    steerage_speed_frac x v_max, "until danger of collision is over":
//    until resuming the speed own had keeps d_cq from her
//    (resume_keeps_clear), i.e. close quarters can be avoided again;
//  - rule 2(b), the departure (choose_departure()): a ship forward of the
//    beam closing into close quarters, every alteration forbidden (19(d)(i)
//    for her, (ii) for another ship abeam or abaft the beam, or the other
//    way round), and taking all way off on the present heading would still
//    have her hull pass within half the passing distance of own's (she
//    comes at own, stopped on her track): the immediate danger of 2(b);
//    19(d)'s limits hold "so far as possible" and rule 2(b) asks a
//    departure from the rules to avoid immediate danger. Decided at once,
//    while own still has way: the alteration (on the side 19(d) allows for
//    her when that does as well) that keeps the
//    largest closest approach to every ship not in sight, as a fraction of
//    its d_cq, if it keeps departure_min_gain of d_cq more than stopping;
//    carried out as a course line along its leg, with the forbidden side
//    allowed and the way kept (BehaviorData::departures), until she is past
//    (the range opening), the straight way to the target keeps her field's
//    reach (departure_over()) or the prediction's closest approach with her
//    plus a turning time. Reported once as the situation's note.
//
// Config (keys "rule19.*", plus "situation.*" and rule13.abaft_beam_rad):
//   restricted_sight_ratio [-] [0, 1]: 0.5 (3 NM with clear_visibility_m).
//   clear_visibility_m [m] [100, 100000]: 11112 (6 NM, COLREG 22(a)).
//   sight_hysteresis_ratio [-] [0, 1]: 0.1.
//   close_quarters_sizes [sizes] [0.5, 50]: 5 (300 m for two 30 m craft,
//     1.5 km = 0.8 NM for two 150 m ships; clear weather's d_cpa_max is 3).
//   close_quarters_time_s [s] [0, 600]: 30 (two 10 m/s craft head-on: 600 m).
//   abeam_sector_rad [rad] [0, pi/4]: 10 deg.
//   avoid_alteration_rad [rad] [0.1, pi]: 90 deg (the fog manoeuvre that
//     puts a ship on the bow abeam).
//   steerage_speed_frac [-] [0, 1]: 0.2 (2 m/s = 3.9 kn at v_max 10 m/s).
//   overtaken_crossing_rad [rad] [0, pi/2]: 10 deg (a course within it of
//     own's is about own's course: a radar plot's course is no better).
//   departure_hull_frac [-] [0, 1]: 0.5 (the least hull distance, as a
//     fraction of the passing distance, that rule 8(d) accepts).
//   departure_min_gain [-] [0, 1]: 0.25 (a departure from the rules must
//     keep a quarter of d_cq more than stopping: clearly better, not a
//     prediction's noise).
#pragma once

#include "autonomy_process/local_planner/rule_module.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

namespace helmsman {

struct Rule19Config {
  SituationConfig situation;
  double restricted_sight_ratio = 0.5;   // [-] [0, 1] visibility restricted below this sight ratio
  double clear_visibility_m = 11112.0;   // [m] [100, 100000] visibility distance at sight ratio 1 (6 NM)
  double sight_hysteresis_ratio = 0.1;   // [-] [0, 1] in sight -> lost beyond (1 + ratio) x visibility
  double close_quarters_sizes = 5.0;     // [sizes] [0.5, 50] d_cq at least k (size_own + size_other)
  double close_quarters_time_s = 30.0;   // [s] [0, 600] d_cq at least this x the relative speed
  double abeam_sector_rad = 0.1745;      // [rad] [0, 0.7854] "abeam": within this of the beam
  double avoid_alteration_rad = 1.5708;  // [rad] [0.1, 3.1416] largest alteration own would make (19(e) test)
  double steerage_speed_frac = 0.2;      // [-] [0, 1] 19(e) steerage way = frac x v_max
  int first_speed_steps = 4;             // [-] [0, 20] speed candidates of the first manoeuvre (0: none)
  int first_turn_steps = 6;              // [-] [1, 36] turn candidates of the first manoeuvre
  int first_sim_steps = 30;              // [-] [4, 400] prediction steps per avoid_alteration_rad / omega_max
  double overtaken_crossing_rad = 0.1745;  // [rad] [0, pi/2] 19(d)(i): she crosses own's bow beyond this
  double departure_min_gain = 0.25;  // [-] [0, 1] rule 2(b): the departure keeps this x d_cq more than stopping
  double departure_hull_frac = 0.5;  // [-] [0, 1] rule 2(b): danger when stopped her hull passes within this x d_cpa_max
  double overtaking_abaft_beam_rad = 0.3927;  // [rad] rule13.abaft_beam_rad: the overtaking sector

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v.nested(situation);
    v(restricted_sight_ratio, "rule19.restricted_sight_ratio", 0.0, 1.0, "-",
      "rule 19: visibility is restricted below this sight ratio (3 NM with clear_visibility_m): no pair is in "
      "sight, rule 19 replaces rules 12-18");
    v(clear_visibility_m, "rule19.clear_visibility_m", 100.0, 100000.0, "m",
      "rule 19: visibility distance at sight ratio 1, scaled by the ratio; 6 NM, the masthead light range of a "
      "vessel >= 50 m (COLREG 22(a)); a pair is in sight within it");
    v(sight_hysteresis_ratio, "rule19.sight_hysteresis_ratio", 0.0, 1.0, "-",
      "rule 19: a pair in sight loses sight only beyond (1 + ratio) x the visibility distance, so a ship at the"
      " edge does not flip between rule sets");
    v(close_quarters_sizes, "rule19.close_quarters_sizes", 0.5, 50.0, "sizes",
      "rule 19(d): close-quarters distance at least k sizes (300 m for two 30 m craft, 0.8 NM for two 150 m "
      "ships; clear weather's d_cpa_max is 3)");
    v(close_quarters_time_s, "rule19.close_quarters_time_s", 0.0, 600.0, "s",
      "rule 19(d): close-quarters distance at least this x the relative speed (an unseen alteration of the "
      "other must still be met: 600 m for two 10 m/s craft head-on)");
    v(abeam_sector_rad, "rule19.abeam_sector_rad", 0.0, 0.7854, "rad",
      "rule 19(d): within 10 deg of the beam a ship counts as forward of it (i) and abeam (ii) at once: the "
      "limits do not swap sides at the beam");
    v(avoid_alteration_rad, "rule19.avoid_alteration_rad", 0.1, 3.1416, "rad",
      "rule 19(e): outside d_cq, close quarters cannot be avoided once t_cpa < this / omega_max (no time to "
      "make a 90 deg alteration, the classic fog manoeuvre, at speed)");
    v(steerage_speed_frac, "rule19.steerage_speed_frac", 0.0, 1.0, "-",
      "rule 19(e): steerage way = frac x v_max (2 m/s = 3.9 kn at 10 m/s), the upper speed limit once close "
      "quarters with a ship forward of the beam cannot be avoided");
    v(first_speed_steps, "rule19.first_speed_steps", 0.0, 20.0, "speeds",
      "rule 19(d), (e): the first manoeuvre for a ship forward of the beam also weighs holding course at a "
      "reduced speed: steerage way and this many - 1 speeds between it and the present one (0: turns only)");
    v(first_turn_steps, "rule19.first_turn_steps", 1.0, 36.0, "turns",
      "rule 19(d): ... against starboard alterations of avoid_alteration_rad x j / this, j = 1..this; the one "
      "that keeps d_cq and reaches the next target soonest wins, made by the rule (a reduction as an upper speed "
      "limit, a turn as a course line along its leg until the predicted turn back)");
    v(overtaken_crossing_rad, "rule19.overtaken_crossing_rad", 0.0, 1.5708, "rad",
      "rule 19(d)(i): a ship being overtaken on the starboard side of own's passage course that heads more than "
      "this to port of it crosses own's bow: no port turn for her (the exemption would take own across it)");
    v(first_sim_steps, "rule19.first_sim_steps", 4.0, 400.0, "steps",
      "rule 19(d): prediction step of the first manoeuvre's candidates = (avoid_alteration_rad / omega_max) / "
      "this (0.5 s at 0.1 rad/s)");
    v(departure_min_gain, "rule19.departure_min_gain", 0.0, 1.0, "-",
      "rule 2(b): with every alteration forbidden by 19(d)(i), (ii) and a ship ahead that taking all way off "
      "leaves within d_cq, the alteration keeping the largest closest approach (fraction of each ship's d_cq) "
      "is made when it keeps this x d_cq more than stopping");
    v(departure_hull_frac, "rule19.departure_hull_frac", 0.0, 1.0, "-",
      "rule 2(b): the immediate danger that justifies the departure: all way off, the ship ahead would pass "
      "with her hull within this x the passing distance (d_cpa_max) of own's (rule 8(d)'s least pass)");
  }
  static Rule19Config from_params(const std::map<std::string, double>& params);

  // r < restricted_sight_ratio (r clamped to [0, 1]).
  bool restricted(double sight_ratio) const;
  // [m] r x clear_visibility_m.
  double visibility_m(double sight_ratio) const;
  // [m] d_cq for this pair (see the header), limited by the sea room.
  double close_quarters_m(const WorldView& world, const ShipSnapshot& other) const;
  // [m] How far from her centre the 19(d) field reaches: d_cq beyond the
  // ends of the give-way line laid over her (half of
  // situation.give_way_line_factor x her length each side). The first
  // manoeuvre's candidates keep this, so the plan they start is not pushed
  // off by the field when own passes near her bow or stern.
  double field_reach_m(const WorldView& world, const ShipSnapshot& other) const;
  // [m] The most of the closest approach already made that a way back must
  // keep (leg_may_end(), on_way_back()): the situation's end distance,
  // situation.end_clear_ratio x d_cq, at which she is past and clear of
  // close quarters (19(d) asks no more; the sweep's rule-19 passing
  // distance). A closest approach made farther off, say by own's first
  // alteration before she had come near, is no range a way back must keep.
  double way_back_clear_m(const WorldView& world, const ShipSnapshot& other) const;
  // [m/s] The speed own resumes on its way back once a speed reduction
  // (19(e), the first manoeuvre's, the field's) is over: rule 6's safe
  // speed in this visibility (visibility_speed_limit_mps, eq. 4.11), at
  // most v_max. end() predicts the way back speeding up to it
  // (way_back_keeps_speeding_up): the situation is not over while the way
  // back, as own will sail it, leads into a second approach inside the
  // end distance. no_close_quarters_developing(), held_clear() and
  // on_way_back() ask the same of the way back they lift 19(d)'s limits for.
  double way_back_speed_mps(const WorldView& world) const;
  // [m] d_cq in open water (inline: the sweep derives its rule-19
  // expectations from it). Size term: the hulls need room to turn clear of
  // each other; time term: the range within which an alteration of the
  // other, unseen in fog and noticed on radar only after a few plots, could
  // no longer be met.
  double close_quarters_open_water_m(const ShipSnapshot& own, const ShipSnapshot& other) const {
    const double v_rel = (own.velocity_mps() - other.velocity_mps()).norm();
    return std::max(close_quarters_sizes * situation.sizes_m(own, other), close_quarters_time_s * v_rel);
  }
};

// The pair own / other is in sight: visibility not restricted and the range
// within the visibility distance; `was_in_sight` (the last cycle's answer)
// widens that distance by the hysteresis.
bool in_sight(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool was_in_sight);

// 19(d)(i)'s exemption for a vessel being overtaken lets own pass her on
// either side, as rule 13 lets an overtaking ship; it is no leave to cross
// her bow. She is on own's starboard side and her course carries her
// across own's heading towards port: a port alteration takes own up her
// port side, across the track ahead of her, and leaves her between own and
// its way back (the starboard turn, round her stern, is the one that opens
// from her). Then (i) binds as for any ship forward of the beam. Geometry
// only, against own's passage course (the situation's start course, which
// own's manoeuvre does not swing): she is on its starboard side and heads
// more than overtaken_crossing_rad to port of it. A ship on about own's
// course, one crossing towards starboard, or one already over on the port
// side of the passage line (a port turn then follows behind her) keeps the
// exemption. process() applies it to what it passes as `overtaking` below.
bool port_turn_crosses_her_bow(const WorldView& world, const ShipSnapshot& other, double passage_course_rad,
                               const Rule19Config& cfg);

// The alterations 19(d)(i) and (ii) forbid for `other` now (see the header).
struct Rule19Turns {
  bool no_port = false;
  bool no_starboard = false;
};
Rule19Turns rule19_forbidden_turns(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);
// The same with past_close_quarters() already known (process() asks it
// once per cycle for this and draw_clear()) and whether own overtakes her
// as held for the situation (held_overtaking()); the overload above asks
// both now.
Rule19Turns rule19_forbidden_turns(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                   bool past, bool overtaking);
// She is past and clear of close quarters (past_and_clear with d_cq, the
// give-way test without a situation): 19(d)(ii) lets own turn back.
bool past_close_quarters(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);

// No close-quarters situation is developing with her (19(d) asks the
// avoiding action, and its limits (i) and (ii), only while one is): the
// range is at least d_cq, on present courses no situation would start with
// her (start(): CPA below d_cq within the time own needs to act for it),
// and own's way back to its next target (way_back_keeps) keeps d_cq from
// her, and near her the closest approach already made (achieved_m, NaN:
// none; with end_return_margin, fading to d_cq alone as the range opens to
// end_return_far_ratio x d_cq, as past_and_clear weighs it for a stand-on
// ship): a turn back that led to a second, closer approach would be an
// alteration towards her before the closest approach. A ship beside own on a near-parallel course at about own's speed,
// abeam at a steady range, is never past by the range rate, which flickers
// about zero or closes by centimetres a second (a CPA inside d_cq an hour
// away); while this holds (held_clear()) rule 19 forbids no turn and lays
// no line over her, and own turns back.
bool no_close_quarters_developing(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                  double achieved_m);
// [m] The limit the way back keeps when no_close_quarters_developing()
// holds (d_cq, or the faded closest approach made); NaN when it does not.
double no_close_quarters_limit_m(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                 double achieved_m);

// Past her closest approach, or at it: the range opening, or closing by so
// little that on present courses she keeps d_cq and, within the time own
// needs to act (start()'s horizon), comes no more than
// situation.end_return_margin x d_cq closer (a ship at a steady
// range beside own, the range rate about zero: no close-quarters situation
// is developing, and the range rate's sign alone flips from cycle to
// cycle). draw_clear() and let_her_draw_ahead() ask it.
bool past_closest_approach(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);

// Past her closest approach (past_closest_approach()), she abeam or abaft the
// beam, and 19(d)(ii) still forbids the turn back towards her (not past and
// clear of close quarters, rule19_forbidden_turns): own is held on its
// avoiding course and draws clear by speed, when keeping it opens the range
// along the track faster (v_own - v_along) than slowing to steerage way
// would let her draw ahead (v_along - v_steer; v_along: her speed along
// own's heading). The combiner would slow to turn in to a target far to the
// side, a turn it may not make, and settle at her speed beside a slower
// ship with the range never opening to the end; beside a ship as fast as
// own that slowing is what lets her pass ahead, and nothing is asked. Nor
// once own's next target is abeam or abaft own's beam: running on would
// only take own away from it (and towards the edge of the area).
bool draw_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);
bool draw_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool past);

// The runaway's answer, the other half of draw_clear(): past her closest
// approach (past_closest_approach()), at any range while she holds own off
// its way back (choose_fall_back() weighs holding on against falling
// back; a ship at a steady range with no close quarters developing is
// held_clear(), which frees the way back), she abeam or abaft the beam on the side
// of own's next target, so that 19(d)(ii) forbids the turn back towards it
// (own's way back would cross her bow inside d_cq), and keeping speed
// would draw own ahead of her more slowly than slowing to steerage way
// would let her draw ahead (v_own - v_along <= v_along - v_steer; v_along
// her speed along own's heading, above steerage way): own ahead of a ship
// on its quarter on about her course and speed never draws clear by
// running on, and its turn away grows round to her course (the runaway
// class: thesis-m2-12-rv ran 458-515 m ahead of her for 440 s, 133 deg off
// its goal). Rules 19(e), 8(e) and 6: reduce speed so that she draws
// ahead, then turn back astern of her once that way back keeps d_cq
// (past_close_quarters, on_way_back or held_clear lift (ii)).
// process() holds it (Rule19State::fall_back) from this test until
// fall_back_over().
bool let_her_draw_ahead(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool past);
// How own falls back (choose_fall_back()): on its heading, or turned away
// from her (19(d)(ii) allows the turn away; she on own's quarter, slowing
// on her track alone lets her run up close), at a reduced speed, predicted
// with her holding course and speed until own's straight way back to its
// next target at cruise speed keeps d_cq (field_reach_m) and the closest
// approach made on the way (her drawn ahead, the range opening). Candidates:
// headings own's + away x avoid_alteration_rad x j / first_turn_steps (j =
// 0..first_turn_steps) times speeds steerage way + (v0 - steerage) x k /
// first_speed_steps (k = 0..first_speed_steps - 1), and holding course and
// speed (hold_on). The one with the largest closest approach (up to
// field_reach_m: beyond it all are alike) wins, then the soonest back +
// arrival (as choose_first_manoeuvre()). When holding on wins, no fall back
// is made (heading NaN, hold_on): she passes clear as soon by own's keeping
// on, and slowing would only let her run up closer (coastal-m2-08-rv: held
// on, she passed 625 m off and the way back was free after 217 s; slowed
// to 3.18 m/s, 580 m, d_cq 600 m, and own reached its goal 273 s later).
struct Rule19FallBack {
  double heading_rad = std::numeric_limits<double>::quiet_NaN();  // NaN: none predicted
  double speed_mps = 0.0;
  double min_range_m = 0.0;  // [m] predicted closest approach
  double back_s = 0.0;       // [s] predicted time the way back is free
  double side = 0.0;         // +1: she (and the way back) to port of own, -1: to starboard
  bool hold_on = false;      // holding course and speed is the best: no fall back (heading NaN)
};
Rule19FallBack choose_fall_back(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);

// The fall back's way back is free (its end, as choose_fall_back() predicts
// it): she is not approaching, beyond the field's reach
// (Rule19Config::field_reach_m()), and own's straight way back for its next
// target at its way-back speed keeps that reach. True with no target.
bool fall_back_way_back_free(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);

// The held speed reduction of let_her_draw_ahead() ends: 19(d)(ii) no
// longer forbids the way back (`lifted`: its way back free,
// fall_back_way_back_free(), on the way back or no close quarters developing), she makes no more than steerage way, or no more
// along her course than own at the fall back's speed `fall_back_mps` on the
// fall back's heading `fall_back_rad` (she does not draw ahead of own; NaN:
// own's present heading, the fall back holds course), own has no next
// target, or another ship not in sight closes into close quarters (start():
// her own limits and the field answer that one; the reduction was weighed
// for this ship alone).
bool fall_back_over(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, bool lifted,
                    double fall_back_mps,
                    double fall_back_rad = std::numeric_limits<double>::quiet_NaN());

// 19(e): a close-quarters situation with `other` can no longer be avoided
// (approaching, d_cpa < d_cq, and the range < d_cq or t_cpa <
// avoid_alteration / omega_max). Says nothing about the bearing.
bool close_quarters_unavoidable(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);

// [m/s] 19(e) steerage way of the own class.
double steerage_speed_mps(const WorldView& world, const Rule19Config& cfg);

// Rule 19's first manoeuvre for a ship on the port side that crosses towards
// starboard, one abaft the starboard beam that crosses towards port (her
// track crosses ahead of own from her side; the legs below then turn to
// port, away from her, which 19(d)(ii) allows; the field alone reacted only
// once she was about d_cq off), or one forward of the starboard beam that
// crosses towards port while own overtakes her (the legs pass round her
// stern) (19(d): "avoiding action", course or speed or both;
// 19(e) allows the speed change; 19(d)(i) leaves no port turn, and the
// starboard turn runs with her while the way back crosses her track): the
// candidate actions are predicted with both ships' motion (own a point at
// its turn rate and acceleration, she holding course and speed) and the one
// that keeps d_cq and brings own to its next target soonest wins:
//  - hold course and reduce speed to v (steerage way and first_speed_steps
//    - 1 speeds between it and the present one), resuming the present
//    speed once that, on the course to the target, keeps d_cq from her: a
//    slow ship crossing ahead is let through;
//  - hold course and take all way off (19(e): "if necessary"), resuming
//    as above; weighed only with her alone and forward of the beam, no
//    reduction above clear and a
//    leg clear, and taken only when it reaches the target sooner than that
//    leg by more than a turning time (avoid_alteration_rad / omega_max):
//    a ship as fast as own crossing from the port bow on a course that
//    every starboard leg runs with is let through ahead;
//  - alter to starboard by avoid_alteration_rad x j / first_turn_steps
//    (j = 1..first_turn_steps; 19(d)(i) forbids port) at the present speed,
//    and to port by the same steps when own overtakes her (`overtaking`:
//    held_overtaking(); (i) excepts a vessel being overtaken, rule 13 lets
//    the overtaking ship pass on either side: a port leg goes astern of a
//    slow ship crossing ahead towards starboard),
//    turning back only once 19(d)(i), (ii) allow it and the straight way
//    back keeps d_cq and the closest approach made so far on the leg (it
//    stays behind own: no second, closer approach after the turn back;
//    for a ship own overtakes, a way back that does not cross her track
//    keeps d_cq only: it passes her as an overtaking ship, leg_may_end()).
// A candidate that comes within d_cq (field_reach_m) of her is out (the
// stop: within d_cq of the give-way line laid over her). Back: the time the way
// back (or the speed) is resumed, i.e. the time spent in the encounter
// ("until danger of collision is over", 19(e)); arrival: back plus the way
// back's turn at omega_max, its run at the present speed and what regaining
// that speed costs. Cost: back + arrival, the time in the encounter and the
// time to the target counted alike (a turn that crosses ahead of her and
// is free to turn back only long after she has passed loses to letting her
// cross, though it may arrive a little earlier). Only a speed reduction is
// carried out by the rule as an upper speed limit, the course left to the
// field. A turn that wins is carried out by the rule too (process()): a
// course line along the chosen leg (stand_on_line) holds own on it from the
// first cycle, as the prediction turns at once, until the prediction's own
// test for the way back holds for own now (leg_may_end()); the field alone
// turned later and less than the prediction, and came back long after it.
// Ran once, on the situation's first cycle.
//
// The fallback, with other ships not in sight weighed: when no candidate
// keeps d_cq from all of them (two or three ships converging leave no
// course or speed clear of every one: thesis-m3-04-rv, a sailing vessel
// crossing from the port bow and two ships from the port side; at 1bcfc78
// the field alone then answered, 340 m short of the goal at the end), close
// quarters cannot be avoided by the first manoeuvre. Each
// candidate is predicted through its close-quarters approaches instead of
// being dropped at the first, and scored by the closest it comes to any
// ship, on its way out and its straight way back, as a fraction of that
// ship's d_cpa_max (clear weather's risk-of-collision limit, the yardstick
// the ships would use in sight). 19(e) decides the kind: a vessel that
// cannot avoid close quarters reduces her speed to the minimum at which she
// can be kept on her course. So the fallback is a speed reduction holding
// course, with a way back, that keeps every ship at d_cpa_max or more (the
// one keeping them farthest), carried out as any winning reduction; when
// none does, nothing is chosen and the field answers, as before. Measured
// worse than that (the sweep's thesis restricted half): taking the leg that
// keeps the largest fraction (thesis-m3-04-rv: a 90 deg leg held 220 s,
// 1.4 km off the track, and no longer back on passage in time), and taking
// a reduction to steerage way whatever it keeps (thesis-m2-08-rv: 0.57
// d_cpa_max predicted; at 2 m/s the field circled own through 180 deg to
// port, failing 19(d)(i), where the field alone passed). The situation's
// debug note (Situation::note) says what was chosen and, for the fallback,
// which ship decided it (the closest predicted approach).
struct Rule19FirstManoeuvre {
  bool by_speed = false;         // reduce speed (and hold course) rather than turn
  double speed_mps = 0.0;        // [m/s] the reduced speed (by_speed)
  double cruise_mps = 0.0;       // [m/s] own's speed when it was chosen (resumed later)
  double back_speed_s = 0.0;     // [s] predicted time back on passage, best speed candidate (inf: none keeps d_cq)
  double arrival_speed_s = 0.0;  // [s] predicted arrival at the next target, best speed candidate
  double back_turn_s = 0.0;      // [s] the same for the best turn candidate
  double arrival_turn_s = 0.0;   // [s]
  // [rad] the heading of the best turn candidate's leg (NaN: none keeps d_cq)
  double leg_rad = std::numeric_limits<double>::quiet_NaN();
  // [rad] For a ship overtaken ahead on about own's course: her course,
  // which the leg steers once own is parallel_offset_m [m] (d_cq) off her
  // track on the leg's side (NaN: a leg of one heading).
  double parallel_rad = std::numeric_limits<double>::quiet_NaN();
  double parallel_offset_m = std::numeric_limits<double>::quiet_NaN();
  bool overtaken_ahead = false;  // the leg passes a ship overtaken ahead (leg_may_end())
  // The fallback chose (see below): no candidate keeps d_cq from every ship
  // weighed; worst_ratio is the chosen one's closest predicted approach to
  // any of them as a fraction of that ship's d_cpa_max, worst_ship the ship.
  bool fallback = false;
  double worst_ratio = std::numeric_limits<double>::quiet_NaN();
  std::string worst_ship;
};
Rule19FirstManoeuvre choose_first_manoeuvre(const WorldView& world, const ShipSnapshot& other,
                                            const Rule19Config& cfg, bool overtaking = false);
// The situation's debug note for the first manoeuvre chosen (Situation::
// note; empty when none was): what it is, and for the fallback the ship
// that decided it and how close it comes. heading_rad: own's heading then.
std::string first_manoeuvre_note(const Rule19FirstManoeuvre& m, const std::string& her, double heading_rad);
// The situation's note of a fall back decided (choose_fall_back()): its
// alteration and speed, or holding on; "" for none predicted.
std::string fall_back_note(const Rule19FallBack& f, const std::string& her, double heading_rad);
// Own, back at `cruise_mps` on the course to its next target, or on its
// present heading as far, keeps d_cq (field_reach_m) from `other` (both
// holding course and speed): a speed reduction may end. True without a
// target.
bool resume_keeps_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                        double cruise_mps);

// The first manoeuvre's starboard leg (heading leg_rad, at cruise_mps) is
// over: the prediction's test for turning back holds now (straight for the
// next target at cruise_mps keeps field_reach_m and the closest approach
// already made, achieved_m, up to way_back_clear_m(): the closest approach
// stays behind own, the turn back to port does not lead into a second,
// closer one inside the situation's end distance; except for a
// ship own overtook at the situation's start (`overtaking`,
// Rule19State::overtook) when that way does
// not cross her track: passing her on the side own is on, as an
// overtaking ship, it keeps field_reach_m, close quarters, only;
// 19(d)(i) and (ii)
// allow the turn: the way choose_first_manoeuvre() ends its turn
// candidates), or the leg itself no longer keeps d_cq from her (she has
// altered), or another ship not in sight closes into close quarters as well
// (the leg was predicted with her alone; the field weighs them all). True
// without a target.
// For the overtaking leg past a ship ahead on about own's course
// (overtaken_ahead, choose_first_manoeuvre()) the way back keeps d_cq
// (close_quarters_m) from her centre, as on_way_back() does once own turns
// back: she passed abeam at d_cq off her track, where the field's line is
// no nearer than her centre, and the line's reach on the way back is that
// limit less half the line.
bool leg_may_end(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double leg_rad,
                 double cruise_mps, double achieved_m, bool overtaking = false, bool overtaken_ahead = false);

// Rule 2(b)'s departure from 19(d) (see the header): for `other` forward of
// the beam (not the abeam sector), approaching with a CPA below d_cq, when
// `turns` (what 19(d) forbids for her this cycle) together with the limits
// of every other ship not in sight closing on own (rule19_forbidden_turns:
// approaching within end_clear_ratio x her d_cq, or a situation would
// start with her) forbid both sides, and own taking all way off on its
// heading (decelerating at a_min) would still have her hull pass within
// departure_hull_frac x the passing distance (situation d_cpa_max) of own's
// (range less half the two lengths; rule 8(d)'s least acceptable pass: the
// immediate danger of rule 2(b); within d_cq alone 19(e) answers).
// The immediate danger first: none when another of those ships forward of
// the beam comes within its d_cq sooner (its departure weighs this one).
// Weighed every cycle until one is made (process(): once per situation).
// Candidates, predicted with every ship not in sight holding course and
// speed, own at its turn rate and holding max(speed, steerage way):
// alterations of avoid_alteration_rad x j / first_turn_steps to either side
// (j = 1..first_turn_steps) to either side, and the stop. Each is scored by its closest
// approach to any of those ships as a fraction of that ship's d_cq, capped
// at 1 (beyond d_cq no close quarters: alike), over a horizon of 1.5 x her
// t_cpa and at least 4 turning times (avoid_alteration_rad / omega_max).
// The highest score wins, then the side 19(d) allows for her (the
// departure is from the other ships' limits; from hers only when that keeps
// every ship clearly farther off), then the smallest alteration; it is made
// when it scores departure_min_gain more than the stop. leg_rad NaN: none.
struct Rule19Departure {
  double leg_rad = std::numeric_limits<double>::quiet_NaN();  // [rad] the leg's heading
  double speed_mps = 0.0;    // [m/s] the way kept
  double hold_s = 0.0;       // [s] her predicted closest approach on the leg plus a turning time
  double score = 0.0;        // [-] the leg's closest approach / d_cq of that ship (capped at 1)
  double stop_score = 0.0;   // [-] the same for taking all way off
  std::string worst_ship;    // the ship of the leg's closest approach (the immediate danger it weighs)
  std::string forbidder;     // the ships whose 19(d) limits forbid the leg's side ("t2" or "t1, t3")
};
Rule19Departure choose_departure(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg,
                                 const Rule19Turns& turns);
// The departure held (process()) is over: she is past (the range opening),
// own has no next target, or own's straight way to it at speed_mps keeps
// her field's reach (field_reach_m): 19(d) and its way back answer her
// again.
bool departure_over(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double speed_mps);
// The situation's note for a departure (Situation::note).
std::string departure_note(const Rule19Departure& d, const std::string& her, double heading_rad);

// What a rule-19 situation keeps (Situation::rule_state).
struct Rule19State {
  bool steerage = false;  // 19(e) applied: steerage way until resuming cruise_mps keeps d_cq
  // [m] own is on its way back: d_cq when that way was first clear of close
  // quarters (past_and_clear); NaN before and once it no longer is.
  double way_back_limit_m = std::numeric_limits<double>::quiet_NaN();
  // [m] The line's reach on the way back (the limit less half the line),
  // kept once set: NaN before own is first on its way back.
  double way_back_reach_m = std::numeric_limits<double>::quiet_NaN();
  bool chosen = false;    // the first manoeuvre was chosen (choose_first_manoeuvre)
  // The first manoeuvre's speed reduction holds, to slow_mps [m/s] (0:
  // all way off), until resuming speed keeps clear (resume_keeps_clear).
  bool slowed = false;
  double slow_mps = 0.0;
  double cruise_mps = 0.0;  // [m/s] the speed it resumes (or the leg's speed)
  // Own overtakes her, for 19(d)(i) (held_overtaking()); unset before the
  // situation's first cycle.
  std::optional<bool> overtaking;
  // Own overtook her on the situation's first cycle (the first value of
  // `overtaking`, kept once that is over): the encounter was an overtaking,
  // for the leg's way back (leg_may_end()).
  bool overtook = false;
  // [rad] the first manoeuvre's starboard leg while own is held on it (NaN:
  // none, or it ended: leg_may_end).
  double leg_rad = std::numeric_limits<double>::quiet_NaN();
  // [s] sim time the leg ends at the latest: the prediction's turn back plus
  // a turning time through avoid_alteration_rad (she did not do as assumed).
  double leg_until_s = 0.0;
  // [rad] The overtaking leg's second course (Rule19FirstManoeuvre::
  // parallel_rad), steered once own is parallel_offset_m [m] off her track
  // on the side leg_side (> 0: her port side); NaN once steered, or none.
  double parallel_rad = std::numeric_limits<double>::quiet_NaN();
  double parallel_offset_m = 0.0;
  double leg_side = 0.0;
  bool overtaken_ahead = false;  // the leg is the overtaking leg (leg_may_end()'s limit)
  // The first manoeuvre is the fallback's (choose_first_manoeuvre; debug,
  // tests).
  bool fallback = false;
  // [m] No close quarters developing with her (held_clear()): the limit
  // own's way back keeps; NaN while there is none.
  double clear_limit_m = std::numeric_limits<double>::quiet_NaN();
  // Own slows to steerage way so that she draws ahead (let_her_draw_ahead),
  // until fall_back_over().
  bool fall_back = false;
  double fall_back_rad = std::numeric_limits<double>::quiet_NaN();  // [rad] its heading (choose_fall_back)
  double fall_back_mps = 0.0;                                       // [m/s] its speed
  double fall_back_side = 0.0;     // Rule19FallBack::side
  double fall_back_until_s = 0.0;  // [s] at the latest: the predicted end plus a turning time
  // Rule 2(b)'s departure (choose_departure) while it is held: its leg, its
  // way and its end at the latest; `departed`: it was made (once per
  // situation).
  bool departed = false;
  double departure_rad = std::numeric_limits<double>::quiet_NaN();
  double departure_mps = 0.0;
  double departure_until_s = 0.0;
  bool departure_port = false;  // the leg is to port
};

// no_close_quarters_developing(), held as one turn back: once it holds,
// it stays while own is at least d_cq off and the way back keeps the limit
// of that moment (st.clear_limit_m), not while the present course's CPA
// says so (it moves as own turns back, and a situation seemed to start
// half-way round: deep_sea-m2-11-rv stopped its turn back 56 deg short of
// the goal course and met her again). Updates st; true while clear.
bool held_clear(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double achieved_m,
                Rule19State& st);

// 19(d)(i)'s "vessel being overtaken", held for the situation as rule
// 13(d) holds it: decided on the first cycle (is_overtaking), then kept,
// an overtaking until own is finally past her (overtaking_over), a
// crossing to the end. Asked every cycle, the
// test flickers for a slow ship crossing ahead: as own turns away her
// bearing of own swings across the 22.5 deg abaft her beam, and slowed to
// about her speed own goes above and below it every few tenths of a
// second, so (i)'s port limit switched on and off and own swung back
// towards her before the closest approach. Once over, it stays over: a
// ship own has passed that comes forward of the beam again is not being
// overtaken. Updates st.overtaking.
bool held_overtaking(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, Rule19State& st);
// Own's overtaking of her is over: she has left (i)'s forward sector
// (abaft the beam and the abeam sector: own is past her). Geometry only,
// no time constant. Not own's speed or the range rate: own's turn away to
// pass her slows it to about her speed and opens the range for a while
// (coastal-b000-c000-k0.5-power-rv: an end there forbade the port turn back
// and held own on its alteration to the edge of the area).
bool overtaking_over(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg);

// The way back, one decisive turn: once she is past and clear of close
// quarters (past_and_clear with d_cq: the range opening, at least d_cq, the
// way back to the next target at own's turn rate keeps d_cq) and that way
// back keeps the closest approach already made (achieved_m, the
// situation's least range, up to way_back_clear_m(): the closest approach
// stays behind own, the turn back, to port for a ship that passed on the
// port side, comes after it, or passes her past and clear of close quarters),
// own turns back, and keeps turning while the predicted closest approach of
// that way back stays at least the larger of the two at that moment
// (st.way_back_limit_m). Not the
// range rate nor the range against today's d_cq: turning towards her holds
// the range steady (it flickers between closing and opening), and d_cq's
// time term grows as own's speed comes back, so both would bind (ii) again
// half-way round and reverse the turn (three reversals where one out and
// one back are allowed). `past` is past_close_quarters(world, other, cfg).
// Updates st; true while own is on that way back.
bool on_way_back(const WorldView& world, const ShipSnapshot& other, const Rule19Config& cfg, double achieved_m,
                 bool past, Rule19State& st);

// The alterations forbidden on the way back: (i) for a ship forward of the
// beam (not the abeam sector), unless own overtakes her (`overtaking`:
// held_overtaking(); process() passes it false while a port turn would
// cross her bow, port_turn_crosses_her_bow()); (ii) none, the way back
// keeps close quarters.
Rule19Turns rule19_way_back_turns(const WorldView& world, const ShipSnapshot& other, bool overtaking);

// A visibility rule (rule_module.h VisibilityRule).
class Rule19RestrictedVisibility : public VisibilityRule {
 public:
  explicit Rule19RestrictedVisibility(Rule19Config cfg = {}) : cfg_(cfg) {}
  const char* tag() const override { return "rule19"; }
  const char* phrase(const Situation&) const override { return "restricted visibility, close quarters with"; }
  bool in_sight(const WorldView& world, const ShipSnapshot& other, bool was_in_sight) const override;
  // None while the pair is in sight (without hysteresis).
  std::optional<Situation> start(const WorldView& world, const ShipSnapshot& other) const override;
  bool end(const WorldView& world, const ShipSnapshot& other, const Situation& s) const override;
  void process(const WorldView& world, const ShipSnapshot& other, Situation& s,
               BehaviorData& data) const override;
  const Rule19Config& config() const { return cfg_; }

 private:
  Rule19Config cfg_;
};

}  // namespace helmsman
