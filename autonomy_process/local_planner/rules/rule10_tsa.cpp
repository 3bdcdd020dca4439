#include "autonomy_process/local_planner/rules/rule10_tsa.h"

#include "autonomy_process/local_planner/cpa.h"
#include "autonomy_process/local_planner/rule_module.h"
#include "common/planner_params.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman {

Rule10Config Rule10Config::from_params(const std::map<std::string, double>& p) {
  Rule10Config c;
  c.through_max_angle_rad = planner_param(p, "rule10.through_max_angle_rad");
  c.join_angle_rad = planner_param(p, "rule10.join_angle_rad");
  c.go_round_ratio = planner_param(p, "rule10.go_round_ratio");
  c.attract_strength_lengths = planner_param(p, "rule10.attract_strength_lengths");
  c.repulse_lane_ratio = planner_param(p, "rule10.repulse_lane_ratio");
  c.block_strength_lengths = planner_param(p, "rule10.block_strength_lengths");
  c.approach_radii = planner_param(p, "rule10.approach_radii");
  c.end_margin_lengths = planner_param(p, "rule10.end_margin_lengths");
  c.margin_lengths = planner_param(p, "rule10.margin_lengths");
  c.margin_radii = planner_param(p, "rule10.margin_radii");
  return c;
}

TsaFrame::TsaFrame(const Tsa& tsa)
    : center(tsa.center_m),
      u(heading_vector(tsa.angle_rad)),
      n(port_vector(tsa.angle_rad)),
      half_length_m(0.5 * tsa.length_m),
      half_width_m(0.5 * tsa.width_m),
      half_separation_m(0.5 * tsa.separation_width_m),
      lane_width_m(std::max(0.0, 0.5 * (tsa.width_m - tsa.separation_width_m))) {}

bool TsaFrame::inside(const Vec2& p) const {
  const Vec2 q = local(p);
  return std::abs(q.x()) <= half_length_m && std::abs(q.y()) <= half_width_m;
}

int TsaFrame::lane_of(const Vec2& p) const {
  if (!inside(p)) return -1;
  const double l = local(p).y();
  if (l < -half_separation_m) return 1;  // right of the centre line seen along u
  if (l > half_separation_m) return 2;
  return 0;
}

const char* to_string(TsaRelation r) {
  switch (r) {
    case TsaRelation::outside: return "outside";
    case TsaRelation::partly_inside: return "partly_inside";
    case TsaRelation::inside: return "inside";
  }
  return "unknown";
}

const char* to_string(TsaAction a) {
  switch (a) {
    case TsaAction::ignore: return "ignore";
    case TsaAction::block: return "block";
    case TsaAction::through: return "through";
    case TsaAction::cross: return "cross";
    case TsaAction::go_round: return "go_round";
  }
  return "unknown";
}

namespace {

bool in_route(const Vec2& p, const NavMesh& mesh, const Route& route) {
  for (int pi : route.polygons)
    if (pi >= 0 && pi < static_cast<int>(mesh.polygons().size()) && point_in_polygon(p, mesh.polygons()[pi]))
      return true;
  return false;
}

double distance_to_rect(const Vec2& p, const Polygon& rect) {
  if (point_in_polygon(p, rect)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < rect.size(); ++i) d = std::min(d, distance_point_segment(p, rect[i], rect[(i + 1) % rect.size()]));
  return d;
}

PotentialSource directed(const char* tag, double strength, const Vec2& a, const Vec2& b) {
  PotentialSource s;
  s.kind = SourceKind::directed_line;
  s.origin = tag;
  s.strength_m = -std::abs(strength);
  s.points_m = {a, b};
  return s;
}

PotentialSource closed_multi_line(const char* tag, double strength, const Polygon& poly) {
  PotentialSource s;
  s.kind = SourceKind::multi_line;
  s.origin = tag;
  s.strength_m = strength;
  s.points_m = poly;
  s.points_m.push_back(poly.front());
  return s;
}

}  // namespace

