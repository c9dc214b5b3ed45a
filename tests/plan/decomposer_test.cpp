// DECOMPOSE methods: the generic conformance suite for generate-and-test and for a mock method
// injected through the public API, then what only generate-and-test (fig. 3.8) promises.
#include "grasp/plan/decomposer.h"

#include <gtest/gtest.h>

#include "grasp/plan/partitionings.h"
#include "grasp/plan/planner.h"
#include "plan/decomposer_conformance.h"

namespace grasp::plan_test {

namespace {

// A method of the tests' own: every subset of the node by a descending binary counter, kept
// when both sides are connected (a BFS on bit masks, not CONN-PARTITIONINGS), then tested —
// another order and another enumeration than generate-and-test's, for the same answers.
class SubsetsDecomposer final : public Decomposer {
 public:
  using Decomposer::Decomposer;
  [[nodiscard]] std::string_view name() const override { return "subsets"; }
  [[nodiscard]] DecomposerSpecs specs() const override { return {true}; }
  DecomposeOutcome decompose(const PartSet& node, SeparabilityTest& separability,
                             PartitionSink& sink) override {
    check_node(node);
    const PlanningContext& ctx = context();
    const std::vector<Mask> nb = neighbour_masks(ctx.graph());
    const Mask m = mask_of(node);
    const Mask lowest = m & (~m + 1);
    const int n = ctx.part_count();
    DecomposeOutcome out;
    // Subsets `first` of the node without its lowest part, from the largest mask down.
    for (Mask first = (m & ~lowest);; first = (first - 1) & (m & ~lowest)) {
      if (first != 0) {
        const Mask second = m & ~first;
        if (!ctx.request().decompose.connected || (connected(nb, first) && connected(nb, second))) {
          if (ctx.interrupt().triggered()) {
            out.interrupted = true;
            return out;
          }
          ++out.stats.candidates;
          Separation s = separability.test(set_of(first, n), set_of(second, n));
          if (s.separable) {
            const bool fm = s.moving == MovingSide::first;
            if (!sink.feasible({set_of(fm ? first : second, n), set_of(fm ? second : first, n),
                                std::move(s.motion)})) {
              out.stopped = true;
              return out;
            }
          }
        }
      }
      if (first == 0) break;
    }
    return out;
  }
};

}  // namespace

INSTANTIATE_TEST_SUITE_P(
    Methods, DecomposerConformance,
    ::testing::Values(DecomposerFactory{"generate-test",
                                        [](PlanningContext& c) {
                                          return make_decomposer("generate-test", c);
                                        }},
                      DecomposerFactory{"partition",
                                        [](PlanningContext& c) {
                                          return make_decomposer("partition", c);
                                        }},
                      DecomposerFactory{"linear",
                                        [](PlanningContext& c) {
                                          return make_decomposer("linear", c);
                                        },
                                        /*linear=*/true},
                      DecomposerFactory{"subsets",
                                        [](PlanningContext& c) -> std::unique_ptr<Decomposer> {
                                          return std::make_unique<SubsetsDecomposer>(c);
                                        }}),
    [](const ::testing::TestParamInfo<DecomposerFactory>& i) {
      if (i.param.name == "generate-test") return std::string("GenerateTest");
      if (i.param.name == "linear") return std::string("Linear");
      return i.param.name == "partition" ? std::string("Partition") : std::string("Mock");
    });

namespace {

DecomposeResult generate_test(const ConnectionGraph& g, const PartSet& node, SeparabilityTest& sep,
                              PlanRequest rq = {}) {
  PlanningContext ctx(g, std::move(rq));
  GenerateTestDecomposer d(ctx);
  return d.decompose_all(node, sep);
}

// With a test that accepts everything, generate-and-test returns exactly the connected
// partitionings (the brute-force oracle), with the lowest part on the still side as the mock
// answers.
TEST(GenerateTest, AllConnectedPartitioningsWhenEverythingSeparates) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 9;
    const ConnectionGraph g = random_graph(n, 0.4, rng);
    FunctionSeparability sep = mock([](Mask, Mask) { return true; });
    const Mask node = (Mask{1} << n) - 1;
    const DecomposeResult r = generate_test(g, set_of(node, n), sep);
    std::set<Mask> got;
    for (const FeasiblePartition& f : r.feasible) {
      EXPECT_NE(mask_of(f.still) & 1U, Mask{0}) << "the mock keeps part 0 still";
      EXPECT_EQ(f.motion.type, MotionType::translation);
      got.insert(mask_of(f.moving));
    }
    EXPECT_EQ(got, brute_conn_partitionings(g, node)) << "trial " << trial;
  }
}

