#include "tools/lib/run_log.h"

#include "tools/log_fixture.h"
#include "message_bytes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace helmsman;
using namespace helmsman::test;

namespace {

std::vector<int64_t> ticks_of(const RunLog& log) {
  std::vector<int64_t> t;
  for (const world_state_t& ws : log.world_states) t.push_back(ws.tick);
  return t;
}

}  // namespace

TEST_CASE("read_run_log reads every kind of message of the run", "[tools][run_log]") {
  TempFile f("all_kinds.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    w.write("HEARTBEAT", make_event("r1", 0, 0, "ignored"));  // other channels are skipped
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0), make_ship("bravo", 50, 50)}));
    w.write("ROUTE_alpha", make_route("r1", 0, "alpha", {{0, 0}, {400, 100}, {900, 0}}));
    w.write("PLANNER_DEBUG_alpha",
            make_planner_debug("r1", 0, "alpha",
                               {make_node(-1, 0.0, 0, 0, true), make_node(0, 2.0, 10, 5, false),
                                make_node(0, 4.0, 20, 0, true), make_node(2, 2.0, 10, 0, true)}));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 1, 0), make_ship("bravo", 50, 49)}));
    w.write("TASK_bravo", make_task("r1", 100000, "bravo", -700, 100));
    w.write("EVENTS", make_event("r1", event_t::KIND_GOAL_REACHED, 100000, "alpha", "", 1, 0, "goal"));
    w.write("SCENARIO", make_scenario("r1", 5000, 5000));  // the periodic repeat: the first one counts
  }
  const RunLog log = read_run_log(f.path);
  CHECK(log.file == f.path);
  CHECK(log.run_id == "r1");
  REQUIRE(log.scenario);
  CHECK(log.scenario->name == "test_strait");
  CHECK(log.scenario->area_length_m == 2000.0);
  CHECK(log.scenario->land.size() == 1);
  CHECK(log.scenario->navmesh.size() == 2);
  CHECK(log.scenario->tsas.size() == 1);
  REQUIRE(log.scenario->ships.size() == 2);
  CHECK(log.scenario->ships[1].task.points_m.size() == 2);
  CHECK(ticks_of(log) == std::vector<int64_t>{0, 1});
  CHECK(log.ship_names() == std::vector<std::string>{"alpha", "bravo"});
  REQUIRE(log.routes.size() == 1);
  CHECK(log.routes[0].num_path == 3);
  REQUIRE(log.tasks.size() == 1);
  CHECK(log.tasks[0].ship == "bravo");
  CHECK(log.tasks[0].x_m[0] == -700.0);
  REQUIRE(log.events.size() == 1);
  CHECK(log.events[0].kind == event_t::KIND_GOAL_REACHED);
  CHECK(log.num_log_events == 9);
  CHECK(log.channel_counts.at("SCENARIO") == 2);
  CHECK(log.channel_counts.at("HEARTBEAT") == 1);
  CHECK(log.num_undecodable == 0);
  CHECK(log.trailing_bytes == 0);

  SECTION("the chosen plan nodes, root first by time offset") {
    REQUIRE(log.plans.size() == 1);
    const PlannedPath& p = log.plans[0];
    CHECK(p.ship == "alpha");
    CHECK(p.tick == 0);
    REQUIRE(p.points.size() == 3);
    CHECK(p.points[0].t_s == 0.0);
    CHECK(p.points[1].position_m == Vec2(10, 0));
    CHECK(p.points[2].position_m == Vec2(20, 0));
  }
  SECTION("plans are skipped on request") {
    RunLogOptions o;
    o.load_plans = false;
    CHECK(read_run_log(f.path, o).plans.empty());
  }
  SECTION("queries") {
    CHECK(log.latest_route("alpha") == &log.routes[0]);
    CHECK(log.latest_route("bravo") == nullptr);
    CHECK(log.plan_near("alpha", 7) == &log.plans[0]);
    CHECK(log.plan_near("bravo", 0) == nullptr);
    CHECK(log.end_time_s() == 0.1);
  }
}

