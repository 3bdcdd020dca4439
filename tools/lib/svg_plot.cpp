#include "tools/lib/svg_plot.h"

#include "tools/lib/run_summary.h"
#include "common/geometry_tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace helmsman {

namespace {

// Layout [px].
constexpr double kMarginPx = 20.0;
constexpr double kTitleHeightPx = 58.0;
constexpr double kLegendGapPx = 24.0;
constexpr double kLegendWidthPx = 330.0;
constexpr double kLegendLinePx = 18.0;
// Share of the map each side is padded by around the area and the tracks.
constexpr double kPadShare = 0.03;
// Scale bar at most this share of the map width.
constexpr double kScaleBarShare = 0.25;
constexpr double kMetresPerNauticalMile = 1852.0;

// Ship colours: well separated hues, none of them the collision red.
const char* const kShipColours[] = {"#1f5fbf", "#e07000", "#1d9a3a", "#8a3fbf", "#8c564b",
                                    "#d1409a", "#0f9fb0", "#9a9a10", "#555555", "#4060ff"};
const char* const kCollisionColour = "#d00000";
const char* const kTsaColour = "#b0308f";  // chart magenta
const char* const kWaterColour = "#d8eaf8";
const char* const kOutsideColour = "#eceff1";
const char* const kLandFill = "#e9dcae";
const char* const kLandStroke = "#9c8448";
const char* const kNavmeshColour = "#86a9c8";
const char* const kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";

// Coordinates with 2 decimals (0.01 px), trailing zeros dropped.
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0 text.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') o += c;
    }
  }
  return o;
}

// Length label: "500 m", "1 km", "20 km", "5 NM".
std::string length_label(double metres) {
  char buf[64];
  if (metres >= 1000.0)
    std::snprintf(buf, sizeof buf, "%g km", metres / 1000.0);
  else
    std::snprintf(buf, sizeof buf, "%g m", metres);
  return buf;
}

struct Bounds {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(const Vec2& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return;
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  bool valid() const { return x0 <= x1 && y0 <= y1; }
};

// World (x east, y north) to SVG pixels (x right, y down).
struct Frame {
  double x0_m = 0.0, y1_m = 0.0;  // world west and north edge
  double px_per_m = 1.0;
  double left_px = 0.0, top_px = 0.0;
  double width_px = 0.0, height_px = 0.0;
  double sx(double x_m) const { return left_px + (x_m - x0_m) * px_per_m; }
  double sy(double y_m) const { return top_px + (y1_m - y_m) * px_per_m; }
  std::string pt(const Vec2& p) const { return num(sx(p.x())) + "," + num(sy(p.y())); }
};

struct ShipInfo {
  std::string name;
  std::string colour;
  std::string vessel_class;
  VesselType type = VesselType::power_driven;
  double length_m = 0.0;
  double beam_m = 0.0;
  std::vector<Vec2> track;                 // every tick
  std::vector<const ship_state_t*> history;  // hull outlines
  const ship_state_t* first = nullptr;
  const ship_state_t* last = nullptr;
  std::vector<Vec2> goals;  // scenario task and TASK_ points, first occurrence order
};

class Plotter {
 public:
  Plotter(const RunLog& log, const PlotOptions& opt) : log_(log), opt_(opt) {}

  std::string render() {
    collect_ships();
    layout();
    header();
    map_background();
    if (log_.scenario) {
      navmesh();
      tsas();
      land();
    }
    routes();
    overlays();
    tracks();
    plans();
    markers();
    collisions();
    out_ << "</g>\n";  // clipped map group
    map_frame();
    scale_bar();
    north_arrow();
    title();
    legend();
    out_ << "</svg>\n";
    return out_.str();
  }

 private:
  void collect_ships() {
    std::vector<std::string> names = log_.ship_names();
    if (log_.scenario)
      for (const Ship& s : log_.scenario->ships)
        if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
    const size_t n_colours = sizeof kShipColours / sizeof kShipColours[0];
    for (size_t i = 0; i < names.size(); ++i) {
      ShipInfo info;
      info.name = names[i];
      info.colour = kShipColours[i % n_colours];
      ships_.push_back(info);
    }
    const double interval = opt_.history_interval_s > 0.0 ? opt_.history_interval_s : 5.0;
    std::vector<double> next_history(ships_.size(), -std::numeric_limits<double>::infinity());
    for (const world_state_t& ws : log_.world_states) {
      const double t = utime_to_s(ws.utime);
      for (const ship_state_t& s : ws.ships) {
        const size_t i = index_of(s.name);
        ShipInfo& info = ships_[i];
        info.track.emplace_back(s.x_m, s.y_m);
        if (!info.first) info.first = &s;
        info.last = &s;
        info.vessel_class = s.vessel_class;
        info.type = static_cast<VesselType>(s.type);
        info.length_m = s.length_m;
        info.beam_m = s.beam_m;
        // History points at the first tick at or after each multiple of the
        // interval (a 1 us tolerance absorbs utime rounding of tick * dt).
        if (t + tol::kUtimeRounding_s >= next_history[i]) {
          info.history.push_back(&s);
          next_history[i] = (std::floor((t + tol::kUtimeRounding_s) / interval) + 1.0) * interval;
        }
      }
    }
    auto add_goal = [](ShipInfo& info, const Vec2& p) {
      if (std::find(info.goals.begin(), info.goals.end(), p) == info.goals.end()) info.goals.push_back(p);
    };
    if (log_.scenario)
      for (const Ship& s : log_.scenario->ships)
        for (const Vec2& p : s.task.points_m) add_goal(ships_[index_of(s.name)], p);
    for (const task_t& t : log_.tasks) {
      const size_t i = index_of(t.ship);
      if (i >= ships_.size()) continue;
      for (int32_t k = 0; k < t.num_points; ++k) add_goal(ships_[i], Vec2(t.x_m[k], t.y_m[k]));
    }
  }

