#include "tools/lib/expectations.h"

#include "tools/lib/run_summary.h"

#include "common/geometry.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace helmsman {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = kPi / 180.0;

// ---------------------------------------------------------------------------
// The kinds. Field ranges are checked on parsing; every threshold a case
// depends on is `required` so that the scenario states it with its reason.

struct FieldRange {
  double min_value;
  double max_value;
};

const FieldRange kAny{-kInf, kInf};
const FieldRange kNonNegative{0.0, kInf};
const FieldRange kFraction{0.0, 1.0};
const FieldRange kDegrees{0.0, 180.0};

ExpectationField num(const char* name, bool required, double def, const char* unit, const char* doc) {
  return {name, FieldType::number, required, def, unit, doc};
}
ExpectationField txt(const char* name, bool required, const char* doc) {
  return {name, FieldType::text, required, 0.0, "", doc};
}

struct KindTable {
  std::vector<ExpectationKind> kinds;
  std::map<std::string, std::map<std::string, FieldRange>> ranges;

  void add(ExpectationKind k, std::vector<FieldRange> r) {
    ranges[k.name];  // kinds without fields too
    for (size_t i = 0; i < k.fields.size(); ++i) ranges[k.name][k.fields[i].name] = i < r.size() ? r[i] : kAny;
    kinds.push_back(std::move(k));
  }
};

const char* const kOtherOptional = "other ship; unset: one result per other ship";
const char* const kOtherRequired = "other ship";
const char* const kFromS = "sim time of the reference heading (the course held before the encounter)";

KindTable make_table() {
  KindTable t;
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
         "(rule 17(c))",
         {txt("other", true, kOtherRequired), num("max_deg", false, 5.0, "deg", "tolerated port excursion"),
          num("from_s", false, 0.0, "s", kFromS)}},
        {kAny, kDegrees, kNonNegative});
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
  t.add({"returns_to_goal",
         false,
         "within within_s after the closest approach to the other (unset: the last of all others) own heads for "
         "its goal within max_deg, or has reached it (rule 8(d), back to track once past and clear)",
         {txt("other", false, "other ship; unset: after the last closest approach of all"),
          num("within_s", true, 0.0, "s", "time allowed after the closest approach"),
          num("max_deg", false, 10.0, "deg", "heading within this of the bearing to the goal")}},
        {kAny, kNonNegative, kDegrees});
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
  return t;
}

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

// ---------------------------------------------------------------------------
// Formatting.

std::string fmt(double v, int decimals) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s == "-0" || s == "-0.0" || s == "-0.00") s = s.substr(1);
  return s;
}
// Numbers as written in a scenario: shortest form.
std::string fmtg(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
std::string deg(double rad, int decimals = 1) { return fmt(rad / kDeg, decimals) + "°"; }
std::string at_s(double t) { return "at " + fmt(t, 1) + " s"; }

// ---------------------------------------------------------------------------
// Parsing.

std::string mark_prefix(const std::string& file, const YAML::Mark& m) {
  if (m.is_null() || m.line < 0) return file + ": ";
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

[[noreturn]] void fail_at(const std::string& file, const YAML::Mark& m, const std::string& path,
                          const std::string& msg) {
  throw ExpectationError(mark_prefix(file, m) + path + ": " + msg);
}

std::string scalar_text(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : std::string("(not a scalar)"); }

double parse_number(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (n.IsScalar()) {
    try {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
  }
  fail_at(file, n.Mark(), path, "expected a number, got '" + scalar_text(n) + "'");
}

std::vector<Vec2> parse_points(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (!n.IsSequence() || n.size() < 2) fail_at(file, n.Mark(), path, "expected a list of at least two [x, y] points");
  std::vector<Vec2> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) fail_at(file, n[i].Mark(), p, "expected a point [x, y]");
    out.emplace_back(parse_number(n[i][0], file, p), parse_number(n[i][1], file, p));
  }
  return out;
}

std::string allowed_fields(const ExpectationKind& k) {
  std::string s = "kind, ship, reason";
  for (const ExpectationField& f : k.fields) s += std::string(", ") + f.name;
  return s;
}

std::string kind_names() {
  std::string s;
  for (const ExpectationKind& k : table().kinds) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

Expectation parse_entry(const YAML::Node& n, size_t index, const std::string& file) {
  const std::string path = "expectations[" + std::to_string(index) + "]";
  if (!n.IsMap()) fail_at(file, n.Mark(), path, "expected a mapping {kind: ..., reason: ...}");
  Expectation e;
  e.where = mark_prefix(file, n.Mark()) + path;
  const YAML::Node kind = n["kind"];
  if (!kind) fail_at(file, n.Mark(), path, "needs a kind (one of " + kind_names() + ")");
  if (!kind.IsScalar()) fail_at(file, kind.Mark(), path + ".kind", "expected a kind name");
  e.kind = kind.Scalar();
  const ExpectationKind* k = find_kind(e.kind);
  if (!k) fail_at(file, kind.Mark(), path + ".kind", "unknown kind '" + e.kind + "' (kinds: " + kind_names() + ")");
  const auto& ranges = table().ranges.at(k->name);
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    const std::string fpath = path + "." + key;
    const YAML::Node& v = kv.second;
    if (key == "kind") continue;
    if (key == "ship" || key == "reason") {
      if (!v.IsScalar() || v.Scalar().empty()) fail_at(file, v.Mark(), fpath, "expected a non-empty text");
      (key == "ship" ? e.ship : e.reason) = v.Scalar();
      continue;
    }
    const ExpectationField* f = find_field(*k, key);
    if (!f)
      fail_at(file, kv.first.Mark(), fpath,
              "unknown field of kind '" + e.kind + "' (fields: " + allowed_fields(*k) + ")");
    switch (f->type) {
      case FieldType::number: {
        const double x = parse_number(v, file, fpath);
        const FieldRange r = ranges.at(key);
        if (x < r.min_value || x > r.max_value)
          fail_at(file, v.Mark(), fpath,
                  "expected a value in [" + fmtg(r.min_value) + ", " + fmtg(r.max_value) + "], got " + fmtg(x));
        e.numbers[key] = x;
        break;
      }
      case FieldType::text: {
        if (!v.IsScalar() || v.Scalar().empty()) fail_at(file, v.Mark(), fpath, "expected a non-empty text");
        const std::string s = v.Scalar();
        if ((key == "side" || key == "direction") && s != "port" && s != "starboard")
          fail_at(file, v.Mark(), fpath, "expected port or starboard, got '" + s + "'");
        e.texts[key] = s;
        break;
      }
      case FieldType::points:
        e.points[key] = parse_points(v, file, fpath);
        break;
      case FieldType::numbers: {
        std::vector<double> xs;
        if (v.IsSequence()) {
          for (size_t i = 0; i < v.size(); ++i)
            xs.push_back(parse_number(v[i], file, fpath + "[" + std::to_string(i) + "]"));
        } else {
          xs.push_back(parse_number(v, file, fpath));
        }
        if (xs.empty()) fail_at(file, v.Mark(), fpath, "expected at least one number");
        for (double x : xs)
          if (x < 0.0) fail_at(file, v.Mark(), fpath, "expected times >= 0, got " + fmtg(x));
        e.lists[key] = xs;
        break;
      }
    }
  }
  for (const ExpectationField& f : k->fields)
    if (f.required && !e.has(f.name))
      fail_at(file, n.Mark(), path,
              "kind '" + e.kind + "' needs the field '" + f.name + "' (" + f.unit + (f.unit[0] ? ": " : "") + f.doc +
                  ")");
  if (!k->annotation && e.reason.empty())
    fail_at(file, n.Mark(), path, "needs a one-line reason: why a master mariner expects this");
  if (e.kind == "min_hull_distance" && e.has("min_lengths") == e.has("min_m"))
    fail_at(file, n.Mark(), path, "kind 'min_hull_distance' needs exactly one of min_lengths and min_m");
  return e;
}

std::vector<Expectation> parse_list(const YAML::Node& list, const std::string& file) {
  std::vector<Expectation> out;
  if (!list || list.IsNull()) return out;
  if (!list.IsSequence()) fail_at(file, list.Mark(), "expectations", "expected a list of {kind: ..., reason: ...}");
  for (size_t i = 0; i < list.size(); ++i) out.push_back(parse_entry(list[i], i, file));
  return out;
}

// ---------------------------------------------------------------------------
// The run as time series.

struct Sample {
  double t_s = 0.0;
  Vec2 p = Vec2::Zero();
  Vec2 vel = Vec2::Zero();  // [m/s] over ground: backward difference (first: heading x speed)
  double heading = 0.0;
  double speed = 0.0;
  double length = 0.0;
  double beam = 0.0;
  bool collided = false;
  size_t state_index = 0;  // into RunLog::world_states
};

OrientedRect hull(const Sample& s) {
  OrientedRect r;
  r.center_m = s.p;
  r.heading_rad = s.heading;
  r.length_m = s.length;
  r.beam_m = s.beam;
  return r;
}

std::vector<Sample> series(const RunLog& log, const std::string& ship) {
  std::vector<Sample> out;
  for (size_t i = 0; i < log.world_states.size(); ++i) {
    const world_state_t& ws = log.world_states[i];
    for (const ship_state_t& s : ws.ships) {
      if (s.name != ship) continue;
      Sample x;
      x.t_s = utime_to_s(ws.utime);
      x.p = Vec2(s.x_m, s.y_m);
      x.heading = s.heading_rad;
      x.speed = s.speed_mps;
      x.length = s.length_m;
      x.beam = s.beam_m;
      x.collided = s.collided;
      x.state_index = i;
      if (out.empty() || !(x.t_s > out.back().t_s)) {
        x.vel = heading_vector(x.heading) * x.speed;
      } else {
        x.vel = (x.p - out.back().p) / (x.t_s - out.back().t_s);
      }
      out.push_back(x);
      break;
    }
  }
  return out;
}

struct PairSample {
  Sample a, b;
};

// Ticks at which both ships are in the world.
std::vector<PairSample> pair_series(const RunLog& log, const std::string& a, const std::string& b) {
  const std::vector<Sample> sa = series(log, a), sb = series(log, b);
  std::vector<PairSample> out;
  size_t j = 0;
  for (const Sample& x : sa) {
    while (j < sb.size() && sb[j].state_index < x.state_index) ++j;
    if (j < sb.size() && sb[j].state_index == x.state_index) out.push_back({x, sb[j]});
  }
  return out;
}

// Time to the closest point of approach on straight tracks; +inf without
// relative motion; negative when the ships draw apart.
double tcpa_s(const PairSample& s) {
  const Vec2 dp = s.b.p - s.a.p;
  const Vec2 dv = s.b.vel - s.a.vel;
  const double vv = dv.squaredNorm();
  if (vv < 1e-12) return kInf;
  return -dp.dot(dv) / vv;
}

// Index of the closest approach of the hull centres (the first on a tie).
size_t cpa_index(const std::vector<PairSample>& ps) {
  size_t best = 0;
  double d = kInf;
  for (size_t i = 0; i < ps.size(); ++i) {
    const double di = (ps[i].b.p - ps[i].a.p).norm();
    if (di < d) {
      d = di;
      best = i;
    }
  }
  return best;
}

// > 0: `p` lies to port of a ship at `from` heading `heading`.
double side_of(const Vec2& from, double heading, const Vec2& p) { return cross(heading_vector(heading), p - from); }

size_t first_at_or_after(const std::vector<Sample>& s, double t) {
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i].t_s + 1e-9 >= t) return i;
  return s.size();
}

