// Mesh repair on load (io/detail/mesh_repair.h) on small meshes made by hand: what is dropped,
// welded and flipped, and what is left alone.
#include "io/detail/mesh_repair.h"

#include <gtest/gtest.h>

#include <vector>

#include "support/solids.h"

namespace grasp::detail {
namespace {

using Tris = std::vector<std::array<int, 3>>;

TEST(MeshRepair, BackToBackPairKeepsTheFirstTriangle) {
  // A sheet written front and back: one side stays (dropping both would erase every face of a
  // double-sided export); a sheet has no volume, so it keeps the side it came with first.
  TriangleMesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}};
  const MeshRepairs r = repair_mesh(m, 1e-3);
  EXPECT_EQ(r.back_to_back, 1);
  EXPECT_EQ(r.exact_duplicates, 0);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(m.triangles, (Tris{{0, 1, 2}}));
  EXPECT_EQ(describe(r), "1 back-to-back duplicate face dropped");
}

TEST(MeshRepair, ExactDuplicateIsDroppedWhateverItsFirstCorner) {
  TriangleMesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}}};
  const MeshRepairs r = repair_mesh(m, 1e-3);
  EXPECT_EQ(r.exact_duplicates, 2);
  EXPECT_EQ(r.back_to_back, 0);
  EXPECT_EQ(m.triangles, (Tris{{0, 1, 2}}));
}

// The unit square as two triangles whose common diagonal (0,0)-(1,1) is written twice, the
// second triangle's copies moved by `gap` in z.
TriangleMesh cracked_square(double gap) {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, gap}, {1, 1, gap}, {0, 1, 0}},
          {{0, 1, 2}, {3, 4, 5}}};
}

TEST(MeshRepair, CrackOfATenthOfTheDistanceIsWelded) {
  const double L = 0.01;
  TriangleMesh m = cracked_square(0.1 * L);
  const MeshRepairs r = repair_mesh(m, L);
  EXPECT_EQ(r.cracks_welded, 2);  // both ends of the diagonal
  ASSERT_EQ(m.vertices.size(), 4u);
  const MeshTopology topology(m);
  EXPECT_EQ(topology.edges().size(), 5u);  // the diagonal is shared now
  EXPECT_EQ(topology.border_edges(), 4);
  EXPECT_EQ(describe(r), "2 crack vertices welded");
}

TEST(MeshRepair, GapOfTenDistancesIsNotACrack) {
  const double L = 0.01;
  TriangleMesh m = cracked_square(10 * L);
  const MeshRepairs r = repair_mesh(m, L);
  EXPECT_FALSE(r.any());
  EXPECT_EQ(m.vertices.size(), 6u);
  EXPECT_EQ(MeshTopology(m).border_edges(), 6);
}

TEST(MeshRepair, VertexOnAnEdgeOfAnotherTriangleSplitsIt) {
  // Below the x axis one triangle with the edge (2,0)-(0,0); above it two triangles meeting at
  // m = (1, 0.1 L), a T-junction on that edge, 1 from either end.
  const double L = 0.01;
  TriangleMesh m{{{0, 0, 0}, {1, -1, 0}, {2, 0, 0}, {1, 0.1 * L, 0}, {1, 1, 0}},
                 {{0, 1, 2}, {0, 3, 4}, {3, 2, 4}}};
  const MeshRepairs r = repair_mesh(m, L);
  EXPECT_EQ(r.cracks_welded, 1);
  EXPECT_EQ(r.flipped, 0);
  // The lower triangle is now (2, m, 1) and (m, 0, 1)... in the fan from its corner (1, -1).
  EXPECT_EQ(m.triangles.size(), 4u);
  const MeshTopology topology(m);
  EXPECT_EQ(topology.border_edges(), 4);  // the outline (0,0) (1,-1) (2,0) (1,1)
  EXPECT_EQ(topology.nonmanifold_edges(), 0);
  double area = 0.0;
  for (int t = 0; t < 4; ++t) area += m.area(t);
  EXPECT_NEAR(area, 2.0, 1e-12);  // the square of diagonal 2
}