  size_t index_of(const std::string& name) const {
    for (size_t i = 0; i < ships_.size(); ++i)
      if (ships_[i].name == name) return i;
    return ships_.size();
  }
  const ShipInfo* ship(const std::string& name) const {
    const size_t i = index_of(name);
    return i < ships_.size() ? &ships_[i] : nullptr;
  }

  void layout() {
    Bounds b;
    if (log_.scenario && !opt_.fit_to_tracks) {
      for (const Vec2& p : log_.scenario->area_polygon()) b.add(p);
    }
    for (const ShipInfo& s : ships_) {
      for (const Vec2& p : s.track) b.add(p);
      for (const Vec2& p : s.goals) b.add(p);
    }
    for (const PlotOverlay& o : opt_.overlays)
      for (const Vec2& p : o.points_m) b.add(p);
    if (opt_.fit_to_tracks && log_.scenario) {
      // A TSA a track runs through is shown whole (its lanes explain the track).
      for (const Tsa& t : log_.scenario->tsas) {
        const Polygon outline = t.outline();
        const bool used = std::any_of(ships_.begin(), ships_.end(), [&](const ShipInfo& s) {
          return std::any_of(s.track.begin(), s.track.end(),
                             [&](const Vec2& p) { return point_in_polygon(p, outline); });
        });
        if (used)
          for (const Vec2& p : outline) b.add(p);
      }
    }
    if (opt_.fit_to_tracks && b.valid()) {
      // Room around the tracks: a tenth of the extent, at least four hull
      // lengths of the longest ship.
      double margin_m = 0.1 * std::max(b.x1 - b.x0, b.y1 - b.y0);
      for (const ShipInfo& s : ships_) margin_m = std::max(margin_m, 4.0 * s.length_m);
      b.add(Vec2(b.x0 - margin_m, b.y0 - margin_m));
      b.add(Vec2(b.x1 + margin_m, b.y1 + margin_m));
    }
    if (!b.valid()) throw std::invalid_argument(log_.file + ": nothing to plot (no scenario, no ship)");
    // A degenerate extent (one ship standing still, no area) still needs a
    // scale: give it the size of the largest hull, at least 100 m.
    double min_extent_m = 100.0;
    for (const ShipInfo& s : ships_) min_extent_m = std::max(min_extent_m, 4.0 * s.length_m);
    const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
    double ex = std::max(b.x1 - b.x0, min_extent_m), ey = std::max(b.y1 - b.y0, min_extent_m);
    // Keep the map from becoming a sliver: at most 5:1.
    ex = std::max(ex, ey / 5.0);
    ey = std::max(ey, ex / 5.0);
    ex *= 1.0 + 2.0 * kPadShare;
    ey *= 1.0 + 2.0 * kPadShare;
    const double size = opt_.map_size_px > 0.0 ? opt_.map_size_px : 1000.0;
    f_.px_per_m = std::min(size / ex, size / ey);
    f_.x0_m = cx - 0.5 * ex;
    f_.y1_m = cy + 0.5 * ey;
    f_.left_px = kMarginPx;
    f_.top_px = kTitleHeightPx;
    f_.width_px = ex * f_.px_per_m;
    f_.height_px = ey * f_.px_per_m;
    legend_left_px_ = f_.left_px + f_.width_px + kLegendGapPx;
    width_px_ = legend_left_px_ + kLegendWidthPx + kMarginPx;
    height_px_ = f_.top_px + std::max(f_.height_px, legend_height()) + kMarginPx;
  }

  double legend_height() const {
    const double lines = 2.0 + 2.0 * static_cast<double>(ships_.size()) + 12.0 +
                         (opt_.plan_times_s.empty() ? 0.0 : 1.0) + static_cast<double>(overlay_labels().size());
    return lines * kLegendLinePx + 20.0;
  }

  void header() {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width_px_)
         << "\" height=\"" << num(height_px_) << "\" viewBox=\"0 0 " << num(width_px_) << " "
         << num(height_px_) << "\" font-family=\"" << kFont << "\">\n"
         << "<defs>\n"
         << "<clipPath id=\"map\"><rect x=\"" << num(f_.left_px) << "\" y=\"" << num(f_.top_px)
         << "\" width=\"" << num(f_.width_px) << "\" height=\"" << num(f_.height_px) << "\"/></clipPath>\n"
         << "<pattern id=\"hatch\" patternUnits=\"userSpaceOnUse\" width=\"7\" height=\"7\" "
            "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\""
         << kTsaColour << "\" stroke-width=\"1.6\" stroke-opacity=\"0.7\"/></pattern>\n"
         << "</defs>\n"
         << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
         << "<g clip-path=\"url(#map)\">\n";
  }

