// helmsman_evaluate: the thesis's evaluation (ch. 5.1) as one command. Runs
// each scenario end to end with the real processes (lock-step, via
// tools/helmsman-run), checks its `expectations:` from the log
// (tools/lib/expectations.h), redraws the run's plot with the expected path
// and the local planner's plans, and prints one table.
#include "common/cli.h"
#include "autonomy_process/planner_params.h"
#include "common/scenario_loader.h"
#include "common/scenario_options.h"
#include "tools/lib/expectations.h"
#include "tools/lib/launcher.h"
#include "tools/lib/run_log.h"
#include "tools/lib/svg_plot.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;

namespace {

const char* kHelp = R"HELP(helmsman_evaluate: run scenarios and check their expectations (thesis ch. 5.1).

usage: helmsman_evaluate [SCENARIO.yaml | FOLDER | RUN_FOLDER]... [options]

Each SCENARIO.yaml (a FOLDER: its *.yaml files, by name; nothing: the
checkout's scenarios/evaluation/) is run end to end by tools/helmsman-run
(logger, simulator, one autonomy process per autonomous ship; lock-step, as
fast as the processes allow). Its `expectations:` are checked from the log,
the run folder gets plot.svg (zoomed to the tracks, with the expected path and
the local plans at the plot_at times, or around each closest approach) and
evaluation.txt, and one table is printed:

  case  expectation  measured  result

A RUN_FOLDER (one holding run.lcmlog and scenario.yaml) is checked again
without running.

options:
  --build-dir DIR    binaries from DIR/bin (default: the build this binary is in)
  --runs-dir DIR     where run folders go (default: runs/ in the checkout)
  --run-script FILE  the launcher (default: tools/helmsman-run of the checkout)
  --combiner NAME    run every vessel class with this local-planner combiner
                     (potential_field or search_tree) instead of the scenario's;
                     the run uses a copy of the scenario in the runs folder
  --reasons          print each expectation's reason under its row
  --markdown         print the table as Markdown (for the README)
  --kinds            list the expectation kinds and their fields, then exit
  -h, --help         this text

exit codes: 0 every expectation passed, 1 something failed (or a run failed),
2 a bad scenario, expectation or option (one line naming file, line and field).

Example: tools/helmsman-evaluate scenarios/evaluation/
)HELP";

struct Case {
  fs::path scenario;       // the scenario file (for a run folder: its scenario.yaml)
  fs::path existing_run;   // set: check this run folder, do not run
};

// A copy of the scenario with `combiner: name` in every vessel class, written
// next to the runs; returns its path.
fs::path with_combiner(const fs::path& scenario, const std::string& name, const fs::path& dir) {
  YAML::Node root = YAML::LoadFile(scenario.string());
  for (auto kv : root["vessel_classes"]) kv.second["combiner"] = name;
  fs::create_directories(dir);
  const fs::path out = dir / (".evaluate-" + scenario.stem().string() + "-" + name + ".yaml");
  YAML::Emitter e;
  e << root;
  std::ofstream(out) << "# " << scenario.string() << " with combiner " << name << " (helmsman_evaluate --combiner)\n"
                     << e.c_str() << "\n";
  return out;
}

std::string markdown_table(const std::vector<helmsman::CaseResult>& cases) {
  std::string o = "| case | expectation | measured | result |\n|---|---|---|---|\n";
  size_t passed = 0, total = 0;
  for (const auto& c : cases) {
    if (!c.error.empty()) o += "| " + c.name + " | (run) | " + c.error + " | **FAIL** |\n";
    for (const auto& r : c.results) {
      ++total;
      passed += r.pass ? 1 : 0;
      o += "| " + c.name + " | " + r.description + " | " + r.measured + " | " + (r.pass ? "pass" : "**FAIL**") +
           " |\n";
    }
  }
  o += "\n" + std::to_string(passed) + " of " + std::to_string(total) + " expectations passed.\n";
  return o;
}

// The command line, read.
struct EvaluateRun {
  std::vector<Case> cases;
  fs::path build_dir, runs_dir, run_script;
  bool reasons = false, markdown = false;
  std::string combiner;
};

// The cases of one positional input: a run folder, a folder of scenarios or
// a scenario file. Throws UsageError.
void add_cases(const std::string& in, std::vector<Case>& cases) {
  using helmsman::UsageError;
  const fs::path p(in);
  if (fs::is_directory(p) && fs::exists(p / "run.lcmlog")) {
    if (!fs::exists(p / "scenario.yaml")) throw UsageError(in + ": a run folder without scenario.yaml");
    cases.push_back({p / "scenario.yaml", p});
  } else if (fs::is_directory(p)) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(p))
      if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw UsageError(in + ": no *.yaml scenario in the folder");
    for (const fs::path& f : files) cases.push_back({f, {}});
  } else if (fs::is_regular_file(p)) {
    cases.push_back({p, {}});
  } else {
    throw UsageError(in + ": no such scenario file or folder");
  }
}

