// helmsman_import_coast: imports real coastlines into a scenario, so that
// ships can be simulated on real coasts. A developer runs it; its output
// scenarios are committed, so CI needs no GMT.
//
//   helmsman_import_coast --center LON,LAT --size LENGTH_M,WIDTH_M --out FILE.yaml
//                         [--name NAME] [--description TEXT] [--append FILE.yaml]
//                         [--coast FILE] [--resolution c|l|i|h|f] [--min-area M2]
//   helmsman_import_coast --center LON,LAT --project LON,LAT[,LON,LAT...]
//
// The scenario's area is the rectangle LENGTH_M (east) x WIDTH_M (north)
// centred on LON,LAT, in the local WGS84 east-north-up tangent plane at that
// point (geodetic -> ECEF -> ENU; over a strait an equirectangular
// projection would be up to 1 % off). The shoreline comes from GSHHG
// (Wessel and Smith, LGPL-3.0-or-later) through
//   gmt coast -R<lon0>/<lon1>/<lat0>/<lat1> -D<resolution> -W -M
// for a lon/lat box that covers the rectangle with a margin (Debian packages
// gmt and gmt-gshhg-high), or from FILE in that output format (--coast; the
// tests use a small committed file). GMT prints the shoreline as pieces,
// cut at its 1-degree bins and at the box, land on their left: pieces are
// joined where they share end points, projected, clipped to the rectangle
// and closed along its edge (walking counter-clockwise from where a
// coastline leaves the rectangle to where the next one enters it). Only
// level-1 shorelines (land / sea) are used: lakes count as land.
//
// The output has name, description, `source:` (data, licence, projection,
// box), `map:` (area, land polygons in metres, navmesh: auto) and then the
// text of --append (vessel classes, ships, TSAs, run; default: one vessel
// class and no ships). --project prints the ENU coordinates x y [m] of the
// given points, to place ships and TSAs.
#include "common/cli.h"
#include "common/geometry.h"
#include "common/geometry_tolerances.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace helmsman;

namespace {

const char* kUsage =
    "usage: helmsman_import_coast --center LON,LAT --size LENGTH_M,WIDTH_M --out FILE.yaml\n"
    "                             [--name NAME] [--description TEXT] [--append FILE.yaml]\n"
    "                             [--coast FILE] [--resolution c|l|i|h|f] [--min-area M2]\n"
    "       helmsman_import_coast --center LON,LAT --project LON,LAT[,LON,LAT...]\n"
    "Imports the GSHHG shoreline (gmt coast -W -M, or FILE in that format) of the\n"
    "LENGTH_M x WIDTH_M rectangle centred on LON,LAT into a scenario: local WGS84\n"
    "east-north-up tangent plane at LON,LAT, land polygons closed along the\n"
    "rectangle, navmesh: auto; --append adds vessel classes, ships, TSAs and run.\n"
    "  --min-area M2  drop islands smaller than this (default 0)\n"
    "  --project      print the ENU x y [m] of the points and exit\n";

// WGS84.
constexpr double kA_m = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);
constexpr double kDeg = kPi / 180.0;

struct Ecef {
  double x, y, z;
};

Ecef geodetic_to_ecef(double lat_deg, double lon_deg, double h_m) {
  const double phi = lat_deg * kDeg, lam = lon_deg * kDeg;
  const double n = kA_m / std::sqrt(1.0 - kE2 * std::sin(phi) * std::sin(phi));
  return {(n + h_m) * std::cos(phi) * std::cos(lam), (n + h_m) * std::cos(phi) * std::sin(lam),
          (n * (1.0 - kE2) + h_m) * std::sin(phi)};
}

// East-north-up tangent plane at (lat0, lon0) on the ellipsoid; points on
// the ellipsoid (h = 0) are projected onto the plane along its normal
// (the up component is dropped).
class Enu {
 public:
  Enu(double lat0_deg, double lon0_deg) : lat0_(lat0_deg * kDeg), lon0_(lon0_deg * kDeg) {
    origin_ = geodetic_to_ecef(lat0_deg, lon0_deg, 0.0);
  }
  Vec2 operator()(double lat_deg, double lon_deg) const {
    const Ecef p = geodetic_to_ecef(lat_deg, lon_deg, 0.0);
    const double dx = p.x - origin_.x, dy = p.y - origin_.y, dz = p.z - origin_.z;
    const double sl = std::sin(lon0_), cl = std::cos(lon0_), sp = std::sin(lat0_), cp = std::cos(lat0_);
    return {-sl * dx + cl * dy, -sp * cl * dx - sp * sl * dy + cp * dz};
  }

