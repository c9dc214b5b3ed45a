// Helpers shared by the plan tests: small connection graphs by hand and brute-force oracles
// written independently of src/plan (subset enumeration with a BFS connectivity check).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/part_set.h"
#include "grasp/plan/and_or_graph.h"
#include "grasp/plan/separability.h"

namespace grasp::plan_test {

// An arc as (its node, the lower of its two sides), whatever its motion and which side moves:
// what two graphs are compared by.
using ArcKey = std::pair<PartSet, PartSet>;
inline std::set<ArcKey> arc_keys(const AndOrGraph& g) {
  std::set<ArcKey> out;
  for (int i = 0; i < g.arc_count(); ++i) {
    const AndArc& a = g.arc(i);
    const PartSet& m = g.node(a.moving);
    const PartSet& s = g.node(a.still);
    out.insert({g.node(a.parent), m < s ? m : s});
  }
  return out;
}

// A connection graph with only the topology (links without contacts): enough for the planner.
inline ConnectionGraph graph_of(int n, const std::vector<std::pair<int, int>>& edges) {
  ConnectionGraph g;
  g.part_count = n;
  for (auto [a, b] : edges) {
    Link l;
    l.a = std::min(a, b);
    l.b = std::max(a, b);
    g.links.push_back(l);
  }
  return g;
}

inline ConnectionGraph chain(int n) {
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i + 1 < n; ++i) e.emplace_back(i, i + 1);
  return graph_of(n, e);
}

// Board = part 0, chips 1..n touching only the board.
inline ConnectionGraph star(int chips) {
  std::vector<std::pair<int, int>> e;
  for (int i = 1; i <= chips; ++i) e.emplace_back(0, i);
  return graph_of(chips + 1, e);
}

inline ConnectionGraph random_graph(int n, double p, std::mt19937& rng) {
  std::bernoulli_distribution edge(p);
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (edge(rng)) e.emplace_back(i, j);
  return graph_of(n, e);
}

// Bit masks over at most 64 parts, for the oracles.
using Mask = std::uint64_t;

inline Mask mask_of(const PartSet& s) {
  Mask m = 0;
  for (int i : s.members()) m |= Mask{1} << i;
  return m;
}

inline PartSet set_of(Mask m, int n) {
  PartSet s(n);
  for (int i = 0; i < n; ++i)
    if ((m >> i) & 1U) s.insert(i);
  return s;
}

// Neighbour masks of every part (parts < 64).
inline std::vector<Mask> neighbour_masks(const ConnectionGraph& g) {
  std::vector<Mask> nb(g.part_count, 0);
  for (const Link& l : g.links) {
    nb[l.a] |= Mask{1} << l.b;
    nb[l.b] |= Mask{1} << l.a;
  }
  return nb;
}

// Is the non-empty set `m` connected using only links inside it? (BFS on neighbour masks)
inline bool connected(const std::vector<Mask>& nb, Mask m) {
  if (m == 0) return false;
  Mask seen = m & (~m + 1), frontier = seen;
  while (frontier != 0) {
    Mask next = 0;
    for (Mask f = frontier; f != 0; f &= f - 1) next |= nb[__builtin_ctzll(f)];
    next &= m & ~seen;
    seen |= next;
    frontier = next;
  }
  return seen == m;
}

// Every unordered partitioning of `node`, as the side that does not hold the node's lowest
// part: all 2^(k-1) − 1 subsets of the other k − 1 parts.
inline std::vector<Mask> all_splits(Mask node) {
  std::vector<int> parts;
  for (int i = 0; i < 64; ++i)
    if ((node >> i) & 1U) parts.push_back(i);
  std::vector<Mask> out;
  const int k = static_cast<int>(parts.size());
  for (Mask sub = 1; k > 1 && sub < (Mask{1} << (k - 1)); ++sub) {
    Mask first = 0;
    for (int i = 1; i < k; ++i)
      if ((sub >> (i - 1)) & 1U) first |= Mask{1} << parts[i];
    out.push_back(first);
  }
  return out;
}

// Oracle: all unordered partitionings of `node` with both sides connected, as the side that
// does not hold the node's lowest part.
inline std::set<Mask> brute_conn_partitionings(const ConnectionGraph& g, Mask node) {
  const std::vector<Mask> nb = neighbour_masks(g);
  std::set<Mask> out;
  for (Mask first : all_splits(node))
    if (connected(nb, first) && connected(nb, node & ~first)) out.insert(first);
  return out;
}

// Separable iff the mask predicate holds; the side holding the lowest part of the pair stays.
inline FunctionSeparability mock(std::function<bool(Mask, Mask)> ok, int* calls = nullptr) {
  return FunctionSeparability([ok = std::move(ok), calls](const PartSet& a, const PartSet& b) {
    if (calls != nullptr) ++*calls;
    const Mask ma = mask_of(a), mb = mask_of(b);
    if (!ok(ma, mb)) return Separation::no("mock: blocked");
    const bool a_has_lowest = (ma & (~ma + 1)) < (mb & (~mb + 1));
    return Separation::yes(Motion::translation({0, 0, 1}), a_has_lowest ? MovingSide::second : MovingSide::first);
  });
}

}  // namespace grasp::plan_test
