// The thesis's evaluation (ch. 5.1, SPEC section 5) as tests: each case of
// scenarios/evaluation/ runs over loopback with the real processes (logger,
// simulator, one autonomy process per autonomous ship, lock-step) and every
// expectation in its scenario file must pass (tools/lib/expectations.h), with
// the default combiner of its vessel classes. One TEST_CASE per case, so that
// ctest runs them in parallel; a failure prints the case's table with the
// measured values and the run folder (plots: tools/helmsman-evaluate).
//
// The same runs guard refactorings: each case's trajectories.csv (written to
// its run folder) must have the SHA-256 that tests/checksums/
// evaluation_trajectories.txt gives for it, so a change that is meant to
// change no behaviour moves no ship by a single bit. A deliberate change of
// behaviour updates that file with tools/helmsman-checksums --update, in a
// commit of its own.
#include "process_harness.h"
#include "sha256.h"

#include "tools/lib/csv_export.h"
#include "tools/lib/expectations.h"
#include "tools/lib/run_log.h"

#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace helmsman;
using namespace helmsman::test;

namespace {

// Every case file: the thesis's 16 in order, then the rule-19 cases; the
// test below checks the folder holds no other.
const std::vector<std::string> kCases = {
    "case_5_1_01_global_planner.yaml", "case_5_1_02_approach.yaml",       "case_5_1_03_rule6.yaml",
    "case_5_1_04_rule9.yaml",          "case_5_1_05_rule10_through.yaml", "case_5_1_06_rule10_crossing.yaml",
    "case_5_1_07_rule12.yaml",         "case_5_1_08_rule13.yaml",         "case_5_1_09_rule14.yaml",
    "case_5_1_10_rule15.yaml",         "case_5_1_11_rule17.yaml",         "case_5_1_12_rule18.yaml",
    "case_5_1_13_backtracking.yaml",   "case_5_1_14_case_a.yaml",         "case_5_1_15_case_b.yaml",
    "case_5_1_16_case_c.yaml",
    // Beyond the thesis: rule 19, restricted visibility (sorted before 5_1).
    "case_19_d_i_forward.yaml",        "case_19_d_ii_abaft.yaml",         "case_19_e_steerage.yaml",
};

// The autonomous ships of a scenario (the harness starts one autonomy process
// each). Read with yaml-cpp: loading the scenario would generate its navmesh.
std::vector<std::string> autonomous_ships(const std::string& path) {
  std::vector<std::string> out;
  for (const YAML::Node& s : YAML::LoadFile(path)["ships"]) {
    const YAML::Node control = s["control"];
    if (!control || control.as<std::string>() == "autonomous") out.push_back(s["name"].as<std::string>());
  }
  return out;
}

constexpr const char* kChecksumFile = "tests/checksums/evaluation_trajectories.txt";

// Case name -> SHA-256 of its trajectories.csv, from the checked-in file
// (lines "<sha256>  <case>", as sha256sum prints them; '#' starts a comment).
std::map<std::string, std::string> expected_checksums() {
  std::map<std::string, std::string> out;
  std::ifstream in(source(kChecksumFile));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string sha, name;
    if (fields >> sha >> name) out[name] = sha;
  }
  return out;
}

// Writes the run's trajectories.csv into its folder and the checksum beside
// the other cases' (<build>/test_runs/evaluation_checksums/<case>.sha256, the
// file tools/helmsman-checksums collects); returns the checksum.
std::string record_trajectory_checksum(const RunLog& log, const RunResult& run, const std::string& name) {
  const std::string csv = to_csv(log);
  std::ofstream(run.dir + "/trajectories.csv", std::ios::binary) << csv;
  const std::string sha = sha256_hex(csv);
  const std::filesystem::path dir = std::filesystem::path(bin("")) / ".." / "test_runs" / "evaluation_checksums";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".sha256"), std::ios::binary) << sha << "  " << name << "\n";
  return sha;
}

