#include "common/lcm_guard.h"
#include "message_bytes.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <unistd.h>

using namespace helmsman;
using namespace helmsman::test;

namespace {

world_state_t one_ship_state() {
  world_state_t ws{};
  ws.run_id = "r1";
  ws.tick = 3;
  ws.utime = 300000;
  ws.environment.sight_ratio = 1.0;
  ship_state_t s{};
  s.name = "alpha";
  s.vessel_class = "coaster";
  s.length_m = 20.0;
  s.beam_m = 5.0;
  ws.ships.push_back(s);
  ws.num_ships = 1;
  return ws;
}

}  // namespace

TEST_CASE("hardened decoders refuse bad length fields instead of throwing or allocating", "[common][guard]") {
  world_state_t ws = one_ship_state();
  const Bytes good = encode_bytes(ws);
  world_state_t out;
  CHECK(decode_checked(good.data(), good.size(), out).empty());
  CHECK(out.ships.size() == 1);

  for (int32_t bad : {0, -1, INT32_MIN, INT32_MAX}) {
    INFO("run_id length " << bad);
    Bytes b = good;
    set_int32(b, 16, bad);  // run_id length: after hash (8) and utime (8)
    world_state_t m;
    CHECK_NOTHROW(m.decode(b.data(), 0, static_cast<int>(b.size())));
    CHECK(m.decode(b.data(), 0, static_cast<int>(b.size())) < 0);
    CHECK_THAT(decode_checked(b.data(), b.size(), m), Catch::StartsWith("does not decode as world_state_t"));
  }
  ws.ships.clear();
  ws.num_ships = 0;
  const Bytes empty = encode_bytes(ws);
  for (int32_t bad : {-1, INT32_MIN, INT32_MAX, 100000000}) {
    INFO("num_ships " << bad);
    Bytes b = empty;
    set_int32(b, b.size() - 4, bad);
    world_state_t m;
    CHECK(m.decode(b.data(), 0, static_cast<int>(b.size())) < 0);
    CHECK(m.ships.capacity() < 1000);  // nothing was allocated for the count
  }
}

TEST_CASE("validate() rejects out-of-range, inconsistent and non-finite messages", "[common][guard]") {
  world_state_t ws = one_ship_state();
  CHECK(validate(ws).empty());
  SECTION("count that does not match its array") {
    ws.num_ships = 2;
    CHECK_THAT(validate(ws), Catch::Contains("num_ships 2 does not match"));
  }
  SECTION("non-finite position") {
    ws.ships[0].x_m = std::nan("");
    CHECK(validate(ws) == "ships[0]: x_m is not finite");
  }
  SECTION("coordinate beyond any sea") {
    ws.ships[0].y_m = 1e300;
    CHECK(validate(ws) == "ships[0]: y_m is out of range");
  }
  SECTION("negative tick") {
    ws.tick = -5;
    CHECK_THAT(validate(ws), Catch::StartsWith("tick -5 out of range"));
  }
  SECTION("duplicate ship") {
    ws.ships.push_back(ws.ships[0]);
    ws.num_ships = 2;
    CHECK(validate(ws) == "ship 'alpha' twice");
  }

  task_t t{};
  t.kind = task_t::KIND_MOVE_TO;
  CHECK(validate(t) == "no points");
  t.num_points = 1;
  t.x_m = {std::numeric_limits<double>::infinity()};
  t.y_m = {0.0};
  CHECK(validate(t) == "x_m is not finite");
  t.kind = 9;
  CHECK_THAT(validate(t), Catch::StartsWith("kind 9 out of range"));

  control_handover_t h{};
  h.mode = ship_state_t::CONTROL_MANUAL;
  h.course_rad = std::nan("");  // "keep the current course" (helmsman_ctl handover SHIP manual)
  h.speed_mps = std::nan("");
  CHECK(validate(h).empty());
  h.speed_mps = std::numeric_limits<double>::infinity();
  CHECK(validate(h) == "speed_mps is infinite");

  command_t c{};
  c.psi_target_rad = std::nan("");
  CHECK(validate(c) == "psi_target_rad is not finite");
  sim_control_t sc{};
  sc.action = 42;
  CHECK_THAT(validate(sc), Catch::StartsWith("action 42 out of range"));
  sc.action = sim_control_t::ACTION_SEEK;  // passes: the simulator itself rejects it, with an answer
  CHECK(validate(sc).empty());

  event_t e{};
  e.kind = event_t::KIND_CONTROL_REJECTED;
  CHECK(validate(e).empty());
  e.kind = event_t::KIND_CONTROL_REJECTED + 1;
  CHECK_THAT(validate(e), Catch::StartsWith("kind 15 out of range"));

  sim_status_t st{};
  st.speed_factor = 1.0;
  CHECK(validate(st).empty());
  st.clock_mode = 2;
  CHECK_THAT(validate(st), Catch::StartsWith("clock_mode 2 out of range"));
  st.clock_mode = sim_status_t::CLOCK_MODE_REALTIME;
  st.speed_factor = 0.0;
  CHECK(validate(st) == "speed_factor must be > 0");
  st.speed_factor = 2.0;
  ship_status_t ss{};
  ss.name = "alpha";
  ss.lag_ticks = -2;
  st.ships = {ss};
  CHECK_THAT(validate(st), Catch::StartsWith("num_ships 0 does not match"));
  st.num_ships = 1;
  CHECK_THAT(validate(st), Catch::StartsWith("ships[0]: lag_ticks -2 out of range"));
}