 private:
  double lat0_, lon0_;
  Ecef origin_;
};

std::vector<double> numbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
      throw UsageError(what + ": expected numbers separated by commas, got '" + text + "'");
    out.push_back(v);
  }
  return out;
}

struct Piece {
  int level = 0;
  std::vector<std::array<double, 2>> lonlat;  // lon, lat in degrees
};

// gmt coast -M text: "> ... Level N" headers, then "lon lat" lines.
std::vector<Piece> parse_gmt(std::istream& in, const std::string& what) {
  std::vector<Piece> pieces;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '>') {
      Piece p;
      const size_t at = line.find("Level");
      p.level = at == std::string::npos ? 1 : std::atoi(line.c_str() + at + 5);
      pieces.push_back(p);
      continue;
    }
    std::istringstream ls(line);
    double lon = 0.0, lat = 0.0;
    if (!(ls >> lon >> lat))
      throw std::runtime_error(what + ":" + std::to_string(line_no) + ": expected 'lon lat', got '" + line + "'");
    if (pieces.empty()) pieces.push_back(Piece{1, {}});
    pieces.back().lonlat.push_back({lon, lat});
  }
  return pieces;
}

// Joins pieces that share end points (GMT cuts the shoreline at its bins).
std::vector<std::vector<std::array<double, 2>>> join_pieces(std::vector<Piece> pieces) {
  std::vector<std::vector<std::array<double, 2>>> chains;
  for (Piece& p : pieces)
    if (p.level == 1 && p.lonlat.size() >= 2) chains.push_back(std::move(p.lonlat));
  bool joined = true;
  while (joined) {
    joined = false;
    for (size_t i = 0; i < chains.size() && !joined; ++i) {
      if (chains[i].front() == chains[i].back()) continue;  // closed
      for (size_t j = 0; j < chains.size(); ++j) {
        if (i == j || chains[j].front() == chains[j].back()) continue;
        if (chains[i].back() == chains[j].front()) {
          chains[i].insert(chains[i].end(), chains[j].begin() + 1, chains[j].end());
          chains.erase(chains.begin() + static_cast<long>(j));
          joined = true;
          break;
        }
      }
    }
  }
  return chains;
}

// Parameter of a point on the rectangle's edge, counter-clockwise from the
// south-west corner: [0, 2 (L + W)).
double edge_param(const Vec2& p, double hx, double hy) {
  const double L = 2 * hx, W = 2 * hy;
  const double eps = tol::kEdgeRelative * (L + W);
  if (std::abs(p.y() + hy) <= eps && p.x() < hx - eps) return p.x() + hx;              // south, eastwards
  if (std::abs(p.x() - hx) <= eps && p.y() < hy - eps) return L + p.y() + hy;          // east, northwards
  if (std::abs(p.y() - hy) <= eps && p.x() > -hx + eps) return L + W + hx - p.x();     // north, westwards
  return 2 * L + W + hy - p.y();                                                       // west, southwards
}

// Clips a polyline to the rectangle [-hx, hx] x [-hy, hy]: the pieces
// inside, each starting and ending on the edge unless the polyline's own
// end lies inside.
std::vector<Polygon> clip_polyline(const std::vector<Vec2>& line, double hx, double hy) {
  std::vector<Polygon> out;
  Polygon cur;
  auto inside = [&](const Vec2& p) { return std::abs(p.x()) <= hx && std::abs(p.y()) <= hy; };
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i], b = line[i + 1], d = b - a;
    double t0 = 0.0, t1 = 1.0;
    bool visible = true;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x() + hx, hx - a.x(), a.y() + hy, hy - a.y()};
    for (int k = 0; k < 4 && visible; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) visible = false;
      } else {
        const double t = q[k] / p[k];
        if (p[k] < 0.0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
      }
    }
    if (!visible || t0 > t1) {
      if (!cur.empty()) out.push_back(std::move(cur)), cur.clear();
      continue;
    }
    const Vec2 s = a + t0 * d, e = a + t1 * d;
    if (cur.empty() || t0 > 0.0) {
      if (!cur.empty()) out.push_back(std::move(cur)), cur.clear();
      cur.push_back(s);
    }
    if (cur.back() != e) cur.push_back(e);
    if (t1 < 1.0 || !inside(b)) out.push_back(std::move(cur)), cur.clear();
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  out.erase(std::remove_if(out.begin(), out.end(), [](const Polygon& c) { return c.size() < 2; }), out.end());
  return out;
}

