#include "tools/lib/run_summary.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace helmsman {

namespace {

OrientedRect hull_of(const ship_state_t& s) {
  OrientedRect r;
  r.center_m = Vec2(s.x_m, s.y_m);
  r.heading_rad = s.heading_rad;
  r.length_m = s.length_m;
  r.beam_m = s.beam_m;
  return r;
}

bool involves(const CollisionRecord& c, const std::string& ship) {
  return c.ship == ship || c.other == ship;
}

std::string fixed1(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

double hull_distance_m(const OrientedRect& a, const OrientedRect& b) {
  if (rects_overlap(a, b)) return 0.0;
  // Two disjoint convex polygons: the closest pair of points always has a
  // vertex of one polygon at one end, so corner-to-edge distances suffice.
  const auto ca = a.corners();
  const auto cb = b.corners();
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, distance_point_segment(ca[i], cb[j], cb[(j + 1) % 4]));
      d = std::min(d, distance_point_segment(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return d;
}

std::vector<CollisionRecord> collisions_of(const RunLog& log) {
  std::vector<CollisionRecord> out;
  std::set<std::tuple<int64_t, std::string, std::string>> seen;
  for (const event_t& e : log.events) {
    if (e.kind != event_t::KIND_COLLISION) continue;
    const auto key = std::make_tuple(e.utime, std::min(e.ship, e.other), std::max(e.ship, e.other));
    if (!seen.insert(key).second) continue;
    CollisionRecord c;
    c.t_s = utime_to_s(e.utime);
    c.ship = e.ship;
    c.other = e.other;
    c.position_m = Vec2(e.x_m, e.y_m);
    out.push_back(c);
  }
  // A collided flag without any collision event naming the ship (e.g. the
  // event got lost with a truncated log): report it from the first state.
  std::vector<CollisionRecord> flagged;
  std::set<std::string> done;
  for (const world_state_t& ws : log.world_states) {
    for (const ship_state_t& s : ws.ships) {
      if (!s.collided || done.count(s.name)) continue;
      done.insert(s.name);
      const bool reported = std::any_of(out.begin(), out.end(),
                                        [&](const CollisionRecord& c) { return involves(c, s.name); });
      if (reported) continue;
      CollisionRecord c;
      c.t_s = utime_to_s(ws.utime);
      c.ship = s.name;
      c.position_m = Vec2(s.x_m, s.y_m);
      flagged.push_back(c);
    }
  }
  out.insert(out.end(), flagged.begin(), flagged.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const CollisionRecord& a, const CollisionRecord& b) { return a.t_s < b.t_s; });
  return out;
}

RunSummary summarize(const RunLog& log) {
  RunSummary sum;
  sum.run_id = log.run_id;
  if (log.scenario) sum.scenario_name = log.scenario->name;
  sum.ticks = static_cast<int64_t>(log.world_states.size());
  if (!log.world_states.empty()) {
    sum.start_s = utime_to_s(log.world_states.front().utime);
    sum.end_s = utime_to_s(log.world_states.back().utime);
  }
  sum.trailing_bytes = log.trailing_bytes;
  sum.skipped_events = log.num_undecodable;
  sum.skipped_bytes = log.num_skipped_bytes;
  sum.collisions = collisions_of(log);
  for (const event_t& e : log.events) {
    if (e.kind == event_t::KIND_RUN_END) {
      sum.run_end_event = true;
      sum.run_end_text = e.text;
      if (e.text.find("NOT REPRODUCIBLE") != std::string::npos) sum.reproducible = false;
    }
    if (e.kind == event_t::KIND_WARNING || e.kind == event_t::KIND_ERROR)
      sum.problems.push_back(ProblemRecord{utime_to_s(e.utime), e.kind, e.source, e.ship, e.text});
  }

  const std::vector<std::string> names = log.ship_names();
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < names.size(); ++i) {
    index[names[i]] = i;
    ShipSummary s;
    s.name = names[i];
    sum.ships.push_back(s);
  }
  std::vector<bool> seen(names.size(), false);
  // closest[{i, j}] for i < j (indices into names).
  std::map<std::pair<size_t, size_t>, ClosestApproach> closest;

  for (const world_state_t& ws : log.world_states) {
    const double t = utime_to_s(ws.utime);
    for (const ship_state_t& st : ws.ships) {
      ShipSummary& s = sum.ships[index.at(st.name)];
      const Vec2 p(st.x_m, st.y_m);
      const size_t i = index.at(st.name);
      if (!seen[i]) {
        seen[i] = true;
        s.start_m = p;
      } else {
        s.distance_m += (p - s.final_m).norm();
      }
      s.final_m = p;
      s.final_heading_rad = st.heading_rad;
      s.final_speed_mps = st.speed_mps;
      s.vessel_class = st.vessel_class;
      s.type = static_cast<VesselType>(st.type);
      s.length_m = st.length_m;
      s.beam_m = st.beam_m;
      s.collided = st.collided;
    }
    for (size_t a = 0; a < ws.ships.size(); ++a) {
      for (size_t b = a + 1; b < ws.ships.size(); ++b) {
        const ship_state_t& sa = ws.ships[a];
        const ship_state_t& sb = ws.ships[b];
        size_t ia = index.at(sa.name), ib = index.at(sb.name);
        if (ia == ib) continue;  // a name twice in one state: nothing to compare
        if (ia > ib) std::swap(ia, ib);
        const double dc = (Vec2(sa.x_m, sa.y_m) - Vec2(sb.x_m, sb.y_m)).norm();
        const double dh = hull_distance_m(hull_of(sa), hull_of(sb));
        auto [it, fresh] = closest.try_emplace({ia, ib});
        ClosestApproach& c = it->second;
        if (fresh || dc < c.centre_m) {
          c.centre_m = dc;
          c.centre_t_s = t;
        }
        if (fresh || dh < c.hull_m) {
          c.hull_m = dh;
          c.hull_t_s = t;
        }
      }
    }
  }
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t j = 0; j < names.size(); ++j) {
      if (i == j) continue;
      const auto it = closest.find({std::min(i, j), std::max(i, j)});
      if (it == closest.end()) continue;
      ClosestApproach c = it->second;
      c.other = names[j];
      sum.ships[i].closest.push_back(c);
    }
  }
  for (const event_t& e : log.events) {
    if (e.kind == event_t::KIND_INFO && e.source == "sim_process") {
      const auto it = index.find(e.ship);
      if (it == index.end()) continue;
      if (auto lag = parse_lag_stats(e.text)) sum.ships[it->second].lag = *lag;
      continue;
    }
    if (e.kind != event_t::KIND_GOAL_REACHED && e.kind != event_t::KIND_TASK_DONE) continue;
    const auto it = index.find(e.ship);
    if (it == index.end()) continue;
    GoalRecord g;
    g.t_s = utime_to_s(e.utime);
    g.kind = e.kind;
    g.text = e.text;
    sum.ships[it->second].goals.push_back(g);
  }
  return sum;
}

