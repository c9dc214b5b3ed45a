// `grasp plan` as a library call: the connection graph in, the AND/OR graph of assembly
// sequences out (thesis ch. 3: EXPAND over DECOMPOSE over SEPARABLE), with one disassembly
// sequence picked from it and the statistics the thesis reports.
//
//   grasp::ConnectionGraph g = grasp::complete_assembly(assembly);
//   grasp::PlanOptions o;  o.motions = grasp::MotionModel::hybrid;
//   grasp::PlanResult r = grasp::plan(assembly, g, o);
//   for (const grasp::Operation& op : r.sequence) use(op.moving, op.still, op.motion);
//   r.graph.tree_count_string();
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"
#include "grasp/plan/and_or_graph.h"
#include "grasp/plan/expand.h"
#include "grasp/plan/path_planner.h"
#include "grasp/plan/separable.h"

namespace grasp {

struct PlanOptions {
  std::string method = "generate-test";  // a name of decomposer_names()
  MotionModel motions = MotionModel::hybrid;
  bool connected = true;              // --connected (default) / --no-connected
  GraphMode graph = GraphMode::full;  // --graph full|one
  double tolerance = 0.0;             // sweep tolerance; 0: the graph's
  FreedomOptions freedom;
  PathPlanner* path_planner = nullptr;  // not owned; null: path planning off
  Interrupt interrupt;
  std::function<void(const ExpandProgress&)> progress;  // optional
};

// One disassembly operation: `moving` travels along `motion` away from `still`.
struct Operation {
  PartSet moving, still;
  Motion motion;
};

struct PlanStats {
  double seconds = 0.0;  // the whole planning run
  ExpandStats expand;
  SeparableStats separable;
  SweepCacheStats sweeps;
  // The thesis' "geometric calls": SEPARABLE calls that reached geometry (not pruned by a
  // Constrained answer or a fixed pair).
  [[nodiscard]] std::int64_t geometric_calls() const {
    return separable.calls - separable.constrained_pruned - separable.fixed_pruned;
  }
};

struct PlanResult {
  AndOrGraph graph;
  ExpandStatus status = ExpandStatus::complete;
  std::string reason;  // why there is no sequence, or why the run stopped
  std::vector<std::string> warnings;
  std::vector<Operation> sequence;  // one disassembly sequence, first removal first
  PlanStats stats;
};

// Fixed pairs (glued, press-fit: Assembly::fixed) are honoured: a split separating one is never
// feasible, and each group of parts fixed together is a leaf of the graph (a unit made before
// assembly), so sequences start from it.
// Throws grasp::Error for an unknown method, a graph of another assembly, or a decomposer that
// cannot honour `connected = false`.
[[nodiscard]] PlanResult plan(const Assembly& assembly, const ConnectionGraph& graph,
                              const PlanOptions& options);

// The groups of two or more parts joined by the declared fixed pairs (connected components).
[[nodiscard]] std::vector<PartSet> fixed_groups(const Assembly& assembly);

// One disassembly sequence of the AND/OR graph: at every node, among the arcs whose children
// both have a complete AND-tree, the one whose moving side holds the highest part index (first
// in order of addition on ties), so that in assembly order parts come in as nearly as possible
// in file order; operations in depth-first order (a node's operation, then its moving child's,
// then its still child's). Empty when the root has no complete AND-tree.
[[nodiscard]] std::vector<Operation> first_sequence(const AndOrGraph& graph);

}  // namespace grasp