// ---------------------------------------------------------------------------
// Checking.

struct Context {
  const RunLog& log;
  const Scenario& sc;
  std::string default_ship;
};

std::string default_ship_of(const Scenario& sc) {
  for (const Ship& s : sc.ships)
    if (s.control == ControlMode::autonomous) return s.name;
  return "";
}

const Ship* scenario_ship(const Scenario& sc, const std::string& name) {
  for (const Ship& s : sc.ships)
    if (s.name == name) return &s;
  return nullptr;
}

const Tsa* scenario_tsa(const Scenario& sc, const std::string& name) {
  for (const Tsa& t : sc.tsas)
    if (t.name == name) return &t;
  return nullptr;
}

std::string own_of(const Expectation& e, const Context& c) { return e.ship.empty() ? c.default_ship : e.ship; }

// The others an entry speaks of: its `other`, or every other ship.
std::vector<std::string> others_of(const Expectation& e, const Context& c, const std::string& own) {
  if (!e.text("other").empty()) return {e.text("other")};
  std::vector<std::string> out;
  for (const Ship& s : c.sc.ships)
    if (s.name != own) out.push_back(s.name);
  return out;
}

// Goal of a ship: the last point of its latest task (TASK_<ship>, else the scenario's).
std::optional<Vec2> goal_of(const Context& c, const std::string& ship) {
  std::optional<Vec2> g;
  if (const Ship* s = scenario_ship(c.sc, ship); s && !s->task.points_m.empty()) g = s->task.points_m.back();
  for (const task_t& t : c.log.tasks)
    if (t.ship == ship && t.num_points > 0) g = Vec2(t.x_m[t.num_points - 1], t.y_m[t.num_points - 1]);
  return g;
}

// First goal-reached or task-done event of the ship [s], or nullopt.
std::optional<double> goal_time(const Context& c, const std::string& ship) {
  for (const event_t& e : c.log.events)
    if ((e.kind == event_t::KIND_GOAL_REACHED || e.kind == event_t::KIND_TASK_DONE) && e.ship == ship)
      return utime_to_s(e.utime);
  return std::nullopt;
}

ExpectationResult result(const Expectation& e, std::string description) {
  ExpectationResult r;
  r.kind = e.kind;
  r.description = std::move(description);
  r.reason = e.reason;
  return r;
}

ExpectationResult no_data(ExpectationResult r, const std::string& what) {
  r.measured = what;
  r.pass = false;
  return r;
}

// The CPA time of own with each other; +inf entries are skipped. Returns the
// latest one, or nullopt when no pair shares a tick.
std::optional<double> last_cpa_time(const Context& c, const std::string& own, const std::vector<std::string>& others) {
  std::optional<double> t;
  for (const std::string& o : others) {
    const auto ps = pair_series(c.log, own, o);
    if (ps.empty()) continue;
    const double tc = ps[cpa_index(ps)].a.t_s;
    if (!t || tc > *t) t = tc;
  }
  return t;
}

