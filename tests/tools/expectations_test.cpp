// The evaluation's expectation checker (tools/lib/expectations.h) on
// hand-made runs written as real LCM logs: every kind passes on a run that
// meets it and fails on one that does not, with hand-computed measurements;
// and the parser rejects bad entries with the file, line and field.
#include "tools/lib/expectations.h"

#include "tools/log_fixture.h"

#include "common/messages.h"

#include <catch2/catch.hpp>

#include <array>
#include <fstream>
#include <functional>

using namespace helmsman;
using namespace helmsman::test;

namespace {

struct Pose {
  Vec2 p;
  double heading = 0.0;
  double speed = 0.0;
};
using Motion = std::function<Pose(double t_s)>;

// Legs of {duration [s], heading [rad], speed [m/s]} from p0 (heading changes
// at once); after the last leg the ship stays on it.
Motion legs(Vec2 p0, std::vector<std::array<double, 3>> ls) {
  return [p0, ls](double t) {
    Vec2 p = p0;
    double t0 = 0.0;
    for (size_t i = 0; i < ls.size(); ++i) {
      const double end = t0 + ls[i][0];
      if (i + 1 == ls.size() || t < end) {
        p += heading_vector(ls[i][1]) * ls[i][2] * (t - t0);
        return Pose{p, ls[i][1], ls[i][2]};
      }
      p += heading_vector(ls[i][1]) * ls[i][2] * ls[i][0];
      t0 = end;
    }
    return Pose{p, 0.0, 0.0};  // no legs
  };
}
Motion still(Vec2 p, double heading = 0.0) { return legs(p, {{1e9, heading, 0.0}}); }

struct TestShip {
  std::string name;
  std::string cls = "machine";
  bool autonomous = false;
  Vec2 goal = Vec2::Zero();
  Motion motion;
};

// A run in a 4 km x 4 km area with classes "machine" (power-driven 30 x 8 m,
// v_max 10 m/s) and "yacht" (sailing 14 x 4.5 m, v_max 6 m/s) and one TSA
// "tss": centre (0, 300), angle 0, 800 x 300 m, zone 60 m, i.e. lane 1
// (eastbound) y 150..270, zone 270..330, lane 2 (westbound) 330..450.
struct RunBuilder {
  std::vector<TestShip> ships;
  double duration_s = 100.0;
  std::function<double(double)> sight = [](double) { return 1.0; };
  std::vector<event_t> events;
  std::vector<route_t> routes;

