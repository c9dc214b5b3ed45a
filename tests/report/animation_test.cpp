// The animation of a sequence (report/animation.h, docs/report.md "The animation"). Every expected
// placement is worked out by hand from the rule's formulas on unit boxes: travel = the clearance
// of the moving side's vertices beyond the still side's along the direction, plus the margin
// max(0.3 · moving box diagonal, 0.05 · both sides' box diagonal).
#include "grasp/report/animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/solids.h"

namespace grasp {
namespace {

constexpr double kEps = 1e-12;

void expect_near(const Vec3& got, const Vec3& want) {
  EXPECT_NEAR(got.x(), want.x(), kEps);
  EXPECT_NEAR(got.y(), want.y(), kEps);
  EXPECT_NEAR(got.z(), want.z(), kEps);
}

// base [0,1]³ (part 0), cap [0,1]²×[1,2] on it (part 1), pin [0,1]²×[2,3] on the cap (part 2).
Assembly stack() {
  Assembly a;
  a.name = "stack";
  a.parts.push_back(test::make_box("base", {0, 0, 0}, {1, 1, 1}));
  a.parts.push_back(test::make_box("cap", {0, 0, 1}, {1, 1, 2}));
  a.parts.push_back(test::make_box("pin", {0, 0, 2}, {1, 1, 3}));
  return a;
}

PartSet set(std::initializer_list<int> m) { return PartSet::of(3, m); }

TEST(Animation, TranslationTravelsItsClearancePlusTheMargin) {
  const Assembly a = stack();
  // The cap leaves the base along +z: already clear (max base z = min cap z = 1), so the travel
  // is the margin: 0.3 · √3 (the cap's diagonal) > 0.05 · √6.
  const AnimationStep up =
      animate_operation(a, {set({1}), set({0}), Motion::translation({0, 0, 1})});
  EXPECT_NEAR(up.travel, 0.3 * std::sqrt(3.0), kEps);
  // Along +x it must first pass the base's far side: 1 − 0, plus the margin.
  const AnimationStep side =
      animate_operation(a, {set({1}), set({0}), Motion::translation({1, 0, 0})});
  EXPECT_NEAR(side.travel, 1.0 + 0.3 * std::sqrt(3.0), kEps);
  expect_near(step_placement(side, 0.5).translation(), {0.5 * side.travel, 0, 0});
  expect_near(step_placement(side, 0.0).translation(), {0, 0, 0});
  // The marker of a translation is the moving side's box centre.
  expect_near(side.marker, {0.5, 0.5, 1.5});
}

TEST(Animation, TwistTurnsByItsPitchAndHand) {
  const Assembly a = stack();
  // Unscrewing the pin along +z about the vertical line through (0.5, 0.5): advance 0.05 with
  // pitch 0.2 is a quarter turn. Right-handed about +z takes (1, 0.5) to (0.5, 1).
  AnimationStep s =
      animate_operation(a, {set({2}), set({0, 1}), Motion::twist({0.5, 0.5, 0}, {0, 0, 1}, 0.2)});
  s.travel = 0.1;  // u = 0.5 is an advance of 0.05
  expect_near(step_placement(s, 0.5) * Vec3(1, 0.5, 2), {0.5, 1, 2.05});
  // A left-hand thread unscrewing along +z (canonical form: axis +z, pitch < 0) turns the other
  // way. (Motion::twist would read pitch -0.2 about +z as advancing along -z.)
  s.motion.pitch = -0.2;
  expect_near(step_placement(s, 0.5) * Vec3(1, 0.5, 2), {0.5, 0, 2.05});
  // The pin's centre lies on the axis: the marker moves out to the pin's radius about it (√0.5),
  // at the centre's height.
  const Vec3 m = s.marker;
  EXPECT_NEAR(std::hypot(m.x() - 0.5, m.y() - 0.5), std::sqrt(0.5), kEps);
  EXPECT_NEAR(m.z(), 2.5, kEps);
  // Its own travel: the still side ends at z = 2 where the pin starts, so nothing is to clear
  // along the axis and the travel is the margin.
  const AnimationStep fresh =
      animate_operation(a, {set({2}), set({0, 1}), Motion::twist({0.5, 0.5, 0}, {0, 0, 1}, 0.2)});
  EXPECT_NEAR(fresh.travel, 0.3 * std::sqrt(3.0), kEps);
}

TEST(Animation, RotationTurnsFirstThenExits) {
  const Assembly a = stack();
  // A quarter turn of the pin about the line through (1, 0, 2) along +y, then the exit along +x.
  AnimationStep s = animate_operation(
      a, {set({2}), set({0, 1}),
          Motion::rotation({1, 0, 2}, {0, 1, 0}, std::numbers::pi / 2, {1, 0, 0})});
  // Right-handed about +y takes +z to +x: the pin's top corner (0, 0, 3), relative (−1, 0, 1),
  // after the full quarter turn is at relative (1, 0, 1) → (2, 0, 3); halfway (u = 0.25) it has
  // turned 45°: relative (0, 0, √2).
  expect_near(step_placement(s, 0.5) * Vec3(0, 0, 3), {2, 0, 3});
  expect_near(step_placement(s, 0.25) * Vec3(0, 0, 3), {1, 0, 2 + std::sqrt(2.0)});
  // After the turn the pin spans x ∈ [1, 2], the still side ends at x = 1: clear, so the exit
  // travel is the margin, and u = 0.75 is half of it.
  EXPECT_NEAR(s.travel, 0.3 * std::sqrt(3.0), kEps);
  expect_near(step_placement(s, 0.75) * Vec3(0, 0, 3), {2 + 0.5 * s.travel, 0, 3});
}

TEST(Animation, PathFollowsItsPosesInEqualShares) {
  AnimationStep s;
  s.motion =
      Motion::path({{Vec3(2, 0, 0), Eigen::Quaterniond::Identity()},
                    {Vec3(2, 4, 0),
                     Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()))}});
  // Two segments: identity → (2, 0, 0) over u ∈ [0, ½], then to (2, 4, 0) turned a quarter.
  expect_near(step_placement(s, 0.25).translation(), {1, 0, 0});
  expect_near(step_placement(s, 0.75).translation(), {2, 2, 0});
  // Halfway along the second segment the slerp has turned an eighth.
  expect_near(step_placement(s, 0.75).linear() * Vec3(1, 0, 0),
              {std::sqrt(0.5), std::sqrt(0.5), 0});
  expect_near(step_placement(s, 1.0) * Vec3(1, 0, 0), {2, 5, 0});
}

