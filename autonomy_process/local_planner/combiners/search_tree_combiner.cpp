// Search-tree combiner (thesis ch. 4.1.1.5 "Kombinationsansatz: Suchbaum",
// eq. 4.6, ch. 6.1-6.2; SPEC section 4). Here: the config and combine(), a
// list of stages; the cycle's model (nodes, Tree: validity and cost of a
// child) is in search_tree_model.h, the search strategies in
// search_tree_search.{h,cpp}.
//
// Why it is built the way it is:
// - The thesis built all 9^5 nodes, then scored them, and needed ~10 s.
//   Scoring while building turns the tree into a shortest-path problem:
//   every cost is >= 0 and accrues node by node, so an optimistic estimate
//   of the distance still to go (what full acceleration straight at the
//   goal could still remove) bounds every leaf below a node, and nodes that
//   cannot beat the best leaf need no expansion (branch and bound; the
//   thesis's "priorisierter Aufbau"). Best-first on that bound is exact but
//   from rest stalls among the many near-equal early alternatives (the
//   costs that tell them apart lie deep in the tree): 6000 nodes did not
//   reach a plan that 8 beam nodes per depth found. The beam keeps the
//   cycle time fixed; dedup cells keep it diverse.
// - Distance to go (eq. 4.6): the thesis sums the distances to the
//   next-but-one gate's midpoint and along the following gate midpoints.
//   The route's funnel path is the shortest path through the same gates, so
//   the remaining funnel length (from the next corner not yet reached) is
//   the better estimate: midpoints of wide gates lie far off any sensible
//   track and would reward detours towards them. Corners are moved into
//   their gates as for the potential-field combiner (plan_support.h).
// - Costs are in metres, weights in full-speed steps (v_max dt), so that
//   "crossing ahead costs ten steps of detour" means the same for a 20 m
//   craft and a 150 m ship.
// - The field only scores: the tree never moves a state along a force, so
//   a force straight against the heading cannot stall the ship (thesis
//   ch. 6.1) and conflicting sources cannot trap it; the alternatives are
//   all in the tree.
// - Passing side and crossing ahead are judged where they happen: at the
//   closest point of approach within a step (relative motion linear over
//   the step) and where own crosses the other's heading line. What lies
//   beyond the horizon is judged on the leaf's course (both straight on),
//   so that a plan cannot hide a wrong-side passing behind its horizon.
// - Clearance is the hulls' separation along the line of centres (support
//   distances of the two rectangles), a lower bound of the true distance:
//   cheap and on the safe side. A ship already closer than the hard limit
//   may still plan, as long as it does not get much closer (escape).
// - Attractive sources cost the normalised distance (1 out of range, so a
//   source not reached yet adds the same to every plan), nothing once past
//   a directed line's end, however far: it has done its job (measured: the
//   ship stopped at a lane's end, where the lane's first leg ended).
// - Repulsive lines are thin: 52 m steps hop over them between nodes, so a
//   line crossed by the chord counts as being on it (a TSA's block).
// - The deviation from the target-directed step costs a little: plans that
//   are nearly equal otherwise (a stopping approach reached by a 30 deg
//   zig-zag instead of the plain braking) alternated from cycle to cycle.
// - Warm start: the previous plan, re-simulated from the present state,
//   was the best plan 0.1 s ago; as first incumbent it prunes nearly every
//   node that cannot beat it, and the plan does not flip between nearly
//   equal alternatives (no snaking) unless the new one is really better.
// - The target-directed branch (alg. 8's step without the field) lets the
//   tree stop exactly at a goal and take corners at their speeds, which
//   full-rate steps of 5 s cannot; in open water it is the plain plan.
#include "autonomy_process/local_planner/combiners/search_tree_combiner.h"

#include "autonomy_process/local_planner/rules/rule17_stand_on.h"
#include "autonomy_process/planner_params.h"
#include "autonomy_process/local_planner/combiners/search_tree_search.h"
#include "autonomy_process/local_planner/planning_tolerances.h"


