#include "common/messages.h"

namespace helmsman {

polygon_t to_message(const Polygon& poly) {
  polygon_t m;
  m.num_points = static_cast<int32_t>(poly.size());
  for (const Vec2& p : poly) {
    m.x_m.push_back(p.x());
    m.y_m.push_back(p.y());
  }
  return m;
}

Polygon from_message(const polygon_t& msg) {
  Polygon poly;
  poly.reserve(msg.num_points);
  for (int32_t i = 0; i < msg.num_points; ++i) poly.emplace_back(msg.x_m[i], msg.y_m[i]);
  return poly;
}

task_t to_message(const Task& task, const std::string& ship, const std::string& run_id, int64_t utime) {
  task_t m{};  // request_id 0, sender "": no request
  m.utime = utime;
  m.run_id = run_id;
  m.ship = ship;
  m.kind = static_cast<int8_t>(task.kind);
  m.loop = task.loop;
  m.dwell_s = task.dwell_s;
  m.num_points = static_cast<int32_t>(task.points_m.size());
  for (const Vec2& p : task.points_m) {
    m.x_m.push_back(p.x());
    m.y_m.push_back(p.y());
  }
  return m;
}

Task from_message(const task_t& msg) {
  Task t;
  t.kind = static_cast<TaskKind>(msg.kind);
  t.loop = msg.loop;
  t.dwell_s = msg.dwell_s;
  for (int32_t i = 0; i < msg.num_points; ++i) t.points_m.emplace_back(msg.x_m[i], msg.y_m[i]);
  return t;
}

scenario_t to_message(const Scenario& sc, const std::string& run_id, int64_t utime) {
  scenario_t m;
  m.utime = utime;
  m.run_id = run_id;
  m.name = sc.name;
  m.area_length_m = sc.area_length_m;
  m.area_width_m = sc.area_width_m;
  m.dt_s = sc.run.dt_s;
  for (const Polygon& p : sc.land) m.land.push_back(to_message(p));
  m.num_land = static_cast<int32_t>(m.land.size());
  for (const Polygon& p : sc.navmesh) m.navmesh.push_back(to_message(p));
  m.num_navmesh = static_cast<int32_t>(m.navmesh.size());
  for (const Tsa& t : sc.tsas) {
    tsa_t tm;
    tm.name = t.name;
    tm.center_x_m = t.center_m.x();
    tm.center_y_m = t.center_m.y();
    tm.angle_rad = t.angle_rad;
    tm.length_m = t.length_m;
    tm.width_m = t.width_m;
    tm.separation_width_m = t.separation_width_m;
    m.tsas.push_back(tm);
  }
  m.num_tsas = static_cast<int32_t>(m.tsas.size());
  for (const auto& [name, c] : sc.classes) {
    vessel_class_t cm;
    cm.name = name;
    cm.type = static_cast<int8_t>(c.type);
    cm.length_m = c.length_m;
    cm.beam_m = c.beam_m;
    cm.height_m = c.height_m;
    cm.v_min_mps = c.v_min_mps;
    cm.v_max_mps = c.v_max_mps;
    cm.a_max_mps2 = c.a_max_mps2;
    cm.a_min_mps2 = c.a_min_mps2;
    cm.omega_max_radps = c.omega_max_radps;
    cm.tau_wind = c.tau_wind;
    cm.tau_current = c.tau_current;
    cm.combiner = c.combiner;
    for (const Polygon& p : c.navmesh) cm.navmesh.push_back(to_message(p));
    cm.num_navmesh = static_cast<int32_t>(cm.navmesh.size());
    for (const auto& [key, value] : c.params) {
      param_t pm;
      pm.key = key;
      pm.value = value;
      cm.params.push_back(pm);
    }
    cm.num_params = static_cast<int32_t>(cm.params.size());
    m.classes.push_back(cm);
  }
  m.num_classes = static_cast<int32_t>(m.classes.size());
  for (const Ship& s : sc.ships) {
    ship_info_t sm;
    sm.name = s.name;
    sm.vessel_class = s.vessel_class;
    sm.control_mode = static_cast<int8_t>(s.control);
    sm.task = to_message(s.task, s.name, run_id, utime);
    m.ships.push_back(sm);
  }
  m.num_ships = static_cast<int32_t>(m.ships.size());
  return m;
}

Scenario from_message(const scenario_t& m) {
  Scenario sc;
  sc.name = m.name;
  sc.area_length_m = m.area_length_m;
  sc.area_width_m = m.area_width_m;
  sc.run.dt_s = m.dt_s;
  for (const polygon_t& p : m.land) sc.land.push_back(from_message(p));
  for (const polygon_t& p : m.navmesh) sc.navmesh.push_back(from_message(p));
  for (const tsa_t& tm : m.tsas) {
    Tsa t;
    t.name = tm.name;
    t.center_m = Vec2(tm.center_x_m, tm.center_y_m);
    t.angle_rad = tm.angle_rad;
    t.length_m = tm.length_m;
    t.width_m = tm.width_m;
    t.separation_width_m = tm.separation_width_m;
    sc.tsas.push_back(t);
  }
  for (const vessel_class_t& cm : m.classes) {
    VesselClass c;
    c.name = cm.name;
    c.type = static_cast<VesselType>(cm.type);
    c.length_m = cm.length_m;
    c.beam_m = cm.beam_m;
    c.height_m = cm.height_m;
    c.v_min_mps = cm.v_min_mps;
    c.v_max_mps = cm.v_max_mps;
    c.a_max_mps2 = cm.a_max_mps2;
    c.a_min_mps2 = cm.a_min_mps2;
    c.omega_max_radps = cm.omega_max_radps;
    c.tau_wind = cm.tau_wind;
    c.tau_current = cm.tau_current;
    c.combiner = cm.combiner;
    for (const polygon_t& p : cm.navmesh) c.navmesh.push_back(from_message(p));
    for (const param_t& pm : cm.params) c.params[pm.key] = pm.value;
    sc.classes[c.name] = c;
  }
  for (const ship_info_t& sm : m.ships) {
    Ship s;
    s.name = sm.name;
    s.vessel_class = sm.vessel_class;
    s.control = static_cast<ControlMode>(sm.control_mode);
    s.task = from_message(sm.task);
    sc.ships.push_back(s);
  }
  return sc;
}

}  // namespace helmsman
