// The non-directional blocking graph for translations (thesis §4.2.2–4.2.3): the arrangement of
// the constraint great circles on the sphere of directions, and the directional blocking graph
// (DBG) of each of its cells — vertices, edges and faces, since a part may be free only along an
// arc of a great circle or along a single direction.
//
//   std::vector<grasp::DirectionalConstraint> cs = {{0, 1, {0, 0, 1}}, {1, 0, {0, 0, -1}}};
//   grasp::TranslationNdbg ndbg(2, {{0, 1}, {1, 0}}, cs);
//   ndbg.traverse([](const grasp::NdbgCell& cell, const grasp::BlockingGraph& dbg) {
//     ... cell.kind, cell.direction, dbg.present_arcs() ...
//     return true;                                       // false stops the traversal
//   });
//
// Construction merges the constraint normals that agree within the angular tolerance into one
// circle (docs/design.md, "The non-directional blocking graph"): a normal within the tolerance
// of an earlier circle's normal, or of its opposite, lies on that circle. The arrangement is then
// exact: every decision is the sign of a 3 × 3 determinant of input vectors, evaluated in double
// precision with an error bound and in exact rational arithmetic when the bound does not settle
// it. There is no planar sweep: each circle's vertices are its crossings with the other circles,
// sorted exactly by angle about its normal, so the arrangement is O(k²) vertices found in
// O(k² log k) time for k circles. The traversal walks every circle once, the DBG of its first
// vertex set from the signs of every circle there and each next cell's DBG by the crossing rules
// (one circle changes sign: the weights of its constraints change by one), O(k²) weight changes
// over the whole arrangement.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "grasp/blocking/blocking_graph.h"
#include "grasp/geom/types.h"
#include "grasp/model/tolerances.h"

namespace grasp {

// Part `moving`, translating along d while part `still` stays, violates the constraint when
// normal·d < 0 (the point-plane convention of the connection graph, translational half).
struct DirectionalConstraint {
  int moving = -1, still = -1;
  Vec3 normal = Vec3::Zero();
};

struct NdbgOptions {
  // Normals closer than this angle (radians), or this close to opposite, share a circle.
  double angular_tolerance = kAngularTolerance;
  // Normal entries smaller than this fraction of the largest are round-off, cleared first.
  double relative_zero = 1e-9;
  // Vertices of one circle closer than this angle are walked as one (every circle through any
  // of them sliding), the arrangement's counterpart of local freedom's sliding-axis snapping:
  // a faceted peg's wall circles cross each other 1e-7 apart around its axis. 0: exact cells.
  double snap_angle = 0.0;
};

struct NdbgStats {
  int constraints = 0;    // the input's
  int circles = 0;        // distinct great circles after merging
  std::int64_t vertices = 0, edges = 0, faces = 0;  // of the exact arrangement
  std::int64_t cells_visited = 0;  // by traverse(), counting a face once per bounding edge
  std::int64_t crossings = 0;      // arc-weight updates made by the crossing rules (one per arc
                                   // and circle changing sign, whatever the constraint count)
  NdbgStats& operator+=(const NdbgStats& o);
};

enum class NdbgCellKind { vertex, edge, face };

// One great circle of the arrangement and what it weighs on each arc: of the constraints on
// that arc whose (merged) normal is the circle's, `plus` (violated where normal·d < 0), and
// `minus` the opposite ones (violated where normal·d > 0).
struct NdbgCircle {
  Vec3 normal = Vec3::UnitZ();  // unit
  struct Weight {
    int arc = -1, plus = 0, minus = 0;
  };
  std::vector<Weight> weights;  // one per arc
};

// A vertex of circle k: the point sign·(n_k × n_other) where circle `other` crosses it.
struct NdbgCrossing {
  int other = -1;
  int sign = 1;
};

// Every circle's crossings with the others, counter-clockwise about its normal, equal points
// grouped (exactly): the sorted vertices of the arrangement. The order restricted to a subset of
// the circles is the subset's order, so a planning run sorts its assembly's circles once and
// every node's NDBG filters. O(k² log k) predicates for k circles.
class CrossingOrder {
 public:
  explicit CrossingOrder(std::vector<Vec3> normals);
  [[nodiscard]] int circles() const { return static_cast<int>(normals_.size()); }
  [[nodiscard]] const std::vector<std::vector<NdbgCrossing>>& of(int circle) const {
    return groups_[static_cast<std::size_t>(circle)];
  }