TEST_CASE("republished ticks are kept once, in tick order", "[tools][run_log]") {
  TempFile f("dedup.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0)}));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 1, 0)}));
    // Lock-step wait: tick 1 republished (a copy that differs would be a
    // simulator bug; the first one is the one the helmsmen answered).
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 99, 0)}));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 99, 0)}));
    w.write("WORLD_STATE", make_world_state("r1", 3, {make_ship("alpha", 3, 0)}));
    w.write("WORLD_STATE", make_world_state("r1", 2, {make_ship("alpha", 2, 0)}));  // late
    w.write("WORLD_STATE", make_world_state("r1", 3, {make_ship("alpha", 99, 0)}));
  }
  const RunLog log = read_run_log(f.path);
  CHECK(ticks_of(log) == std::vector<int64_t>{0, 1, 2, 3});
  CHECK(log.num_republished_ticks == 3);
  for (const world_state_t& ws : log.world_states) CHECK(ws.ships[0].x_m == static_cast<double>(ws.tick));

  SECTION("nearest tick by sim time, the earlier on a tie") {
    CHECK(log.nearest_state_index(-5.0) == 0);
    CHECK(log.nearest_state_index(0.14) == 1);
    CHECK(log.nearest_state_index(0.16) == 2);
    CHECK(log.nearest_state_index(0.05) == 0);  // 0.1 - 0.05 == 0.05 - 0 exactly
    CHECK(log.nearest_state_index(100.0) == 3);
  }
}

TEST_CASE("messages are filtered by run_id", "[tools][run_log]") {
  TempFile f("runs.lcmlog");
  {
    LogWriter w(f.path);
    // A stale world state of an earlier run before this run's scenario.
    w.write("WORLD_STATE", make_world_state("r0", 7, {make_ship("alpha", -1, -1)}));
    w.write("SCENARIO", make_scenario("r1"));
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0)}));
    w.write("EVENTS", make_event("r2", event_t::KIND_INFO, 0, "alpha"));
    w.write("SCENARIO", make_scenario("r2", 4000, 4000));
    w.write("WORLD_STATE", make_world_state("r2", 0, {make_ship("bravo", 5, 5)}));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 1, 0)}));
    w.write("WORLD_STATE", make_world_state("r2", 1, {make_ship("bravo", 6, 5)}));
    w.write("ROUTE_alpha", make_route("r1", 0, "alpha", {{0, 0}, {1, 1}}));
  }
  SECTION("default: the run of the first SCENARIO") {
    const RunLog log = read_run_log(f.path);
    CHECK(log.run_id == "r1");
    CHECK(ticks_of(log) == std::vector<int64_t>{0, 1});
    CHECK(log.ship_names() == std::vector<std::string>{"alpha"});
    CHECK(log.scenario->area_length_m == 2000.0);
    CHECK(log.events.empty());
    CHECK(log.routes.size() == 1);
    CHECK(log.run_ids_seen == std::vector<std::string>{"r0", "r1", "r2"});
  }
  SECTION("an explicit run") {
    RunLogOptions o;
    o.run_id = "r2";
    const RunLog log = read_run_log(f.path, o);
    CHECK(log.run_id == "r2");
    CHECK(ticks_of(log) == std::vector<int64_t>{0, 1});
    CHECK(log.ship_names() == std::vector<std::string>{"bravo"});
    CHECK(log.scenario->area_length_m == 4000.0);
    CHECK(log.events.size() == 1);
    CHECK(log.routes.empty());
  }
  SECTION("a run without a scenario") {
    RunLogOptions o;
    o.run_id = "r0";
    const RunLog log = read_run_log(f.path, o);
    CHECK_FALSE(log.scenario);
    CHECK(ticks_of(log) == std::vector<int64_t>{7});
  }
  SECTION("a run that is not in the file: error naming file, run and the runs present") {
    RunLogOptions o;
    o.run_id = "nope";
    CHECK_THROWS_MATCHES(read_run_log(f.path, o), LogReadError,
                         Catch::Matchers::Predicate<LogReadError>([&](const LogReadError& e) {
                           const std::string m = e.what();
                           return m.find(f.path) == 0 && m.find("'nope'") != std::string::npos &&
                                  m.find("'r0', 'r1', 'r2'") != std::string::npos;
                         }));
  }
}

