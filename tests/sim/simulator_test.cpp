// The Simulator stepped directly, without LCM: lock-step commands, course
// keeping, collisions, environment changes, control messages, and the
// wall-clock driver poll() on a fake clock.
#include "sim_fixture.h"
#include "common/control_ack.h"
#include "common/lag_stats.h"
#include "common/messages.h"
#include "sim_process/simulator.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("lock-step: the commands for tick k produce tick k+1", "[sim][simulator]") {
  RecordingBus bus;
  Simulator sim(open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous)}), test_config(), bus);
  sim.start();
  REQUIRE(bus.states.size() == 1);
  CHECK(bus.states[0].tick == 0);
  CHECK(bus.states[0].utime == 0);
  CHECK(bus.states[0].ships[0].x_m == 0.0);
  CHECK_FALSE(sim.commands_complete());
  CHECK(sim.missing_commands() == std::vector<std::string>{"alpha"});

  SECTION("a command answering tick 0 completes it; tick 1 follows the command") {
    sim.on_command(make_command("alpha", 0, 10.0, 0.5, 1.0, 0.1));
    CHECK(sim.commands_complete());
    sim.step();
    REQUIRE(bus.states.size() == 2);
    const ship_state_t& s = bus.states[1].ships[0];
    CHECK(bus.states[1].tick == 1);
    CHECK(bus.states[1].utime == 100000);
    CHECK(s.speed_mps == Approx(5.05));
    CHECK(s.heading_rad == Approx(0.01));
    CHECK(s.turn_rate_radps == Approx(0.1));
    CHECK(s.x_m == Approx(0.1 * 5.025 * std::cos(0.005)));
    CHECK(s.y_m == Approx(0.1 * 5.025 * std::sin(0.005)));
    CHECK_FALSE(sim.commands_complete());  // now tick 1 is waited for
  }
  SECTION("a stale command (tick 0 while at tick 1) does not count and is not used") {
    sim.on_command(make_command("alpha", 0, 10.0, 0.5, 0.0, 0.1));
    sim.step();
    sim.on_command(make_command("alpha", 0, 0.0, 0.5, 0.0, 0.1));  // resend of tick 0, other values
    CHECK_FALSE(sim.commands_complete());
    sim.step();  // forced step: keeps the tick 0 command (accelerate)
    CHECK(bus.states.back().ships[0].speed_mps == Approx(5.1));
  }
  SECTION("the first command for a tick counts, duplicates do not replace it") {
    sim.on_command(make_command("alpha", 0, 10.0, 0.5, 0.0, 0.1));
    sim.on_command(make_command("alpha", 0, 0.0, 0.5, 0.0, 0.1));
    sim.step();
    CHECK(bus.states.back().ships[0].speed_mps == Approx(5.05));
  }
  SECTION("messages of another run, unknown ships and NaN commands are ignored") {
    sim.on_command(make_command("alpha", 0, 10.0, 0.5, 0.0, 0.1, "other_run"));
    CHECK_FALSE(sim.commands_complete());
    sim.on_command(make_command("ghost", 0, 10.0, 0.5, 0.0, 0.1));
    sim.on_command(make_command("alpha", 0, std::nan(""), 0.5, 0.0, 0.1));
    CHECK_FALSE(sim.commands_complete());
    CHECK(bus.events_of_kind(event_t::KIND_WARNING).size() == 2);
    sim.on_command(make_command("alpha", 0, std::nan(""), 0.5, 0.0, 0.1));  // warned once only
    CHECK(bus.events_of_kind(event_t::KIND_WARNING).size() == 2);
  }
  SECTION("before its first command an autonomous ship holds its initial course and speed") {
    sim.step();
    CHECK(bus.states.back().ships[0].speed_mps == 5.0);
    CHECK(bus.states.back().ships[0].x_m == Approx(0.5));
  }
}

TEST_CASE("course keeping and --no-autonomy ships move in a straight line", "[sim][simulator]") {
  RecordingBus bus;
  const double psi = 0.3;
  SECTION("course keeping") {
    Simulator sim(open_water({make_ship("a", {-100, 50}, psi, 5.0, ControlMode::course_keeping)}), test_config(),
                  bus);
    sim.start();
    CHECK(sim.commands_complete());  // nobody to wait for
    for (int k = 0; k < 100; ++k) sim.step();
    const ship_state_t& s = bus.states.back().ships[0];
    CHECK(bus.states.back().tick == 100);
    CHECK(s.x_m == Approx(-100 + 50.0 * std::cos(psi)));
    CHECK(s.y_m == Approx(50 + 50.0 * std::sin(psi)));
    CHECK(s.heading_rad == psi);
    CHECK(s.speed_mps == 5.0);
    CHECK(s.control_mode == ship_state_t::CONTROL_COURSE_KEEPING);
  }
  SECTION("--no-autonomy: autonomous ships keep course, an INFO event says so") {
    Simulator sim(open_water({make_ship("alpha", {0, 0}, psi, 4.0, ControlMode::autonomous)}), test_config(true),
                  bus);
    sim.start();
    const auto infos = bus.events_of_kind(event_t::KIND_INFO);
    REQUIRE(infos.size() == 1);
    CHECK(infos[0].text.find("alpha") != std::string::npos);
    CHECK(sim.commands_complete());
    sim.on_command(make_command("alpha", 0, 0.0, 0.5, 2.0, 0.1));  // no autonomy: commands do not steer
    for (int k = 0; k < 50; ++k) sim.step();
    CHECK(bus.states.back().ships[0].x_m == Approx(20.0 * std::cos(psi)));
    CHECK(bus.states.back().ships[0].heading_rad == psi);
    CHECK_FALSE(sim.end_condition());  // no autonomy: nobody can report a task done
  }
}