#include <algorithm>
#include <cmath>
#include <cstdio>

namespace helmsman {

SearchTreeConfig SearchTreeConfig::from_params(const std::map<std::string, double>& params) {
  SearchTreeConfig c = read_params<SearchTreeConfig>(params);
  c.dt_max_s = std::max(c.dt_min_s, c.dt_max_s);
  c.clearance_soft_lengths = std::max(c.clearance_hard_lengths, c.clearance_soft_lengths);
  c.stand_on_guard_factor = read_params<Rule17Config>(params).turn_time_factor;  // declared by Rule17Config
  return c;
}

namespace {

using search_tree::Node;
using search_tree::Search;
using search_tree::SearchMode;
using search_tree::Tree;

// What a cycle's search chose: the node whose chain from the root is the
// plan (-1: none), whether it is a usable plan, and why.
struct Choice {
  int leaf = -1;
  bool valid = false;
  std::string reason;
};

// After the search (`evaluated` nodes): the best full plan; else a partial
// plan that reaches at least the stopping time; else none, and cmd becomes
// the fallback: slow down, turn away from the strongest repulsion.
Choice choose_plan(const Search& search, const Tree& tree, const WorldView& w, int leaf, long evaluated,
                   Command& cmd) {
  Choice ch;
  if (leaf >= 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "search tree: J %.1f m, %ld nodes%s", search.nodes[leaf].f, evaluated,
                  search.exhausted ? " (budget exhausted)" : "");
    return {leaf, true, buf};
  }
  const int deep = search.deepest;
  if (deep > 0 && search.nodes[deep].depth * tree.dt() >= tree.ctx().stop_time_s(w.own.speed_mps))
    return {deep, true, plan::partial_plan_reason(search.nodes[deep].depth * tree.dt(), search.exhausted)};
  ch.reason = plan::no_plan_reason(search.exhausted);
  cmd.v_target_mps = tree.ctx().hold_speed();
  if (const auto away = tree.escape_heading()) cmd.psi_target_rad = *away;
  return ch;
}

// The node indices root .. leaf (empty without a plan).
std::vector<int> plan_chain(const std::vector<Node>& nodes, int leaf) {
  std::vector<int> chain;
  for (int k = leaf; k >= 0; k = nodes[k].parent) chain.push_back(k);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// The debug tree: the plan first (root at [0]; just the root without a
// plan), then at most debug_nodes of the explored nodes in creation order,
// each after its parent.
void write_debug(const Search& search, const Tree& tree, std::vector<int> chain, int debug_nodes,
                 PlanDebug& debug) {
  const std::vector<Node>& nodes = search.nodes;
  std::vector<int> map(nodes.size(), -1);
  auto add = [&](int i, bool chosen) {
    map[i] = static_cast<int>(debug.nodes.size());
    const Node& n = nodes[i];
    debug.nodes.push_back(plan::plan_node(n.parent >= 0 ? map[n.parent] : -1, n.depth * tree.dt(), n.s,
                                          n.invalid, chosen));
  };
  if (chain.empty()) chain.push_back(0);
  for (int i : chain) add(i, true);
  const size_t cap = debug.nodes.size() + static_cast<size_t>(std::max(0, debug_nodes));
  for (size_t i = 1; i < nodes.size() && debug.nodes.size() < cap; ++i)
    if (map[i] < 0 && map[nodes[i].parent] >= 0) add(static_cast<int>(i), false);
}

// Warm start of beam and best-first search: the previous plan (memo, when
// still valid: same step, not older than the horizon) as it is and shifted
// by one step, and the plain target-directed chain.
void seed_warm_start(Search& search, const std::vector<int8_t>* memo) {
  const int fill = search.cfg.target_branch ? search_tree::kBranchTarget : 0;
  if (memo) {
    search.seed(*memo, fill);
    search.seed(std::vector<int8_t>(memo->begin() + 1, memo->end()), fill);
  }
  if (search.cfg.target_branch) search.seed({}, search_tree::kBranchTarget);
}

}  // namespace

Command SearchTreeCombiner::combine(const WorldView& world, const BehaviorData& data, PlanDebug* debug) {
  const WorldView w = plan::with_own_class(world);
  const VesselClass& cls = *w.own_class;
  const SpeedLimits lim = combined_speed_limits(data, cls);
  const double dt = std::clamp(cfg_.dt_turn_rad / std::max(cls.omega_max_radps, tol::kRateFloor_radps),
                               cfg_.dt_min_s, cfg_.dt_max_s);

  Tree tree(cfg_, w, data, lim, dt);
  plan::keep_corner_memo(w, memo_path_m_, memo_aim_);
  Search search(cfg_, tree);
  search.nodes.reserve(static_cast<size_t>(std::max(cfg_.max_nodes, 1)) + 4 * (tree.depth() + 1));
  search.nodes.push_back(tree.make_root(memo_aim_));
  const Node& root = search.nodes[0];
  memo_aim_ = root.aim;

  Command cmd;
  cmd.omega_radps = cls.omega_max_radps;
  cmd.psi_target_rad = w.own.heading_rad;
  Choice choice;
  if (tree.root_is_leaf(root)) {
    choice.valid = true;
    choice.reason = tree.ctx().aims().empty() ? "no goal: holding" : "at the goal";
    cmd.v_target_mps = tree.ctx().hold_speed();
    memo_actions_.clear();
  } else {
    const SearchMode mode = search_tree::search_mode(cfg_.search);
    int leaf = -1;
    long evaluated = 0;
    if (mode == SearchMode::exhaustive) {
      bool found_leaf = false;
      evaluated = search_tree::search_exhaustive(search, found_leaf);
      if (found_leaf) leaf = search.best;
    } else {
      const bool memo_ok = cfg_.warm_start && !memo_actions_.empty() && memo_dt_s_ == tree.dt() &&
                           w.t_s >= memo_t_s_ && w.t_s - memo_t_s_ <= tree.dt() * tree.depth();
      seed_warm_start(search, memo_ok ? &memo_actions_ : nullptr);
      if (mode == SearchMode::best_first) search.best_first();
      else search.beam();
      leaf = search.best;
      evaluated = static_cast<long>(search.nodes.size()) - 1;
    }
    choice = choose_plan(search, tree, w, leaf, evaluated, cmd);
  }

  const std::vector<Node>& nodes = search.nodes;
  const std::vector<int> chain = plan_chain(nodes, choice.leaf);
  if (chain.size() >= 2) {
    plan::command_first_step(cmd, nodes[chain[1]].step, w.own, tree.dt());
    // Outside the speed limits (a rule 6 limit just dropped): get inside at
    // full rate. At the step's own rate, replanned every tick, the speed
    // would only approach the limit exponentially (time constant dt).
    if (w.own.speed_mps > lim.upper_mps + tol::kSpeed_mps && cmd.v_target_mps < w.own.speed_mps)
      cmd.a_mps2 = std::max(cmd.a_mps2, std::abs(cls.a_min_mps2));
    if (w.own.speed_mps < lim.lower_mps - tol::kSpeed_mps && cmd.v_target_mps > w.own.speed_mps)
      cmd.a_mps2 = std::max(cmd.a_mps2, cls.a_max_mps2);
    memo_actions_.clear();
    for (size_t i = 1; i < chain.size(); ++i) memo_actions_.push_back(static_cast<int8_t>(nodes[chain[i]].action));
    memo_t_s_ = w.t_s;
    memo_dt_s_ = tree.dt();
  } else {
    plan::command_full_rate(cmd, w.own, cls);
    if (!choice.valid || choice.leaf < 0) memo_actions_.clear();
  }
  plan::sanitize_command(cmd, w.own);

  if (debug) {
    plan::begin_plan_debug(*debug, name(), choice.valid, choice.reason, lim, search.expanded);
    debug->speed_by = tree.speed_reason(search.nodes.front());
    write_debug(search, tree, chain, cfg_.debug_nodes, *debug);
  }
  return cmd;
}

}  // namespace helmsman
