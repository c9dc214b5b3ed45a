// One tolerance value from the contacts to the plan (issue 11, item 6): the default length
// tolerance is 1e-6 of the assembly's bounding-box diagonal everywhere — contacts, interference,
// sweeps — and the connection graph's angular tolerance is the one local freedom uses.
#include "grasp/model/tolerances.h"

#include <gtest/gtest.h>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/error.h"
#include "grasp/plan/planning_context.h"
#include "grasp/sweep/valid_motion.h"
#include "support/solids.h"

namespace grasp {
namespace {

// Two boxes spanning (0,0,0)–(3,4,12): diagonal 13, so L = 1.3e-5.
Assembly two_boxes() {
  return test::make_assembly(
      {test::make_box("base", {0, 0, 0}, {3, 4, 6}), test::make_box("top", {0, 0, 6}, {3, 4, 12})});
}

TEST(Tolerances, DefaultIsAMillionthOfTheDiagonal) {
  const Assembly a = two_boxes();
  EXPECT_DOUBLE_EQ(default_length_tolerance(a), 1.3e-5);
  const Tolerances t = resolve_tolerances(a);
  EXPECT_DOUBLE_EQ(t.length, 1.3e-5);
  EXPECT_DOUBLE_EQ(t.angular, 1e-3);
  EXPECT_DOUBLE_EQ(resolve_tolerances(a, 0.01).length, 0.01);
  EXPECT_THROW((void)resolve_tolerances(a, -1.0), Error);
  EXPECT_THROW((void)resolve_tolerances(a, 0.0, 0.0), Error);
  EXPECT_THROW((void)resolve_tolerances(a, 0.0, 2.0), Error);
  // No extent: the fallback, not zero (every comparison would then be exact).
  EXPECT_DOUBLE_EQ(default_length_tolerance(Assembly{}), kLengthToleranceOfAPoint);
}

TEST(Tolerances, ContactsSweepsAndInterferenceAgree) {
  const Assembly a = two_boxes();
  const ConnectionGraph g = complete_assembly(a);
  EXPECT_DOUBLE_EQ(g.tolerance, 1.3e-5);
  EXPECT_DOUBLE_EQ(resolve_tolerance(a, ContactOptions{}), 1.3e-5);
  EXPECT_DOUBLE_EQ(Sweeper(a).tolerance(), 1.3e-5);
  ContactOptions o;
  o.tolerance = 0.02;
  EXPECT_DOUBLE_EQ(complete_assembly(a, o).tolerance, 0.02);
}

TEST(Tolerances, FreedomUsesTheGraphsAngle) {
  const Assembly a = two_boxes();
  ContactOptions o;
  o.angular_tolerance = 0.01;
  const ConnectionGraph g = complete_assembly(a, o);
  EXPECT_DOUBLE_EQ(g.angular_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(g.tolerances().angular, 0.01);
  PlanRequest request;
  request.freedom.angular_tolerance = 0.5;  // ignored: the graph's angle wins
  const PlanningContext ctx(a, g, request);
  EXPECT_DOUBLE_EQ(ctx.freedom().angular_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(ctx.tolerance(), g.tolerance);
}

}  // namespace
}  // namespace grasp
