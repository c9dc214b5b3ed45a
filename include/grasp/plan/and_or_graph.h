// The binary AND/OR graph of assembly sequences (thesis §2.5.3, §3.2.1): nodes are part sets
// (memoised by value; node 0 is the whole assembly), an AND-arc is one disassembly operation
// splitting its parent node into a moving and a still child, with the motion that does it.
// Each AND-tree (a choice of one arc at every non-leaf node reached from the root) is one
// class of assembly sequences; tree_count() counts them exactly.
//
//   grasp::AndOrGraph g(grasp::PartSet::all(3));
//   int a = g.add_node(s1), b = g.add_node(s2);
//   g.add_arc(0, a, b, grasp::Motion::translation({0, 0, 1}));
//   std::string trees = g.tree_count_string();
#pragma once

#include <gmpxx.h>

#include <string>
#include <unordered_map>
#include <vector>

#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"

namespace grasp {

struct AndArc {
  int parent = -1;
  int moving = -1;  // the child that travels away (docs/design.md: disassembly)
  int still = -1;
  Motion motion;
};

class AndOrGraph {
 public:
  AndOrGraph() = default;
  // Node 0 is `whole` (non-empty).
  explicit AndOrGraph(const PartSet& whole);

  // The index of the node with these parts, adding it if new. Throws grasp::Error for an
  // empty set or one of another universe.
  int add_node(const PartSet& parts);
  // The index of the node with these parts, or -1.
  [[nodiscard]] int find(const PartSet& parts) const;
  // Adds an AND-arc; throws grasp::Error unless the children are non-empty, disjoint and make
  // up the parent exactly. Returns the arc's index.
  int add_arc(int parent, int moving, int still, Motion motion);

  // A unit: parts that are never separated (a declared fixed group, App. A.1), taken apart by
  // no operation and counted as a leaf like a single part.
  void mark_unit(int node);
  [[nodiscard]] bool is_leaf(int node) const {
    return nodes_.at(node).size() == 1 || unit_.at(node);
  }

  [[nodiscard]] int node_count() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] int arc_count() const { return static_cast<int>(arcs_.size()); }
  [[nodiscard]] const PartSet& node(int i) const { return nodes_.at(i); }
  [[nodiscard]] const AndArc& arc(int i) const { return arcs_.at(i); }
  // The arcs leaving node i (its OR-alternatives), in order of addition.
  [[nodiscard]] const std::vector<int>& arcs_of(int i) const { return out_.at(i); }

  // Exact number of complete AND-trees rooted at node `root` (default node 0):
  // trees(leaf) = 1 for a single part or a unit, trees(n) = Σ over n's arcs of
  // trees(moving)·trees(still) (0 for a non-leaf without arcs). Costs O(nodes + arcs) big-number
  // operations.
  [[nodiscard]] mpz_class tree_count(int root = 0) const;
  [[nodiscard]] std::string tree_count_string(int root = 0) const;
  // tree_count(i) of every node i, in one pass.
  [[nodiscard]] std::vector<mpz_class> tree_counts() const;

 private:
  std::vector<PartSet> nodes_;
  std::vector<AndArc> arcs_;
  std::vector<std::vector<int>> out_;
  std::vector<bool> unit_;
  std::unordered_map<PartSet, int, PartSetHash> index_;
};

}  // namespace grasp
