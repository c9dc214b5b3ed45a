// Planar (face–face) contacts, thesis App. A.2 "Planar" and §3.1.3; expectations by hand.
#include <gtest/gtest.h>

#include "contact/contact_test_util.h"

namespace grasp::test {
namespace {

class PlanarTest : public ::testing::TestWithParam<bool> {
 protected:
  bool analytic() const { return GetParam(); }
};

// A unit cube standing wholly on a 2×2×1 slab.
TEST_P(PlanarTest, CubeOnSlabGivesSquareContact) {
  const ConnectionGraph g = graph_of({make_box("slab", {0, 0, 0}, {2, 2, 1}, analytic()),
                                      make_box("cube", {0.5, 0.25, 1}, {1.5, 1.25, 2}, analytic())});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  EXPECT_EQ(l.a, 0);
  EXPECT_EQ(l.b, 1);
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& c = l.contacts[0];
  EXPECT_EQ(c.type, ContactType::planar);
  EXPECT_TRUE(c.normal.isApprox(Vec3::UnitZ(), 1e-12));  // the slab's top, outward
  EXPECT_NEAR(c.area, 1.0, 1e-12);
  ASSERT_EQ(c.points.size(), 4u);  // hull of the unit square
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(p.z(), 1.0, 1e-12);
    EXPECT_TRUE(std::abs(p.x() - 0.5) < 1e-12 || std::abs(p.x() - 1.5) < 1e-12);
    EXPECT_TRUE(std::abs(p.y() - 0.25) < 1e-12 || std::abs(p.y() - 1.25) < 1e-12);
  }
  EXPECT_EQ(l.constraints.size(), 8u);
  // The cube may lift (+z) and slide (x, y), not sink (−z).
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_EQ(worst(l, 1, Vec3::UnitX()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
  // The slab, moving against the cube, may only go down.
  EXPECT_GT(worst(l, 0, -Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 0, Vec3::UnitZ()), 0.0);
  // Tipping the cube about an edge of the contact square slides there and lifts elsewhere:
  // rotation about the line x = 1.5, y arbitrary, z = 1 (axis +y through (1.5, 0, 1)).
  const Vec3 omega = Vec3::UnitY();
  // Velocity of p is ω × (p − c), so the twist about the world origin has v = c × ω; points with
  // x < 1.5 then move up (+z): the square lifts; the opposite twist pushes them down.
  const Vec3 v = Vec3(1.5, 0, 1).cross(omega);
  EXPECT_GE(worst(l, 1, v, omega), -1e-12);
  EXPECT_LT(worst(l, 1, -v, -omega), 0.0);
}

TEST_P(PlanarTest, PartialOverlapIsTheIntersection) {
  const ConnectionGraph g = graph_of({make_box("a", {0, 0, 0}, {2, 2, 1}, analytic()),
                                      make_box("b", {1.5, 1, 1}, {3, 3, 2}, analytic())});
  ASSERT_EQ(g.links.size(), 1u);
  ASSERT_EQ(g.links[0].contacts.size(), 1u);
  EXPECT_NEAR(g.links[0].contacts[0].area, 0.5 * 1.0, 1e-12);
  EXPECT_EQ(g.links[0].contacts[0].points.size(), 4u);
}

TEST_P(PlanarTest, GapLargerThanToleranceIsNoContact) {
  ContactOptions options;
  options.tolerance = 1e-3;
  const ConnectionGraph g = graph_of({make_box("a", {0, 0, 0}, {1, 1, 1}, analytic()),
                                      make_box("b", {0, 0, 1.01}, {1, 1, 2}, analytic())},
                                     options);
  EXPECT_TRUE(g.links.empty());
}

TEST_P(PlanarTest, GapWithinToleranceIsContact) {
  ContactOptions options;
  options.tolerance = 1e-3;
  const ConnectionGraph g = graph_of({make_box("a", {0, 0, 0}, {1, 1, 1}, analytic()),
                                      make_box("b", {0, 0, 1.0005}, {1, 1, 2}, analytic())},
                                     options);
  ASSERT_EQ(g.links.size(), 1u);
  EXPECT_EQ(count_type(g.links[0], ContactType::planar), 1);
}

TEST_P(PlanarTest, SideBySideFacesTouch) {
  const ConnectionGraph g = graph_of({make_box("a", {0, 0, 0}, {1, 1, 1}, analytic()),
                                      make_box("b", {1, 0, 0}, {2, 1, 1}, analytic())});
  ASSERT_EQ(g.links.size(), 1u);
  const Contact* c = first_of(g.links[0], ContactType::planar);
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->normal.isApprox(Vec3::UnitX(), 1e-12));
  EXPECT_EQ(g.links[0].contacts.size(), 1u);  // no extra edge or point contacts
}

TEST_P(PlanarTest, CubesMeetingOnlyAlongAnEdgeHaveNoPlanarContact) {
  // Aligned convex edges (fig. 3.4): not describable by point-plane constraints, not reported.
  const ConnectionGraph g = graph_of({make_box("a", {0, 0, 0}, {1, 1, 1}, analytic()),
                                      make_box("b", {1, 0, 1}, {2, 1, 2}, analytic())});
  EXPECT_TRUE(g.links.empty());
}

TEST_P(PlanarTest, CubesMeetingAtACornerHaveNoContact) {
  const ConnectionGraph g = graph_of({make_box("a", {0, 0, 0}, {1, 1, 1}, analytic()),
                                      make_box("b", {1, 1, 1}, {2, 2, 2}, analytic())});
  EXPECT_TRUE(g.links.empty());
}

TEST_P(PlanarTest, SameFacingCoplanarFacesAreNoContact) {
  // Two cubes side by side with coplanar tops (same normal) touch only by their x faces.
  const ConnectionGraph g = graph_of({make_box("a", {0, 0, 0}, {1, 1, 1}, analytic()),
                                      make_box("b", {1, 0, 0}, {2, 1, 1}, analytic())});
  ASSERT_EQ(g.links.size(), 1u);
  for (const Contact& c : g.links[0].contacts) EXPECT_NEAR(std::abs(c.normal.x()), 1.0, 1e-12);
}

TEST_P(PlanarTest, CubeOverAHoleDoesNotTouch) {
  // The plate's hole (holes honoured): a cube resting inside the hole's outline, on nothing.
  ContactOptions options;
  const ConnectionGraph g = graph_of(
      {make_frame("plate", {0, 0, 0}, {4, 4, 1}, {1, 1}, {3, 3}, analytic()),
       make_box("cube", {1.5, 1.5, 1}, {2.5, 2.5, 2}, analytic())},
      options);
  EXPECT_TRUE(g.links.empty());
}

TEST_P(PlanarTest, CubeBridgingAHoleTouchesTheRing) {
  const ConnectionGraph g = graph_of(
      {make_frame("plate", {0, 0, 0}, {4, 4, 1}, {1.5, 1.5}, {2.5, 2.5}, analytic()),
       make_box("cube", {1, 1, 1}, {3, 3, 2}, analytic())});
  ASSERT_EQ(g.links.size(), 1u);
  ASSERT_EQ(count_type(g.links[0], ContactType::planar), 1);
  const Contact* c = first_of(g.links[0], ContactType::planar);
  EXPECT_NEAR(c->area, 4.0 - 1.0, 1e-12);  // the cube's 2×2 bottom minus the 1×1 hole
  EXPECT_EQ(c->points.size(), 4u);         // hull: the cube's bottom square
}

INSTANTIATE_TEST_SUITE_P(AnalyticAndMesh, PlanarTest, ::testing::Values(true, false),
                         [](const auto& p) { return p.param ? "analytic" : "mesh"; });

}  // namespace
}  // namespace grasp::test
