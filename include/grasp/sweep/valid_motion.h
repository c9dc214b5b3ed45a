// VALID-MOTION and sweep caching (thesis §3.4.2): does a set of parts, moving along a
// translation or a twist to infinity, collide with the parts that stand still?
//
//   grasp::Sweeper sweeper(assembly);                       // tolerance: docs/tolerances.md
//   grasp::PartSet moving(n);  moving.insert(cargo);
//   grasp::SweepResult r = sweeper.valid_motion(moving, moving.complement(),
//                                               grasp::Motion::translation({0, 0, 1}));
//   if (!r.free()) for (auto [i, j] : r.blocking) { /* still part j blocks moving part i */ }
//   sweeper.stats().hits;                                   // part-pair results reused
//
// Motions are grasp::Motion values (motion/motion.h): translations, twists and rotations (a
// rotation is tested over its full turn, the closure below; its exit translation is a separate
// question for the caller). Paths and unspecified motions cannot be swept (grasp::Error).
// Translations are decided exactly (up to the length tolerance): a still triangle B blocks a
// moving triangle A along d iff their projections onto the plane ⟂ d overlap with positive area
// and B lies ahead of A along d by more than the tolerance somewhere in the overlap.
// Twists (rotations, screws) use the thesis' rotational closure: the moving part is replaced by
// the solid it sweeps over a full turn about the axis, and that solid is translated along the
// axis in the direction of advance. This is exact for parts turning inside coaxial surfaces
// (a screw in its nut) and conservative elsewhere (it ignores the sense of rotation).
// A broad phase first: a pair whose boxes cannot meet along the motion is not blocked (a chip on
// a board of N chips is swept against N parts, of which only the board is near its path).
// Cost of one part pair: a BVH over the still part's m triangles in O(m log m), then
// O(log m + k) per moving triangle for its k candidates; never all triangle pairs. Each
// (moving part, still part, motion) triple is computed once and then cached (PREVIOUS-SWEEPS).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "grasp/model/assembly.h"
#include "grasp/model/blocking_pair.h"
#include "grasp/model/error.h"
#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"

namespace grasp {

// A pair of parts drawn overlapping (a reported interference planned anyway), with the depth of
// the overlap.
struct SweepOverlap {
  int a = -1, b = -1;
  double depth = 0.0;
};

struct SweepOptions {
  // Length tolerance L; 0 means the default of docs/tolerances.md (1e-6 × the assembly's
  // bounding-box diagonal). A pair of parts uses L + both parts' mesh_deflection, so a faceted
  // shaft slides out of a faceted hole of the same radius.
  double tolerance = 0.0;
  // Overlapping pairs: their overlap is a contact region. When one part of such a pair moves
  // against the other, it is swept eroded by the depth (each face moved inwards by it), so the
  // overlap it starts in is gone and only a motion that drives it deeper into the other part
  // collides (docs/tolerances.md, "Interference planned anyway"). The still part and every other
  // pair are swept as they are.
  std::vector<SweepOverlap> overlaps;
};

struct SweepResult {
  // Every blocked pair (moving ∈ S, still ∈ T), ordered by moving part, then still part.
  std::vector<BlockingPair> blocking;
  [[nodiscard]] bool free() const { return blocking.empty(); }
};

struct SweepCacheStats {
  std::int64_t hits = 0;      // part-pair results found in PREVIOUS-SWEEPS
  std::int64_t misses = 0;    // part-pair sweeps computed (and then stored)
  std::int64_t uncached = 0;  // part-pair sweeps of turned copies (rotation_exit)
  // Part pairs ruled out by their bounding boxes before the cache or any triangle: the moving
  // part's box swept along the motion misses the still part's box (grown by the tolerance).
  std::int64_t culled = 0;
};

// VALID-MOTION with the PREVIOUS-SWEEPS cache over one assembly (which must outlive it).
// Not thread-safe (the cache is mutated by const-looking queries).
class Sweeper {
 public:
  explicit Sweeper(const Assembly& assembly, const SweepOptions& options = {});

  // S moving along `motion` against T still; S and T must be disjoint sets of this assembly
  // (throws grasp::Error otherwise, or for a motion that is not sweepable).
  [[nodiscard]] SweepResult valid_motion(const PartSet& moving, const PartSet& still,
                                         const Motion& motion);
  // One part against one part, through the cache.
  [[nodiscard]] bool blocks(int moving, int still, const Motion& motion);

  // Where a rotation leaves for infinity. `motion` is a rotation (its angle and exit ignored)
  // whose full turn sweeps S free of T (valid_motion): the first angle θ = k·5°, k = 1…72, in the
  // rotation's sense, at which S, turned by θ, translates to infinity free of T along one of
  // ±axis, ±x, ±y, ±z (tried in that order). The full-turn closure makes every angle on the way
  // reachable; the turned copies are not cached. Returns the rotation with that angle and exit,
  // or nothing. Cost: up to 72 · 8 translation sweeps of S's parts against T's.
  [[nodiscard]] std::optional<Motion> rotation_exit(const PartSet& moving, const PartSet& still,
                                                    const Motion& motion);

  [[nodiscard]] const SweepCacheStats& stats() const { return stats_; }
  [[nodiscard]] double tolerance() const { return tolerance_; }
  // The tolerance of one part pair: L and both mesh deflections.
  [[nodiscard]] double pair_tolerance(int i, int j) const;
  void clear_cache();

 private:
  const Assembly* assembly_;
  double tolerance_;
  std::vector<Box3> boxes_;  // per part
  std::map<std::pair<int, int>, double> overlap_depth_;  // (a < b) → depth
  std::map<std::pair<int, int>, TriangleMesh> eroded_;   // (moving, still) → moving's mesh
  // The mesh part `moving` is swept with against `still`: eroded when they overlap.
  [[nodiscard]] const TriangleMesh& moving_mesh(int moving, int still);
  SweepCacheStats stats_;
  std::map<std::tuple<int, int, Motion>, bool> previous_sweeps_;
};

}  // namespace grasp
