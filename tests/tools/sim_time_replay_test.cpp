// helmsman_replay's cursor: events due by sim time, seeks, single steps.
#include "tools/lib/sim_time_replay.h"
#include "common/control_ack.h"

#include "log_fixture.h"

#include "helmsman/event_t.hpp"
#include "helmsman/sim_control_t.hpp"

#include <fstream>

using namespace helmsman;
using namespace helmsman::test;

namespace {
// Ticks 0..20 of run "r1" all recorded at wall time 0 (a lock-step run that
// went faster than any clock), a route after tick 3, an event after tick 7, a
// recorded SIM_CONTROL and a world state of another run.
void write_log(const std::string& path) {
  LogWriter w(path);
  w.write("SCENARIO", make_scenario("r1"));
  for (int k = 0; k <= 20; ++k) {
    w.write("WORLD_STATE", make_world_state("r1", k, {make_ship("alpha", k * 10.0, 0.0)}));
    if (k == 3) w.write("ROUTE_alpha", make_route("r1", k * 100000, "alpha", {{0, 0}, {900, 0}}));
    if (k == 7) w.write("EVENTS", make_event("r1", event_t::KIND_INFO, k * 100000, "alpha"));
    if (k == 9) {
      sim_control_t sc{};
      sc.run_id = "r1";
      sc.action = sim_control_t::ACTION_PAUSE;
      w.write("SIM_CONTROL", sc);
      w.write("WORLD_STATE", make_world_state("other", 500, {make_ship("alpha", 0.0, 0.0)}));
    }
  }
}

std::vector<std::string> channels_of(const std::vector<const ReplayEvent*>& evs) {
  std::vector<std::string> out;
  for (const auto* e : evs) out.push_back(e->channel + (e->tick >= 0 ? "@" + std::to_string(e->tick) : ""));
  return out;
}
}  // namespace

TEST_CASE("sim-time replay: events paced by the world states' utime, not the wall time", "[replay]") {
  TempFile file("replay.lcmlog");
  write_log(file.path);
  const ReplayLog log = load_replay_log(file.path, "");
  CHECK(log.run_id == "r1");
  CHECK(log.first_utime == 0);
  CHECK(log.last_utime == 2000000);
  for (const ReplayEvent& e : log.events) CHECK(e.channel != "SIM_CONTROL");
  ReplayCursor cursor(log);

  SECTION("advance plays what is due, non-world messages in log order after their tick") {
    auto evs = cursor.advance(300000);  // 0.3 s
    CHECK(channels_of(evs) == std::vector<std::string>{"SCENARIO", "WORLD_STATE@0", "WORLD_STATE@1", "WORLD_STATE@2",
                                                    "WORLD_STATE@3", "ROUTE_alpha"});
    CHECK(cursor.next_utime() == 400000);
    evs = cursor.advance(750000);
    CHECK(channels_of(evs) == std::vector<std::string>{"WORLD_STATE@4", "WORLD_STATE@5", "WORLD_STATE@6",
                                                    "WORLD_STATE@7", "EVENTS"});
    evs = cursor.advance(1000000);  // the other run's world state paces nothing
    CHECK(channels_of(evs) ==
          std::vector<std::string>{"WORLD_STATE@8", "WORLD_STATE@9", "WORLD_STATE", "WORLD_STATE@10"});
  }
  SECTION("a seek gives what a late joiner needs and moves on from there") {
    auto evs = cursor.seek(1550000);
    CHECK(channels_of(evs) == std::vector<std::string>{"SCENARIO", "ROUTE_alpha", "WORLD_STATE@15"});
    CHECK(cursor.last_world()->tick == 15);
    CHECK(channels_of(cursor.advance(1600000)) == std::vector<std::string>{"WORLD_STATE@16"});
    evs = cursor.seek(200000);  // and back
    CHECK(channels_of(evs) == std::vector<std::string>{"SCENARIO", "WORLD_STATE@2"});
  }
  SECTION("a single step plays one world state") {
    cursor.seek(0);
    CHECK(channels_of(cursor.advance(INT64_MAX, 1)) == std::vector<std::string>{"WORLD_STATE@1"});
    CHECK(channels_of(cursor.advance(INT64_MAX, 1)) == std::vector<std::string>{"WORLD_STATE@2"});
    CHECK(channels_of(cursor.advance(INT64_MAX, 1)) == std::vector<std::string>{"WORLD_STATE@3", "ROUTE_alpha"});
  }
  SECTION("the end") {
    cursor.advance(INT64_MAX);
    CHECK(cursor.done());
  }
}

TEST_CASE("sim-time replay: a file that is no log, or has no world state of the run, is one clear error", "[replay]") {
  TempFile file("not_a_log.txt");
  std::ofstream(file.path) << "hello";
  CHECK_THROWS_WITH(load_replay_log(file.path, ""), Catch::Contains("not an LCM log file"));
  TempFile log_file("replay2.lcmlog");
  write_log(log_file.path);
  CHECK_THROWS_WITH(load_replay_log(log_file.path, "nope"), Catch::Contains("no WORLD_STATE of run 'nope'"));
}

