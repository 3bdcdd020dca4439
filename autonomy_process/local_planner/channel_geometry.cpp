#include "autonomy_process/local_planner/channel_geometry.h"

#include "autonomy_process/local_planner/cpa.h"
#include "common/geometry_tolerances.h"
#include "autonomy_process/planner_params.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman {

ChannelConfig ChannelConfig::from_params(const std::map<std::string, double>& p) {
  return read_params<ChannelConfig>(p);
}

std::optional<std::pair<Vec2, Vec2>> polygon_chord(const Polygon& poly, const Vec2& p_m, const Vec2& dir) {
  if (poly.size() < 3 || dir.norm() <= 0.0) return std::nullopt;
  const Vec2 d = dir.normalized();
  double t_min = std::numeric_limits<double>::infinity();
  double t_max = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    double t = 0.0, u = 0.0;
    if (!line_intersection(p_m, d, a, b - a, &t, &u)) continue;
    if (u < -tol::kSegmentParam || u > 1.0 + tol::kSegmentParam) continue;
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
  }
  if (!(t_max > t_min)) return std::nullopt;
  return std::make_pair(p_m + t_min * d, p_m + t_max * d);
}

double polygon_width_across(const Polygon& poly, const Vec2& from_m, const Vec2& to_m) {
  const Vec2 x = to_m - from_m;
  if (poly.size() < 3 || x.norm() <= 0.0) return 0.0;
  const Vec2 u = x.normalized();
  const Vec2 across(-u.y(), u.x());  // to the left of x_out
  size_t left = 0, right = 0;
  for (size_t i = 1; i < poly.size(); ++i) {
    if (cross(u, poly[i] - from_m) > cross(u, poly[left] - from_m)) left = i;
    if (cross(u, poly[i] - from_m) < cross(u, poly[right] - from_m)) right = i;
  }
  double w = 0.0;
  for (size_t v : {left, right}) {
    const auto c = polygon_chord(poly, poly[v], across);
    if (c) w = std::max(w, (c->second - c->first).norm());
  }
  return w;
}

namespace {

// Stand-in for a missing gate: the chord through p perpendicular to the
// direction of travel `travel`; left end = the one to port of travel.
bool chord_gate(const Polygon& poly, const Vec2& p, const Vec2& travel, Vec2* left, Vec2* center,
                double* width) {
  if (travel.norm() <= tol::kLength_m) return false;
  const Vec2 u = travel.normalized();
  const auto c = polygon_chord(poly, p, Vec2(-u.y(), u.x()));  // ordered right -> left
  if (!c) return false;
  *left = c->second;
  *center = 0.5 * (c->first + c->second);
  *width = (c->second - c->first).norm();
  return true;
}

}  // namespace

std::optional<WaterChord> water_chord(const NavMesh& mesh, const Vec2& p_m, const Vec2& travel,
                                     double max_tilt_rad, int tilt_steps) {
  if (!(travel.norm() > tol::kLength_m)) return std::nullopt;
  const Vec2 u = travel.normalized();
  std::optional<WaterChord> best;
  const int n = std::max(0, tilt_steps);
  for (int k = -n; k <= n; ++k) {
    const double a = n > 0 ? max_tilt_rad * k / n : 0.0;
    // Port of travel, tilted by a.
    const Vec2 port(-std::sin(a) * u.x() - std::cos(a) * u.y(), -std::sin(a) * u.y() + std::cos(a) * u.x());
    const double to_port = mesh.water_extent_m(p_m, port);
    const double to_starboard = mesh.water_extent_m(p_m, -port);
    if (to_port < 0.0 || to_starboard < 0.0) return std::nullopt;
    // Strictly shorter only: the untilted chord wins ties (k = 0 comes
    // after the negative tilts, so compare with a margin of its own).
    const double w = to_port + to_starboard;
    if (best && !(w < best->width_m * (1.0 - tol::kRelativeTie)) && !(k == 0 && w <= best->width_m * (1.0 + tol::kRelativeTie))) continue;
    WaterChord c;
    c.left_m = p_m + to_port * port;
    c.center_m = p_m + 0.5 * (to_port - to_starboard) * port;
    c.width_m = w;
    best = c;
  }
  return best;
}