TEST_CASE("collided ships stop where they are and each pair is reported once", "[sim][simulator]") {
  RecordingBus bus;
  SECTION("two ships head-on") {
    // Bows 39.95 m apart, closing at 1 m per tick: 0.95 m gap at tick 39,
    // 0.05 m overlap at tick 40.
    Scenario sc = open_water({make_ship("a", {-29.975, 0}, 0.0, 5.0, ControlMode::course_keeping),
                              make_ship("b", {29.975, 0}, kPi, 5.0, ControlMode::course_keeping),
                              make_ship("c", {0, 500}, 0.0, 5.0, ControlMode::course_keeping)});
    sc.environment.current_mps = Vec2(0.3, 0.0);  // stopped ships must not drift either
    Simulator sim(sc, test_config(), bus);
    sim.start();
    int first_tick = -1;
    for (int k = 1; k <= 100; ++k) {
      sim.step();
      if (first_tick < 0 && !bus.events_of_kind(event_t::KIND_COLLISION).empty()) first_tick = k;
    }
    // The current moves both alike, so it does not change the closing speed.
    CHECK(first_tick == 40);
    const auto hits = bus.events_of_kind(event_t::KIND_COLLISION);
    REQUIRE(hits.size() == 1);
    CHECK(hits[0].ship == "a");
    CHECK(hits[0].other == "b");
    CHECK(hits[0].utime == 4000000);
    const world_state_t& at_hit = bus.states[40];
    const world_state_t& last = bus.states.back();
    for (int i = 0; i < 2; ++i) {
      CHECK(last.ships[i].collided);
      CHECK(last.ships[i].speed_mps == 0.0);
      CHECK(last.ships[i].x_m == at_hit.ships[i].x_m);
      CHECK(last.ships[i].y_m == at_hit.ships[i].y_m);
    }
    CHECK_FALSE(last.ships[2].collided);  // the bystander sails on
    CHECK(last.ships[2].x_m == Approx(100 * 0.1 * 5.3));
  }
  SECTION("running aground and leaving the area count as land") {
    Scenario sc = open_water({make_ship("a", {0, 0}, 0.0, 10.0, ControlMode::course_keeping),
                              make_ship("b", {1960, 500}, 0.0, 10.0, ControlMode::course_keeping)});
    sc.land.push_back({{50, -100}, {100, -100}, {100, 100}, {50, 100}});
    Simulator sim(sc, test_config(), bus);
    sim.start();
    for (int k = 0; k < 60; ++k) sim.step();
    const auto hits = bus.events_of_kind(event_t::KIND_COLLISION);
    REQUIRE(hits.size() == 2);
    // a: bow reaches x = 50 after 4 s; b: bow reaches 2000 after 3 s.
    CHECK(hits[0].ship == "b");
    CHECK(hits[0].other == "land");
    CHECK(hits[0].utime == 3000000);
    CHECK(hits[0].text.find("area") != std::string::npos);
    CHECK(hits[1].ship == "a");
    CHECK(hits[1].other == "land");
    CHECK(hits[1].utime == 4000000);
    CHECK(bus.states.back().ships[0].x_m == Approx(40.0));
    CHECK(bus.states.back().ships[0].collided);
  }
  SECTION("a ship ramming a stopped wreck is a new pair") {
    Scenario sc = open_water({make_ship("a", {0, 0}, 0.0, 10.0, ControlMode::course_keeping),
                              make_ship("b", {-100, 0}, 0.0, 10.0, ControlMode::course_keeping)});
    sc.land.push_back({{50, -100}, {100, -100}, {100, 100}, {50, 100}});
    Simulator sim(sc, test_config(), bus);
    sim.start();
    for (int k = 0; k < 200; ++k) sim.step();
    const auto hits = bus.events_of_kind(event_t::KIND_COLLISION);
    REQUIRE(hits.size() == 2);
    CHECK(hits[0].other == "land");
    CHECK(hits[1].ship == "a");
    CHECK(hits[1].other == "b");
  }
}

TEST_CASE("environment changes apply at the tick whose time reaches t_s", "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = open_water({make_ship("a", {0, 0}, 0.0, 0.0, ControlMode::course_keeping)});
  EnvironmentChange ch;
  ch.t_s = 1.0;
  ch.current_mps = Vec2(0.0, 2.0);
  ch.sight_ratio = 0.5;
  sc.environment_changes.push_back(ch);
  Simulator sim(sc, test_config(), bus);
  sim.start();
  for (int k = 0; k < 12; ++k) sim.step();
  CHECK(bus.states[9].environment.sight_ratio == 1.0);
  CHECK(bus.states[10].environment.sight_ratio == 0.5);
  CHECK(bus.states[10].environment.current_y_mps == 2.0);
  // Steps up to tick 10 use still water, 10 -> 11 -> 12 the new current.
  CHECK(bus.states[10].ships[0].y_m == 0.0);
  CHECK(bus.states[12].ships[0].y_m == Approx(0.4));
  CHECK(bus.events_of_kind(event_t::KIND_INFO).size() == 1);
}

