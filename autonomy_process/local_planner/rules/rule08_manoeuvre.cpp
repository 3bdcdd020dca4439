#include "autonomy_process/local_planner/rules/rule08_manoeuvre.h"

#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/planning_tolerances.h"
#include "common/geometry_tolerances.h"

#include <algorithm>
#include <cmath>

namespace helmsman {

Rule08Config Rule08Config::from_params(const std::map<std::string, double>& p) {
  return read_params<Rule08Config>(p);
}

namespace {

// A ship as the prediction moves it: its give-way line (SPEC, l_pot = c
// l_other) at constant velocity.
struct Track {
  Vec2 p0 = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  Vec2 dir = Vec2::UnitX();
  double half_m = 0.0;
  double required_m = 1.0;
  int demand = -1;   // index into the demands, -1 for another ship
  int other = -1;    // index into `others`
  bool astern = false;
  bool reciprocal = false;  // a mutual demand's other back on the reciprocal of the base course
};

Track make_track(const ShipSnapshot& s, const Vec2& vel, double heading_rad, double required_m,
                 const SituationConfig& sc) {
  Track t;
  t.p0 = s.position_m;
  t.vel = vel;
  t.dir = heading_vector(heading_rad);
  t.half_m = 0.5 * sc.give_way_line_factor * s.length_m;
  t.required_m = std::max(required_m, tol::kDistanceFloor_m);
  return t;
}

bool hull_in(const std::vector<const Polygon*>& polys, const Vec2& c, double psi, double length, double beam) {
  const OrientedRect hull{c, psi, length, beam};
  for (const Vec2& q : hull.corners()) {
    bool in = false;
    for (const Polygon* p : polys)
      if (point_in_polygon(q, *p)) {
        in = true;
        break;
      }
    if (!in) return false;
  }
  return true;
}

double course_to_target(const WorldView& world) {
  const std::optional<Vec2> tgt = next_target(world);
  if (!tgt) return world.own.heading_rad;
  const Vec2 d = *tgt - world.own.position_m;
  return d.norm() > tol::kDistanceFloor_m ? std::atan2(d.y(), d.x()) : world.own.heading_rad;
}

// True when own at p, steering `course` at speed v from now on, passes the
// tracks of every demand at resume_m and not ahead of those it must pass
// astern of (straight lines, constant velocities: the CPA of eq. 4.13-4.16).
bool course_passes(const Vec2& p, double course, double v, const std::vector<Track>& tracks, double t,
                   const std::vector<double>& resume_m) {
  const Vec2 v_own = heading_vector(course) * v;
  for (const Track& tr : tracks) {
    if (tr.demand < 0) continue;
    const Vec2 q = tr.p0 + tr.vel * t;
    // The distance to the give-way line is at least the CPA of the centres
    // less half the line.
    const Cpa c = compute_cpa(p, v_own, q, tr.vel);
    const double d = c.t_cpa_s > 0.0 ? c.d_cpa_m : (p - q).norm();
    if (d - tr.half_m < resume_m[tr.demand]) return false;
    if (tr.astern) {
      // Where own's new track crosses the other's track line: ahead of it?
      const double den = cross(tr.dir, v_own);
      if (std::abs(den) > tol::kParallelRate_mps) {
        const double s = -cross(tr.dir, p - q) / den;
        if (s > 0.0 && (p + v_own * s - q - tr.vel * s).dot(tr.dir) > 0.0) return false;
      }
    }
  }
  return true;
}

// True when own at p (heading psi, velocity v_own) may turn for its target
// on `course` at v_to as the give-way situations with a ship it must pass
// astern of would end then (past_and_clear): each such range no longer
// closes, is free_m or more, and the way back through the turn at
// omega_max keeps free_m. (Not asked for the others: an overtaking ends
// also once she is left behind, which this does not model; asked of
// them, case 5.1.8 slowed to 3 m/s behind her and missed its goal.) The
// prediction turned for the target while the range still closed (own
// beside a faster ship converging at a fine angle) and the course to the
// target alone passed at d_pass: in thesis-m3-04 it freed own at 120 s, the
// situation ended at 142 s, when the range stopped closing, and the 95 deg
// leg cost ~145 s, not the 96.5 s predicted (155 s now). (A mutual
// demand's track on the reciprocal of the base course is a what-if of her
// turning back, not a ship whose range the situation's end tests:
// course_passes alone weighs it.)
bool past_and_clear_at(const Vec2& p, double psi, const Vec2& v_own, double course, double v_to, double omega,
                       const std::vector<Track>& tracks, double t, const std::vector<double>& free_m) {
  const Vec2 v_back = heading_vector(course) * v_to;
  for (const Track& tr : tracks) {
    if (tr.demand < 0 || tr.reciprocal || !tr.astern) continue;
    const Vec2 q = tr.p0 + tr.vel * t;
    if (range_rate_mps(p, v_own, q, tr.vel) < -kApproachingRate_mps) return false;
    if ((p - q).norm() < free_m[tr.demand]) return false;
    if (closest_on_turn_m(p, psi, omega, v_back, v_to, q, tr.vel) < free_m[tr.demand]) return false;
  }
  return true;
}

// True when own at p (velocity v_own) at time t is held off its target by a
// ship it must pass astern of: the target lies beyond her track, own is
// ahead of her along it and no slower than she along her course. Then she
// never crosses ahead of own, and every course to the target crosses ahead
// of her: the way is not free while own holds on so (it has to slow down or
// turn round her stern).
bool held_ahead_of_her(const Vec2& p, const Vec2& v_own, const Vec2& target, const std::vector<Track>& tracks,
                       double t) {
  return std::any_of(tracks.begin(), tracks.end(), [&](const Track& tr) {
    if (tr.demand < 0 || tr.reciprocal || !tr.astern) return false;
    const Vec2 q = tr.p0 + tr.vel * t;
    const bool beyond = cross(tr.dir, p - q) * cross(tr.dir, target - q) < 0.0;
    return beyond && (p - q).dot(tr.dir) > 0.0 && v_own.dot(tr.dir) >= tr.vel.norm();
  });
}

// The ships the prediction moves: each demand (a mutual one also on the
// reciprocal of the base course), then the other ships.
std::vector<Track> leg_tracks(const std::vector<ManoeuvreDemand>& demands, const LegQuery& lq,
                              const std::vector<const ShipSnapshot*>& others, const SituationConfig& sc) {
  std::vector<Track> tracks;
  for (size_t i = 0; i < demands.size(); ++i) {
    const ShipSnapshot& o = *demands[i].other;
    Track t = make_track(o, o.velocity_mps(), o.heading_rad, lq.required_m[i], sc);
    t.demand = static_cast<int>(i);
    t.astern = demands[i].passing.pass_astern;
    tracks.push_back(t);
    if (demands[i].passing.mutual) {
      // The other back on its course: the reciprocal of own's base course.
      const double psi = lq.base_course_rad + kPi;
      Track r = make_track(o, heading_vector(psi) * std::abs(o.speed_mps), psi, lq.required_m[i], sc);
      r.demand = t.demand;
      r.astern = t.astern;
      r.reciprocal = true;
      tracks.push_back(r);
    }
  }
  for (size_t j = 0; j < others.size(); ++j) {
    const ShipSnapshot& o = *others[j];
    Track t = make_track(o, o.velocity_mps(), o.heading_rad, lq.others_required_m[j], sc);
    t.other = static_cast<int>(j);
    tracks.push_back(t);
  }
  return tracks;
}

// Not back on the base course within the prediction: does the leg still
// resolve the encounter? Own's state at the prediction's end is pos, psi, v
// steering `course` at t_end; min_d receives the CPA of the straight rest.
bool opens_beyond_horizon(const Vec2& pos, double psi, double v, double course, double t_end,
                          const std::vector<Track>& tracks, const LegQuery& lq, const Rule08Config& cfg,
                          const LegPrediction& out, std::vector<double>& min_d) {
  bool opens = false;
  // The leg resolves the encounter when, steady on it at the end, every demand's
  // range opens at open_rate_frac of own's speed or more (a turn away);
  // running alongside a ship at her speed it barely changes.
  const bool steady = std::abs(normalize_angle(course - psi)) < tol::kHeadingSettled_rad;
  const Vec2 v_own = heading_vector(psi) * v;
  // Back on the base course, which passes every demand at its resume
  // distance: the encounter is resolved even though a slow closing speed
  // (a ship converging at a fine angle, her speed along own's course
  // equal to own's) puts the closest approach beyond the prediction. The
  // rest is straight at constant velocities: its CPA is folded in.
  if (steady && out.t_resume_s >= 0.0) {
    for (size_t k = 0; k < tracks.size(); ++k) {
      const Track& tr = tracks[k];
      const Cpa c = compute_cpa(pos, v_own, tr.p0 + tr.vel * t_end, tr.vel);
      if (c.t_cpa_s > 0.0) min_d[k] = std::min(min_d[k], std::max(0.0, c.d_cpa_m - tr.half_m));
    }
    opens = true;
  }
  bool opening = steady && !opens;
  for (size_t k = 0; opening && k < tracks.size(); ++k) {
    const Track& tr = tracks[k];
    if (tr.demand < 0) continue;
    const Vec2 rel = pos - (tr.p0 + tr.vel * t_end);
    const double n = rel.norm();
    opening = n > tol::kLength_m &&
              rel.dot(v_own - tr.vel) / n >= cfg.open_rate_frac * std::max(lq.v_cruise_mps, tol::kSpeed_mps);
  }
  return opens || opening;
}

// The leg's score: the smallest ratio of predicted to required passing
// distance over every track (0 for crossing ahead of a ship it must pass
// astern of); fills out's per-demand and per-other distances.
void score_leg(const std::vector<Track>& tracks, const std::vector<double>& min_d, LegPrediction& out) {
  for (size_t k = 0; k < tracks.size(); ++k) {
    const Track& tr = tracks[k];
    double ratio = min_d[k] / tr.required_m;
    if (tr.demand >= 0) {
      out.min_distance_m[tr.demand] = std::min(out.min_distance_m[tr.demand], min_d[k]);
      if (tr.astern && out.crossed_ahead[tr.demand]) ratio = 0.0;
    } else {
      out.others_min_distance_m[tr.other] = min_d[k];
    }
    out.score = std::min(out.score, ratio);
  }
}

}  // namespace

Vec2 leg_anchor_m(const ShipSnapshot& own, double course_rad, double omega_max_radps) {
  // Turning through a = course - heading at omega_max, at its present
  // speed, own runs r sin|a| ahead and r (1 - cos a) to the side of the
  // turn (r = v / omega_max) before it is steady on the course: the leg
  // begins there, abreast of own. Laid through own's present position, the
  // line's pull (towards its end) drew own across it once the turn was
  // done: beyond rule 8's 45 deg leg (deep_sea-b105-c330), and 15 deg to
  // port of the base course after turning back from 40 deg to starboard
  // (deep_sea-b000-c180), then back again while the situation lasted.
  const double a = normalize_angle(course_rad - own.heading_rad);
  const double r = std::abs(own.speed_mps) / std::max(omega_max_radps, tol::kRateFloor_radps);
  const Vec2 fwd = heading_vector(own.heading_rad);
  const Vec2 left(-fwd.y(), fwd.x());
  const double side = a >= 0.0 ? 1.0 : -1.0;
  const Vec2 steady =
      own.position_m + fwd * (r * std::sin(std::abs(a))) + left * (side * r * (1.0 - std::cos(a)));
  const Vec2 dir = heading_vector(course_rad);
  return steady - dir * (steady - own.position_m).dot(dir);
}

LegPrediction predict_leg(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, const LegQuery& lq,
                          const Rule08Config& cfg) {
  const SituationConfig& sc = cfg.situation;
  const ShipSnapshot& own = world.own;
  const VesselClass& cls = own_class_or_default(world);
  const double length = own.length_m > 0.0 ? own.length_m : cls.length_m;
  const double beam = own.beam_m > 0.0 ? own.beam_m : cls.beam_m;
  const double omega = std::max(cls.omega_max_radps, tol::kRateFloor_radps);
  const double a_up = std::max(cls.a_max_mps2, tol::kAccelFloor_mps2);
  const double a_down = std::max(std::abs(cls.a_min_mps2), tol::kAccelFloor_mps2);
  // Step: 0.1 rad of full-rate turn, 0.25 .. 2 s (1 s for 0.1 rad/s): a
  // passing distance of hundreds of metres is sampled to a few metres.
  const double dt = std::clamp(0.1 / omega, 0.25, 2.0);
  const std::vector<const ShipSnapshot*> none;
  const std::vector<const ShipSnapshot*>& others = lq.others ? *lq.others : none;

  const std::vector<Track> tracks = leg_tracks(demands, lq, others, sc);

  std::vector<const Polygon*> route;
  if (world.route && world.route->valid && world.navmesh)
    for (int p : world.route->polygons)
      if (p >= 0 && p < static_cast<int>(world.navmesh->polygons().size()))
        route.push_back(&world.navmesh->polygons()[p]);
  // A ship already outside its route (the combiner relaxes its test then)
  // is not held to it either.
  const bool check_route = !route.empty() && hull_in(route, own.position_m, own.heading_rad, length, beam);

  LegPrediction out;
  out.min_distance_m.assign(demands.size(), std::numeric_limits<double>::infinity());
  out.crossed_ahead.assign(demands.size(), false);
  out.others_min_distance_m.assign(others.size(), std::numeric_limits<double>::infinity());
  std::vector<double> min_d(tracks.size(), std::numeric_limits<double>::infinity());
  std::vector<double> side(tracks.size(), 0.0);
  for (size_t k = 0; k < tracks.size(); ++k) side[k] = cross(tracks[k].dir, own.position_m - tracks[k].p0);

  Vec2 pos = own.position_m;
  double psi = own.heading_rad;
  double v = own.speed_mps;
  double course = lq.course_rad;
  bool resumed = !lq.resume || std::abs(normalize_angle(lq.course_rad - lq.base_course_rad)) < tol::kAngle_rad;
  const double t_cap = sc.t_max_s;
  double t_open = -1.0;
  double t_end = 0.0;
  for (double t = dt; t <= t_cap + tol::kTime_s; t += dt) {
    t_end = t;
    const double turn = std::clamp(normalize_angle(course - psi), -omega * dt, omega * dt);
    const double v1 = v + std::clamp(lq.v_cruise_mps - v, -a_down * dt, a_up * dt);
    pos += heading_vector(psi + 0.5 * turn) * (0.5 * (v + v1) * dt);
    psi = normalize_angle(psi + turn);
    v = v1;
    if (!resumed && course_passes(pos, lq.base_course_rad, std::max(v, lq.v_cruise_mps), tracks, t, lq.resume_m)) {
      resumed = true;
      course = lq.base_course_rad;
      out.t_resume_s = t;
    }
    const Vec2 v_own = heading_vector(psi) * v;
    const bool settled = resumed && std::abs(normalize_angle(course - psi)) < tol::kHeadingSettled_rad &&
                         std::abs(v - lq.v_cruise_mps) < tol::kSpeed_mps;
    bool all_open = true;
    for (size_t k = 0; k < tracks.size(); ++k) {
      const Track& tr = tracks[k];
      const Vec2 q = tr.p0 + tr.vel * t;
      const Vec2 rel = pos - q;
      min_d[k] = std::min(min_d[k], distance_point_segment(pos, q - tr.dir * tr.half_m, q + tr.dir * tr.half_m));
      const double sd = cross(tr.dir, rel);
      // Own crossed the other's track line: ahead of it or astern?
      if (tr.demand >= 0 && ((side[k] < 0.0 && sd >= 0.0) || (side[k] > 0.0 && sd <= 0.0)) && rel.dot(tr.dir) > 0.0)
        out.crossed_ahead[tr.demand] = true;
      if (sd != 0.0) side[k] = sd;
      // A range that does not grow (alongside at equal speed) is not open.
      if (tr.demand >= 0 && rel.dot(v_own - tr.vel) <= 0.0) all_open = false;
    }
    if (check_route && out.in_route && !hull_in(route, pos, psi, length, beam)) out.in_route = false;
    if (t_open < 0.0 && settled && all_open) t_open = t;
    if (lq.target_m && out.t_free_s < 0.0) {
      const Vec2 to = *lq.target_m - pos;
      const double v_to = std::max(v, lq.v_target_mps);
      const double course_to = std::atan2(to.y(), to.x());
      if (to.norm() < tol::kDistanceFloor_m ||
          (course_passes(pos, course_to, v_to, tracks, t, lq.free_m) &&
           past_and_clear_at(pos, psi, v_own, course_to, v_to, omega, tracks, t, lq.free_m))) {
        out.t_free_s = t;
        // Speeding up from v to v_to at a_max loses (v_to - v)^2 / (2 a v_to).
        out.t_arrive_s = t + to.norm() / std::max(v_to, tol::kSpeed_mps) +
                         (v_to - v) * (v_to - v) / (2.0 * a_up * std::max(v_to, tol::kSpeed_mps));
      }
    }
    // After the ranges open the distances only grow (constant velocities);
    // the route is followed for stand_on_line_s more, the length of the leg
    // beyond that point (and, with a target, on until its course is free).
    if (t_open >= 0.0 && t >= t_open + sc.stand_on_line_s && (!lq.target_m || out.t_free_s >= 0.0)) break;
  }
  // Never free within the prediction: the straight run from its end, unless
  // own is then held ahead of a ship it must pass astern of: the arrival is
  // not predicted (t_arrive_s stays infinite). Estimated as that run, a leg
  // that set own beside her with its goal beyond her track, ahead of her,
  // looked 1146 s late where own never got free
  // (deep_sea-b045-c330-k0.5-fishing: 19.8 km short at the end), and the
  // half-speed leg that lets her cross ahead (532 s) was not taken.
  if (lq.target_m && out.t_free_s < 0.0 && !held_ahead_of_her(pos, heading_vector(psi) * v, *lq.target_m, tracks, t_end))
    out.t_arrive_s = t_end + (*lq.target_m - pos).norm() / std::max(lq.v_target_mps, tol::kSpeed_mps);
  out.t_open_s = t_open >= 0.0 ? t_open : t_cap;
  out.opens = t_open >= 0.0 || opens_beyond_horizon(pos, psi, v, course, t_end, tracks, lq, cfg, out, min_d);
  score_leg(tracks, min_d, out);
  return out;
}

std::vector<double> Rule08Manoeuvre::resume_distances(const WorldView& world,
                                                       const std::vector<ManoeuvreDemand>& demands,
                                                       double alteration_rad, double v_mps) const {
  // Turning back through the alteration at full rate swings own r (1 -
  // cos a) towards its old track (r = v / omega_max): the course back must
  // pass that much wider than d_pass for the whole leg to pass at d_pass.
  const VesselClass& cls = own_class_or_default(world);
  const double r = std::abs(v_mps) / std::max(cls.omega_max_radps, tol::kRateFloor_radps);
  const double swing = r * (1.0 - std::cos(std::min(std::abs(alteration_rad), 0.5 * kPi)));
  std::vector<double> out;
  for (const ManoeuvreDemand& d : demands) out.push_back(cfg_.situation.d_pass_m(world, *d.other) + swing);
  return out;
}

LegQuery Rule08Manoeuvre::plan_query(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, double base,
                                     double v_cruise, const std::vector<const ShipSnapshot*>& others) const {
  const SituationConfig& sc = cfg_.situation;
  LegQuery q;
  q.base_course_rad = base;
  for (const ManoeuvreDemand& d : demands) q.required_m.push_back(sc.d_pass_m(world, *d.other));
  q.others = &others;
  q.others_required_m.assign(others.size(), 1.0);
  if (!others.empty()) {
    // How close each of them comes on the base course anyway.
    q.course_rad = base;
    q.v_cruise_mps = v_cruise;
    const LegPrediction b = predict_leg(world, demands, q, cfg_);
    for (size_t j = 0; j < others.size(); ++j)
      q.others_required_m[j] =
          std::min(sc.d_cpa_max_m(world, *others[j]), kOthersNoCloserRatio * b.others_min_distance_m[j]);
  }
  return q;
}

std::vector<Rule08Manoeuvre::Candidate> Rule08Manoeuvre::plan_candidates(bool port_ok, bool starboard_ok) const {
  // Candidates by cost: 0, then act_alteration .. max_alteration to
  // starboard (cost a) and to port (cost penalty x a), each where allowed.
  // Re-planned in the middle of a manoeuvre (a ship joined, the leg no
  // longer holds), a change from the present alteration costs
  // change_penalty per radian as well: rule 8(b), no succession of
  // alterations; the cheapest new leg was a turn back towards the old track
  // and out again.
  const bool in_manoeuvre = state_.phase != ManoeuvrePhase::none;
  const double a_now = state_.phase == ManoeuvrePhase::alter ? state_.alteration_rad : 0.0;
  const auto change = [&](double a) { return in_manoeuvre ? cfg_.change_penalty * std::abs(a - a_now) : 0.0; };
  std::vector<Candidate> cands = {{0.0, change(0.0)}};
  const double step = std::max(cfg_.alteration_step_rad, tol::kAlterationStepFloor_rad);
  // The smallest is the readily apparent alteration plus the heading-keeping
  // accuracy (apparent_margin_rad): own holds a leg's course only within it,
  // and a leg at exactly act_alteration_rad settled at 29.99 deg of 30.
  const double act = cfg_.situation.act_alteration_rad;
  const double smallest = act + cfg_.apparent_margin_rad;
  for (double grid = act; grid <= cfg_.max_alteration_rad + tol::kAngle_rad; grid += step) {
    const double a = grid == act ? smallest : grid;
    if (a < smallest) continue;
    if (starboard_ok) cands.push_back({-a, a + change(-a)});
    if (port_ok) cands.push_back({a, cfg_.port_penalty * a + change(a)});
  }
  // Stable: equal costs keep starboard first.
  std::stable_sort(cands.begin(), cands.end(),
                   [](const Candidate& x, const Candidate& y) { return x.cost < y.cost - tol::kCostTie; });
  return cands;
}

Rule08Manoeuvre::LegChoice Rule08Manoeuvre::search_legs(const WorldView& world,
                                                        const std::vector<ManoeuvreDemand>& demands,
                                                        const std::vector<Candidate>& cands, LegQuery& q,
                                                        double v_cruise, double ratio) const {
  // The cheapest leg that passes everyone at d_pass; when none does (the
  // other is closer than d_pass already, narrow water), the cheapest that
  // comes within kNearBestFrac of the best achievable score, so that the
  // alteration stays what is needed rather than the largest that scores a
  // little better.
  q.v_cruise_mps = v_cruise * ratio;
  std::vector<std::pair<const Candidate*, LegPrediction>> legs;
  // Every candidate is predicted: the cheapest leg that passes everyone at
  // d_pass is taken unless it holds own off its course much longer than
  // another that does (hold_ratio): a small alteration onto a course
  // nearly parallel to a crossing ship of about own's speed passes her
  // wide, but the geometry hardly changes and own runs beside her for
  // most of the prediction, far off its passage.
  const double omega = std::max(own_class_or_default(world).omega_max_radps, tol::kRateFloor_radps);
  const auto hold_s = [](const LegPrediction& p) { return p.t_resume_s >= 0.0 ? p.t_resume_s : p.t_open_s; };
  // The side is the cheapest passing leg's (port_penalty, the rules'
  // demands): only legs to that side are compared.
  const Candidate* cheapest = nullptr;
  double quickest_s = std::numeric_limits<double>::infinity();
  for (const Candidate& c : cands) {
    q.course_rad = q.base_course_rad + c.alteration;
    q.resume = true;
    q.resume_m = resume_distances(world, demands, c.alteration, q.v_cruise_mps);
    LegPrediction p = predict_leg(world, demands, q, cfg_);
    if (!p.in_route) continue;
    const bool passes = p.score >= 1.0 && p.opens;
    if (passes && !cheapest) cheapest = &c;
    if (passes && cheapest->alteration * c.alteration > 0.0) quickest_s = std::min(quickest_s, hold_s(p));
    legs.emplace_back(&c, std::move(p));
  }
  // The base course passes: it holds own off nothing; kept.
  if (cheapest && cheapest->alteration == 0.0) quickest_s = std::numeric_limits<double>::infinity();
  for (const auto& [c, p] : legs) {
    if (cheapest && cheapest->alteration * c->alteration < 0.0) continue;
    // The slack of one turn out and back through the alteration at full rate.
    const double allowed_s = cfg_.hold_ratio * quickest_s + 2.0 * std::abs(c->alteration) / omega;
    if (p.score >= 1.0 && p.opens && hold_s(p) <= allowed_s)
      return LegChoice{true, true, c->alteration, ratio, p.score, p.t_open_s, p.min_distance_m, p.opens, hold_s(p)};
  }
  // Legs on which the ranges open rank first: one that only runs
  // alongside (never opens) is taken when nothing else is left. Among the
  // legs near the best achievable score the same hold_ratio applies as
  // above (to the side of the cheapest of them): she was within d_pass
  // already, every leg scored alike, and the cheapest (30 deg onto her
  // very course, at 0.9 of her speed) ran beside her for 1000 s.
  for (int pass = 0; pass < 2; ++pass) {
    double best_top = -1.0;
    for (const auto& [c, p] : legs)
      if (p.opens || pass == 1) best_top = std::max(best_top, p.score);
    const auto near_best = [&](const LegPrediction& p) {
      return (p.opens || pass == 1) && p.score >= kNearBestFrac * best_top;
    };
    const Candidate* first = nullptr;
    double quickest_near_s = std::numeric_limits<double>::infinity();
    for (const auto& [c, p] : legs) {
      if (!near_best(p)) continue;
      if (!first) first = c;
      if (first->alteration * c->alteration > 0.0) quickest_near_s = std::min(quickest_near_s, hold_s(p));
    }
    if (!first) continue;
    for (const auto& [c, p] : legs) {
      if (!near_best(p) || first->alteration * c->alteration < 0.0) continue;
      const double allowed_s = cfg_.hold_ratio * quickest_near_s + 2.0 * std::abs(c->alteration) / omega;
      if (hold_s(p) <= allowed_s)
        return LegChoice{true, false, c->alteration, ratio, p.score, p.t_open_s, p.min_distance_m, p.opens, hold_s(p)};
    }
  }
  return LegChoice{};
}

bool Rule08Manoeuvre::keep_present_leg(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                                       const LegQuery& q, double v_cruise, const LegChoice& best) {
  if (state_.phase == ManoeuvrePhase::none || best.feasible) return false;
  // Nothing passes at d_pass (narrow water, several ships): keep the leg
  // in hand unless another is clearly better (kScoreHysteresis of d_pass),
  // rather than a new "best" every cycle (rule 8(b): no succession of
  // alterations).
  LegQuery qi = q;
  qi.course_rad = state_.course_rad;
  qi.v_cruise_mps = std::min(v_cruise, state_.speed_limit_mps);
  qi.resume = state_.phase == ManoeuvrePhase::alter;
  qi.resume_m = resume_distances(world, demands, state_.alteration_rad, qi.v_cruise_mps);
  const LegPrediction inc = predict_leg(world, demands, qi, cfg_);
  if (inc.in_route &&
      !(best.found && (best.score > inc.score + kScoreHysteresis || (best.opens && !inc.opens)))) {
    state_.t_open_s = inc.t_open_s;
    state_.score = inc.score;
    return true;
  }
  return false;
}

void Rule08Manoeuvre::start_leg(const WorldView& world, double base, double v_cruise, const LegChoice& best) {
  ManoeuvreState s;
  s.base_course_rad = base;
  s.altered = state_.altered;
  s.port_stand_on = state_.port_stand_on;
  s.plans = state_.plans + 1;
  s.predicted_m = best.min_m;
  // A feasible leg must hold d_cpa_max; the best achievable one what it
  // holds at its first check (set then).
  s.hold_min = best.feasible ? 1.0 : std::numeric_limits<double>::quiet_NaN();
  if (!best.found) {
    // Every leg leaves the route: keep the base course, the combiner and
    // the rules' fields deal with what is left.
    s.phase = ManoeuvrePhase::resume;
    s.course_rad = base;
  } else {
    s.alteration_rad = best.alteration;
    s.phase = best.alteration == 0.0 ? ManoeuvrePhase::resume : ManoeuvrePhase::alter;
    s.altered = s.altered || best.alteration != 0.0 || best.speed < 1.0;
    s.course_rad = normalize_angle(base + best.alteration);
    if (best.speed < 1.0) s.speed_limit_mps = v_cruise * best.speed;
    s.t_open_s = best.t_open;
    s.score = best.score;
  }
  s.anchor_m = leg_anchor_m(world.own, s.course_rad, own_class_or_default(world).omega_max_radps);
  state_ = s;
}

void Rule08Manoeuvre::plan(const WorldView& world, const std::vector<ManoeuvreDemand>& demands, double v_cruise) {
  const SituationConfig& sc = cfg_.situation;
  const ShipSnapshot& own = world.own;
  const double base = state_.phase == ManoeuvrePhase::none ? course_to_target(world) : state_.base_course_rad;
  bool port_ok = true, port_only = false;
  for (const ManoeuvreDemand& d : demands) {
    if (d.passing.starboard_only) port_ok = false;
    if (d.passing.port_only) port_only = true;
  }
  // Other ships within eq. 4.12 range: a manoeuvre must not bring them
  // closer than d_cpa_max, or than they come on the base course anyway.
  std::vector<const ShipSnapshot*> others;
  for (const ShipSnapshot& o : world.others) {
    if (o.name == own.name) continue;
    bool demanded = false;
    for (const ManoeuvreDemand& d : demands) demanded = demanded || d.other->name == o.name;
    if (demanded || (o.position_m - own.position_m).norm() > sc.d_max_m(own, o)) continue;
    others.push_back(&o);
  }
  LegQuery q = plan_query(world, demands, base, v_cruise, others);
  const std::vector<Candidate> cands = plan_candidates(port_ok, !(port_only && port_ok));
  LegChoice best = search_legs(world, demands, cands, q, v_cruise, 1.0);
  // Rule 8(e): slacken speed only when no course alteration suffices and
  // that helps: the slow leg passes at d_pass, or kScoreHysteresis of it wider.
  if (!best.feasible && cfg_.slow_speed_ratio < 1.0) {
    const LegChoice slow = search_legs(world, demands, cands, q, v_cruise, cfg_.slow_speed_ratio);
    // Or when it scores about as well (kNearBestFrac) and the full-speed
    // leg would hold own off its course more than hold_ratio times as long
    // (plus a turn out and back): a ship of about own's speed, close
    // already, is let past by slowing rather than run beside.
    const double omega = std::max(own_class_or_default(world).omega_max_radps, tol::kRateFloor_radps);
    const bool slow_lets_her_pass =
        best.found && slow.found && (slow.opens || !best.opens) && slow.score >= kNearBestFrac * best.score &&
        best.hold_s > cfg_.hold_ratio * slow.hold_s + 2.0 * std::abs(best.alteration) / omega;
    if (slow.found &&
        (!best.found || slow.feasible || slow.score > best.score + kScoreHysteresis || slow_lets_her_pass))
      best = slow;
  } else if (best.feasible && best.alteration != 0.0) {
    // Rule 8(c), (e): the course alteration passes, but it may run own
    // beside her with its target beyond her track (she crosses from port at
    // about own's speed along the leg: the course to the target stays
    // blocked until own has drawn ahead of her or she has drawn clear).
    // Holding the base course at a reduced speed lets her cross ahead, and
    // own goes on for its target astern of her: taken when the alteration
    // delays own's arrival more than hold_ratio times as much as the best
    // such reduction (plus a turn out and back through its alteration).
    // (Larger alterations were weighed the same way and measured: at sea
    // scale none arrived sooner than the cheapest passing one.) Slower
    // than own along the leg, she never crosses ahead and the course to the
    // target stays blocked: own ran on beside her, ahead of her, for good
    // (deep_sea-b045-c330-k0.5-fishing). Then the alteration is kept at a
    // reduced speed, so that she draws ahead and own passes astern of her.
    const LegChoice quicker = quicker_leg(world, demands, q, v_cruise, best);
    if (quicker.found) best = quicker;
  }
  if (keep_present_leg(world, demands, q, v_cruise, best)) return;
  start_leg(world, base, v_cruise, best);
}

double Rule08Manoeuvre::arrival_s(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                                  const LegQuery& q, double v_cruise, double alteration, double ratio,
                                  bool* freed) const {
  const std::optional<Vec2> tgt = next_target(world);
  if (!tgt) return std::numeric_limits<double>::infinity();
  LegQuery a = q;
  a.course_rad = q.base_course_rad + alteration;
  a.v_cruise_mps = v_cruise * ratio;
  a.resume = true;
  a.resume_m = resume_distances(world, demands, alteration, a.v_cruise_mps);
  a.target_m = tgt;
  a.v_target_mps = v_cruise;
  a.free_m.clear();
  for (const ManoeuvreDemand& d : demands) a.free_m.push_back(cfg_.situation.d_pass_m(world, *d.other));
  // Against the straight run to the target at cruise speed.
  const LegPrediction p = predict_leg(world, demands, a, cfg_);
  if (freed) *freed = p.t_free_s >= 0.0;
  return p.t_arrive_s - (*tgt - world.own.position_m).norm() / std::max(v_cruise, tol::kSpeed_mps);
}

Rule08Manoeuvre::LegChoice Rule08Manoeuvre::quicker_leg(const WorldView& world,
                                                        const std::vector<ManoeuvreDemand>& demands, LegQuery q,
                                                        double v_cruise, const LegChoice& full) const {
  const double omega = std::max(own_class_or_default(world).omega_max_radps, tol::kRateFloor_radps);
  if (!next_target(world)) return LegChoice{};
  // Infinite when the alteration never frees own's course to the target
  // within the prediction and holds own ahead of her (she crosses from port
  // slower than own along the leg: own draws ahead of her, beside her, the
  // goal beyond her track).
  const double full_delay_s = arrival_s(world, demands, q, v_cruise, full.alteration, full.speed);
  // Worth it only below this delay.
  double best_delay_s = (full_delay_s - 2.0 * std::abs(full.alteration) / omega) / cfg_.hold_ratio;
  LegChoice best;
  // The leg's course (alteration, 0: the base course) held at v_cruise x j
  // / slow_speed_steps, the lowest about steerage way.
  const auto weigh = [&](double alteration) {
    for (int j = cfg_.slow_speed_steps - 1; j >= 1; --j) {
      const double ratio = static_cast<double>(j) / cfg_.slow_speed_steps;
      q.course_rad = q.base_course_rad + alteration;
      q.v_cruise_mps = v_cruise * ratio;
      q.resume = alteration != 0.0;
      q.resume_m = resume_distances(world, demands, alteration, q.v_cruise_mps);
      const LegPrediction p = predict_leg(world, demands, q, cfg_);
      if (!p.in_route || p.score < 1.0 || !p.opens) continue;
      bool freed = false;
      const double delay_s = std::max(0.0, arrival_s(world, demands, q, v_cruise, alteration, ratio, &freed));
      // Against a leg that never frees own, only a leg that does within the
      // prediction: a slow leg's straight-run estimate from the
      // prediction's end is no arrival either (deep_sea-b015-c300-k0.5-
      // fishing: 30 deg at a quarter of own's speed taken so, she crossed
      // no sooner and own never got free, 9.5 km short).
      if (!std::isfinite(full_delay_s) && !freed) continue;
      if (delay_s < best_delay_s) {
        best_delay_s = delay_s;
        const double hold_s = p.t_resume_s >= 0.0 ? p.t_resume_s : p.t_open_s;
        best = LegChoice{true, true, alteration, ratio, p.score, p.t_open_s, p.min_distance_m, p.opens, hold_s};
      }
    }
  };
  // Never free on the alteration at full speed: first the same alteration
  // at a reduced speed (rules 8(b), 16: the course change stays substantial
  // and readily apparent; slowed, own no longer draws ahead of her along
  // the leg, she crosses ahead and own resumes its passage astern of her).
  if (!std::isfinite(full_delay_s)) weigh(full.alteration);
  // Else (or when that frees own nowhere within the prediction) the base
  // course at a reduced speed: she crosses ahead.
  if (!best.found) weigh(0.0);
  return best;
}

bool Rule08Manoeuvre::port_ship_closes_on_return(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                                               double v_cruise) const {
  // Own steady on its base course, or on the course to its next target
  // (where the combiner steers it once free to), at cruise speed (or
  // faster, as now): would the range to a ship own stands on for, that has
  // been on its port side in this manoeuvre, close? The base course alone
  // is not enough: once the range opened on it, own turned for its goal,
  // towards her, and the closest approach came after that turn. Nor is her
  // side now: crossed ahead onto own's starboard bow she may still close.
  const ShipSnapshot& own = world.own;
  const double v = std::max(std::abs(own.speed_mps), v_cruise);
  const Vec2 v_base = heading_vector(state_.base_course_rad) * v;
  const Vec2 v_target = heading_vector(course_to_target(world)) * v;
  return std::any_of(demands.begin(), demands.end(), [&](const ManoeuvreDemand& d) {
    if (!d.stand_on ||
        !std::binary_search(state_.port_stand_on.begin(), state_.port_stand_on.end(), d.other->name))
      return false;
    // Closing on the course itself, or on the way there: the turn from the
    // base course to the course to the target passes through the headings
    // between, and with her crossing ahead from port those may close while
    // both ends do not (deep_sea-b105-c330-k1.5-power: at her CPA, 2487 m,
    // the base course held the range, the target course 39 deg to port
    // opened it, the first 10 deg of the turn closed it again and the
    // closest approach came after own had turned 5.5 deg to port). The
    // turn is predicted at omega_max; it must not bring her closer than
    // she is now.
    const double range_m = (d.other->position_m - own.position_m).norm();
    const auto closes = [&](const Vec2& v_own) {
      return range_rate_mps(own.position_m, v_own, d.other->position_m, d.other->velocity_mps()) <
                 -tol::kClosingSpeed_mps ||
             closest_on_turn_to_m(world, v_own, *d.other) < range_m - tol::kLength_m;
    };
    return closes(v_base) || closes(v_target);
  });
}

void Rule08Manoeuvre::hold_port_of_base(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                                        double v_cruise, BehaviorData& data) const {
  // 17(c): back on (or at) its base course, own is not drawn further to port
  // (the pull of its goal, off to port once the leg to starboard has set it
  // off its track) while a ship it stands on for, seen on its port side,
  // would still close (port_ship_closes_on_return): port turns are
  // forbidden this cycle.
  if (state_.phase != ManoeuvrePhase::resume) return;
  if (normalize_angle(world.own.heading_rad - state_.base_course_rad) < 0.0) return;
  if (!port_ship_closes_on_return(world, demands, v_cruise)) return;
  TurnRestriction r;
  r.origin = tag();
  r.other_ship = state_.ships.size() == 1 ? state_.ships.front() : std::string();
  r.no_port = true;
  data.forbid_turns(std::move(r));
}

void Rule08Manoeuvre::process(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                              BehaviorData& data) {
  if (demands.empty()) {
    state_ = {};
    return;
  }
  const SituationConfig& sc = cfg_.situation;
  const ShipSnapshot& own = world.own;
  const VesselClass& cls = own_class_or_default(world);
  const double v_cruise = std::max(0.0, std::min(cls.v_max_mps, data.v_upper_mps));

  std::vector<std::string> names;
  for (const ManoeuvreDemand& d : demands) names.push_back(d.other->name);
  std::sort(names.begin(), names.end());
  bool need_plan = state_.phase == ManoeuvrePhase::none;
  for (const std::string& n : names)
    need_plan = need_plan || !std::binary_search(state_.ships.begin(), state_.ships.end(), n);

  if (!need_plan) {
    // Rule 8(d): the effectiveness is checked until the others are past:
    // the present leg must still keep every one at d_cpa_max.
    std::vector<double> hold;
    for (const ManoeuvreDemand& d : demands) hold.push_back(sc.d_cpa_max_m(world, *d.other));
    LegQuery q;
    q.course_rad = state_.course_rad;
    q.base_course_rad = state_.base_course_rad;
    q.v_cruise_mps = std::min(v_cruise, state_.speed_limit_mps);
    q.required_m = hold;
    // Held on the present course, without the predicted turn back: whether
    // and when own turns back is decided below every cycle (only once that
    // passes at d_pass). Predicted with the turn back, the check failed
    // whenever own had drifted off the predicted path, and the re-planned
    // leg swapped alterations or speed mid-manoeuvre.
    q.resume = false;
    const LegPrediction p = predict_leg(world, demands, q, cfg_);
    // A leg that was the best achievable (no leg passes at d_pass) is kept
    // while it holds what it held at first, within kScoreHysteresis: re-planning it every
    // cycle would cost the whole search each time and gain nothing.
    if (std::isnan(state_.hold_min)) state_.hold_min = std::min(1.0, p.score - kScoreHysteresis);
    const bool holds = p.score >= state_.hold_min;
    if (!p.in_route || !holds) {
      need_plan = true;
    } else {
      state_.t_open_s = p.t_open_s;
      state_.score = p.score;
    }
  }
  if (need_plan) {
    plan(world, demands, v_cruise);
  } else if (state_.phase == ManoeuvrePhase::alter) {
    // The offset that is needed is open once the base course from here
    // passes every give-way ship at d_pass: steer it again.
    std::vector<double> pass;
    for (const ManoeuvreDemand& d : demands) pass.push_back(sc.d_pass_m(world, *d.other));
    LegQuery q;
    q.course_rad = state_.base_course_rad;
    q.base_course_rad = state_.base_course_rad;
    q.v_cruise_mps = v_cruise;
    q.required_m = pass;
    const LegPrediction p = predict_leg(world, demands, q, cfg_);
    // 17(c): the base course to port of the leg turns towards a ship on
    // own's port side that own stands on for; while she still closes, the
    // leg is held (one alteration out, one back once she is past).
    const bool back_to_port = normalize_angle(state_.base_course_rad - state_.course_rad) > tol::kAngle_rad;
    const bool port_ship_closing =
        back_to_port && std::any_of(demands.begin(), demands.end(), [&](const ManoeuvreDemand& d) {
          return d.stand_on && relative_bearing_rad(own, *d.other) > 0.0 && is_approaching(own, *d.other);
        });
    if (p.in_route && p.score >= 1.0 && !port_ship_closing) {
      state_.phase = ManoeuvrePhase::resume;
      state_.course_rad = state_.base_course_rad;
      state_.alteration_rad = 0.0;
      state_.speed_limit_mps = std::numeric_limits<double>::infinity();
      state_.anchor_m = leg_anchor_m(own, state_.course_rad, cls.omega_max_radps);
      state_.t_open_s = p.t_open_s;
      state_.score = p.score;
      state_.hold_min = 1.0;
    }
  }
  if (!need_plan && state_.phase == ManoeuvrePhase::resume && std::isfinite(state_.speed_limit_mps)) {
    // Rule 8(e) in reverse: slowed on its base course (she was let cross
    // ahead), own speeds up again once that course at cruise speed passes
    // every give-way ship at d_pass, as a leg resumes its base course.
    LegQuery q;
    q.course_rad = state_.base_course_rad;
    q.base_course_rad = state_.base_course_rad;
    q.v_cruise_mps = v_cruise;
    for (const ManoeuvreDemand& d : demands) q.required_m.push_back(sc.d_pass_m(world, *d.other));
    const LegPrediction p = predict_leg(world, demands, q, cfg_);
    if (p.in_route && p.score >= 1.0) {
      state_.speed_limit_mps = std::numeric_limits<double>::infinity();
      state_.t_open_s = p.t_open_s;
      state_.score = p.score;
      state_.hold_min = 1.0;
    }
  }
  state_.ships = names;
  for (const ManoeuvreDemand& d : demands)
    if (d.stand_on && relative_bearing_rad(own, *d.other) > 0.0) {
      auto& seen = state_.port_stand_on;
      const auto at = std::lower_bound(seen.begin(), seen.end(), d.other->name);
      if (at == seen.end() || *at != d.other->name) seen.insert(at, d.other->name);
    }
  hold_port_of_base(world, demands, v_cruise, data);

  // The leg as an attractive directed line from its start along its course,
  // to stand_on_line_s beyond the predicted opening of the ranges.
  // No line while nothing has been altered (the base course is clear): the
  // ship steers as without the manoeuvre (rule 9's side of a channel, the
  // route's corners). Once altered, the base course line holds the parallel
  // course until the situations end.
  const double strength = cfg_.attract_strength_lengths * own.length_m;
  if (strength > 0.0 && state_.altered) {
    const Vec2 dir = heading_vector(state_.course_rad);
    const double along = std::max(0.0, (own.position_m - state_.anchor_m).dot(dir));
    const double v_ref = std::max({std::abs(own.speed_mps), std::min(v_cruise, state_.speed_limit_mps),
                                   sc.reaim_speed_ratio * cls.v_max_mps});
    const double len = along + std::max(v_ref * (std::max(0.0, state_.t_open_s) + sc.stand_on_line_s),
                                        sc.stand_on_line_min_lengths * own.length_m);
    PotentialSource line;
    line.kind = SourceKind::directed_line;
    line.origin = "rule08";
    line.other_ship = names.size() == 1 ? names.front() : std::string();
    line.strength_m = -strength;
    line.points_m = {state_.anchor_m, state_.anchor_m + dir * len};
    data.add(line);
  }
  if (std::isfinite(state_.speed_limit_mps)) {
    std::string by = "rule08";
    for (const std::string& n : names) by += " " + n;
    data.limit_speed(-std::numeric_limits<double>::infinity(), state_.speed_limit_mps, by + ": the manoeuvre's speed");
  }
}

}  // namespace helmsman
