// .grasp.json reader (docs/grasp-json.md) and the example models simple and crate (thesis
// App. A.1 fig. A.1, §1.2 fig. 1.1). Expected values are worked out by hand from the geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/io/load.h"
#include "support/files.h"
#include "grasp/model/error.h"
#include "support/files.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path data(const std::string& name) { return fs::path(GRASP_DATA_DIR) / "assemblies" / name; }
fs::path json_data(const std::string& name) {
  return fs::path(GRASP_TEST_DATA_DIR) / "json" / name;
}

const Part& part(const Assembly& a, const std::string& name) {
  const int i = a.find_part(name);
  EXPECT_GE(i, 0) << name;
  return a.parts.at(static_cast<std::size_t>(std::max(i, 0)));
}

void expect_box(const Box3& b, const Vec3& lo, const Vec3& hi, double tol,
                const std::string& what) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.lo[k], lo[k], tol) << what << " lo[" << k << "]";
    EXPECT_NEAR(b.hi[k], hi[k], tol) << what << " hi[" << k << "]";
  }
}

int count_type(const Part& p, SurfaceType t) {
  int n = 0;
  for (const AnalyticFace& f : p.faces) n += surface_type(f.surface) == t ? 1 : 0;
  return n;
}

std::vector<const CylindricalSurface*> cylinders(const Part& p) {
  std::vector<const CylindricalSurface*> out;
  for (const AnalyticFace& f : p.faces) {
    if (const auto* c = std::get_if<CylindricalSurface>(&f.surface)) out.push_back(c);
  }
  return out;
}

// Structural checks every CAD-derived part must pass, against the mesh alone: closed, each
// triangle in exactly one face, plane faces' triangles lie on the plane and face along its
// normal, cylinder faces' vertices at the radius, inside the t interval, normals radial with the
// sign `convex` says.
void check_part(const Part& p) {
  SCOPED_TRACE(p.name);
  EXPECT_TRUE(p.from_cad);
  EXPECT_GT(p.mesh_deflection, 0.0);
  EXPECT_TRUE(MeshTopology(p.mesh).closed());
  std::vector<int> seen(p.mesh.triangles.size(), 0);
  const double scale = p.mesh.bounding_box().diagonal();
  const double eps = 1e-6 * scale;
  for (const AnalyticFace& f : p.faces) {
    EXPECT_FALSE(f.triangles.empty());
    for (int t : f.triangles) {
      ++seen.at(static_cast<std::size_t>(t));
      const Vec3 n = p.mesh.normal(t);
      const Vec3 c = (p.mesh.corner(t, 0) + p.mesh.corner(t, 1) + p.mesh.corner(t, 2)) / 3.0;
      if (const auto* pl = std::get_if<PlanarSurface>(&f.surface)) {
        EXPECT_NEAR(pl->normal.norm(), 1.0, 1e-12);
        EXPECT_GT(n.dot(pl->normal), 1.0 - 1e-9);
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(pl->normal.dot(p.mesh.corner(t, k) - pl->origin), 0.0, eps);
      } else if (const auto* cy = std::get_if<CylindricalSurface>(&f.surface)) {
        for (int k = 0; k < 3; ++k) {
          const Vec3 d = p.mesh.corner(t, k) - cy->axis_point;
          const double axial = cy->axis.dot(d);
          EXPECT_NEAR((d - axial * cy->axis).norm(), cy->radius, eps);
          EXPECT_GE(axial, cy->t_min - eps);
          EXPECT_LE(axial, cy->t_max + eps);
        }
        const Vec3 d = c - cy->axis_point;
        const Vec3 radial = d - cy->axis.dot(d) * cy->axis;
        EXPECT_EQ(n.dot(radial) > 0.0, cy->convex);
      }
    }
  }
  for (std::size_t t = 0; t < seen.size(); ++t) EXPECT_EQ(seen[t], 1) << "triangle " << t;
}

double face_area(const Part& p, const AnalyticFace& f) {
  double a = 0.0;
  for (int t : f.triangles) a += p.mesh.area(t);
  return a;
}

