// helmsman_ctl: control a running simulation from the shell.
#include "common/cli.h"
#include "common/channels.h"
#include "tools/lib/control_messages.h"
#include "tools/lib/ctl_client.h"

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

usage: helmsman_ctl (--run RUN_DIR | --lcm-url URL --run-id ID) [--timeout-s S] COMMAND [ARGS]

  --run RUN_DIR     a run folder made by tools/helmsman-run (reads RUN_DIR/run.env)
  --lcm-url URL     LCM URL of the run;  --run-id ID  its run id
  --timeout-s S     [s] wall, >= 0: how long to wait for the simulator's answer (default 2;
                    0: send and do not wait)

commands (each is answered by sim_process; the answer is printed in one line):
  pause                         stop the clock
  resume                        start it again
  step [N]                      advance N ticks (default 1), then pause
  speed FACTOR                  real-time mode: sim seconds per wall second (> 0)
  stop                          end the run
  remove SHIP                   delete a ship from the simulation
  handover SHIP MODE            MODE: autonomous | manual | course_keeping
  manual SHIP COURSE_DEG SPEED_MPS
                                manual control: steer SHIP to this course (degrees, nautical:
                                0 = north, 090 = east, clockwise) and speed
  goal SHIP X_M Y_M             replace SHIP's task by "move to (X_M, Y_M)"
  waypoints SHIP X1 Y1 X2 Y2 ... [--loop]
  shuttle SHIP X1 Y1 X2 Y2 [--dwell-s S]
  status                        print the tick, sim time, clock, and every ship's control
                                mode, task and command lag (from SIM_STATUS)

exit status:
  0  accepted (status: printed)
  1  rejected by the simulator; the line says why
  2  bad command line; nothing was sent
  3  no answer (no status) within --timeout-s: no simulator of this run id on this URL
  4  LCM could not be opened

writes: SIM_CONTROL, CONTROL_HANDOVER, TASK_<ship>     reads: EVENTS, SIM_STATUS
examples:
  helmsman_ctl --run runs/default-20261213-120000 manual alpha 090 6
    accepted: handover alpha: control: manual (course 090, speed 6 m/s)
  helmsman_ctl --run runs/default-20261213-120000 handover zulu autonomous
    rejected: handover zulu: unknown ship 'zulu'                     (exit 1)
)HELP";

using helmsman::UsageError;

double to_number(const std::string& what, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError(what + ": expected a number, got '" + s + "'");
  return v;
}

// Sends msg, waits for the simulator's answer, prints it; the exit code.
template <class Msg>
int send(lcm::LCM& lcm, const std::string& channel, Msg msg, double timeout_s) {
  using namespace helmsman;
  stamp_request(msg, kCtlSender);
  if (timeout_s <= 0) {
    lcm.publish(channel, &msg);
    return kCtlAccepted;
  }
  const std::optional<ControlAck> a = send_and_wait(lcm, channel, msg, timeout_s);
  if (!a) {
    std::cerr << "helmsman_ctl: no answer from sim_process of run '" << msg.run_id << "' within " << timeout_s
              << " s (is it running, on this LCM URL, with this run id?)\n";
    return kCtlNoAnswer;
  }
  std::cout << describe_control_ack(*a) << std::endl;
  return a->accepted ? kCtlAccepted : kCtlRejected;
}

void need(const std::vector<std::string>& p, size_t n, const std::string& usage) {
  if (p.size() != n) throw UsageError(p[0] + ": usage: helmsman_ctl " + usage);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--run", "--lcm-url", "--run-id", "--dwell-s", "--timeout-s"}, {"--help", "--loop"});
    if (args.flag("--help") || args.positional().empty()) {
      std::cout << kHelp;
      return args.flag("--help") ? 0 : kCtlUsage;
    }
    const double timeout_s = args.number_in("--timeout-s", 2.0, 0.0, 3600.0);
    std::string url = lcm_url_from(args), run_id = args.get("--run-id", "");
    if (args.has("--run")) read_run_env(args.get("--run", ""), url, run_id);
    if (run_id.empty()) throw UsageError("--run-id: required (or give --run RUN_DIR)");
    lcm::LCM lcm(url);
    if (!lcm.good()) {
      std::cerr << "helmsman_ctl: --lcm-url: cannot open LCM at '" << url << "'\n";
      return kCtlNoBus;
    }

    const auto& p = args.positional();
    const std::string& cmd = p[0];
    if (cmd == "status") {
      need(p, 1, "status");
      const std::optional<sim_status_t> st = await_status(lcm, run_id, std::max(timeout_s, 0.001));
      if (!st) {
        std::cerr << "helmsman_ctl: no SIM_STATUS from sim_process of run '" << run_id << "' within " << timeout_s
                  << " s (is it running, on this LCM URL, with this run id?)\n";
        return kCtlNoAnswer;
      }
      std::cout << format_status(*st);
      return kCtlAccepted;
    }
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
        if (std::fabs(n) > 1e9 || n != std::floor(n)) throw UsageError("step N: expected an integer, got '" + p[1] + "'");
        sc.steps = static_cast<int>(n);
      }
    } else if (cmd == "speed") {
      need(p, 2, "speed FACTOR");
      sc.action = sim_control_t::ACTION_SET_SPEED_FACTOR;
      sc.speed_factor = to_number("speed FACTOR", p[1]);  // the simulator judges the value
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
    if (send_sc) return send(lcm, channels::kSimControl, sc, timeout_s);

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
      return send(lcm, channels::kControlHandover, h, timeout_s);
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
      return send(lcm, task_channel(t.ship), t, timeout_s);
    }
    throw UsageError(cmd + ": unknown command (see --help)");
  } catch (const UsageError& e) {
    std::cerr << "helmsman_ctl: " << e.what() << "\n";
    return kCtlUsage;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_ctl: " << e.what() << "\n";
    return kCtlNoBus;
  }
}