void check_no_collision(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  std::vector<std::string> ships;
  if (!e.ship.empty()) {
    ships = {e.ship};
  } else {
    for (const Ship& s : c.sc.ships)
      if (s.control == ControlMode::autonomous) ships.push_back(s.name);
  }
  std::string who;
  for (size_t i = 0; i < ships.size(); ++i) who += (i ? ", " : "") + ships[i];
  ExpectationResult r = result(e, "no collision of " + (who.empty() ? std::string("(no autonomous ship)") : who));
  std::vector<CollisionRecord> hits;
  for (const CollisionRecord& col : collisions_of(c.log))
    for (const std::string& s : ships)
      if (col.ship == s || col.other == s) {
        hits.push_back(col);
        break;
      }
  r.pass = hits.empty();
  if (hits.empty()) {
    r.measured = "none in " + fmt(c.log.end_time_s(), 1) + " s";
  } else {
    const CollisionRecord& h = hits.front();
    r.measured = h.ship + " x " + (h.other.empty() ? std::string("?") : h.other) + " " + at_s(h.t_s);
    if (hits.size() > 1) r.measured += " (+" + std::to_string(hits.size() - 1) + " more)";
  }
  out.push_back(r);
}

void check_min_hull_distance(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  for (const std::string& other : others_of(e, c, own)) {
    const auto ps = pair_series(c.log, own, other);
    const double length = ps.empty() ? 0.0 : ps.front().a.length;
    const bool in_lengths = e.has("min_lengths");
    const double limit = in_lengths ? e.number("min_lengths") * length : e.number("min_m");
    std::string desc = own + "-" + other + " hulls >= ";
    desc += in_lengths ? fmtg(e.number("min_lengths")) + " L (" + fmt(limit, 0) + " m)" : fmt(limit, 1) + " m";
    ExpectationResult r = result(e, desc);
    if (ps.empty()) {
      out.push_back(no_data(r, "never in the world together"));
      continue;
    }
    double d = kInf, t = 0.0;
    for (const PairSample& p : ps) {
      const double di = hull_distance_m(hull(p.a), hull(p.b));
      if (di < d) {
        d = di;
        t = p.a.t_s;
      }
    }
    r.pass = d >= limit;
    r.measured = fmt(d, 1) + " m = " + fmt(length > 0 ? d / length : 0.0, 2) + " L " + at_s(t);
    out.push_back(r);
  }
}

void check_passes(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other"), side = e.text("side");
  ExpectationResult r = result(e, own + " passes " + other + " with it to " + side);
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  const PairSample& p = ps[cpa_index(ps)];
  const double s = side_of(p.a.p, p.a.heading, p.b.p);
  const std::string got = s > 0 ? "port" : "starboard";
  const Vec2 rel = p.b.p - p.a.p;
  const double bearing = normalize_angle(std::atan2(rel.y(), rel.x()) - p.a.heading);
  r.pass = got == side && s != 0.0;
  r.measured = got + " (relative bearing " + deg(bearing, 0) + ") at the closest approach, " + fmt(rel.norm(), 1) +
               " m " + at_s(p.a.t_s);
  out.push_back(r);
}

void check_first_turn(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), dir = e.text("direction");
  const double min_rad = e.number("min_deg") * kDeg;
  ExpectationResult r = result(e, own + "'s first alteration (>= " + fmtg(e.number("min_deg")) + "°) to " + dir);
  const auto s = series(c.log, own);
  const size_t k0 = first_at_or_after(s, e.number("from_s"));
  if (k0 >= s.size()) return out.push_back(no_data(r, "no state after from_s"));
  double largest = 0.0;
  for (size_t k = k0; k < s.size(); ++k) {
    const double d = normalize_angle(s[k].heading - s[k0].heading);
    largest = std::max(largest, std::abs(d));
    if (std::abs(d) >= min_rad) {
      const std::string got = d > 0 ? "port" : "starboard";
      r.pass = got == dir;
      r.measured = got + " (" + deg(d) + ") " + at_s(s[k].t_s);
      return out.push_back(r);
    }
  }
  out.push_back(no_data(r, "no alteration that large (largest " + deg(largest) + ")"));
}

void check_passes_astern(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  ExpectationResult r = result(e, own + " never crosses ahead of " + other);
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  // A crossing of the other's heading line between two ticks, and its signed
  // position along the line (> 0 ahead of the other's bow), both interpolated
  // linearly to where the side changes sign.
  std::vector<std::pair<double, double>> crossings;  // (t, along)
  auto along_of = [](const PairSample& p) { return heading_vector(p.b.heading).dot(p.a.p - p.b.p); };
  for (size_t k = 1; k < ps.size(); ++k) {
    const double s0 = side_of(ps[k - 1].b.p, ps[k - 1].b.heading, ps[k - 1].a.p);
    const double s1 = side_of(ps[k].b.p, ps[k].b.heading, ps[k].a.p);
    if ((s0 > 0) == (s1 > 0) && s0 != 0.0) continue;
    if (s0 == 0.0 && s1 == 0.0) continue;
    const double frac = s0 == s1 ? 1.0 : s0 / (s0 - s1);
    const double t = ps[k - 1].a.t_s + frac * (ps[k].a.t_s - ps[k - 1].a.t_s);
    crossings.emplace_back(t, along_of(ps[k - 1]) + frac * (along_of(ps[k]) - along_of(ps[k - 1])));
  }
  if (crossings.empty()) {
    r.pass = true;
    r.measured = "never crossed its track line";
    return out.push_back(r);
  }
  r.pass = true;
  std::string first_ahead;
  for (const auto& [t, along] : crossings)
    if (along > 0 && r.pass) {
      r.pass = false;
      first_ahead = "crossed " + fmt(along, 0) + " m AHEAD " + at_s(t);
    }
  if (!r.pass) {
    r.measured = first_ahead;
  } else {
    r.measured =
        "crossed its track " + fmt(-crossings.front().second, 0) + " m astern " + at_s(crossings.front().first);
    if (crossings.size() > 1) r.measured += " (" + std::to_string(crossings.size()) + " crossings, all astern)";
  }
  out.push_back(r);
}

void check_stand_on(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  const double until = e.number("until_tcpa_s");
  ExpectationResult r = result(e, own + " keeps course (±" + fmtg(e.number("heading_tol_deg")) + "°) and speed (±" +
                                      fmtg(100.0 * e.number("speed_tol_frac")) + "%) while t_cpa to " + other +
                                      " >= " + fmtg(until) + " s");
  const auto ps = pair_series(c.log, own, other);
  size_t k0 = 0;
  while (k0 < ps.size() && ps[k0].a.t_s + 1e-9 < e.number("from_s")) ++k0;
  if (k0 >= ps.size()) return out.push_back(no_data(r, "never in the world together"));
  const size_t kc = cpa_index(ps);
  const double h0 = ps[k0].a.heading, v0 = ps[k0].a.speed;
  double dh = 0.0, dv = 0.0, t_end = ps[k0].a.t_s;
  size_t n = 0;
  for (size_t k = k0; k < ps.size() && k < kc; ++k) {
    if (tcpa_s(ps[k]) < until) break;
    dh = std::max(dh, std::abs(normalize_angle(ps[k].a.heading - h0)));
    dv = std::max(dv, std::abs(ps[k].a.speed - v0));
    t_end = ps[k].a.t_s;
    ++n;
  }
  if (n == 0)
    return out.push_back(no_data(r, "t_cpa already below " + fmtg(until) + " s at the start: nothing to check"));
  const double dv_frac = v0 > 0.0 ? dv / v0 : (dv > 0.0 ? kInf : 0.0);
  r.pass = dh <= e.number("heading_tol_deg") * kDeg && dv_frac <= e.number("speed_tol_frac");
  r.measured = "course within " + deg(dh) + ", speed within " + fmt(dv, 2) + " m/s (" + fmt(100.0 * dv_frac, 1) +
               "%) from " + fmt(ps[k0].a.t_s, 1) + " to " + fmt(t_end, 1) + " s";
  out.push_back(r);
}

