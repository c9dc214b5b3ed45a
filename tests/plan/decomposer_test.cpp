// DECOMPOSE generate-and-test (fig. 3.8): the conformance suite plus what is specific to it.
#include <gtest/gtest.h>

#include "grasp/plan/decomposer.h"
#include "grasp/plan/partitionings.h"
#include "plan/decomposer_conformance.h"

namespace grasp::plan_test {

INSTANTIATE_TEST_SUITE_P(GenerateTest, DecomposerConformance,
                         ::testing::Values(DecomposerFactory{
                             "generate-test", [] { return make_decomposer("generate-test"); }}));

namespace {

TEST(GenerateTest, ExaminesEachCandidateOnce) {
  // A 4-cycle: C(4,2) = 6 connected partitionings, all 2^3 − 1 = 7 when unconnected allowed.
  const ConnectionGraph g = graph_of(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  int calls = 0;
  FunctionSeparability sep = mock([](Mask, Mask) { return false; }, &calls);
  GenerateTestDecomposer d;
  DecomposeRequest rq;
  rq.separability = &sep;
  EXPECT_EQ(d.decompose(g, PartSet::all(4), rq).stats.candidates, 6u);
  EXPECT_EQ(calls, 6);
  rq.connected = false;
  EXPECT_EQ(d.decompose(g, PartSet::all(4), rq).stats.candidates, 7u);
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
  GenerateTestDecomposer d;
  DecomposeRequest rq;
  rq.separability = &sep;
  rq.progress_every = 1000;
  std::vector<std::uint64_t> reports;
  rq.progress = [&](std::uint64_t n) { reports.push_back(n); };
  EXPECT_EQ(d.decompose(g, PartSet::all(100), rq).stats.candidates, 4950u);
  EXPECT_EQ(reports, (std::vector<std::uint64_t>{1000, 2000, 3000, 4000}));
}

TEST(GenerateTest, WarnsAboveTwoToTheTwentyCandidates) {
  // 22 parts: 2^21 − 1 candidates. Stop after the first via the cancel token so the test is fast.
  const ConnectionGraph g = chain(22);
  std::atomic<bool> stop{false};
  FunctionSeparability sep([&](const PartSet&, const PartSet&) {
    stop = true;
    return Separation::no("stop");
  });
  GenerateTestDecomposer d;
  DecomposeRequest rq;
  rq.separability = &sep;
  rq.connected = false;
  rq.interrupt.cancel = &stop;
  const DecomposeResult r = d.decompose(g, PartSet::all(22), rq);
  EXPECT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.stats.candidates, 1u);
  // 21 parts: 2^20 − 1 candidates, no warning.
  stop = true;
  EXPECT_TRUE(d.decompose(chain(21), PartSet::all(21), rq).warnings.empty());
}

TEST(GenerateTest, ByName) {
  EXPECT_EQ(make_decomposer("generate-test")->name(), "generate-test");
  EXPECT_THROW((void)make_decomposer("partition-ish"), Error);
  EXPECT_EQ(decomposer_names(), std::vector<std::string>{"generate-test"});
}

}  // namespace
}  // namespace grasp::plan_test
