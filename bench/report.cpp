// helmsman_bench_report: the scale benchmark's figures (tools/lib/scale_report.h).
//   helmsman_bench_report log RUN.lcmlog     the measured span of one run, one line
//   helmsman_bench_report table CSV [--svg OUT] [--title T]
//                                            the Markdown table; OUT: the cost-vs-N plot
#include "common/cli.h"
#include "tools/lib/scale_report.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {
const char* kHelp = R"HELP(helmsman_bench_report: figures of the scale benchmark (tools/helmsman-bench-scale).

usage: helmsman_bench_report log RUN.lcmlog
         prints: first_tick=A last_tick=B ticks=T sim_s=S wall_s=W log_bytes=X planner_debug_bytes=Y
                 warnings=N collisions=N goals_reached=N
         (wall_s: between the logger's receive stamps of the first and the last tick)
       helmsman_bench_report table CSV [--svg OUT] [--title TEXT]
         prints the Markdown table of the CSV's runs; --svg writes the plot of
         ticks/s and CPU per tick against the number of ships
exit codes: 0 ok, 2 bad arguments, 1 unreadable or bad input
)HELP";
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--svg", "--title"}, {"--help"});
    const auto& p = args.positional();
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    if (p.size() != 2 || (p[0] != "log" && p[0] != "table")) throw UsageError("expected 'log FILE' or 'table CSV' (see --help)");
    if (p[0] == "log") {
      const LogRunStats s = log_run_stats(p[1]);
      std::printf("first_tick=%ld last_tick=%ld ticks=%ld sim_s=%.3f wall_s=%.6f log_bytes=%.0f planner_debug_bytes=%.0f "
                  "warnings=%ld collisions=%ld goals_reached=%ld\n",
                  s.first_tick, s.last_tick, s.last_tick - s.first_tick, s.sim_s, s.wall_s, s.bytes,
                  s.planner_debug_bytes, s.warnings, s.collisions, s.goals_reached);
      return 0;
    }
    std::ifstream f(p[1]);
    if (!f) {
      std::cerr << "helmsman_bench_report: " << p[1] << ": cannot read\n";
      return 1;
    }
    std::stringstream ss;
    ss << f.rdbuf();
    const std::vector<ScaleRow> rows = parse_scale_csv(ss.str());
    std::cout << scale_table(rows);
    if (args.has("--svg")) {
      std::ofstream o(args.get("--svg", ""));
      o << scale_svg(rows, args.get("--title", "Scale: cost against the number of ships (lock-step)"));
      if (!o.flush()) {
        std::cerr << "helmsman_bench_report: " << args.get("--svg", "") << ": cannot write\n";
        return 1;
      }
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_bench_report: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_bench_report: " << e.what() << "\n";
    return 1;
  }
}