TEST_CASE("control handover: manual, course keeping, back to autonomous", "[sim][simulator]") {
  RecordingBus bus;
  Simulator sim(open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous)}), test_config(), bus);
  sim.start();
  control_handover_t h{};
  h.run_id = "run1";
  h.ship = "alpha";
  SECTION("manual: the sim steers to the ordered course and speed within the limits") {
    h.mode = ship_state_t::CONTROL_MANUAL;
    h.course_rad = 1.0;
    h.speed_mps = 25.0;  // above v_max 10: clamped
    sim.on_handover(h);
    CHECK(bus.events_of_kind(event_t::KIND_CONTROL_CHANGED).size() == 1);
    CHECK(sim.commands_complete());  // a manual ship is not waited for
    for (int k = 0; k < 5; ++k) sim.step();
    CHECK(bus.states.back().ships[0].heading_rad == Approx(0.05));
    CHECK(bus.states.back().ships[0].speed_mps == Approx(5.25));
    CHECK(bus.states.back().ships[0].control_mode == ship_state_t::CONTROL_MANUAL);
    for (int k = 0; k < 200; ++k) sim.step();
    CHECK(bus.states.back().ships[0].heading_rad == Approx(1.0));
    CHECK(bus.states.back().ships[0].speed_mps == Approx(10.0));
  }
  SECTION("manual without an ordered course or speed (NaN) keeps the current ones") {
    h.mode = ship_state_t::CONTROL_MANUAL;
    h.course_rad = std::nan("");
    h.speed_mps = 7.0;
    sim.on_handover(h);
    for (int k = 0; k < 10; ++k) sim.step();
    CHECK(bus.states.back().ships[0].heading_rad == 0.0);
    CHECK(bus.states.back().ships[0].speed_mps == Approx(5.5));
    h.course_rad = -0.5;
    h.speed_mps = std::nan("");
    sim.on_handover(h);
    sim.step();
    CHECK(bus.states.back().ships[0].heading_rad == Approx(-0.01));
    CHECK(bus.states.back().ships[0].speed_mps == Approx(5.5));
  }
  SECTION("course keeping holds the course and speed of the moment") {
    sim.on_command(make_command("alpha", 0, 10.0, 0.5, 1.0, 0.1));
    for (int k = 0; k < 10; ++k) sim.step();  // turns and speeds up for 1 s (then keeps the last command)
    const double psi = bus.states.back().ships[0].heading_rad;
    const double v = bus.states.back().ships[0].speed_mps;
    h.mode = ship_state_t::CONTROL_COURSE_KEEPING;
    sim.on_handover(h);
    for (int k = 0; k < 10; ++k) sim.step();
    CHECK(bus.states.back().ships[0].heading_rad == psi);
    CHECK(bus.states.back().ships[0].speed_mps == v);
    SECTION("and back to autonomous: waited for again") {
      h.mode = ship_state_t::CONTROL_AUTONOMOUS;
      sim.on_handover(h);
      CHECK_FALSE(sim.commands_complete());
      sim.on_command(make_command("alpha", sim.tick(), 0.0, 0.5, psi, 0.1));
      CHECK(sim.commands_complete());
    }
  }
  SECTION("unknown ship or mode: rejected, nothing changes") {
    h.ship = "ghost";
    sim.on_handover(h);
    h.ship = "alpha";
    h.mode = 7;
    sim.on_handover(h);
    const auto rejected = bus.events_of_kind(event_t::KIND_CONTROL_REJECTED);
    REQUIRE(rejected.size() == 2);
    CHECK(parse_control_ack(rejected[0])->detail == "unknown ship 'ghost'");
    CHECK(parse_control_ack(rejected[1])->detail == "unknown mode 7");
    CHECK(sim.ships()[0].control == ControlMode::autonomous);
  }
}

TEST_CASE("SIM_CONTROL: remove a ship, stop", "[sim][simulator]") {
  RecordingBus bus;
  Simulator sim(open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous),
                            make_ship("bravo", {0, 100}, 0.0, 5.0, ControlMode::autonomous)}),
                test_config(), bus);
  sim.start();
  sim_control_t c{};
  c.run_id = "run1";
  SECTION("a removed ship leaves the world and is no longer waited for") {
    sim.on_command(make_command("alpha", 0, 5.0, 0.5, 0.0, 0.1));
    CHECK_FALSE(sim.commands_complete());
    c.action = sim_control_t::ACTION_REMOVE_SHIP;
    c.ship = "bravo";
    sim.on_sim_control(c);
    CHECK(bus.events_of_kind(event_t::KIND_SHIP_REMOVED).size() == 1);
    CHECK(sim.commands_complete());
    sim.step();
    CHECK(bus.states.back().num_ships == 1);
    CHECK(bus.states.back().ships[0].name == "alpha");
    CHECK(sim.scenario().ships.size() == 1);
  }
  SECTION("stop ends the run with RUN_END and a STOPPING heartbeat") {
    c.action = sim_control_t::ACTION_STOP;
    sim.on_sim_control(c);
    CHECK(sim.finished());
    const auto ends = bus.events_of_kind(event_t::KIND_RUN_END);
    REQUIRE(ends.size() == 1);
    CHECK(ends[0].text.find("SIM_CONTROL") != std::string::npos);
    CHECK(ends[0].text.find("final tick 0") != std::string::npos);
    CHECK(bus.heartbeats.back().state == heartbeat_t::STATE_STOPPING);
    sim.step();  // finished: nothing happens
    CHECK(bus.states.size() == 1);
  }
  SECTION("another run's stop is ignored") {
    c.action = sim_control_t::ACTION_STOP;
    c.run_id = "other";
    sim.on_sim_control(c);
    CHECK_FALSE(sim.finished());
  }
}

