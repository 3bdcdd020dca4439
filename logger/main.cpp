// helmsman_logger: writes every message of the bus into one LCM log file.
#include "common/cli.h"
#include "logger/bus_logger.h"

#include "helmsman/heartbeat_t.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace {
const char* kHelp = R"HELP(helmsman_logger: capture the LCM bus into a standard LCM log file.

usage: helmsman_logger --output FILE [--lcm-url URL] [--channels REGEX] [--run-id ID]
                       [--stop-on-run-end] [--exit-with-parent] [--quiet] [--sim-lost-s S]

  --output FILE       log file to write (lcm-logplayer / lcm-spy / helmsman_export_csv read it)
  --lcm-url URL       LCM URL (default $LCM_DEFAULT_URL), e.g. udpm://239.255.76.67:24001?ttl=0
  --channels REGEX    channels to record (default .*: everything)
  --stop-on-run-end   exit after the simulator's RUN_END event (plus 0.5 s for late messages)
  --exit-with-parent  exit when the starting process dies (the launcher uses it)
  --ready-file PATH   create PATH once subscribed (the launcher waits for it)
  --ack-run-id ID     flow control for lock-step runs: after each WORLD_STATE of run ID
                      publish a HEARTBEAT (process "logger", tick) and one every second;
                      sim_process --wait-for-logger then never outruns the log; implies --run-id ID
  --run-id ID         record only run ID's messages (other runs on the same URL are left out)
                      and stop only on its RUN_END
  --status-file PATH  every --status-period-s (wall, default 2) replace PATH with one line:
                      sim time, tick, speed against real time, warnings, errors, collisions
                      (the launcher prints it as its progress line)
  --status-period-s S wall seconds between status lines (default 2, > 0)
  --sim-lost-s S      once a sim_process HEARTBEAT (of the --ack-run-id run, if given) was
                      seen, close the log and exit 1 when none came for S wall seconds:
                      the simulator is gone (default 40, above autonomy_process's 30 so
                      that their ERROR events are logged; 0: never)

reads: every channel; writes: HEARTBEAT (only with --ack-run-id).
Stops cleanly on SIGINT / SIGTERM; every event is flushed as it is written.
Exit status: 0 after a stop (signal, run end), 1 on an error or a lost simulator, 2 on bad options.
example: helmsman_logger --output runs/x/run.lcmlog --lcm-url 'udpm://239.255.76.67:24001?ttl=0'
)HELP";
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--output", "--lcm-url", "--channels", "--ready-file", "--ack-run-id", "--run-id",
                              "--status-file", "--status-period-s", "--sim-lost-s"},
                 {"--help", "--stop-on-run-end", "--exit-with-parent", "--quiet"});
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    const std::string output = args.require("--output");
    // [s] wall: longer than autonomy_process's 30 s, so that their ERROR
    // events about the lost simulator are still logged.
    double sim_lost_s = 40.0;
    if (args.has("--sim-lost-s")) {
      const std::string v = args.get("--sim-lost-s", "");
      char* end = nullptr;
      sim_lost_s = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(sim_lost_s) || sim_lost_s < 0.0)
        throw UsageError("--sim-lost-s: expected a number of seconds >= 0, got '" + v + "'");
    }
    install_stop_handlers(args.flag("--exit-with-parent"));
    lcm::LCM lcm(lcm_url_from(args));
    if (!lcm.good()) {
      std::cerr << "helmsman_logger: --lcm-url: cannot open LCM at '" << lcm_url_from(args) << "'\n";
      return 1;
    }
    BusLogger logger(lcm, output, args.get("--channels", ".*"));
    if (args.has("--ready-file")) {
      std::ofstream ready(args.get("--ready-file", ""));
      if (!ready) throw std::runtime_error("--ready-file: cannot create " + args.get("--ready-file", ""));
    }
    if (args.has("--run-id")) logger.set_run_id(args.get("--run-id", ""));
    if (args.has("--ack-run-id")) {
      logger.enable_acks(args.get("--ack-run-id", ""));
      logger.publish_heartbeat(heartbeat_t::STATE_READY);
    }
    double grace_s = -1.0;
    auto next_heartbeat = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    const std::string status_file = args.get("--status-file", "");
    const double status_period_s = args.number_in("--status-period-s", 2.0, 0.01, 3600.0);
    RunStatusFile status(status_file, status_period_s);
    int64_t sim_heartbeats_seen = 0;
    auto sim_heard = std::chrono::steady_clock::now();
    auto last_loop = sim_heard;
    int rc = 0;
    while (!stop_requested()) {
      lcm.handleTimeout(100);
      const auto now = std::chrono::steady_clock::now();
      status.update(logger.status(), now);
      // The logger itself stalled (stopped, suspended): that time is not the
      // simulator's silence; its heartbeats are still queued.
      if (now - last_loop > std::chrono::seconds(1)) sim_heard += now - last_loop;
      last_loop = now;
      if (logger.sim_heartbeats() != sim_heartbeats_seen) {
        sim_heartbeats_seen = logger.sim_heartbeats();
        sim_heard = now;
      } else if (sim_heartbeats_seen > 0 && sim_lost_s > 0.0 && !logger.run_ended() &&
                 std::chrono::duration<double>(now - sim_heard).count() >= sim_lost_s) {
        std::fprintf(stderr,
                     "helmsman_logger: no heartbeat from sim_process for %.0f s (--sim-lost-s %g): the simulator is "
                     "gone and no RUN_END came; closing %s and exiting 1\n",
                     std::chrono::duration<double>(now - sim_heard).count(), sim_lost_s, output.c_str());
        rc = 1;
        break;
      }
      if (std::chrono::steady_clock::now() >= next_heartbeat) {  // wall time: liveness only
        logger.publish_heartbeat(heartbeat_t::STATE_RUNNING);
        next_heartbeat = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      }
      if (args.flag("--stop-on-run-end") && logger.run_ended()) {
        if (grace_s < 0.0) grace_s = 0.0;
        grace_s += 0.1;
        if (grace_s >= 0.5) break;
      }
    }
    // Drain what is already queued, then close.
    while (lcm.handleTimeout(0) > 0) {
    }
    logger.close();
    if (!args.flag("--quiet"))
      std::fprintf(stderr, "helmsman_logger: %lld events written to %s\n",
                   static_cast<long long>(logger.events_written()), output.c_str());
    if (logger.other_run_messages() > 0)
      std::fprintf(stderr, "helmsman_logger: %lld messages of other runs on the same URL not recorded\n",
                   static_cast<long long>(logger.other_run_messages()));
    return rc;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_logger: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_logger: " << e.what() << "\n";
    return 1;
  }
}
