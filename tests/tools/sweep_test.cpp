// The COLREG encounter sweep's generator without processes: every target
// really on a collision course (straight-track CPA within the miss
// distance), the roles of textbook geometries, the expectations each role
// brings, loadable case files, determinism for a seed, the sample, the
// table and the known-failures file.
#include "autonomy_process/planner_params.h"
#include "tools/lib/sweep.h"

#include "tools/lib/expectations.h"

#include "autonomy_process/local_planner/rules/rule17_not_acting_time.h"

#include "common/scenario_loader.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace helmsman;

namespace {

constexpr double kDeg = kPi / 180.0;

SweepShipState own_ship(double speed = 10.0) {
  SweepShipState s;
  s.speed_mps = speed;
  return s;
}

// A target at `bearing_deg` (from own's heading, > 0 port), range r, heading
// `course_deg`, at `speed`.
SweepShipState target(double bearing_deg, double r, double course_deg, double speed,
                      VesselType type = VesselType::power_driven) {
  SweepShipState s;
  s.position_m = r * Vec2(std::cos(bearing_deg * kDeg), std::sin(bearing_deg * kDeg));
  s.heading_rad = course_deg * kDeg;
  s.speed_mps = speed;
  s.type = type;
  return s;
}

const SweepSet& full_set() {
  static const SweepSet set = generate_sweep(SweepOptions{});
  return set;
}

bool has_kind(const SweepCase& c, const std::string& kind, const std::string& other = "") {
  return std::any_of(c.expectations.begin(), c.expectations.end(), [&](const SweepExpectation& e) {
    return e.kind == kind && (other.empty() || e.other == other);
  });
}

const SweepCase& find_case(const std::string& id) {
  for (const SweepCase& c : full_set().cases)
    if (c.id == id) return c;
  FAIL("no case " << id);
  return full_set().cases.front();
}

}  // namespace

TEST_CASE("sweep: every target meets own on straight tracks within the miss distance", "[tools][sweep]") {
  const SweepOptions o;
  const SweepSet& set = full_set();
  REQUIRE(set.cases.size() > 300);  // hundreds of cases
  REQUIRE(set.dropped_total() > 0);
  for (const SweepCase& c : set.cases) {
    INFO(c.id);
    const ScaleSpec& spec = scale_spec(c.scale);
    SweepShipState own = own_ship(c.own_speed_mps);
    REQUIRE(!c.targets.empty());
    for (const SweepTarget& t : c.targets) {
      const StraightCpa cpa = straight_cpa(own, t.state);
      CHECK(cpa.distance_m <= std::fabs(t.miss_m) + 1e-3);
      CHECK(cpa.distance_m <= o.miss_fraction * spec.passing_distance_m + 1e-3);
      CHECK(cpa.t_s == Approx(t.meet_time_s).margin(1e-3));
      // Time for a whole manoeuvre before the meeting: several turning times.
      CHECK(t.meet_time_s >= o.min_meet_turn_times * spec.turn_time_s() - 1e-6);
      // The target starts inside the area and own's goal lies beyond the meeting.
      CHECK(std::fabs(t.state.position_m.x()) < c.area_length_m / 2);
      CHECK(std::fabs(t.state.position_m.y()) < c.area_width_m / 2);
      CHECK(c.goal_m.x() > c.own_speed_mps * t.meet_time_s + spec.passing_distance_m);
    }
  }
}

TEST_CASE("sweep: one-target speed ratios lie in the bands and the deep-sea start range is about 6 NM",
          "[tools][sweep]") {
  for (const SweepCase& c : full_set().cases) {
    if (c.targets.size() != 1) continue;
    INFO(c.id);
    const double k = c.targets[0].speed_ratio;
    CHECK(k >= 0.25 - 1e-9);
    CHECK(k <= 1.75 + 1e-9);
    CHECK(std::fabs(k - std::stod(c.speed_band)) <= 0.25 + 1e-9);
  }
  // Head-on at equal speeds, deep sea: the closing speed is 2 v, T is the
  // nominal range / 2 v, so the start range is the nominal range.
  const SweepCase& c = find_case("deep_sea-b000-c180-k1.0-power");
  const double range = c.targets[0].state.position_m.norm();
  CHECK(range > 5.5 * 1852);
  CHECK(range < 6.5 * 1852);
}

