// Cylinders, cones, spheres and tori recognised among the facets of mesh-only parts
// (fit_curved_faces). Each mesh is generated here with its vertices on a known surface, so the
// fitted parameters are checked against the generating ones, and the chord height against
// r·(1 − cos(π/n)) worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <variant>
#include <vector>

#include "grasp/io/load.h"
#include "support/solids.h"

namespace grasp {
namespace {

constexpr double kPi = std::numbers::pi;

template <class S>
std::vector<const S*> faces_of(const Part& p) {
  std::vector<const S*> out;
  for (const AnalyticFace& f : p.faces)
    if (const auto* s = std::get_if<S>(&f.surface)) out.push_back(s);
  return out;
}

const AnalyticFace* face_with(const Part& p, SurfaceType type) {
  for (const AnalyticFace& f : p.faces)
    if (surface_type(f.surface) == type) return &f;
  return nullptr;
}

double line_distance(const Vec3& p, const Vec3& point, const Vec3& axis) {
  const Vec3 d = p - point;
  return (d - d.dot(axis) * axis).norm();
}

// A solid cylinder (r_in = 0) or tube with `segments` facets, faces derived from the facets only.
Part faceted_tube(double r_in, double r_out, int segments, const Vec3& base = Vec3::Zero(),
                  const Vec3& axis = Vec3::UnitZ(), double height = 40.0) {
  test::TubeSpec s;
  s.base = base;
  s.axis = axis.normalized();
  s.ref = any_perpendicular(s.axis).normalized();
  s.r_in = r_in;
  s.r_out = r_out;
  s.height = height;
  s.segments = segments;
  return test::make_tube("tube", s, /*analytic=*/false);
}

// A solid of revolution about +z through rings (radius, z), bottom to top, with `segments`
// facets per turn; closed by the bottom and top polygons.
Part revolved(const std::vector<std::pair<double, double>>& rings, int segments) {
  std::vector<Vec3> v;
  for (const auto& [r, z] : rings) {
    for (int j = 0; j < segments; ++j) {
      const double th = 2 * kPi * j / segments;
      v.emplace_back(r * std::cos(th), r * std::sin(th), z);
    }
  }
  std::vector<std::vector<int>> faces;
  const int n = segments;
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    const int a = static_cast<int>(i) * n, b = a + n;
    for (int j = 0; j < n; ++j) faces.push_back({a + j, a + (j + 1) % n, b + (j + 1) % n, b + j});
  }
  std::vector<int> bottom, top;
  for (int j = 0; j < n; ++j) {
    bottom.push_back(n - 1 - j);
    top.push_back(static_cast<int>(rings.size() - 1) * n + j);
  }
  faces.push_back(bottom);
  faces.push_back(top);
  return test::make_polyhedron("revolved", v, faces);
}

// A torus about +z: major radius R, minor r, n × m quads (each an isosceles trapezoid, planar).
Part torus(double big_r, double small_r, int n, int m) {
  std::vector<Vec3> v;
  for (int i = 0; i < n; ++i) {
    const double u = 2 * kPi * i / n;
    for (int j = 0; j < m; ++j) {
      const double w = 2 * kPi * j / m;
      const double rho = big_r + small_r * std::cos(w);
      v.emplace_back(rho * std::cos(u), rho * std::sin(u), small_r * std::sin(w));
    }
  }
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const int i1 = (i + 1) % n, j1 = (j + 1) % m;
      faces.push_back({i * m + j, i1 * m + j, i1 * m + j1, i * m + j1});
    }
  }
  return test::make_polyhedron("torus", v, faces);
}

constexpr double kTol = 1e-6;  // the length tolerance passed to the fit

