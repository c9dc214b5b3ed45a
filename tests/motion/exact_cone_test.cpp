// The public exact cone (cddlib, GMP rationals) on cones whose generators are known by hand.
#include "grasp/motion/exact_cone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grasp/model/error.h"

namespace grasp {
namespace {

// Whether some generator is a positive multiple of `want`.
bool has_direction(const std::vector<Eigen::VectorXd>& gens, const Eigen::VectorXd& want) {
  for (const Eigen::VectorXd& g : gens) {
    if (g.norm() == 0.0) continue;
    if ((g.normalized() - want.normalized()).norm() < 1e-12) return true;
  }
  return false;
}

TEST(ExactCone, NoRowsIsTheWholeSpace) {
  const ExactCone c = exact_cone(Eigen::MatrixXd(0, 4));
  EXPECT_EQ(c.lineality.size(), 4u);
  EXPECT_TRUE(c.rays.empty());
}

TEST(ExactCone, QuarterSpaceIsALineTimesTwoRays) {
  // z ≥ 0 and x ≥ 0: lineality ±y, rays +x and +z.
  Eigen::MatrixXd a(2, 3);
  a << 0, 0, 1, 1, 0, 0;
  const ExactCone c = exact_cone(a);
  ASSERT_EQ(c.lineality.size(), 1u);
  EXPECT_NEAR(std::abs(c.lineality[0].normalized().y()), 1.0, 1e-12);
  ASSERT_EQ(c.rays.size(), 2u);
  EXPECT_TRUE(has_direction(c.rays, Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(has_direction(c.rays, Eigen::Vector3d(0, 0, 1)));
}

TEST(ExactCone, OppositeRowsLeaveAPlane) {
  // z ≥ 0 and −z ≥ 0: the plane z = 0, no ray.
  Eigen::MatrixXd a(2, 3);
  a << 0, 0, 1, 0, 0, -1;
  const ExactCone c = exact_cone(a);
  EXPECT_EQ(c.lineality.size(), 2u);
  EXPECT_TRUE(c.rays.empty());
}

TEST(ExactCone, ThreeFacesOfACornerGiveTheOctant) {
  const ExactCone c = exact_cone(Eigen::MatrixXd::Identity(3, 3));
  EXPECT_TRUE(c.lineality.empty());
  ASSERT_EQ(c.rays.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(has_direction(c.rays, Eigen::Vector3d::Unit(k)));
}

TEST(ExactCone, ANearlyParallelPairIsExactlyAWedge) {
  // z ≥ 0 and (1e-3, 0, 1)·x ≥ 0 are both kept by exact arithmetic: a wedge about the y axis
  // with rays +x and (−1, 0, 1e-3), not a half-space — why local freedom merges such rows first.
  Eigen::MatrixXd a(2, 3);
  a << 0, 0, 1, 1e-3, 0, 1;
  const ExactCone c = exact_cone(a);
  EXPECT_EQ(c.lineality.size(), 1u);
  EXPECT_EQ(c.rays.size(), 2u);
  EXPECT_TRUE(has_direction(c.rays, Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(has_direction(c.rays, Eigen::Vector3d(-1, 0, 1e-3)));
}

TEST(ExactCone, BadInputThrows) {
  EXPECT_THROW((void)exact_cone(Eigen::MatrixXd(2, 0)), Error);
  Eigen::MatrixXd a(1, 3);
  a << 0, std::numeric_limits<double>::quiet_NaN(), 1;
  EXPECT_THROW((void)exact_cone(a), Error);
}

}  // namespace
}  // namespace grasp
