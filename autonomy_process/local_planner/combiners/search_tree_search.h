// The search strategies of the search tree combiner over one cycle's Tree
// (search_tree_model.h): beam search, best-first branch and bound and the
// exhaustive tree (see search_tree_combiner.h, SearchTreeConfig::search).
// Internal to the combiner.
#pragma once

#include "autonomy_process/local_planner/combiners/search_tree_model.h"

#include <cstdint>
#include <vector>

namespace helmsman::search_tree {

// The strategy, converted once from SearchTreeConfig::search (0 beam, 1
// exhaustive, 2 best-first; any other value is the default, beam).
enum class SearchMode { beam, exhaustive, best_first };
SearchMode search_mode(int search);

// The nodes of one cycle's search and what the strategies found in them.
struct Search {
  const SearchTreeConfig& cfg;
  const Tree& tree;
  std::vector<Node> nodes;  // [0] the root; every node after its parent
  int best = -1;            // best leaf
  int deepest = -1;         // deepest valid node (partial plan)
  int expanded = 0;
  bool exhausted = false;   // the node budget ended the search
  std::vector<int> seeded;  // valid inner nodes of the seeds (beam candidates)

  Search(const SearchTreeConfig& c, const Tree& t) : cfg(c), tree(t) {}

  // Keeps node i as best leaf or deepest valid node when it beats them.
  void consider(int i);
  // A branch sequence from the root (warm start); missing branches are
  // replaced by keeping speed on the same turn, a short sequence is
  // continued with `fill` (fill < 0: not continued). Stops at a leaf or an
  // invalid node.
  void seed(const std::vector<int8_t>& actions, int fill);
  // Expands node i: every branch's child is added; returns the children
  // that may be expanded further (valid, not leaves, not beaten by the
  // best leaf's score).
  void expand(int i, std::vector<int>& out);
  // SearchMode::beam: level by level, the beam_width best nodes of each
  // depth by (key, creation order), at most one per dedup cell, are
  // expanded; every node costs the same, so a cycle's time is bounded by
  // depth x beam_width x branches.
  void beam();
  // SearchMode::best_first: branch and bound on a min-heap of keys.
  void best_first();
  // The dedup cell of a node (depth, position, heading, speed bins).
  uint64_t cell(const Node& n) const;
};

// SearchMode::exhaustive from the root (nodes[0]): every branch to the
// horizon, no bound, the root's branches over cfg.threads threads, merged
// in branch order. The chosen path (the best full plan, else the deepest
// valid one) is re-simulated into search.nodes; search.expanded is the
// number of nodes evaluated. Returns that number and sets found_leaf when a
// full plan (search.best) exists.
long search_exhaustive(Search& search, bool& found_leaf);

}  // namespace helmsman::search_tree
