// Per-part data that contact detection and interference reuse for every pair a part is in:
// triangle BVH, face of each triangle, planes of planar faces, convexity of feature edges and
// vertices (thesis §3.1.3 needs to tell convex from concave edges and vertices).
#pragma once

#include <vector>

#include "grasp/geom/bvh.h"
#include "grasp/geom/mesh.h"
#include "grasp/geom/surface.h"
#include "grasp/model/assembly.h"

namespace grasp::detail {

enum class EdgeKind { border, flat, convex, concave, nonmanifold };

struct PartFeatures {
  const Part* part = nullptr;
  MeshTopology topology{TriangleMesh{}};
  std::vector<int> face_of_triangle;  // -1 when a triangle is in no face
  std::vector<EdgeKind> edge_kind;    // by MeshTopology edge index
  std::vector<bool> polyhedral_edge;  // both adjacent facets belong to planar faces (or none)
  std::vector<bool> convex_vertex;    // the solid is locally convex at the vertex
  Bvh triangles;                      // over triangle boxes
  Box3 box;
  double deflection = 0.0;
};

// `eps` is the length below which a vertex counts as lying in a plane.
[[nodiscard]] PartFeatures make_features(const Part& part, double eps);

// True when the part's face is planar, and then its plane.
[[nodiscard]] const PlanarSurface* planar(const Part& part, int face);

// In-plane frame of a planar face: u, v orthonormal with u × v = normal.
struct PlaneFrame {
  Vec3 origin, normal, u, v;
  explicit PlaneFrame(const PlanarSurface& plane);
  [[nodiscard]] Vec2 project(const Vec3& p) const { return {u.dot(p - origin), v.dot(p - origin)}; }
  [[nodiscard]] Vec3 lift(const Vec2& q) const { return origin + q.x() * u + q.y() * v; }
  // Triangle t of the mesh projected into the frame, counter-clockwise.
  [[nodiscard]] Polygon2 triangle(const TriangleMesh& mesh, int t) const;
};

// Edge of a triangle pair common to both faces, as indices into MeshTopology::edges().
[[nodiscard]] int triangle_edge(const PartFeatures& f, int triangle, int slot);

}  // namespace grasp::detail
