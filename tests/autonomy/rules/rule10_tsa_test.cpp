#include "autonomy_process/local_planner/rules/rule10_tsa.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

namespace {
// TSA along x at the origin: 1000 m long, 300 m wide, separation zone 60 m.
// Lane 1 (eastbound) at y in [-150, -30], lane 2 (westbound) in [30, 150].
Tsa test_tsa(double length = 1000.0) {
  Tsa t;
  t.name = "tsa";
  t.center_m = {0, 0};
  t.angle_rad = 0.0;
  t.length_m = length;
  t.width_m = 300.0;
  t.separation_width_m = 60.0;
  return t;
}

NavMesh open_water() { return NavMesh({{{-2000, -2000}, {2000, -2000}, {2000, 2000}, {-2000, 2000}}}); }

struct TsaWorld {
  NavMesh mesh = open_water();
  Route route;
  TestWorld w;
  TsaWorld(const ShipSnapshot& own, const Vec2& goal, double tsa_length = 1000.0) : w(own) {
    w.scenario.tsas = {test_tsa(tsa_length)};
    route = mesh.plan(own.position_m, goal);
    w.view.navmesh = &mesh;
    w.view.route = &route;
    w.goal(goal.x(), goal.y());
  }
};

int count_kind(const BehaviorData& d, SourceKind k) {
  int n = 0;
  for (const auto& s : d.sources) n += s.kind == k;
  return n;
}
}  // namespace

TEST_CASE("Rule 10 TSA frame and lanes (scenario.h: lane 1 right of the centre line, along angle)", "[rule10]") {
  const TsaFrame f(test_tsa());
  CHECK(f.lane_width_m == Approx(120.0));
  CHECK(f.lane_of({0, -90}) == 1);
  CHECK(f.lane_of({0, 90}) == 2);
  CHECK(f.lane_of({0, 0}) == 0);
  CHECK(f.lane_of({0, 200}) == -1);
  CHECK(f.lane_direction(1).x() == Approx(1.0));
  CHECK(f.lane_direction(2).x() == Approx(-1.0));
  SECTION("rotated TSA: lane 1 still to the right seen along the angle") {
    Tsa t = test_tsa();
    t.angle_rad = 0.5 * kPi;  // along north: lane 1 is the eastern half
    const TsaFrame g(t);
    CHECK(g.lane_of({90, 0}) == 1);
    CHECK(g.lane_of({-90, 0}) == 2);
  }
}

TEST_CASE("Rule 10 relation to the route and alg. 6 distance", "[rule10]") {
  const Tsa t = test_tsa();
  const NavMesh big = open_water();
  SECTION("inside / partly / outside") {
    const Route r = big.plan({-1500, 0}, {1500, 0});
    CHECK(tsa_route_relation(t, big, r) == TsaRelation::inside);
    const NavMesh west({{{-2000, -2000}, {0, -2000}, {0, 2000}, {-2000, 2000}}});
    const Route rw = west.plan({-1500, 0}, {-100, 0});
    CHECK(tsa_route_relation(t, west, rw) == TsaRelation::partly_inside);
    const NavMesh far({{{-2000, 500}, {2000, 500}, {2000, 2000}, {-2000, 2000}}});
    const Route rf = far.plan({-1500, 1000}, {1500, 1000});
    CHECK(tsa_route_relation(t, far, rf) == TsaRelation::outside);
    // Against the whole mesh: a route through one polygon of a mesh that
    // holds the whole TSA in two.
    const NavMesh two({{{-2000, -2000}, {0, -2000}, {0, 2000}, {-2000, 2000}},
                       {{0, -2000}, {2000, -2000}, {2000, 2000}, {0, 2000}}});
    const Route r2 = two.plan({-1500, 0}, {-100, 300});
    CHECK(tsa_route_relation(t, two, r2) == TsaRelation::partly_inside);
    CHECK(tsa_mesh_relation(t, two) == TsaRelation::inside);
    CHECK(tsa_mesh_relation(t, west) == TsaRelation::partly_inside);
  }
  SECTION("alg. 6: inside 0; ahead the distance; behind negative") {
    CHECK(tsa_distance({0, -90}, {1500, 0}, t) == 0.0);
    CHECK(tsa_distance({-900, -90}, {1500, 0}, t) == Approx(400.0));
    // Both ends behind on the way to the target: the nearer end's x.
    CHECK(tsa_distance({900, 0}, {1500, 0}, t) == Approx(-1400.0));
    // One end behind, mean behind: the mean.
    CHECK(tsa_distance({300, 400}, {300, 1500}, t) < 0.0);
  }
}

