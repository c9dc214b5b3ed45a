// Faceted shafts in faceted holes, read from binary STL files: with the curved faces fitted
// (fit_curved_faces) the pair gets the cylindrical contact rule, no polyhedral contacts from
// the facets, and no interference, and a cap on a shaft end slides off along the axis (issue 11).
//
// The models, by hand: a shaft of radius 18 with 24 facets, z from −10 to 60, in a housing
// (tube of radii 18 and 30, 44 facets, z from 0 to 50). The 24-facet polygon's vertices lie on
// the circle of radius 18, outside the 44-facet hole polygon whose chords come 18 (1 − cos(π/44))
// ≈ 0.046 inside it, so read as polyhedra the parts overlap by about that much; as cylinders
// they share the surface of radius 18 over z in [0, 50].
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "contact/contact_test_util.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "grasp/motion/local_freedom.h"
#include "grasp/plan/planner.h"
#include "support/files.h"
#include "support/solids.h"

namespace grasp {
namespace {

using test::binary_stl;

constexpr double kPi = std::numbers::pi;


Part tube(double r_in, double r_out, double z0, double height, int segments) {
  test::TubeSpec s;
  s.base = Vec3(0, 0, z0);
  s.r_in = r_in;
  s.r_out = r_out;
  s.height = height;
  s.segments = segments;
  return test::make_tube("tube", s, /*analytic=*/true);  // only the mesh is written out
}

// A cap on the end of a shaft: a disc of radius 30, z from 50 to 60, with a counterbore of
// radius 18 from its bottom face up to z = 55; `segments` facets per turn on both circles.
Part cap(int segments) {
  const int n = segments;
  std::vector<Vec3> v;
  auto ring = [&](double r, double z) {
    for (int j = 0; j < n; ++j) {
      const double th = 2 * kPi * j / n;
      v.emplace_back(r * std::cos(th), r * std::sin(th), z);
    }
  };
  ring(30, 50);  // 0: outer bottom
  ring(30, 60);  // n: outer top
  ring(18, 50);  // 2n: counterbore mouth
  ring(18, 55);  // 3n: counterbore floor
  std::vector<std::vector<int>> faces;
  for (int j = 0; j < n; ++j) {
    const int k = (j + 1) % n;
    faces.push_back({j, k, n + k, n + j});                          // outer side
    faces.push_back({j, 2 * n + j, 2 * n + k, k});                  // bottom annulus
    faces.push_back({2 * n + j, 3 * n + j, 3 * n + k, 2 * n + k});  // counterbore wall
  }
  // The top and the floor are fans about their centres, as meshers triangulate discs (a fan
  // from a rim vertex has slivers whose normals float rounding tilts off the plane).
  const int top = static_cast<int>(v.size()), floor = top + 1;
  v.emplace_back(0, 0, 60);
  v.emplace_back(0, 0, 55);
  for (int j = 0; j < n; ++j) {
    const int k = (j + 1) % n;
    faces.push_back({top, n + j, n + k});
    faces.push_back({floor, 3 * n + k, 3 * n + j});
  }
  return test::make_polyhedron("cap", v, faces);
}

// Loads the parts from one binary STL file each, as a user's directory of meshes.
Assembly load_stl_parts(const test::TempDir& dir,
                        const std::vector<std::pair<std::string, Part>>& parts) {
  std::filesystem::create_directory(dir.path() / "parts");
  for (const auto& [name, part] : parts)
    (void)dir.file("parts/" + name + ".stl", binary_stl(part.mesh));
  return load_assembly(dir.path() / "parts").assembly;
}

double make_assembly_diagonal(std::vector<Part> parts) {
  return test::make_assembly(std::move(parts)).bounding_box().diagonal();
}

int count_cylinders(const Part& p) {
  int n = 0;
  for (const AnalyticFace& f : p.faces) n += surface_type(f.surface) == SurfaceType::cylinder;
  return n;
}

TEST(FacetedFit, ShaftInHoleIsOneCylindricalContactWithoutInterference) {
  test::TempDir dir("grasp_faceted_fit");
  const Assembly a = load_stl_parts(
      dir, {{"housing", tube(18, 30, 0, 50, 44)}, {"shaft", tube(0, 18, -10, 70, 24)}});
  ASSERT_EQ(a.parts.size(), 2u);
  const int housing = a.find_part("housing"), shaft = a.find_part("shaft");
  ASSERT_GE(housing, 0);
  ASSERT_GE(shaft, 0);
  EXPECT_EQ(count_cylinders(a.parts[shaft]), 1);
  EXPECT_EQ(count_cylinders(a.parts[housing]), 2);
  // The fit's chord heights, as a CAD mesher with those deflections would report them.
  EXPECT_NEAR(a.parts[shaft].mesh_deflection, 18 * (1 - std::cos(kPi / 24)), 1e-5);
  EXPECT_NEAR(a.parts[housing].mesh_deflection, 30 * (1 - std::cos(kPi / 44)), 1e-5);

  EXPECT_TRUE(find_interferences(a).empty());
  ContactOptions o;
  o.clearance = 0.0;
  const ConnectionGraph g = complete_assembly(a, o);
  ASSERT_EQ(g.links.size(), 1u);
  const Link& link = g.links[0];
  ASSERT_EQ(link.contacts.size(), 1u);  // no polyhedral contact beside the cylinder
  const Contact& c = link.contacts[0];
  EXPECT_EQ(c.type, ContactType::cylindrical);
  EXPECT_NEAR(c.radius, 18.0, 1e-5);
  EXPECT_NEAR(std::abs(c.axis.dot(Vec3::UnitZ())), 1.0, 1e-9);
  EXPECT_TRUE(c.arcs.empty());  // all round
  // The common surface spans the housing's length, z in [0, 50].
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_NEAR(std::abs(c.points[1].z() - c.points[0].z()), 50.0, 1e-4);

  // The shaft translates both ways along the axis and no other way.
  const TranslationCone t = translational_freedom(g, PartSet::of(2, {shaft}));
  EXPECT_EQ(t.kind, TranslationCone::Kind::line);
  ASSERT_EQ(t.lineality.size(), 1u);
  EXPECT_NEAR(std::abs(t.lineality[0].dot(Vec3::UnitZ())), 1.0, 1e-9);

  // A thread can now be declared on the mesh parts: a point on the common surface.
  Assembly threaded = a;
  threaded.threads.push_back({Vec3(18, 0, 25), 2.0, Hand::right});
  const ConnectionGraph gt = complete_assembly(threaded, o);
  ASSERT_EQ(gt.links.size(), 1u);
  ASSERT_EQ(gt.links[0].contacts.size(), 1u);
  EXPECT_EQ(gt.links[0].contacts[0].type, ContactType::threaded);
  EXPECT_DOUBLE_EQ(gt.links[0].contacts[0].pitch, 2.0);
}

TEST(FacetedFit, RadiiOfFittedFacesAreComparedWithinTheirFitErrors) {
  // A 24-facet shaft whose vertices alternate between radii 18 + δ and 18 − δ (δ = 0.001, well
  // under a tenth of its chord height 0.154): fitted radius 18, fit error δ. A 44-facet hole of
  // radius 18 + δ/2 (fit error 0). The radii differ by δ/2 = 5e-4, more than the length
  // tolerance (1e-6 of the diagonal, about 1e-4) but within it plus the fit errors.
  const double delta = 1e-3;
  std::vector<Vec3> v;
  for (const double z : {-10.0, 60.0}) {
    for (int j = 0; j < 24; ++j) {
      const double th = 2 * kPi * j / 24, r = 18 + (j % 2 == 0 ? delta : -delta);
      v.emplace_back(r * std::cos(th), r * std::sin(th), z);
    }
  }
  std::vector<std::vector<int>> faces;
  std::vector<int> bottom, top;
  for (int j = 0; j < 24; ++j) {
    faces.push_back({j, (j + 1) % 24, 24 + (j + 1) % 24, 24 + j});
    bottom.push_back(23 - j);
    top.push_back(24 + j);
  }
  faces.push_back(bottom);
  faces.push_back(top);
  Part shaft = test::make_polyhedron("shaft", v, faces);
  Part hole = test::as_mesh(tube(18 + 0.5 * delta, 30, 0, 50, 44));
  hole.name = "housing";
  const double tol = 1e-6 * make_assembly_diagonal({hole, shaft});
  ASSERT_EQ(fit_curved_faces(shaft, tol), 1);
  ASSERT_EQ(fit_curved_faces(hole, tol), 2);
  const AnalyticFace* fitted = nullptr;
  for (const AnalyticFace& f : shaft.faces)
    if (surface_type(f.surface) == SurfaceType::cylinder) fitted = &f;
  ASSERT_NE(fitted, nullptr);
  EXPECT_NEAR(std::get<CylindricalSurface>(fitted->surface).radius, 18.0, 1e-9);
  EXPECT_NEAR(fitted->fit_error, delta, 1e-9);
  const ConnectionGraph g = test::graph_of({hole, shaft});
  ASSERT_EQ(g.links.size(), 1u);
  EXPECT_EQ(test::count_type(g.links[0], ContactType::cylindrical), 1);
  // Without the fit error the radii are too far apart for the rule.
  for (AnalyticFace& f : shaft.faces) f.fit_error = 0.0;
  const ConnectionGraph exact = test::graph_of({hole, shaft});
  EXPECT_TRUE(exact.links.empty() ||
              test::count_type(exact.links[0], ContactType::cylindrical) == 0);
}

// A 24-facet shaft of radius 18 along x lying on a box top (z = 0), x from −20 to 20; the box
// spans x in [−30, 30]. Either a vertex ring is at the bottom (axis at z = 18) or a facet lies flat
// on the box (axis at z = 18 cos(π/24), 0.154 lower than the fitted radius). Both are a line
// contact along the shaft, normal +z from the box, from x = −20 to 20.
void expect_line_contact_on_box(double phase, double axis_z) {
  test::TubeSpec s;
  s.base = Vec3(-20, 0, axis_z);
  s.axis = Vec3::UnitX();
  // Angles are measured from ref about +x; ref at −z turned by `phase`.
  s.ref = std::cos(phase) * Vec3(0, 0, -1) + std::sin(phase) * Vec3::UnitX().cross(Vec3(0, 0, -1));
  s.r_out = 18;
  s.height = 40;
  s.segments = 24;
  Part shaft = test::make_tube("shaft", s, /*analytic=*/false);
  Part box = test::make_box("box", Vec3(-30, -30, -10), Vec3(30, 30, 0), /*analytic=*/false);
  const double tol = 1e-6 * make_assembly_diagonal({box, shaft});
  ASSERT_EQ(fit_curved_faces(shaft, tol), 1);
  const ConnectionGraph g = test::graph_of({box, shaft});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& c = l.contacts[0];
  EXPECT_EQ(c.type, ContactType::cylinder_plane);
  EXPECT_TRUE(c.normal.isApprox(Vec3::UnitZ(), 1e-9));  // the box's top, outward
  ASSERT_EQ(c.points.size(), 2u);
  for (const Vec3& q : c.points) EXPECT_NEAR(q.z(), 0.0, 1e-9);  // on the box's top
  EXPECT_NEAR((c.points[1] - c.points[0]).norm(), 40.0, 1e-6);
  EXPECT_GT(test::worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(test::worst(l, 1, -Vec3::UnitZ()), 0.0);
}

TEST(FacetedFit, ShaftOnABoxWithAVertexRingDownIsALineContact) {
  expect_line_contact_on_box(0.0, 18.0);
}

TEST(FacetedFit, ShaftOnABoxWithAFacetDownIsALineContact) {
  expect_line_contact_on_box(kPi / 24, 18 * std::cos(kPi / 24));
}

TEST(FacetedFit, BallOnABoxWithAnEdgeDownIsAPointContact) {
  // A UV ball of radius 6 (16 rings, 32 sectors) turned so that an edge of its equator ring, not
  // a vertex, is lowest: its two vertices lie 6 cos(π/32) below the centre, on the box's top.
  const double r = 6, down = r * std::cos(kPi / 32);
  Part ball = test::make_ball("ball", Vec3::Zero(), r, 16, /*analytic=*/false);
  const double c = std::cos(kPi / 32), s = std::sin(kPi / 32);
  for (Vec3& v : ball.mesh.vertices) {
    const Vec3 z_turned(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());  // half a sector
    v = Vec3(z_turned.x(), -z_turned.z(), z_turned.y()) + Vec3(0, 0, down);    // poles to ±y
  }
  ball = test::as_mesh(std::move(ball));
  Part box = test::make_box("box", Vec3(-30, -30, -10), Vec3(30, 30, 0), /*analytic=*/false);
  const double tol = 1e-6 * make_assembly_diagonal({box, ball});
  ASSERT_EQ(fit_curved_faces(ball, tol), 1);
  const ConnectionGraph g = test::graph_of({box, ball});
  ASSERT_EQ(g.links.size(), 1u);
  const Link& l = g.links[0];
  ASSERT_EQ(l.contacts.size(), 1u);
  const Contact& k = l.contacts[0];
  EXPECT_EQ(k.type, ContactType::sphere_plane);
  EXPECT_TRUE(k.normal.isApprox(Vec3::UnitZ(), 1e-9));
  ASSERT_EQ(k.points.size(), 1u);
  EXPECT_NEAR((k.points[0] - Vec3::Zero()).norm(), 0.0, 1e-9);
  EXPECT_GT(test::worst(l, 1, Vec3::UnitZ()), 0.0);
  EXPECT_LT(test::worst(l, 1, -Vec3::UnitZ()), 0.0);
}

TEST(FacetedFit, ShaftJustAboveABoxIsNoContact) {
  // A facet down, 0.01 above the box (more than L, less than the chord height 0.154): the
  // facets do not touch, though the fitted cylinder would reach into the box.
  test::TubeSpec s;
  s.base = Vec3(-20, 0, 18 * std::cos(kPi / 24) + 0.01);
  s.axis = Vec3::UnitX();
  s.ref = std::cos(kPi / 24) * Vec3(0, 0, -1) + std::sin(kPi / 24) * Vec3(0, 1, 0);
  s.r_out = 18;
  s.height = 40;
  s.segments = 24;
  Part shaft = test::make_tube("shaft", s, /*analytic=*/false);
  Part box = test::make_box("box", Vec3(-30, -30, -10), Vec3(30, 30, 0), /*analytic=*/false);
  ASSERT_EQ(fit_curved_faces(shaft, 1e-6 * make_assembly_diagonal({box, shaft})), 1);
  EXPECT_TRUE(test::graph_of({box, shaft}).links.empty());
}

TEST(FacetedFit, PlanarFacetsAloneReadTheSamePairAsInterference) {
  // The same files with only planar faces (the loader before the fit): the facets of the two
  // polygons cross by up to the hole's chord height, 18 (1 − cos(π/44)) ≈ 0.046.
  test::TempDir dir("grasp_faceted_fit");
  Assembly a = load_stl_parts(
      dir, {{"housing", tube(18, 30, 0, 50, 44)}, {"shaft", tube(0, 18, -10, 70, 24)}});
  for (Part& p : a.parts) {
    p.mesh_deflection = 0.0;
    derive_faces_from_facets(p, 1e-6 * a.bounding_box().diagonal());
  }
  const std::vector<Interference> found = find_interferences(a);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_GT(found[0].depth, 0.02);
  EXPECT_LT(found[0].depth, 18 * (1 - std::cos(kPi / 24)));
}

TEST(FacetedFit, CapOnAShaftEndSlidesOffAlongTheAxis) {
  // A 24-facet shaft of radius 18, z from 0 to 55, its end in the 44-facet counterbore of the
  // cap: the cylinder walls touch over z in [50, 55] and the shaft's end face touches the
  // counterbore's floor at z = 55. The cap can only leave upwards (+z).
  test::TempDir dir("grasp_faceted_fit");
  const Assembly a = load_stl_parts(dir, {{"cap", cap(44)}, {"shaft", tube(0, 18, 0, 55, 24)}});
  const int capi = a.find_part("cap"), shaft = a.find_part("shaft");
  ASSERT_GE(capi, 0);
  ASSERT_GE(shaft, 0);
  EXPECT_EQ(count_cylinders(a.parts[capi]), 2);  // the counterbore wall and the outer side
  EXPECT_TRUE(find_interferences(a).empty());
  ContactOptions o;
  o.clearance = 0.0;
  const ConnectionGraph g = complete_assembly(a, o);
  ASSERT_EQ(g.links.size(), 1u);
  const Link& link = g.links[0];
  EXPECT_EQ(test::count_type(link, ContactType::cylindrical), 1);
  EXPECT_EQ(test::count_type(link, ContactType::planar), 1);
  EXPECT_EQ(link.contacts.size(), 2u);
  const TranslationCone t = translational_freedom(g, PartSet::of(2, {capi}));
  EXPECT_EQ(t.kind, TranslationCone::Kind::ray);
  ASSERT_EQ(t.rays.size(), 1u);
  EXPECT_NEAR(t.rays[0].dot(Vec3::UnitZ()), 1.0, 1e-9);

  const AssemblyAnalysis an = analyse_assembly(a, {});
  const PlanResult r = plan(a, an.graph, PlanRequest{});
  ASSERT_EQ(r.sequence.size(), 1u) << r.reason;
  const Operation& op = r.sequence[0];
  ASSERT_EQ(op.motion.type, MotionType::translation);
  const Vec3 cap_way = op.moving.contains(capi) ? op.motion.direction : Vec3(-op.motion.direction);
  EXPECT_NEAR(cap_way.dot(Vec3::UnitZ()), 1.0, 1e-6);
}

}  // namespace
}  // namespace grasp