TEST_CASE("the run ends at the duration or when every autonomous ship is done", "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous),
                            make_ship("charlie", {0, 100}, 0.0, 5.0, ControlMode::course_keeping)});
  sc.run.duration_s = 1.0;
  event_t done;
  done.run_id = "run1";
  done.kind = event_t::KIND_TASK_DONE;
  done.source = "autonomy_process/alpha";
  done.ship = "alpha";
  SECTION("duration 1 s = 10 ticks") {
    Simulator sim(sc, test_config(), bus);
    CHECK(sim.final_tick() == 10);
    sim.start();
    for (int k = 0; k < 9; ++k) sim.step();
    CHECK_FALSE(sim.end_condition());
    sim.step();
    REQUIRE(sim.end_condition());
    CHECK(sim.end_condition()->find("duration") != std::string::npos);
  }
  SECTION("every autonomous ship reported its task done") {
    sc.run.duration_s = 100.0;
    Simulator sim(sc, test_config(), bus);
    sim.start();
    CHECK_FALSE(sim.end_condition());
    sim.on_event(done);
    REQUIRE(sim.end_condition());
    CHECK(sim.end_condition()->find("finished its task") != std::string::npos);
  }
  SECTION("not when stop_when_goals_reached is off") {
    sc.run.duration_s = 100.0;
    sc.run.stop_when_goals_reached = false;
    Simulator sim(sc, test_config(), bus);
    sim.start();
    sim.on_event(done);
    CHECK_FALSE(sim.end_condition());
  }
  SECTION("poll publishes RUN_END with the reason and the final tick") {
    Simulator sim(sc, test_config(true), bus);
    double t = 0.0;
    while (!sim.finished() && t < 10.0) t = std::max(sim.poll(t), t + 1e-3);
    REQUIRE(sim.finished());
    CHECK(sim.tick() == 10);
    const auto ends = bus.events_of_kind(event_t::KIND_RUN_END);
    REQUIRE(ends.size() == 1);
    CHECK(ends[0].text.find("final tick 10") != std::string::npos);
    CHECK(bus.heartbeats.back().state == heartbeat_t::STATE_STOPPING);
    REQUIRE(bus.order.size() >= 2);  // the STOPPING heartbeat, then the final status
    CHECK(bus.order[bus.order.size() - 2] == "HEARTBEAT");
    CHECK(bus.order.back() == "SIM_STATUS");
    CHECK(bus.statuses.back().phase == sim_status_t::PHASE_FINISHED);
  }
}

TEST_CASE("poll: startup wait, resend, waiting for a live autonomy (fake wall clock)", "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous),
                            make_ship("bravo", {0, 100}, 0.0, 5.0, ControlMode::autonomous)});
  sc.run.autonomy_lost_s = 30.0;
  sc.run.command_resend_s = 0.25;
  sc.run.startup_timeout_s = 30.0;
  Simulator sim(sc, test_config(), bus);
  heartbeat_t hb = autonomy_heartbeat("", heartbeat_t::STATE_READY);

  // t = 0: scenario and a STARTING heartbeat, no world state before the autonomies are ready.
  double next = sim.poll(0.0);
  CHECK(bus.scenarios.size() == 1);
  CHECK(bus.heartbeats.size() == 1);
  CHECK(bus.heartbeats[0].state == heartbeat_t::STATE_STARTING);
  CHECK(bus.states.empty());
  CHECK(next <= 1.0);
  hb.ship = "alpha";
  sim.on_heartbeat(hb);
  sim.poll(0.5);
  CHECK(bus.states.empty());  // bravo not ready yet

  SECTION("startup timeout: a warning, then tick 0") {
    sim.poll(30.0);
    REQUIRE(bus.states.size() == 1);
    const auto w = bus.events_of_kind(event_t::KIND_WARNING);
    REQUIRE(w.size() == 1);
    CHECK(w[0].text.find("bravo") != std::string::npos);
  }
  SECTION("all ready: tick 0, resend while waiting, 'waiting for' reports, never a step without the command") {
    hb.ship = "bravo";
    hb.state = heartbeat_t::STATE_RUNNING;
    sim.on_heartbeat(hb);
    sim.poll(1.0);
    REQUIRE(bus.states.size() == 1);
    CHECK(bus.states[0].tick == 0);
    CHECK(bus.heartbeats.back().state == heartbeat_t::STATE_RUNNING);
    sim.on_command(make_command("alpha", 0, 10.0, 0.5, 0.0, 0.1));
    sim.poll(1.1);
    CHECK(bus.states.size() == 1);  // bravo missing, resend not yet due
    sim.poll(1.25);
    CHECK(bus.states.size() == 2);  // resend of tick 0
    CHECK(bus.states[1].tick == 0);
    sim.poll(5.9);
    CHECK(bus.events_of_kind(event_t::KIND_WARNING).empty());
    // bravo's autonomy is alive (heartbeats) but slow: waited for, reported every 5 s.
    for (double t = 6.0; t <= 26.0; t += 0.5) {
      if (std::fmod(t, 1.0) == 0.0) sim.on_heartbeat(hb);
      sim.poll(t);
    }
    CHECK(sim.tick() == 0);
    CHECK(bus.states.back().tick == 0);
    const auto w = bus.events_of_kind(event_t::KIND_WARNING);
    REQUIRE(w.size() == 5);  // at 6, 11, 16, 21, 26 s
    CHECK(w[0].ship == "bravo");
    CHECK(w[0].text.find("waiting for bravo since 5 s") != std::string::npos);
    CHECK(w[4].text.find("waiting for bravo since 25 s") != std::string::npos);
    CHECK(bus.events_of_kind(event_t::KIND_ERROR).empty());
    sim.on_command(make_command("bravo", 0, 5.0, 0.5, 0.0, 0.1));
    sim.poll(26.1);
    CHECK(sim.tick() == 1);
    CHECK(sim.missing_commands() == std::vector<std::string>{"alpha", "bravo"});
    CHECK(sim.exit_code() == 0);
  }
}

