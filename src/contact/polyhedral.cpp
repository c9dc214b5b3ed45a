// Polyhedral contacts other than face–face (thesis §3.1.3, fig. 3.3 b–f): convex edges and
// convex corners of one part lying in planar faces of the other.
#include <algorithm>
#include <cmath>
#include <set>

#include "contact/detail/rules.h"
#include "grasp/geom/polygon2.h"

namespace grasp::detail {
namespace {

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

struct FaceView {
  const PartFeatures& owner;
  int face;
  const PlanarSurface& plane;
  PlaneFrame frame;

  [[nodiscard]] Vec2 project(const Vec3& p) const { return frame.project(p); }
  [[nodiscard]] Polygon2 triangle(int t) const { return frame.triangle(owner.part->mesh, t); }
  // Triangles of the face whose boxes come within eps of the box.
  [[nodiscard]] std::vector<int> near(const Box3& box, double eps) const {
    std::vector<int> out;
    owner.triangles.query(box.inflated(eps), [&](int t) {
      if (owner.face_of_triangle[t] == face) out.push_back(t);
    });
    std::sort(out.begin(), out.end());
    return out;
  }
  // True when p lies within eps of a boundary edge of the face along which the owner is not
  // concave (a convex or open edge): touching there is a convex–convex touch, which point-plane
  // constraints cannot describe (fig. 3.4).
  [[nodiscard]] bool on_convex_boundary(const Vec3& p, const std::vector<int>& tris,
                                        double eps) const {
    const TriangleMesh& m = owner.part->mesh;
    for (int t : tris) {
      for (int k = 0; k < 3; ++k) {
        const int e = owner.topology.triangle_edges(t)[k];
        const auto& edge = owner.topology.edges()[e];
        const int other = edge.t0 == t ? edge.t1 : edge.t0;
        const bool boundary = other < 0 || owner.face_of_triangle[other] != face || edge.extra > 0;
        if (!boundary) continue;
        if (owner.edge_kind[e] == EdgeKind::concave) continue;
        if (segment_distance(p, m.vertices[edge.v0], m.vertices[edge.v1]) <= eps) return true;
      }
    }
    return false;
  }
};

// Contacts of the convex edges and corners of part x lying in planar faces of part y.
void features_in_faces(const RuleContext& c, const PartFeatures& x, const PartFeatures& y,
                       bool x_is_a, const std::vector<std::pair<int, int>>& tri_pairs,
                       std::vector<Contact>& out) {
  const TriangleMesh& mx = x.part->mesh;
  const double tol = c.tolerance;
  std::set<std::pair<int, int>> edge_face, vertex_face;
  for (const auto& [tx, ty] : tri_pairs) {
    const int g = y.face_of_triangle[ty];
    if (planar(*y.part, g) == nullptr) continue;
    for (int k = 0; k < 3; ++k) {
      const int e = x.topology.triangle_edges(tx)[k];
      if (x.edge_kind[e] == EdgeKind::convex && x.polyhedral_edge[e]) edge_face.emplace(e, g);
      const int vtx = mx.triangles[tx][k];
      if (x.convex_vertex[vtx]) vertex_face.emplace(vtx, g);
    }
  }
  auto view_of = [&](int g) {
    const PlanarSurface& plane = *planar(*y.part, g);
    return FaceView{y, g, plane, PlaneFrame(plane)};
  };
  auto emit = [&](ContactType type, const Vec3& face_normal, std::vector<Vec3> points) {
    Contact contact;
    contact.type = type;
    contact.normal = x_is_a ? Vec3(-face_normal) : face_normal;
    contact.points = std::move(points);
    out.push_back(std::move(contact));
  };
  // Every neighbour of the touching feature must stand clear of the plane, on its outer side: one
  // in the plane means a face or edge of x lies in it (face–face or edge–face describes that),
  // one behind it means interference, which find_interferences reports.
  auto clear_of = [&](const Vec3& face_normal, const Vec3& origin, const std::vector<int>& tris,
                      int v0, int v1) {
    for (int t : tris) {
      for (int w : mx.triangles[t]) {
        if (w == v0 || w == v1) continue;
        if (face_normal.dot(mx.vertices[w] - origin) <= tol) return false;
      }
    }
    return true;
  };

  for (const auto& [e, g] : edge_face) {
    const FaceView face = view_of(g);
    const auto& edge = x.topology.edges()[e];
    const Vec3 p0 = mx.vertices[edge.v0], p1 = mx.vertices[edge.v1];
    const Vec3& n = face.plane.normal;
    if (std::abs(n.dot(p0 - face.plane.origin)) > tol) continue;
    if (std::abs(n.dot(p1 - face.plane.origin)) > tol) continue;
    if (!clear_of(n, face.plane.origin, {edge.t0, edge.t1}, edge.v0, edge.v1)) continue;
    Box3 box;
    box.extend(p0);
    box.extend(p1);
    const std::vector<int> tris = face.near(box, tol);
    const Vec2 a2 = face.project(p0), b2 = face.project(p1);
    std::vector<std::pair<double, double>> inside;
    for (int t : tris) {
      if (auto r = clip_segment_tight(a2, b2, face.triangle(t), tol)) inside.push_back(*r);
    }
    std::sort(inside.begin(), inside.end());
    const double length = (p1 - p0).norm();
    std::vector<std::pair<double, double>> pieces;
    for (const auto& r : inside) {
      if (!pieces.empty() && (r.first - pieces.back().second) * length <= tol) {
        pieces.back().second = std::max(pieces.back().second, r.second);
      } else {
        pieces.push_back(r);
      }
    }
    for (const auto& [s0, s1] : pieces) {
      if ((s1 - s0) * length <= tol) continue;
      const Vec3 q0 = p0 + s0 * (p1 - p0), q1 = p0 + s1 * (p1 - p0);
      if (face.on_convex_boundary(0.5 * (q0 + q1), tris, tol)) continue;
      emit(ContactType::edge, n, {q0, q1});
    }
  }

  for (const auto& [vtx, g] : vertex_face) {
    const FaceView face = view_of(g);
    const Vec3 p = mx.vertices[vtx];
    const Vec3& n = face.plane.normal;
    if (std::abs(n.dot(p - face.plane.origin)) > tol) continue;
    if (!clear_of(n, face.plane.origin, x.topology.vertex_triangles(vtx), vtx, vtx)) continue;
    Box3 box;
    box.extend(p);
    const std::vector<int> tris = face.near(box, tol);
    const Vec2 q = face.project(p);
    bool inside = false;
    for (int t : tris) {
      if (distance_to_convex(q, face.triangle(t)) <= tol) {
        inside = true;
        break;
      }
    }
    if (!inside || face.on_convex_boundary(p, tris, tol)) continue;
    emit(ContactType::point, n, {p});
  }
}

}  // namespace

void polyhedral_contacts(const RuleContext& c, const TrianglePairs& pairs,
                         std::vector<Contact>& out) {
  features_in_faces(c, c.a, c.b, true, pairs, out);
  TrianglePairs swapped;
  swapped.reserve(pairs.size());
  for (const auto& [ta, tb] : pairs) swapped.emplace_back(tb, ta);
  std::sort(swapped.begin(), swapped.end());
  features_in_faces(c, c.b, c.a, false, swapped, out);
}

}  // namespace grasp::detail
