// helmsman_ctl: control a running simulation from the shell.
#include "common/cli.h"
#include "common/channels.h"
#include "tools/lib/control_messages.h"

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
    sim_control_t sc = make_sim_control(run_id, sim_control_t::ACTION_PAUSE);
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
      lcm.publish(channels::kSimControl, &sc);
      return 0;
    }

    if (cmd == "handover" || cmd == "manual") {
      control_handover_t h;
      if (cmd == "handover") {
        need(p, 3, "handover SHIP autonomous|manual|course_keeping");
        const auto mode = parse_control_mode(p[2]);
        if (!mode) throw UsageError("handover MODE: expected autonomous, manual or course_keeping, got '" + p[2] + "'");
        h = make_handover(run_id, p[1], *mode);
      } else {
        need(p, 4, "manual SHIP COURSE_DEG SPEED_MPS");
        h = make_manual_order(run_id, p[1], to_number("manual COURSE_DEG", p[2]), to_number("manual SPEED_MPS", p[3]));
      }
      lcm.publish(channels::kControlHandover, &h);
      return 0;
    }

    if (cmd == "goal" || cmd == "waypoints" || cmd == "shuttle") {
      if (p.size() < 2) throw UsageError(cmd + ": missing SHIP");
      if ((p.size() - 2) % 2 != 0 || p.size() < 4) throw UsageError(cmd + ": expected SHIP followed by X Y pairs");
      std::vector<double> xs, ys;
      for (size_t i = 2; i + 1 < p.size(); i += 2) {
        xs.push_back(to_number(cmd + " X", p[i]));
        ys.push_back(to_number(cmd + " Y", p[i + 1]));
      }
      task_t t = make_task(run_id, p[1], task_t::KIND_NONE, xs, ys);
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
      lcm.publish(task_channel(t.ship), &t);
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
