#include "grasp/plan/expand.h"

#include <functional>
#include <optional>
#include <unordered_map>
#include <utility>

#include "grasp/model/error.h"
#include "grasp/plan/stability.h"

namespace grasp {

namespace {

class Expander {
 public:
  Expander(Decomposer& decomposer, SeparabilityTest& separability, ExpandResult& result)
      : context_(decomposer.context()),
        decomposer_(decomposer),
        separability_(separability),
        r_(result) {
    if (context_.request().stability.on) stability_.emplace(context_);
  }

  // EXPAND(A) of fig. 3.7: every feasible partitioning becomes an arc, both children expanded.
  void full(int node) {
    if (stopped_ || !expanded_.emplace(node, true).second) return;
    if (r_.graph.node(node).size() < 2 || is_unit(node)) return;
    const PartSet parts = r_.graph.node(node);  // copy: add_node may reallocate
    std::vector<FeasiblePartition> feasible;
    decompose(parts, [&feasible](FeasiblePartition&& f) {
      feasible.push_back(std::move(f));
      return true;
    });
    if (stopped_) return;
    for (FeasiblePartition& f : feasible) {
      const int m = r_.graph.add_node(f.moving);
      const int s = r_.graph.add_node(f.still);
      r_.graph.add_arc(node, m, s, std::move(f.motion));
      full(m);
      full(s);
      if (stopped_) return;
    }
  }

  // Depth-first search for one AND-tree below `parts`, taking the node's partitionings lazily:
  // the enumeration stops at the first whose children both have a tree. Adds the tree's nodes
  // and arcs. Returns the node index, or -1 when `parts` has no complete tree (remembered).
  int one(const PartSet& parts) {
    if (parts.size() == 1) return r_.graph.add_node(parts);
    if (const int u = r_.graph.add_node(parts); is_unit(u)) return u;
    if (const auto it = solved_.find(parts); it != solved_.end()) return it->second;
    if (failed_.count(parts) != 0 || stopped_) return -1;
    int found = -1;
    decompose(parts, [&](FeasiblePartition&& f) {
      if (stopped_) return false;
      const int m = one(f.moving);
      if (m < 0) return !stopped_;
      const int s = one(f.still);
      if (s < 0) return !stopped_;
      found = r_.graph.add_node(parts);
      r_.graph.add_arc(found, m, s, std::move(f.motion));
      solved_.emplace(parts, found);
      return false;
    });
    if (found >= 0) return found;
    if (!stopped_) failed_.emplace(parts, true);
    return -1;
  }

  [[nodiscard]] bool stopped() const { return stopped_; }
  // The stability filter, when the request asks for it.
  [[nodiscard]] const Stability* stability() const { return stability_ ? &*stability_ : nullptr; }

 private:
  // The sink of one node: counts what it passes on and turns candidate counts into progress.
  class NodeSink final : public PartitionSink {
   public:
    NodeSink(Expander& e, std::function<bool(FeasiblePartition&&)> take)
        : e_(e), take_(std::move(take)) {}
    bool feasible(FeasiblePartition&& p) override {
      ++seen;
      if (e_.stability_) {
        // Both sides are subassemblies of the graph: each must stand (--stable).
        PartSet fall = e_.stability_->falling(p.still);
        const bool still_falls = !fall.empty();
        if (!still_falls) fall = e_.stability_->falling(p.moving);
        if (!fall.empty()) {
          ++e_.r_.stats.unstable;
          if (!refused) refused = ExpandResult::Refusal{still_falls ? p.moving : p.still, fall};
          return true;
        }
        // The fixture holds the base: the side with a base part stays, the other one moves (the
        // same relative motion, reversed), so that the words add parts to the base.
        const PartSet& base = e_.stability_->base();
        const bool reversible =
            p.motion.type == MotionType::translation || p.motion.type == MotionType::twist;
        if (reversible && p.moving.intersects(base) && !p.still.intersects(base)) {
          std::swap(p.moving, p.still);
          p.motion = p.motion.reversed();
        }
      }
      ++kept;
      return take_(std::move(p));
    }
    void progress(std::uint64_t in_node) override { e_.report(in_node); }
    std::size_t seen = 0, kept = 0;
    std::optional<ExpandResult::Refusal> refused;

   private:
    Expander& e_;
    std::function<bool(FeasiblePartition&&)> take_;
  };

  // Whether `node` is one of the context's units (marking it as such in the graph).
  bool is_unit(int node) {
    const PartSet& p = r_.graph.node(node);
    for (const PartSet& u : context_.units()) {
      if (u == p) {
        if (r_.graph.arcs_of(node).empty()) r_.graph.mark_unit(node);
        return true;
      }
    }
    return false;
  }

  void decompose(const PartSet& parts, std::function<bool(FeasiblePartition&&)> take) {
    if (context_.interrupt().triggered()) {
      stop();
      return;
    }
    NodeSink sink(*this, std::move(take));
    DecomposeOutcome d = decomposer_.decompose(parts, separability_, sink);
    ++r_.stats.nodes_expanded;
    if (sink.kept == 0 && !d.interrupted && !d.stopped && !stopped_) {
      r_.stuck.push_back(parts);
      if (sink.refused) r_.unstable_only.emplace(parts, *sink.refused);
    }
    r_.stats.candidates += d.stats.candidates;
    r_.stats.partition += d.stats.partition;
    r_.stats.linear += d.stats.linear;
    for (std::string& w : d.warnings) r_.warnings.push_back(std::move(w));
    if (d.interrupted) stop();
    report(0);
  }

  void report(std::uint64_t in_node) const {
    if (context_.request().progress)
      context_.request().progress({r_.stats.nodes_expanded, r_.graph.node_count(),
                                   r_.graph.arc_count(), r_.stats.candidates + in_node});
  }

  void stop() {
    stopped_ = true;
    r_.status = ExpandStatus::interrupted;
    r_.reason = "stopped by the deadline or cancel request";
  }

  bool stopped_ = false;
  const PlanningContext& context_;
  Decomposer& decomposer_;
  SeparabilityTest& separability_;
  ExpandResult& r_;
  std::optional<Stability> stability_;
  std::unordered_map<int, bool> expanded_;
  std::unordered_map<PartSet, bool, PartSetHash> failed_;
  std::unordered_map<PartSet, int, PartSetHash> solved_;
};

// The depth-first search of mode `one` leaves behind the nodes of children whose sibling then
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

ExpandResult expand(Decomposer& decomposer, SeparabilityTest& separability) {
  const PlanningContext& context = decomposer.context();
  const int n = context.part_count();
  if (n < 1) throw Error("expand: the assembly has no parts");
  if (!context.request().decompose.connected && !decomposer.specs().supports_unconnected)
    throw Error("plan: method '" + std::string(decomposer.name()) +
                "' cannot enumerate unconnected partitions");
  ExpandResult r;
  const PartSet whole = PartSet::all(n);
  r.graph = AndOrGraph(whole);
  Expander e(decomposer, separability, r);
  if (const Stability* s = e.stability())
    r.stability = StabilityUsed{s->base(), s->gravity(), s->falling(whole)};
  if (context.request().graph == GraphMode::full) {
    e.full(0);
  } else if (n > 1) {
    const int root = e.one(whole);  // node 0 already holds `whole`, so add_node returns 0
    if (root < 0 && !e.stopped()) {
      r.status = ExpandStatus::no_sequence;
      r.reason = "no feasible disassembly tree: some subassembly cannot be taken apart";
    }
    if (root == 0) r.graph = only_the_tree(r.graph);
  }
  return r;
}

}  // namespace grasp
