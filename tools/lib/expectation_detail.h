// Internals of the expectation checks (tools/lib/expectations.h), shared by
// expectations.cpp (parsing, the run as time series, the public functions),
// expectation_kinds.cpp (the kinds and their fields) and the two files of
// checks: expectation_checks_encounter.cpp and expectation_checks_voyage.cpp.
#pragma once

#include "tools/lib/expectations.h"

#include "common/geometry.h"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace helmsman::expectation_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = kPi / 180.0;

// ---------------------------------------------------------------------------
// The kinds (expectation_kinds.cpp).

struct FieldRange {
  double min_value;
  double max_value;
};

const FieldRange kAny{-kInf, kInf};
const FieldRange kNonNegative{0.0, kInf};
const FieldRange kFraction{0.0, 1.0};
const FieldRange kDegrees{0.0, 180.0};

struct KindTable {
  std::vector<ExpectationKind> kinds;
  std::map<std::string, std::map<std::string, FieldRange>> ranges;

  void add(ExpectationKind k, std::vector<FieldRange> r) {
    ranges[k.name];  // kinds without fields too
    for (size_t i = 0; i < k.fields.size(); ++i) ranges[k.name][k.fields[i].name] = i < r.size() ? r[i] : kAny;
    kinds.push_back(std::move(k));
  }
};

const KindTable& table();
const ExpectationKind* find_kind(const std::string& name);
const ExpectationField* find_field(const ExpectationKind& k, const std::string& name);

// ---------------------------------------------------------------------------
// Formatting.

std::string fmt(double v, int decimals);
// Numbers as written in a scenario: shortest form.
std::string fmtg(double v);
std::string deg(double rad, int decimals = 1);
std::string at_s(double t);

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

struct PairSample {
  Sample a, b;
};

OrientedRect hull(const Sample& s);
std::vector<Sample> series(const RunLog& log, const std::string& ship);
// Ticks at which both ships are in the world.
std::vector<PairSample> pair_series(const RunLog& log, const std::string& a, const std::string& b);
// Time to the closest point of approach on straight tracks; +inf without
// relative motion; negative when the ships draw apart.
double tcpa_s(const PairSample& s);
// Index of the closest approach of the hull centres (the first on a tie).
size_t cpa_index(const std::vector<PairSample>& ps);
// The closest approach of the encounter that begins at k0: the run's
// (cpa_index), unless the range first opened to past_m after an earlier
// minimum (or opened at all from one beyond past_m) and never came below
// clear_m again; then that earlier minimum (no_port_turn, returns_to_goal).
size_t encounter_cpa_index(const std::vector<PairSample>& ps, size_t k0, double past_m, double clear_m);
// > 0: `p` lies to port of a ship at `from` heading `heading`.
double side_of(const Vec2& from, double heading, const Vec2& p);
// The first sample (pair sample) at or after t [s], or size() when none.
size_t first_at_or_after(const std::vector<Sample>& s, double t);
size_t first_pair_at_or_after(const std::vector<PairSample>& ps, double t);

// ---------------------------------------------------------------------------
// Checking.

struct Context {
  const RunLog& log;
  const Scenario& sc;
  std::string default_ship;
};

std::string default_ship_of(const Scenario& sc);
const Ship* scenario_ship(const Scenario& sc, const std::string& name);
const Tsa* scenario_tsa(const Scenario& sc, const std::string& name);
std::string own_of(const Expectation& e, const Context& c);
// The others an entry speaks of: its `other`, or every other ship.
std::vector<std::string> others_of(const Expectation& e, const Context& c, const std::string& own);
// Goal of a ship: the last point of its latest task (TASK_<ship>, else the scenario's).
std::optional<Vec2> goal_of(const Context& c, const std::string& ship);
// First goal-reached or task-done event of the ship [s], or nullopt.
std::optional<double> goal_time(const Context& c, const std::string& ship);
ExpectationResult result(const Expectation& e, std::string description);
ExpectationResult no_data(ExpectationResult r, const std::string& what);
// The CPA time of own with each other; +inf entries are skipped. Returns the
// latest one, or nullopt when no pair shares a tick.
std::optional<double> last_cpa_time(const Context& c, const std::string& own, const std::vector<std::string>& others);

// One function per kind (appends its results to out).
void check_no_collision(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_min_hull_distance(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_passes(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_first_turn(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_passes_astern(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_stand_on(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_no_port_turn(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_no_turn_towards(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_max_speed_within(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_early_action(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_returns_to_goal(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_no_astern(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_speed_kept(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_no_snaking(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_tsa_lane(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_tsa_hull_clear(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out, bool zone);
void check_tsa_crossing(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_rule6_speed(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_goal_reached(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_route_found(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);
void check_keeps_starboard(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out);

}  // namespace helmsman::expectation_detail