  void polygon(const Polygon& poly, const std::string& attrs) {
    if (poly.size() < 2) return;
    out_ << "<polygon points=\"";
    for (size_t i = 0; i < poly.size(); ++i) out_ << (i ? " " : "") << f_.pt(poly[i]);
    out_ << "\" " << attrs << "/>\n";
  }

  // Polyline, dropping points closer than half a pixel to the last one kept
  // (a 100 km chart of a 10 Hz track would otherwise repeat pixels).
  void polyline(const std::vector<Vec2>& pts, const std::string& attrs) {
    if (pts.size() < 2) return;
    const double min_m = 0.5 / f_.px_per_m;
    out_ << "<polyline points=\"" << f_.pt(pts.front());
    Vec2 last = pts.front();
    for (size_t i = 1; i < pts.size(); ++i) {
      const bool end = i + 1 == pts.size();
      if (!end && (pts[i] - last).norm() < min_m) continue;
      out_ << " " << f_.pt(pts[i]);
      last = pts[i];
    }
    out_ << "\" fill=\"none\" " << attrs << "/>\n";
  }

  void map_background() {
    out_ << "<rect x=\"" << num(f_.left_px) << "\" y=\"" << num(f_.top_px) << "\" width=\""
         << num(f_.width_px) << "\" height=\"" << num(f_.height_px) << "\" fill=\"" << kOutsideColour
         << "\"/>\n";
    if (log_.scenario)
      polygon(log_.scenario->area_polygon(), std::string("fill=\"") + kWaterColour +
                                                 "\" stroke=\"#5a7d9a\" stroke-width=\"1\"");
    else
      out_ << "<rect x=\"" << num(f_.left_px) << "\" y=\"" << num(f_.top_px) << "\" width=\""
           << num(f_.width_px) << "\" height=\"" << num(f_.height_px) << "\" fill=\"" << kWaterColour
           << "\"/>\n";
  }

  // The scenario's navmesh; when the meshes are per class (navmesh: auto,
  // clearance grows with the beam) the one of the first ship's class.
  const std::vector<Polygon>* shown_navmesh(std::string* class_name) const {
    if (!log_.scenario) return nullptr;
    const Scenario& sc = *log_.scenario;
    if (!sc.navmesh.empty()) return &sc.navmesh;
    for (const Ship& s : sc.ships) {
      const auto it = sc.classes.find(s.vessel_class);
      if (it != sc.classes.end() && !it->second.navmesh.empty()) {
        if (class_name) *class_name = it->first;
        return &it->second.navmesh;
      }
    }
    return nullptr;
  }

  void navmesh() {
    const std::vector<Polygon>* mesh = shown_navmesh(nullptr);
    if (!mesh) return;
    out_ << "<g id=\"navmesh\" fill=\"none\" stroke=\"" << kNavmeshColour
         << "\" stroke-width=\"0.6\" stroke-linejoin=\"round\">\n";
    for (const Polygon& p : *mesh) polygon(p, "");
    out_ << "</g>\n";
  }

  void arrow(const Vec2& centre_m, double angle_rad, double length_px, const std::string& colour,
             double width_px) {
    // In pixel space: y flipped, so the direction's y component changes sign.
    const double dx = std::cos(angle_rad), dy = -std::sin(angle_rad);
    const double cx = f_.sx(centre_m.x()), cy = f_.sy(centre_m.y());
    const double hx = cx + 0.5 * length_px * dx, hy = cy + 0.5 * length_px * dy;
    const double tx = cx - 0.5 * length_px * dx, ty = cy - 0.5 * length_px * dy;
    const double head = 0.35 * length_px;
    const double wing = 0.5;  // [rad] half opening of the head
    const double a = std::atan2(dy, dx);
    const double lx = hx - head * std::cos(a - wing), ly = hy - head * std::sin(a - wing);
    const double rx = hx - head * std::cos(a + wing), ry = hy - head * std::sin(a + wing);
    out_ << "<path d=\"M" << num(tx) << "," << num(ty) << " L" << num(hx) << "," << num(hy) << " M"
         << num(lx) << "," << num(ly) << " L" << num(hx) << "," << num(hy) << " L" << num(rx) << ","
         << num(ry) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << num(width_px)
         << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n";
  }

