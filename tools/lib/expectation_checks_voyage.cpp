// Checks of the voyage: back to the goal, going astern, speed and course
// keeping, TSAs, safe speed, goal and route, keeping to starboard in a channel.
#include "tools/lib/expectation_detail.h"

#include "tools/lib/run_summary.h"

#include "common/geometry.h"
#include "common/geometry_tolerances.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace helmsman::expectation_detail {


void check_returns_to_goal(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const std::vector<std::string> others = others_of(e, c, own);
  const std::string whom = e.text("other").empty() ? std::string("the last other ship") : e.text("other");
  ExpectationResult r = result(e, own + " heads for its goal (±" + fmtg(e.number("max_deg")) + "°) within " +
                                      fmtg(e.number("within_s")) + " s of passing " + whom);
  const std::optional<Vec2> goal = goal_of(c, own);
  if (!goal) return out.push_back(no_data(r, "own has no goal"));
  std::optional<double> t_clear = last_cpa_time(c, own, others);
  if (!t_clear) return out.push_back(no_data(r, "never in the world together"));
  // With past_m, for one other ship: the encounter's closest approach (a
  // later approach that keeps clear_m, own's way back passing her outside
  // close quarters, does not restart the clock).
  if (e.number("past_m") > 0.0 && !e.text("other").empty()) {
    const auto ps = pair_series(c.log, own, e.text("other"));
    if (!ps.empty()) t_clear = ps[encounter_cpa_index(ps, 0, e.number("past_m"), e.number("clear_m"))].a.t_s;
  }
  const std::optional<double> t_goal = goal_time(c, own);
  const auto s = series(c.log, own);
  for (size_t k = first_at_or_after(s, *t_clear); k < s.size(); ++k) {
    if (t_goal && s[k].t_s + tol::kSimTime_s >= *t_goal) {
      r.pass = s[k].t_s - *t_clear <= e.number("within_s");
      r.measured = "goal reached " + fmt(s[k].t_s - *t_clear, 1) + " s after the closest approach (" +
                   fmt(*t_clear, 1) + " s)";
      return out.push_back(r);
    }
    const Vec2 to_goal = *goal - s[k].p;
    const double err = std::abs(normalize_angle(std::atan2(to_goal.y(), to_goal.x()) - s[k].heading));
    if (err <= e.number("max_deg") * kDeg) {
      r.pass = s[k].t_s - *t_clear <= e.number("within_s");
      r.measured = "heading within " + deg(err) + " of the goal " + fmt(s[k].t_s - *t_clear, 1) +
                   " s after the closest approach (" + fmt(*t_clear, 1) + " s)";
      return out.push_back(r);
    }
  }
  out.push_back(no_data(r, "never headed for the goal after the closest approach (" + fmt(*t_clear, 1) + " s)"));
}

void check_no_astern(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  ExpectationResult r = result(e, own + " never goes astern");
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  double vmin = kInf, t = 0.0;
  for (const Sample& x : s)
    if (x.speed < vmin) {
      vmin = x.speed;
      t = x.t_s;
    }
  r.pass = vmin >= -e.number("tolerance_mps");
  r.measured = "least speed " + fmt(vmin, 2) + " m/s " + at_s(t);
  out.push_back(r);
}