TEST_CASE("poll: a lost autonomy ends the run, or is left behind and the run marked not reproducible",
          "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous),
                            make_ship("bravo", {0, 100}, 0.0, 5.0, ControlMode::autonomous)});
  sc.run.autonomy_lost_s = 10.0;
  sc.run.startup_timeout_s = 30.0;
  heartbeat_t hb = autonomy_heartbeat("", heartbeat_t::STATE_RUNNING);
  auto start = [&](Simulator& sim) {
    for (const char* ship : {"alpha", "bravo"}) {
      hb.ship = ship;
      sim.on_heartbeat(hb);
    }
    sim.poll(0.0);
    REQUIRE(sim.tick() == 0);
    // alpha answers and keeps beating; bravo's process is gone after tick 0.
    hb.ship = "alpha";
    sim.on_command(make_command("alpha", 0, 10.0, 0.5, 0.0, 0.1));
    for (double t = 1.0; t < 9.95; t += 1.0) {
      sim.on_heartbeat(hb);
      sim.poll(t);
    }
    CHECK(sim.tick() == 0);
    CHECK(bus.events_of_kind(event_t::KIND_ERROR).empty());
  };
  SECTION("end (default)") {
    Simulator sim(sc, test_config(), bus);
    start(sim);
    sim.on_heartbeat(hb);
    sim.poll(10.0);
    REQUIRE(sim.finished());
    CHECK(sim.exit_code() == kExitAutonomyLost);
    const auto e = bus.events_of_kind(event_t::KIND_ERROR);
    REQUIRE(e.size() == 1);
    CHECK(e[0].ship == "bravo");
    CHECK(e[0].text.find("lost") != std::string::npos);
    const auto end = bus.events_of_kind(event_t::KIND_RUN_END);
    REQUIRE(end.size() == 1);
    CHECK(end[0].text.find("the autonomy of bravo was lost") != std::string::npos);
    CHECK(sim.tick() == 0);
  }
  SECTION("continue") {
    sc.run.on_autonomy_lost = AutonomyLostPolicy::continue_run;
    sc.run.duration_s = 0.5;
    Simulator sim(sc, test_config(), bus);
    start(sim);
    double t = 10.0;
    for (int64_t k = 0; !sim.finished() && t < 20.0; t += 0.01) {
      if (sim.tick() == k) sim.on_command(make_command("alpha", k++, 10.0, 0.5, 0.0, 0.1));
      sim.on_heartbeat(hb);
      sim.poll(t);
    }
    REQUIRE(sim.finished());
    CHECK(sim.tick() == 5);
    CHECK_FALSE(sim.reproducible());
    CHECK(sim.exit_code() == kExitNotReproducible);
    const auto e = bus.events_of_kind(event_t::KIND_ERROR);
    REQUIRE(e.size() == 1);
    CHECK(e[0].text.find("no longer reproducible") != std::string::npos);
    const auto end = bus.events_of_kind(event_t::KIND_RUN_END);
    REQUIRE(end.size() == 1);
    CHECK(end[0].text.find("NOT REPRODUCIBLE: continued without the autonomy of bravo") != std::string::npos);
    // The lag statistics before RUN_END: alpha 0 (waited for), bravo behind.
    const auto info = bus.events_of_kind(event_t::KIND_INFO);
    std::optional<LagStats> alpha, bravo;
    for (const event_t& i : info) {
      if (i.ship == "alpha") alpha = parse_lag_stats(i.text);
      if (i.ship == "bravo") bravo = parse_lag_stats(i.text);
    }
    REQUIRE(alpha);
    REQUIRE(bravo);
    CHECK(alpha->max_ticks == 0);
    CHECK(bravo->max_ticks == 4);
  }
}

// One autonomous ship "alpha" at the origin, real-time clock, starting at once.
Scenario realtime_alpha() {
  Scenario sc = open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous)});
  sc.run.clock = ClockMode::realtime;
  sc.run.startup_timeout_s = 0.0;
  return sc;
}