  // Rule 10: outline, hatched separation zone, one arrow row per lane in the
  // lane's direction of traffic (lane 1 right of the centre line along angle).
  void tsas() {
    const Scenario& sc = *log_.scenario;
    if (sc.tsas.empty()) return;
    out_ << "<g id=\"tsas\">\n";
    for (const Tsa& t : sc.tsas) {
      const Vec2 along = heading_vector(t.angle_rad);
      const Vec2 left = heading_vector(t.angle_rad + 0.5 * kPi);
      polygon(t.outline(), std::string("fill=\"") + kTsaColour + "\" fill-opacity=\"0.06\" stroke=\"" +
                               kTsaColour + "\" stroke-width=\"1.4\"");
      const double half_l = 0.5 * t.length_m, half_s = 0.5 * t.separation_width_m;
      if (t.separation_width_m > 0.0) {
        const Polygon zone = {t.center_m - along * half_l - left * half_s, t.center_m + along * half_l - left * half_s,
                              t.center_m + along * half_l + left * half_s, t.center_m - along * half_l + left * half_s};
        polygon(zone, std::string("fill=\"url(#hatch)\" stroke=\"") + kTsaColour + "\" stroke-width=\"1\"");
      } else {
        polyline({t.center_m - along * half_l, t.center_m + along * half_l},
                 std::string("stroke=\"") + kTsaColour + "\" stroke-width=\"1.2\" stroke-dasharray=\"8 4\"");
      }
      const double lane_w = 0.5 * (t.width_m - t.separation_width_m);
      const double offset = half_s + 0.5 * lane_w;
      const double length_px = t.length_m * f_.px_per_m;
      const double arrow_px = std::clamp(0.15 * length_px, 6.0, 48.0);
      // One arrow per ~4 arrow lengths of lane, at most 5, at least 1.
      const int n = std::clamp(static_cast<int>(length_px / (4.0 * arrow_px)), 1, 5);
      for (int k = 0; k < n; ++k) {
        const double s = (static_cast<double>(k) + 0.5) / n - 0.5;  // in (-0.5, 0.5)
        const Vec2 on_axis = t.center_m + along * (s * t.length_m);
        arrow(on_axis - left * offset, t.angle_rad, arrow_px, kTsaColour, 1.6);
        arrow(on_axis + left * offset, t.angle_rad + kPi, arrow_px, kTsaColour, 1.6);
      }
      if (!t.name.empty()) {
        const Vec2 label = t.center_m + along * (0.5 * t.length_m);
        text(f_.sx(label.x()) + 4.0, f_.sy(label.y()) - 4.0, t.name, 11.0, kTsaColour, "start", true);
      }
    }
    out_ << "</g>\n";
  }

  void land() {
    const Scenario& sc = *log_.scenario;
    if (sc.land.empty()) return;
    out_ << "<g id=\"land\" fill=\"" << kLandFill << "\" stroke=\"" << kLandStroke
         << "\" stroke-width=\"1\" stroke-linejoin=\"round\">\n";
    for (const Polygon& p : sc.land) polygon(p, "");
    out_ << "</g>\n";
  }

  void routes() {
    out_ << "<g id=\"routes\">\n";
    for (const ShipInfo& s : ships_) {
      // The last valid one: once the goal is reached the planner publishes
      // an invalid route ("no goal"), which has nothing to draw.
      const route_t* r = log_.latest_route(s.name, true);
      if (!r || r->num_path < 2) continue;
      std::vector<Vec2> path;
      for (int32_t i = 0; i < r->num_path; ++i) path.emplace_back(r->path_x_m[i], r->path_y_m[i]);
      polyline(path,
               "stroke=\"" + s.colour + "\" stroke-width=\"1.5\" stroke-dasharray=\"7 5\" stroke-opacity=\"0.9\"");
    }
    out_ << "</g>\n";
  }

  std::string overlay_colour(const PlotOverlay& o) const {
    const ShipInfo* s = ship(o.ship);
    return s ? s->colour : std::string("#777777");
  }