TEST_CASE("sweep: roles of textbook geometries", "[tools][sweep]") {
  const SweepShipState own = own_ship(10.0);
  SECTION("head-on: rule 14, give way") {
    const EncounterRole r = derive_role(own, target(0, 2000, 180, 10), false);
    CHECK(r.rule == "rule14");
    CHECK(r.role == SweepRole::give_way);
    CHECK(r.head_on);
  }
  SECTION("nearly reciprocal (10 deg off): still head-on") {
    CHECK(derive_role(own, target(2, 2000, 190, 10), false).rule == "rule14");
  }
  SECTION("crossing from starboard: rule 15, give way") {
    const EncounterRole r = derive_role(own, target(-45, 2000, 90, 10), false);
    CHECK(r.rule == "rule15");
    CHECK(r.role == SweepRole::give_way);
    CHECK(r.target_on_starboard);
    CHECK(r.label == "give-way rule 15");
  }
  SECTION("crossing from port: rule 15, stand on") {
    const EncounterRole r = derive_role(own, target(45, 2000, -90, 10), false);
    CHECK(r.rule == "rule15");
    CHECK(r.role == SweepRole::stand_on);
    CHECK_FALSE(r.target_on_starboard);
  }
  SECTION("own overtakes a slower ship ahead: rule 13, give way") {
    const EncounterRole r = derive_role(own, target(5, 2000, 0, 5), false);
    CHECK(r.rule == "rule13");
    CHECK(r.role == SweepRole::give_way);
    CHECK(r.own_overtaking);
  }
  SECTION("a faster ship comes up from astern: rule 13, own stands on") {
    const EncounterRole r = derive_role(own, target(175, 2000, 0, 15), false);
    CHECK(r.rule == "rule13");
    CHECK(r.role == SweepRole::stand_on);
    CHECK(r.target_overtaking);
  }
  SECTION("rule 13 comes before rule 18: overtaking a fishing vessel") {
    CHECK(derive_role(own, target(0, 2000, 0, 5, VesselType::fishing), false).rule == "rule13");
  }
  SECTION("rule 18 by type: own power-driven keeps out of the way, also from port and head-on") {
    for (VesselType t : {VesselType::sailing, VesselType::fishing, VesselType::restricted,
                         VesselType::not_under_command}) {
      INFO(to_string(t));
      const EncounterRole from_port = derive_role(own, target(45, 2000, -90, 10, t), false);
      CHECK(from_port.rule == "rule18");
      CHECK(from_port.role == SweepRole::give_way);
      CHECK(derive_role(own, target(0, 2000, 180, 10, t), false).rule == "rule18");
    }
  }
  SECTION("restricted visibility: rule 19, with the in-sight role noted") {
    const EncounterRole r = derive_role(own, target(-45, 2000, 90, 10), true);
    CHECK(r.rule == "rule19");
    CHECK(r.role == SweepRole::rule19);
    CHECK(r.in_sight_label == "give-way rule 15");
    CHECK(r.target_forward_of_beam);
    CHECK_FALSE(derive_role(own, target(-120, 2000, 30, 15), true).target_forward_of_beam);
  }
}