std::string format_summary(const RunSummary& sum) {
  std::string out = "run '" + sum.run_id + "'";
  if (!sum.scenario_name.empty()) out += ", scenario '" + sum.scenario_name + "'";
  out += ": " + fixed1(sum.duration_s()) + " s sim time (" + fixed1(sum.start_s) + " .. " +
         fixed1(sum.end_s) + " s), " + std::to_string(sum.ticks) + " ticks, " +
         std::to_string(sum.ships.size()) + " ships";
  if (!sum.run_end_event) out += ", no run-end event";
  if (sum.trailing_bytes > 0)
    out += ", log cut off (" + std::to_string(sum.trailing_bytes) + " bytes after the last event)";
  if (sum.skipped_events > 0)
    out += ", " + std::to_string(sum.skipped_events) + " malformed events skipped";
  if (sum.skipped_bytes > 0) out += ", " + std::to_string(sum.skipped_bytes) + " corrupt bytes skipped";
  out += "\n";
  for (const ShipSummary& s : sum.ships) {
    out += "  " + s.name + " (" + s.vessel_class + ", " + to_string(s.type) + ", " + fixed1(s.length_m) +
           " x " + fixed1(s.beam_m) + " m): " + fixed1(s.distance_m) + " m travelled, final (" +
           fixed1(s.final_m.x()) + ", " + fixed1(s.final_m.y()) + ") m at " + fixed1(s.final_speed_mps) +
           " m/s";
    if (s.collided) out += ", COLLIDED";
    int goals = 0;
    for (const GoalRecord& g : s.goals) {
      const char* what = g.kind == event_t::KIND_TASK_DONE ? "task done" : "goal reached";
      out += std::string(goals++ ? ", " : "; ") + what + " at " + fixed1(g.t_s) + " s";
    }
    if (s.goals.empty()) out += "; no goal reached";
    for (const ClosestApproach& c : s.closest)
      out += "; closest " + c.other + " " + fixed1(c.centre_m) + " m at " + fixed1(c.centre_t_s) +
             " s (hull " + fixed1(c.hull_m) + " m at " + fixed1(c.hull_t_s) + " s)";
    out += "\n";
  }
  for (const ShipSummary& s : sum.ships) {
    if (!s.lag) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "  command lag %s: mean %.2f, p95 %lld, max %lld, last quarter mean %.2f max %lld ticks (%lld ticks "
                  "measured)\n",
                  s.name.c_str(), s.lag->mean_ticks, static_cast<long long>(s.lag->p95_ticks),
                  static_cast<long long>(s.lag->max_ticks), s.lag->last_quarter_mean_ticks,
                  static_cast<long long>(s.lag->last_quarter_max_ticks),
                  static_cast<long long>(s.lag->samples));
    out += buf;
  }
  if (!sum.reproducible) out += "NOT REPRODUCIBLE: " + sum.run_end_text + "\n";
  if (sum.collisions.empty()) {
    out += "collisions: none\n";
  } else {
    for (const CollisionRecord& c : sum.collisions)
      out += "collision: " + c.ship + (c.other.empty() ? "" : " - " + c.other) + " at " + fixed1(c.t_s) +
             " s, (" + fixed1(c.position_m.x()) + ", " + fixed1(c.position_m.y()) + ") m\n";
  }
  if (sum.problems.empty()) {
    out += "warnings and errors: none\n";
  } else {
    out += "warnings and errors: " + std::to_string(sum.problems.size()) + "\n";
    for (const ProblemRecord& p : sum.problems)
      out += std::string(p.kind == event_t::KIND_ERROR ? "  ERROR " : "  WARNING ") + "at " + fixed1(p.t_s) + " s " +
             (p.source.empty() ? "?" : p.source) + (p.ship.empty() ? "" : " [" + p.ship + "]") + ": " + p.text + "\n";
  }
  return out;
}

std::string format_summary(const RunLog& log) { return format_summary(summarize(log)); }

}  // namespace helmsman
