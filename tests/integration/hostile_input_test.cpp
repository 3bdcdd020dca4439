// Hostile input on a running bus: malformed packets, messages of other runs
// and channel-name regex characters, thrown at the real processes over
// loopback LCM. Every process must keep running and keep answering.
#include "process_harness.h"
#include "message_bytes.h"

#include "tools/lib/run_log.h"

#include "helmsman/command_t.hpp"
#include "helmsman/event_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

using namespace helmsman;
using namespace helmsman::test;

namespace {

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

void wait_for_file(const std::string& path) {
  for (int i = 0; i < 500 && !std::ifstream(path).good(); ++i) sleep_ms(10);
  REQUIRE(std::ifstream(path).good());
}

// A logger (with run id), optionally one autonomy process, and a real-time
// simulator of case 5.1.2 (one ship, "own", goal (100, 200)) on a unique URL.
struct LiveRun {
  std::string dir, url, run_id, log_file;
  ChildProcess logger, autonomy, sim;

  LiveRun(const std::string& name, const std::string& duration_s, const std::string& lcm_url = "") {
    dir = fresh_run_dir(name);
    url = lcm_url.empty() ? unique_lcm_url() : lcm_url;
    run_id = name + "-live";
    log_file = dir + "/run.lcmlog";
    const std::string ready = dir + "/ready";
    logger = ChildProcess({bin("helmsman_logger"), "--output", log_file, "--lcm-url", url, "--stop-on-run-end",
                           "--ack-run-id", run_id, "--ready-file", ready, "--quiet"},
                          dir + "/logger.log");
    wait_for_file(ready);
    autonomy = ChildProcess({bin("autonomy_process"), "--ship", "own", "--run-id", run_id, "--lcm-url", url},
                            dir + "/autonomy_own.log");
    sim = ChildProcess({bin("sim_process"), "--scenario", source("scenarios/evaluation/case_5_1_02_approach.yaml"),
                        "--run-id", run_id, "--lcm-url", url, "--clock", "realtime", "--speed-factor", "10",
                        "--duration-s", duration_s},
                       dir + "/sim.log");
  }

  void publish(const std::string& channel, const Bytes& bytes) {
    lcm::LCM lcm(url);
    REQUIRE(lcm.good());
    REQUIRE(lcm.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size())) == 0);
  }
};

bool has_warning(const RunLog& log, const std::string& source, const std::string& channel) {
  for (const event_t& e : log.events)
    if (e.kind == event_t::KIND_WARNING && e.source == source &&
        e.text.find("malformed message on " + channel + " ") != std::string::npos)
      return true;
  return false;
}

double distance_to_goal(const world_state_t& ws) {
  for (const ship_state_t& s : ws.ships)
    if (s.name == "own") return std::hypot(s.x_m - 100.0, s.y_m - 200.0);
  return -1.0;
}

double speed_of_own(const world_state_t& ws) {
  for (const ship_state_t& s : ws.ships)
    if (s.name == "own") return s.speed_mps;
  return 0.0;
}

}  // namespace

