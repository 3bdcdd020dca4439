#include "autonomy_process/local_planner/rules/rule10_tsa.h"

#include "autonomy_process/local_planner/cpa.h"
#include "autonomy_process/local_planner/rule_module.h"
#include "autonomy_process/planner_params.h"
#include "common/geometry_tolerances.h"
#include "autonomy_process/local_planner/planning_tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helmsman {

Rule10Config Rule10Config::from_params(const std::map<std::string, double>& p) {
  Rule10Config c = read_params<Rule10Config>(p);
  c.stopped_mps = read_params<SituationConfig>(p).v_stopped_mps;  // declared by SituationConfig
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

namespace {

// The TSA rectangle against a region given by a point test and its convex
// polygons: outline samples (corners and 15 points per side) all in ->
// inside. The union of convex polygons can be concave, so a sample test is
// the honest form; the spacing is 1/16 of a side. No sample in: a polygon
// may still lie inside the TSA or cut through it between samples.
template <typename In>
TsaRelation relation_to(const Tsa& tsa, const In& in_region, const std::vector<const Polygon*>& polys) {
  const Polygon rect = tsa.outline();
  constexpr int kSamples = 16;
  int in = 0, total = 0;
  for (size_t i = 0; i < rect.size(); ++i) {
    const Vec2& a = rect[i];
    const Vec2& b = rect[(i + 1) % rect.size()];
    for (int k = 0; k < kSamples; ++k, ++total)
      if (in_region(a + (b - a) * (static_cast<double>(k) / kSamples))) ++in;
  }
  if (in == total) return TsaRelation::inside;
  if (in > 0) return TsaRelation::partly_inside;
  for (const Polygon* poly : polys) {
    for (size_t j = 0; j < poly->size(); ++j) {
      if (point_in_polygon((*poly)[j], rect)) return TsaRelation::partly_inside;
      for (size_t i = 0; i < rect.size(); ++i)
        if (segments_intersect((*poly)[j], (*poly)[(j + 1) % poly->size()], rect[i], rect[(i + 1) % rect.size()]))
          return TsaRelation::partly_inside;
    }
  }
  return TsaRelation::outside;
}

}  // namespace

TsaRelation tsa_route_relation(const Tsa& tsa, const NavMesh& mesh, const Route& route) {
  if (!route.valid) return TsaRelation::outside;
  std::vector<const Polygon*> polys;
  for (int pi : route.polygons)
    if (pi >= 0 && pi < static_cast<int>(mesh.polygons().size())) polys.push_back(&mesh.polygons()[pi]);
  return relation_to(tsa, [&](const Vec2& p) { return in_route(p, mesh, route); }, polys);
}

TsaRelation tsa_mesh_relation(const Tsa& tsa, const NavMesh& mesh) {
  if (mesh.empty()) return TsaRelation::outside;
  std::vector<const Polygon*> polys;
  for (const Polygon& p : mesh.polygons()) polys.push_back(&p);
  return relation_to(tsa, [&](const Vec2& p) { return mesh.locate(p) >= 0; }, polys);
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
      if (std::abs(dk) < tol::kSlab_m) {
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
  if (x.norm() < tol::kLength_m) return distance_to_rect(own_m, rect);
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

Rule10Tsa::ThroughLegs Rule10Tsa::through_legs(const WorldView& world, const Tsa& tsa, int lane,
                                               const Vec2& beyond) const {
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
  auto s_of = [&](const Vec2& p) { return (p - f.center).dot(uL) + f.half_length_m; };
  auto l_of = [&](const Vec2& p) { return (p - f.center).dot(nL); };
  const double tan_join = std::tan(cfg_.join_angle_rad);
  const double s_own = s_of(own);
  ThroughLegs legs;
  // Alongside or inside: join the centre line ahead at join_angle (rule
  // 10(b)(iii)) instead of turning back to the entry.
  // Leave at the end, or, for a target beside the lane, from the side at
  // join_angle so as to reach it (10(b)(iii)), not past it to the end.
  // The turn out takes r tan(join_angle / 2) before the leg's start (the
  // tangent of its fillet), r the turning radius at full speed.
  const VesselClass& cls = own_class_or_default(world);
  const double r = cfg_.approach_radii *
                   std::max(cls.omega_max_radps > tol::kRateFloor_radps ? cls.v_max_mps / cls.omega_max_radps : 0.0, world.own.length_m);
  double s_exit = len;
  const double s_b = s_of(beyond);
  if (s_b < len)
    s_exit = std::clamp(s_b - std::abs(l_of(beyond) - l_c) / tan_join - r * std::tan(0.5 * cfg_.join_angle_rad), 0.0,
                        len);
  // Past that point own is leaving (towards the target): no pull back.
  legs.leaving = s_own >= s_exit;
  legs.before_entry = s_own <= 0.0;
  const double dl_own = l_of(own) - l_c;
  double s_join = 0.0;
  if (s_own > 0.0) {
    s_join = s_own + std::abs(dl_own) / tan_join;
  } else {
    // Before the entry: joined at the end, in line with the lane. From far
    // off to the side the last leg comes in at join_angle through a point
    // one turning radius (at full speed) before the entry, so that the ship
    // is lined up within join_angle when it enters (a direct line to the
    // entry would enter at the angle of approach).
    const Vec2 to_entry = at(0.0, l_c) - own;
    const double n = to_entry.norm();
    if (n > tol::kPoint_m && to_entry.dot(uL) < n * std::cos(cfg_.join_angle_rad)) {
      const double side = dl_own >= 0.0 ? 1.0 : -1.0;
      const Vec2 pre = at(0.0, l_c) - (uL * std::cos(cfg_.join_angle_rad) + nL * (side * std::sin(cfg_.join_angle_rad))) * r;
      if (s_of(pre) > s_own + tol::kPoint_m) {
        legs.pre_m = pre;
      } else {
        // Beside the entry already: join from the side at join_angle.
        s_join = std::max(0.0, s_own + std::abs(dl_own) / tan_join);
      }
    }
  }
  s_join = std::min(s_exit, s_join);
  legs.join_m = at(s_join, l_c);
  legs.exit_m = at(std::max(s_exit, s_join), l_c);
  return legs;
}

void Rule10Tsa::add_through(const WorldView& world, const Tsa& tsa, int lane, const Vec2& beyond,
                            BehaviorData& data) const {
  const TsaFrame f(tsa);
  const Vec2 own = world.own.position_m;
  const Vec2 uL = f.lane_direction(lane);
  const Vec2 nL(-uL.y(), uL.x());
  const double len = 2.0 * f.half_length_m;
  auto at = [&](double s, double l) { return f.center + (s - f.half_length_m) * uL + l * nL; };
  const ThroughLegs legs = through_legs(world, tsa, lane, beyond);
  const double attract = cfg_.attract_strength_lengths * world.own.length_m;
  if (attract > 0.0 && !legs.leaving) {
    Vec2 from = own;
    if (legs.pre_m) {
      data.add(directed(tag(), attract, own, *legs.pre_m));
      from = *legs.pre_m;
    }
    if ((legs.join_m - from).norm() > tol::kPoint_m) data.add(directed(tag(), attract, from, legs.join_m));
    if ((legs.exit_m - legs.join_m).norm() > tol::kPoint_m) data.add(directed(tag(), attract, legs.join_m, legs.exit_m));
  }
  // Forbidden: separation zone and opposite lane, lL in [-half_sep, half_width].
  const Polygon forbidden = {at(0.0, -f.half_separation_m), at(len, -f.half_separation_m),
                             at(len, f.half_width_m), at(0.0, f.half_width_m)};
  const double c = cfg_.repulse_lane_ratio * f.lane_width_m;
  // Inside it a ring of repulsive lines would push deeper in: then only the
  // attraction towards the lane acts.
  if (c > 0.0 && !point_in_polygon(own, forbidden)) data.add(closed_multi_line(tag(), c, forbidden));
}

bool Rule10Tsa::obstructed(const WorldView& world, const Tsa& tsa, int lane, const ThroughLegs& legs) const {
  const TsaFrame f(tsa);
  const Vec2 uL = f.lane_direction(lane);
  const ShipSnapshot& own = world.own;
  for (const ShipSnapshot& o : world.others) {
    if (o.name == own.name) continue;
    // Traffic proceeding in the lane's direction is not in the way (it is
    // followed, rule 13 if overtaken); anything else near the way in is.
    const bool with_flow = std::abs(o.speed_mps) >= cfg_.stopped_mps &&
                           heading_vector(o.heading_rad).dot(uL) >= std::cos(cfg_.through_max_angle_rad);
    if (with_flow) continue;
    const double limit = cfg_.obstruction_sizes * (ship_size_m(own) + ship_size_m(o));
    const Vec2 from = legs.pre_m ? *legs.pre_m : own.position_m;
    double d = std::min(distance_point_segment(o.position_m, from, legs.join_m),
                        distance_point_segment(o.position_m, legs.join_m, legs.exit_m));
    if (legs.pre_m) d = std::min(d, distance_point_segment(o.position_m, own.position_m, *legs.pre_m));
    if (d < limit) return true;
  }
  return false;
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
  const double omega = std::max(own_class_or_default(world).omega_max_radps, tol::kApproachRateFloor_radps);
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
  const double radius = cls.omega_max_radps > tol::kRateFloor_radps ? cls.v_max_mps / cls.omega_max_radps : 0.0;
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
    // Navigable water, not only the route's polygons: a generated mesh
    // splits a TSA among polygons the route does not visit.
    d.relation = tsa_mesh_relation(tsa, *world.navmesh);
    const bool own_inside = TsaFrame(tsa).inside(world.own.position_m);
    clips.push_back(clip_path_to_tsa(path, tsa));
    d.on_path = own_inside || clips.back().has_value();
    d.path_distance_m = d.on_path ? 0.0 : path_tsa_distance(path, tsa);
    if (own_inside && d.relation == TsaRelation::outside) d.relation = TsaRelation::partly_inside;
    if (d.relation == TsaRelation::outside || d.path_distance_m > margin) {
      d.action = TsaAction::ignore;  // not in the water, or not on the way
    } else if (d.relation == TsaRelation::partly_inside && !own_inside) {
      d.action = TsaAction::block;
    } else {
      d.distance_m = own_inside ? 0.0 : tsa_distance(world.own.position_m, *tgt, tsa);
      if (d.distance_m < 0.0) {
        // Behind the ship: blocked when the path would lead back into it;
        // one only close by (e.g. just left) is of no concern, and a block
        // would push the ship off a goal beside it.
        d.action = d.on_path ? TsaAction::block : TsaAction::ignore;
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
  // it leaves it; own -> goal when the path only passes close by.
  const std::optional<TsaPathClip>& clip = clips[d.tsa_index];
  Vec2 dir = goal - world.own.position_m;
  Vec2 beyond = goal;
  if (clip && (clip->exit_m - clip->entry_m).norm() > tol::kPoint_m) {
    dir = clip->exit_m - clip->entry_m;
    if (clip->after_exit < path.size()) beyond = path[clip->after_exit];
  }
  if (dir.norm() < tol::kPoint_m) return;
  const double c = dir.normalized().dot(f.u);
  if (std::abs(c) >= std::cos(cfg_.through_max_angle_rad)) {
    const int lane = c > 0.0 ? 1 : 2;
    // A lane that is only close to the path is joined by choice (the thesis
    // prefers using a TSA to passing it), at its entry: not when its way in
    // is obstructed, and not by a ship already alongside it. Then it is
    // passed on the path, which keeps clear of it (10(h)); the thesis found
    // that by backtracking (ch. 5.1.13).
    const ThroughLegs legs = through_legs(world, tsa, lane, beyond);
    const auto began = joining_.find(d.tsa_index);
    const bool joining = began != joining_.end() && (began->second - goal).norm() < tol::kPoint_m;
    if (!d.on_path && ((!legs.before_entry && !joining) || obstructed(world, tsa, lane, legs))) {
      // Own's path keeps clear of it already (10(h)); a block's field would
      // only push the ship off its path (and off a goal beside the TSA).
      d.action = TsaAction::ignore;
      joining_.erase(d.tsa_index);
      return;
    }
    if (!d.on_path) joining_[d.tsa_index] = goal;
    d.action = TsaAction::through;
    d.lane = lane;
    add_through(world, tsa, d.lane, beyond, data);
    return;
  }
  TsaAction a = TsaAction::ignore;
  // Passing close by at an angle without crossing: the path keeps clear.
  if (add_crossing(world, tsa, beyond, data, &a)) d.action = a;
}

}  // namespace helmsman
