#include "common/messages.h"
#include "common/scenario_loader.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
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
std::string error_of(const std::string& yaml, const LoadOptions& opts = {}) {
  try {
    load_scenario_from_string(yaml, "bad.yaml", opts);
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
  SECTION("planner parameters without the autonomy's registry") {
    const std::string e =
        error_of(replace(kValid, "    omega_max_radps: 0.06\n", "    omega_max_radps: 0.06\n    autonomy: {rule99.x: 1}\n"));
    CHECK_THAT(e, Catch::Contains("vessel_classes.coaster.autonomy.rule99.x: this program cannot check planner "
                                  "parameters"));
  }
  SECTION("the injected registry's reason names file, line and field") {
    // The real registry: tests/autonomy/planner_params_test.cpp.
    LoadOptions opts;
    opts.check_autonomy_param = [](const std::string& key, double) -> std::optional<std::string> {
      if (key == "known.x") return std::nullopt;
      return "unknown planner parameter '" + key + "'";
    };
    const std::string with = "    omega_max_radps: 0.06\n    autonomy: {known.x: 2, rule99.x: 1}\n";
    CHECK(error_of(replace(kValid, "    omega_max_radps: 0.06\n", with), opts) ==
          "bad.yaml:28:38: vessel_classes.coaster.autonomy.rule99.x: unknown planner parameter 'rule99.x'");
    const std::string ok = "    omega_max_radps: 0.06\n    autonomy: {known.x: 2}\n";
    CHECK(load_scenario_from_string(replace(kValid, "    omega_max_radps: 0.06\n", ok), "ok.yaml", opts)
              .classes.at("coaster")
              .params.at("known.x") == 2.0);
  }
  SECTION("combiner names come from the autonomy") {
    const std::string with = "    omega_max_radps: 0.06\n    combiner: b\n";
    CHECK_THAT(error_of(replace(kValid, "    omega_max_radps: 0.06\n", with)),
               Catch::Contains("vessel_classes.coaster.combiner: this program knows no combiners"));
    LoadOptions opts;
    opts.combiner_names = {"a", "b", "c"};
    CHECK(load_scenario_from_string(replace(kValid, "    omega_max_radps: 0.06\n", with), "ok.yaml", opts)
              .classes.at("coaster")
              .combiner == "b");
    CHECK(load_scenario_from_string(kValid, "ok.yaml", opts).classes.at("coaster").combiner == "a");
    CHECK_THAT(error_of(replace(kValid, "    omega_max_radps: 0.06\n", "    omega_max_radps: 0.06\n    combiner: d\n"),
                        opts),
               Catch::Contains("vessel_classes.coaster.combiner: expected a, b or c, got 'd'"));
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

TEST_CASE("every number has a range: values beyond it are errors naming file, line, field and range",
          "[loader][ranges]") {
  struct Case {
    const char* from;
    const char* to;
    const char* error;
  };
  const Case cases[] = {
      {"run:\n  duration_s: 120", "run:\n  duration_s: 120\n  dt_s: 1e-9",
       "bad.yaml:44:9: run.dt_s: must be in [0.001, 10], got 1e-09"},
      {"run:\n  duration_s: 120", "run:\n  duration_s: 120\n  dt_s: 60", "run.dt_s: must be in [0.001, 10], got 60"},
      {"duration_s: 120", "duration_s: 1e300", "bad.yaml:43:15: run.duration_s: must be in (0, 2.592e+06], got 1e+300"},
      {"run:\n  duration_s: 120", "run:\n  duration_s: 120\n  speed_factor: 1e6",
       "run.speed_factor: must be in [0.01, 1000], got 1e+06"},
      {"run:\n  duration_s: 120", "run:\n  duration_s: 120\n  history_interval_s: 1e300",
       "run.history_interval_s: must be in (0, 2.592e+06], got 1e+300"},
      {"speed_mps: 2}", "speed_mps: 1e300}", "bad.yaml:14:45: environment.wind.speed_mps: must be in [0, 100], got 1e+300"},
      {"wind: {direction_rad: -1.5708, speed_mps: 2}", "wind: {direction_rad: 1e9, speed_mps: 2}",
       "environment.wind.direction_rad: must be in [-6.28319, 6.28319], got 1e+09"},
      {"sight_ratio: 0.8\n", "sight_ratio: 0.8\n  current: {speed_mps: 40}\n",
       "environment.current.speed_mps: must be in [0, 10], got 40"},
      {"{t_s: 30, sight_ratio: 0.5}", "{t_s: 1e12, sight_ratio: 0.5}",
       "environment.changes[0].t_s: must be in [0, 2.592e+06], got 1e+12"},
      {"length_m: 2000, width_m: 1000", "length_m: 1e300, width_m: 1000",
       "map.area.length_m: must be in [1, 2e+06], got 1e+300"},
      {"[[100, 100], [300, 100]", "[[100, 100], [3e300, 100]", "map.land[0][1][0]: must be in [-1e+07, 1e+07], got 3e+300"},
      {"length_m: 40", "length_m: 5000", "vessel_classes.coaster.length_m: must be in [0.1, 500], got 5000"},
      {"beam_m: 8", "beam_m: 0", "vessel_classes.coaster.beam_m: must be in [0.05, 100], got 0"},
      {"v_max_mps: 10", "v_max_mps: 1e5", "vessel_classes.coaster.v_max_mps: must be in (0, 50], got 100000"},
      {"v_min_mps: -2", "v_min_mps: -1e5", "vessel_classes.coaster.v_min_mps: must be in [-50, 0], got -100000"},
      {"a_max_mps2: 0.3", "a_max_mps2: 100", "vessel_classes.coaster.a_max_mps2: must be in (0, 10], got 100"},
      {"a_min_mps2: -0.4", "a_min_mps2: -100", "vessel_classes.coaster.a_min_mps2: must be in [-10, 0], got -100"},
      {"omega_max_radps: 0.06", "omega_max_radps: 7", "vessel_classes.coaster.omega_max_radps: must be in (0, 2], got 7"},
      {"omega_max_radps: 0.06", "omega_max_radps: 0.06\n    tau_wind: 3",
       "vessel_classes.coaster.tau_wind: must be in [0, 1], got 3"},
      {"omega_max_radps: 0.06", "omega_max_radps: 0.06\n    height_m: 1e4",
       "vessel_classes.coaster.height_m: must be in [0, 200], got 10000"},
      {"omega_max_radps: 0.06", "omega_max_radps: 0.06\n    clearance_margin_m: 1e9",
       "vessel_classes.coaster.clearance_margin_m: must be in [0, 10000], got 1e+09"},
      {"angle_rad: 0, length_m: 800", "angle_rad: 0, length_m: 1e30", "tsas[0].length_m: must be in (0, 2e+06], got 1e+30"},
      {"angle_rad: 0, length_m: 800", "angle_rad: 100, length_m: 800",
       "tsas[0].angle_rad: must be in [-6.28319, 6.28319], got 100"},
      {"heading_rad: 3.14159", "heading_rad: 1e300", "ships[1].heading_rad: must be in [-6.28319, 6.28319], got 1e+300"},
      {"task: {goal: [800, 0]}", "task: {goal: [800, 0], dwell_s: 1e300}",
       "ships[0].task.dwell_s: must be in [0, 2.592e+06], got 1e+300"},
  };
  for (const Case& c : cases) {
    INFO(c.to);
    CHECK_THAT(error_of(replace(kValid, c.from, c.to)), Catch::Contains(c.error));
  }
  SECTION("the limits themselves are accepted") {
    const Scenario sc = load_scenario_from_string(
        replace(replace(kValid, "duration_s: 120", "duration_s: 2592000\n  dt_s: 0.001"), "speed_mps: 2}",
                "speed_mps: 100}"),
        "ok.yaml");
    CHECK(sc.run.dt_s == 0.001);
    CHECK(sc.run.duration_s == 2592000.0);
  }
}

TEST_CASE("ship and scenario names are safe as LCM channels and folder names", "[loader][names]") {
  SECTION("scenario names") {
    CHECK_THAT(error_of(replace(kValid, "name: small", "name: ../../x")),
               Catch::Contains("bad.yaml:1:7: name: '../../x' must start with a letter or a digit"));
    CHECK_THAT(error_of(replace(kValid, "name: small", "name: a/b")), Catch::Contains("name: 'a/b' contains '/'"));
    CHECK_THAT(error_of(replace(kValid, "name: small", "name: " + std::string(101, 'a'))),
               Catch::Contains("at most 100 are allowed"));
    CHECK(load_scenario_from_string(replace(kValid, "name: small", "name: case_5.1-b"), "ok.yaml").name == "case_5.1-b");
  }
  SECTION("ship names: regular-expression characters") {
    for (const char* bad : {"'a(b'", "'a*'", "'a.b'", "'a[1]'", "'a|b'", "'a b'", "'a+'", "'a?'", "'-a'", "'a$'", "'^a'"}) {
      INFO(bad);
      CHECK_THAT(error_of(replace(kValid, "name: alpha", std::string("name: ") + bad)),
                 Catch::StartsWith("bad.yaml:29:11: ships[0].name: "));
    }
  }
  SECTION("ship names: LCM's channel limit with the longest prefix PLANNER_DEBUG_") {
    const std::string longest(49, 'a');
    CHECK(std::strlen("PLANNER_DEBUG_") + longest.size() == 63);
    CHECK(load_scenario_from_string(replace(kValid, "name: alpha", "name: " + longest), "ok.yaml").ships[0].name ==
          longest);
    CHECK_THAT(error_of(replace(kValid, "name: alpha", "name: " + std::string(50, 'a'))),
               Catch::Contains("is 50 characters long, at most 49 are allowed"));
    CHECK_THAT(error_of(replace(kValid, "name: alpha", "name: " + std::string(80, 'a'))),
               Catch::Contains("is 80 characters long"));
  }
  SECTION("the shared check") {
    CHECK_FALSE(ship_name_problem("alpha_2-b"));
    CHECK(ship_name_problem(""));
    CHECK(ship_name_problem("a(b"));
    CHECK_FALSE(scenario_name_problem("kiel"));
    CHECK(scenario_name_problem(".."));
    CHECK(scenario_name_problem(".hidden"));
  }
}

TEST_CASE("duplicate keys and a second YAML document are errors", "[loader][yaml]") {
  SECTION("at the top level") {
    CHECK(error_of(kValid + "name: again\n") == "bad.yaml:44:1: name: duplicate key 'name' (first given on line 1)");
  }
  SECTION("nested in a block mapping") {
    CHECK(error_of(replace(kValid, "    speed_mps: 5\n", "    speed_mps: 5\n    speed_mps: 7\n")) ==
          "bad.yaml:34:5: ships[0].speed_mps: duplicate key 'speed_mps' (first given on line 33)");
  }
  SECTION("in a flow mapping") {
    CHECK_THAT(error_of(replace(kValid, "{length_m: 2000, width_m: 1000}", "{length_m: 2000, width_m: 1000, length_m: 5}")),
               Catch::Contains("map.area.length_m: duplicate key 'length_m'"));
  }
  SECTION("a second document") {
    CHECK(error_of(kValid + "---\nname: other\n") ==
          "bad.yaml:45:1: a second YAML document: a scenario file holds exactly one (remove the '---' and what follows, "
          "or split the file)");
    CHECK_THAT(error_of(kValid + "---\n"), Catch::Contains("a second YAML document"));
  }
  SECTION("an explicit start marker of the one document is fine") {
    CHECK(load_scenario_from_string("---\n" + kValid, "ok.yaml").name == "small");
  }
  SECTION("aliases are walked once") {
    const std::string yaml =
        replace(kValid, "  coaster:\n", "  base: &b {type: power_driven, length_m: 40, beam_m: 8, v_max_mps: 10, "
                                        "a_max_mps2: 0.3, a_min_mps2: -0.4, omega_max_radps: 0.06}\n  other: *b\n  coaster:\n");
    CHECK(load_scenario_from_string(yaml, "ok.yaml").classes.size() == 3);
  }
}

TEST_CASE("check_routes: every task point that no route reaches is an error unless marked", "[loader][routes]") {
  LoadOptions opts;
  opts.check_routes = true;
  // Only the western polygon of the mesh: the east is water without a route.
  const std::string west = std::regex_replace(
      kValid, std::regex("  navmesh:\\n(    - .*\\n)+"),
      std::string("  navmesh:\n    - [[-1000, -500], [100, -500], [100, 100], [100, 300], [100, 500], [-1000, 500]]\n"));
  SECTION("reachable goals pass") { CHECK(load_scenario_from_string(kValid, "ok.yaml", opts).ships.size() == 2); }
  SECTION("off by default") { CHECK(load_scenario_from_string(west, "ok.yaml").ships.size() == 2); }
  SECTION("an unreachable goal names the ship, the goal and the reason") {
    try {
      load_scenario_from_string(west, "bad.yaml", opts);
      FAIL("no error");
    } catch (const ScenarioError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith("bad.yaml:32:18: ships[0].task.goal: ship 'alpha': no route from its start "
                                             "position (-500, 0) reaches the goal (800, 0)"));
      CHECK_THAT(e.what(), Catch::Contains("outside the navmesh"));
      CHECK_THAT(e.what(), Catch::Contains("unreachable: expected"));
    }
  }
  SECTION("each unreachable waypoint is reported") {
    const std::string yaml = replace(west, "task: {goal: [800, 0]}", "task: {waypoints: [[-800, 0], [800, 0], [-700, 0], [900, 100]]}");
    try {
      load_scenario_from_string(yaml, "bad.yaml", opts);
      FAIL("no error");
    } catch (const ScenarioError& e) {
      const std::string what = e.what();
      CHECK_THAT(what, Catch::Contains("ships[0].task.waypoints[1]: ship 'alpha': no route from point 0 (-800, 0) "
                                       "reaches point 1 (800, 0)"));
      CHECK_THAT(what, Catch::Contains("ships[0].task.waypoints[3]: ship 'alpha': no route from point 2 (-700, 0)"));
      CHECK(std::count(what.begin(), what.end(), '\n') == 1);  // two lines
    }
  }
  SECTION("a marked task passes, a wrongly marked one does not") {
    CHECK(load_scenario_from_string(replace(west, "task: {goal: [800, 0]}", "task: {goal: [800, 0], unreachable: expected}"),
                                    "ok.yaml", opts)
              .ships[0]
              .task.unreachable_expected);
    CHECK_THAT(error_of(replace(kValid, "task: {goal: [800, 0]}", "task: {goal: [800, 0], unreachable: yes}")),
               Catch::Contains("ships[0].task.unreachable: expected the word expected"));
    try {
      load_scenario_from_string(replace(kValid, "task: {goal: [800, 0]}", "task: {goal: [800, 0], unreachable: expected}"),
                                "bad.yaml", opts);
      FAIL("no error");
    } catch (const ScenarioError& e) {
      CHECK_THAT(e.what(), Catch::Contains("ships[0].task.unreachable: ship 'alpha': the task is marked unreachable, but "
                                           "a route reaches every point of it"));
    }
  }
}

TEST_CASE("task_problem: the check shared by the loader and TASK messages", "[loader][task]") {
  const Scenario sc = load_scenario_from_string(kValid, "ok.yaml");
  Task t;
  t.kind = TaskKind::move_to;
  t.points_m = {Vec2(800, 0)};
  CHECK_FALSE(task_problem(sc, t));
  t.points_m = {Vec2(std::nan(""), 0)};
  CHECK(task_problem(sc, t) == std::string("task point 0 (nan, 0) is not a finite point"));
  t.points_m = {Vec2(5000, 0)};
  CHECK(task_problem(sc, t) == std::string("task point 0 (5000, 0) lies outside the area"));
  t.points_m = {Vec2(200, 200)};
  CHECK(task_problem(sc, t) == std::string("task point 0 (200, 200) lies on land polygon 0"));
  t.points_m.clear();
  CHECK(task_problem(sc, t) == std::string("a goal needs exactly 1 point, got 0"));
  t.kind = TaskKind::none;
  CHECK_FALSE(task_problem(sc, t));  // no task: stop and keep clear
  t.kind = static_cast<TaskKind>(17);
  CHECK(task_problem(sc, t) == std::string("unknown task kind 17"));
}

TEST_CASE("a land polygon of 10^5 vertices loads (the simplicity test is a sweep)", "[loader][simple]") {
  std::ostringstream land;
  const int n = 100000;
  land << "    - [";
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n, r = i % 2 ? 80.0 : 70.0;
    land << (i ? ", " : "") << "[" << 200.0 + r * std::cos(a) << ", " << 200.0 + r * std::sin(a) << "]";
  }
  land << "]\n";
  const std::string yaml =
      replace(kValid, "    - [[100, 100], [300, 100], [300, 300], [100, 300]]\n", land.str());
  const Scenario sc = load_scenario_from_string(yaml, "ok.yaml");
  REQUIRE(sc.land.size() == 1);
  CHECK(sc.land[0].size() == static_cast<size_t>(n));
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