  std::vector<std::pair<std::string, std::string>> overlay_labels() const {  // (label, colour)
    std::vector<std::pair<std::string, std::string>> out;
    for (const PlotOverlay& o : opt_.overlays) {
      const std::pair<std::string, std::string> l(o.label.empty() ? std::string("expected path") : o.label,
                                                  overlay_colour(o));
      if (std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
    }
    return out;
  }

  void overlays() {
    if (opt_.overlays.empty()) return;
    out_ << "<g id=\"overlays\">\n";
    for (const PlotOverlay& o : opt_.overlays)
      polyline(o.points_m, "stroke=\"" + overlay_colour(o) +
                               "\" stroke-width=\"9\" stroke-opacity=\"0.22\" stroke-linejoin=\"round\" "
                               "stroke-linecap=\"round\"");
    out_ << "</g>\n";
  }

  void hull(const ship_state_t& st, const std::string& colour, double fill_opacity, double stroke_px) {
    OrientedRect r;
    r.center_m = Vec2(st.x_m, st.y_m);
    r.heading_rad = st.heading_rad;
    r.length_m = st.length_m;
    r.beam_m = st.beam_m;
    const auto c = r.corners();
    polygon(Polygon(c.begin(), c.end()), "fill=\"" + colour + "\" fill-opacity=\"" + num(fill_opacity) +
                                             "\" stroke=\"" + colour + "\" stroke-width=\"" + num(stroke_px) + "\"");
    if (st.length_m * f_.px_per_m < opt_.tiny_hull_px) dot(st, colour, 2.6);
  }

  void dot(const ship_state_t& st, const std::string& colour, double r_px) {
    out_ << "<circle cx=\"" << num(f_.sx(st.x_m)) << "\" cy=\"" << num(f_.sy(st.y_m)) << "\" r=\"" << num(r_px)
         << "\" fill=\"" << colour << "\"/>\n";
  }

  void tracks() {
    for (const ShipInfo& s : ships_) {
      out_ << "<g id=\"ship-" << esc(s.name) << "\">\n";
      // Hulls below the track so that the track stays readable where the
      // hulls of a long, slow ship overlap; a dot marks each history point.
      for (const ship_state_t* h : s.history) hull(*h, s.colour, 0.18, 0.7);
      if (s.last) hull(*s.last, s.colour, 0.7, 1.2);
      polyline(s.track, "stroke=\"" + s.colour + "\" stroke-width=\"1.8\" stroke-linejoin=\"round\"");
      for (const ship_state_t* h : s.history) dot(*h, s.colour, 1.8);
      out_ << "</g>\n";
    }
  }

  // --at: the chosen plan (alg. 8) of each ship at the tick nearest each time.
  void plans() {
    if (opt_.plan_times_s.empty()) return;
    out_ << "<g id=\"plans\">\n";
    for (double t : opt_.plan_times_s) {
      const int idx = log_.nearest_state_index(t);
      if (idx < 0) continue;
      const world_state_t& ws = log_.world_states[static_cast<size_t>(idx)];
      for (const ship_state_t& st : ws.ships) {
        const ShipInfo* s = ship(st.name);
        if (!s) continue;
        hull(st, s->colour, 0.55, 1.5);
        text(f_.sx(st.x_m) + 7.0, f_.sy(st.y_m) + 14.0, fixed(utime_to_s(ws.utime), 1) + " s", 10.0,
             s->colour, "start", true);
        const PlannedPath* p = log_.plan_near(st.name, ws.tick);
        if (!p || p->points.empty()) continue;
        std::vector<Vec2> pts;
        if (p->points.front().t_s > 0.0) pts.emplace_back(st.x_m, st.y_m);
        for (const PlanPoint& q : p->points) pts.push_back(q.position_m);
        polyline(pts, "stroke=\"" + s->colour + "\" stroke-width=\"2.6\" stroke-dasharray=\"1.5 3\" "
                      "stroke-linecap=\"round\"");
        for (const PlanPoint& q : p->points)
          out_ << "<circle cx=\"" << num(f_.sx(q.position_m.x())) << "\" cy=\"" << num(f_.sy(q.position_m.y()))
               << "\" r=\"1.6\" fill=\"" << (p->plan_valid ? s->colour : std::string(kCollisionColour))
               << "\"/>\n";
      }
    }
    out_ << "</g>\n";
  }

  void text(double x, double y, const std::string& s, double size_px, const std::string& colour,
            const char* anchor, bool halo, bool bold = false) {
    out_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"" << num(size_px)
         << "\" fill=\"" << colour << "\" text-anchor=\"" << anchor << "\"";
    if (bold) out_ << " font-weight=\"bold\"";
    if (halo) out_ << " stroke=\"#ffffff\" stroke-width=\"3\" stroke-opacity=\"0.85\" paint-order=\"stroke\"";
    out_ << ">" << esc(s) << "</text>\n";
  }

  void start_marker(double x, double y, const std::string& colour) {
    out_ << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"5\" fill=\"#ffffff\" stroke=\""
         << colour << "\" stroke-width=\"2\"/>\n";
  }
  void goal_marker(double x, double y, const std::string& colour) {
    const double r = 6.0, c = r * 0.7071;
    out_ << "<g stroke=\"" << colour << "\" stroke-width=\"2\" fill=\"none\"><circle cx=\"" << num(x)
         << "\" cy=\"" << num(y) << "\" r=\"" << num(r) << "\"/><path d=\"M" << num(x - c) << ","
         << num(y - c) << " L" << num(x + c) << "," << num(y + c) << " M" << num(x - c) << ","
         << num(y + c) << " L" << num(x + c) << "," << num(y - c) << "\"/></g>\n";
  }
  void cross(double x, double y, double half_px, const std::string& colour) {
    out_ << "<path d=\"M" << num(x - half_px) << "," << num(y - half_px) << " L" << num(x + half_px) << ","
         << num(y + half_px) << " M" << num(x - half_px) << "," << num(y + half_px) << " L"
         << num(x + half_px) << "," << num(y - half_px) << "\" stroke=\"" << colour
         << "\" stroke-width=\"3\" stroke-linecap=\"round\"/>\n";
  }

  void markers() {
    out_ << "<g id=\"markers\">\n";
    for (const ShipInfo& s : ships_) {
      for (size_t k = 0; k < s.goals.size(); ++k) {
        const double x = f_.sx(s.goals[k].x()), y = f_.sy(s.goals[k].y());
        goal_marker(x, y, s.colour);
        if (s.goals.size() > 1) text(x + 8.0, y - 6.0, std::to_string(k + 1), 10.0, s.colour, "start", true);
      }
      if (!s.first) continue;
      const double x = f_.sx(s.first->x_m), y = f_.sy(s.first->y_m);
      start_marker(x, y, s.colour);
      text(x + 8.0, y - 8.0, s.name, 13.0, s.colour, "start", true, true);
    }
    out_ << "</g>\n";
  }

  void collisions() {
    const std::vector<CollisionRecord> cs = collisions_of(log_);
    if (cs.empty()) return;
    out_ << "<g id=\"collisions\">\n";
    for (const CollisionRecord& c : cs) {
      const double x = f_.sx(c.position_m.x()), y = f_.sy(c.position_m.y());
      cross(x, y, 8.0, kCollisionColour);
      const std::string label =
          "collision " + c.ship + (c.other.empty() ? "" : " x " + c.other) + " at " + fixed(c.t_s, 1) + " s";
      text(x + 11.0, y + 4.0, label, 12.0, kCollisionColour, "start", true, true);
    }
    out_ << "</g>\n";
  }

  void map_frame() {
    out_ << "<rect x=\"" << num(f_.left_px) << "\" y=\"" << num(f_.top_px) << "\" width=\""
         << num(f_.width_px) << "\" height=\"" << num(f_.height_px)
         << "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
  }

  // One bar: [x, x + len_px] with end ticks and a label above.
  void bar(double x, double y, double len_px, const std::string& label) {
    out_ << "<path d=\"M" << num(x) << "," << num(y - 5) << " L" << num(x) << "," << num(y) << " L"
         << num(x + len_px) << "," << num(y) << " L" << num(x + len_px) << "," << num(y - 5)
         << "\" fill=\"none\" stroke=\"#111111\" stroke-width=\"2\"/>\n";
    text(x + 0.5 * len_px, y - 7.0, label, 11.0, "#111111", "middle", false);
  }

  void scale_bar() {
    const double max_m = kScaleBarShare * f_.width_px / f_.px_per_m;
    const double metric_m = round_scale_length(max_m);
    const double nm = round_scale_length(max_m / kMetresPerNauticalMile);
    const bool with_nm = max_m >= kMetresPerNauticalMile;  // a bar of >= 1 NM fits
    const double bar_px = std::max(metric_m, with_nm ? nm * kMetresPerNauticalMile : 0.0) * f_.px_per_m;
    const double box_w = bar_px + 24.0;
    const double box_h = with_nm ? 58.0 : 32.0;
    const double x = f_.left_px + 10.0, y = f_.top_px + f_.height_px - 10.0 - box_h;
    out_ << "<g id=\"scale\"><rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"" << num(box_w)
         << "\" height=\"" << num(box_h) << "\" fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n";
    bar(x + 12.0, y + 26.0, metric_m * f_.px_per_m, length_label(metric_m));
    if (with_nm) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g NM", nm);
      bar(x + 12.0, y + 52.0, nm * kMetresPerNauticalMile * f_.px_per_m, buf);
    }
    out_ << "</g>\n";
  }

