// Test helpers: write real LCM log files (lcm::LogFile, write mode) with real
// encoded messages, and build the messages of small hand-made runs.
#pragma once

#include "common/messages.h"

#include "helmsman/event_t.hpp"
#include "helmsman/planner_debug_t.hpp"
#include "helmsman/route_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace helmsman::test {

// A file name in the temp directory, unique per process and name, removed on
// destruction (ctest runs test cases as parallel processes).
struct TempFile {
  explicit TempFile(const std::string& name)
      : path((std::filesystem::temp_directory_path() /
              ("helmsman_tools_" + std::to_string(::getpid()) + "_" + name))
                 .string()) {
    std::filesystem::remove_all(path);
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  std::string path;
};

// Bytes one event takes in an LCM log: magic, eventnum, timestamp, channel
// length, data length, channel, data.
inline int64_t log_event_size(const std::string& channel, int64_t datalen) {
  return 4 + 8 + 8 + 4 + 4 + static_cast<int64_t>(channel.size()) + datalen;
}

class LogWriter {
 public:
  explicit LogWriter(const std::string& path) : log_(path, "w") { REQUIRE(log_.good()); }

  // Encodes msg and appends it; returns the event's size in bytes.
  template <class M>
  int64_t write(const std::string& channel, const M& msg, int64_t timestamp_us = 0) {
    std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
    REQUIRE(msg.encode(buf.data(), 0, static_cast<int>(buf.size())) == static_cast<int>(buf.size()));
    return write_raw(channel, buf, timestamp_us);
  }

  int64_t write_raw(const std::string& channel, std::vector<uint8_t> data, int64_t timestamp_us = 0) {
    lcm::LogEvent ev;
    ev.eventnum = 0;
    ev.timestamp = timestamp_us;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(data.size());
    ev.data = data.data();
    REQUIRE(log_.writeEvent(&ev) == 0);
    return log_event_size(channel, ev.datalen);
  }

