// Motion values (motion/motion.h): normalisation, the canonical twist form, reversal and the
// continuation of infinitesimal twists, each checked against a hand-worked case.
#include "grasp/model/motion.h"

#include <gtest/gtest.h>

#include <numbers>

#include "grasp/model/error.h"

namespace grasp {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Motion, ConstructorsNormaliseAndReject) {
  const Motion t = Motion::twist({1, 2, 3}, {0, 0, -5}, 0.5);
  EXPECT_EQ(t.type, MotionType::twist);
  EXPECT_EQ(t.axis, Vec3(0, 0, -1));
  EXPECT_EQ(t.pitch, 0.5);
  EXPECT_EQ(to_string(Motion::rotation({0, 0, 0}, {1, 0, 0}).type), "rotation");
  EXPECT_EQ(Motion::rotation({0, 0, 0}, {1, 0, 0}).angle, 2 * kPi);
  EXPECT_EQ(to_string(Motion::unspecified().type), "unspecified");
  EXPECT_THROW((void)Motion::translation(Vec3::Zero()), Error);
  EXPECT_THROW((void)Motion::rotation({0, 0, 0}, Vec3::Zero()), Error);
  EXPECT_THROW((void)Motion::rotation({0, 0, 0}, {0, 0, 1}, 0.0), Error);
  EXPECT_THROW((void)Motion::rotation({0, 0, 0}, {0, 0, 1}, 7.0), Error);
  EXPECT_THROW((void)Motion::twist({0, 0, 0}, {0, 0, 1}, 0.0), Error);
  EXPECT_THROW((void)Motion::path({}), Error);
  EXPECT_EQ(to_string(Motion::path({PathPose{}}).type), "path");
  EXPECT_FALSE(Motion::path({PathPose{}}).sweepable());
  EXPECT_FALSE(Motion::unspecified().sweepable());
}

// Twist::screw about +z with pitch −2 turns right-handed about +z and sinks along −z: the same
// screw as turning left-handed about −z while advancing along −z, which is the canonical form.
TEST(Motion, TwistAxisIsTheDirectionOfAdvance) {
  const Motion m = Motion::twist({0, 0, 0}, {0, 0, 1}, -2.0);
  EXPECT_EQ(m.axis, Vec3(0, 0, -1));
  EXPECT_EQ(m.pitch, -2.0);
  // Same motion from the continued twist.
  const Motion c = Motion::from_twist(Twist::screw({0, 0, 0}, {0, 0, 1}, -2.0));
  ASSERT_EQ(c.type, MotionType::twist);
  EXPECT_NEAR((c.axis - m.axis).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.pitch, -2.0, 1e-12);
}

TEST(Motion, FromTwistExtractsAxisPointAndPitch) {
  // A right-hand screw about the line through (3, 5, 7) along +y: the axis point nearest the
  // origin is (3, 0, 7).
  const Motion m = Motion::from_twist(Twist::screw({3, 5, 7}, {0, 1, 0}, 0.2));
  ASSERT_EQ(m.type, MotionType::twist);
  EXPECT_NEAR((m.axis_point - Vec3(3, 0, 7)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.axis - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.pitch, 0.2, 1e-12);
  const Motion r = Motion::from_twist(Twist::rotation({1, 0, 0}, {0, 0, 1}), 1e-9);
  EXPECT_EQ(r.type, MotionType::rotation);
  EXPECT_NEAR((r.axis_point - Vec3(1, 0, 0)).norm(), 0.0, 1e-12);
  const Motion t = Motion::from_twist(Twist::translation({0, 2, 0}));
  EXPECT_EQ(t.type, MotionType::translation);
  EXPECT_EQ(t.direction, Vec3(0, 1, 0));
  EXPECT_THROW((void)Motion::from_twist(Twist{}), Error);
}

// Reversal is the relative motion seen from the other side: for a screw, the inverse turns the
// other way and advances the other way, i.e. the same hand about the reversed axis.
TEST(Motion, ReversedIsTheInverseRelativeMotion) {
  EXPECT_EQ(Motion::translation({1, 0, 0}).reversed(), Motion::translation({-1, 0, 0}));
  const Motion s = Motion::twist({0, 0, 0}, {1, 0, 0}, 0.2);
  const Motion r = s.reversed();
  EXPECT_EQ(r.axis, Vec3(-1, 0, 0));
  EXPECT_EQ(r.pitch, 0.2);
  // The inverse infinitesimal twist continues to the reversed motion.
  const Motion c = Motion::from_twist(-Twist::screw({0, 0, 0}, {1, 0, 0}, 0.2));
  EXPECT_NEAR((c.axis - r.axis).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.pitch, r.pitch, 1e-12);
  EXPECT_THROW((void)Motion::rotation({0, 0, 0}, {0, 0, 1}).reversed(), Error);
}

TEST(Motion, ComparesFieldByField) {
  EXPECT_EQ(Motion::translation({0, 0, 2}), Motion::translation({0, 0, 1}));
  EXPECT_FALSE(Motion::translation({0, 0, 1}) == Motion::translation({0, 1, 0}));
  const Motion a = Motion::twist({0, 0, 0}, {0, 0, 1}, 1.0);
  const Motion b = Motion::twist({0, 0, 0}, {0, 0, 1}, 2.0);
  EXPECT_TRUE(a < b || b < a);
  EXPECT_FALSE(a < a);
}

}  // namespace
}  // namespace grasp