TEST(Animation, NestedStepsComposeTheLatestOutermost) {
  const Assembly a = stack();
  // Disassembly: first the cap with the pin leaves the base by a screw about z through the
  // origin (pitch 1), then the pin leaves the cap along +x. Assembled: the pin goes into the cap
  // (step 0, a subassembly made separately), then the two into the base (step 1).
  const std::vector<Operation> seq = {
      {set({1, 2}), set({0}), Motion::twist({0, 0, 0}, {0, 0, 1}, 1.0)},
      {set({2}), set({1}), Motion::translation({1, 0, 0})}};
  const SequenceAnimation anim = animate_sequence(a, seq);
  ASSERT_EQ(anim.steps.size(), 2U);
  EXPECT_EQ(anim.steps[0].operation, 1);
  EXPECT_EQ(anim.steps[1].operation, 0);
  EXPECT_EQ(anim.first_step, (std::vector<int>{1, 0, 0}));
  const double h = anim.steps[0].travel;  // the pin's push along +x
  const double t = anim.steps[1].travel;  // the screw's advance
  // Halfway through step 0 (tau = 0.5): the pin is half pushed in, inside the subassembly that
  // is still at the start of its screw (advance t, turned 2π t). A point x of the pin is at
  // R(2π t)(x + 0.5 h e_x) + t e_z: the pin's push first, then the screw outside it.
  const Vec3 x(1, 0, 2);
  const double theta = 2.0 * std::numbers::pi * t;
  const Vec3 inner = x + Vec3(0.5 * h, 0, 0);
  const Vec3 want(std::cos(theta) * inner.x() - std::sin(theta) * inner.y(),
                  std::sin(theta) * inner.x() + std::cos(theta) * inner.y(), inner.z() + t);
  expect_near(part_placement(anim, 2, 0.5) * x, want);
  // The cap only screws; the base never moves; at the end everything is in place.
  const Vec3 cap_want(std::cos(theta) * 1.0, std::sin(theta) * 1.0, 1.0 + t);
  expect_near(part_placement(anim, 1, 0.5) * Vec3(1, 0, 1), cap_want);
  expect_near(part_placement(anim, 0, 0.5) * x, x);
  for (int p = 0; p < 3; ++p) expect_near(part_placement(anim, p, 2.0) * x, x);
  // The pin's drawn trajectory during step 0 starts where the pin's marker is at tau = 0 and ends
  // where it is at tau = 1.
  const std::vector<Vec3> path = marker_trajectory(anim, 0, 8);
  ASSERT_EQ(path.size(), 9U);
  expect_near(path.front(), part_placement(anim, 2, 0.0) * anim.steps[0].marker);
  expect_near(path.back(), part_placement(anim, 2, 1.0) * anim.steps[0].marker);
}

TEST(Animation, StepParameterRunsFromApartToInPlace) {
  EXPECT_EQ(step_parameter(2, 0.0), 1.0);
  EXPECT_EQ(step_parameter(2, 2.0), 1.0);
  EXPECT_EQ(step_parameter(2, 2.25), 0.75);
  EXPECT_EQ(step_parameter(2, 3.0), 0.0);
  EXPECT_EQ(step_parameter(2, 7.0), 0.0);
}

TEST(Animation, ViewFrameIsRightHandedForEveryUpAxis) {
  for (UpAxis up : {UpAxis::plus_x, UpAxis::minus_x, UpAxis::plus_y, UpAxis::minus_y,
                    UpAxis::plus_z, UpAxis::minus_z}) {
    const ViewFrame f = view_frame(up);
    expect_near(f.right.cross(f.back), f.up);
  }
  // The words' table (docs/cli.md): +z up has right +x, back +y; +y up (glTF) back −z.
  expect_near(view_frame(UpAxis::plus_z).back, {0, 1, 0});
  expect_near(view_frame(UpAxis::plus_y).back, {0, 0, -1});
  expect_near(view_frame(UpAxis::plus_x).right, {0, 1, 0});
}

}  // namespace
}  // namespace grasp
