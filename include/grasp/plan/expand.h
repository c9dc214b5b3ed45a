// EXPAND (thesis §3.2.1 fig. 3.7): builds the AND/OR graph from the whole assembly down,
// decomposing each node once (memoised on the part set).
// - GraphMode::full builds the whole graph of feasible sequences: every node reached is
//   decomposed completely, children in the order the decomposer returns partitionings.
// - GraphMode::one (the thesis' "single AND-tree") searches depth-first and takes each node's
//   partitionings lazily, in the decomposer's order: at every node it stops at the first
//   partitioning whose two children both have a complete tree (found the same way), so only the
//   candidates up to that one are ever tested. The result keeps just that tree. On a board of N
//   chips free to leave this costs N SEPARABLE calls where a complete DECOMPOSE per node would
//   cost N(N+1)/2.
// Deterministic. Fixed groups (the context's units) are leaves and never decomposed. The mode,
// the interrupt and the progress callback come from the context's request.
//
//   grasp::PlanningContext ctx(graph, request);
//   grasp::GenerateTestDecomposer d(ctx);
//   grasp::ExpandResult r = grasp::expand(d, my_test);
//   std::string trees = r.graph.tree_count_string();
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "grasp/plan/and_or_graph.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/partition.h"

namespace grasp {

enum class ExpandStatus {
  complete,     // full: the graph is complete; one: a tree was found
  no_sequence,  // one: the root has no complete AND-tree (full reports trees = 0 instead)
  interrupted,  // the deadline or cancel token stopped it; the graph is partial
};

struct ExpandStats {
  int nodes_expanded = 0;        // DECOMPOSE calls
  std::uint64_t candidates = 0;  // partitionings examined, over all nodes
  PartitionStats partition;      // the partition method's NDBG counters, over all nodes
  LinearStats linear;            // the linear method's, over all nodes
  // Feasible partitionings refused because a side does not stand (`--stable`).
  std::uint64_t unstable = 0;
};

// What the stability filter used (`--stable`): its base parts and gravity, and the parts of the
// whole product that rest on no base part (empty when it stands).
struct StabilityUsed {
  PartSet base;
  Vec3 gravity = Vec3::Zero();
  PartSet root_falling;
};

struct ExpandResult {
  AndOrGraph graph;
  ExpandStatus status = ExpandStatus::complete;
  std::string reason;  // for no_sequence / interrupted
  std::vector<std::string> warnings;
  ExpandStats stats;
  // Subassemblies of two or more parts that were decomposed completely and have no feasible
  // partitioning at all, in the order they were met: why a sequence is missing.
  std::vector<PartSet> stuck;
  // Of those, the ones whose feasible partitionings were all refused by the stability filter,
  // each with its first refusal: taking `away` off leaves `falling` without support.
  struct Refusal {
    PartSet away, falling;
  };
  std::unordered_map<PartSet, Refusal, PartSetHash> unstable_only;
  // With the stability filter: what it used.
  std::optional<StabilityUsed> stability;
};

// Expands the whole assembly (all of the context's parts) with `decomposer` over `separability`.
// Throws grasp::Error on misuse.
[[nodiscard]] ExpandResult expand(Decomposer& decomposer, SeparabilityTest& separability);

}  // namespace grasp
