#include "tools/lib/run_summary.h"

#include "tools/log_fixture.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

namespace {

OrientedRect rect(double x, double y, double heading, double length, double beam) {
  OrientedRect r;
  r.center_m = Vec2(x, y);
  r.heading_rad = heading;
  r.length_m = length;
  r.beam_m = beam;
  return r;
}

// alpha (cargo 100 x 20) runs east 1 m per tick from the origin for ticks
// 0..3; bravo (yacht 12 x 4) lies still at (3, 60).
RunLog two_ship_log(const std::string& path, bool with_events) {
  {
    LogWriter w(path);
    w.write("SCENARIO", make_scenario("r1"));
    for (int64_t k = 0; k < 4; ++k)
      w.write("WORLD_STATE", make_world_state("r1", k, {make_ship("alpha", static_cast<double>(k), 0, 0, 10),
                                                       make_ship("bravo", 3, 60)}));
    if (with_events) {
      w.write("EVENTS", make_event("r1", event_t::KIND_GOAL_REACHED, 300000, "alpha", "", 3, 0));
      w.write("EVENTS", make_event("r1", event_t::KIND_RUN_END, 300000, ""));
    }
  }
  return read_run_log(path);
}

}  // namespace

TEST_CASE("hull_distance_m between two oriented rectangles", "[tools][summary]") {
  SECTION("side by side along x: the gap between the ends") {
    CHECK(hull_distance_m(rect(0, 0, 0, 10, 2), rect(20, 0, 0, 10, 2)) == Approx(10.0));
  }
  SECTION("overlapping or touching: 0") {
    CHECK(hull_distance_m(rect(0, 0, 0, 10, 2), rect(4, 1, 0.3, 10, 2)) == 0.0);
    CHECK(hull_distance_m(rect(0, 0, 0, 10, 2), rect(10, 0, 0, 10, 2)) == 0.0);
  }
  SECTION("one turned north: B spans y 5..15 at x -1..1, A spans y -1..1") {
    CHECK(hull_distance_m(rect(0, 0, 0, 10, 2), rect(0, 10, kPi / 2, 10, 2)) == Approx(4.0));
  }
  SECTION("corner to corner: diagonal gap") {
    // A's corner (5, 1), B's corner (8, 5): 3-4-5 triangle.
    CHECK(hull_distance_m(rect(0, 0, 0, 10, 2), rect(13, 6, 0, 10, 2)) == Approx(5.0));
  }
}

TEST_CASE("summarize: distance, final pose, closest approach, goals", "[tools][summary]") {
  TempFile f("summary.lcmlog");
  const RunSummary s = summarize(two_ship_log(f.path, true));
  CHECK(s.run_id == "r1");
  CHECK(s.scenario_name == "test_strait");
  CHECK(s.ticks == 4);
  CHECK(s.duration_s() == Approx(0.3));
  CHECK(s.run_end_event);
  CHECK(s.collisions.empty());
  REQUIRE(s.ships.size() == 2);
  const ShipSummary& a = s.ships[0];
  CHECK(a.name == "alpha");
  CHECK(a.vessel_class == "cargo");
  CHECK(a.distance_m == Approx(3.0));
  CHECK(a.start_m == Vec2(0, 0));
  CHECK(a.final_m == Vec2(3, 0));
  REQUIRE(a.goals.size() == 1);
  CHECK(a.goals[0].t_s == Approx(0.3));
  REQUIRE(a.closest.size() == 1);
  CHECK(a.closest[0].other == "bravo");
  CHECK(a.closest[0].centre_m == Approx(60.0));
  CHECK(a.closest[0].centre_t_s == Approx(0.3));
  // alpha's hull reaches y = 10, bravo's starts at y = 58; their x ranges
  // overlap at every tick, so the first tick holds the minimum.
  CHECK(a.closest[0].hull_m == Approx(48.0));
  CHECK(a.closest[0].hull_t_s == 0.0);
  const ShipSummary& b = s.ships[1];
  CHECK(b.distance_m == 0.0);
  CHECK(b.goals.empty());
  REQUIRE(b.closest.size() == 1);
  CHECK(b.closest[0].other == "alpha");
  CHECK(b.closest[0].centre_m == Approx(60.0));
}

TEST_CASE("format_summary: a few readable lines", "[tools][summary]") {
  TempFile f("summary_text.lcmlog");
  SECTION("complete run") {
    CHECK(format_summary(two_ship_log(f.path, true)) ==
          "run 'r1', scenario 'test_strait': 0.3 s sim time (0.0 .. 0.3 s), 4 ticks, 2 ships\n"
          "  alpha (cargo, power_driven, 100.0 x 20.0 m): 3.0 m travelled, final (3.0, 0.0) m at 10.0 m/s; "
          "goal reached at 0.3 s; closest bravo 60.0 m at 0.3 s (hull 48.0 m at 0.0 s)\n"
          "  bravo (yacht, sailing, 12.0 x 4.0 m): 0.0 m travelled, final (3.0, 60.0) m at 0.0 m/s; "
          "no goal reached; closest alpha 60.0 m at 0.3 s (hull 48.0 m at 0.0 s)\n"
          "collisions: none\n"
          "warnings and errors: none\n");
  }
  SECTION("a killed run says so") {
    const std::string text = format_summary(two_ship_log(f.path, false));
    CHECK(text.substr(0, text.find('\n')) ==
          "run 'r1', scenario 'test_strait': 0.3 s sim time (0.0 .. 0.3 s), 4 ticks, 2 ships, no run-end event");
  }
}

