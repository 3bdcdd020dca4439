// The simulator over real LCM (udpm loopback, a port of its own): startup on
// a READY heartbeat, lock-step with a stand-in autonomy answering every
// world state, the end of the run, and the same result as stepping directly;
// the sim's routes drop a command or task whose ship is not its channel's.
#include "message_bytes.h"
#include "sim_fixture.h"
#include "sim_process/sim_channels.h"
#include "sim_process/sim_lcm.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <map>
#include <random>
#include <thread>

using namespace helmsman;
using namespace helmsman::test;

namespace {

std::string unique_url() {
  std::random_device rd;
  const int port = 20000 + static_cast<int>(rd() % 10000);
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

Scenario lcm_scenario() {
  Scenario sc = open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous),
                            make_ship("charlie", {0, 300}, 0.5, 4.0, ControlMode::course_keeping)});
  sc.run.duration_s = 3.0;  // 30 ticks
  sc.run.startup_timeout_s = 20.0;
  return sc;
}

command_t answer(const world_state_t& ws) {
  const ship_state_t& s = ws.ships[0];
  return make_command("alpha", ws.tick, 8.0, 0.5, s.heading_rad + 0.3, 0.05);
}

// Stand-in autonomy process for ship alpha.
struct FakeAutonomy {
  explicit FakeAutonomy(lcm::LCM& l) : lcm(l) {}
  lcm::LCM& lcm;
  std::map<int64_t, world_state_t> states;  // by tick
  int64_t answered = 0;
  bool run_end = false;
  bool seen_scenario = false;

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const world_state_t* m) {
    if (m->run_id != "run1") return;
    states[m->tick] = *m;
    const command_t c = answer(*m);
    lcm.publish(std::string(sim_channels::kCommandPrefix) + "alpha", &c);
    ++answered;
  }
  void on_event(const lcm::ReceiveBuffer*, const std::string&, const event_t* m) {
    if (m->kind == event_t::KIND_RUN_END) run_end = true;
  }
  void on_scenario(const lcm::ReceiveBuffer*, const std::string&, const scenario_t* m) {
    seen_scenario = seen_scenario || (m->run_id == "run1" && m->num_ships == 2);
  }
  void send_ready() {
    heartbeat_t hb;
    hb.run_id = "run1";
    hb.process = "autonomy_process";
    hb.ship = "alpha";
    hb.state = heartbeat_t::STATE_READY;
    lcm.publish(sim_channels::kHeartbeat, &hb);
  }
};

}  // namespace

TEST_CASE("sim over LCM: lock-step with an autonomy, same states as direct stepping", "[sim][lcm]") {
  const std::string url = unique_url();
  lcm::LCM sim_lcm(url);
  lcm::LCM auto_lcm(url);
  if (!sim_lcm.good() || !auto_lcm.good()) {
    WARN("LCM udpm loopback unavailable here (" << url << "); test not run");
    return;
  }
  LcmSimBus bus(sim_lcm);
  Simulator sim(lcm_scenario(), test_config(), bus);
  SimLcmInputs inputs(sim_lcm, sim);

  FakeAutonomy fake(auto_lcm);
  // subscribeFunction: see sim_lcm.cpp on member subscriptions under -fsanitize=vptr.
  auto_lcm.subscribeFunction(
      sim_channels::kWorldState,
      +[](const lcm::ReceiveBuffer* b, const std::string& c, const world_state_t* m, FakeAutonomy* f) {
        f->on_state(b, c, m);
      },
      &fake);
  auto_lcm.subscribeFunction(
      sim_channels::kEvents,
      +[](const lcm::ReceiveBuffer* b, const std::string& c, const event_t* m, FakeAutonomy* f) { f->on_event(b, c, m); },
      &fake);
  auto_lcm.subscribeFunction(
      sim_channels::kScenario,
      +[](const lcm::ReceiveBuffer* b, const std::string& c, const scenario_t* m, FakeAutonomy* f) {
        f->on_scenario(b, c, m);
      },
      &fake);

  std::atomic<bool> abort{false};
  std::thread sim_thread([&] { run_sim_loop(sim_lcm, sim, [&] { return abort.load(); }); });
  // Safety net only (never part of what is asserted): give up after 30 s.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  auto last_ready = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  while (!fake.run_end && std::chrono::steady_clock::now() < deadline) {
    if (fake.states.empty() && std::chrono::steady_clock::now() - last_ready > std::chrono::milliseconds(200)) {
      fake.send_ready();  // until tick 0 arrives (UDP may drop one)
      last_ready = std::chrono::steady_clock::now();
    }
    auto_lcm.handleTimeout(20);
  }
  abort = true;
  sim_thread.join();

  CHECK(fake.run_end);
  CHECK(fake.seen_scenario);
  REQUIRE(sim.finished());
  CHECK(sim.end_reason().find("duration") != std::string::npos);
  CHECK(sim.tick() == 30);
  REQUIRE(fake.states.count(30) == 1);

  // The same commands stepped directly give bit-identical states.
  RecordingBus rec;
  Simulator direct(lcm_scenario(), test_config(), rec);
  direct.start();
  for (int k = 0; k < 30; ++k) {
    direct.on_command(answer(rec.states.back()));
    direct.step();
  }
  const world_state_t& a = fake.states.at(30);
  const world_state_t& b = rec.states.back();
  REQUIRE(a.num_ships == b.num_ships);
  for (int i = 0; i < a.num_ships; ++i) {
    CHECK(a.ships[i].x_m == b.ships[i].x_m);
    CHECK(a.ships[i].y_m == b.ships[i].y_m);
    CHECK(a.ships[i].heading_rad == b.ships[i].heading_rad);
    CHECK(a.ships[i].speed_mps == b.ships[i].speed_mps);
  }
  CHECK(a.ships[0].speed_mps == Approx(5.0 + 30 * 0.05));  // the autonomy's commands were followed
}

