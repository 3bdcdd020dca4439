#include "tools/lib/sweep.h"
#include "common/geometry_tolerances.h"

#include "autonomy_process/local_planner/rules/rule17_not_acting_time.h"
#include "autonomy_process/local_planner/rules/rule17_stand_on.h"
#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

namespace helmsman {

namespace {

constexpr double kDeg = kPi / 180.0;
// COLREG 13(b): more than 22.5 deg abaft the beam (the planner's
// rule13.abaft_beam_rad default).
constexpr double kAbaftBeam_rad = 22.5 * kDeg;
// "About abeam": within this of the beam (the planner's
// rule19.abeam_sector_rad default, which rule 15 also uses: a give-way ship
// turns away, to port, from a ship abeam or abaft the starboard beam).
constexpr double kAbeamSector_rad = 10.0 * kDeg;
// Rule 14's reciprocal cone (the planner's rule14.phi_threshold_rad default:
// masthead lights nearly in line).
constexpr double kHeadOn_rad = 15.0 * kDeg;
// Dead ahead: within this of the bow the target counts as on neither side;
// rule 15 then has own give way (COLREG: in doubt, give way).
constexpr double kDeadAhead_rad = 1.0 * kDeg;
// Nominal start range: this many turning times of own at its speed, so that
// the time to the closest approach covers a whole manoeuvre (out, pass, back)
// at every scale. Deep sea: 8 x 183 s x 7.5 m/s = 11.0 km, about 6 NM, the
// range at which a watchkeeper plots a ship on radar and acts (the usual
// "6 NM / 12 min" of standing orders).
constexpr double kRangeTurnTimes = 8.0;
// Stand-on threshold of min_hull_distance, in own lengths: a stand-on vessel
// whose give-way vessel does nothing acts only at the last moment (rule
// 17(b)) and cannot be expected to reach the passing distance.
constexpr double kStandOnMinLengths = 2.0;
// Give-way and rule 19 threshold: at least this share of the passing distance
// between the hulls.
constexpr double kGiveWayMinPassingFraction = 0.5;
// A stand-on target is past once the range has opened to this many passing
// distances after the closest approach (the planner's default
// situation.end_return_far_ratio, where its end test asks the passing
// distance alone): a later approach that keeps the passing distance (own
// heading for its goal astern of her) is a new one, without risk of
// collision, and no longer bound by 17(c).
constexpr double kStandOnPastPassingRatio = 3.0;
// no_snaking counts a heading change as a turn only at this share of own's
// turn rate or faster (slower is drift and course keeping): the expectation's
// 0.5 deg/s default at the thesis craft's 0.1 rad/s (5.7 deg/s), so 0.5 x
// 0.49 / 5.7 deg/s at deep sea and 0.11 deg/s at the coastal scale; a fixed
// 0.5 deg/s counted no turn at all of the deep-sea ship (0.49 deg/s at full
// rudder) and only the faster 60 % of the coaster's (1.27 deg/s).
constexpr double kSnakeTurnRateRatio = 0.5 * kDeg / 0.1;

// ---------------------------------------------------------------------------
// Vessel classes per scale. Turning radius r = v / omega_max at service
// speed; the IMO manoeuvring standards (MSC.137(76)) ask for a tactical
// diameter below 5 lengths, which a steady turn radius of 2.5-3.5 lengths
// meets. Accelerations: time to full speed and stopping distance as noted.

ScaleSpec make_scale(SweepScale scale, double speed_mps, SweepClass own, SweepClass sailing, SweepClass fishing,
                     double passing_distance_m, const char* passing_note) {
  ScaleSpec s;
  s.scale = scale;
  s.speed_mps = speed_mps;
  s.own = own;
  s.sailing = sailing;
  s.fishing = fishing;
  s.passing_distance_m = passing_distance_m;
  s.passing_note = passing_note;
  s.nominal_range_m = kRangeTurnTimes * s.turn_time_s() * s.speed_mps;
  return s;
}

// Thesis: the thesis's evaluation craft (scenarios/evaluation, class
// "machine", 30 m) at 40 m and 10 m/s: turning radius 100 m (2.5 L), 20 s to
// full speed, stops from 10 m/s in 50 m. Passing distance 6 lengths (240 m):
// 3 x (L_own + L_other) of two 40 m craft, the planner's own d_cpa_max.
ScaleSpec make_thesis() {
  return make_scale(SweepScale::thesis, 10.0,
                    {40, 10, 10, 0.1, 0.5, -1.0, "40 m fast craft as the thesis's evaluation ships: 10 m/s, turning radius 100 m"},
                    {15, 4, 18, 0.15, 0.3, -0.5, "15 m yacht"},
                    {20, 6, 10, 0.1, 0.3, -0.5, "20 m trawler as in scenarios/evaluation/case_5_1_12"}, 240, "6 lengths");
}

// Coastal: a 90 m coaster at 6 m/s (11.7 kn): turning radius 270 m (3 L),
// 3.3 min to full speed, stops from 6 m/s in 400 m (4.4 L); like the 100 m
// feeder of scenarios/scale. Passing distance 0.3 NM (556 m): coastal waters,
// where 1 NM is seldom to be had.
ScaleSpec make_coastal() {
  return make_scale(SweepScale::coastal, 6.0,
                    {90, 15, 25, 6.0 / 270.0, 0.03, -0.045, "90 m coaster: 11.7 kn, turning radius 270 m (3 L)"},
                    {30, 7, 35, 0.05, 0.05, -0.08, "30 m sailing yacht / schooner"},
                    {40, 10, 15, 0.04, 0.05, -0.08, "40 m stern trawler"}, 556, "0.3 NM");
}

// Deep sea: a 250 m bulk carrier at 7.5 m/s (14.6 kn): turning radius 875 m
// (3.5 L, 0.49 deg/s; large ships turn at 0.3-0.6 deg/s), 15.6 min to full
// speed, stops from 7.5 m/s in 2.3 km (9.4 L; IMO's limit for the crash
// stop's track reach is 15 L). Passing distance 1 NM: the usual open-water
// CPA of masters' standing orders.
ScaleSpec make_deep_sea() {
  return make_scale(SweepScale::deep_sea, 7.5,
                    {250, 40, 45, 7.5 / 875.0, 0.008, -0.012, "250 m bulk carrier: 14.6 kn, turning radius 875 m (3.5 L)"},
                    {60, 10, 50, 0.03, 0.03, -0.05, "60 m sail training ship"},
                    {70, 14, 20, 0.02, 0.02, -0.03, "70 m factory trawler"}, 1852, "1 NM");
}

// Uniform doubles from mt19937's standard-fixed output sequence (the
// standard distributions may differ between library versions).
class Rng {
 public:
  explicit Rng(uint32_t seed) : g_(seed) {}
  double u01() { return static_cast<double>(g_() >> 5) / 134217728.0; }  // [0, 1), 27 bits
  double uniform(double a, double b) { return a + (b - a) * u01(); }