void check_no_port_turn(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  ExpectationResult r =
      result(e, own + " turns no more than " + fmtg(e.number("max_deg")) + "° to port before passing " + other);
  const auto ps = pair_series(c.log, own, other);
  size_t k0 = 0;
  while (k0 < ps.size() && ps[k0].a.t_s + 1e-9 < e.number("from_s")) ++k0;
  if (k0 >= ps.size()) return out.push_back(no_data(r, "never in the world together"));
  const size_t kc = cpa_index(ps);
  const double h0 = ps[k0].a.heading;
  double port = 0.0, starboard = 0.0;
  for (size_t k = k0; k <= kc && k < ps.size(); ++k) {
    const double d = normalize_angle(ps[k].a.heading - h0);
    port = std::max(port, d);
    starboard = std::max(starboard, -d);
  }
  r.pass = port <= e.number("max_deg") * kDeg;
  r.measured = "at most " + deg(port) + " to port (" + deg(starboard) + " to starboard) until the closest approach " +
               at_s(ps[std::min(kc, ps.size() - 1)].a.t_s);
  out.push_back(r);
}

void check_no_turn_towards(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  ExpectationResult r = result(e, own + " turns no more than " + fmtg(e.number("max_deg")) + "° towards " + other +
                                      " while she is abeam or abaft the beam");
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  const size_t kc = cpa_index(ps);
  const double aft = 0.5 * kPi - e.number("abeam_deg") * kDeg;
  // Each stretch with her abeam or abaft has its own reference heading: the
  // heading when she came that far aft.
  bool in = false;
  double h_ref = 0.0, side = 0.0, worst = 0.0, t_worst = 0.0, t_first = -1.0;
  for (size_t k = 0; k <= kc && k < ps.size(); ++k) {
    const Vec2 rel = ps[k].b.p - ps[k].a.p;
    const double b = normalize_angle(std::atan2(rel.y(), rel.x()) - ps[k].a.heading);
    if (std::abs(b) <= aft) {
      in = false;
      continue;
    }
    if (!in) {
      in = true;
      h_ref = ps[k].a.heading;
      side = b > 0.0 ? 1.0 : -1.0;
      if (t_first < 0.0) t_first = ps[k].a.t_s;
    }
    const double towards = side * normalize_angle(ps[k].a.heading - h_ref);
    if (towards > worst) {
      worst = towards;
      t_worst = ps[k].a.t_s;
    }
  }
  if (t_first < 0.0)
    return out.push_back(no_data(r, "she was never abeam or abaft the beam before the closest approach"));
  r.pass = worst <= e.number("max_deg") * kDeg;
  r.measured = "at most " + deg(worst) + " towards her" + (worst > 0.0 ? " " + at_s(t_worst) : std::string()) +
               " (abeam or abaft from " + fmt(t_first, 1) + " s, closest approach " + at_s(ps[kc].a.t_s) + ")";
  out.push_back(r);
}

void check_max_speed_within(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  const double range = e.number("range_m"), vmax = e.number("max_mps");
  ExpectationResult r = result(e, own + " at most " + fmtg(vmax) + " m/s within " + fmtg(range) + " m of " + other +
                                      " (from " + fmtg(e.number("settle_s")) + " s after closing in)");
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  double t_in = -1.0, fastest = -kInf, t_fast = 0.0, closest = kInf;
  for (const PairSample& p : ps) {
    const double d = (p.b.p - p.a.p).norm();
    closest = std::min(closest, d);
    if (!(d < range)) continue;
    if (t_in < 0.0) t_in = p.a.t_s;
    if (p.a.t_s + 1e-9 < t_in + e.number("settle_s")) continue;
    if (p.a.speed > fastest) {
      fastest = p.a.speed;
      t_fast = p.a.t_s;
    }
  }
  if (t_in < 0.0) return out.push_back(no_data(r, "never within range (closest " + fmt(closest, 0) + " m)"));
  if (std::isinf(fastest)) return out.push_back(no_data(r, "within range for less than settle_s"));
  r.pass = fastest <= vmax;
  r.measured = "fastest " + fmt(fastest, 2) + " m/s " + at_s(t_fast) + " (within range from " + fmt(t_in, 1) +
               " s, closest " + fmt(closest, 0) + " m)";
  out.push_back(r);
}

void check_early_action(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  const double change = e.number("min_change_deg") * kDeg, min_tcpa = e.number("min_tcpa_s");
  ExpectationResult r = result(e, own + " alters >= " + fmtg(e.number("min_change_deg")) + "° while t_cpa to " +
                                      other + " >= " + fmtg(min_tcpa) + " s");
  const auto ps = pair_series(c.log, own, other);
  size_t k0 = 0;
  while (k0 < ps.size() && ps[k0].a.t_s + 1e-9 < e.number("from_s")) ++k0;
  if (k0 >= ps.size()) return out.push_back(no_data(r, "never in the world together"));
  const size_t kc = cpa_index(ps);
  const double h0 = ps[k0].a.heading;
  auto dev = [&](size_t k) { return normalize_angle(ps[k].a.heading - h0); };
  size_t kr = ps.size();
  double largest = 0.0;
  for (size_t k = k0; k < ps.size(); ++k) {
    largest = std::max(largest, std::abs(dev(k)));
    if (std::abs(dev(k)) >= change) {
      kr = k;
      break;
    }
  }
  if (kr == ps.size()) return out.push_back(no_data(r, "no alteration that large (largest " + deg(largest) + ")"));
  // The start of the continuous turn that reaches it: walk back while the
  // deviation in the alteration's direction keeps falling.
  const double sgn = dev(kr) > 0 ? 1.0 : -1.0;
  size_t kb = kr;
  while (kb > k0 && sgn * dev(kb - 1) < sgn * dev(kb)) --kb;
  const double t_b = ps[kb].a.t_s;
  r.measured = fmtg(e.number("min_change_deg")) + "° to " + (sgn > 0 ? "port" : "starboard") + " reached " +
               at_s(ps[kr].a.t_s) + ", begun " + at_s(t_b);
  if (kb >= kc) {
    r.pass = false;
    r.measured += ", after the closest approach (" + fmt(ps[kc].a.t_s, 1) + " s)";
    return out.push_back(r);
  }
  double tc = tcpa_s(ps[kb]);
  if (!(tc > 0.0)) tc = kInf;  // not yet closing: long before any CPA
  r.pass = tc >= min_tcpa;
  r.measured += std::isinf(tc) ? ", before the ships were closing" : " with t_cpa " + fmt(tc, 1) + " s";
  out.push_back(r);
}