TEST_CASE("poll: a stalled simulator does not take its own stall for the autonomies' silence", "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous)});
  sc.run.autonomy_lost_s = 10.0;
  Simulator sim(sc, test_config(), bus);
  heartbeat_t hb = autonomy_heartbeat("alpha", heartbeat_t::STATE_RUNNING);
  sim.on_heartbeat(hb);
  sim.poll(0.0);
  for (double t = 0.1; t < 2.0; t += 0.1) sim.poll(t);
  // Stopped for 60 s: the first poll after it comes before the queued heartbeats are handled.
  sim.poll(62.0);
  CHECK_FALSE(sim.finished());
  sim.on_heartbeat(hb);
  sim.poll(62.1);
  CHECK_FALSE(sim.finished());
  CHECK(bus.events_of_kind(event_t::KIND_ERROR).empty());
  // Silent for real from now on: lost after 10 s.
  for (double t = 62.2; t < 75.0 && !sim.finished(); t += 0.1) sim.poll(t);
  CHECK(sim.finished());
  CHECK(sim.exit_code() == kExitAutonomyLost);
}

TEST_CASE("real time: command lag measured per ship, a warning when it stays high", "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = realtime_alpha();
  sc.run.duration_s = 10.0;
  sc.run.lag_warning_ticks = 5;
  sc.run.lag_warning_after_s = 1.0;
  Simulator sim(sc, test_config(), bus);
  heartbeat_t hb = autonomy_heartbeat("alpha", heartbeat_t::STATE_RUNNING);
  // Answers every tick at once up to tick 30, then answers tick 30 only.
  // One poll per tick period, just after each tick is due.
  for (int i = 0; !sim.finished() && i < 200; ++i) {
    sim.on_heartbeat(hb);
    sim.on_command(make_command("alpha", std::min<int64_t>(sim.tick(), 30), 10.0, 0.5, 0.0, 0.1));
    sim.poll(i * 0.1 + 1e-6);
  }
  REQUIRE(sim.finished());
  const auto w = bus.events_of_kind(event_t::KIND_WARNING);
  REQUIRE(w.size() == 1);
  CHECK(w[0].ship == "alpha");
  CHECK(w[0].text.find("command lag of alpha") != std::string::npos);
  // Lag > 5 from tick 36 on; warned 10 ticks (1 s) later.
  CHECK(w[0].utime == 4600000);
  std::optional<LagStats> lag;
  for (const event_t& i : bus.events_of_kind(event_t::KIND_INFO)) lag = lag ? lag : parse_lag_stats(i.text);
  REQUIRE(lag);
  CHECK(lag->max_ticks == 99 - 30);
}

TEST_CASE("poll: pause, keep-alive while paused, step N, resume", "[sim][simulator]") {
  RecordingBus bus;
  Simulator sim(open_water({make_ship("a", {0, 0}, 0.0, 5.0, ControlMode::course_keeping)}), test_config(), bus);
  sim.poll(0.0);
  REQUIRE(bus.states.size() == 2);  // nobody to wait for: tick 0 and at once tick 1
  sim_control_t c{};
  c.run_id = "run1";
  c.action = sim_control_t::ACTION_PAUSE;
  sim.on_sim_control(c);
  const int64_t tick = sim.tick();
  bus.states.clear();
  sim.poll(0.01);
  REQUIRE(bus.states.size() == 1);
  CHECK(bus.states[0].paused);
  CHECK(bus.states[0].tick == tick);
  sim.poll(0.5);
  CHECK(bus.states.size() == 1);
  sim.poll(1.01);
  CHECK(bus.states.size() == 2);  // one keep-alive a second
  CHECK(sim.tick() == tick);

  c.action = sim_control_t::ACTION_STEP;
  c.steps = 3;
  sim.on_sim_control(c);
  bus.states.clear();
  for (double t = 1.02; t < 1.1; t += 0.01) sim.poll(t);
  CHECK(sim.tick() == tick + 3);
  REQUIRE(bus.states.size() == 4);  // three steps, then a paused keep-alive
  CHECK_FALSE(bus.states[0].paused);
  CHECK(bus.states[3].paused);
  CHECK(bus.states[3].tick == tick + 3);

  c.action = sim_control_t::ACTION_RESUME;
  sim.on_sim_control(c);
  sim.poll(1.2);
  CHECK(sim.tick() == tick + 4);
}

TEST_CASE("poll: real-time clock ticks every dt / speed_factor of wall time", "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = realtime_alpha();
  sc.run.speed_factor = 2.0;
  Simulator sim(sc, test_config(), bus);
  sim.poll(10.0);  // startup timeout 0: starts at once
  CHECK(sim.tick() == 0);
  sim.poll(10.049);
  CHECK(sim.tick() == 0);  // no command needed in real time, but not yet due
  sim.poll(10.0501);
  CHECK(sim.tick() == 1);
  sim.on_command(make_command("alpha", 1, 10.0, 0.5, 0.0, 0.1));
  sim.poll(10.1001);
  CHECK(sim.tick() == 2);
  CHECK(bus.states.back().ships[0].speed_mps == Approx(5.05));
  SECTION("speed factor change") {
    sim_control_t c{};
    c.run_id = "run1";
    c.action = sim_control_t::ACTION_SET_SPEED_FACTOR;
    c.speed_factor = 0.5;  // 0.2 s per tick
    sim.on_sim_control(c);
    sim.poll(10.11);
    sim.poll(10.3);
    CHECK(sim.tick() == 2);
    sim.poll(10.3101);
    CHECK(sim.tick() == 3);
    c.speed_factor = -1.0;
    sim.on_sim_control(c);
    CHECK(sim.speed_factor() == 0.5);
  }
}

