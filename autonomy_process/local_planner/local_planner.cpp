#include "autonomy_process/local_planner/local_planner.h"

#include "autonomy_process/local_planner/modules/route_bounds.h"
#include "autonomy_process/local_planner/modules/target.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace helmsman {

LocalPlanner::LocalPlanner(const VesselClass& cls) : LocalPlanner(cls, standard_rule_set(cls.params)) {}

LocalPlanner::LocalPlanner(const VesselClass& cls, RuleSet rules) : situations_(std::move(rules.encounters)) {
  const auto& p = cls.params;
  modules_.push_back(std::make_unique<RouteBoundsModule>(RouteBoundsConfig::from_params(p)));
  modules_.push_back(std::make_unique<TargetModule>(TargetConfig::from_params(p)));
  for (auto& m : rules.modules) modules_.push_back(std::move(m));
  combiner_ = make_combiner(cls.combiner, p);
  if (!combiner_) {
    std::string names;
    for (const std::string& n : combiner_names()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("vessel class '" + cls.name + "': unknown combiner '" + cls.combiner +
                                "' (available: " + names + ")");
  }
}

LocalPlanResult LocalPlanner::plan(const WorldView& view) {
  WorldView world = view;
  if (!world.channel_cache) world.channel_cache = &channel_cache_;
  LocalPlanResult r;
  for (auto& m : modules_) m->process(world, r.behavior);
  situations_.process(world, r.behavior);
  // The framework drops NaN or zero-strength output (MOOS-IvP style): a
  // broken source must not poison the field.
  auto& src = r.behavior.sources;
  src.erase(std::remove_if(src.begin(), src.end(),
                           [](const PotentialSource& s) {
                             if (!std::isfinite(s.strength_m) || s.strength_m == 0.0 || s.points_m.empty())
                               return true;
                             for (const Vec2& p : s.points_m)
                               if (!p.allFinite()) return true;
                             return !std::isfinite(s.speed_mps) || !std::isfinite(s.heading_rad) ||
                                    !std::isfinite(s.turn_rate_radps) || !std::isfinite(s.accel_mps2);
                           }),
            src.end());
  r.command = combiner_->combine(world, r.behavior, &r.debug);
  r.situations = situations_.active_situations();
  for (const SituationEvent& e : situations_.take_events())
    r.changes.push_back({e.kind == SituationEvent::Kind::start, e.kind == SituationEvent::Kind::decision, e.rule,
                         e.other_ship, e.role, e.text});
  r.limit_event = limits_.update(limit_report(r.behavior, r.debug, r.command.v_target_mps), world.t_s);
  return r;
}

std::string LimitReportHold::update(LimitReport report, double t_s) {
  if (report.key == reported_key_) {
    pending_key_.clear();
    return {};
  }
  if (report.key != pending_key_) {
    pending_key_ = std::move(report.key);
    pending_since_s_ = t_s;
    return {};
  }
  if (t_s - pending_since_s_ < kHold_s - 1e-9) return {};
  reported_key_ = std::move(pending_key_);
  pending_key_.clear();
  return std::move(report.text);
}

LimitReport limit_report(const BehaviorData& behavior, const PlanDebug& debug, double commanded_mps) {
  LimitReport r;
  char fig[48];
  const auto mps = [&fig](double v) {
    std::snprintf(fig, sizeof fig, "%.1f m/s", v);
    return std::string(fig);
  };
  const std::string upper_by = behavior.v_upper_by.empty() ? "the class's v_max" : behavior.v_upper_by;
  if (!debug.speed_by.empty()) {
    r.key = "speed by the combiner: " + debug.speed_by + " (upper by " + upper_by + ")";
    r.text = "speed <= " + mps(std::min(commanded_mps, debug.v_upper_mps)) + " by the combiner: " + debug.speed_by +
             " (upper " + mps(debug.v_upper_mps) + " by " + upper_by + ")";
  } else {
    r.key = "speed by " + upper_by;
    r.text = "speed <= " + mps(debug.v_upper_mps) + " by " + upper_by;
  }
  if (!behavior.v_lower_by.empty()) {
    r.key += "; lower by " + behavior.v_lower_by;
    r.text += "; speed >= " + mps(debug.v_lower_mps) + " by " + behavior.v_lower_by;
  }
  for (const TurnDeparture& d : behavior.departures) {
    const std::string t = std::string("; rule 2(b) ") + (d.port ? "port" : "") + (d.port && d.starboard ? " and " : "") +
                          (d.starboard ? "starboard" : "") + " turn allowed: " + d.origin + " " + d.other_ship;
    r.key += t;
    r.text += t;
  }
  for (const TurnRestriction& t : behavior.turn_restrictions) {
    const std::string s = std::string("; no ") + (t.no_port && t.no_starboard ? "port or starboard"
                                                  : t.no_port                 ? "port"
                                                                              : "starboard") +
                          " turn: " + t.origin + " " + t.other_ship;
    r.key += s;
    r.text += s;
  }
  r.text = "limits: " + r.text;
  return r;
}

planner_debug_t to_message(const LocalPlanResult& r, const std::string& ship, const std::string& run_id,
                           int64_t utime, int64_t tick, bool plan_tree) {
  planner_debug_t m{};
  m.utime = utime;
  m.run_id = run_id;
  m.ship = ship;
  m.tick = tick;
  m.v_lower_mps = r.debug.v_lower_mps;
  m.v_upper_mps = r.debug.v_upper_mps;
  m.combiner = r.debug.combiner;
  m.plan_valid = r.debug.plan_valid;
  for (const PotentialSource& s : r.behavior.sources) {
    potential_source_t ps{};
    ps.kind = static_cast<int8_t>(s.kind);
    ps.origin = s.origin;
    ps.other_ship = s.other_ship;
    ps.strength = s.strength_m;
    for (const Vec2& p : s.points_m) {
      ps.x_m.push_back(p.x());
      ps.y_m.push_back(p.y());
    }
    ps.num_points = static_cast<int32_t>(ps.x_m.size());
    ps.speed_mps = s.speed_mps;
    ps.accel_mps2 = s.accel_mps2;
    ps.heading_rad = s.heading_rad;
    ps.turn_rate_radps = s.turn_rate_radps;
    m.sources.push_back(ps);
  }
  m.num_sources = static_cast<int32_t>(m.sources.size());
  // Without the tree: the root and the chosen plan (a chain from the root,
  // so every kept node's parent is kept), parents renumbered.
  std::vector<int> kept_index(r.debug.nodes.size(), -1);
  for (size_t i = 0; i < r.debug.nodes.size(); ++i) {
    const PlanNode& n = r.debug.nodes[i];
    if (!plan_tree && i != 0 && !n.chosen) continue;
    kept_index[i] = static_cast<int>(m.nodes.size());
    plan_node_t pn{};
    pn.parent = n.parent >= 0 && n.parent < static_cast<int>(i) ? kept_index[n.parent] : -1;
    pn.t_s = n.t_s;
    pn.x_m = n.x_m;
    pn.y_m = n.y_m;
    pn.heading_rad = n.heading_rad;
    pn.speed_mps = n.speed_mps;
    pn.chosen = n.chosen;
    pn.invalid = n.invalid;
    m.nodes.push_back(pn);
  }
  m.num_nodes = static_cast<int32_t>(m.nodes.size());
  for (const Situation& s : r.situations) {
    situation_t st{};
    st.rule = s.rule;
    st.other_ship = s.other_ship;
    st.role = static_cast<int8_t>(s.role);
    st.t_cpa_s = s.t_cpa_s;
    st.d_cpa_m = s.d_cpa_m;
    m.situations.push_back(st);
  }
  m.num_situations = static_cast<int32_t>(m.situations.size());
  return m;
}

}  // namespace helmsman
