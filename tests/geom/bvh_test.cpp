#include "grasp/geom/bvh.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace grasp {
namespace {

std::vector<Box3> random_boxes(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 10.0), s(0.0, 1.0);
  std::vector<Box3> boxes(n);
  for (Box3& b : boxes) {
    const Vec3 lo(u(rng), u(rng), u(rng));
    b = {lo, lo + Vec3(s(rng), s(rng), s(rng))};
  }
  return boxes;
}

TEST(Bvh, QueryMatchesBruteForce) {
  const auto boxes = random_boxes(1, 500);
  const Bvh tree(boxes);
  for (const Box3& q : random_boxes(2, 50)) {
    std::set<int> got, want;
    tree.query(q, [&](int i) { got.insert(i); });
    for (int i = 0; i < 500; ++i) {
      if (boxes[i].overlaps(q)) want.insert(i);
    }
    EXPECT_EQ(got, want);
  }
}

TEST(Bvh, PairsMatchBruteForce) {
  const auto a = random_boxes(3, 300), b = random_boxes(4, 200);
  std::set<std::pair<int, int>> got, want;
  for_each_overlapping_pair(Bvh(a), Bvh(b), 0.1, [&](int i, int j) {
    EXPECT_TRUE(got.emplace(i, j).second) << "pair reported twice";
  });
  for (int i = 0; i < 300; ++i) {
    for (int j = 0; j < 200; ++j) {
      if (a[i].inflated(0.1).overlaps(b[j])) want.emplace(i, j);
    }
  }
  EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace grasp
