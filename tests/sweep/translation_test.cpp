// Hand cases of VALID-MOTION along translations; expectations worked out from the geometry.
#include <gtest/gtest.h>

#include "grasp/io/load.h"
#include "grasp/sweep/valid_motion.h"
#include "support/solids.h"

namespace grasp {
namespace {

using test::make_assembly;
using test::make_box;

bool free_along(Sweeper& sweeper, int n, int moving, const Vec3& d) {
  const PartSet s = PartSet::of(n, {moving});
  return sweeper.valid_motion(s, s.complement(), Motion::translation(d)).free();
}

TEST(TranslationSweep, CubeOnSlab) {
  for (bool analytic : {true, false}) {
    Assembly a = make_assembly({make_box("slab", {-5, -5, -1}, {5, 5, 0}, analytic),
                                make_box("cube", {0, 0, 0}, {1, 1, 1}, analytic)});
    if (!analytic) a.parts = {test::as_mesh(a.parts[0]), test::as_mesh(a.parts[1])};
    Sweeper s(a);
    EXPECT_TRUE(free_along(s, 2, 1, {0, 0, 1}));
    EXPECT_TRUE(free_along(s, 2, 1, {1, 0, 0}));  // sliding on the face it rests on
    EXPECT_TRUE(free_along(s, 2, 1, {0, -1, 0}));
    EXPECT_TRUE(free_along(s, 2, 1, {1, 1, 3}));    // lifting off obliquely
    EXPECT_FALSE(free_along(s, 2, 1, {0, 0, -1}));  // into the face it touches
    EXPECT_FALSE(free_along(s, 2, 1, {1, 0, -0.01}));
    // The slab moving down leaves the cube; moving up it hits it.
    EXPECT_TRUE(free_along(s, 2, 0, {0, 0, -1}));
    EXPECT_FALSE(free_along(s, 2, 0, {0, 0, 1}));
  }
}

TEST(TranslationSweep, BlockingPairsNameMovingAndStill) {
  // Two cubes side by side on a slab, a wall to their right.
  Assembly a = make_assembly(
      {make_box("slab", {-5, -5, -1}, {5, 5, 0}), make_box("c1", {0, 0, 0}, {1, 1, 1}),
       make_box("c2", {1, 0, 0}, {2, 1, 1}), make_box("wall", {2, -5, 0}, {3, 5, 3})});
  Sweeper s(a);
  PartSet cubes(4);
  cubes.insert(1);
  cubes.insert(2);
  const SweepResult r =
      s.valid_motion(cubes, cubes.complement(), Motion::translation({1, 0, 0}));
  // c1 is blocked by nothing of T along +x except the wall (it is 1 beyond c2); c2 by the wall.
  ASSERT_EQ(r.blocking.size(), 2U);
  EXPECT_EQ(r.blocking[0], (BlockingPair{1, 3}));
  EXPECT_EQ(r.blocking[1], (BlockingPair{2, 3}));
  const SweepResult down =
      s.valid_motion(cubes, cubes.complement(), Motion::translation({0, 0, -1}));
  ASSERT_EQ(down.blocking.size(), 2U);
  EXPECT_EQ(down.blocking[0], (BlockingPair{1, 0}));
  EXPECT_EQ(down.blocking[1], (BlockingPair{2, 0}));
  EXPECT_TRUE(
      s.valid_motion(cubes, cubes.complement(), Motion::translation({0, 0, 1})).free());
}

TEST(TranslationSweep, PegInBlindHole) {
  // A block with a square blind hole [1,2]² × [1,3] and a peg filling it, sticking out to z = 4.
  Assembly a =
      make_assembly({make_box("base", {0, 0, 0}, {3, 3, 1}), make_box("w1", {0, 0, 1}, {1, 3, 3}),
                     make_box("w2", {2, 0, 1}, {3, 3, 3}), make_box("w3", {1, 0, 1}, {2, 1, 3}),
                     make_box("w4", {1, 2, 1}, {2, 3, 3}), make_box("peg", {1, 1, 1}, {2, 2, 4})});
  Sweeper s(a);
  EXPECT_TRUE(free_along(s, 6, 5, {0, 0, 1}));
  for (const Vec3& d : {Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0),
                        Vec3(0, -1, 0), Vec3(1, 1, 1), Vec3(0.1, 0, 1)})
    EXPECT_FALSE(free_along(s, 6, 5, d)) << d.transpose();
}

TEST(TranslationSweep, RoundShaftSlidesOutOfEqualHole) {
  // A faceted shaft in a faceted hole of the same radius, facets rotated against each other
  // so their chords cross by up to the chord height; the mesh deflection absorbs it.
  test::TubeSpec hole;
  hole.r_in = 3;
  hole.r_out = 8;
  hole.height = 5;
  hole.segments = 48;
  test::TubeSpec shaft;
  shaft.r_out = 3;
  shaft.height = 5;
  shaft.segments = 40;
  shaft.ref = Vec3(std::cos(0.05), std::sin(0.05), 0);
  Part plate = test::make_tube("plate", hole);
  Part rod = test::make_tube("rod", shaft);
  plate.mesh_deflection = 3 * (1 - std::cos(3.14159265358979 / 48));
  rod.mesh_deflection = 3 * (1 - std::cos(3.14159265358979 / 40));
  Assembly a = make_assembly({plate, rod});
  Sweeper s(a);
  EXPECT_TRUE(free_along(s, 2, 1, {0, 0, 1}));
  EXPECT_TRUE(free_along(s, 2, 1, {0, 0, -1}));
  EXPECT_FALSE(free_along(s, 2, 1, {1, 0, 0}));
  EXPECT_FALSE(free_along(s, 2, 1, {0, 0.2, 1}));
  // Without the deflection the crossing chords count as a collision (why the policy exists).
  Assembly bare = a;
  bare.parts[0].mesh_deflection = bare.parts[1].mesh_deflection = 0;
  Sweeper strict(bare);
  EXPECT_FALSE(free_along(strict, 2, 1, {0, 0, 1}));
}

TEST(TranslationSweep, CubeInsideClosedBoxBlockedEverywhere) {
  // A hollow box made of six walls around a cube that fills the cavity.
  Assembly a = make_assembly(
      {make_box("floor", {0, 0, 0}, {4, 4, 1}), make_box("roof", {0, 0, 3}, {4, 4, 4}),
       make_box("x0", {0, 0, 1}, {1, 4, 3}), make_box("x1", {3, 0, 1}, {4, 4, 3}),
       make_box("y0", {1, 0, 1}, {3, 1, 3}), make_box("y1", {1, 3, 1}, {3, 4, 3}),
       make_box("cube", {1.5, 1.5, 1.5}, {2.5, 2.5, 2.5})});
  Sweeper s(a);
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0) {
          EXPECT_FALSE(free_along(s, 7, 6, Vec3(x, y, z))) << x << y << z;
        }
}

class CrateSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    crate_ = load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/crate.grasp.json").assembly;
    n_ = static_cast<int>(crate_.parts.size());
    cargo_ = crate_.find_part("cargo");
    box_ = crate_.find_part("box");
    ASSERT_GE(cargo_, 0);
    ASSERT_GE(box_, 0);
  }
  Assembly crate_;
  int n_ = 0, cargo_ = -1, box_ = -1;
};

TEST_F(CrateSweep, CargoWithLidAndScrewsRemoved) {
  // The box is open at the top and at -x; the cargo rests on its floor, touches the walls at
  // y = 10, y = 50 and x = 90 (thesis fig. 1.1).
  Sweeper s(crate_);
  const PartSet moving = PartSet::of(n_, {cargo_});
  const PartSet still = PartSet::of(n_, {box_});
  const auto free = [&](const Vec3& d) {
    return s.valid_motion(moving, still, Motion::translation(d)).free();
  };
  EXPECT_TRUE(free({-1, 0, 0}));
  EXPECT_TRUE(free({0, 0, 1}));
  EXPECT_TRUE(free({-1, 0, 1}));
  EXPECT_FALSE(free({1, 0, 0}));
  EXPECT_FALSE(free({0, 0, -1}));
  EXPECT_FALSE(free({0, 1, 0}));
  EXPECT_FALSE(free({0, -1, 0}));
}

TEST_F(CrateSweep, CargoWithLidBlockedEverywhere) {
  Sweeper s(crate_);
  const PartSet moving = PartSet::of(n_, {cargo_});
  const int lid = crate_.find_part("lid");
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1),
                        Vec3(0, 0, -1), Vec3(-1, 0, 1)}) {
    const SweepResult r = s.valid_motion(moving, moving.complement(), Motion::translation(d));
    EXPECT_FALSE(r.free()) << d.transpose();
  }
  // Along +z only the lid blocks the cargo. Along -x the lid's left plate does, and so do the
  // screw heads beyond it (radius 6 about z = 5, so they reach z = 11 above the floor's top).
  const int screw1 = crate_.find_part("screw1"), screw2 = crate_.find_part("screw2");
  const SweepResult up =
      s.valid_motion(moving, moving.complement(), Motion::translation({0, 0, 1}));
  ASSERT_EQ(up.blocking.size(), 1U);
  EXPECT_EQ(up.blocking[0], (BlockingPair{cargo_, lid}));
  const SweepResult left =
      s.valid_motion(moving, moving.complement(), Motion::translation({-1, 0, 0}));
  ASSERT_EQ(left.blocking.size(), 3U);
  EXPECT_EQ(left.blocking[0], (BlockingPair{cargo_, lid}));
  EXPECT_EQ(left.blocking[1], (BlockingPair{cargo_, screw1}));
  EXPECT_EQ(left.blocking[2], (BlockingPair{cargo_, screw2}));
}

TEST(TranslationSweep, MisuseThrows) {
  Assembly a =
      make_assembly({make_box("a", {0, 0, 0}, {1, 1, 1}), make_box("b", {1, 0, 0}, {2, 1, 1})});
  Sweeper s(a);
  EXPECT_THROW((void)Motion::translation(Vec3::Zero()), Error);
  PartSet all = PartSet::all(2);
  EXPECT_THROW((void)s.valid_motion(all, all, Motion::translation({1, 0, 0})), Error);
  EXPECT_THROW((void)s.valid_motion(PartSet(3), PartSet(3), Motion::translation({1, 0, 0})),
               Error);
  EXPECT_THROW((void)s.blocks(0, 0, Motion::translation({1, 0, 0})), Error);
}

}  // namespace
}  // namespace grasp