TEST_CASE("collisions: events once per pair and instant, flags without event", "[tools][summary]") {
  TempFile f("collisions.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    w.write("WORLD_STATE", make_world_state("r1", 0, {make_ship("alpha", 0, 0), make_ship("bravo", 40, 0),
                                                     make_ship("charlie", 500, 0)}));
    w.write("WORLD_STATE",
            make_world_state("r1", 1, {make_ship("alpha", 0, 0, 0, 0, true), make_ship("bravo", 40, 0, 0, 0, true),
                                       make_ship("charlie", 500, 0)}));
    // Both ships of the pair report the same collision.
    w.write("EVENTS", make_event("r1", event_t::KIND_COLLISION, 100000, "alpha", "bravo", 45, 1));
    w.write("EVENTS", make_event("r1", event_t::KIND_COLLISION, 100000, "bravo", "alpha", 45, 1));
    // charlie's collided flag comes up without an event (lost with the log tail).
    w.write("WORLD_STATE", make_world_state("r1", 2, {make_ship("alpha", 0, 0, 0, 0, true),
                                                     make_ship("bravo", 40, 0, 0, 0, true),
                                                     make_ship("charlie", 501, 2, 0, 0, true)}));
  }
  const RunLog log = read_run_log(f.path);
  const std::vector<CollisionRecord> cs = collisions_of(log);
  REQUIRE(cs.size() == 2);
  CHECK(cs[0].ship == "alpha");
  CHECK(cs[0].other == "bravo");
  CHECK(cs[0].t_s == 0.1);
  CHECK(cs[0].position_m == Vec2(45, 1));
  CHECK(cs[1].ship == "charlie");
  CHECK(cs[1].other.empty());
  CHECK(cs[1].t_s == 0.2);
  CHECK(cs[1].position_m == Vec2(501, 2));
  const RunSummary s = summarize(log);
  CHECK(s.ships[0].collided);
  CHECK(s.ships[0].closest[0].hull_m == 0.0);  // 100 m hulls 40 m apart overlap
  const std::string text = format_summary(s);
  CHECK(text.find("collision: alpha - bravo at 0.1 s, (45.0, 1.0) m\n") != std::string::npos);
  CHECK(text.find("collision: charlie at 0.2 s, (501.0, 2.0) m\n") != std::string::npos);
}

TEST_CASE("summary: command lag per ship, every warning and error, not reproducible", "[tools][summary]") {
  TempFile f("summary_problems.lcmlog");
  {
    LogWriter w(f.path);
    w.write("SCENARIO", make_scenario("r1"));
    for (int64_t k = 0; k < 3; ++k)
      w.write("WORLD_STATE", make_world_state("r1", k, {make_ship("alpha", 0, 0), make_ship("bravo", 40, 0)}));
    w.write("EVENTS", make_event("r1", event_t::KIND_WARNING, 100000, "alpha", "", 0, 0, "waiting for alpha since 5 s"));
    w.write("EVENTS", make_event("r1", event_t::KIND_ERROR, 200000, "alpha", "", 0, 0, "the autonomy process of alpha is lost"));
    LagStats lag;
    lag.samples = 2;
    lag.mean_ticks = 1.5;
    lag.p95_ticks = 2;
    lag.max_ticks = 2;
    lag.last_quarter_mean_ticks = 2.0;
    lag.last_quarter_max_ticks = 2;
    w.write("EVENTS", make_event("r1", event_t::KIND_INFO, 200000, "bravo", "", 0, 0, format_lag_stats(lag)));
    w.write("EVENTS", make_event("r1", event_t::KIND_RUN_END, 200000, "", "", 0, 0,
                                 "duration 0.2 s reached; NOT REPRODUCIBLE: continued without the autonomy of alpha"));
  }
  const RunSummary s = summarize(read_run_log(f.path));
  CHECK_FALSE(s.reproducible);
  REQUIRE(s.problems.size() == 2);
  CHECK(s.problems[0].kind == event_t::KIND_WARNING);
  CHECK(s.problems[1].ship == "alpha");
  CHECK_FALSE(s.ships[0].lag);
  REQUIRE(s.ships[1].lag);
  CHECK(s.ships[1].lag->mean_ticks == 1.5);
  const std::string text = format_summary(s);
  CHECK(text.find("  command lag bravo: mean 1.50, p95 2, max 2, last quarter mean 2.00 max 2 ticks (2 ticks measured)\n") !=
        std::string::npos);
  CHECK(text.find("NOT REPRODUCIBLE: duration 0.2 s reached; NOT REPRODUCIBLE") != std::string::npos);
  CHECK(text.find("warnings and errors: 2\n  WARNING at 0.1 s sim_process [alpha]: waiting for alpha since 5 s\n"
                  "  ERROR at 0.2 s sim_process [alpha]: the autonomy process of alpha is lost\n") != std::string::npos);
}

TEST_CASE("lag statistics: computed, formatted and parsed back", "[tools][summary]") {
  std::vector<int32_t> lags{0, 1, 1, 2, 0, 0, 3, 1};
  const LagStats s = lag_stats_of(lags);
  CHECK(s.samples == 8);
  CHECK(s.mean_ticks == Approx(1.0));
  CHECK(s.max_ticks == 3);
  CHECK(s.last_quarter_max_ticks == 3);  // the last two samples: 3, 1
  CHECK(s.last_quarter_mean_ticks == Approx(2.0));
  const auto back = parse_lag_stats(format_lag_stats(s));
  REQUIRE(back);
  CHECK(back->samples == 8);
  CHECK(back->max_ticks == 3);
  CHECK(back->p95_ticks == s.p95_ticks);
  CHECK(back->last_quarter_mean_ticks == Approx(2.0));
  CHECK_FALSE(parse_lag_stats("command lag [ticks]: samples=1"));
  CHECK_FALSE(parse_lag_stats("something else"));
}