TEST(GenerateTest, OnlyWhatTheSeparabilityTestAccepts) {
  // Star of 6 chips: feasible iff the single chip has an even index.
  FunctionSeparability sep = mock([](Mask a, Mask b) {
    const Mask chip = (a & 1U) ? b : a;
    return (chip & 0b1010100) != 0;  // chips 2, 4, 6
  });
  const DecomposeResult r = generate_test(star(6), PartSet::all(7), sep);
  std::set<Mask> got;
  for (const FeasiblePartition& f : r.feasible) got.insert(mask_of(f.moving));
  EXPECT_EQ(got, (std::set<Mask>{0b100, 0b10000, 0b1000000}));
}

TEST(GenerateTest, UnconnectedModeGivesEverySplit) {
  FunctionSeparability sep = mock([](Mask, Mask) { return true; });
  PlanRequest rq;
  rq.decompose.connected = false;
  const DecomposeResult r = generate_test(chain(6), PartSet::all(6), sep, rq);
  std::set<Mask> got;
  for (const FeasiblePartition& f : r.feasible) got.insert(mask_of(f.moving));
  EXPECT_EQ(got.size(), 31u);  // 2^5 − 1 unordered splits of 6 parts
  EXPECT_TRUE(r.warnings.empty());
}

// Its order is CONN-PARTITIONINGS' order: the lazy `--graph one` takes them in this order.
TEST(GenerateTest, StreamsInConnPartitioningsOrder) {
  std::mt19937 rng(21);
  const ConnectionGraph g = random_graph(8, 0.5, rng);
  FunctionSeparability sep = mock([](Mask, Mask) { return true; });
  std::vector<Mask> got, want;
  for (const FeasiblePartition& f : generate_test(g, PartSet::all(8), sep).feasible)
    got.push_back(mask_of(f.moving));
  for (const Partitioning& p : conn_partitionings(g, PartSet::all(8)))
    want.push_back(mask_of(p.second.contains(0) ? p.first : p.second));
  EXPECT_EQ(got, want);
}

TEST(GenerateTest, ExaminesEachCandidateOnce) {
  // A 4-cycle: C(4,2) = 6 connected partitionings, all 2^3 − 1 = 7 when unconnected allowed.
  const ConnectionGraph g = graph_of(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  int calls = 0;
  FunctionSeparability sep = mock([](Mask, Mask) { return false; }, &calls);
  EXPECT_EQ(generate_test(g, PartSet::all(4), sep).stats.candidates, 6u);
  EXPECT_EQ(calls, 6);
  PlanRequest rq;
  rq.decompose.connected = false;
  EXPECT_EQ(generate_test(g, PartSet::all(4), sep, rq).stats.candidates, 7u);
  EXPECT_EQ(calls, 13);
}

// Progress within one node: every `progress_every` candidates, with the count so far.
TEST(GenerateTest, ReportsProgressWithinANode) {
  // A 100-cycle: 4950 connected partitionings.
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < 100; ++i) e.emplace_back(i, (i + 1) % 100);
  const ConnectionGraph g = graph_of(100, e);
  FunctionSeparability sep(
      [](const PartSet&, const PartSet&) { return Separation::no("blocked"); });
  PlanRequest rq;
  rq.decompose.progress_every = 1000;
  PlanningContext ctx(g, rq);
  GenerateTestDecomposer d(ctx);
  struct Sink final : PartitionSink {
    bool feasible(FeasiblePartition&&) override { return true; }
    void progress(std::uint64_t n) override { reports.push_back(n); }
    std::vector<std::uint64_t> reports;
  } sink;
  EXPECT_EQ(d.decompose(PartSet::all(100), sep, sink).stats.candidates, 4950u);
  EXPECT_EQ(sink.reports, (std::vector<std::uint64_t>{1000, 2000, 3000, 4000}));
}

