#include "tools/lib/expectations.h"

#include "tools/lib/expectation_detail.h"
#include "tools/lib/run_summary.h"

#include "common/geometry.h"
#include "common/geometry_tolerances.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace helmsman {

namespace expectation_detail {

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
std::string deg(double rad, int decimals) { return fmt(rad / kDeg, decimals) + "°"; }
std::string at_s(double t) { return "at " + fmt(t, 1) + " s"; }

namespace {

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
        if (key == "while" && s != "forward_of_beam")
          fail_at(file, v.Mark(), fpath, "expected forward_of_beam, got '" + s + "'");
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

}  // namespace

// ---------------------------------------------------------------------------
// The run as time series.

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
  if (vv < tol::kVelocitySq_m2ps2) return kInf;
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
    if (s[i].t_s + tol::kSimTime_s >= t) return i;
  return s.size();
}

size_t first_pair_at_or_after(const std::vector<PairSample>& ps, double t) {
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps[i].a.t_s + tol::kSimTime_s >= t) return i;
  return ps.size();
}

// ---------------------------------------------------------------------------
// Checking.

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

}  // namespace expectation_detail

using namespace expectation_detail;


// ---------------------------------------------------------------------------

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
