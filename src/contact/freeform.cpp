// Contacts of freeform faces (B-spline and other surfaces that are no plane, cylinder, cone,
// sphere or torus) with faces of any type, by sampling the touching region (docs/contacts.md,
// "Freeform faces"; the error bound is in docs/tolerances.md).
//
// Candidates. Every mesh vertex of a CAD face lies on its exact surface. A vertex p of one face
// X (among the triangles the broad phase paired) is a candidate sample of the contact of X with
// the other face Y when
//  - p lies within s = L + both parts' mesh deflections of Y: of Y's exact surface where Y is
//    analytic (and then also of Y's triangles, which bound its extent), else of Y's triangles;
//    the sign of the distance is not asked for, so a vertex up to s inside Y counts, one deeper
//    is interference and no contact;
//  - the exact outward normals of X at p and of Y at the foot of p are opposed within the
//    angular tolerance plus the two faces' normal steps (the largest angle between the exact
//    normals at the corners of one of the face's paired triangles): at a point of the true
//    contact region the two normals are exactly opposed, and a sample is at most one triangle
//    away from it. This keeps out the side faces that meet the contact region along an edge.
// X's exact normal is analytic, or the face's exact vertex normal (FreeformSurface::normals);
// Y's at the foot is analytic, or the normals at the corners of Y's nearest triangle
// interpolated barycentrically. A freeform face without exact normals (a mesh file's) takes no
// part.
//
// Constraint normal. Each sample's point-plane constraint takes the normal of the flatter side,
// the face whose normal step is less than half the other's (a ball on a B-spline plane: the
// plane's, so the cone is the half-space), else the analytic one (a B-spline shaft in a bore:
// the bore's radial normal), and X's own exact normal at p between two freeform faces.
//
// Touching. Of these candidates, the samples are those whose gap exceeds the pair's smallest gap
// by at most L, up to the errors of the two gaps (0 against an analytic surface, the chord height
// of the nearest triangle against a freeform face's triangles): all vertices of a conformal
// contact (a shaft in its bore), the vertex nearest a point of contact (a ball on a plane; the
// vertices around it do not touch, and as constraints would stop the ball rolling). A line of
// contact (a ball in a conical seat) may fall between the vertices: a vertex within l/2 of it (l
// the triangles' size) is at most κ(l/2)²/2 = κl²/8 = h off the other surface (κ the curvature,
// h the chord height), so the local minima of the gap over the face's mesh that are within h of
// the smallest are samples too.
//
// Reduction. Of all samples of a face pair, at most kMaxSamples are kept, by farthest-point
// selection in the metric |p − q| / D + |n − m| (D the samples' diameter), starting from the
// sample farthest from their centroid, so that the kept constraints span the region's extent and
// its normals.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <variant>

#include "contact/detail/rules.h"
#include "grasp/geom/bvh.h"
#include "grasp/geom/distance.h"

