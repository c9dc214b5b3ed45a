// USEFUL-DIRECTIONS (thesis §3.4.1).
#include "grasp/motion/useful_directions.h"

#include <gtest/gtest.h>

#include "contact/contact_test_util.h"
#include "grasp/io/load.h"

namespace grasp {
namespace {

using test::make_box;

bool has(const std::vector<Vec3>& ds, const Vec3& d) {
  return std::any_of(ds.begin(), ds.end(), [&](const Vec3& u) { return u.dot(d) > 1 - 1e-9; });
}

void expect_unit_distinct_in_cone(const std::vector<Vec3>& ds, const TranslationCone& t) {
  for (std::size_t i = 0; i < ds.size(); ++i) {
    EXPECT_NEAR(ds[i].norm(), 1.0, 1e-12);
    EXPECT_TRUE(t.contains(ds[i], 1e-9));
    for (std::size_t j = 0; j < i; ++j) EXPECT_LT(ds[i].dot(ds[j]), 1 - 1e-6);
  }
}

TEST(UsefulDirections, HalfSpaceGivesItsNormalAndTheFourInPlaneAxes) {
  const ConnectionGraph g = test::graph_of({make_box("slab", {-2, -2, -1}, {3, 3, 0}),
                                            make_box("cube", {0, 0, 0}, {1, 1, 1})});
  const PartSet s = PartSet::of(2, {1});
  const TranslationCone t = translational_freedom(g, s);
  const std::vector<Vec3> ds = useful_directions(g, s, t);
  ASSERT_EQ(ds.size(), 5U);
  EXPECT_TRUE(ds[0].isApprox(Vec3::UnitZ()));  // the normal into the half-space comes first
  for (const Vec3& e : std::vector<Vec3>{Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY()}) {
    EXPECT_TRUE(has(ds, e));
  }
  expect_unit_distinct_in_cone(ds, t);
  EXPECT_EQ(useful_directions(g, s, t), ds);  // deterministic
}

TEST(UsefulDirections, CornerGivesCentreAndEdges) {
  const ConnectionGraph g = test::graph_of({make_box("floor", {-1, -1, -1}, {3, 3, 0}),
                                            make_box("wall_x", {-1, 0, 0}, {0, 3, 3}),
                                            make_box("wall_y", {0, -1, 0}, {3, 0, 3}),
                                            make_box("cube", {0, 0, 0}, {1, 1, 1})});
  const PartSet s = PartSet::of(4, {3});
  const std::vector<Vec3> ds = useful_directions(g, s, translational_freedom(g, s));
  // The thesis' cone edges first (the three axes, in cddlib's order), then the centre.
  ASSERT_EQ(ds.size(), 4U);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(has({ds[0], ds[1], ds[2]}, Vec3::Unit(k))) << k;
  EXPECT_TRUE(ds[3].isApprox(Vec3(1, 1, 1).normalized()));
}

TEST(UsefulDirections, CrateCargoGivesUpLeftAndBetween) {
  const Assembly a = load_assembly(GRASP_DATA_DIR "/assemblies/crate.grasp.json").assembly;
  const ConnectionGraph g = complete_assembly(a);
  const PartSet s = PartSet::of(static_cast<int>(a.parts.size()), {a.find_part("cargo")});
  const TranslationCone t = translational_freedom(g, s);
  const std::vector<Vec3> ds = useful_directions(g, s, t);
  // Every axis direction in the cone {y = 0, z ≥ 0, x ≤ 0} (the requirement) — its two
  // edges — then the central direction.
  ASSERT_EQ(ds.size(), 3U);
  EXPECT_TRUE(has({ds[0], ds[1]}, Vec3::UnitZ()));
  EXPECT_TRUE(has({ds[0], ds[1]}, -Vec3::UnitX()));
  EXPECT_TRUE(ds[2].isApprox(Vec3(-1, 0, 1).normalized()));
  expect_unit_distinct_in_cone(ds, t);
}

// A disc resting on a plate (a half-space) whose contact hull is a tilted polygon plus one edge
// along x: after the normal, the axis-parallel edge directions come before the tilted ones.
TEST(UsefulDirections, AxisParallelEdgesFirst) {
  const TranslationCone half = translational_freedom({Vec3::UnitZ()});
  const std::vector<Vec3> edges = {Vec3(1, 0.087, 0), Vec3(0.5, 0.866, 0), Vec3(1, 0, 0)};
  const std::vector<Vec3> ds = useful_directions(half, edges);
  ASSERT_GE(ds.size(), 3U);
  EXPECT_TRUE(ds[0].isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(ds[1].isApprox(Vec3::UnitX()));
  EXPECT_TRUE(ds[2].isApprox(-Vec3::UnitX()));
}

TEST(UsefulDirections, LineGivesBothWaysAndFullGivesTheAxes) {
  TranslationCone line = translational_freedom({Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(),
                                                -Vec3::UnitY()});
  const std::vector<Vec3> ds = useful_directions(line, {});
  ASSERT_EQ(ds.size(), 2U);
  EXPECT_TRUE(has(ds, Vec3::UnitZ()));
  EXPECT_TRUE(has(ds, -Vec3::UnitZ()));
  EXPECT_EQ(useful_directions(translational_freedom(std::vector<Vec3>{}), {}).size(), 6U);
  EXPECT_TRUE(useful_directions(translational_freedom({Vec3::UnitX(), -Vec3::UnitX(),
                                                       Vec3::UnitY(), -Vec3::UnitY(),
                                                       Vec3::UnitZ(), -Vec3::UnitZ()}),
                                {})
                  .empty());
}

}  // namespace
}  // namespace grasp
