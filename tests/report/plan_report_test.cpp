// The plan in words for each up axis (docs/cli.md "Words and the up axis") and the plan JSON's
// "up" key. The expected words are worked out by hand from the rule: someone stands in front
// of the product, up is up, right is +x (+y when up lies along x), back = up x right; a part
// removed along d is added from the side d points to.
#include "grasp/report/plan_report.h"

#include <gtest/gtest.h>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"
#include "grasp/model/motion.h"
#include "grasp/plan/and_or_graph.h"

namespace grasp {
namespace {

Assembly two_parts() {
  Assembly a;
  a.name = "pair";
  a.parts.resize(2);
  a.parts[0].name = "base";
  a.parts[1].name = "cap";
  return a;
}

// The cap removed from the base along d.
Operation removal(const Vec3& d) {
  return {PartSet::of(2, {1}), PartSet::of(2, {0}), Motion::translation(d)};
}

// Where the cap comes from, for removal along +x, -x, +y, -y, +z, -z.
std::vector<std::string> sides(const Assembly& a, std::optional<UpAxis> up) {
  std::vector<std::string> out;
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1),
                        Vec3(0, 0, -1)}) {
    const std::string s = describe_assembly_step(a, removal(d), up);
    const std::string head = "Add cap to base ";
    EXPECT_EQ(s.rfind(head, 0), 0U) << s;
    out.push_back(s.substr(head.size(), s.find(" (translation") - head.size()));
  }
  return out;
}

using Words = std::vector<std::string>;

TEST(PlanWords, PlusZKeepsTheWordsGraspAlwaysPrinted) {
  const Words want = {"from the right (+x)", "from the left (-x)", "from the back (+y)",
                      "from the front (-y)", "from above",         "from below"};
  EXPECT_EQ(sides(two_parts(), UpAxis::plus_z), want);
  EXPECT_EQ(sides(two_parts(), std::nullopt), want);  // nothing declared: +z
  EXPECT_EQ(describe_assembly_step(two_parts(), removal({0, 0, 1})),
            "Add cap to base from above (translation along -z)");
}

TEST(PlanWords, EveryUpAxisNamesTheWorldAxis) {
  // right, back: +x, -z for +y up; +x, +z for -y; +x, -y for -z; +y, +z for +x; +y, -z for -x.
  const Assembly a = two_parts();
  EXPECT_EQ(sides(a, UpAxis::plus_y),
            (Words{"from the right (+x)", "from the left (-x)", "from above (+y)",
                   "from below (-y)", "from the front (+z)", "from the back (-z)"}));
  EXPECT_EQ(sides(a, UpAxis::minus_y),
            (Words{"from the right (+x)", "from the left (-x)", "from below (+y)",
                   "from above (-y)", "from the back (+z)", "from the front (-z)"}));
  EXPECT_EQ(sides(a, UpAxis::minus_z),
            (Words{"from the right (+x)", "from the left (-x)", "from the front (+y)",
                   "from the back (-y)", "from below (+z)", "from above (-z)"}));
  EXPECT_EQ(sides(a, UpAxis::plus_x),
            (Words{"from above (+x)", "from below (-x)", "from the right (+y)",
                   "from the left (-y)", "from the back (+z)", "from the front (-z)"}));
  EXPECT_EQ(sides(a, UpAxis::minus_x),
            (Words{"from below (+x)", "from above (-x)", "from the right (+y)",
                   "from the left (-y)", "from the front (+z)", "from the back (-z)"}));
}

TEST(PlanWords, TheFilesUpAxisIsTheDefaultAndAChoiceOverridesIt) {
  Assembly a = two_parts();
  a.up = UpAxis::plus_y;  // as a glTF file declares
  const Operation off_the_top = removal({0, 1, 0});
  EXPECT_EQ(describe_assembly_step(a, off_the_top),
            "Add cap to base from above (+y) (translation along -y)");
  EXPECT_EQ(describe_assembly_step(a, off_the_top, UpAxis::plus_z),
            "Add cap to base from the back (+y) (translation along -y)");
}

