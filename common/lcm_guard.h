// Guarded input from the bus: every message a process reads is decoded
// inside a guard, checked by a per-type validate(), and handed to its handler
// only when both pass. Anything else (bytes that do not decode, lengths that
// do not fit, out-of-range enums, non-finite numbers) is dropped, counted per
// channel, and reported by a rate-limited WARNING. One malformed UDP packet
// therefore costs one dropped message, never a process.
//
// The decode itself is hardened at build time (lcmtypes/harden_decoders.cmake):
// lcm-gen's decoders would otherwise throw on a string length of 0 and
// allocate whatever an array count says before checking it.
//
// Subscriptions never pass a name straight to LCM, which compiles channel
// names as regular expressions: per-ship channels are regex-escaped
// (channel_regex()), so a ship called "a(b" or "a.*" can neither crash the
// subscription nor match another ship's channel.
//
// Used by sim_process, autonomy_process, the logger and the log readers
// (tools/lib/run_log.cpp); tests drive MessageGuard::handle() directly.
#pragma once

#include "helmsman/command_t.hpp"
#include "helmsman/control_handover_t.hpp"
#include "helmsman/event_t.hpp"
#include "helmsman/heartbeat_t.hpp"
#include "helmsman/planner_debug_t.hpp"
#include "helmsman/route_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/sim_status_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <climits>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

// [m] largest coordinate magnitude accepted in any message: far beyond any
// sea area, small enough that squared distances stay finite and exact enough.
constexpr double kMaxAbsCoordinate_m = 1e9;

// What is wrong with a decoded message, or "" when it can be used: enums in
// range, counts equal to their arrays' sizes, every number finite (except the
// documented NaN "keep current" of control_handover_t's course and speed),
// coordinates within kMaxAbsCoordinate_m, ticks >= 0, lengths > 0.
std::string validate(const command_t& m);
std::string validate(const control_handover_t& m);
std::string validate(const event_t& m);
std::string validate(const heartbeat_t& m);
std::string validate(const planner_debug_t& m);
std::string validate(const route_t& m);
std::string validate(const scenario_t& m);
std::string validate(const sim_control_t& m);
std::string validate(const sim_status_t& m);
std::string validate(const task_t& m);
std::string validate(const world_state_t& m);

// Decodes exactly `size` bytes into `out` and validates it. Returns "" on
// success, else why the message cannot be used (never throws).
template <class Msg>
std::string decode_checked(const void* data, std::size_t size, Msg& out) {
  const char* type = Msg::getTypeName();
  if (size > static_cast<std::size_t>(INT_MAX)) return type + (": " + std::to_string(size)) + " bytes, too large";
  int n = -1;
  try {
    n = out.decode(data, 0, static_cast<int>(size));
  } catch (const std::exception& e) {  // the hardened decoders do not throw; bad_alloc still could
    return "does not decode as " + (type + (" (" + std::to_string(size))) + " bytes): " + e.what();
  }
  if (n < 0) return "does not decode as " + (type + (" (" + std::to_string(size))) + " bytes)";
  if (static_cast<std::size_t>(n) != size)
    return type + (": " + std::to_string(size - static_cast<std::size_t>(n))) + " bytes after the message";
  std::string why = validate(out);
  return why.empty() ? why : type + (": " + why);
}

// The run_id of a Helmsman message (every type that travels alone starts
// with utime and run_id), read without decoding the rest; nullopt when the
// bytes are not one of those types or too short.
std::optional<std::string> peek_run_id(const void* data, std::size_t size);

// Escapes every character that is special in a regular expression, so that
// the result matches exactly `name` (bytes >= 0x80 are kept: literal in
// LCM's UTF-8 patterns).
std::string regex_escape(const std::string& name);

struct MessageGuardOptions {
  // [s] wall, > 0: at most one WARNING per channel per this interval; the
  // first drop on a channel is always reported, later ones carry the count.
  double warning_interval_s = 1.0;
};

class MessageGuard {
 public:
  // Publishes one WARNING (an event_t on EVENTS, in the process) with this text.
  using WarnFn = std::function<void(const std::string& channel, const std::string& text)>;
  // [s] monotonic wall clock; only paces the warnings.
  using ClockFn = std::function<double()>;

  // `process` names the reader in stderr lines (e.g. "sim_process").
  MessageGuard(std::string process, WarnFn warn, MessageGuardOptions options = {}, ClockFn clock = {});
  // Routes refer to the guard: it stays where it was made.
  MessageGuard(const MessageGuard&) = delete;
  MessageGuard& operator=(const MessageGuard&) = delete;

  // Adds a route: messages on exactly `channel` are decoded as Msg, validated
  // and passed to `handler`. With `prefix`, every channel that starts with
  // `channel` (COMMAND_<ship>) takes this route. `queue_capacity` is the LCM
  // receive queue of its subscription.
  template <class Msg>
  void route(const std::string& channel, std::function<void(const Msg&)> handler, int queue_capacity = 1000,
             bool prefix = false) {
    add_route(channel, prefix, queue_capacity,
              [this, h = std::move(handler)](const std::string& ch, const void* data, std::size_t size) {
                Msg msg;
                if (!decode(ch, data, size, msg)) return false;
                h(msg);
                return true;
              });
  }