  RunLog write(const std::string& path) const {
    Scenario sc;
    sc.name = "eval_test";
    sc.area_length_m = 4000;
    sc.area_width_m = 4000;
    sc.run.dt_s = 0.1;
    sc.classes["machine"] = make_class("machine", VesselType::power_driven, 30, 8, 10);
    sc.classes["yacht"] = make_class("yacht", VesselType::sailing, 14, 4.5, 6);
    Tsa t;
    t.name = "tss";
    t.center_m = Vec2(0, 300);
    t.length_m = 800;
    t.width_m = 300;
    t.separation_width_m = 60;
    sc.tsas.push_back(t);
    for (const TestShip& ts : ships) {
      Ship s;
      s.name = ts.name;
      s.vessel_class = ts.cls;
      s.control = ts.autonomous ? ControlMode::autonomous : ControlMode::course_keeping;
      if (ts.autonomous) {
        s.task.kind = TaskKind::move_to;
        s.task.points_m = {ts.goal};
      }
      sc.ships.push_back(s);
    }
    {
      LogWriter w(path);
      w.write("SCENARIO", to_message(sc, "r1", 0));
      const int64_t n = static_cast<int64_t>(duration_s * 10.0 + 0.5);
      for (int64_t k = 0; k <= n; ++k) {
        const double t = 0.1 * static_cast<double>(k);
        std::vector<ship_state_t> states;
        for (const TestShip& ts : ships) {
          const Pose p = ts.motion(t);
          const VesselClass& c = sc.classes.at(ts.cls);
          ship_state_t s;
          s.name = ts.name;
          s.vessel_class = ts.cls;
          s.type = static_cast<int8_t>(c.type);
          s.length_m = c.length_m;
          s.beam_m = c.beam_m;
          s.x_m = p.p.x();
          s.y_m = p.p.y();
          s.heading_rad = normalize_angle(p.heading);
          s.speed_mps = p.speed;
          s.turn_rate_radps = 0.0;
          s.control_mode = ts.autonomous ? ship_state_t::CONTROL_AUTONOMOUS : ship_state_t::CONTROL_COURSE_KEEPING;
          s.collided = false;
          states.push_back(s);
        }
        world_state_t ws = make_world_state("r1", k, states);
        ws.environment.sight_ratio = sight(t);
        w.write("WORLD_STATE", ws);
      }
      for (const event_t& e : events) w.write("EVENTS", e);
      for (const route_t& r : routes) w.write("ROUTE_" + r.ship, r);
    }
    return read_run_log(path);
  }
};

TestShip own(Motion m, Vec2 goal = Vec2(400, 0)) { return {"own", "machine", true, goal, std::move(m)}; }
TestShip other(Motion m, const std::string& cls = "machine") {
  return {"other", cls, false, Vec2::Zero(), std::move(m)};
}

// The single result of one entry.
ExpectationResult check_one(const RunLog& log, const std::string& entry) {
  const std::vector<ExpectationResult> r = check_expectations(log, parse_expectations("[" + entry + "]", "test"));
  REQUIRE(r.size() == 1);
  return r[0];
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Checks one entry's outcome: whether it passes and what it measured.
void check_result(const RunLog& log, const std::string& entry, bool pass, const std::string& measured) {
  const ExpectationResult r = check_one(log, entry);
  INFO(entry << ": " << r.measured);
  CHECK(r.pass == pass);
  CHECK(r.measured == measured);
}

// The same when only part of the measured text matters.
void check_result_contains(const RunLog& log, const std::string& entry, bool pass, const std::string& part) {
  const ExpectationResult r = check_one(log, entry);
  INFO(entry << ": " << r.measured);
  CHECK(r.pass == pass);
  CHECK(contains(r.measured, part));
}

constexpr double kDeg = kPi / 180.0;

// Own runs east along y = 0 from (-500, 0) at 10 m/s for 100 s.
Motion east_from(double x0, double y0 = 0.0, double v = 10.0) { return legs(Vec2(x0, y0), {{1e9, 0.0, v}}); }

}  // namespace

TEST_CASE("no_collision: a collision event naming an autonomous ship fails", "[tools][expectations]") {
  TempFile f("no_collision.lcmlog");
  RunBuilder b;
  b.ships = {own(east_from(-500)), other(still(Vec2(0, 100))),
             {"third", "machine", false, Vec2::Zero(), still(Vec2(0, -500))}};
  b.duration_s = 10;
  SECTION("no event: pass") {
    check_result(b.write(f.path), "{kind: no_collision, reason: r}", true, "none in 10.0 s");
  }
  SECTION("own hits other: fail, naming both and the time") {
    b.events = {make_event("r1", event_t::KIND_COLLISION, 5000000, "own", "other")};
    check_result(b.write(f.path), "{kind: no_collision, reason: r}", false, "own x other at 5.0 s");
  }
  SECTION("two course-keeping ships collide: no autonomous ship involved, pass") {
    b.events = {make_event("r1", event_t::KIND_COLLISION, 5000000, "third", "other")};
    CHECK(check_one(b.write(f.path), "{kind: no_collision, reason: r}").pass);
    // ... unless the entry names one of them.
    CHECK_FALSE(check_one(b.write(f.path), "{kind: no_collision, ship: third, reason: r}").pass);
  }
}

TEST_CASE("min_hull_distance: the smallest gap between the hull rectangles", "[tools][expectations]") {
  TempFile f("min_hull.lcmlog");
  RunBuilder b;
  // Abeam at x = 0: centres 100 m apart, each hull 4 m from its centre line: 92 m.
  b.ships = {own(east_from(-500)), other(still(Vec2(0, 100)))};
  const RunLog log = b.write(f.path);
  SECTION("in own lengths: 92 m = 3.07 L") {
    const auto r = check_one(log, "{kind: min_hull_distance, other: other, min_lengths: 3, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(contains(r.measured, "92.0 m = 3.07 L"));
    CHECK(r.description == "own-other hulls >= 3 L (90 m)");
    CHECK_FALSE(check_one(log, "{kind: min_hull_distance, other: other, min_lengths: 3.1, reason: r}").pass);
  }
  SECTION("in metres") {
    CHECK(check_one(log, "{kind: min_hull_distance, other: other, min_m: 92, reason: r}").pass);
    CHECK_FALSE(check_one(log, "{kind: min_hull_distance, other: other, min_m: 92.5, reason: r}").pass);
  }
  SECTION("without other: one result per other ship") {
    RunBuilder b3 = b;
    b3.ships.push_back({"third", "machine", false, Vec2::Zero(), still(Vec2(0, -40))});
    const auto rs = check_expectations(
        b3.write(f.path), parse_expectations("[{kind: min_hull_distance, min_lengths: 2, reason: r}]", "t"));
    REQUIRE(rs.size() == 2);
    CHECK(rs[0].pass);        // other: 92 m
    CHECK_FALSE(rs[1].pass);  // third: 32 m
    CHECK(contains(rs[1].measured, "32.0 m"));
  }
}

TEST_CASE("passes: the side of own on which the other lies at the closest approach", "[tools][expectations]") {
  TempFile f("passes.lcmlog");
  RunBuilder b;
  SECTION("other north of an eastbound own ship: port") {
    b.ships = {own(east_from(-500)), other(still(Vec2(0, 100)))};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: passes, other: other, side: port, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(contains(r.measured, "port (relative bearing 90°)"));
    CHECK(contains(r.measured, "100.0 m at 50.0 s"));
    CHECK_FALSE(check_one(log, "{kind: passes, other: other, side: starboard, reason: r}").pass);
  }
  SECTION("other south: starboard") {
    b.ships = {own(east_from(-500)), other(still(Vec2(0, -100)))};
    const RunLog log = b.write(f.path);
    CHECK(check_one(log, "{kind: passes, other: other, side: starboard, reason: r}").pass);
    CHECK_FALSE(check_one(log, "{kind: passes, other: other, side: port, reason: r}").pass);
  }
}

TEST_CASE("first_turn: direction of the first alteration beyond min_deg", "[tools][expectations]") {
  TempFile f("first_turn.lcmlog");
  RunBuilder b;
  b.duration_s = 40;
  SECTION("a 17 deg alteration to starboard at 10 s") {
    b.ships = {own(legs(Vec2(-400, 0), {{10, 0.0, 10}, {1e9, -0.3, 10}}))};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: first_turn, direction: starboard, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(r.measured == "starboard (-17.2°) at 10.0 s");
    CHECK_FALSE(check_one(log, "{kind: first_turn, direction: port, reason: r}").pass);
    check_result(log, "{kind: first_turn, direction: starboard, min_deg: 20, reason: r}", false, "no alteration that large (largest 17.2°)");
  }
  SECTION("port first, starboard later: port") {
    b.ships = {own(legs(Vec2(-400, 0), {{10, 0.0, 10}, {10, 0.3, 10}, {1e9, -0.5, 10}}))};
    const RunLog log = b.write(f.path);
    CHECK(check_one(log, "{kind: first_turn, direction: port, reason: r}").pass);
    CHECK_FALSE(check_one(log, "{kind: first_turn, direction: starboard, reason: r}").pass);
  }
}

TEST_CASE("passes_astern: own never crosses the other's heading line ahead of it", "[tools][expectations]") {
  TempFile f("astern.lcmlog");
  RunBuilder b;
  b.duration_s = 60;
  // Other northbound on x = 0 from (0, -300) at 10 m/s.
  const Motion north = legs(Vec2(0, -300), {{1e9, kPi / 2, 10}});
  SECTION("own reaches x = 0 at 40 s, the other is at y = 100 by then: 100 m astern") {
    b.ships = {own(east_from(-400)), other(north)};
    check_result_contains(b.write(f.path), "{kind: passes_astern, other: other, reason: r}", true, "crossed its track 100 m astern at 40.0 s");
  }
  SECTION("own reaches x = 0 at 20 s, the other is at y = -100: 100 m ahead") {
    b.ships = {own(east_from(-200)), other(north)};
    check_result_contains(b.write(f.path), "{kind: passes_astern, other: other, reason: r}", false, "crossed 100 m AHEAD at 20.0 s");
  }
  SECTION("own never reaches the line: pass") {
    b.ships = {own(east_from(-2000)), other(north)};
    CHECK(check_one(b.write(f.path), "{kind: passes_astern, other: other, reason: r}").measured ==
          "never crossed its track line");
  }
}

TEST_CASE("stand_on and no_port_turn: the stand-on vessel of case 5.1.11", "[tools][expectations]") {
  TempFile f("stand_on.lcmlog");
  RunBuilder b;
  b.duration_s = 60;
  // t_cpa of own (-400, 0) east at 10 m/s and other (100, 300) heading -2 at
  // 10 m/s: p = (500, 300), v = (10 cos 2 + ... ) -> 34.6 s at the start,
  // falling one second per second while both keep course.
  const TestShip crossing = other(legs(Vec2(100, 300), {{1e9, -2.0, 10}}));
  SECTION("course kept to 20 s (t_cpa 14.6 s), then 30 deg to starboard") {
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {1e9, -0.5236, 10}})), crossing};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: stand_on, other: other, until_tcpa_s: 15, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(contains(r.measured, "course within 0.0°"));
    CHECK(contains(r.measured, "from 0.0 to 19.6 s"));  // t_cpa 34.63 s - t
    CHECK_FALSE(check_one(log, "{kind: stand_on, other: other, until_tcpa_s: 10, reason: r}").pass);
    check_result_contains(log, "{kind: no_port_turn, other: other, reason: r}", true, "at most 0.0° to port (30.0° to starboard)");
  }
  SECTION("speed dropped to 8 m/s at 5 s: 20% off") {
    b.ships = {own(legs(Vec2(-400, 0), {{5, 0.0, 10}, {1e9, 0.0, 8}})), crossing};
    check_result_contains(b.write(f.path), "{kind: stand_on, other: other, until_tcpa_s: 20, reason: r}", false, "speed within 2.00 m/s (20.0%)");
  }
  SECTION("a port turn before the closest approach fails no_port_turn") {
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {1e9, 0.3, 10}})), crossing};
    check_result_contains(b.write(f.path), "{kind: no_port_turn, other: other, max_deg: 5, reason: r}", false, "at most 17.2° to port");
  }
  SECTION("a round turn to starboard past 180 deg is no alteration to port") {
    // 30 deg to starboard a second from 5 s, to 270 deg: the heading then
    // reads 90 deg to port of the first, but own never turned to port.
    std::vector<std::array<double, 3>> round{{5, 0.0, 10}};
    for (int i = 1; i <= 8; ++i) round.push_back({1.0, -0.5236 * i, 10});
    round.push_back({1e9, -0.5236 * 9, 10});
    b.ships = {own(legs(Vec2(-400, 0), round)), crossing};
    check_result_contains(b.write(f.path), "{kind: no_port_turn, other: other, reason: r}", true,
                          "at most 0.0° to port (270.0° to starboard)");
  }
}