double loops_area(const PlanarSurface& s) {
  double total = 0.0;
  for (const Polygon2& loop : s.loops) {
    double a = 0.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2& u = loop[i];
      const Vec2& v = loop[(i + 1) % loop.size()];
      a += u.x() * v.y() - v.x() * u.y();
    }
    total += 0.5 * a;  // outer CCW positive, holes CW negative
  }
  return total;
}

// ---- simple.grasp.json (fig. A.1) ----

class SimpleModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    result_ = new LoadResult(load_assembly(data("simple.grasp.json")));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static const Assembly& assembly() { return result_->assembly; }
  static LoadResult* result_;
};
LoadResult* SimpleModel::result_ = nullptr;

TEST_F(SimpleModel, NamesAndDeclarations) {
  ASSERT_EQ(assembly().parts.size(), 3u);
  EXPECT_EQ(assembly().name, "simple");
  EXPECT_EQ(assembly().parts[0].name, "block1");
  EXPECT_EQ(assembly().parts[1].name, "block2");
  EXPECT_EQ(assembly().parts[2].name, "peg");
  ASSERT_EQ(assembly().threads.size(), 1u);
  EXPECT_EQ(assembly().threads[0].point, Vec3(20, 0, 20));
  EXPECT_DOUBLE_EQ(assembly().threads[0].pitch, 0.2);
  EXPECT_EQ(assembly().threads[0].hand, Hand::right);
  EXPECT_TRUE(assembly().fixed.empty());
  EXPECT_TRUE(result_->warnings.empty());
}

TEST_F(SimpleModel, BoundingBoxes) {
  const Part& peg = part(assembly(), "peg");
  expect_box(part(assembly(), "block1").mesh.bounding_box(), {-50, -50, 50}, {50, 50, 100}, 1e-9,
             "block1");
  expect_box(part(assembly(), "block2").mesh.bounding_box(), {-50, -50, -50}, {50, 50, 50}, 1e-9,
             "block2");
  // The peg's polygonal circles lie within the deflection inside the exact circle.
  expect_box(peg.mesh.bounding_box(), {0, -20, -20}, {100, 20, 20}, peg.mesh_deflection, "peg");
  EXPECT_NEAR(peg.mesh.bounding_box().lo.x(), 0.0, 1e-9);
  EXPECT_NEAR(peg.mesh.bounding_box().hi.x(), 100.0, 1e-9);
}

TEST_F(SimpleModel, PartsAreWellFormed) {
  for (const Part& p : assembly().parts) check_part(p);
}

TEST_F(SimpleModel, Block1IsSixPlanes) {
  const Part& b = part(assembly(), "block1");
  EXPECT_EQ(b.faces.size(), 6u);
  EXPECT_EQ(count_type(b, SurfaceType::plane), 6);
  EXPECT_NEAR(b.mesh.volume(), 100.0 * 100.0 * 50.0, 1e-6);
}