TEST_CASE("configuration errors are reported, not crashed on", "[sim][simulator]") {
  RecordingBus bus;
  Scenario sc = open_water({make_ship("a", {0, 0}, 0.0, 5.0, ControlMode::autonomous)});
  SECTION("dt") {
    sc.run.dt_s = 0.0;
    CHECK_THROWS_AS(Simulator(sc, test_config(), bus), SimConfigError);
  }
  SECTION("unknown class") {
    sc.ships[0].vessel_class = "frigate";
    CHECK_THROWS_WITH(Simulator(sc, test_config(), bus), Catch::Contains("frigate"));
  }
  SECTION("duplicate ship") {
    sc.ships.push_back(sc.ships[0]);
    CHECK_THROWS_AS(Simulator(sc, test_config(), bus), SimConfigError);
  }
  SECTION("empty run id") {
    SimConfig c = test_config();
    c.run_id.clear();
    CHECK_THROWS_AS(Simulator(sc, c, bus), SimConfigError);
  }
}

namespace {

// The one answer to request `id` among the events; fails unless exactly one.
ControlAck the_answer(const RecordingBus& bus, int64_t id) {
  std::vector<ControlAck> found;
  for (const event_t& e : bus.events)
    if (auto a = parse_control_ack(e); a && a->request_id == id) found.push_back(*a);
  REQUIRE(found.size() == 1);
  return found[0];
}

sim_control_t control(int8_t action, int64_t id) {
  sim_control_t c{};
  c.run_id = "run1";
  c.action = action;
  c.steps = 1;
  c.speed_factor = 1.0;
  c.request_id = id;
  c.sender = "test";
  return c;
}

}  // namespace

