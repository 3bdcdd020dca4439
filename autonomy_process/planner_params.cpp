// The registry, built once from the config structs' visit members.
#include "autonomy_process/planner_params.h"

#include "autonomy_process/planner_configs.h"

#include <sstream>

namespace helmsman {
namespace {

// Records each field of one struct as a spec, its default from the
// default-constructed struct; nested configs are listed by themselves in
// planner_configs.h and so skipped here.
class SpecCollector {
 public:
  explicit SpecCollector(std::vector<PlannerParamSpec>& out) : out_(out) {}
  template <class T>
  void operator()(T& field, const char* key, double min, double max, const char* unit, const char* doc) {
    out_.push_back({key, static_cast<double>(field), min, max, unit, doc, params::kind_of<T>()});
  }
  template <class C>
  void nested(C&) {}

 private:
  std::vector<PlannerParamSpec>& out_;
};

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A table cell: '|' would end it.
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

}  // namespace

const std::vector<PlannerParamSpec>& planner_param_specs() {
  static const std::vector<PlannerParamSpec> specs = [] {
    std::vector<PlannerParamSpec> s;
    SpecCollector collect(s);
    for_each_planner_config([&collect](auto& c) { c.visit(collect); });
    return s;
  }();
  return specs;
}

const PlannerParamSpec* find_planner_param(const std::string& key) {
  for (const auto& s : planner_param_specs())
    if (key == s.key) return &s;
  return nullptr;
}

std::optional<std::string> check_planner_param(const std::string& key, double value) {
  const PlannerParamSpec* s = find_planner_param(key);
  if (!s) return "unknown planner parameter '" + key + "' (see scenarios/FORMAT.md)";
  if (!(value >= s->min_value && value <= s->max_value)) {
    std::ostringstream os;
    os << key << " = " << value << " is outside [" << s->min_value << ", " << s->max_value << "] " << s->unit;
    return os.str();
  }
  if (s->kind == ParamKind::flag && value != 0.0 && value != 1.0)
    return key + " = " + fmt(value) + " must be 0 or 1";
  if (s->kind == ParamKind::integer && value != std::round(value))
    return key + " = " + fmt(value) + " must be a whole number";
  return std::nullopt;
}

std::vector<std::string> combiner_names() { return {"potential_field", "search_tree"}; }

LoadOptions with_planner_params(LoadOptions options) {
  options.check_autonomy_param = check_planner_param;
  options.combiner_names = combiner_names();
  return options;
}

std::string planner_params_markdown() {
  std::ostringstream os;
  os << "| key | default | range | unit | meaning |\n|---|---|---|---|---|\n";
  for (const PlannerParamSpec& s : planner_param_specs())
    os << "| `" << s.key << "` | " << fmt(s.default_value) << " | [" << fmt(s.min_value) << ", " << fmt(s.max_value)
       << "] | " << s.unit << " | " << cell(s.doc) << " |\n";
  return os.str();
}

}  // namespace helmsman
