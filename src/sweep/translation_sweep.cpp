// Translational sweep of one triangle mesh against another (thesis §3.4.2).
//
// Derivation. Let u, w span the plane ⟂ d and write a point as (x, h) with x = (u·p, w·p) and
// h = d·p. A triangle that is not parallel to d projects to a 2-D triangle a' and is the graph
// of an affine height hA(x) over it. Triangle A translated by s·d meets triangle B exactly when
// hA(x) + s = hB(x) for some x ∈ a' ∩ b', so the set of such s is
//     { hB(x) − hA(x) : x ∈ a' ∩ b' },
// the image of a convex polygon under an affine function: an interval whose ends are attained
// at the vertices of a' ∩ b'. The motion s ∈ (0, ∞) therefore brings A into B iff a' ∩ b' is a
// proper 2-D region and max over its vertices of hB − hA is positive. With the tolerance τ the
// overlap must be wider than τ (area > τ × diameter, as for planar contacts, docs/tolerances.md)
// and the maximum, measured across the steeper face (times max(|nA·d|, |nB·d|): the distance
// between the faces' planes rather than along d), must exceed τ; so a part sliding along the face
// it rests on (overlap of zero width), a face swept away from a face it touches (hB − hA ≤ 0),
// faceted coaxial cylinders (slivers narrower than the chord height) and the facets of two
// curved surfaces that touch where the motion is tangent to them (a ball leaving a groove whose
// facets near its equator are nearly parallel to d and cross the ball's by a chord height,
// which is a large height along d) are not collisions. A solid's collision is still found by
// its faces that face the motion (|n·d| near 1), whose shadows cover its own.
// Why face pairs suffice for closed solids: if the moving solid M + s·d and a still solid T share
// an interior point q, the line q + t·d (taken generic) leaves T through a face B above q and
// enters M + s·d through a face A below q, so hB − hA > s > 0 over an open set of x. Conversely
// a face pair with hB − hA > 0 on a proper overlap makes the faces cross (or coincide) at that
// s, and the solids' interiors meet on one side. Faces parallel to d are never needed.
// Acceleration: still triangles are boxed in the (u, w, h) frame in a BVH; a moving triangle
// asks for boxes overlapping its 2-D box with h above its lowest point + τ (the slab it sweeps).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "grasp/geom/bvh.h"
#include "sweep/detail/part_sweep.h"

namespace grasp::sweep_detail {
namespace {

// A triangle seen along d: its projection (counter-clockwise) and its affine height field.
struct Projected {
  std::array<Vec2, 3> p;
  Vec2 origin = Vec2::Zero();
  Vec2 gradient = Vec2::Zero();
  double h0 = 0.0;
  double hmin = 0.0, hmax = 0.0;
  bool proper = false;  // not parallel to d (within the tolerance)
  double slope = 0.0;   // |n·d|: how steeply the triangle faces the motion (1: head-on)

