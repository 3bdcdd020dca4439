// Seeded property test over real messages: mutated and random bytes thrown
// at every process's guarded handlers (the same MessageGuard routes the
// processes subscribe: Simulator, AutonomyApp, BusLogger) and at the log
// reader over mutated log files. The property: nothing crashes, nothing
// throws out of a handler, every message is either handled or dropped and
// counted, and the processes still work afterwards. CI runs it in the Release
// and in the ASan + UBSan build.
//
// HELMSMAN_FUZZ_SEED and HELMSMAN_FUZZ_MESSAGES override the seed and the
// number of messages per target (default 100000).
#include "autonomy_process/planner_params.h"
#include "autonomy_process/autonomy_app.h"
#include "common/lcm_guard.h"
#include "common/messages.h"
#include "common/scenario_loader.h"
#include "message_bytes.h"
#include "logger/bus_logger.h"
#include "sim_process/sim_lcm.h"
#include "sim_process/simulator.h"
#include "tools/lib/csv_export.h"
#include "tools/lib/run_log.h"
#include "tools/lib/run_summary.h"
#include "tools/lib/svg_plot.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace helmsman;
using namespace helmsman::test;

namespace {

uint64_t env_or(const char* name, uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}
uint64_t fuzz_seed() { return env_or("HELMSMAN_FUZZ_SEED", 20261217); }
int64_t fuzz_messages() { return static_cast<int64_t>(env_or("HELMSMAN_FUZZ_MESSAGES", 100000)); }

const char* kRunId = "fuzz";

// One autonomous ship with a goal across a crossing course keeper, a TSA,
// an island; hand-drawn navmesh around it (no CGAL).
const char* kScenarioYaml = R"YAML(
name: fuzz
map:
  area: {length_m: 2000, width_m: 2000}
  land:
    - [[200, 200], [400, 200], [400, 400], [200, 400]]
  navmesh:
    - [[-1000, -1000], [200, -1000], [200, 200], [-1000, 200]]
    - [[200, -1000], [400, -1000], [400, 200], [200, 200]]
    - [[400, -1000], [1000, -1000], [1000, 200], [400, 200]]
    - [[-1000, 200], [200, 200], [200, 400], [-1000, 400]]
    - [[400, 200], [1000, 200], [1000, 400], [400, 400]]
    - [[-1000, 400], [200, 400], [200, 1000], [-1000, 1000]]
    - [[200, 400], [400, 400], [400, 1000], [200, 1000]]
    - [[400, 400], [1000, 400], [1000, 1000], [400, 1000]]
tsas:
  - {name: lane, center_m: [0, -500], angle_rad: 0, length_m: 1000, width_m: 300, separation_width_m: 50}
vessel_classes:
  coaster:
    type: power_driven
    length_m: 40
    beam_m: 8
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.3
    a_min_mps2: -0.4
    omega_max_radps: 0.06
ships:
  - {name: own, class: coaster, position_m: [-600, -300], heading_rad: 0, speed_mps: 5, control: autonomous, task: {goal: [600, 700]}}
  - {name: other, class: coaster, position_m: [0, -800], heading_rad: 1.5707963267948966, speed_mps: 5, control: course_keeping}
run:
  duration_s: 100000
  clock: lockstep
)YAML";

Scenario fuzz_scenario() { return load_scenario_from_string(kScenarioYaml, "fuzz scenario", with_planner_params({})); }

class RecordingBus : public SimBus {
 public:
  void publish(const scenario_t& m) override { scenario = m; }
  void publish(const world_state_t& m) override { world = m; }
  void publish(const event_t& m) override { events.push_back(m); }
  void publish(const heartbeat_t&) override {}
  std::optional<scenario_t> scenario;
  std::optional<world_state_t> world;
  std::vector<event_t> events;
};

struct Seed {
  std::string channel;
  Bytes bytes;
};