TsaRelation tsa_route_relation(const Tsa& tsa, const NavMesh& mesh, const Route& route) {
  if (!route.valid) return TsaRelation::outside;
  const Polygon rect = tsa.outline();
  // Sample the outline (corners and 15 points per side): all in the route
  // polygons -> inside. The union of convex polygons can be concave, so a
  // sample test is the honest form; the spacing is 1/16 of a side.
  constexpr int kSamples = 16;
  int in = 0, total = 0;
  for (size_t i = 0; i < rect.size(); ++i) {
    const Vec2& a = rect[i];
    const Vec2& b = rect[(i + 1) % rect.size()];
    for (int k = 0; k < kSamples; ++k, ++total)
      if (in_route(a + (b - a) * (static_cast<double>(k) / kSamples), mesh, route)) ++in;
  }
  if (in == total) return TsaRelation::inside;
  if (in > 0) return TsaRelation::partly_inside;
  // No outline point in the route: a route polygon may still lie inside the
  // TSA or cut through it between samples.
  for (int pi : route.polygons) {
    if (pi < 0 || pi >= static_cast<int>(mesh.polygons().size())) continue;
    const Polygon& poly = mesh.polygons()[pi];
    for (size_t j = 0; j < poly.size(); ++j) {
      if (point_in_polygon(poly[j], rect)) return TsaRelation::partly_inside;
      for (size_t i = 0; i < rect.size(); ++i)
        if (segments_intersect(poly[j], poly[(j + 1) % poly.size()], rect[i], rect[(i + 1) % rect.size()]))
          return TsaRelation::partly_inside;
    }
  }
  return TsaRelation::outside;
}

std::optional<TsaPathClip> clip_path_to_tsa(const std::vector<Vec2>& path, const Tsa& tsa) {
  const TsaFrame f(tsa);
  std::optional<TsaPathClip> out;
  const auto clip_segment = [&](const Vec2& a, const Vec2& b, double& t0, double& t1) {
    // Liang-Barsky in the TSA frame (an axis-aligned rectangle there).
    const Vec2 p = f.local(a), d = f.local(b) - p;
    t0 = 0.0;
    t1 = 1.0;
    const double lo[2] = {-f.half_length_m, -f.half_width_m}, hi[2] = {f.half_length_m, f.half_width_m};
    for (int k = 0; k < 2; ++k) {
      const double pk = p[k], dk = d[k];
      if (std::abs(dk) < 1e-12) {
        if (pk < lo[k] || pk > hi[k]) return false;
        continue;
      }
      double ta = (lo[k] - pk) / dk, tb = (hi[k] - pk) / dk;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) return false;
    }
    return true;
  };
  if (path.size() == 1 && f.inside(path.front())) return TsaPathClip{path.front(), path.front(), 1};
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    double t0 = 0.0, t1 = 0.0;
    if (!clip_segment(path[i], path[i + 1], t0, t1)) continue;
    const Vec2 d = path[i + 1] - path[i];
    if (!out) out = TsaPathClip{path[i] + d * t0, path[i] + d * t1, i + 1};
    out->exit_m = path[i] + d * t1;
    out->after_exit = i + 1;
  }
  return out;
}

double path_tsa_distance(const std::vector<Vec2>& path, const Tsa& tsa) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  if (clip_path_to_tsa(path, tsa)) return 0.0;
  const Polygon rect = tsa.outline();
  double d = distance_to_rect(path.front(), rect);
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    for (size_t k = 0; k < rect.size(); ++k) {
      d = std::min(d, distance_point_segment(rect[k], path[i], path[i + 1]));
      d = std::min(d, distance_point_segment(path[i + 1], rect[k], rect[(k + 1) % rect.size()]));
    }
  }
  return d;
}

double tsa_distance(const Vec2& own_m, const Vec2& target_m, const Tsa& tsa) {
  const TsaFrame f(tsa);
  if (f.inside(own_m)) return 0.0;
  const Vec2 x = target_m - own_m;
  const Polygon rect = tsa.outline();
  if (x.norm() < 1e-9) return distance_to_rect(own_m, rect);
  const Vec2 xu = x.normalized();
  // The x-values of alg. 6: the TSA's two end points in a frame along the
  // direction to the target (> 0 ahead, < 0 behind).
  const double x1 = (f.world(-f.half_length_m, 0.0) - own_m).dot(xu);
  const double x2 = (f.world(f.half_length_m, 0.0) - own_m).dot(xu);
  if (x1 < 0.0 && x2 < 0.0) return std::min(x1, x2);
  if (x1 < 0.0 || x2 < 0.0) {
    const double mean = 0.5 * (x1 + x2);
    if (mean < 0.0) return mean;
  }
  return distance_to_rect(own_m, rect);
}

bool following_tsa_lane(const WorldView& world, double max_angle_rad) {
  if (!world.scenario) return false;
  for (const Tsa& t : world.scenario->tsas) {
    const TsaFrame f(t);
    const int lane = f.lane_of(world.own.position_m);
    if (lane < 1) continue;
    const Vec2 d = f.lane_direction(lane);
    const double a = normalize_angle(world.own.heading_rad - std::atan2(d.y(), d.x()));
    if (std::abs(a) <= max_angle_rad) return true;
  }
  return false;
}