 private:
  std::mt19937 g_;
};

// FNV-1a of the case key, mixed with the seed: one stream per case.
uint32_t case_seed(uint32_t seed, const std::string& key) {
  uint32_t h = 2166136261u ^ seed;
  for (unsigned char c : key) {
    h ^= c;
    h *= 16777619u;
  }
  h ^= seed * 2654435761u;
  return h;
}

// Target types: half power-driven, the others an eighth each.
VesselType draw_type(Rng& rng) {
  const double u = rng.u01();
  if (u < 0.5) return VesselType::power_driven;
  if (u < 0.625) return VesselType::sailing;
  if (u < 0.75) return VesselType::fishing;
  if (u < 0.875) return VesselType::restricted;
  return VesselType::not_under_command;
}

// Not power-driven: sailing, fishing, restricted, not under command alike.
VesselType draw_other_type(Rng& rng) {
  const double u = rng.u01();
  if (u < 0.25) return VesselType::sailing;
  if (u < 0.5) return VesselType::fishing;
  if (u < 0.75) return VesselType::restricted;
  return VesselType::not_under_command;
}

const char* short_type(VesselType t) {
  switch (t) {
    case VesselType::power_driven: return "power";
    case VesselType::sailing: return "sailing";
    case VesselType::fishing: return "fishing";
    case VesselType::restricted: return "restricted";
    case VesselType::not_under_command: return "nuc";
    case VesselType::constrained_by_draught: return "cbd";
  }
  return "?";
}

SweepClass class_for(const ScaleSpec& s, VesselType t) {
  if (t == VesselType::sailing) return s.sailing;
  if (t == VesselType::fishing) return s.fishing;
  return s.own;
}

// v with `decimals` decimals ("%.*f"), never "-0"; or "%.6g" (decimals < 0).
std::string num(double v, int decimals) {
  char b[48];
  if (decimals < 0)
    std::snprintf(b, sizeof b, "%.6g", v);
  else
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s(b);
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s = s.substr(1);
  return s;
}
std::string f0(double v) { return num(v, 0); }
std::string f1(double v) { return num(v, 1); }
std::string f2(double v) { return num(v, 2); }
std::string g6(double v) { return num(v, -1); }

double wrap_deg360(double d) {
  d = std::fmod(d, 360.0);
  return d < 0 ? d + 360.0 : d;
}

// Own's velocity and the target's, for own heading 0 at speed v.
Vec2 velocity(const SweepShipState& s) { return s.speed_mps * Vec2(std::cos(s.heading_rad), std::sin(s.heading_rad)); }

// A target on a collision course: relative course chi, speed ratio k, meeting
// own at T with the straight-track CPA `miss` (signed: > 0 the target passes
// on own's port side of the relative line). Own at the origin heading 0 at v.
SweepShipState place_target(double v, double chi_rad, double k, double t_meet_s, double miss_m) {
  SweepShipState t;
  t.heading_rad = normalize_angle(chi_rad);
  t.speed_mps = k * v;
  const Vec2 v_rel = velocity(t) - Vec2(v, 0.0);
  const Vec2 n = Vec2(-v_rel.y(), v_rel.x()).normalized();  // perpendicular to the relative velocity
  // Relative position at 0: -v_rel T (meets at T) plus the perpendicular
  // offset, which the relative motion keeps: CPA = |miss| at T exactly.
  t.position_m = -v_rel * t_meet_s + miss_m * n;
  return t;
}

struct Thresholds {
  double last_moment_tcpa_s, turn_time_s, passing_m, length_m, v_mps;
};

SweepExpectation ex(std::string kind, std::string other, std::vector<std::pair<std::string, std::string>> fields,
                    std::string reason) {
  return {std::move(kind), std::move(other), std::move(fields), std::move(reason)};
}

// [s] the t_cpa from which the stand-on vessel may act for target t (rule
// 17(a)(ii)): the planner's own time (rule17_not_acting_time.h, with the
// planner's defaults, which the sweep's scenarios do not change), or the
// last-moment phase when that comes earlier. Own stands on while t_cpa is
// above it.
double stand_on_until_tcpa_s(const ScaleSpec& spec, const SweepTarget& t, double own_speed_mps) {
  const SituationConfig sit;  // the planner's defaults
  const Rule17Config r17;
  const double size_own = std::max(spec.own.length_m, spec.own.beam_m);
  const double size_other = std::max(t.cls.length_m, t.cls.beam_m);
  // SituationConfig::d_cpa_max_m in open water.
  const double floor_m = spec.own.length_m >= sit.deep_sea_length_m ? sit.deep_sea_cpa_m : 0.0;
  const double d_cpa_max = std::max(sit.d_cpa_max_sizes * (size_own + size_other), floor_m);
  const double v = std::max(std::fabs(own_speed_mps), sit.reaim_speed_ratio * spec.speed_mps);
  const double t_na = rule17_not_acting_tcpa_s(r17.not_acting_time_factor, sit.act_alteration_rad,
                                               spec.own.omega_max_radps, v, d_cpa_max);
  return std::max(spec.last_moment_tcpa_s(), std::isfinite(t_na) ? t_na : 0.0);
}

// [m] the passing distance rule 19 keeps for target t: the planner's
// situation end, end_clear_ratio x d_cq (the planner's d_cq,
// Rule19Config::close_quarters_open_water_m, with its defaults, at the
// start: own at own_speed_mps heading east, open water). In fog the ship keeps out of close quarters, not
// just clear weather's passing distance (thesis: 480 m for two 40 m craft,
// against 240 m).
double rule19_passing_m(const ScaleSpec& spec, const SweepTarget& t, double own_speed_mps) {
  const Rule19Config cfg;
  ShipSnapshot own;
  own.name = "own";
  own.length_m = spec.own.length_m;
  own.beam_m = spec.own.beam_m;
  own.speed_mps = own_speed_mps;
  ShipSnapshot other;
  other.name = t.name;
  other.type = t.state.type;
  other.length_m = t.cls.length_m;
  other.beam_m = t.cls.beam_m;
  other.position_m = t.state.position_m;
  other.heading_rad = t.state.heading_rad;
  other.speed_mps = t.state.speed_mps;
  return cfg.situation.end_clear_ratio * cfg.close_quarters_open_water_m(own, other);
}

// [m] the passing distance own keeps for target t: rule 19's in restricted
// visibility, else the scale's.
double kept_passing_m(const ScaleSpec& spec, const SweepTarget& t, double own_speed_mps) {
  return t.role.role == SweepRole::rule19 ? std::max(spec.passing_distance_m, rule19_passing_m(spec, t, own_speed_mps))
                                          : spec.passing_distance_m;
}

bool crossing_from_starboard(const EncounterRole& r) {
  return r.target_on_starboard && !r.head_on && !r.own_overtaking && !r.target_overtaking;
}

// Own must alter to starboard for this target (rule 14; rule 15 give way;
// rule 18 with the target on the starboard side or ahead, rule 8 practice).
// Not for a target abaft own's beam (a faster ship crossing from the
// starboard quarter): a turn to starboard heads towards her, crossing her
// bow or running alongside. The seamanlike action is a substantial
// alteration away from her, to port: it keeps her abaft the beam, opens the
// range at once and lets her cross ahead (own passes astern of her, as rule
// 15 asks); rule 19(d)(ii) forbids only a turn towards a ship abaft the
// beam. So no side is prescribed there, nor for a target about abeam (within
// kAbeamSector_rad of it: a starboard turn heads towards her as well, and
// the planner turns away); early_action (a 30 deg alteration) and
// passes_astern still apply.
bool demands_starboard(const EncounterRole& r) {
  if (r.role != SweepRole::give_way || r.own_overtaking) return false;
  const bool well_forward = std::fabs(r.bearing_deg * kDeg) < 0.5 * kPi - kAbeamSector_rad;
  return r.head_on || (r.target_on_starboard && well_forward);
}

// Own manoeuvres for this target (gives way, or rule 19 avoiding action).
bool own_acts(const EncounterRole& r) { return r.role != SweepRole::stand_on; }

void add_expectations(SweepCase& c, const ScaleSpec& spec) {
  const Thresholds th{spec.last_moment_tcpa_s(), spec.turn_time_s(), spec.passing_distance_m, spec.own.length_m,
                      c.own_speed_mps};
  auto& out = c.expectations;
  const bool multi = c.targets.size() > 1;
  out.push_back(ex("no_collision", "", {}, "rule 8: the manoeuvres must avoid collision"));
  const std::string lm = f0(th.last_moment_tcpa_s);
  // The first target that makes own act: it decides the first alteration.
  const SweepTarget* first_act = nullptr;
  for (const SweepTarget& t : c.targets)
    if (own_acts(t.role) && (!first_act || t.meet_time_s < first_act->meet_time_s)) first_act = &t;
  // With no give-way duty, the stand-on target own must act for first:
  // the earliest 17(a)(ii) time (meeting less the planner's stand-on
  // window). Own's one hull cannot keep course and speed for a second
  // stand-on target (17(a)(i)) while it makes that manoeuvre, and its way
  // back to the goal afterwards may lie to port of its start heading: the
  // stand-on and port-turn constraints hold for the first one only.
  const SweepTarget* first_stand_on = nullptr;
  double first_stand_on_s = 0.0;
  if (!first_act)
    for (const SweepTarget& t : c.targets) {
      if (t.role.role != SweepRole::stand_on) continue;
      const double act_s = t.meet_time_s - stand_on_until_tcpa_s(spec, t, c.own_speed_mps);
      if (!first_stand_on || act_s < first_stand_on_s) {
        first_stand_on = &t;
        first_stand_on_s = act_s;
      }
    }
  int acting = 0;
  // Ships own avoids by a manoeuvre of its own: those it gives way to (or
  // avoids under rule 19), and, while the targets hold course and speed,
  // the ships it stands on for: their give-way ship never acts, so rule
  // 17(a)(ii) allows and 17(b) demands own's manoeuvre for them too.
  int avoided = 0;
  for (const SweepTarget& t : c.targets) {
    const EncounterRole& r = t.role;
    if (own_acts(r)) ++acting;
    if (own_acts(r) || (r.role == SweepRole::stand_on && !c.autonomous_targets)) ++avoided;
    if (r.role == SweepRole::stand_on) {
      out.push_back(ex("min_hull_distance", t.name, {{"min_lengths", f0(kStandOnMinLengths)}},
                       "rule 17(b): the stand-on ship's last-moment action keeps at least two lengths"));
    } else {
      out.push_back(ex("min_hull_distance", t.name, {{"min_m", f0(kGiveWayMinPassingFraction * th.passing_m)}},
                       "rule 8(d): at least half the passing distance (" + f0(th.passing_m) + " m, " +
                           spec.passing_note + ") between the hulls"));
    }
    if (r.role == SweepRole::give_way) {
      out.push_back(ex("early_action", t.name, {{"min_change_deg", "30"}, {"min_tcpa_s", lm}},
                       "rules 8(a,b), 16: a 30 deg alteration begun before the last-moment phase (t_cpa " + lm +
                           " s = two turning times)"));
      if (crossing_from_starboard(r))
        out.push_back(ex("passes_astern", t.name, {},
                         "rule 15 (and rule 18 practice): the give-way vessel avoids crossing ahead"));
    }
    // Heading constraints of one target hold only while no other target makes
    // own manoeuvre before it (own's way back to its goal afterwards may lie
    // to port of its start heading).
    const bool met_first = first_act ? (first_act == &t || t.meet_time_s <= first_act->meet_time_s)
                                     : (!first_stand_on || first_stand_on == &t || r.role != SweepRole::stand_on);
    if (r.role == SweepRole::stand_on && !first_act && met_first) {
      const std::string until = f0(std::ceil(stand_on_until_tcpa_s(spec, t, c.own_speed_mps)));
      out.push_back(ex("stand_on", t.name, {{"until_tcpa_s", until}},
                       "rule 17(a)(i): keep course and speed until the give-way vessel can no longer act alone "
                       "(17(a)(ii): t_cpa " + until + " s, the planner's own time; last moment " + lm + " s)"));
    }
    if (r.role == SweepRole::stand_on && !r.target_on_starboard && !r.target_overtaking && met_first)
      out.push_back(ex("no_port_turn", t.name,
                       {{"past_m", f0(kStandOnPastPassingRatio * th.passing_m)}, {"clear_m", f0(th.passing_m)}},
                       "rule 17(c): no alteration to port for a vessel on own's port side (until she is past: the "
                       "range opened to " + f0(kStandOnPastPassingRatio) + " passing distances, a later approach "
                       "keeping the passing distance being without risk of collision)"));
    if (r.role == SweepRole::rule19 && r.target_forward_of_beam && !r.own_overtaking && met_first) {
      // Until the encounter's closest approach: a later approach that keeps
      // rule 19's passing distance (end_clear_ratio x d_cq, where the
      // planner holds her past and clear) is no close-quarters situation
      // developing, and 19(d) limits only the action that avoids one (own's
      // turn back for its goal, across her track ahead or astern of her).
      const std::string kept = f0(kept_passing_m(spec, t, th.v_mps));
      out.push_back(ex("no_port_turn", t.name, {{"past_m", kept}, {"clear_m", kept}, {"while", "forward_of_beam"}},
                       "rule 19(d)(i): no alteration to port for a vessel forward of the beam, other than one "
                       "being overtaken (while she is forward of the beam, until she is past: a later approach "
                       "keeping " + kept + " m, rule 19's end_clear_ratio x d_cq, develops no close quarters)"));
    }
  }
  if (first_act && demands_starboard(first_act->role))
    out.push_back(ex("first_turn", "", {{"direction", "starboard"}},
                     multi ? "rules 14, 15, 17(c) practice: the first alteration, for " + first_act->name +
                                 ", goes to starboard"
                           : "rules 14, 15 practice: alter to starboard"));
  if (avoided > 0) {
    const int reversals = std::max(2, 2 * avoided);
    out.push_back(ex("no_snaking", "",
                     {{"max_reversals", std::to_string(reversals)},
                      {"min_rate_degps", num(kSnakeTurnRateRatio * spec.own.omega_max_radps / kDeg, 3)}},
                     "one alteration out and one back per ship avoided (given way to, or stood on for while "
                     "her give-way ship holds on: rule 17(a)(ii), (b)); more is snaking"));
  }
  if (acting > 0) {
    // In restricted visibility the passing distance is rule 19's (the
    // planner's end of the situation, end_clear_ratio x d_cq), which the
    // range must open to before own resumes its passage.
    double passing_m = th.passing_m;
    for (const SweepTarget& t : c.targets)
      if (own_acts(t.role)) passing_m = std::max(passing_m, kept_passing_m(spec, t, th.v_mps));
    const double within = 3.0 * th.turn_time_s + passing_m / th.v_mps;
    // One ship in restricted visibility: from the encounter's closest
    // approach, as no_port_turn's (a way back that passes her again at rule
    // 19's passing distance does not restart the clock).
    std::vector<std::pair<std::string, std::string>> fields{{"within_s", f0(within)}};
    if (!multi && c.targets.front().role.role == SweepRole::rule19) {
      fields.push_back({"past_m", f0(passing_m)});
      fields.push_back({"clear_m", f0(passing_m)});
    }
    out.push_back(ex("returns_to_goal", multi ? "" : c.targets.front().name, fields,
                     "rule 8(d): back on passage once past and clear (three turning times plus a passing "
                     "distance's run, " + f0(passing_m) + " m" +
                         (passing_m > th.passing_m ? ": rule 19's end_clear_ratio x d_cq" : "") + ")"));
  }
  out.push_back(ex("goal_reached", "", {{"within_s", f0(c.goal_within_s)}},
                   "the passage is made: distance / speed x " + f2(1.25) +
                       " plus turning and stopping (and a stand-on ship's 17(a)(ii) detour, or rule 19's wider "
                       "one in restricted visibility)"));
}

std::string describe_target(const SweepTarget& t) {
  const EncounterRole& r = t.role;
  const double b = r.bearing_deg;
  return t.name + " (" + short_type(t.state.type) + ", bearing " + f0(std::fabs(b)) + " deg " +
         (std::fabs(b) < 1.0 ? "ahead" : (b > 0 ? "to port" : "to starboard")) + ", relative course " +
         f0(wrap_deg360(t.state.heading_rad / kDeg)) + " deg, speed ratio " + f2(t.speed_ratio) + ", meets at " +
         f0(t.meet_time_s) + " s, straight-track CPA " + f0(std::fabs(t.miss_m)) + " m): " + r.why;
}

// [s] what a stand-on ship's 17(a)(ii) action for target t may add to the
// passage (the give-way target holds course and speed): one decisive
// alteration of up to 90 deg (the turn away that lets a ship crossing at
// right angles pass; rule08.max_alteration_rad allows more) from the
// planner's 17(a)(ii) time, held until she has passed at the passing
// distance (t_cpa then plus the passing distance at the relative speed),
// then back. Out and back at an alteration A for a time T costs 2 T (1 -
// cos A) of the passage's time, plus the two turns.
double stand_on_detour_s(const ScaleSpec& spec, const SweepTarget& t, double own_speed_mps) {
  constexpr double kDetourAlteration_rad = 0.5 * kPi;
  const double v_rel = (velocity(t.state) - Vec2(own_speed_mps, 0.0)).norm();
  const double hold_s = stand_on_until_tcpa_s(spec, t, own_speed_mps) +
                        spec.passing_distance_m / std::max(v_rel, 0.1 * own_speed_mps);
  return 2.0 * hold_s * (1.0 - std::cos(kDetourAlteration_rad)) + 2.0 * spec.turn_time_s();
}

// [s] what rule 19's avoiding action for target t may add to the passage
// beyond clear weather's: own opens the CPA to rule 19's passing distance
// (rule19_passing_m) instead of the scale's, sideways from a straight track
// through her at worst, out and back at the largest alteration the planner
// makes in fog (rule19.avoid_alteration_rad): the offset D costs 2 D tan(A /
// 2) of path.
double rule19_detour_s(const ScaleSpec& spec, const SweepTarget& t, double own_speed_mps) {
  const Rule19Config cfg;
  const double extra_m = std::max(0.0, rule19_passing_m(spec, t, own_speed_mps) - spec.passing_distance_m);
  return 2.0 * extra_m * std::tan(0.5 * cfg.avoid_alteration_rad) / std::max(own_speed_mps, 0.1 * spec.speed_mps);
}

void finish_case(SweepCase& c, const ScaleSpec& spec, const SweepOptions& o) {
  const double v = c.own_speed_mps;
  double t_last = 0.0;
  for (const SweepTarget& t : c.targets) t_last = std::max(t_last, t.meet_time_s);
  const double after_m = o.after_passing * spec.passing_distance_m + o.after_lengths * spec.own.length_m;
  const double goal_x = v * t_last + after_m;
  c.goal_m = Vec2(goal_x, 0.0);
  const double stop_s = v / -spec.own.a_min_mps2;
  double detour_s = 0.0;
  for (const SweepTarget& t : c.targets)
    if (t.role.role == SweepRole::stand_on) detour_s = std::max(detour_s, stand_on_detour_s(spec, t, v));
    else if (t.role.role == SweepRole::rule19) detour_s = std::max(detour_s, rule19_detour_s(spec, t, v));
  c.goal_within_s = goal_x / v * o.time_margin + 2.0 * spec.turn_time_s() + stop_s + detour_s;
  c.duration_s = std::ceil(c.goal_within_s * 1.1 / 10.0) * 10.0;
  // The area holds every straight track for the whole run, plus a margin.
  double max_x = goal_x, max_y = 0.0;
  for (const SweepTarget& t : c.targets) {
    const Vec2 end = t.state.position_m + velocity(t.state) * c.duration_s;
    for (const Vec2& p : {t.state.position_m, end}) {
      max_x = std::max(max_x, std::fabs(p.x()));
      max_y = std::max(max_y, std::fabs(p.y()));
    }
  }
  const double margin = spec.passing_distance_m * 2.0 + 10.0 * spec.own.length_m;
  c.area_length_m = std::ceil((2.0 * (max_x + margin)) / 100.0) * 100.0;
  c.area_width_m = std::ceil((2.0 * (max_y + margin)) / 100.0) * 100.0;
  std::string d = std::string(c.restricted ? "Restricted visibility (sight ratio " + f2(c.sight_ratio) + "); " : "") +
                  "own " + f0(spec.own.length_m) + " m power-driven at " + f1(v) + " m/s heading east, goal " +
                  f0(goal_x) + " m ahead. Role at first risk (rule 13, then 18 by type, then 14/15" +
                  (c.restricted ? "; rule 19 in restricted visibility" : "") + "): ";
  for (size_t i = 0; i < c.targets.size(); ++i) d += (i ? "; " : "") + describe_target(c.targets[i]);
  if (c.targets.size() > 1) {
    bool dropped_stand_on = false;
    for (const SweepTarget& t : c.targets)
      if (t.role.role == SweepRole::stand_on) dropped_stand_on = true;
    bool any_acting = false;
    for (const SweepTarget& t : c.targets)
      if (own_acts(t.role)) any_acting = true;
    int stand_on_targets = 0;
    for (const SweepTarget& t : c.targets)
      if (t.role.role == SweepRole::stand_on) ++stand_on_targets;
    if (dropped_stand_on && any_acting)
      d += ". stand_on is not expected: own gives way to another target at the same time";
    else if (stand_on_targets > 1)
      d += ". stand_on and no_port_turn are expected for the stand-on target own must act for first (rule "
           "17(a)(ii)) only: its manoeuvre leaves the others' course";
  }
  c.description = d + ".";
  add_expectations(c, spec);
}

std::string band_of(double k, const SweepOptions& o) {
  for (double centre : o.speed_ratios)
    if (std::fabs(k - centre) <= o.speed_band_half_width + tol::kRelativeTie) return f1(centre);
  return "";
}

// Own's speed: the service speed, in restricted visibility the rule 6 limit
// the planner slows to (eq. 4.11: v_max - (1 - r)^2 v_max).
double own_speed(const ScaleSpec& spec, const SweepOptions& o, bool restricted) {
  const double r = restricted ? o.restricted_sight_ratio : 1.0;
  return spec.speed_mps * (1.0 - (1.0 - r) * (1.0 - r));
}

void maybe_restricted(SweepCase& c, const SweepOptions& o, const ScaleSpec& spec, bool restricted) {
  c.restricted = restricted;
  c.sight_ratio = restricted ? o.restricted_sight_ratio : 1.0;
  c.own_speed_mps = own_speed(spec, o, restricted);
}

// Time to the meeting: the nominal range at the closing speed, at most
// max_time_factor x nominal_range / v, at least min_meet_turn_times turning
// times (a fast closing target is placed further out).
double meeting_time(const ScaleSpec& spec, const SweepOptions& o, double v, double closing_mps) {
  const double t_nominal = spec.nominal_range_m * (v / spec.speed_mps) / closing_mps;
  return std::max(std::min(t_nominal, o.max_time_factor * spec.nominal_range_m / spec.speed_mps),
                  o.min_meet_turn_times * spec.turn_time_s());
}

std::vector<SweepCase> single_cases(const ScaleSpec& spec, const SweepOptions& o, bool restricted,
                                    std::map<std::string, int>& dropped) {
  std::vector<SweepCase> out;
  const int nb = static_cast<int>(std::lround(360.0 / o.bearing_step_deg));
  const int nc = static_cast<int>(std::lround(360.0 / o.course_step_deg));
  for (int ib = 0; ib < nb; ++ib) {
    const double beta_deg = ib * o.bearing_step_deg;
    for (int ic = 0; ic < nc; ++ic) {
      const double chi_deg = ic * o.course_step_deg;
      const double beta = beta_deg * kDeg, chi = chi_deg * kDeg;
      // Speed ratios that close on own from bearing beta at course chi.
      std::vector<double> ks;
      const double den = std::sin(beta - chi);
      if (std::fabs(den) < tol::kAngle_rad) {
        if (std::fabs(std::sin(beta)) > tol::kAngle_rad) {
          ++dropped["no collision course (abeam or parallel to the line of sight)"];
          continue;
        }
        // On own's track line: ahead (beta 0) or astern (180), same or reciprocal course.
        const bool ahead = std::cos(beta) > 0, same = std::cos(chi) > 0;
        for (double k : o.speed_ratios) {
          const bool closes = ahead ? (same ? k < 1.0 : true) : (same ? k > 1.0 : false);
          if (closes)
            ks.push_back(k);
          else
            ++dropped[ahead ? "target ahead on the same course, not slower: never met"
                            : "target astern, not faster on the same course or heading away: never meets"];
        }
      } else {
        const double k = std::sin(beta) / den, sigma = -std::sin(chi) / den;
        if (sigma <= 0.0) {
          ++dropped["no collision course (the target draws away)"];
          continue;
        }
        if (band_of(k, o).empty()) {
          ++dropped["speed ratio for a collision course outside the bands"];
          continue;
        }
        ks.push_back(k);
      }
      for (double k : ks) {
        const double v = own_speed(spec, o, restricted);
        const Vec2 v_rel = k * v * Vec2(std::cos(chi), std::sin(chi)) - Vec2(v, 0.0);
        if (v_rel.norm() < o.min_closing_ratio * v) {
          ++dropped["closing speed below the minimum (too slow an overtaking)"];
          continue;
        }
        char key[96];
        std::snprintf(key, sizeof key, "%s-b%03d-c%03d-k%.1f", to_string(spec.scale), static_cast<int>(beta_deg),
                      static_cast<int>(chi_deg), std::stod(band_of(k, o)));
        Rng rng(case_seed(o.seed, key));
        // In sight each geometry is run twice: with a power-driven target
        // (rules 13-15) and with one of the other types (rule 18, the type
        // drawn). In restricted visibility the type does not change the
        // expectations: one run, the type drawn from all five.
        const VesselType other_type = draw_other_type(rng);
        const VesselType any_type = draw_type(rng);
        const double miss = (rng.u01() < 0.5 ? -1.0 : 1.0) * rng.uniform(0.0, o.miss_fraction) * spec.passing_distance_m;
        const std::vector<VesselType> types =
            restricted ? std::vector<VesselType>{any_type} : std::vector<VesselType>{VesselType::power_driven, other_type};
        for (VesselType type : types) {
          SweepCase c;
          c.scale = spec.scale;
          maybe_restricted(c, o, spec, restricted);
          SweepTarget t;
          t.name = "t1";
          t.meet_time_s = meeting_time(spec, o, v, v_rel.norm());
          t.miss_m = miss;
          t.speed_ratio = k;
          t.state = place_target(v, chi, k, t.meet_time_s, miss);
          t.state.type = type;
          t.cls = class_for(spec, type);
          SweepShipState own;
          own.speed_mps = v;
          t.role = derive_role(own, t.state, restricted);
          c.targets.push_back(t);
          c.speed_band = band_of(k, o);
          c.role_label = t.role.label;
          c.id = std::string(key) + "-" + short_type(type) + (restricted ? "-rv" : "");
          c.autonomous_targets = o.autonomous_targets;
          finish_case(c, spec, o);
          out.push_back(std::move(c));
        }
      }
    }
  }
  return out;
}

std::vector<SweepCase> multi_cases(const ScaleSpec& spec, const SweepOptions& o, int n_targets, bool restricted,
                                   std::map<std::string, int>& dropped) {
  std::vector<SweepCase> out;
  for (int i = 0; i < o.multi_cases; ++i) {
    char key[64];
    std::snprintf(key, sizeof key, "%s-m%d-%02d", to_string(spec.scale), n_targets, i + 1);
    Rng rng(case_seed(o.seed, key));
    SweepCase c;
    c.scale = spec.scale;
    maybe_restricted(c, o, spec, restricted);
    const double v = c.own_speed_mps;
    const double t_base = spec.nominal_range_m * (v / spec.speed_mps) / v;
    bool ok = false;
    for (int attempt = 0; attempt < 200 && !ok; ++attempt) {
      c.targets.clear();
      ok = true;
      for (int j = 0; j < n_targets && ok; ++j) {
        SweepTarget t;
        t.name = "t" + std::to_string(j + 1);
        const VesselType type = draw_type(rng);
        double chi = 0.0, k = 1.0;
        Vec2 v_rel;
        int tries = 0;
        do {  // a course and speed that close on own fast enough
          chi = rng.uniform(-kPi, kPi);
          k = rng.uniform(o.speed_ratios.front(), o.speed_ratios.back());
          v_rel = k * v * Vec2(std::cos(chi), std::sin(chi)) - Vec2(v, 0.0);
        } while (v_rel.norm() < 0.5 * v && ++tries < 1000);
        const double spread = 1.0 + o.multi_time_spread * (2.0 * j / std::max(1, n_targets - 1) - 1.0) +
                              rng.uniform(-0.05, 0.05);
        t.meet_time_s = std::max(std::min(meeting_time(spec, o, v, v_rel.norm()), 1.5 * t_base) * spread,
                                 o.min_meet_turn_times * spec.turn_time_s());
        const double miss = (rng.u01() < 0.5 ? -1.0 : 1.0) * rng.uniform(0.0, o.miss_fraction) * spec.passing_distance_m;
        t.miss_m = miss;
        t.speed_ratio = k;
        t.state = place_target(v, chi, k, t.meet_time_s, miss);
        t.state.type = type;
        t.cls = class_for(spec, type);
        // The targets' own tracks keep a passing distance from each other.
        for (const SweepTarget& u : c.targets)
          if (straight_cpa(t.state, u.state).distance_m < spec.passing_distance_m) ok = false;
        c.targets.push_back(t);
      }
    }
    if (!ok) {
      ++dropped["multi-target: no set whose targets keep clear of each other"];
      continue;
    }
    SweepShipState own;
    own.speed_mps = v;
    std::set<std::string> labels;
    for (SweepTarget& t : c.targets) {
      t.role = derive_role(own, t.state, restricted);
      labels.insert(t.role.label);
    }
    c.speed_band = "mixed";
    c.role_label = "multi";
    c.id = std::string(key) + (restricted ? "-rv" : "");
    c.autonomous_targets = o.autonomous_targets;
    finish_case(c, spec, o);
    out.push_back(std::move(c));
  }
  return out;
}

void write_class(std::ostringstream& y, const std::string& name, VesselType type, const SweepClass& c, double v_max,
                 const std::string& comment) {
  y << "  " << name << ":  # " << comment << "\n"
    << "    type: " << to_string(type) << "\n"
    << "    length_m: " << g6(c.length_m) << "\n"
    << "    beam_m: " << g6(c.beam_m) << "\n"
    << "    height_m: " << g6(c.height_m) << "\n"
    << "    v_min_mps: " << g6(-0.2 * v_max) << "\n"
    << "    v_max_mps: " << g6(v_max) << "\n"
    << "    a_max_mps2: " << g6(c.a_max_mps2) << "\n"
    << "    a_min_mps2: " << g6(c.a_min_mps2) << "\n"
    << "    omega_max_radps: " << g6(c.omega_max_radps) << "\n"
    << "    tau_wind: 0.0\n"
    << "    tau_current: 1.0\n";
}

std::string yaml_quote(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    o += ch;
  }
  return o + "\"";
}

}  // namespace

