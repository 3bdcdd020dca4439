// helmsman_view's state and page commands, without a browser: what the page
// is sent for given bus messages, and which control messages its commands become.
#include "tools/lib/control_messages.h"
#include "tools/view/page_commands.h"
#include "tools/view/view_state.h"

#include "helmsman/control_handover_t.hpp"
#include "helmsman/event_t.hpp"
#include "helmsman/planner_debug_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/task_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace helmsman;

namespace {

template <typename T>
std::vector<uint8_t> bytes_of(const T& m) {
  std::vector<uint8_t> b(static_cast<size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

world_state_t world(const std::string& run_id, int64_t tick, double x_m, bool paused = false) {
  world_state_t w{};
  w.run_id = run_id;
  w.tick = tick;
  w.utime = tick * 100000;
  w.paused = paused;
  ship_state_t s{};
  s.name = "alpha";
  s.vessel_class = "coaster";
  s.x_m = x_m;
  s.y_m = -200.0;
  s.length_m = 40;
  s.beam_m = 8;
  w.ships.push_back(s);
  w.num_ships = 1;
  return w;
}

bool feed(view::ViewState& v, const std::string& channel, const std::vector<uint8_t>& b) {
  return v.on_message(channel, b.data(), static_cast<int>(b.size()));
}

}  // namespace

TEST_CASE("view state: world states of the run, trails, paused flag, bad messages", "[view]") {
  view::ViewConfig cfg;
  cfg.trail_spacing_s = 1.0;
  view::ViewState v(cfg);

  SECTION("adopts the first run seen and ignores others") {
    REQUIRE(feed(v, "WORLD_STATE", bytes_of(world("r1", 0, -2700.0))));
    CHECK(v.run_id() == "r1");
    CHECK_FALSE(feed(v, "WORLD_STATE", bytes_of(world("r2", 5, 0.0))));
    CHECK(v.tick() == 0);
    const std::string json = v.state_json();
    CHECK(json.find("\"x_m\":-2700.00") != std::string::npos);
    CHECK(json.find("\"paused\":false") != std::string::npos);
    CHECK(json.find("\"course_deg\":90.0") != std::string::npos);  // heading 0 = east = course 090
  }
  SECTION("a message that does not decode is counted and dropped") {
    std::vector<uint8_t> b = bytes_of(world("r1", 3, 1.0));
    b.resize(b.size() / 2);
    CHECK_FALSE(feed(v, "WORLD_STATE", b));
    CHECK(v.bad_messages() == 1);
    CHECK_FALSE(v.has_world());
    std::vector<uint8_t> garbage(7, 0xAB);
    CHECK_FALSE(feed(v, "EVENTS", garbage));
    CHECK(v.bad_messages() == 2);
  }
  SECTION("a resent tick only updates the paused flag; trail points every trail_spacing_s") {
    for (int k = 0; k <= 30; ++k) REQUIRE(feed(v, "WORLD_STATE", bytes_of(world("r1", k, k * 1.0))));
    REQUIRE(feed(v, "WORLD_STATE", bytes_of(world("r1", 30, 999.0, true))));
    const std::string json = v.state_json();
    CHECK(json.find("\"tick\":30") != std::string::npos);
    CHECK(json.find("\"paused\":true") != std::string::npos);
    CHECK(json.find("\"x_m\":30.00") != std::string::npos);  // the resend's position is not taken
    CHECK(json.find("\"trail\":[[0.0,-200.0],[10.0,-200.0],[20.0,-200.0],[30.0,-200.0]]") != std::string::npos);
  }
  SECTION("a jump back (replay seek) restarts the trails") {
    for (int k = 0; k <= 30; ++k) REQUIRE(feed(v, "WORLD_STATE", bytes_of(world("r1", k, k * 1.0))));
    REQUIRE(feed(v, "WORLD_STATE", bytes_of(world("r1", 5, 5.0))));
    CHECK(v.state_json().find("\"trail\":[[5.0,-200.0]]") != std::string::npos);
  }
}

TEST_CASE("page commands become the control messages helmsman_ctl sends", "[view]") {
  SECTION("manual order: nautical course to world heading") {
    const auto r = view::page_command(R"({"cmd":"manual","ship":"bravo","course_deg":180,"speed_mps":6})", "r1");
    REQUIRE(r.ok);
    REQUIRE(r.messages.size() == 1);
    CHECK(r.messages[0].channel == "CONTROL_HANDOVER");
    control_handover_t h{};
    REQUIRE(h.decode(r.messages[0].bytes.data(), 0, static_cast<int>(r.messages[0].bytes.size())) > 0);
    CHECK(h.run_id == "r1");
    CHECK(h.ship == "bravo");
    CHECK(h.mode == ship_state_t::CONTROL_MANUAL);
    CHECK(h.course_rad == Approx(-M_PI / 2));
    CHECK(h.speed_mps == 6.0);
    CHECK(h.sender == "helmsman_view");  // so that the simulator's answer names the view
    CHECK(h.request_id > 0);
  }
  SECTION("take keeps the course (NaN), goal is a move-to task on TASK_<ship>") {
    auto r = view::page_command(R"({"cmd":"take","ship":"alpha"})", "r1");
    REQUIRE(r.ok);
    control_handover_t h{};
    h.decode(r.messages[0].bytes.data(), 0, static_cast<int>(r.messages[0].bytes.size()));
    CHECK(std::isnan(h.course_rad));
    r = view::page_command(R"({"cmd":"goal","ship":"alpha","x_m":100,"y_m":-50})", "r1");
    REQUIRE(r.ok);
    CHECK(r.messages[0].channel == "TASK_alpha");
    task_t t{};
    t.decode(r.messages[0].bytes.data(), 0, static_cast<int>(r.messages[0].bytes.size()));
    CHECK(t.kind == task_t::KIND_MOVE_TO);
    CHECK(t.x_m == std::vector<double>{100.0});
    CHECK(t.sender == "helmsman_view");
  }
  SECTION("clock and seek on SIM_CONTROL") {
    const auto r = view::page_command(R"({"cmd":"seek","t_s":12.5})", "r1");
    REQUIRE(r.ok);
    sim_control_t sc{};
    sc.decode(r.messages[0].bytes.data(), 0, static_cast<int>(r.messages[0].bytes.size()));
    CHECK(sc.action == sim_control_t::ACTION_SEEK);
    CHECK(sc.utime == 12500000);
  }
  SECTION("bad commands name the field") {
    CHECK(view::page_command("not json", "r1").error.find("not a JSON object") != std::string::npos);
    CHECK(view::page_command(R"({"cmd":"fly"})", "r1").error.find("'cmd'") != std::string::npos);
    CHECK(view::page_command(R"({"cmd":"manual","ship":"a","course_deg":400,"speed_mps":1})", "r1").error.find(
              "'course_deg'") != std::string::npos);
    CHECK(view::page_command(R"({"cmd":"speed","factor":"x"})", "r1").error.find("'factor'") != std::string::npos);
    CHECK(view::page_command(R"({"cmd":"step","steps":0})", "r1").error.find("'steps'") != std::string::npos);
  }
}

TEST_CASE("view state: situations from the planner debug, else from the situation events", "[view]") {
  view::ViewState v(view::ViewConfig{});
  REQUIRE(feed(v, "WORLD_STATE", bytes_of(world("r1", 10, 0.0))));
  event_t start{};
  start.run_id = "r1";
  start.utime = 1000000;
  start.kind = event_t::KIND_SITUATION_START;
  start.ship = "alpha";
  start.other = "bravo";
  start.rule = "rule14";
  REQUIRE(feed(v, "EVENTS", bytes_of(start)));
  CHECK(v.state_json().find(R"("situations":{"alpha":[{"rule":"rule14","other":"bravo","role":"none"}]})") !=
        std::string::npos);

  planner_debug_t d{};
  d.run_id = "r1";
  d.ship = "alpha";
  d.utime = 1000000;
  situation_t s{};
  s.rule = "rule15";
  s.other_ship = "charlie";
  s.role = situation_t::ROLE_GIVE_WAY;
  d.situations.push_back(s);
  d.num_situations = 1;
  plan_node_t n{};
  n.parent = -1;
  n.x_m = 5.0;
  n.y_m = 6.0;
  n.chosen = true;
  d.nodes.push_back(n);
  d.num_nodes = 1;
  REQUIRE(feed(v, "PLANNER_DEBUG_alpha", bytes_of(d)));
  const std::string json = v.state_json();
  CHECK(json.find(R"("situations":{"alpha":[{"rule":"rule15","other":"charlie","role":"give_way"}]})") !=
        std::string::npos);
  CHECK(json.find(R"("plans":{"alpha":[[5.0,6.0]]})") != std::string::npos);

  start.kind = event_t::KIND_SITUATION_END;
  REQUIRE(feed(v, "EVENTS", bytes_of(start)));
  CHECK(v.state_json().find(R"("kind":"situation_end")") != std::string::npos);
}
