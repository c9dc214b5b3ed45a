// Freeform faces of CAD models (issue 11): B-spline faces keep their exact outward normals at
// their mesh vertices, and the freeform contact rule (src/contact/freeform.cpp) finds the
// contacts and the local freedom of the analytic model they were converted from.
//
// The oracle is OpenCASCADE's BRepBuilderAPI_NurbsConvert, which turns every face of an exact
// model (planes, cylinders, spheres) into a B-spline face of the same geometry: the loader then
// sees only freeform faces, and the expectations are those of the analytic model, derived by
// hand:
//  - a box 20 × 20 × 10 standing on a box 40 × 40 × 10: the upper box can translate into the
//    half-space z ≥ 0 (a half-space, lineality x and y, ray +z);
//  - a ball of radius 10 centred 10 above a slab's top, touching it at the origin: the ball's
//    translational freedom is the half-space z ≥ 0, and as twists only v_z ≥ 0 is asked (it
//    rolls and spins freely);
//  - a shaft of radius 10 through a bore of radius 10 (both along z): the shaft can only slide
//    along z (a line), and slide and turn about z as twists.
// Negative cases: the upper box 1 above the lower has no contact; sunk 1 into it, it has no
// contact and is reported as interference; so is a shaft of radius 10.5 in the bore of 10.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shape.hxx>
#include <cmath>
#include <filesystem>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <string>
#include <variant>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "grasp/motion/local_freedom.h"
#include "io/detail/csg.h"
#include "io/detail/occt_shape.h"
#include "support/files.h"

namespace grasp {
namespace {

TopoDS_Shape box(const Vec3& lo, const Vec3& hi) {
  return BRepPrimAPI_MakeBox(gp_Pnt(lo.x(), lo.y(), lo.z()), gp_Pnt(hi.x(), hi.y(), hi.z()))
      .Shape();
}

TopoDS_Shape ball(const Vec3& c, double r) {
  return BRepPrimAPI_MakeSphere(gp_Pnt(c.x(), c.y(), c.z()), r).Shape();
}

// A shaft of radius r along z, from z0 to z1.
TopoDS_Shape shaft(double r, double z0, double z1) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, z0), gp::DZ()), r, z1 - z0).Shape();
}

// A block [-20, 20]² × [0, 50] with a bore of radius 10 along z.
TopoDS_Shape housing() {
  detail::CsgNode block;
  block.kind = detail::CsgKind::box;
  block.size = Vec3(40, 40, 50);
  block.placement.translation = Vec3(-20, -20, 0);
  detail::CsgNode bore;
  bore.kind = detail::CsgKind::cylinder;
  bore.radius = 10;
  bore.height = 52;
  bore.placement.translation = Vec3(0, 0, -1);
  detail::CsgNode cut;
  cut.kind = detail::CsgKind::difference;
  cut.children = {block, bore};
  return detail::build_csg(cut, {"freeform test", "housing"});
}

TopoDS_Shape nurbs(const TopoDS_Shape& s) { return BRepBuilderAPI_NurbsConvert(s, true).Shape(); }

Part part(const TopoDS_Shape& shape, const std::string& name) {
  std::vector<std::string> warnings;
  const std::vector<TopoDS_Shape> solids = detail::solids_of(shape, "test", "BREP");
  EXPECT_EQ(solids.size(), 1u);
  std::optional<Part> p =
      detail::solid_to_part(solids.at(0), name, "test", LoadOptions{}, warnings);
  EXPECT_TRUE(p.has_value());
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  return *p;
}

// How many faces are freeform with exact normals, and how many faces there are.
std::pair<int, int> freeform_faces(const Part& p) {
  int freeform = 0;
  for (const AnalyticFace& f : p.faces) {
    const auto* s = std::get_if<FreeformSurface>(&f.surface);
    if (s != nullptr && !s->vertices.empty()) ++freeform;
  }
  return {freeform, static_cast<int>(p.faces.size())};
}

Assembly assembly(std::vector<Part> parts) {
  Assembly a;
  a.name = "freeform";
  a.parts = std::move(parts);
  return a;
}

ContactOptions no_clearance() {
  ContactOptions o;
  o.clearance = 0.0;
  return o;
}