const char* to_string(SweepScale s) {
  switch (s) {
    case SweepScale::thesis: return "thesis";
    case SweepScale::coastal: return "coastal";
    case SweepScale::deep_sea: return "deep_sea";
  }
  return "?";
}

const char* to_string(SweepRole r) {
  switch (r) {
    case SweepRole::give_way: return "give_way";
    case SweepRole::stand_on: return "stand_on";
    case SweepRole::rule19: return "rule19";
  }
  return "?";
}

double ScaleSpec::turn_time_s() const { return 0.5 * kPi / own.omega_max_radps; }
double ScaleSpec::last_moment_tcpa_s() const { return kPi / own.omega_max_radps; }

const ScaleSpec& scale_spec(SweepScale s) {
  static const ScaleSpec thesis = make_thesis(), coastal = make_coastal(), deep = make_deep_sea();
  switch (s) {
    case SweepScale::thesis: return thesis;
    case SweepScale::coastal: return coastal;
    case SweepScale::deep_sea: return deep;
  }
  return thesis;
}

int SweepSet::dropped_total() const {
  int n = 0;
  for (const auto& kv : dropped) n += kv.second;
  return n;
}

StraightCpa straight_cpa(const SweepShipState& a, const SweepShipState& b) {
  const Vec2 r = b.position_m - a.position_m, w = velocity(b) - velocity(a);
  const double ww = w.squaredNorm();
  double t = ww > tol::kVelocitySq_m2ps2 ? -r.dot(w) / ww : 0.0;
  if (t < 0.0) t = 0.0;
  return {(r + w * t).norm(), t};
}