TEST_CASE("one malformed packet on any channel kills no process, and the run goes on", "[integration][hostile]") {
  LiveRun run("hostile_packets", "40");
  sleep_ms(1500);  // startup: navmesh, autonomy READY, first ticks
  REQUIRE(run.sim.running());
  REQUIRE(run.autonomy.running());
  REQUIRE(run.logger.running());

  // The packets of the field report: each killed a process before.
  command_t cmd{};
  cmd.run_id = run.run_id;
  cmd.ship = "own";
  Bytes command_no_run_id = encode_bytes(cmd);
  set_int32(command_no_run_id, kRunIdLengthAt, 0);  // std::length_error in sim_process
  // Well formed, but own's command on another ship's channel: dropped, not used.
  cmd.v_target_mps = 0.0;
  cmd.a_mps2 = 1.0;
  const Bytes command_misaddressed = encode_bytes(cmd);

  world_state_t ws{};
  ws.run_id = run.run_id;
  ws.tick = 5;
  ws.environment.sight_ratio = 1.0;
  Bytes world_no_run_id = encode_bytes(ws);
  set_int32(world_no_run_id, kRunIdLengthAt, 0);  // ended every autonomy process and the logger
  Bytes world_minus_ships = encode_bytes(ws);
  set_int32(world_minus_ships, world_minus_ships.size() - 4, -1);  // num_ships is the last field
  Bytes world_huge_ships = encode_bytes(ws);
  set_int32(world_huge_ships, world_huge_ships.size() - 4, std::numeric_limits<int32_t>::max());

  task_t task{};
  task.run_id = run.run_id;
  task.ship = "own";
  task.kind = task_t::KIND_MOVE_TO;
  Bytes task_minus_points = encode_bytes(task);
  set_int32(task_minus_points, task_minus_points.size() - 4, -1);  // num_points is the last field
  // Decodes, but a NaN goal: dropped by validation (the ship keeps its task).
  task.num_points = 1;
  task.x_m = {std::nan("")};
  task.y_m = {0.0};
  const Bytes task_nan_goal = encode_bytes(task);

  scenario_t sc{};
  sc.run_id = run.run_id;
  Bytes scenario_cut = encode_bytes(sc);
  scenario_cut.resize(scenario_cut.size() / 2);

  for (int i = 0; i < 3; ++i) {
    run.publish("COMMAND_own", command_no_run_id);
    run.publish("COMMAND_ghost", command_misaddressed);
    run.publish("WORLD_STATE", world_no_run_id);
    run.publish("WORLD_STATE", world_minus_ships);
    run.publish("WORLD_STATE", world_huge_ships);
    run.publish("TASK_own", task_minus_points);
    run.publish("TASK_own", task_nan_goal);
    run.publish("SCENARIO", scenario_cut);
    run.publish("EVENTS", world_no_run_id);
    run.publish("SIM_CONTROL", Bytes(90, 0xff));
    run.publish("CONTROL_HANDOVER", Bytes(3, 0));
    run.publish("HEARTBEAT", command_no_run_id);
  }
  sleep_ms(500);
  CHECK(run.sim.running());
  CHECK(run.autonomy.running());
  CHECK(run.logger.running());

  REQUIRE(run.sim.wait(std::chrono::milliseconds(60000)) == 0);
  CHECK(run.autonomy.wait(std::chrono::milliseconds(10000)) == 0);
  CHECK(run.logger.wait(std::chrono::milliseconds(10000)) == 0);

  // The log holds the malformed packets too; the reader skips them.
  const RunLog log = read_run_log(run.log_file);
  CHECK(log.num_undecodable >= 3);
  REQUIRE_FALSE(log.world_states.empty());
  CHECK(log.world_states.back().tick == 400);  // the whole 40 s
  bool run_end = false;
  for (const event_t& e : log.events) run_end = run_end || e.kind == event_t::KIND_RUN_END;
  CHECK(run_end);
  // The autonomy kept answering: the ship, at rest 510 m from its goal at the
  // start, turned round and is under way to it (undisturbed: 413 m at 40 s).
  const double start_m = distance_to_goal(log.world_states.front());
  const double end_m = distance_to_goal(log.world_states.back());
  INFO("distance to the goal " << start_m << " m at the start, " << end_m << " m at the end");
  CHECK(start_m > 500.0);
  CHECK(end_m < start_m - 50.0);
  CHECK(speed_of_own(log.world_states.back()) > 2.0);
  CHECK(log.channel_counts.at("COMMAND_own") >= 350);

  // The tools read the run as well, and say what they skipped.
  {
    ChildProcess csv({bin("helmsman_export_csv"), run.log_file, "-o", run.dir + "/t.csv", "--summary"},
                     run.dir + "/export.log");
    CHECK(csv.wait(std::chrono::milliseconds(60000)) == 0);
    ChildProcess plot({bin("helmsman_plot"), run.log_file, "-o", run.dir + "/plot.svg"}, run.dir + "/plot.log");
    CHECK(plot.wait(std::chrono::milliseconds(60000)) == 0);
    const std::string out = read_file(run.dir + "/export.log");
    CHECK_THAT(out, Catch::Contains("events skipped: they did not decode or failed validation"));
    CHECK_THAT(out, Catch::Contains("malformed events skipped"));
    CHECK_THAT(read_file(run.dir + "/plot.log"), Catch::Contains("events skipped"));
  }

  // Every drop was reported, naming its channel.
  CHECK(has_warning(log, "sim_process", "COMMAND_own"));
  CHECK(has_warning(log, "sim_process", "COMMAND_ghost"));  // "ship 'own' is not the ship of channel ..."
  CHECK(has_warning(log, "sim_process", "SIM_CONTROL"));
  CHECK(has_warning(log, "autonomy_process/own", "WORLD_STATE"));
  CHECK(has_warning(log, "autonomy_process/own", "TASK_own"));
  CHECK(has_warning(log, "logger", "WORLD_STATE"));
}