TEST_CASE("no_port_turn while forward_of_beam: rule 19(d)(i) limits the turn for a vessel forward of the beam",
          "[tools][expectations]") {
  TempFile f("port_forward_of_beam.lcmlog");
  RunBuilder b;
  b.duration_s = 60;
  SECTION("she is on the starboard quarter, own turns 20 deg to port at 10 s: counted only without while") {
    // She comes up from (-300, -200) at 6 m/s against own's 5 m/s; the
    // closest approach is at about 21 s, with her abaft the beam throughout.
    b.ships = {own(legs(Vec2(0, 0), {{10, 0.0, 5}, {1e9, 0.349, 5}})),
               other(legs(Vec2(-300, -200), {{1e9, 0.0, 6}}))};
    const RunLog log = b.write(f.path);
    check_result_contains(log, "{kind: no_port_turn, other: other, reason: r}", false, "at most 20.0° to port");
    check_result_contains(log, "{kind: no_port_turn, other: other, while: forward_of_beam, reason: r}", true,
                          "at most 0.0° to port (0.0° to starboard) while she was forward of the beam");
  }
  SECTION("she is forward of the beam when own turns to port: counted") {
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {1e9, 0.3, 10}})),
               other(legs(Vec2(100, 300), {{1e9, -2.0, 10}}))};
    check_result_contains(b.write(f.path), "{kind: no_port_turn, other: other, while: forward_of_beam, reason: r}",
                          false, "at most 17.2° to port");
  }
}

