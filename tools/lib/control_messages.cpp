#include "tools/lib/control_messages.h"

#include "common/cli.h"
#include "common/geometry.h"

#include "helmsman/ship_state_t.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <random>

#include <unistd.h>

namespace helmsman {

void read_run_env(const std::string& dir, std::string& url, std::string& run_id) {
  const std::string path = dir + "/run.env";
  std::ifstream in(path);
  if (!in) throw UsageError("--run: cannot read " + path);
  std::string line;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (value.size() >= 2 && value.front() == '\'' && value.back() == '\'') value = value.substr(1, value.size() - 2);
    if (key == "LCM_URL") url = value;
    if (key == "RUN_ID") run_id = value;
  }
  if (url.empty() || run_id.empty()) throw UsageError("--run: " + path + " lacks LCM_URL or RUN_ID");
}

int64_t new_request_id() {
  thread_local std::mt19937_64 rng{std::random_device{}() ^ (static_cast<uint64_t>(::getpid()) << 32) ^
                             static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count())};
  return static_cast<int64_t>(rng() % ((uint64_t{1} << 62) - 1)) + 1;
}

std::optional<int8_t> parse_control_mode(const std::string& name) {
  if (name == "autonomous") return ship_state_t::CONTROL_AUTONOMOUS;
  if (name == "manual") return ship_state_t::CONTROL_MANUAL;
  if (name == "course_keeping") return ship_state_t::CONTROL_COURSE_KEEPING;
  return std::nullopt;
}

const char* control_mode_name(int8_t mode) {
  switch (mode) {
    case ship_state_t::CONTROL_AUTONOMOUS: return "autonomous";
    case ship_state_t::CONTROL_MANUAL: return "manual";
    case ship_state_t::CONTROL_COURSE_KEEPING: return "course_keeping";
  }
  return "unknown";
}

sim_control_t make_sim_control(const std::string& run_id, int8_t action) {
  sim_control_t sc{};
  sc.run_id = run_id;
  sc.action = action;
  sc.steps = 1;
  sc.speed_factor = 1.0;
  return sc;
}

control_handover_t make_handover(const std::string& run_id, const std::string& ship, int8_t mode) {
  control_handover_t h{};
  h.run_id = run_id;
  h.ship = ship;
  h.mode = mode;
  h.course_rad = std::nan("");  // manual without a course: keep the current one
  h.speed_mps = std::nan("");
  return h;
}

control_handover_t make_manual_order(const std::string& run_id, const std::string& ship, double course_deg,
                                     double speed_mps) {
  control_handover_t h = make_handover(run_id, ship, ship_state_t::CONTROL_MANUAL);
  h.course_rad = nautical_deg_to_heading_rad(course_deg);
  h.speed_mps = speed_mps;
  return h;
}

task_t make_task(const std::string& run_id, const std::string& ship, int8_t kind, const std::vector<double>& x_m,
                 const std::vector<double>& y_m, bool loop, double dwell_s) {
  task_t t{};
  t.run_id = run_id;
  t.ship = ship;
  t.kind = kind;
  t.loop = loop;
  t.dwell_s = dwell_s;
  t.x_m = x_m;
  t.y_m = y_m;
  t.num_points = static_cast<int32_t>(x_m.size());
  return t;
}

}  // namespace helmsman