// Between the sides: the sides it leans towards, nearest first, then the vector (world axes).
// (0.6, 0, 0.8) removed: with +z up 0.8 above and 0.6 right; with +y up back is -z, so +z is
// the front (0.8) and +x the right (0.6); with -x up, +x is below (0.6) and back = up x right
// = (-x) x (+y) = -z, so +z is the front (0.8).
TEST(PlanWords, ObliqueDirectionsNameTheSidesTheyLeanTowards) {
  const Assembly a = two_parts();
  const Operation op = removal({0.6, 0, 0.8});
  EXPECT_EQ(describe_assembly_step(a, op, UpAxis::plus_z),
            "Add cap to base from above and the right (0.6, 0, 0.8) (translation along (-0.6, 0, "
            "-0.8))");
  EXPECT_EQ(describe_assembly_step(a, op, UpAxis::plus_y),
            "Add cap to base from the front and the right (0.6, 0, 0.8) (translation along (-0.6, "
            "0, -0.8))");
  EXPECT_EQ(describe_assembly_step(a, op, UpAxis::minus_x),
            "Add cap to base from the front and below (0.6, 0, 0.8) (translation along (-0.6, 0, "
            "-0.8))");
  // Three sides: (-2, 3, -6)/7 with +z up leans 6/7 below, 3/7 back, 2/7 left.
  EXPECT_EQ(describe_assembly_step(a, removal(Vec3(-2, 3, -6) / 7.0), UpAxis::plus_z),
            "Add cap to base from below, the back and the left (-0.286, 0.429, -0.857) "
            "(translation along (0.286, -0.429, 0.857))");
}

TEST(PlanWords, ScrewsAndTurnsUseTheUpAxisToo) {
  const Assembly a = two_parts();
  const Operation screw{PartSet::of(2, {1}), PartSet::of(2, {0}),
                        Motion::twist({0, 0, 0}, {0, 1, 0}, 2.0)};
  EXPECT_EQ(describe_assembly_step(a, screw, UpAxis::plus_y),
            "Screw cap into base from above (+y) (twist about y through (0, 0, 0), pitch 2)");
  EXPECT_EQ(describe_assembly_step(a, screw, UpAxis::plus_z),
            "Screw cap into base from the back (+y) (twist about y through (0, 0, 0), pitch 2)");
}

TEST(PlanWords, PlanTextTakesTheUpAxisFromTheContext) {
  PlanResult r;
  r.sequence.push_back(removal({0, 1, 0}));
  PlanReportContext context;
  context.up = UpAxis::plus_y;
  std::ostringstream out;
  write_plan_text(out, two_parts(), r, context);
  EXPECT_NE(out.str().find("  1. Add cap to base (1 part assembled so far), from above (+y) "
                           "(translation along -y).\n"),
            std::string::npos)
      << out.str();
}

TEST(PlanJson, UpComesRightAfterMotions) {
  const PlanResult r;
  Assembly a = two_parts();
  PlanReportContext context;
  std::vector<std::string> keys;
  const nlohmann::ordered_json j = plan_json(a, r, context);
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  ASSERT_GE(keys.size(), 6U);
  EXPECT_EQ(keys[3], "motions");
  EXPECT_EQ(keys[4], "up");
  EXPECT_EQ(keys[5], "graph");
  // The choice, else the file's, else +z.
  EXPECT_EQ(plan_json(a, r, context)["up"], "+z");
  a.up = UpAxis::plus_y;
  EXPECT_EQ(plan_json(a, r, context)["up"], "+y");
  context.up = UpAxis::minus_x;
  EXPECT_EQ(plan_json(a, r, context)["up"], "-x");
  EXPECT_EQ(report_up_axis(a, context), UpAxis::minus_x);
}

