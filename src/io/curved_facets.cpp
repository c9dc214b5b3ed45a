// Cylinders, cones, spheres and tori of a mesh-only part, recovered from its facets (issue 11,
// item 3).
//
// A mesh file has only triangles; derive_faces_from_facets merges the coplanar ones back into
// planar faces, so a faceted shaft comes out as one narrow planar face per facet strip. Those
// strips give noisy polyhedral contacts and cross the strips of a hole of the same radius
// (faceting reads as interference). Here they are grouped and fitted:
//
//  1. Grouping: planar faces joined across a manifold edge whose two facets turn by less than
//     kSmoothAngle (30°) are one candidate group (union-find over the faces).
//  2. Fitting, for each model in turn (cylinder, cone, sphere, torus):
//     - cylinder: the facet normals are perpendicular to the axis, so the axis is the
//       eigenvector of the smallest eigenvalue of Σ w n nᵀ (w = facet area);
//     - cone: the normals make a constant angle with the axis, so they lie in a plane
//       n·a = c: the axis is the smallest-eigenvalue eigenvector of the normals' covariance
//       about their mean;
//     - then the axis' position, the radius (and for a cone the slope) by least squares on the
//       vertices: an algebraic circle fit of the vertices projected along the axis as the start,
//       refined by Gauss-Newton on the radial residuals |x − c| − (k t + b) (k = 0 for a
//       cylinder), and then once more with the axis direction free too (the normals' estimate
//       is biased by irregular triangles);
//     - sphere: an algebraic sphere fit of the vertices, refined by Gauss-Newton on |v − c| − R;
//     - torus: the normal lines of a surface of revolution meet its axis, so the axis is the line
//       that best meets the facets' normal lines (linear in its Plücker coordinates); in the
//       meridian half-plane (distance from the axis, height) the vertices then lie on the tube's
//       circle about (R, z₀), fitted algebraically, and Gauss-Newton on the vertices' distances
//       refines centre, axis, R and r. A major radius no larger than the acceptance bound is a
//       sphere's (tried first) and is refused, as are spindle tori (r ≥ R).
//  3. Acceptance (docs/contacts.md, "Curved faces of meshes"): the largest distance e of the
//     group's vertices from the fitted surface is at most max(L, h / 10), h the chord height
//     (largest distance of the facets' edge midpoints and centroids from the surface); the group
//     has at least kMinFaces faces and its normals turn by at least kMinCoverage. A faceting
//     samples its surface at the vertices, so their scatter must be small beside the chord
//     height; a wavy or a twisted strip or a freeform bump leaves vertices far off every model.
//  4. A rejected group with faces much larger than its typical face (a flat tangent to a
//     rounded end, as in a slot) loses its largest face and its pieces are tried again.
//
// The accepted face keeps the group's triangles, from_facets = true and fit_error = e; the part's
// mesh_deflection rises to h + e, so the contact broad phase and the interference check allow
// for the faceting exactly as for a CAD surface meshed with that chord height. Cost: one pass
// over the edges plus O(V) per fit and model, a few fits per group.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/geom/surface.h"
#include "grasp/io/load.h"