 private:
  std::vector<Vec3> normals_;
  std::vector<std::vector<std::vector<NdbgCrossing>>> groups_;
};

// The merging rule (docs/design.md): `n` cleaned (entries below relative_zero of the largest set
// to zero) and normalised goes on the first of `normals` within the angle whose cosine is
// `cos_tolerance` of it or of its opposite (`sign` ±1), else is appended. Returns the circle's
// index, or −1 for a zero or non-finite normal.
int assign_circle(std::vector<Vec3>& normals, const Vec3& n, double cos_tolerance,
                  double relative_zero, int& sign);

struct NdbgCell {
  NdbgCellKind kind = NdbgCellKind::face;
  // A unit direction in the cell (rounded: in a cell narrower than round-off it may lie just
  // outside; `signs` is exact).
  Vec3 direction = Vec3::UnitZ();
  // The circle being walked (the edge's, the vertex's lowest one walked so far); −1 without.
  int circle = -1;
  // Per circle, the exact sign of circle_normal(c)·d for d in the cell (−1, 0, +1).
  const std::vector<signed char>* signs = nullptr;
};

class TranslationNdbg {
 public:
  // `arcs`: the ordered part pairs that may carry weight (BlockingGraph); every constraint's
  // (moving, still) must be one of them. Throws grasp::Error otherwise.
  TranslationNdbg(int parts, std::vector<std::pair<int, int>> arcs,
                  std::vector<DirectionalConstraint> constraints, const NdbgOptions& options = {});
  // From circles merged already (distinct, unit normals; weights on arc ids of `arcs`), e.g. by
  // a caller that merges a whole assembly's normals once for many nodes. The constraint
  // accessors below are then empty. Throws grasp::Error for an arc id out of range.
  TranslationNdbg(int parts, std::vector<std::pair<int, int>> arcs,
                  std::vector<NdbgCircle> circles, const NdbgOptions& options = {});
  // The same with the vertices taken from `order`, a crossing order of a superset of the circles:
  // circle c here is circle ids[c] there (same normal). Nothing is sorted.
  TranslationNdbg(int parts, std::vector<std::pair<int, int>> arcs,
                  std::vector<NdbgCircle> circles, const CrossingOrder& order,
                  const std::vector<int>& ids, const NdbgOptions& options = {});

  [[nodiscard]] int parts() const { return parts_; }
  [[nodiscard]] int circles() const { return static_cast<int>(circles_.size()); }
  [[nodiscard]] const Vec3& circle_normal(int c) const { return circles_[c].normal; }
  // The circle of constraint i, and whether its normal is the circle's (+1) or opposite (−1).
  [[nodiscard]] int circle_of(int i) const { return circle_of_[i]; }
  [[nodiscard]] int sign_of(int i) const { return sign_of_[i]; }
  [[nodiscard]] const std::vector<DirectionalConstraint>& constraints() const {
    return constraints_;
  }
  [[nodiscard]] const std::vector<std::pair<int, int>>& arcs() const { return arcs_; }

  // Calls `visit` with every cell and its DBG: each vertex once (once per circle through it when
  // snapping), each edge once, each face once per edge bounding it; with no circle, the one
  // face; with one circle, its one closed edge and two faces. Vertices only when `vertices_only`
  // (what PARTITION needs: by the thesis' Property 4.1 a set free in a cell is free at every
  // vertex bounding it). Stops when `visit` returns false; returns false then.
  bool traverse(const std::function<bool(const NdbgCell&, const BlockingGraph&)>& visit,
                bool vertices_only = false);
  [[nodiscard]] const NdbgStats& stats() const { return stats_; }

 private:
  using Entry = NdbgCrossing;
  // The vertices of every circle (sorted here, or filtered from `order`), and the counts.
  void finish(const CrossingOrder* order = nullptr, const std::vector<int>* ids = nullptr);
  void check_circles();  // arcs and weights of given circles; counts their constraints
  void set_sign(int circle, int sign, BlockingGraph& g);
  std::vector<std::vector<std::vector<Entry>>> groups_;  // per circle, its vertices in order

  int parts_;
  std::vector<std::pair<int, int>> arcs_;
  std::vector<DirectionalConstraint> constraints_;
  NdbgOptions options_;
  std::vector<NdbgCircle> circles_;
  std::vector<int> circle_of_, sign_of_;  // per constraint (the first constructor's)
  std::vector<signed char> signs_;             // the traversal's current cell
  std::vector<std::uint32_t> at_first_;        // marks (epoch_) of the circles at a walk's start
  std::uint32_t epoch_ = 0;
  NdbgStats stats_;
};

// The sign (−1, 0, +1) of det[a, b, c] = a·(b × c), exactly for the double inputs.
[[nodiscard]] int orientation(const Vec3& a, const Vec3& b, const Vec3& c);
// The sign of a·b, exactly.
[[nodiscard]] int dot_sign(const Vec3& a, const Vec3& b);

}  // namespace grasp
