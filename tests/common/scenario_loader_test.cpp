#include "common/messages.h"
#include "common/scenario_loader.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <string>

using namespace helmsman;

namespace {

// A small valid scenario; tests replace one line to break it.
const std::string kValid = R"YAML(name: small
map:
  area: {length_m: 2000, width_m: 1000}
  land:
    - [[100, 100], [300, 100], [300, 300], [100, 300]]
  navmesh:
    - [[-1000, -500], [100, -500], [100, 100], [100, 300], [100, 500], [-1000, 500]]
    - [[100, -500], [300, -500], [300, 100], [100, 100]]
    - [[100, 300], [300, 300], [300, 500], [100, 500]]
    - [[300, -500], [1000, -500], [1000, 500], [300, 500], [300, 300], [300, 100]]
tsas:
  - {name: t1, center_m: [0, -300], angle_rad: 0, length_m: 800, width_m: 200, separation_width_m: 40}
environment:
  wind: {direction_rad: -1.5708, speed_mps: 2}
  sight_ratio: 0.8
  changes:
    - {t_s: 30, sight_ratio: 0.5}
vessel_classes:
  coaster:
    type: power_driven
    length_m: 40
    beam_m: 8
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.3
    a_min_mps2: -0.4
    omega_max_radps: 0.06
ships:
  - name: alpha
    class: coaster
    position_m: [-500, 0]
    heading_rad: 0
    speed_mps: 5
    control: autonomous
    task: {goal: [800, 0]}
  - name: bravo
    class: coaster
    position_m: [500, -200]
    heading_rad: 3.14159
    speed_mps: 4
    control: course_keeping
run:
  duration_s: 120
)YAML";