TEST_CASE("every control message is answered at once: accepted, or rejected and why", "[sim][simulator][control]") {
  RecordingBus bus;
  Scenario sc = open_water({make_ship("alpha", {0, 0}, 0.0, 5.0, ControlMode::autonomous),
                            make_ship("bravo", {0, 500}, 0.0, 5.0, ControlMode::course_keeping)});
  sc.ships[0].task.kind = TaskKind::move_to;
  sc.ships[0].task.points_m = {{1500, 200}};
  Simulator sim(sc, test_config(), bus);
  sim.start();  // lock-step, tick 0 published; now waiting for alpha's command
  REQUIRE(sim.tick() == 0);
  REQUIRE_FALSE(sim.commands_complete());

  SECTION("pause while lock-step waits for an autonomy: accepted in the handler, no tick needed") {
    sim.on_sim_control(control(sim_control_t::ACTION_PAUSE, 11));
    const ControlAck a = the_answer(bus, 11);
    CHECK(a.accepted);
    CHECK(a.action == "pause");
    CHECK(a.sender == "test");
    CHECK(a.detail == "paused at tick 0");
    CHECK(sim.paused());
    CHECK(sim.tick() == 0);
    REQUIRE_FALSE(bus.statuses.empty());  // an accepted control publishes the status at once
    CHECK(bus.statuses.back().paused);
  }
  SECTION("rejections change nothing and say why") {
    const std::size_t statuses = bus.statuses.size();
    sim_control_t speed = control(sim_control_t::ACTION_SET_SPEED_FACTOR, 21);
    speed.speed_factor = 0.0;
    sim.on_sim_control(speed);
    CHECK_FALSE(the_answer(bus, 21).accepted);
    CHECK(the_answer(bus, 21).detail == "speed factor must be > 0, got 0");
    speed.speed_factor = 2.0;
    speed.request_id = 22;
    sim.on_sim_control(speed);  // lock-step has no speed factor
    CHECK_FALSE(the_answer(bus, 22).accepted);
    CHECK(the_answer(bus, 22).detail.find("lock-step") != std::string::npos);
    CHECK(sim.speed_factor() == 1.0);

    sim_control_t step = control(sim_control_t::ACTION_STEP, 23);
    step.steps = 0;
    sim.on_sim_control(step);
    CHECK(the_answer(bus, 23).detail == "steps must be >= 1, got 0");
    CHECK_FALSE(sim.paused());

    sim.on_sim_control(control(sim_control_t::ACTION_SEEK, 24));
    CHECK_FALSE(the_answer(bus, 24).accepted);
    CHECK(the_answer(bus, 24).detail.find("helmsman_replay") != std::string::npos);

    sim_control_t remove = control(sim_control_t::ACTION_REMOVE_SHIP, 25);
    remove.ship = "zulu";
    sim.on_sim_control(remove);
    CHECK(the_answer(bus, 25).detail == "unknown ship 'zulu'");
    CHECK(the_answer(bus, 25).ship == "zulu");

    control_handover_t h{};
    h.run_id = "run1";
    h.ship = "zulu";
    h.mode = ship_state_t::CONTROL_MANUAL;
    h.request_id = 26;
    h.sender = "test";
    sim.on_handover(h);
    CHECK(the_answer(bus, 26).action == "handover");
    CHECK(the_answer(bus, 26).detail == "unknown ship 'zulu'");

    task_t t = to_message(Task{TaskKind::move_to, {{10, 20}}}, "zulu", "run1", 0);
    t.request_id = 27;
    t.sender = "test";
    sim.on_task(t);
    CHECK(the_answer(bus, 27).action == "task");
    CHECK_FALSE(the_answer(bus, 27).accepted);
    CHECK(bus.events_of_kind(event_t::KIND_CONTROL_ACCEPTED).empty());
    CHECK(bus.events_of_kind(event_t::KIND_CONTROL_CHANGED).empty());
    CHECK(bus.statuses.size() == statuses);  // nothing accepted: no extra status
  }
  SECTION("a manual order is answered with its course in nautical degrees") {
    control_handover_t h{};
    h.run_id = "run1";
    h.ship = "alpha";
    h.mode = ship_state_t::CONTROL_MANUAL;
    h.course_rad = nautical_deg_to_heading_rad(90.0);  // east
    h.speed_mps = 6.0;
    h.request_id = 31;
    h.sender = "test";
    sim.on_handover(h);
    const ControlAck a = the_answer(bus, 31);
    CHECK(a.accepted);
    CHECK(a.ship == "alpha");
    CHECK(a.detail == "control: manual (course 090, speed 6 m/s)");
    CHECK(describe_control_ack(a) == "accepted: handover alpha: control: manual (course 090, speed 6 m/s)");
  }
  SECTION("a new task is kept for the status; for a manual ship it waits for the handover back") {
    control_handover_t h{};
    h.run_id = "run1";
    h.ship = "bravo";
    h.mode = ship_state_t::CONTROL_MANUAL;
    h.course_rad = std::nan("");
    h.speed_mps = std::nan("");
    sim.on_handover(h);  // no request id: still answered, with request 0
    CHECK(the_answer(bus, 0).accepted);
    task_t t = to_message(Task{TaskKind::move_to, {{10, 20}}}, "bravo", "run1", 0);
    t.request_id = 41;
    t.sender = "test";
    sim.on_task(t);
    CHECK(the_answer(bus, 41).accepted);
    CHECK(the_answer(bus, 41).detail == "move to (10, 20) (planned once bravo is autonomous again; now manual)");
    const sim_status_t st = sim.status();
    REQUIRE(st.ships.size() == 2);
    CHECK(st.clock_mode == sim_status_t::CLOCK_MODE_LOCKSTEP);
    CHECK(st.phase == sim_status_t::PHASE_RUNNING);
    CHECK(st.ships[0].name == "alpha");
    CHECK(st.ships[0].control_mode == ship_state_t::CONTROL_AUTONOMOUS);
    CHECK(describe_task(from_message(st.ships[0].task)) == "move to (1500, 200)");
    CHECK(st.ships[0].lag_ticks == 0);
    CHECK(st.ships[1].control_mode == ship_state_t::CONTROL_MANUAL);
    CHECK(describe_task(from_message(st.ships[1].task)) == "move to (10, 20)");
    CHECK(st.ships[1].lag_ticks == -1);  // not driven by its autonomy
  }
  SECTION("stop: the answer comes before RUN_END; later messages are rejected") {
    sim.on_sim_control(control(sim_control_t::ACTION_STOP, 51));
    CHECK(the_answer(bus, 51).accepted);
    REQUIRE(sim.finished());
    std::size_t answer_at = 0, end_at = 0;
    for (std::size_t i = 0; i < bus.events.size(); ++i) {
      if (bus.events[i].kind == event_t::KIND_CONTROL_ACCEPTED) answer_at = i;
      if (bus.events[i].kind == event_t::KIND_RUN_END) end_at = i;
    }
    CHECK(answer_at < end_at);
    sim.on_sim_control(control(sim_control_t::ACTION_RESUME, 52));
    CHECK(the_answer(bus, 52).detail == "the run has ended");
  }
  SECTION("messages of another run are not answered") {
    sim_control_t c = control(sim_control_t::ACTION_PAUSE, 61);
    c.run_id = "run2";
    sim.on_sim_control(c);
    CHECK(bus.events_of_kind(event_t::KIND_CONTROL_ACCEPTED).empty());
    CHECK(bus.events_of_kind(event_t::KIND_CONTROL_REJECTED).empty());
  }
}

TEST_CASE("real time: a speed factor is accepted; the status shows the clock and the lag", "[sim][simulator][control]") {
  RecordingBus bus;
  Scenario sc = realtime_alpha();
  Simulator sim(sc, test_config(), bus);
  sim.poll(10.0);
  for (double t = 10.1; t < 10.55; t += 0.1) sim.poll(t + 1e-4);  // no commands: the lag grows
  REQUIRE(sim.tick() >= 3);
  sim_control_t c = control(sim_control_t::ACTION_SET_SPEED_FACTOR, 71);
  c.speed_factor = 4.0;
  sim.on_sim_control(c);
  CHECK(the_answer(bus, 71).accepted);
  CHECK(sim.speed_factor() == 4.0);
  const sim_status_t& st = bus.statuses.back();
  CHECK(st.clock_mode == sim_status_t::CLOCK_MODE_REALTIME);
  CHECK(st.speed_factor == 4.0);
  CHECK_FALSE(st.paused);
  CHECK(st.tick == sim.tick());
  REQUIRE(st.ships.size() == 1);
  CHECK(st.ships[0].lag_ticks == sim.tick());  // no command answered yet
  CHECK(st.ships[0].max_lag_ticks == sim.tick() - 1);  // measured before each step
}