void check_returns_to_goal(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const std::vector<std::string> others = others_of(e, c, own);
  const std::string whom = e.text("other").empty() ? std::string("the last other ship") : e.text("other");
  ExpectationResult r = result(e, own + " heads for its goal (±" + fmtg(e.number("max_deg")) + "°) within " +
                                      fmtg(e.number("within_s")) + " s of passing " + whom);
  const std::optional<Vec2> goal = goal_of(c, own);
  if (!goal) return out.push_back(no_data(r, "own has no goal"));
  const std::optional<double> t_clear = last_cpa_time(c, own, others);
  if (!t_clear) return out.push_back(no_data(r, "never in the world together"));
  const std::optional<double> t_goal = goal_time(c, own);
  const auto s = series(c.log, own);
  for (size_t k = first_at_or_after(s, *t_clear); k < s.size(); ++k) {
    if (t_goal && s[k].t_s + 1e-9 >= *t_goal) {
      r.pass = s[k].t_s - *t_clear <= e.number("within_s");
      r.measured = "goal reached " + fmt(s[k].t_s - *t_clear, 1) + " s after the closest approach (" +
                   fmt(*t_clear, 1) + " s)";
      return out.push_back(r);
    }
    const Vec2 to_goal = *goal - s[k].p;
    const double err = std::abs(normalize_angle(std::atan2(to_goal.y(), to_goal.x()) - s[k].heading));
    if (err <= e.number("max_deg") * kDeg) {
      r.pass = s[k].t_s - *t_clear <= e.number("within_s");
      r.measured = "heading within " + deg(err) + " of the goal " + fmt(s[k].t_s - *t_clear, 1) +
                   " s after the closest approach (" + fmt(*t_clear, 1) + " s)";
      return out.push_back(r);
    }
  }
  out.push_back(no_data(r, "never headed for the goal after the closest approach (" + fmt(*t_clear, 1) + " s)"));
}

void check_no_astern(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  ExpectationResult r = result(e, own + " never goes astern");
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  double vmin = kInf, t = 0.0;
  for (const Sample& x : s)
    if (x.speed < vmin) {
      vmin = x.speed;
      t = x.t_s;
    }
  r.pass = vmin >= -e.number("tolerance_mps");
  r.measured = "least speed " + fmt(vmin, 2) + " m/s " + at_s(t);
  out.push_back(r);
}

void check_speed_kept(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const std::vector<std::string> others = others_of(e, c, own);
  const std::string whom = e.text("other").empty() ? std::string("the last other ship") : e.text("other");
  ExpectationResult r = result(e, own + " keeps >= " + fmtg(100.0 * e.number("min_frac")) +
                                      "% of its approach speed until passing " + whom);
  const std::optional<double> t_cpa = last_cpa_time(c, own, others);
  if (!t_cpa) return out.push_back(no_data(r, "never in the world together"));
  const auto s = series(c.log, own);
  double v_app = 0.0;
  for (const Sample& x : s)
    if (x.t_s <= *t_cpa + 1e-9) v_app = std::max(v_app, x.speed);
  if (!(v_app > 0.0)) return out.push_back(no_data(r, "never under way before the closest approach"));
  // Slowing down to stop at the goal is no speed loss of the encounter.
  const std::optional<Vec2> goal = goal_of(c, own);
  const Ship* ship = scenario_ship(c.sc, own);
  const auto cls = ship ? c.sc.classes.find(ship->vessel_class) : c.sc.classes.end();
  double d_stop = 0.0;
  if (goal && cls != c.sc.classes.end())
    d_stop = v_app * v_app / (2.0 * std::abs(cls->second.a_min_mps2)) + cls->second.length_m;
  double vmin = kInf, t_min = 0.0, t_from = -1.0;
  for (const Sample& x : s) {
    if (x.t_s > *t_cpa + 1e-9) break;
    if (t_from < 0.0 && x.speed >= 0.9 * v_app) t_from = x.t_s;
    if (goal && (*goal - x.p).norm() <= d_stop) continue;
    if (t_from >= 0.0 && x.speed < vmin) {
      vmin = x.speed;
      t_min = x.t_s;
    }
  }
  if (std::isinf(vmin))
    return out.push_back(no_data(r, "no tick in the window (all within the goal's stopping distance)"));
  r.pass = vmin >= e.number("min_frac") * v_app;
  r.measured = "least " + fmt(vmin, 2) + " m/s = " + fmt(100.0 * vmin / v_app, 0) + "% of " + fmt(v_app, 2) +
               " m/s " + at_s(t_min) + " (window " + fmt(t_from, 1) + "-" + fmt(*t_cpa, 1) + " s";
  if (d_stop > 0.0) r.measured += ", not within " + fmt(d_stop, 0) + " m of the goal";
  r.measured += ")";
  out.push_back(r);
}

void check_no_snaking(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const double a_min = e.number("min_angle_deg") * kDeg, rate_min = e.number("min_rate_degps") * kDeg;
  ExpectationResult r = result(e, own + " reverses its turn at most " + fmtg(e.number("max_reversals")) +
                                      " times (turns >= " + fmtg(e.number("min_angle_deg")) + "° at >= " +
                                      fmtg(e.number("min_rate_degps")) + "°/s)");
  const auto s = series(c.log, own);
  double t_to = c.log.end_time_s();
  if (e.has("to_s")) {
    t_to = e.number("to_s");
  } else if (const auto tg = goal_time(c, own)) {
    t_to = *tg;
  }
  const size_t k0 = first_at_or_after(s, e.number("from_s"));
  if (k0 >= s.size()) return out.push_back(no_data(r, "no state in the window"));
  const Ship* ship = scenario_ship(c.sc, own);
  const auto cls = ship ? c.sc.classes.find(ship->vessel_class) : c.sc.classes.end();
  const double v_min = cls == c.sc.classes.end() ? 0.0 : e.number("min_speed_frac") * cls->second.v_max_mps;
  // H: heading accumulated over the ticks that turn fast enough.
  double h = 0.0, lo = 0.0, hi = 0.0, ext = 0.0;
  int dir = 0, reversals = 0;
  std::vector<double> times;
  for (size_t k = k0 + 1; k < s.size() && s[k].t_s <= t_to + 1e-9; ++k) {
    const double dt = s[k].t_s - s[k - 1].t_s;
    const double dh = normalize_angle(s[k].heading - s[k - 1].heading);
    if (!(dt > 0.0) || std::abs(dh) < rate_min * dt || std::abs(s[k].speed) < v_min) continue;
    h += dh;
    if (dir == 0) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      if (h - lo >= a_min) {
        dir = 1;
        ext = h;
      } else if (hi - h >= a_min) {
        dir = -1;
        ext = h;
      }
    } else if (dir * (h - ext) > 0) {
      ext = h;
    } else if (dir * (ext - h) >= a_min) {
      ++reversals;
      times.push_back(s[k].t_s);
      dir = -dir;
      ext = h;
    }
  }
  r.pass = reversals <= e.number("max_reversals");
  r.measured = std::to_string(reversals) + " reversal" + (reversals == 1 ? "" : "s");
  if (!times.empty()) {
    r.measured += " (at";
    for (size_t i = 0; i < times.size() && i < 6; ++i) r.measured += (i ? ", " : " ") + fmt(times[i], 0);
    r.measured += std::string(times.size() > 6 ? ", ..." : "") + " s)";
  }
  r.measured += " in " + fmt(s[k0].t_s, 0) + "-" + fmt(std::min(t_to, s.back().t_s), 0) + " s";
  out.push_back(r);
}