bool has_contact(const ConnectionGraph& g, int i, int j) {
  const Link* l = g.find(i, j);
  if (l == nullptr) return false;
  for (const Contact& c : l->contacts)
    if (ConnectionGraph::is_contact(c)) return true;
  return false;
}

// The translational freedom of part i alone against the rest.
TranslationCone freedom(const ConnectionGraph& g, int i) {
  return translational_freedom(g, PartSet::of(g.part_count, {i}));
}

// Whether the cone is the half-space z ≥ 0.
void expect_upper_half_space(const TranslationCone& t) {
  EXPECT_EQ(t.kind, TranslationCone::Kind::half_space) << to_string(t.kind);
  EXPECT_TRUE(t.contains({0, 0, 1}));
  EXPECT_TRUE(t.contains({1, 0, 0}));
  EXPECT_TRUE(t.contains({-1, 0, 0}));
  EXPECT_TRUE(t.contains({0, 1, 0}));
  EXPECT_TRUE(t.contains({0, -1, 0}));
  EXPECT_FALSE(t.contains({0, 0, -1}));
  EXPECT_FALSE(t.contains(Vec3(1, 0, -0.01).normalized()));
}

// The constraints of the link stay few: at most 24 samples of each face pair, two constraints
// (one per part moving) for each.
void expect_few_constraints(const ConnectionGraph& g, int i, int j) {
  const Link* l = g.find(i, j);
  ASSERT_NE(l, nullptr);
  for (const Contact& c : l->contacts) EXPECT_LE(c.points.size(), 24u);
  EXPECT_LE(l->constraints.size(), 2u * 24u * l->contacts.size());
}

// Every real contact of the link is the freeform rule's: type curved, a freeform face on one side.
void expect_freeform_rule(const ConnectionGraph& g, int i, int j) {
  const Link* l = g.find(i, j);
  ASSERT_NE(l, nullptr);
  for (const Contact& c : l->contacts) {
    if (!ConnectionGraph::is_contact(c)) continue;
    EXPECT_EQ(c.type, ContactType::curved);
    EXPECT_TRUE(c.surfaces[0] == SurfaceType::freeform || c.surfaces[1] == SurfaceType::freeform);
    EXPECT_EQ(c.points.size(), c.normals.size());
  }
}