namespace grasp {
namespace {

constexpr double kPi = std::numbers::pi;
// Largest turn between adjacent facets of one curved face: 30° (a circle of at least 13 facets).
constexpr double kSmoothAngle = kPi / 6.0;
// Smallest number of planar faces (facet strips) a curved face is fitted to.
constexpr int kMinFaces = 3;
// Smallest turn of the normals over a fitted face: 20°.
constexpr double kMinCoverage = kPi / 9.0;
// Vertices may scatter off the fitted surface by this fraction of the chord height.
constexpr double kScatterFraction = 0.1;
// A face counts as much larger than the group's typical face beyond this many median areas.
constexpr double kLargeFace = 4.0;
constexpr int kGaussNewtonSteps = 20;

struct Group {
  std::vector<int> faces;      // indices into the part's faces
  std::vector<int> triangles;  // sorted
  std::vector<int> vertices;   // sorted, unique
};

struct Fit {
  Surface surface;
  double error = 0.0;  // largest vertex distance
  double sag = 0.0;    // largest distance of edge midpoints and centroids
};

// Frame (e1, e2) perpendicular to the unit axis a.
std::pair<Vec3, Vec3> plane_frame(const Vec3& a) {
  const Vec3 e1 = any_perpendicular(a).normalized();
  return {e1, a.cross(e1)};
}

// Points where the surface is sampled for the chord height: each triangle's edge midpoints and
// centroid (for a strip of two triangles the midpoint of the diagonal is the strip's centre,
// where the chord is farthest from the surface).
std::vector<Vec3> facet_samples(const TriangleMesh& mesh, const std::vector<int>& tris) {
  std::vector<Vec3> out;
  out.reserve(4 * tris.size());
  for (const int t : tris) {
    const Vec3 a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    out.push_back(0.5 * (a + b));
    out.push_back(0.5 * (b + c));
    out.push_back(0.5 * (c + a));
    out.push_back((a + b + c) / 3.0);
  }
  return out;
}

// The 2-D circle through points q by the algebraic (Kåsa) fit: minimises Σ (|q|² − 2 c·q − d)².
std::optional<Vec2> algebraic_circle_center(const std::vector<Vec2>& q) {
  Eigen::MatrixXd m(q.size(), 3);
  Eigen::VectorXd rhs(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    m.row(static_cast<Eigen::Index>(i)) << 2.0 * q[i].x(), 2.0 * q[i].y(), 1.0;
    rhs(static_cast<Eigen::Index>(i)) = q[i].squaredNorm();
  }
  const Eigen::Vector3d x = m.colPivHouseholderQr().solve(rhs);
  if (!x.allFinite()) return std::nullopt;
  return Vec2(x(0), x(1));
}

// Facet normals and areas of a group.
struct Normals {
  std::vector<Vec3> n;
  std::vector<double> w;
  std::vector<Vec3> centroid;
};

Normals group_normals(const TriangleMesh& mesh, const std::vector<int>& tris) {
  Normals out;
  for (const int t : tris) {
    const Vec3 a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const Vec3 cross = (b - a).cross(c - a);
    const double area2 = cross.norm();
    if (area2 <= 0.0) continue;
    out.n.push_back(cross / area2);
    out.w.push_back(0.5 * area2);
    out.centroid.push_back((a + b + c) / 3.0);
  }
  return out;
}

// Smallest-eigenvalue eigenvector of a symmetric 3×3 matrix.
Vec3 smallest_eigenvector(const Eigen::Matrix3d& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
  return solver.eigenvectors().col(0).normalized();
}

// The largest angle between two of the unit vectors' projections on the plane ⟂ axis, as the
// complement of the largest empty gap between their angles (2π when they go all round).
double angular_extent(const std::vector<double>& angles) {
  if (angles.empty()) return 0.0;
  std::vector<double> a = angles;
  std::sort(a.begin(), a.end());
  double gap = a.front() + 2.0 * kPi - a.back();
  for (std::size_t i = 1; i < a.size(); ++i) gap = std::max(gap, a[i] - a[i - 1]);
  return 2.0 * kPi - gap;
}

// The angular range about the axis (origin, axis) covered by the group's vertices, measured from
// `ref`: the circle less the largest gap between the vertices' angles, or a full turn when that
// gap is no wider than the widest facet (the gaps of a closed surface are one facet wide).
AngularRange vertex_angles(const TriangleMesh& mesh, const Group& g, const Vec3& origin,
                           const Vec3& axis, const Vec3& ref) {
  const Vec3 other = axis.cross(ref);
  std::vector<double> va;
  va.reserve(g.vertices.size());
  for (const int v : g.vertices) {
    const Vec3 d = mesh.vertices[v] - origin;
    va.push_back(std::atan2(other.dot(d), ref.dot(d)));
  }
  std::sort(va.begin(), va.end());
  double gap = va.front() + 2.0 * kPi - va.back();
  double gap_end = va.front();
  for (std::size_t i = 1; i < va.size(); ++i) {
    if (va[i] - va[i - 1] > gap) {
      gap = va[i] - va[i - 1];
      gap_end = va[i];
    }
  }
  double widest_facet = 0.0;
  for (const int tri : g.triangles) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    double th[3];
    for (int c = 0; c < 3; ++c) {
      const Vec3 d = mesh.corner(tri, c) - origin;
      th[c] = std::atan2(other.dot(d), ref.dot(d));
    }
    const double top = std::max({th[0], th[1], th[2]});
    for (double& x : th) {
      if (top - x > kPi) x += 2.0 * kPi;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    widest_facet = std::max(widest_facet, hi - lo);
  }
  AngularRange range{0.0, 2.0 * kPi};
  if (gap > widest_facet + 1e-9) {
    range.start = gap_end < 0.0 ? gap_end + 2.0 * kPi : gap_end;
    range.span = 2.0 * kPi - gap;
  }
  return range;
}

// Axisymmetric fit: a cylinder (cone = false) or a cone about the axis direction `a`.
std::optional<Fit> fit_axisymmetric(const TriangleMesh& mesh, const Group& g, const Normals& nm,
                                    Vec3 a, bool cone) {
  // Named, not a structured binding: the lambdas below capture them (Clang 14 cannot capture
  // bindings).
  const auto frame = plane_frame(a);
  const Vec3 u1 = frame.first, u2 = frame.second;
  const std::size_t nv = g.vertices.size();
  std::vector<Vec2> q(nv);
  std::vector<double> t(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3& v = mesh.vertices[g.vertices[i]];
    q[i] = {u1.dot(v), u2.dot(v)};
    t[i] = a.dot(v);
  }
  const std::optional<Vec2> start = algebraic_circle_center(q);
  if (!start) return std::nullopt;
  // Unknowns (cx, cy, b[, k]): residual |q − c| − (k t + b).
  const int np = cone ? 4 : 3;
  Eigen::VectorXd p(np);
  p(0) = start->x();
  p(1) = start->y();
  double mean_r = 0.0;
  for (std::size_t i = 0; i < nv; ++i) mean_r += (q[i] - *start).norm();
  p(2) = mean_r / static_cast<double>(nv);
  if (cone) {
    // Start the slope from a straight-line fit of the radii against t.
    double st = 0, sr = 0, stt = 0, str = 0;
    for (std::size_t i = 0; i < nv; ++i) {
      const double r = (q[i] - *start).norm();
      st += t[i];
      sr += r;
      stt += t[i] * t[i];
      str += t[i] * r;
    }
    const double n = static_cast<double>(nv);
    const double den = n * stt - st * st;
    const double k = den != 0.0 ? (n * str - st * sr) / den : 0.0;
    p(3) = k;
    p(2) = (sr - k * st) / n;
  }
  Eigen::MatrixXd jac(nv, np);
  Eigen::VectorXd res(nv);
  for (int step = 0; step < kGaussNewtonSteps; ++step) {
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec2 d = q[i] - Vec2(p(0), p(1));
      const double r = d.norm();
      const Vec2 u = r > 0.0 ? Vec2(d / r) : Vec2(1.0, 0.0);
      const double k = cone ? p(3) : 0.0;
      const auto row = static_cast<Eigen::Index>(i);
      res(row) = r - (k * t[i] + p(2));
      jac(row, 0) = -u.x();
      jac(row, 1) = -u.y();
      jac(row, 2) = -1.0;
      if (cone) jac(row, 3) = -t[i];
    }
    // Normal equations: the Jacobian's columns are unit-scale (directions, 1, t), so the small
    // system is well conditioned and costs O(V) per step rather than a tall QR.
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd delta = jtj.ldlt().solve(-(jac.transpose() * res));
    if (!delta.allFinite()) return std::nullopt;
    p += delta;
    if (delta.norm() <= 1e-15 * (1.0 + p.norm())) break;
  }
  // The axis direction from the normals is biased where the triangles are irregular (the saddle
  // ends of a pin's hole through a round piston leave it 6e-5 rad off, and the hole 3e-4 off its
  // pin): refine it with the rest, by Gauss-Newton over (cx, cy, b[, k], α, β), the axis
  // a + α u1 + β u2 through cx u1 + cy u2 (numeric Jacobian; the residuals are smooth).
  Vec3 foot = p(0) * u1 + p(1) * u2;  // axis point with a·foot = 0
  {
    const int nq = np + 2;
    Eigen::VectorXd x(nq);
    x.head(np) = p;
    x(np) = 0.0;
    x(np + 1) = 0.0;
    const auto residuals = [&](const Eigen::VectorXd& y, Eigen::VectorXd& r) {
      const Vec3 ax = (a + y(np) * u1 + y(np + 1) * u2).normalized();
      const Vec3 c = y(0) * u1 + y(1) * u2;
      const double k = cone ? y(3) : 0.0;
      for (std::size_t i = 0; i < nv; ++i) {
        const Vec3 d = mesh.vertices[g.vertices[i]] - c;
        const double along = ax.dot(d);
        r(static_cast<Eigen::Index>(i)) = (d - along * ax).norm() - (k * along + y(2));
      }
    };
    Eigen::VectorXd r0(nv), r1(nv), r2(nv);
    Eigen::MatrixXd jn(nv, nq);
    const double scale = std::max(1.0, std::abs(p(2)));
    for (int step = 0; step < kGaussNewtonSteps; ++step) {
      residuals(x, r0);
      for (int j = 0; j < nq; ++j) {
        const double h = (j >= np ? 1e-7 : 1e-7 * scale);
        Eigen::VectorXd y = x;
        y(j) += h;
        residuals(y, r1);
        y(j) -= 2 * h;
        residuals(y, r2);
        jn.col(j) = (r1 - r2) / (2 * h);
      }
      const Eigen::VectorXd delta = (jn.transpose() * jn).ldlt().solve(-(jn.transpose() * r0));
      if (!delta.allFinite()) break;
      Eigen::VectorXd y = x + delta;
      residuals(y, r1);
      if (r1.squaredNorm() > r0.squaredNorm()) break;  // no better: keep what we have
      x = y;
      if (delta.norm() <= 1e-13 * (1.0 + x.norm())) break;
    }
    if (x(np) != 0.0 || x(np + 1) != 0.0) {
      const Vec3 ax = (a + x(np) * u1 + x(np + 1) * u2).normalized();
      const Vec3 c = x(0) * u1 + x(1) * u2;
      a = ax;
      foot = c - a.dot(c) * a;  // the axis point with a·foot = 0 again
      // b is the radius at t = a·(v − c) = a·v − a·c: re-base it on t = a·v.
      if (cone) x(2) -= x(3) * a.dot(c);
      p = x.head(np);
      for (std::size_t i = 0; i < nv; ++i) t[i] = a.dot(mesh.vertices[g.vertices[i]]);
    }
  }
  const auto [e1, e2] = plane_frame(a);
  // Outward normals point away from the axis on a shaft, towards it in a hole.
  double outward = 0.0;
  for (std::size_t i = 0; i < nm.n.size(); ++i) {
    const Vec3 d = nm.centroid[i] - foot;
    outward += nm.w[i] * nm.n[i].dot(d - d.dot(a) * a);
  }
  const bool convex = outward > 0.0;
  std::vector<double> angles;
  angles.reserve(nm.n.size());
  for (const Vec3& n : nm.n) {
    const Vec3 r = convex ? n : Vec3(-n);
    angles.push_back(std::atan2(e2.dot(r), e1.dot(r)));
  }
  if (angular_extent(angles) < kMinCoverage) return std::nullopt;

