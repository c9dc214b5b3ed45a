// The plan in words of two bundled products, line by line, against text written by hand from
// their geometry (data/assemblies/*.grasp.json). The sequence itself is the planner's (its
// AND/OR graph is pinned by tests/plan/fixtures_test.cpp); what is checked here is what the
// words say about it: which parts of the still side each step touches (the links below, worked
// out from the CSG shapes), how many parts are assembled so far, which subassemblies are made
// separately and their names, the side each step comes from with +z up, the notes to turn a
// workpiece over, and numbers rounded for people.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "grasp/report/plan_report.h"
#include "support/reduced.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

using grasp::test::kReduced;  // support/reduced.h

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

struct Words {
  std::vector<std::string> lines;
  std::string text;
};

Words plan_words(const std::string& example, GraphMode mode) {
  const Assembly a = load_assembly(fs::path(GRASP_DATA_DIR) / "assemblies" / example).assembly;
  const AssemblyAnalysis an = analyse_assembly(a, {});
  PlanRequest rq;
  rq.graph = mode;
  const PlanResult r = plan(a, an.graph, rq);
  PlanReportContext context;
  context.contacts = &an.graph;
  std::ostringstream out;
  write_plan_text(out, a, r, context);
  return {lines_of(out.str()), out.str()};
}

// Every line but the last (the graph's size and the time, which varies), then the last one's
// beginning.
void expect_words(const Words& got, const std::vector<std::string>& want,
                  const std::string& summary_start) {
  ASSERT_EQ(got.lines.size(), want.size() + 1) << got.text;
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(got.lines[i], want[i]) << "line " << i;
  EXPECT_EQ(got.lines.back().rfind(summary_start, 0), 0U) << got.lines.back();
  EXPECT_EQ(got.lines.back().back(), '.');
  EXPECT_TRUE(got.lines.back().ends_with(" ms.") || got.lines.back().ends_with(" s."));
}

// The doorbell's 31 links, from its CSG shapes (z up, mm; cylinders along z):
//   base plate (slab z -10..0) holds in blind holes the shanks of core 1 (0, 0), core 2
//   (30, 0), the gong post's stud (-102, 30), the bracket screw (82, 0), the case screw
//   (10, 38) and terminals 1 and 2 (85, ∓35); the yoke, the gong post's column and the
//   terminals' heads stand on its top face; the armature bracket's foot fills one pocket
//   (60..90 × -10..10), the battery case another: 10 links.
//   yoke (z 0..6): bobbins 1, 2 stand on it (z = 6), cores 1, 2 pass through it: 4 links.
//   bobbin i – core i: the core's shank in the bore, its head on the top flange (z = 46): 2.
//   armature bracket – bracket screw (head on the foot, z = 6, shank through), – armature
//   spring (in the 1 mm recess on the column's top, z 50..51), – spring screw (shank in the
//   threaded hole at (65, 0)): 3. The armature (z 51..54) lies on the spring, not on the
//   bracket (the recess is wider than the armature), and 1 mm above the cores' heads.
//   armature spring – spring screw, – armature; armature – spring screw (shank through, head
//   on top), – hammer (shank in the hole at (-40, 0), head on top): 4.
//   gong post – gong (stud through the gong's crown, crown on the column's top, z = 72),
//   – gong nut (on the stud); gong – gong nut (nut on the crown, z = 75): 3. The hammer's
//   head (r 6 at (-40, 0)) is 1.2 mm outside the gong (r 30 at (-62, 30)).
//   battery case – case screw (head in the counterbore, shank through the floor), – battery
//   (filling the cavity); case screw – battery (the head's top is the cavity floor, z = 3): 3.
//   terminal i – terminal nut i (on the shank; the head's top z = 6 is 2 mm below the nut): 2.
// Threads (the file's): cores pitch 1, bracket screw, spring screw, hammer and terminals 0.8,
// gong post into the base 1.25, gong nut 0.5, case screw 0.7; every axis is vertical, so a
// twist's axis point is where the axis meets z = 0.

