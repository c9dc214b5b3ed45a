// The bundled examples' connection graphs, against links worked out by hand from their geometry.
#include <gtest/gtest.h>

#include <numbers>
#include <set>

#include "contact/contact_test_util.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"

namespace grasp::test {
namespace {

std::string data(const std::string& name) { return std::string(GRASP_DATA_DIR) + "/assemblies/" + name; }

// Fig. A.1/A.4: block2–peg threaded (axis along the peg, pitch 0.2) and planar (the peg's end
// on the bottom of the blind hole), block1–block2 planar, nothing else.
class SimpleExample : public ::testing::TestWithParam<std::string> {};

TEST_P(SimpleExample, MatchesThesisFigA4) {
  Assembly a = load_assembly(data(GetParam())).assembly;
  if (a.threads.empty()) a.threads.push_back({Vec3(20, 0, 20), 0.2, Hand::right});  // STEP has none
  ASSERT_EQ(a.parts.size(), 3u);
  const int block1 = a.find_part("block1"), block2 = a.find_part("block2"), peg = a.find_part("peg");
  const ConnectionGraph g = complete_assembly(a);
  ASSERT_EQ(g.links.size(), 2u);
  EXPECT_EQ(g.find(block1, peg), nullptr);
  const Link* top = g.find(block1, block2);
  ASSERT_NE(top, nullptr);
  ASSERT_EQ(top->contacts.size(), 1u);
  EXPECT_EQ(top->contacts[0].type, ContactType::planar);
  EXPECT_NEAR(std::abs(top->contacts[0].normal.z()), 1.0, 1e-9);
  EXPECT_NEAR(top->contacts[0].area, 100.0 * 100.0, 1e-6);
  EXPECT_EQ(top->contacts[0].points.size(), 4u);

  const Link* screw = g.find(block2, peg);
  ASSERT_NE(screw, nullptr);
  EXPECT_EQ(screw->contacts.size(), 2u);
  const Contact* thread = first_of(*screw, ContactType::threaded);
  ASSERT_NE(thread, nullptr);
  EXPECT_NEAR(std::abs(thread->axis.x()), 1.0, 1e-9);
  EXPECT_NEAR(thread->pitch, 0.2, 1e-12);
  EXPECT_NEAR(thread->radius, 20.0, 1e-9);
  EXPECT_NEAR(std::min(thread->points[0].x(), thread->points[1].x()), 0.0, 1e-6);
  EXPECT_NEAR(std::max(thread->points[0].x(), thread->points[1].x()), 50.0, 1e-6);
  EXPECT_NEAR(thread->points[0].y(), 0.0, 1e-9);
  EXPECT_NEAR(thread->points[0].z(), 0.0, 1e-9);
  const Contact* bottom = first_of(*screw, ContactType::planar);
  ASSERT_NE(bottom, nullptr);
  EXPECT_NEAR(std::abs(bottom->normal.x()), 1.0, 1e-9);
  EXPECT_NEAR(bottom->points[0].x(), 0.0, 1e-9);
  // The disc's area within the mesh's chord deviation (an inscribed polygon is a bit smaller).
  EXPECT_LT(bottom->area, std::numbers::pi * 400.0);
  EXPECT_GT(bottom->area, 0.98 * std::numbers::pi * 400.0);
  EXPECT_TRUE(find_interferences(a).empty());
}

INSTANTIATE_TEST_SUITE_P(JsonAndStep, SimpleExample,
                         ::testing::Values("simple.grasp.json", "simple.step"),
                         [](const auto& p) { return p.index == 0 ? "json" : "step"; });

// Box (floor, right wall, two side walls; open at the top and the left), cargo inside touching
// floor, right wall and both side walls; lid (top plate on the walls, left plate against the
// box's left end faces); each screw: shank threaded in the box floor with its tip on the hole
// bottom, shank through the lid's left plate, head on the lid's outer face.
class CrateExample : public ::testing::TestWithParam<std::string> {};

TEST_P(CrateExample, LinksAsBuilt) {
  Assembly a = load_assembly(data(GetParam())).assembly;
  ASSERT_EQ(a.parts.size(), 5u);
  if (a.threads.empty()) {  // STEP carries no declarations: the JSON model's
    a.threads = load_assembly(data("crate.grasp.json")).assembly.threads;
  }
  const int box = a.find_part("box"), cargo = a.find_part("cargo"), lid = a.find_part("lid");
  int s1 = a.find_part("screw1"), s2 = a.find_part("screw2");
  if (s1 < 0) {  // instances of one "screw" product in the STEP file
    s1 = a.find_part("screw");
    s2 = a.find_part("screw-2");
  }
  ASSERT_GE(box, 0);
  ASSERT_GE(cargo, 0);
  ASSERT_GE(lid, 0);
  ASSERT_GE(s1, 0);
  ASSERT_GE(s2, 0);
  const ConnectionGraph g = complete_assembly(a);
  EXPECT_EQ(g.links.size(), 6u);
  const Link* bc = g.find(box, cargo);
  ASSERT_NE(bc, nullptr);
  EXPECT_EQ(count_type(*bc, ContactType::planar), 4);
  EXPECT_EQ(bc->contacts.size(), 4u);
  const Link* bl = g.find(box, lid);
  ASSERT_NE(bl, nullptr);
  EXPECT_EQ(count_type(*bl, ContactType::planar), 2);
  EXPECT_EQ(bl->contacts.size(), 2u);
  EXPECT_EQ(g.find(cargo, lid), nullptr);
  for (int s : {s1, s2}) {
    EXPECT_EQ(g.find(cargo, s), nullptr);
    const Link* in_box = g.find(box, s);
    ASSERT_NE(in_box, nullptr);
    EXPECT_EQ(count_type(*in_box, ContactType::threaded), 1);
    EXPECT_EQ(count_type(*in_box, ContactType::planar), 1);
    EXPECT_EQ(in_box->contacts.size(), 2u);
    const Link* in_lid = g.find(lid, s);
    ASSERT_NE(in_lid, nullptr);
    EXPECT_EQ(count_type(*in_lid, ContactType::cylindrical), 1);
    EXPECT_EQ(count_type(*in_lid, ContactType::planar), 1);
    EXPECT_EQ(in_lid->contacts.size(), 2u);
  }
  EXPECT_EQ(g.find(s1, s2), nullptr);
  EXPECT_TRUE(find_interferences(a).empty());
}

INSTANTIATE_TEST_SUITE_P(JsonAndStep, CrateExample,
                         ::testing::Values("crate.grasp.json", "crate.step"),
                         [](const auto& p) { return p.index == 0 ? "json" : "step"; });

// Every bundled declaration matches its thread; a point moved off the peg's surface matches none.
TEST(Examples, UnusedThreadDeclarationsAreFound) {
  for (const char* file : {"simple.grasp.json", "crate.grasp.json"}) {
    const Assembly a = load_assembly(data(file)).assembly;
    EXPECT_TRUE(unused_thread_declarations(a, complete_assembly(a)).empty()) << file;
  }
  Assembly moved = load_assembly(data("simple.grasp.json")).assembly;
  ASSERT_EQ(moved.threads.size(), 1U);
  moved.threads[0].point = Vec3(20, 0, 30);  // 30 from the axis: off the radius-20 thread
  EXPECT_EQ(unused_thread_declarations(moved, complete_assembly(moved)), std::vector<int>{0});
}

TEST(Examples, BlocksObjIsABridge) {
  // Slab, two piers on it, a deck on the piers, a capstone on the deck; all face to face.
  const Assembly a = load_assembly(data("blocks.obj")).assembly;
  const ConnectionGraph g = complete_assembly(a);
  std::set<std::set<std::string>> links;
  for (const Link& l : g.links) {
    EXPECT_GE(count_type(l, ContactType::planar), 1);
    links.insert({a.parts[l.a].name, a.parts[l.b].name});
  }
  const std::set<std::set<std::string>> expected = {{"base slab", "left pier"},
                                                    {"base slab", "right pier"},
                                                    {"left pier", "deck"},
                                                    {"right pier", "deck"},
                                                    {"deck", "capstone"}};
  EXPECT_EQ(links, expected);
  EXPECT_TRUE(find_interferences(a).empty());
}

}  // namespace
}  // namespace grasp::test
