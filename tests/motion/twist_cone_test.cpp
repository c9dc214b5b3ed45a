// 6-D twist freedom cones (thesis §3.3.1, §3.3.3) and useless motions (§3.3.2).
#include <gtest/gtest.h>

#include <cmath>

#include "contact/contact_test_util.h"
#include "grasp/io/load.h"
#include "grasp/motion/local_freedom.h"
#include "motion/cone_oracle.h"

namespace grasp {
namespace {

using test::make_box;
using test::make_tube;

// Whether the twist lies in the span of the (orthonormal) lineality basis.
bool in_span(const std::vector<Twist>& basis, const Twist& t) {
  Vec6 r = t.as_vector();
  for (const Twist& b : basis) r -= b.as_vector().dot(r) * b.as_vector();
  return r.norm() <= 1e-9 * t.as_vector().norm();
}

bool parallel(const Twist& a, const Twist& b) {
  return a.as_vector().normalized().dot(b.as_vector().normalized()) > 1 - 1e-9;
}

double worst_row(const std::vector<PointPlaneConstraint>& cs, const Twist& t) {
  double w = 1e300;
  for (const PointPlaneConstraint& c : cs) w = std::min(w, c.evaluate(t.v, t.omega));
  return w;
}

// Generators must be allowed: rays and both signs of the lineality.
void expect_generators_allowed(const std::vector<PointPlaneConstraint>& cs, const TwistCone& f) {
  for (const Twist& r : f.rays) EXPECT_GE(worst_row(cs, r), -1e-9);
  for (const Twist& l : f.lineality) {
    EXPECT_GE(worst_row(cs, l), -1e-9);
    EXPECT_GE(worst_row(cs, -l), -1e-9);
  }
}

TEST(TwistCone, ShaftInAHoleSlidesAndTurnsAboutItsAxis) {
  test::TubeSpec shaft;
  shaft.base = {0, 0, -1};
  shaft.height = 4.0;
  const Assembly a =
      test::make_assembly({make_tube("ring", test::ring_spec()), make_tube("shaft", shaft)});
  const ConnectionGraph g = complete_assembly(a);
  const PartSet s = PartSet::of(2, {1});
  const Twist slide = Twist::translation(Vec3::UnitZ());
  const Twist turn = Twist::rotation(Vec3::Zero(), Vec3::UnitZ());
  for (bool special : {true, false}) {
    FreedomOptions o;
    o.special_cases = special;
    const TwistCone f = twist_freedom(g, s, o);
    EXPECT_EQ(f.method, special ? TwistCone::Method::restricted : TwistCone::Method::general);
    ASSERT_EQ(f.lineality.size(), 2U) << special;
    EXPECT_TRUE(f.rays.empty());
    EXPECT_TRUE(in_span(f.lineality, slide));
    EXPECT_TRUE(in_span(f.lineality, turn));
    expect_generators_allowed(boundary_constraints(g, s), f);
  }
  // §3.3.2: turning about the shaft's axis of symmetry is useless, sliding is not.
  const std::vector<PartSymmetry> syms = motion_symmetries(a, g, s);
  ASSERT_FALSE(syms.empty());
  EXPECT_TRUE(is_useless(turn, syms, g.tolerance));
  EXPECT_TRUE(is_useless(-turn, syms, g.tolerance));
  EXPECT_FALSE(is_useless(slide, syms, g.tolerance));
  EXPECT_FALSE(is_useless(Twist::rotation({0, 0, 0}, Vec3::UnitX()), syms, g.tolerance));
  EXPECT_FALSE(is_useless(Twist::screw({0, 0, 0}, Vec3::UnitZ(), 0.5), syms, g.tolerance));
  // So of the special case's spanning motions only the slides both ways remain to be swept.
  const std::vector<Twist> sweep = useful_twists(twist_freedom(g, s), syms, g.tolerance);
  ASSERT_EQ(sweep.size(), 2U);
  EXPECT_TRUE(parallel(sweep[0], slide));
  EXPECT_TRUE(parallel(sweep[1], -slide));
}

TEST(TwistCone, ThreadedPegOnlyUnscrews) {
  // Fig. A.1: the peg is screwed (right hand, pitch 0.2) along x into a blind hole of block2; the
  // hole's bottom at x = 0 stops the screw going in, so the only motion is the screw out.
  const Assembly a = load_assembly(GRASP_DATA_DIR "/assemblies/simple.grasp.json").assembly;
  const ConnectionGraph g = complete_assembly(a);
  const int peg = a.find_part("peg");
  const PartSet s = PartSet::of(static_cast<int>(a.parts.size()), {peg});
  const TwistCone f = twist_freedom(g, s);
  EXPECT_EQ(f.method, TwistCone::Method::restricted);
  EXPECT_TRUE(f.lineality.empty());
  ASSERT_EQ(f.rays.size(), 1U);
  const Twist out = Twist::screw({0, 0, 0}, Vec3::UnitX(), 0.2);
  EXPECT_TRUE(parallel(f.rays[0], out));
  expect_generators_allowed(boundary_constraints(g, s), f);
  // Without the hole's bottom (the peg against block2's thread only) it screws both ways.
  ConnectionGraph thread_only = g;
  for (Link& l : thread_only.links) {
    std::vector<Contact> kept;
    for (const Contact& c : l.contacts) {
      if (c.type == ContactType::threaded) kept.push_back(c);
    }
    l.contacts = kept;
    std::erase_if(l.constraints, [](const PointPlaneConstraint& c) {
      return std::abs(std::abs(c.normal.x()) - 1.0) < 1e-12;  // the planar bottom's rows
    });
  }
  const TwistCone both = twist_freedom(thread_only, s);
  ASSERT_EQ(both.lineality.size(), 1U);
  EXPECT_TRUE(in_span(both.lineality, out));
}

TEST(TwistCone, BlockOnATableMovesInThePlaneAndLifts) {
  const ConnectionGraph g = test::graph_of(
      {make_box("table", {-2, -2, -1}, {3, 3, 0}), make_box("block", {0, 0, 0}, {1, 1, 1})});
  const PartSet s = PartSet::of(2, {1});
  const TwistCone f = twist_freedom(g, s);
  EXPECT_EQ(f.method, TwistCone::Method::general);
  // Planar motions slide on the table: x and y translation, rotation about z (anywhere).
  ASSERT_EQ(f.lineality.size(), 3U);
  EXPECT_TRUE(in_span(f.lineality, Twist::translation(Vec3::UnitX())));
  EXPECT_TRUE(in_span(f.lineality, Twist::translation(Vec3::UnitY())));
  EXPECT_TRUE(in_span(f.lineality, Twist::rotation({0.5, 0.5, 0}, Vec3::UnitZ())));
  // Modulo these, (v_z, ω_x, ω_y) must keep every corner (x, y) of the unit square from sinking:
  // v_z + y ω_x − x ω_y ≥ 0, a pointed cone with four facets and four extreme rays: tipping
  // about each of the square's four edges (two adjacent corners stay on the table).
  EXPECT_EQ(f.rays.size(), 4U);
  expect_generators_allowed(boundary_constraints(g, s), f);
  // Tipping about the block's edge x = 1 (rotation about +y through (1, 0, 0) lifts x < 1).
  const Twist tip = Twist::rotation({1, 0, 0}, Vec3::UnitY());
  EXPECT_GE(worst_row(boundary_constraints(g, s), tip), -1e-12);
  bool tip_is_a_ray = false;
  for (const Twist& r : f.rays) {
    Vec6 x = r.as_vector();
    Vec6 t = tip.as_vector();
    for (const Twist& l : f.lineality) t -= l.as_vector().dot(t) * l.as_vector();
    tip_is_a_ray = tip_is_a_ray || x.dot(t.normalized()) > 1 - 1e-9;
  }
  EXPECT_TRUE(tip_is_a_ray);
}

TEST(TwistCone, TwoNonParallelShaftsAreFixed) {
  test::TubeSpec ring_x = test::ring_spec();
  ring_x.base = {10, 0, 0};
  ring_x.axis = Vec3::UnitX();
  ring_x.ref = Vec3::UnitY();
  test::TubeSpec shaft_z;
  shaft_z.base = {0, 0, -1};
  shaft_z.height = 4.0;
  test::TubeSpec shaft_x = shaft_z;
  shaft_x.base = {9, 0, 0};
  shaft_x.axis = Vec3::UnitX();
  shaft_x.ref = Vec3::UnitY();
  const ConnectionGraph g =
      test::graph_of({make_tube("ring_z", test::ring_spec()), make_tube("ring_x", ring_x),
                      make_tube("shaft_z", shaft_z), make_tube("shaft_x", shaft_x)});
  PartSet s(4);
  s.insert(2);
  s.insert(3);
  const TwistCone f = twist_freedom(g, s);
  EXPECT_EQ(f.method, TwistCone::Method::fixed_by_axes);
  EXPECT_TRUE(f.fixed());
  // Each shaft alone still slides in its ring.
  EXPECT_EQ(twist_freedom(g, PartSet::of(4, {2})).lineality.size(), 2U);
}

// Tolerant freedom in 6-D: the noisy hexagonal peg of translation_cone_test.cpp as point-plane
// constraints at the corners of its six faces (width 2 across flats... each face 2 long axially).
// Each face's normal leans by its own few 1e-7 along the axis; the peg slides along the axis
// (a lineality of the translation along a) and can neither turn nor tilt.
TEST(TolerantFreedom, NoisyHexPegSlidesInSixDimensions) {
  const Vec3 a = Vec3(1, 2, 3).normalized();
  const Vec3 e1 = any_perpendicular(a), e2 = a.cross(e1);
  const double lean[6] = {3e-7, -2e-7, 1e-7, -4e-7, 2e-7, -1e-7};
  std::vector<PointPlaneConstraint> cs;
  for (int k = 0; k < 6; ++k) {
    const double t = k * std::acos(-1.0) / 3;
    const Vec3 radial = std::cos(t) * e1 + std::sin(t) * e2;
    const Vec3 along = a.cross(radial);
    // The hole's face pushes the peg inwards: normal −radial (plus the lean).
    const Vec3 n = (-radial + lean[k] * a).normalized();
    for (double s : {0.0, 2.0})
      for (double w : {-0.5, 0.5}) cs.push_back({0, 1, radial + w * along + s * a, n});
  }
  const TwistCone f = twist_freedom(cs);
  ASSERT_EQ(f.lineality.size(), 1U);
  EXPECT_TRUE(f.rays.empty());
  EXPECT_NEAR(std::abs(f.lineality[0].v.dot(a)), 1.0, 1e-9);
  EXPECT_NEAR(f.lineality[0].omega.norm(), 0.0, 1e-9);
  FreedomOptions exact;
  exact.angular_tolerance = 1e-9;
  EXPECT_TRUE(twist_freedom(cs, exact).lineality.empty());
}

}  // namespace
}  // namespace grasp