void Rule10Tsa::add_block(const WorldView& world, const Tsa& tsa, BehaviorData& data) const {
  const double c = cfg_.block_strength_lengths * world.own.length_m;
  if (c <= 0.0) return;
  data.add(closed_multi_line(tag(), c, tsa.outline()));
}

void Rule10Tsa::add_through(const WorldView& world, const Tsa& tsa, int lane, BehaviorData& data) const {
  const TsaFrame f(tsa);
  const Vec2 own = world.own.position_m;
  // The lane's own frame: sL from its entry (0) to its exit (2 half_length)
  // along its direction of traffic, lL to the left of it; the lane lies at
  // lL in [-half_width, -half_sep], i.e. to starboard of the centre line.
  const Vec2 uL = f.lane_direction(lane);
  const Vec2 nL(-uL.y(), uL.x());
  const double len = 2.0 * f.half_length_m;
  const double l_c = -(f.half_separation_m + 0.5 * f.lane_width_m);
  auto at = [&](double s, double l) { return f.center + (s - f.half_length_m) * uL + l * nL; };
  const double s_own = (own - f.center).dot(uL) + f.half_length_m;
  const double l_own = (own - f.center).dot(nL);
  const Vec2 entry = at(0.0, l_c), exit = at(len, l_c);
  const double attract = cfg_.attract_strength_lengths * world.own.length_m;
  if (attract > 0.0) {
    Vec2 join = entry;
    if (s_own > 0.0) {
      // Alongside or inside: join the centre line ahead at join_angle
      // (rule 10(b)(iii)) instead of turning back to the entry.
      const double s_h = std::min(len, s_own + std::abs(l_own - l_c) / std::tan(cfg_.join_angle_rad));
      join = at(s_h, l_c);
    }
    if ((join - own).norm() > 1e-6) data.add(directed(tag(), attract, own, join));
    if ((exit - join).norm() > 1e-6) data.add(directed(tag(), attract, join, exit));
  }
  // Forbidden: separation zone and opposite lane, lL in [-half_sep, half_width].
  const Polygon forbidden = {at(0.0, -f.half_separation_m), at(len, -f.half_separation_m),
                             at(len, f.half_width_m), at(0.0, f.half_width_m)};
  const double c = cfg_.repulse_lane_ratio * f.lane_width_m;
  // Inside it a ring of repulsive lines would push deeper in: then only the
  // attraction towards the lane acts.
  if (c > 0.0 && !point_in_polygon(own, forbidden)) data.add(closed_multi_line(tag(), c, forbidden));
}

bool Rule10Tsa::add_crossing(const WorldView& world, const Tsa& tsa, const Vec2& goal, BehaviorData& data,
                             TsaAction* action) const {
  const TsaFrame f(tsa);
  const ShipSnapshot& own = world.own;
  const Vec2 q_own = f.local(own.position_m), q_goal = f.local(goal);
  const double margin = cfg_.end_margin_lengths * own.length_m;
  const double attract = cfg_.attract_strength_lengths * own.length_m;
  const double side_goal = q_goal.y() >= 0.0 ? 1.0 : -1.0;
  *action = TsaAction::cross;
  if (f.inside(own.position_m)) {
    // Straight across from here, to the edge on the goal's side.
    const double s = std::clamp(q_own.x(), -f.half_length_m, f.half_length_m);
    if (attract > 0.0) data.add(directed(tag(), attract, own.position_m, f.world(s, side_goal * f.half_width_m)));
    return true;
  }
  const double side_own = q_own.y() >= 0.0 ? 1.0 : -1.0;
  if (side_own == side_goal) return false;  // the track stays on one side
  // Where the intended track own -> goal meets the TSA axis.
  double t = 0.0;
  const std::optional<Vec2> p =
      line_intersection(own.position_m, goal - own.position_m, f.center, f.u, &t);
  if (!p || t <= 0.0 || t >= 1.0) return false;
  const double s_cross = f.local(*p).x();
  const auto go_round = [&] {
    *action = TsaAction::go_round;
    add_block(world, tsa, data);
    return true;
  };
  if (std::abs(s_cross) > f.half_length_m - margin) return go_round();
  const Vec2 near = f.world(s_cross, side_own * f.half_width_m);
  const Vec2 far = f.world(s_cross, -side_own * f.half_width_m);
  const double cross_len = (near - own.position_m).norm() + 2.0 * f.half_width_m + (goal - far).norm();
  double round_len = std::numeric_limits<double>::infinity();
  for (double e : {-1.0, 1.0}) {
    const Vec2 a = f.world(e * (f.half_length_m + margin), side_own * (f.half_width_m + margin));
    const Vec2 b = f.world(e * (f.half_length_m + margin), -side_own * (f.half_width_m + margin));
    round_len = std::min(round_len, (a - own.position_m).norm() + (b - a).norm() + (goal - b).norm());
  }
  // Rule 10(c): crossing is avoided as far as practicable.
  if (round_len <= cfg_.go_round_ratio * cross_len) return go_round();
  if (attract <= 0.0) return true;
  const double omega = std::max(own_class_or_default(world).omega_max_radps, 1e-6);
  const double approach = cfg_.approach_radii * std::max(std::abs(own.speed_mps) / omega, own.length_m);
  if (std::abs(q_own.y()) - f.half_width_m > approach) {
    const Vec2 pre = f.world(s_cross, side_own * (f.half_width_m + approach));
    data.add(directed(tag(), attract, own.position_m, pre));
    data.add(directed(tag(), attract, pre, far));
  } else {
    const double s = std::clamp(q_own.x(), -f.half_length_m + margin, f.half_length_m - margin);
    data.add(directed(tag(), attract, own.position_m, f.world(s, -side_own * f.half_width_m)));
  }
  return true;
}