TEST(FreeformFaces, NurbsBallKeepsExactOutwardNormals) {
  const Part p = part(nurbs(ball({0, 0, 10}, 10)), "ball");
  const auto [freeform, faces] = freeform_faces(p);
  EXPECT_EQ(freeform, faces);
  int checked = 0;
  for (const AnalyticFace& f : p.faces) {
    const auto& s = std::get<FreeformSurface>(f.surface);
    ASSERT_EQ(s.vertices.size(), s.normals.size());
    for (std::size_t k = 0; k < s.vertices.size(); ++k) {
      const Vec3 d = p.mesh.vertices[s.vertices[k]] - Vec3(0, 0, 10);
      EXPECT_NEAR(d.norm(), 10.0, 1e-6);
      EXPECT_NEAR(s.normals[k].dot(d.normalized()), 1.0, 1e-9);  // outward, exact
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(FreeformFaces, NurbsBoreNormalsPointToItsAxis) {
  const Part p = part(nurbs(housing()), "housing");
  const auto [freeform, faces] = freeform_faces(p);
  EXPECT_EQ(freeform, faces);
  int on_bore = 0;
  for (const AnalyticFace& f : p.faces) {
    const auto& s = std::get<FreeformSurface>(f.surface);
    for (std::size_t k = 0; k < s.vertices.size(); ++k) {
      const Vec3 q = p.mesh.vertices[s.vertices[k]];
      const Vec3 radial(q.x(), q.y(), 0);
      if (std::abs(radial.norm() - 10) > 1e-6 || std::abs(s.normals[k].z()) > 1e-9) continue;
      EXPECT_NEAR(s.normals[k].dot(-radial.normalized()), 1.0, 1e-9);
      ++on_bore;
    }
  }
  EXPECT_GT(on_bore, 8);
}

// Box on box: analytic, upper box as B-splines, both.
TEST(FreeformContacts, BoxOnBoxIsAHalfSpaceAsTheAnalyticModel) {
  const TopoDS_Shape lower = box({0, 0, 0}, {40, 40, 10});
  const TopoDS_Shape upper = box({10, 10, 10}, {30, 30, 20});
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE(variant);
    const Assembly a = assembly({part(variant == 2 ? nurbs(lower) : lower, "lower"),
                                 part(variant >= 1 ? nurbs(upper) : upper, "upper")});
    if (variant >= 1) {
      EXPECT_EQ(freeform_faces(a.parts[1]).first, 6);
    }
    const ConnectionGraph g = complete_assembly(a, no_clearance());
    ASSERT_EQ(g.links.size(), 1u);
    EXPECT_TRUE(has_contact(g, 0, 1));
    expect_upper_half_space(freedom(g, 1));
    expect_few_constraints(g, 0, 1);
    if (variant >= 1) expect_freeform_rule(g, 0, 1);
    EXPECT_TRUE(find_interferences(a).empty());
  }
}

// Ball on a slab: analytic, ball as B-splines, slab as B-splines, both.
TEST(FreeformContacts, BallOnPlaneIsAHalfSpaceAsTheAnalyticModel) {
  const TopoDS_Shape slab = box({-30, -30, -10}, {30, 30, 0});
  const TopoDS_Shape b = ball({0, 0, 10}, 10);
  for (int variant = 0; variant < 4; ++variant) {
    SCOPED_TRACE(variant);
    const Assembly a = assembly({part((variant & 2) != 0 ? nurbs(slab) : slab, "slab"),
                                 part((variant & 1) != 0 ? nurbs(b) : b, "ball")});
    const ConnectionGraph g = complete_assembly(a, no_clearance());
    ASSERT_EQ(g.links.size(), 1u);
    EXPECT_TRUE(has_contact(g, 0, 1));
    expect_upper_half_space(freedom(g, 1));
    expect_few_constraints(g, 0, 1);
    if (variant >= 1) expect_freeform_rule(g, 0, 1);
    // A point contact at the origin with normal +z: v_z ≥ 0 and nothing else (the ball rolls,
    // spins and slides): a 5-D lineality and the ray v = +z.
    const TwistCone w = twist_freedom(g, PartSet::of(2, {1}));
    EXPECT_EQ(w.lineality.size(), 5u);
    ASSERT_EQ(w.rays.size(), 1u);
    EXPECT_NEAR(w.rays[0].v.z(), 1.0, 1e-6);
    for (const Twist& l : w.lineality) EXPECT_NEAR(l.v.z(), 0.0, 1e-6);
  }
}

// Shaft through a bore of its radius: analytic, shaft as B-splines, housing as B-splines, both.
TEST(FreeformContacts, ShaftInBoreSlidesAlongItsAxisAsTheAnalyticModel) {
  const TopoDS_Shape h = housing();
  const TopoDS_Shape s = shaft(10, -10, 60);
  for (int variant = 0; variant < 4; ++variant) {
    SCOPED_TRACE(variant);
    const Assembly a = assembly({part((variant & 2) != 0 ? nurbs(h) : h, "housing"),
                                 part((variant & 1) != 0 ? nurbs(s) : s, "shaft")});
    const ConnectionGraph g = complete_assembly(a, no_clearance());
    ASSERT_EQ(g.links.size(), 1u);
    EXPECT_TRUE(has_contact(g, 0, 1));
    const TranslationCone t = freedom(g, 1);
    EXPECT_EQ(t.kind, TranslationCone::Kind::line) << to_string(t.kind);
    EXPECT_TRUE(t.contains({0, 0, 1}));
    EXPECT_TRUE(t.contains({0, 0, -1}));
    EXPECT_FALSE(t.contains({1, 0, 0}));
    EXPECT_FALSE(t.contains({0, 1, 0}));
    EXPECT_FALSE(t.contains(Vec3(1, 1, 0).normalized()));
    expect_few_constraints(g, 0, 1);
    if (variant >= 1) expect_freeform_rule(g, 0, 1);
    // It slides along its axis and turns about it: a 2-D lineality of twists along z.
    const TwistCone w = twist_freedom(g, PartSet::of(2, {1}));
    EXPECT_EQ(w.lineality.size(), 2u);
    EXPECT_TRUE(w.rays.empty());
    for (const Twist& l : w.lineality) {
      EXPECT_NEAR(std::hypot(l.v.x(), l.v.y()), 0.0, 1e-6);
      EXPECT_NEAR(std::hypot(l.omega.x(), l.omega.y()), 0.0, 1e-6);
    }
    EXPECT_TRUE(find_interferences(a).empty());
  }
}

// A 45° conical seat: a block [-20, 20]² × [0, 20] minus the cone from radius 0 at z = 10 to
// radius 10 at z = 20. A ball of radius 5 on the axis touches it where its centre is 5 from the
// generator: centre at z = 10 + 5√2, along the ring of radius 2.5√2 at z = 10 + 2.5√2 (as
// BallContact.BallInAConicalSeatTouchesAlongARing has it for the exact ball). The seat's normals
// point up and inwards at 45° from +z, so the ball leaves within the 45° cone about +z: up and
// 26.6° off it yes, sideways and down no. The ball as B-splines touches the seat along a ring
// that falls between its vertices; the nearest ones are its samples.
TEST(FreeformContacts, NurbsBallInAConicalSeatLeavesWithinTheSeatsCone) {
  detail::CsgNode block;
  block.kind = detail::CsgKind::box;
  block.size = Vec3(40, 40, 20);
  block.placement.translation = Vec3(-20, -20, 0);
  detail::CsgNode cone;
  cone.kind = detail::CsgKind::cone;
  cone.radius1 = 0;
  cone.radius2 = 10;
  cone.height = 10;
  cone.placement.translation = Vec3(0, 0, 10);
  detail::CsgNode seat;
  seat.kind = detail::CsgKind::difference;
  seat.children = {block, cone};
  const double zc = 10.0 + 5.0 * std::sqrt(2.0);
  const Assembly a = assembly({part(detail::build_csg(seat, {"freeform test", "seat"}), "seat"),
                               part(nurbs(ball({0, 0, zc}, 5)), "ball")});
  const ConnectionGraph g = complete_assembly(a, no_clearance());
  ASSERT_EQ(g.links.size(), 1u);
  expect_freeform_rule(g, 0, 1);
  const Link& l = *g.find(0, 1);
  for (const Contact& c : l.contacts) {
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      // Near the ring, with the seat's exact normal (up and in at 45°) there.
      const Vec3& p = c.points[i];
      const double r = std::hypot(p.x(), p.y());
      EXPECT_NEAR(r, 2.5 * std::sqrt(2.0), 0.5);
      EXPECT_NEAR(c.normals[i].z(), std::sqrt(0.5), 1e-9);
      EXPECT_NEAR(c.normals[i].dot(Vec3(-p.x(), -p.y(), 0) / r), std::sqrt(0.5), 1e-9);
    }
  }
  const TranslationCone t = freedom(g, 1);
  EXPECT_EQ(t.kind, TranslationCone::Kind::pointed) << to_string(t.kind);
  EXPECT_TRUE(t.contains({0, 0, 1}));
  EXPECT_TRUE(t.contains(Vec3(0.5, 0, 1).normalized()));
  EXPECT_TRUE(t.contains(Vec3(0, -0.5, 1).normalized()));
  EXPECT_FALSE(t.contains({1, 0, 0}));
  EXPECT_FALSE(t.contains({0, -1, 0}));
  EXPECT_FALSE(t.contains({0, 0, -1}));
}

// The B-spline ball on the slab and the B-spline shaft in its bore, both parts placed by one
// location (a rotation by 0.7 rad about (1, 2, 3) and a shift), as a STEP assembly places its
// components: the exact normals turn with the location, and the cones are the turned ones.
TEST(FreeformContacts, PlacedByALocationTheConesTurnWithIt) {
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 2, 3)), 0.7);
  gp_Trsf shift;
  shift.SetTranslation(gp_Vec(5, -7, 11));
  const gp_Trsf placement = shift * turn;
  const TopLoc_Location location(placement);
  const gp_Dir up = gp_Dir(0, 0, 1).Transformed(placement);
  const gp_Dir side = gp_Dir(1, 0, 0).Transformed(placement);
  const Vec3 z(up.X(), up.Y(), up.Z()), x(side.X(), side.Y(), side.Z());
  {
    const Assembly a =
        assembly({part(nurbs(box({-30, -30, -10}, {30, 30, 0})).Moved(location), "slab"),
                  part(nurbs(ball({0, 0, 10}, 10)).Moved(location), "ball")});
    const ConnectionGraph g = complete_assembly(a, no_clearance());
    ASSERT_EQ(g.links.size(), 1u);
    expect_freeform_rule(g, 0, 1);
    const TranslationCone t = freedom(g, 1);
    EXPECT_EQ(t.kind, TranslationCone::Kind::half_space) << to_string(t.kind);
    EXPECT_TRUE(t.contains(z));
    EXPECT_TRUE(t.contains(x));
    EXPECT_TRUE(t.contains(-x));
    EXPECT_FALSE(t.contains(-z));
  }
  {
    const Assembly a = assembly({part(nurbs(housing()).Moved(location), "housing"),
                                 part(nurbs(shaft(10, -10, 60)).Moved(location), "shaft")});
    const ConnectionGraph g = complete_assembly(a, no_clearance());
    ASSERT_EQ(g.links.size(), 1u);
    expect_freeform_rule(g, 0, 1);
    const TranslationCone t = freedom(g, 1);
    EXPECT_EQ(t.kind, TranslationCone::Kind::line) << to_string(t.kind);
    EXPECT_TRUE(t.contains(z));
    EXPECT_TRUE(t.contains(-z));
    EXPECT_FALSE(t.contains(x));
    EXPECT_FALSE(t.contains(-x));
  }
}