// Numbers for people: 3 significant digits, no exponent, times in ms below a second; counts
// singular for one. The expected strings are the rounding done by hand.
TEST(PlanWords, NumbersRoundedAndCountsSingularForOne) {
  Assembly a = two_parts();
  PlanResult r;
  r.graph = AndOrGraph(PartSet::all(2));
  const int base = r.graph.add_node(PartSet::of(2, {0})),
            cap = r.graph.add_node(PartSet::of(2, {1}));
  // A screw through (12.3456, 0, 1234.5) of pitch 0.0125: 12.3, 0, 1230 (1234.5 to 3 digits)
  // and 0.0125 (3 digits already).
  const Motion screw = Motion::twist({12.3456, 0, 1234.5}, {0, 0, 1}, 0.0125);
  r.graph.add_arc(0, cap, base, screw);
  r.sequence.push_back({PartSet::of(2, {1}), PartSet::of(2, {0}), screw});
  r.cost = {0, 0, 1};
  r.stats.seconds = 0.0697532;
  r.stats.separable.calls = 1;
  r.stats.sweeps.misses = 1;
  r.stats.sweeps.hits = 1;
  r.stats.separable.path_queries = 1;
  std::ostringstream out;
  write_plan_text(out, a, r, {});
  EXPECT_EQ(out.str(),
            "Assembly sequence for pair (2 parts, 1 step):\n"
            "  1. Screw cap into base (1 part assembled so far), from above (twist about z through "
            "(12.3, 0, 1230), pitch 0.0125).\n"
            "Chosen for fewest reorientations (--prefer reorientations): 0 reorientations, 0 "
            "subassembly operations, depth 1.\n"
            "AND/OR graph: 3 nodes, 1 AND-arc, 1 AND-tree. 1 SEPARABLE call, 1 part-part sweep "
            "(1 cache hit), 1 path-planner query, 69.8 ms.\n");
  // Above a second, seconds; 999.96 ms rounds up to 1000 ms (no decimals left).
  r.stats.seconds = 12.345;
  std::ostringstream slow;
  write_plan_text(slow, a, r, {});
  EXPECT_NE(slow.str().find(", 12.3 s.\n"), std::string::npos) << slow.str();
  r.stats.seconds = 0.99996;
  std::ostringstream edge;
  write_plan_text(edge, a, r, {});
  EXPECT_NE(edge.str().find(", 1000 ms.\n"), std::string::npos) << edge.str();
}

// Without a connection graph every part of the still side is named; with one, only those the
// moving side is linked to. Three parts: a base, a post on it, a cap on the post only.
TEST(PlanWords, OnlyTheTouchedPartsAreNamed) {
  Assembly a;
  a.name = "stack";
  a.parts.resize(3);
  a.parts[0].name = "base";
  a.parts[1].name = "post";
  a.parts[2].name = "cap";
  ConnectionGraph contacts;
  contacts.part_count = 3;
  contacts.links.resize(2);
  contacts.links[0].a = 0;
  contacts.links[0].b = 1;
  contacts.links[1].a = 1;
  contacts.links[1].b = 2;
  PlanResult r;
  r.sequence.push_back(
      {PartSet::of(3, {2}), PartSet::of(3, {0, 1}), Motion::translation({0, 0, 1})});
  r.sequence.push_back({PartSet::of(3, {1}), PartSet::of(3, {0}), Motion::translation({0, 0, 1})});
  PlanReportContext context;
  std::ostringstream all;
  write_plan_text(all, a, r, context);
  EXPECT_NE(all.str().find("  2. Add cap to base and post (2 parts assembled so far), from above"),
            std::string::npos)
      << all.str();
  context.contacts = &contacts;
  std::ostringstream touched;
  write_plan_text(touched, a, r, context);
  EXPECT_NE(touched.str().find("  2. Add cap to post (2 parts assembled so far), from above"),
            std::string::npos)
      << touched.str();
}

// A product turned over on the main line: the base gets a part from below, then one from
// above: one note, naming the product and the step.
TEST(PlanWords, TurningTheProductOver) {
  Assembly a;
  a.name = "sandwich";
  a.parts.resize(3);
  a.parts[0].name = "middle";
  a.parts[1].name = "bottom";
  a.parts[2].name = "top";
  PlanResult r;
  // Disassembly: top up, then bottom down. Assembly: bottom from below, top from above.
  r.sequence.push_back(
      {PartSet::of(3, {2}), PartSet::of(3, {0, 1}), Motion::translation({0, 0, 1})});
  r.sequence.push_back({PartSet::of(3, {1}), PartSet::of(3, {0}), Motion::translation({0, 0, -1})});
  std::ostringstream out;
  write_plan_text(out, a, r, {});
  EXPECT_NE(out.str().find("  1. Add bottom to middle (1 part assembled so far), from below "
                           "(translation along +z).\n"
                           "  Turn the product over: step 2 comes from above.\n"
                           "  2. Add top to middle and bottom (2 parts assembled so far), from "
                           "above (translation along -z).\n"),
            std::string::npos)
      << out.str();
  // With +x up both steps are level: no note.
  PlanReportContext x_up;
  x_up.up = UpAxis::plus_x;
  std::ostringstream level;
  write_plan_text(level, a, r, x_up);
  EXPECT_EQ(level.str().find("Turn"), std::string::npos) << level.str();
}

}  // namespace
}  // namespace grasp
