// Twists by rotational closure (thesis §3.4.2): screws leaving nuts, latches turning.
#include <gtest/gtest.h>

#include <cmath>

#include "grasp/io/load.h"
#include "grasp/sweep/valid_motion.h"
#include "support/solids.h"

namespace grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A nut z ∈ [0, 5] with a hole of radius 3; a screw whose shank fills the hole and whose head
// rests on the nut's top. `wing` gives the screw a bar head x ∈ [-5, 5], y ∈ [-1, 1] instead
// of a round one of radius 6.
Assembly screw_in_nut(bool wing) {
  Part nut = test::faceted_tube("nut", 3, 8, 0, 5, 48);
  Part screw = test::faceted_tube("screw", 0, 3, 0, 5, 40, 0.05);
  const Part head = wing ? test::make_box("head", {-5, -1, 5}, {5, 1, 7})
                         : test::faceted_tube("head", 0, 6, 5, 2, 40);
  screw.mesh.append(head.mesh);
  screw.mesh_deflection = std::max(screw.mesh_deflection, test::chord_sag(6, 40));
  return test::make_assembly({nut, screw});
}

const double kUnscrew = 1.0;  // 1 mm per turn, advancing toward +z

TEST(TwistSweep, ScrewUnscrewsFromNut) {
  for (bool wing : {false, true}) {
    Assembly a = screw_in_nut(wing);
    Sweeper s(a);
    EXPECT_FALSE(s.blocks(1, 0, Motion::twist({0, 0, 0}, {0, 0, 1}, kUnscrew))) << wing;
    // Screwing in drives the head into the nut.
    EXPECT_TRUE(s.blocks(1, 0, Motion::twist({0, 0, 0}, {0, 0, 1}, -kUnscrew))) << wing;
    // The same advance expressed with the reversed axis and pitch is the same motion.
    EXPECT_FALSE(s.blocks(1, 0, Motion::twist({0, 0, 0}, {0, 0, -1}, -kUnscrew))) << wing;
    // Turning in place about an axis off the screw's own sweeps the shank through the nut.
    EXPECT_TRUE(s.blocks(1, 0, Motion::twist({1, 0, 0}, {0, 0, 1}, kUnscrew))) << wing;
  }
}

TEST(TwistSweep, WingHeadPathMustBeClear) {
  // A bracket above the nut, beside the wing's bar: the straight pull clears it, the turning
  // wing (reach √26 ≈ 5.1) sweeps through it; a bracket beyond the reach blocks neither.
  for (double x0 : {-1.0, 6.0}) {
    Assembly a = screw_in_nut(true);
    a.parts.push_back(test::make_box("bracket", {x0, 3, 9}, {x0 + 2, 4, 10}));
    Sweeper s(a);
    PartSet screw = PartSet::of(3, {1});
    const SweepResult twist =
        s.valid_motion(screw, screw.complement(), Motion::twist({0, 0, 0}, {0, 0, 1}, kUnscrew));
    const SweepResult pull =
        s.valid_motion(screw, screw.complement(), Motion::translation({0, 0, 1}));
    EXPECT_TRUE(pull.free()) << x0;
    if (x0 < 0) {
      ASSERT_EQ(twist.blocking.size(), 1U);
      EXPECT_EQ(twist.blocking[0], (BlockingPair{1, 2}));
    } else {
      EXPECT_TRUE(twist.free());
    }
  }
}