  Fit fit;
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  if (!cone) {
    const double radius = p(2);
    if (!(radius > 0.0)) return std::nullopt;
    auto distance = [&](const Vec3& v) {
      const Vec3 d = v - foot;
      return std::abs((d - d.dot(a) * a).norm() - radius);
    };
    for (const int v : g.vertices) fit.error = std::max(fit.error, distance(mesh.vertices[v]));
    for (const Vec3& s : facet_samples(mesh, g.triangles)) fit.sag = std::max(fit.sag, distance(s));
    for (const double x : t) {
      t_min = std::min(t_min, x);
      t_max = std::max(t_max, x);
    }
    CylindricalSurface s;
    s.axis_point = foot;
    s.axis = a;
    s.ref = e1;
    s.radius = radius;
    s.t_min = t_min;
    s.t_max = t_max;
    s.convex = convex;
    fit.surface = s;
  } else {
    double k = p(3), b = p(2);
    if (k == 0.0) return std::nullopt;
    // Open the cone towards +axis: flip the axis when the radius shrinks along a.
    Vec3 axis = a;
    if (k < 0.0) axis = -a;
    const double t_apex = -b / k;  // along a, where the radius vanishes
    const Vec3 apex = foot + t_apex * a;
    const double half_angle = std::atan(std::abs(k));
    const double ca = std::cos(half_angle), sa = std::sin(half_angle);
    auto distance = [&](const Vec3& v) {
      const Vec3 d = v - apex;
      const double tt = axis.dot(d);
      const double rho = (d - tt * axis).norm();
      return std::abs(rho * ca - tt * sa);
    };
    for (const int v : g.vertices) {
      fit.error = std::max(fit.error, distance(mesh.vertices[v]));
      const double tt = axis.dot(mesh.vertices[v] - apex);
      t_min = std::min(t_min, tt);
      t_max = std::max(t_max, tt);
    }
    // Every vertex on the nappe that opens towards +axis.
    if (!(t_min > 0.0)) return std::nullopt;
    for (const Vec3& s : facet_samples(mesh, g.triangles)) fit.sag = std::max(fit.sag, distance(s));
    ConicalSurface s;
    s.apex = apex;
    s.axis = axis;
    const auto [f1, f2] = plane_frame(axis);
    (void)f2;
    s.ref = f1;
    s.half_angle = half_angle;
    s.t_min = t_min;
    s.t_max = t_max;
    s.convex = convex;
    fit.surface = s;
  }
  // The angular range from the vertices (measured from the surface's ref about its axis).
  {
    const Vec3 ax = cone ? std::get<ConicalSurface>(fit.surface).axis : a;
    const Vec3 ref = cone ? std::get<ConicalSurface>(fit.surface).ref : e1;
    const AngularRange range = vertex_angles(mesh, g, foot, ax, ref);
    if (auto* c = std::get_if<CylindricalSurface>(&fit.surface)) c->angles = range;
    if (auto* k = std::get_if<ConicalSurface>(&fit.surface)) k->angles = range;
  }
  return fit;
}

std::optional<Fit> fit_sphere(const TriangleMesh& mesh, const MeshTopology& topology,
                              const Group& g, const Normals& nm, const std::vector<int>& in_group) {
  const std::size_t nv = g.vertices.size();
  if (nv < 4) return std::nullopt;
  Eigen::MatrixXd m(nv, 4);
  Eigen::VectorXd rhs(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3& v = mesh.vertices[g.vertices[i]];
    const auto row = static_cast<Eigen::Index>(i);
    m.row(row) << 2.0 * v.x(), 2.0 * v.y(), 2.0 * v.z(), 1.0;
    rhs(row) = v.squaredNorm();
  }
  const Eigen::Vector4d x = m.colPivHouseholderQr().solve(rhs);
  if (!x.allFinite()) return std::nullopt;
  Vec3 c(x(0), x(1), x(2));
  double radius2 = x(3) + c.squaredNorm();
  if (!(radius2 > 0.0)) return std::nullopt;
  double radius = std::sqrt(radius2);
  Eigen::MatrixXd jac(nv, 4);
  Eigen::VectorXd res(nv);
  for (int step = 0; step < kGaussNewtonSteps; ++step) {
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec3 d = mesh.vertices[g.vertices[i]] - c;
      const double r = d.norm();
      const Vec3 u = r > 0.0 ? Vec3(d / r) : Vec3::UnitX();
      const auto row = static_cast<Eigen::Index>(i);
      res(row) = r - radius;
      jac.row(row) << -u.x(), -u.y(), -u.z(), -1.0;
    }
    const Eigen::Matrix4d jtj = jac.transpose() * jac;
    const Eigen::Vector4d delta = jtj.ldlt().solve(-(jac.transpose() * res));
    if (!delta.allFinite()) return std::nullopt;
    c += delta.head<3>();
    radius += delta(3);
    if (delta.norm() <= 1e-15 * (1.0 + c.norm() + radius)) break;
  }
  if (!(radius > 0.0)) return std::nullopt;
  Vec3 mean = Vec3::Zero();
  double outward = 0.0;
  for (std::size_t i = 0; i < nm.n.size(); ++i) {
    mean += nm.w[i] * nm.n[i];
    outward += nm.w[i] * nm.n[i].dot(nm.centroid[i] - c);
  }
  // Coverage: some normal turns by at least half of kMinCoverage from their mean direction (a
  // whole sphere's mean is near zero: every normal is then far from it).
  double widest = 0.0;
  const Vec3 mean_dir = mean.norm() > 0.0 ? Vec3(mean.normalized()) : Vec3::Zero();
  for (const Vec3& n : nm.n) {
    const double turn = mean_dir.isZero() ? kPi : std::acos(std::clamp(n.dot(mean_dir), -1.0, 1.0));
    widest = std::max(widest, 2.0 * turn);
  }
  if (widest < kMinCoverage) return std::nullopt;
  Fit fit;
  auto distance = [&](const Vec3& v) { return std::abs((v - c).norm() - radius); };
  for (const int v : g.vertices) fit.error = std::max(fit.error, distance(mesh.vertices[v]));
  for (const Vec3& s : facet_samples(mesh, g.triangles)) fit.sag = std::max(fit.sag, distance(s));
  SphericalSurface s;
  s.center = c;
  s.radius = radius;
  s.convex = outward > 0.0;
  // Whole sphere: no edge of the group's triangles leads out of the group.
  s.full = true;
  for (const int t : g.triangles) {
    for (const int e : topology.triangle_edges(t)) {
      const MeshTopology::Edge& edge = topology.edges()[e];
      const int other = edge.t0 == t ? edge.t1 : edge.t0;
      if (other < 0 || edge.extra > 0 || in_group[other] == 0) s.full = false;
    }
  }
  fit.surface = s;
  return fit;
}