EncounterRole derive_role(const SweepShipState& own, const SweepShipState& target, bool restricted_visibility) {
  EncounterRole r;
  const Vec2 rel = target.position_m - own.position_m;
  const double bearing = normalize_angle(std::atan2(rel.y(), rel.x()) - own.heading_rad);
  r.bearing_deg = bearing / kDeg;
  const bool dead_ahead = std::fabs(bearing) < kDeadAhead_rad;
  r.target_on_starboard = bearing < 0.0 || dead_ahead;
  r.target_forward_of_beam = std::fabs(bearing) < 0.5 * kPi;
  // Bearing of own from the target's heading.
  const double back = normalize_angle(std::atan2(-rel.y(), -rel.x()) - target.heading_rad);
  const double abaft = 0.5 * kPi + kAbaftBeam_rad;  // 112.5 deg
  r.own_overtaking = std::fabs(back) > abaft && own.speed_mps > target.speed_mps;
  r.target_overtaking = std::fabs(bearing) > abaft && target.speed_mps > own.speed_mps;
  const double course_diff = normalize_angle(target.heading_rad - own.heading_rad);
  r.head_on = std::fabs(normalize_angle(course_diff - kPi)) < kHeadOn_rad;
  const std::string side = dead_ahead ? "dead ahead" : (bearing > 0 ? "on own's port side" : "on own's starboard side");
  if (r.own_overtaking) {
    r.rule = "rule13";
    r.role = SweepRole::give_way;
    r.label = "give-way rule 13";
    r.why = "rule 13: own comes up from more than 22.5 deg abaft the target's beam and is faster: own overtakes and "
            "keeps out of the way";
  } else if (r.target_overtaking) {
    r.rule = "rule13";
    r.role = SweepRole::stand_on;
    r.label = "stand-on rule 13";
    r.why = "rule 13: the target comes up from more than 22.5 deg abaft own's beam and is faster: it overtakes, own "
            "stands on (rule 17)";
  } else if (target.type != own.type && own.type == VesselType::power_driven &&
             target.type != VesselType::constrained_by_draught) {
    r.rule = "rule18";
    r.role = SweepRole::give_way;
    r.label = "give-way rule 18";
    r.why = std::string("rule 18(a): a power-driven vessel keeps out of the way of a ") + to_string(target.type) +
            " vessel (target " + side + ")";
  } else if (r.head_on) {
    r.rule = "rule14";
    r.role = SweepRole::give_way;
    r.label = "give-way rule 14";
    r.why = "rule 14: reciprocal courses within 15 deg: each alters to starboard";
  } else if (r.target_on_starboard) {
    r.rule = "rule15";
    r.role = SweepRole::give_way;
    r.label = "give-way rule 15";
    r.why = "rule 15: crossing, the target " + side + ": own keeps out of the way and avoids crossing ahead";
  } else {
    r.rule = "rule15";
    r.role = SweepRole::stand_on;
    r.label = "stand-on rule 15";
    r.why = "rule 15: crossing, the target on own's port side: own stands on (rule 17)";
  }
  if (restricted_visibility) {
    r.in_sight_label = r.label;
    r.rule = "rule19";
    r.role = SweepRole::rule19;
    r.label = "rule 19";
    r.why = "rule 19: not in sight of one another, rules 11-18 do not apply (in sight: " + r.in_sight_label +
            "); the target is " + (r.target_forward_of_beam ? "forward of" : "abaft") + " own's beam" +
            (r.own_overtaking ? " and being overtaken" : "");
  }
  return r;
}