TEST_CASE("without any SCENARIO the first WORLD_STATE picks the run", "[tools][run_log]") {
  TempFile f("no_scenario.lcmlog");
  {
    LogWriter w(f.path);
    w.write("WORLD_STATE", make_world_state("rA", 0, {make_ship("alpha", 0, 0)}));
    w.write("WORLD_STATE", make_world_state("rB", 0, {make_ship("bravo", 0, 0)}));
  }
  const RunLog log = read_run_log(f.path);
  CHECK(log.run_id == "rA");
  CHECK_FALSE(log.scenario);
  CHECK(log.ship_names() == std::vector<std::string>{"alpha"});
}

TEST_CASE("a truncated last event is tolerated", "[tools][run_log]") {
  TempFile f("truncated.lcmlog");
  int64_t last_size = 0;
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    for (int64_t k = 0; k < 5; ++k)
      last_size = w.write("WORLD_STATE", make_world_state("r1", k, {make_ship("alpha", k, 0)}));
  }
  const auto full = static_cast<int64_t>(std::filesystem::file_size(f.path));
  REQUIRE(read_run_log(f.path).world_states.size() == 5);

  SECTION("cut in the payload") {
    std::filesystem::resize_file(f.path, static_cast<uintmax_t>(full - 10));
    const RunLog log = read_run_log(f.path);
    CHECK(ticks_of(log) == std::vector<int64_t>{0, 1, 2, 3});
    CHECK(log.num_log_events == 5);
    CHECK(log.trailing_bytes == last_size - 10);
  }
  SECTION("cut in the event header") {
    std::filesystem::resize_file(f.path, static_cast<uintmax_t>(full - last_size + 6));
    const RunLog log = read_run_log(f.path);
    CHECK(ticks_of(log) == std::vector<int64_t>{0, 1, 2, 3});
    CHECK(log.trailing_bytes == 6);
  }
  SECTION("cut right after the magic of the scenario: nothing of the run left") {
    std::filesystem::resize_file(f.path, 4);
    CHECK_THROWS_AS(read_run_log(f.path), LogReadError);
  }
}

TEST_CASE("an event that does not decode is counted and skipped", "[tools][run_log]") {
  TempFile f("garbage.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    w.write_raw("WORLD_STATE", {1, 2, 3, 4, 5, 6, 7, 8, 9});  // wrong fingerprint
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0)}));
  }
  const RunLog log = read_run_log(f.path);
  CHECK(log.num_undecodable == 1);
  CHECK(log.world_states.size() == 1);
}