TEST(GenerateTest, WarnsAboveTwoToTheTwentyCandidates) {
  // 22 parts: 2^21 − 1 candidates. Stop after the first via the cancel token so the test is fast.
  std::atomic<bool> stop{false};
  FunctionSeparability sep([&](const PartSet&, const PartSet&) {
    stop = true;
    return Separation::no("stop");
  });
  PlanRequest rq;
  rq.decompose.connected = false;
  rq.interrupt.cancel = &stop;
  const DecomposeResult r = generate_test(chain(22), PartSet::all(22), sep, rq);
  EXPECT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.stats.candidates, 1u);
  // 21 parts: 2^20 − 1 candidates, no warning.
  stop = true;
  EXPECT_TRUE(generate_test(chain(21), PartSet::all(21), sep, rq).warnings.empty());
}

TEST(GenerateTest, ByName) {
  const ConnectionGraph g = chain(2);
  PlanningContext ctx(g);
  EXPECT_EQ(make_decomposer("generate-test", ctx)->name(), "generate-test");
  EXPECT_EQ(make_decomposer(Method::generate_test, ctx)->name(), "generate-test");
  EXPECT_THROW((void)make_decomposer("partition-ish", ctx), Error);
  EXPECT_EQ(decomposer_names(),
            (std::vector<std::string>{"generate-test", "partition", "linear"}));
  EXPECT_EQ(make_decomposer("partition", ctx)->name(), "partition");
  EXPECT_EQ(make_decomposer("linear", ctx)->name(), "linear");
  EXPECT_EQ(parse_method("linear"), Method::linear);
  EXPECT_EQ(parse_method("partition"), Method::partition);
  EXPECT_EQ(parse_method("generate-test"), Method::generate_test);
  EXPECT_EQ(to_string(Method::generate_test), "generate-test");
}

// A mock method and a mock SEPARABLE, injected through plan(): the board of N chips (a chip
// comes off iff it is alone against the board's side) gives 2^N + N nodes, N·2^(N−1) arcs and
// N! trees whatever the method (see expand_test.cpp for the derivation); the statistics are the
// mock's.
TEST(PlanInjection, MockMethodAndMockSeparability) {
  for (int n = 3; n <= 7; ++n) {
    const ConnectionGraph g = star(n);
    PlanningContext ctx(g);
    SubsetsDecomposer method(ctx);
    int calls = 0;
    FunctionSeparability sep = mock(
        [](Mask a, Mask b) {
          const Mask chip = (a & 1U) ? b : a;
          return __builtin_popcountll(chip) == 1;
        },
        &calls);
    const PlanResult r = plan(ctx, method, sep);
    EXPECT_EQ(r.graph.node_count(), (1 << n) + n);
    EXPECT_EQ(r.graph.arc_count(), n << (n - 1));
    long factorial = 1;
    for (int k = 2; k <= n; ++k) factorial *= k;
    EXPECT_EQ(r.graph.tree_count_string(), std::to_string(factorial));
    EXPECT_EQ(r.stats.separable.calls, calls);
    EXPECT_EQ(r.stats.geometric_calls(), calls);
    EXPECT_EQ(r.sequence.size(), static_cast<std::size_t>(n));
    // A decomposer of another context is refused.
    PlanningContext other(g);
    EXPECT_THROW((void)plan(other, method, sep), Error);
  }
}

}  // namespace
}  // namespace grasp::plan_test