struct TsaFrame {
  const Tsa& t;
  Vec2 along, left;
  explicit TsaFrame(const Tsa& tsa)
      : t(tsa), along(heading_vector(tsa.angle_rad)), left(heading_vector(tsa.angle_rad + 0.5 * kPi)) {}
  double u(const Vec2& p) const { return along.dot(p - t.center_m); }
  double w(const Vec2& p) const { return left.dot(p - t.center_m); }
  bool inside(const Vec2& p) const {
    return std::abs(u(p)) <= 0.5 * t.length_m && std::abs(w(p)) <= 0.5 * t.width_m;
  }
  // 1: lane along angle_rad (right of the centre line), 2: the other, 0: zone or outside.
  int lane(const Vec2& p) const {
    if (!inside(p)) return 0;
    if (w(p) < -0.5 * t.separation_width_m) return 1;
    if (w(p) > 0.5 * t.separation_width_m) return 2;
    return 0;
  }
  double lane_direction(int lane) const { return lane == 1 ? t.angle_rad : t.angle_rad + kPi; }
  OrientedRect rect(double width) const {
    OrientedRect r;
    r.center_m = t.center_m;
    r.heading_rad = t.angle_rad;
    r.length_m = t.length_m;
    r.beam_m = width;
    return r;
  }
};

void check_tsa_lane(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), name = e.text("tsa");
  const Tsa& t = *scenario_tsa(c.sc, name);
  const TsaFrame f(t);
  ExpectationResult r = result(e, own + " uses the lane of " + name + " in its direction (±" +
                                      fmtg(e.number("max_deg")) + "°) over >= " +
                                      fmtg(100.0 * e.number("min_fraction")) + "% of it");
  const auto s = series(c.log, own);
  // Own's direction: the lane whose flow is nearer to own's mean heading in the TSA.
  Vec2 mean = Vec2::Zero();
  for (const Sample& x : s)
    if (f.inside(x.p)) mean += heading_vector(x.heading);
  if (mean.norm() < 1e-9) return out.push_back(no_data(r, "never inside " + name));
  const int own_lane = mean.dot(f.along) >= 0 ? 1 : 2;
  double worst = 0.0, worst_t = 0.0, u_lo = kInf, u_hi = -kInf;
  double wrong_lane_s = 0.0;
  for (size_t k = 0; k < s.size(); ++k) {
    const Sample& x = s[k];
    const int lane = f.lane(x.p);
    if (lane == 0) continue;
    const double d = std::abs(normalize_angle(x.heading - f.lane_direction(lane)));
    if (d > worst) {
      worst = d;
      worst_t = x.t_s;
    }
    if (lane == own_lane) {
      u_lo = std::min(u_lo, f.u(x.p));
      u_hi = std::max(u_hi, f.u(x.p));
    } else if (k > 0) {
      wrong_lane_s += x.t_s - s[k - 1].t_s;
    }
  }
  // The part of the TSA alongside own's passage: between the projections of
  // its start and its goal (the whole length when both lie beyond the ends).
  double alongside = t.length_m;
  if (const std::optional<Vec2> goal = goal_of(c, own); goal && !s.empty()) {
    const double a = std::max(-0.5 * t.length_m, std::min(f.u(s.front().p), f.u(*goal)));
    const double b = std::min(0.5 * t.length_m, std::max(f.u(s.front().p), f.u(*goal)));
    if (b > a) alongside = b - a;
  }
  const double covered = u_hi >= u_lo ? (u_hi - u_lo) / alongside : 0.0;
  r.pass = covered >= e.number("min_fraction") && worst <= e.number("max_deg") * kDeg;
  r.measured = "lane " + std::to_string(own_lane) + " (" + deg(normalize_angle(f.lane_direction(own_lane)), 0) +
               ") over " + fmt(100.0 * covered, 0) + "% of " + fmt(alongside, 0) + " m, heading within " + deg(worst) +
               " of the flow";
  if (worst > 0.0) r.measured += " (worst " + at_s(worst_t) + ")";
  if (wrong_lane_s > 0.0) r.measured += ", " + fmt(wrong_lane_s, 1) + " s in the other lane";
  out.push_back(r);
}

void check_tsa_hull_clear(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out, bool zone) {
  const std::string own = own_of(e, c), name = e.text("tsa");
  const Tsa& t = *scenario_tsa(c.sc, name);
  const TsaFrame f(t);
  const OrientedRect area = f.rect(zone ? t.separation_width_m : t.width_m);
  ExpectationResult r =
      result(e, own + "'s hull stays out of " + (zone ? "the separation zone of " + name : name));
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  double d = kInf, t_min = 0.0, inside_s = 0.0, first_in = -1.0;
  for (size_t k = 0; k < s.size(); ++k) {
    const double dk = hull_distance_m(hull(s[k]), area);
    if (dk < d) {
      d = dk;
      t_min = s[k].t_s;
    }
    if (dk <= 0.0) {
      if (first_in < 0.0) first_in = s[k].t_s;
      if (k > 0) inside_s += s[k].t_s - s[k - 1].t_s;
    }
  }
  r.pass = d > 0.0;
  r.measured = r.pass ? "clear by " + fmt(d, 1) + " m at the nearest (" + fmt(t_min, 1) + " s)"
                      : "entered " + at_s(first_in) + ", " + fmt(inside_s, 1) + " s inside";
  out.push_back(r);
}

void check_tsa_crossing(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), name = e.text("tsa");
  const Tsa& t = *scenario_tsa(c.sc, name);
  const TsaFrame f(t);
  ExpectationResult r = result(e, own + " crosses " + name + " within " + fmtg(e.number("max_deg")) +
                                      "° of perpendicular to the lanes");
  const auto s = series(c.log, own);
  double worst = 0.0, worst_t = 0.0, w_first = 0.0, w_last = 0.0, t_in = -1.0, t_out = -1.0;
  for (const Sample& x : s) {
    if (!f.inside(x.p)) continue;
    if (t_in < 0.0) {
      t_in = x.t_s;
      w_first = f.w(x.p);
    }
    t_out = x.t_s;
    w_last = f.w(x.p);
    const double rel = std::abs(normalize_angle(x.heading - t.angle_rad));  // [0, pi]
    const double d = std::abs(rel - 0.5 * kPi);
    if (d > worst) {
      worst = d;
      worst_t = x.t_s;
    }
  }
  if (t_in < 0.0) return out.push_back(no_data(r, "never inside " + name));
  // Crossed: in through one long side and out through the other (the
  // first and last positions inside lie in the outer quarters on either side).
  const bool crossed = w_first * w_last < 0.0 && std::abs(w_first) > 0.25 * t.width_m &&
                       std::abs(w_last) > 0.25 * t.width_m;
  r.pass = crossed && worst <= e.number("max_deg") * kDeg;
  r.measured = std::string(crossed ? "crossed" : "did NOT cross") + " in " + fmt(t_in, 1) + "-" + fmt(t_out, 1) +
               " s, heading within " + deg(worst) + " of perpendicular (worst " + at_s(worst_t) + ")";
  out.push_back(r);
}

