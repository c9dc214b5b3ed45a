// Directional blocking graphs (thesis §4.2, §4.6) against brute force written separately here:
// mutual reachability by a transitive closure for the strong components, every subset of the
// parts for ALL-SUBASSEMBLIES and CONN-SUBASSEMBLIES, a plain set of present arcs for the O(1)
// weight updates.
#include "grasp/blocking/blocking_graph.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <vector>

#include "grasp/model/error.h"

namespace grasp {
namespace {

using Arcs = std::vector<std::pair<int, int>>;

// A random connected "connection graph" on n parts (a random spanning tree plus extra links),
// every link usable in both directions, and random weights on a random half of the arcs: the
// DBG of some motion, whose arcs derive from links as the thesis' do.
struct RandomCase {
  int n = 0;
  Arcs arcs;
  std::vector<PartSet> neighbours;
};

RandomCase random_case(std::mt19937_64& rng, int n, double extra_link) {
  RandomCase c;
  c.n = n;
  c.neighbours.assign(static_cast<std::size_t>(n), PartSet(n));
  std::set<std::pair<int, int>> links;
  for (int v = 1; v < n; ++v) links.insert({static_cast<int>(rng() % v), v});
  std::bernoulli_distribution more(extra_link);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (more(rng)) links.insert({a, b});
  for (const auto& [a, b] : links) {
    c.arcs.emplace_back(a, b);
    c.arcs.emplace_back(b, a);
    c.neighbours[static_cast<std::size_t>(a)].insert(b);
    c.neighbours[static_cast<std::size_t>(b)].insert(a);
  }
  return c;
}

// Present arcs by brute force: a weight per arc id, updated alongside the graph.
std::set<std::pair<int, int>> present_pairs(const Arcs& arcs, const std::vector<int>& w) {
  std::set<std::pair<int, int>> out;
  for (std::size_t id = 0; id < arcs.size(); ++id)
    if (w[id] > 0) out.insert(arcs[id]);
  return out;
}

// reach[i][j]: a path of present arcs from i to j (i reaches itself).
std::vector<std::vector<char>> reachability(int n, const std::set<std::pair<int, int>>& arcs) {
  std::vector<std::vector<char>> r(static_cast<std::size_t>(n),
                                   std::vector<char>(static_cast<std::size_t>(n), 0));
  for (int i = 0; i < n; ++i) r[i][i] = 1;
  for (const auto& [i, j] : arcs) r[i][j] = 1;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (r[i][k] && r[k][j]) r[i][j] = 1;
  return r;
}

bool connected(const PartSet& s, const std::vector<PartSet>& nb) {
  const std::vector<int> m = s.members();
  if (m.empty()) return false;
  PartSet seen(s.universe());
  std::vector<int> stack = {m.front()};
  seen.insert(m.front());
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (const int w : nb[static_cast<std::size_t>(v)].members())
      if (s.contains(w) && !seen.contains(w)) {
        seen.insert(w);
        stack.push_back(w);
      }
  }
  return seen.size() == s.size();
}

// Every proper non-empty S with no present arc leaving it; with `conn`, S and its complement
// connected too. As sorted member lists.
std::set<std::vector<int>> brute_free_sets(int n, const std::set<std::pair<int, int>>& arcs,
                                           const std::vector<PartSet>* conn) {
  std::set<std::vector<int>> out;
  for (std::uint32_t mask = 1; mask + 1 < (1U << n); ++mask) {
    PartSet s(n);
    for (int i = 0; i < n; ++i)
      if (mask & (1U << i)) s.insert(i);
    bool leaves = false;
    for (const auto& [i, j] : arcs) leaves = leaves || (s.contains(i) && !s.contains(j));
    if (leaves) continue;
    if (conn != nullptr && (!connected(s, *conn) || !connected(s.complement(), *conn))) continue;
    out.insert(s.members());
  }
  return out;
}

TEST(BlockingGraph, WeightUpdatesKeepThePresentArcs) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomCase c = random_case(rng, 2 + static_cast<int>(rng() % 9), 0.3);
    BlockingGraph g(c.n, c.arcs);
    std::vector<int> w(c.arcs.size(), 0);
    for (int step = 0; step < 60; ++step) {
      const int id = static_cast<int>(rng() % c.arcs.size());
      const int delta = (rng() % 2 == 0 || w[id] == 0) ? 1 + static_cast<int>(rng() % 2) : -1;
      g.add(id, delta);
      w[id] += delta;
    }
    const std::set<std::pair<int, int>> want = present_pairs(c.arcs, w);
    std::set<std::pair<int, int>> got;
    for (int i = 0; i < c.n; ++i)
      for (const int id : g.successors(i)) {
        EXPECT_EQ(g.arc(id).first, i);
        EXPECT_TRUE(got.insert(g.arc(id)).second) << "arc listed twice";
      }
    EXPECT_EQ(got, want);
    EXPECT_EQ(g.present_arcs(), static_cast<int>(want.size()));
    for (std::size_t id = 0; id < c.arcs.size(); ++id) {
      EXPECT_EQ(g.weight(static_cast<int>(id)), w[id]);
      EXPECT_EQ(g.find(c.arcs[id].first, c.arcs[id].second), static_cast<int>(id));
    }
  }
}