TEST_F(SimpleModel, Block2HasSevenPlanesAndAHole) {
  const Part& b = part(assembly(), "block2");
  // Six sides of the cube (the +x side with a circular hole) plus the hole's bottom disc.
  EXPECT_EQ(count_type(b, SurfaceType::plane), 7);
  ASSERT_EQ(count_type(b, SurfaceType::cylinder), 1);
  EXPECT_EQ(b.faces.size(), 8u);
  const CylindricalSurface& hole = *cylinders(b).front();
  EXPECT_FALSE(hole.convex);
  EXPECT_NEAR(hole.radius, 20.0, 1e-9);
  EXPECT_NEAR(std::abs(hole.axis.x()), 1.0, 1e-12);
  EXPECT_NEAR(hole.t_max - hole.t_min, 50.0, 1e-9);
  EXPECT_TRUE(hole.angles.full());
  // Its axial interval is x in [0, 50] whichever way the axis points.
  const double x0 = hole.axis_point.x() + hole.axis.x() * hole.t_min;
  const double x1 = hole.axis_point.x() + hole.axis.x() * hole.t_max;
  EXPECT_NEAR(std::min(x0, x1), 0.0, 1e-9);
  EXPECT_NEAR(std::max(x0, x1), 50.0, 1e-9);
  EXPECT_NEAR(hole.axis_point.y(), 0.0, 1e-9);
  EXPECT_NEAR(hole.axis_point.z(), 0.0, 1e-9);

  // The +x face: a square with one hole; its loops enclose the area its triangles cover.
  int found = 0;
  for (const AnalyticFace& f : b.faces) {
    const auto* pl = std::get_if<PlanarSurface>(&f.surface);
    if (pl == nullptr) continue;
    EXPECT_NEAR(loops_area(*pl), face_area(b, f), 1e-6) << pl->normal.transpose();
    if (pl->normal.isApprox(Vec3::UnitX(), 1e-12) && std::abs(pl->offset() - 50.0) < 1e-9) {
      ++found;
      EXPECT_EQ(pl->loops.size(), 2u);
      EXPECT_NEAR(loops_area(*pl), 100.0 * 100.0 - kPi * 400.0, 2 * kPi * 20 * b.mesh_deflection);
    }
    if (pl->normal.isApprox(Vec3::UnitX(), 1e-12) && std::abs(pl->offset()) < 1e-9) {
      ++found;  // the hole bottom, facing +x into the hole
      EXPECT_EQ(pl->loops.size(), 1u);
    }
  }
  EXPECT_EQ(found, 2);
  // Volume: 100^3 minus the hole; the inscribed polygons make the hole smaller by at most
  // (circumference x deflection) per unit length.
  const double exact = 1e6 - kPi * 400.0 * 50.0;
  EXPECT_GE(b.mesh.volume(), exact - 1e-6);
  EXPECT_LE(b.mesh.volume(), exact + 2 * kPi * 20.0 * 50.0 * b.mesh_deflection);
}

TEST_F(SimpleModel, PegIsAConvexCylinder) {
  const Part& peg = part(assembly(), "peg");
  EXPECT_EQ(count_type(peg, SurfaceType::plane), 2);
  ASSERT_EQ(count_type(peg, SurfaceType::cylinder), 1);
  const CylindricalSurface& c = *cylinders(peg).front();
  EXPECT_TRUE(c.convex);
  EXPECT_NEAR(c.radius, 20.0, 1e-9);
  EXPECT_NEAR(std::abs(c.axis.x()), 1.0, 1e-12);
  EXPECT_NEAR(c.t_max - c.t_min, 100.0, 1e-9);
  EXPECT_TRUE(c.angles.full());
  const double exact = kPi * 400.0 * 100.0;
  EXPECT_LE(peg.mesh.volume(), exact + 1e-6);
  EXPECT_GE(peg.mesh.volume(), exact - 2 * kPi * 20.0 * 100.0 * peg.mesh_deflection);
  // The placement is the shape node's, not the part's: the part's own pose stays the identity.
  EXPECT_TRUE(peg.pose.is_identity());
}

// ---- crate.grasp.json (fig. 1.1) ----

class CrateModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    result_ = new LoadResult(load_assembly(data("crate.grasp.json")));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static const Assembly& assembly() { return result_->assembly; }
  static LoadResult* result_;
};
LoadResult* CrateModel::result_ = nullptr;

TEST_F(CrateModel, NamesPosesDeclarations) {
  ASSERT_EQ(assembly().parts.size(), 5u);
  const std::vector<std::string> names = {"box", "cargo", "lid", "screw1", "screw2"};
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(assembly().parts[i].name, names[i]);
  EXPECT_EQ(part(assembly(), "screw1").pose.translation, Vec3(-10, 15, 5));
  EXPECT_EQ(part(assembly(), "screw2").pose.translation, Vec3(-10, 45, 5));
  EXPECT_TRUE(part(assembly(), "screw1").pose.rotation.isIdentity(0.0));
  ASSERT_EQ(assembly().threads.size(), 2u);
  for (const ThreadDeclaration& t : assembly().threads) {
    EXPECT_DOUBLE_EQ(t.pitch, 1.0);
    // On a shank (radius 3 about the line y = 15 or 45, z = 5), inside the floor (x in [0, 25]).
    EXPECT_NEAR(std::hypot(t.point.y() - (t.point.y() < 30 ? 15 : 45), t.point.z() - 5), 3.0,
                1e-12);
    EXPECT_GT(t.point.x(), 0.0);
    EXPECT_LT(t.point.x(), 25.0);
  }
  EXPECT_TRUE(result_->warnings.empty());
}

