#include "grasp/plan/expand.h"

#include <functional>
#include <unordered_map>
#include <utility>

#include "grasp/model/error.h"

namespace grasp {

namespace {

class Expander {
 public:
  Expander(const ConnectionGraph& graph, Decomposer& decomposer, const ExpandRequest& request,
           ExpandResult& result)
      : graph_(graph), decomposer_(decomposer), request_(request), r_(result) {
    rq_ = request.decompose;
    rq_.interrupt = request.interrupt;
    if (request.progress) {
      rq_.progress = [this](std::uint64_t in_node) {
        request_.progress({r_.stats.nodes_expanded, r_.graph.node_count(), r_.graph.arc_count(),
                           r_.stats.candidates + in_node});
      };
    }
  }

  // EXPAND(A) of fig. 3.7: every feasible partitioning becomes an arc, both children expanded.
  void full(int node) {
    if (stopped_ || !expanded_.emplace(node, true).second) return;
    if (r_.graph.node(node).size() < 2 || is_unit(node)) return;
    const PartSet parts = r_.graph.node(node);  // copy: add_node may reallocate
    DecomposeResult d = decompose(parts);
    if (stopped_) return;
    for (FeasiblePartition& f : d.feasible) {
      const int m = r_.graph.add_node(f.moving);
      const int s = r_.graph.add_node(f.still);
      r_.graph.add_arc(node, m, s, std::move(f.motion));
      full(m);
      full(s);
      if (stopped_) return;
    }
  }

  // Depth-first search for one AND-tree below `parts`; adds only the tree's nodes and arcs.
  // Returns the node index, or -1 when `parts` has no complete tree (remembered).
  int one(const PartSet& parts) {
    if (parts.size() == 1) return r_.graph.add_node(parts);
    if (const int u = r_.graph.add_node(parts); is_unit(u)) return u;
    if (const auto it = solved_.find(parts); it != solved_.end()) return it->second;
    if (failed_.count(parts) != 0 || stopped_) return -1;
    DecomposeResult d = decompose(parts);
    for (FeasiblePartition& f : d.feasible) {
      if (stopped_) return -1;
      const int m = one(f.moving);
      if (m < 0) continue;
      const int s = one(f.still);
      if (s < 0) continue;
      const int node = r_.graph.add_node(parts);
      r_.graph.add_arc(node, m, s, std::move(f.motion));
      solved_.emplace(parts, node);
      return node;
    }
    if (!stopped_) failed_.emplace(parts, true);
    return -1;
  }

 private:
  // Whether `node` is one of the request's units (marking it as such in the graph).
  bool is_unit(int node) {
    const PartSet& p = r_.graph.node(node);
    for (const PartSet& u : request_.units) {
      if (u == p) {
        if (r_.graph.arcs_of(node).empty()) r_.graph.mark_unit(node);
        return true;
      }
    }
    return false;
  }

  DecomposeResult decompose(const PartSet& parts) {
    if (request_.interrupt.triggered()) {
      stop();
      return {};
    }
    DecomposeResult d = decomposer_.decompose(graph_, parts, rq_);
    ++r_.stats.nodes_expanded;
    if (d.feasible.empty() && !d.interrupted) r_.stuck.push_back(parts);
    r_.stats.candidates += d.stats.candidates;
    for (std::string& w : d.warnings) r_.warnings.push_back(std::move(w));
    if (d.interrupted) stop();
    if (request_.progress)
      request_.progress({r_.stats.nodes_expanded, r_.graph.node_count(), r_.graph.arc_count(),
                         r_.stats.candidates});
    return d;
  }
  void stop() {
    stopped_ = true;
    r_.status = ExpandStatus::interrupted;
    r_.reason = "stopped by the deadline or cancel request";
  }

 public:
  bool stopped_ = false;

 private:
  const ConnectionGraph& graph_;
  Decomposer& decomposer_;
  const ExpandRequest& request_;
  DecomposeRequest rq_;
  ExpandResult& r_;
  std::unordered_map<int, bool> expanded_;
  std::unordered_map<PartSet, bool, PartSetHash> failed_;
  std::unordered_map<PartSet, int, PartSetHash> solved_;
};

// The depth-first search of mode `one` leaves behind the subtrees of children whose sibling then
// failed; the result keeps only the tree hanging from the root (each solved node has exactly
// one arc). Found by the soundness test: 42 arcs for the 42-part engine instead of 41.
AndOrGraph only_the_tree(const AndOrGraph& g) {
  AndOrGraph kept(g.node(0));
  const std::function<int(int)> copy = [&](int n) {
    const int k = kept.add_node(g.node(n));
    if (g.is_leaf(n)) {
      if (g.node(n).size() > 1) kept.mark_unit(k);
      return k;
    }
    const AndArc& a = g.arc(g.arcs_of(n).front());
    const int m = copy(a.moving);
    const int s = copy(a.still);
    kept.add_arc(k, m, s, a.motion);
    return k;
  };
  copy(0);
  return kept;
}

}  // namespace

ExpandResult expand(const ConnectionGraph& graph, Decomposer& decomposer,
                    const ExpandRequest& request) {
  if (graph.part_count < 1) throw Error("expand: the assembly has no parts");
  if (request.decompose.separability == nullptr)
    throw Error("expand: the request has no separability test");
  ExpandResult r;
  const PartSet whole = PartSet::all(graph.part_count);
  r.graph = AndOrGraph(whole);
  Expander e(graph, decomposer, request, r);
  if (request.mode == GraphMode::full) {
    e.full(0);
  } else if (graph.part_count > 1) {
    const int root = e.one(whole);  // node 0 already holds `whole`, so add_node returns 0
    if (root < 0 && !e.stopped_) {
      r.status = ExpandStatus::no_sequence;
      r.reason = "no feasible disassembly tree: some subassembly cannot be taken apart";
    }
    if (root == 0) r.graph = only_the_tree(r.graph);
  }
  return r;
}

}  // namespace grasp