TEST_CASE("sim-time replay clock: speed, pause, step, seek, stop by SIM_CONTROL", "[replay]") {
  TempFile file("replay_clock.lcmlog");
  write_log(file.path);
  const ReplayLog log = load_replay_log(file.path, "");
  std::vector<std::string> sent;  // channel@tick, paused world states as "paused@tick"
  std::vector<ControlAck> answers;  // to the controls, apart from what is replayed
  Replayer r(log, 2.0, [&](const std::string& channel, const std::vector<uint8_t>& data) {
    world_state_t w;
    event_t e;
    if (channel == "EVENTS" && e.decode(data.data(), 0, static_cast<int>(data.size())) > 0 && e.source == "helmsman_replay")
      answers.push_back(parse_control_ack(e).value());
    else if (channel == "WORLD_STATE" && w.decode(data.data(), 0, static_cast<int>(data.size())) > 0 && w.run_id == "r1")
      sent.push_back((w.paused ? "paused@" : "WORLD_STATE@") + std::to_string(w.tick));
    else
      sent.push_back(channel);
  });
  auto control = [&](int8_t action, double now_s, int64_t utime = 0, double factor = 1.0) {
    sim_control_t m{};
    m.run_id = "r1";
    m.action = action;
    m.steps = 2;
    m.utime = utime;
    m.speed_factor = factor;
    m.request_id = 100 + action;
    m.sender = "test";
    r.on_control(m, now_s);
  };
  auto last_tick = [&] { return r.cursor().last_world() ? r.cursor().last_world()->tick : -1; };

  r.start(0, false, 100.0);
  CHECK(sent == std::vector<std::string>{"SCENARIO", "WORLD_STATE@0"});
  r.update(100.25);  // 0.25 s wall at speed 2 = 0.5 s sim
  CHECK(last_tick() == 5);
  CHECK(r.position_utime() == 500000);

  control(sim_control_t::ACTION_PAUSE, 100.25);
  sent.clear();
  r.update(100.3);
  r.update(101.0);  // less than a second later: once
  r.update(105.0);  // tick stays, world state republished as paused
  CHECK(sent == std::vector<std::string>{"paused@5", "paused@5"});
  CHECK(last_tick() == 5);

  sent.clear();
  control(sim_control_t::ACTION_STEP, 105.0);  // 2 steps
  r.update(105.0);
  r.update(105.0);
  r.update(105.0);  // paused again after them
  CHECK(sent == std::vector<std::string>{"WORLD_STATE@6", "WORLD_STATE@7", "EVENTS"});
  CHECK(r.paused());

  sent.clear();
  control(sim_control_t::ACTION_SEEK, 106.0, 1500000);
  CHECK(sent == std::vector<std::string>{"SCENARIO", "ROUTE_alpha", "WORLD_STATE@15"});
  CHECK(r.paused());

  control(sim_control_t::ACTION_SET_SPEED_FACTOR, 106.0, 0, 1.0);
  control(sim_control_t::ACTION_RESUME, 106.0);
  r.update(106.3);  // 0.3 s at speed 1
  CHECK(last_tick() == 18);
  control(sim_control_t::ACTION_STOP, 106.3);
  CHECK(r.stopped());

  // Every control was answered, in order, naming its request.
  REQUIRE(answers.size() == 6);
  CHECK(answers[0].accepted);
  CHECK(answers[0].request_id == 100 + sim_control_t::ACTION_PAUSE);
  CHECK(answers[0].sender == "test");
  CHECK(answers[0].detail == "paused at sim time 0.5 s");
  CHECK(answers[1].detail == "stepping 2 world states, then paused");
  CHECK(answers[2].action == "seek");
  CHECK(answers[2].detail == "at sim time 1.5 s");
  CHECK(answers[3].detail == "speed factor 1");
  CHECK(answers[5].action == "stop");

  SECTION("what a replay cannot do is rejected") {
    answers.clear();
    control(sim_control_t::ACTION_REMOVE_SHIP, 107.0);
    control(sim_control_t::ACTION_SET_SPEED_FACTOR, 107.0, 0, -2.0);
    REQUIRE(answers.size() == 2);
    CHECK_FALSE(answers[0].accepted);
    CHECK(answers[0].detail == "a replay cannot remove a ship");
    CHECK_FALSE(answers[1].accepted);
    CHECK(answers[1].detail == "speed factor must be > 0, got -2");
  }

  SECTION("another run's control is ignored") {
    sim_control_t m{};
    m.run_id = "other";
    m.action = sim_control_t::ACTION_PAUSE;
    Replayer r2(log, 1.0, [](const std::string&, const std::vector<uint8_t>&) {});
    r2.start(0, false, 0.0);
    r2.on_control(m, 0.0);
    CHECK_FALSE(r2.paused());
  }
}