// Land polygons of the rectangle from the joined shoreline chains (land on
// their left).
std::vector<Polygon> land_polygons(const std::vector<std::vector<Vec2>>& chains, double hx, double hy,
                                   double min_area_m2) {
  std::vector<Polygon> land, open;
  for (const std::vector<Vec2>& c : chains) {
    const bool closed = c.front() == c.back();
    bool all_inside = true;
    for (const Vec2& p : c) all_inside = all_inside && std::abs(p.x()) < hx && std::abs(p.y()) < hy;
    if (closed && all_inside) {
      Polygon ring(c.begin(), c.end() - 1);
      const double a = signed_area(ring);
      if (a < 0.0) throw std::runtime_error("a closed shoreline runs clockwise: land is not on its left");
      if (a >= min_area_m2 && ring.size() >= 3) land.push_back(std::move(ring));
      continue;
    }
    for (Polygon& piece : clip_polyline(c, hx, hy)) {
      auto on_edge = [&](const Vec2& p) {
        const double eps = tol::kEdgeRelative * (hx + hy);
        return std::abs(std::abs(p.x()) - hx) <= eps || std::abs(std::abs(p.y()) - hy) <= eps;
      };
      if (!on_edge(piece.front()) || !on_edge(piece.back()))
        throw std::runtime_error("a shoreline ends inside the area (the GSHHG box is too small?)");
      open.push_back(std::move(piece));
    }
  }
  // Close the open pieces along the edge: from each exit walk counter-
  // clockwise to the next end point, which must be an entry.
  const double perimeter = 4 * (hx + hy);
  struct End {
    double t;
    int piece;
    bool entry;
  };
  std::vector<End> ends;
  for (size_t i = 0; i < open.size(); ++i) {
    ends.push_back({edge_param(open[i].front(), hx, hy), static_cast<int>(i), true});
    ends.push_back({edge_param(open[i].back(), hx, hy), static_cast<int>(i), false});
  }
  std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) { return a.t < b.t; });
  const std::array<Vec2, 4> corners = {Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy), Vec2(-hx, -hy)};
  const std::array<double, 4> corner_t = {2 * hx, 2 * hx + 2 * hy, 4 * hx + 2 * hy, perimeter};
  std::vector<char> used(open.size(), 0);
  for (size_t start = 0; start < open.size(); ++start) {
    if (used[start]) continue;
    Polygon ring;
    int cur = static_cast<int>(start);
    while (true) {
      used[cur] = 1;
      ring.insert(ring.end(), open[cur].begin(), open[cur].end());
      const double t_exit = edge_param(open[cur].back(), hx, hy);
      // Next end point counter-clockwise after the exit.
      size_t k = 0;
      while (k < ends.size() && !(ends[k].t > t_exit || (ends[k].t == t_exit && ends[k].entry))) ++k;
      const End next = ends[k % ends.size()];
      if (!next.entry) throw std::runtime_error("shoreline pieces do not alternate along the area's edge");
      // Corners passed between the exit and the entry.
      const double t_next = next.t >= t_exit ? next.t : next.t + perimeter;
      for (int lap = 0; lap < 2; ++lap)
        for (int c = 0; c < 4; ++c) {
          const double tc = corner_t[c] + lap * perimeter;
          if (tc > t_exit && tc < t_next) ring.push_back(corners[c]);
        }
      if (next.piece == static_cast<int>(start)) break;
      if (used[next.piece]) throw std::runtime_error("shoreline pieces do not close into rings");
      cur = next.piece;
    }
    // Drop repeated points.
    Polygon clean;
    for (const Vec2& p : ring)
      if (clean.empty() || (p - clean.back()).norm() > tol::kPoint_m) clean.push_back(p);
    while (clean.size() > 1 && (clean.front() - clean.back()).norm() <= tol::kPoint_m) clean.pop_back();
    if (clean.size() >= 3 && std::abs(signed_area(clean)) > 0.0) land.push_back(std::move(clean));
  }
  return land;
}

std::string fmt(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Runs a shell command, returns its standard output.
std::string run_gmt(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run: " + cmd);
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe.get())) > 0) out.append(buf, n);
  const int rc = pclose(pipe.release());
  if (rc != 0) throw std::runtime_error("'" + cmd + "' failed (install gmt and gmt-gshhg-high?):\n" + out);
  return out;
}

