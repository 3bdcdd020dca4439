// Test fixtures of the rule-module tests: ships and a world view in open
// water (20 m x 5 m power-driven ships unless stated, omega_max 0.1 rad/s,
// v_max 10 m/s: the VesselClass defaults, i.e. the thesis scale).
#pragma once

#include "autonomy_process/local_planner/behavior.h"
#include "autonomy_process/local_planner/potential.h"
#include "autonomy_process/local_planner/situation_tracker.h"
#include "autonomy_process/local_planner/world_view.h"
#include "common/geometry.h"

#include <algorithm>
#include <string>
#include <vector>

namespace helmsman::test {

inline double deg(double d) { return d * kPi / 180.0; }

inline ShipSnapshot ship(const std::string& name, double x, double y, double psi, double v,
                         VesselType type = VesselType::power_driven, double length = 20.0, double beam = 5.0) {
  ShipSnapshot s;
  s.name = name;
  s.type = type;
  s.length_m = length;
  s.beam_m = beam;
  s.position_m = {x, y};
  s.heading_rad = psi;
  s.speed_mps = v;
  return s;
}

// A world view that owns what it points to. Copying is disabled since the
// view holds pointers into the fixture.
struct TestWorld {
  VesselClass own_class;
  Scenario scenario;
  WorldView view;

  explicit TestWorld(const ShipSnapshot& own, std::vector<ShipSnapshot> others = {}) {
    own_class.type = own.type;
    own_class.length_m = own.length_m;
    own_class.beam_m = own.beam_m;
    view.own = own;
    view.others = std::move(others);
    view.own_class = &own_class;
    view.scenario = &scenario;
  }
  TestWorld(const TestWorld&) = delete;
  TestWorld& operator=(const TestWorld&) = delete;

  TestWorld& goal(double x, double y) {
    view.goal_m = Vec2(x, y);
    return *this;
  }
  const ShipSnapshot& other(size_t i = 0) const { return view.others.at(i); }
};

// Force of `sources` at p, expressed in own ship's body frame (x ahead,
// y to port).
inline Vec2 body_force(const std::vector<PotentialSource>& sources, const ShipSnapshot& own, const Vec2& p,
                       double t_s = 0.0) {
  const Vec2 f = field_force(sources, p, t_s);
  const Vec2 h = heading_vector(own.heading_rad);
  return {f.dot(h), cross(h, f)};
}

// Number of sources in `d` of that origin (a module or rule tag).
inline int count_origin(const BehaviorData& d, const std::string& origin) {
  int n = 0;
  for (const auto& s : d.sources) n += s.origin == origin;
  return n;
}

// The tracker's starts and ends since the last call; the rule-8 manoeuvre's
// decision events are left out.
inline std::vector<SituationEvent> take_changes(SituationTracker& tracker) {
  std::vector<SituationEvent> ev = tracker.take_events();
  ev.erase(std::remove_if(ev.begin(), ev.end(),
                          [](const SituationEvent& e) { return e.kind == SituationEvent::Kind::decision; }),
           ev.end());
  return ev;
}

// A point `ahead_m` ahead of own ship.
inline Vec2 ahead_of(const ShipSnapshot& own, double ahead_m) {
  return own.position_m + heading_vector(own.heading_rad) * ahead_m;
}

}  // namespace helmsman::test