// Largest turn of the facet normals: twice the largest angle of a normal from their (area
// weighted) mean direction; π when the mean vanishes (a closed surface).
double normal_turn(const Normals& nm) {
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < nm.n.size(); ++i) mean += nm.w[i] * nm.n[i];
  if (!(mean.norm() > 0.0)) return kPi;
  const Vec3 dir = mean.normalized();
  double widest = 0.0;
  for (const Vec3& n : nm.n)
    widest = std::max(widest, 2.0 * std::acos(std::clamp(n.dot(dir), -1.0, 1.0)));
  return widest;
}

// Torus: (centre c, unit axis a, major radius R, minor radius r); a point v at height
// z = a·(v − c) and distance ρ from the axis lies at |hypot(ρ − R, z) − r| from the surface.
struct TorusParams {
  Vec3 center;
  Vec3 axis;
  double major = 0.0, minor = 0.0;
  [[nodiscard]] double distance(const Vec3& v) const {
    const Vec3 d = v - center;
    const double z = axis.dot(d);
    return std::abs(std::hypot((d - z * axis).norm() - major, z) - minor);
  }
};

// The axis of a surface of revolution from its normal lines, which all meet it. The normal line
// (c, n) of a facet meets the line through p along a when (c − p)·(n × a) = 0, that is
// a·(c × n) + n·(p × a) = 0: linear in the axis' Plücker coordinates (a, m = p × a). The axis is
// the smallest-eigenvalue eigenvector of Σ w l lᵀ over l = (c × n, n), in coordinates centred
// on the group and scaled to its size. None when that eigenvector is no line of finite position
// (its direction part a small beside m: normals parallel, as on a plane).
std::optional<std::pair<Vec3, Vec3>> axis_from_normal_lines(const Normals& nm, const Vec3& origin,
                                                            double scale) {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  for (std::size_t i = 0; i < nm.n.size(); ++i) {
    const Vec3 c = (nm.centroid[i] - origin) / scale;
    Eigen::Matrix<double, 6, 1> l;
    l << c.cross(nm.n[i]), nm.n[i];
    m += nm.w[i] * l * l.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> solver(m);
  const Eigen::Matrix<double, 6, 1> x = solver.eigenvectors().col(0);
  const Vec3 a = x.head<3>(), moment = x.tail<3>();
  if (!x.allFinite() || a.norm() < 0.1 * x.norm()) return std::nullopt;
  // m = p × a gives the axis' point nearest the origin: p = a × m / |a|².
  const Vec3 p = origin + scale * a.cross(moment) / a.squaredNorm();
  return std::make_pair(p, Vec3(a.normalized()));
}

// Torus fit: the axis from the normal lines; in the meridian half-plane (ρ, z) the vertices lie
// on the tube's circle about (R, z₀): an algebraic circle fit of them gives R, z₀ and r; then
// Gauss-Newton on the vertices' distances refines all seven parameters (centre, axis, R, r).
std::optional<Fit> fit_torus(const TriangleMesh& mesh, const Group& g, const Normals& nm,
                             double tolerance) {
  const std::size_t nv = g.vertices.size();
  if (nv < 7 || normal_turn(nm) < kMinCoverage) return std::nullopt;
  Vec3 origin = Vec3::Zero();
  for (const int v : g.vertices) origin += mesh.vertices[v];
  origin /= static_cast<double>(nv);
  double scale = 0.0;
  for (const int v : g.vertices) scale = std::max(scale, (mesh.vertices[v] - origin).norm());
  if (!(scale > 0.0)) return std::nullopt;
  const auto line = axis_from_normal_lines(nm, origin, scale);
  if (!line) return std::nullopt;
  TorusParams t;
  t.axis = line->second;
  {
    std::vector<Vec2> q(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec3 d = mesh.vertices[g.vertices[i]] - line->first;
      const double z = t.axis.dot(d);
      q[i] = {(d - z * t.axis).norm(), z};
    }
    const std::optional<Vec2> c = algebraic_circle_center(q);
    if (!c) return std::nullopt;
    double r = 0.0;
    for (const Vec2& x : q) r += (x - *c).norm();
    t.center = line->first + c->y() * t.axis;
    t.major = c->x();
    t.minor = r / static_cast<double>(nv);
  }
  // Gauss-Newton: residual hypot(ρ − R, z) − r; unknowns the centre (3), the axis turned
  // towards b1, b2 ⟂ a (2), R and r. With u, w the unit tube-radial components, ∂/∂c = −(u e +
  // w a) (e the radial unit vector), ∂/∂a·bₖ = (bₖ·d)(w − u z/ρ), ∂/∂R = −u, ∂/∂r = −1.
  Eigen::MatrixXd jac(nv, 7);
  Eigen::VectorXd res(nv);
  for (int step = 0; step < kGaussNewtonSteps; ++step) {
    const auto [b1, b2] = plane_frame(t.axis);
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec3 d = mesh.vertices[g.vertices[i]] - t.center;
      const double z = t.axis.dot(d);
      const Vec3 radial = d - z * t.axis;
      const double rho = radial.norm();
      const Vec3 e = rho > 0.0 ? Vec3(radial / rho) : b1;
      const double q = std::hypot(rho - t.major, z);
      const double u = q > 0.0 ? (rho - t.major) / q : 1.0, w = q > 0.0 ? z / q : 0.0;
      const double tilt = rho > 0.0 ? w - u * z / rho : w;
      const Vec3 dc = -(u * e + w * t.axis);
      const auto row = static_cast<Eigen::Index>(i);
      res(row) = q - t.minor;
      jac.row(row) << dc.x(), dc.y(), dc.z(), b1.dot(d) * tilt, b2.dot(d) * tilt, -u, -1.0;
    }
    const Eigen::Matrix<double, 7, 7> jtj = jac.transpose() * jac;
    const Eigen::Matrix<double, 7, 1> delta = jtj.ldlt().solve(-(jac.transpose() * res));
    if (!delta.allFinite()) return std::nullopt;
    t.center += delta.head<3>();
    t.axis = (t.axis + delta(3) * b1 + delta(4) * b2).normalized();
    t.major += delta(5);
    t.minor += delta(6);
    if (delta.norm() <= 1e-15 * (1.0 + t.center.norm() + t.major + t.minor)) break;
  }
  if (!(t.minor > 0.0) || !std::isfinite(t.major)) return std::nullopt;
  Fit fit;
  for (const int v : g.vertices) fit.error = std::max(fit.error, t.distance(mesh.vertices[v]));
  for (const Vec3& s : facet_samples(mesh, g.triangles)) fit.sag = std::max(fit.sag, t.distance(s));
  // A major radius within the acceptance bound of zero is a sphere (tried before, and kept a
  // sphere); the tube must not reach over the axis (no spindle tori).
  const double bound = std::max(tolerance, kScatterFraction * fit.sag);
  if (!(t.major > bound) || t.minor >= t.major) return std::nullopt;
  // Convex (an O-ring) when the outward normals point away from the centre circle.
  double outward = 0.0;
  for (std::size_t i = 0; i < nm.n.size(); ++i) {
    const Vec3 d = nm.centroid[i] - t.center;
    const Vec3 radial = d - t.axis.dot(d) * t.axis;
    if (!(radial.norm() > 0.0)) continue;
    const Vec3 on_circle = t.center + t.major * radial.normalized();
    outward += nm.w[i] * nm.n[i].dot(nm.centroid[i] - on_circle);
  }
  ToroidalSurface s;
  s.center = t.center;
  s.axis = t.axis;
  s.ref = plane_frame(t.axis).first;
  s.major_radius = t.major;
  s.minor_radius = t.minor;
  s.convex = outward > 0.0;
  s.angles = vertex_angles(mesh, g, t.center, s.axis, s.ref);
  fit.surface = s;
  return fit;
}

