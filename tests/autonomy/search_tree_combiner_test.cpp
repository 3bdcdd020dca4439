// Search-tree combiner (SPEC section 4, thesis ch. 4.1.1.5 "Suchbaum",
// ch. 6.1-6.2): config and factory, single-cycle decisions, the best-first
// search against the exhaustive tree, determinism, and closed loops that
// step a simple kinematic ship (SPEC section 1, written here, not the
// simulator's) at 10 Hz, alone and with the full local planner.
#include "autonomy_process/local_planner/combiner.h"
#include "autonomy_process/local_planner/combiners/search_tree_combiner.h"
#include "autonomy_process/local_planner/local_planner.h"
#include "autonomy_process/local_planner/modules/route_bounds.h"
#include "autonomy_process/local_planner/modules/target.h"
#include "autonomy_process/local_planner/rules/rule17_stand_on.h"

#include "autonomy/closed_loop.h"
#include "autonomy_process/planner_params.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace helmsman;
using namespace helmsman::test;

namespace {

using Loop = ClosedLoop<SearchTreeCombiner>;

std::vector<const PlanNode*> chosen_path(const PlanDebug& d) {
  std::vector<const PlanNode*> out;
  for (const PlanNode& n : d.nodes)
    if (n.chosen) out.push_back(&n);
  return out;
}

}  // namespace

// Defaults and every key: tests/autonomy/planner_params_test.cpp.
TEST_CASE("search-tree config reads the shared keys, the factory knows it", "[search_tree]") {
  // The stand-on guard is rule 17's turn-time factor, declared by Rule17Config.
  CHECK(SearchTreeConfig{}.stand_on_guard_factor == Rule17Config{}.turn_time_factor);
  CHECK(SearchTreeConfig::from_params({{"rule17.turn_time_factor", 3.0}}).stand_on_guard_factor == 3.0);
  const auto c = SearchTreeConfig::from_params({{"search_tree.horizon_steps", 5.0}, {"combiner.ahead_angle_rad", 0.3}});
  CHECK(c.horizon_steps == 5);
  CHECK(c.target.ahead_angle_rad == 0.3);

  const auto names = combiner_names();
  CHECK(std::find(names.begin(), names.end(), "search_tree") != names.end());
  auto comb = make_combiner("search_tree", {});
  REQUIRE(comb);
  CHECK(std::string(comb->name()) == "search_tree");
}

