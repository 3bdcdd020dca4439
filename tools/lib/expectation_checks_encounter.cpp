// Checks of an encounter: collision, hull distance, passing side, turns,
// stand-on, speed near the other ship, early action.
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


void check_no_collision(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  std::vector<std::string> ships;
  if (!e.ship.empty()) {
    ships = {e.ship};
  } else {
    for (const Ship& s : c.sc.ships)
      if (s.control == ControlMode::autonomous) ships.push_back(s.name);
  }
  std::string who;
  for (size_t i = 0; i < ships.size(); ++i) who += (i ? ", " : "") + ships[i];
  ExpectationResult r = result(e, "no collision of " + (who.empty() ? std::string("(no autonomous ship)") : who));
  std::vector<CollisionRecord> hits;
  for (const CollisionRecord& col : collisions_of(c.log))
    for (const std::string& s : ships)
      if (col.ship == s || col.other == s) {
        hits.push_back(col);
        break;
      }
  r.pass = hits.empty();
  if (hits.empty()) {
    r.measured = "none in " + fmt(c.log.end_time_s(), 1) + " s";
  } else {
    const CollisionRecord& h = hits.front();
    r.measured = h.ship + " x " + (h.other.empty() ? std::string("?") : h.other) + " " + at_s(h.t_s);
    if (hits.size() > 1) r.measured += " (+" + std::to_string(hits.size() - 1) + " more)";
  }
  out.push_back(r);
}

void check_min_hull_distance(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c);
  for (const std::string& other : others_of(e, c, own)) {
    const auto ps = pair_series(c.log, own, other);
    const double length = ps.empty() ? 0.0 : ps.front().a.length;
    const bool in_lengths = e.has("min_lengths");
    const double limit = in_lengths ? e.number("min_lengths") * length : e.number("min_m");
    std::string desc = own + "-" + other + " hulls >= ";
    desc += in_lengths ? fmtg(e.number("min_lengths")) + " L (" + fmt(limit, 0) + " m)" : fmt(limit, 1) + " m";
    ExpectationResult r = result(e, desc);
    if (ps.empty()) {
      out.push_back(no_data(r, "never in the world together"));
      continue;
    }
    double d = kInf, t = 0.0;
    for (const PairSample& p : ps) {
      const double di = hull_distance_m(hull(p.a), hull(p.b));
      if (di < d) {
        d = di;
        t = p.a.t_s;
      }
    }
    r.pass = d >= limit;
    r.measured = fmt(d, 1) + " m = " + fmt(length > 0 ? d / length : 0.0, 2) + " L " + at_s(t);
    out.push_back(r);
  }
}

void check_passes(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other"), side = e.text("side");
  ExpectationResult r = result(e, own + " passes " + other + " with it to " + side);
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  const PairSample& p = ps[cpa_index(ps)];
  const double s = side_of(p.a.p, p.a.heading, p.b.p);
  const std::string got = s > 0 ? "port" : "starboard";
  const Vec2 rel = p.b.p - p.a.p;
  const double bearing = normalize_angle(std::atan2(rel.y(), rel.x()) - p.a.heading);
  r.pass = got == side && s != 0.0;
  r.measured = got + " (relative bearing " + deg(bearing, 0) + ") at the closest approach, " + fmt(rel.norm(), 1) +
               " m " + at_s(p.a.t_s);
  out.push_back(r);
}

void check_first_turn(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), dir = e.text("direction");
  const double min_rad = e.number("min_deg") * kDeg;
  ExpectationResult r = result(e, own + "'s first alteration (>= " + fmtg(e.number("min_deg")) + "°) to " + dir);
  const auto s = series(c.log, own);
  const size_t k0 = first_at_or_after(s, e.number("from_s"));
  if (k0 >= s.size()) return out.push_back(no_data(r, "no state after from_s"));
  double largest = 0.0;
  for (size_t k = k0; k < s.size(); ++k) {
    const double d = normalize_angle(s[k].heading - s[k0].heading);
    largest = std::max(largest, std::abs(d));
    if (std::abs(d) >= min_rad) {
      const std::string got = d > 0 ? "port" : "starboard";
      r.pass = got == dir;
      r.measured = got + " (" + deg(d) + ") " + at_s(s[k].t_s);
      return out.push_back(r);
    }
  }
  out.push_back(no_data(r, "no alteration that large (largest " + deg(largest) + ")"));
}

