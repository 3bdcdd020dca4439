// helmsman_ctl: control a running simulation from the shell.
#include "common/cli.h"
#include "common/geometry.h"

#include "helmsman/control_handover_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/ship_state_t.hpp"
#include "helmsman/task_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {
const char* kHelp = R"HELP(helmsman_ctl: control a running Helmsman simulation.

usage: helmsman_ctl (--run RUN_DIR | --lcm-url URL --run-id ID) COMMAND [ARGS]

  --run RUN_DIR     a run folder made by tools/helmsman-run (reads RUN_DIR/run.env)
  --lcm-url URL     LCM URL of the run;  --run-id ID  its run id

commands:
  pause                         stop the clock
  resume                        start it again
  step [N]                      advance N ticks (default 1) while paused
  speed FACTOR                  real-time mode: sim seconds per wall second (> 0)
  stop                          end the run
  remove SHIP                   delete a ship from the simulation
  handover SHIP MODE            MODE: autonomous | manual | course_keeping
  manual SHIP COURSE_DEG SPEED_MPS
                                manual control: steer SHIP to this course (deg, nautical:
                                0 = north, 90 = east) and speed
  goal SHIP X_M Y_M             replace SHIP's task by "move to (X_M, Y_M)"
  waypoints SHIP X1 Y1 X2 Y2 ... [--loop]
  shuttle SHIP X1 Y1 X2 Y2 [--dwell-s S]

writes: SIM_CONTROL, CONTROL_HANDOVER, TASK_<ship>
example: helmsman_ctl --run runs/default-20261213-120000 manual alpha 90 6
)HELP";

using helmsman::UsageError;

// run.env: KEY=VALUE lines written by the launcher.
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

double to_number(const std::string& what, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw UsageError(what + ": expected a number, got '" + s + "'");
  return v;
}

void need(const std::vector<std::string>& p, size_t n, const std::string& usage) {
  if (p.size() != n) throw UsageError(p[0] + ": usage: helmsman_ctl " + usage);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--run", "--lcm-url", "--run-id", "--dwell-s"}, {"--help", "--loop"});
    if (args.flag("--help") || args.positional().empty()) {
      std::cout << kHelp;
      return args.flag("--help") ? 0 : 2;
    }
    std::string url = lcm_url_from(args), run_id = args.get("--run-id", "");
    if (args.has("--run")) read_run_env(args.get("--run", ""), url, run_id);
    if (run_id.empty()) throw UsageError("--run-id: required (or give --run RUN_DIR)");
    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at '" + url + "'");

    const auto& p = args.positional();
    const std::string& cmd = p[0];
    sim_control_t sc{};
    sc.run_id = run_id;
    sc.steps = 1;
    sc.speed_factor = 1.0;
    bool send_sc = true;
    if (cmd == "pause") {
      need(p, 1, "pause");
      sc.action = sim_control_t::ACTION_PAUSE;
    } else if (cmd == "resume") {
      need(p, 1, "resume");
      sc.action = sim_control_t::ACTION_RESUME;
    } else if (cmd == "step") {
      if (p.size() > 2) throw UsageError("step: usage: helmsman_ctl step [N]");
      sc.action = sim_control_t::ACTION_STEP;
      if (p.size() == 2) {
        const double n = to_number("step N", p[1]);
        if (n < 1 || n != static_cast<int>(n)) throw UsageError("step N: expected an integer >= 1, got '" + p[1] + "'");
        sc.steps = static_cast<int>(n);
      }
    } else if (cmd == "speed") {
      need(p, 2, "speed FACTOR");
      sc.action = sim_control_t::ACTION_SET_SPEED_FACTOR;
      sc.speed_factor = to_number("speed FACTOR", p[1]);
      if (!(sc.speed_factor > 0)) throw UsageError("speed FACTOR: must be > 0, got '" + p[1] + "'");
    } else if (cmd == "stop") {
      need(p, 1, "stop");
      sc.action = sim_control_t::ACTION_STOP;
    } else if (cmd == "remove") {
      need(p, 2, "remove SHIP");
      sc.action = sim_control_t::ACTION_REMOVE_SHIP;
      sc.ship = p[1];
    } else {
      send_sc = false;
    }
    if (send_sc) {
      lcm.publish("SIM_CONTROL", &sc);
      return 0;
    }

    if (cmd == "handover" || cmd == "manual") {
      control_handover_t h{};
      h.run_id = run_id;
      if (cmd == "handover") {
        need(p, 3, "handover SHIP autonomous|manual|course_keeping");
        h.ship = p[1];
        if (p[2] == "autonomous") h.mode = ship_state_t::CONTROL_AUTONOMOUS;
        else if (p[2] == "manual") h.mode = ship_state_t::CONTROL_MANUAL;
        else if (p[2] == "course_keeping") h.mode = ship_state_t::CONTROL_COURSE_KEEPING;
        else throw UsageError("handover MODE: expected autonomous, manual or course_keeping, got '" + p[2] + "'");
        h.course_rad = std::nan("");  // manual without a course: keep the current one
        h.speed_mps = std::nan("");
      } else {
        need(p, 4, "manual SHIP COURSE_DEG SPEED_MPS");
        h.ship = p[1];
        h.mode = ship_state_t::CONTROL_MANUAL;
        const double course_deg = to_number("manual COURSE_DEG", p[2]);
        // Nautical course (0 = north, clockwise) to the world heading (0 = east, ccw).
        h.course_rad = normalize_angle((90.0 - course_deg) * kPi / 180.0);
        h.speed_mps = to_number("manual SPEED_MPS", p[3]);
      }
      lcm.publish("CONTROL_HANDOVER", &h);
      return 0;
    }

    if (cmd == "goal" || cmd == "waypoints" || cmd == "shuttle") {
      if (p.size() < 2) throw UsageError(cmd + ": missing SHIP");
      task_t t{};
      t.run_id = run_id;
      t.ship = p[1];
      if ((p.size() - 2) % 2 != 0 || p.size() < 4) throw UsageError(cmd + ": expected SHIP followed by X Y pairs");
      for (size_t i = 2; i + 1 < p.size(); i += 2) {
        t.x_m.push_back(to_number(cmd + " X", p[i]));
        t.y_m.push_back(to_number(cmd + " Y", p[i + 1]));
      }
      t.num_points = static_cast<int32_t>(t.x_m.size());
      if (cmd == "goal") {
        if (t.num_points != 1) throw UsageError("goal: usage: helmsman_ctl goal SHIP X_M Y_M");
        t.kind = task_t::KIND_MOVE_TO;
      } else if (cmd == "waypoints") {
        t.kind = task_t::KIND_WAYPOINTS;
        t.loop = args.flag("--loop");
      } else {
        if (t.num_points != 2) throw UsageError("shuttle: usage: helmsman_ctl shuttle SHIP X1 Y1 X2 Y2");
        t.kind = task_t::KIND_SHUTTLE;
      }
      t.dwell_s = args.number("--dwell-s", 0.0);
      if (t.dwell_s < 0) throw UsageError("--dwell-s: must be >= 0");
      lcm.publish("TASK_" + t.ship, &t);
      return 0;
    }
    throw UsageError(cmd + ": unknown command (see --help)");
  } catch (const UsageError& e) {
    std::cerr << "helmsman_ctl: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_ctl: " << e.what() << "\n";
    return 1;
  }
}
