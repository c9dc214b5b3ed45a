#include "grasp/plan/partitionings.h"

#include <algorithm>
#include <limits>
#include <string>

#include "grasp/model/error.h"

namespace grasp {

namespace {

void check_node(const ConnectionGraph& graph, const PartSet& node, const char* who) {
  if (node.universe() != graph.part_count)
    throw Error(std::string(who) + ": node has universe " + std::to_string(node.universe()) +
                " but the connection graph has " + std::to_string(graph.part_count) + " parts");
  if (node.empty()) throw Error(std::string(who) + ": empty node");
}

// The connection graph restricted to a node, on local indices 0..k-1 (increasing part index).
struct LocalGraph {
  std::vector<int> parts;             // local -> global
  std::vector<std::vector<int>> adj;  // sorted neighbour lists

  LocalGraph(const ConnectionGraph& graph, const PartSet& node) : parts(node.members()) {
    std::vector<int> local(graph.part_count, -1);
    for (std::size_t i = 0; i < parts.size(); ++i) local[parts[i]] = static_cast<int>(i);
    adj.resize(parts.size());
    for (const Link& l : graph.links) {
      const int a = local[l.a], b = local[l.b];
      if (a < 0 || b < 0 || a == b) continue;
      adj[a].push_back(b);
      adj[b].push_back(a);
    }
    for (auto& v : adj) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
  }
  [[nodiscard]] int size() const { return static_cast<int>(parts.size()); }

  // Connected components of the local vertices outside `removed`. O(n + m).
  [[nodiscard]] std::vector<PartSet> components(const PartSet& removed) const {
    std::vector<PartSet> cc;
    PartSet seen = removed;
    std::vector<int> stack;
    for (int s = 0; s < size(); ++s) {
      if (seen.contains(s)) continue;
      PartSet c(size());
      seen.insert(s);
      stack.push_back(s);
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        c.insert(u);
        for (int w : adj[u])
          if (!seen.contains(w)) {
            seen.insert(w);
            stack.push_back(w);
          }
      }
      cc.push_back(std::move(c));
    }
    return cc;
  }

  [[nodiscard]] PartSet to_global(const PartSet& local, int universe) const {
    PartSet g(universe);
    for (int i : local.members()) g.insert(parts[i]);
    return g;
  }
};

// CONN-SUPERSETS(S1, S2) of fig. 3.9: visits every connected partitioning (S1', A∖S1') with
// S1' ⊇ S1 and A∖S1' ⊇ S2, as soon as it is found (nothing is stored: the recursion holds
// O(n) sets per level), until the visitor returns false. Requires S1 connected, S1 and S2
// disjoint and non-empty.
class ConnSupersets {
 public:
  ConnSupersets(const LocalGraph& g, const std::function<bool(const PartSet&)>& visit)
      : g_(g), visit_(visit) {}

  [[nodiscard]] bool stopped() const { return stopped_; }

  void run(PartSet s1, PartSet s2) {
    if (stopped_) return;
    const std::vector<PartSet> cc = g_.components(s1);
    if (cc.size() > 1) {
      // Only supersets that take in all components but one keep the complement connected;
      // the one left out must be the one holding S2.
      int keep = -1;
      for (std::size_t i = 0; i < cc.size(); ++i)
        if (s2.is_subset_of(cc[i])) keep = static_cast<int>(i);
      if (keep < 0) return;
      for (std::size_t j = 0; j < cc.size(); ++j)
        if (static_cast<int>(j) != keep) s1 |= cc[j];
    }
    if (!visit_(s1)) {
      stopped_ = true;
      return;
    }
    // Each neighbour of S1 outside S2 is a pivot: first the partitionings with it in S1',
    // then (by adding it to S2) those with it in S2'.
    for (int p : neighbours(s1)) {
      if (stopped_) return;
      if (s2.contains(p)) continue;
      PartSet bigger = s1;
      bigger.insert(p);
      run(bigger, s2);
      s2.insert(p);
    }
  }

 private:
  [[nodiscard]] std::vector<int> neighbours(const PartSet& s) const {
    PartSet seen = s;
    std::vector<int> nb;
    for (int u : s.members())
      for (int w : g_.adj[u])
        if (!seen.contains(w)) {
          seen.insert(w);
          nb.push_back(w);
        }
    std::sort(nb.begin(), nb.end());
    return nb;
  }

  const LocalGraph& g_;
  const std::function<bool(const PartSet&)>& visit_;
  bool stopped_ = false;
};

}  // namespace

void for_each_conn_partitioning(const ConnectionGraph& graph, const PartSet& node,
                                const std::function<bool(const Partitioning&)>& visit) {
  check_node(graph, node, "conn_partitionings");
  const LocalGraph g(graph, node);
  const int k = g.size();
  if (k < 2) return;
  const PartSet all = PartSet::all(k);
  const std::vector<PartSet> cc = g.components(PartSet(k));
  if (cc.size() == 2) {
    // The thesis assumes C(A) connected; a node in two pieces splits only between them.
    const bool zero_first = cc[0].contains(0);
    (void)visit({g.to_global(zero_first ? cc[1] : cc[0], node.universe()),
                 g.to_global(zero_first ? cc[0] : cc[1], node.universe())});
    return;
  }
  if (cc.size() > 2) return;  // one side would be disconnected in every split

  const std::function<bool(const PartSet&)> emit = [&](const PartSet& f) {
    PartSet second = all;
    second -= f;
    return visit({g.to_global(f, node.universe()), g.to_global(second, node.universe())});
  };
  ConnSupersets supersets(g, emit);
  // P0 = the lowest part stays in the second set; each other part in turn is the pivot.
  PartSet s(k);
  s.insert(0);
  for (int i = 1; i < k && !supersets.stopped(); ++i) {
    PartSet s1(k);
    s1.insert(i);
    supersets.run(s1, s);
    s.insert(i);
  }
}

std::vector<Partitioning> conn_partitionings(const ConnectionGraph& graph, const PartSet& node) {
  std::vector<Partitioning> result;
  for_each_conn_partitioning(graph, node, [&](const Partitioning& p) {
    result.push_back(p);
    return true;
  });
  return result;
}

std::uint64_t partitioning_count(int n) {
  if (n < 2) return 0;
  if (n - 1 >= 64) return std::numeric_limits<std::uint64_t>::max();
  return (std::uint64_t{1} << (n - 1)) - 1;
}

void for_each_partitioning(const PartSet& node,
                           const std::function<bool(const Partitioning&)>& visit) {
  const std::vector<int> parts = node.members();
  const int k = static_cast<int>(parts.size());
  if (k < 2) return;
  if (k - 1 > 63)
    throw Error("for_each_partitioning: " + std::to_string(k) +
                " parts have too many partitionings to enumerate");
  const std::uint64_t count = partitioning_count(k);
  for (std::uint64_t mask = 1; mask <= count; ++mask) {
    Partitioning p{PartSet(node.universe()), PartSet(node.universe())};
    p.second.insert(parts[0]);
    for (int i = 1; i < k; ++i) {
      if ((mask >> (i - 1)) & 1U)
        p.first.insert(parts[i]);
      else
        p.second.insert(parts[i]);
    }
    if (!visit(p)) return;
  }
}

}  // namespace grasp