SweepSet generate_sweep(const SweepOptions& o) {
  if (o.speed_ratios.empty()) throw std::invalid_argument("sweep: no speed ratios");
  if (!(o.bearing_step_deg > 0 && o.course_step_deg > 0)) throw std::invalid_argument("sweep: grid steps must be > 0");
  SweepSet set;
  std::vector<bool> visibilities;
  if (o.good_visibility) visibilities.push_back(false);
  if (o.restricted_visibility) visibilities.push_back(true);
  for (SweepScale s : o.scales) {
    const ScaleSpec& spec = scale_spec(s);
    for (int n : o.target_counts) {
      for (bool restricted : visibilities) {
        std::vector<SweepCase> cs = n == 1 ? single_cases(spec, o, restricted, set.dropped)
                                           : multi_cases(spec, o, n, restricted, set.dropped);
        for (SweepCase& c : cs) set.cases.push_back(std::move(c));
      }
    }
  }
  return set;
}

std::string sweep_case_yaml(const SweepCase& c) {
  const ScaleSpec& spec = scale_spec(c.scale);
  std::ostringstream y;
  y << "# Generated by helmsman_sweep (tools/lib/sweep.cpp): COLREG encounter sweep, scale " << to_string(c.scale)
    << ".\n# Re-run: tools/helmsman-sweep --only " << c.id << " (same seed)\n"
    << "name: " << c.id << "\n"
    << "description: " << yaml_quote(c.description) << "\n"
    << "map:\n"
    << "  area: {length_m: " << f0(c.area_length_m) << ", width_m: " << f0(c.area_width_m) << "}\n"
    << "  # Open sea: one convex polygon inside the area.\n"
    << "  navmesh:\n";
  const double hx = c.area_length_m / 2 - 2 * spec.own.length_m, hy = c.area_width_m / 2 - 2 * spec.own.length_m;
  y << "    - [[" << f0(-hx) << ", " << f0(-hy) << "], [" << f0(hx) << ", " << f0(-hy) << "], [" << f0(hx) << ", "
    << f0(hy) << "], [" << f0(-hx) << ", " << f0(hy) << "]]\n";
  if (c.restricted) y << "environment:\n  sight_ratio: " << g6(c.sight_ratio) << "\n";
  y << "vessel_classes:\n";
  write_class(y, "own_class", VesselType::power_driven, spec.own, spec.speed_mps, spec.own.note);
  for (const SweepTarget& t : c.targets)
    write_class(y, t.name + "_class", t.state.type, t.cls, std::max(t.state.speed_mps, 0.5),
                std::string(to_string(t.state.type)) + ", " + t.cls.note + ", at its sweep speed");
  y << "ships:\n"
    << "  - name: own\n"
    << "    class: own_class\n"
    << "    position_m: [0, 0]\n"
    << "    heading_rad: 0\n"
    << "    speed_mps: " << g6(c.own_speed_mps) << "\n"
    << "    control: autonomous\n"
    << "    task: {goal: [" << f0(c.goal_m.x()) << ", 0]}\n";
  for (const SweepTarget& t : c.targets) {
    y << "  - name: " << t.name << "\n"
      << "    class: " << t.name << "_class\n"
      << "    position_m: [" << f1(t.state.position_m.x()) << ", " << f1(t.state.position_m.y()) << "]\n"
      << "    heading_rad: " << g6(t.state.heading_rad) << "\n"
      << "    speed_mps: " << g6(t.state.speed_mps) << "\n";
    if (c.autonomous_targets) {
      // Its straight track continued to the far side of the encounter, inside the navmesh.
      Vec2 goal = t.state.position_m + velocity(t.state) * (2.0 * t.meet_time_s);
      goal.x() = std::clamp(goal.x(), -hx + 10, hx - 10);
      goal.y() = std::clamp(goal.y(), -hy + 10, hy - 10);
      y << "    control: autonomous\n"
        << "    task: {goal: [" << f0(goal.x()) << ", " << f0(goal.y()) << "]}\n";
    } else {
      y << "    control: course_keeping\n";
    }
  }
  y << "run:\n"
    << "  duration_s: " << f0(c.duration_s) << "\n"
    << "  stop_when_goals_reached: true\n"
    << "expectations:\n";
  for (const SweepExpectation& e : c.expectations) {
    y << "  - {kind: " << e.kind;
    if (!e.other.empty()) y << ", other: " << e.other;
    for (const auto& f : e.fields) y << ", " << f.first << ": " << f.second;
    y << ", reason: " << yaml_quote(e.reason) << "}\n";
  }
  return y.str();
}