namespace grasp::detail {
namespace {

constexpr int kMaxSamples = 24;

// The signed distance of p from an analytic surface (positive on the side of the outward
// normal) and the outward unit normal at the foot of p; nullopt for a freeform surface or where
// the foot is not unique (p on a cylinder's axis, a sphere's centre, a torus' centre circle).
struct Foot {
  double distance = 0.0;
  Vec3 normal = Vec3::Zero();
};

std::optional<Foot> analytic_foot(const Surface& surface, const Vec3& p) {
  const auto meridian = [&](const Vec3& origin, const Vec3& axis_in, double& r, double& z,
                            Vec3& e) {
    const Vec3 axis = axis_in.normalized();
    const Vec3 d = p - origin;
    z = axis.dot(d);
    const Vec3 w = d - z * axis;
    r = w.norm();
    if (r == 0.0) return false;
    e = w / r;
    return true;
  };
  double r = 0.0, z = 0.0;
  Vec3 e = Vec3::Zero();
  if (const auto* s = std::get_if<PlanarSurface>(&surface)) {
    return Foot{s->normal.dot(p - s->origin), s->normal};
  }
  if (const auto* s = std::get_if<CylindricalSurface>(&surface)) {
    if (!meridian(s->axis_point, s->axis, r, z, e)) return std::nullopt;
    const double sign = s->convex ? 1.0 : -1.0;
    return Foot{sign * (r - s->radius), sign * e};
  }
  if (const auto* s = std::get_if<ConicalSurface>(&surface)) {
    if (!meridian(s->apex, s->axis, r, z, e)) return std::nullopt;
    const double sa = std::sin(s->half_angle), ca = std::cos(s->half_angle);
    if (r * sa + z * ca <= 0.0) return std::nullopt;  // nearer the apex than the generator
    const double sign = s->convex ? 1.0 : -1.0;
    return Foot{sign * (r * ca - z * sa), sign * (ca * e - sa * s->axis.normalized())};
  }
  if (const auto* s = std::get_if<SphericalSurface>(&surface)) {
    const Vec3 d = p - s->center;
    const double len = d.norm();
    if (len == 0.0) return std::nullopt;
    const double sign = s->convex ? 1.0 : -1.0;
    return Foot{sign * (len - s->radius), sign * d / len};
  }
  if (const auto* s = std::get_if<ToroidalSurface>(&surface)) {
    if (!meridian(s->center, s->axis, r, z, e)) return std::nullopt;
    const double vr = r - s->major_radius;
    const double len = std::hypot(vr, z);
    if (len == 0.0) return std::nullopt;
    const double sign = s->convex ? 1.0 : -1.0;
    return Foot{sign * (len - s->minor_radius), sign * (vr * e + z * s->axis.normalized()) / len};
  }
  return std::nullopt;
}

// One face of a pair with what the rule needs of it.
struct Side {
  const Part* part = nullptr;
  const Surface* surface = nullptr;
  const FreeformSurface* freeform = nullptr;  // null for an analytic face
  std::vector<int> triangles;                 // the face's paired triangles
  Bvh tree;                                   // over their boxes, in the order of `triangles`
  double step = 0.0;                          // the face's normal step over them
  double chord = 0.0;                         // and its largest chord height (chord_error)
  bool a = true;                              // the face is part a's

  // The exact outward normal at mesh vertex v of the face (zero when unknown).
  [[nodiscard]] Vec3 vertex_normal(int v) const {
    if (freeform != nullptr) {
      const Vec3* n = freeform->normal_at(v);
      return n != nullptr ? *n : Vec3::Zero();
    }
    const std::optional<Foot> f = analytic_foot(*surface, part->mesh.vertices[v]);
    return f ? f->normal : Vec3::Zero();
  }
};

// The nearest of the side's triangles to p within `reach`, the nearest point on it and its
// distance (triangle -1 when none is within reach).
struct Nearest {
  int triangle = -1;
  Vec3 point = Vec3::Zero();
  double distance = std::numeric_limits<double>::infinity();
};

Nearest nearest_triangle(const Side& side, const Vec3& p, double reach) {
  Nearest best;
  const TriangleMesh& m = side.part->mesh;
  (void)side.tree.nearest(
      p,
      [&](int i) {
        const int t = side.triangles[static_cast<std::size_t>(i)];
        const Vec3 q = closest_point_on_triangle(p, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2));
        const double d = (q - p).norm();
        if (d < best.distance) best = {t, q, d};
        return d;
      },
      reach);
  return best;
}

// The exact normals at the corners of triangle t interpolated at its point q; zero when a
// corner has none.
Vec3 interpolated_normal(const Side& side, int t, const Vec3& q) {
  const TriangleMesh& m = side.part->mesh;
  const Vec3 a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
  const Vec3 n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  if (area == 0.0) return Vec3::Zero();
  const double wa = (b - q).cross(c - q).dot(n) / area;
  const double wb = (c - q).cross(a - q).dot(n) / area;
  const double wc = 1.0 - wa - wb;
  Vec3 sum = Vec3::Zero();
  const double w[3] = {wa, wb, wc};
  for (int k = 0; k < 3; ++k) {
    const Vec3 nk = side.vertex_normal(m.triangles[t][k]);
    if (nk.isZero()) return Vec3::Zero();
    sum += w[k] * nk;
  }
  return sum.norm() > 0.0 ? Vec3(sum.normalized()) : Vec3::Zero();
}

double angle_between(const Vec3& x, const Vec3& y) {
  return std::atan2(x.cross(y).norm(), x.dot(y));
}

// The largest angle between the exact normals at two corners of one of the side's triangles.
double normal_step(const Side& side) {
  double step = 0.0;
  const TriangleMesh& m = side.part->mesh;
  for (int t : side.triangles) {
    Vec3 n[3];
    for (int k = 0; k < 3; ++k) n[k] = side.vertex_normal(m.triangles[t][k]);
    for (int k = 0; k < 3; ++k) {
      const Vec3& x = n[k];
      const Vec3& y = n[(k + 1) % 3];
      if (!x.isZero() && !y.isZero()) step = std::max(step, angle_between(x, y));
    }
  }
  return step;
}

struct Sample {
  Vec3 point;
  Vec3 normal;         // part a's outward normal
  double gap = 0.0;    // signed distance of the vertex from the other face (positive outside)
  double error = 0.0;  // how far the gap may be off: the other face's chord height there
  double own = 0.0;    // the sampled face's chord height: how far its vertices miss a contact
  int vertex = -1;     // the mesh vertex of the sampled face
  bool local_minimum = false;  // no neighbour of the vertex on its face has a smaller gap by > L
};

// The largest distance of triangle t of a freeform face from its exact surface, estimated from
// the turn of the exact normals over it (σ_t) and its longest edge l_t as l_t·sin(σ_t / 2) / 2,
// and at most the part's mesh deflection: 0 on a flat face, the deflection on a curved one.
double chord_error(const Side& side, int t, double deflection) {
  if (side.freeform == nullptr && std::holds_alternative<PlanarSurface>(*side.surface)) return 0.0;
  const TriangleMesh& m = side.part->mesh;
  double step = 0.0, edge = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 x = side.vertex_normal(m.triangles[t][k]);
    const Vec3 y = side.vertex_normal(m.triangles[t][(k + 1) % 3]);
    if (x.isZero() || y.isZero()) return deflection;
    step = std::max(step, angle_between(x, y));
    edge = std::max(edge, (m.corner(t, k) - m.corner(t, (k + 1) % 3)).norm());
  }
  return std::min(deflection, 0.5 * edge * std::sin(0.5 * step));
}

