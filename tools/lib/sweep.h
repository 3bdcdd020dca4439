// The COLREG encounter sweep (tools/helmsman-sweep): encounter sets generated
// from a seed, each case a scenario file with `expectations:` derived from
// the COLREG role of own at the first risk of collision, and the pass-rate
// table of a sweep's results. The runner (tools/sweep.cpp) writes the cases,
// runs them with tools/helmsman-run and checks them with expectations.h.
//
// Geometry. Own ("own", power-driven, autonomous) starts at the origin
// heading east (0 rad) at its speed v. Each target holds course and speed
// and meets own's straight track at a time T: on straight tracks the closest
// approach is at T and only `miss` metres (seeded, a fraction of the
// scale's passing distance) apart, so there is a real risk of collision
// unless someone acts. Both tracks being straight, the bearing of the target
// is (nearly) constant until the closest approach: the role at the first
// risk is the role at the start.
//
// One target: relative bearing beta (every 15 deg) x relative course chi
// (every 30 deg). A collision course needs the relative velocity to point
// from the target at own, v_t - v_o = -sigma |v_o| (cos beta, sin beta) with
// sigma > 0; with v_t = k |v_o| (cos chi, sin chi) that fixes the speed ratio
// k = sin(beta) / sin(beta - chi) (sigma = -sin(chi) / sin(beta - chi)). So
// the three axes of bearing, course and speed ratio have two degrees of
// freedom: a (beta, chi) pair is kept when its k lies in one of the bands
// around 0.5, 1 and 1.5 (speed_bands), and the case is labelled with that
// band. Dropped (counted in SweepSet::dropped): pairs with no collision
// course (sigma <= 0: the target draws away or runs parallel), a k outside
// the bands, or a closing speed below min_closing_ratio v. On the lines
// where sin(beta - chi) = 0 (dead ahead or astern on the same or reciprocal
// course) k is free and each band's centre that closes is used.
//
// Two or three targets: drawn at random (relative course uniform, speed
// ratio uniform in [0.5, 1.5], meeting times spread about T), each on a
// collision course with own as above, redrawn until the targets' straight
// tracks keep a passing distance from each other's.
//
// Roles (derive_role, at the first risk, own power-driven): rule 13 first
// (own more than 22.5 deg abaft the target's beam and faster: own overtakes,
// gives way; the target abaft own's beam and faster: own is overtaken, stands
// on), then rule 18 by type (a sailing, fishing, restricted or not-under-
// command target: own gives way), then rule 14 (courses reciprocal within
// 15 deg: give way, to starboard) and rule 15 (target on the starboard side
// or dead ahead: give way, pass astern; on the port side: stand on). In
// restricted visibility (sight_ratio below 1) the steering rules of section
// II do not apply: role rule19.
//
// Deterministic: the random numbers come from std::mt19937 (its sequence is
// fixed by the standard) seeded per case from the seed and the case's key,
// so a case id names the same case for a seed whatever else is generated.
#pragma once

#include "common/geometry.h"
#include "common/scenario.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace helmsman {

enum class SweepScale { thesis, coastal, deep_sea };
const char* to_string(SweepScale s);  // "thesis", "coastal", "deep_sea"

// One vessel class of a scale.
struct SweepClass {
  double length_m = 0.0;
  double beam_m = 0.0;
  double height_m = 0.0;
  double omega_max_radps = 0.0;  // [rad/s] at service speed: turning radius v / omega
  double a_max_mps2 = 0.0;       // [m/s^2] > 0
  double a_min_mps2 = 0.0;       // [m/s^2] < 0
  const char* note = "";         // where the numbers come from
};

// A scale: own's class and speed, the targets' classes by type, and the
// thresholds the expectations take from it.
struct ScaleSpec {
  SweepScale scale = SweepScale::thesis;
  double speed_mps = 0.0;   // own's service speed (v_max)
  SweepClass own;           // also power-driven, restricted and NUC targets
  SweepClass sailing;       // sailing targets
  SweepClass fishing;       // fishing targets
  // [m] the passing distance a prudent master aims at in open water (CPA of
  // the hull centres); the table reports the achieved one against it.
  double passing_distance_m = 0.0;
  // [m] range at the start when the closing speed is own's speed; the
  // start range is this times closing speed / v, within the T limits.
  double nominal_range_m = 0.0;
  const char* passing_note = "";