TEST_F(CrateModel, BoundingBoxesAndVolumes) {
  const Assembly& a = assembly();
  expect_box(part(a, "box").mesh.bounding_box(), {0, 0, 0}, {100, 60, 60}, 1e-9, "box");
  expect_box(part(a, "cargo").mesh.bounding_box(), {10, 10, 10}, {90, 50, 40}, 1e-9, "cargo");
  expect_box(part(a, "lid").mesh.bounding_box(), {-10, 0, 0}, {100, 60, 70}, 1e-9, "lid");
  const Part& s1 = part(a, "screw1");
  expect_box(s1.mesh.bounding_box(), {-15, 9, -1}, {25, 21, 11}, s1.mesh_deflection, "screw1");
  const Part& s2 = part(a, "screw2");
  expect_box(s2.mesh.bounding_box(), {-15, 39, -1}, {25, 51, 11}, s2.mesh_deflection, "screw2");

  // Box: floor 100x60x10, right wall 10x60x50 above it, side walls 90x10x50 each; minus two
  // blind holes of radius 3, 25 deep. The holes' polygons are inscribed: volume a bit larger.
  const double holes = 2 * kPi * 9.0 * 25.0;
  const double box = 60000.0 + 30000.0 + 2 * 45000.0 - holes;
  const Part& b = part(a, "box");
  EXPECT_GE(b.mesh.volume(), box - 1e-6);
  EXPECT_LE(b.mesh.volume(), box + 2 * 2 * kPi * 3.0 * 25.0 * b.mesh_deflection);
  EXPECT_NEAR(part(a, "cargo").mesh.volume(), 80.0 * 40.0 * 30.0, 1e-6);
  const double lid = 60000.0 + 42000.0 - 2 * kPi * 9.0 * 10.0;
  const Part& l = part(a, "lid");
  EXPECT_GE(l.mesh.volume(), lid - 1e-6);
  EXPECT_LE(l.mesh.volume(), lid + 2 * 2 * kPi * 3.0 * 10.0 * l.mesh_deflection);
  const double screw = kPi * 36.0 * 5.0 + kPi * 9.0 * 35.0;
  EXPECT_LE(s1.mesh.volume(), screw + 1e-6);
  EXPECT_GE(s1.mesh.volume(), screw - 2 * kPi * (6.0 * 5.0 + 3.0 * 35.0) * s1.mesh_deflection);
}

TEST_F(CrateModel, FacesOfBoxLidAndScrews) {
  for (const Part& p : assembly().parts) check_part(p);
  // Box, after merging coplanar faces of the four slabs: outside bottom, right, two sides, the
  // U-shaped left end (with the two screw holes) = 5; inside floor top, right wall, two side
  // walls = 4; the U-shaped top of the three walls = 1; the two hole bottoms = 2. Total 12.
  const Part& b = part(assembly(), "box");
  EXPECT_EQ(count_type(b, SurfaceType::plane), 12);
  EXPECT_EQ(count_type(b, SurfaceType::cylinder), 2);
  for (const CylindricalSurface* c : cylinders(b)) {
    EXPECT_FALSE(c->convex);
    EXPECT_NEAR(c->radius, 3.0, 1e-9);
  }
  const Part& lid = part(assembly(), "lid");
  EXPECT_EQ(count_type(lid, SurfaceType::cylinder), 2);
  for (const CylindricalSurface* c : cylinders(lid)) {
    EXPECT_FALSE(c->convex);
    EXPECT_NEAR(c->t_max - c->t_min, 10.0, 1e-9);
  }
  // Lid: an inverted L extruded along y (6 faces of the L profile: 2 ends + 6 sides = 8 planes).
  EXPECT_EQ(count_type(lid, SurfaceType::plane), 8);
  const Part& s = part(assembly(), "screw1");
  // Head: end face, annulus under the head; shank: end face; head and shank cylinders.
  EXPECT_EQ(count_type(s, SurfaceType::plane), 3);
  ASSERT_EQ(count_type(s, SurfaceType::cylinder), 2);
  for (const CylindricalSurface* c : cylinders(s)) {
    EXPECT_TRUE(c->convex);
    EXPECT_NEAR(std::abs(c->axis.x()), 1.0, 1e-12);
    EXPECT_NEAR(c->t_max - c->t_min, c->radius > 4 ? 5.0 : 35.0, 1e-9);
  }
}