TEST_CASE("search tree: single cycle decisions in open water", "[search_tree]") {
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  VesselClass cls;  // 20 x 5 m, v_max 10, a 0.5 / -0.5, omega 0.1 -> dt 5.2 s

  SECTION("target ahead: accelerate straight on; the plan spans 8 steps of 5.2 s") {
    SearchTreeCombiner comb;
    const Route route = mesh.plan({0, 0}, {900, 0});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 5.0, Vec2(900, 0)), {}, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(dbg.combiner == "search_tree");
    CHECK(u.v_target_mps == Approx(7.6));  // 5 + a_max * 5.2 s
    CHECK(u.a_mps2 == Approx(0.5));
    CHECK(u.psi_target_rad == Approx(0.0).margin(1e-9));
    CHECK(u.omega_radps == 0.0);
    const auto path = chosen_path(dbg);
    REQUIRE(path.size() == 9);
    CHECK(dbg.nodes[0].parent == -1);
    CHECK(path.back()->t_s == Approx(8 * 5.2));
  }
  SECTION("a point source dead ahead: the plan goes round it, to starboard, at speed") {
    SearchTreeCombiner comb;
    const Route route = mesh.plan({0, 0}, {900, 0});
    BehaviorData data;
    data.add(point_source(100.0, {250, 0}));
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.0, 10.0, Vec2(900, 0)), data, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.psi_target_rad < -0.1);      // starboard
    CHECK(u.v_target_mps >= 9.0);        // a course change, not a stop
    for (const PlanNode* n : chosen_path(dbg)) CHECK((Vec2(n->x_m, n->y_m) - Vec2(250, 0)).norm() > 60.0);
  }
  SECTION("a head-on give-way source (rule 14 line on own's port side): turn to starboard") {
    SearchTreeCombiner comb;
    const Route route = mesh.plan({-450, 0}, {500, 0});
    WorldView w = single_view(&mesh, &route, cls, {-450, 0}, 0.0, 10.0, Vec2(500, 0));
    Traffic other;
    other.pos = {200, 0};
    other.psi = kPi;
    other.v = 10.0;
    w.others = {other.snapshot()};
    BehaviorData data;
    PotentialSource line;  // rule_module.h side_line(): other -> own + d_side to port
    line.kind = SourceKind::line;
    line.origin = "rule14";
    line.other_ship = "other";
    line.strength_m = 160.0;
    line.points_m = {{200, 0}, {-450, 40}};
    data.add(line);
    PlanDebug dbg;
    const Command u = comb.combine(w, data, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.psi_target_rad < -0.1);
  }
  SECTION("crossing, give way (rule 15 source): starboard, the plan passes astern, never ahead") {
    // Case 5.1.10: the other comes from starboard heading 2.0 rad.
    SearchTreeCombiner comb;
    const Route route = mesh.plan({-400, 0}, {400, 0});
    WorldView w = single_view(&mesh, &route, cls, {-400, 0}, 0.0, 10.0, Vec2(400, 0));
    Traffic other;
    other.pos = {100, -300};
    other.psi = 2.0;
    other.v = 10.0;
    w.others = {other.snapshot()};
    BehaviorData data;
    PotentialSource line;  // rule_module.h give_way_line(): over the other ship, moving with it
    line.kind = SourceKind::movable_line;
    line.origin = "rule15";
    line.other_ship = "other";
    line.strength_m = 100.0;
    line.points_m = {other.pos - heading_vector(other.psi) * 30.0, other.pos + heading_vector(other.psi) * 30.0};
    line.speed_mps = other.v;
    line.heading_rad = other.psi;
    data.add(line);
    PlanDebug dbg;
    const Command u = comb.combine(w, data, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.psi_target_rad < -0.1);
    // Where the plan crosses the other's track, the other has passed.
    const auto path = chosen_path(dbg);
    const Vec2 h = heading_vector(other.psi);
    int crossings = 0;
    for (size_t i = 1; i < path.size(); ++i) {
      auto side = [&](const PlanNode* n) {
        const Vec2 q = other.pos + h * other.v * n->t_s;
        return cross(h, Vec2(n->x_m, n->y_m) - q);
      };
      if ((side(path[i - 1]) > 0.0) != (side(path[i]) > 0.0)) {
        ++crossings;
        const Vec2 q = other.pos + h * other.v * path[i]->t_s;
        CHECK((Vec2(path[i]->x_m, path[i]->y_m) - q).dot(h) < 0.0);  // astern of it
      }
    }
    CHECK(crossings <= 1);
  }
  SECTION("crossing, stand on (rule 15 stand-on line): keep course and speed") {
    // Case 5.1.11: the give-way vessel comes from port; until the
    // last-moment layer acts, own keeps course and speed although the
    // prediction (the other does not give way) closes to a collision.
    SearchTreeCombiner comb;
    const Route route = mesh.plan({-400, 0}, {400, 0});
    WorldView w = single_view(&mesh, &route, cls, {-400, 0}, 0.0, 10.0, Vec2(400, 0));
    Traffic other;
    other.pos = {100, 300};
    other.psi = -2.0;
    other.v = 10.0;
    w.others = {other.snapshot()};
    BehaviorData data;
    PotentialSource keep;  // rule_module.h stand_on_line()
    keep.kind = SourceKind::directed_line;
    keep.origin = "rule15";
    keep.other_ship = "other";
    keep.strength_m = -100.0;
    keep.points_m = {{-400, 0}, {200, 0}};
    data.add(keep);
    PlanDebug dbg;
    const Command u = comb.combine(w, data, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.psi_target_rad == Approx(0.0).margin(1e-9));
    CHECK(u.v_target_mps == Approx(10.0));
    CHECK(u.omega_radps == 0.0);
    // The whole plan stands on (a clearance cost would make it slow down
    // for the predicted close quarters 40 s ahead).
    for (const PlanNode* n : chosen_path(dbg)) {
      CHECK(n->speed_mps == Approx(10.0));
      CHECK(n->heading_rad == Approx(0.0).margin(1e-9));
    }
  }
  SECTION("no goal: stop, keep the heading") {
    SearchTreeCombiner comb;
    Route none;
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &none, cls, {0, 0}, 1.0, 5.0, std::nullopt), {}, &dbg);
    CHECK(finite(u));
    CHECK(u.v_target_mps < 5.0);
    CHECK(u.psi_target_rad == Approx(1.0));
  }
  SECTION("at the goal and stopped: hold") {
    SearchTreeCombiner comb;
    const Route route = mesh.plan({0, 0}, {2, 0});
    PlanDebug dbg;
    const Command u = comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.5, 0.0, Vec2(2, 0)), {}, &dbg);
    CHECK(dbg.plan_valid);
    CHECK(u.v_target_mps == 0.0);
    CHECK(u.psi_target_rad == Approx(0.5));
  }
}

