// helmsman_plot: SVG chart of a recorded run (tracks, hulls every 5 s, routes,
// collisions, optional local plans). Thin wiring around tools/lib/svg_plot.
#include "common/cli.h"
#include "tools/lib/run_log.h"
#include "tools/lib/svg_plot.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

const char* const kUsage =
    "usage: helmsman_plot LOG -o plot.svg [--run-id ID] [--at T1,T2,...] [--history S] [--title TEXT]\n"
    "\n"
    "Draws the run recorded in the LCM log LOG: area, land, navmesh, TSAs, each\n"
    "ship's track with its hull every 5 s of sim time, start and goal markers, the\n"
    "latest route (dashed), collisions, legend, scale bar and north arrow.\n"
    "\n"
    "  -o, --output FILE  the SVG to write (required)\n"
    "  --run-id ID        the run to draw (default: run_id of the first SCENARIO)\n"
    "  --at T,...         also draw each ship's chosen local plan at the ticks nearest\n"
    "                     these sim times [s] (needs PLANNER_DEBUG_<ship> in the log;\n"
    "                     given more than once: all of them)\n"
    "  --history S        hull outlines every S seconds of sim time (default 5)\n"
    "  --title TEXT       title (default: the scenario name)\n"
    "  -h, --help         this text\n"
    "\n"
    "Channels read: SCENARIO, WORLD_STATE, EVENTS, ROUTE_<ship>, TASK_<ship>,\n"
    "PLANNER_DEBUG_<ship> (with --at).\n"
    "Example: helmsman_plot runs/head_on.lcmlog -o head_on.svg --at 30,60\n";

int usage_error(const std::string& msg) { return helmsman::usage_error("helmsman_plot", kUsage, msg); }

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size();
}

}  // namespace

int main(int argc, char** argv) {
  std::string log_path, out_path;
  helmsman::RunLogOptions options;
  helmsman::PlotOptions plot;
  try {
    helmsman::CliSpec spec;
    spec.valued = {"--output", "--run-id", "--title", "--history", "--at"};
    spec.flags = {"--help"};
    spec.aliases = {{"-o", "--output"}, {"-h", "--help"}};
    spec.dash_words_are_options = true;
    const helmsman::CliArgs args(argc, argv, spec);
    if (args.flag("--help")) {
      std::cout << kUsage;
      return 0;
    }
    out_path = args.get("--output", "");
    options.run_id = args.get("--run-id", "");
    plot.title = args.get("--title", plot.title);
    if (args.has("--history") &&
        (!parse_double(args.get("--history", ""), plot.history_interval_s) || !(plot.history_interval_s > 0.0)))
      return usage_error("--history needs a time > 0 [s]");
    for (const std::string& times : args.all("--at")) {  // --at 30 --at 60 = --at 30,60
      std::stringstream ss(times);
      std::string item;
      while (std::getline(ss, item, ',')) {
        double t = 0.0;
        if (!parse_double(item, t)) return usage_error("--at: not a time: '" + item + "'");
        plot.plan_times_s.push_back(t);
      }
    }
    if (args.positional().size() > 1) return usage_error("more than one LOG given");
    if (!args.positional().empty()) log_path = args.positional().front();
  } catch (const helmsman::UsageError& e) {
    return usage_error(e.what());
  }
  if (log_path.empty()) return usage_error("no LOG given");
  if (out_path.empty()) return usage_error("no output given (-o plot.svg)");
  options.load_plans = !plot.plan_times_s.empty();

  try {
    const helmsman::RunLog log = helmsman::read_run_log(log_path, options);
    for (const std::string& w : helmsman::read_warnings(log)) std::cerr << "helmsman_plot: warning: " << w << "\n";
    if (!plot.plan_times_s.empty() && log.plans.empty())
      std::cerr << "helmsman_plot: warning: " << log_path
                << ": no PLANNER_DEBUG_<ship> messages, --at draws hulls only\n";
    const std::string svg = helmsman::render_svg(log, plot);
    std::ofstream out(out_path, std::ios::binary);
    if (!out) {
      std::cerr << "helmsman_plot: error: cannot write " << out_path << ": " << std::strerror(errno) << "\n";
      return 1;
    }
    out << svg;
    out.close();
    if (!out) {
      std::cerr << "helmsman_plot: error: writing " << out_path << " failed\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_plot: error: " << e.what() << "\n";
    return 1;
  }
}
