// The bearing examples (data/assemblies/bearing*.grasp.json and their STEP twins,
// tools/models/gen_bearing.py). Facts from the generator's numbers: 8 balls of radius 3 on the
// pitch circle of radius 16; both rings' grooves are tori of centre circle 16 and tube 3, the
// balls' own radius, so every ball lies in both grooves conformally. The inner ring (r ≤ 14)
// covers the tube where 16 + 3 cos φ ≤ 14, φ in [131.8°, 228.2°]: 7 samples every 15°; the outer
// ring (r ≥ 18) where cos φ ≥ 2/3, |φ| ≤ 48.2°: 7 samples, of which the angular variant, whose
// outer ring has no shoulder above z = 0, keeps the 4 at φ ≤ 0. The balls are 2·16·sin(22.5°) −
// 6 ≈ 6.2 apart and the rings 4 apart: the links are exactly ball–inner and ball–outer.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "support/reduced.h"

namespace grasp {
namespace {

// Sanitizer and unoptimised builds run the interference check on the balls' fine meshes some
// hundred times slower: there the links come from the contacts alone and the STEP twins are
// left to Release (tests/io/step_export_test.cpp compares their links in every build).
using grasp::test::kReduced;  // support/reduced.h

Assembly bearing(const std::string& file) {
  return load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/" + file).assembly;
}

void expect_links(const std::string& file, std::size_t outer_points) {
  SCOPED_TRACE(file);
  const Assembly a = bearing(file);
  ASSERT_EQ(a.parts.size(), 10u);
  const int inner = a.find_part("inner ring"), outer = a.find_part("outer ring");
  AssemblyAnalysis an;
  if (kReduced) {
    an.graph = complete_assembly(a);
  } else {
    an = analyse_assembly(a, {});
    EXPECT_TRUE(an.interferences.empty());
  }
  EXPECT_EQ(an.graph.links.size(), 16u);
  for (int b = 0; b < 10; ++b) {
    if (b == inner || b == outer) continue;
    for (const auto& [ring, points] : {std::pair{inner, std::size_t{7}}, {outer, outer_points}}) {
      const Link* l = an.graph.find(ring, b);
      ASSERT_NE(l, nullptr) << a.parts[b].name << " / " << a.parts[ring].name;
      ASSERT_EQ(l->contacts.size(), 1u);
      const Contact& c = l->contacts[0];
      EXPECT_EQ(c.type, ContactType::curved);
      EXPECT_EQ(c.points.size(), points) << a.parts[b].name << " / " << a.parts[ring].name;
      // Every sample is on the ball, 3 from its centre on the pitch circle.
      const Vec3 centre = a.parts[b].mesh.bounding_box().center();
      for (const Vec3& p : c.points) EXPECT_NEAR((p - centre).norm(), 3.0, 0.05);
    }
  }
  EXPECT_EQ(an.graph.find(inner, outer), nullptr);
}

TEST(Bearing, LinksAreEveryBallWithBothRings) {
  expect_links("bearing.grasp.json", 7);
  expect_links("bearing-angular.grasp.json", 4);
  if (kReduced) return;
  expect_links("bearing.step", 7);
  expect_links("bearing-angular.step", 4);
}

// Deep groove: each ball is held along the axis by both grooves and radially between the rings,
// and either ring holds the balls along the axis, so no split is locally free.
TEST(Bearing, DeepGrooveCannotBeTakenApartByTranslations) {
  for (const char* f : {"bearing.grasp.json", "bearing.step"}) {
    SCOPED_TRACE(f);
    if (kReduced && std::string(f).ends_with(".step")) continue;
    const Assembly a = bearing(f);
    PlanRequest rq;
    rq.graph = GraphMode::one;
    const PlanResult r = plan(a, complete_assembly(a), rq);
    EXPECT_EQ(r.status, ExpandStatus::no_sequence);
    EXPECT_TRUE(r.sequence.empty());
    EXPECT_NE(r.reason.find("locally fixed"), std::string::npos) << r.reason;
  }
}

// The angular-contact bearing's plan, its axis along `axis`: 8! AND-trees, 9 steps, and the outer
// ring leaves first, along −axis relative to the rest.
void expect_outer_ring_first(const Assembly& a, const Vec3& axis) {
  const int outer = a.find_part("outer ring");
  const PlanResult r = plan(a, complete_assembly(a), PlanRequest{});
  ASSERT_EQ(r.status, ExpandStatus::complete) << r.reason;
  EXPECT_EQ(r.graph.tree_count_string(), "40320");
  ASSERT_EQ(r.sequence.size(), 9u);
  const Operation& first = r.sequence.front();
  ASSERT_EQ(first.motion.type, MotionType::translation);
  const bool ring_moves = first.moving.size() == 1 && first.moving.contains(outer);
  const bool rest_moves = first.still.size() == 1 && first.still.contains(outer);
  ASSERT_TRUE(ring_moves || rest_moves);
  EXPECT_NEAR((ring_moves ? 1.0 : -1.0) * first.motion.direction.normalized().dot(axis), -1.0,
              1e-6);
}

// Angular contact: the outer ring comes off first, downwards (nothing else is free: a ball is
// trapped radially by the outer ring, the inner ring along the axis by the balls); then the balls
// leave outwards one by one in any order: 8! AND-trees, every one starting with the outer ring.
TEST(Bearing, AngularContactComesApartOuterRingFirst) {
  expect_outer_ring_first(bearing("bearing-angular.grasp.json"), Vec3::UnitZ());
}

// The same bearing turned about its axis and then tilted (a designer's model is rarely aligned
// with the world axes): the facts do not change, but the contact normals of the balls now carry
// round-off of 1e-16 in every coordinate, and a ball's inner- and outer-ring samples lie in its
// meridian plane only up to it. Exact arithmetic on those rows as given locked the balls and the
// outer ring (no sequence); within the angular tolerance they slide (docs/tolerances.md,
// "Sliding within the angular tolerance"). Regression test for that.
TEST(Bearing, AngularContactTurnedAndTiltedComesApartTheSame) {
  Assembly a = bearing("bearing-angular.grasp.json");
  Pose pose;
  pose.rotation =
      (Eigen::AngleAxisd(0.35, Vec3::UnitX()) * Eigen::AngleAxisd(0.1745, Vec3::UnitZ()))
          .toRotationMatrix();
  for (Part& p : a.parts) {
    p.mesh.transform(pose);
    for (AnalyticFace& f : p.faces) transform(f.surface, pose);
    p.pose = pose.compose(p.pose);
  }
  expect_outer_ring_first(a, pose.rotation * Vec3::UnitZ());
}

}  // namespace
}  // namespace grasp