// Real messages of every type on their channels: from a simulator and an
// autonomy core running the fuzz scenario for a few ticks.
std::vector<Seed> real_messages() {
  RecordingBus bus;
  SimConfig cfg;
  cfg.run_id = kRunId;
  Simulator sim(fuzz_scenario(), cfg, bus);
  sim.start();
  AutonomyCore core("own", kRunId);
  core.on_scenario(to_message(sim.scenario(), kRunId, 0));
  std::vector<Seed> seeds;
  seeds.push_back({"SCENARIO", encode_bytes(to_message(sim.scenario(), kRunId, 0))});
  for (int k = 0; k < 30; ++k) {
    const world_state_t ws = sim.world_state(false);
    const AutonomyOutputs out = core.on_world_state(ws);
    if (k % 10 == 0) seeds.push_back({"WORLD_STATE", encode_bytes(ws)});
    if (out.command) {
      sim.on_command(*out.command);
      if (k % 10 == 0) seeds.push_back({"COMMAND_own", encode_bytes(*out.command)});
    }
    if (out.route) seeds.push_back({"ROUTE_own", encode_bytes(*out.route)});
    if (out.debug && k % 10 == 0) seeds.push_back({"PLANNER_DEBUG_own", encode_bytes(*out.debug)});
    for (const event_t& e : out.events) seeds.push_back({"EVENTS", encode_bytes(e)});
    sim.step();
  }
  for (const event_t& e : bus.events) seeds.push_back({"EVENTS", encode_bytes(e)});
  event_t end{};
  end.run_id = kRunId;
  end.kind = event_t::KIND_RUN_END;
  end.source = "sim_process";
  seeds.push_back({"EVENTS", encode_bytes(end)});
  Task t;
  t.kind = TaskKind::waypoints;
  t.points_m = {Vec2(100, -200), Vec2(-300, 600)};
  seeds.push_back({"TASK_own", encode_bytes(to_message(t, "own", kRunId, 0))});
  for (int8_t action = 0; action <= sim_control_t::ACTION_REMOVE_SHIP; ++action) {
    sim_control_t c{};
    c.run_id = kRunId;
    c.action = action;
    c.steps = 3;
    c.speed_factor = 2.0;
    c.ship = "other";
    seeds.push_back({"SIM_CONTROL", encode_bytes(c)});
  }
  control_handover_t h{};
  h.run_id = kRunId;
  h.ship = "own";
  h.mode = ship_state_t::CONTROL_MANUAL;
  h.course_rad = 1.0;
  h.speed_mps = 4.0;
  seeds.push_back({"CONTROL_HANDOVER", encode_bytes(h)});
  heartbeat_t hb{};
  hb.run_id = kRunId;
  hb.process = "autonomy_process";
  hb.ship = "own";
  hb.state = heartbeat_t::STATE_RUNNING;
  seeds.push_back({"HEARTBEAT", encode_bytes(hb)});
  return seeds;
}

