// helmsman_bench_guard: what the input guard costs per message on the
// per-tick path. For world states of 2, 10 and 50 ships and for a command:
// thread CPU time per message of the plain (hardened) lcm-gen decode and of
// decode_checked (decode + exact size + validate), best of 9 rounds, so a
// loaded machine shifts the numbers little. Never run by the tests.
//
//   helmsman_bench_guard
// GCC misreads the early return of lcm-gen's decode of a short buffer once
// it is inlined into these loops (msg_hash "may be used uninitialized").
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "common/cli.h"
#include "common/lcm_guard.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

using namespace helmsman;

namespace {

double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

// [ns] CPU time per decode, best of 9 rounds of `reps`.
template <class M, class F>
double best_ns(const std::vector<uint8_t>& bytes, int reps, F&& decode) {
  double best = 1e300;
  for (int round = 0; round < 9; ++round) {
    M m;
    long sink = 0;
    const double t0 = thread_cpu_ns();
    for (int i = 0; i < reps; ++i) sink += decode(bytes, m);
    const double ns = (thread_cpu_ns() - t0) / reps;
    if (sink == 42) std::puts("");  // keeps the loop
    best = std::min(best, ns);
  }
  return best;
}

template <class M>
std::vector<uint8_t> encode(const M& m) {
  std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

template <class M>
void report(const std::string& what, const M& msg, int reps) {
  const std::vector<uint8_t> b = encode(msg);
  const double plain = best_ns<M>(b, reps, [](const std::vector<uint8_t>& x, M& m) {
    return static_cast<long>(m.decode(x.data(), 0, static_cast<int>(x.size())));
  });
  const double guarded = best_ns<M>(b, reps, [](const std::vector<uint8_t>& x, M& m) {
    return static_cast<long>(decode_checked(x.data(), x.size(), m).size());
  });
  std::printf("%-26s %5zu bytes: decode %7.0f ns, decode_checked %7.0f ns (+%.0f ns)\n", what.c_str(), b.size(),
              plain, guarded, guarded - plain);
}

}  // namespace

int main(int argc, char** argv) {
  const char* const usage =
      "usage: helmsman_bench_guard\n"
      "\n"
      "Thread CPU time per message of lcm-gen's (hardened) decode and of decode_checked\n"
      "for world states of 2, 10 and 50 ships and a command, best of 9 rounds.\n"
      "  -h, --help  this text\n";
  try {
    const CliArgs args(argc, argv, CliSpec{{}, {"--help"}, {{"-h", "--help"}}, false, true});
    if (args.flag("--help")) {
      std::printf("%s", usage);
      return 0;
    }
    if (!args.positional().empty()) throw UsageError("takes no arguments");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "helmsman_bench_guard: %s\n%s", e.what(), usage);
    return 2;
  }
  for (int ships : {2, 10, 50}) {
    world_state_t ws{};
    ws.run_id = "default-20261217-060000";
    ws.tick = 1234;
    ws.utime = 123400000;
    ws.environment.sight_ratio = 1.0;
    for (int i = 0; i < ships; ++i) {
      ship_state_t s{};
      s.name = "ship" + std::to_string(i);
      s.vessel_class = "coaster";
      s.length_m = 40.0;
      s.beam_m = 8.0;
      s.x_m = 100.0 * i;
      ws.ships.push_back(s);
    }
    ws.num_ships = ships;
    report("world_state_t, " + std::to_string(ships) + " ships", ws, 20000);
  }
  command_t c{};
  c.run_id = "default-20261217-060000";
  c.ship = "alpha";
  c.tick = 1234;
  report("command_t", c, 200000);
  return 0;
}