// The same through a file: a BREP of the B-spline slab and ball, read by load_assembly.
TEST(FreeformContacts, BallOnPlaneReadFromABrepFile) {
  const test::TempDir dir("grasp_freeform");
  const std::filesystem::path file = dir.path() / "ball-on-slab.brep";
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  builder.Add(compound, nurbs(box({-30, -30, -10}, {30, 30, 0})));
  builder.Add(compound, nurbs(ball({0, 0, 10}, 10)));
  ASSERT_TRUE(BRepTools::Write(compound, file.string().c_str()));
  const LoadResult r = load_assembly(file);
  ASSERT_EQ(r.assembly.parts.size(), 2u);
  for (const Part& p : r.assembly.parts) {
    const auto [freeform, faces] = freeform_faces(p);
    EXPECT_EQ(freeform, faces) << p.name;
  }
  // The parts are in the file's order: the slab, then the ball.
  EXPECT_GT(r.assembly.parts[0].mesh.bounding_box().diagonal(),
            r.assembly.parts[1].mesh.bounding_box().diagonal());
  const ConnectionGraph g = complete_assembly(r.assembly, no_clearance());
  ASSERT_EQ(g.links.size(), 1u);
  expect_freeform_rule(g, 0, 1);
  expect_upper_half_space(freedom(g, 1));
}

