// The conformance suite every Decomposer passes (STYLE.md §5, like OMPL's PlannerTest):
// instantiate with INSTANTIATE_TEST_SUITE_P(Name, DecomposerConformance, Values(factory...)).
// Expectations come from the brute-force oracle of plan_test_util.h and from mocks whose
// answers are known by construction.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "grasp/model/error.h"
#include "grasp/plan/decomposer.h"
#include "plan/plan_test_util.h"

namespace grasp::plan_test {

struct DecomposerFactory {
  std::string name;
  std::function<std::unique_ptr<Decomposer>()> make;
};
inline std::ostream& operator<<(std::ostream& os, const DecomposerFactory& f) { return os << f.name; }

class DecomposerConformance : public ::testing::TestWithParam<DecomposerFactory> {
 protected:
  std::unique_ptr<Decomposer> d_ = GetParam().make();
};

TEST_P(DecomposerConformance, HasItsName) { EXPECT_EQ(d_->name(), GetParam().name); }

TEST_P(DecomposerConformance, AllConnectedPartitioningsWhenEverythingSeparates) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 9;
    const ConnectionGraph g = random_graph(n, 0.4, rng);
    FunctionSeparability sep = mock([](Mask, Mask) { return true; });
    DecomposeRequest rq;
    rq.separability = &sep;
    const Mask node = (Mask{1} << n) - 1;
    const DecomposeResult r = d_->decompose(g, set_of(node, n), rq);
    EXPECT_FALSE(r.interrupted);
    std::set<Mask> got;
    for (const FeasiblePartition& f : r.feasible) {
      const Mask m = mask_of(f.moving), s = mask_of(f.still);
      EXPECT_EQ(m | s, node);
      EXPECT_EQ(m & s, Mask{0});
      EXPECT_NE(s & 1U, Mask{0}) << "the mock keeps part 0 still";
      EXPECT_TRUE(got.insert(m).second) << "a partitioning appears twice";
      EXPECT_EQ(f.motion.type, MotionType::translation);
    }
    EXPECT_EQ(got, brute_conn_partitionings(g, node)) << "trial " << trial;
  }
}

TEST_P(DecomposerConformance, OnlyWhatTheSeparabilityTestAccepts) {
  // Star of 6 chips: feasible iff the single chip has an even index.
  const ConnectionGraph g = star(6);
  FunctionSeparability sep = mock([](Mask a, Mask b) {
    const Mask chip = (a & 1U) ? b : a;
    return (chip & 0b1010100) != 0;  // chips 2, 4, 6
  });
  DecomposeRequest rq;
  rq.separability = &sep;
  const DecomposeResult r = d_->decompose(g, PartSet::all(7), rq);
  std::set<Mask> got;
  for (const FeasiblePartition& f : r.feasible) got.insert(mask_of(f.moving));
  EXPECT_EQ(got, (std::set<Mask>{0b100, 0b10000, 0b1000000}));
}

TEST_P(DecomposerConformance, MovingSideFollowsTheAnswer) {
  const ConnectionGraph g = chain(2);
  FunctionSeparability first_moves([](const PartSet&, const PartSet&) {
    return Separation::yes(Motion::unspecified(), MovingSide::first);
  });
  FunctionSeparability second_moves([](const PartSet&, const PartSet&) {
    return Separation::yes(Motion::unspecified(), MovingSide::second);
  });
  DecomposeRequest rq;
  rq.separability = &first_moves;
  const DecomposeResult a = d_->decompose(g, PartSet::all(2), rq);
  rq.separability = &second_moves;
  const DecomposeResult b = d_->decompose(g, PartSet::all(2), rq);
  ASSERT_EQ(a.feasible.size(), 1u);
  ASSERT_EQ(b.feasible.size(), 1u);
  EXPECT_EQ(a.feasible[0].moving, b.feasible[0].still);
  EXPECT_EQ(a.feasible[0].still, b.feasible[0].moving);
}

TEST_P(DecomposerConformance, NothingWhenNothingSeparatesOrOnePart) {
  const ConnectionGraph g = chain(5);
  FunctionSeparability sep = mock([](Mask, Mask) { return false; });
  DecomposeRequest rq;
  rq.separability = &sep;
  EXPECT_TRUE(d_->decompose(g, PartSet::all(5), rq).feasible.empty());
  PartSet one(5);
  one.insert(3);
  EXPECT_TRUE(d_->decompose(g, one, rq).feasible.empty());
}

TEST_P(DecomposerConformance, UnconnectedModeWhenSupported) {
  if (!d_->specs().supports_unconnected) GTEST_SKIP() << "connected partitionings only";
  const ConnectionGraph g = chain(6);
  FunctionSeparability sep = mock([](Mask, Mask) { return true; });
  DecomposeRequest rq;
  rq.separability = &sep;
  rq.connected = false;
  const DecomposeResult r = d_->decompose(g, PartSet::all(6), rq);
  std::set<Mask> got;
  for (const FeasiblePartition& f : r.feasible) got.insert(mask_of(f.moving));
  EXPECT_EQ(got.size(), 31u);  // 2^5 − 1 unordered splits of 6 parts
  EXPECT_TRUE(r.warnings.empty());
}

TEST_P(DecomposerConformance, InterruptAndMisuse) {
  const ConnectionGraph g = chain(4);
  FunctionSeparability sep = mock([](Mask, Mask) { return true; });
  DecomposeRequest rq;
  rq.separability = &sep;
  std::atomic<bool> stop{true};
  rq.interrupt.cancel = &stop;
  const DecomposeResult r = d_->decompose(g, PartSet::all(4), rq);
  EXPECT_TRUE(r.interrupted);
  EXPECT_TRUE(r.feasible.empty());
  rq.interrupt = {};
  EXPECT_THROW((void)d_->decompose(g, PartSet::all(5), rq), Error);
  EXPECT_THROW((void)d_->decompose(g, PartSet(4), rq), Error);
  rq.separability = nullptr;
  EXPECT_THROW((void)d_->decompose(g, PartSet::all(4), rq), Error);
}

}  // namespace grasp::plan_test
