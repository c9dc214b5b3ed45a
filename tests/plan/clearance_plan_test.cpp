// The clevis (data/assemblies/clevis.grasp.json, tools/models/gen_clevis.py): a product with
// clearance fits whose connection graph needs clearance links. Facts derived from the model:
// the pin (10 mm) has 0.2 mm of radial play in the lugs' and the eye's 10.4 mm bores and its
// collars stand 1 mm outside the lugs, so the pin and its collars touch nothing else — an island;
// the bolts touch only the plate (their 6.6 mm holes leave 0.3 mm, their heads float 0.5 mm above
// the counterbore floors); the eye touches the lugs' inner faces.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grasp/io/load.h"
#include "grasp/plan/planner.h"

namespace grasp {
namespace {

Assembly clevis() {
  return load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/clevis.grasp.json").assembly;
}

TEST(ClevisClearance, LinksTheIslandByItsNearestGap) {
  const Assembly a = clevis();
  const AssemblyAnalysis an = analyse_assembly(a, {});
  EXPECT_TRUE(an.interferences.empty());
  const int frame = a.find_part("frame"), pin = a.find_part("pin"), eye = a.find_part("eye");
  // Contacts: plate–frame (planar), plate–bolt × 4 (threaded), frame–eye (planar, both lug
  // faces), pin–collar × 2 (cylindrical): 8 links in two islands. The automatic clearance adds
  // one link, the smallest gap joining them: pin–frame or pin–eye, both 0.2 up to the facets.
  std::vector<const Link*> clearance;
  for (const Link& l : an.graph.links)
    if (ConnectionGraph::is_clearance(l)) clearance.push_back(&l);
  EXPECT_EQ(an.graph.links.size(), 9u);
  ASSERT_EQ(clearance.size(), 1u);
  const Link& c = *clearance[0];
  const int other = c.a == pin ? c.b : c.a;
  EXPECT_TRUE(c.a == pin || c.b == pin);
  EXPECT_TRUE(other == frame || other == eye) << a.parts[other].name;
  EXPECT_GT(c.contacts[0].gap, 0.1);
  EXPECT_LE(c.contacts[0].gap, 0.2 + 1e-9);
  EXPECT_TRUE(c.constraints.empty());
  ASSERT_NE(an.graph.find(frame, eye), nullptr);
  EXPECT_FALSE(ConnectionGraph::is_clearance(*an.graph.find(frame, eye)));
}

// With the clearance link the product plans to a full sequence: collar off, pin out along its
// axis with the other collar, eye up between the lugs, bolts unscrewed, frame off the plate.
TEST(ClevisClearance, PlansWithTheDefaultsAndNotWithoutClearance) {
  const Assembly a = clevis();
  PlanRequest rq;
  rq.graph = GraphMode::one;
  const PlanResult r = plan(a, analyse_assembly(a, {}).graph, rq);
  ASSERT_EQ(r.status, ExpandStatus::complete) << r.reason;
  ASSERT_EQ(r.sequence.size(), a.parts.size() - 1);
  // Without clearance links the root falls into the two islands and the only split between
  // them (the pin with both collars) is blocked by the lugs: no sequence, and the reason says so.
  AnalysisOptions off;
  off.contacts.clearance = 0.0;
  const PlanResult none = plan(a, analyse_assembly(a, off).graph, rq);
  EXPECT_EQ(none.status, ExpandStatus::no_sequence);
  EXPECT_NE(none.reason.find("falls into 2 islands"), std::string::npos) << none.reason;
  EXPECT_NE(none.reason.find("{pin, collar 1 and collar 2}"), std::string::npos) << none.reason;
  EXPECT_NE(none.reason.find("--clearance"), std::string::npos) << none.reason;
}

}  // namespace
}  // namespace grasp