TEST(CurvedFacets, TwentyFourFacetShaftIsOneCylinder) {
  Part p = faceted_tube(0.0, 18.0, 24);
  ASSERT_EQ(p.faces.size(), 26u);  // 24 strips and 2 caps before the fit
  EXPECT_EQ(fit_curved_faces(p, kTol), 1);
  ASSERT_EQ(p.faces.size(), 3u);  // the side and the two caps
  const auto cyl = faces_of<CylindricalSurface>(p);
  ASSERT_EQ(cyl.size(), 1u);
  const CylindricalSurface& c = *cyl[0];
  EXPECT_NEAR(c.radius, 18.0, 1e-9);
  EXPECT_NEAR(std::abs(c.axis.dot(Vec3::UnitZ())), 1.0, 1e-12);
  EXPECT_NEAR(line_distance(Vec3::Zero(), c.axis_point, c.axis), 0.0, 1e-9);
  EXPECT_NEAR(c.t_max - c.t_min, 40.0, 1e-9);
  EXPECT_TRUE(c.convex);
  EXPECT_TRUE(c.angles.full());
  const AnalyticFace* f = face_with(p, SurfaceType::cylinder);
  EXPECT_TRUE(f->from_facets);
  EXPECT_EQ(f->triangles.size(), 48u);
  EXPECT_LT(f->fit_error, 1e-9);
  // Chord height of 24 facets on radius 18: 18 (1 − cos 7.5°).
  EXPECT_NEAR(p.mesh_deflection, 18.0 * (1 - std::cos(kPi / 24)), 1e-9);
  EXPECT_EQ(faces_of<PlanarSurface>(p).size(), 2u);
}

TEST(CurvedFacets, FortyFourFacetHoleOnATiltedAxisIsAConcaveCylinder) {
  const Vec3 axis = Vec3(1, 2, 3).normalized(), base(5, -3, 7);
  Part p = faceted_tube(18.0, 30.0, 44, base, axis, 25.0);
  EXPECT_EQ(fit_curved_faces(p, kTol), 2);
  const auto cyl = faces_of<CylindricalSurface>(p);
  ASSERT_EQ(cyl.size(), 2u);
  int holes = 0;
  for (const CylindricalSurface* c : cyl) {
    const double r = c->convex ? 30.0 : 18.0;
    holes += c->convex ? 0 : 1;
    EXPECT_NEAR(c->radius, r, 1e-9);
    EXPECT_NEAR(c->axis.cross(axis).norm(), 0.0, 1e-9);
    EXPECT_NEAR(line_distance(base, c->axis_point, c->axis), 0.0, 1e-9);
    EXPECT_NEAR(c->t_max - c->t_min, 25.0, 1e-9);
    EXPECT_TRUE(c->angles.full());
  }
  EXPECT_EQ(holes, 1);
  // The outer surface's chord height is the larger: 30 (1 − cos(π/44)).
  EXPECT_NEAR(p.mesh_deflection, 30.0 * (1 - std::cos(kPi / 44)), 1e-9);
}

