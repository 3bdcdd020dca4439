// The registry of planner parameters and the reading of a class's params,
// for every config struct at once through its visit member
// (autonomy_process/planner_params.h): a new field needs no test of its own.
#include "autonomy_process/planner_configs.h"
#include "autonomy_process/planner_params.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>

using namespace helmsman;

namespace {

// Every visited field's value by key, nested configs included.
class ValueCollector {
 public:
  template <class T>
  void operator()(T& field, const char* key, double, double, const char*, const char*) {
    values[key] = static_cast<double>(field);
  }
  template <class C>
  void nested(C& c) {
    c.visit(*this);
  }
  std::map<std::string, double> values;
};

template <class C>
std::map<std::string, double> values_of(C c) {
  ValueCollector v;
  c.visit(v);
  return v.values;
}

// A value in the key's range other than its default (a flag flips).
double other_value(const PlannerParamSpec& s) {
  if (s.kind == ParamKind::flag) return s.default_value != 0.0 ? 0.0 : 1.0;
  const double hi = s.kind == ParamKind::integer ? std::floor(s.max_value) : s.max_value;
  return hi != s.default_value ? hi : s.min_value;
}

}  // namespace

TEST_CASE("every registry default lies in its range, with unit and doc", "[config][params]") {
  std::set<std::string> keys;
  for (const PlannerParamSpec& s : planner_param_specs()) {
    INFO(s.key);
    CHECK(keys.insert(s.key).second);
    CHECK(std::strchr(s.key, '.') != nullptr);
    CHECK(s.min_value <= s.default_value);
    CHECK(s.default_value <= s.max_value);
    CHECK(std::strlen(s.unit) > 0);
    CHECK(std::strlen(s.doc) > 10);
    CHECK_FALSE(check_planner_param(s.key, s.default_value));
    if (s.kind != ParamKind::real) CHECK(s.default_value == std::round(s.default_value));
  }
  CHECK(keys.size() >= 146);
}

TEST_CASE("reading an empty map gives the default-constructed config", "[config][params]") {
  size_t visited = 0;
  for_each_planner_config([&visited](auto& c) {
    using C = std::decay_t<decltype(c)>;
    const auto want = values_of(c);
    const auto got = values_of(C::from_params({}));
    CHECK(got == want);
    visited += want.size();
  });
  CHECK(visited >= planner_param_specs().size());
}

TEST_CASE("every key a config visits is registered and read back", "[config][params]") {
  std::set<std::string> seen;
  for_each_planner_config([&seen](auto& c) {
    using C = std::decay_t<decltype(c)>;
    for (const auto& [key, dflt] : values_of(c)) {
      seen.insert(key);
      const PlannerParamSpec* s = find_planner_param(key);
      INFO(key);
      REQUIRE(s);
      CHECK(s->default_value == dflt);
      const double v = other_value(*s);
      CHECK_FALSE(check_planner_param(key, v));
      CHECK(values_of(C::from_params({{key, v}})).at(key) == v);
    }
  });
  for (const PlannerParamSpec& s : planner_param_specs()) CHECK(seen.count(s.key) == 1);
}

TEST_CASE("registry checks: unknown keys, ranges, whole numbers and flags", "[config][params]") {
  CHECK(*check_planner_param("no_such.key", 1.0) == "unknown planner parameter 'no_such.key' (see scenarios/FORMAT.md)");
  CHECK(*check_planner_param("route_bounds.lookahead_s", -1.0) ==
        "route_bounds.lookahead_s = -1 is outside [0, 3600] s");
  CHECK(*check_planner_param("search_tree.search", 1.5) == "search_tree.search = 1.5 must be a whole number");
  CHECK(*check_planner_param("situation.starboard_bias", 0.5) == "situation.starboard_bias = 0.5 must be 0 or 1");
  CHECK_FALSE(check_planner_param("search_tree.search", 2.0));
  // Integers and flags are read as such.
  CHECK(SearchTreeConfig::from_params({{"search_tree.search", 2.0}}).search == 2);
  CHECK_FALSE(SituationConfig::from_params({{"situation.starboard_bias", 0.0}}).starboard_bias);
}

TEST_CASE("the markdown table has one row per key", "[config][params]") {
  const std::string md = planner_params_markdown();
  size_t rows = 0;
  for (char ch : md) rows += ch == '\n';
  CHECK(rows == planner_param_specs().size() + 2);
  CHECK(md.find("| `rule14.phi_threshold_rad` | ") != std::string::npos);
}

TEST_CASE("the loader with the registry: same checks as before the injection", "[config][params][loader]") {
  const std::string yaml = R"YAML(name: small
map:
  area: {length_m: 2000, width_m: 1000}
  navmesh:
    - [[-1000, -500], [1000, -500], [1000, 500], [-1000, 500]]
vessel_classes:
  coaster:
    type: power_driven
    length_m: 40
    beam_m: 8
    v_max_mps: 10
    a_max_mps2: 0.5
    a_min_mps2: -0.5
    omega_max_radps: 0.06
    AUTONOMY
ships:
  - {name: alpha, class: coaster, position_m: [0, 0]}
)YAML";
  auto load = [&yaml](const std::string& line) {
    std::string y = yaml;
    y.replace(y.find("AUTONOMY"), 8, line);
    return load_scenario_from_string(y, "p.yaml", with_planner_params({}));
  };
  auto error = [&load](const std::string& line) -> std::string {
    try {
      load(line);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  const VesselClass c = load("autonomy: {rule14.phi_threshold_rad: 0.1, search_tree.search: 2}").classes.at("coaster");
  CHECK(c.params.at("rule14.phi_threshold_rad") == 0.1);
  CHECK(c.combiner == combiner_names().front());
  CHECK(load("combiner: search_tree").classes.at("coaster").combiner == "search_tree");
  CHECK(error("autonomy: {rule99.x: 1}") ==
        "p.yaml:15:26: vessel_classes.coaster.autonomy.rule99.x: unknown planner parameter 'rule99.x' (see "
        "scenarios/FORMAT.md)");
  CHECK_THAT(error("autonomy: {route_bounds.lookahead_s: -1}"),
             Catch::Contains("vessel_classes.coaster.autonomy.route_bounds.lookahead_s: route_bounds.lookahead_s = -1 "
                             "is outside [0, 3600] s"));
  CHECK_THAT(error("autonomy: {search_tree.search: 1.5}"), Catch::Contains("must be a whole number"));
  CHECK_THAT(error("combiner: nope"),
             Catch::Contains("vessel_classes.coaster.combiner: expected potential_field or search_tree, got 'nope'"));
}
