// autonomy_process: the helmsman of one ship. Wiring only (options, LCM,
// loop); the logic is in autonomy_app.h / autonomy_core.h.
#include "autonomy_process/autonomy_app.h"
#include "common/cli.h"
#include "common/scenario.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace {
const char* kHelp = R"HELP(autonomy_process: the COLREG-obeying helmsman of one ship.

usage: autonomy_process --ship NAME --run-id ID [--lcm-url URL] [--no-debug | --full-debug]
                        [--debug-period-s S] [--debug-window-s S] [--debug-tree] [--exit-with-parent]
                        [--sim-lost-s S]

  --ship NAME         the ship to steer (as named in the scenario: letters, digits, '_'
                      and '-', at most 49 characters, since it names LCM channels)
  --run-id ID         the run to take part in; messages of other runs are ignored
  --lcm-url URL       LCM URL (default $LCM_DEFAULT_URL)
  --no-debug          do not publish PLANNER_DEBUG_<ship>
  --debug-period-s S  PLANNER_DEBUG_<ship> once per S s of sim time (default 1, >= 0; 0 = every tick)
  --debug-window-s S  and every tick within S s of a closest approach with a ship own has a
                      situation with, and for S s after each situation change (default 30)
  --debug-tree        with every plan node the combiner explored (default: the chosen plan)
  --full-debug        every tick, with the tree (= --debug-period-s 0 --debug-tree)
  --exit-with-parent  exit when the starting process dies (the launcher uses it)
  --sim-lost-s S      exit 1 (ERROR event) when sim_process's heartbeat, once seen, has been
                      missing S wall seconds (default 30; 0: wait forever)

reads:  SCENARIO (scenario_t), WORLD_STATE (world_state_t), TASK_<ship> (task_t),
        EVENTS (event_t: RUN_END ends the process), SIM_CONTROL (sim_control_t: stop, remove)
writes: COMMAND_<ship> (command_t, one per world state), ROUTE_<ship> (route_t, on change),
        PLANNER_DEBUG_<ship> (planner_debug_t, by the debug schedule above), EVENTS (situations, goals,
        route failures, errors), HEARTBEAT (heartbeat_t, every second)
Each cycle plans on the newest WORLD_STATE received; older ones still queued are dropped.
Exit status: 0 at the end of the run, 1 on an error (planning failed, simulator lost), 2 on bad options.
The world is learnt from the bus only, so the process may run on another host.
All tunables come from the scenario's vessel class (`autonomy:`; see scenarios/FORMAT.md).
example: autonomy_process --ship alpha --run-id default-20261213-120000 \
           --lcm-url 'udpm://239.255.76.67:24001?ttl=0'
)HELP";
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--ship", "--run-id", "--lcm-url", "--debug-period-s", "--debug-window-s", "--sim-lost-s"},
                 {"--help", "--no-debug", "--full-debug", "--debug-tree", "--exit-with-parent"});
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    AutonomyAppOptions opt;
    opt.ship = args.require("--ship");
    if (const auto problem = ship_name_problem(opt.ship)) throw UsageError("--ship: " + *problem);
    opt.run_id = args.require("--run-id");
    opt.publish_debug = !args.flag("--no-debug");
    opt.debug.period_s = args.number_in("--debug-period-s", opt.debug.period_s, 0.0, 86400.0);
    opt.debug.window_s = args.number_in("--debug-window-s", opt.debug.window_s, 0.0, 86400.0);
    if (args.flag("--full-debug")) {
      if (args.has("--debug-period-s")) throw UsageError("--full-debug and --debug-period-s: give one of them");
      opt.debug.period_s = 0.0;
      opt.debug.plan_tree = true;
    }
    if (args.flag("--debug-tree")) opt.debug.plan_tree = true;
    if (args.has("--sim-lost-s")) {
      const std::string v = args.get("--sim-lost-s", "");
      char* end = nullptr;
      const double s = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(s) || s < 0.0)
        throw UsageError("--sim-lost-s: expected a number of seconds >= 0, got '" + v + "'");
      opt.sim_lost_s = s;
    }
    if (!args.positional().empty()) throw UsageError(args.positional()[0] + ": unexpected argument");
    install_stop_handlers(args.flag("--exit-with-parent"));
    lcm::LCM lcm(lcm_url_from(args));
    if (!lcm.good()) {
      std::cerr << "autonomy_process: --lcm-url: cannot open LCM at '" << lcm_url_from(args) << "'\n";
      return 2;
    }
    AutonomyApp app(lcm, opt);
    return app.run([] { return stop_requested(); });
  } catch (const UsageError& e) {
    std::cerr << "autonomy_process: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "autonomy_process: " << e.what() << "\n";
    return 1;
  }
}
