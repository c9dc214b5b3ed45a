// An assembly's parts as convex pieces, eroded, with their contacts, for the extended NDBG
// (docs/extended.md, "Pieces" and "Contacts and tolerance").
#include <cmath>
#include <string>
#include <vector>

#include "grasp/extended/extended_ndbg.h"
#include "grasp/model/error.h"

namespace grasp {
namespace {

// Whether a closed, outward-oriented mesh bounds a convex solid: no vertex more than `tol`
// outside the plane of any triangle. O(T·V); meshes above the size limit are taken as
// non-convex (their triangles become the pieces: exact, only slower).
bool convex_mesh(const TriangleMesh& mesh, double tol) {
  if (mesh.triangles.empty() || static_cast<int>(mesh.triangles.size()) > kConvexTestTriangles)
    return false;
  if (!(mesh.volume() > 0)) return false;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const Vec3 n = mesh.normal(t);
    if (n.norm() == 0) continue;
    const Vec3 a = mesh.corner(t, 0);
    for (const Vec3& v : mesh.vertices)
      if (n.dot(v - a) > tol) return false;
  }
  return true;
}

}  // namespace

ExtendedNdbg extended_ndbg(const Assembly& assembly, const ConnectionGraph& graph,
                           const PartSet& node, const AssemblyExtendedOptions& options) {
  std::vector<int> local(assembly.parts.size(), -1);
  int count = 0;
  node.for_each([&](int i) {
    if (i < 0 || i >= static_cast<int>(assembly.parts.size()))
      throw Error(assembly.source, "extended NDBG: part " + std::to_string(i) + " out of range");
    local[static_cast<std::size_t>(i)] = count++;
  });
  const double tolerance = graph.tolerance;
  std::vector<ConvexPiece> pieces;
  std::vector<std::int64_t> per_part;
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    if (local[i] < 0) continue;
    const Part& part = assembly.parts[i];
    const double e = 0.5 * tolerance + part.mesh_deflection;
    const std::size_t before = pieces.size();
    if (convex_mesh(part.mesh, tolerance)) {
      for (ConvexPiece& p : erode(convex_piece(local[i], part.mesh), e))
        pieces.push_back(std::move(p));
    } else {
      for (int t = 0; t < static_cast<int>(part.mesh.triangles.size()); ++t) {
        const ConvexPiece tri = triangle_piece(local[i], part.mesh.corner(t, 0),
                                               part.mesh.corner(t, 1), part.mesh.corner(t, 2));
        for (ConvexPiece& p : erode(tri, e, part.mesh.normal(t))) pieces.push_back(std::move(p));
      }
    }
    per_part.push_back(static_cast<std::int64_t>(pieces.size() - before));
  }
  std::int64_t total = 0, pairs = 0;
  for (const std::int64_t k : per_part) {
    pairs += total * k;
    total += k;
  }
  if (pairs > options.max_piece_pairs)
    throw Error(assembly.source, "extended NDBG: " + std::to_string(pieces.size()) +
                                     " pieces make " + std::to_string(pairs) +
                                     " pairs, more than the limit of " +
                                     std::to_string(options.max_piece_pairs) +
                                     " (the parts are not convex: each triangle is a piece)");
  std::vector<DirectionalConstraint> contacts;
  for (const Link& link : graph.links) {
    if (link.a < 0 || link.b < 0 || link.a >= static_cast<int>(local.size()) ||
        link.b >= static_cast<int>(local.size()))
      continue;
    if (local[static_cast<std::size_t>(link.a)] < 0 || local[static_cast<std::size_t>(link.b)] < 0)
      continue;
    for (const PointPlaneConstraint& c : link.constraints)
      contacts.push_back({local[static_cast<std::size_t>(c.moving)],
                          local[static_cast<std::size_t>(c.still)], c.normal});
  }
  return ExtendedNdbg(count, pieces, contacts);
}

}  // namespace grasp