TEST_CASE("sweep: each role brings its expectations", "[tools][sweep]") {
  std::set<std::string> seen;
  for (const SweepCase& c : full_set().cases) {
    if (c.targets.size() != 1) continue;
    INFO(c.id << ": " << c.description);
    const EncounterRole& r = c.targets[0].role;
    seen.insert(r.label);
    CHECK(has_kind(c, "no_collision"));
    CHECK(has_kind(c, "min_hull_distance", "t1"));
    CHECK(has_kind(c, "goal_reached"));
    if (r.label == "give-way rule 15") {
      CHECK(has_kind(c, "passes_astern", "t1"));
      // Starboard for a ship more than 10 deg forward of the beam; about
      // abeam or abaft it no side (a turn away, to port, is the practice).
      CHECK(has_kind(c, "first_turn") == (std::fabs(r.bearing_deg) < 80.0));
      CHECK(has_kind(c, "early_action", "t1"));
      CHECK(has_kind(c, "no_snaking"));
      CHECK(has_kind(c, "returns_to_goal", "t1"));
    } else if (r.label == "give-way rule 14") {
      CHECK(has_kind(c, "first_turn"));
      CHECK_FALSE(has_kind(c, "passes_astern"));
    } else if (r.label == "give-way rule 13") {
      CHECK(has_kind(c, "early_action", "t1"));
      CHECK_FALSE(has_kind(c, "first_turn"));
    } else if (r.label == "stand-on rule 15") {
      CHECK(has_kind(c, "stand_on", "t1"));
      CHECK(has_kind(c, "no_port_turn", "t1"));
      CHECK_FALSE(has_kind(c, "early_action"));
    } else if (r.label == "stand-on rule 13") {
      CHECK(has_kind(c, "stand_on", "t1"));
      CHECK_FALSE(has_kind(c, "no_port_turn"));
    } else if (r.label == "rule 19") {
      CHECK(c.restricted);
      CHECK(c.sight_ratio < 1.0);
      CHECK_FALSE(has_kind(c, "stand_on"));
      CHECK(has_kind(c, "no_port_turn", "t1") == (r.target_forward_of_beam && !r.own_overtaking));
    }
  }
  CHECK(seen == std::set<std::string>{"give-way rule 13", "give-way rule 14", "give-way rule 15", "give-way rule 18",
                                      "stand-on rule 13", "stand-on rule 15", "rule 19"});
}

TEST_CASE("sweep: multi-target cases keep one role per target and no contradicting expectations", "[tools][sweep]") {
  int multi = 0;
  for (const SweepCase& c : full_set().cases) {
    if (c.targets.size() < 2) continue;
    ++multi;
    INFO(c.id << ": " << c.description);
    CHECK(std::count_if(c.expectations.begin(), c.expectations.end(),
                        [](const SweepExpectation& e) { return e.kind == "no_collision"; }) == 1);
    bool gives_way = false;
    for (const SweepTarget& t : c.targets) {
      CHECK(has_kind(c, "min_hull_distance", t.name));
      gives_way = gives_way || t.role.role != SweepRole::stand_on;
    }
    // Own cannot both keep its course and give way.
    if (gives_way) CHECK_FALSE(has_kind(c, "stand_on"));
    // Nor keep its course for a second stand-on ship while it makes the
    // 17(a)(ii) manoeuvre for the first: one stand_on, one port-turn ban
    // for a ship on the port side.
    int stand_ons = 0, port_bans = 0;
    for (const SweepExpectation& e : c.expectations) {
      stand_ons += e.kind == "stand_on";
      port_bans += e.kind == "no_port_turn";
    }
    if (!gives_way) {
      CHECK(stand_ons == 1);
      CHECK(port_bans <= 1);
    }
    // Every ship own avoids (those it stands on for too: their give-way
    // ship holds on) allows one alteration out and one back.
    for (const SweepExpectation& e : c.expectations)
      if (e.kind == "no_snaking")
        for (const auto& [key, value] : e.fields)
          if (key == "max_reversals") CHECK(value == std::to_string(2 * c.targets.size()));
    // The targets' own tracks keep clear of each other.
    for (size_t i = 0; i < c.targets.size(); ++i)
      for (size_t j = i + 1; j < c.targets.size(); ++j)
        CHECK(straight_cpa(c.targets[i].state, c.targets[j].state).distance_m >=
              scale_spec(c.scale).passing_distance_m);
  }
  CHECK(multi == 3 * 2 * 2 * SweepOptions{}.multi_cases);
}

TEST_CASE("sweep: every case file loads and its expectations validate", "[tools][sweep]") {
  // One of each scale, role, target count and visibility (the sample).
  for (const SweepCase& c : sample_cases(full_set().cases, 40)) {
    INFO(c.id);
    const std::string yaml = sweep_case_yaml(c);
    const Scenario sc = load_scenario_from_string(yaml, c.id + ".yaml", with_planner_params({}));
    CHECK(sc.name == c.id);
    CHECK(sc.ships.size() == c.targets.size() + 1);
    CHECK(sc.environment.sight_ratio == Approx(c.sight_ratio));
    const std::vector<Expectation> ex = parse_expectations(sc.expectations_yaml, c.id + ".yaml");
    CHECK(ex.size() == c.expectations.size());
    CHECK_NOTHROW(validate_expectations(ex, sc));
    CHECK(sc.description.find("Role at first risk") != std::string::npos);
  }
}