  void north_arrow() {
    const double cx = f_.left_px + f_.width_px - 26.0, top = f_.top_px + 12.0;
    out_ << "<g id=\"north\"><circle cx=\"" << num(cx) << "\" cy=\"" << num(top + 24) << "\" r=\"17\" "
         << "fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#999999\"/>"
         << "<path d=\"M" << num(cx) << "," << num(top + 10) << " L" << num(cx + 7) << "," << num(top + 36)
         << " L" << num(cx) << "," << num(top + 30) << " L" << num(cx - 7) << "," << num(top + 36)
         << " Z\" fill=\"#111111\"/>\n";
    text(cx, top + 8.0, "N", 12.0, "#111111", "middle", true, true);
    out_ << "</g>\n";
  }

  void title() {
    std::string t = opt_.title;
    if (t.empty()) t = log_.scenario && !log_.scenario->name.empty() ? log_.scenario->name : "run " + log_.run_id;
    text(kMarginPx, 26.0, t, 20.0, "#111111", "start", false, true);
    std::string sub = "run " + log_.run_id + " · " + fixed(log_.end_time_s(), 1) + " s sim time · " +
                      std::to_string(log_.world_states.size()) + " ticks · " +
                      std::to_string(ships_.size()) + " ships";
    if (log_.scenario)
      sub += " · area " + length_label(log_.scenario->area_length_m) + " x " +
             length_label(log_.scenario->area_width_m);
    if (log_.trailing_bytes > 0) sub += " · log cut off";
    text(kMarginPx, 46.0, sub, 12.0, "#444444", "start", false);
  }

