// Directional blocking graphs (thesis §4.2.1, §4.2.3, §4.6): for one motion d, the arc i → j
// weighted by the number of point-plane constraints from part i (moving) to part j (still) that
// d violates — i, moving along d, is blocked by j unless j moves too. A set S is locally free
// along d exactly when no arc leaves it. The arcs that can ever exist are the ordered pairs of the
// connection graph's links, fixed at construction, so the crossing rules of §4.2.3 (one
// constraint starts or stops being violated) are O(1) weight updates.
//
//   grasp::BlockingGraph g(4, {{0, 1}, {1, 0}, {1, 2}, {2, 3}});  // the possible arcs
//   g.add(0, +1);  g.add(2, +1);          // arc 0 → 1 and arc 1 → 2 now present
//   grasp::StrongComponents sc = grasp::strong_components(g);
//   grasp::ReducedGraph r = grasp::reduce(g, sc);
//   grasp::all_subassemblies(r, [](const grasp::PartSet& free_along_d) { ... });
//
// Strong components are Tarjan's, iterative (no recursion, whatever the part count), O(n + a)
// for a present arcs. ALL-SUBASSEMBLIES (fig. 4.5) enumerates the s locally free sets of one
// graph in O(ms); CONN-SUBASSEMBLIES (fig. 4.6) the connected ones with connected complements
// in O(nms). PRED and SUCC closures use an epoch-stamped marking scheme, so no set is cleared
// between calls.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "grasp/model/part_set.h"

namespace grasp {

class BlockingGraph {
 public:
  // `arcs`: the ordered pairs (i, j), i ≠ j, that may carry weight; index = arc id. Duplicates
  // and out-of-range parts throw grasp::Error.
  BlockingGraph(int parts, std::vector<std::pair<int, int>> arcs);

  [[nodiscard]] int parts() const { return parts_; }
  [[nodiscard]] int arc_ids() const { return static_cast<int>(arcs_.size()); }
  [[nodiscard]] std::pair<int, int> arc(int id) const { return arcs_[id]; }
  // The id of the arc i → j, or −1 when the pair is not one of the possible arcs. O(log deg).
  [[nodiscard]] int find(int i, int j) const;

  // Changes arc `id`'s weight by delta; O(1). A weight may not go below zero (grasp::Error).
  void add(int id, int delta);
  [[nodiscard]] int weight(int id) const { return weight_[id]; }
  [[nodiscard]] bool present(int id) const { return weight_[id] > 0; }
  // The ids of the present arcs out of part i (arc(id).second is the head), in no particular
  // order.
  [[nodiscard]] const std::vector<int>& successors(int i) const { return out_[i]; }
  [[nodiscard]] int present_arcs() const { return present_; }

 private:
  int parts_;
  std::vector<std::pair<int, int>> arcs_;
  std::vector<std::vector<std::pair<int, int>>> by_tail_;  // per tail: (head, id), sorted
  std::vector<int> weight_;
  std::vector<std::vector<int>> out_;  // present heads per tail
  std::vector<int> slot_;              // position of a present arc's head in out_[tail]
  int present_ = 0;
};

struct StrongComponents {
  std::vector<int> component;  // per part, 0 … count−1
  int count = 0;
  // Tarjan's order: every component comes after each component it has an arc to (sinks first).
};
[[nodiscard]] StrongComponents strong_components(const BlockingGraph& g);

// The reduced graph (§4.6.1): one node per strong component, an arc between two components when
// some present arc joins their parts; acyclic.
struct ReducedGraph {
  int parts = 0;
  std::vector<PartSet> members;        // per node, its parts
  std::vector<std::vector<int>> succ;  // per node, distinct successor nodes
  std::vector<std::vector<int>> pred;  // per node, distinct predecessor nodes
  std::vector<int> node_of;            // per part
};
[[nodiscard]] ReducedGraph reduce(const BlockingGraph& g, const StrongComponents& sc);
[[nodiscard]] ReducedGraph reduce(const BlockingGraph& g);

// Reusable PRED/SUCC closures over a reduced graph: each call marks with a fresh epoch.
class Closures {
 public:
  explicit Closures(const ReducedGraph& r);
  // Adds to `set` (nodes, as a bitset over the reduced graph's nodes) the node and all its
  // predecessors (successors), the node included; O(size of the closure's arcs). `set` must be
  // closed already (under PRED for add_pred, SUCC for add_succ): the search stops at its nodes.
  void add_pred(int node, std::vector<char>& set);
  void add_succ(int node, std::vector<char>& set);

 private:
  void close(int node, std::vector<char>& set, const std::vector<std::vector<int>>& next);
  const ReducedGraph* r_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t epoch_ = 0;
  std::vector<int> stack_;
};

// ALL-SUBASSEMBLIES (fig. 4.5): calls `free_along_d(S)` for every proper non-empty set of parts
// S with no present arc leaving it (S moves along d, the rest stays), each once.
void all_subassemblies(const ReducedGraph& r,
                       const std::function<void(const PartSet&)>& free_along_d);

// CONN-SUBASSEMBLIES (fig. 4.6): the same restricted to S and its complement both connected in
// the connection graph given by `neighbours` (per part, the parts it shares a link with; the
// graph must be connected). Each set once.
void conn_subassemblies(const ReducedGraph& r, const std::vector<PartSet>& neighbours,
                        const std::function<void(const PartSet&)>& free_along_d);

// The same two enumerations, stopping as soon as the callback returns false; they return
// false then, true when every set was reported.
bool all_subassemblies_until(const ReducedGraph& r,
                             const std::function<bool(const PartSet&)>& free_along_d);
bool conn_subassemblies_until(const ReducedGraph& r, const std::vector<PartSet>& neighbours,
                              const std::function<bool(const PartSet&)>& free_along_d);

}  // namespace grasp