void check_rule6_speed(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const double tol = e.number("tolerance_frac"), settle = e.number("settle_s");
  ExpectationResult r = result(e, own + " at the rule 6 speed (±" + fmtg(100.0 * tol) + "%) from " + fmtg(settle) +
                                      " s after each visibility change");
  const Ship* ship = scenario_ship(c.sc, own);
  const auto cls = ship ? c.sc.classes.find(ship->vessel_class) : c.sc.classes.end();
  if (cls == c.sc.classes.end()) return out.push_back(no_data(r, "own's vessel class is unknown"));
  const double v_max = cls->second.v_max_mps;
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  // Phases of constant sight ratio (world states carry the environment).
  struct Phase {
    double t0, ratio, vmax = -kInf;
    size_t n = 0;
  };
  std::vector<Phase> phases;
  for (const Sample& x : s) {
    const double ratio = c.log.world_states[x.state_index].environment.sight_ratio;
    if (phases.empty() || std::abs(ratio - phases.back().ratio) > 1e-9) phases.push_back({x.t_s, ratio});
    Phase& p = phases.back();
    if (x.t_s + 1e-9 >= p.t0 + settle) {
      p.vmax = std::max(p.vmax, x.speed);
      ++p.n;
    }
  }
  r.pass = true;
  for (const Phase& p : phases) {
    const double limit = v_max - (1.0 - p.ratio) * (1.0 - p.ratio) * v_max;  // eq. 4.11
    if (!r.measured.empty()) r.measured += "; ";
    r.measured += "sight " + fmt(p.ratio, 2) + " from " + fmt(p.t0, 0) + " s: ";
    if (p.n == 0) {
      r.measured += "too short to settle";
      r.pass = false;
      continue;
    }
    r.measured += "max " + fmt(p.vmax, 2) + " m/s (limit " + fmt(limit, 3) + ")";
    if (p.vmax > limit * (1.0 + tol) || p.vmax < limit * (1.0 - tol)) r.pass = false;
  }
  out.push_back(r);
}

void check_goal_reached(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  ExpectationResult r = result(e, own + " reaches its goal within " + fmtg(e.number("within_s")) + " s");
  const std::optional<Vec2> goal = goal_of(c, own);
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  const std::optional<double> t = goal_time(c, own);
  if (!t) {
    r.pass = false;
    r.measured = "not reached";
    if (goal) r.measured += "; " + fmt((*goal - s.back().p).norm(), 0) + " m short at the end (" +
                            fmt(s.back().t_s, 0) + " s)";
    return out.push_back(r);
  }
  const size_t k = std::min(first_at_or_after(s, *t), s.size() - 1);
  r.pass = *t <= e.number("within_s") + 1e-9;
  r.measured = at_s(*t);
  if (goal) r.measured += ", " + fmt((*goal - s[k].p).norm(), 1) + " m from it at " + fmt(s[k].speed, 2) + " m/s";
  out.push_back(r);
}

void check_route_found(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  ExpectationResult r = result(e, own + " gets a valid route to its goal");
  const std::optional<Vec2> goal = goal_of(c, own);
  for (const route_t& rt : c.log.routes) {
    if (rt.ship != own || !rt.valid) continue;
    double length = 0.0;
    for (int32_t i = 1; i < rt.num_path; ++i)
      length += std::hypot(rt.path_x_m[i] - rt.path_x_m[i - 1], rt.path_y_m[i] - rt.path_y_m[i - 1]);
    const double off = goal ? (Vec2(rt.goal_x_m, rt.goal_y_m) - *goal).norm() : 0.0;
    r.pass = off < 1.0;
    r.measured = "valid " + at_s(utime_to_s(rt.utime)) + ": " + std::to_string(rt.num_polygons) + " polygons, path " +
                 fmt(length / 1000.0, 2) + " km";
    if (!r.pass) r.measured += ", but to a point " + fmt(off, 0) + " m from the goal";
    return out.push_back(r);
  }
  std::string why;
  for (const route_t& rt : c.log.routes)
    if (rt.ship == own && !rt.reason.empty()) why = rt.reason;
  out.push_back(no_data(r, "no valid route" + (why.empty() ? std::string() : " (" + why + ")")));
}

void check_keeps_starboard(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const std::vector<Vec2>& line = e.points.at("centreline");
  ExpectationResult r = result(e, own + " keeps >= " + fmtg(e.number("min_offset_beams")) +
                                      " beams to starboard of the channel's centre line");
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  std::vector<double> cum = {0.0};
  for (size_t i = 1; i < line.size(); ++i) cum.push_back(cum.back() + (line[i] - line[i - 1]).norm());
  const double total = cum.back();
  const double margin = e.number("end_margin_lengths") * s.front().length;
  const double need = e.number("min_offset_beams") * s.front().beam;
  double least = kInf, t_least = 0.0, s_lo = kInf, s_hi = -kInf;
  for (const Sample& x : s) {
    // Nearest point of the centre line: arc length and signed offset.
    double best = kInf, arc = 0.0, offset = 0.0;
    for (size_t i = 1; i < line.size(); ++i) {
      const Vec2 a = line[i - 1], b = line[i];
      const Vec2 q = closest_point_on_segment(x.p, a, b);
      const double d = (x.p - q).norm();
      if (d < best) {
        best = d;
        arc = cum[i - 1] + (q - a).norm();
        offset = -cross((b - a).normalized(), x.p - q);  // > 0 starboard
      }
    }
    if (arc < margin || arc > total - margin) continue;
    s_lo = std::min(s_lo, arc);
    s_hi = std::max(s_hi, arc);
    if (offset < least) {
      least = offset;
      t_least = x.t_s;
    }
  }
  if (std::isinf(least)) return out.push_back(no_data(r, "never in the checked part of the channel"));
  r.pass = least >= need;
  r.measured = "least " + fmt(least, 1) + " m to " + (least >= 0 ? "starboard" : "PORT") + " (" +
               fmt(least / s.front().beam, 1) + " beams) " + at_s(t_least) + ", over " + fmt(s_hi - s_lo, 0) +
               " m of " + fmt(total, 0) + " m";
  out.push_back(r);
}

}  // namespace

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

bool Expectation::has(const std::string& field) const {
  return numbers.count(field) || texts.count(field) || points.count(field) || lists.count(field);
}

double Expectation::number(const std::string& field) const {
  const auto it = numbers.find(field);
  if (it != numbers.end()) return it->second;
  const ExpectationKind* k = find_kind(kind);
  const ExpectationField* f = k ? find_field(*k, field) : nullptr;
  if (!f || f->type != FieldType::number)
    throw ExpectationError(where + ": kind '" + kind + "' has no number field '" + field + "'");
  return f->default_value;
}

std::string Expectation::text(const std::string& field) const {
  const auto it = texts.find(field);
  return it == texts.end() ? std::string() : it->second;
}

std::vector<Expectation> load_expectations(const std::string& scenario_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(scenario_path);
  } catch (const YAML::BadFile&) {
    throw ExpectationError(scenario_path + ": cannot read the file");
  } catch (const YAML::Exception& ex) {
    throw ExpectationError(mark_prefix(scenario_path, ex.mark) + ex.msg);
  }
  if (!root.IsMap()) throw ExpectationError(scenario_path + ": expected a scenario mapping");
  return parse_list(root["expectations"], scenario_path);
}