void check_speed_kept(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const std::vector<std::string> others = others_of(e, c, own);
  const std::string whom = e.text("other").empty() ? std::string("the last other ship") : e.text("other");
  ExpectationResult r = result(e, own + " keeps >= " + fmtg(100.0 * e.number("min_frac")) +
                                      "% of its approach speed until passing " + whom);
  const std::optional<double> t_cpa = last_cpa_time(c, own, others);
  if (!t_cpa) return out.push_back(no_data(r, "never in the world together"));
  const auto s = series(c.log, own);
  double v_app = 0.0;
  for (const Sample& x : s)
    if (x.t_s <= *t_cpa + tol::kSimTime_s) v_app = std::max(v_app, x.speed);
  if (!(v_app > 0.0)) return out.push_back(no_data(r, "never under way before the closest approach"));
  // Slowing down to stop at the goal is no speed loss of the encounter.
  const std::optional<Vec2> goal = goal_of(c, own);
  const Ship* ship = scenario_ship(c.sc, own);
  const auto cls = ship ? c.sc.classes.find(ship->vessel_class) : c.sc.classes.end();
  double d_stop = 0.0;
  if (goal && cls != c.sc.classes.end())
    d_stop = v_app * v_app / (2.0 * std::abs(cls->second.a_min_mps2)) + cls->second.length_m;
  double vmin = kInf, t_min = 0.0, t_from = -1.0;
  for (const Sample& x : s) {
    if (x.t_s > *t_cpa + tol::kSimTime_s) break;
    if (t_from < 0.0 && x.speed >= 0.9 * v_app) t_from = x.t_s;
    if (goal && (*goal - x.p).norm() <= d_stop) continue;
    if (t_from >= 0.0 && x.speed < vmin) {
      vmin = x.speed;
      t_min = x.t_s;
    }
  }
  if (std::isinf(vmin))
    return out.push_back(no_data(r, "no tick in the window (all within the goal's stopping distance)"));
  r.pass = vmin >= e.number("min_frac") * v_app;
  r.measured = "least " + fmt(vmin, 2) + " m/s = " + fmt(100.0 * vmin / v_app, 0) + "% of " + fmt(v_app, 2) +
               " m/s " + at_s(t_min) + " (window " + fmt(t_from, 1) + "-" + fmt(*t_cpa, 1) + " s";
  if (d_stop > 0.0) r.measured += ", not within " + fmt(d_stop, 0) + " m of the goal";
  r.measured += ")";
  out.push_back(r);
}

void check_no_snaking(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const double a_min = e.number("min_angle_deg") * kDeg, rate_min = e.number("min_rate_degps") * kDeg;
  ExpectationResult r = result(e, own + " reverses its turn at most " + fmtg(e.number("max_reversals")) +
                                      " times (turns >= " + fmtg(e.number("min_angle_deg")) + "° at >= " +
                                      fmtg(e.number("min_rate_degps")) + "°/s)");
  const auto s = series(c.log, own);
  double t_to = c.log.end_time_s();
  if (e.has("to_s")) {
    t_to = e.number("to_s");
  } else if (const auto tg = goal_time(c, own)) {
    t_to = *tg;
  }
  const size_t k0 = first_at_or_after(s, e.number("from_s"));
  if (k0 >= s.size()) return out.push_back(no_data(r, "no state in the window"));
  const Ship* ship = scenario_ship(c.sc, own);
  const auto cls = ship ? c.sc.classes.find(ship->vessel_class) : c.sc.classes.end();
  const double v_min = cls == c.sc.classes.end() ? 0.0 : e.number("min_speed_frac") * cls->second.v_max_mps;
  // H: heading accumulated over the ticks that turn fast enough.
  double h = 0.0, lo = 0.0, hi = 0.0, ext = 0.0;
  int dir = 0, reversals = 0;
  std::vector<double> times;
  for (size_t k = k0 + 1; k < s.size() && s[k].t_s <= t_to + tol::kSimTime_s; ++k) {
    const double dt = s[k].t_s - s[k - 1].t_s;
    const double dh = normalize_angle(s[k].heading - s[k - 1].heading);
    if (!(dt > 0.0) || std::abs(dh) < rate_min * dt || std::abs(s[k].speed) < v_min) continue;
    h += dh;
    if (dir == 0) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      if (h - lo >= a_min) {
        dir = 1;
        ext = h;
      } else if (hi - h >= a_min) {
        dir = -1;
        ext = h;
      }
    } else if (dir * (h - ext) > 0) {
      ext = h;
    } else if (dir * (ext - h) >= a_min) {
      ++reversals;
      times.push_back(s[k].t_s);
      dir = -dir;
      ext = h;
    }
  }
  r.pass = reversals <= e.number("max_reversals");
  r.measured = std::to_string(reversals) + " reversal" + (reversals == 1 ? "" : "s");
  if (!times.empty()) {
    r.measured += " (at";
    for (size_t i = 0; i < times.size() && i < 6; ++i) r.measured += (i ? ", " : " ") + fmt(times[i], 0);
    r.measured += std::string(times.size() > 6 ? ", ..." : "") + " s)";
  }
  r.measured += " in " + fmt(s[k0].t_s, 0) + "-" + fmt(std::min(t_to, s.back().t_s), 0) + " s";
  out.push_back(r);
}

