// Interference: overlaps by more than the tolerance are reported by pair, touching never.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "contact/contact_test_util.h"
#include "grasp/contact/interference.h"
#include "grasp/geom/mesh.h"

namespace grasp::test {
namespace {

std::vector<Interference> check(std::vector<Part> parts, double tolerance = 1e-6) {
  ContactOptions options;
  options.tolerance = tolerance;
  return find_interferences(make_assembly(std::move(parts)), options);
}

class InterferenceTest : public ::testing::TestWithParam<bool> {};

TEST_P(InterferenceTest, TouchingIsNotInterference) {
  const bool a = GetParam();
  EXPECT_TRUE(check({make_box("a", {0, 0, 0}, {1, 1, 1}, a), make_box("b", {0, 0, 1}, {1, 1, 2}, a)}).empty());
  EXPECT_TRUE(check({make_box("a", {0, 0, 0}, {1, 1, 1}, a), make_box("b", {1, 0, 0}, {2, 1, 1}, a)}).empty());
  EXPECT_TRUE(check({make_box("a", {0, 0, 0}, {1, 1, 1}, a), make_box("b", {1, 1, 1}, {2, 2, 2}, a)}).empty());
  EXPECT_TRUE(check({make_box("a", {0, 0, 0}, {3, 3, 1}, a), make_box("b", {1, 1, 1}, {2, 2, 2}, a)}).empty());
}

TEST_P(InterferenceTest, SunkCubeIsReportedWithItsDepth) {
  const bool a = GetParam();
  const auto found =
      check({make_box("slab", {0, 0, 0}, {3, 3, 1}, a), make_box("cube", {1, 1, 0.9}, {2, 2, 1.9}, a)});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].a, 0);
  EXPECT_EQ(found[0].b, 1);
  EXPECT_NEAR(found[0].depth, 0.1, 1e-9);
}

TEST_P(InterferenceTest, ShiftedTwinsOverlapByTheShift) {
  // Same cross-section, shifted half a unit: every crossing lies on face boundaries.
  const bool a = GetParam();
  const auto found =
      check({make_box("a", {0, 0, 0}, {1, 1, 1}, a), make_box("b", {0.5, 0, 0}, {1.5, 1, 1}, a)});
  ASSERT_EQ(found.size(), 1u);
  // An estimate from surface samples inside the other part: at most the 0.5 overlap.
  EXPECT_GT(found[0].depth, 0.25);
  EXPECT_LE(found[0].depth, 0.5 + 1e-9);
}

TEST_P(InterferenceTest, CrossedBarsInterfere) {
  const bool a = GetParam();
  const auto found =
      check({make_box("x", {-2, -0.1, -0.1}, {2, 0.1, 0.1}, a), make_box("y", {-0.1, -2, -0.1}, {0.1, 2, 0.1}, a)});
  ASSERT_EQ(found.size(), 1u);
  // No vertex of either bar is inside the other; the crossing is probed. The common cube is
  // 0.2 wide: the deepest point of it is 0.1 from both bars' surfaces.
  EXPECT_GT(found[0].depth, 0.05);
  EXPECT_LE(found[0].depth, 0.1 + 1e-9);
}

TEST_P(InterferenceTest, PartInsideAnotherInterferes) {
  const bool a = GetParam();
  const auto found =
      check({make_box("outer", {0, 0, 0}, {4, 4, 4}, a), make_box("inner", {1, 1, 1.5}, {2, 2, 2})});
  ASSERT_EQ(found.size(), 1u);
  // The inner cube's corner (2, 2, 2) is 2 from every wall of the outer one.
  EXPECT_NEAR(found[0].depth, 2.0, 1e-9);
}

