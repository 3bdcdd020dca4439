// helmsman_sweep: the COLREG encounter sweep. Generates the encounter set of
// a seed (tools/lib/sweep.h), writes each case as a scenario with its
// `expectations:`, runs the cases with the real processes (lock-step, via
// tools/helmsman-run, N at a time), checks them (tools/lib/expectations.h)
// and prints the pass rates per role, scale, target count and visibility,
// and the failing cases with the command that re-runs each.
#include "common/cli.h"
#include "autonomy_process/planner_params.h"
#include "common/scenario_loader.h"
#include "common/scenario_options.h"
#include "tools/lib/expectations.h"
#include "tools/lib/launcher.h"
#include "tools/lib/run_log.h"
#include "tools/lib/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace {

const char* kHelp = R"HELP(helmsman_sweep: the COLREG encounter sweep.

usage: helmsman_sweep [options]

Generates the encounter set of a seed: one target over relative bearing
(every 15 deg) x relative course (every 30 deg), its speed ratio fixed by the
collision course and kept in the bands 0.5, 1, 1.5; two and three targets
drawn at random, each on a collision course; mixed vessel types; three scales
(thesis 40 m at 10 m/s, coastal 90 m at 6 m/s, deep sea 250 m at 7.5 m/s); in
sight and in restricted visibility. Each case's expectations follow own's
COLREG role at the first risk (rule 13, then 18, then 14/15; rule 19 in
restricted visibility). Writes each case to OUT/cases/<id>.yaml, runs it
(OUT/runs/), checks it, and prints the table and the failing cases.

options:
  --seed S             seed (default 2026); case ids are stable for a seed
  --scales LIST        thesis,coastal,deep_sea (default all)
  --targets LIST       target counts, of 1,2,3 (default all)
  --visibility V       good, restricted or both (default both)
  --multi-cases N      cases per scale, target count (2, 3) and visibility (default 12)
  --sample N           a deterministic sample of about N cases spread over
                       scales, roles, target counts and visibility
  --only IDS           just these cases (comma separated ids)
  --autonomous-targets the targets plan too (default: they hold course and speed)
  --list               print the case ids (with role and scale) and exit
  --generate-only      write the case files, do not run them
  --out DIR            sweep folder (default runs/sweep-<seed> in the checkout)
  --jobs N, -j N       cases run at once (default 2)
  --known-failures F   "CASE_ID reason" lines: listed failures do not fail
                       the exit code (a collision always does)
  --markdown           the table in Markdown (for the README)
  --report DIRS        print the table of finished sweeps (comma separated
                       sweep folders: results.tsv, else progress.tsv), run nothing
  --build-dir DIR      binaries from DIR/bin (default: the build this binary is in)
  --run-script FILE    the launcher (default: tools/helmsman-run of the checkout)
  -h, --help           this text

Writes OUT/results.tsv (one line per case) and OUT/table.txt at the end, and
appends each case to OUT/progress.tsv as it finishes.
exit codes: 0 every case passed (or failed as listed in --known-failures,
without a collision), 1 a case failed, 2 bad option or generated case.
)HELP";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// "-j N" and "-jN" as "--jobs N".
std::vector<std::string> normalize_args(int argc, char** argv) {
  std::vector<std::string> a;
  for (int i = 0; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "-j") a.push_back("--jobs");
    else if (s.size() > 2 && s.compare(0, 2, "-j") == 0 && s[2] != '-') {
      a.push_back("--jobs");
      a.push_back(s.substr(2));
    } else {
      a.push_back(s);
    }
  }
  return a;
}

