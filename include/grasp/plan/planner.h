// `grasp plan` as a library call: the connection graph in, the AND/OR graph of assembly
// sequences out (thesis ch. 3: EXPAND over DECOMPOSE over SEPARABLE), with one disassembly
// sequence picked from it and the statistics the thesis reports.
//
//   grasp::AssemblyAnalysis an = grasp::analyse_assembly(assembly, {});  // contacts, interference
//   grasp::PlanRequest rq;  rq.separable.motions = grasp::MotionModel::hybrid;
//   grasp::PlanResult r = grasp::plan(assembly, an.graph, rq);
//   for (const grasp::Operation& op : r.sequence) use(op.moving, op.still, op.motion);
//   r.graph.tree_count_string();
//
// The method and the separability test are plug-ins: plan(context, decomposer, separability)
// runs EXPAND with any Decomposer and any SeparabilityTest (tests and benchmarks inject theirs);
// the other forms build the request's method and GeometricSeparability. The sequence is the
// AND-tree of least cost for the request's preference (choose_tree, sequence_choice.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/model/assembly.h"
#include "grasp/plan/and_or_graph.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/expand.h"
#include "grasp/plan/plan_request.h"
#include "grasp/plan/planning_context.h"
#include "grasp/plan/separability.h"
#include "grasp/plan/sequence_choice.h"

namespace grasp {

// ---- before planning: the model's contacts and its validity ----

struct AnalysisOptions {
  ContactOptions contacts;  // tolerance, threads; its `progress` is replaced by the one below
  // Plan even when parts interpenetrate (they become warnings). Default: refuse.
  bool allow_interference = false;
  // Called with the phase ("contacts", "interference") and the fraction of it done. Optional.
  std::function<void(std::string_view phase, double fraction)> progress;
};

struct AssemblyAnalysis {
  ConnectionGraph graph;
  std::vector<Interference> interferences;
  // Thread declarations that matched no contact; interference planned over.
  std::vector<std::string> warnings;
  double seconds = 0.0;  // contacts and interference
};

// COMPLETE-ASSEMBLY, then the interference check. Interpenetrating parts make every blocking
// relation built on them suspect, so unless `allow_interference` they are refused: grasp::Error
// of kind ErrorKind::interference naming the file, each pair and its depth.
[[nodiscard]] AssemblyAnalysis analyse_assembly(const Assembly& assembly,
                                                const AnalysisOptions& options);

// ---- planning ----

struct PlanStats {
  double seconds = 0.0;  // the whole planning run
  ExpandStats expand;
  SeparableStats separable;
  SweepCacheStats sweeps;
  // The thesis' "geometric calls" (SeparableStats::geometric_calls).
  [[nodiscard]] std::int64_t geometric_calls() const { return separable.geometric_calls(); }
};

struct PlanResult {
  AndOrGraph graph;
  ExpandStatus status = ExpandStatus::complete;
  std::string reason;  // why there is no sequence, or why the run stopped
  std::vector<std::string> warnings;
  std::vector<Operation> sequence;  // one disassembly sequence, first removal first
  // How the sequence was chosen (PlanRequest::prefer) and its cost (meaningful when `sequence`
  // is not empty; the cost is computed for file-order too).
  SequencePreference prefer = SequencePreference::reorientations;
  SequenceCost cost;
  PlanStats stats;
  // With the stability filter (PlanRequest::stability.on): the base parts it held, and gravity.
  std::optional<StabilityUsed> stability;
};

// Fixed pairs (glued, press-fit: Assembly::fixed) are honoured: a split separating one is never
// feasible (GeometricSeparability), and each group of parts fixed together is a leaf of the
// graph (a unit made before assembly), so sequences start from it.
// Throws grasp::Error for a graph of another assembly, or a method that cannot honour
// `connected = false`.
[[nodiscard]] PlanResult plan(PlanningContext& context, Decomposer& decomposer,
                              SeparabilityTest& separability);
// The request's method over GeometricSeparability, in `context`.
[[nodiscard]] PlanResult plan(PlanningContext& context);
// The same with a context made for this run.
[[nodiscard]] PlanResult plan(const Assembly& assembly, const ConnectionGraph& graph,
                              const PlanRequest& request);

// One DECOMPOSE of `node` with the request's method over GeometricSeparability, in `context`
// (the thesis' "Node" time of Table 4.1 when `node` is the whole assembly). The request's
// progress callback hears the candidates examined. `separable` holds SEPARABLE's counters.
struct NodeDecomposition {
  DecomposeResult result;
  SeparableStats separable;
  double seconds = 0.0;
};
[[nodiscard]] NodeDecomposition decompose_node(PlanningContext& context, const PartSet& node);

// The file-order disassembly sequence of the AND/OR graph (`--prefer file-order`): at every
// node, among the arcs whose children both have a complete AND-tree, the one whose moving side
// holds the highest part index (first in order of addition on ties), so that in assembly order
// parts come in as nearly as possible in file order; operations in depth-first order
// (tree_sequence). Empty when the root has no complete AND-tree.
[[nodiscard]] std::vector<Operation> first_sequence(const AndOrGraph& graph);

}  // namespace grasp
