// EXPAND (fig. 3.7): graph sizes derived by hand or by an independent brute-force recursion.
#include "grasp/plan/expand.h"

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <set>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "plan/plan_test_util.h"

namespace grasp::plan_test {
namespace {

ExpandResult run(const ConnectionGraph& g, SeparabilityTest& sep, GraphMode mode) {
  PlanRequest rq;
  rq.graph = mode;
  PlanningContext ctx(g, rq);
  GenerateTestDecomposer d(ctx);
  return expand(d, sep);
}

// Board = part 0 with N chips, no two chips touching; separable iff one side is a single chip
// and the other holds the board.
//   Nodes: every subassembly reached holds the board and any subset of chips (2^N, the root
//   included, a bare board being the leaf), plus the N single chips: 2^N + N.
//   Arcs: a node with the board and k ≥ 1 chips can drop each of its k chips: Σ_k k·C(N,k) =
//   N·2^(N−1).
//   Trees: T(k) = k·T(k−1), T(0) = 1, so T(N) = N!.
TEST(Expand, BoardWithChips) {
  FunctionSeparability sep([](const PartSet& a, const PartSet& b) {
    const bool a_chip = a.size() == 1 && !a.contains(0), b_chip = b.size() == 1 && !b.contains(0);
    if (a_chip && b.contains(0))
      return Separation::yes(Motion::translation({0, 0, 1}), MovingSide::first);
    if (b_chip && a.contains(0))
      return Separation::yes(Motion::translation({0, 0, 1}), MovingSide::second);
    return Separation::no("not a chip off the board");
  });
  long factorial = 2;  // 2!
  for (int n = 3; n <= 10; ++n) {
    factorial *= n;
    const ExpandResult r = run(star(n), sep, GraphMode::full);
    EXPECT_EQ(r.status, ExpandStatus::complete);
    EXPECT_EQ(r.graph.node_count(), (1 << n) + n) << n;
    EXPECT_EQ(r.graph.arc_count(), n << (n - 1)) << n;
    EXPECT_EQ(r.graph.tree_count_string(), std::to_string(factorial)) << n;
    for (int a = 0; a < r.graph.arc_count(); ++a) {
      const AndArc& arc = r.graph.arc(a);
      EXPECT_EQ(r.graph.node(arc.moving).size(), 1);  // the chip moves
      EXPECT_TRUE(r.graph.node(arc.still).contains(0));
    }
  }
}

// Independent oracle: the AND/OR graph of "every connected partitioning is feasible", by
// recursion over bit masks with the brute-force partitionings.
struct BruteGraph {
  std::map<Mask, std::set<Mask>> arcs;  // node → first sides
  std::map<Mask, long> trees;
  long count(const ConnectionGraph& g, Mask node) {
    if (auto it = trees.find(node); it != trees.end()) return it->second;
    if ((node & (node - 1)) == 0) return trees[node] = 1;
    long t = 0;
    const std::set<Mask> firsts = brute_conn_partitionings(g, node);
    arcs[node] = firsts;
    for (Mask f : firsts) t += count(g, f) * count(g, node & ~f);
    return trees[node] = t;
  }
  [[nodiscard]] std::size_t arc_count() const {
    std::size_t n = 0;
    for (const auto& [node, f] : arcs) n += f.size();
    return n;
  }
};

FunctionSeparability everything() {
  return FunctionSeparability([](const PartSet&, const PartSet&) {
    return Separation::yes(Motion::unspecified(), MovingSide::first);
  });
}

TEST(Expand, ChainMatchesBruteForceAndCatalan) {
  FunctionSeparability sep = everything();
  const long catalan[] = {1, 1, 2, 5, 14, 42, 132, 429, 1430, 4862};
  for (int n = 2; n <= 10; ++n) {
    const ConnectionGraph g = chain(n);
    const ExpandResult r = run(g, sep, GraphMode::full);
    BruteGraph b;
    const long trees = b.count(g, (Mask{1} << n) - 1);
    EXPECT_EQ(r.graph.node_count(), static_cast<int>(b.trees.size())) << n;
    EXPECT_EQ(r.graph.node_count(), n * (n + 1) / 2) << n;  // the intervals
    EXPECT_EQ(static_cast<std::size_t>(r.graph.arc_count()), b.arc_count()) << n;
    EXPECT_EQ(r.graph.tree_count_string(), std::to_string(trees)) << n;
    EXPECT_EQ(trees, catalan[n - 1]) << n;  // binary bracketings of n parts
  }
}

TEST(Expand, RandomGraphsMatchBruteForce) {
  FunctionSeparability sep = everything();
  std::mt19937 rng(99);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 7;
    const ConnectionGraph g = random_graph(n, 0.5, rng);
    const ExpandResult r = run(g, sep, GraphMode::full);
    BruteGraph b;
    const long trees = b.count(g, (Mask{1} << n) - 1);
    EXPECT_EQ(static_cast<std::size_t>(r.graph.arc_count()), b.arc_count()) << trial;
    EXPECT_EQ(r.graph.tree_count_string(), std::to_string(trees)) << trial;
    for (int i = 0; i < r.graph.node_count(); ++i)
      EXPECT_EQ(b.trees.count(mask_of(r.graph.node(i))), 1u) << trial;
  }
}

TEST(Expand, OneModeYieldsExactlyOneTree) {
  FunctionSeparability sep = everything();
  for (int n = 1; n <= 9; ++n) {
    const ConnectionGraph g = chain(n);
    const ExpandResult one = run(g, sep, GraphMode::one);
    const ExpandResult full = run(g, sep, GraphMode::full);
    EXPECT_EQ(one.status, ExpandStatus::complete);
    EXPECT_EQ(one.graph.tree_count_string(), "1") << n;
    EXPECT_EQ(one.graph.node_count(), 2 * n - 1) << n;  // a binary tree with n leaves
    EXPECT_EQ(one.graph.arc_count(), n - 1) << n;
    EXPECT_EQ(one.graph.node(0), PartSet::all(n));
    for (int a = 0; a < one.graph.arc_count(); ++a) {  // every operation is in the full graph
      const AndArc& arc = one.graph.arc(a);
      const int p = full.graph.find(one.graph.node(arc.parent));
      ASSERT_GE(p, 0);
      bool found = false;
      for (int fa : full.graph.arcs_of(p))
        found |= full.graph.node(full.graph.arc(fa).moving) == one.graph.node(arc.moving);
      EXPECT_TRUE(found);
    }
  }
}

TEST(Expand, OneModeBacktracksAndReportsNoSequence) {
  // Chain 0-1-2-3 where every connected split is feasible except those of {1,2,3} (welded).
  // Full graph by hand: root → {1,2,3}|{0} (0 trees), {2,3}|{0,1} (1 tree), {3}|{0,1,2}
  // (2 trees: {1,2}|{0} or {2}|{0,1}) — 3 trees. CONN-PARTITIONINGS yields {1,2,3}|{0} first
  // (pivot 1 takes in the component {2,3}), so depth-first search must back out of it.
  FunctionSeparability sep([](const PartSet& a, const PartSet& b) {
    PartSet u = a;
    u |= b;
    if (u.size() == 3 && !u.contains(0)) return Separation::no("welded");
    return Separation::yes(Motion::unspecified(), MovingSide::first);
  });
  const ExpandResult r = run(chain(4), sep, GraphMode::one);
  const ExpandResult full = run(chain(4), sep, GraphMode::full);
  EXPECT_EQ(full.graph.tree_count_string(), "3");
  EXPECT_EQ(r.status, ExpandStatus::complete);
  EXPECT_EQ(r.graph.tree_count_string(), "1");
  for (int i = 0; i < r.graph.node_count(); ++i) {
    const PartSet& s = r.graph.node(i);
    EXPECT_FALSE(s.size() == 3 && !s.contains(0));
  }
  FunctionSeparability never([](const PartSet&, const PartSet&) { return Separation::no("no"); });
  const ExpandResult none = run(chain(4), never, GraphMode::one);
  EXPECT_EQ(none.status, ExpandStatus::no_sequence);
  EXPECT_EQ(none.graph.tree_count_string(), "0");
  EXPECT_FALSE(none.reason.empty());
}

TEST(Expand, ProgressAndCancel) {
  FunctionSeparability sep = everything();
  const ConnectionGraph g = chain(6);
  PlanRequest rq;
  int calls = 0, last = 0;
  rq.progress = [&](const PlanProgress& p) {
    ++calls;
    EXPECT_EQ(p.nodes_expanded, last + 1);
    last = p.nodes_expanded;
  };
  PlanningContext ctx(g, rq);
  GenerateTestDecomposer d(ctx);
  const ExpandResult r = expand(d, sep);
  EXPECT_EQ(calls, r.stats.nodes_expanded);
  EXPECT_EQ(r.stats.nodes_expanded, 15);  // the 6·7/2 − 6 intervals of two or more parts
  EXPECT_EQ(r.stats.candidates, 35u);  // an interval of k parts has k − 1 splits: Σ (k−1)(7−k)
  std::atomic<bool> stop{false};
  rq.interrupt.cancel = &stop;
  rq.progress = [&](const PlanProgress& p) {
    if (p.nodes_expanded == 3) stop = true;
  };
  PlanningContext stopping(g, rq);
  GenerateTestDecomposer d2(stopping);
  const ExpandResult c = expand(d2, sep);
  EXPECT_EQ(c.status, ExpandStatus::interrupted);
  EXPECT_EQ(c.stats.nodes_expanded, 3);
  const ConnectionGraph empty = graph_of(0, {});
  PlanningContext none(empty);
  GenerateTestDecomposer d3(none);
  EXPECT_THROW((void)expand(d3, sep), Error);
  // A method that cannot honour --no-connected is refused up front.
  struct ConnectedOnly final : Decomposer {
    using Decomposer::Decomposer;
    [[nodiscard]] std::string_view name() const override { return "connected-only"; }
    [[nodiscard]] DecomposerSpecs specs() const override { return {false}; }
    DecomposeOutcome decompose(const PartSet&, SeparabilityTest&, PartitionSink&) override {
      return {};
    }
  };
  PlanRequest unconnected;
  unconnected.decompose.connected = false;
  PlanningContext uc(g, unconnected);
  ConnectedOnly d4(uc);
  EXPECT_THROW((void)expand(d4, sep), Error);
}

// `--graph one` takes partitionings lazily. On the board of N chips (the mock of BoardWithChips)
// CONN-PARTITIONINGS offers {chip 1} first at the root (the lowest part, the board, stays on
// the second side; chip 1 is the first pivot), it is feasible and both children complete (a
// single chip, and the board with chips 2…N, where the same holds), so each of the N nodes with
// chips costs exactly one SEPARABLE call: N calls, where decomposing every node completely would
// cost N + (N−1) + … + 1 = N(N+1)/2. The tree removes chip 1, then chip 2, and so on.
TEST(Expand, OneTreeOnTheBoardIsLinear) {
  for (int n : {3, 10, 50, 200}) {
    int calls = 0;
    FunctionSeparability sep([&calls](const PartSet& a, const PartSet& b) {
      ++calls;
      const bool a_chip = a.size() == 1 && !a.contains(0);
      const bool b_chip = b.size() == 1 && !b.contains(0);
      if (a_chip && b.contains(0))
        return Separation::yes(Motion::translation({0, 0, 1}), MovingSide::first);
      if (b_chip && a.contains(0))
        return Separation::yes(Motion::translation({0, 0, 1}), MovingSide::second);
      return Separation::no("not a chip off the board");
    });
    const ExpandResult r = run(star(n), sep, GraphMode::one);
    EXPECT_EQ(r.status, ExpandStatus::complete);
    EXPECT_EQ(calls, n) << n;
    EXPECT_EQ(r.stats.candidates, static_cast<std::uint64_t>(n));
    EXPECT_EQ(r.graph.arc_count(), n);
    EXPECT_EQ(r.graph.node_count(), 2 * n + 1);  // the board with 0…N chips, and N chips
    for (int a = 0; a < r.graph.arc_count(); ++a) {
      const AndArc& arc = r.graph.arc(a);
      const PartSet& chip = r.graph.node(arc.moving);
      ASSERT_EQ(chip.size(), 1);
      // The arc of the node holding chips k…N removes chip k.
      EXPECT_EQ(chip.members().front(), r.graph.node(arc.parent).members()[1]);
    }
  }
}

// The crate of thesis §1.2 (fig. 1.1). Its assembly sequence: cargo into the box from the
// left, lid on from above, each screw screwed in from the left. As disassembly facts for the
// mock: a screw alone unscrews (twist along −x); the lid lifts (+z) only when no screw is left
// in the subassembly; the cargo leaves (−x) only when the lid is gone; nothing else separates.
TEST(Expand, CrateFollowsTheThesisSequence) {
  const Assembly a =
      load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/crate.grasp.json").assembly;
  const ConnectionGraph g = complete_assembly(a);
  const int box = a.find_part("box"), cargo = a.find_part("cargo"), lid = a.find_part("lid"),
            s1 = a.find_part("screw1"), s2 = a.find_part("screw2");
  ASSERT_TRUE(box >= 0 && cargo >= 0 && lid >= 0 && s1 >= 0 && s2 >= 0);
  FunctionSeparability sep([&](const PartSet& x, const PartSet& y) {
    PartSet u = x;
    u |= y;
    for (int side = 0; side < 2; ++side) {
      const PartSet& m = side == 0 ? x : y;
      const MovingSide mover = side == 0 ? MovingSide::first : MovingSide::second;
      if (m.size() == 1 && (m.contains(s1) || m.contains(s2)))
        return Separation::yes(Motion::twist({0, m.contains(s1) ? 15.0 : 45.0, 5}, {-1, 0, 0}, 0.2),
                               mover, "unscrew");
      if (m.size() == 1 && m.contains(lid) && !u.contains(s1) && !u.contains(s2))
        return Separation::yes(Motion::translation({0, 0, 1}), mover, "lift the lid");
      if (m.size() == 1 && m.contains(cargo) && !u.contains(lid))
        return Separation::yes(Motion::translation({-1, 0, 0}), mover, "slide the cargo out");
    }
    return Separation::no("blocked");
  });
  // Connected root partitionings by hand: the box touches every other part, the lid both
  // screws, the cargo only the box. A side without the box is connected: {cargo}, {lid},
  // {screw1}, {screw2}, {lid, screw1}, {lid, screw2}, {lid, screw1, screw2}; the other side
  // keeps the box and so is connected too: 7 candidates, of which the two screws separate.
  PlanningContext ctx(g);
  GenerateTestDecomposer d(ctx);
  const DecomposeResult root = d.decompose_all(PartSet::all(a.parts.size()), sep);
  EXPECT_EQ(root.stats.candidates, 7u);
  std::set<Mask> moving;
  for (const FeasiblePartition& f : root.feasible) moving.insert(mask_of(f.moving));
  EXPECT_EQ(moving, (std::set<Mask>{Mask{1} << s1, Mask{1} << s2}));
  // The whole graph: root, crate without one screw (2), box+cargo+lid, box+cargo, 5 parts.
  const ExpandResult r = run(g, sep, GraphMode::full);
  EXPECT_EQ(r.graph.node_count(), 10);
  EXPECT_EQ(r.graph.arc_count(), 6);
  EXPECT_EQ(r.graph.tree_count_string(), "2");  // the two orders of the screws
}

}  // namespace
}  // namespace grasp::plan_test
