// The contact rules on CSG input (.grasp.json built by OpenCASCADE, exact analytic faces), the
// same configurations the analytic and mesh tests check; expectations by hand from the geometry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "contact/contact_test_util.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"

namespace grasp::test {
namespace {

constexpr double kPi = std::numbers::pi;

ConnectionGraph graph_of_json(const std::string& parts, const std::string& extra = "") {
  const auto dir = std::filesystem::temp_directory_path() / "grasp-csg-contacts";
  std::filesystem::create_directories(dir);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto file = dir / (std::string(info->name()) + ".grasp.json");
  std::ofstream(file) << R"({"name": "t", "parts": [)" << parts << "]" << extra << "}";
  const Assembly a = load_assembly(file).assembly;
  EXPECT_TRUE(find_interferences(a).empty());
  ContactOptions rules_only;  // the contact rules alone, as contact_test_util.h's graph_of
  rules_only.clearance = 0.0;
  return complete_assembly(a, rules_only);
}

TEST(CsgContacts, PlateHoleHonoured) {
  const std::string plate =
      R"({"name": "plate", "shape": {"type": "difference", "of": [
           {"type": "box", "size": [4, 4, 1]},
           {"type": "cylinder", "radius": 1, "height": 3, "translation": [2, 2, -1]}]}})";
  // A unit cube inside the hole's outline (half-diagonal 0.71 < 1): it rests on nothing.
  EXPECT_TRUE(graph_of_json(plate + R"(, {"name": "small", "shape": {"type": "box",
      "size": [1, 1, 1], "translation": [1.5, 1.5, 1]}})")
                  .links.empty());
  // A 3×3 cube bridging the hole touches the plate's top minus the hole.
  const ConnectionGraph g = graph_of_json(plate + R"(, {"name": "big", "shape": {"type": "box",
      "size": [3, 3, 1], "translation": [0.5, 0.5, 1]}})");
  ASSERT_EQ(g.links.size(), 1u);
  ASSERT_EQ(g.links[0].contacts.size(), 1u);
  const Contact& c = g.links[0].contacts[0];
  EXPECT_EQ(c.type, ContactType::planar);
  EXPECT_EQ(c.points.size(), 4u);  // the big cube's bottom square
  EXPECT_GT(c.area, 9.0 - kPi);    // the meshed hole is an inscribed polygon: smaller
  EXPECT_LT(c.area, 9.0 - 0.97 * kPi);
}

TEST(CsgContacts, ShaftInThroughHole) {
  const ConnectionGraph g = graph_of_json(
      R"({"name": "block", "shape": {"type": "difference", "of": [
           {"type": "box", "size": [4, 4, 2], "center": true},
           {"type": "cylinder", "radius": 1, "height": 4, "center": true}]}},
         {"name": "shaft", "shape": {"type": "cylinder", "radius": 1, "height": 6, "center": true}})");
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  EXPECT_EQ(l.contacts[0].type, ContactType::cylindrical);
  EXPECT_FALSE(l.contacts[0].a_is_shaft);
  EXPECT_NEAR(l.contacts[0].area, 2 * kPi * 1 * 2, 1e-6);  // the hole's wall, unrolled
  EXPECT_EQ(l.constraints.size(), 12u);
  EXPECT_NEAR(worst(l, 1, Vec3::UnitZ()), 0.0, 1e-9);
  EXPECT_LT(worst(l, 1, Vec3::UnitX()), 0.0);
}

TEST(CsgContacts, FigA3aHalfShaftAndHalfCollar) {
  const ConnectionGraph g = graph_of_json(
      R"({"name": "half-shaft", "shape": {"type": "intersection", "of": [
           {"type": "cylinder", "radius": 1, "height": 2},
           {"type": "box", "size": [4, 2, 2], "translation": [-2, 0, 0]}]}},
         {"name": "half-collar", "shape": {"type": "intersection", "of": [
           {"type": "difference", "of": [{"type": "cylinder", "radius": 2, "height": 2},
                                         {"type": "cylinder", "radius": 1, "height": 4,
                                          "translation": [0, 0, -1]}]},
           {"type": "box", "size": [6, 3, 2], "translation": [-3, -3, 0]}]}})");
  EXPECT_TRUE(g.links.empty());
}

TEST(CsgContacts, FigA3bCurvedSideAwayFromThePlane) {
  // A half cylinder along x (curved side up) with its axis at height r = 1 above a box's top.
  const ConnectionGraph g = graph_of_json(
      R"({"name": "box", "shape": {"type": "box", "size": [4, 2, 1], "translation": [0, -1, 0]}},
         {"name": "half", "shape": {"type": "intersection", "of": [
           {"type": "cylinder", "radius": 1, "height": 4, "rotation": {"euler_deg": [0, 90, 0]},
            "translation": [0, 0, 2]},
           {"type": "box", "size": [4, 2, 1], "translation": [0, -1, 2]}]}})");
  EXPECT_TRUE(g.links.empty());
}

TEST(CsgContacts, CylinderLyingOnABox) {
  const ConnectionGraph g = graph_of_json(
      R"({"name": "box", "shape": {"type": "box", "size": [2, 2, 1], "translation": [0, -1, 0]}},
         {"name": "roller", "shape": {"type": "cylinder", "radius": 1, "height": 4,
           "rotation": {"euler_deg": [0, 90, 0]}, "translation": [-1, 0, 2]}})");
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& c = l.contacts[0];
  EXPECT_EQ(c.type, ContactType::cylinder_plane);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_NEAR((c.points[0] - c.points[1]).norm(), 2.0, 1e-6);  // the box's width in x
  EXPECT_NEAR(c.points[0].z(), 1.0, 1e-9);
  EXPECT_NEAR(c.points[0].y(), 0.0, 1e-9);
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
}

TEST(CsgContacts, BallOnABox) {
  const ConnectionGraph g = graph_of_json(
      R"({"name": "box", "shape": {"type": "box", "size": [2, 2, 1]}},
         {"name": "ball", "shape": {"type": "sphere", "radius": 0.5, "translation": [1, 1, 1.5]}})");
  ASSERT_EQ(g.links.size(), 1u);
  ASSERT_EQ(g.links[0].contacts.size(), 1u);
  EXPECT_EQ(g.links[0].contacts[0].type, ContactType::sphere_plane);
  EXPECT_TRUE(g.links[0].contacts[0].points[0].isApprox(Vec3(1, 1, 1), 1e-9));
}

TEST(CsgContacts, ThreadedDeclarationAndItsAbsence) {
  const std::string parts =
      R"({"name": "nut", "shape": {"type": "difference", "of": [
           {"type": "box", "size": [4, 4, 1], "center": true},
           {"type": "cylinder", "radius": 1, "height": 2, "center": true}]}},
         {"name": "bolt", "shape": {"type": "cylinder", "radius": 1, "height": 5, "center": true}})";
  const ConnectionGraph plain = graph_of_json(parts);
  ASSERT_EQ(plain.links.size(), 1u);
  EXPECT_EQ(count_type(plain.links[0], ContactType::cylindrical), 1);
  const ConnectionGraph screwed = graph_of_json(
      parts, R"(, "threads": [{"point": [0, 1, 0.2], "pitch": 0.5, "hand": "left"}])");
  ASSERT_EQ(screwed.links.size(), 1u);
  const Contact* t = first_of(screwed.links[0], ContactType::threaded);
  ASSERT_NE(t, nullptr);
  EXPECT_DOUBLE_EQ(t->pitch, 0.5);
  EXPECT_EQ(t->hand, Hand::left);
}

}  // namespace
}  // namespace grasp::test