// The first model (cylinder, cone, sphere, torus) that passes the acceptance test, if any.
std::optional<Fit> fit_group(const TriangleMesh& mesh, const MeshTopology& topology, const Group& g,
                             const std::vector<int>& in_group, double tolerance) {
  if (static_cast<int>(g.faces.size()) < kMinFaces) return std::nullopt;
  const Normals nm = group_normals(mesh, g.triangles);
  if (nm.n.size() < 3) return std::nullopt;
  auto accepted = [&](const std::optional<Fit>& f) {
    return f && f->error <= std::max(tolerance, kScatterFraction * f->sag);
  };
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  Vec3 mean = Vec3::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < nm.n.size(); ++i) {
    outer += nm.w[i] * nm.n[i] * nm.n[i].transpose();
    mean += nm.w[i] * nm.n[i];
    total += nm.w[i];
  }
  mean /= total;
  std::optional<Fit> f = fit_axisymmetric(mesh, g, nm, smallest_eigenvector(outer), false);
  if (accepted(f)) return f;
  Eigen::Matrix3d centred = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < nm.n.size(); ++i) {
    const Vec3 d = nm.n[i] - mean;
    centred += nm.w[i] * d * d.transpose();
  }
  f = fit_axisymmetric(mesh, g, nm, smallest_eigenvector(centred), true);
  if (accepted(f)) return f;
  f = fit_sphere(mesh, topology, g, nm, in_group);
  if (accepted(f)) return f;
  f = fit_torus(mesh, g, nm, tolerance);
  if (accepted(f)) return f;
  return std::nullopt;
}