TEST(CurvedFacets, HalfTubeKeepsItsAngularRange) {
  test::TubeSpec s;
  s.r_in = 0.0;
  s.r_out = 10.0;
  s.height = 20.0;
  s.start = 0.0;
  s.span = kPi;  // a half cylinder: the curved side covers angles [0, π] about +z from +x
  s.segments = 48;
  Part p = test::make_tube("half", s, false);
  EXPECT_EQ(fit_curved_faces(p, kTol), 1);
  const auto cyl = faces_of<CylindricalSurface>(p);
  ASSERT_EQ(cyl.size(), 1u);
  const CylindricalSurface& c = *cyl[0];
  EXPECT_NEAR(c.radius, 10.0, 1e-9);
  EXPECT_NEAR(c.angles.span, kPi, 1e-9);
  // The arc's start, seen from the face's own frame, is the direction +x.
  const Vec3 axis = c.axis.normalized();
  const Vec3 e1 = (c.ref - c.ref.dot(axis) * axis).normalized(), e2 = axis.cross(e1);
  const Vec3 first = std::cos(c.angles.start) * e1 + std::sin(c.angles.start) * e2;
  const Vec3 last =
      std::cos(c.angles.start + c.angles.span) * e1 + std::sin(c.angles.start + c.angles.span) * e2;
  // Whichever way the fitted axis points, the arc runs from +x to −x through +y.
  const Vec3 mid = std::cos(c.angles.start + 0.5 * c.angles.span) * e1 +
                   std::sin(c.angles.start + 0.5 * c.angles.span) * e2;
  EXPECT_NEAR(mid.dot(Vec3::UnitY()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(first.dot(Vec3::UnitX())), 1.0, 1e-9);
  EXPECT_NEAR(first.dot(last), -1.0, 1e-9);
}

TEST(CurvedFacets, FloatRoundedCylinderIsStillOneCylinder) {
  // Coordinates rounded to float, as a binary STL stores them: scatter of about 4e-6 at 100.
  Part p = faceted_tube(0.0, 18.0, 24, Vec3(100, 50, 20));
  for (Vec3& v : p.mesh.vertices) v = v.cast<float>().cast<double>();
  p = test::as_mesh(std::move(p), 1e-5);
  const double tol = 1e-5;
  EXPECT_EQ(fit_curved_faces(p, tol), 1);
  const auto cyl = faces_of<CylindricalSurface>(p);
  ASSERT_EQ(cyl.size(), 1u);
  EXPECT_NEAR(cyl[0]->radius, 18.0, 1e-5);
  EXPECT_NEAR(line_distance(Vec3(100, 50, 20), cyl[0]->axis_point, cyl[0]->axis), 0.0, 1e-5);
  const AnalyticFace* f = face_with(p, SurfaceType::cylinder);
  EXPECT_GT(f->fit_error, 0.0);
  EXPECT_LT(f->fit_error, 1e-5);
}

TEST(CurvedFacets, FrustumIsACone) {
  // Radius 10 at z = 0 to 5 at z = 10: apex at z = 20, opening towards −z, half-angle atan(1/2).
  Part p = revolved({{10.0, 0.0}, {5.0, 10.0}}, 32);
  EXPECT_EQ(fit_curved_faces(p, kTol), 1);
  const auto cones = faces_of<ConicalSurface>(p);
  ASSERT_EQ(cones.size(), 1u);
  const ConicalSurface& k = *cones[0];
  EXPECT_NEAR(k.half_angle, std::atan(0.5), 1e-9);
  EXPECT_NEAR((k.apex - Vec3(0, 0, 20)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(k.axis.dot(-Vec3::UnitZ()), 1.0, 1e-12);
  EXPECT_NEAR(k.t_min, 10.0, 1e-9);
  EXPECT_NEAR(k.t_max, 20.0, 1e-9);
  EXPECT_TRUE(k.convex);
  EXPECT_TRUE(k.angles.full());
  EXPECT_TRUE(faces_of<CylindricalSurface>(p).empty());
}

TEST(CurvedFacets, UvSphereIsOneFullSphere) {
  Part p = test::make_ball("ball", Vec3(1, 2, 3), 6.0, 16, /*analytic=*/false);
  EXPECT_EQ(fit_curved_faces(p, kTol), 1);
  ASSERT_EQ(p.faces.size(), 1u);
  const auto* s = std::get_if<SphericalSurface>(&p.faces[0].surface);
  ASSERT_NE(s, nullptr);
  EXPECT_NEAR((s->center - Vec3(1, 2, 3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s->radius, 6.0, 1e-9);
  EXPECT_TRUE(s->convex);
  EXPECT_TRUE(s->full);
  EXPECT_EQ(p.faces[0].triangles.size(), p.mesh.triangles.size());
  EXPECT_GT(p.mesh_deflection, 0.0);
  EXPECT_LT(p.mesh_deflection, 6.0 * (1 - std::cos(kPi / 16)));  // within one ring's sag
}

TEST(CurvedFacets, BoxHasNoCurvedFace) {
  Part p = test::make_box("box", Vec3(0, 0, 0), Vec3(3, 2, 1), /*analytic=*/false);
  EXPECT_EQ(fit_curved_faces(p, kTol), 0);
  EXPECT_EQ(p.faces.size(), 6u);
  EXPECT_EQ(p.mesh_deflection, 0.0);
}

TEST(CurvedFacets, CoarsePrismIsNotACylinder) {
  // Twelve facets turn by 30°, the limit: a dodecagonal prism stays planar.
  Part p = faceted_tube(0.0, 18.0, 12);
  EXPECT_EQ(fit_curved_faces(p, kTol), 0);
  EXPECT_EQ(p.faces.size(), 14u);
}

TEST(CurvedFacets, FullTorusIsOneTorus) {
  Part p = torus(20.0, 5.0, 36, 18);  // 10° and 20° between neighbouring facets
  EXPECT_EQ(fit_curved_faces(p, kTol), 1);
  ASSERT_EQ(p.faces.size(), 1u);
  const auto* t = std::get_if<ToroidalSurface>(&p.faces[0].surface);
  ASSERT_NE(t, nullptr);
  // The vertices are on the generating torus: its parameters come back to rounding.
  EXPECT_NEAR(t->major_radius, 20.0, 1e-9);
  EXPECT_NEAR(t->minor_radius, 5.0, 1e-9);
  EXPECT_NEAR(std::abs(t->axis.dot(Vec3::UnitZ())), 1.0, 1e-12);
  EXPECT_NEAR(t->center.norm(), 0.0, 1e-9);
  EXPECT_TRUE(t->convex);
  EXPECT_TRUE(t->angles.full());
  EXPECT_TRUE(p.faces[0].from_facets);
  EXPECT_LT(p.faces[0].fit_error, 1e-9);
  EXPECT_EQ(p.faces[0].triangles.size(), p.mesh.triangles.size());
  // Chord height: at least that of the outer equator's 36 chords, 25 (1 − cos 5°), at most that
  // plus the tube's 18-chord sag 5 (1 − cos 10°).
  EXPECT_GE(p.mesh_deflection, 25.0 * (1 - std::cos(kPi / 36)) - 1e-12);
  EXPECT_LE(p.mesh_deflection, 25.0 * (1 - std::cos(kPi / 36)) + 5.0 * (1 - std::cos(kPi / 18)));
}

TEST(CurvedFacets, BearingGrooveOnATiltedAxisIsAConcaveTorus) {
  const Vec3 axis = Vec3(1, 2, 3).normalized(), centre(5, -3, 7);
  Part p = test::make_grooved_ring(48, 8, centre, axis);  // 7.5° and 12.05° between facets
  // The bore, the two lands at r = 14 and the groove; the flat ends stay planar.
  EXPECT_EQ(fit_curved_faces(p, kTol), 4);
  const auto tori = faces_of<ToroidalSurface>(p);
  ASSERT_EQ(tori.size(), 1u);
  const ToroidalSurface& t = *tori[0];
  EXPECT_NEAR(t.major_radius, 16.0, 1e-9);
  EXPECT_NEAR(t.minor_radius, 3.0, 1e-9);
  EXPECT_NEAR(t.axis.cross(axis).norm(), 0.0, 1e-9);
  EXPECT_NEAR((t.center - centre).norm(), 0.0, 1e-9);
  EXPECT_FALSE(t.convex);  // a groove: the outward normal points to the tube's centre
  EXPECT_TRUE(t.angles.full());
  const AnalyticFace* f = face_with(p, SurfaceType::torus);
  EXPECT_TRUE(f->from_facets);
  EXPECT_LT(f->fit_error, 1e-9);
  EXPECT_EQ(f->triangles.size(), 2u * 48 * 8);
  EXPECT_EQ(faces_of<CylindricalSurface>(p).size(), 3u);
  EXPECT_EQ(faces_of<PlanarSurface>(p).size(), 2u);
  // The largest chord height is on the lands' r = 14 circles, 14 (1 − cos 3.75°) ≈ 0.030; the
  // groove's chords sag less: its tube chords by 3 (1 − cos 6.03°) ≈ 0.017 and its circles, of
  // radii 13 to 14, no more than the lands'; a quad's centre by at most the sum of the two.
  EXPECT_GE(p.mesh_deflection, 14.0 * (1 - std::cos(kPi / 48)) - 1e-12);
  EXPECT_LE(p.mesh_deflection,
            14.0 * (1 - std::cos(kPi / 48)) + 3.0 * (1 - std::cos(std::acos(2.0 / 3.0) / 8)));
}

TEST(CurvedFacets, FloatRoundedGrooveIsStillATorus) {
  // Coordinates rounded to float as in a binary STL, the ring 100 from the origin: a scatter of
  // a few 1e-6, under the acceptance bound max(L, h/10) with h ≥ 0.017.
  Part p = test::make_grooved_ring(48, 8, Vec3(100, 50, 20), Vec3::UnitZ());
  for (Vec3& v : p.mesh.vertices) v = v.cast<float>().cast<double>();
  p = test::as_mesh(std::move(p), 1e-5);
  EXPECT_EQ(fit_curved_faces(p, 1e-5), 4);
  const auto tori = faces_of<ToroidalSurface>(p);
  ASSERT_EQ(tori.size(), 1u);
  EXPECT_NEAR(tori[0]->major_radius, 16.0, 1e-4);
  EXPECT_NEAR(tori[0]->minor_radius, 3.0, 1e-4);
  EXPECT_NEAR((tori[0]->center - Vec3(100, 50, 20)).norm(), 0.0, 1e-4);
  const AnalyticFace* f = face_with(p, SurfaceType::torus);
  EXPECT_GT(f->fit_error, 0.0);
  EXPECT_LT(f->fit_error, 1e-5);
}

TEST(CurvedFacets, CylinderAndSphereAreNoTori) {
  Part shaft = faceted_tube(0.0, 18.0, 24);
  EXPECT_EQ(fit_curved_faces(shaft, kTol), 1);
  EXPECT_EQ(faces_of<CylindricalSurface>(shaft).size(), 1u);
  EXPECT_TRUE(faces_of<ToroidalSurface>(shaft).empty());
  Part ball = test::make_ball("ball", Vec3(1, 2, 3), 6.0, 16, /*analytic=*/false);
  EXPECT_EQ(fit_curved_faces(ball, kTol), 1);
  EXPECT_EQ(faces_of<SphericalSurface>(ball).size(), 1u);
  EXPECT_TRUE(faces_of<ToroidalSurface>(ball).empty());
  // A band of a sphere (latitudes −60° to 60° in 15° steps) is a torus of major radius 0: it
  // stays a sphere.
  std::vector<std::pair<double, double>> band;
  for (int k = 0; k <= 8; ++k) {
    const double lat = -kPi / 3 + kPi / 12 * k;
    band.emplace_back(6 * std::cos(lat), 6 * std::sin(lat));
  }
  Part zone = revolved(band, 48);
  EXPECT_EQ(fit_curved_faces(zone, kTol), 1);
  EXPECT_EQ(faces_of<SphericalSurface>(zone).size(), 1u);
  EXPECT_TRUE(faces_of<ToroidalSurface>(zone).empty());
}

TEST(CurvedFacets, FreeformBumpIsNoTorus) {
  // A block 20 × 20 whose top is the elliptic bump z = 10 + 3 exp(−x²/100 − y²/25), 24 × 24
  // quads each split in two: its facets turn gently (slopes up to about 27°, one group), but the
  // bump is no surface of revolution — its normals meet no common line — so its vertices stay
  // farther than a tenth of the chord height from every model's best fit.
  const int n = 24;
  std::vector<Vec3> v;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double x = -10 + 20.0 * i / n, y = -10 + 20.0 * j / n;
      v.emplace_back(x, y, 10 + 3 * std::exp(-x * x / 100 - y * y / 25));
    }
  }
  const int c0 = static_cast<int>(v.size());
  for (const auto& [x, y] : {std::pair{-10, -10}, {10, -10}, {10, 10}, {-10, 10}})
    v.emplace_back(x, y, 0);
  auto at = [&](int i, int j) { return i * (n + 1) + j; };
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  faces.push_back({c0, c0 + 3, c0 + 2, c0 + 1});  // bottom
  // The four sides, each a bottom edge and the top's boundary above it (fans from a corner).
  std::vector<int> south = {c0, c0 + 1}, east = {c0 + 1, c0 + 2}, north = {c0 + 2, c0 + 3},
                   west = {c0 + 3, c0};
  for (int k = n; k >= 0; --k) {
    south.push_back(at(k, 0));
    east.push_back(at(n, k));
    north.push_back(at(n - k, n));
    west.push_back(at(0, n - k));
  }
  faces.push_back(south);
  faces.push_back(east);
  faces.push_back(north);
  faces.push_back(west);
  Part p = test::as_mesh(test::make_polyhedron("bump", v, faces));
  EXPECT_EQ(fit_curved_faces(p, kTol), 0);
  EXPECT_TRUE(faces_of<ToroidalSurface>(p).empty());
  EXPECT_TRUE(faces_of<SphericalSurface>(p).empty());
  EXPECT_TRUE(faces_of<CylindricalSurface>(p).empty());
  EXPECT_TRUE(faces_of<ConicalSurface>(p).empty());
}

TEST(CurvedFacets, WavyShaftIsNotACylinder) {
  // Radius 18 + a sin(z / 3) over z in [0, 30]: the rings turn gently (a = 0.5 tilts the
  // facets by at most atan(a/3) ≈ 9.5°), but the vertices leave every cylinder and cone by
  // about a, far beyond a tenth of the 44-facet chord height (0.0046).
  std::vector<std::pair<double, double>> rings;
  for (int i = 0; i <= 30; ++i) rings.emplace_back(18.0 + 0.5 * std::sin(i / 3.0), i);
  Part p = revolved(rings, 44);
  EXPECT_EQ(fit_curved_faces(p, kTol), 0);
  EXPECT_TRUE(faces_of<CylindricalSurface>(p).empty());
  EXPECT_TRUE(faces_of<ConicalSurface>(p).empty());
  EXPECT_TRUE(faces_of<SphericalSurface>(p).empty());
  EXPECT_TRUE(faces_of<ToroidalSurface>(p).empty());
}

TEST(CurvedFacets, SlotKeepsItsFlatsAndFitsItsRoundEnds) {
  // A stadium prism: two flats 40 long tangent to two half cylinders of radius 5 (24 facets a
  // half turn) about x = 0 and x = 40. The flats join the ends smoothly (7.5°), so the first group
  // is the whole side; it is rejected, loses the large flats, and the ends fit.
  std::vector<Vec3> v;
  const int half = 24;
  auto ring = [&](double z) {
    for (int j = 0; j <= half; ++j) {  // right end, from −y round +x to +y
      const double th = -kPi / 2 + kPi * j / half;
      v.emplace_back(40 + 5 * std::cos(th), 5 * std::sin(th), z);
    }
    for (int j = 0; j <= half; ++j) {  // left end, from +y round −x to −y
      const double th = kPi / 2 + kPi * j / half;
      v.emplace_back(5 * std::cos(th), 5 * std::sin(th), z);
    }
  };
  ring(0.0);
  ring(10.0);
  const int n = 2 * (half + 1);
  std::vector<std::vector<int>> faces;
  for (int j = 0; j < n; ++j) faces.push_back({j, (j + 1) % n, n + (j + 1) % n, n + j});
  std::vector<int> bottom, top;
  for (int j = 0; j < n; ++j) {
    bottom.push_back(n - 1 - j);
    top.push_back(n + j);
  }
  faces.push_back(bottom);
  faces.push_back(top);
  Part p = test::make_polyhedron("slot", v, faces);
  EXPECT_EQ(fit_curved_faces(p, kTol), 2);
  const auto cyl = faces_of<CylindricalSurface>(p);
  ASSERT_EQ(cyl.size(), 2u);
  for (const CylindricalSurface* c : cyl) {
    EXPECT_NEAR(c->radius, 5.0, 1e-9);
    EXPECT_NEAR(c->angles.span, kPi, 1e-9);
    const double d0 = line_distance(Vec3(0, 0, 0), c->axis_point, c->axis);
    const double d40 = line_distance(Vec3(40, 0, 0), c->axis_point, c->axis);
    EXPECT_NEAR(std::min(d0, d40), 0.0, 1e-9);
  }
  EXPECT_EQ(faces_of<PlanarSurface>(p).size(), 4u);  // two flats, bottom and top
}

}  // namespace
}  // namespace grasp
