// PREVIOUS-SWEEPS (thesis §3.4.2): part-pair results are computed once per motion and reused.
#include <gtest/gtest.h>

#include "grasp/sweep/valid_motion.h"
#include "support/solids.h"

namespace grasp {
namespace {

TEST(SweepCache, CountsHitsAndMissesExactly) {
  // A slab, a cube on it, a wall beside the cube.
  const Assembly a = test::make_assembly({test::make_box("slab", {-5, -5, -1}, {5, 5, 0}),
                                          test::make_box("cube", {0, 0, 0}, {1, 1, 1}),
                                          test::make_box("wall", {1, -5, 0}, {2, 5, 3})});
  Sweeper s(a);
  const Motion up = Motion::translation({0, 0, 1});
  const Motion right = Motion::translation({1, 0, 0});
  const auto expect_stats = [&](std::int64_t hits, std::int64_t misses) {
    EXPECT_EQ(s.stats().hits, hits);
    EXPECT_EQ(s.stats().misses, misses);
  };
  expect_stats(0, 0);
  EXPECT_TRUE(s.valid_motion(PartSet::of(3, {1}), PartSet::of(3, {0, 2}), up).free());  // (1,0) (1,2)
  expect_stats(0, 2);
  EXPECT_TRUE(s.valid_motion(PartSet::of(3, {1}), PartSet::of(3, {0, 2}), up).free());
  expect_stats(2, 2);
  EXPECT_TRUE(s.valid_motion(PartSet::of(3, {1}), PartSet::of(3, {2}), up).free());  // (1,2) again
  expect_stats(3, 2);
  // {cube, wall} against the slab: (1,0) known, (2,0) new.
  EXPECT_TRUE(s.valid_motion(PartSet::of(3, {1, 2}), PartSet::of(3, {0}), up).free());
  expect_stats(4, 3);
  // Another motion is another key; the pair order matters (moving, still).
  const SweepResult r = s.valid_motion(PartSet::of(3, {1}), PartSet::of(3, {0, 2}), right);
  ASSERT_EQ(r.blocking.size(), 1U);
  EXPECT_EQ(r.blocking[0], (BlockingPair{1, 2}));
  expect_stats(4, 5);
  EXPECT_FALSE(s.blocks(2, 1, right));  // the wall moving right leaves the cube
  expect_stats(4, 6);
  EXPECT_TRUE(s.blocks(1, 2, right));  // cached, and still the same answer
  expect_stats(5, 6);
  // A motion equal in value hits, even when built anew.
  EXPECT_TRUE(s.blocks(1, 2, Motion::translation({2, 0, 0})));
  expect_stats(6, 6);
  s.clear_cache();
  expect_stats(0, 0);
  EXPECT_TRUE(s.blocks(1, 2, right));
  expect_stats(0, 1);
}

TEST(SweepCache, SetAnswerIsUnionOfFreshPairAnswers) {
  // S vs T is blocked iff some (i ∈ S, j ∈ T) is: compare against a fresh sweeper per pair.
  const Assembly a = test::make_assembly(
      {test::make_box("a", {0, 0, 0}, {2, 2, 1}), test::make_box("b", {0, 0, 1}, {1, 1, 2}),
       test::make_box("c", {1, 0, 1}, {2, 1, 3}), test::make_box("d", {0, 1, 1}, {2, 2, 2})});
  Sweeper cached(a);
  for (const Vec3& d : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 1, 1)}) {
    const Motion m = Motion::translation(d);
    for (int mask = 1; mask < 15; ++mask) {
      PartSet moving(4);
      for (int i = 0; i < 4; ++i)
        if ((mask >> i) & 1) moving.insert(i);
      const SweepResult r = cached.valid_motion(moving, moving.complement(), m);
      std::vector<BlockingPair> expected;
      for (int i : moving.members())
        for (int j : moving.complement().members()) {
          Sweeper fresh(a);
          if (fresh.blocks(i, j, m)) expected.push_back({i, j});
        }
      EXPECT_EQ(r.blocking, expected) << mask << ' ' << d.transpose();
    }
  }
  // 12 ordered pairs × 4 motions were computed once each.
  EXPECT_EQ(cached.stats().misses, 48);
}

}  // namespace
}  // namespace grasp
