// Planning through a reported interference (--allow-interference): the overlap of each reported
// pair is a contact region in the sweeps, so a pair drawn overlapping can still separate along a
// motion that does not drive it deeper into the overlap.
//
// The model (tests/data/cli/tight-peg.grasp.json), facts derived from its numbers: a 60 × 60 × 20
// block (z from −10 to 10) with a blind hole of radius 10 from the top face down to z = −5; a peg
// of radius 10.2 from z = −5 to 25 standing on the hole's floor. The peg overlaps the block by a
// ring 0.2 wide over the 15 of the hole's depth. Drawn as it is, every motion of the peg hits the
// block: up (+z), its lower end's ring under the block's top face; down, the floor; sideways,
// the walls. With the overlap as a contact region the peg leaves upwards only.
#include <gtest/gtest.h>

#include <string>

#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "grasp/sweep/valid_motion.h"

namespace grasp {
namespace {

Assembly tight_peg() {
  return load_assembly(std::string(GRASP_TEST_DATA_DIR) + "/cli/tight-peg.grasp.json")
      .assembly;
}

const Contact* interference_contact(const Link& link) {
  for (const Contact& c : link.contacts)
    if (c.type == ContactType::interference) return &c;
  return nullptr;
}

TEST(InterferencePlan, TheOverlapIsReportedAndRecordedOnTheLink) {
  const Assembly a = tight_peg();
  AnalysisOptions o;
  o.allow_interference = true;
  const AssemblyAnalysis an = analyse_assembly(a, o);
  ASSERT_EQ(an.interferences.size(), 1u);
  // 0.2 of radial overlap, seen through the meshes of both cylinders (chord heights added).
  EXPECT_GT(an.interferences[0].depth, 0.15);
  EXPECT_LT(an.interferences[0].depth, 0.3);
  const Link* link = an.graph.find(0, 1);
  ASSERT_NE(link, nullptr);
  const Contact* c = interference_contact(*link);
  ASSERT_NE(c, nullptr);
  EXPECT_DOUBLE_EQ(c->depth, an.interferences[0].depth);
  // The peg's foot on the hole's floor stays a planar contact with its constraints.
  EXPECT_EQ(link->contacts.size(), 2u);
  EXPECT_FALSE(link->constraints.empty());
  // Refused without the option, as before.
  EXPECT_THROW((void)analyse_assembly(a, {}), Error);
}

TEST(InterferencePlan, SweepsTreatTheOverlapAsAContactRegion) {
  const Assembly a = tight_peg();
  const int block = a.find_part("block"), peg = a.find_part("peg");
  const std::vector<Interference> found = find_interferences(a);
  ASSERT_EQ(found.size(), 1u);
  // As drawn: blocked in every direction (the test would pass vacuously otherwise).
  Sweeper plain(a);
  for (const Vec3& d : {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0, -1, 0)})
    EXPECT_TRUE(plain.blocks(peg, block, Motion::translation(d))) << d.transpose();
  SweepOptions so;
  so.overlaps.push_back({found[0].a, found[0].b, found[0].depth});
  Sweeper allowed(a, so);
  EXPECT_FALSE(allowed.blocks(peg, block, Motion::translation({0, 0, 1})));
  EXPECT_FALSE(allowed.blocks(block, peg, Motion::translation({0, 0, -1})));
  // Deeper into the block stays blocked: the floor, the walls.
  for (const Vec3& d : {Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 1, 1).normalized()})
    EXPECT_TRUE(allowed.blocks(peg, block, Motion::translation(d))) << d.transpose();
}

TEST(InterferencePlan, ThePegLeavesAlongItsAxis) {
  const Assembly a = tight_peg();
  AnalysisOptions o;
  o.allow_interference = true;
  const AssemblyAnalysis an = analyse_assembly(a, o);
  const PlanResult r = plan(a, an.graph, PlanRequest{});
  ASSERT_EQ(r.status, ExpandStatus::complete) << r.reason;
  ASSERT_EQ(r.sequence.size(), 1u);
  const Operation& op = r.sequence[0];
  ASSERT_EQ(op.motion.type, MotionType::translation);
  const int peg = a.find_part("peg");
  // Whichever side moves, the peg goes up relative to the block.
  const Vec3 up = op.moving.contains(peg) ? op.motion.direction : Vec3(-op.motion.direction);
  EXPECT_NEAR(up.z(), 1.0, 1e-9) << up.transpose();
}

}  // namespace
}  // namespace grasp