  [[nodiscard]] double height(const Vec2& x) const { return h0 + gradient.dot(x - origin); }
};

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Projected project(const TriangleMesh& mesh, int t, const Vec3& u, const Vec3& w, const Vec3& d,
                  double tolerance) {
  Projected r;
  std::array<double, 3> h{};
  for (int k = 0; k < 3; ++k) {
    const Vec3 c = mesh.corner(t, k);
    r.p[k] = Vec2(u.dot(c), w.dot(c));
    h[k] = d.dot(c);
  }
  r.hmin = std::min({h[0], h[1], h[2]});
  r.hmax = std::max({h[0], h[1], h[2]});
  const Vec2 e1 = r.p[1] - r.p[0], e2 = r.p[2] - r.p[0];
  const double area2 = cross2(e1, e2);
  const double longest = std::max({e1.norm(), e2.norm(), (r.p[2] - r.p[1]).norm()});
  // A projection narrower than the tolerance (area2 / longest is its width) is edge-on.
  if (std::abs(area2) <= tolerance * longest || longest == 0.0) return r;
  r.proper = true;
  const Vec3 n = (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0));
  r.slope = n.norm() > 0.0 ? std::abs(n.dot(d)) / n.norm() : 0.0;
  // Solve [e1 e2]ᵀ g = (h1 − h0, h2 − h0) for the gradient of the height field.
  const double dh1 = h[1] - h[0], dh2 = h[2] - h[0];
  r.gradient = Vec2((dh1 * e2.y() - dh2 * e1.y()) / area2, (e1.x() * dh2 - e2.x() * dh1) / area2);
  r.origin = r.p[0];
  r.h0 = h[0];
  if (area2 < 0) std::swap(r.p[1], r.p[2]);
  return r;
}

// a' ∩ b' by clipping a' against the three edges of the counter-clockwise b'.
std::vector<Vec2> clip(const Projected& a, const Projected& b) {
  std::vector<Vec2> poly(a.p.begin(), a.p.end()), next;
  for (int k = 0; k < 3 && !poly.empty(); ++k) {
    const Vec2 e0 = b.p[k], e = b.p[(k + 1) % 3] - e0;
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& p = poly[i];
      const Vec2& q = poly[(i + 1) % poly.size()];
      const double sp = cross2(e, p - e0), sq = cross2(e, q - e0);
      if (sp >= 0) next.push_back(p);
      if ((sp >= 0) != (sq >= 0)) next.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    poly.swap(next);
  }
  return poly;
}

bool pair_blocks(const Projected& a, const Projected& b, double tolerance) {
  const std::vector<Vec2> poly = clip(a, b);
  if (poly.size() < 3) return false;
  double area2 = 0.0, diameter = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    area2 += cross2(poly[i], poly[(i + 1) % poly.size()]);
    for (std::size_t j = i + 1; j < poly.size(); ++j)
      diameter = std::max(diameter, (poly[i] - poly[j]).norm());
  }
  // Width (area / diameter) above τ; max(·, τ) keeps a clipped point (rounding gives it an area
  // of 1e-33 and a diameter of 0) from passing.
  if (0.5 * area2 <= tolerance * std::max(diameter, tolerance)) return false;
  // Ahead by more than τ measured across the steeper of the two faces: a face pair that grazes
  // the motion (both nearly parallel to d) and starts within τ of each other across their
  // planes stays within τ while it slides, however far apart its heights along d are.
  const double steep = std::max(a.slope, b.slope);
  return std::any_of(poly.begin(), poly.end(), [&](const Vec2& x) {
    return (b.height(x) - a.height(x)) * steep > tolerance;
  });
}

}  // namespace

bool translation_blocks(const TriangleMesh& moving, const TriangleMesh& still, const Vec3& d,
                        double tolerance) {
  if (moving.empty() || still.empty()) return false;
  const Vec3 u = any_perpendicular(d);
  const Vec3 w = d.cross(u);
  // Every slab a moving triangle asks for lies within the moving mesh's projected box, above its
  // lowest point + τ: a still triangle whose box misses that region is never returned, so it
  // stays out of the tree (a small part against a large one builds a small tree). The same
  // products as in project(), so the comparison is exact.
  Box3 reach;
  for (const Vec3& c : moving.vertices) reach.extend(Vec3(u.dot(c), w.dot(c), d.dot(c)));
  const double lowest = reach.lo.z() + tolerance;
  std::vector<Projected> still_tris;
  std::vector<Box3> boxes;
  for (int t = 0; t < static_cast<int>(still.triangles.size()); ++t) {
    Projected b = project(still, t, u, w, d, tolerance);
    if (!b.proper || b.hmax < lowest) continue;
    Box3 box;
    for (const Vec2& p : b.p) box.extend(Vec3(p.x(), p.y(), b.hmin));
    box.extend(Vec3(b.p[0].x(), b.p[0].y(), b.hmax));
    if (box.hi.x() < reach.lo.x() || box.lo.x() > reach.hi.x() || box.hi.y() < reach.lo.y() ||
        box.lo.y() > reach.hi.y())
      continue;
    boxes.push_back(box);
    still_tris.push_back(b);
  }
  if (boxes.empty()) return false;
  const Bvh tree(boxes);
  const double far = std::numeric_limits<double>::max();
  for (int t = 0; t < static_cast<int>(moving.triangles.size()); ++t) {
    const Projected a = project(moving, t, u, w, d, tolerance);
    if (!a.proper) continue;
    Box3 slab;
    for (const Vec2& p : a.p) slab.extend(Vec3(p.x(), p.y(), a.hmin + tolerance));
    slab.hi.z() = far;
    bool hit = false;
    tree.query(slab, [&](int i) {
      if (!hit && pair_blocks(a, still_tris[i], tolerance)) hit = true;
    });
    if (hit) return true;
  }
  return false;
}

}  // namespace grasp::sweep_detail