TEST_CASE("no_port_turn with past_m: a later approach after she is past does not extend the encounter",
          "[tools][expectations]") {
  TempFile f("port_after_past.lcmlog");
  RunBuilder b;
  b.duration_s = 300;
  // The stand-on geometry of a crossing from port at equal speed: she heads
  // south from (916, 861); own stands on east to 36 s (closest approach
  // 748 m), runs away to the south-south-west until 114 s (the range opens
  // to about 1000 m), then heads 21.7 deg to port of its first course for
  // its goal, passing 560 m astern of her at 166 s.
  b.ships = {own(legs(Vec2(0, 0), {{36, 0.0, 10}, {78, -2.094, 10}, {1e9, 0.379, 10}})),
             other(legs(Vec2(916, 861), {{1e9, -kPi / 2, 10}}))};
  const RunLog log = b.write(f.path);
  SECTION("without past_m the run's closest approach counts: the turn for the goal fails") {
    check_result_contains(log, "{kind: no_port_turn, other: other, reason: r}", false, "at most 21.7° to port");
  }
  SECTION("past by 900 m, the later approach keeps 500 m: the encounter ended at the first closest approach") {
    check_result_contains(log, "{kind: no_port_turn, other: other, past_m: 900, clear_m: 500, reason: r}", true,
                          "at most 0.0° to port");
    check_result_contains(log, "{kind: no_port_turn, other: other, past_m: 900, clear_m: 500, reason: r}", true,
                          "(past by 900 m; a later approach, 560");
  }
  SECTION("the later approach comes within clear_m: it is part of the encounter") {
    check_result_contains(log, "{kind: no_port_turn, other: other, past_m: 900, clear_m: 600, reason: r}", false,
                          "at most 21.7° to port");
  }
  SECTION("the range never opened to past_m before the later approach: it is part of the encounter") {
    check_result_contains(log, "{kind: no_port_turn, other: other, past_m: 1100, clear_m: 500, reason: r}", false,
                          "at most 21.7° to port");
  }
  SECTION("a closest approach beyond past_m (rule 19's: 748 m, past_m 500 m): past once the range opens from it") {
    // The later approach (560 m) keeps clear_m 500 m: no close quarters
    // developing, the turn for the goal comes after the encounter.
    check_result_contains(log, "{kind: no_port_turn, other: other, past_m: 500, clear_m: 500, reason: r}", true,
                          "at most 0.0° to port");
    // It comes within clear_m 600 m: part of the encounter.
    check_result_contains(log, "{kind: no_port_turn, other: other, past_m: 500, clear_m: 600, reason: r}", false,
                          "at most 21.7° to port");
  }
}

TEST_CASE("no_turn_towards: rule 19(d)(ii), no alteration towards a vessel abeam or abaft the beam",
          "[tools][expectations]") {
  TempFile f("towards.lcmlog");
  RunBuilder b;
  b.duration_s = 40;
  // The other overtakes on a parallel track 100 m to starboard: it starts
  // 135 deg on own's starboard quarter and comes abeam at 20 s (closest
  // approach without alterations).
  const TestShip overtaker = other(legs(Vec2(-500, -100), {{1e9, 0.0, 10}}));
  SECTION("20 deg to port (away from her) at 5 s: pass") {
    b.ships = {own(legs(Vec2(-400, 0), {{5, 0.0, 5}, {1e9, 20 * kDeg, 5}})), overtaker};
    check_result_contains(b.write(f.path), "{kind: no_turn_towards, other: other, reason: r}", true, "at most 0.0° towards her (abeam or abaft from 0.0 s");
  }
  SECTION("20 deg to starboard (towards her) at 5 s: fail") {
    b.ships = {own(legs(Vec2(-400, 0), {{5, 0.0, 5}, {1e9, -20 * kDeg, 5}})), overtaker};
    check_result_contains(b.write(f.path), "{kind: no_turn_towards, other: other, max_deg: 5, reason: r}", false, "at most 20.0° towards her at 5.0 s");
  }
  SECTION("she stays ahead: nothing to check, fail") {
    b.ships = {own(east_from(-400, 0, 5)), other(legs(Vec2(400, 0), {{1e9, kPi, 5}}))};
    const auto r = check_one(b.write(f.path), "{kind: no_turn_towards, other: other, reason: r}");
    CHECK_FALSE(r.pass);
    CHECK(contains(r.measured, "never abeam or abaft"));
  }
}

