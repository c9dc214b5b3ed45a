// EXPAND (thesis §3.2.1 fig. 3.7): builds the AND/OR graph from the whole assembly down by
// decomposing every node not yet expanded (memoised on the part set). Mode `full` builds the
// whole graph of feasible sequences; mode `one` searches depth-first and stops as soon as the
// root has one complete AND-tree (the thesis' "single AND-tree"), keeping only that tree.
// Deterministic: nodes are expanded in the order the decomposer returns partitionings.
// Cost: one DECOMPOSE per node reached.
//
//   grasp::GenerateTestDecomposer d;
//   grasp::ExpandRequest rq;  rq.decompose.separability = &sep;
//   grasp::ExpandResult r = grasp::expand(graph, d, rq);
//   std::string trees = r.graph.tree_count_string();
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/plan/and_or_graph.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/interrupt.h"

namespace grasp {

enum class GraphMode { full, one };

struct ExpandProgress {
  int nodes_expanded = 0;
  int nodes = 0;  // nodes in the graph so far
  int arcs = 0;
  std::uint64_t candidates = 0;  // partitionings examined so far, over all nodes
};

struct ExpandRequest {
  GraphMode mode = GraphMode::full;  // default: the whole AND/OR graph
  // Passed to every DECOMPOSE call (connectedness, separability test). Its own interrupt is
  // ignored; `interrupt` below is used instead.
  DecomposeRequest decompose;
  // Checked before each DECOMPOSE and passed into it.
  Interrupt interrupt;
  // Called after each node is expanded, and every few thousand candidates within a node.
  // Optional.
  std::function<void(const ExpandProgress&)> progress;
  // Part sets that are never taken apart (declared fixed groups): such a node is a leaf of the
  // graph (AndOrGraph::mark_unit) and is not decomposed.
  std::vector<PartSet> units;
};

enum class ExpandStatus {
  complete,     // full: the graph is complete; one: a tree was found
  no_sequence,  // one: the root has no complete AND-tree (full reports trees = 0 instead)
  interrupted,  // the deadline or cancel token stopped it; the graph is partial
};

struct ExpandStats {
  int nodes_expanded = 0;        // DECOMPOSE calls
  std::uint64_t candidates = 0;  // partitionings examined, over all nodes
};

struct ExpandResult {
  AndOrGraph graph;
  ExpandStatus status = ExpandStatus::complete;
  std::string reason;  // for no_sequence / interrupted
  std::vector<std::string> warnings;
  ExpandStats stats;
  // Subassemblies of two or more parts that were decomposed and have no feasible partitioning
  // at all, in the order they were met: why a sequence is missing.
  std::vector<PartSet> stuck;
};

// Expands the whole assembly (all graph.part_count parts). Throws grasp::Error on misuse.
[[nodiscard]] ExpandResult expand(const ConnectionGraph& graph, Decomposer& decomposer,
                                  const ExpandRequest& request);

}  // namespace grasp