// Found by corrupting a bearing's STEP file: a ball 500 times too large around the rest. Every
// sample of the small parts then lies deep inside it, and from near its centre all its triangles
// are about as far, so each exact depth cost a pass over them all (25 s for the bearing). The
// depth is still that of the deepest sample: the small ball's surface point nearest the big
// ball's centre, R − (|c| − r), less the chord sag of the coarse meshes.
TEST_P(InterferenceTest, PartsDeepInsideAHugeBallKeepTheirDepth) {
  const bool a = GetParam();
  const double R = 3000.0, r = 3.0;
  const Vec3 c(16.0, 0.0, 0.0);
  const auto found = check({make_ball("huge", {0, 0, 0}, R, 40, a), make_ball("small", c, r, 40, a)});
  ASSERT_EQ(found.size(), 1u);
  const double expected = R - (c.norm() - r);
  // The huge ball's mesh lies inside its sphere by at most its sag R (1 − cos(π/40)); the small
  // ball's samples lie on or inside its sphere, so the deepest is at most the sphere's.
  EXPECT_LE(found[0].depth, expected + 1e-9);
  EXPECT_GE(found[0].depth, expected - R * (1 - std::cos(std::numbers::pi / 40)) - 0.1 * r);
}

TEST_P(InterferenceTest, OverlapWithinToleranceIsNotReported) {
  const bool a = GetParam();
  EXPECT_TRUE(check({make_box("a", {0, 0, 0}, {1, 1, 1}, a), make_box("b", {0, 0, 0.9995}, {1, 1, 2}, a)},
                    1e-3)
                  .empty());
}

TEST_P(InterferenceTest, ShaftInHoleOfEqualRadiusIsNotInterference) {
  TubeSpec shaft;
  shaft.r_out = 1;
  shaft.height = 3;
  TubeSpec collar;
  collar.base = {0, 0, 1};
  collar.r_in = 1;
  collar.r_out = 2;
  // A collar meshed with other facet angles than the shaft (as two CAD parts would be): the
  // facets cross by at most the chord sagitta, which the mesh deflection covers.
  collar.start = 0.05;
  collar.segments = 40;
  Part s = make_tube("shaft", shaft, GetParam());
  Part c = make_tube("collar", collar, GetParam());
  const double sagitta = 1.0 - std::cos(3.14159265358979 / 40);
  s.mesh_deflection = c.mesh_deflection = sagitta;
  EXPECT_TRUE(check({s, c}).empty());
  // A shaft 10% too thick interferes.
  shaft.r_out = 1.1;
  EXPECT_EQ(check({make_tube("shaft", shaft, GetParam()), make_tube("collar", collar, GetParam())}).size(), 1u);
}

// An open mesh (the loader skips a B-rep face OpenCASCADE cannot mesh, leaving a hole): a
// roller of radius 5 and height 20 that kept only its two end caps. The box beside it lies
// inside the roller's bounding box but outside the roller (its nearest corner is 4.2·√2 ≈ 5.9
// from the axis), so nothing interferes; one ray from the box's face centroid (-4.2, -4.6, 16)
// crosses the top cap near the axis and leaves through the missing side, and parity alone
// counted the point inside the roller.
TEST(InterferenceOpenMesh, PointOutsideAnOpenPartIsNotInsideIt) {
  TubeSpec spec;
  spec.r_out = 5;
  spec.height = 20;
  Part roller = make_tube("roller", spec, false);
  std::vector<std::array<int, 3>> caps;
  for (std::size_t t = 0; t < roller.mesh.triangles.size(); ++t) {
    if (std::abs(roller.mesh.normal(static_cast<int>(t)).z()) > 0.5) {
      caps.push_back(roller.mesh.triangles[t]);
    }
  }
  roller.mesh.triangles = caps;
  roller.faces.clear();
  ASSERT_GT(MeshTopology(roller.mesh).border_edges(), 0);
  EXPECT_TRUE(check({roller, make_box("box", {-5, -5, 14}, {-4.2, -4.2, 18})}).empty());
}

INSTANTIATE_TEST_SUITE_P(AnalyticAndMesh, InterferenceTest, ::testing::Values(true, false),
                         [](const auto& p) { return p.param ? "analytic" : "mesh"; });

}  // namespace
}  // namespace grasp::test