  // A prefix route whose channels name their ship (COMMAND_<ship>,
  // TASK_<ship>): a message whose `ship` field names another ship than its
  // channel does is dropped and reported like a malformed one, so a process
  // publishing on the wrong channel cannot steer or task another ship.
  template <class Msg>
  void route_per_ship(const std::string& prefix, std::function<void(const Msg&)> handler,
                      int queue_capacity = 1000) {
    add_route(prefix, /*prefix=*/true, queue_capacity,
              [this, n = prefix.size(), h = std::move(handler)](const std::string& ch, const void* data,
                                                                std::size_t size) {
                Msg msg;
                if (!decode(ch, data, size, msg)) return false;
                if (ch.size() < n || ch.compare(n, std::string::npos, msg.ship) != 0) {
                  drop(ch, std::string(Msg::getTypeName()) + ": ship '" + msg.ship + "' is not the ship of channel " +
                               ch);
                  return false;
                }
                h(msg);
                return true;
              });
  }

  // A message received on `channel`: decoded, validated and handled by the
  // first route that matches it. False when it was dropped or no route matches.
  bool handle(const std::string& channel, const void* data, std::size_t size);
  // The same for route i (the LCM subscription knows its route).
  bool handle_route(std::size_t i, const std::string& channel, const void* data, std::size_t size);

  // Decodes and validates one message for a caller with its own dispatch
  // (the logger); a failure is counted and reported like any drop.
  template <class Msg>
  bool decode(const std::string& channel, const void* data, std::size_t size, Msg& out) {
    std::string why = decode_checked(data, size, out);
    if (why.empty()) return true;
    drop(channel, why);
    return false;
  }

  // Counts a dropped message and reports it (rate-limited).
  void drop(const std::string& channel, const std::string& why);

  int64_t dropped() const { return dropped_; }
  int64_t dropped(const std::string& channel) const;

  struct Route {
    std::string channel;
    bool prefix = false;
    int queue_capacity = 1000;
    std::function<bool(const std::string&, const void*, std::size_t)> handle;
  };
  const std::vector<Route>& routes() const { return routes_; }

 private:
  void add_route(const std::string& channel, bool prefix, int queue_capacity,
                 std::function<bool(const std::string&, const void*, std::size_t)> handle) {
    Route r;
    r.channel = channel;
    r.prefix = prefix;
    r.queue_capacity = queue_capacity;
    r.handle = std::move(handle);
    routes_.push_back(std::move(r));
  }

  struct ChannelDrops {
    int64_t count = 0;
    int64_t reported = 0;  // count at the last warning
    double last_warning_s = 0.0;
  };
  std::string process_;
  WarnFn warn_;
  MessageGuardOptions options_;
  ClockFn clock_;
  std::vector<Route> routes_;
  std::map<std::string, ChannelDrops> drops_;
  int64_t dropped_ = 0;
};

// The LCM pattern of a route: the channel regex-escaped, plus ".*" for a prefix.
std::string channel_regex(const std::string& channel, bool prefix = false);

// True when `s`, what lcm::LCM::subscribe*() returned, is a subscription.
// LCM 1.3's C++ API returns a Subscription object even when the C call
// failed (NULL inside): for udpm, when the receive socket cannot bind the
// URL's port because another socket holds it without sharing ("bind:
// Address already in use" on stderr). Its first use (setQueueCapacity,
// unsubscribe) then crashes.
bool lcm_subscribed(const lcm::Subscription* s);

// What to say when LCM refuses a subscription: the channel, and the
// likeliest cause.
std::string lcm_subscribe_error(const std::string& channel);

// Subscribes every route of `guard` on `lcm` as a raw subscription (the
// guard decodes), with the route's queue capacity; unsubscribes when
// destroyed. Throws std::runtime_error naming the channel when LCM refuses a
// subscription.
class GuardedSubscriptions {
 public:
  GuardedSubscriptions(lcm::LCM& lcm, MessageGuard& guard);
  ~GuardedSubscriptions();
  GuardedSubscriptions(const GuardedSubscriptions&) = delete;
  GuardedSubscriptions& operator=(const GuardedSubscriptions&) = delete;

  struct Binding {
    MessageGuard* guard;
    std::size_t route;
  };

 private:
  lcm::LCM& lcm_;
  std::vector<std::unique_ptr<Binding>> bindings_;
  std::vector<lcm::Subscription*> subs_;
};

// A WarnFn that publishes an event_t WARNING on EVENTS (utime 0: the reader
// knows no sim time) with this run id and source.
MessageGuard::WarnFn lcm_warning_publisher(lcm::LCM& lcm, std::string run_id, std::string source);

}  // namespace helmsman