// Samples of the vertices of x against the face y.
void sample(const Side& x, const Side& y, double slack, double y_deflection, double tolerance,
            double angular_tolerance, std::vector<Sample>& out) {
  const TriangleMesh& m = x.part->mesh;
  std::set<int> seen;
  const std::size_t first = out.size();
  const double opposed = std::cos(std::min(angular_tolerance + x.step + y.step, 1.5));
  for (int t : x.triangles) {
    for (int v : m.triangles[t]) {
      if (!seen.insert(v).second) continue;
      const Vec3& p = m.vertices[v];
      const Vec3 nx = x.vertex_normal(v);
      if (nx.isZero()) continue;
      const Nearest near = nearest_triangle(y, p, 2.0 * slack);
      if (near.triangle < 0 || near.distance > slack) continue;
      Vec3 ny = Vec3::Zero();
      double gap = 0.0, error = 0.0;
      if (y.freeform == nullptr) {
        const std::optional<Foot> f = analytic_foot(*y.surface, p);
        if (!f || std::abs(f->distance) > slack) continue;
        ny = f->normal;
        gap = f->distance;
      } else {
        ny = interpolated_normal(y, near.triangle, near.point);
        if (ny.isZero()) continue;
        gap = (p - near.point).dot(ny) < 0.0 ? -near.distance : near.distance;
        error = chord_error(y, near.triangle, y_deflection);
      }
      if (nx.dot(ny) > -opposed) continue;
      // The flatter side's normal (a normal step less than half the other's); else the analytic
      // side's, and between freeform faces x's own.
      const bool y_flatter = y.step + angular_tolerance < 0.5 * x.step;
      const bool x_flatter = x.step + angular_tolerance < 0.5 * y.step;
      const bool use_y =
          y_flatter || (!x_flatter && y.freeform == nullptr && x.freeform != nullptr);
      const Vec3 n = use_y ? ny : nx;
      const bool n_is_a = use_y ? y.a : x.a;
      out.push_back({p, n_is_a ? n : Vec3(-n), gap, error, x.chord, v});
    }
  }
  // Local minima of the gap over the face's mesh (neighbours without a gap are farther).
  std::map<int, double> gap_of;
  for (std::size_t i = first; i < out.size(); ++i) gap_of[out[i].vertex] = out[i].gap;
  std::map<int, bool> minimum;
  for (const auto& [v, g] : gap_of) minimum[v] = true;
  for (int t : x.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int v = m.triangles[t][k];
      const auto it = gap_of.find(v);
      if (it == gap_of.end()) continue;
      for (int j = 1; j < 3; ++j) {
        const auto w = gap_of.find(m.triangles[t][(k + j) % 3]);
        if (w != gap_of.end() && w->second < it->second - tolerance) minimum[v] = false;
      }
    }
  }
  for (std::size_t i = first; i < out.size(); ++i) out[i].local_minimum = minimum[out[i].vertex];
}