// Where the line {(t, y, z)} crosses a closed mesh, sorted: a point (x, y, z) is inside when an
// odd number of crossings lie beyond x. A brute-force oracle independent of the library's
// contact code; the sample lines are offset so that they miss every edge and vertex.
std::vector<double> crossings(const TriangleMesh& m, double y, double z) {
  std::vector<double> xs;
  for (const auto& t : m.triangles) {
    const Vec3& a = m.vertices[t[0]];
    const Vec3& b = m.vertices[t[1]];
    const Vec3& c = m.vertices[t[2]];
    const double d = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
    if (d == 0.0) continue;  // triangle parallel to the line
    const double u = ((y - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (z - a.z())) / d;
    const double v = ((b.y() - a.y()) * (z - a.z()) - (y - a.y()) * (b.z() - a.z())) / d;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
    xs.push_back(a.x() + u * (b.x() - a.x()) + v * (c.x() - a.x()));
  }
  std::sort(xs.begin(), xs.end());
  return xs;
}

bool inside(const std::vector<double>& xs, double x) {
  const auto beyond = xs.end() - std::upper_bound(xs.begin(), xs.end(), x);
  return beyond % 2 == 1;
}

TEST_F(CrateModel, NoInterference) {
  // Sample the overlap of every pair's boxes on a grid offset off every face, and look for a
  // point inside two parts. Points within 0.3 of a screw axis cylinder (r = 3) are skipped: there
  // the shank's and the hole's polygons, both inscribed in the same circle, may cross by the
  // mesh deflection. Overlaps thicker than the 0.9 grid step are found (a lid lowered by 2
  // into the walls is).
  const Assembly& a = assembly();
  const double step = 0.9;
  int samples = 0, inside_some = 0;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    for (std::size_t j = i + 1; j < a.parts.size(); ++j) {
      const Box3 bi = a.parts[i].mesh.bounding_box(), bj = a.parts[j].mesh.bounding_box();
      const Vec3 lo = bi.lo.cwiseMax(bj.lo) - Vec3::Constant(1.0);
      const Vec3 hi = bi.hi.cwiseMin(bj.hi) + Vec3::Constant(1.0);
      if ((lo.array() >= hi.array()).any()) continue;
      for (double y = lo.y() + 0.0789; y < hi.y(); y += step) {
        for (double z = lo.z() + 0.0456; z < hi.z(); z += step) {
          const std::vector<double> xi = crossings(a.parts[i].mesh, y, z);
          const std::vector<double> xj = crossings(a.parts[j].mesh, y, z);
          ASSERT_EQ(xi.size() % 2, 0u) << a.parts[i].name << " y " << y << " z " << z;
          ASSERT_EQ(xj.size() % 2, 0u) << a.parts[j].name << " y " << y << " z " << z;
          const double r = std::hypot(y - (y < 30 ? 15 : 45), z - 5);
          if (std::abs(r - 3.0) < 0.3) continue;
          for (double x = lo.x() + 0.123; x < hi.x(); x += step) {
            ++samples;
            const bool in_i = inside(xi, x), in_j = inside(xj, x);
            inside_some += in_i || in_j ? 1 : 0;
            EXPECT_FALSE(in_i && in_j) << a.parts[i].name << " and " << a.parts[j].name
                                       << " overlap at " << x << ' ' << y << ' ' << z;
          }
        }
      }
    }
  }
  EXPECT_GT(samples, 100000);
  EXPECT_GT(inside_some, samples / 10);  // the oracle does see the parts
}

// ---- features and errors ----

