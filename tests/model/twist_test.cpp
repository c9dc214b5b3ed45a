#include "grasp/model/twist.h"

#include <gtest/gtest.h>

#include <numbers>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/error.h"

namespace grasp {
namespace {

TEST(Twist, TranslationMovesEveryPointAlike) {
  const Twist t = Twist::translation({1, 2, 3});
  EXPECT_TRUE(t.velocity_at({5, -7, 2}).isApprox(Vec3(1, 2, 3)));
  EXPECT_TRUE(t.is_translation());
  EXPECT_THROW((void)t.screw_axis(), Error);
}

TEST(Twist, RotationFixesItsAxisAndTurnsRightHanded) {
  const Vec3 c(2, 1, 0);
  const Twist t = Twist::rotation(c, {0, 0, 2});
  EXPECT_NEAR(t.velocity_at(c).norm(), 0.0, 1e-15);
  EXPECT_NEAR(t.velocity_at(c + Vec3(0, 0, 5)).norm(), 0.0, 1e-15);
  // A point at +x from the axis moves towards +y under a right-handed turn about +z.
  EXPECT_TRUE(t.velocity_at(c + Vec3(1, 0, 0)).isApprox(Vec3(0, 1, 0)));
}

TEST(Twist, ScrewAdvancesPitchPerTurnAlongItsAxis) {
  const Vec3 c(0, 3, -1);
  const Twist t = Twist::screw(c, {1, 0, 0}, 0.2);
  // On the axis a point advances by pitch/2π per radian, along +axis for a right-hand screw.
  EXPECT_TRUE(t.velocity_at(c).isApprox(Vec3(0.2 / (2 * std::numbers::pi), 0, 0)));
  const Twist::Screw s = t.screw_axis();
  EXPECT_NEAR(s.pitch, 0.2, 1e-15);
  EXPECT_TRUE(s.axis.isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(s.point.isApprox(Vec3(0, 3, -1)));  // the axis point nearest the origin
  EXPECT_NEAR(Twist::screw(c, {1, 0, 0}, -0.2).screw_axis().pitch, -0.2, 1e-15);
}

TEST(Twist, ConstraintRowIsNormalDotPointVelocity) {
  // docs/design.md: [nᵀ, (p × n)ᵀ]·(v, ω) = n · (v + ω × p).
  PointPlaneConstraint c;
  c.point = {1, -2, 0.5};
  c.normal = Vec3(0.3, 0.4, 1).normalized();
  const Twist t{{0.1, -0.7, 0.2}, {0.5, 0.2, -0.3}};
  EXPECT_NEAR(c.evaluate(t.v, t.omega), c.normal.dot(t.velocity_at(c.point)), 1e-15);
  EXPECT_TRUE(Twist::from_vector(t.as_vector()).v.isApprox(t.v));
}

}  // namespace
}  // namespace grasp