  // Turning time: 90 deg at omega_max.
  double turn_time_s() const;
  // The last-moment phase (rule 17(a)(ii)/(b)) begins at this t_cpa: two
  // turning times (pi / omega_max). Give-way action must begin before it,
  // the stand-on vessel keeps course and speed until it.
  double last_moment_tcpa_s() const;
};
const ScaleSpec& scale_spec(SweepScale s);

// Generator settings; every number documented, defaults used by the tool.
struct SweepOptions {
  uint32_t seed = 2026;
  std::vector<SweepScale> scales = {SweepScale::thesis, SweepScale::coastal, SweepScale::deep_sea};
  std::vector<int> target_counts = {1, 2, 3};
  bool good_visibility = true;        // the cases in sight (rules 13-18)
  bool restricted_visibility = true;  // the same cases in restricted visibility (rule 19)
  double restricted_sight_ratio = 0.4;  // [-] (0, 1): rule 6 slows own to 1 - (1 - r)^2 = 64 % of v_max
  bool autonomous_targets = false;    // targets plan too (goal: their straight track continued)
  double bearing_step_deg = 15.0;     // one target: relative bearing grid
  double course_step_deg = 30.0;      // one target: relative course grid
  std::vector<double> speed_ratios = {0.5, 1.0, 1.5};  // band centres
  double speed_band_half_width = 0.25;  // [-] k within centre +- this is that band
  double min_closing_ratio = 0.25;    // [-] closing speed below this x v: dropped (T would be too long)
  double miss_fraction = 0.2;         // [-] straight-track CPA up to this x passing distance (seeded)
  double max_time_factor = 2.5;       // [-] T <= this x nominal_range / v (slow overtaking is shortened)
  double min_meet_turn_times = 4.0;   // [-] T >= this many turning times: time for a whole manoeuvre
  int multi_cases = 12;               // per scale and target count (2, 3), per visibility
  double multi_time_spread = 0.35;    // [-] meeting times T (1 +- spread) apart, multi-target
  // After the encounter own goes on along its track: the goal lies this many
  // passing distances plus after_lengths lengths beyond the meeting point.
  double after_passing = 3.0;
  double after_lengths = 10.0;
  double time_margin = 1.25;  // [-] goal_reached allows distance / v x this (+ turning and stopping)
};

// Own's COLREG role towards one target.
enum class SweepRole { give_way, stand_on, rule19 };
const char* to_string(SweepRole r);

struct EncounterRole {
  std::string rule;        // "rule13", "rule18", "rule14", "rule15", "rule19"
  SweepRole role = SweepRole::give_way;
  std::string label;       // table row: "give-way rule 15", "stand-on rule 13", "rule 19", ...
  std::string why;         // one line: which rule applies and why
  double bearing_deg = 0.0;  // relative bearing of the target from own's heading, (-180, 180], > 0 port
  bool target_on_starboard = false;  // bearing in (-180, 0) or dead ahead (|bearing| < 1 deg)
  bool target_forward_of_beam = false;
  bool own_overtaking = false;
  bool target_overtaking = false;
  bool head_on = false;
  std::string in_sight_label;  // rule19: the role the case has in sight
};

struct SweepShipState {
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  VesselType type = VesselType::power_driven;
};

// The COLREG role of `own` towards `target` at this moment (rule 13, then 18,
// then 14/15; rule 19 when restricted).
EncounterRole derive_role(const SweepShipState& own, const SweepShipState& target, bool restricted_visibility);

// Closest approach of two ships on straight tracks from t = 0: distance [m]
// and time [s] (0 when they are not closing).
struct StraightCpa {
  double distance_m = 0.0;
  double t_s = 0.0;
};
StraightCpa straight_cpa(const SweepShipState& a, const SweepShipState& b);

