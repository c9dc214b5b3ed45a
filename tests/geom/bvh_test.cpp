#include "grasp/geom/bvh.h"

#include <gtest/gtest.h>

#include <limits>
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

// The nearest query against a brute-force minimum over every box: the distance to a box's
// centre point is a function that is never below the box's own distance, as nearest() requires.
TEST(Bvh, NearestMatchesBruteForce) {
  const auto boxes = random_boxes(5, 400);
  const Bvh tree(boxes);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-5.0, 15.0);
  for (int k = 0; k < 100; ++k) {
    const Vec3 p(u(rng), u(rng), u(rng));
    auto dist = [&](int i) { return (boxes[i].center() - p).norm(); };
    double want = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 400; ++i) want = std::min(want, dist(i));
    int calls = 0;
    const double got = tree.nearest(p, [&](int i) {
      ++calls;
      return dist(i);
    });
    EXPECT_EQ(got, want);
    EXPECT_LT(calls, 400);  // it prunes
    // An upper bound below the answer: nothing closer exists, so the bound comes back.
    EXPECT_EQ(tree.nearest(p, dist, 0.5 * want), 0.5 * want);
  }
  EXPECT_EQ(Bvh().nearest(Vec3::Zero(), [](int) { return 0.0; }),
            std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace grasp
