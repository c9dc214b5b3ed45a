// Clearance links (docs/tolerances.md, "Clearance"): expectations from the placed geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "grasp/contact/connection_graph.h"
#include "support/solids.h"

namespace grasp {
namespace {

using namespace test;

const Link* clearance_link(const ConnectionGraph& g, int a, int b) {
  const Link* l = g.find(a, b);
  return l != nullptr && ConnectionGraph::is_clearance(*l) ? l : nullptr;
}

// A pin of radius 5 in a bore of radius 5.4 (0.4 of play all round), its ends flush with the
// block, touching nothing: two islands. The automatic clearance (5% of the pin's diagonal,
// √(10² + 10² + 20²)·0.05 ≈ 1.22) links them, gap 0.4 up to the facets of the 64-gon pin
// and bore: the chords of the pin lie inside its circle, those of the bore inside the bore,
// by at most r(1 − cos(π/64)) ≈ 0.006.
TEST(Clearance, PinInABoreWithPlayIsLinkedWithoutConstraints) {
  TubeSpec pin;
  pin.r_out = 5.0;
  pin.height = 20.0;
  pin.segments = 64;
  TubeSpec bore = pin;
  bore.r_in = 5.4;
  bore.r_out = 15.0;
  const Assembly a = make_assembly({make_tube("block", bore), make_tube("pin", pin)});
  const ConnectionGraph g = complete_assembly(a);
  ASSERT_EQ(g.links.size(), 1u);
  const Link* l = clearance_link(g, 0, 1);
  ASSERT_NE(l, nullptr);
  EXPECT_TRUE(l->constraints.empty());
  const Contact& c = l->contacts[0];
  EXPECT_NEAR(c.gap, 0.4, 0.02);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_NEAR((c.points[0] - c.points[1]).norm(), c.gap, 1e-9);
  EXPECT_NEAR(std::hypot(c.points[1].x(), c.points[1].y()), 5.0, 0.01);  // on the pin (part b)
  // Off: the thesis' connection graph, in two pieces.
  ContactOptions off;
  off.clearance = 0.0;
  EXPECT_TRUE(complete_assembly(a, off).links.empty());
  // A set clearance below the play links nothing; above it, the pair.
  ContactOptions tight;
  tight.clearance = 0.3;
  EXPECT_TRUE(complete_assembly(a, tight).links.empty());
  tight.clearance = 0.5;
  EXPECT_EQ(complete_assembly(a, tight).links.size(), 1u);
}

// Boxes: a and b touch (a planar contact), c floats 0.2 above a and 0.5 beside b. The automatic
// mode (5% of c's diagonal √29.25 ≈ 5.41, 0.27) joins the island {c} to {a, b} by its nearest gap
// only (c–a); a set clearance of 1 links every pair within it that has no contact (c–a and c–b),
// never a pair that touches.
TEST(Clearance, AutomaticJoinsIslandsNearestFirst) {
  const Assembly as =
      make_assembly({make_box("a", {0, 0, 0}, {4, 4, 1}), make_box("b", {4, 0, 0}, {8, 4, 2}),
                     make_box("c", {0, 0, 1.2}, {3.5, 4, 2.2})});
  const ConnectionGraph g = complete_assembly(as);
  ASSERT_EQ(g.links.size(), 2u);
  EXPECT_FALSE(ConnectionGraph::is_clearance(*g.find(0, 1)));
  const Link* ca = clearance_link(g, 0, 2);
  ASSERT_NE(ca, nullptr);
  EXPECT_NEAR(ca->contacts[0].gap, 0.2, 1e-12);
  EXPECT_TRUE(ca->contacts[0].normal.isApprox(Vec3::UnitZ()));  // from a towards c
  EXPECT_EQ(g.find(1, 2), nullptr);
  ContactOptions all;
  all.clearance = 1.0;
  const ConnectionGraph g1 = complete_assembly(as, all);
  ASSERT_EQ(g1.links.size(), 3u);
  EXPECT_NE(clearance_link(g1, 0, 2), nullptr);
  ASSERT_NE(clearance_link(g1, 1, 2), nullptr);
  EXPECT_NEAR(g1.find(1, 2)->contacts[0].gap, 0.5, 1e-12);
}

// A gap beyond 5% of the smaller part's diagonal is no clearance: a unit cube (diagonal √3,
// 5% ≈ 0.087) 0.1 above a slab stays an island.
TEST(Clearance, TheDefaultScalesWithTheSmallerPart) {
  const Assembly far = make_assembly(
      {make_box("slab", {0, 0, 0}, {10, 10, 1}), make_box("cube", {2, 2, 1.1}, {3, 3, 2.1})});
  EXPECT_TRUE(complete_assembly(far).links.empty());
  const Assembly near = make_assembly(
      {make_box("slab", {0, 0, 0}, {10, 10, 1}), make_box("cube", {2, 2, 1.08}, {3, 3, 2.08})});
  ASSERT_EQ(complete_assembly(near).links.size(), 1u);
}

}  // namespace
}  // namespace grasp
