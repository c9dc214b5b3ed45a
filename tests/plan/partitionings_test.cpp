// CONN-PARTITIONINGS (fig. 3.9) against hand counts and a brute-force oracle.
#include "grasp/plan/partitionings.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "grasp/model/error.h"
#include "plan/plan_test_util.h"

namespace grasp {
namespace {

using plan_test::Mask;

std::set<Mask> firsts(const std::vector<Partitioning>& ps, bool* duplicate) {
  std::set<Mask> out;
  *duplicate = false;
  for (const Partitioning& p : ps)
    if (!out.insert(plan_test::mask_of(p.first)).second) *duplicate = true;
  return out;
}

TEST(ConnPartitionings, PathOfThree) {
  // a-b-c: {a}|{b,c} and {c}|{a,b}; {b}|{a,c} is not connected on the right.
  const ConnectionGraph g = plan_test::chain(3);
  const auto ps = conn_partitionings(g, PartSet::all(3));
  bool dup = false;
  EXPECT_EQ(firsts(ps, &dup), (std::set<Mask>{0b110, 0b100}));
  EXPECT_FALSE(dup);
  for (const Partitioning& p : ps) EXPECT_TRUE(p.second.contains(0));  // P0 in the second set
}

TEST(ConnPartitionings, StarGivesOneChipAgainstTheRest) {
  // Board 0 and N chips: a connected side without the board is a single chip.
  for (int n = 1; n <= 8; ++n) {
    const auto ps = conn_partitionings(plan_test::star(n), PartSet::all(n + 1));
    ASSERT_EQ(ps.size(), static_cast<std::size_t>(n));
    for (const Partitioning& p : ps) EXPECT_EQ(p.first.size(), 1);
  }
}

TEST(ConnPartitionings, DisconnectedNodes) {
  // Two components: the only split is between them; three: none.
  const ConnectionGraph g = plan_test::graph_of(5, {{0, 1}, {2, 3}});
  PartSet two(5);
  for (int i : {0, 1, 2, 3}) two.insert(i);
  const auto ps = conn_partitionings(g, two);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(plan_test::mask_of(ps[0].first), Mask{0b1100});
  EXPECT_TRUE(conn_partitionings(g, PartSet::all(5)).empty());
  PartSet one(5);
  one.insert(4);
  EXPECT_TRUE(conn_partitionings(g, one).empty());
  EXPECT_THROW((void)conn_partitionings(g, PartSet(5)), Error);
  EXPECT_THROW((void)conn_partitionings(g, PartSet::all(4)), Error);
}

TEST(ConnPartitionings, MatchesBruteForceOnRandomGraphs) {
  std::mt19937 rng(20261214);
  int checked = 0;
  for (int trial = 0; trial < 130; ++trial) {  // each n = 2..14 ten times
    const int n = 2 + trial % 13;  // 2..14
    const double p = std::uniform_real_distribution<double>(0.1, 0.7)(rng);
    const ConnectionGraph g = plan_test::random_graph(n, p, rng);
    // The whole assembly and a random sub-node (the graph restricted to it).
    Mask node = (Mask{1} << n) - 1;
    for (int round = 0; round < 2; ++round) {
      if (round == 1) node = std::uniform_int_distribution<Mask>(1, node)(rng);
      const auto ps = conn_partitionings(g, plan_test::set_of(node, n));
      bool dup = false;
      const std::set<Mask> got = firsts(ps, &dup);
      EXPECT_FALSE(dup) << "trial " << trial;
      EXPECT_EQ(got, plan_test::brute_conn_partitionings(g, node)) << "trial " << trial;
      for (const Partitioning& q : ps) {
        EXPECT_EQ(plan_test::mask_of(q.first) | plan_test::mask_of(q.second), node);
        EXPECT_EQ(plan_test::mask_of(q.first) & plan_test::mask_of(q.second), Mask{0});
      }
      checked += static_cast<int>(got.size());
    }
  }
  EXPECT_GT(checked, 500);  // the random graphs are not all trivial
}

TEST(ConnPartitionings, OutputPolynomialOnALongCycle) {
  // A cycle of 100 parts has C(100, 2) = 4950 connected partitionings (cut two links) among
  // 2^99 − 1 partitionings: only an output-polynomial method finishes.
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < 100; ++i) e.emplace_back(i, (i + 1) % 100);
  const auto ps = conn_partitionings(plan_test::graph_of(100, e), PartSet::all(100));
  EXPECT_EQ(ps.size(), 4950u);
  std::set<std::vector<int>> distinct;
  for (const Partitioning& p : ps) {
    const std::vector<int> m = p.first.members();
    // An arc of the cycle not containing part 0: consecutive indices.
    EXPECT_EQ(m.back() - m.front() + 1, static_cast<int>(m.size()));
    distinct.insert(m);
  }
  EXPECT_EQ(distinct.size(), 4950u);
}

// The streaming form gives the same partitionings in the same order, and stops when asked.
TEST(ConnPartitionings, StreamingMatchesAndStops) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const ConnectionGraph g = plan_test::random_graph(9, 0.4, rng);
    const auto stored = conn_partitionings(g, PartSet::all(9));
    std::vector<Partitioning> streamed;
    for_each_conn_partitioning(g, PartSet::all(9), [&](const Partitioning& p) {
      streamed.push_back(p);
      return true;
    });
    ASSERT_EQ(streamed.size(), stored.size()) << trial;
    for (std::size_t i = 0; i < stored.size(); ++i) {
      EXPECT_EQ(streamed[i].first, stored[i].first);
      EXPECT_EQ(streamed[i].second, stored[i].second);
    }
    if (stored.size() < 3) continue;
    std::size_t seen = 0;
    for_each_conn_partitioning(g, PartSet::all(9), [&](const Partitioning&) { return ++seen < 3; });
    EXPECT_EQ(seen, 3u) << trial;
  }
}

TEST(AllPartitionings, CountsAndCoversEverySplit) {
  EXPECT_EQ(partitioning_count(1), 0u);
  EXPECT_EQ(partitioning_count(2), 1u);
  EXPECT_EQ(partitioning_count(10), 511u);
  EXPECT_EQ(partitioning_count(200), UINT64_MAX);
  PartSet node(12);
  for (int i : {1, 3, 4, 7, 8, 11}) node.insert(i);
  std::set<Mask> seen;
  for_each_partitioning(node, [&](const Partitioning& p) {
    EXPECT_TRUE(p.second.contains(1));
    EXPECT_FALSE(p.first.empty());
    EXPECT_EQ(plan_test::mask_of(p.first) | plan_test::mask_of(p.second), plan_test::mask_of(node));
    EXPECT_EQ(plan_test::mask_of(p.first) & plan_test::mask_of(p.second), Mask{0});
    seen.insert(plan_test::mask_of(p.first));
    return true;
  });
  EXPECT_EQ(seen.size(), 31u);  // 2^5 − 1
  int calls = 0;
  for_each_partitioning(node, [&](const Partitioning&) { return ++calls < 4; });
  EXPECT_EQ(calls, 4);  // stops when asked
  EXPECT_THROW(for_each_partitioning(PartSet::all(70), [](const Partitioning&) { return false; }),
               Error);
}

}  // namespace
}  // namespace grasp