TEST(FreeformContacts, NurbsBoxClearOfTheOtherHasNoContact) {
  const Assembly a = assembly({part(nurbs(box({0, 0, 0}, {40, 40, 10})), "lower"),
                               part(nurbs(box({10, 10, 11}, {30, 30, 21})), "upper")});
  const ConnectionGraph g = complete_assembly(a, no_clearance());
  EXPECT_TRUE(g.links.empty());
}

TEST(FreeformContacts, NurbsBoxSunkIntoTheOtherIsInterference) {
  const Assembly a = assembly({part(box({0, 0, 0}, {40, 40, 10}), "lower"),
                               part(nurbs(box({10, 10, 9}, {30, 30, 19})), "upper")});
  const ConnectionGraph g = complete_assembly(a, no_clearance());
  EXPECT_FALSE(has_contact(g, 0, 1));
  const std::vector<Interference> found = find_interferences(a);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].a, 0);
  EXPECT_EQ(found[0].b, 1);
}

TEST(FreeformContacts, NurbsShaftFatterThanTheBoreIsInterference) {
  const Assembly a =
      assembly({part(housing(), "housing"), part(nurbs(shaft(10.5, -10, 60)), "shaft")});
  const ConnectionGraph g = complete_assembly(a, no_clearance());
  EXPECT_FALSE(has_contact(g, 0, 1));
  const std::vector<Interference> found = find_interferences(a);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].a, 0);
  EXPECT_EQ(found[0].b, 1);
}

}  // namespace
}  // namespace grasp