TEST_CASE("sweep: deterministic for a seed, ids stable whatever else is generated", "[tools][sweep]") {
  const SweepSet again = generate_sweep(SweepOptions{});
  REQUIRE(again.cases.size() == full_set().cases.size());
  std::set<std::string> ids;
  for (size_t i = 0; i < again.cases.size(); ++i) {
    CHECK(again.cases[i].id == full_set().cases[i].id);
    CHECK(sweep_case_yaml(again.cases[i]) == sweep_case_yaml(full_set().cases[i]));
    ids.insert(again.cases[i].id);
  }
  CHECK(ids.size() == again.cases.size());  // unique
  SweepOptions deep;
  deep.scales = {SweepScale::deep_sea};
  deep.target_counts = {3};
  for (const SweepCase& c : generate_sweep(deep).cases) CHECK(sweep_case_yaml(c) == sweep_case_yaml(find_case(c.id)));
  SweepOptions other;
  other.seed = 7;
  const SweepSet o = generate_sweep(other);
  size_t differ = 0;
  for (size_t i = 0; i < std::min(o.cases.size(), again.cases.size()); ++i)
    if (sweep_case_yaml(o.cases[i]) != sweep_case_yaml(again.cases[i])) ++differ;
  CHECK(differ > again.cases.size() / 2);
}

TEST_CASE("sweep: the sample spreads over scales, roles, target counts and visibility", "[tools][sweep]") {
  const std::vector<SweepCase> s = sample_cases(full_set().cases, 30);
  CHECK(s.size() == 30);
  std::set<std::string> scales, roles;
  std::set<size_t> counts;
  bool restricted = false;
  for (const SweepCase& c : s) {
    scales.insert(to_string(c.scale));
    roles.insert(c.role_label);
    counts.insert(c.targets.size());
    restricted = restricted || c.restricted;
  }
  CHECK(scales.size() == 3);
  CHECK(roles.size() >= 6);
  CHECK(counts.size() == 3);
  CHECK(restricted);
  const std::vector<SweepCase> s2 = sample_cases(full_set().cases, 30);
  for (size_t i = 0; i < s.size(); ++i) CHECK(s[i].id == s2[i].id);
}

TEST_CASE("sweep: the table counts per role, scale and target count", "[tools][sweep]") {
  std::vector<SweepOutcome> out(3);
  out[0] = {"a", "thesis", "give-way rule 15", 1, false, true, false, "", 200, 240, 3, {}, {}};
  out[1] = {"b", "thesis", "give-way rule 15", 1, false, false, true, "", 0, 240, 3, {"no_collision: x: y"}, {"no_collision"}};
  out[2] = {"c", "deep_sea", "multi", 3, true, false, false, "", 900, 1852, 50, {"early_action: x: y"}, {"early_action"}};
  const std::string t = format_sweep_table(out, false);
  CHECK(t.find("3 cases, 1 passed (33 %), 1 with a collision") != std::string::npos);
  CHECK(t.find("give-way rule 15") != std::string::npos);
  CHECK(t.find("early_action") != std::string::npos);
  CHECK(t.find("restricted (rule 19)") != std::string::npos);
  const std::string md = format_sweep_table(out, true);
  CHECK(md.find("| role | cases | passed |") != std::string::npos);
}

TEST_CASE("sweep: known-failures file", "[tools][sweep]") {
  const auto k = parse_known_failures("# comment\n\nthesis-a  rule 17 acts late  # why\ncoastal-b\tslow turn\n", "kf");
  REQUIRE(k.size() == 2);
  CHECK(k.at("thesis-a") == "rule 17 acts late");
  CHECK(k.at("coastal-b") == "slow turn");
  CHECK_THROWS_WITH(parse_known_failures("x\n", "kf.txt"), Catch::Contains("kf.txt:1") && Catch::Contains("reason"));
  CHECK_THROWS_WITH(parse_known_failures("x a\nx b\n", "kf.txt"), Catch::Contains("kf.txt:2") && Catch::Contains("twice"));
}

