// The exact arrangement of region boundaries on the sphere of directions behind the extended
// NDBG (thesis §5.1–5.2; docs/extended.md): CGAL's arrangement of geodesic arcs on the sphere
// with the exact kernel, built once by aggregated insertion and never edited, then walked face
// to face by the crossing rules. This header is the small interface of the one heavy translation
// unit (sphere_arrangement.cpp) that instantiates it; nothing of CGAL leaks out.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "grasp/blocking/blocking_graph.h"
#include "grasp/geom/types.h"

namespace grasp::detail {

// An open region of directions that puts weight 1 on one DBG arc.
struct SphereRegion {
  enum class Kind {
    cone,  // the interior of the cone spanned by heads[k] − tails[k] (the differences exact)
    half,  // the open hemisphere {d : normal·d < 0}
    whole  // every direction
  };
  Kind kind = Kind::cone;
  int arc = -1;
  std::vector<Vec3> heads, tails;
  // cone: a direction with a positive dot product with every generator, certifying the cone
  // pointed (checked exactly; a cone it does not certify is taken as whole).
  Vec3 axis = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // half
};

struct SphereStats {
  std::int64_t regions = 0, cones = 0, halves = 0, wholes = 0;
  std::int64_t flat = 0;           // cones with an empty interior (generators on a plane through 0)
  std::int64_t boundary_arcs = 0;  // curves inserted (a hemisphere's circle counts once)
  std::int64_t vertices = 0, edges = 0, faces = 0;
  std::int64_t crossings = 0;  // arc-weight updates by the crossing rules in the traversal
};

enum class SphereCellKind { vertex, edge, face };

struct SphereCell {
  SphereCellKind kind = SphereCellKind::face;
  // A unit direction in the cell: exact up to rounding for a vertex and an edge (a vertex, an
  // edge's inner point); for a face, a point of an edge on its boundary moved a little inwards,
  // which may lie outside a narrow face (`edge_point` and `inward` let a caller look further).
  Vec3 direction = Vec3::UnitZ();
  Vec3 edge_point = Vec3::UnitZ();  // face: an inner point of a bounding edge (unit)
  Vec3 inward = Vec3::UnitX();      // face: unit normal of that edge's circle, towards the face
  // Edge: its ends, and the unit normal of its circle about which it runs counter-clockwise
  // from `from` to `to` (at most half the circle).
  Vec3 from = Vec3::UnitX(), to = Vec3::UnitY(), normal = Vec3::UnitZ();
  // Face, when asked for (SphereArrangement::set_boundaries): each boundary cycle's vertices in
  // order, the face on the left (counter-clockwise seen from outside for its outer boundary).
  std::vector<std::vector<Vec3>> boundary;
  // Identities of this cell and, for an edge, of the faces on its left and right and of its two
  // ends: opaque, equal for the same cell within one walk (how a caller merges cells).
  std::uintptr_t id = 0;
  std::uintptr_t left = 0, right = 0, from_id = 0, to_id = 0;
};

class SphereArrangement {
 public:
  explicit SphereArrangement(const std::vector<SphereRegion>& regions);
  ~SphereArrangement();
  SphereArrangement(const SphereArrangement&) = delete;
  SphereArrangement& operator=(const SphereArrangement&) = delete;

  // Sets `g`'s weights cell by cell (g must start at zero and hold every region's arc) and calls
  // `visit` with each vertex, edge and face once, in a depth-first walk over the faces; the DBG
  // of a face follows from its neighbour's by the crossing rules, an edge's and a vertex's from
  // an adjacent face's. Stops early when `visit` returns false (then returns false). `g` is back
  // at zero afterwards.
  bool traverse(BlockingGraph& g,
                const std::function<bool(const SphereCell&, const BlockingGraph&)>& visit);

  // For each direction, the weight of every arc id (0 .. g.arc_ids() − 1) in the cell holding it,
  // as the traversal computes them (batched point location, then the walk).
  std::vector<std::vector<int>> weights_at(BlockingGraph& g, const std::vector<Vec3>& directions);

  // The kind and identity (SphereCell::id) of the cell holding each direction.
  std::vector<std::pair<SphereCellKind, std::uintptr_t>> locate_cells(
      const std::vector<Vec3>& directions);

  // Whether d lies in region r's open interior, exactly for the double vector d.
  [[nodiscard]] bool contains(int region, const Vec3& d) const;

  [[nodiscard]] const SphereStats& stats() const;
  // Whether walks fill SphereCell::boundary for faces (off: O(1) per face).
  void set_boundaries(bool on) { boundaries_ = on; }

 private:
  bool walk(
      BlockingGraph& g,
      const std::function<bool(const SphereCell&, const void* key, const BlockingGraph&)>& visit);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool boundaries_ = false;
};

}  // namespace grasp::detail
