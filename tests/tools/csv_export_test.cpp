#include "tools/lib/csv_export.h"

#include "message_builders.h"
#include "tools/log_fixture.h"

#include "common/geometry.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("format_double prints the shortest round-trip text", "[tools][csv]") {
  SECTION("hand-checked values") {
    CHECK(format_double(0.0) == "0");
    CHECK(format_double(-0.0) == "-0");
    CHECK(format_double(0.1) == "0.1");
    CHECK(format_double(0.1 + 0.2) == "0.30000000000000004");
    CHECK(format_double(-100.25) == "-100.25");
    CHECK(format_double(100000.0) == "100000");  // not "1e+05"
    CHECK(format_double(3.141592653589793) == "3.141592653589793");
    CHECK(format_double(0.0001) == "0.0001");
    CHECK(format_double(1e-7) == "1e-07");
    CHECK(format_double(2.5e20) == "2.5e+20");
    CHECK(format_double(std::numeric_limits<double>::infinity()) == "inf");
    CHECK(format_double(std::nan("")) == "nan");
  }
  SECTION("every printed value parses back to the same bits") {
    const double values[] = {1.0 / 3.0, -2.0 / 3.0, 1e-300, 5e-324, 1.7976931348623157e308, 123456789.123456789,
                             0.09999999999999999, 999999999999999.9, 1e15, 6.02214076e23, -1e-4, 9.99999e-5};
    for (double v : values) {
      const std::string s = format_double(v);
      const double back = std::strtod(s.c_str(), nullptr);
      INFO(s);
      CHECK(std::memcmp(&back, &v, sizeof v) == 0);
    }
  }
}

TEST_CASE("CSV export: header and one row per ship per tick", "[tools][csv]") {
  TempFile f("csv.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0, 0, 5),
                                                     make_ship("bravo", -100.25, 300, 3.141592653589793, 0)}));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 0.5, 0, 0.1, 5.25),
                                                     make_ship("bravo", -100.25, 300, 3.141592653589793, 0, true)}));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 0.5, 0, 0.1, 5.25),
                                                     make_ship("bravo", -100.25, 300, 3.141592653589793, 0, true)}));
    // Ship order follows each world state; a ship may leave the world.
    w.write("WORLD_STATE", make_world_state("r1", 2, {make_ship("bravo", -100.25, 300.1 + 0.2, -1e-7, 0, true),
                                                     make_ship("alpha", 1.0000000000000002, 0, 0.1, 5.25)}));
    w.write("WORLD_STATE", make_world_state("r1", 3, {make_ship("alpha", 1.5, 0, 0.1, 5.25)}));
  }
  const std::string expected =
      "t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided,"
      "control_mode,commanded_course_rad,commanded_speed_mps\n"
      // Without commands the ships hold their first course and speed.
      "0,alpha,0,0,0,5,power_driven,100,20,0,autonomous,0,5\n"
      "0,bravo,-100.25,300,3.141592653589793,0,sailing,12,4,0,autonomous,3.141592653589793,0\n"
      "0.1,alpha,0.5,0,0.1,5.25,power_driven,100,20,0,autonomous,0,5\n"
      "0.1,bravo,-100.25,300,3.141592653589793,0,sailing,12,4,1,autonomous,3.141592653589793,0\n"
      "0.2,bravo,-100.25,300.3,-1e-07,0,sailing,12,4,1,autonomous,3.141592653589793,0\n"
      "0.2,alpha,1.0000000000000002,0,0.1,5.25,power_driven,100,20,0,autonomous,0,5\n"
      "0.3,alpha,1.5,0,0.1,5.25,power_driven,100,20,0,autonomous,0,5\n";
  // 300.1 + 0.2 is 300.3 to the last bit; checked so the row above is right.
  REQUIRE(300.1 + 0.2 == 300.3);
  const RunLog log = read_run_log(f.path);
  CHECK(to_csv(log) == expected);
  CHECK(std::string(kCsvHeader) + "\n" == expected.substr(0, expected.find('\n') + 1));
  SECTION("the first ten columns are those of the first CSV version") {
    CHECK(std::string(kCsvHeader).rfind("t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided,", 0) ==
          0);
  }

  SECTION("t_s is utime / 1e6: tick 1 prints 0.1, not 0.09999999999999999 (= 100000 * 1e-6)") {
    CHECK(100000 * 1e-6 != 0.1);
    CHECK(to_csv(log).find("\n0.1,alpha") != std::string::npos);
  }
  SECTION("names that would break the columns are quoted") {
    RunLog odd;
    odd.world_states.push_back(make_world_state("r", 0, {make_ship("a,\"b\"", 1, 2)}));
    CHECK(to_csv(odd) == std::string(kCsvHeader) + "\n0,\"a,\"\"b\"\"\",1,2,0,0,sailing,12,4,0,autonomous,0,0\n");
  }
}

