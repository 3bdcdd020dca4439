// sim_process: wiring only (options, scenario, LCM, loop). The simulator is
// in simulator.h, its LCM adapter in sim_lcm.h, the options in sim_options.h.
#include "common/cli.h"
#include "autonomy_process/planner_params.h"
#include "common/scenario_loader.h"
#include "sim_process/sim_lcm.h"
#include "sim_process/sim_options.h"
#ifdef HELMSMAN_SIM_NAVMESH_GEN
#include "common/scenario_options.h"
#endif

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  using namespace helmsman;
  const SimCliParse cli =
      parse_sim_options(std::vector<std::string>(argv + 1, argv + argc), std::getenv("LCM_DEFAULT_URL"));
  if (cli.help) {
    std::cout << sim_help_text();
    return 0;
  }
  if (!cli.error.empty()) {
    std::cerr << "sim_process: " << cli.error << "\n";
    return 2;
  }
  const SimCliOptions& opt = cli.options;
  install_stop_handlers(opt.exit_with_parent);

  Scenario scenario;
  try {
#ifdef HELMSMAN_SIM_NAVMESH_GEN
    scenario = load_scenario(opt.scenario_path, with_planner_params(scenario_load_options()));  // `navmesh: auto` works
#else
    scenario = load_scenario(opt.scenario_path, with_planner_params({}));
#endif
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sim_process: " << opt.scenario_path << ": " << e.what() << "\n";
    return 2;
  }
  apply_overrides(opt, scenario);

  SimConfig config;
  config.run_id = opt.run_id;
  config.no_autonomy = opt.no_autonomy;
  config.wait_for_logger = opt.wait_for_logger;

  lcm::LCM lcm(opt.lcm_url);
  if (!lcm.good()) {
    std::cerr << "sim_process: --lcm-url: cannot open LCM at '" << opt.lcm_url << "'\n";
    return 2;
  }
  LcmSimBus bus(lcm);
  try {
    Simulator sim(scenario, config, bus);
    SimLcmInputs inputs(lcm, sim);
    std::cerr << describe_run(scenario, config, opt.lcm_url) << "\n";
    run_sim_loop(lcm, sim, [] { return stop_requested(); });
    std::cerr << "sim_process: run ended: " << sim.end_reason() << " (tick " << sim.tick() << ")\n";
    if (sim.exit_code() != 0) std::cerr << "sim_process: exit code " << sim.exit_code() << " (see --help)\n";
    return sim.exit_code();
  } catch (const SimConfigError& e) {
    std::cerr << "sim_process: " << opt.scenario_path << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // The bus refused a subscription (--lcm-url: its port is held), or
    // another failure before or during the run: said, never an abort.
    std::cerr << "sim_process: " << e.what() << "\n";
    return 2;
  }
}