// Mutations of a real message: bit flips, random bytes, truncation,
// extension, length fields set to 0 / -1 / huge, splices, random buffers.
class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  uint8_t byte() { return static_cast<uint8_t>(rng_()); }

  Bytes mutate(const Bytes& seed, const Bytes& other) {
    Bytes b = seed;
    const int rounds = 1 + static_cast<int>(pick(3));
    for (int r = 0; r < rounds; ++r) {
      // Mostly past the type hash (8 bytes), or nothing would decode at all.
      auto offset = [&]() -> std::size_t {
        if (b.empty()) return 0;
        if (b.size() > 8 && pick(5) != 0) return 8 + pick(b.size() - 8);
        return pick(b.size());
      };
      switch (pick(9)) {
        case 0:
          if (!b.empty()) b[offset()] ^= static_cast<uint8_t>(1u << pick(8));
          break;
        case 1:
          if (!b.empty()) b[offset()] = byte();
          break;
        case 2:
          b.resize(pick(b.size() + 1));
          break;
        case 3:
          for (std::size_t n = 1 + pick(16); n > 0; --n) b.push_back(byte());
          break;
        case 4:
        case 5: {  // a 32-bit length field (strings, counts) at a random place
          static const int64_t kValues[] = {0, -1, 1, 2, INT32_MAX, INT32_MIN, 1000000, 65536, 100000000};
          int64_t v = kValues[pick(sizeof kValues / sizeof kValues[0])];
          if (pick(4) == 0) v = static_cast<int64_t>(b.size()) - static_cast<int64_t>(pick(40));
          const std::size_t at = b.size() >= 4 ? (pick(3) == 0 ? 16 : offset()) : 0;
          for (int i = 0; i < 4 && at + static_cast<std::size_t>(i) < b.size(); ++i)
            b[at + static_cast<std::size_t>(i)] = static_cast<uint8_t>(static_cast<uint32_t>(v) >> (24 - 8 * i));
          break;
        }
        case 6: {  // a double set to NaN / inf / huge
          static const double kValues[] = {std::numeric_limits<double>::quiet_NaN(),
                                           std::numeric_limits<double>::infinity(), -1e300, 1e300, 5e-324};
          const double v = kValues[pick(5)];
          uint64_t u = 0;
          std::memcpy(&u, &v, 8);
          const std::size_t at = offset();
          for (int i = 0; i < 8 && at + static_cast<std::size_t>(i) < b.size(); ++i)
            b[at + static_cast<std::size_t>(i)] = static_cast<uint8_t>(u >> (56 - 8 * i));
          break;
        }
        case 7: {  // splice: the head of this message, the tail of another
          const std::size_t cut = pick(b.size() + 1);
          const std::size_t from = pick(other.size() + 1);
          b.resize(cut);
          b.insert(b.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
          break;
        }
        default: {  // random buffer, sometimes with the right type hash
          Bytes r(pick(200));
          for (uint8_t& x : r) x = byte();
          if (r.size() >= 8 && seed.size() >= 8 && pick(2) == 0) std::copy(seed.begin(), seed.begin() + 8, r.begin());
          b = std::move(r);
        }
      }
    }
    return b;
  }

 private:
  std::mt19937_64 rng_;
};

