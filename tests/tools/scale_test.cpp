// The scale benchmark's pieces that need no processes: the scenario
// generator (deterministic, the committed files up to date, loadable) and the
// report (CSV round trip, derived figures, table, errors).
#include "autonomy_process/planner_params.h"
#include "tools/lib/scale_report.h"
#include "tools/lib/scale_scenarios.h"

#include "common/scenario_loader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace helmsman;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

ScaleRow row(const std::string& setting, int ships) {
  ScaleRow r;
  r.setting = setting;
  r.ships = ships;
  r.ticks = 1000;
  r.sim_s = 100;
  r.wall_s = 20;
  r.cycle_p50_ms = 0.5;
  r.cycle_p99_ms = 4;
  r.cpu_autonomy_s = 0.5 * ships;  // 0.5 ms per ship and tick
  r.cpu_sim_s = 0.2;
  r.cpu_logger_s = 0.3;
  r.log_bytes = 5e6;
  r.pingpong_rtps = 10000;
  r.world_state_bytes = 100 + 80 * ships;
  r.command_bytes = 83;
  r.cores = 2;
  return r;
}

}  // namespace

TEST_CASE("scale scenarios are deterministic and the committed files are up to date", "[tools][scale]") {
  for (ScaleSetting s : {ScaleSetting::sea, ScaleSetting::coast}) {
    for (int n : {1, 10, 25, 50}) {
      const std::string text = scale_scenario_yaml(s, n, scale_scenario_seed(s, n));
      CHECK(text == scale_scenario_yaml(s, n, scale_scenario_seed(s, n)));
      const std::string file = std::string(HELMSMAN_SOURCE_DIR) + "/scenarios/scale/" + scale_scenario_file_name(s, n);
      INFO(file << ": write it again with build/bin/helmsman_scale_scenarios");
      CHECK(read_text(file) == text);
    }
  }
  CHECK(scale_scenario_yaml(ScaleSetting::sea, 10, 1) != scale_scenario_yaml(ScaleSetting::sea, 10, 2));
  CHECK(scale_scenario_file_name(ScaleSetting::coast, 5) == "coast_05.yaml");
}

TEST_CASE("a generated sea scenario loads: N autonomous ships, spaced, routes 9-16 km", "[tools][scale]") {
  const std::string path = std::string(HELMSMAN_SOURCE_DIR) + "/scenarios/scale/sea_25.yaml";
  const Scenario sc = load_scenario(path, with_planner_params({}));
  REQUIRE(sc.ships.size() == 25);
  const ScaleLayout layout;
  for (size_t i = 0; i < sc.ships.size(); ++i) {
    const Ship& a = sc.ships[i];
    CHECK(a.control == ControlMode::autonomous);
    REQUIRE(a.task.points_m.size() == 1);
    const double route_m = (a.task.points_m[0] - a.position_m).norm();
    CHECK(route_m >= layout.sea_min_route_m - 1);  // integer metres in the file
    CHECK(route_m <= layout.sea_max_route_m + 1);
    for (size_t j = i + 1; j < sc.ships.size(); ++j)
      CHECK((a.position_m - sc.ships[j].position_m).norm() >= layout.min_start_spacing_m - 1);
  }
  CHECK(sc.run.duration_s == layout.duration_s);
}

TEST_CASE("the scale generator refuses what it cannot place", "[tools][scale]") {
  CHECK_THROWS_AS(scale_scenario_yaml(ScaleSetting::sea, 0, 1), std::invalid_argument);
  ScaleLayout crowded;
  crowded.min_start_spacing_m = 5000;  // a 16 km disc holds only a few such starts
  CHECK_THROWS_WITH(scale_scenario_yaml(ScaleSetting::sea, 50, 1, crowded), Catch::Contains("cannot place ship"));
}

TEST_CASE("scale report: derived figures", "[tools][scale]") {
  const ScaleRow r = row("sea", 10);
  CHECK(r.sim_per_wall() == Approx(5));
  CHECK(r.ticks_per_s() == Approx(50));
  CHECK(r.autonomy_ms_per_ship_tick() == Approx(0.5));
  CHECK(r.sim_ms_per_tick() == Approx(0.2));
  CHECK(r.logger_ms_per_tick() == Approx(0.3));
  // 10 x 0.5 + 0.2 + 0.3 = 5.5 ms of CPU per tick on 2 cores
  CHECK(r.cpu_bound_ticks_per_s() == Approx(2000 / 5.5));
  CHECK(r.log_mb_per_sim_hour() == Approx(5 * 36));
  const ScaleRow empty;
  CHECK(empty.ticks_per_s() == 0);
  CHECK(empty.cpu_bound_ticks_per_s() == 0);
}

TEST_CASE("scale report: CSV round trip and table", "[tools][scale]") {
  const std::vector<ScaleRow> rows = {row("sea", 1), row("sea", 10), row("coast", 1)};
  const std::vector<ScaleRow> back = parse_scale_csv(scale_csv(rows));
  REQUIRE(back.size() == 3);
  CHECK(back[1].setting == "sea");
  CHECK(back[1].ships == 10);
  CHECK(back[1].ticks == 1000);
  CHECK(back[1].cpu_autonomy_s == Approx(5));
  CHECK(back[2].setting == "coast");
  CHECK(back[2].world_state_bytes == 180);
  const std::string table = scale_table(back);
  CHECK(table.find("| setting | ships |") == 0);
  // sea, 10 ships: 100 sim s, 20 wall s, 5x, 50 ticks/s against 10000 ping-pong (0.5 %), 364 CPU-bound ticks/s
  CHECK(table.find("| sea | 10 | 100 | 20.0 | 5.00 | 50.0 | 10000 | 0.500 % | 0.500 | 4.00 | 0.500 | 0.200 | 0.300 | 364 | 180 |") !=
        std::string::npos);
  size_t lines = 0;
  for (char c : table) lines += c == '\n';
  CHECK(lines == 2 + 3);
}

TEST_CASE("scale report: bad CSV names the line and the column", "[tools][scale]") {
  std::string csv = scale_csv({row("sea", 1)});
  CHECK_THROWS_WITH(parse_scale_csv(""), Catch::Contains("empty"));
  CHECK_THROWS_WITH(parse_scale_csv("setting,ships\nsea,1\n"), Catch::Contains("line 1: column 'ticks' missing"));
  const size_t at = csv.find("sea,1,1000");
  REQUIRE(at != std::string::npos);
  csv.replace(at, 10, "sea,1,many");
  CHECK_THROWS_WITH(parse_scale_csv(csv), Catch::Contains("line 2: ticks: expected a number, got 'many'"));
  CHECK_THROWS_WITH(parse_scale_csv(scale_csv({row("sea", 1)}).substr(0, scale_csv({row("sea", 1)}).rfind(','))),
                    Catch::Contains("line 2: column 'cores' missing"));
}
