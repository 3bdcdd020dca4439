// The evaluation's expectations (thesis ch. 5.1, SPEC section 5): what a
// scenario's `expectations:` list demands of a run, read from the scenario
// file and checked against the recorded run (RunLog) alone.
//
// Each entry is a mapping with a `kind`, the kind's fields (the table in
// expectation_kinds(), printed by `helmsman_evaluate --kinds`) and a one-line
// `reason:` a master mariner would accept, e.g.
//
//   expectations:
//     - {kind: passes, ship: own, other: other, side: port,
//        reason: "rule 14: each alters to starboard, passing port to port"}
//     - {kind: min_hull_distance, other: other, min_lengths: 2,
//        reason: "open water: at least two ship lengths between hulls"}
//
// Every check prints what it measured ("72.4 m = 2.41 L at 41.0 s"), pass or
// not. Thresholds are in ship lengths, beams, seconds and degrees, so the same
// entry holds for ships of other sizes. Two kinds only annotate the plot:
// `expected_path` (the path the COLREG expert sketched, thesis ch. 5) and
// `plot_at` (sim times at which to draw the local planner's plan).
//
// Conventions: "own" is the entry's `ship` (default: the first autonomous ship
// of the scenario). Headings are mathematically positive, so a turn to port
// raises the heading. The side of own on which another ship lies is the sign
// of cross(heading vector of own, other - own): > 0 port. t_cpa is the time to
// the closest point of approach of both ships on straight tracks at their
// present velocities over ground (SPEC section 3, t_cpa of the situation test).
#pragma once

#include "tools/lib/run_log.h"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman {

// A bad `expectations:` entry (unknown kind or field, wrong type, missing
// field, a ship or TSA the scenario does not have). what() names the file, the
// line and column when known, and the field:
//   scenarios/evaluation/x.yaml:41:5: expectations[3].min_lenghts: unknown field of kind 'min_hull_distance' ...
struct ExpectationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class FieldType { number, text, points, numbers };

// One field of a kind. Numbers without `required` take `default_value`.
struct ExpectationField {
  const char* name;
  FieldType type;
  bool required;
  double default_value;
  const char* unit;
  const char* doc;
};

struct ExpectationKind {
  const char* name;
  bool annotation;  // true: draws on the plot, checks nothing (no reason needed)
  const char* doc;
  std::vector<ExpectationField> fields;  // besides kind, ship and reason
};

// Every kind, in the order of the documentation.
const std::vector<ExpectationKind>& expectation_kinds();
// The table above as text, for `helmsman_evaluate --kinds`.
std::string describe_expectation_kinds();

// One parsed entry; only the kind's fields are set (validated on parsing).
struct Expectation {
  std::string kind;
  std::string reason;
  std::string ship;  // empty: the first autonomous ship
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  std::map<std::string, std::vector<Vec2>> points;
  std::map<std::string, std::vector<double>> lists;
  // "file:line:col: expectations[i]" for messages.
  std::string where;

  bool has(const std::string& field) const;
  // The number, or the field's default when unset. Throws ExpectationError
  // for a field the kind does not have.
  double number(const std::string& field) const;
  std::string text(const std::string& field) const;  // "" when unset
};

// Reads the `expectations:` list of a scenario file (with line numbers in the
// messages). No list: empty. Throws ExpectationError (also for an unreadable
// file or malformed YAML).
std::vector<Expectation> load_expectations(const std::string& scenario_path);
// The same from the list's YAML text (e.g. Scenario::expectations_yaml);
// name_for_errors stands for the file in messages.
std::vector<Expectation> parse_expectations(const std::string& yaml_text, const std::string& name_for_errors);

// Checks the references of each entry against the run's scenario: ship, other
// and tsa names exist; a default ship exists. Throws ExpectationError.
void validate_expectations(const std::vector<Expectation>& expectations, const Scenario& scenario);

// One line of the evaluation table.
struct ExpectationResult {
  std::string kind;
  std::string description;  // what was expected, e.g. "own passes other to port"
  std::string measured;     // what the log shows, with the numbers
  bool pass = false;
  std::string reason;       // the entry's reason
};

// Checks every non-annotation entry against the log (which must hold the
// SCENARIO message: classes, TSAs, tasks). An entry without `other` where the
// kind allows it yields one result per other ship. Throws ExpectationError
// for bad references (validate_expectations) and when the log has no scenario.
std::vector<ExpectationResult> check_expectations(const RunLog& log, const std::vector<Expectation>& expectations);

// Annotations for the plot.
struct ExpectedPath {
  std::string ship;  // "" when the entry names none and no default is known
  std::vector<Vec2> points_m;
  std::string label;  // legend text: "expected path"
};
std::vector<ExpectedPath> expected_paths(const std::vector<Expectation>& expectations);
// The times of the `plot_at` entries; without any: for each pair (first
// autonomous ship, other ship) 20 s before the closest approach and at it,
// sorted, duplicates (within 1 s) dropped.
std::vector<double> plan_plot_times(const std::vector<Expectation>& expectations, const RunLog& log);

// One evaluated case for the table.
struct CaseResult {
  std::string name;     // case (scenario name)
  std::string run_dir;  // where its run folder is ("" if none)
  std::string error;    // the run or the check could not be done (counts as a failure)
  std::vector<ExpectationResult> results;
  bool pass() const;
};

// The table: case | expectation | measured | result, one row per result, a
// row per case error, and a last line "N of M expectations passed, K cases
// failed". With reasons: each row is followed by its reason, indented.
std::string format_results_table(const std::vector<CaseResult>& cases, bool with_reasons = false);

}  // namespace helmsman
