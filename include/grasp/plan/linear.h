// The linear method (thesis ch. 6): DECOMPOSE of fig. 6.1, one part taken from the node at a
// time, with MOVABLE answered by precedence expressions where they can (grasp/plan/precedence.h)
// and by SEPARABLE({p}, S ∖ {p}) where they cannot.
//
//   grasp::PlanRequest rq;  rq.method = grasp::Method::linear;
//   rq.linear = {grasp::PeKind::descriptive, grasp::PeScope::global};
//   grasp::PlanningContext ctx(assembly, graph, rq);
//   grasp::LinearDecomposer d(ctx);
//   grasp::GeometricSeparability sep(ctx);
//   grasp::DecomposeResult r = d.decompose_all(node, sep);    // the node's one-part splits
//   d.linear_stats().geometric_calls;  d.expressions(part);   // the global PEs of a part
//
// For each part p of the node, in increasing index: if the rest S ∖ {p} is connected (unless
// DecomposeOptions::connected is off), MOVABLE(p, S):
//   none        SEPARABLE({p}, S ∖ {p}) every time (fig. 6.2);
//   local       p's expression inherited from the node's first parent (fig. 6.3), else the
//               geometry, whose answer becomes p's expression in this node;
//   global      every expression of p's list in order (fig. 6.4), else the geometry, whose
//               answer joins the list.
// What the geometry's answer (a grasp::Separation with every motion swept and its blocking
// pairs) becomes, by kind — each also asking for the same moving side, because SEPARABLE moves
// the side without the largest part (docs/planning.md, "Linear sequences and precedence
// expressions", says why each is sound):
//   movable       T with the same neighbours; global: and none of the motion's blockers in the
//                 whole product (extra sweeps against the parts outside S), no other neighbour.
//   not movable   simple: nothing (?).
//                 contact: F while all of C(p, S) are present — p's neighbours in S, the parts
//                 its motions were swept into, the path planner's constraining parts (all of the
//                 rest after a plain "no").
//                 descriptive: F while one part of every facet group of p's freedom cone (its
//                 neighbours grouped by contact normal), one blocker of every swept motion and
//                 the path planner's parts are present; T once every blocker of one swept motion
//                 is gone, with the same neighbours.
//                 global (both): "blocked" also asks for no other neighbour of p.
// A split whose answer came from an expression carries that expression's motion.
// Precedence expressions need a SeparabilityTest whose geometric() is true; with any other
// (mocks) the method asks the test every time, as with kind none.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string_view>
#include <vector>

#include "grasp/plan/decomposer.h"
#include "grasp/plan/precedence.h"

namespace grasp {


// Whether `s` is connected in the graph of `neighbours` (per part) restricted to `s`: CONNECTED of
// fig. 6.1. A breadth-first search by words: O(|s| · parts / 64).
[[nodiscard]] bool connected_within(const std::vector<PartSet>& neighbours, const PartSet& s);

class LinearDecomposer final : public Decomposer {
 public:
  explicit LinearDecomposer(PlanningContext& context);
  [[nodiscard]] std::string_view name() const override { return "linear"; }
  [[nodiscard]] DecomposerSpecs specs() const override { return {true}; }
  DecomposeOutcome decompose(const PartSet& node, SeparabilityTest& separability,
                             PartitionSink& sink) override;

  [[nodiscard]] const LinearStats& linear_stats() const { return stats_; }
  // The global expressions of `part` in the order they were made, with how often each was
  // evaluated and decided (empty with local or no expressions).
  struct Kept {
    std::shared_ptr<const PrecedenceExpression> expression;
    std::int64_t evaluations = 0, hits = 0;
  };
  [[nodiscard]] const std::vector<Kept>& expressions(int part) const { return global_[part]; }

 private:
  using Table = std::vector<std::shared_ptr<const PrecedenceExpression>>;
  struct Answer {
    bool movable = false;
    FeasiblePartition split;
  };
  Answer movable(int part, const PartSet& node, SeparabilityTest& separability, Table* table,
                 bool use_expressions);
  std::shared_ptr<const PrecedenceExpression> expression_from(int part, const PartSet& node,
                                                              const Separation& s);
  PartSet blockers_in_root(int part, const Motion& m, bool part_moves);

  LinearStats stats_;
  std::vector<PartSet> neighbours_;        // the connection graph's, per part
  std::vector<PartSet> beats_;             // per part: the parts that stay put instead of it
  std::vector<std::vector<Kept>> global_;  // per part
  std::map<PartSet, Table> local_;         // per node: its parts' expressions
  std::map<PartSet, PartSet> parent_;      // node → the first node it was split from
};

}  // namespace grasp