TEST_CASE("max_speed_within: rule 19(e), steerage way at close quarters", "[tools][expectations]") {
  TempFile f("steerage.lcmlog");
  RunBuilder b;
  b.duration_s = 100;
  // Own east from (-400, 0) at 10 m/s, 2 m/s from 30 s; the other lies
  // stopped at (0, 50): within 200 m from x = -193.6 m, i.e. from 20.7 s.
  b.ships = {own(legs(Vec2(-400, 0), {{30, 0.0, 10}, {1e9, 0.0, 2}})), other(still(Vec2(0, 50)))};
  const RunLog log = b.write(f.path);
  SECTION("slowed within 10 s of closing in: pass") {
    const auto r = check_one(log, "{kind: max_speed_within, other: other, range_m: 200, max_mps: 2.5, settle_s: 10, "
                                  "reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(contains(r.measured, "fastest 2.00 m/s at 30.7 s (within range from 20.7 s, closest 50 m)"));
  }
  SECTION("5 s are not enough: still at 10 m/s") {
    const auto r = check_one(log, "{kind: max_speed_within, other: other, range_m: 200, max_mps: 2.5, settle_s: 5, "
                                  "reason: r}");
    INFO("r: " << r.measured);
    CHECK_FALSE(r.pass);
    CHECK(contains(r.measured, "fastest 10.00 m/s at 25.7 s"));
  }
  SECTION("never that close: fail") {
    const auto r = check_one(log, "{kind: max_speed_within, other: other, range_m: 20, max_mps: 2.5, reason: r}");
    CHECK_FALSE(r.pass);
    CHECK(contains(r.measured, "never within range (closest 50 m)"));
  }
}

TEST_CASE("early_action: the 20 deg alteration begins while t_cpa is still large", "[tools][expectations]") {
  TempFile f("early.lcmlog");
  RunBuilder b;
  b.duration_s = 60;
  // Head-on at 20 m/s closing from 800 m: t_cpa = 40 s - t while both hold on.
  const TestShip oncoming = other(legs(Vec2(400, 0), {{1e9, kPi, 10}}));
  SECTION("30 deg to starboard at 10 s: begun at 9.9 s with t_cpa 30.1 s") {
    b.ships = {own(legs(Vec2(-400, 0), {{10, 0.0, 10}, {1e9, -0.5236, 10}})), oncoming};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: early_action, other: other, min_tcpa_s: 25, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(r.measured == "20° to starboard reached at 10.0 s, begun at 9.9 s with t_cpa 30.1 s");
    CHECK_FALSE(check_one(log, "{kind: early_action, other: other, min_tcpa_s: 35, reason: r}").pass);
  }
  SECTION("only 10 deg: not readily apparent") {
    b.ships = {own(legs(Vec2(-400, 0), {{10, 0.0, 10}, {1e9, -0.1745, 10}})), oncoming};
    check_result_contains(b.write(f.path), "{kind: early_action, other: other, min_tcpa_s: 25, reason: r}", false, "largest 10.0°");
  }
  SECTION("altered only after the closest approach") {
    // Offset 100 m so that they pass; own alters at 45 s, after the CPA at 40 s.
    b.ships = {own(legs(Vec2(-400, -100), {{45, 0.0, 10}, {1e9, -0.5236, 10}})), oncoming};
    check_result_contains(b.write(f.path), "{kind: early_action, other: other, min_tcpa_s: 5, reason: r}", false, "after the closest approach (40.0 s)");
  }
}

TEST_CASE("returns_to_goal with past_m: the clock starts at the encounter's closest approach",
          "[tools][expectations]") {
  TempFile f("returns_after_past.lcmlog");
  RunBuilder b;
  b.duration_s = 300;
  // no_port_turn's past_m geometry: closest approach 748 m at 36 s, own
  // away to the south-south-west until 114 s, then straight for its goal,
  // passing 560 m astern of her at 166 s.
  const Vec2 turn = Vec2(360, 0) + 780.0 * heading_vector(-2.094);
  const Vec2 goal = turn + 2000.0 * heading_vector(0.379);
  b.ships = {own(legs(Vec2(0, 0), {{36, 0.0, 10}, {78, -2.094, 10}, {1e9, 0.379, 10}}), goal),
             other(legs(Vec2(916, 861), {{1e9, -kPi / 2, 10}}))};
  const RunLog log = b.write(f.path);
  SECTION("without past_m: from the run's closest approach, the later one at 166 s") {
    check_result_contains(log, "{kind: returns_to_goal, other: other, within_s: 60, reason: r}", true,
                          "0.0 s after the closest approach (165.9 s)");
  }
  SECTION("with past_m: from the encounter's, 36 s; heading for the goal 78 s later") {
    check_result_contains(log,
                          "{kind: returns_to_goal, other: other, within_s: 60, past_m: 500, clear_m: 500, reason: r}",
                          false, "closest approach (36.0 s)");
    CHECK(check_one(log, "{kind: returns_to_goal, other: other, within_s: 90, past_m: 500, clear_m: 500, reason: r}")
              .pass);
  }
}

TEST_CASE("returns_to_goal: heading for the goal soon after the closest approach", "[tools][expectations]") {
  TempFile f("returns.lcmlog");
  RunBuilder b;
  b.duration_s = 80;
  // Own east to (-200, 0), 30 deg to starboard for 20 s to (-26.8, -100),
  // east again; the other lies at (0, -10): closest approach 90 m at x = 0
  // (42.7 s; the diagonal leg passes 91.3 m off).
  SECTION("turns for the goal at 50 s: 7.3 s after the closest approach") {
    const Vec2 at50 = Vec2(-200, 0) + 200.0 * heading_vector(-kPi / 6) + Vec2(100, 0);  // (73.2, -100)
    const Vec2 to_goal = Vec2(400, 0) - at50;
    const double bearing = std::atan2(to_goal.y(), to_goal.x());
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {20, -kPi / 6, 10}, {10, 0.0, 10}, {1e9, bearing, 10}})),
               other(still(Vec2(0, -10)))};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: returns_to_goal, within_s: 30, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(contains(r.measured, "7.3 s after the closest approach (42.7 s)"));
    CHECK_FALSE(check_one(log, "{kind: returns_to_goal, within_s: 5, reason: r}").pass);
  }
  SECTION("never turns back") {
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {1e9, -kPi / 6, 10}})), other(still(Vec2(0, -10)))};
    CHECK_FALSE(check_one(b.write(f.path), "{kind: returns_to_goal, within_s: 30, reason: r}").pass);
  }
  SECTION("the goal reached within the time counts") {
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {1e9, -kPi / 6, 10}})), other(still(Vec2(0, -10)))};
    b.events = {make_event("r1", event_t::KIND_GOAL_REACHED, 50000000, "own")};
    check_result_contains(b.write(f.path), "{kind: returns_to_goal, within_s: 30, reason: r}", true, "goal reached");
  }
}

