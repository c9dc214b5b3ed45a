// The extended non-directional blocking graph (thesis ch. 5; docs/extended.md): for every
// direction d at once, which part collides with which when it translates along d to infinity
// while the others stay. Parts are unions of convex pieces (a triangle of a mesh, or a whole
// convex solid); for each pair of pieces of different parts the configuration obstacle
// C = Q ⊖ P = {q − p} is a convex polytope whose central projection on the sphere, the interior
// of the cone its vertices span, is the set of directions along which P collides with Q
// (§5.1–5.2). The arrangement of all those regions' boundaries, with the contact constraints of
// touching parts as hemispheres (§5.1, last paragraph), is computed exactly and walked cell by
// cell — vertices, edges and faces — each cell's weighted DBG following from a neighbour's by the
// crossing rules: arc i → j weighs the number of piece pairs (and violated contact constraints)
// along which i collides with j.
//
//   std::vector<grasp::ConvexPiece> pieces = {grasp::convex_piece(0, cube0), ...};
//   grasp::ExtendedNdbg ndbg(4, pieces, /*contacts=*/{});
//   ndbg.traverse([](const grasp::ExtendedCell& cell, const grasp::BlockingGraph& dbg) {
//     ... cell.kind, cell.direction, dbg.weight(ndbg.arc_id(i, j)) ...
//     return true;   // false stops
//   });
//
// Cost (§5.2): m region boundaries from O(v²) piece pairs, an arrangement of O(m + k) cells for k
// boundary crossings, built by one aggregated insertion (a sweep) in O((m + k) log m); the walk
// makes O(m + k) weight changes. Exact throughout: every decision is a sign of a polynomial in
// the input doubles, decided by CGAL's filtered exact kernel.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "grasp/blocking/blocking_graph.h"
#include "grasp/blocking/ndbg.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/geom/mesh.h"
#include "grasp/geom/types.h"
#include "grasp/model/assembly.h"
#include "grasp/model/part_set.h"

namespace grasp {

namespace detail {
class SphereArrangement;
}

// A convex piece of one part: the convex hull of `vertices`, with the face normals and edge
// directions that the separating-axis test of two pieces tries.
struct ConvexPiece {
  int part = -1;
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;  // of its faces (a triangle: its one normal)
  std::vector<Vec3> edges;    // directions of its edges
};

// A triangle as a piece.
[[nodiscard]] ConvexPiece triangle_piece(int part, const Vec3& a, const Vec3& b, const Vec3& c);
// A closed convex mesh as one piece (the caller vouches for convexity).
[[nodiscard]] ConvexPiece convex_piece(int part, const TriangleMesh& mesh);
// The piece shrunk by at least `e` everywhere: scaled about its vertex centroid by
// 1 − e / (least distance from the centroid to a face plane); a triangle moved `e` against
// `outward` (its solid's outward normal) and its edges `e` inwards in its plane (scaled about
// its incentre), or nothing when its inradius is at most e. The erosion that makes touching
// pieces disjoint (docs/extended.md, "Contacts and tolerance").
[[nodiscard]] std::vector<ConvexPiece> erode(const ConvexPiece& piece, double e,
                                             const Vec3& outward = Vec3::Zero());

struct ExtendedNdbgStats {
  std::int64_t pieces = 0, piece_pairs = 0;
  std::int64_t regions = 0, whole_regions = 0, flat_regions = 0, contact_regions = 0;
  std::int64_t boundary_arcs = 0;
  std::int64_t vertices = 0, edges = 0, faces = 0;  // of the arrangement
  std::int64_t crossings = 0;                       // weight updates of the walks so far
  double build_seconds = 0.0;
};

struct ExtendedCell {
  NdbgCellKind kind = NdbgCellKind::face;
  // A unit direction in the cell (rounded: see certified_direction for one checked exactly).
  Vec3 direction = Vec3::UnitZ();
  // Faces: a point of a bounding edge and the normal of its circle towards the face, from which
  // directions deeper in the face are tried.
  Vec3 edge_point = Vec3::UnitZ();
  Vec3 inward = Vec3::UnitX();
  // Edges: the ends, and the unit normal of the great circle about which the edge runs
  // counter-clockwise from `from` to `to` (at most half the circle).
  Vec3 from = Vec3::UnitX(), to = Vec3::UnitY(), normal = Vec3::UnitZ();
  // Faces, with traverse(visit, true): each boundary cycle's vertices in order, the face on the
  // left of each arc (counter-clockwise seen from outside for the outer boundary).
  std::vector<std::vector<Vec3>> boundary;
  // Opaque identities within one traversal: this cell's, and an edge's faces (left, right) and
  // ends (from, to).
  std::uintptr_t id = 0;
  std::uintptr_t left = 0, right = 0, from_id = 0, to_id = 0;
};

// A subassembly removable by one translation to infinity (thesis Thms 5.1–5.2).
struct RemovableSet {
  PartSet moving;  // translates along `direction`; the other parts stay
  Vec3 direction = Vec3::UnitZ();
  bool certified = false;  // `direction` itself checked exactly (separates); else the cell's
                           // rounded point, off the exact cell by round-off
  NdbgCellKind cell = NdbgCellKind::face;  // the kind of cell the direction comes from
};

// A connected set of directions along which a part set translates away: free cells merged
// across their incidences (faces through free edges, edges through free vertices).
struct SeparatingRegion {
  int dimension = 2;  // 2: holds an open face; 1: arcs only; 0: single directions only
  std::int64_t faces = 0, edges = 0, vertices = 0;
  Vec3 direction = Vec3::UnitZ();  // a direction of the region
  bool checked = false;            // `direction` checked exactly (ExtendedNdbg::separates)
  // The arcs bounding the region's faces against blocked faces: from, to, the normal about which
  // the arc runs counter-clockwise (the region on its left), and whether the arc itself belongs
  // to the region.
  struct Arc {
    Vec3 from, to, normal;
    bool included = false;
  };
  std::vector<Arc> boundary;
};

class ExtendedNdbg {
 public:
  // `pieces`: every piece names its part (0 .. parts − 1); pieces of one part never block each
  // other. `contacts`: point-plane constraints of touching parts (translational halves), each a
  // hemisphere {normal·d < 0} on the arc moving → still. Throws grasp::Error for a part out of
  // range.
  ExtendedNdbg(int parts, const std::vector<ConvexPiece>& pieces,
               const std::vector<DirectionalConstraint>& contacts);
  ~ExtendedNdbg();
  ExtendedNdbg(ExtendedNdbg&&) noexcept;
  ExtendedNdbg& operator=(ExtendedNdbg&&) noexcept;

