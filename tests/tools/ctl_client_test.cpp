// helmsman_ctl's reading of the simulator's answers and status.
#include "common/control_ack.h"
#include "common/messages.h"
#include "tools/lib/control_messages.h"
#include "tools/lib/ctl_client.h"

#include "log_fixture.h"

#include "helmsman/ship_state_t.hpp"

#include <catch2/catch.hpp>

using namespace helmsman;

namespace {

event_t answer_event(int8_t kind, const std::string& sender, const std::string& text, const std::string& ship = "") {
  return test::make_event("r1", kind, 0, ship, sender, 0.0, 0.0, text);
}

}  // namespace

TEST_CASE("control answers: written and read back, matched to their request", "[tools][ctl]") {
  const std::string text = format_control_ack_text("handover", 123456789012345, "unknown ship 'zulu'");
  CHECK(text == "handover request 123456789012345: unknown ship 'zulu'");
  const event_t e = answer_event(event_t::KIND_CONTROL_REJECTED, "helmsman_ctl", text, "zulu");
  const auto a = parse_control_ack(e);
  REQUIRE(a);
  CHECK_FALSE(a->accepted);
  CHECK(a->action == "handover");
  CHECK(a->request_id == 123456789012345);
  CHECK(a->sender == "helmsman_ctl");
  CHECK(a->detail == "unknown ship 'zulu'");
  CHECK(describe_control_ack(*a) == "rejected: handover zulu: unknown ship 'zulu'");

  SECTION("only the answer to this run, sender and request id") {
    CHECK(answer_to(e, "r1", "helmsman_ctl", 123456789012345));
    CHECK_FALSE(answer_to(e, "r2", "helmsman_ctl", 123456789012345));
    CHECK_FALSE(answer_to(e, "r1", "helmsman_view", 123456789012345));
    CHECK_FALSE(answer_to(e, "r1", "helmsman_ctl", 123456789012346));
  }
  SECTION("other events and malformed texts are no answers") {
    CHECK_FALSE(parse_control_ack(answer_event(event_t::KIND_INFO, "x", text)));
    for (const char* bad : {"", "pause", "pause request : x", "pause request 12", "pause request x1: y",
                            " request 5: y", "two words request 5: y"})
      CHECK_FALSE(parse_control_ack(answer_event(event_t::KIND_CONTROL_ACCEPTED, "x", bad)));
    // A detail may hold anything, also ": " and "request".
    const auto odd = parse_control_ack(
        answer_event(event_t::KIND_CONTROL_ACCEPTED, "x", "task request 0: move to (1, 2): request 9: fine"));
    REQUIRE(odd);
    CHECK(odd->request_id == 0);
    CHECK(odd->detail == "move to (1, 2): request 9: fine");
  }
  SECTION("every message a front end stamps gets a fresh id > 0 and its sender") {
    sim_control_t sc = make_sim_control("r1", sim_control_t::ACTION_PAUSE);
    CHECK(sc.request_id == 0);
    CHECK(sc.sender.empty());
    const int64_t id1 = stamp_request(sc, kCtlSender);
    const int64_t id2 = stamp_request(sc, kCtlSender);
    CHECK(id1 > 0);
    CHECK(id2 > 0);
    CHECK(id1 != id2);
    CHECK(sc.sender == "helmsman_ctl");
    CHECK(sc.request_id == id2);
  }
}

TEST_CASE("status: tick, sim time, clock, and a row per ship", "[tools][ctl]") {
  sim_status_t st{};
  st.run_id = "r1";
  st.tick = 412;
  st.utime = 41200000;
  st.clock_mode = sim_status_t::CLOCK_MODE_REALTIME;
  st.phase = sim_status_t::PHASE_RUNNING;
  st.speed_factor = 2.0;
  ship_status_t a{};
  a.name = "alpha";
  a.control_mode = ship_state_t::CONTROL_AUTONOMOUS;
  a.task = to_message(Task{TaskKind::move_to, {{1500, 200}}}, "alpha", "r1", 0);
  a.lag_ticks = 1;
  a.max_lag_ticks = 3;
  ship_status_t b{};
  b.name = "trainee";
  b.control_mode = ship_state_t::CONTROL_MANUAL;
  b.task = to_message(Task{}, "trainee", "r1", 0);
  b.lag_ticks = -1;
  b.max_lag_ticks = -1;
  ship_status_t c{};
  c.name = "echo";
  c.control_mode = ship_state_t::CONTROL_AUTONOMOUS;
  c.collided = true;
  Task shuttle{TaskKind::shuttle, {{0, 0}, {900.04, -5}}};
  shuttle.dwell_s = 30;
  c.task = to_message(shuttle, "echo", "r1", 0);
  c.task_done = true;
  c.lag_ticks = 0;
  c.max_lag_ticks = 0;
  st.ships = {a, b, c};
  st.num_ships = 3;
  CHECK(format_status(st) ==
        "run r1: tick 412, sim time 41.2 s, clock real time x2, running\n"
        "ship     control                task                                             lag [ticks]\n"
        "alpha    autonomous             move to (1500, 200)                              1 (max 3)\n"
        "trainee  manual                 none                                             -\n"
        "echo     autonomous (collided)  shuttle (0, 0) <-> (900, -5), dwell 30 s (done)  0 (max 0)\n");
  st.paused = true;
  CHECK(describe_clock(st) == "real time x2, paused");
  st.clock_mode = sim_status_t::CLOCK_MODE_LOCKSTEP;
  CHECK(describe_clock(st) == "lock-step, paused");
  st.phase = sim_status_t::PHASE_STARTING;
  CHECK(describe_clock(st) == "lock-step, starting (waiting for the autonomy processes)");
  st.phase = sim_status_t::PHASE_FINISHED;
  CHECK(describe_clock(st) == "lock-step, ended");
}
