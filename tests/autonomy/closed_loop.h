// The kinematic ship the combiners' closed-loop tests step at 10 Hz (SPEC
// section 1, written here, not the simulator's, so a test of the planner
// does not depend on the simulator), and the checks on its track.
#pragma once

#include "autonomy_process/local_planner/combiner.h"
#include "common/geometry.h"
#include "common/navmesh.h"
#include "common/scenario.h"

#include <algorithm>
#include <cmath>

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

}  // namespace helmsman::test
