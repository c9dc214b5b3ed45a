// Planar faces of a mesh-only part, recovered from its facets (thesis App. A.1 keeps planar
// faces as polygons with holes; a mesh file only has triangles, so we merge them back).
//
// Region growing from seeds taken in triangle order: a neighbour across a manifold edge joins
// the region when its normal is within the angular tolerance of the seed's normal and its three
// vertices lie within `tolerance` of the seed's plane. Testing against the seed (not the
// neighbour just added) keeps a finely tessellated curved surface from drifting into one
// "planar" face. Every non-degenerate triangle thus lands in exactly one PlanarSurface face;
// the boundary loops come from the region's half-edges. Cost O(T log T) for T triangles.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <vector>

#include "grasp/geom/polygon2.h"
#include "grasp/geom/mesh.h"
#include "grasp/geom/surface.h"
#include "grasp/io/load.h"

namespace grasp {
namespace {

struct HalfEdge {
  int from, to;
  auto operator<=>(const HalfEdge&) const = default;
};


// The boundary of a set of triangles as a 1-chain: half-edges of opposite direction on the same
// undirected edge cancel, repeated same-direction half-edges stay with their multiplicity. The
// result has equal in- and out-degree at every vertex, so tracing it always closes, even when
// the region touches itself at a vertex or a non-manifold edge runs through its interior.
std::vector<HalfEdge> boundary_half_edges(const TriangleMesh& mesh,
                                          const std::vector<int>& region) {
  struct Oriented {
    int lo, hi, sign;  // sign +1 for lo→hi
    bool operator<(const Oriented& o) const { return std::tie(lo, hi) < std::tie(o.lo, o.hi); }
  };
  std::vector<Oriented> all;
  all.reserve(3 * region.size());
  for (const int t : region) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (a == b) continue;
      all.push_back(a < b ? Oriented{a, b, +1} : Oriented{b, a, -1});
    }
  }
  std::stable_sort(all.begin(), all.end());
  std::vector<HalfEdge> boundary;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    int net = 0;
    for (; j < all.size() && all[j].lo == all[i].lo && all[j].hi == all[i].hi; ++j)
      net += all[j].sign;
    for (int c = 0; c < std::abs(net); ++c) {
      boundary.push_back(net > 0 ? HalfEdge{all[i].lo, all[i].hi} : HalfEdge{all[i].hi, all[i].lo});
    }
    i = j;
  }
  std::sort(boundary.begin(), boundary.end());
  return boundary;
}