TEST_CASE("search tree: rule 10's lines set the heading too (join at a small angle)", "[search_tree]") {
  // Evaluation 5.1.5: own held 40 deg across rule 10's 30 deg join line and
  // entered the lane at 37 deg (10(b)(iii): as small an angle as practicable).
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  VesselClass cls;
  const Route route = mesh.plan({0, 0}, {900, 300});
  BehaviorData data;
  PotentialSource join;
  join.kind = SourceKind::directed_line;
  join.origin = "rule10";
  join.strength_m = -150.0;
  join.points_m = {{0, 0}, {600 * std::cos(0.5236), 600 * std::sin(0.5236)}};
  data.add(join);
  auto heading_error = [&](double w) {
    SearchTreeConfig cfg;
    cfg.w_lane_heading = w;
    SearchTreeCombiner comb(cfg);
    PlanDebug dbg;
    comb.combine(single_view(&mesh, &route, cls, {0, 0}, 0.6981, 10.0, Vec2(900, 300)), data, &dbg);
    REQUIRE(dbg.plan_valid);
    // Mean heading error against the line over the plan's nodes.
    double sum = 0.0;
    int n = 0;
    for (const PlanNode* p : chosen_path(dbg))
      if (p->parent >= 0) {
        sum += std::abs(normalize_angle(p->heading_rad - 0.5236));
        ++n;
      }
    REQUIRE(n > 0);
    return sum / n;
  };
  const double with = heading_error(SearchTreeConfig{}.w_lane_heading);
  const double without = heading_error(0.0);
  INFO("mean heading error over the plan: " << with << " rad with the term, " << without << " without");
  // Measured: 0.196 rad (11 deg) with the term, 0.245 (14 deg) without; the
  // goal at 18 deg pulls the plan off the line towards the horizon.
  CHECK(with < without - 0.02);
}