TEST_CASE("Rule 10 through passage uses the correct lane", "[rule10]") {
  Rule10Tsa m;
  SECTION("eastbound from the west: lane 1, entry -> exit on the lane centre line") {
    TsaWorld tw(ship("own", -900, -90, 0.0, 5.0), {900, -90});
    BehaviorData d;
    m.process(tw.w.view, d);
    REQUIRE(m.decisions().size() == 1);
    CHECK(m.decisions()[0].action == TsaAction::through);
    CHECK(m.decisions()[0].lane == 1);
    CHECK(count_kind(d, SourceKind::directed_line) == 2);
    CHECK(count_kind(d, SourceKind::multi_line) == 1);  // round the zone + westbound lane
    // In the lane the pull runs east, along the lane.
    const Vec2 f = field_force(d.sources, {0, -90}, 0.0);
    CHECK(f.x() > 0.0);
    CHECK(std::abs(f.y()) < 1e-9);
    // Next to the separation zone the force pushes away from it.
    CHECK(field_force(d.sources, {0, -35}, 0.0).y() < 0.0);
  }
  SECTION("westbound: lane 2") {
    TsaWorld tw(ship("own", 900, 90, kPi, 5.0), {-900, 90});
    BehaviorData d;
    m.process(tw.w.view, d);
    CHECK(m.decisions()[0].lane == 2);
    CHECK(field_force(d.sources, {0, 90}, 0.0).x() < 0.0);
  }
  SECTION("eastbound from north of the TSA into its eastbound lane: lane 1, fenced off from the wrong lane") {
    // The path runs from north of the TSA into lane 1 (goal at its east end).
    TsaWorld tw(ship("own", -900, 300, 0.0, 5.0), {480, -90});
    BehaviorData d;
    m.process(tw.w.view, d);
    REQUIRE(m.decisions()[0].on_path);
    CHECK(m.decisions()[0].action == TsaAction::through);
    CHECK(m.decisions()[0].lane == 1);
    // Just north of the TSA: kept out of the westbound lane.
    CHECK(field_force(d.sources, {0, 170}, 0.0).y() > 0.0);
  }
  SECTION("alongside the lane: a helper point ahead, joined at 30 deg, instead of turning back") {
    // The path to a goal in the lane enters it from the side.
    TsaWorld tw(ship("own", 0, -250, 0.0, 5.0), {400, -90});
    BehaviorData d;
    m.process(tw.w.view, d);
    REQUIRE(m.decisions()[0].action == TsaAction::through);
    const PotentialSource* first = nullptr;
    for (const auto& s : d.sources)
      if (s.kind == SourceKind::directed_line) {
        first = &s;
        break;
      }
    REQUIRE(first);
    CHECK(first->points_m[1].y() == Approx(-90.0));
    CHECK(first->points_m[1].x() == Approx(160.0 / std::tan(deg(30.0))));  // 277 m ahead
  }
}

