// Triangle meshes and the edge topology that contact detection needs.
//
//   grasp::TriangleMesh m = ...;
//   grasp::MeshTopology topo(m);
//   if (!topo.closed()) warn("open mesh");
//
// Triangles are counter-clockwise seen from outside, so the right-hand normal points out of the
// solid.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "grasp/geom/types.h"

namespace grasp {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  [[nodiscard]] bool empty() const { return triangles.empty(); }
  [[nodiscard]] Box3 bounding_box() const;
  [[nodiscard]] Box3 triangle_box(int t) const;
  [[nodiscard]] Vec3 corner(int t, int k) const { return vertices[triangles[t][k]]; }
  // Unit normal of triangle t (zero for a degenerate triangle).
  [[nodiscard]] Vec3 normal(int t) const;
  [[nodiscard]] double area(int t) const;
  // Signed volume (positive for a closed, outward-oriented mesh).
  [[nodiscard]] double volume() const;
  void transform(const Pose& pose);
  // Appends another mesh (its vertex indices shifted).
  void append(const TriangleMesh& other);
};

// Merges vertices closer than eps (grid hashing, deterministic), drops degenerate triangles
// (repeated vertex or area below eps²). Returns the welded mesh.
[[nodiscard]] TriangleMesh weld(const TriangleMesh& mesh, double eps);

// Whether the ray origin + s·dir, s > 0, crosses triangle t (Möller–Trumbore; a hit on the
// triangle's edges counts, a ray in its plane does not). The inside tests by ray parity use it.
[[nodiscard]] bool ray_crosses_triangle(const TriangleMesh& mesh, int t, const Vec3& origin,
                                        const Vec3& dir);

// Undirected edges of a mesh with their adjacent triangles.
class MeshTopology {
 public:
  struct Edge {
    int v0, v1;            // v0 < v1
    int t0 = -1, t1 = -1;  // adjacent triangles (t1 = -1 on a border); more make it non-manifold
    int extra = 0;         // adjacent triangles beyond two
  };
  explicit MeshTopology(const TriangleMesh& mesh);

  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }
  // Every edge has exactly two adjacent triangles.
  [[nodiscard]] bool closed() const { return border_edges_ == 0 && nonmanifold_edges_ == 0; }
  [[nodiscard]] int border_edges() const { return border_edges_; }
  [[nodiscard]] int nonmanifold_edges() const { return nonmanifold_edges_; }
  // Edges of triangle t, as indices into edges().
  [[nodiscard]] const std::array<int, 3>& triangle_edges(int t) const { return tri_edges_[t]; }
  // Triangles incident to vertex v.
  [[nodiscard]] std::vector<int> vertex_triangles(int v) const;

 private:
  std::vector<Edge> edges_;
  std::vector<std::array<int, 3>> tri_edges_;
  std::vector<int> vertex_tri_offsets_, vertex_tris_;
  int border_edges_ = 0, nonmanifold_edges_ = 0;
};

}  // namespace grasp