void check_passes_astern(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  ExpectationResult r = result(e, own + " never crosses ahead of " + other);
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  // A crossing of the other's heading line between two ticks, and its signed
  // position along the line (> 0 ahead of the other's bow), both interpolated
  // linearly to where the side changes sign.
  std::vector<std::pair<double, double>> crossings;  // (t, along)
  auto along_of = [](const PairSample& p) { return heading_vector(p.b.heading).dot(p.a.p - p.b.p); };
  for (size_t k = 1; k < ps.size(); ++k) {
    const double s0 = side_of(ps[k - 1].b.p, ps[k - 1].b.heading, ps[k - 1].a.p);
    const double s1 = side_of(ps[k].b.p, ps[k].b.heading, ps[k].a.p);
    if ((s0 > 0) == (s1 > 0) && s0 != 0.0) continue;
    if (s0 == 0.0 && s1 == 0.0) continue;
    const double frac = s0 == s1 ? 1.0 : s0 / (s0 - s1);
    const double t = ps[k - 1].a.t_s + frac * (ps[k].a.t_s - ps[k - 1].a.t_s);
    crossings.emplace_back(t, along_of(ps[k - 1]) + frac * (along_of(ps[k]) - along_of(ps[k - 1])));
  }
  if (crossings.empty()) {
    r.pass = true;
    r.measured = "never crossed its track line";
    return out.push_back(r);
  }
  r.pass = true;
  std::string first_ahead;
  for (const auto& [t, along] : crossings)
    if (along > 0 && r.pass) {
      r.pass = false;
      first_ahead = "crossed " + fmt(along, 0) + " m AHEAD " + at_s(t);
    }
  if (!r.pass) {
    r.measured = first_ahead;
  } else {
    r.measured =
        "crossed its track " + fmt(-crossings.front().second, 0) + " m astern " + at_s(crossings.front().first);
    if (crossings.size() > 1) r.measured += " (" + std::to_string(crossings.size()) + " crossings, all astern)";
  }
  out.push_back(r);
}

void check_stand_on(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  const double until = e.number("until_tcpa_s");
  ExpectationResult r = result(e, own + " keeps course (±" + fmtg(e.number("heading_tol_deg")) + "°) and speed (±" +
                                      fmtg(100.0 * e.number("speed_tol_frac")) + "%) while t_cpa to " + other +
                                      " >= " + fmtg(until) + " s");
  const auto ps = pair_series(c.log, own, other);
  const size_t k0 = first_pair_at_or_after(ps, e.number("from_s"));
  if (k0 >= ps.size()) return out.push_back(no_data(r, "never in the world together"));
  const size_t kc = cpa_index(ps);
  const double h0 = ps[k0].a.heading, v0 = ps[k0].a.speed;
  double dh = 0.0, dv = 0.0, t_end = ps[k0].a.t_s;
  size_t n = 0;
  for (size_t k = k0; k < ps.size() && k < kc; ++k) {
    if (tcpa_s(ps[k]) < until) break;
    dh = std::max(dh, std::abs(normalize_angle(ps[k].a.heading - h0)));
    dv = std::max(dv, std::abs(ps[k].a.speed - v0));
    t_end = ps[k].a.t_s;
    ++n;
  }
  if (n == 0)
    return out.push_back(no_data(r, "t_cpa already below " + fmtg(until) + " s at the start: nothing to check"));
  const double dv_frac = v0 > 0.0 ? dv / v0 : (dv > 0.0 ? kInf : 0.0);
  r.pass = dh <= e.number("heading_tol_deg") * kDeg && dv_frac <= e.number("speed_tol_frac");
  r.measured = "course within " + deg(dh) + ", speed within " + fmt(dv, 2) + " m/s (" + fmt(100.0 * dv_frac, 1) +
               "%) from " + fmt(ps[k0].a.t_s, 1) + " to " + fmt(t_end, 1) + " s";
  out.push_back(r);
}

// The closest approach of the encounter that begins at k0: the run's
// closest approach, unless the range first opened to past_m after an
// earlier minimum and never came below clear_m again. Rule 17 governs the
// action taken while risk of collision exists; a ship past by past_m,
// whose later approach keeps clear_m, meets own anew without that risk (own
// heading for its goal astern of her once she is past). A closest approach
// made beyond past_m (own's first alteration opened the range before she
// came near) is past once the range opens from it at all: rule 19's turn
// back that then passes her at clear_m, outside close quarters, is such a
// new approach.
size_t encounter_cpa_index(const std::vector<PairSample>& ps, size_t k0, double past_m, double clear_m) {
  const size_t kc = cpa_index(ps);
  if (!(past_m > 0.0)) return kc;
  const auto range = [&](size_t k) { return (ps[k].b.p - ps[k].a.p).norm(); };
  size_t km = k0;
  size_t k_past = ps.size();
  for (size_t k = k0; k < ps.size(); ++k) {
    if (range(k) < range(km)) km = k;
    if (range(k) >= past_m && range(k) > range(km)) {
      k_past = k;
      break;
    }
  }
  if (k_past >= ps.size() || kc <= k_past) return kc;
  for (size_t k = k_past; k < ps.size(); ++k)
    if (range(k) < clear_m) return kc;
  return km;
}

