// helmsman_bench_pingpong: the physical limit of the LCM bus for lock-step
// ticks: round trips per second of a bare ping-pong between this process and
// one (or --pongs P) child processes of its own, with a world state of
// --ships N ships one way and a command the other (tools/lib/pingpong.h).
// The scale benchmark (tools/helmsman-bench-scale) runs it beside each
// scenario. Never run by the tests except for a few round trips.
#include "common/cli.h"
#include "tools/lib/pingpong.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

extern char** environ;

namespace {
const char* kHelp = R"HELP(helmsman_bench_pingpong: LCM round trips per second, world state out, command back.

usage: helmsman_bench_pingpong [--ships N] [--pongs P] [--round-trips K] [--warmup W] [--lcm-url URL]

  --ships N        ship states in each world state (default 1): its encoded size
  --pongs P        answering processes, each a child of this one (default 1)
  --round-trips K  measured round trips (default 2000)
  --warmup W       round trips before the clock starts (default 50)
  --lcm-url URL    LCM URL (default: a loopback-only udpm URL with a port from the pid)

prints one line: ships=N pongs=P round_trips=K seconds=S round_trips_per_s=R
                 world_state_bytes=B command_bytes=C resends=X
exit codes: 0 done, 2 bad arguments, 1 LCM failure or no answer
example: helmsman_bench_pingpong --ships 50 --round-trips 5000
)HELP";
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--ships", "--pongs", "--round-trips", "--warmup", "--lcm-url", "--pong", "--run-id"},
                 {"--help"});
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    if (!args.positional().empty()) throw UsageError(args.positional()[0] + ": unexpected argument");
    std::string url = args.get("--lcm-url", "");
    if (url.empty())
      url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() * 7919 + std::time(nullptr)) % 40000) +
            "?ttl=0&recv_buf_size=8388608";
    if (args.has("--pong")) {  // a child: answer until the stop tick
      install_stop_handlers(true);
      lcm::LCM lcm(url);
      if (!lcm.good()) return 1;
      return run_pong(lcm, args.require("--pong"), args.require("--run-id"), [] { return stop_requested(); });
    }
    PingPongOptions opt;
    opt.ships = static_cast<int>(args.integer("--ships", 1));
    opt.pongs = static_cast<int>(args.integer("--pongs", 1));
    opt.round_trips = args.integer("--round-trips", 2000);
    opt.warmup = args.integer("--warmup", 50);
    if (opt.ships < 1 || opt.ships > 100000) throw UsageError("--ships: expected 1..100000");
    if (opt.pongs < 1 || opt.pongs > 1000) throw UsageError("--pongs: expected 1..1000");
    if (opt.round_trips < 1) throw UsageError("--round-trips: expected >= 1");
    if (opt.warmup < 0) throw UsageError("--warmup: expected >= 0");
    opt.run_id = "pingpong-" + std::to_string(getpid());
    install_stop_handlers(false);
    lcm::LCM lcm(url);
    if (!lcm.good()) {
      std::cerr << "helmsman_bench_pingpong: --lcm-url: cannot open LCM at '" << url << "'\n";
      return 1;
    }
    std::vector<pid_t> children;
    for (int i = 0; i < opt.pongs; ++i) {
      char name[24];
      std::snprintf(name, sizeof name, "s%02d", i + 1);
      std::vector<std::string> a = {"/proc/self/exe", "--pong", name, "--run-id", opt.run_id, "--lcm-url", url};
      std::vector<char*> av;
      for (std::string& s : a) av.push_back(s.data());
      av.push_back(nullptr);
      pid_t pid = -1;
      if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, av.data(), environ) != 0) {
        std::cerr << "helmsman_bench_pingpong: cannot start a ponger\n";
        return 1;
      }
      children.push_back(pid);
    }
    int rc = 0;
    try {
      const PingPongResult r = run_ping(lcm, opt);
      std::printf("ships=%d pongs=%d round_trips=%ld seconds=%.4f round_trips_per_s=%.1f world_state_bytes=%zu "
                  "command_bytes=%zu resends=%ld\n",
                  opt.ships, opt.pongs, r.round_trips, r.seconds, r.round_trips_per_s(), r.world_state_bytes,
                  r.command_bytes, r.resends);
    } catch (const std::exception& e) {
      std::cerr << "helmsman_bench_pingpong: " << e.what() << "\n";
      for (pid_t p : children) kill(p, SIGTERM);
      rc = 1;
    }
    // The stop tick is a datagram too: a ponger that missed it is stopped
    // after 2 s (and counts as a failure only when it did not exit cleanly).
    for (pid_t p : children) {
      int st = 0;
      pid_t got = 0;
      for (int i = 0; i < 200 && (got = waitpid(p, &st, WNOHANG)) == 0; ++i) usleep(10000);
      if (got == 0) {
        kill(p, SIGTERM);
        waitpid(p, &st, 0);
      }
      if (rc == 0 && !(WIFEXITED(st) && WEXITSTATUS(st) == 0)) rc = 1;
    }
    return rc;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_bench_pingpong: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_bench_pingpong: " << e.what() << "\n";
    return 1;
  }
}