  void legend() {
    const double x = legend_left_px_;
    double y = f_.top_px + 14.0;
    out_ << "<g id=\"legend\">\n";
    text(x, y, "Ships", 14.0, "#111111", "start", false, true);
    y += kLegendLinePx + 4.0;
    for (const ShipInfo& s : ships_) {
      out_ << "<line x1=\"" << num(x) << "\" y1=\"" << num(y - 4) << "\" x2=\"" << num(x + 26) << "\" y2=\""
           << num(y - 4) << "\" stroke=\"" << s.colour << "\" stroke-width=\"3\"/>\n";
      text(x + 34.0, y, s.name, 13.0, s.colour, "start", false, true);
      y += kLegendLinePx - 2.0;
      std::string detail = s.vessel_class.empty() ? std::string("(no state)")
                                                  : s.vessel_class + ", " + to_string(s.type) + ", " +
                                                        fixed(s.length_m, 0) + " x " + fixed(s.beam_m, 0) + " m";
      text(x + 34.0, y, detail, 11.0, "#333333", "start", false);
      y += kLegendLinePx + 2.0;
    }
    y += 6.0;
    text(x, y, "Symbols", 14.0, "#111111", "start", false, true);
    y += kLegendLinePx + 4.0;
    const std::string grey = "#444444";
    auto row = [&](const std::string& label) {
      text(x + 34.0, y + 4.0, label, 11.0, "#333333", "start", false);
      y += kLegendLinePx;
    };
    out_ << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 26) << "\" y2=\""
         << num(y) << "\" stroke=\"" << grey << "\" stroke-width=\"1.8\"/>\n";
    row("track (every tick)");
    {
      const double cx = x + 13.0;
      out_ << "<rect x=\"" << num(cx - 9) << "\" y=\"" << num(y - 3) << "\" width=\"18\" height=\"6\" fill=\""
           << grey << "\" fill-opacity=\"0.3\" stroke=\"" << grey << "\" stroke-width=\"0.8\"/>\n";
      row("hull every " + num(opt_.history_interval_s) + " s, true size");
    }
    out_ << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 26) << "\" y2=\""
         << num(y) << "\" stroke=\"" << grey << "\" stroke-width=\"1.8\"/><circle cx=\"" << num(x + 13)
         << "\" cy=\"" << num(y) << "\" r=\"1.8\" fill=\"" << grey << "\"/>\n";
    row("history point (every " + num(opt_.history_interval_s) + " s)");
    start_marker(x + 13.0, y, grey);
    row("start");
    goal_marker(x + 13.0, y, grey);
    row("goal / waypoint (task)");
    out_ << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 26) << "\" y2=\""
         << num(y) << "\" stroke=\"" << grey << "\" stroke-width=\"1.5\" stroke-dasharray=\"7 5\"/>\n";
    row("latest route (global planner)");
    for (const auto& [label, colour] : overlay_labels()) {
      out_ << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 26) << "\" y2=\"" << num(y)
           << "\" stroke=\"" << colour << "\" stroke-width=\"9\" stroke-opacity=\"0.22\" stroke-linecap=\"round\"/>\n";
      row(label);
    }
    if (!opt_.plan_times_s.empty()) {
      out_ << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 26) << "\" y2=\""
           << num(y) << "\" stroke=\"" << grey << "\" stroke-width=\"2.6\" stroke-dasharray=\"1.5 3\" "
           << "stroke-linecap=\"round\"/>\n";
      row("local plan at the --at times");
    }
    cross(x + 13.0, y, 6.0, kCollisionColour);
    row("collision");
    out_ << "<rect x=\"" << num(x + 2) << "\" y=\"" << num(y - 6) << "\" width=\"22\" height=\"12\" fill=\""
         << kLandFill << "\" stroke=\"" << kLandStroke << "\"/>\n";
    row("land");
    out_ << "<rect x=\"" << num(x + 2) << "\" y=\"" << num(y - 6) << "\" width=\"22\" height=\"12\" fill=\"none\" "
         << "stroke=\"" << kNavmeshColour << "\" stroke-width=\"1\"/>\n";
    std::string mesh_class;
    shown_navmesh(&mesh_class);
    row(mesh_class.empty() ? std::string("navigation mesh polygon") : "navigation mesh polygon (" + mesh_class + ")");
    out_ << "<rect x=\"" << num(x + 2) << "\" y=\"" << num(y - 6) << "\" width=\"22\" height=\"12\" "
         << "fill=\"url(#hatch)\" stroke=\"" << kTsaColour << "\"/>\n";
    row("TSA separation zone, lane arrows");
    out_ << "</g>\n";
  }

  const RunLog& log_;
  const PlotOptions& opt_;
  std::ostringstream out_;
  std::vector<ShipInfo> ships_;
  Frame f_;
  double legend_left_px_ = 0.0;
  double width_px_ = 0.0;
  double height_px_ = 0.0;
};

}  // namespace

double round_scale_length(double max_value) {
  if (!(max_value > 0.0) || !std::isfinite(max_value)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_value)));
  // Guard the decade against log10 rounding (e.g. max_value = 1000).
  double d = decade;
  if (d * 10.0 <= max_value) d *= 10.0;
  if (d > max_value) d /= 10.0;
  for (double m : {5.0, 2.0, 1.0})
    if (m * d <= max_value) return m * d;
  return d;
}

std::string render_svg(const RunLog& log, const PlotOptions& options) {
  if (!log.scenario && log.world_states.empty())
    throw std::invalid_argument(log.file + ": nothing to plot (no scenario, no world state)");
  return Plotter(log, options).render();
}

