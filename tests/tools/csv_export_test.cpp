#include "tools/lib/csv_export.h"

#include "tools/log_fixture.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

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
      "t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided\n"
      "0,alpha,0,0,0,5,power_driven,100,20,0\n"
      "0,bravo,-100.25,300,3.141592653589793,0,sailing,12,4,0\n"
      "0.1,alpha,0.5,0,0.1,5.25,power_driven,100,20,0\n"
      "0.1,bravo,-100.25,300,3.141592653589793,0,sailing,12,4,1\n"
      "0.2,bravo,-100.25,300.3,-1e-07,0,sailing,12,4,1\n"
      "0.2,alpha,1.0000000000000002,0,0.1,5.25,power_driven,100,20,0\n"
      "0.3,alpha,1.5,0,0.1,5.25,power_driven,100,20,0\n";
  // 300.1 + 0.2 is 300.3 to the last bit; checked so the row above is right.
  REQUIRE(300.1 + 0.2 == 300.3);
  const RunLog log = read_run_log(f.path);
  CHECK(to_csv(log) == expected);
  CHECK(std::string(kCsvHeader) + "\n" == expected.substr(0, expected.find('\n') + 1));

  SECTION("t_s is utime / 1e6: tick 1 prints 0.1, not 0.09999999999999999 (= 100000 * 1e-6)") {
    CHECK(100000 * 1e-6 != 0.1);
    CHECK(to_csv(log).find("\n0.1,alpha") != std::string::npos);
  }
  SECTION("names that would break the columns are quoted") {
    RunLog odd;
    odd.world_states.push_back(make_world_state("r", 0, {make_ship("a,\"b\"", 1, 2)}));
    CHECK(to_csv(odd) == std::string(kCsvHeader) + "\n0,\"a,\"\"b\"\"\",1,2,0,0,sailing,12,4,0\n");
  }
}