// At most kMaxSamples of the samples, by farthest-point selection.
std::vector<Sample> reduce(const std::vector<Sample>& samples) {
  if (static_cast<int>(samples.size()) <= kMaxSamples) return samples;
  Box3 box;
  Vec3 centroid = Vec3::Zero();
  for (const Sample& s : samples) {
    box.extend(s.point);
    centroid += s.point;
  }
  centroid /= static_cast<double>(samples.size());
  const double diameter = std::max(box.diagonal(), std::numeric_limits<double>::min());
  const auto metric = [&](const Sample& x, const Sample& y) {
    return (x.point - y.point).norm() / diameter + (x.normal - y.normal).norm();
  };
  std::size_t next = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if ((samples[i].point - centroid).norm() > (samples[next].point - centroid).norm()) next = i;
  }
  std::vector<double> gap(samples.size(), std::numeric_limits<double>::infinity());
  std::vector<Sample> kept;
  while (static_cast<int>(kept.size()) < kMaxSamples) {
    kept.push_back(samples[next]);
    std::size_t far = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      gap[i] = std::min(gap[i], metric(samples[i], samples[next]));
      if (gap[i] > gap[far]) far = i;
    }
    if (gap[far] <= 0.0) break;
    next = far;
  }
  return kept;
}

Side make_side(const PartFeatures& f, int face, bool a, const TrianglePairs& pairs) {
  Side s;
  s.part = f.part;
  s.surface = &f.part->faces[face].surface;
  s.freeform = std::get_if<FreeformSurface>(s.surface);
  s.a = a;
  for (const auto& [ta, tb] : pairs) s.triangles.push_back(a ? ta : tb);
  std::sort(s.triangles.begin(), s.triangles.end());
  s.triangles.erase(std::unique(s.triangles.begin(), s.triangles.end()), s.triangles.end());
  std::vector<Box3> boxes;
  for (int t : s.triangles) boxes.push_back(f.part->mesh.triangle_box(t));
  s.tree = Bvh(std::move(boxes));
  s.step = normal_step(s);
  for (int t : s.triangles) s.chord = std::max(s.chord, chord_error(s, t, f.deflection));
  return s;
}

}  // namespace

void freeform_contact(const RuleContext& c, int face_a, int face_b, const TrianglePairs& pairs,
                      std::vector<Contact>& out) {
  const Side a = make_side(c.a, face_a, true, pairs);
  const Side b = make_side(c.b, face_b, false, pairs);
  for (const Side* s : {&a, &b}) {
    if (s->freeform != nullptr && s->freeform->vertices.empty()) return;  // no exact normals
  }
  const double slack = c.tolerance + c.a.deflection + c.b.deflection;
  std::vector<Sample> candidates;
  sample(a, b, slack, c.b.deflection, c.tolerance, c.angular_tolerance, candidates);
  sample(b, a, slack, c.a.deflection, c.tolerance, c.angular_tolerance, candidates);
  if (candidates.empty()) return;
  // Only the vertices nearest the other face touch it: those within L of the smallest gap, and
  // local minima of the gap within L plus their own face's chord height of it, up to the errors
  // of the two gaps (see the file comment).
  const Sample& lowest = *std::min_element(
      candidates.begin(), candidates.end(),
      [](const Sample& x, const Sample& y) { return x.gap - x.error < y.gap - y.error; });
  const double least = lowest.gap;
  const double least_error = lowest.error;
  std::vector<Sample> samples;
  for (const Sample& s : candidates) {
    const double bound = least + c.tolerance + least_error + s.error;
    if (s.gap <= bound || (s.local_minimum && s.gap <= bound + s.own)) samples.push_back(s);
  }
  Contact contact;
  contact.type = ContactType::curved;
  contact.surfaces = {surface_type(*a.surface), surface_type(*b.surface)};
  for (const Sample& s : reduce(samples)) {
    contact.points.push_back(s.point);
    contact.normals.push_back(s.normal);
  }
  contact.normal = contact.normals.front();
  out.push_back(std::move(contact));
}

}  // namespace grasp::detail