struct TsaFrame {
  const Tsa& t;
  Vec2 along, left;
  explicit TsaFrame(const Tsa& tsa)
      : t(tsa), along(heading_vector(tsa.angle_rad)), left(heading_vector(tsa.angle_rad + 0.5 * kPi)) {}
  double u(const Vec2& p) const { return along.dot(p - t.center_m); }
  double w(const Vec2& p) const { return left.dot(p - t.center_m); }
  bool inside(const Vec2& p) const {
    return std::abs(u(p)) <= 0.5 * t.length_m && std::abs(w(p)) <= 0.5 * t.width_m;
  }
  // 1: lane along angle_rad (right of the centre line), 2: the other, 0: zone or outside.
  int lane(const Vec2& p) const {
    if (!inside(p)) return 0;
    if (w(p) < -0.5 * t.separation_width_m) return 1;
    if (w(p) > 0.5 * t.separation_width_m) return 2;
    return 0;
  }
  double lane_direction(int lane) const { return lane == 1 ? t.angle_rad : t.angle_rad + kPi; }
  OrientedRect rect(double width) const {
    OrientedRect r;
    r.center_m = t.center_m;
    r.heading_rad = t.angle_rad;
    r.length_m = t.length_m;
    r.beam_m = width;
    return r;
  }
};

void check_tsa_lane(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), name = e.text("tsa");
  const Tsa& t = *scenario_tsa(c.sc, name);
  const TsaFrame f(t);
  ExpectationResult r = result(e, own + " uses the lane of " + name + " in its direction (±" +
                                      fmtg(e.number("max_deg")) + "°) over >= " +
                                      fmtg(100.0 * e.number("min_fraction")) + "% of it");
  const auto s = series(c.log, own);
  // Own's direction: the lane whose flow is nearer to own's mean heading in the TSA.
  Vec2 mean = Vec2::Zero();
  for (const Sample& x : s)
    if (f.inside(x.p)) mean += heading_vector(x.heading);
  if (mean.norm() < tol::kLength_m) return out.push_back(no_data(r, "never inside " + name));
  const int own_lane = mean.dot(f.along) >= 0 ? 1 : 2;
  double worst = 0.0, worst_t = 0.0, u_lo = kInf, u_hi = -kInf;
  double wrong_lane_s = 0.0;
  for (size_t k = 0; k < s.size(); ++k) {
    const Sample& x = s[k];
    const int lane = f.lane(x.p);
    if (lane == 0) continue;
    const double d = std::abs(normalize_angle(x.heading - f.lane_direction(lane)));
    if (d > worst) {
      worst = d;
      worst_t = x.t_s;
    }
    if (lane == own_lane) {
      u_lo = std::min(u_lo, f.u(x.p));
      u_hi = std::max(u_hi, f.u(x.p));
    } else if (k > 0) {
      wrong_lane_s += x.t_s - s[k - 1].t_s;
    }
  }
  // The part of the TSA alongside own's passage: between the projections of
  // its start and its goal (the whole length when both lie beyond the ends).
  double alongside = t.length_m;
  if (const std::optional<Vec2> goal = goal_of(c, own); goal && !s.empty()) {
    const double a = std::max(-0.5 * t.length_m, std::min(f.u(s.front().p), f.u(*goal)));
    const double b = std::min(0.5 * t.length_m, std::max(f.u(s.front().p), f.u(*goal)));
    if (b > a) alongside = b - a;
  }
  const double covered = u_hi >= u_lo ? (u_hi - u_lo) / alongside : 0.0;
  r.pass = covered >= e.number("min_fraction") && worst <= e.number("max_deg") * kDeg;
  r.measured = "lane " + std::to_string(own_lane) + " (" + deg(normalize_angle(f.lane_direction(own_lane)), 0) +
               ") over " + fmt(100.0 * covered, 0) + "% of " + fmt(alongside, 0) + " m, heading within " + deg(worst) +
               " of the flow";
  if (worst > 0.0) r.measured += " (worst " + at_s(worst_t) + ")";
  if (wrong_lane_s > 0.0) r.measured += ", " + fmt(wrong_lane_s, 1) + " s in the other lane";
  out.push_back(r);
}