// --report: the table of finished sweep folders.
int report(const std::vector<std::string>& dirs, bool markdown) {
  std::vector<helmsman::SweepOutcome> all;
  for (const std::string& d : dirs) {
    fs::path file = fs::path(d) / "results.tsv";
    std::string header;
    if (!fs::exists(file)) {
      file = fs::path(d) / "progress.tsv";
      header = "header\n";  // progress.tsv has none
    }
    std::ifstream in(file);
    if (!in) {
      std::cerr << "helmsman_sweep: " << d << ": no results.tsv or progress.tsv (--report)\n";
      return 2;
    }
    std::stringstream text;
    text << header << in.rdbuf();
    try {
      for (auto& o : helmsman::parse_results_tsv(text.str(), file.string())) all.push_back(o);
    } catch (const std::exception& e) {
      std::cerr << "helmsman_sweep: " << e.what() << "\n";
      return 2;
    }
  }
  std::cout << helmsman::format_sweep_table(all, markdown);
  return 0;
}

// The command line, read.
struct SweepRun {
  helmsman::SweepOptions opt;
  fs::path build_dir, out_dir, run_script, known_file;
  bool markdown = false, list = false, generate_only = false;
  long jobs = 2, sample = 0;
  std::set<std::string> only;
  std::vector<std::string> report_dirs;  // --report: print these, run nothing
};

void parse_scales(const std::string& list, helmsman::SweepOptions& opt) {
  using helmsman::SweepScale;
  opt.scales.clear();
  for (const std::string& s : split(list)) {
    if (s == "thesis") opt.scales.push_back(SweepScale::thesis);
    else if (s == "coastal") opt.scales.push_back(SweepScale::coastal);
    else if (s == "deep_sea" || s == "deep") opt.scales.push_back(SweepScale::deep_sea);
    else throw helmsman::UsageError("--scales: expected thesis, coastal or deep_sea, got '" + s + "'");
  }
  if (opt.scales.empty()) throw helmsman::UsageError("--scales: empty list");
}

void parse_target_counts(const std::string& list, helmsman::SweepOptions& opt) {
  opt.target_counts.clear();
  for (const std::string& s : split(list)) {
    if (s != "1" && s != "2" && s != "3")
      throw helmsman::UsageError("--targets: expected 1, 2 or 3, got '" + s + "'");
    opt.target_counts.push_back(std::stoi(s));
  }
  if (opt.target_counts.empty()) throw helmsman::UsageError("--targets: empty list");
}

// Throws UsageError; nullopt for --help (printed).
std::optional<SweepRun> parse_options(int argc, char** argv) {
  using namespace helmsman;
  SweepRun r;
  std::vector<std::string> norm = normalize_args(argc, argv);
  std::vector<char*> av;
  for (std::string& s : norm) av.push_back(s.data());
  CliArgs args(static_cast<int>(av.size()), av.data(),
               {"--seed", "--scales", "--targets", "--visibility", "--multi-cases", "--sample", "--only", "--out",
                "--jobs", "--known-failures", "--build-dir", "--run-script", "--report"},
               {"--help", "--autonomous-targets", "--list", "--generate-only", "--markdown"});
  const auto& pos = args.positional();
  if (args.flag("--help") || std::find(pos.begin(), pos.end(), "-h") != pos.end()) {
    std::cout << kHelp;
    return std::nullopt;
  }
  if (!pos.empty()) throw UsageError(pos[0] + ": unexpected argument (see --help)");
  r.markdown = args.flag("--markdown");
  if (args.has("--report")) {
    r.report_dirs = split(args.get("--report", ""));
    return r;
  }
  SweepOptions& opt = r.opt;
  const long seed = args.integer("--seed", 2026);
  if (seed < 0 || seed > 4000000000L) throw UsageError("--seed: expected 0..4000000000");
  opt.seed = static_cast<uint32_t>(seed);
  if (args.has("--scales")) parse_scales(args.get("--scales", ""), opt);
  if (args.has("--targets")) parse_target_counts(args.get("--targets", ""), opt);
  const std::string vis = args.get("--visibility", "both");
  if (vis != "good" && vis != "restricted" && vis != "both")
    throw UsageError("--visibility: expected good, restricted or both, got '" + vis + "'");
  opt.good_visibility = vis != "restricted";
  opt.restricted_visibility = vis != "good";
  opt.multi_cases = static_cast<int>(args.integer("--multi-cases", opt.multi_cases));
  if (opt.multi_cases < 0 || opt.multi_cases > 1000) throw UsageError("--multi-cases: expected 0..1000");
  r.sample = args.integer("--sample", 0);
  if (r.sample < 0) throw UsageError("--sample: expected a positive number of cases");
  for (const std::string& id : split(args.get("--only", ""))) r.only.insert(id);
  opt.autonomous_targets = args.flag("--autonomous-targets");
  r.list = args.flag("--list");
  r.generate_only = args.flag("--generate-only");
  r.jobs = args.integer("--jobs", 2);
  if (r.jobs < 1 || r.jobs > 64) throw UsageError("--jobs: expected 1..64");
  const fs::path root = find_root();
  r.build_dir = args.has("--build-dir") ? fs::path(args.get("--build-dir", "")) : self_dir().parent_path();
  r.out_dir = args.has("--out") ? fs::path(args.get("--out", "")) : root / "runs" / ("sweep-" + std::to_string(seed));
  r.run_script = args.has("--run-script") ? fs::path(args.get("--run-script", "")) : root / "tools" / "helmsman-run";
  r.known_file = args.get("--known-failures", "");
  if (!r.list && !r.generate_only && !fs::exists(r.run_script))
    throw UsageError(r.run_script.string() + ": launcher not found (--run-script)");
  return r;
}

