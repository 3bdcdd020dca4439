// helmsman_scenario: check a scenario file and answer questions about it
// (used by the launcher before it starts any process).
#include "autonomy_process/planner_params.h"
#include "common/cli.h"
#include "common/scenario_loader.h"
#include "common/scenario_options.h"

#include <fstream>
#include <iostream>
#include <sstream>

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
       helmsman_scenario params --check-doc MD   exit 1 unless MD's table (between the markers
                                           <!-- params:begin --> and <!-- params:end -->) is that
                                           table (ctest runs it on scenarios/FORMAT.md)
       helmsman_scenario params --update-doc MD  rewrite MD's table between the markers

exit codes: 0 ok, 2 bad file or bad arguments (one line naming file, line and field; check
            prints one such line per unreachable task point)
)HELP";
const char* kBegin = "<!-- params:begin -->\n";
const char* kEnd = "<!-- params:end -->";

// `text` with the table between the markers replaced; throws when a marker is missing.
std::string with_table(const std::string& text, const std::string& path) {
  const size_t b = text.find(kBegin);
  const size_t e = b == std::string::npos ? b : text.find(kEnd, b);
  if (e == std::string::npos)
    throw helmsman::UsageError(path + ": no lines '<!-- params:begin -->' ... '<!-- params:end -->'");
  const size_t from = b + std::string(kBegin).size();
  return text.substr(0, from) + helmsman::planner_params_markdown() + text.substr(e);
}

// `params --check-doc/--update-doc MD`: exit code.
int table_in_doc(const std::string& path, bool update) {
  std::ifstream in(path);
  if (!in) throw helmsman::UsageError(path + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string want = with_table(ss.str(), path);
  if (want == ss.str()) return 0;
  if (update) {
    std::ofstream(path) << want;
    std::cout << path << ": parameter table updated\n";
    return 0;
  }
  std::cerr << path << ": the parameter table differs from the registry; run\n  build/bin/helmsman_scenario "
            << "params --update-doc " << path << "\n";
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--control", "--check-doc", "--update-doc"}, {"--help"});
    const auto& p = args.positional();
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    if (p.size() == 1 && p[0] == "params") {
      if (args.has("--check-doc")) return table_in_doc(args.get("--check-doc", ""), false);
      if (args.has("--update-doc")) return table_in_doc(args.get("--update-doc", ""), true);
      std::cout << planner_params_markdown();
      return 0;
    }
    if (p.size() != 2) throw UsageError("expected COMMAND FILE (see --help)");
    LoadOptions options = with_planner_params(scenario_load_options());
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