TEST_CASE("Rule 10 crossing at right angles or going round", "[rule10]") {
  Rule10Tsa m;
  SECTION("crossing in the middle: lined up perpendicular before the edge") {
    TsaWorld tw(ship("own", 100, -600, 0.5 * kPi, 5.0), {-200, 600});
    BehaviorData d;
    m.process(tw.w.view, d);
    REQUIRE(m.decisions()[0].action == TsaAction::cross);
    REQUIRE(d.sources.size() == 2);
    const PotentialSource& across = d.sources[1];
    // Both ends at the same x: perpendicular to the traffic flow.
    CHECK(across.points_m[0].x() == Approx(across.points_m[1].x()));
    CHECK(across.points_m[1].y() == Approx(150.0));
    CHECK(across.points_m[0].y() == Approx(-150.0 - 50.0));  // one turning radius (5 / 0.1) outside
    // Inside the TSA the pull is straight across.
    const Vec2 f = field_force(d.sources, {across.points_m[0].x(), 0.0}, 0.0);
    CHECK(f.y() > 0.0);
    CHECK(std::abs(f.x()) < 1e-9);
  }
  SECTION("own inside while crossing: straight across from where it is") {
    TsaWorld tw(ship("own", 50, -100, 0.5 * kPi, 5.0), {-200, 600});
    BehaviorData d;
    m.process(tw.w.view, d);
    REQUIRE(d.sources.size() == 1);
    CHECK(d.sources[0].points_m[1].x() == Approx(50.0));
    CHECK(d.sources[0].points_m[1].y() == Approx(150.0));
  }
  SECTION("track crosses near the end: go round (block)") {
    TsaWorld tw(ship("own", 480, -600, 0.5 * kPi, 5.0), {480, 600});
    BehaviorData d;
    m.process(tw.w.view, d);
    CHECK(m.decisions()[0].action == TsaAction::go_round);
    CHECK(count_kind(d, SourceKind::multi_line) == 1);
    CHECK(count_kind(d, SourceKind::directed_line) == 0);
  }
  SECTION("a short TSA: going round is at most 1.25 x the crossing path") {
    TsaWorld tw(ship("own", 0, -600, 0.5 * kPi, 5.0), {0, 600}, 200.0);
    BehaviorData d;
    m.process(tw.w.view, d);
    CHECK(m.decisions()[0].action == TsaAction::go_round);
  }
}

TEST_CASE("Rule 10 blocks", "[rule10]") {
  Rule10Tsa m;
  SECTION("a TSA just behind the ship, off its path, is of no concern") {
    // 60 m past its east end, within the margin (2 x 20 m + 10 / 0.1 m).
    TsaWorld tw(ship("own", 560, 0, 0.0, 5.0), {1500, 0});
    BehaviorData d;
    m.process(tw.w.view, d);
    CHECK_FALSE(m.decisions()[0].on_path);
    CHECK(m.decisions()[0].path_distance_m == Approx(60.0));
    CHECK(m.decisions()[0].distance_m < 0.0);
    CHECK(m.decisions()[0].action == TsaAction::ignore);
    CHECK(d.sources.empty());
  }
  SECTION("a TSA behind the ship that its path leads back into is blocked") {
    // Path own -> (1000, 300) -> (-900, 0): the next target lies ahead
    // (north-east), the TSA behind, and the path's last leg runs back
    // through it (entering at x = 50).
    TestWorld w(ship("own", 600, 0, 0.0, 5.0));
    w.scenario.tsas = {test_tsa()};
    NavMesh mesh = open_water();
    Route r = mesh.plan({600, 0}, {-900, 0});
    r.path_m = {{600, 0}, {1000, 300}, {-900, 0}};
    w.view.navmesh = &mesh;
    w.view.route = &r;
    w.goal(-900, 0);
    BehaviorData d;
    m.process(w.view, d);
    CHECK(m.decisions()[0].on_path);
    CHECK(m.decisions()[0].action == TsaAction::block);
    REQUIRE(d.sources.size() == 1);
    CHECK(d.sources[0].strength_m == Approx(40.0));  // 2 ship lengths
    CHECK(d.sources[0].points_m.size() == 5);        // closed rectangle
  }
  SECTION("partly inside the route: block") {
    TestWorld w(ship("own", -1500, 0, 0.0, 5.0));
    w.scenario.tsas = {test_tsa()};
    const NavMesh west({{{-2000, -2000}, {0, -2000}, {0, 2000}, {-2000, 2000}}});
    const Route r = west.plan({-1500, 0}, {-100, 300});
    w.view.navmesh = &west;
    w.view.route = &r;
    w.goal(-100, 300);
    BehaviorData d;
    m.process(w.view, d);
    CHECK(m.decisions()[0].relation == TsaRelation::partly_inside);
    CHECK(m.decisions()[0].action == TsaAction::block);
  }
}

