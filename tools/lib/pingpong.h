// A bare LCM ping-pong: the physical limit of the bus for the lock-step
// protocol, without any simulation or planning. The pinger publishes a
// world_state_t with N ships (the size of a scenario's WORLD_STATE) on
// kPingChannel, each ponger decodes it and answers with a command_t on
// kPongChannel; once every ponger has answered, the next tick goes out. One
// round trip = one lock-step tick at its cheapest. Used by
// helmsman_bench_pingpong and the scale benchmark (tools/helmsman-bench-scale).
#pragma once

#include "helmsman/command_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace helmsman {

inline constexpr const char* kPingChannel = "PINGPONG_STATE";
inline constexpr const char* kPongChannel = "PINGPONG_COMMAND";

struct PingPongOptions {
  int ships = 1;            // >= 1: ship states in each world state (its size)
  int pongs = 1;            // >= 1: answers awaited per round trip
  long round_trips = 2000;  // >= 1: measured round trips
  long warmup = 50;         // >= 0: round trips before the clock starts
  double resend_s = 0.25;   // [s] wall, > 0: resend a tick not fully answered after this (UDP may drop)
  double timeout_s = 10.0;  // [s] wall, > 0: give up when no answer comes for this long
  std::string run_id = "pingpong";
};

struct PingPongResult {
  long round_trips = 0;            // measured (after the warm-up)
  double seconds = 0.0;            // [s] wall for them
  long resends = 0;                // ticks sent again (a lost datagram)
  std::size_t world_state_bytes = 0;  // encoded size of one world state
  std::size_t command_bytes = 0;      // encoded size of one command
  double round_trips_per_s() const { return seconds > 0 ? round_trips / seconds : 0.0; }
};

// A world state of `ships` moving ships with names and classes as in the
// scale scenarios ("s01", "ship150"), so its encoded size matches theirs.
world_state_t pingpong_world_state(int ships, const std::string& run_id);
// The command a ponger answers with (the size of an autonomy's COMMAND_<ship>).
command_t pingpong_command(const std::string& ship, int64_t tick, const std::string& run_id);

// Answers every world state of run_id with a command of `ship` until a world
// state with tick < 0 arrives (returns 0) or stop() is true (returns 0), or
// LCM fails (returns 1).
int run_pong(lcm::LCM& lcm, const std::string& ship, const std::string& run_id, const std::function<bool()>& stop);

// Runs warm-up + round_trips ticks; the pongers must already be started (the
// first tick is resent until they answer). Sends the stop tick at the end.
// Throws std::runtime_error on a timeout or an LCM failure.
PingPongResult run_ping(lcm::LCM& lcm, const PingPongOptions& options);

}  // namespace helmsman
