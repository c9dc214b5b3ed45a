// Cylindrical, threaded, cylinder–plane and sphere–plane contacts (thesis App. A.2), including
// the two false positives of fig. A.3 that the thesis' rules admit and ours must not.
#include <gtest/gtest.h>

#include <numbers>

#include "contact/contact_test_util.h"

namespace grasp::test {
namespace {

constexpr double kPi = std::numbers::pi;

TubeSpec shaft_spec(double radius, double z0, double height) {
  TubeSpec s;
  s.base = {0, 0, z0};
  s.r_out = radius;
  s.height = height;
  return s;
}

TubeSpec hole_spec(double r_in, double r_out, double z0, double height) {
  TubeSpec s;
  s.base = {0, 0, z0};
  s.r_in = r_in;
  s.r_out = r_out;
  s.height = height;
  return s;
}

TEST(Cylindrical, ShaftInHoleOfEqualRadius) {
  const ConnectionGraph g = graph_of(
      {make_tube("shaft", shaft_spec(1, 0, 3)), make_tube("collar", hole_spec(1, 2, 1, 1))});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& c = l.contacts[0];
  EXPECT_EQ(c.type, ContactType::cylindrical);
  EXPECT_TRUE(c.a_is_shaft);
  EXPECT_NEAR(c.radius, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(c.axis.z()), 1.0, 1e-12);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_NEAR(std::min(c.points[0].z(), c.points[1].z()), 1.0, 1e-9);
  EXPECT_NEAR(std::max(c.points[0].z(), c.points[1].z()), 2.0, 1e-9);
  EXPECT_NEAR(c.points[0].head<2>().norm(), 0.0, 1e-9);
  EXPECT_TRUE(c.arcs.empty());                     // all the way round
  EXPECT_NEAR(c.area, 2 * kPi * 1.0 * 1.0, 1e-9);  // unrolled: circumference × length
  EXPECT_EQ(l.constraints.size(), 12u);            // 3 tangent planes × 2 ends × 2 directions
  // Free: slide along and turn about the axis. Blocked: any radial motion, any tilt.
  EXPECT_NEAR(worst(l, 0, Vec3::UnitZ()), 0.0, 1e-12);
  EXPECT_NEAR(worst(l, 0, Vec3::Zero(), Vec3::UnitZ()), 0.0, 1e-12);
  for (double a = 0; a < 2 * kPi; a += kPi / 7) {
    EXPECT_LT(worst(l, 0, Vec3(std::cos(a), std::sin(a), 0)), 0.0) << a;
    EXPECT_LT(worst(l, 1, Vec3(std::cos(a), std::sin(a), 0)), 0.0) << a;
  }
  EXPECT_LT(worst(l, 0, Vec3::Zero(), Vec3::UnitX()), 0.0);
}

TEST(Cylindrical, SameShapesAsMeshesConstrainAlike) {
  // The same shaft and collar as bare meshes: their facets coincide, so the contact is a set of
  // planar facet contacts that allow the same axial slide and forbid radial motion.
  const ConnectionGraph g = graph_of({as_mesh(make_tube("shaft", shaft_spec(1, 0, 3))),
                                      as_mesh(make_tube("collar", hole_spec(1, 2, 1, 1)))});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  EXPECT_EQ(count_type(l, ContactType::planar), 48);
  EXPECT_NEAR(worst(l, 0, Vec3::UnitZ()), 0.0, 1e-12);
  for (double a = 0; a < 2 * kPi; a += kPi / 7) {
    EXPECT_LT(worst(l, 0, Vec3(std::cos(a), std::sin(a), 0)), 0.0) << a;
  }
}

// Regression (found by ToleranceMonotone on the doorbell's spring screw): a shaft through a plate
// 1 thick kept its cylindrical contact at tolerance 0.25 and lost it at 0.3, because the rule
// measured the common surface's extent round the axis by the widest single facet-pair overlap
// (narrower than 0.3 on a finely meshed r = 2) instead of by the merged arcs (the full circle).
TEST(Cylindrical, ThinPlateOnAShaftKeepsItsContactAtLargerTolerances) {
  for (double tol : {0.1, 0.25, 0.3, 0.4}) {
    ContactOptions o;
    o.tolerance = tol;
    const ConnectionGraph g = graph_of(
        {make_tube("plate", hole_spec(2, 6, 50, 1)), make_tube("shaft", shaft_spec(2, 40, 14))}, o);
    ASSERT_EQ(g.links.size(), 1u) << "tolerance " << tol;
    ASSERT_EQ(count_type(g.links[0], ContactType::cylindrical), 1) << "tolerance " << tol;
    const Contact* c = first_of(g.links[0], ContactType::cylindrical);
    EXPECT_TRUE(c->arcs.empty()) << "all the way round";
    EXPECT_NEAR((c->points[1] - c->points[0]).norm(), 1.0, 1e-9);
  }
}

TEST(Cylindrical, SmallerShaftDoesNotTouch) {
  ContactOptions options;
  options.tolerance = 1e-3;
  const ConnectionGraph g = graph_of(
      {make_tube("shaft", shaft_spec(0.9, 0, 3)), make_tube("collar", hole_spec(1, 2, 1, 1))},
      options);
  EXPECT_TRUE(g.links.empty());
}

TEST(Cylindrical, AxiallyApartIsNoContact) {
  // Same axis and radius, but the shaft ends 0.5 below the collar.
  ContactOptions options;
  options.tolerance = 1e-3;
  const ConnectionGraph g = graph_of(
      {make_tube("shaft", shaft_spec(1, 0, 0.5)), make_tube("collar", hole_spec(1, 2, 1, 1))},
      options);
  EXPECT_TRUE(g.links.empty());
}

TEST(Cylindrical, FigA3aPatchesOnOneCylinderThatDoNotOverlapAreNoContact) {
  // A half shaft (angles 0..π) and a half collar (angles π..2π) on the same axis and radius with
  // the same axial extent: the thesis' test (axis, radius, axial overlap) reports a contact; the
  // surfaces share no area (they meet along two lines only).
  TubeSpec half_shaft = shaft_spec(1, 0, 2);
  half_shaft.span = kPi;
  TubeSpec half_collar = hole_spec(1, 2, 0, 2);
  half_collar.start = kPi;
  half_collar.span = kPi;
  const ConnectionGraph g =
      graph_of({make_tube("shaft", half_shaft), make_tube("collar", half_collar)});
  for (const Link& l : g.links) {
    EXPECT_EQ(count_type(l, ContactType::cylindrical), 0);
    EXPECT_EQ(count_type(l, ContactType::threaded), 0);
  }
  EXPECT_TRUE(g.links.empty());
  // As meshes: the facets of the two halves face each other nowhere; the lines where they meet
  // are aligned convex edges, which are not contacts.
  EXPECT_TRUE(
      graph_of({as_mesh(make_tube("shaft", half_shaft)), as_mesh(make_tube("collar", half_collar))})
          .links.empty());
}

TEST(Cylindrical, PartialCradleKeepsItsOpenSide) {
  // A shaft lying in a half-collar cradle (angles π..2π: the lower half, y < 0 side with ref x):
  // it may leave towards +y and not towards −y.
  TubeSpec cradle = hole_spec(1, 2, 0, 2);
  cradle.start = kPi;
  cradle.span = kPi;
  const ConnectionGraph g =
      graph_of({make_tube("shaft", shaft_spec(1, 0, 2)), make_tube("cradle", cradle)});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(count_type(l, ContactType::cylindrical), 1);
  const Contact* c = first_of(l, ContactType::cylindrical);
  ASSERT_EQ(c->arcs.size(), 1u);
  EXPECT_NEAR(c->arcs[0].span, kPi, 1e-9);
  EXPECT_NEAR(c->area, kPi * 1.0 * 2.0, 1e-9);
  EXPECT_GE(worst(l, 0, Vec3::UnitY()), -1e-12);  // lifts out of the cradle
  EXPECT_LT(worst(l, 0, -Vec3::UnitY()), 0.0);
  EXPECT_LT(worst(l, 0, Vec3(1, -0.2, 0)), 0.0);
}

TEST(Threaded, DeclarationOnTheSurfaceMakesItThreaded) {
  const std::vector<ThreadDeclaration> threads = {{Vec3(1, 0, 1.5), 0.2, Hand::right}};
  const ConnectionGraph g =
      graph_of({make_tube("screw", shaft_spec(1, 0, 3)), make_tube("nut", hole_spec(1, 2, 1, 1))},
               {}, threads);
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& c = l.contacts[0];
  EXPECT_EQ(c.type, ContactType::threaded);
  EXPECT_DOUBLE_EQ(c.pitch, 0.2);
  EXPECT_EQ(c.hand, Hand::right);
  EXPECT_EQ(l.constraints.size(), 12u + 4u);
  // Only the screw motion remains: a turn about +z with advance 0.2 per turn along +z (right hand).
  const double h = 0.2 / (2 * kPi);
  EXPECT_NEAR(worst(l, 0, h * Vec3::UnitZ(), Vec3::UnitZ()), 0.0, 1e-12);
  EXPECT_NEAR(best(l, 0, h * Vec3::UnitZ(), Vec3::UnitZ()), 0.0, 1e-12);
  EXPECT_NEAR(worst(l, 0, -h * Vec3::UnitZ(), -Vec3::UnitZ()), 0.0, 1e-12);
  EXPECT_LT(worst(l, 0, Vec3::UnitZ()), 0.0);                      // pulling straight out
  EXPECT_LT(worst(l, 0, Vec3::Zero(), Vec3::UnitZ()), 0.0);        // turning in place
  EXPECT_LT(worst(l, 0, -h * Vec3::UnitZ(), Vec3::UnitZ()), 0.0);  // the wrong hand
}

TEST(Threaded, LeftHandReversesTheScrew) {
  const std::vector<ThreadDeclaration> threads = {{Vec3(0, 1, 1.5), 0.5, Hand::left}};
  const ConnectionGraph g =
      graph_of({make_tube("screw", shaft_spec(1, 0, 3)), make_tube("nut", hole_spec(1, 2, 1, 1))},
               {}, threads);
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  const double h = 0.5 / (2 * kPi);
  EXPECT_NEAR(worst(l, 0, -h * Vec3::UnitZ(), Vec3::UnitZ()), 0.0, 1e-12);
  EXPECT_LT(worst(l, 0, h * Vec3::UnitZ(), Vec3::UnitZ()), 0.0);
}

TEST(Threaded, DeclarationOutsideTheCommonIntervalStaysCylindrical) {
  const std::vector<ThreadDeclaration> threads = {{Vec3(1, 0, 2.8), 0.2, Hand::right}};
  const ConnectionGraph g =
      graph_of({make_tube("screw", shaft_spec(1, 0, 3)), make_tube("nut", hole_spec(1, 2, 1, 1))},
               {}, threads);
  ASSERT_EQ(g.links.size(), 1u);
  EXPECT_EQ(count_type(g.links[0], ContactType::cylindrical), 1);
  EXPECT_EQ(count_type(g.links[0], ContactType::threaded), 0);
}

TubeSpec lying_shaft(double x0, double length, double axis_z, double start = 0,
                     double span = 2 * kPi) {
  TubeSpec s;
  s.base = {x0, 0.5, axis_z};
  s.axis = Vec3::UnitX();
  s.ref = Vec3::UnitZ();
  s.r_out = 1;
  s.height = length;
  s.start = start;
  s.span = span;
  return s;
}

TEST(CylinderPlane, ShaftLyingOnABox) {
  const ConnectionGraph g =
      graph_of({make_box("box", {0, 0, 0}, {2, 1, 1}), make_tube("shaft", lying_shaft(-1, 3, 2))});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& c = l.contacts[0];
  EXPECT_EQ(c.type, ContactType::cylinder_plane);
  EXPECT_TRUE(c.normal.isApprox(Vec3::UnitZ(), 1e-12));  // the box's top, outward
  ASSERT_EQ(c.points.size(), 2u);
  // The line of contact, clipped to the box's top: x from 0 to 2 at y = 0.5, z = 1.
  EXPECT_TRUE(c.points[0].isApprox(Vec3(0, 0.5, 1), 1e-9) ||
              c.points[1].isApprox(Vec3(0, 0.5, 1), 1e-9));
  EXPECT_TRUE(c.points[0].isApprox(Vec3(2, 0.5, 1), 1e-9) ||
              c.points[1].isApprox(Vec3(2, 0.5, 1), 1e-9));
  EXPECT_EQ(l.constraints.size(), 4u);
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
  // Rolling about the line of contact slides.
  const Vec3 omega = Vec3::UnitX();
  EXPECT_NEAR(worst(l, 1, Vec3(0, 0.5, 1).cross(omega), omega), 0.0, 1e-12);
}

TEST(CylinderPlane, FacetedShaftLyingOnABoxIsAnEdgeContact) {
  // As meshes, the shaft's lowest facet edge (a vertex ring sits at the bottom) lies on the box.
  const ConnectionGraph g = graph_of({as_mesh(make_box("box", {0, 0, 0}, {2, 1, 1})),
                                      as_mesh(make_tube("shaft", lying_shaft(-1, 3, 2)))});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(count_type(l, ContactType::edge), 1);
  const Contact* c = first_of(l, ContactType::edge);
  EXPECT_TRUE(c->normal.isApprox(Vec3::UnitZ(), 1e-9));
  EXPECT_NEAR((c->points[0] - c->points[1]).norm(), 2.0, 1e-9);
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
}

TEST(CylinderPlane, FigA3bCurvedSideFacingAwayIsNoContact) {
  // Half a shaft whose curved side faces up (angles −π/2..π/2 from +z about +x: the upper half),
  // its axis at height r above the box: the thesis' rule (axis parallel to the plane, at
  // distance r, projecting into the face) reports a contact; nothing touches.
  const ConnectionGraph g = graph_of({make_box("box", {0, 0, 0}, {2, 1, 1}),
                                      make_tube("half", lying_shaft(0, 2, 2, -kPi / 2, kPi))});
  EXPECT_TRUE(g.links.empty());
  EXPECT_TRUE(graph_of({as_mesh(make_box("box", {0, 0, 0}, {2, 1, 1})),
                        as_mesh(make_tube("half", lying_shaft(0, 2, 2, -kPi / 2, kPi)))})
                  .links.empty());
}

TEST(CylinderPlane, LineBeyondTheFaceIsNoContact) {
  const ConnectionGraph g =
      graph_of({make_box("box", {0, 0, 0}, {2, 1, 1}), make_tube("shaft", lying_shaft(3, 2, 2))});
  EXPECT_TRUE(g.links.empty());
}

TEST(SpherePlane, BallOnABox) {
  const ConnectionGraph g =
      graph_of({make_box("box", {0, 0, 0}, {2, 2, 1}), make_ball("ball", {1, 1, 2}, 1)});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  EXPECT_EQ(l.contacts[0].type, ContactType::sphere_plane);
  ASSERT_EQ(l.contacts[0].points.size(), 1u);
  EXPECT_TRUE(l.contacts[0].points[0].isApprox(Vec3(1, 1, 1), 1e-12));
  EXPECT_EQ(l.constraints.size(), 2u);
  EXPECT_GT(worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(worst(l, 1, -Vec3::UnitZ()), 0.0);
  EXPECT_EQ(worst(l, 1, Vec3::UnitX()), 0.0);
}

TEST(SpherePlane, FacetedBallTouchesWithItsPole) {
  const ConnectionGraph g = graph_of(
      {as_mesh(make_box("box", {0, 0, 0}, {2, 2, 1})), as_mesh(make_ball("ball", {1, 1, 2}, 1))});
  ASSERT_EQ(g.links.size(), 1u);
  ASSERT_EQ(count_type(g.links[0], ContactType::point), 1);
  EXPECT_TRUE(first_of(g.links[0], ContactType::point)->points[0].isApprox(Vec3(1, 1, 1), 1e-12));
}

TEST(SpherePlane, BallAboveOrBesideIsNoContact) {
  ContactOptions options;
  options.tolerance = 1e-3;
  EXPECT_TRUE(
      graph_of({make_box("box", {0, 0, 0}, {2, 2, 1}), make_ball("ball", {1, 1, 2.5}, 1)}, options)
          .links.empty());
  EXPECT_TRUE(
      graph_of({make_box("box", {0, 0, 0}, {2, 2, 1}), make_ball("ball", {3.5, 1, 2}, 1)}, options)
          .links.empty());
}

}  // namespace
}  // namespace grasp::test