TEST_CASE("sweep: results.tsv round trip and a malformed line", "[tools][sweep]") {
  std::vector<SweepOutcome> out(2);
  out[0] = {"a", "coastal", "stand-on rule 15", 1, false, false, false, "", 120.5, 556, 20, {"x"}, {"min_hull_distance", "stand_on"}};
  out[1] = {"b", "thesis", "multi", 3, true, true, false, "", -1, 240, 4, {}, {}};
  const std::vector<SweepOutcome> back = parse_results_tsv(results_tsv(out), "r.tsv");
  REQUIRE(back.size() == 2);
  CHECK(back[0].id == "a");
  CHECK(back[0].role_label == "stand-on rule 15");
  CHECK(back[0].min_hull_m == Approx(120.5));
  CHECK(back[0].failed_kinds == std::vector<std::string>{"min_hull_distance", "stand_on"});
  CHECK(back[1].restricted);
  CHECK(back[1].pass);
  CHECK(back[1].targets == 3);
  CHECK(format_sweep_table(back, false) == format_sweep_table(
                                               [&] {
                                                 auto o = out;
                                                 for (auto& x : o) x.failures.clear();
                                                 return o;
                                               }(),
                                               false));
  CHECK_THROWS_WITH(parse_results_tsv("h\na\tb\n", "r.tsv"), Catch::Contains("r.tsv:2"));
}

TEST_CASE("sweep: the stand-on window ends at the planner's 17(a)(ii) time", "[tools][sweep]") {
  // Deep sea, a 250 m ship at 7.5 m/s meeting a 250 m one: the planner's
  // rule17_not_acting_tcpa_s with d_cpa_max 1 NM (>= 3 x 500 m) is
  // 30 deg / omega + 1852 m / (7.5 m/s sin 30 deg) = 61.1 + 493.9 s.
  const SweepCase& c = find_case("deep_sea-b015-c270-k0.5-power");
  const ScaleSpec& spec = scale_spec(c.scale);
  const double t_na = rule17_not_acting_tcpa_s(1.0, 0.5236, spec.own.omega_max_radps, 7.5, 1852.0);
  CHECK(t_na == Approx(555.0).margin(1.0));
  bool found = false;
  for (const SweepExpectation& e : c.expectations) {
    if (e.kind != "stand_on") continue;
    found = true;
    for (const auto& [k, v] : e.fields)
      if (k == "until_tcpa_s") CHECK(std::stod(v) == Approx(std::ceil(t_na)));
  }
  CHECK(found);
  // Thesis scale (40 m craft, 10 m/s, omega 0.1 rad/s, a 40 m target):
  // d_cpa_max 3 x 80 m: 5.2 + 48 s, later than the last moment (pi /
  // omega = 31.4 s), so the window ends there.
  const SweepCase& t = find_case("thesis-b060-c270-k1.5-power");
  for (const SweepExpectation& e : t.expectations)
    if (e.kind == "stand_on")
      for (const auto& [k, v] : e.fields)
        if (k == "until_tcpa_s") CHECK(std::stod(v) == Approx(std::ceil(0.5236 / 0.1 + 240.0 / (10.0 * std::sin(0.5236)))));
}

TEST_CASE("sweep: no_snaking counts turns from a share of own's turn rate at every scale", "[tools][sweep]") {
  // A fixed 0.5 deg/s counted no turn of the deep-sea ship at all: it turns
  // at 0.49 deg/s with full rudder.
  const auto min_rate_degps = [](const SweepCase& c) {
    for (const SweepExpectation& e : c.expectations)
      if (e.kind == "no_snaking")
        for (const auto& [k, v] : e.fields)
          if (k == "min_rate_degps") return std::stod(v);
    return -1.0;
  };
  const std::map<std::string, double> expected{{"thesis-b000-c180-k1.0-power", 0.5},
                                               {"coastal-b000-c180-k1.0-power", 0.111},
                                               {"deep_sea-b000-c180-k1.0-power", 0.0428}};
  for (const auto& [id, rate] : expected) {
    INFO(id);
    const SweepCase& c = find_case(id);
    const double full_rudder_degps = scale_spec(c.scale).own.omega_max_radps * 180.0 / kPi;
    CHECK(min_rate_degps(c) == Approx(rate).margin(0.001));
    CHECK(min_rate_degps(c) < 0.2 * full_rudder_degps);
  }
}