void evaluate_case(const std::string& file) {
  const std::string path = source("scenarios/evaluation/" + file);
  const std::vector<Expectation> expectations = load_expectations(path);
  REQUIRE_FALSE(expectations.empty());
  RunOptions options;
  options.autonomous_ships = autonomous_ships(path);
  // Wall time for the whole run at Release speed, inside ctest's 600 s (both
  // scaled by wall_limit under the sanitizers): case 5.1.1 (45 km, 3168 s of
  // sim time) took 51-63 s in Release and 437 s under ASan + UBSan beside
  // other load, when the limit was 540 s for both builds.
  options.timeout = std::chrono::seconds(540);
  const std::string name = std::filesystem::path(file).stem().string();
  const RunResult run = run_scenario(path, name, options);
  INFO("run folder: " << run.dir);
  if (run.timed_out)
    FAIL("the run did not end within " << wall_limit(options.timeout).count()
                                       << " s wall (a slow or loaded machine, a sanitizer build): stopped there");
  REQUIRE(run.sim_exit == 0);
  const RunLog log = read_run_log(run.log_file);
  {
    const std::string sha = record_trajectory_checksum(log, run, name);
    const std::map<std::string, std::string> expected = expected_checksums();
    const auto it = expected.find(name);
    INFO("trajectory checksum of " << name << " (" << run.dir << "/trajectories.csv): " << sha << ", "
                                   << kChecksumFile << " has "
                                   << (it == expected.end() ? std::string("no line for it") : it->second)
                                   << ".\n  The ships of this case moved differently. If that is a deliberate "
                                      "change of behaviour, run tools/helmsman-checksums --update and commit "
                                      "the file on its own; a refactoring must change no checksum.");
    CHECK((it != expected.end() && it->second == sha));
  }
  CaseResult c;
  c.name = name;
  c.run_dir = run.dir;
  c.results = check_expectations(log, expectations);
  // Every result (one line each: the console wraps a wide table) with each
  // failing CHECK, so one failure shows the whole case.
  std::string all;
  for (const ExpectationResult& r : c.results)
    all += std::string(r.pass ? "pass" : "FAIL") + "  " + r.description + ": " + r.measured + "\n";
  INFO(all);
  for (const ExpectationResult& r : c.results) {
    INFO(r.description << ": " << r.measured << "\n  why: " << r.reason);
    CHECK(r.pass);
  }
}

}  // namespace

TEST_CASE("evaluation: every case file of scenarios/evaluation/ has a test case", "[integration][evaluation]") {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(source("scenarios/evaluation")))
    if (e.path().extension() == ".yaml") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  std::vector<std::string> cases = kCases;
  std::sort(cases.begin(), cases.end());
  CHECK(files == cases);
  for (const std::string& f : kCases) {
    INFO(f);
    CHECK_NOTHROW(load_expectations(source("scenarios/evaluation/" + f)));
  }
}

TEST_CASE("evaluation 5.1.1: the global planner routes 45 km through two TSAs", "[integration][evaluation]") {
  evaluate_case(kCases[0]);
}
TEST_CASE("evaluation 5.1.2: approach, turn round and stop at the goal", "[integration][evaluation]") {
  evaluate_case(kCases[1]);
}
TEST_CASE("evaluation 5.1.3: rule 6, safe speed in reduced visibility", "[integration][evaluation]") {
  evaluate_case(kCases[2]);
}
TEST_CASE("evaluation 5.1.4: rule 9, narrow channel with traffic both ways", "[integration][evaluation]") {
  evaluate_case(kCases[3]);
}
TEST_CASE("evaluation 5.1.5: rule 10, through the TSA in the correct lane", "[integration][evaluation]") {
  evaluate_case(kCases[4]);
}
TEST_CASE("evaluation 5.1.6: rule 10, crossing the TSA at right angles", "[integration][evaluation]") {
  evaluate_case(kCases[5]);
}
TEST_CASE("evaluation 5.1.7: rule 12, sailing vessels", "[integration][evaluation]") { evaluate_case(kCases[6]); }
TEST_CASE("evaluation 5.1.8: rule 13, overtaking", "[integration][evaluation]") { evaluate_case(kCases[7]); }
TEST_CASE("evaluation 5.1.9: rule 14, head-on", "[integration][evaluation]") { evaluate_case(kCases[8]); }
TEST_CASE("evaluation 5.1.10: rule 15, crossing, give way astern", "[integration][evaluation]") {
  evaluate_case(kCases[9]);
}
TEST_CASE("evaluation 5.1.11: rule 17, stand on, then last-moment action", "[integration][evaluation]") {
  evaluate_case(kCases[10]);
}
TEST_CASE("evaluation 5.1.12: rule 18, keep out of the way of a fishing vessel", "[integration][evaluation]") {
  evaluate_case(kCases[11]);
}
TEST_CASE("evaluation 5.1.13: backtracking past a blocked TSA entry", "[integration][evaluation]") {
  evaluate_case(kCases[12]);
}
TEST_CASE("evaluation 5.1.14: case A, crossing and another vessel type", "[integration][evaluation]") {
  evaluate_case(kCases[13]);
}
TEST_CASE("evaluation 5.1.15: case B, overtaking and head-on", "[integration][evaluation]") {
  evaluate_case(kCases[14]);
}
TEST_CASE("evaluation 5.1.16: case C, a stopped vessel on the track", "[integration][evaluation]") {
  evaluate_case(kCases[15]);
}
TEST_CASE("evaluation 19(d)(i): restricted visibility, no port alteration for a vessel forward of the beam",
          "[integration][evaluation]") {
  evaluate_case(kCases[16]);
}
TEST_CASE("evaluation 19(d)(ii): restricted visibility, no alteration towards a vessel abaft the beam",
          "[integration][evaluation]") {
  evaluate_case(kCases[17]);
}
TEST_CASE("evaluation 19(e): restricted visibility, steerage way when close quarters cannot be avoided",
          "[integration][evaluation]") {
  evaluate_case(kCases[18]);
}
