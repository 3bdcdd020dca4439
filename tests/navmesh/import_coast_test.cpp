// helmsman_import_coast (tools/import_coast.cpp, real coasts): the ENU
// projection and the import of a small shoreline file (the format of
// `gmt coast -W -M`, committed in tests/navmesh/data, so no GMT is needed)
// into a scenario that loads, with `navmesh: auto`.
#include "autonomy_process/planner_params.h"
#include "common/navmesh.h"
#include "common/scenario_options.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

using namespace helmsman;

namespace {

const std::string kTool = std::string(HELMSMAN_BIN_DIR) + "/helmsman_import_coast";
const std::string kFixture = std::string(HELMSMAN_SOURCE_DIR) + "/tests/navmesh/data/tiny_coast.gmt";

// Runs a command, returns its exit code and standard output.
int run(const std::string& cmd, std::string* out) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((cmd + " 2>&1").c_str(), "r"), pclose);
  REQUIRE(pipe);
  char buf[1024];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe.get())) > 0) out->append(buf, n);
  const int status = pclose(pipe.release());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("import_coast projects onto the local WGS84 east-north-up plane", "[import_coast]") {
  std::string out;
  REQUIRE(run(kTool + " --center 10,54 --project 10,54.01,10.01,54,10,54", &out) == 0);
  double x[3], y[3];
  std::istringstream lines(out);
  std::string line;
  for (int i = 0; i < 3; ++i) {
    REQUIRE(std::getline(lines, line));
    const size_t arrow = line.find("->");
    REQUIRE(arrow != std::string::npos);
    std::istringstream(line.substr(arrow + 2)) >> x[i] >> y[i];
  }
  // At 54 N the meridional radius of curvature M = a (1 - e^2) / (1 - e^2
  // sin^2 phi)^1.5 = 6377306.9 m and the normal one N = a / (1 - e^2
  // sin^2 phi)^0.5 = 6392156.1 m (a = 6378137, f = 1 / 298.257223563):
  // 0.01 deg north is M 0.01 pi / 180 = 1113.05 m, 0.01 deg east is
  // N cos(54 deg) 0.01 pi / 180 = 655.76 m; the plane departs from the
  // parallel by x^2 tan(phi) / 2N = 0.05 m there.
  CHECK(x[0] == Approx(0.0).margin(0.01));
  CHECK(y[0] == Approx(1113.05).margin(0.05));
  CHECK(x[1] == Approx(655.76).margin(0.05));
  CHECK(y[1] == Approx(655.76 * 655.76 * std::tan(54.0 * kPi / 180.0) / (2 * 6392156.1)).margin(0.01));
  CHECK(x[2] == 0.0);
  CHECK(y[2] == 0.0);
}

TEST_CASE("import_coast turns a small shoreline file into a valid scenario", "[import_coast]") {
  const std::string scenario = std::string(HELMSMAN_BIN_DIR) + "/../test_import_coast.yaml";
  std::string out;
  REQUIRE(run(kTool + " --center 10,54 --size 4000,3000 --name tiny_coast --coast " + kFixture + " --out " +
                  scenario,
              &out) == 0);
  INFO(out);
  const Scenario sc = load_scenario(scenario, with_planner_params(scenario_load_options()));
  CHECK(sc.name == "tiny_coast");
  CHECK(sc.area_length_m == 4000.0);
  CHECK(sc.area_width_m == 3000.0);
  // The northern land (the two pieces joined and closed along the north
  // edge) and the island; the lake and the island outside the box are gone.
  REQUIRE(sc.land.size() == 2);
  const Polygon* north = &sc.land[0];
  const Polygon* island = &sc.land[1];
  if (signed_area(*island) > signed_area(*north)) std::swap(north, island);
  // Island: 0.01 deg x 0.004 deg at 53.995 N: 655.84 m x 445.22 m.
  CHECK(signed_area(*island) == Approx(655.84 * 445.22).epsilon(1e-3));
  CHECK(island->size() == 4);
  // The north land ends in the area's north-east and north-west corners
  // and lies north of the island.
  int corners = 0;
  for (const Vec2& p : *north) {
    if (std::abs(std::abs(p.x()) - 2000.0) < 1e-6 && std::abs(p.y() - 1500.0) < 1e-6) ++corners;
    CHECK(p.y() > 500.0);
  }
  CHECK(corners == 2);
  CHECK(signed_area(*north) > 0.0);
  // Coast at 54.005 N (lon 10.02) is 556.5 m north of the centre.
  bool found = false;
  for (const Vec2& p : *north) found = found || (std::abs(p.y() - 0.005 * 111305.0) < 1.0 && p.x() > 1000.0);
  CHECK(found);

  // navmesh: auto worked for the default vessel class (beam 25 / 2 +
  // margin 50: 62.5 m clearance); the island's centre is land, the south
  // of the area water.
  REQUIRE(sc.classes.count("ship") == 1);
  const NavMesh mesh(sc.classes.at("ship").navmesh);
  CHECK(mesh.locate({328.0, -556.0}) == -1);
  CHECK(mesh.locate({0.0, -1200.0}) >= 0);
  CHECK(mesh.locate({0.0, 1400.0}) == -1);

  // Where the data came from and its licence.
  const std::string text = read_text(scenario);
  CHECK(text.find("source:") != std::string::npos);
  CHECK(text.find("GSHHG") != std::string::npos);
  CHECK(text.find("LGPL-3.0-or-later") != std::string::npos);
  CHECK(text.find("east-north-up") != std::string::npos);
  std::remove(scenario.c_str());
}

TEST_CASE("import_coast rejects bad input", "[import_coast]") {
  std::string out;
  CHECK(run(kTool + " --center 10 --size 4000,3000 --coast " + kFixture + " --out /dev/null", &out) == 2);
  CHECK(out.find("--center") != std::string::npos);
  out.clear();
  CHECK(run(kTool + " --center 10,54 --size 4000 --coast " + kFixture + " --out /dev/null", &out) == 2);
  out.clear();
  // A box so large that the file's shoreline ends inside it.
  CHECK(run(kTool + " --center 10,54 --size 40000,30000 --coast " + kFixture + " --out /dev/null", &out) == 1);
  CHECK(out.find("ends inside the area") != std::string::npos);
}
