// helmsman_navmesh: generates the navigation mesh of a scenario for one
// vessel class and writes it as a YAML `navmesh:` block plus an
// SVG preview.
//
//   helmsman_navmesh --scenario FILE --class NAME --out FILE.yaml [--svg FILE.svg]
//                    [--clearance M] [--max-vertices N] [--steiner M] [--overshoot R]
//                    [--merge longest|fattest] [--exact]
//
// The clearance is the class's beam / 2 + clearance_margin_m unless
// --clearance overrides it. The YAML holds
//   navmesh:
//     - [[x, y], [x, y], ...]     # one convex polygon per line, metres
// with 17 significant digits, so neighbouring polygons keep bit-identical
// shared vertices when the file is read back; paste it into the scenario's
// `map:` in place of `navmesh: auto`. The mesh is validated (NavMesh) before
// anything is written.
#include "common/cli.h"
#include "common/navmesh.h"
#include "common/navmesh_generator.h"
#include "autonomy_process/planner_params.h"
#include "common/scenario_loader.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace helmsman;

namespace {

const char* kUsage =
    "usage: helmsman_navmesh --scenario FILE --class NAME --out FILE.yaml [--svg FILE.svg]\n"
    "                        [--clearance M] [--max-vertices N] [--steiner M] [--overshoot R]\n"
    "                        [--merge longest|fattest] [--exact]\n"
    "Generates the navmesh of the scenario's water for vessel class NAME (clearance\n"
    "beam/2 + clearance_margin_m, or --clearance M), writes it as a YAML `navmesh:`\n"
    "list of convex polygons ([x, y] in metres) and optionally an SVG preview.\n"
    "  --max-vertices N  cap the vertex count of merged polygons (0: no cap)\n"
    "  --steiner M       spacing of the Steiner grid in open water (default 0: none;\n"
    "                    -1: 40 x the clearance, at least 1/16 of the area's diagonal)\n"
    "  --overshoot R     largest overshoot of the clearance disc's corners (default\n"
    "                    0.02: 16 corners; 0.1: 8 corners)\n"
    "  --merge ORDER     longest (diagonals first) or fattest (results first)\n"
    "  --exact           exact CGAL boolean operations (slow reference)\n";

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void write_yaml(const std::string& path, const std::vector<Polygon>& mesh, const std::string& header) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << header << "navmesh:\n";
  for (const Polygon& p : mesh) {
    out << "  - [";
    for (size_t i = 0; i < p.size(); ++i) out << (i ? ", [" : "[") << fmt(p[i].x()) << ", " << fmt(p[i].y()) << "]";
    out << "]\n";
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

// Area, land, mesh polygons and gates; north up.
void write_svg(const std::string& path, const Scenario& sc, const std::vector<Polygon>& mesh, const NavMesh& nav,
               const std::string& title) {
  const double L = sc.area_length_m, W = sc.area_width_m;
  const double px = 1200.0 / std::max(L, W);  // pixels per metre
  const double margin = 20.0;
  auto X = [&](double x) { return margin + (x + 0.5 * L) * px; };
  auto Y = [&](double y) { return margin + (0.5 * W - y) * px; };
  auto points = [&](const Polygon& p) {
    std::ostringstream os;
    for (const Vec2& v : p) os << X(v.x()) << "," << Y(v.y()) << " ";
    return os.str();
  };
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 2 * margin + L * px << "\" height=\""
      << 2 * margin + W * px << "\">\n<title>" << title << "</title>\n";
  out << "<polygon points=\"" << points(sc.area_polygon()) << "\" fill=\"#f4f8fb\" stroke=\"#333\"/>\n";
  for (const Polygon& p : sc.land)
    out << "<polygon points=\"" << points(p) << "\" fill=\"#d9c79a\" stroke=\"#8a7a50\"/>\n";
  for (const Polygon& p : mesh)
    out << "<polygon points=\"" << points(p) << "\" fill=\"#b8dcf2\" fill-opacity=\"0.7\" stroke=\"#3b7bb0\""
        << " stroke-width=\"0.6\"/>\n";
  for (const Gate& g : nav.gates())
    out << "<line x1=\"" << X(g.a_m.x()) << "\" y1=\"" << Y(g.a_m.y()) << "\" x2=\"" << X(g.b_m.x()) << "\" y2=\""
        << Y(g.b_m.y()) << "\" stroke=\"#1c4f7a\" stroke-width=\"1.2\"/>\n";
  out << "</svg>\n";
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (asks_for_help(argc, argv)) {
      std::cout << kUsage;
      return 0;
    }
    const CliArgs args(argc, argv, {"--scenario", "--class", "--out", "--svg", "--clearance", "--max-vertices", "--steiner", "--overshoot", "--merge"},
                       {"--exact"});
    const std::string scenario_path = args.require("--scenario");
    const std::string class_name = args.require("--class");
    const std::string out_path = args.require("--out");

    NavMeshGenConfig cfg;
    cfg.exact_booleans = args.flag("--exact");
    cfg.max_polygon_vertices = static_cast<int>(args.integer("--max-vertices", 0));
    if (args.has("--steiner")) cfg.steiner_spacing_m = args.number_in("--steiner", 0.0, -1.0, 1e9);
    cfg.disc_overshoot_ratio = args.number_in("--overshoot", cfg.disc_overshoot_ratio, 1e-6, 0.5);
    if (args.has("--merge")) {
      const std::string m = args.get("--merge", "");
      if (m != "longest" && m != "fattest") throw UsageError("--merge: longest or fattest, got '" + m + "'");
      cfg.merge_order = m == "fattest" ? MergeOrder::fattest_first : MergeOrder::longest_first;
    }
    if (cfg.max_polygon_vertices != 0 && cfg.max_polygon_vertices < 3)
      throw UsageError("--max-vertices: 0 or >= 3, got " + std::to_string(cfg.max_polygon_vertices));

    // `navmesh: auto` in the file needs a generator to load at all.
    LoadOptions opts = with_planner_params({});
    opts.navmesh_generator = [cfg](const Polygon& area, const std::vector<Polygon>& land, double clearance_m) {
      NavMeshGenConfig c = cfg;
      c.clearance_m = clearance_m;
      return generate_navmesh(area, land, c);
    };
    const Scenario sc = load_scenario(scenario_path, opts);
    auto it = sc.classes.find(class_name);
    if (it == sc.classes.end()) {
      std::string names;
      for (const auto& [n, c] : sc.classes) names += (names.empty() ? "" : ", ") + n;
      throw UsageError("--class: no vessel class '" + class_name + "' in " + scenario_path + " (has: " + names + ")");
    }
    cfg.clearance_m = args.number_in("--clearance", clearance_for(it->second), 0.0, 1e7);

    NavMeshGenStats stats;
    const std::vector<Polygon> mesh = generate_navmesh(sc.area_polygon(), sc.land, cfg, &stats);
    if (mesh.empty()) throw std::runtime_error("no water left with a clearance of " + fmt(cfg.clearance_m) + " m");
    const NavMesh nav(mesh);  // validates

    std::ostringstream header;
    header << "# navmesh of " << scenario_path << " for vessel class '" << class_name << "': clearance "
           << cfg.clearance_m << " m, " << mesh.size() << " convex polygons, " << nav.gates().size()
           << " gates, water " << stats.water_area_m2 << " m^2 (generated by helmsman_navmesh)\n";
    write_yaml(out_path, mesh, header.str());
    if (args.has("--svg")) write_svg(args.get("--svg", ""), sc, mesh, nav, sc.name + " / " + class_name);
    std::cout << "helmsman_navmesh: " << mesh.size() << " polygons, " << nav.gates().size() << " gates, clearance "
              << cfg.clearance_m << " m -> " << out_path << "\n";
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_navmesh: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_navmesh: " << e.what() << "\n";
    return 1;
  }
}