void check_tsa_hull_clear(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out, bool zone) {
  const std::string own = own_of(e, c), name = e.text("tsa");
  const Tsa& t = *scenario_tsa(c.sc, name);
  const TsaFrame f(t);
  const OrientedRect area = f.rect(zone ? t.separation_width_m : t.width_m);
  ExpectationResult r =
      result(e, own + "'s hull stays out of " + (zone ? "the separation zone of " + name : name));
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  double d = kInf, t_min = 0.0, inside_s = 0.0, first_in = -1.0;
  for (size_t k = 0; k < s.size(); ++k) {
    const double dk = hull_distance_m(hull(s[k]), area);
    if (dk < d) {
      d = dk;
      t_min = s[k].t_s;
    }
    if (dk <= 0.0) {
      if (first_in < 0.0) first_in = s[k].t_s;
      if (k > 0) inside_s += s[k].t_s - s[k - 1].t_s;
    }
  }
  r.pass = d > 0.0;
  r.measured = r.pass ? "clear by " + fmt(d, 1) + " m at the nearest (" + fmt(t_min, 1) + " s)"
                      : "entered " + at_s(first_in) + ", " + fmt(inside_s, 1) + " s inside";
  out.push_back(r);
}

void check_tsa_crossing(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), name = e.text("tsa");
  const Tsa& t = *scenario_tsa(c.sc, name);
  const TsaFrame f(t);
  ExpectationResult r = result(e, own + " crosses " + name + " within " + fmtg(e.number("max_deg")) +
                                      "° of perpendicular to the lanes");
  const auto s = series(c.log, own);
  double worst = 0.0, worst_t = 0.0, w_first = 0.0, w_last = 0.0, t_in = -1.0, t_out = -1.0;
  for (const Sample& x : s) {
    if (!f.inside(x.p)) continue;
    if (t_in < 0.0) {
      t_in = x.t_s;
      w_first = f.w(x.p);
    }
    t_out = x.t_s;
    w_last = f.w(x.p);
    const double rel = std::abs(normalize_angle(x.heading - t.angle_rad));  // [0, pi]
    const double d = std::abs(rel - 0.5 * kPi);
    if (d > worst) {
      worst = d;
      worst_t = x.t_s;
    }
  }
  if (t_in < 0.0) return out.push_back(no_data(r, "never inside " + name));
  // Crossed: in through one long side and out through the other (the
  // first and last positions inside lie in the outer quarters on either side).
  const bool crossed = w_first * w_last < 0.0 && std::abs(w_first) > 0.25 * t.width_m &&
                       std::abs(w_last) > 0.25 * t.width_m;
  r.pass = crossed && worst <= e.number("max_deg") * kDeg;
  r.measured = std::string(crossed ? "crossed" : "did NOT cross") + " in " + fmt(t_in, 1) + "-" + fmt(t_out, 1) +
               " s, heading within " + deg(worst) + " of perpendicular (worst " + at_s(worst_t) + ")";
  out.push_back(r);
}

void check_rule6_speed(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const double tol = e.number("tolerance_frac"), settle = e.number("settle_s");
  ExpectationResult r = result(e, own + " at the rule 6 speed (±" + fmtg(100.0 * tol) + "%) from " + fmtg(settle) +
                                      " s after each visibility change");
  const Ship* ship = scenario_ship(c.sc, own);
  const auto cls = ship ? c.sc.classes.find(ship->vessel_class) : c.sc.classes.end();
  if (cls == c.sc.classes.end()) return out.push_back(no_data(r, "own's vessel class is unknown"));
  const double v_max = cls->second.v_max_mps;
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  // Phases of constant sight ratio (world states carry the environment).
  struct Phase {
    double t0, ratio, vmax = -kInf;
    size_t n = 0;
  };
  std::vector<Phase> phases;
  for (const Sample& x : s) {
    const double ratio = c.log.world_states[x.state_index].environment.sight_ratio;
    if (phases.empty() || std::abs(ratio - phases.back().ratio) > tol::kRelativeTie) phases.push_back({x.t_s, ratio});
    Phase& p = phases.back();
    if (x.t_s + tol::kSimTime_s >= p.t0 + settle) {
      p.vmax = std::max(p.vmax, x.speed);
      ++p.n;
    }
  }
  r.pass = true;
  for (const Phase& p : phases) {
    const double limit = v_max - (1.0 - p.ratio) * (1.0 - p.ratio) * v_max;  // eq. 4.11
    if (!r.measured.empty()) r.measured += "; ";
    r.measured += "sight " + fmt(p.ratio, 2) + " from " + fmt(p.t0, 0) + " s: ";
    if (p.n == 0) {
      r.measured += "too short to settle";
      r.pass = false;
      continue;
    }
    r.measured += "max " + fmt(p.vmax, 2) + " m/s (limit " + fmt(limit, 3) + ")";
    if (p.vmax > limit * (1.0 + tol) || p.vmax < limit * (1.0 - tol)) r.pass = false;
  }
  out.push_back(r);
}