TEST_CASE("Rule 10 lane following test for rule 18", "[rule10]") {
  TestWorld w(ship("own", 0, -90, deg(30.0), 5.0));
  w.scenario.tsas = {test_tsa()};
  CHECK(following_tsa_lane(w.view, deg(45.0)));
  w.view.own.heading_rad = kPi;  // against the lane
  CHECK_FALSE(following_tsa_lane(w.view, deg(45.0)));
  w.view.own.position_m = {0, 90};  // westbound lane
  CHECK(following_tsa_lane(w.view, deg(45.0)));
}

TEST_CASE("Rule 10 concerns only a TSA on the intended path or close to it", "[rule10]") {
  Rule10Tsa m;
  // Margin: 2 x 20 m + 1 x 10 m/s / 0.1 rad/s = 140 m.
  SECTION("margin from ship size and turning radius") {
    TsaWorld tw(ship("own", -900, 800, 0.0, 5.0), {900, 800});
    CHECK(m.config().margin_lengths == Approx(2.0));
    CHECK(m.config().margin_radii == Approx(1.0));
  }
  SECTION("a path parallel to the TSA 650 m north of it: ignored, although the route polygon holds the TSA") {
    TsaWorld tw(ship("own", -900, 800, 0.0, 5.0), {900, 800});
    REQUIRE(tsa_route_relation(test_tsa(), tw.mesh, tw.route) == TsaRelation::inside);
    BehaviorData d;
    m.process(tw.w.view, d);
    CHECK_FALSE(m.decisions()[0].on_path);
    CHECK(m.decisions()[0].path_distance_m == Approx(650.0));
    CHECK(m.decisions()[0].action == TsaAction::ignore);
    CHECK(d.sources.empty());
  }
  SECTION("a path 100 m north of the TSA, within the margin: the lane is used by choice") {
    TsaWorld tw(ship("own", -900, 250, 0.0, 5.0), {900, 250});
    BehaviorData d;
    m.process(tw.w.view, d);
    CHECK(m.decisions()[0].path_distance_m == Approx(100.0));
    CHECK(m.decisions()[0].action == TsaAction::through);
    CHECK(m.decisions()[0].lane == 1);
    SECTION("... unless its way in is obstructed by a ship not proceeding with the flow: passed on the path") {
      // A stopped sailing vessel (size 15 m) at the lane entry: within
      // 4 x (20 + 15) m of the way in.
      tw.w.view.others = {ship("yacht", -500, -90, 0.0, 0.0, VesselType::sailing, 15.0, 4.0)};
      BehaviorData d2;
      m.process(tw.w.view, d2);
      CHECK(m.decisions()[0].action == TsaAction::ignore);
      CHECK(d2.sources.empty());
      // A ship under way in the lane with its flow is no obstruction.
      tw.w.view.others = {ship("coaster", -500, -90, 0.0, 5.0)};
      BehaviorData d3;
      m.process(tw.w.view, d3);
      CHECK(m.decisions()[0].action == TsaAction::through);
    }
  }
  SECTION("a ship that began to join a lane by choice keeps joining it when it comes alongside outside it") {
    TsaWorld start(ship("own", -900, 250, 0.0, 5.0), {900, 250});
    BehaviorData d;
    m.process(start.w.view, d);
    REQUIRE(m.decisions()[0].action == TsaAction::through);
    // Alongside the lane, 100 m off it, without having entered (measured
    // with the search-tree combiner in evaluation 5.1.5): still joining.
    TsaWorld alongside(ship("own", 0, 250, -0.3, 9.0), {900, 250});
    BehaviorData d2;
    m.process(alongside.w.view, d2);
    CHECK(m.decisions()[0].action == TsaAction::through);
    CHECK(m.decisions()[0].lane == 1);
    CHECK_FALSE(d2.sources.empty());
    // Idempotent: the same tick again decides the same.
    BehaviorData d3;
    m.process(alongside.w.view, d3);
    CHECK(m.decisions()[0].action == TsaAction::through);
    // For another goal the commitment is gone: on its path again.
    TsaWorld other_goal(ship("own", 0, 250, 0.0, 9.0), {900, 260});
    BehaviorData d4;
    m.process(other_goal.w.view, d4);
    CHECK(m.decisions()[0].action == TsaAction::ignore);
  }
  SECTION("a ship already alongside a lane its path does not enter stays on its path") {
    TsaWorld tw(ship("own", 0, -250, 0.0, 5.0), {900, -250});
    BehaviorData d;
    m.process(tw.w.view, d);
    CHECK(m.decisions()[0].path_distance_m == Approx(100.0));
    CHECK(m.decisions()[0].action == TsaAction::ignore);
    CHECK(d.sources.empty());
  }
  SECTION("a path along the lane to a goal beside it leaves from the side at 30 deg, not at the end") {
    TsaWorld tw(ship("own", -900, -90, 0.0, 5.0), {200, -290});
    BehaviorData d;
    m.process(tw.w.view, d);
    REQUIRE(m.decisions()[0].action == TsaAction::through);
    const PotentialSource* last = nullptr;
    for (const auto& s : d.sources)
      if (s.kind == SourceKind::directed_line) last = &s;
    REQUIRE(last);
    // Exit where a 30 deg leg from the centre line (y = -90) reaches the
    // goal 200 m south of it, x = 200 - 200 / tan(30 deg) = -146, less the
    // fillet of the turn out, r tan(15 deg) with r = 10 / 0.1 = 100 m.
    CHECK(last->points_m[1].x() == Approx(200.0 - 200.0 / std::tan(deg(30.0)) - 100.0 * std::tan(deg(15.0))));
    CHECK(last->points_m[1].y() == Approx(-90.0));
  }
  SECTION("the path through it (not own -> goal) decides: a route corner south of the TSA") {
    // Funnel path own -> corner -> goal dips through the TSA; own -> goal
    // alone would pass 350 m north of it.
    TestWorld w(ship("own", -900, 500, 0.0, 5.0));
    w.scenario.tsas = {test_tsa()};
    NavMesh mesh = open_water();
    Route r = mesh.plan({-900, 500}, {900, 500});
    r.path_m = {{-900, 500}, {0, -300}, {900, 500}};
    w.view.navmesh = &mesh;
    w.view.route = &r;
    w.goal(900, 500);
    BehaviorData d;
    m.process(w.view, d);
    CHECK(m.decisions()[0].on_path);
    CHECK(m.decisions()[0].action != TsaAction::ignore);
  }
}