TEST_CASE("no_astern and speed_kept: rule 8 speed", "[tools][expectations]") {
  TempFile f("speed.lcmlog");
  RunBuilder b;
  b.duration_s = 60;
  const TestShip abeam = other(still(Vec2(0, 150)));  // closest approach at 40 s for own from (-400, 0)
  SECTION("steady 10 m/s: pass") {
    b.ships = {own(east_from(-400)), abeam};
    const RunLog log = b.write(f.path);
    CHECK(check_one(log, "{kind: no_astern, reason: r}").measured == "least speed 10.00 m/s at 0.0 s");
    check_result_contains(log, "{kind: speed_kept, reason: r}", true, "least 10.00 m/s = 100% of 10.00 m/s");
  }
  SECTION("slowed to 4 m/s from 20 s: 40% of the approach speed") {
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {1e9, 0.0, 4}})), abeam};
    const RunLog log = b.write(f.path);
    check_result_contains(log, "{kind: speed_kept, min_frac: 0.5, reason: r}", false, "least 4.00 m/s = 40% of 10.00 m/s");
    CHECK(check_one(log, "{kind: speed_kept, min_frac: 0.4, reason: r}").pass);
  }
  SECTION("slowing to stop at the goal is left out") {
    // Own slows to 5 m/s at 300 m from its goal (400, 150) and stops there at
    // 90 s, nearest to the other lying at (420, 200): the closest approach is
    // at the stop. Stopping distance at 10 m/s: 10^2 / (2 x 0.5) + 30 = 130 m.
    b.duration_s = 100;
    b.ships = {own(legs(Vec2(-400, 150), {{70, 0.0, 10}, {20, 0.0, 5}, {1e9, 0.0, 0}}), Vec2(400, 150)),
               other(still(Vec2(420, 200)))};
    const auto k = check_one(b.write(f.path), "{kind: speed_kept, reason: r}");
    CHECK(k.pass);
    CHECK(contains(k.measured, "least 10.00 m/s = 100% of 10.00 m/s"));
    CHECK(contains(k.measured, "not within 130 m of the goal"));
  }
  SECTION("going astern") {
    b.ships = {own(legs(Vec2(-400, 0), {{20, 0.0, 10}, {5, 0.0, -0.5}, {1e9, 0.0, 5}})), abeam};
    const RunLog log = b.write(f.path);
    check_result_contains(log, "{kind: no_astern, reason: r}", false, "least speed -0.50 m/s");
    CHECK(check_one(log, "{kind: no_astern, tolerance_mps: 0.5, reason: r}").pass);
  }
}

TEST_CASE("no_snaking: turn-direction reversals with hysteresis", "[tools][expectations]") {
  TempFile f("snaking.lcmlog");
  RunBuilder b;
  b.duration_s = 80;
  SECTION("out 30 deg, back 50 deg, steady 20 deg: 2 reversals") {
    b.ships = {own(legs(Vec2(-400, 0), {{10, 0.0, 10}, {20, -0.5236, 10}, {20, 0.3491, 10}, {1e9, 0.0, 10}}))};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: no_snaking, max_reversals: 2, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(r.measured == "2 reversals (at 30, 50 s) in 0-80 s");
    CHECK_FALSE(check_one(log, "{kind: no_snaking, max_reversals: 1, reason: r}").pass);
  }
  SECTION("wiggles of 3 deg do not count") {
    std::vector<std::array<double, 3>> ls;
    for (int i = 0; i < 8; ++i) ls.push_back({5, (i % 2 ? 3.0 : -0.0) * kDeg, 10});
    ls.push_back({1e9, 0.0, 10});
    b.ships = {own(legs(Vec2(-400, 0), ls))};
    CHECK(check_one(b.write(f.path), "{kind: no_snaking, max_reversals: 0, reason: r}").measured ==
          "0 reversals in 0-80 s");
  }
  SECTION("turns while nearly stopped do not count") {
    b.ships = {own(legs(Vec2(-400, 0), {{10, 0.0, 0.5}, {20, -0.5236, 0.5}, {20, 0.3491, 0.5}, {1e9, 0.0, 0.5}}))};
    CHECK(check_one(b.write(f.path), "{kind: no_snaking, max_reversals: 0, reason: r}").pass);
  }
}

TEST_CASE("tsa_lane, tsa_zone, tsa_avoided, tsa_crossing: rule 10", "[tools][expectations]") {
  TempFile f("tsa.lcmlog");
  RunBuilder b;
  b.duration_s = 120;
  SECTION("eastbound in lane 1 (y 210) end to end") {
    b.ships = {own(east_from(-600, 210), Vec2(600, 210))};
    const RunLog log = b.write(f.path);
    check_result_contains(log, "{kind: tsa_lane, tsa: tss, min_fraction: 0.75, reason: r}", true, "lane 1 (0°) over 100% of 800 m, heading within 0.0° of the flow");
    check_result_contains(log, "{kind: tsa_zone, tsa: tss, reason: r}", true, "clear by 56.0 m");  // 270 - (210 + 4)
    CHECK_FALSE(check_one(log, "{kind: tsa_avoided, tsa: tss, reason: r}").pass);
  }
  SECTION("eastbound in the westbound lane: against the flow") {
    b.ships = {own(east_from(-600, 390), Vec2(600, 390))};
    check_result_contains(b.write(f.path), "{kind: tsa_lane, tsa: tss, min_fraction: 0.75, reason: r}", false, "heading within 180.0° of the flow");
  }
  SECTION("along the separation zone") {
    b.ships = {own(east_from(-600, 300), Vec2(600, 300))};
    check_result_contains(b.write(f.path), "{kind: tsa_zone, tsa: tss, reason: r}", false, "entered at");
  }
  SECTION("passing south of the TSA: avoided by 46 m") {
    b.ships = {own(east_from(-600, 100), Vec2(600, 100))};
    check_result_contains(b.write(f.path), "{kind: tsa_avoided, tsa: tss, reason: r}", true, "clear by 46.0 m");  // 150 - (100 + 4)
  }
  SECTION("crossing at right angles, at 30 deg off, and turning back inside") {
    b.ships = {own(legs(Vec2(0, 0), {{1e9, kPi / 2, 10}}), Vec2(0, 600))};
    check_result_contains(b.write(f.path), "{kind: tsa_crossing, tsa: tss, reason: r}", true, "crossed in 15.0-45.0 s, heading within 0.0° of perpendicular");
    b.ships = {own(legs(Vec2(0, 0), {{1e9, kPi / 3, 10}}), Vec2(300, 600))};
    check_result_contains(b.write(f.path), "{kind: tsa_crossing, tsa: tss, reason: r}", false, "within 30.0° of perpendicular");
    CHECK(check_one(b.write(f.path), "{kind: tsa_crossing, tsa: tss, max_deg: 31, reason: r}").pass);
    b.ships = {own(legs(Vec2(0, 0), {{25, kPi / 2, 10}, {1e9, -kPi / 2, 10}}), Vec2(0, -100))};
    check_result_contains(b.write(f.path), "{kind: tsa_crossing, tsa: tss, max_deg: 90, reason: r}", false, "did NOT cross");
  }
  SECTION("joining from the side: coverage counts the part alongside the passage") {
    // Start at (-100, 100) south of the TSA, goal (500, 210) beyond its end:
    // alongside are u -100..400 = 500 m, all of it in the lane (north into it
    // at x = -100, then east).
    b.ships = {own(legs(Vec2(-100, 100), {{10, kPi / 2, 11}, {1e9, 0.0, 10}}), Vec2(500, 210))};
    check_result_contains(b.write(f.path), "{kind: tsa_lane, tsa: tss, max_deg: 90, min_fraction: 0.75, reason: r}", true, "of 500 m");
  }
}