namespace {

// Section of route polygon i; none when the polygon index is out of the
// mesh. Only section 0 reads own_m (its missing in-gate, and with a
// single polygon the goal chord's direction too).
std::optional<ChannelSection> channel_section(const NavMesh& mesh, const Route& route, int i, const Vec2& own_m,
                                              double own_length_m, const ChannelConfig& cfg) {
  const int n = static_cast<int>(route.polygons.size());
  const double gate_max = cfg.gate_max_lengths * own_length_m;
  const double poly_max = cfg.poly_max_lengths * own_length_m;
  const int pi = route.polygons[i];
  if (pi < 0 || pi >= static_cast<int>(mesh.polygons().size())) return std::nullopt;
  const Polygon& poly = mesh.polygons()[pi];
  ChannelSection s;
  s.route_index = i;
  bool ok = true;
  if (i < n - 1 && i < static_cast<int>(route.gates.size())) {
    const Gate& g = route.gates[i];
    s.out_left_m = g.a_m;
    s.out_center_m = g.midpoint();
    s.out_width_m = g.width_m();
  }
  if (i > 0 && i - 1 < static_cast<int>(route.gates.size())) {
    const Gate& g = route.gates[i - 1];
    s.in_left_m = g.a_m;
    s.in_center_m = g.midpoint();
    s.in_width_m = g.width_m();
  }
  const bool has_in = i > 0, has_out = i < n - 1;
  // Missing gates: the chord through own position (first polygon) and
  // through the goal (last polygon), across the direction of travel.
  if (!has_in) {
    // Across the out-gate's forward normal (a_m is its left end seen along
    // travel): own -> out-gate centre would tilt the chord ever more as
    // own nears the gate, and with it the line and its range (measured
    // at the end of the channel of case 5.1.4).
    Vec2 travel = route.goal_m - own_m;
    if (has_out) {
      const Vec2 right = route.gates[i].b_m - route.gates[i].a_m;
      travel = Vec2(-right.y(), right.x());
    }
    ok = chord_gate(poly, own_m, travel, &s.in_left_m, &s.in_center_m, &s.in_width_m);
  }
  if (ok && !has_out)
    ok = chord_gate(poly, route.goal_m, route.goal_m - s.in_center_m, &s.out_left_m, &s.out_center_m,
                    &s.out_width_m);
  if (ok && cfg.measure_water) {
    // The water, not the polygon: across the direction of travel through
    // both gate centres and halfway between them, out to the first edge
    // that is no gate. A mesh cut finer than the water (a Steiner grid,
    // fans) then still sees open water as open.
    const Vec2 travel = s.out_center_m - s.in_center_m;
    const double tilt = cfg.chord_max_tilt_rad;
    const int steps = cfg.chord_tilt_steps;
    const auto w_in = water_chord(mesh, s.in_center_m, travel, tilt, steps);
    const auto w_out = water_chord(mesh, s.out_center_m, travel, tilt, steps);
    const auto w_mid = water_chord(mesh, 0.5 * (s.in_center_m + s.out_center_m), travel, tilt, steps);
    ok = w_in && w_out && w_mid;
    if (ok) {
      s.in_left_m = w_in->left_m;
      s.in_center_m = w_in->center_m;
      s.in_width_m = w_in->width_m;
      s.out_left_m = w_out->left_m;
      s.out_center_m = w_out->center_m;
      s.out_width_m = w_out->width_m;
      s.width_m = std::max({w_in->width_m, w_mid->width_m, w_out->width_m});
    }
  } else if (ok) {
    s.width_m = polygon_width_across(poly, s.in_center_m, s.out_center_m);
  }
  if (ok)
    s.narrow = s.in_width_m < gate_max && s.out_width_m < gate_max && s.width_m > 0.0 && s.width_m < poly_max;
  return s;
}

bool same_gate(const Gate& a, const Gate& b) {
  return a.a_m == b.a_m && a.b_m == b.b_m && a.polygon_a == b.polygon_a && a.polygon_b == b.polygon_b;
}

}  // namespace