TEST_CASE("search tree: the best-first search finds the exhaustive tree's optimum", "[search_tree]") {
  // Without dedup and with an optimistic estimate (heuristic_weight 1) the
  // branch and bound must return the plan the full tree scores best.
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  VesselClass cls;
  const Route route = mesh.plan({0, 0}, {700, 200});
  BehaviorData data;
  data.add(point_source(120.0, {200, 30}));
  WorldView w = single_view(&mesh, &route, cls, {0, 0}, 0.2, 6.0, Vec2(700, 200));
  Traffic other;
  other.pos = {450, -150};
  other.psi = 2.2;
  other.v = 6.0;
  w.others = {other.snapshot()};
  for (const bool target : {false, true}) {
    DYNAMIC_SECTION((target ? "with" : "without") << " the target-directed branch") {
      SearchTreeConfig ex;
      ex.horizon_steps = 4;
      ex.target_branch = target;
      ex.search = 1;
      SearchTreeConfig bf = ex;
      bf.search = 2;
      bf.dedup_cell_frac = 0.0;
      bf.max_nodes = 1000000;
      bf.warm_start = false;
      SearchTreeCombiner a(ex), b(bf);
      PlanDebug da, db;
      const Command ua = a.combine(w, data, &da), ub = b.combine(w, data, &db);
      REQUIRE(da.plan_valid);
      REQUIRE(db.plan_valid);
      CHECK(ua.psi_target_rad == Approx(ub.psi_target_rad));
      CHECK(ua.v_target_mps == Approx(ub.v_target_mps));
      const auto pa = chosen_path(da), pb = chosen_path(db);
      REQUIRE(pa.size() == pb.size());
      for (size_t i = 0; i < pa.size(); ++i) {
        CHECK(pa[i]->x_m == Approx(pb[i]->x_m));
        CHECK(pa[i]->y_m == Approx(pb[i]->y_m));
      }
      // The bound pays: far fewer nodes than 9^4 + 9^3 + ... (or 10^k).
      CHECK(db.nodes_expanded < da.nodes_expanded / 4);
      // The parallel exhaustive tree gives the same plan.
      SearchTreeConfig par = ex;
      par.threads = 3;
      SearchTreeCombiner c(par);
      PlanDebug dc;
      const Command uc = c.combine(w, data, &dc);
      CHECK(uc.psi_target_rad == ua.psi_target_rad);
      CHECK(uc.v_target_mps == ua.v_target_mps);
      CHECK(dc.nodes_expanded == da.nodes_expanded);
    }
  }
}

TEST_CASE("search tree: deterministic", "[search_tree]") {
  const NavMesh mesh({rect(-1000, -1000, 1000, 1000)});
  VesselClass cls;
  SECTION("the same closed loop twice gives the same track") {
    auto run = [&mesh, &cls] {
      Loop loop(mesh, {400, 0});
      loop.cls = cls;
      loop.extra = {point_source(100.0, {0, 0})};
      TestShip s;
      s.pos = {-400, 0};
      s.v = 8.0;
      loop.run(s, 300);
      return loop.commands;
    };
    const auto a = run(), b = run();
    REQUIRE(a.size() == b.size());
    bool same = true;
    for (size_t i = 0; i < a.size(); ++i)
      same = same && a[i].v_target_mps == b[i].v_target_mps && a[i].psi_target_rad == b[i].psi_target_rad &&
             a[i].a_mps2 == b[i].a_mps2 && a[i].omega_radps == b[i].omega_radps;
    CHECK(same);
  }
}

TEST_CASE("search tree, closed loop with the rule modules: head-on (case 5.1.9) passes port to port", "[search_tree][closed_loop]") {
  // Own at rest at (-450, 0) heading east, goal (500, 0); a power-driven
  // vessel at (200, 0) heading 3.0 rad at 10 m/s, 0.14 rad off reciprocal
  // (it would pass 0 m ... its track crosses own's). Rule 14: own alters to
  // starboard and passes with the other on its port side.
  const NavMesh mesh({rect(-3000, -2000, 3000, 2000)});
  Loop loop(mesh, {500, 0});
  loop.full_planner = true;
  loop.cls.length_m = 30.0;
  loop.cls.beam_m = 8.0;
  loop.cls.a_min_mps2 = -1.0;
  Traffic other;
  other.pos = {200, 0};
  other.psi = 3.0;
  other.v = 10.0;
  other.length = 30.0;
  other.beam = 8.0;
  loop.traffic = {other};
  TestShip s;
  s.pos = {-450, 0};
  const TestShip end = loop.run(s, 2400);
  INFO("end (" << end.pos.x() << ", " << end.pos.y() << ") min centre d " << loop.min_centre_distance << " abeam y "
               << loop.abeam_y << " first turn " << loop.first_turn);
  REQUIRE(loop.abeam_seen);
  CHECK(loop.abeam_y > 0.0);                          // the other passes on own's port side
  CHECK(loop.first_turn < 0.0);                       // the first alteration is to starboard
  CHECK(loop.min_centre_distance > 2.0 * 30.0 + 30.0);  // two lengths between hulls (plus a length, centres)
  CHECK((end.pos - Vec2(500, 0)).norm() < 10.0);
  CHECK_FALSE(loop.nan);
}