namespace {

command_t make_command(const std::string& run_id, const std::string& ship, int64_t tick, double psi_rad,
                       double v_mps) {
  return test::command_msg(run_id, ship, tick, v_mps, 0.1, psi_rad, 0.05, tick * 100000);
}

ship_state_t with_mode(ship_state_t s, int8_t mode) {
  s.control_mode = mode;
  return s;
}

// The last three columns of every row of a trajectories CSV, "ship@t_s:mode,course,speed".
std::vector<std::string> control_columns(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    if (line.back() == ',') f.push_back("");
    REQUIRE(f.size() == 13);
    rows.push_back(f[1] + "@" + f[0] + ":" + f[10] + "," + f[11] + "," + f[12]);
  }
  return rows;
}

}  // namespace

TEST_CASE("CSV export: control mode and the commanded course and speed", "[tools][csv]") {
  const int8_t kAuto = ship_state_t::CONTROL_AUTONOMOUS, kManual = ship_state_t::CONTROL_MANUAL,
               kKeep = ship_state_t::CONTROL_COURSE_KEEPING;
  TempFile f("csv_commands.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    // bravo keeps its course from the start; alpha goes through every mode.
    const ship_state_t bravo = with_mode(make_ship("bravo", 0, -300, 1.5, 3), kKeep);
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0, 0, 5), bravo}));
    w.write("COMMAND_alpha", make_command("r1", "alpha", 0, 0.5, 6));
    w.write("COMMAND_alpha", make_command("other_run", "alpha", 0, 2.5, 1));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 0.5, 0, 0.05, 5.25), bravo}));
    // Out of range: course normalized, speed clamped to the class's 10 m/s.
    w.write("COMMAND_alpha", make_command("r1", "alpha", 1, 7.0, 20));
    // Manual with a course and no speed: the speed the ship had at tick 1.
    w.write("CONTROL_HANDOVER", test::handover_msg("r1", "alpha", kManual, 1.0));
    w.write("WORLD_STATE", make_world_state("r1", 2, {with_mode(make_ship("alpha", 1, 0, 0.2, 5.5), kManual), bravo}));
    w.write("WORLD_STATE", make_world_state("r1", 3, {with_mode(make_ship("alpha", 1.5, 0, 0.1, 5), kManual), bravo}));
    // A new order after tick 3 steers from tick 3 on; the speed is clamped to -2 m/s.
    w.write("CONTROL_HANDOVER", test::handover_msg("r1", "alpha", kManual, -1.0, -5.0));
    w.write("WORLD_STATE", make_world_state("r1", 4, {with_mode(make_ship("alpha", 2, 0, 0.05, 4.8), kManual), bravo}));
    w.write("CONTROL_HANDOVER", test::handover_msg("r1", "alpha", kKeep));
    w.write("WORLD_STATE", make_world_state("r1", 5, {with_mode(make_ship("alpha", 2.5, 0, 0.0, 4.5), kKeep), bravo}));
    w.write("CONTROL_HANDOVER", test::handover_msg("r1", "alpha", kAuto));
    // Back to the autonomy: the old command of tick 1 is not taken, the ship
    // holds its course and speed until a new command answers.
    w.write("WORLD_STATE", make_world_state("r1", 6, {make_ship("alpha", 3, 0, -0.1, 4), bravo}));
    w.write("WORLD_STATE", make_world_state("r1", 7, {make_ship("alpha", 3.5, 0, -0.2, 4), bravo}));
    w.write("COMMAND_alpha", make_command("r1", "alpha", 7, -0.25, 4));
    w.write("COMMAND_alpha", make_command("r1", "alpha", 7, 3.0, 3));  // a resent answer: the first counts
    // The last state: its answer is never applied (and races RUN_END), so
    // the last row shows the command in force before it.
    w.write("WORLD_STATE", make_world_state("r1", 8, {make_ship("alpha", 4, 0, -0.25, 4), bravo}));
    w.write("COMMAND_alpha", make_command("r1", "alpha", 8, 1.0, 2));
  }
  const RunLog log = read_run_log(f.path);
  CHECK(log.commands.size() == 5);  // not the one of the other run
  REQUIRE(log.handovers.size() == 4);
  CHECK(log.handovers[0].after_tick == 1);
  CHECK(log.handovers[1].after_tick == 3);
  CHECK(log.handovers[3].after_tick == 5);
  const std::string seven = format_double(normalize_angle(7.0));
  CHECK(seven == "0.7168146928204138");
  std::vector<std::string> expected = {
      "alpha@0:autonomous,0.5,6",   "alpha@0.1:autonomous," + seven + ",10",
      "alpha@0.2:manual,1,5.25",    "alpha@0.3:manual,-1,-2",
      "alpha@0.4:manual,-1,-2",     "alpha@0.5:course_keeping,0.05,4.8",
      "alpha@0.6:autonomous,0,4.5", "alpha@0.7:autonomous,-0.25,4",
      "alpha@0.8:autonomous,-0.25,4",
  };
  const char* const times[] = {"0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8"};
  for (size_t i = expected.size(); i-- > 0;)
    expected.insert(expected.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                    std::string("bravo@") + times[i] + ":course_keeping,1.5,3");
  CHECK(control_columns(to_csv(log)) == expected);
}

