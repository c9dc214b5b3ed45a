#include "grasp/geom/mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace grasp {

Box3 TriangleMesh::bounding_box() const {
  Box3 b;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) b.extend(vertices[t[k]]);
  }
  return b;
}

Box3 TriangleMesh::triangle_box(int t) const {
  Box3 b;
  for (int k = 0; k < 3; ++k) b.extend(corner(t, k));
  return b;
}

Vec3 TriangleMesh::normal(int t) const {
  const Vec3 n = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0));
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

double TriangleMesh::area(int t) const {
  return 0.5 * (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).norm();
}

double TriangleMesh::volume() const {
  double v = 0.0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const int i = static_cast<int>(t);
    v += corner(i, 0).dot(corner(i, 1).cross(corner(i, 2)));
  }
  return v / 6.0;
}

void TriangleMesh::transform(const Pose& pose) {
  for (Vec3& v : vertices) v = pose.apply(v);
  if (pose.rotation.determinant() < 0.0) {
    for (auto& t : triangles) std::swap(t[1], t[2]);
  }
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

TriangleMesh weld(const TriangleMesh& mesh, double eps) {
  TriangleMesh out;
  std::vector<int> remap(mesh.vertices.size(), -1);
  // Grid cells of size eps; a vertex joins an earlier one within eps in its or a neighbour cell.
  const double cell = eps > 0.0 ? eps : 1.0;  // eps = 0: exact matches only
  std::map<std::tuple<long long, long long, long long>, std::vector<int>> grid;
  auto key = [cell](const Vec3& p) {
    return std::make_tuple(static_cast<long long>(std::floor(p.x() / cell)),
                           static_cast<long long>(std::floor(p.y() / cell)),
                           static_cast<long long>(std::floor(p.z() / cell)));
  };
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& p = mesh.vertices[i];
    const auto [kx, ky, kz] = key(p);
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx) {
      for (long long dy = -1; dy <= 1 && found < 0; ++dy) {
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({kx + dx, ky + dy, kz + dz});
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if ((out.vertices[j] - p).norm() <= eps) {
              found = j;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(out.vertices.size());
      out.vertices.push_back(p);
      grid[{kx, ky, kz}].push_back(found);
    }
    remap[i] = found;
  }
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    const Vec3 n =
        (out.vertices[r[1]] - out.vertices[r[0]]).cross(out.vertices[r[2]] - out.vertices[r[0]]);
    if (0.5 * n.norm() <= eps * eps) continue;
    out.triangles.push_back(r);
  }
  return out;
}

MeshTopology::MeshTopology(const TriangleMesh& mesh) {
  const int nt = static_cast<int>(mesh.triangles.size());
  tri_edges_.resize(nt);
  std::vector<std::tuple<int, int, int, int>> half;  // (v0, v1, triangle, slot)
  half.reserve(3 * static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      half.emplace_back(a, b, t, k);
    }
  }
  std::sort(half.begin(), half.end());
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    Edge e{std::get<0>(half[i]), std::get<1>(half[i])};
    const int index = static_cast<int>(edges_.size());
    for (; j < half.size() && std::get<0>(half[j]) == e.v0 && std::get<1>(half[j]) == e.v1; ++j) {
      const int t = std::get<2>(half[j]);
      tri_edges_[t][std::get<3>(half[j])] = index;
      if (e.t0 < 0) {
        e.t0 = t;
      } else if (e.t1 < 0) {
        e.t1 = t;
      } else {
        ++e.extra;
      }
    }
    if (e.t1 < 0) ++border_edges_;
    if (e.extra > 0) ++nonmanifold_edges_;
    edges_.push_back(e);
    i = j;
  }
  const int nv = static_cast<int>(mesh.vertices.size());
  vertex_tri_offsets_.assign(nv + 1, 0);
  for (const auto& t : mesh.triangles) {
    for (int v : t) ++vertex_tri_offsets_[v + 1];
  }
  for (int v = 0; v < nv; ++v) vertex_tri_offsets_[v + 1] += vertex_tri_offsets_[v];
  vertex_tris_.resize(vertex_tri_offsets_[nv]);
  std::vector<int> fill(vertex_tri_offsets_.begin(), vertex_tri_offsets_.end() - 1);
  for (int t = 0; t < nt; ++t) {
    for (int v : mesh.triangles[t]) vertex_tris_[fill[v]++] = t;
  }
}

std::vector<int> MeshTopology::vertex_triangles(int v) const {
  return {vertex_tris_.begin() + vertex_tri_offsets_[v],
          vertex_tris_.begin() + vertex_tri_offsets_[v + 1]};
}

bool ray_crosses_triangle(const TriangleMesh& mesh, int t, const Vec3& origin, const Vec3& dir) {
  const Vec3 a = mesh.corner(t, 0), e1 = mesh.corner(t, 1) - a, e2 = mesh.corner(t, 2) - a;
  const Vec3 pv = dir.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-300) return false;
  const Vec3 s = origin - a;
  const double u = s.dot(pv) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 q = s.cross(e1);
  const double v = dir.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) / det > 0.0;
}

}  // namespace grasp
