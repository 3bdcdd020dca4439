// helmsman_scenario: check a scenario file and answer questions about it
// (used by the launcher before it starts any process).
#include "common/cli.h"
#include "common/planner_params.h"
#include "common/scenario_loader.h"
#include "common/scenario_options.h"

#include <iostream>

namespace {
const char* kHelp = R"HELP(helmsman_scenario: check a scenario file and list its parts.

usage: helmsman_scenario check FILE        load and validate (ranges, names, polygons, navmesh, and a
                                           route to every task point of each autonomous ship unless
                                           the task says `unreachable: expected`); print a short
                                           description
       helmsman_scenario name FILE         print the scenario name
       helmsman_scenario ships FILE [--control autonomous|manual|course_keeping]
                                           print ship names, one per line
       helmsman_scenario duration FILE     print run.duration_s
       helmsman_scenario params            list the planner tunables (vessel_classes.*.autonomy)
                                           as a Markdown table: key, default, range, unit, meaning

exit codes: 0 ok, 2 bad file or bad arguments (one line naming file, line and field; check
            prints one such line per unreachable task point)
)HELP";
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--control"}, {"--help"});
    const auto& p = args.positional();
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    if (p.size() == 1 && p[0] == "params") {
      std::cout << "| key | default | range | unit | meaning |\n|---|---|---|---|---|\n";
      for (const PlannerParamSpec& s : planner_param_specs())
        std::cout << "| `" << s.key << "` | " << s.default_value << " | [" << s.min_value << ", " << s.max_value
                  << "] | " << s.unit << " | " << s.doc << " |\n";
      return 0;
    }
    if (p.size() != 2) throw UsageError("expected COMMAND FILE (see --help)");
    LoadOptions options = scenario_load_options();
    options.check_routes = p[0] == "check";  // the other commands only read the file
    const Scenario sc = load_scenario(p[1], options);
    if (p[0] == "check") {
      size_t autonomous = 0;
      for (const Ship& s : sc.ships) autonomous += s.control == ControlMode::autonomous;
      std::cout << p[1] << ": scenario '" << sc.name << "' ok: " << sc.ships.size() << " ships (" << autonomous
                << " autonomous), " << sc.land.size() << " land polygons, " << sc.navmesh.size()
                << " navmesh polygons" << (sc.navmesh_auto ? " (generated)" : "") << ", " << sc.tsas.size()
                << " TSAs, " << sc.run.duration_s << " s\n";
    } else if (p[0] == "name") {
      std::cout << sc.name << "\n";
    } else if (p[0] == "duration") {
      std::cout << sc.run.duration_s << "\n";
    } else if (p[0] == "ships") {
      std::optional<ControlMode> only;
      if (args.has("--control")) {
        only = control_mode_from_string(args.get("--control", ""));
        if (!only) throw UsageError("--control: expected autonomous, manual or course_keeping");
      }
      for (const Ship& s : sc.ships)
        if (!only || s.control == *only) std::cout << s.name << "\n";
    } else {
      throw UsageError(p[0] + ": unknown command (see --help)");
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_scenario: " << e.what() << "\n";
    return 2;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_scenario: " << e.what() << "\n";
    return 1;
  }
}