TEST_CASE("messages of another run neither stop nor steer this run", "[integration][hostile]") {
  LiveRun run("hostile_other_run", "30");
  sleep_ms(1500);
  REQUIRE(run.sim.running());
  const std::string other = "someone-else";

  event_t end{};
  end.run_id = other;
  end.kind = event_t::KIND_RUN_END;
  end.source = "sim_process";
  end.text = "forged";
  sim_control_t stop{};
  stop.run_id = other;
  stop.action = sim_control_t::ACTION_STOP;
  task_t task{};
  task.run_id = other;
  task.ship = "own";
  task.kind = task_t::KIND_NONE;
  // This run's task for another ship, on own's channel: reported, not planned.
  task_t misaddressed{};
  misaddressed.run_id = run.run_id;
  misaddressed.ship = "ghost";
  misaddressed.kind = task_t::KIND_NONE;
  for (int i = 0; i < 3; ++i) {
    run.publish("EVENTS", encode_bytes(end));
    run.publish("SIM_CONTROL", encode_bytes(stop));
    run.publish("TASK_own", encode_bytes(task));
    run.publish("TASK_own", encode_bytes(misaddressed));
  }
  sleep_ms(1000);  // the logger's grace after RUN_END is 0.5 s
  CHECK(run.logger.running());
  CHECK(run.autonomy.running());
  CHECK(run.sim.running());

  REQUIRE(run.sim.wait(std::chrono::milliseconds(60000)) == 0);
  CHECK(run.autonomy.wait(std::chrono::milliseconds(10000)) == 0);
  CHECK(run.logger.wait(std::chrono::milliseconds(10000)) == 0);
  const RunLog log = read_run_log(run.log_file);
  REQUIRE_FALSE(log.world_states.empty());
  CHECK(log.world_states.back().tick == 300);
  // A logger with a run id records its run only.
  CHECK(log.run_ids_seen == std::vector<std::string>{run.run_id});
  CHECK(has_warning(log, "autonomy_process/own", "TASK_own"));  // "ship 'ghost' is not the ship of channel ..."
  // The forged "no task" did not stop the ship (it would slow down and stop).
  CHECK(distance_to_goal(log.world_states.back()) < distance_to_goal(log.world_states.front()));
  CHECK(speed_of_own(log.world_states.back()) > 2.0);
}