void check_no_port_turn(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  ExpectationResult r =
      result(e, own + " turns no more than " + fmtg(e.number("max_deg")) + "° to port before passing " + other);
  const auto ps = pair_series(c.log, own, other);
  const size_t k0 = first_pair_at_or_after(ps, e.number("from_s"));
  if (k0 >= ps.size()) return out.push_back(no_data(r, "never in the world together"));
  const size_t k_run = cpa_index(ps);
  const size_t kc = encounter_cpa_index(ps, k0, e.number("past_m"), e.number("clear_m"));
  // The alteration is the heading change summed sample by sample, not the
  // heading against the first one wrapped to +-180 deg: a starboard turn
  // that goes on past 180 deg (a round turn) is no alteration to port,
  // though its heading then reads as one (thesis-m3-12-rv: about 356 deg
  // to starboard read as 179.7 deg to port).
  // With while: forward_of_beam, each stretch with her forward of own's
  // beam has its own reference heading, the heading when she came forward:
  // 19(d)(i) limits the alteration made for a vessel forward of the beam.
  const bool forward_only = e.text("while") == "forward_of_beam";
  const auto forward = [&](size_t k) {
    const Vec2 rel = ps[k].b.p - ps[k].a.p;
    return std::abs(normalize_angle(std::atan2(rel.y(), rel.x()) - ps[k].a.heading)) < 0.5 * kPi;
  };
  double d = 0.0, port = 0.0, starboard = 0.0;
  for (size_t k = k0; k <= kc && k < ps.size(); ++k) {
    if (forward_only && !forward(k)) {
      d = 0.0;
      continue;
    }
    if (k > k0 && (!forward_only || forward(k - 1))) d += normalize_angle(ps[k].a.heading - ps[k - 1].a.heading);
    port = std::max(port, d);
    starboard = std::max(starboard, -d);
  }
  r.pass = port <= e.number("max_deg") * kDeg;
  r.measured = "at most " + deg(port) + " to port (" + deg(starboard) + " to starboard)" +
               (forward_only ? " while she was forward of the beam" : "") + " until the closest approach " +
               at_s(ps[std::min(kc, ps.size() - 1)].a.t_s);
  if (kc != k_run)
    r.measured += " (past by " + fmtg(e.number("past_m")) + " m; a later approach, " +
                  fmt((ps[k_run].b.p - ps[k_run].a.p).norm(), 1) + " m " + at_s(ps[k_run].a.t_s) + ", kept " +
                  fmtg(e.number("clear_m")) + " m)";
  out.push_back(r);
}

void check_no_turn_towards(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  ExpectationResult r = result(e, own + " turns no more than " + fmtg(e.number("max_deg")) + "° towards " + other +
                                      " while she is abeam or abaft the beam");
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  const size_t kc = cpa_index(ps);
  const double aft = 0.5 * kPi - e.number("abeam_deg") * kDeg;
  // Each stretch with her abeam or abaft has its own reference heading: the
  // heading when she came that far aft. The turn since then is summed sample
  // by sample, as in no_port_turn (a round turn away is no turn towards her).
  bool in = false;
  double turned = 0.0, side = 0.0, worst = 0.0, t_worst = 0.0, t_first = -1.0;
  for (size_t k = 0; k <= kc && k < ps.size(); ++k) {
    const Vec2 rel = ps[k].b.p - ps[k].a.p;
    const double b = normalize_angle(std::atan2(rel.y(), rel.x()) - ps[k].a.heading);
    if (std::abs(b) <= aft) {
      in = false;
      continue;
    }
    if (!in) {
      in = true;
      turned = 0.0;
      side = b > 0.0 ? 1.0 : -1.0;
      if (t_first < 0.0) t_first = ps[k].a.t_s;
    } else {
      turned += normalize_angle(ps[k].a.heading - ps[k - 1].a.heading);
    }
    const double towards = side * turned;
    if (towards > worst) {
      worst = towards;
      t_worst = ps[k].a.t_s;
    }
  }
  if (t_first < 0.0)
    return out.push_back(no_data(r, "she was never abeam or abaft the beam before the closest approach"));
  r.pass = worst <= e.number("max_deg") * kDeg;
  r.measured = "at most " + deg(worst) + " towards her" + (worst > 0.0 ? " " + at_s(t_worst) : std::string()) +
               " (abeam or abaft from " + fmt(t_first, 1) + " s, closest approach " + at_s(ps[kc].a.t_s) + ")";
  out.push_back(r);
}