std::string message_of(const fs::path& path) {
  try {
    (void)load_assembly(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GraspJson, PrimitivesExtrusionAndIntersection) {
  const LoadResult r = load_assembly(json_data("primitives.grasp.json"));
  const Assembly& a = r.assembly;
  ASSERT_EQ(a.parts.size(), 5u);
  for (const Part& p : a.parts) check_part(p);
  // Sphere of radius 10 at (0, 0, 100): one full convex spherical face.
  const Part& ball = part(a, "ball");
  ASSERT_EQ(ball.faces.size(), 1u);
  const auto* s = std::get_if<SphericalSurface>(&ball.faces[0].surface);
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->full);
  EXPECT_TRUE(s->convex);
  EXPECT_NEAR((s->center - Vec3(0, 0, 100)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s->radius, 10.0, 1e-12);
  // Cone radius 10 -> 5 over height 10 along +z: apex at z = 20, half-angle atan(1/2).
  const Part& cone = part(a, "cone");
  EXPECT_EQ(count_type(cone, SurfaceType::plane), 2);
  ASSERT_EQ(count_type(cone, SurfaceType::cone), 1);
  for (const AnalyticFace& f : cone.faces) {
    if (const auto* c = std::get_if<ConicalSurface>(&f.surface)) {
      EXPECT_NEAR((c->apex - Vec3(50, 0, 20)).norm(), 0.0, 1e-9);
      EXPECT_NEAR(c->half_angle, std::atan(0.5), 1e-12);
      EXPECT_TRUE(c->convex);
      // Opening towards -z (the radius grows downwards from the apex): t from 10 to 20.
      EXPECT_NEAR(c->axis.z(), -1.0, 1e-12);
      EXPECT_NEAR(c->t_min, 10.0, 1e-9);
      EXPECT_NEAR(c->t_max, 20.0, 1e-9);
    }
  }
  // An L-shaped extrusion with a square hole: area 20*20 - 10*10 - 4*4 = 284, height 5.
  const Part& ell = part(a, "ell");
  EXPECT_NEAR(ell.mesh.volume(), 284.0 * 5.0, 1e-6);
  EXPECT_EQ(count_type(ell, SurfaceType::plane), 2 + 6 + 4);
  expect_box(ell.mesh.bounding_box(), {100, 0, 0}, {120, 20, 5}, 1e-9, "ell");
  // Intersection of two unit-overlap boxes rotated about z by 90 degrees about their centre:
  // the cube [0,10]^3 with [5,15] x [0,10] x [0,10] gives [5,10] x [0,10] x [0,10].
  const Part& both = part(a, "both");
  EXPECT_NEAR(both.mesh.volume(), 500.0, 1e-6);
  expect_box(both.mesh.bounding_box(), {5, 0, 0}, {10, 10, 10}, 1e-9, "both");
  // Axis-angle pose: 90 degrees about z maps the box [0,30] x [0,10] x [0,10] to
  // [-10,0] x [0,30] x [0,10], then moved by (0, 0, 50).
  const Part& turned = part(a, "turned");
  expect_box(turned.mesh.bounding_box(), {-10, 0, 50}, {0, 30, 60}, 1e-9, "turned");
  ASSERT_EQ(a.fixed.size(), 1u);
  EXPECT_EQ(a.fixed[0].a, a.find_part("ball"));
  EXPECT_EQ(a.fixed[0].b, a.find_part("cone"));
  EXPECT_EQ(a.fixed[0].kind, FixedKind::press_fit);
  ASSERT_EQ(a.threads.size(), 1u);
  EXPECT_EQ(a.threads[0].hand, Hand::left);
}

// A revolved ring 10 ≤ r ≤ 14, |z| ≤ 4, minus a torus (centre circle 16, tube 3): a groove 1 deep
// in the outer face. Faces: the two annular planes, the inner cylinder, the outer cylinder above
// and below the groove, and the groove, a concave torus about +z through the origin (its outward normal points to the tube's
// centre). Volume: π(14² − 10²)·8 minus the part of the tube inside r ≤ 14, a circular segment of
// the tube's cross-section (height 1, radius 3) swept about the axis at its centroid's radius.
TEST(GraspJson, RevolveAndTorus) {
  const test::TempDir dir("grasp_json_revolve");
  const std::string file = dir.file("race.grasp.json", R"({"name": "race", "parts": [
      {"name": "race", "shape": {"type": "difference", "of": [
        {"type": "revolve", "points": [[10, -4], [14, -4], [14, 4], [10, 4]]},
        {"type": "torus", "major_radius": 16, "minor_radius": 3}]}}]})");
  const LoadResult loaded = load_assembly(file);
  ASSERT_EQ(loaded.assembly.parts.size(), 1u);
  const Part& race = loaded.assembly.parts[0];
  check_part(race);
  EXPECT_EQ(count_type(race, SurfaceType::plane), 2);
  EXPECT_EQ(count_type(race, SurfaceType::cylinder), 3);  // the groove splits the outer one
  ASSERT_EQ(count_type(race, SurfaceType::torus), 1);
  for (const AnalyticFace& f : race.faces) {
    if (const auto* t = std::get_if<ToroidalSurface>(&f.surface)) {
      EXPECT_LT(t->center.norm(), 1e-9);
      EXPECT_NEAR(std::abs(t->axis.z()), 1.0, 1e-12);
      EXPECT_NEAR(t->major_radius, 16.0, 1e-12);
      EXPECT_NEAR(t->minor_radius, 3.0, 1e-12);
      EXPECT_FALSE(t->convex);
      EXPECT_TRUE(t->angles.full());
    }
  }
  // Segment of a circle of radius 3 cut by a chord 1 from its edge: half-angle θ = acos(2/3),
  // area 9(θ − sin θ cos θ); its centroid lies 2·3·sin³θ / (3(θ − sin θ cos θ)) from the tube's
  // centre, towards the axis (Pappus).
  const double th = std::acos(2.0 / 3.0);
  const double seg = 9.0 * (th - std::sin(th) * std::cos(th));
  const double centroid =
      16.0 - 2.0 * 3.0 * std::pow(std::sin(th), 3) / (3.0 * (th - std::sin(th) * std::cos(th)));
  const double volume = std::numbers::pi * (14.0 * 14.0 - 10.0 * 10.0) * 8.0 -
                        2.0 * std::numbers::pi * centroid * seg;
  EXPECT_NEAR(race.mesh.volume(), volume, 2e-3 * volume);
}