 private:
  lcm::LogFile log_;
};

// A vessel class of that name, type and size (the rest: VesselClass's defaults).
inline VesselClass make_class(const std::string& name, VesselType type, double length_m, double beam_m,
                              double v_max_mps = VesselClass{}.v_max_mps) {
  VesselClass c;
  c.name = name;
  c.type = type;
  c.length_m = length_m;
  c.beam_m = beam_m;
  c.v_max_mps = v_max_mps;
  return c;
}

inline polygon_t make_polygon(const std::vector<std::pair<double, double>>& pts) {
  polygon_t p;
  for (const auto& [x, y] : pts) {
    p.x_m.push_back(x);
    p.y_m.push_back(y);
  }
  p.num_points = static_cast<int32_t>(pts.size());
  return p;
}

// Scenario "test_strait": area length x width, one land square in the north
// east, two navmesh polygons, one TSA, classes "cargo" (power-driven 100 x 20)
// and "yacht" (sailing 12 x 4); ships alpha (cargo, goal (900, 0)) and bravo
// (yacht, waypoints (0, -300), (-500, -300)).
inline scenario_t make_scenario(const std::string& run_id, double area_length_m = 2000.0,
                                double area_width_m = 1000.0) {
  Scenario sc;
  sc.name = "test_strait";
  sc.area_length_m = area_length_m;
  sc.area_width_m = area_width_m;
  const double s = area_length_m / 2000.0;  // scale the features with the map
  sc.land.push_back({{500 * s, 200 * s}, {800 * s, 200 * s}, {800 * s, 450 * s}, {500 * s, 450 * s}});
  sc.navmesh.push_back({{-1000 * s, -500 * s}, {0, -500 * s}, {0, 500 * s}, {-1000 * s, 500 * s}});
  sc.navmesh.push_back({{0, -500 * s}, {1000 * s, -500 * s}, {1000 * s, 150 * s}, {0, 150 * s}});
  Tsa t;
  t.name = "tss_mid";
  t.center_m = Vec2(-300 * s, 0);
  t.angle_rad = 0.0;
  t.length_m = 800 * s;
  t.width_m = 300 * s;
  t.separation_width_m = 60 * s;
  sc.tsas.push_back(t);
  sc.classes["cargo"] = make_class("cargo", VesselType::power_driven, 100, 20);
  sc.classes["yacht"] = make_class("yacht", VesselType::sailing, 12, 4);
  Ship a;
  a.name = "alpha";
  a.vessel_class = "cargo";
  a.task.kind = TaskKind::move_to;
  a.task.points_m = {Vec2(900 * s, 0)};
  Ship b;
  b.name = "bravo";
  b.vessel_class = "yacht";
  b.task.kind = TaskKind::waypoints;
  b.task.points_m = {Vec2(0, -300 * s), Vec2(-500 * s, -300 * s)};
  sc.ships = {a, b};
  sc.run.dt_s = 0.1;
  return to_message(sc, run_id, 0);
}

inline ship_state_t make_ship(const std::string& name, double x_m, double y_m, double heading_rad = 0.0,
                              double speed_mps = 0.0, bool collided = false) {
  ship_state_t s;
  s.name = name;
  const bool cargo = name == "alpha";
  s.vessel_class = cargo ? "cargo" : "yacht";
  s.type = cargo ? vessel_class_t::TYPE_POWER_DRIVEN : vessel_class_t::TYPE_SAILING;
  s.length_m = cargo ? 100.0 : 12.0;
  s.beam_m = cargo ? 20.0 : 4.0;
  s.x_m = x_m;
  s.y_m = y_m;
  s.heading_rad = heading_rad;
  s.speed_mps = speed_mps;
  s.turn_rate_radps = 0.0;
  s.control_mode = ship_state_t::CONTROL_AUTONOMOUS;
  s.collided = collided;
  return s;
}

// World state of `tick` at dt = 0.1 s (utime = tick * 100000 us).
inline world_state_t make_world_state(const std::string& run_id, int64_t tick,
                                      const std::vector<ship_state_t>& ships) {
  world_state_t ws;
  ws.utime = tick * 100000;
  ws.run_id = run_id;
  ws.tick = tick;
  ws.paused = false;
  ws.environment = environment_t{};
  ws.environment.sight_ratio = 1.0;
  ws.ships = ships;
  ws.num_ships = static_cast<int32_t>(ships.size());
  return ws;
}

inline event_t make_event(const std::string& run_id, int8_t kind, int64_t utime, const std::string& ship,
                          const std::string& other = "", double x_m = 0.0, double y_m = 0.0,
                          const std::string& text = "") {
  event_t e;
  e.utime = utime;
  e.run_id = run_id;
  e.kind = kind;
  e.source = "sim_process";
  e.ship = ship;
  e.other = other;
  e.rule = "";
  e.text = text;
  e.x_m = x_m;
  e.y_m = y_m;
  return e;
}

inline route_t make_route(const std::string& run_id, int64_t utime, const std::string& ship,
                          const std::vector<std::pair<double, double>>& path) {
  route_t r;
  r.utime = utime;
  r.run_id = run_id;
  r.ship = ship;
  r.valid = true;
  r.reason = "";
  r.goal_x_m = path.empty() ? 0.0 : path.back().first;
  r.goal_y_m = path.empty() ? 0.0 : path.back().second;
  r.num_polygons = 1;
  r.polygon_ids = {0};
  r.num_gates = 0;
  for (const auto& [x, y] : path) {
    r.path_x_m.push_back(x);
    r.path_y_m.push_back(y);
  }
  r.num_path = static_cast<int32_t>(path.size());
  return r;
}

inline task_t make_task(const std::string& run_id, int64_t utime, const std::string& ship, double x_m,
                        double y_m) {
  Task t;
  t.kind = TaskKind::move_to;
  t.points_m = {Vec2(x_m, y_m)};
  return to_message(t, ship, run_id, utime);
}

inline plan_node_t make_node(int32_t parent, double t_s, double x_m, double y_m, bool chosen) {
  plan_node_t n;
  n.parent = parent;
  n.t_s = t_s;
  n.x_m = x_m;
  n.y_m = y_m;
  n.heading_rad = 0.0;
  n.speed_mps = 5.0;
  n.chosen = chosen;
  n.invalid = false;
  return n;
}

inline planner_debug_t make_planner_debug(const std::string& run_id, int64_t tick, const std::string& ship,
                                          const std::vector<plan_node_t>& nodes) {
  planner_debug_t d;
  d.utime = tick * 100000;
  d.run_id = run_id;
  d.ship = ship;
  d.tick = tick;
  d.v_lower_mps = 0.0;
  d.v_upper_mps = 10.0;
  d.combiner = "potential_field";
  d.plan_valid = true;
  d.num_sources = 0;
  d.nodes = nodes;
  d.num_nodes = static_cast<int32_t>(nodes.size());
  d.num_situations = 0;
  return d;
}

}  // namespace helmsman::test
