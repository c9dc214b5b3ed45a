// Part symmetries (thesis App. A.2): axes and points from analytic faces.
#include <gtest/gtest.h>

#include <numbers>

#include "grasp/contact/symmetry.h"
#include "support/solids.h"

namespace grasp::test {
namespace {

TEST(Symmetry, CylinderHasItsAxis) {
  TubeSpec s;
  s.base = {1, 2, 0};
  s.axis = -Vec3::UnitZ();
  s.r_out = 0.5;
  const PartSymmetry sym = part_symmetry(make_tube("pin", s), 1e-9);
  ASSERT_EQ(sym.kind, PartSymmetry::Kind::axis);
  EXPECT_TRUE(sym.axis.isApprox(Vec3::UnitZ(), 1e-12));
  EXPECT_TRUE(sym.point.isApprox(Vec3(1, 2, 0), 1e-12));
}

TEST(Symmetry, TubeHasItsAxisButASectorHasNone) {
  TubeSpec s;
  s.r_in = 1;
  s.r_out = 2;
  EXPECT_EQ(part_symmetry(make_tube("tube", s), 1e-9).kind, PartSymmetry::Kind::axis);
  s.span = std::numbers::pi;  // its radial end faces' normals are not along the axis
  EXPECT_EQ(part_symmetry(make_tube("half", s), 1e-9).kind, PartSymmetry::Kind::none);
}

TEST(Symmetry, BallHasAPoint) {
  const PartSymmetry sym = part_symmetry(make_ball("ball", {1, 1, 1}, 2), 1e-9);
  ASSERT_EQ(sym.kind, PartSymmetry::Kind::point);
  EXPECT_TRUE(sym.point.isApprox(Vec3(1, 1, 1), 1e-12));
}

TEST(Symmetry, BoxAndMeshesHaveNone) {
  EXPECT_EQ(part_symmetry(make_box("box", {0, 0, 0}, {1, 1, 1}), 1e-9).kind, PartSymmetry::Kind::none);
  TubeSpec s;
  EXPECT_EQ(part_symmetry(make_tube("pin", s, false), 1e-9).kind, PartSymmetry::Kind::none);
}

TEST(Symmetry, TwoCoaxialCylindersShareTheAxisTwoParallelOnesDoNot) {
  TubeSpec a;
  a.r_out = 1;
  Part p = make_tube("a", a);
  TubeSpec b = a;
  b.base = {0, 0, 1};
  b.r_out = 0.5;
  Part q = make_tube("b", b);
  Part stepped = p;  // a stepped pin: faces of both (the mesh is not used by the symmetry test)
  for (const AnalyticFace& f : q.faces) stepped.faces.push_back(f);
  EXPECT_EQ(part_symmetry(stepped, 1e-9).kind, PartSymmetry::Kind::axis);
  b.base = {3, 0, 1};
  Part r = make_tube("c", b);
  Part offset = p;
  for (const AnalyticFace& f : r.faces) offset.faces.push_back(f);
  EXPECT_EQ(part_symmetry(offset, 1e-9).kind, PartSymmetry::Kind::none);
}

}  // namespace
}  // namespace grasp::test