TEST(GraspJson, FileParts) {
  // Parts from files, placed by poses: a CAD file with one part keeps the JSON name, a file with
  // two parts gives "<name>/<inner name>".
  const LoadResult r = load_assembly(json_data("files.grasp.json"));
  const Assembly& a = r.assembly;
  ASSERT_EQ(a.parts.size(), 3u);
  EXPECT_EQ(a.parts[0].name, "pair/two_boxes");
  EXPECT_EQ(a.parts[1].name, "pair/two_boxes-2");
  EXPECT_EQ(a.parts[2].name, "peg");
  // two_boxes.brep: [0,10]^3 and [20,30] x [0,10] x [0,10], moved by (0, 0, 100).
  expect_box(a.parts[0].mesh.bounding_box(), {0, 0, 100}, {10, 10, 110}, 1e-9, "pair/1");
  expect_box(a.parts[1].mesh.bounding_box(), {20, 0, 100}, {30, 10, 110}, 1e-9, "pair/2");
  EXPECT_EQ(a.parts[1].pose.translation, Vec3(0, 0, 100));
  // simple.step's peg (x in [0, 100]) is the only part of peg.grasp.json... here the nested
  // .grasp.json holds just the peg; it is turned 90 degrees about z: x -> y.
  const Part& peg = a.parts[2];
  expect_box(peg.mesh.bounding_box(), {-20, 0, -20}, {20, 100, 20}, peg.mesh_deflection, "peg");
  const auto cyl = cylinders(peg);
  ASSERT_EQ(cyl.size(), 1u);
  EXPECT_NEAR(std::abs(cyl[0]->axis.y()), 1.0, 1e-12);
  ASSERT_EQ(a.threads.size(), 1u);  // the nested file's thread, turned with its part
  EXPECT_NEAR((a.threads[0].point - Vec3(0, 20, 20)).norm(), 0.0, 1e-9);
  check_part(peg);
}