TEST_CASE("Rule 10 path helpers", "[rule10]") {
  const Tsa t = test_tsa();  // x in [-500, 500], y in [-150, 150]
  SECTION("clip: where the path first enters and last leaves") {
    const auto c = clip_path_to_tsa({{-900, -90}, {0, -90}, {900, -90}}, t);
    REQUIRE(c);
    CHECK(c->entry_m.x() == Approx(-500.0));
    CHECK(c->exit_m.x() == Approx(500.0));
    CHECK(c->after_exit == 2);
    CHECK_FALSE(clip_path_to_tsa({{-900, 300}, {900, 300}}, t));
    const auto in = clip_path_to_tsa({{0, 0}, {0, 900}}, t);  // from inside, out to the north
    REQUIRE(in);
    CHECK(in->entry_m.y() == Approx(0.0));
    CHECK(in->exit_m.y() == Approx(150.0));
  }
  SECTION("distance of a path to the rectangle") {
    CHECK(path_tsa_distance({{-900, 300}, {900, 300}}, t) == Approx(150.0));
    CHECK(path_tsa_distance({{800, 0}, {900, 0}}, t) == Approx(300.0));
    CHECK(path_tsa_distance({{-900, -90}, {900, -90}}, t) == 0.0);
    CHECK(path_tsa_distance({{600, 0}}, t) == Approx(100.0));
  }
}
