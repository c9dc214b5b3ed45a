// Closest points between points, segments and triangles, and the smallest distance between two
// triangle meshes — what clearance links are made of (docs/tolerances.md, "Clearance").
//
//   grasp::ClosestPair c = grasp::triangle_distance(a0, a1, a2, b0, b1, b2);
//   if (c.distance <= gap) link(c.on_first, c.on_second);
//   std::optional<grasp::ClosestPair> m = grasp::mesh_distance(mesh_a, bvh_a, mesh_b, bvh_b, 0.5);
//
// In double precision, exact up to round-off; degenerate (zero-area) triangles and zero-length
// segments are handled as the points or segments they are.
#pragma once

#include <optional>

#include "grasp/geom/bvh.h"
#include "grasp/geom/mesh.h"
#include "grasp/geom/types.h"

namespace grasp {

struct ClosestPair {
  double distance = 0.0;
  Vec3 on_first = Vec3::Zero();   // the closest point of the first object
  Vec3 on_second = Vec3::Zero();  // the closest point of the second object
};

// The point of triangle (a, b, c) closest to p.
[[nodiscard]] Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                             const Vec3& c);
// The closest points of segments [p0, p1] and [q0, q1].
[[nodiscard]] ClosestPair segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                           const Vec3& q1);
// The closest points of two triangles (0 and a common point when they intersect).
[[nodiscard]] ClosestPair triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                                            const Vec3& b0, const Vec3& b1, const Vec3& b2);

// The closest points of two triangle meshes' surfaces, if they come within `limit`; nothing
// otherwise. `bvh_a` and `bvh_b` are BVHs over the meshes' triangle boxes (triangle i's box at
// index i). Cost: one triangle distance per pair of triangles whose boxes come within `limit`.
[[nodiscard]] std::optional<ClosestPair> mesh_distance(const TriangleMesh& a, const Bvh& bvh_a,
                                                       const TriangleMesh& b, const Bvh& bvh_b,
                                                       double limit);

}  // namespace grasp
