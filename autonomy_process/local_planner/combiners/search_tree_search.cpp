// The search strategies of the search tree combiner (search_tree_search.h).
#include "autonomy_process/local_planner/combiners/search_tree_search.h"

#include <algorithm>
#include <thread>
#include <unordered_map>

namespace helmsman::search_tree {

SearchMode search_mode(int search) {
  switch (search) {
    case 1: return SearchMode::exhaustive;
    case 2: return SearchMode::best_first;
    default: return SearchMode::beam;
  }
}

void Search::consider(int i) {
  const Node& n = nodes[i];
  if (n.invalid) return;
  if (n.leaf && (best < 0 || n.f < nodes[best].f - tol::kCostTie)) best = i;
  if (deepest < 0 || n.depth > nodes[deepest].depth ||
      (n.depth == nodes[deepest].depth && n.f < nodes[deepest].f - tol::kCostTie))
    deepest = i;
}

void Search::seed(const std::vector<int8_t>& actions, int fill) {
  int at = 0;
  for (size_t i = 0; !nodes[at].leaf; ++i) {
    if (i >= actions.size() && fill < 0) return;
    int b = i < actions.size() ? actions[i] : fill;
    Node c;
    if (!tree.child(nodes[at], b, c)) {
      b = b == kBranchTarget ? 0 : b % 3;
      if (!tree.child(nodes[at], b, c)) return;
    }
    c.parent = at;
    c.pruned = true;  // best-first: not expanded from here, the search creates its own copies
    nodes.push_back(c);
    at = static_cast<int>(nodes.size()) - 1;
    consider(at);
    if (c.invalid) return;
    if (!c.leaf) seeded.push_back(at);
  }
}

void Search::expand(int i, std::vector<int>& out) {
  ++expanded;
  for (int b = 0; b < kBranches; ++b) {
    const int branch = b == 0 ? kBranchTarget : b - 1;
    if (branch == kBranchTarget && !cfg.target_branch) continue;
    Node c;
    if (!tree.child(nodes[i], branch, c)) continue;
    c.parent = i;
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(c);
    consider(id);
    if (!c.invalid && !c.leaf) out.push_back(id);
  }
}

// Beam search (search = 0): level by level, the beam_width best nodes of
// each depth by (key, creation order), at most one per dedup cell, are
// expanded; every node costs the same, so a cycle's time is bounded by
// depth x beam_width x branches.
void Search::beam() {
  const bool dedup = cfg.dedup_cell_frac > 0.0;
  const size_t width = static_cast<size_t>(std::max(1, cfg.beam_width));
  std::vector<int> level = {0}, cand;
  std::vector<uint64_t> seen;
  for (int d = 0; d < tree.depth() && !level.empty(); ++d) {
    cand.clear();
    for (int i : level) {
      if (static_cast<int>(nodes.size()) + kBranches > std::max(cfg.max_nodes, kBranches + 1)) {
        exhausted = true;
        break;
      }
      expand(i, cand);
    }
    for (int i : seeded)
      if (nodes[i].depth == d + 1) cand.push_back(i);
    std::sort(cand.begin(), cand.end(), [this](int a, int b) {
      return nodes[a].key < nodes[b].key || (nodes[a].key == nodes[b].key && a < b);
    });
    level.clear();
    seen.clear();
    for (int i : cand) {
      Node& n = nodes[i];
      if (level.size() >= width || (best >= 0 && n.f >= nodes[best].f - tol::kCostTie)) {
        n.pruned = true;
        continue;
      }
      if (dedup) {
        const uint64_t k = cell(n);
        if (std::find(seen.begin(), seen.end(), k) != seen.end()) {
          n.pruned = true;
          continue;
        }
        seen.push_back(k);
      }
      n.pruned = false;
      level.push_back(i);
    }
  }
}

uint64_t Search::cell(const Node& n) const {
  const double cell_m = cfg.dedup_cell_frac * tree.ctx().world().own_class->v_max_mps * tree.dt();
  const Vec2 d = n.s.pos_m - nodes[0].s.pos_m;
  auto q = [](double v, double step, int bits) {
    const long m = 1L << (bits - 1);
    return static_cast<uint64_t>(std::clamp(static_cast<long>(std::floor(v / step)), -m, m - 1) + m);
  };
  const double vbin = std::max(tol::kSpeed_mps, cfg.dedup_speed_frac * tree.ctx().a_up_mps2() * tree.dt());
  const double hbin = std::max(tol::kHeadingBin_rad, cfg.dedup_heading_rad);
  const double psi = normalize_angle(n.s.psi_rad) + kPi;
  return (static_cast<uint64_t>(n.depth & 0xff) << 56) | (q(d.x(), cell_m, 16) << 40) | (q(d.y(), cell_m, 16) << 24) |
         (q(psi, hbin, 12) << 12) | q(n.s.v_mps, vbin, 12);
}

void Search::best_first() {
  const bool dedup = cfg.dedup_cell_frac > 0.0;
  std::unordered_map<uint64_t, int> cells;
  if (dedup) cells.reserve(static_cast<size_t>(cfg.max_nodes));
  // Min-heap on (key, index): ties to the node created first. With
  // heuristic_weight 1 the key is the bound f, and the first node that
  // cannot beat the best leaf ends the search (the optimum); with a larger
  // weight the search dives deeper first and goes on until the budget,
  // pruning by the bound f.
  const bool exact = cfg.heuristic_weight <= 1.0;
  auto worse = [this](int a, int b) {
    return nodes[a].key > nodes[b].key || (nodes[a].key == nodes[b].key && a > b);
  };
  std::vector<int> open = {0};
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), worse);
    const int top = open.back();
    open.pop_back();
    if (nodes[top].pruned) continue;
    if (best >= 0 && nodes[top].f >= nodes[best].f - tol::kCostTie) {
      if (exact) break;  // nothing left can beat it
      continue;
    }
    if (static_cast<int>(nodes.size()) + kBranches > std::max(cfg.max_nodes, kBranches + 1)) {
      exhausted = true;
      break;
    }
    ++expanded;
    for (int b = 0; b < kBranches; ++b) {
      const int branch = b == 0 ? kBranchTarget : b - 1;
      if (branch == kBranchTarget && !cfg.target_branch) continue;
      Node c;
      if (!tree.child(nodes[top], branch, c)) continue;
      c.parent = top;
      const int id = static_cast<int>(nodes.size());
      if (!c.invalid && !c.leaf) {
        if (best >= 0 && c.f >= nodes[best].f - tol::kCostTie) {
          c.pruned = true;
        } else if (dedup) {
          const uint64_t key = cell(c);
          auto it = cells.find(key);
          if (it == cells.end()) {
            cells.emplace(key, id);
          } else if (nodes[it->second].f <= c.f) {
            c.pruned = true;
          } else {
            nodes[it->second].pruned = true;  // (when still open; an expanded one keeps its children)
            it->second = id;
          }
        }
      }
      nodes.push_back(c);
      consider(id);
      if (!c.invalid && !c.leaf && !c.pruned) {
        open.push_back(id);
        std::push_heap(open.begin(), open.end(), worse);
      }
    }
  }
}

