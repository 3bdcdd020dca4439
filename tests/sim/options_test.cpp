// sim_process command line: accepted forms and one clear error per mistake.
#include "sim_process/sim_options.h"

#include <catch2/catch.hpp>

using namespace helmsman;

namespace {
SimCliParse parse(std::vector<std::string> args, const char* env = nullptr) { return parse_sim_options(args, env); }
}  // namespace

TEST_CASE("sim_process options: accepted forms", "[sim][options]") {
  SECTION("required only; LCM URL from the environment") {
    const SimCliParse r = parse({"--scenario", "a.yaml", "--run-id", "r1"}, "udpm://239.255.76.67:25001?ttl=0");
    REQUIRE(r.error.empty());
    CHECK(r.options.scenario_path == "a.yaml");
    CHECK(r.options.run_id == "r1");
    CHECK(r.options.lcm_url == "udpm://239.255.76.67:25001?ttl=0");
    CHECK_FALSE(r.options.no_autonomy);
    CHECK_FALSE(r.options.clock);
  }
  SECTION("everything, --opt=value form, --lcm-url beats the environment") {
    const SimCliParse r = parse({"--scenario=a.yaml", "--run-id=r1", "--lcm-url=udpm://x", "--no-autonomy",
                                 "--clock", "realtime", "--speed-factor", "2.5", "--duration-s=60",
                                 "--exit-with-parent", "--autonomy-lost-s", "3", "--on-autonomy-lost=continue"},
                                "udpm://env");
    REQUIRE(r.error.empty());
    CHECK(r.options.lcm_url == "udpm://x");
    CHECK(r.options.no_autonomy);
    CHECK(r.options.exit_with_parent);
    CHECK(r.options.clock == ClockMode::realtime);
    CHECK(r.options.speed_factor == 2.5);
    CHECK(r.options.duration_s == 60.0);
    Scenario sc;
    apply_overrides(r.options, sc);
    CHECK(sc.run.clock == ClockMode::realtime);
    CHECK(sc.run.speed_factor == 2.5);
    CHECK(sc.run.duration_s == 60.0);
    CHECK(sc.run.autonomy_lost_s == 3.0);
    CHECK(sc.run.on_autonomy_lost == AutonomyLostPolicy::continue_run);
  }
  SECTION("--help") {
    CHECK(parse({"--help"}).help);
    CHECK(parse({"-h"}).help);
    CHECK(parse({"--bogus", "--help"}).help);  // help wins over a mistake elsewhere
    CHECK(parse({"--scenario", "a.yaml", "--help"}).error.empty());
    const std::string h = sim_help_text();
    for (const char* ch : {"WORLD_STATE", "SCENARIO", "COMMAND_", "SIM_CONTROL", "CONTROL_HANDOVER", "HEARTBEAT",
                           "EVENTS", "TASK_", "SIM_STATUS", "CONTROL_ACCEPTED", "Example"})
      CHECK(h.find(ch) != std::string::npos);
  }
}

TEST_CASE("sim_process options: errors name the option and the problem", "[sim][options]") {
  auto error_of = [](std::vector<std::string> args) { return parse(std::move(args)).error; };
  const std::vector<std::string> base{"--scenario", "a.yaml", "--run-id", "r1"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  CHECK(error_of({"--run-id", "r1"}) == "--scenario: required option missing (see --help)");
  CHECK(error_of({"--scenario", "a.yaml"}) == "--run-id: required option missing (see --help)");
  CHECK(error_of(with({"--clock", "fast"})) == "--clock: expected 'lockstep' or 'realtime', got 'fast'");
  CHECK(error_of(with({"--speed-factor", "0"})) == "--speed-factor: expected a positive number, got '0'");
  CHECK(error_of(with({"--speed-factor", "2x"})) == "--speed-factor: expected a positive number, got '2x'");
  CHECK(error_of(with({"--duration-s", "nan"})).rfind("--duration-s:", 0) == 0);
  CHECK(error_of(with({"--duration-s"})) == "--duration-s: missing value");
  CHECK(error_of(with({"--on-autonomy-lost", "ignore"})) ==
        "--on-autonomy-lost: expected 'end' or 'continue', got 'ignore'");
  CHECK(error_of(with({"--autonomy-lost-s", "-1"})) ==
        "--autonomy-lost-s: expected a positive number of seconds, got '-1'");
  CHECK(error_of(with({"--bogus"})) == "--bogus: unknown option (see --help)");
  CHECK(error_of(with({"extra"})).find("'extra'") != std::string::npos);
  CHECK(error_of(with({"--run-id", "r2"})) == "--run-id: given more than once");
  CHECK(error_of(with({"--no-autonomy=yes"})) == "--no-autonomy: takes no value, got 'yes'");
  CHECK(error_of({"--scenario=", "--run-id", "r1"}) == "--scenario: expected a file name, got ''");
}