struct SweepTarget {
  std::string name;  // "t1", ...
  SweepShipState state;
  SweepClass cls;
  double meet_time_s = 0.0;  // T: straight-track closest approach
  double miss_m = 0.0;       // straight-track CPA distance
  double speed_ratio = 0.0;  // k = speed / own speed
  EncounterRole role;
};

// One expectation of a case, written as one YAML flow mapping.
struct SweepExpectation {
  std::string kind;
  std::string other;                      // "" when the kind has none here
  std::vector<std::pair<std::string, std::string>> fields;  // written as given
  std::string reason;
};

struct SweepCase {
  std::string id;  // also the scenario name: e.g. "thesis-b045-c270-k1.0-fishing", "deep_sea-m3-07-rv"
  SweepScale scale = SweepScale::thesis;
  bool restricted = false;
  double sight_ratio = 1.0;
  double own_speed_mps = 0.0;  // at the start (restricted: the rule 6 limit)
  Vec2 goal_m = Vec2::Zero();
  std::vector<SweepTarget> targets;
  double duration_s = 0.0;
  double goal_within_s = 0.0;
  double area_length_m = 0.0, area_width_m = 0.0;
  std::string speed_band;   // one target: "0.5", "1.0", "1.5"; multi: "mixed"
  std::string role_label;   // one target: its role's label; multi: "multi"
  std::string description;  // role derivation, for the YAML
  std::vector<SweepExpectation> expectations;
  bool autonomous_targets = false;
};

struct SweepSet {
  std::vector<SweepCase> cases;
  // Combinations not generated, by reason ("no collision course at that
  // bearing and course", "speed ratio outside the bands", ...).
  std::map<std::string, int> dropped;
  int dropped_total() const;
};

// Every case of the options, in a fixed order (scale, then target count, then
// the grid or the draw index, good visibility before restricted).
SweepSet generate_sweep(const SweepOptions& options);

// The case as a scenario file (map, classes, ships, run, expectations).
std::string sweep_case_yaml(const SweepCase& c);

// A deterministic sample of about n cases spread over scales, roles, target
// counts and visibility: the groups are taken in turn, each group's cases
// evenly spaced. Keeps the cases' order.
std::vector<SweepCase> sample_cases(const std::vector<SweepCase>& cases, size_t n);

// ---------------------------------------------------------------------------
// Results and the table.

struct SweepOutcome {
  std::string id;
  std::string scale;
  std::string role_label;
  int targets = 1;
  bool restricted = false;
  bool pass = false;
  bool collision = false;
  std::string error;            // run or check failure ("" if none)
  double min_hull_m = -1.0;     // smallest min_hull_distance measured over the targets (-1: none)
  double passing_distance_m = 0.0;
  double wall_s = 0.0;          // informative only
  std::vector<std::string> failures;  // "kind: description: measured" of each failed expectation
  std::vector<std::string> failed_kinds;
};

// Pass rates per role, per scale, per target count and per visibility, the
// failed expectations by kind and the wall time per case at each scale.
// markdown: tables in Markdown.
std::string format_sweep_table(const std::vector<SweepOutcome>& outcomes, bool markdown);

// The results file (OUT/results.tsv): a header line, then one line per
// outcome: id, scale, targets, role, visibility, pass, collision, min_hull_m,
// passing_m, wall_s, failed kinds (comma separated). The failure texts are
// not kept.
std::string results_tsv(const std::vector<SweepOutcome>& outcomes);
// Reads it back; throws std::runtime_error naming the line of a malformed one.
std::vector<SweepOutcome> parse_results_tsv(const std::string& text, const std::string& name_for_errors);

// Known failures: "CASE_ID  reason" per line, '#' comments, blank lines.
// Throws std::runtime_error naming the file and line for a line without a
// reason or a repeated id.
std::map<std::string, std::string> parse_known_failures(const std::string& text, const std::string& name_for_errors);

}  // namespace helmsman