TEST_CASE("rule6_speed: eq. 4.11 limit in each visibility phase", "[tools][expectations]") {
  TempFile f("rule6.lcmlog");
  RunBuilder b;
  b.duration_s = 60;
  b.sight = [](double t) { return t < 30.0 ? 0.5 : 0.25; };  // limits 7.5 and 4.375 m/s (v_max 10)
  SECTION("7.5 then 4.375 m/s after 3 s: pass") {
    b.ships = {own(legs(Vec2(-300, 0), {{33, 0.0, 7.5}, {1e9, 0.0, 4.375}}))};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: rule6_speed, settle_s: 5, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(r.measured ==
          "sight 0.50 from 0 s: max 7.50 m/s (limit 7.500); sight 0.25 from 30 s: max 4.38 m/s (limit 4.375)");
    CHECK_FALSE(check_one(log, "{kind: rule6_speed, settle_s: 2, reason: r}").pass);  // still 7.5 at 32 s
  }
  SECTION("too fast in the second phase, or too slow in the first") {
    b.ships = {own(legs(Vec2(-300, 0), {{33, 0.0, 7.5}, {1e9, 0.0, 5.0}}))};
    CHECK_FALSE(check_one(b.write(f.path), "{kind: rule6_speed, settle_s: 5, reason: r}").pass);
    b.ships = {own(legs(Vec2(-300, 0), {{33, 0.0, 6.0}, {1e9, 0.0, 4.375}}))};
    CHECK_FALSE(check_one(b.write(f.path), "{kind: rule6_speed, settle_s: 5, reason: r}").pass);
  }
}

TEST_CASE("goal_reached and route_found", "[tools][expectations]") {
  TempFile f("goal.lcmlog");
  RunBuilder b;
  b.duration_s = 60;
  b.ships = {own(legs(Vec2(-100, 0), {{50, 0.0, 10}, {1e9, 0.0, 0}}))};  // at (400, 0) from 50 s
  SECTION("reached at 50 s") {
    b.events = {make_event("r1", event_t::KIND_GOAL_REACHED, 50000000, "own")};
    b.routes = {make_route("r1", 0, "own", {{-100, 0}, {400, 0}})};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: goal_reached, within_s: 60, reason: r}");
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(r.measured == "at 50.0 s, 0.0 m from it at 0.00 m/s");
    CHECK_FALSE(check_one(log, "{kind: goal_reached, within_s: 40, reason: r}").pass);
    check_result(log, "{kind: route_found, reason: r}", true, "valid at 0.0 s: 1 polygons, path 0.50 km");
  }
  SECTION("never reached, no valid route") {
    route_t bad = make_route("r1", 0, "own", {});
    bad.valid = false;
    bad.reason = "goal on land";
    b.routes = {bad};
    const RunLog log = b.write(f.path);
    const auto r = check_one(log, "{kind: goal_reached, within_s: 60, reason: r}");
    INFO("r: " << r.measured);
    CHECK_FALSE(r.pass);
    CHECK(r.measured == "not reached; 0 m short at the end (60 s)");
    check_result(log, "{kind: route_found, reason: r}", false, "no valid route (goal on land)");
  }
}

TEST_CASE("keeps_starboard: offset to starboard of a channel's centre line", "[tools][expectations]") {
  TempFile f("channel.lcmlog");
  RunBuilder b;
  b.duration_s = 120;
  const std::string entry =
      "{kind: keeps_starboard, centreline: [[-500, 0], [500, 0]], end_margin_lengths: 2, reason: r}";
  SECTION("eastbound 20 m south of the line: 2.5 beams to starboard") {
    b.ships = {own(east_from(-600, -20))};
    const auto r = check_one(b.write(f.path), entry);
    INFO("r: " << r.measured);
    CHECK(r.pass);
    CHECK(contains(r.measured, "least 20.0 m to starboard (2.5 beams)"));
    CHECK(contains(r.measured, "over 880 m of 1000 m"));  // 60 m left out at each end
  }
  SECTION("10 m north of it: port side") {
    b.ships = {own(east_from(-600, 10))};
    const auto r = check_one(b.write(f.path), entry);
    INFO("r: " << r.measured);
    CHECK_FALSE(r.pass);
    CHECK(contains(r.measured, "least -10.0 m to PORT"));
  }
  SECTION("north only within the end margin") {
    // North of the line up to x = -460 (arc 40 m < the 60 m margin), then south of it.
    b.ships = {own(legs(Vec2(-600, 10), {{14, 0.0, 10}, {2, -kPi / 2, 15}, {1e9, 0.0, 10}}))};
    CHECK(check_one(b.write(f.path), entry).pass);
  }
}

