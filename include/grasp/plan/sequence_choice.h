// Which AND-tree of the AND/OR graph becomes the sequence shown (`grasp plan --prefer`), by an
// explicit cost computed exactly by dynamic programming over the graph — never by enumerating
// its trees (the doorbell's full graph has 9.3·10^13). docs/planning.md "The sequence"
// states the rules; in short:
//
//   reorientations  the number of times a workpiece must be turned over: along the assembly
//                   steps done on one workpiece, the approach direction moves from one
//                   hemisphere of the up axis to the other (level steps are neutral)
//   subassembly_operations  steps where both sides hold more than one part
//   depth           the tree's depth: steps on its longest root-to-leaf chain (parallelism)
//
//   grasp::ChosenTree t = grasp::choose_tree(graph, grasp::SequencePreference::reorientations,
//                                            grasp::UpAxis::plus_z);
//   std::vector<grasp::Operation> seq = grasp::tree_sequence(graph, t.arcs);
//   t.cost.reorientations;
#pragma once

#include <string_view>
#include <vector>

#include "grasp/geom/types.h"
#include "grasp/model/assembly.h"
#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"
#include "grasp/plan/and_or_graph.h"

namespace grasp {

// One disassembly operation: `moving` travels along `motion` away from `still`.
struct Operation {
  PartSet moving, still;
  Motion motion;
};

// The cost of the tree shown (`--prefer`), compared lexicographically.
enum class SequencePreference {
  reorientations,  // fewest reorientations, then fewest subassembly operations, then least depth
  depth,           // least depth (most parallelism), then reorientations, then subassemblies
  file_order,      // no cost: the moving side with the highest part index at each node
};
[[nodiscard]] std::string_view to_string(SequencePreference p);  // "reorientations", ...
[[nodiscard]] SequencePreference parse_sequence_preference(std::string_view name);

struct SequenceCost {
  int reorientations = 0;
  int subassembly_operations = 0;
  int depth = 0;
  friend bool operator==(const SequenceCost&, const SequenceCost&) = default;
};

// The hemisphere a step approaches from, relative to up: the side its removal direction points
// to (a translation's direction, a twist's axis of advance, a rotation's exit). Directions
// within 1e-3 rad of level, paths and unspecified motions are `level`: they need no turning.
enum class Hemisphere { level, above, below };
[[nodiscard]] Hemisphere approach_hemisphere(const Motion& removal, const Vec3& up);

// An AND-tree as the arc chosen at each node it reaches (-1 at leaves and at nodes outside the
// tree), indexed by node.
struct ChosenTree {
  std::vector<int> arcs;
  SequenceCost cost;
  bool found = false;  // false when the root has no complete AND-tree
};

// The AND-tree that minimises the preference's cost, and that cost (for file-order: the
// file-order tree and its cost). Exact. Ties are broken at each node by the arc whose moving
// side has fewer parts, then the file-order rule (the moving side holding the highest part
// index, then the arc added first), between states by Hemisphere's order. Time O(nodes + arcs) for
// reorientations, O((nodes + arcs) * D) for depth, D the least depth of a tree; both times the 3 x
// 3 hemisphere states.
[[nodiscard]] ChosenTree choose_tree(const AndOrGraph& graph, SequencePreference preference,
                                     UpAxis up);

// The cost of one given tree, computed from its operations in assembly order (the reverse of
// tree_sequence); `up` names the hemispheres.
[[nodiscard]] SequenceCost tree_cost(const AndOrGraph& graph, const std::vector<int>& arcs,
                                     UpAxis up);

// A tree's operations, first removal first, depth-first: a node's operation, then its moving
// child's, then its still child's. Read backwards (assembly order) the still side is built
// first, then the moving side on its own, then the two are joined.
[[nodiscard]] std::vector<Operation> tree_sequence(const AndOrGraph& graph,
                                                   const std::vector<int>& arcs);

}  // namespace grasp