TEST(BlockingGraph, BadArcsAndNegativeWeightsAreRefused) {
  EXPECT_THROW(BlockingGraph(2, Arcs{{0, 0}}), Error);
  EXPECT_THROW(BlockingGraph(2, Arcs{{0, 2}}), Error);
  EXPECT_THROW(BlockingGraph(2, Arcs{{0, 1}, {0, 1}}), Error);
  BlockingGraph g(2, Arcs{{0, 1}});
  EXPECT_EQ(g.find(1, 0), -1);
  EXPECT_THROW(g.add(0, -1), Error);
}

TEST(BlockingGraph, StrongComponentsAreMutualReachability) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const RandomCase c = random_case(rng, 1 + static_cast<int>(rng() % 12), 0.25);
    BlockingGraph g(c.n, c.arcs);
    std::vector<int> w(c.arcs.size(), 0);
    for (std::size_t id = 0; id < c.arcs.size(); ++id)
      if (rng() % 2 == 0) {
        g.add(static_cast<int>(id), 1);
        w[id] = 1;
      }
    const std::set<std::pair<int, int>> arcs = present_pairs(c.arcs, w);
    const auto reach = reachability(c.n, arcs);
    const StrongComponents sc = strong_components(g);
    for (int i = 0; i < c.n; ++i)
      for (int j = 0; j < c.n; ++j)
        EXPECT_EQ(sc.component[i] == sc.component[j], reach[i][j] && reach[j][i]);
    // Sinks first: an arc between two components goes to a lower number.
    for (const auto& [i, j] : arcs)
      if (sc.component[i] != sc.component[j]) {
        EXPECT_GT(sc.component[i], sc.component[j]);
      }
    const ReducedGraph r = reduce(g, sc);
    ASSERT_EQ(static_cast<int>(r.members.size()), sc.count);
    std::set<std::pair<int, int>> want, got;
    for (const auto& [i, j] : arcs)
      if (sc.component[i] != sc.component[j]) want.insert({sc.component[i], sc.component[j]});
    for (int a = 0; a < sc.count; ++a) {
      for (const int b : r.succ[a]) EXPECT_TRUE(got.insert({a, b}).second) << "duplicate arc";
      for (const int b : r.pred[a]) EXPECT_TRUE(want.count({b, a}));
    }
    EXPECT_EQ(got, want);
  }
}

TEST(BlockingGraph, LongCycleNeedsNoRecursion) {
  // 200 000 parts in one directed cycle: one strong component; a recursive Tarjan would
  // overflow the stack.
  const int n = 200000;
  Arcs arcs;
  for (int i = 0; i < n; ++i) arcs.emplace_back(i, (i + 1) % n);
  BlockingGraph g(n, arcs);
  for (int id = 0; id < n; ++id) g.add(id, 1);
  EXPECT_EQ(strong_components(g).count, 1);
  g.add(n - 1, -1);  // open the cycle: a chain of n singletons
  EXPECT_EQ(strong_components(g).count, n);
}

TEST(BlockingGraph, ChainGivesItsTails) {
  // a → b → c (a blocked by b, b by c): along d, {c} and {b, c} are free; the reversed motion
  // frees {a} and {a, b}, their complements.
  BlockingGraph g(3, Arcs{{0, 1}, {1, 2}});
  g.add(0, 1);
  g.add(1, 1);
  std::set<std::vector<int>> got;
  all_subassemblies(reduce(g), [&](const PartSet& s) { got.insert(s.members()); });
  EXPECT_EQ(got, (std::set<std::vector<int>>{{2}, {1, 2}}));
}

// Random DBGs of up to 10 parts (every arc present with probability 1/5 … 4/5), each enumerated
// by `method` and compared with every subset; `connected` asks for connected sets and
// complements (CONN-SUBASSEMBLIES), else any (ALL-SUBASSEMBLIES).
void expect_matches_every_subset(std::uint64_t seed, double extra_link, bool connected) {
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 400; ++trial) {
    const RandomCase c = random_case(rng, 1 + static_cast<int>(rng() % 10), extra_link);
    BlockingGraph g(c.n, c.arcs);
    std::vector<int> w(c.arcs.size(), 0);
    const int density = 1 + static_cast<int>(rng() % 4);
    for (std::size_t id = 0; id < c.arcs.size(); ++id)
      if (static_cast<int>(rng() % 5) < density) {
        g.add(static_cast<int>(id), 1);
        w[id] = 1;
      }
    std::vector<std::vector<int>> got;
    const auto collect = [&](const PartSet& s) { got.push_back(s.members()); };
    if (connected) {
      conn_subassemblies(reduce(g), c.neighbours, collect);
    } else {
      all_subassemblies(reduce(g), collect);
    }
    const std::set<std::vector<int>> unique(got.begin(), got.end());
    EXPECT_EQ(unique.size(), got.size()) << "a set reported twice, trial " << trial;
    EXPECT_EQ(unique,
              brute_free_sets(c.n, present_pairs(c.arcs, w), connected ? &c.neighbours : nullptr))
        << "trial " << trial;
  }
}

TEST(BlockingGraph, AllSubassembliesMatchEverySubset) {
  expect_matches_every_subset(3, 0.3, false);
}

TEST(BlockingGraph, ConnSubassembliesMatchEveryConnectedSubset) {
  expect_matches_every_subset(4, 0.2, true);
}

}  // namespace
}  // namespace grasp
