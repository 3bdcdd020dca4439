// The expectation kinds, their fields, ranges and documentation.
#include "tools/lib/expectation_detail.h"

#include <sstream>

namespace helmsman {

namespace expectation_detail {

namespace {

// ---------------------------------------------------------------------------
// The kinds. Field ranges are checked on parsing; every threshold a case
// depends on is `required` so that the scenario states it with its reason.


ExpectationField num(const char* name, bool required, double def, const char* unit, const char* doc) {
  return {name, FieldType::number, required, def, unit, doc};
}
ExpectationField txt(const char* name, bool required, const char* doc) {
  return {name, FieldType::text, required, 0.0, "", doc};
}

const char* const kOtherOptional = "other ship; unset: one result per other ship";
const char* const kOtherRequired = "other ship";
const char* const kFromS = "sim time of the reference heading (the course held before the encounter)";

// Kinds of an encounter: distance, side, turns, speed near the other ship.
void add_encounter_kinds(KindTable& t) {
  t.add({"no_collision", false, "no collision of own (unset ship: of any autonomous ship) with a ship or land", {}},
        {});
  t.add({"min_hull_distance",
         false,
         "smallest hull-to-hull distance (oriented rectangles) to the other ship; give min_lengths or min_m",
         {txt("other", false, kOtherOptional),
          num("min_lengths", false, 0.0, "own lengths", "at least this many own ship lengths"),
          num("min_m", false, 0.0, "m", "at least this distance")}},
        {kAny, kNonNegative, kNonNegative});
  t.add({"passes",
         false,
         "at the closest approach (hull centres) the other ship lies on this side of own",
         {txt("other", true, kOtherRequired), txt("side", true, "port or starboard")}},
        {});
  t.add({"first_turn",
         false,
         "the first alteration of at least min_deg from the heading at from_s goes this way",
         {txt("direction", true, "port or starboard"),
          num("min_deg", false, 10.0, "deg", "size of an alteration that counts"),
          num("from_s", false, 0.0, "s", kFromS)}},
        {kAny, kDegrees, kNonNegative});
  t.add({"passes_astern",
         false,
         "own never crosses the other's projected track line (its heading line) ahead of it (rule 15)",
         {txt("other", true, kOtherRequired)}},
        {});
  t.add({"stand_on",
         false,
         "own keeps the course and speed it had at from_s while t_cpa to the other is at least until_tcpa_s and "
         "the closest approach is still ahead (rule 17(a)(i))",
         {txt("other", true, kOtherRequired),
          num("until_tcpa_s", true, 0.0, "s", "the last-moment phase begins at this t_cpa"),
          num("heading_tol_deg", false, 5.0, "deg", "course kept within this"),
          num("speed_tol_frac", false, 0.05, "-", "speed kept within this fraction of the speed at from_s"),
          num("from_s", false, 0.0, "s", kFromS)}},
        {kAny, kNonNegative, kDegrees, kFraction, kNonNegative});
  t.add({"no_port_turn",
         false,
         "until the closest approach own's heading never goes more than max_deg to port of its heading at from_s "
         "(rule 17(c)); with past_m, the closest approach is the encounter's: once the range has opened to past_m "
         "after it (or opened at all from one beyond past_m), a later approach that keeps clear_m is a new one, "
         "without risk of collision",
         {txt("other", true, kOtherRequired), num("max_deg", false, 5.0, "deg", "tolerated port excursion"),
          num("from_s", false, 0.0, "s", kFromS),
          num("past_m", false, 0.0, "m", "she is past once the range has opened to this after the closest approach "
                                          "(0: the run's closest approach counts)"),
          num("clear_m", false, 0.0, "m", "with past_m: a later approach that keeps at least this range does not "
                                           "extend the encounter"),
          txt("while", false, "forward_of_beam: only the alteration made while she is forward of own's beam counts, "
                              "summed from the heading when she came forward (rule 19(d)(i); abaft the beam "
                              "19(d)(ii) applies, no_turn_towards); unset: from from_s on")}},
        {kAny, kDegrees, kNonNegative, kNonNegative, kNonNegative, kAny});
  t.add({"no_turn_towards",
         false,
         "until the closest approach, while the other lies abeam or abaft own's beam (relative bearing more than "
         "90° - abeam_deg from the bow), own's heading never moves more than max_deg towards the other's side from "
         "where it was when she came that far aft (rule 19(d)(ii))",
         {txt("other", true, kOtherRequired), num("max_deg", false, 5.0, "deg", "tolerated excursion towards her"),
          num("abeam_deg", false, 10.0, "deg", "\"abeam\" begins this far forward of the beam")}},
        {kAny, kDegrees, kDegrees});
  t.add({"max_speed_within",
         false,
         "from settle_s after the range to the other first falls below range_m, own's speed stays at most max_mps "
         "while the range is below range_m (rule 19(e): steerage way when close quarters cannot be avoided)",
         {txt("other", true, kOtherRequired), num("range_m", true, 0.0, "m", "the range that counts as close"),
          num("max_mps", true, 0.0, "m/s", "highest speed within it"),
          num("settle_s", false, 0.0, "s", "time allowed to slow down once within range_m")}},
        {kAny, kNonNegative, kNonNegative, kNonNegative});
  t.add({"early_action",
         false,
         "own's first alteration of at least min_change_deg from its heading at from_s is begun (start of the "
         "continuous turn that reaches it) before the closest approach while t_cpa >= min_tcpa_s (rules 8(b), "
         "16); t_cpa counts as infinite while the ships are not yet closing",
         {txt("other", true, kOtherRequired),
          num("min_change_deg", false, 20.0, "deg", "readily apparent alteration"),
          num("min_tcpa_s", true, 0.0, "s", "t_cpa at the start of the turn at least this"),
          num("from_s", false, 0.0, "s", kFromS)}},
        {kAny, kDegrees, kNonNegative, kNonNegative});
}

// Kinds of the voyage: back to the goal, speed and course keeping, TSAs,
// visibility, goal and route, channels.
void add_voyage_kinds(KindTable& t) {
  t.add({"returns_to_goal",
         false,
         "within within_s after the closest approach to the other (unset: the last of all others) own heads for "
         "its goal within max_deg, or has reached it (rule 8(d), back to track once past and clear)",
         {txt("other", false, "other ship; unset: after the last closest approach of all"),
          num("within_s", true, 0.0, "s", "time allowed after the closest approach"),
          num("max_deg", false, 10.0, "deg", "heading within this of the bearing to the goal"),
          num("past_m", false, 0.0, "m", "with other: the closest approach is the encounter's, as no_port_turn's "
                                          "past_m (0: the run's closest approach)"),
          num("clear_m", false, 0.0, "m", "with past_m: a later approach that keeps at least this range does not "
                                           "extend the encounter")}},
        {kAny, kNonNegative, kDegrees, kNonNegative, kNonNegative});
  t.add({"no_astern",
         false,
         "own's speed through the water never goes below -tolerance_mps (no going astern, rule 8)",
         {num("tolerance_mps", false, 0.05, "m/s", "numerical tolerance")}},
        {kNonNegative});
  t.add({"speed_kept",
         false,
         "from the first time own reaches 90% of its approach speed (the highest before the closest approach) "
         "until the closest approach to the other (unset: the last of all others) own keeps at least min_frac of "
         "that speed: a course change alone was enough (rule 8(e)); ticks within own's stopping distance of its "
         "goal (v^2 / 2|a_min| at the approach speed, plus a length) are left out",
         {txt("other", false, "other ship; unset: until the last closest approach of all"),
          num("min_frac", false, 0.5, "-", "share of the approach speed kept")}},
        {kAny, kFraction});
  t.add({"no_snaking",
         false,
         "between from_s and to_s (default: the goal or the end) own reverses its turn direction at most "
         "max_reversals times; only heading changes at >= min_rate_degps while making way (>= min_speed_frac "
         "v_max) count, and a turn counts once it exceeds min_angle_deg (hysteresis)",
         {num("max_reversals", true, 0.0, "-", "allowed reversals"),
          num("min_angle_deg", false, 5.0, "deg", "a smaller turn is course keeping"),
          num("min_rate_degps", false, 0.5, "deg/s", "a slower heading change is drift"),
          num("min_speed_frac", false, 0.1, "-", "heading changes below this share of v_max draw no path: ignored"),
          num("from_s", false, 0.0, "s", "start of the window"),
          num("to_s", false, 0.0, "s", "end of the window (unset: goal reached or end of run)")}},
        {kNonNegative, kDegrees, kNonNegative, kFraction, kNonNegative, kNonNegative});
  t.add({"tsa_lane",
         false,
         "while own's centre is in a lane of the TSA its heading is within max_deg of that lane's direction, and "
         "the lane in own's direction is used over at least min_fraction of the TSA's length alongside own's "
         "passage (the part between the projections of own's start and goal onto the TSA's axis) (rule 10(b))",
         {txt("tsa", true, "TSA name"), num("max_deg", false, 30.0, "deg", "largest deviation from the flow"),
          num("min_fraction", true, 0.0, "-", "share of the length alongside the passage travelled in the lane")}},
        {kAny, kDegrees, kFraction});
  t.add({"tsa_zone",
         false,
         "own's hull never overlaps the TSA's separation zone (rule 10(b)(ii), 10(e))",
         {txt("tsa", true, "TSA name")}},
        {});
  t.add({"tsa_crossing",
         false,
         "own crosses the TSA from one long side to the other, and while its centre is inside, its heading is "
         "within max_deg of perpendicular to the lanes (rule 10(c))",
         {txt("tsa", true, "TSA name"), num("max_deg", false, 15.0, "deg", "deviation from a right angle")}},
        {kAny, kDegrees});
  t.add({"tsa_avoided",
         false,
         "own's hull never overlaps the TSA (rule 10(h): a vessel not using it keeps clear)",
         {txt("tsa", true, "TSA name")}},
        {});
  t.add({"rule6_speed",
         false,
         "in each phase of constant visibility r, from settle_s after its start, own's speed stays within "
         "tolerance_frac above v_max - (1 - r)^2 v_max (eq. 4.11) and reaches that limit within tolerance_frac",
         {num("settle_s", true, 0.0, "s", "time allowed to slow down after a change"),
          num("tolerance_frac", false, 0.03, "-", "tolerance as a fraction of the limit")}},
        {kNonNegative, kFraction});
  t.add({"goal_reached",
         false,
         "own reports its goal reached (or its task done) within within_s",
         {num("within_s", true, 0.0, "s", "time limit from the start")}},
        {kNonNegative});
  t.add({"route_found", false, "the global planner publishes a valid route to own's goal", {}}, {});
  t.add({"keeps_starboard",
         false,
         "where own's centre projects onto the channel's centre line (given in own's direction of travel) more "
         "than end_margin_lengths from either end, it lies at least min_offset_beams to starboard of it (rule 9)",
         {{"centreline", FieldType::points, true, 0.0, "m", "centre line, [[x, y], ...] in the direction of travel"},
          num("end_margin_lengths", true, 0.0, "own lengths", "left out at each end: turning in and out"),
          num("min_offset_beams", false, 0.5, "own beams", "least offset of the centre to starboard")}},
        {kAny, kNonNegative, kNonNegative});
}

// Kinds that only annotate the plot.
void add_annotation_kinds(KindTable& t) {
  t.add({"expected_path",
         true,
         "the path a COLREG expert expects (thesis ch. 5), drawn on the plot",
         {{"points", FieldType::points, true, 0.0, "m", "[[x, y], ...]"}}},
        {});
  t.add({"plot_at",
         true,
         "sim times at which the plot draws the local planner's chosen plan",
         {{"times_s", FieldType::numbers, true, 0.0, "s", "[t, ...]"}}},
        {});
}

KindTable make_table() {
  KindTable t;
  add_encounter_kinds(t);
  add_voyage_kinds(t);
  add_annotation_kinds(t);
  return t;
}

}  // namespace

const KindTable& table() {
  static const KindTable t = make_table();
  return t;
}

const ExpectationKind* find_kind(const std::string& name) {
  for (const ExpectationKind& k : table().kinds)
    if (name == k.name) return &k;
  return nullptr;
}

const ExpectationField* find_field(const ExpectationKind& k, const std::string& name) {
  for (const ExpectationField& f : k.fields)
    if (name == f.name) return &f;
  return nullptr;
}

}  // namespace expectation_detail

using namespace expectation_detail;

// ---------------------------------------------------------------------------

const std::vector<ExpectationKind>& expectation_kinds() { return table().kinds; }

std::string describe_expectation_kinds() {
  std::ostringstream o;
  o << "Expectation kinds (scenario `expectations:` entries). Every entry has `kind`, optional `ship`\n"
       "(default: the first autonomous ship) and, unless it only annotates the plot, a one-line `reason`.\n";
  for (const ExpectationKind& k : expectation_kinds()) {
    o << "\n" << k.name << (k.annotation ? " (plot annotation)" : "") << ": " << k.doc << "\n";
    for (const ExpectationField& f : k.fields) {
      o << "  " << f.name << (f.required ? " (required)" : "");
      if (!f.required && f.type == FieldType::number && f.name != std::string("min_lengths") &&
          f.name != std::string("min_m") && f.name != std::string("to_s"))
        o << " = " << fmtg(f.default_value);
      if (f.unit[0]) o << " [" << f.unit << "]";
      o << ": " << f.doc << "\n";
    }
  }
  return o.str();
}

}  // namespace helmsman