TEST(MeshRepair, NeighbourAgainstTheFirstTriangleIsFlipped) {
  // The unit square, its second triangle written clockwise.
  TriangleMesh m{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 3, 2}}};
  const MeshRepairs r = repair_mesh(m, 1e-3);
  EXPECT_EQ(r.flipped, 1);
  EXPECT_EQ(m.triangles, (Tris{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(describe(r), "1 face flipped");
}

TEST(MeshRepair, InsideOutBoxIsTurnedOutward) {
  TriangleMesh m = test::make_box("b", {0, 0, 0}, {2, 3, 4}, false).mesh;
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  ASSERT_NEAR(m.volume(), -24.0, 1e-12);
  const MeshRepairs r = repair_mesh(m, 1e-3);
  EXPECT_EQ(r.flipped, 12);
  EXPECT_NEAR(m.volume(), 24.0, 1e-12);
}

TEST(MeshRepair, CavityFacesInward) {
  // A hollow cube: the inner skin written outward like the outer one. Only the inner skin,
  // which lies inside the outer, is turned: the solid is the 27 − 1 between them.
  TriangleMesh m = test::make_box("outer", {0, 0, 0}, {3, 3, 3}, false).mesh;
  m.append(test::make_box("inner", {1, 1, 1}, {2, 2, 2}, false).mesh);
  ASSERT_NEAR(m.volume(), 28.0, 1e-12);
  const MeshRepairs r = repair_mesh(m, 1e-3);
  EXPECT_EQ(r.flipped, 12);
  EXPECT_NEAR(m.volume(), 26.0, 1e-12);
}

TEST(MeshRepair, FaceBetweenStackedCubesIsDroppedBothSides) {
  // Two unit cubes stacked in one part: the lower's top and the upper's bottom are the same
  // square reversed. One side is a duplicate; the other would be a wall on the square's four
  // edges (three triangles each), so it goes too: the union, 2 × 1 × 1, is closed.
  TriangleMesh m = test::make_box("lower", {0, 0, 0}, {1, 1, 1}, false).mesh;
  m.append(test::make_box("upper", {0, 0, 1}, {1, 1, 2}, false).mesh);
  m = weld(m, 1e-9);
  ASSERT_EQ(m.triangles.size(), 24u);
  const MeshRepairs r = repair_mesh(m, 1e-3);
  EXPECT_EQ(r.back_to_back, 2);
  EXPECT_EQ(r.walls, 2);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(m.triangles.size(), 20u);
  EXPECT_TRUE(MeshTopology(m).closed());
  EXPECT_NEAR(m.volume(), 2.0, 1e-12);
  EXPECT_EQ(describe(r),
            "2 back-to-back duplicate faces dropped, 2 faces between touching shells dropped");
}

TEST(MeshRepair, DoubleSidedBoxKeepsOneSide) {
  // Every triangle of a box also written reversed: the kept sides close the box, so none is a
  // wall; 12 duplicates dropped, the box back as it was.
  TriangleMesh m = test::make_box("b", {0, 0, 0}, {2, 3, 4}, false).mesh;
  const std::size_t n = m.triangles.size();
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = m.triangles[t];
    m.triangles.push_back({tri[0], tri[2], tri[1]});
  }
  const MeshRepairs r = repair_mesh(m, 1e-3);
  EXPECT_EQ(r.back_to_back, 12);
  EXPECT_EQ(r.walls, 0);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_TRUE(MeshTopology(m).closed());
  EXPECT_NEAR(m.volume(), 24.0, 1e-12);
}

TEST(MeshRepair, CubesTouchingAlongAnEdgeAreLeftAlone) {
  // One part of two unit cubes sharing the vertical edge x = y = 1 (four triangles on it, a
  // non-manifold edge, as voxel parts have): both outward already, nothing to repair.
  TriangleMesh m = test::make_box("a", {0, 0, 0}, {1, 1, 1}, false).mesh;
  m.append(test::make_box("b", {1, 1, 0}, {2, 2, 1}, false).mesh);
  m = weld(m, 1e-9);
  ASSERT_EQ(MeshTopology(m).nonmanifold_edges(), 1);
  const TriangleMesh before = m;
  EXPECT_FALSE(repair_mesh(m, 1e-3).any());
  EXPECT_EQ(m.triangles, before.triangles);
}

TEST(MeshRepair, ClosedOutwardMeshIsLeftAlone) {
  const TriangleMesh before = test::make_box("b", {0, 0, 0}, {2, 3, 4}, false).mesh;
  TriangleMesh m = before;
  EXPECT_FALSE(repair_mesh(m, 1e-3).any());
  EXPECT_EQ(m.triangles, before.triangles);
  EXPECT_EQ(m.vertices, before.vertices);
}

TEST(MeshRepair, DescriptionListsTheCountsInOrder) {
  MeshRepairs r;
  r.back_to_back = 1204;
  r.exact_duplicates = 1;
  r.cracks_welded = 6;
  r.flipped = 3;
  EXPECT_EQ(describe(r),
            "1204 back-to-back duplicate faces dropped, 1 duplicate face dropped, 6 crack vertices "
            "welded, 3 faces flipped");
}

}  // namespace
}  // namespace grasp::detail
