// The planner tunables a vessel class may set under `autonomy:` in a
// scenario file, each declared once: a config struct gives a field its
// default by its initializer and names it once more, with key, range, unit
// and one-line doc, in its `visit` member (in the style of Drake's
// `Serialize`):
//
//   struct Rule14Config {
//     SituationConfig situation;
//     double phi_threshold_rad = 0.1745;
//     template <class V>
//     void visit(V& v) {
//       v.nested(situation);  // a shared config, declared in its own struct
//       v(phi_threshold_rad, "rule14.phi_threshold_rad", 0.0, 1.0, "rad", "why this default");
//     }
//     static Rule14Config from_params(const std::map<std::string, double>& params);
//   };
//
// From that list come the registry below (planner_param_specs(): what the
// scenario loader accepts, `helmsman_scenario params` and the table in
// scenarios/FORMAT.md), the reading of a class's params (read_params) and
// the defaults test (tests/autonomy/planner_params_test.cpp). Each key is
// "<module>.<field>", e.g. "rule14.phi_threshold_rad"; a field is a double,
// an integer (the value must be a whole number) or a bool (0 or 1).
//
// This is the lightweight library helmsman_planner_params: it includes the
// config headers but links none of the planner, so every program that loads
// scenarios (the simulator, the tools) can check autonomy keys with it.
#pragma once

#include "common/scenario_loader.h"

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace helmsman {

enum class ParamKind { real, integer, flag };

struct PlannerParamSpec {
  const char* key;
  double default_value;  // of a default-constructed config struct
  double min_value;      // inclusive
  double max_value;      // inclusive
  const char* unit;
  const char* doc;
  ParamKind kind;
};

namespace params {

template <class T>
constexpr ParamKind kind_of() {
  if constexpr (std::is_same_v<T, bool>) return ParamKind::flag;
  else if constexpr (std::is_integral_v<T>) return ParamKind::integer;
  else return ParamKind::real;
}

// Sets each visited field whose key `params` holds; the others keep their
// initializers. A nested config is read by its own from_params (which may
// tie fields together, e.g. side angle >= ahead angle).
class Reader {
 public:
  explicit Reader(const std::map<std::string, double>& params) : params_(params) {}
  template <class T>
  void operator()(T& field, const char* key, double, double, const char*, const char*) {
    const auto it = params_.find(key);
    if (it == params_.end()) return;
    if constexpr (kind_of<T>() == ParamKind::flag) field = it->second != 0.0;
    else if constexpr (kind_of<T>() == ParamKind::integer) field = static_cast<T>(std::lround(it->second));
    else field = it->second;
  }
  template <class C>
  void nested(C& c) {
    c = C::from_params(params_);
  }

 private:
  const std::map<std::string, double>& params_;
};

}  // namespace params

// The visited fields of C read from a class's params; C's from_params calls
// this and then ties dependent fields together.
template <class C>
C read_params(const std::map<std::string, double>& params) {
  C c;
  params::Reader r(params);
  c.visit(r);
  return c;
}

// All known tunables, in documentation order (planner_configs.h).
const std::vector<PlannerParamSpec>& planner_param_specs();
const PlannerParamSpec* find_planner_param(const std::string& key);
// Empty when key and value are acceptable, else the reason.
std::optional<std::string> check_planner_param(const std::string& key, double value);

// Names a vessel class's `combiner:` may take; the first is the default.
std::vector<std::string> combiner_names();

// `options` with the registry and the combiner names injected, so that the
// loader rejects unknown autonomy keys and combiners. Every program that
// loads scenarios passes its options through this.
LoadOptions with_planner_params(LoadOptions options);

// The parameter table of scenarios/FORMAT.md (GitHub markdown, one row per key).
std::string planner_params_markdown();

}  // namespace helmsman