// The options of an import (not --project).
struct Import {
  double lon0 = 0.0, lat0 = 0.0;  // [deg] the area's centre
  double length_m = 0.0, width_m = 0.0;
  std::string out_path, resolution;
  double min_area_m2 = 0.0;
};

// The GSHHG shoreline text (gmt coast -W -M format) and where it came from.
struct Shoreline {
  std::string text, source;
};

// From --coast, else from `gmt coast` over a lon/lat box around the area.
Shoreline read_shoreline(const CliArgs& args, const Import& im) {
  Shoreline sh;
  if (args.has("--coast")) {
    const std::string path = args.get("--coast", "");
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    sh.text = ss.str();
    sh.source = "GSHHG shoreline (gmt coast -W -M format) read from " + path;
    return sh;
  }
  // The lon/lat box: the rectangle's half sizes over the radii of
  // curvature, +20 % and 0.02 deg, so that GMT's cut ends lie outside.
  const double hx = 0.5 * im.length_m, hy = 0.5 * im.width_m;
  const double phi = im.lat0 * kDeg, s2 = std::sin(phi) * std::sin(phi);
  const double m_m = kA_m * (1.0 - kE2) / std::pow(1.0 - kE2 * s2, 1.5);
  const double n_m = kA_m / std::sqrt(1.0 - kE2 * s2);
  const double dlat = 1.2 * hy / m_m / kDeg + 0.02, dlon = 1.2 * hx / (n_m * std::cos(phi)) / kDeg + 0.02;
  std::ostringstream cmd;
  cmd << "gmt coast -R" << fmt(im.lon0 - dlon, 4) << "/" << fmt(im.lon0 + dlon, 4) << "/" << fmt(im.lat0 - dlat, 4)
      << "/" << fmt(im.lat0 + dlat, 4) << " -D" << im.resolution << " -W -M";
  // -V reports the GSHHG version on standard error.
  std::string version = "(version unknown)";
  const std::string info = run_gmt(cmd.str() + " -V 2>&1 >/dev/null");
  const size_t at = info.find("GSHHG version ");
  if (at != std::string::npos) version = info.substr(at + 14, info.find_first_of("\r\n", at) - at - 14);
  sh.text = run_gmt(cmd.str());
  sh.source = "GSHHG " + version + " (Global Self-consistent, Hierarchical, High-resolution Geography, " +
              "Wessel and Smith), resolution " + im.resolution + ", via '" + cmd.str() + "'";
  return sh;
}

// The land polygons of the shoreline in the area's plane [m].
std::vector<Polygon> land_of(const Shoreline& sh, const std::string& what, const Import& im) {
  const Enu enu(im.lat0, im.lon0);
  std::istringstream gin(sh.text);
  const auto chains_ll = join_pieces(parse_gmt(gin, what));
  std::vector<std::vector<Vec2>> chains;
  for (const auto& c : chains_ll) {
    std::vector<Vec2> pts;
    for (const auto& ll : c) pts.push_back(enu(ll[1], ll[0]));
    chains.push_back(std::move(pts));
  }
  return land_polygons(chains, 0.5 * im.length_m, 0.5 * im.width_m, im.min_area_m2);
}