// --graph one: the first complete tree in the search order, which joins subassemblies.
TEST(PlanWordsExamples, DoorbellFirstTree) {
  if (kReduced) GTEST_SKIP() << "the doorbell is slow in the unoptimised build; checked in Release";
  const std::vector<std::string> want = {
      "Assembly sequence for doorbell (22 parts, 21 steps):",
      "  Subassembly A, made separately: terminal 2 and terminal nut 2.",
      "  1. Screw terminal nut 2 into terminal 2 (subassembly A, 1 part so far), from above "
      "(twist about z through (85, 35, 0), pitch 0.8).",
      "  2. Screw subassembly A into base plate (1 part assembled so far), from above (twist "
      "about z through (85, 35, 0), pitch 0.8).",
      "  Subassembly B, made separately: terminal 1 and terminal nut 1.",
      "  3. Screw terminal nut 1 into terminal 1 (subassembly B, 1 part so far), from above "
      "(twist about z through (85, -35, 0), pitch 0.8).",
      "  4. Screw subassembly B into base plate (3 parts assembled so far), from above (twist "
      "about z through (85, -35, 0), pitch 0.8).",
      "  5. Add battery case to base plate (5 parts assembled so far), from above (translation "
      "along -z).",
      "  6. Screw case screw into base plate and battery case (6 parts assembled so far), from "
      "above (twist about z through (10, 38, 0), pitch 0.7).",
      "  7. Add battery to battery case and case screw (7 parts assembled so far), from above "
      "(translation along -z).",
      // The gong, nut and post are put together upside down first: the nut on the gong's
      // crown from above, then the post screwed into the nut from below — a turn.
      "  Subassembly C, made separately: gong post, gong and gong nut.",
      "  8. Add gong nut to gong (subassembly C, 1 part so far), from above (translation along "
      "-z).",
      "  Turn subassembly C over: step 9 comes from below.",
      "  9. Screw gong post into gong and gong nut (subassembly C, 2 parts so far), from below "
      "(twist about z through (-62, 30, 0), pitch 0.5).",
      "  10. Screw subassembly C into base plate (8 parts assembled so far), from above (twist "
      "about z through (-102, 30, 0), pitch 1.25).",
      "  11. Add yoke to base plate (11 parts assembled so far), from above (translation along "
      "-z).",
      "  Subassembly D, made separately: bobbin 2 and core 2.",
      "  12. Add core 2 to bobbin 2 (subassembly D, 1 part so far), from above (translation "
      "along -z).",
      "  13. Screw subassembly D into base plate and yoke (12 parts assembled so far), from "
      "above (twist about z through (30, 0, 0), pitch 1).",
      "  Subassembly E, made separately: bobbin 1 and core 1.",
      "  14. Add core 1 to bobbin 1 (subassembly E, 1 part so far), from above (translation "
      "along -z).",
      "  15. Screw subassembly E into base plate and yoke (14 parts assembled so far), from "
      "above (twist about z through (0, 0, 0), pitch 1).",
      // Subassembly F holds G: both are announced when F's first step comes, F first.
      "  Subassembly F, made separately: armature bracket, armature spring, armature, spring "
      "screw and hammer.",
      "  16. Add armature spring to armature bracket (subassembly F, 1 part so far), from above "
      "(translation along -z).",
      "  Subassembly G, made separately: armature, spring screw and hammer.",
      "  17. Screw hammer into armature (subassembly G, 1 part so far), from above (twist about "
      "z through (-40, 0, 0), pitch 0.8).",
      // The spring screw's thread is in the bracket: into the armature alone it slides.
      "  18. Add spring screw to armature (subassembly G, 2 parts so far), from above "
      "(translation along -z).",
      "  19. Screw subassembly G into armature bracket and armature spring (subassembly F, 2 "
      "parts so far), from above (twist about z through (65, 0, 0), pitch 0.8).",
      "  20. Add subassembly F to base plate (16 parts assembled so far), from above "
      "(translation along -z).",
      "  21. Screw bracket screw into base plate and armature bracket (21 parts assembled so "
      "far), from above (twist about z through (82, 0, 0), pitch 0.8).",
      // One tree, so every preference gives it. Turns: subassembly C's one. Subassembly
      // operations (both sides of several parts): steps 4, 10, 13, 15, 19, 20. Depth: the
      // still sides of steps 21, 20, 15, 13, 11, 10, 7, 6, 5, 4, 2 nest 11 deep, and step 2's
      // moving side (subassembly A) has one step more: 12.
      "Chosen for fewest reorientations (--prefer reorientations): 1 reorientation, 6 "
      "subassembly operations, depth 12.",
  };
  expect_words(plan_words("doorbell.grasp.json", GraphMode::one), want,
               "AND/OR graph: 43 nodes, 21 AND-arcs, 1 AND-tree. 79 SEPARABLE calls, ");
}

