// Cosmetic threads (contact/threads.h, docs/contacts.md): an M6 bolt drawn at its nominal 6 mm in
// a plate whose hole is drawn at the 5 mm tap drill overlaps it radially by 0.5 = ½ × its 1 mm
// pitch — the usual CAD drawing of a tapped hole, not an error.
#include <gtest/gtest.h>

#include <string>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/threads.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "grasp/sweep/valid_motion.h"
#include "support/files.h"

namespace grasp {
namespace {

// A 40 × 40 × 10 plate (z 0..10) with a through hole of diameter `hole`; a bolt of diameter 6
// (z 0..10) with a head of radius 5 from z = 10 to 14 standing on the plate.
Assembly bolted(double hole, const std::string& threads = "") {
  const test::TempDir dir("grasp_cosmetic_thread");
  const std::string file = dir.file("m.grasp.json", R"({"name": "m", "units": "mm", "parts": [
      {"name": "plate", "shape": {"type": "difference", "of": [
        {"type": "box", "size": [40, 40, 10], "translation": [-20, -20, 0]},
        {"type": "cylinder", "radius": )" + std::to_string(hole / 2) +
                                                         R"(, "height": 10}]}},
      {"name": "bolt", "shape": {"type": "union", "of": [
        {"type": "cylinder", "radius": 3, "height": 10},
        {"type": "cylinder", "radius": 5, "height": 4, "translation": [0, 0, 10]}]}}])" +
                                                         threads + "}");
  return load_assembly(file).assembly;
}

const Contact* threaded(const ConnectionGraph& g) {
  const Link* l = g.find(0, 1);
  if (l == nullptr) return nullptr;
  for (const Contact& c : l->contacts)
    if (c.type == ContactType::threaded) return &c;
  return nullptr;
}

TEST(CosmeticThread, TheTableKnowsTheUsualSizes) {
  const auto m6 = cosmetic_thread(6.0, 0.5, 0.01);
  ASSERT_TRUE(m6);
  EXPECT_EQ(m6->name, "M6");
  EXPECT_DOUBLE_EQ(m6->pitch, 1.0);
  // M8 coarse (1.25) drilled 6.8: overlap 0.6; M8 × 1 drilled 7: 0.5, within coarse's window too,
  // and coarse comes first.
  EXPECT_EQ(cosmetic_thread(8.0, 0.6, 0.01)->name, "M8");
  // 1/4-20 UNC: 6.35 mm, pitch 1.27; tap drill #7 (5.11 mm): overlap 0.62.
  EXPECT_EQ(cosmetic_thread(6.35, 0.62, 0.01)->name, "1/4-20 UNC");
  EXPECT_FALSE(cosmetic_thread(6.0, 0.25, 0.01));  // a quarter of the pitch: a misfit
  EXPECT_FALSE(cosmetic_thread(7.0, 0.5, 0.01));   // no 7 mm thread
}

TEST(CosmeticThread, BoltAtNominalInATapDrillHoleIsThreadedNotInterfering) {
  const Assembly a = bolted(5.0);
  const AssemblyAnalysis an = analyse_assembly(a, {});  // throws on interference
  EXPECT_TRUE(an.interferences.empty());
  const Contact* c = threaded(an.graph);
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->thread_guessed);
  EXPECT_EQ(c->thread_name, "M6");
  EXPECT_DOUBLE_EQ(c->pitch, 1.0);
  EXPECT_EQ(c->hand, Hand::right);
  EXPECT_NEAR(c->thread_overlap, 0.5, 1e-9);
  EXPECT_NEAR(c->radius, 3.0, 1e-9);
  bool warned = false;
  for (const std::string& w : an.warnings)
    warned = warned || w.find("'bolt' and 'plate' overlap by 0.5 on a 6 diameter cylinder: taken "
                              "as a cosmetic M6 thread (pitch 1") != std::string::npos;
  EXPECT_TRUE(warned);
  // The overlap is a contact region in the sweeps, which still see the plate around the bolt.
  SweepOptions so;
  so.overlaps.push_back({0, 1, c->thread_overlap});
  Sweeper sweeper(a, so);
  EXPECT_TRUE(sweeper.blocks(1, 0, Motion::translation({1, 0, 0})));
  EXPECT_TRUE(sweeper.blocks(1, 0, Motion::translation({0, 0, -1})));
  EXPECT_FALSE(sweeper.blocks(1, 0, Motion::twist({0, 0, 0}, {0, 0, 1}, 1.0)));
  // It unscrews: one step, a right-hand twist about z of pitch 1 out of the plate (+z).
  const PlanResult r = plan(a, an.graph, PlanRequest{});
  ASSERT_EQ(r.status, ExpandStatus::complete) << r.reason;
  ASSERT_EQ(r.sequence.size(), 1u);
  const Motion& m = r.sequence[0].motion;
  ASSERT_EQ(m.type, MotionType::twist) << to_string(m.type);
  EXPECT_NEAR(std::abs(m.pitch), 1.0, 1e-9);
}

TEST(CosmeticThread, OffOrAMisfitIsInterference) {
  AnalysisOptions off;
  off.contacts.guess_threads = false;
  EXPECT_THROW((void)analyse_assembly(bolted(5.0), off), Error);
  // A 5.5 hole: 0.25 of overlap, no standard M6 drilling.
  EXPECT_THROW((void)analyse_assembly(bolted(5.5), {}), Error);
}

TEST(CosmeticThread, ADeclarationWins) {
  const Assembly a =
      bolted(5.0, R"(, "threads": [{"point": [3, 0, 5], "pitch": 0.75, "hand": "left"}])");
  const AssemblyAnalysis an = analyse_assembly(a, {});
  const Contact* c = threaded(an.graph);
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->thread_guessed);
  EXPECT_DOUBLE_EQ(c->pitch, 0.75);
  EXPECT_EQ(c->hand, Hand::left);
  EXPECT_NEAR(c->thread_overlap, 0.5, 1e-9);
  EXPECT_TRUE(unused_thread_declarations(a, an.graph).empty());
  for (const std::string& w : an.warnings) EXPECT_EQ(w.find("cosmetic"), std::string::npos) << w;
}

}  // namespace
}  // namespace grasp