namespace {

// Round tick values covering [lo, hi]: steps of 1, 2 or 5 x 10^k, about 5 of them.
std::vector<double> linear_ticks(double lo, double hi) {
  if (!(hi > lo)) hi = lo + 1.0;
  const double step = round_scale_length((hi - lo) / 4.0);
  std::vector<double> t;
  for (double v = std::floor(lo / step) * step; v <= hi + step * tol::kCeilSlack; v += step) t.push_back(v);
  if (t.front() > lo) t.insert(t.begin(), t.front() - step);
  if (t.back() < hi) t.push_back(t.back() + step);
  return t;
}

std::string tick_label(double v) {
  char buf[32];
  if (v != 0.0 && (std::fabs(v) >= 1e6 || std::fabs(v) < 1e-3))
    std::snprintf(buf, sizeof buf, "%g", v);
  else
    std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

bool drawable(const LineChart& c, double y) { return std::isfinite(y) && (!c.log_y || y > 0.0); }

void line_chart(std::ostringstream& o, const LineChart& c, double left, double top) {
  const double ml = 70, mr = 16, mt = 34, mb = 48, legend_row = 16;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const LineSeries& s : c.series)
    for (const auto& p : s.xy) {
      if (!std::isfinite(p.first) || !drawable(c, p.second)) continue;
      x0 = std::min(x0, p.first);
      x1 = std::max(x1, p.first);
      y0 = std::min(y0, p.second);
      y1 = std::max(y1, p.second);
    }
  if (!(x0 <= x1)) throw std::invalid_argument("line chart '" + c.title + "': no drawable point");
  const std::vector<double> xt = linear_ticks(x0, x1);
  std::vector<double> yt;
  if (c.log_y) {
    for (double e = std::floor(std::log10(y0)); e <= std::ceil(std::log10(y1)) + tol::kCeilSlack; e += 1.0)
      yt.push_back(std::pow(10.0, e));
    if (yt.size() < 2) yt.push_back(yt.back() * 10.0);
  } else {
    yt = linear_ticks(std::min(0.0, y0), y1);
  }
  const double legend_h = legend_row * static_cast<double>(c.series.size());
  const double pw = c.width_px - ml - mr, ph = c.height_px - mt - mb - legend_h;
  const double xa = xt.front(), xb = xt.back();
  const double ya = c.log_y ? std::log10(yt.front()) : yt.front(), yb = c.log_y ? std::log10(yt.back()) : yt.back();
  auto sx = [&](double x) { return left + ml + (x - xa) / (xb - xa) * pw; };
  auto sy = [&](double y) { return top + mt + ph - ((c.log_y ? std::log10(y) : y) - ya) / (yb - ya) * ph; };

  o << "<g>\n<text x=\"" << num(left + ml + pw / 2) << "\" y=\"" << num(top + 20)
    << "\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">" << esc(c.title) << "</text>\n";
  for (double v : xt)
    o << "<line x1=\"" << num(sx(v)) << "\" y1=\"" << num(top + mt) << "\" x2=\"" << num(sx(v)) << "\" y2=\""
      << num(top + mt + ph) << "\" stroke=\"#e0e0e0\"/>\n<text x=\"" << num(sx(v)) << "\" y=\""
      << num(top + mt + ph + 16) << "\" text-anchor=\"middle\" font-size=\"11\">" << esc(tick_label(v)) << "</text>\n";
  for (double v : yt)
    o << "<line x1=\"" << num(left + ml) << "\" y1=\"" << num(sy(v)) << "\" x2=\"" << num(left + ml + pw) << "\" y2=\""
      << num(sy(v)) << "\" stroke=\"#e0e0e0\"/>\n<text x=\"" << num(left + ml - 6) << "\" y=\"" << num(sy(v) + 4)
      << "\" text-anchor=\"end\" font-size=\"11\">" << esc(tick_label(v)) << "</text>\n";
  o << "<rect x=\"" << num(left + ml) << "\" y=\"" << num(top + mt) << "\" width=\"" << num(pw) << "\" height=\""
    << num(ph) << "\" fill=\"none\" stroke=\"#444444\"/>\n";
  o << "<text x=\"" << num(left + ml + pw / 2) << "\" y=\"" << num(top + mt + ph + 36)
    << "\" text-anchor=\"middle\" font-size=\"12\">" << esc(c.x_label) << "</text>\n";
  const double yl_x = left + 16, yl_y = top + mt + ph / 2;
  o << "<text x=\"" << num(yl_x) << "\" y=\"" << num(yl_y) << "\" text-anchor=\"middle\" font-size=\"12\" transform=\"rotate(-90 "
    << num(yl_x) << " " << num(yl_y) << ")\">" << esc(c.y_label + (c.log_y ? " (log scale)" : "")) << "</text>\n";
  const size_t n_colours = sizeof kShipColours / sizeof kShipColours[0];
  for (size_t i = 0; i < c.series.size(); ++i) {
    const LineSeries& s = c.series[i];
    const std::string colour = kShipColours[i % n_colours];
    std::string pts;
    for (const auto& p : s.xy)
      if (std::isfinite(p.first) && drawable(c, p.second)) pts += num(sx(p.first)) + "," + num(sy(p.second)) + " ";
    if (!pts.empty()) {
      pts.pop_back();
      o << "<polyline points=\"" << pts << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
    }
    for (const auto& p : s.xy)
      if (std::isfinite(p.first) && drawable(c, p.second))
        o << "<circle cx=\"" << num(sx(p.first)) << "\" cy=\"" << num(sy(p.second)) << "\" r=\"3.5\" fill=\"" << colour
          << "\"/>\n";
    const double ly = top + mt + ph + mb + legend_row * static_cast<double>(i) + 4;
    o << "<line x1=\"" << num(left + ml) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(left + ml + 24) << "\" y2=\""
      << num(ly) << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n<text x=\"" << num(left + ml + 30)
      << "\" y=\"" << num(ly + 4) << "\" font-size=\"11\">" << esc(s.label) << "</text>\n";
  }
  o << "</g>\n";
}

}  // namespace

std::string render_line_charts(const std::vector<LineChart>& charts, const std::string& title) {
  if (charts.empty()) throw std::invalid_argument("line charts: nothing to draw");
  const double title_h = title.empty() ? 0.0 : 28.0;
  double w = 0, h = 0;
  for (const LineChart& c : charts) {
    if (!(c.width_px > 0) || !(c.height_px > 0)) throw std::invalid_argument("line chart '" + c.title + "': size must be > 0");
    w += c.width_px;
    h = std::max(h, c.height_px);
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(w) << "\" height=\"" << num(h + title_h)
    << "\" font-family=\"" << kFont << "\">\n<rect x=\"0\" y=\"0\" width=\"" << num(w) << "\" height=\""
    << num(h + title_h) << "\" fill=\"#ffffff\"/>\n";
  if (!title.empty())
    o << "<text x=\"" << num(w / 2) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">"
      << esc(title) << "</text>\n";
  double left = 0;
  for (const LineChart& c : charts) {
    line_chart(o, c, left, title_h);
    left += c.width_px;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace helmsman