// The whole graph (the default): the tree of fewest reorientations.
TEST(PlanWordsExamples, DoorbellFewestReorientations) {
  if (kReduced) GTEST_SKIP() << "the full doorbell graph is slow in the unoptimised build";
  const std::vector<std::string> want = {
      "Assembly sequence for doorbell (22 parts, 21 steps):",
      // Every tree of no turn and no subassembly operation costs the same; ties go to the
      // arc that adds one part, so the parts come one at a time onto the base plate.
      "  1. Add yoke to base plate (1 part assembled so far), from above (translation along "
      "-z).",
      "  2. Add bobbin 1 to yoke (2 parts assembled so far), from above (translation along -z).",
      "  3. Add bobbin 2 to yoke (3 parts assembled so far), from above (translation along -z).",
      "  4. Screw core 1 into base plate, yoke and bobbin 1 (4 parts assembled so far), from "
      "above (twist about z through (0, 0, 0), pitch 1).",
      "  5. Screw core 2 into base plate, yoke and bobbin 2 (5 parts assembled so far), from "
      "above (twist about z through (30, 0, 0), pitch 1).",
      "  6. Add armature bracket to base plate (6 parts assembled so far), from above "
      "(translation along -z).",
      "  7. Screw bracket screw into base plate and armature bracket (7 parts assembled so far), "
      "from above (twist about z through (82, 0, 0), pitch 0.8).",
      "  8. Add armature spring to armature bracket (8 parts assembled so far), from above "
      "(translation along -z).",
      "  9. Add armature to armature spring (9 parts assembled so far), from above (translation "
      "along -z).",
      "  10. Screw spring screw into armature bracket, armature spring and armature (10 parts "
      "assembled so far), from above (twist about z through (65, 0, 0), pitch 0.8).",
      "  11. Screw hammer into armature (11 parts assembled so far), from above (twist about z "
      "through (-40, 0, 0), pitch 0.8).",
      "  12. Screw gong post into base plate (12 parts assembled so far), from above (twist "
      "about z through (-102, 30, 0), pitch 1.25).",
      "  13. Add gong to gong post (13 parts assembled so far), from above (translation along "
      "-z).",
      "  14. Screw gong nut into gong post and gong (14 parts assembled so far), from above "
      "(twist about z through (-62, 30, 0), pitch 0.5).",
      "  15. Add battery case to base plate (15 parts assembled so far), from above "
      "(translation along -z).",
      "  16. Screw case screw into base plate and battery case (16 parts assembled so far), "
      "from above (twist about z through (10, 38, 0), pitch 0.7).",
      "  17. Add battery to battery case and case screw (17 parts assembled so far), from above "
      "(translation along -z).",
      "  18. Screw terminal 1 into base plate (18 parts assembled so far), from above (twist "
      "about z through (85, -35, 0), pitch 0.8).",
      "  19. Screw terminal nut 1 into terminal 1 (19 parts assembled so far), from above "
      "(twist about z through (85, -35, 0), pitch 0.8).",
      "  20. Screw terminal 2 into base plate (20 parts assembled so far), from above (twist "
      "about z through (85, 35, 0), pitch 0.8).",
      "  21. Screw terminal nut 2 into terminal 2 (21 parts assembled so far), from above "
      "(twist about z through (85, 35, 0), pitch 0.8).",
      // No turn, no subassembly: each step adds one part, so the depth is the number of steps.
      "Chosen for fewest reorientations (--prefer reorientations): 0 reorientations, 0 "
      "subassembly operations, depth 21.",
  };
  expect_words(plan_words("doorbell.grasp.json", GraphMode::full), want,
               "AND/OR graph: 8397 nodes, 63364 AND-arcs, 92827622706752 AND-trees. ");
}