  [[nodiscard]] int parts() const { return parts_; }
  // The arcs that carry weight somewhere (BlockingGraph ids), and the id of i → j or −1.
  [[nodiscard]] const std::vector<std::pair<int, int>>& arcs() const { return arcs_; }
  [[nodiscard]] int arc_id(int i, int j) const;

  // Every vertex, edge and face once with its DBG (weights on arcs()); stops when `visit`
  // returns false, and returns false then.
  bool traverse(const std::function<bool(const ExtendedCell&, const BlockingGraph&)>& visit,
                bool boundaries = false);

  // For each direction, the weights of arcs() in the cell holding it, as the walk computes them.
  [[nodiscard]] std::vector<std::vector<int>> weights_at(const std::vector<Vec3>& directions);

  // The weights of arcs() at d by testing d against every region, exactly: O(regions), no
  // arrangement (the walk's oracle, and a witness test for a cell's rounded point).
  [[nodiscard]] std::vector<int> weights_by_membership(const Vec3& d) const;

  // Exactly: whether translating `moving` along d (the double vector as given) collides with no
  // part outside it — no region of an arc from `moving` to the rest holds d.
  [[nodiscard]] bool separates(const PartSet& moving, const Vec3& d) const;
  // A direction of `cell` (as the traversal gave it) along which `moving` is exactly free, or
  // std::nullopt when none of those tried is (a very narrow face, or an edge or vertex whose
  // rounded point falls off it). Tried: the cell's point; for an edge or a vertex, the nearest
  // directions of small integer coordinates (up to 24), where exact contact directions lie; for
  // a face, points ever closer to a bounding edge.
  [[nodiscard]] std::optional<Vec3> certified_direction(const ExtendedCell& cell,
                                                        const PartSet& moving) const;

  // Every proper subset S removable by one translation: ALL-SUBASSEMBLIES on the DBG of every
  // cell (Thm 5.2), each set once, ordered by its parts; the direction of a face where one was
  // certified, else of the first cell found. `connected`: only S and its complement both
  // connected by `neighbours` (per part, the parts it is linked with), the filtering of §5.4.
  [[nodiscard]] std::vector<RemovableSet> removable_sets(
      const std::vector<PartSet>* neighbours = nullptr);

  // The complete set of directions along which `moving` translates away from the others
  // (thesis §5.5, Thm 5.3): the cells where no arc leaves it, with their boundaries.
  [[nodiscard]] std::vector<ExtendedCell> separating_cells(const PartSet& moving);
  // The same merged into connected regions, largest dimension first (then by size).
  [[nodiscard]] std::vector<SeparatingRegion> separating_regions(const PartSet& moving);

  [[nodiscard]] const ExtendedNdbgStats& stats() const { return stats_; }

 private:
  int parts_ = 0;
  std::vector<std::pair<int, int>> arcs_;
  std::vector<std::vector<int>> arc_of_;      // [i][j] → arc id or −1
  std::vector<std::vector<int>> regions_of_;  // per arc, its region ids
  std::unique_ptr<detail::SphereArrangement> sphere_;
  ExtendedNdbgStats stats_;
};

// The extended NDBG of the parts of `node` (part k of the result is node's k-th member, in
// increasing order) of an assembly with its connection graph: a part whose closed mesh is convex
// (at most kConvexTestTriangles triangles, every vertex within the tolerance inside every
// triangle's plane) is one piece, any other its triangles; each piece eroded by half the
// graph's length tolerance plus the part's mesh deflection (the independent motion checker's
// rule: docs/extended.md, "Contacts and tolerance"); the translational halves of the real
// contacts' point-plane constraints between the node's parts as hemispheres. Throws
// grasp::Error when the pieces would make more than `max_piece_pairs` pairs (the arrangement
// grows with their square): the message says how many.
inline constexpr int kConvexTestTriangles = 4096;
struct AssemblyExtendedOptions {
  std::int64_t max_piece_pairs = 200000;
};
[[nodiscard]] ExtendedNdbg extended_ndbg(const Assembly& assembly, const ConnectionGraph& graph,
                                         const PartSet& node,
                                         const AssemblyExtendedOptions& options = {});

}  // namespace grasp