// Bad input: an error (exit code 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::map<std::string, std::string> read_known_failures(const fs::path& file) {
  if (file.empty()) return {};
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read (--known-failures)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return helmsman::parse_known_failures(text.str(), file.string());
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
}

// The cases of the seed that the options pick (--only, else --sample).
std::vector<helmsman::SweepCase> select_cases(const SweepRun& r) {
  using namespace helmsman;
  SweepSet set;
  try {
    set = generate_sweep(r.opt);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  std::vector<SweepCase> cases = set.cases;
  if (!r.only.empty()) {
    std::vector<SweepCase> kept;
    for (const SweepCase& c : cases)
      if (r.only.count(c.id)) kept.push_back(c);
    for (const std::string& id : r.only)
      if (std::none_of(kept.begin(), kept.end(), [&](const SweepCase& c) { return c.id == id; }))
        throw InputError("--only: no case '" + id + "' for seed " + std::to_string(r.opt.seed) +
                         " (see --list; --scales, --targets and --visibility must include it)");
    cases = kept;
  } else if (r.sample > 0) {
    cases = sample_cases(cases, static_cast<size_t>(r.sample));
  }
  std::cerr << "helmsman_sweep: seed " << r.opt.seed << ": " << set.cases.size() << " cases generated, "
            << set.dropped_total() << " combinations dropped";
  for (const auto& kv : set.dropped) std::cerr << "\n  dropped " << kv.second << ": " << kv.first;
  std::cerr << "\nhelmsman_sweep: " << cases.size() << " to run\n";
  return cases;
}

// Writes and validates every case before anything runs; their expectations.
std::vector<std::vector<helmsman::Expectation>> write_cases(const std::vector<helmsman::SweepCase>& cases,
                                                            const fs::path& case_dir, const fs::path& runs_dir) {
  using namespace helmsman;
  std::vector<std::vector<Expectation>> expectations(cases.size());
  try {
    fs::create_directories(case_dir);
    fs::create_directories(runs_dir);
    for (size_t i = 0; i < cases.size(); ++i) {
      const fs::path file = case_dir / (cases[i].id + ".yaml");
      std::ofstream(file) << sweep_case_yaml(cases[i]);
      const Scenario sc = load_scenario(file.string(), with_planner_params(scenario_load_options()));
      expectations[i] = load_expectations(file.string());
      validate_expectations(expectations[i], sc);
    }
  } catch (const std::exception& e) {
    throw InputError(std::string("generated case invalid: ") + e.what());
  }
  return expectations;
}

// Checks a finished run's log into the outcome (and its evaluation.txt).
void check_run(const helmsman::SweepCase& c, const std::string& run_dir,
               const std::vector<helmsman::Expectation>& expectations, helmsman::SweepOutcome& o) {
  using namespace helmsman;
  const RunLog log = read_run_log((fs::path(run_dir) / "run.lcmlog").string());
  CaseResult cr;
  cr.name = c.id;
  cr.run_dir = run_dir;
  cr.results = check_expectations(log, expectations);
  std::ofstream(fs::path(run_dir) / "evaluation.txt") << format_results_table({cr}, true);
  for (const ExpectationResult& r : cr.results) {
    if (r.kind == "min_hull_distance") {
      const double d = std::strtod(r.measured.c_str(), nullptr);
      if (o.min_hull_m < 0 || d < o.min_hull_m) o.min_hull_m = d;
    }
    if (r.pass) continue;
    if (r.kind == "no_collision") o.collision = true;
    o.failed_kinds.push_back(r.kind);
    o.failures.push_back(r.kind + ": " + r.description + ": " + r.measured);
  }
}

// Runs one case with the launcher and checks it.
helmsman::SweepOutcome run_case(const SweepRun& r, const helmsman::SweepCase& c,
                                const std::vector<helmsman::Expectation>& expectations, const fs::path& case_dir,
                                const fs::path& runs_dir) {
  using namespace helmsman;
  SweepOutcome o;
  o.id = c.id;
  o.scale = to_string(c.scale);
  o.role_label = c.role_label;
  o.targets = static_cast<int>(c.targets.size());
  o.restricted = c.restricted;
  o.passing_distance_m = scale_spec(c.scale).passing_distance_m;
  const auto t0 = std::chrono::steady_clock::now();  // reported only; results do not depend on it
  const std::string cmd = shell_quote(r.run_script.string()) + " --no-build --quiet --build-dir " +
                          shell_quote(r.build_dir.string()) + " --runs-dir " + shell_quote(runs_dir.string()) + " " +
                          shell_quote((case_dir / (c.id + ".yaml")).string()) + " 2>/dev/null";
  std::string run_dir;
  const int rc = launch(cmd, run_dir);
  if (rc != 0) o.error = "helmsman-run exited with " + std::to_string(rc) + " (" + run_dir + ")";
  if (run_dir.empty() || !fs::exists(fs::path(run_dir) / "run.lcmlog")) {
    if (o.error.empty()) o.error = "no run folder";
  } else {
    try {
      check_run(c, run_dir, expectations, o);
    } catch (const std::exception& e) {
      o.error += (o.error.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  o.pass = o.error.empty() && o.failures.empty();
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

// Runs the cases, r.jobs at a time, appending each to progress.tsv as it
// finishes (an interrupted sweep keeps them; --report reads them).
std::vector<helmsman::SweepOutcome> run_cases(const SweepRun& r, const std::vector<helmsman::SweepCase>& cases,
                                              const std::vector<std::vector<helmsman::Expectation>>& expectations,
                                              const fs::path& case_dir, const fs::path& runs_dir) {
  using namespace helmsman;
  std::vector<SweepOutcome> outcomes(cases.size());
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  std::mutex io;
  auto worker = [&] {
    for (size_t i = next++; i < cases.size(); i = next++) {
      SweepOutcome& o = outcomes[i];
      o = run_case(r, cases[i], expectations[i], case_dir, runs_dir);
      std::lock_guard<std::mutex> lock(io);
      // results.tsv's format, without the header.
      {
        const std::string row = results_tsv({o});
        std::ofstream(r.out_dir / "progress.tsv", std::ios::app) << row.substr(row.find('\n') + 1);
      }
      std::cerr << "helmsman_sweep: [" << ++done << "/" << cases.size() << "] " << cases[i].id << " "
                << (o.pass ? "pass" : (o.collision ? "COLLISION" : "FAIL")) << " ("
                << static_cast<int>(o.wall_s + 0.5) << " s wall)\n";
    }
  };
  std::vector<std::thread> pool;
  for (long j = 0; j < std::min<long>(r.jobs, static_cast<long>(cases.size())); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  return outcomes;
}

// Prints and writes the table and the failing cases; the exit code.
int report_outcomes(const SweepRun& r, const std::vector<helmsman::SweepOutcome>& outcomes,
                    const std::map<std::string, std::string>& known) {
  using namespace helmsman;
  const std::string table = format_sweep_table(outcomes, r.markdown);
  std::ostringstream failing;
  const std::string rerun = "tools/helmsman-sweep --seed " + std::to_string(r.opt.seed) +
                            (r.opt.autonomous_targets ? " --autonomous-targets" : "") + " --only ";
  int unexpected = 0, collisions = 0, known_failed = 0;
  for (const SweepOutcome& o : outcomes) {
    if (o.collision) ++collisions;
    if (o.pass) {
      if (known.count(o.id)) failing << "passes now (remove from the known failures): " << o.id << "\n";
      continue;
    }
    const bool listed = known.count(o.id) > 0;
    if (listed && !o.collision) ++known_failed;
    else ++unexpected;
    failing << (o.collision ? "COLLISION " : (listed ? "known     " : "FAIL      ")) << o.id << "  (" << o.role_label
            << ", " << o.scale << ")\n";
    if (listed) failing << "    known: " << known.at(o.id) << "\n";
    if (!o.error.empty()) failing << "    " << o.error << "\n";
    for (const std::string& f : o.failures) failing << "    " << f << "\n";
    failing << "    re-run: " << rerun << o.id << "\n";
  }
  std::ofstream(r.out_dir / "results.tsv") << results_tsv(outcomes);
  std::ofstream(r.out_dir / "table.txt") << format_sweep_table(outcomes, false) << "\n" << failing.str();
  std::cout << table;
  if (!failing.str().empty()) std::cout << "\nfailing cases:\n" << failing.str();
  std::cout << "\n" << r.out_dir.string() << "\n";
  if (!r.known_file.empty()) {
    std::cerr << "helmsman_sweep: " << unexpected << " unexpected failure(s), " << known_failed
              << " known, " << collisions << " collision(s)\n";
    return unexpected == 0 && collisions == 0 ? 0 : 1;
  }
  return std::all_of(outcomes.begin(), outcomes.end(), [](const SweepOutcome& o) { return o.pass; }) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  std::optional<SweepRun> r;
  try {
    r = parse_options(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "helmsman_sweep: " << e.what() << "\n";
    return 2;
  }
  if (!r) return 0;
  if (!r->report_dirs.empty()) return report(r->report_dirs, r->markdown);
  std::map<std::string, std::string> known;
  std::vector<SweepCase> cases;
  const fs::path case_dir = r->out_dir / "cases", runs_dir = r->out_dir / "runs";
  std::vector<std::vector<Expectation>> expectations;
  try {
    known = read_known_failures(r->known_file);
    cases = select_cases(*r);
    if (r->list) {
      for (const SweepCase& c : cases)
        std::cout << c.id << "\t" << to_string(c.scale) << "\t" << c.targets.size() << "\t" << c.role_label
                  << (c.restricted ? "\trestricted" : "\tin sight") << "\n";
      return 0;
    }
    expectations = write_cases(cases, case_dir, runs_dir);
  } catch (const InputError& e) {
    std::cerr << "helmsman_sweep: " << e.what() << "\n";
    return 2;
  }
  if (r->generate_only) {
    std::cout << case_dir.string() << "\n";
    return 0;
  }
  return report_outcomes(*r, run_cases(*r, cases, expectations, case_dir, runs_dir), known);
}