std::vector<SweepCase> sample_cases(const std::vector<SweepCase>& cases, size_t n) {
  if (n >= cases.size()) return cases;
  std::map<std::string, std::vector<size_t>> groups;
  for (size_t i = 0; i < cases.size(); ++i) {
    const SweepCase& c = cases[i];
    groups[std::string(to_string(c.scale)) + "|" + std::to_string(c.targets.size()) + "|" + c.role_label + "|" +
           (c.restricted ? "rv" : "")]
        .push_back(i);
  }
  // Quotas in turn over the groups until n are given out.
  std::map<std::string, size_t> quota;
  size_t given = 0;
  while (given < n) {
    bool any = false;
    for (const auto& g : groups) {
      if (given >= n) break;
      if (quota[g.first] < g.second.size()) {
        ++quota[g.first];
        ++given;
        any = true;
      }
    }
    if (!any) break;
  }
  // Evenly spaced in each group, from an offset of its own (so that the
  // scales do not all get the same geometry).
  std::vector<size_t> picked;
  for (const auto& g : groups) {
    const size_t q = quota[g.first], m = g.second.size(), offset = case_seed(0, g.first) % m;
    for (size_t j = 0; j < q; ++j) picked.push_back(g.second[((2 * j + 1) * m / (2 * q) + offset) % m]);
  }
  std::sort(picked.begin(), picked.end());
  std::vector<SweepCase> out;
  for (size_t i : picked) out.push_back(cases[i]);
  return out;
}