struct UnionFind {
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int i, int j) {
    i = find(i);
    j = find(j);
    if (i != j) parent[std::max(i, j)] = std::min(i, j);
  }
  std::vector<int> parent;
};

}  // namespace

int fit_curved_faces(Part& part, double tolerance) {
  const TriangleMesh& mesh = part.mesh;
  const int nt = static_cast<int>(mesh.triangles.size());
  const int nf = static_cast<int>(part.faces.size());
  std::vector<int> face_of(nt, -1);
  for (int f = 0; f < nf; ++f) {
    for (const int t : part.faces[f].triangles) face_of[t] = f;
  }
  auto planar = [&](int f) {
    return f >= 0 && std::holds_alternative<PlanarSurface>(part.faces[f].surface);
  };
  const MeshTopology topology(mesh);
  const double min_cos = std::cos(kSmoothAngle);
  // Smooth edges: manifold, between two planar faces, turning by less than kSmoothAngle.
  std::vector<std::pair<int, int>> smooth;  // (face, face)
  for (const MeshTopology::Edge& e : topology.edges()) {
    if (e.t1 < 0 || e.extra > 0) continue;
    const int f0 = face_of[e.t0], f1 = face_of[e.t1];
    if (f0 == f1 || !planar(f0) || !planar(f1)) continue;
    const Vec3 n0 = mesh.normal(e.t0), n1 = mesh.normal(e.t1);
    // Strictly less than kSmoothAngle: a 12-facet prism (exactly 30°) stays planar.
    if (n0.isZero() || n1.isZero() || n0.dot(n1) <= min_cos + 1e-9) continue;
    smooth.emplace_back(std::min(f0, f1), std::max(f0, f1));
  }
  std::sort(smooth.begin(), smooth.end());
  smooth.erase(std::unique(smooth.begin(), smooth.end()), smooth.end());

  // Connected components of `faces` under the smooth edges, each sorted, in order of their
  // smallest face.
  auto components = [&](const std::vector<int>& faces) {
    std::vector<int> local(nf, -1);
    for (std::size_t i = 0; i < faces.size(); ++i) local[faces[i]] = static_cast<int>(i);
    UnionFind uf(static_cast<int>(faces.size()));
    for (const auto& [a, b] : smooth) {
      if (local[a] >= 0 && local[b] >= 0) uf.join(local[a], local[b]);
    }
    std::vector<std::vector<int>> by_root(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i)
      by_root[uf.find(static_cast<int>(i))].push_back(faces[i]);
    std::vector<std::vector<int>> out;
    for (auto& c : by_root) {
      if (c.size() >= static_cast<std::size_t>(kMinFaces)) {
        std::sort(c.begin(), c.end());
        out.push_back(std::move(c));
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  std::vector<int> candidates;
  for (const auto& [a, b] : smooth) {
    candidates.push_back(a);
    candidates.push_back(b);
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  std::vector<double> face_area(nf, 0.0);
  for (int t = 0; t < nt; ++t) {
    if (face_of[t] >= 0) face_area[face_of[t]] += mesh.area(t);
  }
  std::vector<int> in_group(nt, 0);
  struct Accepted {
    std::vector<int> faces;
    AnalyticFace face;
    double deflection;
  };
  std::vector<Accepted> accepted;
  std::vector<std::vector<int>> work = components(candidates);
  while (!work.empty()) {
    std::vector<int> faces = std::move(work.back());
    work.pop_back();
    Group g;
    g.faces = faces;
    for (const int f : faces) {
      for (const int t : part.faces[f].triangles) {
        g.triangles.push_back(t);
        for (const int v : mesh.triangles[t]) g.vertices.push_back(v);
      }
    }
    std::sort(g.triangles.begin(), g.triangles.end());
    std::sort(g.vertices.begin(), g.vertices.end());
    g.vertices.erase(std::unique(g.vertices.begin(), g.vertices.end()), g.vertices.end());
    for (const int t : g.triangles) in_group[t] = 1;
    std::optional<Fit> fit = fit_group(mesh, topology, g, in_group, tolerance);
    for (const int t : g.triangles) in_group[t] = 0;
    if (fit) {
      AnalyticFace face{fit->surface, g.triangles, true, fit->error};
      accepted.push_back({faces, std::move(face), fit->sag + fit->error});
      continue;
    }
    // Rejected: drop the largest face if it is much larger than the typical one, and try the
    // pieces that are left.
    std::vector<double> areas;
    for (const int f : faces) areas.push_back(face_area[f]);
    std::vector<double> sorted = areas;
    std::nth_element(sorted.begin(),
                     sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const auto largest = std::max_element(areas.begin(), areas.end()) - areas.begin();
    if (areas[largest] <= kLargeFace * median) continue;
    faces.erase(faces.begin() + largest);
    for (std::vector<int>& piece : components(faces)) work.push_back(std::move(piece));
  }
  if (accepted.empty()) return 0;
  // Each fitted face takes the place of its first member; the other members go.
  std::vector<int> replaced_by(nf, -1);  // index into accepted, for every member face
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    for (const int f : accepted[i].faces) replaced_by[f] = static_cast<int>(i);
  }
  std::vector<AnalyticFace> faces;
  faces.reserve(static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const int i = replaced_by[f];
    if (i < 0) {
      faces.push_back(std::move(part.faces[f]));
    } else if (accepted[i].faces.front() == f) {
      faces.push_back(std::move(accepted[i].face));
      part.mesh_deflection = std::max(part.mesh_deflection, accepted[i].deflection);
    }
  }
  part.faces = std::move(faces);
  return static_cast<int>(accepted.size());
}

}  // namespace grasp