// The friction tester's 67 links, from its CSG shapes (z up, mm):
//   main parts: the rails' stems stand on the base plate (z = 20) and run in the carriage's
//   T-slots (2 links each); the sample plate lies on the carriage (z = 60), the clamp plate on
//   the sample plate (z = 66); the load arm (r 8 along x at z = 100, x -98..150) lies in both
//   bearing blocks' bores, its probe (r 5 at (-90, 0)) rests on the sample through the clamp's
//   window, its end bears on the force sensor block's face x = 150; the bearing blocks stand on
//   the base plate; the sensor block is against the end plate (x = 200), which is against the
//   base plate's end face, as the motor mount plate is at x = -200: 15 links. The rails stop
//   1 mm short of both end plates; the carriage floats 5 mm above the base plate.
//   screws: each rail screw's head in its rail's counterbore, shank into the base plate (16);
//   each bearing block screw's head on its block's foot, shank into the base plate (8); each
//   clamp screw's head on the clamp plate, shank through the sample plate into the carriage
//   (12); each end plate screw's head on the end plate (x = 215), shank into the base plate (8);
//   each sensor screw's head on the end plate, shank into the sensor block (4); each motor
//   mount screw's head on the motor mount plate (x = -215), shank into the base plate (4).
// Every thread has pitch 1. Twists' axis points are where the axis meets z = 0 (vertical
// screws) or x = 0 (horizontal ones); 3 significant digits make -132.5 read -133.
TEST(PlanWordsExamples, FrictionTesterFirstTree) {
  if (kReduced) GTEST_SKIP() << "the friction tester takes minutes in the unoptimised build";
  const std::vector<std::string> want = {
      "Assembly sequence for friction-tester (36 parts, 35 steps):",
      "  Subassembly A, made separately: motor mount plate and motor mount screw 2.",
      // The screw's thread is in the base plate: into the motor mount plate it slides.
      "  1. Add motor mount screw 2 to motor mount plate (subassembly A, 1 part so far), from "
      "the left (-x) (translation along +x).",
      "  2. Screw subassembly A into base plate (1 part assembled so far), from the left (-x) "
      "(twist about x through (0, 50, 10), pitch 1).",
      "  3. Screw motor mount screw 1 into base plate and motor mount plate (3 parts assembled "
      "so far), from the left (-x) (twist about x through (0, -50, 10), pitch 1).",
      "  Subassembly B, made separately: force sensor block, end plate, sensor screw 1 and "
      "sensor screw 2.",
      "  4. Add sensor screw 2 to end plate (subassembly B, 1 part so far), from the right (+x) "
      "(translation along -x).",
      "  5. Screw force sensor block into end plate and sensor screw 2 (subassembly B, 2 parts "
      "so far), from the left (-x) (twist about x through (0, 0, 112), pitch 1).",
      "  6. Screw sensor screw 1 into force sensor block and end plate (subassembly B, 3 parts "
      "so far), from the right (+x) (twist about x through (0, 0, 88), pitch 1).",
      "  7. Add subassembly B to base plate (4 parts assembled so far), from the right (+x) "
      "(translation along -x).",
      "  8. Screw end plate screw 4 into base plate and end plate (8 parts assembled so far), "
      "from the right (+x) (twist about x through (0, 85, 10), pitch 1).",
      "  9. Screw end plate screw 3 into base plate and end plate (9 parts assembled so far), "
      "from the right (+x) (twist about x through (0, 35, 10), pitch 1).",
      "  10. Screw end plate screw 2 into base plate and end plate (10 parts assembled so far), "
      "from the right (+x) (twist about x through (0, -35, 10), pitch 1).",
      "  11. Screw end plate screw 1 into base plate and end plate (11 parts assembled so far), "
      "from the right (+x) (twist about x through (0, -85, 10), pitch 1).",
      // The carriage side is made apart, nested three deep: C holds D, which holds E.
      "  Subassembly C, made separately: front rail, rear rail, carriage, sample plate, clamp "
      "plate, load arm, bearing block 1, bearing block 2, clamp screw 1, clamp screw 2, clamp "
      "screw 3 and clamp screw 4.",
      "  Subassembly D, made separately: sample plate, clamp plate and clamp screw 4.",
      "  Subassembly E, made separately: clamp plate and clamp screw 4.",
      "  12. Add clamp screw 4 to clamp plate (subassembly E, 1 part so far), from above "
      "(translation along -z).",
      "  13. Add subassembly E to sample plate (subassembly D, 1 part so far), from above "
      "(translation along -z).",
      "  14. Screw subassembly D into carriage (subassembly C, 1 part so far), from above "
      "(twist about z through (-47.5, 42.5, 0), pitch 1).",
      "  15. Screw clamp screw 3 into carriage, sample plate and clamp plate (subassembly C, 4 "
      "parts so far), from above (twist about z through (-47.5, -42.5, 0), pitch 1).",
      "  16. Screw clamp screw 2 into carriage, sample plate and clamp plate (subassembly C, 5 "
      "parts so far), from above (twist about z through (-133, 42.5, 0), pitch 1).",
      "  17. Screw clamp screw 1 into carriage, sample plate and clamp plate (subassembly C, 6 "
      "parts so far), from above (twist about z through (-133, -42.5, 0), pitch 1).",
      "  Subassembly F, made separately: load arm, bearing block 1 and bearing block 2.",
      "  18. Add load arm to bearing block 1 (subassembly F, 1 part so far), from the left (-x) "
      "(translation along +x).",
      "  19. Add bearing block 2 to load arm (subassembly F, 2 parts so far), from the right "
      "(+x) (translation along -x).",
      // Only the probe touches subassembly C so far: the bearing blocks meet the base later.
      "  20. Add subassembly F to sample plate (subassembly C, 7 parts so far), from above "
      "(translation along -z).",
      "  21. Add front rail to carriage (subassembly C, 10 parts so far), from the left (-x) "
      "(translation along +x).",
      "  22. Add rear rail to carriage (subassembly C, 11 parts so far), from the left (-x) "
      "(translation along +x).",
      // Rails and bearing blocks onto the base plate, the load arm's end onto the sensor.
      "  23. Add subassembly C to base plate and force sensor block (12 parts assembled so far), "
      "from above (translation along -z).",
      "  24. Screw bearing block 2 screw 2 into base plate and bearing block 2 (24 parts "
      "assembled so far), from above (twist about z through (125, 30, 0), pitch 1).",
      "  25. Screw bearing block 2 screw 1 into base plate and bearing block 2 (25 parts "
      "assembled so far), from above (twist about z through (125, -30, 0), pitch 1).",
      "  26. Screw bearing block 1 screw 2 into base plate and bearing block 1 (26 parts "
      "assembled so far), from above (twist about z through (55, 30, 0), pitch 1).",
      "  27. Screw bearing block 1 screw 1 into base plate and bearing block 1 (27 parts "
      "assembled so far), from above (twist about z through (55, -30, 0), pitch 1).",
      "  28. Screw rear rail screw 4 into base plate and rear rail (28 parts assembled so far), "
      "from above (twist about z through (180, 60, 0), pitch 1).",
      "  29. Screw rear rail screw 3 into base plate and rear rail (29 parts assembled so far), "
      "from above (twist about z through (90, 60, 0), pitch 1).",
      "  30. Screw rear rail screw 2 into base plate and rear rail (30 parts assembled so far), "
      "from above (twist about z through (0, 60, 0), pitch 1).",
      "  31. Screw rear rail screw 1 into base plate and rear rail (31 parts assembled so far), "
      "from above (twist about z through (-180, 60, 0), pitch 1).",
      "  32. Screw front rail screw 4 into base plate and front rail (32 parts assembled so "
      "far), from above (twist about z through (180, -60, 0), pitch 1).",
      "  33. Screw front rail screw 3 into base plate and front rail (33 parts assembled so "
      "far), from above (twist about z through (90, -60, 0), pitch 1).",
      "  34. Screw front rail screw 2 into base plate and front rail (34 parts assembled so "
      "far), from above (twist about z through (0, -60, 0), pitch 1).",
      "  35. Screw front rail screw 1 into base plate and front rail (35 parts assembled so "
      "far), from above (twist about z through (-180, -60, 0), pitch 1).",
      // No workpiece goes from above to below or back (the x steps are level). Subassembly
      // operations: steps 7, 20 and 23 (13 and 14 put two or three parts onto one). Depth:
      // steps 35..24, 23, 11..7, 3, 2 nest 20 deep, step 2's moving side adds 1 (21); below
      // step 23 (the 13th) subassembly C's still sides 22, 21, 20, 17..14 reach 20, and D, E
      // add one each: 22.
      "Chosen for fewest reorientations (--prefer reorientations): 0 reorientations, 3 "
      "subassembly operations, depth 22.",
  };
  expect_words(plan_words("friction-tester.grasp.json", GraphMode::one), want,
               "AND/OR graph: 71 nodes, 35 AND-arcs, 1 AND-tree. ");
}

}  // namespace
}  // namespace grasp
