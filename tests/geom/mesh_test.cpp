#include "grasp/geom/mesh.h"

#include <gtest/gtest.h>

#include "support/solids.h"

namespace grasp {
namespace {

TEST(Mesh, BoxTopologyAndVolume) {
  const Part box = test::make_box("b", {0, 0, 0}, {1, 2, 3});
  const MeshTopology topo(box.mesh);
  EXPECT_TRUE(topo.closed());
  EXPECT_EQ(topo.edges().size(), 18u);  // 12 box edges + 6 face diagonals
  EXPECT_NEAR(box.mesh.volume(), 6.0, 1e-12);
}

TEST(Mesh, OpenMeshHasBorderEdges) {
  Part box = test::make_box("b", {0, 0, 0}, {1, 1, 1});
  box.mesh.triangles.pop_back();
  box.mesh.triangles.pop_back();
  const MeshTopology topo(box.mesh);
  EXPECT_FALSE(topo.closed());
  EXPECT_EQ(topo.border_edges(), 4);
}

TEST(Mesh, WeldMergesNearVerticesAndDropsDegenerates) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-9, 0, 0}, {1, 1e-9, 0}, {0, 1, 1e-9}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}, {0, 3, 1}};
  const TriangleMesh w = weld(m, 1e-6);
  EXPECT_EQ(w.vertices.size(), 3u);
  EXPECT_EQ(w.triangles.size(), 2u);  // the sliver (0, 3, 1) collapses
}

TEST(Mesh, TransformMirrorKeepsOutwardOrientation) {
  Part box = test::make_box("b", {0, 0, 0}, {1, 1, 1});
  Pose mirror;
  mirror.rotation = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  box.mesh.transform(mirror);
  EXPECT_NEAR(box.mesh.volume(), 1.0, 1e-12);
}

}  // namespace
}  // namespace grasp