// The optional "up" (docs/grasp-json.md): read with the library's parser; only the file's own
// declaration counts, not that of a file it refers to.
TEST(GraspJson, UpAxisIsOptional) {
  const grasp::test::TempDir dir("grasp_json_test");
  const auto with_up = [&](const std::string& up_field) {
    return dir.file("up.grasp.json", "{\"name\": \"u\", " + up_field +
                                         "\"parts\": [{\"name\": \"a\", \"shape\": "
                                         "{\"type\": \"box\", \"size\": [1, 1, 1]}}]}");
  };
  EXPECT_FALSE(load_assembly(with_up("")).assembly.up.has_value());
  EXPECT_EQ(load_assembly(with_up("\"up\": \"+y\", ")).assembly.up, UpAxis::plus_y);
  EXPECT_EQ(load_assembly(with_up("\"up\": \"-x\", ")).assembly.up, UpAxis::minus_x);
  EXPECT_EQ(load_assembly(with_up("\"up\": \"z\", ")).assembly.up, UpAxis::plus_z);
  const std::string bad = message_of(with_up("\"up\": \"north\", "));
  for (const char* fragment : {"up.grasp.json", "unknown up axis 'north'", "'+y'", "at /up"})
    EXPECT_NE(bad.find(fragment), std::string::npos) << bad;
  const std::string number = message_of(with_up("\"up\": 1, "));
  EXPECT_NE(number.find("at /up"), std::string::npos) << number;
  // A glTF part is y-up in its own file; the .grasp.json that places it declares nothing.
  const std::string gltf = (fs::path(GRASP_TEST_DATA_DIR) / "mesh" / "stacked_y.gltf").string();
  const std::string outer =
      dir.file("outer.grasp.json",
               "{\"name\": \"o\", \"parts\": [{\"name\": \"s\", \"file\": \"" + gltf + "\"}]}");
  EXPECT_FALSE(load_assembly(outer).assembly.up.has_value());
}

struct BadCase {
  const char* file;
  const char* fragment;
};

class BadJson : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadJson, ThrowsOneLineMessage) {
  const fs::path path = json_data(GetParam().file);
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string msg = message_of(path);
  EXPECT_NE(msg.find(GetParam().fragment), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().file), std::string::npos) << msg;  // names the file
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Errors, BadJson,
    ::testing::Values(
        // Line 3 is `  "parts": [1, 2,, 3]`: the second comma of ",," is at column 18.
        BadCase{"syntax.grasp.json", "line 3, column 18: syntax error"},
        BadCase{"unknown_primitive.grasp.json",
                "part 'peg': unknown primitive 'cilinder' (expected box, cylinder, cone, sphere, "
                "torus, extrusion, revolve, union, difference, intersection) at /parts/1/shape"},
        BadCase{"fat_torus.grasp.json",
                "part 'ring': a torus needs minor_radius < major_radius at /parts/0/shape/minor_radius"},
        BadCase{"revolve_across_axis.grasp.json",
                "part 'shaft': a revolve profile point needs radius >= 0 at /parts/0/shape/points/1"},
        BadCase{"missing_field.grasp.json", "part 'peg': missing field 'height' at /parts/0/shape"},
        BadCase{"duplicate.grasp.json",
                "part 'a': duplicate part name (also part 0) at /parts/1/name"},
        BadCase{"string_number.grasp.json",
                "part 'a': expected a number, got string at /parts/0/shape/size/1"},
        BadCase{"unknown_fixed.grasp.json", "fixed pair 0: unknown part 'c' at /fixed/0/parts/1"},
        BadCase{"missing_file.grasp.json", "part 'm': file 'no_such_mesh.stl' not found"},
        BadCase{"negative.grasp.json",
                "part 'a': expected a positive number, got -5 at /parts/0/shape/radius"},
        BadCase{"unknown_field.grasp.json", "part 'a': unknown field 'centre'"},
        BadCase{"bad_boolean.grasp.json",
                "part 'gone': Boolean difference yields no solid at /parts/0/shape"},
        BadCase{"garbage_ref.grasp.json", "part 'g': cannot load file '../occt/garbage.step'"},
        // Line 3 is `  "parts": [{"name": "a", "shape": {"type": "box", "size": [1, 101e308, 1]}}]`:
        // the number starts at column 64. Found by the fuzzer; it was an "internal error" (exit 1).
        BadCase{"number_overflow.grasp.json",
                "line 3, column 64: number overflow parsing '101e308'"},
        // 300 unions, one inside the other, around a box: the bound is 200.
        BadCase{"deep_csg.grasp.json",
                "part 'onion': the shape's unions, differences and intersections nest more than "
                "200 deep at /parts/0/shape/of/0/of/0"}));

}  // namespace
}  // namespace grasp
