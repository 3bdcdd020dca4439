// The kinematic ship the combiners' closed-loop tests step at 10 Hz (SPEC
// section 1, written here, not the simulator's, so a test of the planner
// does not depend on the simulator), the checks on its track, and the loop
// that runs a combiner (or the whole local planner) against it.
#pragma once

#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/local_planner.h"
#include "autonomy_process/local_planner/modules/route_bounds.h"
#include "autonomy_process/local_planner/modules/target.h"
#include "common/geometry.h"
#include "common/navmesh.h"
#include "common/scenario.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace helmsman::test {

inline Polygon rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

struct TestShip {
  Vec2 pos = Vec2::Zero();
  double psi = 0.0;
  double v = 0.0;
};

// SPEC section 1 (eq. 2.14-2.19): speed towards v_target at |a| (capped by
// a_max / |a_min|), heading towards psi_target the short way at |omega|,
// no overshoot; position with the step means plus drift.
inline TestShip step(const TestShip& s, const Command& u, const VesselClass& c, const Environment& env, double dt) {
  TestShip n = s;
  const double vt = std::clamp(u.v_target_mps, c.v_min_mps, c.v_max_mps);
  const double acc = vt > s.v ? std::min(u.a_mps2, c.a_max_mps2) : std::min(u.a_mps2, -c.a_min_mps2);
  n.v = vt > s.v ? std::min(vt, s.v + acc * dt) : std::max(vt, s.v - acc * dt);
  const double dpsi_max = std::min(u.omega_radps, c.omega_max_radps) * dt;
  const double dpsi = std::clamp(normalize_angle(u.psi_target_rad - s.psi), -dpsi_max, dpsi_max);
  const double psi_mean = s.psi + 0.5 * dpsi;
  n.pos = s.pos + (heading_vector(psi_mean) * 0.5 * (s.v + n.v) + env.wind_mps * c.tau_wind +
                   env.current_mps * c.tau_current) *
                      dt;
  n.psi = normalize_angle(s.psi + dpsi);
  return n;
}

inline bool finite(const Command& u) {
  return std::isfinite(u.v_target_mps) && std::isfinite(u.a_mps2) && std::isfinite(u.psi_target_rad) &&
         std::isfinite(u.omega_radps);
}

// The hull's centre and corners all inside the mesh.
inline bool hull_in_mesh(const NavMesh& mesh, const TestShip& s, const VesselClass& c) {
  const OrientedRect hull{s.pos, s.psi, c.length_m, c.beam_m};
  if (mesh.locate(s.pos) < 0) return false;
  for (const Vec2& q : hull.corners())
    if (mesh.locate(q) < 0) return false;
  return true;
}

inline PotentialSource point_source(double c, Vec2 p) {
  PotentialSource s;
  s.kind = SourceKind::point;
  s.strength_m = c;
  s.points_m = {p};
  return s;
}

// Own ("own") at one instant, for single-cycle decisions.
inline WorldView single_view(const NavMesh* mesh, const Route* route, const VesselClass& cls, Vec2 pos, double psi,
                             double v, std::optional<Vec2> goal) {
  WorldView w;
  w.own_class = &cls;
  w.navmesh = mesh;
  w.route = route;
  w.goal_m = goal;
  w.own.name = "own";
  w.own.length_m = cls.length_m;
  w.own.beam_m = cls.beam_m;
  w.own.position_m = pos;
  w.own.heading_rad = psi;
  w.own.speed_mps = v;
  return w;
}

// A ship on a fixed course and speed (SPEC section 5: the others do not evade).
struct Traffic {
  std::string name = "other";
  Vec2 pos = Vec2::Zero();
  double psi = 0.0;
  double v = 0.0;
  double length = 20.0, beam = 5.0;
  ShipSnapshot snapshot() const {
    ShipSnapshot s;
    s.name = name;
    s.length_m = length;
    s.beam_m = beam;
    s.position_m = pos;
    s.heading_rad = psi;
    s.speed_mps = v;
    return s;
  }
};

