// helmsman_scale_scenarios: writes the scale family of scenarios
// (scenarios/scale/sea_NN.yaml and coast_NN.yaml) for the scale benchmark.
// The layout is in tools/lib/scale_scenarios.h; the files are committed, so
// run this only after changing the generator.
#include "common/cli.h"
#include "tools/lib/scale_scenarios.h"

#include <fstream>
#include <iostream>
#include <sstream>

namespace {
const char* kHelp = R"HELP(helmsman_scale_scenarios: write the scale benchmark's scenarios.

usage: helmsman_scale_scenarios [--out DIR] [--ships 1,10,25,50] [--seed S]

  --out DIR     where to write (default scenarios/scale)
  --ships LIST  ship counts, comma separated (default 1,10,25,50)
  --seed S      base seed (default 2026); each file's seed is S + 1000 * setting + N

writes DIR/sea_NN.yaml and DIR/coast_NN.yaml for each N; prints each path.
exit codes: 0 ok, 2 bad arguments, 1 cannot write or place the ships
)HELP";
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--out", "--ships", "--seed"}, {"--help"});
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    if (!args.positional().empty()) throw UsageError(args.positional()[0] + ": unexpected argument");
    const std::string out = args.get("--out", "scenarios/scale");
    const long seed = args.integer("--seed", kScaleSeedBase);
    if (seed < 0 || seed > 2000000000L) throw UsageError("--seed: expected 0..2000000000");
    std::vector<int> counts;
    std::stringstream list(args.get("--ships", "1,10,25,50"));
    for (std::string item; std::getline(list, item, ',');) {
      size_t used = 0;
      int n = 0;
      try {
        n = std::stoi(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != item.size() || n < 1) throw UsageError("--ships: expected positive integers, got '" + item + "'");
      counts.push_back(n);
    }
    for (ScaleSetting s : {ScaleSetting::sea, ScaleSetting::coast}) {
      for (int n : counts) {
        const uint32_t file_seed = scale_scenario_seed(s, n, static_cast<uint32_t>(seed));
        const std::string text = scale_scenario_yaml(s, n, file_seed);
        const std::string path = out + "/" + scale_scenario_file_name(s, n);
        std::ofstream f(path);
        f << text;
        if (!f.flush()) {
          std::cerr << "helmsman_scale_scenarios: " << path << ": cannot write\n";
          return 1;
        }
        std::cout << path << "\n";
      }
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_scale_scenarios: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_scale_scenarios: " << e.what() << "\n";
    return 1;
  }
}