// Throws `count` mutated messages of `seeds` at handle(channel, bytes); every
// 8th message is left intact so that state keeps moving. Returns how many
// were handled (the rest must have been dropped).
template <class Handle, class Between>
int64_t throw_at(const std::vector<Seed>& seeds, int64_t count, Mutator& mut, Handle&& handle, Between&& between) {
  int64_t handled = 0;
  for (int64_t i = 0; i < count; ++i) {
    const Seed& s = seeds[mut.pick(seeds.size())];
    const Seed& other = seeds[mut.pick(seeds.size())];
    const Bytes b = i % 8 == 0 ? s.bytes : mut.mutate(s.bytes, other.bytes);
    // Sometimes on the wrong channel: a message of one type where another is read.
    const std::string& channel = mut.pick(10) == 0 ? other.channel : s.channel;
    if (handle(channel, b)) ++handled;
    between(i);
  }
  return handled;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("helmsman_fuzz_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

}  // namespace

TEST_CASE("the simulator's guarded handlers survive mutated and random messages", "[fuzz][sim]") {
  const std::vector<Seed> seeds = real_messages();
  Mutator mut(fuzz_seed());
  const Scenario sc = fuzz_scenario();
  SimConfig cfg;
  cfg.run_id = kRunId;
  RecordingBus bus;
  auto sim = std::make_unique<Simulator>(sc, cfg, bus);
  auto guard = std::make_unique<MessageGuard>("sim_process", [](const std::string&, const std::string&) {});
  add_sim_routes(*guard, *sim);
  int64_t dropped = 0, handled = 0;
  auto fresh = [&] {
    dropped += guard->dropped();
    guard = std::make_unique<MessageGuard>("sim_process", [](const std::string&, const std::string&) {});
    bus.events.clear();
    sim = std::make_unique<Simulator>(sc, cfg, bus);
    add_sim_routes(*guard, *sim);
    sim->start();
  };
  fresh();
  const int64_t n = fuzz_messages();
  handled = throw_at(
      seeds, n, mut, [&](const std::string& ch, const Bytes& b) { return guard->handle(ch, b.data(), b.size()); },
      [&](int64_t i) {
        if (i % 16 == 0 && !sim->finished()) sim->step();  // the commands received are used
        if (i % 4000 == 3999 || sim->finished() || bus.events.size() > 10000) fresh();
      });
  dropped += guard->dropped();
  INFO("seed " << fuzz_seed() << ": " << handled << " handled, " << dropped << " dropped of " << n);
  CHECK(dropped > n / 4);
  CHECK(handled > n / 10);
  // Still a working simulator: a valid command for the current tick is used.
  fresh();
  command_t c{};
  c.run_id = kRunId;
  c.ship = "own";
  c.tick = sim->tick();
  c.v_target_mps = 3.0;
  c.a_mps2 = 0.3;
  c.psi_target_rad = 0.5;
  c.omega_radps = 0.06;
  const Bytes b = encode_bytes(c);
  REQUIRE(guard->handle("COMMAND_own", b.data(), b.size()));
  REQUIRE(sim->commands_complete());
}

TEST_CASE("the autonomy process's guarded handlers survive mutated and random messages", "[fuzz][autonomy]") {
  const std::vector<Seed> seeds = real_messages();
  Mutator mut(fuzz_seed() + 1);
  lcm::LCM lcm("memq://");  // in-process: what the app publishes stays here
  REQUIRE(lcm.good());
  AutonomyAppOptions opt;
  opt.ship = "own";
  opt.run_id = kRunId;
  opt.publish_debug = false;
  auto app = std::make_unique<AutonomyApp>(lcm, opt);
  const Bytes scenario = seeds.front().bytes;
  REQUIRE(seeds.front().channel == "SCENARIO");
  int64_t dropped = 0;
  int64_t apps = 0;
  auto fresh = [&](bool give_scenario) {
    dropped += app->guard().dropped();
    app.reset();
    while (lcm.handleTimeout(0) > 0) {
    }
    app = std::make_unique<AutonomyApp>(lcm, opt);
    ++apps;
    if (give_scenario) REQUIRE(app->guard().handle("SCENARIO", scenario.data(), scenario.size()));
  };
  fresh(true);
  const int64_t n = fuzz_messages();
  const int64_t handled = throw_at(
      seeds, n, mut,
      [&](const std::string& ch, const Bytes& b) { return app->guard().handle(ch, b.data(), b.size()); },
      [&](int64_t i) {
        if (i % 64 == 0)
          while (lcm.handleTimeout(0) > 0) {  // its own EVENTS and heartbeats come back through the guard
          }
        // A fresh app now and then; every other one gets a mutated scenario first.
        if (i % 5000 == 4999) fresh(apps % 2 == 0);
      });
  dropped += app->guard().dropped();
  INFO("seed " << fuzz_seed() + 1 << ": " << handled << " handled, " << dropped << " dropped of " << n);
  CHECK(dropped > n / 4);
  CHECK(handled > n / 10);
  // Still a working autonomy: a fresh app plans the real world state.
  fresh(true);
  int64_t replies = 0;
  struct Counter {
    static void on(const lcm::ReceiveBuffer*, const std::string&, int64_t* n) { ++*n; }
  };
  lcm::Subscription* sub = lcm.subscribeFunction("COMMAND_own", &Counter::on, &replies);
  for (const Seed& s : seeds)
    if (s.channel == "WORLD_STATE") {
      REQUIRE(app->guard().handle(s.channel, s.bytes.data(), s.bytes.size()));
      REQUIRE(app->plan_pending());  // handlers keep the newest state; planning is the loop's
      break;
    }
  while (lcm.handleTimeout(0) > 0) {
  }
  lcm.unsubscribe(sub);
  CHECK(replies == 1);
}

TEST_CASE("the logger survives mutated and random messages", "[fuzz][logger]") {
  const std::vector<Seed> seeds = real_messages();
  Mutator mut(fuzz_seed() + 2);
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  const std::string path = temp_path("logger.lcmlog");
  int64_t n = fuzz_messages();
  {
    BusLogger logger(lcm, path);
    logger.enable_acks(kRunId);
    throw_at(
        seeds, n, mut,
        [&](const std::string& ch, const Bytes& b) {
          lcm::ReceiveBuffer rb{};
          rb.data = const_cast<uint8_t*>(b.data());
          rb.data_size = static_cast<uint32_t>(b.size());
          logger.on_message(&rb, ch);
          return true;
        },
        [](int64_t) {});
    CHECK(logger.dropped() > 0);
    CHECK(logger.events_written() + logger.other_run_messages() + logger.scenario_copies_skipped() == n);
  }
  // The log of all that is readable, and holds the intact messages.
  const RunLog log = read_run_log(path, RunLogOptions{kRunId, true});
  CHECK(log.num_log_events > n / 2);
  CHECK(log.num_undecodable > 0);
  CHECK_FALSE(log.world_states.empty());
  std::filesystem::remove(path);
}

TEST_CASE("the log readers survive mutated log files", "[fuzz][log_reader]") {
  const std::vector<Seed> seeds = real_messages();
  Mutator mut(fuzz_seed() + 3);
  // A real log: the seeds in order, as the logger writes them.
  const std::string clean = temp_path("clean.lcmlog");
  {
    lcm::LCM lcm("memq://");
    BusLogger logger(lcm, clean);
    for (const Seed& s : seeds) {
      lcm::ReceiveBuffer rb{};
      rb.data = const_cast<uint8_t*>(s.bytes.data());
      rb.data_size = static_cast<uint32_t>(s.bytes.size());
      logger.on_message(&rb, s.channel);
    }
  }
  std::ifstream in(clean, std::ios::binary);
  const Bytes file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(read_run_log(clean).world_states.size() == 3);
  const std::string path = temp_path("mutated.lcmlog");
  // Messages per file: the seeds; files until fuzz_messages() events were read.
  const int64_t n = fuzz_messages();
  int64_t events = 0, files = 0, rejected = 0, skipped = 0;
  while (events < n) {
    Bytes f = file;
    // Mutate the file as a whole (event headers included) and the payloads.
    const int edits = 1 + static_cast<int>(mut.pick(8));
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = mut.pick(f.size());
      const std::size_t len = std::min(f.size() - at, 1 + mut.pick(300));
      const Bytes part(f.begin() + static_cast<std::ptrdiff_t>(at), f.begin() + static_cast<std::ptrdiff_t>(at + len));
      const Bytes m = mut.mutate(part, seeds[mut.pick(seeds.size())].bytes);
      f.erase(f.begin() + static_cast<std::ptrdiff_t>(at), f.begin() + static_cast<std::ptrdiff_t>(at + len));
      f.insert(f.begin() + static_cast<std::ptrdiff_t>(at), m.begin(), m.end());
    }
    if (mut.pick(10) == 0) f.resize(mut.pick(f.size() + 1));
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(f.size()));
    }
    ++files;
    try {
      const RunLog log = read_run_log(path);
      events += log.num_log_events;
      skipped += log.num_undecodable;
      // Everything a reader does with a run: summary, CSV.
      (void)format_summary(log);
      std::ostringstream csv;
      write_csv(log, csv);
      (void)read_warnings(log);
      if (files % 10 == 0) (void)render_svg(log, PlotOptions{});
    } catch (const LogReadError&) {
      ++rejected;  // nothing of a run left (or not a log any more): a clear error is right
      events += static_cast<int64_t>(seeds.size());
    }
  }
  INFO(files << " files, " << events << " events, " << rejected << " rejected, " << skipped << " events skipped");
  CHECK(rejected < files / 2);
  CHECK(skipped > 0);
  std::filesystem::remove(clean);
  std::filesystem::remove(path);
}