std::vector<Expectation> parse_expectations(const std::string& yaml_text, const std::string& name_for_errors) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& ex) {
    throw ExpectationError(mark_prefix(name_for_errors, ex.mark) + ex.msg);
  }
  return parse_list(root, name_for_errors);
}

void validate_expectations(const std::vector<Expectation>& expectations, const Scenario& scenario) {
  const std::string def = default_ship_of(scenario);
  for (const Expectation& e : expectations) {
    const std::string own = e.ship.empty() ? def : e.ship;
    const bool needs_own = !(e.kind == "no_collision" || e.kind == "plot_at");
    if (needs_own && own.empty())
      throw ExpectationError(e.where + ": no ship given and the scenario has no autonomous ship");
    if (!e.ship.empty() && !scenario_ship(scenario, e.ship))
      throw ExpectationError(e.where + ".ship: the scenario has no ship '" + e.ship + "'");
    const std::string other = e.text("other");
    if (!other.empty()) {
      if (!scenario_ship(scenario, other))
        throw ExpectationError(e.where + ".other: the scenario has no ship '" + other + "'");
      if (other == own) throw ExpectationError(e.where + ".other: '" + other + "' is the ship itself");
    }
    const std::string tsa = e.text("tsa");
    if (!tsa.empty() && !scenario_tsa(scenario, tsa)) {
      std::string names;
      for (const Tsa& t : scenario.tsas) names += (names.empty() ? "" : ", ") + t.name;
      throw ExpectationError(e.where + ".tsa: the scenario has no TSA '" + tsa + "' (TSAs: " +
                             (names.empty() ? std::string("none") : names) + ")");
    }
  }
}

std::vector<ExpectationResult> check_expectations(const RunLog& log, const std::vector<Expectation>& expectations) {
  if (!log.scenario) throw ExpectationError(log.file + ": the log holds no SCENARIO message: cannot check");
  validate_expectations(expectations, *log.scenario);
  const Context c{log, *log.scenario, default_ship_of(*log.scenario)};
  std::vector<ExpectationResult> out;
  for (const Expectation& e : expectations) {
    const std::string& k = e.kind;
    if (k == "no_collision") check_no_collision(e, c, out);
    else if (k == "min_hull_distance") check_min_hull_distance(e, c, out);
    else if (k == "passes") check_passes(e, c, out);
    else if (k == "first_turn") check_first_turn(e, c, out);
    else if (k == "passes_astern") check_passes_astern(e, c, out);
    else if (k == "stand_on") check_stand_on(e, c, out);
    else if (k == "no_port_turn") check_no_port_turn(e, c, out);
    else if (k == "early_action") check_early_action(e, c, out);
    else if (k == "no_turn_towards") check_no_turn_towards(e, c, out);
    else if (k == "max_speed_within") check_max_speed_within(e, c, out);
    else if (k == "returns_to_goal") check_returns_to_goal(e, c, out);
    else if (k == "no_astern") check_no_astern(e, c, out);
    else if (k == "speed_kept") check_speed_kept(e, c, out);
    else if (k == "no_snaking") check_no_snaking(e, c, out);
    else if (k == "tsa_lane") check_tsa_lane(e, c, out);
    else if (k == "tsa_zone") check_tsa_hull_clear(e, c, out, true);
    else if (k == "tsa_crossing") check_tsa_crossing(e, c, out);
    else if (k == "tsa_avoided") check_tsa_hull_clear(e, c, out, false);
    else if (k == "rule6_speed") check_rule6_speed(e, c, out);
    else if (k == "goal_reached") check_goal_reached(e, c, out);
    else if (k == "route_found") check_route_found(e, c, out);
    else if (k == "keeps_starboard") check_keeps_starboard(e, c, out);
    // expected_path, plot_at: annotations
  }
  return out;
}

std::vector<ExpectedPath> expected_paths(const std::vector<Expectation>& expectations) {
  std::vector<ExpectedPath> out;
  for (const Expectation& e : expectations) {
    if (e.kind != "expected_path") continue;
    ExpectedPath p;
    p.ship = e.ship;
    p.points_m = e.points.at("points");
    p.label = "expected path";
    out.push_back(p);
  }
  return out;
}

std::vector<double> plan_plot_times(const std::vector<Expectation>& expectations, const RunLog& log) {
  std::vector<double> times;
  for (const Expectation& e : expectations)
    if (e.kind == "plot_at") times.insert(times.end(), e.lists.at("times_s").begin(), e.lists.at("times_s").end());
  if (times.empty() && log.scenario) {
    const std::string own = default_ship_of(*log.scenario);
    for (const Ship& s : log.scenario->ships) {
      if (s.name == own || own.empty()) continue;
      const auto ps = pair_series(log, own, s.name);
      if (ps.empty()) continue;
      const double t = ps[cpa_index(ps)].a.t_s;
      times.push_back(std::max(0.0, t - 20.0));
      times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times)
    if (out.empty() || t - out.back() >= 1.0) out.push_back(t);
  return out;
}

bool CaseResult::pass() const {
  if (!error.empty()) return false;
  return std::all_of(results.begin(), results.end(), [](const ExpectationResult& r) { return r.pass; });
}

std::string format_results_table(const std::vector<CaseResult>& cases, bool with_reasons) {
  struct Row {
    std::string c, e, m, p, reason;
  };
  std::vector<Row> rows;
  size_t passed = 0, total = 0, failed_cases = 0;
  for (const CaseResult& cr : cases) {
    if (!cr.pass()) ++failed_cases;
    if (!cr.error.empty()) rows.push_back({cr.name, "(run)", cr.error, "FAIL", ""});
    for (const ExpectationResult& r : cr.results) {
      ++total;
      passed += r.pass ? 1 : 0;
      rows.push_back({cr.name, r.description, r.measured, r.pass ? "pass" : "FAIL", r.reason});
    }
  }
  // Column widths count characters, not bytes ("°" is two bytes in UTF-8).
  auto width = [](const std::string& s) {
    size_t n = 0;
    for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
    return n;
  };
  size_t wc = 4, we = 11, wm = 8;
  for (const Row& r : rows) {
    wc = std::max(wc, width(r.c));
    we = std::max(we, width(r.e));
    wm = std::max(wm, width(r.m));
  }
  auto pad = [&](const std::string& s, size_t w) { return s + std::string(w > width(s) ? w - width(s) : 0, ' '); };
  std::ostringstream o;
  o << pad("case", wc) << "  " << pad("expectation", we) << "  " << pad("measured", wm) << "  result\n";
  o << std::string(wc, '-') << "  " << std::string(we, '-') << "  " << std::string(wm, '-') << "  ------\n";
  std::string last_case;
  for (const Row& r : rows) {
    o << pad(r.c == last_case ? std::string() : r.c, wc) << "  " << pad(r.e, we) << "  " << pad(r.m, wm) << "  "
      << r.p << "\n";
    if (with_reasons && !r.reason.empty()) o << pad("", wc) << "    why: " << r.reason << "\n";
    last_case = r.c;
  }
  o << passed << " of " << total << " expectations passed; " << failed_cases << " of " << cases.size()
    << " cases failed\n";
  return o.str();
}

}  // namespace helmsman
