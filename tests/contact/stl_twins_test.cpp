// Faceted-STL twins of the bundled products (issue 11): each part's mesh, as the CAD mesher
// made it, written to a binary STL file of its own and read back as a directory of meshes, has
// to give the connection graph of the exact original: the same links, with the same contact
// types. The twin knows nothing of the exact surfaces; its cylinders come from the facets
// (fit_curved_faces). Thread declarations are copied over, since a mesh file cannot carry them.
// The bearings' twins need the tori of their grooves recognised (issue 11, item 8).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "support/files.h"
#include "support/solids.h"
#include "support/reduced.h"

namespace grasp {
namespace {

using test::binary_stl;

// Sanitizer and unoptimised builds run the interference check on the bearing balls' fine meshes
// some hundred times slower (tests/plan/bearing_test.cpp): there the bearing twins are checked
// for their links only.
using grasp::test::kReduced;  // support/reduced.h

// Per link (by part names), the sorted contact types.
std::map<std::pair<std::string, std::string>, std::vector<std::string>> links_by_name(
    const Assembly& a, const ConnectionGraph& g) {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> out;
  for (const Link& l : g.links) {
    std::string x = a.parts[l.a].name, y = a.parts[l.b].name;
    if (y < x) std::swap(x, y);
    std::vector<std::string>& types = out[{x, y}];
    for (const Contact& c : l.contacts) types.emplace_back(to_string(c.type));
    std::sort(types.begin(), types.end());
  }
  return out;
}

// The product's parts written as one binary STL file each and read back as a directory.
Assembly stl_twin(const Assembly& exact, const test::TempDir& dir) {
  std::filesystem::create_directory(dir.path() / "parts");
  for (const Part& p : exact.parts) (void)dir.file("parts/" + p.name + ".stl", binary_stl(p.mesh));
  Assembly twin = load_assembly(dir.path() / "parts").assembly;
  twin.threads = exact.threads;
  return twin;
}

Assembly product(const std::string& file) {
  return load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/" + file).assembly;
}

class StlTwin : public testing::TestWithParam<const char*> {};

TEST_P(StlTwin, SameLinksAndContactTypesAsTheOriginal) {
  const Assembly exact = product(GetParam());
  test::TempDir dir("grasp_stl_twin");
  const Assembly twin = stl_twin(exact, dir);
  ASSERT_EQ(twin.parts.size(), exact.parts.size());
  ContactOptions o;
  o.clearance = 0.0;
  const ConnectionGraph ge = complete_assembly(exact, o);
  const ConnectionGraph gt = complete_assembly(twin, o);
  EXPECT_EQ(links_by_name(twin, gt), links_by_name(exact, ge));
  // Sanitizers: the interference check of the original products only (the others' fine meshes
  // make it slow there; Release checks them all).
  const std::string file = GetParam();
  const bool original = file == "simple.grasp.json" || file == "crate.grasp.json" ||
                        file == "clevis.grasp.json" || file == "doorbell.grasp.json" ||
                        file == "friction-tester.grasp.json" ||
                        file == "transmission-11.grasp.json";
  if (kReduced && !original) return;
  EXPECT_TRUE(find_interferences(twin).empty());
}

// The bearings' twins against the facts of tests/plan/bearing_test.cpp, derived by hand from the
// generator's numbers: each ring's groove is one torus of centre circle 16 and tube 3 about the
// z axis, each ball one whole sphere of radius 3 on the pitch circle; every ball touches the
// inner ring at the 7 samples every 15° of φ in [131.8°, 228.2°] and the outer ring at the 7 of
// |φ| ≤ 48.2° (the angular variant: the 4 of them at φ ≤ 0), all 3 from the ball's centre;
// nothing else touches.
void expect_bearing_twin(const char* file, std::size_t outer_points) {
  SCOPED_TRACE(file);
  test::TempDir dir("grasp_stl_twin");
  const Assembly twin = stl_twin(product(file), dir);
  ASSERT_EQ(twin.parts.size(), 10u);
  const int inner = twin.find_part("inner ring"), outer = twin.find_part("outer ring");
  ASSERT_GE(inner, 0);
  ASSERT_GE(outer, 0);
  for (const int ring : {inner, outer}) {
    int tori = 0;
    for (const AnalyticFace& f : twin.parts[ring].faces) {
      const auto* t = std::get_if<ToroidalSurface>(&f.surface);
      if (t == nullptr) continue;
      ++tori;
      EXPECT_TRUE(f.from_facets);
      EXPECT_FALSE(t->convex);
      EXPECT_TRUE(t->angles.full());
      // Binary STL rounds the coordinates (at most 24 from the origin) to float: a fit error
      // of a few 1e-6, and the parameters known to about that.
      EXPECT_GT(f.fit_error, 0.0);
      EXPECT_LT(f.fit_error, 1e-5);
      EXPECT_NEAR(t->major_radius, 16.0, 1e-5);
      EXPECT_NEAR(t->minor_radius, 3.0, 1e-5);
      EXPECT_NEAR(t->center.norm(), 0.0, 1e-5);
      EXPECT_NEAR(std::abs(t->axis.z()), 1.0, 1e-9);
    }
    EXPECT_EQ(tori, 1) << twin.parts[ring].name;
  }
  ContactOptions o;
  o.clearance = 0.0;
  const ConnectionGraph g = complete_assembly(twin, o);
  EXPECT_EQ(g.links.size(), 16u);
  EXPECT_EQ(g.find(inner, outer), nullptr);
  for (int b = 0; b < 10; ++b) {
    if (b == inner || b == outer) continue;
    const Part& ball = twin.parts[b];
    ASSERT_EQ(ball.faces.size(), 1u) << ball.name;
    const auto* s = std::get_if<SphericalSurface>(&ball.faces[0].surface);
    ASSERT_NE(s, nullptr) << ball.name;
    EXPECT_TRUE(s->full);
    EXPECT_NEAR(s->radius, 3.0, 1e-5);
    EXPECT_NEAR(std::hypot(s->center.x(), s->center.y()), 16.0, 1e-5);
    EXPECT_NEAR(s->center.z(), 0.0, 1e-5);
    for (const auto& [ring, points] : {std::pair{inner, std::size_t{7}}, {outer, outer_points}}) {
      const Link* l = g.find(ring, b);
      ASSERT_NE(l, nullptr) << ball.name << " / " << twin.parts[ring].name;
      ASSERT_EQ(l->contacts.size(), 1u);
      const Contact& c = l->contacts[0];
      EXPECT_EQ(c.type, ContactType::curved);
      EXPECT_EQ(c.points.size(), points) << ball.name << " / " << twin.parts[ring].name;
      for (const Vec3& p : c.points) EXPECT_NEAR((p - s->center).norm(), 3.0, 1e-5);
    }
  }
}

TEST(StlTwinBearing, GroovesAreToriAndEveryBallTouchesBothRings) {
  expect_bearing_twin("bearing.grasp.json", 7);
  if (kReduced) return;  // sanitizers: one bearing is enough (StlTwin still compares both)
  expect_bearing_twin("bearing-angular.grasp.json", 4);
}

class StlTwinPlan : public testing::TestWithParam<const char*> {};

// The twin plans like the original: the same AND/OR graph (tree count) and a sequence of the
// same length. The transmission's twin first gave 8650 AND-trees instead of 9296: its retaining
// nut's thread axis, fitted to facets, is 1e-7 off the fitted bores of the rear bearing and oil
// seal, and the output shaft could not unscrew (docs/tolerances.md, "Sliding within the angular
// tolerance", restricted motions).
TEST_P(StlTwinPlan, SameAndOrGraphAsTheOriginal) {
  const std::string file = GetParam();
  if (kReduced && (file.starts_with("doorbell") || file.starts_with("transmission")))
    GTEST_SKIP() << "Release only: the larger products' interference checks";
  const Assembly exact = product(GetParam());
  test::TempDir dir("grasp_stl_twin");
  const Assembly twin = stl_twin(exact, dir);
  const PlanResult re = plan(exact, analyse_assembly(exact, {}).graph, PlanRequest{});
  const ConnectionGraph twin_graph = analyse_assembly(twin, {}).graph;
  const PlanResult rt = plan(twin, twin_graph, PlanRequest{});
  EXPECT_EQ(rt.status, re.status);
  EXPECT_EQ(rt.graph.tree_count_string(), re.graph.tree_count_string());
  EXPECT_EQ(rt.sequence.size(), re.sequence.size());
  EXPECT_FALSE(re.sequence.empty());
  // PARTITION's candidates on the faceted twin (merged normals, snapped vertices) miss nothing
  // SEPARABLE accepts: the same graph again.
  PlanRequest by_partition;
  by_partition.method = Method::partition;
  const PlanResult rp = plan(twin, twin_graph, by_partition);
  EXPECT_EQ(rp.graph.node_count(), rt.graph.node_count());
  EXPECT_EQ(rp.graph.arc_count(), rt.graph.arc_count());
  EXPECT_EQ(rp.graph.tree_count_string(), re.graph.tree_count_string());
}

// The angular-contact bearing's twin plans like the original (8! AND-trees, 9 steps). Its
// contact normals carry the floats' error of about 1e-8, and the two rings' fitted axes are 1e-7
// apart: within the angular tolerance the balls still slide along the pitch circle's tangent and
// the outer ring off its balls (docs/tolerances.md, "Sliding within the angular tolerance");
// exact arithmetic on the rows as given locked them, and no split was free. The graphs are the
// contacts alone (StlTwin checks interference); Release only, as the other bearing plans.
TEST(StlTwinBearingPlan, AngularTwinComesApartLikeTheOriginal) {
  if (kReduced) GTEST_SKIP() << "Release only";
  const Assembly exact = product("bearing-angular.grasp.json");
  test::TempDir dir("grasp_stl_twin");
  const Assembly twin = stl_twin(exact, dir);
  const PlanResult re = plan(exact, complete_assembly(exact), PlanRequest{});
  const ConnectionGraph twin_graph = complete_assembly(twin);
  const PlanResult rt = plan(twin, twin_graph, PlanRequest{});
  ASSERT_EQ(re.status, ExpandStatus::complete) << re.reason;
  ASSERT_EQ(rt.status, ExpandStatus::complete) << rt.reason;
  EXPECT_EQ(re.graph.tree_count_string(), "40320");
  EXPECT_EQ(rt.graph.tree_count_string(), "40320");
  EXPECT_EQ(rt.sequence.size(), 9u);
  // The balls' sampled curved contacts and the rings' fitted axes under PARTITION too.
  PlanRequest by_partition;
  by_partition.method = Method::partition;
  EXPECT_EQ(plan(twin, twin_graph, by_partition).graph.tree_count_string(), "40320");
}

INSTANTIATE_TEST_SUITE_P(Products, StlTwinPlan,
                         testing::Values("simple.grasp.json", "crate.grasp.json",
                                         "clevis.grasp.json", "doorbell.grasp.json",
                                         "transmission-11.grasp.json"),
                         [](const testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           n = n.substr(0, n.find('.'));
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// Every bundled product. The model engines' twins first missed the piston's wrist pin and the
// liner's bore in the crankcase: the axis of a short hole with irregular triangles at its saddle
// ends, taken from the facet normals alone, was 6e-5 rad off and the hole 3e-4 off its pin, more
// than the fit errors allow; the axis is now refined with the rest of the fit.
INSTANTIATE_TEST_SUITE_P(Products, StlTwin,
                         testing::Values("simple.grasp.json", "crate.grasp.json",
                                         "clevis.grasp.json", "doorbell.grasp.json",
                                         "friction-tester.grasp.json", "transmission-11.grasp.json",
                                         "bearing.grasp.json", "bearing-angular.grasp.json",
                                         "doorbell-17.grasp.json", "model-engine-12.grasp.json",
                                         "model-engine-30.grasp.json", "model-engine-42.grasp.json",
                                         "transmission-21.grasp.json"),
                         [](const testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           n = n.substr(0, n.find('.'));
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace grasp