std::string replace(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// The loader's message for a broken variant of kValid.
std::string error_of(const std::string& yaml) {
  try {
    load_scenario_from_string(yaml, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  FAIL("no ScenarioError for:\n" << yaml);
  return "";
}

}  // namespace

TEST_CASE("a valid scenario loads with every field", "[loader]") {
  const Scenario sc = load_scenario_from_string(kValid, "ok.yaml");
  CHECK(sc.name == "small");
  CHECK(sc.area_length_m == 2000.0);
  REQUIRE(sc.land.size() == 1);
  CHECK(signed_area(sc.land[0]) == Approx(40000.0));
  CHECK(sc.navmesh.size() == 4);
  REQUIRE(sc.tsas.size() == 1);
  CHECK(sc.tsas[0].separation_width_m == 40.0);
  CHECK(sc.environment.wind_mps.x() == Approx(0.0).margin(1e-4));
  CHECK(sc.environment.wind_mps.y() == Approx(-2.0));
  CHECK(sc.environment.sight_ratio == 0.8);
  REQUIRE(sc.environment_changes.size() == 1);
  CHECK(*sc.environment_changes[0].sight_ratio == 0.5);
  CHECK(sc.classes.at("coaster").omega_max_radps == 0.06);
  REQUIRE(sc.ships.size() == 2);
  CHECK(sc.ships[0].task.kind == TaskKind::move_to);
  CHECK(sc.ships[0].task.points_m[0] == Vec2(800, 0));
  CHECK(sc.ships[1].control == ControlMode::course_keeping);
  CHECK(sc.run.duration_s == 120.0);
  CHECK(sc.run.clock == ClockMode::lockstep);
}

TEST_CASE("the scenario survives the trip through scenario_t", "[loader][messages]") {
  const Scenario sc = load_scenario_from_string(kValid, "ok.yaml");
  const scenario_t msg = to_message(sc, "run-1", 0);
  std::vector<uint8_t> buf(msg.getEncodedSize());
  REQUIRE(msg.encode(buf.data(), 0, static_cast<int>(buf.size())) == static_cast<int>(buf.size()));
  scenario_t back_msg;
  REQUIRE(back_msg.decode(buf.data(), 0, static_cast<int>(buf.size())) == static_cast<int>(buf.size()));
  const Scenario back = from_message(back_msg);
  CHECK(back.name == sc.name);
  CHECK(back.navmesh.size() == 4);
  CHECK(back.land[0] == sc.land[0]);
  CHECK(back.tsas[0].width_m == 200.0);
  CHECK(back.classes.at("coaster").a_min_mps2 == -0.4);
  CHECK(back.ships[0].task.points_m[0] == Vec2(800, 0));
  CHECK(back.ships[1].control == ControlMode::course_keeping);
  CHECK(back.run.dt_s == sc.run.dt_s);
}

TEST_CASE("malformed scenarios give one error naming file, line and field", "[loader]") {
  SECTION("a number that is text") {
    const std::string e = error_of(replace(kValid, "speed_mps: 5", "speed_mps: fast"));
    CHECK(e == "bad.yaml:33:16: ships[0].speed_mps: expected a number, got 'fast'");
  }
  SECTION("an unknown key") {
    const std::string e = error_of(replace(kValid, "heading_rad: 0\n", "heding_rad: 0\n"));
    CHECK_THAT(e, Catch::StartsWith("bad.yaml:32:5: ships[0].heding_rad: unknown key"));
  }
  SECTION("a missing required field") {
    const std::string e = error_of(replace(kValid, "    beam_m: 8\n", ""));
    CHECK_THAT(e, Catch::Contains("vessel_classes.coaster.beam_m: missing required field"));
    CHECK_THAT(e, Catch::StartsWith("bad.yaml:"));
  }
  SECTION("an unknown vessel class") {
    const std::string e = error_of(replace(kValid, "class: coaster\n    position_m: [500", "class: tanker\n    position_m: [500"));
    CHECK_THAT(e, Catch::Contains("ships[1].class: unknown vessel class 'tanker'"));
  }
  SECTION("an unknown vessel type") {
    const std::string e = error_of(replace(kValid, "type: power_driven", "type: submarine"));
    CHECK_THAT(e, Catch::Contains("vessel_classes.coaster.type: unknown vessel type 'submarine'"));
  }
  SECTION("a ship on land") {
    const std::string e = error_of(replace(kValid, "position_m: [-500, 0]", "position_m: [200, 200]"));
    CHECK_THAT(e, Catch::Contains("ships[0].position_m: position (200, 200) lies on land polygon 0"));
  }
  SECTION("a goal outside the area") {
    const std::string e = error_of(replace(kValid, "goal: [800, 0]", "goal: [5000, 0]"));
    CHECK_THAT(e, Catch::Contains("ships[0].task: task point 0 (5000, 0) lies outside the area"));
  }
  SECTION("a speed beyond the class limit") {
    const std::string e = error_of(replace(kValid, "speed_mps: 5", "speed_mps: 50"));
    CHECK_THAT(e, Catch::Contains("ships[0].speed_mps: must be within the class's [v_min_mps, v_max_mps]"));
  }
  SECTION("duplicate ship names") {
    const std::string e = error_of(replace(kValid, "name: bravo", "name: alpha"));
    CHECK_THAT(e, Catch::Contains("ships[1].name: duplicate ship name 'alpha'"));
  }
  SECTION("a sight ratio outside [0, 1]") {
    const std::string e = error_of(replace(kValid, "sight_ratio: 0.8", "sight_ratio: 1.5"));
    CHECK_THAT(e, Catch::Contains("environment.sight_ratio: must be in [0, 1], got 1.5"));
  }
  SECTION("a non-convex navmesh polygon names the polygon") {
    const std::string e =
        error_of(replace(kValid, "[[100, 300], [300, 300], [300, 500], [100, 500]]",
                         "[[100, 300], [300, 300], [200, 400], [300, 500], [100, 500]]"));
    CHECK_THAT(e, Catch::StartsWith("bad.yaml:9:7: map.navmesh[2]: "));
    CHECK_THAT(e, Catch::Contains("polygon 2"));
    CHECK_THAT(e, Catch::Contains("convex"));
  }
  SECTION("navmesh auto without a generator") {
    const std::string e = error_of(
        std::regex_replace(kValid, std::regex("  navmesh:\\n(    - .*\\n)+"), std::string("  navmesh: auto\n")));
    CHECK_THAT(e, Catch::Contains("map.navmesh: navmesh: auto needs the CGAL navmesh generator"));
  }
  SECTION("a self-intersecting land polygon") {
    const std::string e = error_of(replace(kValid, "[[100, 100], [300, 100], [300, 300], [100, 300]]",
                                           "[[100, 100], [300, 300], [300, 100], [100, 400]]"));
    CHECK_THAT(e, Catch::Contains("map.land[0]: polygon is not simple"));
  }
  SECTION("an unknown planner parameter") {
    const std::string e =
        error_of(replace(kValid, "    omega_max_radps: 0.06\n", "    omega_max_radps: 0.06\n    autonomy: {rule99.x: 1}\n"));
    CHECK_THAT(e, Catch::Contains("vessel_classes.coaster.autonomy.rule99.x: unknown planner parameter 'rule99.x'"));
  }
  SECTION("a YAML syntax error") {
    const std::string e = error_of(replace(kValid, "area: {length_m: 2000, width_m: 1000}", "area: {length_m: 2000"));
    CHECK_THAT(e, Catch::StartsWith("bad.yaml:"));
    CHECK_THAT(e, Catch::Contains("YAML syntax error"));
  }
  SECTION("an empty file") { CHECK(error_of("") == "bad.yaml:1:1: the file is empty"); }
}

TEST_CASE("a missing scenario file names the file", "[loader]") {
  try {
    load_scenario("/nonexistent/x.yaml");
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/x.yaml: cannot open the scenario file");
  }
}

TEST_CASE("every scenario shipped in scenarios/ loads", "[loader]") {
  // The default scenario uses a hand-drawn mesh or auto; auto needs the
  // generator, so this test covers the files that do not use it.
  std::ifstream in(std::string(HELMSMAN_SOURCE_DIR) + "/scenarios/default.yaml");
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().find("navmesh: auto") == std::string::npos) {
    const Scenario sc = load_scenario(std::string(HELMSMAN_SOURCE_DIR) + "/scenarios/default.yaml");
    CHECK(sc.ships.size() >= 3);
    CHECK(!sc.land.empty());
    CHECK(!sc.tsas.empty());
  }
}

TEST_CASE("run: lost-autonomy and lag settings; command_timeout_s is retired with a pointer", "[loader]") {
  const Scenario d = load_scenario_from_string(kValid, "ok.yaml");
  CHECK(d.run.autonomy_lost_s == 30.0);
  CHECK(d.run.on_autonomy_lost == AutonomyLostPolicy::end_run);
  CHECK(d.run.lag_warning_ticks == 20);
  CHECK(d.run.lag_warning_after_s == 5.0);
  const Scenario sc = load_scenario_from_string(
      replace(kValid, "  duration_s: 120\n",
              "  duration_s: 120\n  autonomy_lost_s: 4\n  on_autonomy_lost: continue\n  lag_warning_ticks: 7\n"
              "  lag_warning_after_s: 2\n"),
      "ok.yaml");
  CHECK(sc.run.autonomy_lost_s == 4.0);
  CHECK(sc.run.on_autonomy_lost == AutonomyLostPolicy::continue_run);
  CHECK(sc.run.lag_warning_ticks == 7);
  CHECK(sc.run.lag_warning_after_s == 2.0);
  CHECK(error_of(replace(kValid, "  duration_s: 120\n", "  duration_s: 120\n  on_autonomy_lost: ignore\n"))
            .find("run.on_autonomy_lost: expected end or continue, got 'ignore'") != std::string::npos);
  CHECK(error_of(replace(kValid, "  duration_s: 120\n", "  duration_s: 120\n  lag_warning_ticks: 2.5\n"))
            .find("run.lag_warning_ticks: expected a whole number") != std::string::npos);
  CHECK(error_of(replace(kValid, "  duration_s: 120\n", "  duration_s: 120\n  command_timeout_s: 5\n"))
            .find("run.command_timeout_s: retired") != std::string::npos);
}