void check_goal_reached(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  ExpectationResult r = result(e, own + " reaches its goal within " + fmtg(e.number("within_s")) + " s");
  const std::optional<Vec2> goal = goal_of(c, own);
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  const std::optional<double> t = goal_time(c, own);
  if (!t) {
    r.pass = false;
    r.measured = "not reached";
    if (goal) r.measured += "; " + fmt((*goal - s.back().p).norm(), 0) + " m short at the end (" +
                            fmt(s.back().t_s, 0) + " s)";
    return out.push_back(r);
  }
  const size_t k = std::min(first_at_or_after(s, *t), s.size() - 1);
  r.pass = *t <= e.number("within_s") + tol::kSimTime_s;
  r.measured = at_s(*t);
  if (goal) r.measured += ", " + fmt((*goal - s[k].p).norm(), 1) + " m from it at " + fmt(s[k].speed, 2) + " m/s";
  out.push_back(r);
}

void check_route_found(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  ExpectationResult r = result(e, own + " gets a valid route to its goal");
  const std::optional<Vec2> goal = goal_of(c, own);
  for (const route_t& rt : c.log.routes) {
    if (rt.ship != own || !rt.valid) continue;
    double length = 0.0;
    for (int32_t i = 1; i < rt.num_path; ++i)
      length += std::hypot(rt.path_x_m[i] - rt.path_x_m[i - 1], rt.path_y_m[i] - rt.path_y_m[i - 1]);
    const double off = goal ? (Vec2(rt.goal_x_m, rt.goal_y_m) - *goal).norm() : 0.0;
    r.pass = off < 1.0;
    r.measured = "valid " + at_s(utime_to_s(rt.utime)) + ": " + std::to_string(rt.num_polygons) + " polygons, path " +
                 fmt(length / 1000.0, 2) + " km";
    if (!r.pass) r.measured += ", but to a point " + fmt(off, 0) + " m from the goal";
    return out.push_back(r);
  }
  std::string why;
  for (const route_t& rt : c.log.routes)
    if (rt.ship == own && !rt.reason.empty()) why = rt.reason;
  out.push_back(no_data(r, "no valid route" + (why.empty() ? std::string() : " (" + why + ")")));
}

void check_keeps_starboard(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  const std::vector<Vec2>& line = e.points.at("centreline");
  ExpectationResult r = result(e, own + " keeps >= " + fmtg(e.number("min_offset_beams")) +
                                      " beams to starboard of the channel's centre line");
  const auto s = series(c.log, own);
  if (s.empty()) return out.push_back(no_data(r, "not in the log"));
  std::vector<double> cum = {0.0};
  for (size_t i = 1; i < line.size(); ++i) cum.push_back(cum.back() + (line[i] - line[i - 1]).norm());
  const double total = cum.back();
  const double margin = e.number("end_margin_lengths") * s.front().length;
  const double need = e.number("min_offset_beams") * s.front().beam;
  double least = kInf, t_least = 0.0, s_lo = kInf, s_hi = -kInf;
  for (const Sample& x : s) {
    // Nearest point of the centre line: arc length and signed offset.
    double best = kInf, arc = 0.0, offset = 0.0;
    for (size_t i = 1; i < line.size(); ++i) {
      const Vec2 a = line[i - 1], b = line[i];
      const Vec2 q = closest_point_on_segment(x.p, a, b);
      const double d = (x.p - q).norm();
      if (d < best) {
        best = d;
        arc = cum[i - 1] + (q - a).norm();
        offset = -cross((b - a).normalized(), x.p - q);  // > 0 starboard
      }
    }
    if (arc < margin || arc > total - margin) continue;
    s_lo = std::min(s_lo, arc);
    s_hi = std::max(s_hi, arc);
    if (offset < least) {
      least = offset;
      t_least = x.t_s;
    }
  }
  if (std::isinf(least)) return out.push_back(no_data(r, "never in the checked part of the channel"));
  r.pass = least >= need;
  r.measured = "least " + fmt(least, 1) + " m to " + (least >= 0 ? "starboard" : "PORT") + " (" +
               fmt(least / s.front().beam, 1) + " beams) " + at_s(t_least) + ", over " + fmt(s_hi - s_lo, 0) +
               " m of " + fmt(total, 0) + " m";
  out.push_back(r);
}


}  // namespace helmsman::expectation_detail
