// Polyhedral contacts of thesis §3.1.3 other than face–face, on meshes (fig. 3.3 and 3.4).
#include <gtest/gtest.h>

#include "contact/contact_test_util.h"

namespace grasp::test {
namespace {

// A prism along y (y from 0 to 1) over a convex cross-section in the xz plane.
Part prism(const std::string& name, const std::vector<Vec2>& section) {
  std::vector<Vec3> v;
  const int n = static_cast<int>(section.size());
  for (int y = 0; y < 2; ++y) {
    for (const Vec2& p : section) v.emplace_back(p.x(), y, p.y());
  }
  std::vector<std::vector<int>> faces;
  std::vector<int> front, back;
  for (int k = 0; k < n; ++k) {
    front.push_back(k);
    back.push_back(n + k);
    faces.push_back({k, (k + 1) % n, n + (k + 1) % n, n + k});
  }
  faces.push_back(front);
  faces.push_back(back);
  return make_polyhedron(name, v, faces);
}

TEST(Polyhedral, WedgeEdgeOnAFace) {
  // Fig. 3.3c: a wedge resting on its edge x = 1, z = 1 across the box's top.
  const ConnectionGraph g = graph_of(
      {as_mesh(make_box("box", {0, 0, 0}, {2, 1, 1})), prism("wedge", {{1, 1}, {2, 2}, {0, 2}})});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& c = l.contacts[0];
  EXPECT_EQ(c.type, ContactType::edge);
  EXPECT_TRUE(c.normal.isApprox(Vec3::UnitZ(), 1e-12));
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_NEAR(std::min(c.points[0].y(), c.points[1].y()), 0.0, 1e-12);
  EXPECT_NEAR(std::max(c.points[0].y(), c.points[1].y()), 1.0, 1e-12);
  EXPECT_NEAR(c.points[0].x(), 1.0, 1e-12);
  EXPECT_EQ(l.constraints.size(), 4u);
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
  EXPECT_EQ(worst(l, 1, Vec3::UnitX()), 0.0);  // sliding along the top
}

TEST(Polyhedral, CornerOnAFace) {
  // An upside-down pyramid standing on its apex (1, 0.5, 1).
  const std::vector<Vec3> v = {{1, 0.5, 1}, {0, -0.5, 2}, {2, -0.5, 2}, {2, 1.5, 2}, {0, 1.5, 2}};
  const Part pyramid = make_polyhedron("pyramid", v, {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3, 4}});
  const ConnectionGraph g = graph_of({as_mesh(make_box("box", {0, 0, 0}, {2, 1, 1})), pyramid});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  EXPECT_EQ(l.contacts[0].type, ContactType::point);
  EXPECT_TRUE(l.contacts[0].points[0].isApprox(Vec3(1, 0.5, 1), 1e-12));
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
  EXPECT_GT(worst(l, 1, Vec3(0.3, 0.2, 1)), 0.0);
}

TEST(Polyhedral, ConvexEdgeInAConcaveEdge) {
  // Fig. 3.3f: a sharp wedge whose edge lies along the bottom of a V groove (the groove's faces
  // slope at 63°, the wedge's at 79°, so only the edge touches): two edge–face contacts.
  const std::vector<Vec3> v = {
      {0, 0, 0}, {3, 0, 0}, {3, 0, 2}, {2, 0, 2}, {1.5, 0, 1}, {1, 0, 2}, {0, 0, 2},
      {0, 1, 0}, {3, 1, 0}, {3, 1, 2}, {2, 1, 2}, {1.5, 1, 1}, {1, 1, 2}, {0, 1, 2}};
  std::vector<std::vector<int>> faces = {{0, 4, 5, 6}, {0, 1, 4}, {1, 2, 3, 4},
                                         {7, 11, 12, 13}, {7, 8, 11}, {8, 9, 10, 11}};
  for (int k = 0; k < 7; ++k) faces.push_back({k, (k + 1) % 7, 7 + (k + 1) % 7, 7 + k});
  const Part block = make_polyhedron("block", v, faces);
  const ConnectionGraph g = graph_of({block, prism("wedge", {{1.5, 1}, {1.7, 2}, {1.3, 2}})});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  EXPECT_EQ(count_type(l, ContactType::edge), 2);
  EXPECT_EQ(l.contacts.size(), 2u);
  // The wedge may rise out of the groove, not sink or move sideways.
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 1, Vec3::UnitX()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitX()), 0.0);
  EXPECT_EQ(worst(l, 1, Vec3::UnitY()), 0.0);
}

TEST(Polyhedral, CornerInAConcaveCorner) {
  // Fig. 3.3e: the apex of an inverted pyramid in the bottom of a square pit whose faces are
  // shallower than the pyramid's: one point contact per pit face.
  const std::vector<Vec3> pit = {
      {0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0},        // bottom
      {0, 0, 2}, {4, 0, 2}, {4, 4, 2}, {0, 4, 2},        // top outer corners
      {1, 1, 2}, {3, 1, 2}, {3, 3, 2}, {1, 3, 2},        // pit rim
      {2, 2, 1}};                                        // pit bottom
  const std::vector<std::vector<int>> pit_faces = {
      {0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7},
      {4, 5, 9, 8}, {5, 6, 10, 9}, {6, 7, 11, 10}, {7, 4, 8, 11},
      {8, 9, 12}, {9, 10, 12}, {10, 11, 12}, {11, 8, 12}};
  const std::vector<Vec3> pyr = {{2, 2, 1}, {1.7, 1.7, 3}, {2.3, 1.7, 3}, {2.3, 2.3, 3}, {1.7, 2.3, 3}};
  const ConnectionGraph g = graph_of(
      {make_polyhedron("pit", pit, pit_faces),
       make_polyhedron("pyramid", pyr, {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3, 4}})});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  EXPECT_EQ(count_type(l, ContactType::point), 4);
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 1, 0.1), Vec3(0, 0, -1)}) {
    EXPECT_LT(worst(l, 1, d), 0.0) << d.transpose();
  }
}

TEST(Polyhedral, CornerOnAConvexEdgeIsNotReported) {
  // Fig. 3.4 (vertex on a convex edge): not describable by point-plane constraints.
  const std::vector<Vec3> v = {{2, 0.5, 1}, {1, -0.5, 2}, {3, -0.5, 2}, {3, 1.5, 2}, {1, 1.5, 2}};
  const Part pyramid =
      make_polyhedron("pyramid", v, {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3, 4}});
  const ConnectionGraph g = graph_of({as_mesh(make_box("box", {0, 0, 0}, {2, 1, 1})), pyramid});
  EXPECT_TRUE(g.links.empty());
}

TEST(Polyhedral, NoFeatureContactsBetweenApartParts) {
  ContactOptions options;
  options.tolerance = 1e-4;
  const ConnectionGraph g = graph_of({as_mesh(make_box("box", {0, 0, 0}, {2, 1, 1})),
                                      prism("wedge", {{1, 1.001}, {2, 2}, {0, 2}})},
                                     options);
  EXPECT_TRUE(g.links.empty());
}

}  // namespace
}  // namespace grasp::test
