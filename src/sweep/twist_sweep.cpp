// Twist sweep by rotational closure (thesis §3.4.2).
//
// Method. In cylindrical coordinates about the axis, a point p has radius r(p) (distance to the
// axis) and axial coordinate t(p), oriented so that the twist advances toward +t. The rotational
// closure of the moving part is rotationally symmetric, so a still point q lies in the closure
// swept along the axis iff some moving point p has r(p) = r(q) and t(p) < t(q) (screw) or
// t(p) = t(q) (pure rotation, a full turn without advance). This reduces the 3-D question to the
// (r, t) half-plane. Each triangle is bounded there by its exact radial interval [rmin, rmax]
// (rmin is the distance from the axis to the triangle, i.e. from the origin to its projection
// onto the plane ⟂ axis; rmax is at a vertex, r being convex) and its axial interval. A still
// triangle B blocks a moving triangle A iff their radial intervals overlap by more than the
// tolerance τ and B is ahead of A along t by more than τ (screw) or their axial intervals
// overlap by more than τ (rotation).
// Exact where it matters: faces of revolution about the axis (a shaft in its nut, a pin in its
// hinge) have thin radial intervals, so coaxial cylinders of equal radius overlap only by their
// chord heights, which τ (with both parts' mesh deflection) absorbs — this is why the thesis
// replaces faceted circular edges by their arcs. Faces perpendicular to the axis that touch have
// equal t and do not block. Elsewhere the (r, t) box of a triangle is a superset of its image,
// so the test is conservative (it may report a collision that the real twist avoids, never the
// reverse); it also ignores the sense of rotation, like the thesis, and for large pitches the
// closure is much larger than the real swept volume.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "grasp/geom/bvh.h"
#include "sweep/detail/part_sweep.h"

namespace grasp::sweep_detail {
namespace {

struct RadialBox {
  double rmin = 0.0, rmax = 0.0, tmin = 0.0, tmax = 0.0;
};

// Distance from the origin to the 2-D triangle (a, b, c).
double origin_distance(const Vec2& a, const Vec2& b, const Vec2& c) {
  const auto cross2 = [](const Vec2& x, const Vec2& y) { return x.x() * y.y() - x.y() * y.x(); };
  // Inside a proper triangle the distance is 0. A triangle in a plane through the axis projects
  // to a segment (zero area); the sign test would call every point of that segment's line
  // "inside", so such triangles go by their edges alone.
  const double area = cross2(b - a, c - a);
  const double size2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if (std::abs(area) > 1e-12 * size2) {
    const double s0 = cross2(b - a, -a), s1 = cross2(c - b, -b), s2 = cross2(a - c, -c);
    if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0.0;
  }
  const auto segment = [](const Vec2& p, const Vec2& q) {
    const Vec2 e = q - p;
    const double len2 = e.squaredNorm();
    const double lambda = len2 > 0 ? std::clamp(-p.dot(e) / len2, 0.0, 1.0) : 0.0;
    return (p + lambda * e).norm();
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

RadialBox radial_box(const TriangleMesh& mesh, int t, const Vec3& point, const Vec3& axis,
                     const Vec3& u, const Vec3& w) {
  std::array<Vec2, 3> q;
  RadialBox r;
  r.tmin = std::numeric_limits<double>::infinity();
  r.tmax = -r.tmin;
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = mesh.corner(t, k) - point;
    q[k] = Vec2(u.dot(p), w.dot(p));
    r.rmax = std::max(r.rmax, q[k].norm());
    r.tmin = std::min(r.tmin, axis.dot(p));
    r.tmax = std::max(r.tmax, axis.dot(p));
  }
  r.rmin = origin_distance(q[0], q[1], q[2]);
  return r;
}

}  // namespace

bool twist_blocks(const TriangleMesh& moving, const TriangleMesh& still, const Vec3& point,
                  const Vec3& axis, double pitch, double tolerance) {
  if (moving.empty() || still.empty()) return false;
  // Orient t so that the motion advances toward +t.
  const Vec3 a = pitch < 0 ? Vec3(-axis) : axis;
  const Vec3 u = any_perpendicular(a);
  const Vec3 w = a.cross(u);
  const bool rotation = pitch == 0.0;
  // The moving triangles' queries first; their union's box is all the tree is ever asked about,
  // so a still triangle whose box misses it stays out of the tree (a bolt against an engine
  // block builds a tree of the block's triangles around the bolt only).
  const double far = std::numeric_limits<double>::max();
  std::vector<RadialBox> moving_boxes;
  std::vector<Box3> queries;
  Box3 reach;
  for (int t = 0; t < static_cast<int>(moving.triangles.size()); ++t) {
    const RadialBox m = radial_box(moving, t, point, a, u, w);
    if (m.rmax - m.rmin <= tolerance) {
      // A radial interval thinner than τ cannot overlap another by more than τ.
      continue;
    }
    const Box3 query{Vec3(m.rmin + tolerance, m.tmin + tolerance, 0.0),
                     Vec3(m.rmax - tolerance, rotation ? m.tmax - tolerance : far, 0.0)};
    if (query.empty()) continue;
    moving_boxes.push_back(m);
    queries.push_back(query);
    reach.extend(query);
  }
  if (queries.empty()) return false;
  std::vector<RadialBox> still_boxes;
  std::vector<Box3> boxes;
  for (int t = 0; t < static_cast<int>(still.triangles.size()); ++t) {
    const RadialBox b = radial_box(still, t, point, a, u, w);
    const Box3 box{Vec3(b.rmin, b.tmin, 0.0), Vec3(b.rmax, b.tmax, 0.0)};
    if (!box.overlaps(reach)) continue;
    still_boxes.push_back(b);
    boxes.push_back(box);
  }
  if (boxes.empty()) return false;
  const Bvh tree(boxes);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const RadialBox& m = moving_boxes[q];
    bool hit = false;
    tree.query(queries[q], [&](int i) {
      const RadialBox& b = still_boxes[i];
      const bool radial = std::min(m.rmax, b.rmax) - std::max(m.rmin, b.rmin) > tolerance;
      const bool axial = rotation ? std::min(m.tmax, b.tmax) - std::max(m.tmin, b.tmin) > tolerance
                                  : b.tmax - m.tmin > tolerance;
      if (radial && axial) hit = true;
    });
    if (hit) return true;
  }
  return false;
}

}  // namespace grasp::sweep_detail