void check_max_speed_within(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  const double range = e.number("range_m"), vmax = e.number("max_mps");
  ExpectationResult r = result(e, own + " at most " + fmtg(vmax) + " m/s within " + fmtg(range) + " m of " + other +
                                      " (from " + fmtg(e.number("settle_s")) + " s after closing in)");
  const auto ps = pair_series(c.log, own, other);
  if (ps.empty()) return out.push_back(no_data(r, "never in the world together"));
  double t_in = -1.0, fastest = -kInf, t_fast = 0.0, closest = kInf;
  for (const PairSample& p : ps) {
    const double d = (p.b.p - p.a.p).norm();
    closest = std::min(closest, d);
    if (!(d < range)) continue;
    if (t_in < 0.0) t_in = p.a.t_s;
    if (p.a.t_s + tol::kSimTime_s < t_in + e.number("settle_s")) continue;
    if (p.a.speed > fastest) {
      fastest = p.a.speed;
      t_fast = p.a.t_s;
    }
  }
  if (t_in < 0.0) return out.push_back(no_data(r, "never within range (closest " + fmt(closest, 0) + " m)"));
  if (std::isinf(fastest)) return out.push_back(no_data(r, "within range for less than settle_s"));
  r.pass = fastest <= vmax;
  r.measured = "fastest " + fmt(fastest, 2) + " m/s " + at_s(t_fast) + " (within range from " + fmt(t_in, 1) +
               " s, closest " + fmt(closest, 0) + " m)";
  out.push_back(r);
}

void check_early_action(const Expectation& e, const Context& c, std::vector<ExpectationResult>& out) {
  const std::string own = own_of(e, c), other = e.text("other");
  const double change = e.number("min_change_deg") * kDeg, min_tcpa = e.number("min_tcpa_s");
  ExpectationResult r = result(e, own + " alters >= " + fmtg(e.number("min_change_deg")) + "° while t_cpa to " +
                                      other + " >= " + fmtg(min_tcpa) + " s");
  const auto ps = pair_series(c.log, own, other);
  const size_t k0 = first_pair_at_or_after(ps, e.number("from_s"));
  if (k0 >= ps.size()) return out.push_back(no_data(r, "never in the world together"));
  const size_t kc = cpa_index(ps);
  const double h0 = ps[k0].a.heading;
  auto dev = [&](size_t k) { return normalize_angle(ps[k].a.heading - h0); };
  size_t kr = ps.size();
  double largest = 0.0;
  for (size_t k = k0; k < ps.size(); ++k) {
    largest = std::max(largest, std::abs(dev(k)));
    if (std::abs(dev(k)) >= change) {
      kr = k;
      break;
    }
  }
  if (kr == ps.size()) return out.push_back(no_data(r, "no alteration that large (largest " + deg(largest) + ")"));
  // The start of the continuous turn that reaches it: walk back while the
  // deviation in the alteration's direction keeps falling.
  const double sgn = dev(kr) > 0 ? 1.0 : -1.0;
  size_t kb = kr;
  while (kb > k0 && sgn * dev(kb - 1) < sgn * dev(kb)) --kb;
  const double t_b = ps[kb].a.t_s;
  r.measured = fmtg(e.number("min_change_deg")) + "° to " + (sgn > 0 ? "port" : "starboard") + " reached " +
               at_s(ps[kr].a.t_s) + ", begun " + at_s(t_b);
  if (kb >= kc) {
    r.pass = false;
    r.measured += ", after the closest approach (" + fmt(ps[kc].a.t_s, 1) + " s)";
    return out.push_back(r);
  }
  double tc = tcpa_s(ps[kb]);
  if (!(tc > 0.0)) tc = kInf;  // not yet closing: long before any CPA
  r.pass = tc >= min_tcpa;
  r.measured += std::isinf(tc) ? ", before the ships were closing" : " with t_cpa " + fmt(tc, 1) + " s";
  out.push_back(r);
}

}  // namespace helmsman::expectation_detail