TEST_CASE("parse_expectations rejects bad entries naming the file, line and field", "[tools][expectations]") {
  auto error_of = [](const std::string& yaml) {
    try {
      parse_expectations(yaml, "case.yaml");
    } catch (const ExpectationError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK(error_of("- {kind: passez, reason: r}")
            .rfind("case.yaml:1:10: expectations[0].kind: unknown kind 'passez' (kinds: no_collision, "
                   "min_hull_distance, passes,",
                   0) == 0);
  CHECK(error_of("- {kind: no_collision, reason: r}\n- {kind: min_hull_distance, min_lenghts: 2, reason: r}") ==
        "case.yaml:2:29: expectations[1].min_lenghts: unknown field of kind 'min_hull_distance' (fields: kind, "
        "ship, reason, other, min_lengths, min_m)");
  CHECK(error_of("- {kind: no_collision}") ==
        "case.yaml:1:3: expectations[0]: needs a one-line reason: why a master mariner expects this");
  CHECK(error_of("- {kind: goal_reached, within_s: soon, reason: r}") ==
        "case.yaml:1:34: expectations[0].within_s: expected a number, got 'soon'");
  CHECK(error_of("- {kind: speed_kept, min_frac: 1.5, reason: r}") ==
        "case.yaml:1:32: expectations[0].min_frac: expected a value in [0, 1], got 1.5");
  CHECK(error_of("- {kind: passes, other: b, reason: r}") ==
        "case.yaml:1:3: expectations[0]: kind 'passes' needs the field 'side' (port or starboard)");
  CHECK(error_of("- {kind: passes, other: b, side: left, reason: r}") ==
        "case.yaml:1:34: expectations[0].side: expected port or starboard, got 'left'");
  CHECK(contains(error_of("- {kind: min_hull_distance, min_m: 5, min_lengths: 2, reason: r}"),
                 "needs exactly one of min_lengths and min_m"));
  CHECK(contains(error_of("- {kind: min_hull_distance, reason: r}"), "needs exactly one of min_lengths and min_m"));
  CHECK(error_of("kind: no_collision") == "case.yaml:1:1: expectations: expected a list of {kind: ..., reason: ...}");
  CHECK(contains(error_of("- {kind: expected_path, points: [[0, 0]]}"),
                 "expected a list of at least two [x, y] points"));
  // Annotations need no reason; an empty list is no error.
  CHECK(error_of("- {kind: expected_path, points: [[0, 0], [1, 1]]}\n- {kind: plot_at, times_s: [10, 20]}") ==
        "(no error)");
  CHECK(parse_expectations("", "case.yaml").empty());
}

TEST_CASE("load_expectations reads a scenario file with its line numbers, and references are validated",
          "[tools][expectations]") {
  TempFile f("scenario.yaml");
  {
    std::ofstream o(f.path);
    o << "name: x\n"
         "expectations:\n"
         "  - {kind: no_collision, reason: r}\n"
         "  - kind: passes\n"
         "    other: ghost\n"
         "    side: port\n"
         "    reason: r\n";
  }
  const std::vector<Expectation> es = load_expectations(f.path);
  REQUIRE(es.size() == 2);
  CHECK(es[1].where == f.path + ":4:5: expectations[1]");
  CHECK(es[1].text("side") == "port");
  TempFile log("validate.lcmlog");
  RunBuilder b;
  b.duration_s = 1;
  b.ships = {own(east_from(0)), other(still(Vec2(0, 100)))};
  const RunLog run = b.write(log.path);
  REQUIRE(run.scenario);
  try {
    validate_expectations(es, *run.scenario);
    FAIL("no error");
  } catch (const ExpectationError& e) {
    CHECK(std::string(e.what()) == f.path + ":4:5: expectations[1].other: the scenario has no ship 'ghost'");
  }
  CHECK_THROWS_WITH(check_expectations(run, parse_expectations("[{kind: tsa_zone, tsa: tsx, reason: r}]", "t")),
                    "t:1:2: expectations[0].tsa: the scenario has no TSA 'tsx' (TSAs: tss)");
  CHECK_THROWS_WITH(check_expectations(run, parse_expectations("[{kind: passes, other: own, side: port, reason: r}]",
                                                               "t")),
                    "t:1:2: expectations[0].other: 'own' is the ship itself");
  CHECK_THROWS_AS(load_expectations(f.path + ".missing"), ExpectationError);
}

TEST_CASE("plot annotations and the results table", "[tools][expectations]") {
  TempFile f("annotations.lcmlog");
  RunBuilder b;
  b.ships = {own(east_from(-500)), other(still(Vec2(0, 100)))};  // closest approach at 50 s
  const RunLog log = b.write(f.path);
  const auto es = parse_expectations(
      "[{kind: expected_path, points: [[0, 0], [10, 0]]}, {kind: no_collision, reason: 'why not'}]", "t");
  const auto paths = expected_paths(es);
  REQUIRE(paths.size() == 1);
  CHECK(paths[0].points_m.size() == 2);
  CHECK(plan_plot_times(es, log) == std::vector<double>{30.0, 50.0});
  CHECK(plan_plot_times(parse_expectations("[{kind: plot_at, times_s: [12, 5, 5.5]}]", "t"), log) ==
        std::vector<double>{5.0, 12.0});
  CaseResult c;
  c.name = "case_x";
  c.results = check_expectations(log, es);
  REQUIRE(c.results.size() == 1);
  CHECK(c.pass());
  CaseResult broken;
  broken.name = "case_y";
  broken.error = "helmsman-run exited with 1";
  CHECK_FALSE(broken.pass());
  const std::string table = format_results_table({c, broken}, true);
  CHECK(contains(table, "case_x  no collision of own  none in 100.0 s"));
  CHECK(contains(table, "    why: why not"));
  CHECK(contains(table, "case_y  (run)"));
  CHECK(contains(table, "1 of 1 expectations passed; 1 of 2 cases failed"));
}