TEST_CASE("unreadable files give an error that names the file", "[tools][run_log]") {
  auto message_of = [](const std::string& path) {
    try {
      read_run_log(path);
    } catch (const LogReadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SECTION("missing") {
    TempFile f("missing.lcmlog");
    CHECK(message_of(f.path) == f.path + ": no such file");
  }
  SECTION("empty") {
    TempFile f("empty.lcmlog");
    std::ofstream(f.path).close();
    CHECK(message_of(f.path) == f.path + ": empty file, not an LCM log");
  }
  SECTION("not an LCM log") {
    TempFile f("text.lcmlog");
    std::ofstream(f.path) << "t_s,ship\n0,alpha\n";
    CHECK(message_of(f.path) == f.path + ": not an LCM log file (no LCM event magic at the start)");
  }
  SECTION("a directory") {
    TempFile f("a_dir");
    std::filesystem::create_directory(f.path);
    CHECK(message_of(f.path) == f.path + ": is a directory, not an LCM log file");
  }
  SECTION("an LCM log without any run") {
    TempFile f("heartbeats.lcmlog");
    {
      LogWriter w(f.path);
      w.write("HEARTBEAT", make_event("r1", 0, 0, "x"));
    }
    CHECK(message_of(f.path) == f.path + ": no SCENARIO or WORLD_STATE message in the file");
  }
}

TEST_CASE("malformed events between good ones are skipped and counted, the run is read", "[tools][run_log]") {
  TempFile f("malformed.lcmlog");
  std::vector<uint8_t> no_run_id = encode_bytes(make_world_state("r1", 1, {make_ship("alpha", 1, 0)}));
  set_int32(no_run_id, 16, 0);  // run_id length 0: lcm-gen's decode threw std::length_error
  std::vector<uint8_t> minus_ships = encode_bytes(make_world_state("r1", 1, {}));
  set_int32(minus_ships, minus_ships.size() - 4, -1);  // num_ships -1
  world_state_t nan_state = make_world_state("r1", 2, {make_ship("alpha", 2, 0)});
  nan_state.ships[0].x_m = std::nan("");  // decodes, fails validation
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0)}));
    w.write_raw("WORLD_STATE", no_run_id);
    w.write_raw("WORLD_STATE", minus_ships);
    w.write("WORLD_STATE", nan_state);
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 1, 0)}));
    w.write_raw("EVENTS", std::vector<uint8_t>(90, 0xff));
    w.write("WORLD_STATE", make_world_state("r1", 2, {make_ship("alpha", 2, 0)}));
  }
  const RunLog log = read_run_log(f.path);
  CHECK(ticks_of(log) == std::vector<int64_t>{0, 1, 2});
  CHECK(log.world_states[2].ships[0].x_m == 2.0);
  CHECK(log.num_undecodable == 4);
  CHECK(log.num_skipped_bytes == 0);
  const std::vector<std::string> w = read_warnings(log);
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0], Catch::Contains("4 events skipped"));
}

TEST_CASE("a corrupt event header is skipped up to the next event's sync word", "[tools][run_log]") {
  TempFile f("corrupt_header.lcmlog");
  int64_t first = 0, second = 0;
  {
    LogWriter w(f.path);
    first = w.write("SCENARIO", make_scenario("r1"));
    second = w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0)}));
    w.write("WORLD_STATE", make_world_state("r1", 1, {make_ship("alpha", 1, 0)}));
    w.write("WORLD_STATE", make_world_state("r1", 2, {make_ship("alpha", 2, 0)}));
  }
  // The second event's header: magic (4), eventnum (8), timestamp (8), then
  // the channel length; lcm_eventlog_read_next_event ended the log there.
  auto corrupt_at = [&](int64_t offset, std::vector<uint8_t> bytes) {
    std::fstream io(f.path, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(offset);
    io.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  };
  SECTION("channel length -1") {
    corrupt_at(first + 20, {0xff, 0xff, 0xff, 0xff});
    const RunLog log = read_run_log(f.path);
    CHECK(ticks_of(log) == std::vector<int64_t>{1, 2});
    CHECK(log.num_skipped_bytes == second);
    CHECK(log.trailing_bytes == 0);
  }
  SECTION("data length beyond the end of the file") {
    corrupt_at(first + 24, {0x7f, 0xff, 0xff, 0xff});
    const RunLog log = read_run_log(f.path);
    CHECK(ticks_of(log) == std::vector<int64_t>{1, 2});
    CHECK(log.num_skipped_bytes == second);
  }
  SECTION("a data length too long swallows the next event: it is found again inside") {
    const uint32_t datalen = static_cast<uint32_t>(second - log_event_size("WORLD_STATE", 0));
    std::vector<uint8_t> be(4);
    for (int i = 0; i < 4; ++i) be[static_cast<size_t>(i)] = static_cast<uint8_t>((datalen + 60) >> (24 - 8 * i));
    corrupt_at(first + 24, be);
    const RunLog log = read_run_log(f.path);
    CHECK(ticks_of(log) == std::vector<int64_t>{1, 2});
    CHECK(log.num_undecodable == 1);
  }
  SECTION("garbage in place of the magic") {
    corrupt_at(first, {0, 0, 0, 0});
    const RunLog log = read_run_log(f.path);
    CHECK(ticks_of(log) == std::vector<int64_t>{1, 2});
    CHECK(log.num_skipped_bytes == second);
    CHECK(read_warnings(log).size() == 1);
  }
}