namespace {

// The exhaustive tree (SearchMode::exhaustive): depth first over every branch, no bound.
struct Exhaustive {
  Exhaustive(const SearchTreeConfig& c, const Tree& t) : cfg(c), tree(t) {}
  const SearchTreeConfig& cfg;
  const Tree& tree;
  long evaluated = 0;
  double best_f = kInf;
  std::vector<int8_t> best_path;
  int deep_depth = -1;
  double deep_f = kInf;
  std::vector<int8_t> deep_path;
  std::vector<int8_t> path;

  void dfs(const Node& n) {
    for (int b = 0; b < kBranches; ++b) {
      const int branch = b == 0 ? kBranchTarget : b - 1;
      if (branch == kBranchTarget && !cfg.target_branch) continue;
      Node c;
      if (!tree.child(n, branch, c)) continue;
      ++evaluated;
      if (c.invalid) continue;
      path.push_back(static_cast<int8_t>(branch));
      if (c.depth > deep_depth || (c.depth == deep_depth && c.f < deep_f - tol::kCostTie)) {
        deep_depth = c.depth;
        deep_f = c.f;
        deep_path = path;
      }
      if (c.leaf) {
        if (c.f < best_f - tol::kCostTie) {
          best_f = c.f;
          best_path = path;
        }
      } else {
        dfs(c);
      }
      path.pop_back();
    }
  }
};

}  // namespace

long search_exhaustive(Search& search, bool& found_leaf) {
  const SearchTreeConfig& cfg = search.cfg;
  const Tree& tree = search.tree;
  const Node& root = search.nodes[0];
  std::vector<int> branches;
  for (int b = 0; b < kBranches; ++b) {
    const int branch = b == 0 ? kBranchTarget : b - 1;
    if (branch != kBranchTarget || cfg.target_branch) branches.push_back(branch);
  }
  std::vector<Exhaustive> parts(branches.size(), Exhaustive(cfg, tree));
  auto work = [&](size_t i) {
    Node c;
    Exhaustive& e = parts[i];
    if (!tree.child(root, branches[i], c)) return;
    ++e.evaluated;
    if (c.invalid) return;
    e.path = {static_cast<int8_t>(branches[i])};
    e.deep_depth = c.depth;
    e.deep_f = c.f;
    e.deep_path = e.path;
    if (c.leaf) {
      e.best_f = c.f;
      e.best_path = e.path;
    } else {
      e.dfs(c);
    }
  };
  const int threads = std::clamp(cfg.threads, 1, 64);
  if (threads == 1) {
    for (size_t i = 0; i < parts.size(); ++i) work(i);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (size_t i = static_cast<size_t>(t); i < parts.size(); i += static_cast<size_t>(threads)) work(i);
      });
    for (auto& th : pool) th.join();
  }
  long evaluated = 0;
  const Exhaustive* best = nullptr;
  const Exhaustive* deep = nullptr;
  for (const Exhaustive& e : parts) {
    evaluated += e.evaluated;
    if (!e.best_path.empty() && (!best || e.best_f < best->best_f - tol::kCostTie)) best = &e;
    if (!e.deep_path.empty() && (!deep || e.deep_depth > deep->deep_depth ||
                                 (e.deep_depth == deep->deep_depth && e.deep_f < deep->deep_f - tol::kCostTie)))
      deep = &e;
  }
  // Re-simulate the chosen path into the node list (debug, command).
  const std::vector<int8_t>* chosen = best ? &best->best_path : deep ? &deep->deep_path : nullptr;
  if (chosen) search.seed(*chosen, -1);
  search.expanded = static_cast<int>(std::min<long>(evaluated, 2147483647L));
  found_leaf = best != nullptr;
  return evaluated;
}

}  // namespace helmsman::search_tree