// The scenario file: provenance, the map, then --append's text or a default
// vessel class. Returns the number of land vertices written.
size_t write_scenario(std::ostream& out, const CliArgs& args, const std::string& cmdline, const Import& im,
                      const std::string& source, const std::vector<Polygon>& land) {
  const std::string name = args.get("--name", "imported_coast");
  out << "# Generated by helmsman_import_coast (tools/import_coast.cpp):\n#   " << cmdline << "\n";
  out << "name: " << name << "\n";
  out << "description: >\n  " << args.get("--description", "Imported coast, " + fmt(im.length_m / 1000, 1) + " x " +
                                               fmt(im.width_m / 1000, 1) + " km around " + fmt(im.lon0, 4) + " E, " +
                                               fmt(im.lat0, 4) + " N.")
      << "\n";
  out << "source:\n"
      << "  data: \"" << source << "\"\n"
      << "  licence: \"GSHHG is released under the GNU Lesser General Public License, version 3 or later "
         "(LGPL-3.0-or-later)\"\n"
      << "  projection: \"local WGS84 east-north-up tangent plane at the area's centre (geodetic -> ECEF -> ENU); "
         "x east, y north, metres\"\n"
      << "  center_lon_deg: " << fmt(im.lon0, 6) << "\n  center_lat_deg: " << fmt(im.lat0, 6) << "\n";
  out << "map:\n  area: {length_m: " << fmt(im.length_m, 1) << ", width_m: " << fmt(im.width_m, 1) << "}\n  land:\n";
  size_t vertices = 0;
  for (const Polygon& p : land) {
    out << "    - [";
    for (size_t i = 0; i < p.size(); ++i) {
      if (i > 0) out << (i % 6 == 0 ? ",\n       " : ", ");
      out << "[" << fmt(p[i].x(), 1) << ", " << fmt(p[i].y(), 1) << "]";
    }
    out << "]\n";
    vertices += p.size();
  }
  if (land.empty()) out << "    []\n";
  out << "  navmesh: auto\n";
  if (args.has("--append")) {
    std::ifstream app(args.get("--append", ""));
    if (!app) throw std::runtime_error("cannot read " + args.get("--append", ""));
    out << app.rdbuf();
  } else {
    out << "vessel_classes:\n"
           "  ship:\n"
           "    type: power_driven\n"
           "    length_m: 150\n"
           "    beam_m: 25\n"
           "    v_max_mps: 7\n"
           "    a_max_mps2: 0.05\n"
           "    a_min_mps2: -0.08\n"
           "    omega_max_radps: 0.01\n"
           "    clearance_margin_m: 50\n"
           "ships: []\n";
  }
  return vertices;
}

// --project: prints LON,LAT pairs in the area's plane.
void project(const std::string& list, const Enu& enu) {
  const std::vector<double> pts = numbers(list, "--project");
  if (pts.empty() || pts.size() % 2 != 0) throw UsageError("--project: LON,LAT pairs");
  for (size_t i = 0; i < pts.size(); i += 2) {
    const Vec2 p = enu(pts[i + 1], pts[i]);
    std::cout << fmt(pts[i], 6) << "," << fmt(pts[i + 1], 6) << " -> " << fmt(p.x(), 2) << " " << fmt(p.y(), 2)
              << "\n";
  }
}

// The import's options (after --center). Throws UsageError.
Import parse_import(const CliArgs& args, double lon0, double lat0) {
  Import im;
  im.lon0 = lon0;
  im.lat0 = lat0;
  const std::vector<double> size = numbers(args.require("--size"), "--size");
  if (size.size() != 2 || !(size[0] > 0.0 && size[1] > 0.0 && size[0] <= 2e6 && size[1] <= 2e6))
    throw UsageError("--size: LENGTH_M,WIDTH_M, each in (0, 2000000]");
  im.length_m = size[0];
  im.width_m = size[1];
  im.out_path = args.require("--out");
  im.resolution = args.get("--resolution", "h");
  if (im.resolution.size() != 1 || std::string("clihf").find(im.resolution) == std::string::npos)
    throw UsageError("--resolution: one of c, l, i, h, f");
  im.min_area_m2 = args.number_in("--min-area", 0.0, 0.0, 1e15);
  return im;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (asks_for_help(argc, argv)) {
      std::cout << kUsage;
      return 0;
    }
    const CliArgs args(argc, argv,
                       {"--center", "--size", "--out", "--name", "--description", "--append", "--coast",
                        "--resolution", "--min-area", "--project"},
                       {});
    const std::vector<double> center = numbers(args.require("--center"), "--center");
    if (center.size() != 2 || std::abs(center[1]) > 85.0 || std::abs(center[0]) > 180.0)
      throw UsageError("--center: LON,LAT in degrees, |lat| <= 85");
    if (args.has("--project")) {
      project(args.get("--project", ""), Enu(center[1], center[0]));
      return 0;
    }
    const Import im = parse_import(args, center[0], center[1]);
    const Shoreline sh = read_shoreline(args, im);
    const std::vector<Polygon> land = land_of(sh, args.get("--coast", "gmt output"), im);
    std::ofstream out(im.out_path);
    if (!out) throw std::runtime_error("cannot write " + im.out_path);
    std::ostringstream cmdline;
    for (int i = 0; i < argc; ++i) cmdline << (i ? " " : "") << argv[i];
    const size_t vertices = write_scenario(out, args, cmdline.str(), im, sh.source, land);
    if (!out) throw std::runtime_error("error writing " + im.out_path);
    std::cout << "helmsman_import_coast: " << land.size() << " land polygons, " << vertices << " vertices -> "
              << im.out_path << "\n";
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_import_coast: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_import_coast: " << e.what() << "\n";
    return 1;
  }
}