TEST_CASE("decode_checked refuses trailing bytes and a wrong type", "[common][guard]") {
  const Bytes good = encode_bytes(one_ship_state());
  Bytes longer = good;
  longer.push_back(0);
  world_state_t m;
  CHECK(decode_checked(longer.data(), longer.size(), m) == "world_state_t: 1 bytes after the message");
  task_t t{};
  CHECK_THAT(decode_checked(good.data(), good.size(), t), Catch::StartsWith("does not decode as task_t"));
}

TEST_CASE("peek_run_id reads the run of any Helmsman message without decoding it", "[common][guard]") {
  const Bytes ws = encode_bytes(one_ship_state());
  CHECK(peek_run_id(ws.data(), ws.size()) == std::optional<std::string>("r1"));
  event_t e{};
  e.run_id = "other-run";
  const Bytes eb = encode_bytes(e);
  CHECK(peek_run_id(eb.data(), eb.size()) == std::optional<std::string>("other-run"));
  Bytes unknown = eb;
  unknown[0] ^= 1;  // not a Helmsman type hash
  CHECK_FALSE(peek_run_id(unknown.data(), unknown.size()));
  Bytes cut(eb.begin(), eb.begin() + 22);
  CHECK_FALSE(peek_run_id(cut.data(), cut.size()));
}

TEST_CASE("drops are counted per channel and reported at most once per interval", "[common][guard]") {
  double now_s = 100.0;
  std::vector<std::string> warnings;
  MessageGuardOptions opt;
  opt.warning_interval_s = 1.0;
  MessageGuard guard(
      "test", [&](const std::string&, const std::string& text) { warnings.push_back(text); }, opt,
      [&] { return now_s; });
  int handled = 0;
  guard.route<world_state_t>("WORLD_STATE", [&](const world_state_t&) { ++handled; });
  guard.route<task_t>("TASK_", [&](const task_t&) { ++handled; }, 10, /*prefix=*/true);
  const Bytes good = encode_bytes(one_ship_state());
  const Bytes junk(90, 0xff);
  CHECK(guard.handle("WORLD_STATE", good.data(), good.size()));
  for (int i = 0; i < 50; ++i) CHECK_FALSE(guard.handle("WORLD_STATE", junk.data(), junk.size()));
  CHECK_FALSE(guard.handle("TASK_alpha", junk.data(), junk.size()));
  CHECK_FALSE(guard.handle("NOBODY", good.data(), good.size()));  // no route: not a drop
  CHECK(handled == 1);
  CHECK(guard.dropped() == 51);
  CHECK(guard.dropped("WORLD_STATE") == 50);
  CHECK(guard.dropped("TASK_alpha") == 1);
  REQUIRE(warnings.size() == 2);  // the first of each channel
  CHECK_THAT(warnings[0], Catch::StartsWith("dropped a malformed message on WORLD_STATE (does not decode as "
                                            "world_state_t (90 bytes)); 1 dropped on WORLD_STATE so far"));
  now_s += 1.5;
  CHECK_FALSE(guard.handle("WORLD_STATE", junk.data(), junk.size()));
  REQUIRE(warnings.size() == 3);
  CHECK_THAT(warnings[2], Catch::EndsWith("51 dropped on WORLD_STATE so far, 50 since the last warning"));
}

TEST_CASE("channel names are subscribed literally, never as regular expressions", "[common][guard]") {
  CHECK(regex_escape("alpha_1") == "alpha_1");
  CHECK(regex_escape("a(b") == "a\\(b");
  CHECK(regex_escape("x.*") == "x\\.\\*");
  CHECK(channel_regex("COMMAND_", true) == "COMMAND_.*");

  // Real LCM (in-process provider): a ship "a.*" hears TASK_a.* only, not
  // TASK_ab; a ship "a(b" gets a working subscription.
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  std::vector<std::string> heard;
  MessageGuard guard("test", {});
  for (const std::string ship : {"a.*", "a(b", "[x", "c\\"})
    guard.route<task_t>("TASK_" + ship, [&heard, ship](const task_t&) { heard.push_back(ship); });
  GuardedSubscriptions subs(lcm, guard);
  task_t t{};
  t.run_id = "r1";
  for (const std::string ch : {"TASK_ab", "TASK_a.*", "TASK_aXb", "TASK_a(b", "TASK_[x", "TASK_c\\", "TASK_x"})
    lcm.publish(ch, &t);
  while (lcm.handleTimeout(0) > 0) {
  }
  CHECK(heard == std::vector<std::string>{"a.*", "a(b", "[x", "c\\"});
}