// ---------------------------------------------------------------------------
// The table.

namespace {

struct Tally {
  int cases = 0, passed = 0, collisions = 0;
  std::vector<double> cpa_ratio;
  std::vector<double> wall;
};

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string pct(int a, int b) { return b ? f0(100.0 * a / b) + " %" : "-"; }

std::string pad(const std::string& s, size_t w) {
  // Width in characters, not bytes (no multi-byte text in the table).
  return s.size() >= w ? s : s + std::string(w - s.size(), ' ');
}

std::string section(const std::string& title, const std::vector<std::pair<std::string, Tally>>& rows, bool md) {
  std::ostringstream o;
  const std::vector<std::string> head = {title, "cases", "passed", "pass", "collisions", "median min hull / passing"};
  std::vector<std::vector<std::string>> body;
  for (const auto& r : rows) {
    const double m = median(r.second.cpa_ratio);
    body.push_back({r.first, std::to_string(r.second.cases), std::to_string(r.second.passed),
                    pct(r.second.passed, r.second.cases), std::to_string(r.second.collisions),
                    m < 0 ? "-" : f2(m)});
  }
  if (md) {
    o << "|";
    for (const auto& h : head) o << " " << h << " |";
    o << "\n|";
    for (size_t i = 0; i < head.size(); ++i) o << (i ? "---:|" : "---|");
    o << "\n";
    for (const auto& row : body) {
      o << "|";
      for (const auto& cell : row) o << " " << cell << " |";
      o << "\n";
    }
  } else {
    std::vector<size_t> w(head.size());
    for (size_t i = 0; i < head.size(); ++i) {
      w[i] = head[i].size();
      for (const auto& row : body) w[i] = std::max(w[i], row[i].size());
    }
    for (size_t i = 0; i < head.size(); ++i) o << pad(head[i], w[i] + 2);
    o << "\n";
    for (const auto& row : body) {
      for (size_t i = 0; i < row.size(); ++i) o << pad(row[i], w[i] + 2);
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace

std::string format_sweep_table(const std::vector<SweepOutcome>& outcomes, bool md) {
  std::map<std::string, Tally> by_role, by_scale, by_count, by_vis;
  std::map<std::string, int> by_kind;
  Tally all;
  auto add = [](Tally& t, const SweepOutcome& o) {
    ++t.cases;
    if (o.pass) ++t.passed;
    if (o.collision) ++t.collisions;
    if (o.min_hull_m >= 0 && o.passing_distance_m > 0) t.cpa_ratio.push_back(o.min_hull_m / o.passing_distance_m);
    t.wall.push_back(o.wall_s);
  };
  for (const SweepOutcome& o : outcomes) {
    add(all, o);
    add(by_role[o.role_label], o);
    add(by_scale[o.scale], o);
    add(by_count[std::to_string(o.targets) + (o.targets == 1 ? " target" : " targets")], o);
    add(by_vis[o.restricted ? "restricted (rule 19)" : "in sight"], o);
    std::set<std::string> kinds(o.failed_kinds.begin(), o.failed_kinds.end());
    if (!o.error.empty()) kinds.insert("(run error)");
    for (const std::string& k : kinds) ++by_kind[k];
  }
  auto rows = [](const std::map<std::string, Tally>& m) {
    return std::vector<std::pair<std::string, Tally>>(m.begin(), m.end());
  };
  std::ostringstream o;
  const std::string h = md ? "**" : "";
  o << h << "COLREG encounter sweep: " << all.cases << " cases, " << all.passed << " passed (" << pct(all.passed, all.cases)
    << "), " << all.collisions << " with a collision" << h << "\n\n";
  o << section("role", rows(by_role), md) << "\n";
  o << section("scale", rows(by_scale), md) << "\n";
  o << section("targets", rows(by_count), md) << "\n";
  o << section("visibility", rows(by_vis), md) << "\n";
  if (!by_kind.empty()) {
    o << (md ? "| failed expectation | cases |\n|---|---:|\n" : "failed expectation  cases\n");
    for (const auto& kv : by_kind)
      o << (md ? "| " + kv.first + " | " + std::to_string(kv.second) + " |\n"
               : "  " + pad(kv.first, 18) + std::to_string(kv.second) + "\n");
    o << "\n";
  }
  o << (md ? "| scale | median wall s per case | max wall s |\n|---|---:|---:|\n" : "wall time per case (s)\n");
  for (const auto& kv : by_scale) {
    std::vector<double> w = kv.second.wall;
    const double mx = w.empty() ? 0.0 : *std::max_element(w.begin(), w.end());
    o << (md ? "| " + kv.first + " | " + f1(median(w)) + " | " + f1(mx) + " |\n"
             : "  " + pad(kv.first, 10) + "median " + f1(median(w)) + "  max " + f1(mx) + "\n");
  }
  return o.str();
}

std::string results_tsv(const std::vector<SweepOutcome>& outcomes) {
  std::ostringstream tsv;
  tsv << "id\tscale\ttargets\trole\tvisibility\tpass\tcollision\tmin_hull_m\tpassing_m\twall_s\tfailed\n";
  for (const SweepOutcome& o : outcomes) {
    std::string kinds;
    for (const std::string& k : o.failed_kinds) kinds += (kinds.empty() ? "" : ",") + k;
    if (!o.error.empty()) kinds += (kinds.empty() ? "" : ",") + std::string("(run error)");
    tsv << o.id << "\t" << o.scale << "\t" << o.targets << "\t" << o.role_label << "\t"
        << (o.restricted ? "restricted" : "in_sight") << "\t" << (o.pass ? 1 : 0) << "\t" << (o.collision ? 1 : 0)
        << "\t" << o.min_hull_m << "\t" << o.passing_distance_m << "\t" << o.wall_s << "\t" << kinds << "\n";
  }
  return tsv.str();
}

std::vector<SweepOutcome> parse_results_tsv(const std::string& text, const std::string& name) {
  std::vector<SweepOutcome> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1 || line.empty()) continue;  // header
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, '\t');) f.push_back(cell);
    if (f.size() == 10) f.push_back("");
    if (f.size() != 11) throw std::runtime_error(name + ":" + std::to_string(n) + ": expected 11 tab-separated fields");
    SweepOutcome o;
    try {
      o.id = f[0];
      o.scale = f[1];
      o.targets = std::stoi(f[2]);
      o.role_label = f[3];
      o.restricted = f[4] == "restricted";
      o.pass = f[5] == "1";
      o.collision = f[6] == "1";
      o.min_hull_m = std::stod(f[7]);
      o.passing_distance_m = std::stod(f[8]);
      o.wall_s = std::stod(f[9]);
    } catch (const std::exception&) {
      throw std::runtime_error(name + ":" + std::to_string(n) + ": a number field is not a number");
    }
    std::stringstream ks(f[10]);
    for (std::string k; std::getline(ks, k, ',');)
      if (k == "(run error)")
        o.error = k;
      else if (!k.empty())
        o.failed_kinds.push_back(k);
    out.push_back(o);
  }
  return out;
}

std::map<std::string, std::string> parse_known_failures(const std::string& text, const std::string& name) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    const size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos) continue;
    const size_t b = line.find_first_of(" \t", a);
    const std::string id = line.substr(a, b == std::string::npos ? std::string::npos : b - a);
    std::string reason = b == std::string::npos ? "" : line.substr(b);
    const size_t r0 = reason.find_first_not_of(" \t");
    reason = r0 == std::string::npos ? "" : reason.substr(r0);
    while (!reason.empty() && (reason.back() == ' ' || reason.back() == '\r' || reason.back() == '\t')) reason.pop_back();
    if (reason.empty())
      throw std::runtime_error(name + ":" + std::to_string(n) + ": '" + id + "' needs a reason after the case id");
    if (out.count(id)) throw std::runtime_error(name + ":" + std::to_string(n) + ": '" + id + "' is listed twice");
    out[id] = reason;
  }
  return out;
}

}  // namespace helmsman