TEST_CASE("sim routes: a command or task naming another ship than its channel is dropped and reported",
          "[sim][lcm][guard]") {
  RecordingBus bus;
  SimConfig cfg = test_config();
  cfg.run_id = "run1";
  Simulator sim(lcm_scenario(), cfg, bus);
  MessageGuard guard = make_sim_guard(sim);
  add_sim_routes(guard, sim);
  sim.start();
  const auto warnings_naming = [&](const std::string& what) {
    int n = 0;
    for (const event_t& e : bus.events)
      if (e.kind == event_t::KIND_WARNING && e.text.find(what) != std::string::npos) ++n;
    return n;
  };

  // alpha's command sent on charlie's channel: not used for either ship.
  const Bytes misaddressed = encode_bytes(make_command("alpha", sim.tick(), 8.0, 0.5, 0.3, 0.05));
  CHECK_FALSE(guard.handle("COMMAND_charlie", misaddressed.data(), misaddressed.size()));
  CHECK(guard.dropped("COMMAND_charlie") == 1);
  CHECK_FALSE(sim.commands_complete());
  CHECK(warnings_naming("command_t: ship 'alpha' is not the ship of channel COMMAND_charlie") == 1);
  // A channel that is only the prefix names no ship at all.
  CHECK_FALSE(guard.handle("COMMAND_", misaddressed.data(), misaddressed.size()));
  CHECK_FALSE(sim.commands_complete());

  // The same command on its own channel steers alpha.
  CHECK(guard.handle("COMMAND_alpha", misaddressed.data(), misaddressed.size()));
  CHECK(sim.commands_complete());
  sim.step();
  CHECK(bus.states.back().ships[0].speed_mps == Approx(5.0 + 0.05));

  // A task for charlie on alpha's channel is dropped before the sim answers it.
  task_t task{};
  task.run_id = "run1";
  task.ship = "charlie";
  task.kind = task_t::KIND_MOVE_TO;
  task.num_points = 1;
  task.x_m = {100.0};
  task.y_m = {0.0};
  task.sender = "test";
  const Bytes task_bytes = encode_bytes(task);
  const std::size_t events_before = bus.events.size();
  CHECK_FALSE(guard.handle("TASK_alpha", task_bytes.data(), task_bytes.size()));
  CHECK(guard.dropped("TASK_alpha") == 1);
  CHECK(warnings_naming("task_t: ship 'charlie' is not the ship of channel TASK_alpha") == 1);
  CHECK(bus.events.size() == events_before + 1);  // the warning only: no control answer
}