// Throws UsageError; nullopt when --help or --kinds printed all there is.
std::optional<EvaluateRun> parse_options(int argc, char** argv) {
  using namespace helmsman;
  EvaluateRun r;
  CliArgs args(argc, argv, {"--build-dir", "--runs-dir", "--run-script", "--combiner"},
               {"--help", "--reasons", "--markdown", "--kinds"});
  const auto& pos = args.positional();
  if (args.flag("--help") || std::find(pos.begin(), pos.end(), "-h") != pos.end()) {
    std::cout << kHelp;
    return std::nullopt;
  }
  if (args.flag("--kinds")) {
    std::cout << describe_expectation_kinds();
    return std::nullopt;
  }
  r.reasons = args.flag("--reasons");
  r.combiner = args.get("--combiner", "");
  if (!r.combiner.empty() && r.combiner != "potential_field" && r.combiner != "search_tree")
    throw UsageError("--combiner: expected potential_field or search_tree, got '" + r.combiner + "'");
  r.markdown = args.flag("--markdown");
  const fs::path root = find_root();
  r.build_dir = args.has("--build-dir") ? fs::path(args.get("--build-dir", "")) : self_dir().parent_path();
  r.runs_dir = args.has("--runs-dir") ? fs::path(args.get("--runs-dir", "")) : root / "runs";
  r.run_script = args.has("--run-script") ? fs::path(args.get("--run-script", "")) : root / "tools" / "helmsman-run";
  std::vector<std::string> inputs = args.positional();
  if (inputs.empty()) inputs.push_back((root / "scenarios" / "evaluation").string());
  for (const std::string& in : inputs) add_cases(in, r.cases);
  if (!fs::exists(r.run_script)) throw UsageError(r.run_script.string() + ": launcher not found (--run-script)");
  return r;
}

struct Prepared {
  Case c;
  helmsman::Scenario scenario;
  std::vector<helmsman::Expectation> expectations;
};

// Every scenario and its expectations, checked before anything runs.
// Throws ScenarioError, ExpectationError.
std::vector<Prepared> prepare(const std::vector<Case>& cases) {
  using namespace helmsman;
  std::vector<Prepared> prepared;
  for (const Case& c : cases) {
    Prepared p{c, load_scenario(c.scenario.string(), with_planner_params(scenario_load_options())), load_expectations(c.scenario.string())};
    validate_expectations(p.expectations, p.scenario);
    if (p.expectations.empty()) throw ExpectationError(c.scenario.string() + ": no expectations: nothing to evaluate");
    prepared.push_back(std::move(p));
  }
  return prepared;
}

// Checks a run's log and writes its plot.svg and evaluation.txt.
void check_run(const Prepared& p, const std::string& run_dir, helmsman::CaseResult& cr) {
  using namespace helmsman;
  const RunLog log = read_run_log((fs::path(run_dir) / "run.lcmlog").string());
  for (const std::string& w : read_warnings(log)) std::cerr << "helmsman_evaluate: warning: " << w << "\n";
  cr.results = check_expectations(log, p.expectations);
  PlotOptions plot;
  plot.fit_to_tracks = true;
  plot.plan_times_s = plan_plot_times(p.expectations, log);
  std::string own;
  for (const Ship& s : p.scenario.ships)
    if (s.control == ControlMode::autonomous && own.empty()) own = s.name;
  for (const ExpectedPath& e : expected_paths(p.expectations))
    plot.overlays.push_back({e.ship.empty() ? own : e.ship, e.points_m, e.label});
  std::ofstream(fs::path(run_dir) / "plot.svg") << render_svg(log, plot);
  std::ofstream(fs::path(run_dir) / "evaluation.txt") << format_results_table({cr}, true);
}

// Runs one case (unless it is a finished run folder) and checks it.
helmsman::CaseResult evaluate_case(const EvaluateRun& r, const Prepared& p) {
  using namespace helmsman;
  CaseResult cr;
  cr.name = p.scenario.name + (r.combiner.empty() ? std::string() : " [" + r.combiner + "]");
  const auto t0 = std::chrono::steady_clock::now();  // progress only; results do not depend on it
  std::cerr << "helmsman_evaluate: " << cr.name << " ... " << std::flush;
  std::string run_dir = p.c.existing_run.string();
  if (p.c.existing_run.empty()) {
    fs::path scenario = p.c.scenario;
    if (!r.combiner.empty()) scenario = with_combiner(scenario, r.combiner, r.runs_dir);
    const std::string cmd = shell_quote(r.run_script.string()) + " --no-build --quiet --build-dir " +
                            shell_quote(r.build_dir.string()) + " --runs-dir " + shell_quote(r.runs_dir.string()) +
                            " " + shell_quote(scenario.string());
    const int rc = launch(cmd, run_dir);
    if (rc != 0) cr.error = "helmsman-run exited with " + std::to_string(rc);
  }
  cr.run_dir = run_dir;
  if (run_dir.empty() || !fs::exists(fs::path(run_dir) / "run.lcmlog")) {
    if (cr.error.empty()) cr.error = "no run folder";
  } else {
    try {
      check_run(p, run_dir, cr);
    } catch (const std::exception& e) {
      cr.error += (cr.error.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << (cr.pass() ? "pass" : "FAIL") << " (" << static_cast<int>(wall_s + 0.5) << " s wall) " << run_dir
            << "\n";
  return cr;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  std::optional<EvaluateRun> r;
  try {
    r = parse_options(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "helmsman_evaluate: " << e.what() << "\n";
    return 2;
  }
  if (!r) return 0;
  std::vector<Prepared> prepared;
  try {
    prepared = prepare(r->cases);
  } catch (const std::exception& e) {  // ScenarioError, ExpectationError
    std::cerr << "helmsman_evaluate: " << e.what() << "\n";
    return 2;
  }
  std::vector<CaseResult> results;
  for (const Prepared& p : prepared) results.push_back(evaluate_case(*r, p));
  std::cout << (r->markdown ? markdown_table(results) : format_results_table(results, r->reasons));
  const bool all = std::all_of(results.begin(), results.end(), [](const CaseResult& c) { return c.pass(); });
  return all ? 0 : 1;
}