double Rule10Tsa::margin_m(const WorldView& world) const {
  const VesselClass& cls = own_class_or_default(world);
  const double radius = cls.omega_max_radps > 1e-9 ? cls.v_max_mps / cls.omega_max_radps : 0.0;
  return cfg_.margin_lengths * world.own.length_m + cfg_.margin_radii * radius;
}

void Rule10Tsa::process(const WorldView& world, BehaviorData& data) {
  decisions_.clear();
  if (!world.scenario || !world.navmesh || !world.route || !world.route->valid) return;
  const std::optional<Vec2> tgt = next_target(world);
  if (!tgt) return;
  const Vec2 goal = world.goal_m ? *world.goal_m : world.route->goal_m;
  const std::vector<Vec2> path = intended_path(world);
  const double margin = margin_m(world);
  std::vector<std::optional<TsaPathClip>> clips;
  int best = -1;
  for (size_t i = 0; i < world.scenario->tsas.size(); ++i) {
    const Tsa& tsa = world.scenario->tsas[i];
    TsaDecision d;
    d.tsa_index = static_cast<int>(i);
    d.relation = tsa_route_relation(tsa, *world.navmesh, *world.route);
    const bool own_inside = TsaFrame(tsa).inside(world.own.position_m);
    clips.push_back(clip_path_to_tsa(path, tsa));
    d.on_path = own_inside || clips.back().has_value();
    d.path_distance_m = d.on_path ? 0.0 : path_tsa_distance(path, tsa);
    if (own_inside && d.relation == TsaRelation::outside) d.relation = TsaRelation::partly_inside;
    if (d.relation == TsaRelation::outside) {
      d.action = TsaAction::ignore;
    } else if (!d.on_path) {
      // Not on the way: of no concern, unless own passes close (10(h)).
      d.action = d.path_distance_m <= margin ? TsaAction::block : TsaAction::ignore;
    } else if (d.relation == TsaRelation::partly_inside && !own_inside) {
      d.action = TsaAction::block;
    } else {
      d.distance_m = own_inside ? 0.0 : tsa_distance(world.own.position_m, *tgt, tsa);
      if (d.distance_m < 0.0) {
        d.action = TsaAction::block;
      } else if (best < 0 || d.distance_m < decisions_[best].distance_m) {
        best = static_cast<int>(decisions_.size());
      }
    }
    decisions_.push_back(d);
  }
  for (const TsaDecision& d : decisions_)
    if (d.action == TsaAction::block) add_block(world, world.scenario->tsas[d.tsa_index], data);
  if (best < 0) return;
  TsaDecision& d = decisions_[best];
  const Tsa& tsa = world.scenario->tsas[d.tsa_index];
  const TsaFrame f(tsa);
  // The intended direction through the TSA: where the path enters to where
  // it leaves it (own -> goal when the path is only own inside it).
  const std::optional<TsaPathClip>& clip = clips[d.tsa_index];
  Vec2 dir = goal - world.own.position_m;
  Vec2 beyond = goal;
  if (clip && (clip->exit_m - clip->entry_m).norm() > 1e-6) {
    dir = clip->exit_m - clip->entry_m;
    if (clip->after_exit < path.size()) beyond = path[clip->after_exit];
  }
  if (dir.norm() < 1e-6) return;
  const double c = dir.normalized().dot(f.u);
  if (std::abs(c) >= std::cos(cfg_.through_max_angle_rad)) {
    d.action = TsaAction::through;
    d.lane = c > 0.0 ? 1 : 2;
    add_through(world, tsa, d.lane, data);
    return;
  }
  TsaAction a = TsaAction::ignore;
  if (add_crossing(world, tsa, beyond, data, &a)) d.action = a;
}

}  // namespace helmsman
