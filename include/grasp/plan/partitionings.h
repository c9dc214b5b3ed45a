// Partitionings of a node's parts into two (thesis §3.2.3).
// conn_partitionings is CONN-PARTITIONINGS (fig. 3.9): every partitioning of `node` into two
// sets each connected in the connection graph restricted to `node`, each unordered pair once,
// in O(n·m·s) time for n parts, m links and s such partitionings (no cut-set enumeration).
// for_each_partitioning enumerates all 2^(n-1) − 1 partitionings (the `--no-connected` mode).
//
//   for (const grasp::Partitioning& p : grasp::conn_partitionings(graph, node)) use(p.first);
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/part_set.h"

namespace grasp {

// `second` holds the node's lowest-numbered part (thesis: P0 is always in the second set).
struct Partitioning {
  PartSet first, second;
};

// All connected partitionings of `node` (a part set over graph.part_count parts). When the
// restricted graph has two components, that split is the only one; with more, there is none.
// Throws grasp::Error when `node` is empty or of another universe.
[[nodiscard]] std::vector<Partitioning> conn_partitionings(const ConnectionGraph& graph,
                                                           const PartSet& node);
// The same partitionings in the same order, each passed to `visit` as it is found (until it
// returns false) instead of stored: memory O(n) per recursion level rather than O(s) — the
// friction tester's first node has 177 972 of them, a looser design millions.
void for_each_conn_partitioning(const ConnectionGraph& graph, const PartSet& node,
                                const std::function<bool(const Partitioning&)>& visit);

// Number of unordered partitionings of n parts into two non-empty sets, 2^(n-1) − 1, saturated
// at UINT64_MAX.
[[nodiscard]] std::uint64_t partitioning_count(int n);
// Calls `visit` with every partitioning of `node` (connected or not) until it returns false.
// Deterministic order: a binary counter over the node's parts except the lowest. Throws
// grasp::Error when the node has more than 63 parts (the count would not fit).
void for_each_partitioning(const PartSet& node, const std::function<bool(const Partitioning&)>& visit);

}  // namespace grasp