// One autonomy cycle as the process runs it: global planner (replan when
// the polygon changes), then either the general modules and the combiner
// alone, or the whole local planner (rule modules included) with this
// combiner; the ship stepped, the traffic moved, the track measured.
template <class CombinerT>
struct ClosedLoop {
  const NavMesh& mesh;
  VesselClass cls;
  Environment env;
  Vec2 goal;
  bool use_modules = true;
  bool full_planner = false;
  std::vector<PotentialSource> extra;  // e.g. a rule's source, added every cycle
  std::vector<Traffic> traffic;
  CombinerT combiner;
  std::unique_ptr<LocalPlanner> planner;
  Route route;
  int route_polygon = -2;
  int invalid_plans = 0;
  bool left_mesh = false;
  bool nan = false;
  double max_speed = 0.0;
  double min_speed_moving = 1e9;   // lowest speed while farther than 100 m from the goal
  Vec2 probe = Vec2::Zero();
  double min_probe_distance = 1e9;  // closest approach to `probe`
  double y_at_probe_x = 0.0;        // y where the track crosses x = probe.x
  double arrived_t = -1.0;          // first time within 5 m of the goal and stopped
  // Against traffic[0]: closest centre distance, and its side (own body
  // frame y, > 0 port) when it comes abeam (its x in own's frame changes
  // sign from + to -).
  double min_centre_distance = 1e9;
  double abeam_y = 0.0;
  bool abeam_seen = false;
  double first_turn = 0.0;  // sign of the first heading change larger than 5 deg
  std::vector<Command> commands;
  std::vector<TestShip> track;  // own after each tick

  ClosedLoop(const NavMesh& m, Vec2 g) : mesh(m), goal(g) {}

  WorldView view(const TestShip& s, double t_s) const {
    WorldView w = single_view(&mesh, &route, cls, s.pos, s.psi, s.v, goal);
    w.t_s = t_s;
    w.environment = env;
    for (const Traffic& t : traffic) w.others.push_back(t.snapshot());
    return w;
  }

  Command decide(const WorldView& w, PlanDebug& dbg) {
    if (full_planner) {
      LocalPlanResult r = planner->plan(w);
      dbg = r.debug;
      return r.command;
    }
    BehaviorData data;
    if (use_modules) {
      RouteBoundsModule().process(w, data);
      TargetModule().process(w, data);
    }
    for (const auto& e : extra) data.add(e);
    return combiner.combine(w, data, &dbg);
  }

  void measure(const TestShip& before, const TestShip& s, int k, double dt, double psi0) {
    if (!hull_in_mesh(mesh, s, cls)) left_mesh = true;
    max_speed = std::max(max_speed, s.v);
    if (k > 0 && (s.pos - goal).norm() > 100.0) min_speed_moving = std::min(min_speed_moving, s.v);
    min_probe_distance = std::min(min_probe_distance, (s.pos - probe).norm());
    if (arrived_t < 0.0 && (s.pos - goal).norm() < 5.0 && std::abs(s.v) < 0.25) arrived_t = (k + 1) * dt;
    if ((before.pos.x() - probe.x()) * (s.pos.x() - probe.x()) <= 0.0 && before.pos.x() != s.pos.x())
      y_at_probe_x = s.pos.y();
    if (first_turn == 0.0 && std::abs(normalize_angle(s.psi - psi0)) > 0.0873)
      first_turn = normalize_angle(s.psi - psi0) > 0.0 ? 1.0 : -1.0;
    if (!traffic.empty()) {
      const Traffic& t = traffic[0];
      min_centre_distance = std::min(min_centre_distance, (t.pos - s.pos).norm());
      const Vec2 r = t.pos - s.pos;
      const double x = r.dot(heading_vector(s.psi));
      if (!abeam_seen && x < 0.0 && r.norm() < 400.0) {
        abeam_seen = true;
        abeam_y = cross(heading_vector(s.psi), r);
      }
    }
  }

  TestShip run(TestShip s, int ticks, double dt = 0.1) {
    if (full_planner) {
      VesselClass c = cls;
      c.combiner = combiner.name();
      planner = std::make_unique<LocalPlanner>(c);
    }
    const double psi0 = s.psi;
    for (int k = 0; k < ticks; ++k) {
      const int poly = mesh.locate(s.pos);
      if (poly != route_polygon) {
        route = mesh.plan(s.pos, goal);
        route_polygon = poly;
      }
      PlanDebug dbg;
      const Command u = decide(view(s, k * dt), dbg);
      commands.push_back(u);
      if (!finite(u)) nan = true;
      if (!dbg.plan_valid) ++invalid_plans;
      const TestShip before = s;
      s = step(s, u, cls, env, dt);
      for (Traffic& t : traffic) t.pos += heading_vector(t.psi) * t.v * dt;
      measure(before, s, k, dt, psi0);
      track.push_back(s);
    }
    return s;
  }
};

}  // namespace helmsman::test