TEST_CASE("two runs on one LCM URL keep their own logs", "[integration][hostile]") {
  const std::string url = unique_lcm_url();
  const std::string scenario = source("tests/integration/scenarios/course_keeping.yaml");
  struct Run {
    std::string id, dir, log;
    ChildProcess logger, sim;
  };
  std::vector<Run> runs(2);
  const char* durations[] = {"5", "300"};
  for (int i = 0; i < 2; ++i) {
    Run& r = runs[static_cast<std::size_t>(i)];
    r.id = std::string("shared-url-") + (i == 0 ? "short" : "long");
    r.dir = fresh_run_dir(r.id);
    r.log = r.dir + "/run.lcmlog";
    r.logger = ChildProcess({bin("helmsman_logger"), "--output", r.log, "--lcm-url", url, "--stop-on-run-end",
                             "--ack-run-id", r.id, "--ready-file", r.dir + "/ready", "--quiet"},
                            r.dir + "/logger.log");
    wait_for_file(r.dir + "/ready");
  }
  for (int i = 0; i < 2; ++i) {
    Run& r = runs[static_cast<std::size_t>(i)];
    r.sim = ChildProcess({bin("sim_process"), "--scenario", scenario, "--run-id", r.id, "--lcm-url", url,
                          "--no-autonomy", "--wait-for-logger", "--duration-s", durations[i], "--clock", "realtime",
                          "--speed-factor", i == 0 ? "10" : "100"},
                         r.dir + "/sim.log");
  }
  for (Run& r : runs) {
    REQUIRE(r.sim.wait(std::chrono::milliseconds(60000)) == 0);
    REQUIRE(r.logger.wait(std::chrono::milliseconds(10000)) == 0);
  }
  const int64_t last_tick[] = {50, 3000};
  for (int i = 0; i < 2; ++i) {
    const Run& r = runs[static_cast<std::size_t>(i)];
    const RunLog log = read_run_log(r.log);
    INFO(r.id);
    CHECK(log.run_ids_seen == std::vector<std::string>{r.id});
    REQUIRE_FALSE(log.world_states.empty());
    CHECK(log.world_states.back().tick == last_tick[i]);
    bool run_end = false;
    for (const event_t& e : log.events) run_end = run_end || e.kind == event_t::KIND_RUN_END;
    CHECK(run_end);
  }
}

TEST_CASE("a ship name with regular-expression characters is refused with exit 2, never a crash",
          "[integration][hostile]") {
  // The subscription itself is regex-safe (tests/common/lcm_guard_test.cpp);
  // the process refuses such names before it subscribes, like the scenario
  // checker does (LCM compiled 'a(b' as a regex and segfaulted).
  const std::string dir = fresh_run_dir("hostile_regex");
  const std::string url = unique_lcm_url();
  for (const std::string ship : {"a(b", "x[", "own.*", "c\\"}) {
    const std::string out = dir + "/autonomy.log";
    ChildProcess a({bin("autonomy_process"), "--ship", ship, "--run-id", "regex", "--lcm-url", url}, out);
    INFO("ship '" << ship << "'");
    CHECK(a.wait(std::chrono::milliseconds(10000)) == 2);
    CHECK_THAT(read_file(out), Catch::Contains("--ship"));
  }
}

TEST_CASE("a bus port held by another socket: every process says so and exits non-zero, never a crash",
          "[integration][hostile]") {
  // A plain UDP socket (no SO_REUSEADDR) on the URL's port: LCM's receive
  // socket cannot bind it. LCM 1.3 then hands back a subscription with
  // nothing inside, which crashed the logger (SIGSEGV) before.
  const std::string url = unique_lcm_url();
  const int port = std::stoi(url.substr(url.rfind(':') + 1));
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  REQUIRE(bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0);
  const std::string dir = fresh_run_dir("hostile_port_taken");
  const std::vector<std::pair<std::string, std::vector<std::string>>> programs{
      {"logger", {bin("helmsman_logger"), "--output", dir + "/run.lcmlog", "--lcm-url", url, "--quiet"}},
      {"autonomy", {bin("autonomy_process"), "--ship", "own", "--run-id", "taken", "--lcm-url", url}},
      {"sim", {bin("sim_process"), "--scenario", source("scenarios/evaluation/case_5_1_02_approach.yaml"),
               "--run-id", "taken", "--lcm-url", url, "--no-autonomy"}},
      {"view", {bin("helmsman_view"), "--lcm-url", url, "--port", "0"}}};
  for (const auto& [name, argv] : programs) {
    const std::string out = dir + "/" + name + ".log";
    ChildProcess p(argv, out);
    const int rc = p.wait(std::chrono::milliseconds(20000));
    INFO(name << " exit " << rc << ", said: " << read_file(out));
    CHECK(rc > 0);
    CHECK(rc < 128);  // not killed by a signal
    CHECK_THAT(read_file(out), Catch::Contains("choose another port in --lcm-url"));
  }
  close(fd);
}
