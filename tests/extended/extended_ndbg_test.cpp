// The extended NDBG (thesis ch. 5) against expectations derived by hand from the geometry and
// against brute-force oracles that share no code with the arrangement.
#include "grasp/extended/extended_ndbg.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "support/solids.h"

namespace grasp {
namespace {

using test::make_box;

ConvexPiece box_piece(int part, const Vec3& lo, const Vec3& hi) {
  return convex_piece(part, make_box("b", lo, hi).mesh);
}

struct Weights {
  const ExtendedNdbg& ndbg;
  const std::vector<int>& w;
  int operator()(int i, int j) const {
    const int id = ndbg.arc_id(i, j);
    return id < 0 ? 0 : w[static_cast<std::size_t>(id)];
  }
};

// Fig. 5.1: four unit cubes along the x axis, one unit apart: cube k spans x in [2k, 2k + 1].
// Pair (i, j) collides along d exactly when the ray t·d meets the open box of differences
// (2(j − i) − 1, 2(j − i) + 1) × (−1, 1)²: a cone about ±x of half-width 1 / (2|j − i| − 1) in
// y/x and z/x.
std::vector<ConvexPiece> four_cubes(const std::vector<int>& part_of) {
  std::vector<ConvexPiece> pieces;
  for (int k = 0; k < 4; ++k)
    pieces.push_back(box_piece(part_of[static_cast<std::size_t>(k)], {2.0 * k, 0, 0}, {2.0 * k + 1, 1, 1}));
  return pieces;
}

TEST(ExtendedNdbg, FourCubesOfFigure51) {
  ExtendedNdbg ndbg(4, four_cubes({0, 1, 2, 3}), {});
  EXPECT_EQ(ndbg.stats().piece_pairs, 6);
  EXPECT_EQ(ndbg.stats().regions, 12);  // the thesis' "12 polygons"
  EXPECT_EQ(ndbg.stats().whole_regions, 0);
  // In R(1,4) (fig. 5.3a): every arc i → j, i < j, of weight 1, none backwards: cube 4 is free.
  // Along (1, 0.3, 0): y/x = 0.3 is inside the cones of |j − i| = 1 (1) and 2 (1/3), outside
  // that of 3 (1/5). Along +z nothing collides; along −x all arcs turn round.
  const std::vector<Vec3> dirs = {{1, 0.01, 0.02}, {1, 0.3, 0}, {0, 0, 1}, {-1, -0.02, 0.01}};
  const auto w = ndbg.weights_at(dirs);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i == j) continue;
      const std::string at = std::to_string(i) + " -> " + std::to_string(j);
      EXPECT_EQ((Weights{ndbg, w[0]}(i, j)), i < j ? 1 : 0) << at;
      EXPECT_EQ((Weights{ndbg, w[1]}(i, j)), i < j && j - i <= 2 ? 1 : 0) << at;
      EXPECT_EQ((Weights{ndbg, w[2]}(i, j)), 0) << at;
      EXPECT_EQ((Weights{ndbg, w[3]}(i, j)), i > j ? 1 : 0) << at;
    }
  }
  EXPECT_TRUE(ndbg.separates(PartSet::of(4, {3}), {1, 0.01, 0.02}));
  EXPECT_FALSE(ndbg.separates(PartSet::of(4, {2}), {1, 0.01, 0.02}));
  EXPECT_TRUE(ndbg.separates(PartSet::of(4, {2, 3}), {1, 0.01, 0.02}));
}

TEST(ExtendedNdbg, FourCubesWithTheSecondAndFourthOnePart) {
  // Fig. 5.3b: cubes 2 and 4 are one part (1 here); in R(1,4) the arcs 0 → 1 (two piece pairs),
  // 0 → 2, 1 → 2 (cube 2 into 3) and 2 → 1 (cube 3 into 4): parts 1 and 2 are one strong
  // component and leave together.
  ExtendedNdbg ndbg(3, four_cubes({0, 1, 2, 1}), {});
  const auto w = ndbg.weights_at({{1, 0.01, 0.02}});
  const Weights at{ndbg, w[0]};
  EXPECT_EQ(at(0, 1), 2);
  EXPECT_EQ(at(0, 2), 1);
  EXPECT_EQ(at(1, 2), 1);
  EXPECT_EQ(at(2, 1), 1);
  EXPECT_EQ(at(1, 0), 0);
  EXPECT_EQ(at(2, 0), 0);
  EXPECT_FALSE(ndbg.separates(PartSet::of(3, {1}), {1, 0.01, 0.02}));
  EXPECT_TRUE(ndbg.separates(PartSet::of(3, {1, 2}), {1, 0.01, 0.02}));
}

TEST(ExtendedNdbg, TraversalVisitsEveryCellOnceAndEndsAtZero) {
  ExtendedNdbg ndbg(4, four_cubes({0, 1, 2, 3}), {});
  std::int64_t v = 0, e = 0, f = 0;
  ndbg.traverse([&](const ExtendedCell& cell, const BlockingGraph&) {
    (cell.kind == NdbgCellKind::vertex ? v : cell.kind == NdbgCellKind::edge ? e : f) += 1;
    return true;
  });
  EXPECT_EQ(v, ndbg.stats().vertices);
  EXPECT_EQ(e, ndbg.stats().edges);
  EXPECT_EQ(f, ndbg.stats().faces);
  EXPECT_GE(v - e + f, 2);  // Euler on the sphere: 1 + the number of connected components
}

}  // namespace
}  // namespace grasp