// Chains boundary half-edges into closed vertex loops. Where a vertex has several unused
// outgoing half-edges (the region touches itself there), the walk takes the one reached first
// turning counter-clockwise from the way back: it hugs the outside, so each loop goes around one
// piece of the complement (the outer loop and each hole come out separately, touching at the
// vertex, rather than as one loop through it twice).
std::vector<std::vector<int>> trace_loops(const std::vector<HalfEdge>& edges,
                                          const PlanarSurface& plane, const TriangleMesh& mesh) {
  std::vector<bool> used(edges.size(), false);
  auto outgoing = [&](int v) {
    const auto first = std::lower_bound(edges.begin(), edges.end(), HalfEdge{v, -1});
    std::vector<size_t> out;
    for (auto it = first; it != edges.end() && it->from == v; ++it) {
      const auto i = static_cast<size_t>(it - edges.begin());
      if (!used[i]) out.push_back(i);
    }
    return out;
  };
  auto uv = [&](int v) { return plane.project(mesh.vertices[v]); };

  std::vector<std::vector<int>> loops;
  for (size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<int> loop = {edges[start].from};
    int prev = edges[start].from;
    int v = edges[start].to;
    while (v != edges[start].from) {
      loop.push_back(v);
      const std::vector<size_t> out = outgoing(v);
      if (out.empty()) break;  // unreachable for a balanced chain; never loop forever
      size_t next = out.front();
      if (out.size() > 1) {
        const Vec2 back = uv(prev) - uv(v);
        double best = std::numeric_limits<double>::infinity();
        for (const size_t i : out) {
          const Vec2 d = uv(edges[i].to) - uv(v);
          double ccw = std::atan2(cross2(back, d), back.dot(d));
          if (ccw <= 0.0) ccw += 2.0 * std::numbers::pi;
          if (ccw < best) {
            best = ccw;
            next = i;
          }
        }
      }
      used[next] = true;
      prev = v;
      v = edges[next].to;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

// Drops loop vertices that lie within `tolerance` of the segment joining their neighbours
// (boundary vertices a finer tessellation of an adjacent face left on a straight edge), so a
// rectangle comes out as four corners whatever its triangulation.
Polygon2 simplify(Polygon2 loop, double tolerance) {
  bool changed = true;
  while (changed && loop.size() > 3) {
    changed = false;
    for (size_t i = 0; i < loop.size() && loop.size() > 3; ++i) {
      const Vec2& a = loop[(i + loop.size() - 1) % loop.size()];
      const Vec2& p = loop[i];
      const Vec2& b = loop[(i + 1) % loop.size()];
      const Vec2 ab = b - a;
      const double len = ab.norm();
      const bool duplicate = (p - a).norm() <= tolerance || (p - b).norm() <= tolerance;
      const bool straight =
          len > 0.0 && std::abs(cross2(ab, p - a)) / len <= tolerance && (p - a).dot(b - p) > 0.0;
      if (duplicate || straight) {
        loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        --i;
      }
    }
  }
  return loop;
}

PlanarSurface region_plane(const TriangleMesh& mesh, const std::vector<int>& region, int seed,
                           const Vec3& seed_normal, double tolerance) {
  Vec3 sum = Vec3::Zero();
  for (const int t : region) {
    sum += (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0));
  }
  PlanarSurface plane;
  plane.origin = mesh.corner(seed, 0);
  plane.normal = sum.norm() > 0.0 ? Vec3(sum.normalized()) : seed_normal;
  plane.u = any_perpendicular(plane.normal);
  plane.v = plane.normal.cross(plane.u);

  std::vector<Polygon2> loops;
  for (const std::vector<int>& vertex_loop :
       trace_loops(boundary_half_edges(mesh, region), plane, mesh)) {
    Polygon2 loop;
    loop.reserve(vertex_loop.size());
    for (const int v : vertex_loop) loop.push_back(plane.project(mesh.vertices[v]));
    loop = simplify(std::move(loop), tolerance);
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  // Outer loop first (largest enclosed area), counter-clockwise seen from outside; holes after,
  // clockwise. Stable, so equal areas keep their (deterministic) tracing order.
  std::stable_sort(loops.begin(), loops.end(), [](const Polygon2& a, const Polygon2& b) {
    return std::abs(signed_area(a)) > std::abs(signed_area(b));
  });
  for (size_t i = 0; i < loops.size(); ++i) {
    const double area = signed_area(loops[i]);
    if ((i == 0) != (area > 0.0)) std::reverse(loops[i].begin(), loops[i].end());
  }
  plane.loops = std::move(loops);
  return plane;
}

}  // namespace

void derive_faces_from_facets(Part& part, double tolerance, double angular_tolerance) {
  const TriangleMesh& mesh = part.mesh;
  const int count = static_cast<int>(mesh.triangles.size());
  const MeshTopology topology(mesh);
  std::vector<Vec3> normals(count);
  for (int t = 0; t < count; ++t) normals[t] = mesh.normal(t);
  const double min_cos = std::cos(angular_tolerance);

  std::vector<AnalyticFace> faces;
  std::vector<int> face_of(count, -1);
  std::vector<int> region;
  for (int seed = 0; seed < count; ++seed) {
    if (face_of[seed] >= 0 || normals[seed].isZero()) continue;
    const int id = static_cast<int>(faces.size());
    const Vec3 n0 = normals[seed];
    const Vec3 p0 = mesh.corner(seed, 0);
    auto on_seed_plane = [&](int t) {
      for (int k = 0; k < 3; ++k) {
        if (std::abs(n0.dot(mesh.corner(t, k) - p0)) > tolerance) return false;
      }
      return true;
    };
    region.assign(1, seed);
    face_of[seed] = id;
    for (size_t i = 0; i < region.size(); ++i) {
      const int t = region[i];
      for (const int e : topology.triangle_edges(t)) {
        const MeshTopology::Edge& edge = topology.edges()[e];
        // Across a border or a non-manifold edge the neighbour is not well defined: stop there.
        if (edge.t1 < 0 || edge.extra > 0) continue;
        const int other = edge.t0 == t ? edge.t1 : edge.t0;
        if (other < 0 || face_of[other] >= 0) continue;
        // A degenerate neighbour has no normal of its own; the plane test alone decides.
        const bool aligned = normals[other].isZero() || normals[other].dot(n0) >= min_cos;
        if (aligned && on_seed_plane(other)) {
          face_of[other] = id;
          region.push_back(other);
        }
      }
    }
    std::sort(region.begin(), region.end());
    AnalyticFace face;
    face.surface = region_plane(mesh, region, seed, n0, tolerance);
    face.triangles = region;
    face.from_facets = true;
    faces.push_back(std::move(face));
  }
  // Degenerate triangles no planar region absorbed still need a face of their own, so that
  // the faces cover the mesh; they carry no plane.
  for (int t = 0; t < count; ++t) {
    if (face_of[t] >= 0) continue;
    face_of[t] = static_cast<int>(faces.size());
    faces.push_back(AnalyticFace{FreeformSurface{}, {t}, true, 0.0});
  }
  part.faces = std::move(faces);
}

}  // namespace grasp