TEST_CASE("events CSV: one row per event of the run, log order", "[tools][csv]") {
  TempFile f("events.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0)}));
    event_t sit = make_event("r1", event_t::KIND_SITUATION_START, 1500000, "alpha", "bravo", 10.5, -3);
    sit.rule = "rule14";
    sit.source = "autonomy_process/alpha";
    sit.text = "head-on, give way";
    w.write("EVENTS", sit);
    w.write("EVENTS", make_event("other", event_t::KIND_COLLISION, 100000, "x", "y"));
    w.write("EVENTS", make_event("r1", event_t::KIND_COLLISION, 2000000, "alpha", "land", 1, 2, "hit \"land\""));
    w.write("EVENTS", make_event("r1", 99, 2100000, "", "", 0, 0));
  }
  const RunLog log = read_run_log(f.path);
  CHECK(to_events_csv(log) ==
        "t_s,kind,ship,other,rule,source,text,x_m,y_m\n"
        "1.5,situation_start,alpha,bravo,rule14,autonomy_process/alpha,\"head-on, give way\",10.5,-3\n"
        "2,collision,alpha,land,,sim_process,\"hit \"\"land\"\"\",1,2\n");  // kind 99: dropped by the reader
  CHECK(std::string(kEventsCsvHeader) == "t_s,kind,ship,other,rule,source,text,x_m,y_m");
  CHECK(event_kind_name(event_t::KIND_CONTROL_CHANGED) == "control_changed");
  CHECK(event_kind_name(event_t::KIND_NO_VALID_PLAN) == "no_valid_plan");
}