TEST(TwistSweep, LatchRotation) {
  // A latch bar x ∈ [0, 10] turning about the z axis, lying on a plate.
  const Part latch = test::make_box("latch", {0, -1, 0}, {10, 1, 1});
  const Part plate = test::make_box("plate", {-20, -20, -1}, {20, 20, 0});
  const Part near_stop = test::make_box("stop", {2, 3, 0}, {4, 4, 1});
  const Part far_stop = test::make_box("far", {11, 3, 0}, {12, 4, 1});
  const Part cover = test::make_box("cover", {-20, -20, 1}, {20, 20, 2});
  Assembly a = test::make_assembly({latch, plate, near_stop, far_stop, cover});
  Sweeper s(a);
  const Motion turn = Motion::rotation({0, 0, 0}, {0, 0, 1});
  EXPECT_FALSE(s.blocks(0, 1, turn));  // the plate it lies on, touching across the axis' normal
  EXPECT_FALSE(s.blocks(0, 4, turn));  // the cover touching its top
  EXPECT_TRUE(s.blocks(0, 2, turn));   // a stop inside the circle it sweeps
  EXPECT_FALSE(s.blocks(0, 3, turn));  // a stop beyond its reach √101
  // By translation the near stop is not in the way upwards, the cover is.
  EXPECT_FALSE(s.blocks(0, 2, Motion::translation({0, 0, 1})));
  EXPECT_TRUE(s.blocks(0, 4, Motion::translation({0, 0, 1})));
  // Rotating about the x axis (through the bar) hits the plate and the cover.
  const Motion roll = Motion::rotation({0, 0, 0.5}, {1, 0, 0});
  EXPECT_TRUE(s.blocks(0, 1, roll));
  EXPECT_TRUE(s.blocks(0, 4, roll));
}

// Regression: a face in a plane through the axis (a sector's end face, r 10…20) projects onto
// the plane ⟂ axis as a segment on a ray from the axis; its distance from the axis is 10, not 0.
// Taking it as 0 made a post at the axis (r ≤ 5) block the sector's turn.
TEST(TwistSweep, RadialEndFacesKeepTheirDistanceFromTheAxis) {
  test::TubeSpec arc;
  arc.r_in = 10;
  arc.r_out = 20;
  arc.height = 5;
  arc.start = -kPi / 9;
  arc.span = 2 * kPi / 9;
  test::TubeSpec post;
  post.r_out = 5;
  post.height = 5;
  Assembly a = test::make_assembly({test::make_tube("arc", arc), test::make_tube("post", post)});
  Sweeper s(a);
  EXPECT_FALSE(s.blocks(0, 1, Motion::rotation({0, 0, 0}, {0, 0, 1})));
  // A post reaching into the band the sector sweeps (r 12) does block it.
  post.r_out = 12;
  Assembly b = test::make_assembly({test::make_tube("arc", arc), test::make_tube("post", post)});
  Sweeper t(b);
  EXPECT_TRUE(t.blocks(0, 1, Motion::rotation({0, 0, 0}, {0, 0, 1})));
}

TEST(TwistSweep, CrateScrewsUnscrew) {
  // Thesis fig. 1.1: each screw runs along x through the lid's left plate into the box floor,
  // its head outside at x ∈ [-15, -10]. Unscrewing (advance toward -x) is free; screwing in
  // runs the shank into the bottom of its hole in the box, the head into the lid, and the head
  // (reaching z = 11) on to the cargo standing on the floor at z = 10.
  const Assembly crate =
      load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/crate.grasp.json").assembly;
  const int n = static_cast<int>(crate.parts.size());
  const int box = crate.find_part("box");
  Sweeper s(crate);
  for (const char* name : {"screw1", "screw2"}) {
    const int screw = crate.find_part(name);
    ASSERT_GE(screw, 0);
    const double y = name[5] == '1' ? 15 : 45;
    const PartSet moving = PartSet::of(n, {screw});
    const SweepResult out =
        s.valid_motion(moving, moving.complement(), Motion::twist({0, y, 5}, {-1, 0, 0}, kUnscrew));
    EXPECT_TRUE(out.free()) << name;
    const SweepResult in = s.valid_motion(moving, moving.complement(),
                                          Motion::twist({0, y, 5}, {-1, 0, 0}, -kUnscrew));
    ASSERT_EQ(in.blocking.size(), 3U) << name;
    EXPECT_EQ(in.blocking[0], (BlockingPair{screw, box}));
    EXPECT_EQ(in.blocking[1], (BlockingPair{screw, crate.find_part("cargo")}));
    EXPECT_EQ(in.blocking[2], (BlockingPair{screw, crate.find_part("lid")}));
  }
}

}  // namespace
}  // namespace grasp
