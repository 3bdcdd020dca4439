// helmsman_export_csv: ship tracks or events of a recorded run as CSV, and/or
// a short run summary. Thin wiring around tools/lib (run_log, csv_export, run_summary).
#include "common/cli.h"
#include "tools/lib/csv_export.h"
#include "tools/lib/run_log.h"
#include "tools/lib/run_summary.h"

#include <cerrno>
#include <fstream>
#include <iostream>
#include <string>

namespace {

const char* const kUsage =
    "usage: helmsman_export_csv LOG [-o out.csv] [--events] [--run-id ID] [--summary]\n"
    "\n"
    "Reads the LCM log LOG (written by helmsman_logger) and writes one CSV row per\n"
    "ship per tick (trajectories.csv):\n"
    "  t_s,ship,x_m,y_m,heading_rad,speed_mps,type,length_m,beam_m,collided,\n"
    "  control_mode,commanded_course_rad,commanded_speed_mps\n"
    "or, with --events, one row per event (events.csv):\n"
    "  t_s,kind,ship,other,rule,source,text,x_m,y_m\n"
    "Times in s of sim time, angles in rad (0 = east, counter-clockwise), see\n"
    "README.md, \"Data for researchers\", for every column. Numbers are shortest\n"
    "round-trip, so identical runs give identical files.\n"
    "\n"
    "  -o, --output FILE  write the CSV to FILE (default: standard output)\n"
    "  --events           write the events table instead of the ship tracks\n"
    "  --run-id ID        the run to export (default: run_id of the first SCENARIO)\n"
    "  --summary          print a short run summary to standard output; the CSV is then\n"
    "                     only written when -o is given\n"
    "  -h, --help         this text\n"
    "\n"
    "Channels read: SCENARIO, WORLD_STATE, EVENTS, ROUTE_<ship>, TASK_<ship>,\n"
    "COMMAND_<ship>, CONTROL_HANDOVER.\n"
    "Example: helmsman_export_csv runs/head_on.lcmlog -o head_on.csv --summary\n";

int usage_error(const std::string& msg) { return helmsman::usage_error("helmsman_export_csv", kUsage, msg); }

}  // namespace

int main(int argc, char** argv) {
  std::string log_path, out_path;
  helmsman::RunLogOptions options;
  options.load_plans = false;
  bool summary = false, events = false;
  try {
    helmsman::CliSpec spec;
    spec.valued = {"--output", "--run-id"};
    spec.flags = {"--help", "--summary", "--events"};
    spec.aliases = {{"-o", "--output"}, {"-h", "--help"}};
    spec.dash_words_are_options = true;
    const helmsman::CliArgs args(argc, argv, spec);
    if (args.flag("--help")) {
      std::cout << kUsage;
      return 0;
    }
    out_path = args.get("--output", "");
    options.run_id = args.get("--run-id", "");
    summary = args.flag("--summary");
    events = args.flag("--events");
    if (args.positional().size() > 1) return usage_error("more than one LOG given");
    if (!args.positional().empty()) log_path = args.positional().front();
  } catch (const helmsman::UsageError& e) {
    return usage_error(e.what());
  }
  if (log_path.empty()) return usage_error("no LOG given");

  try {
    const helmsman::RunLog log = helmsman::read_run_log(log_path, options);
    const auto write = events ? helmsman::write_events_csv : helmsman::write_csv;
    for (const std::string& w : helmsman::read_warnings(log)) std::cerr << "helmsman_export_csv: warning: " << w << "\n";
    if (!out_path.empty()) {
      std::ofstream out(out_path, std::ios::binary);
      if (!out) {
        std::cerr << "helmsman_export_csv: error: cannot write " << out_path << ": " << std::strerror(errno)
                  << "\n";
        return 1;
      }
      write(log, out);
      out.close();
      if (!out) {
        std::cerr << "helmsman_export_csv: error: writing " << out_path << " failed\n";
        return 1;
      }
    } else if (!summary) {
      write(log, std::cout);
    }
    if (summary) std::cout << helmsman::format_summary(log);
    std::cout.flush();
    return std::cout ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_export_csv: error: " << e.what() << "\n";
    return 1;
  }
}