bool operator==(const ChannelConfig& a, const ChannelConfig& b) {
  return a.gate_max_lengths == b.gate_max_lengths && a.poly_max_lengths == b.poly_max_lengths &&
         a.measure_water == b.measure_water && a.chord_max_tilt_rad == b.chord_max_tilt_rad &&
         a.chord_tilt_steps == b.chord_tilt_steps;
}

std::vector<ChannelSection> channel_sections(const NavMesh& mesh, const Route& route, const Vec2& own_m,
                                             double own_length_m, const ChannelConfig& cfg) {
  std::vector<ChannelSection> out;
  if (!route.valid || route.polygons.empty()) return out;
  const int n = static_cast<int>(route.polygons.size());
  for (int i = 0; i < n; ++i)
    if (auto s = channel_section(mesh, route, i, own_m, own_length_m, cfg)) out.push_back(*s);
  return out;
}

bool ChannelSectionCache::Entry::same_route(const NavMesh& m, const Route& r) const {
  if (mesh != &m || route.valid != r.valid || route.goal_m != r.goal_m || route.polygons != r.polygons ||
      route.gates.size() != r.gates.size())
    return false;
  for (size_t i = 0; i < r.gates.size(); ++i)
    if (!same_gate(route.gates[i], r.gates[i])) return false;
  return true;
}

const std::vector<ChannelSection>& ChannelSectionCache::sections(const NavMesh& mesh, const Route& route,
                                                                 const Vec2& own_m, double own_length_m,
                                                                 const ChannelConfig& cfg) {
  Entry* e = nullptr;
  for (Entry& x : entries_)
    if (x.cfg == cfg && x.own_length_m == own_length_m) e = &x;
  if (!e) {
    if (entries_.size() >= kMaxEntries) entries_.erase(entries_.begin());
    entries_.emplace_back();
    e = &entries_.back();
    e->cfg = cfg;
    e->own_length_m = own_length_m;
  }
  if (!e->route_built || !e->same_route(mesh, route)) {
    ++stats_.route_builds;
    e->mesh = &mesh;
    e->route.valid = route.valid;
    e->route.goal_m = route.goal_m;
    e->route.polygons = route.polygons;
    e->route.gates = route.gates;
    e->sections.clear();
    e->head_present = false;
    if (route.valid && !route.polygons.empty()) {
      // Section 0 is a placeholder until the position is known.
      const int p0 = route.polygons[0];
      e->head_present = p0 >= 0 && p0 < static_cast<int>(mesh.polygons().size());
      if (e->head_present) e->sections.emplace_back();
      for (int i = 1; i < static_cast<int>(route.polygons.size()); ++i)
        if (auto s = channel_section(mesh, route, i, own_m, own_length_m, cfg)) e->sections.push_back(*s);
    }
    e->route_built = true;
    e->head_built = false;
  }
  if (e->head_present && (!e->head_built || e->own_m != own_m)) {
    ++stats_.head_builds;
    e->sections[0] = *channel_section(mesh, route, 0, own_m, own_length_m, cfg);
    e->own_m = own_m;
    e->head_built = true;
  } else {
    ++stats_.hits;
  }
  return e->sections;
}

std::vector<ChannelSection> channel_sections(const WorldView& world, const ChannelConfig& cfg) {
  if (!world.navmesh || !world.route) return {};
  if (world.channel_cache)
    return world.channel_cache->sections(*world.navmesh, *world.route, world.own.position_m, world.own.length_m,
                                         cfg);
  return channel_sections(*world.navmesh, *world.route, world.own.position_m, world.own.length_m, cfg);
}

bool in_narrow_channel(const WorldView& world, const ChannelConfig& cfg) {
  if (!world.navmesh || !world.route || !world.route->valid) return false;
  const std::vector<ChannelSection> secs = channel_sections(world, cfg);
  for (const ChannelSection& s : secs) {
    const Polygon& poly = world.navmesh->polygons()[world.route->polygons[s.route_index]];
    if (point_in_polygon(world.own.position_m, poly)) return s.narrow;
  }
  return false;
}

}  // namespace helmsman
