// SEPARABLE (thesis §3.2.4, fig. 3.10): the geometric test of one proposed disassembly
// operation, the SeparabilityTest the decomposers call. For the two sides S1, S2 of a
// partitioning of a subassembly S1 ∪ S2:
//   1. LOCAL-FREEDOM: the moving side's freedom cone against the still side (§3.3), using only
//      the contacts between the two sides; no local motion means not separable.
//   2. USEFUL-DIRECTIONS: the motions worth extending (§3.4.1) — translations from the cone's
//      shape, screws of threaded contacts, and in the rigid model the spanning twists of the
//      6-D cone that are not rotations about a symmetry axis (§3.3.2).
//   3. VALID-MOTION for each, in that order, through the sweep cache (§3.4.2); the first free
//      motion separates. A rotation must also find its exit (Sweeper::rotation_exit).
//   0. A partitioning that splits a declared fixed pair (glued, press-fit) is not separable.
//   4. Otherwise PATH-PLAN (§3.5). A Constrained answer (S1', S2') is remembered: every later
//      partitioning whose sides contain S1' and S2' is rejected without asking again.
//
//   grasp::GeometricSeparability sep(assembly, graph, {.motions = grasp::MotionModel::hybrid});
//   grasp::Separation s = sep.test(lid, box_and_cargo);
//   sep.stats().calls;  sep.sweeper().stats().hits;
//
// Which side moves: the two sides are separated by one relative motion, so only one side's
// motions are tried, and that side is reported as moving: the side without the node's largest
// part by volume (the base stays put; ties: the lower part index stays). Motions of the
// moving side against the still side; parts outside S1 ∪ S2 are absent.
// Local freedom is cached per (moving side, its neighbours on the still side), because it
// depends on the contacts only; symmetries (for the rigid model) depend on the whole still side.
#pragma once

#include <cstdint>
#include <map>
#include <string_view>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"
#include "grasp/motion/local_freedom.h"
#include "grasp/motion/motion.h"
#include "grasp/plan/path_planner.h"
#include "grasp/plan/separability.h"
#include "grasp/sweep/valid_motion.h"

namespace grasp {

// Which local motions SEPARABLE considers (`grasp plan --motions`).
enum class MotionModel {
  translations,  // the 3-D translational cone and its useful directions only
  hybrid,        // + the screw motions of threaded contacts (§3.3.3's finite set D); default
  rigid,         // + the 6-D twist cone (cddlib, exact), all its useful spanning twists
};
[[nodiscard]] std::string_view to_string(MotionModel m);
// "translations", "hybrid", "rigid"; throws grasp::Error naming the choices otherwise.
[[nodiscard]] MotionModel parse_motion_model(std::string_view name);

struct SeparableOptions {
  MotionModel motions = MotionModel::hybrid;
  FreedomOptions freedom;
  // Length tolerance of the sweeps; 0: the connection graph's tolerance.
  double tolerance = 0.0;
  // Asked when a side is locally free but no motion tried is valid. Not owned; null: off.
  PathPlanner* path_planner = nullptr;
  double path_time_limit = 10.0;  // seconds per query
  Interrupt interrupt;            // passed to the path planner
};

struct SeparableStats {
  std::int64_t calls = 0;               // SEPARABLE calls
  std::int64_t locally_fixed = 0;       // rejected by local freedom (no useful motion)
  std::int64_t freedom_computed = 0;    // freedom cones computed (the rest came from the cache)
  std::int64_t motions_swept = 0;       // VALID-MOTION calls (a side along one motion)
  std::int64_t path_queries = 0;        // PATH-PLAN calls
  std::int64_t constrained_pruned = 0;  // rejected by an earlier Constrained answer
  std::int64_t fixed_pruned = 0;        // rejected because they split a declared fixed pair
  std::int64_t exact_cones = 0;         // cddlib conversions run (the rest: ConeCache hits)
  std::int64_t exact_cone_hits = 0;
  double freedom_seconds = 0.0, sweep_seconds = 0.0, path_seconds = 0.0;
};

class GeometricSeparability final : public SeparabilityTest {
 public:
  // `assembly` and `graph` (its connection graph) must outlive this object.
  GeometricSeparability(const Assembly& assembly, const ConnectionGraph& graph,
                        SeparableOptions options = {});

  [[nodiscard]] Separation test(const PartSet& first, const PartSet& second) override;

  [[nodiscard]] const SeparableStats& stats() const { return stats_; }
  [[nodiscard]] const Sweeper& sweeper() const { return sweeper_; }
  [[nodiscard]] const SeparableOptions& options() const { return options_; }

  // The motions SEPARABLE tries for `moving` against `still`, in order (exposed for tests and
  // for `grasp plan` diagnostics); empty when the side is locally fixed.
  [[nodiscard]] std::vector<Motion> useful_motions(const PartSet& moving, const PartSet& still);

 private:
  const Assembly* assembly_;
  const ConnectionGraph* graph_;
  SeparableOptions options_;
  Sweeper sweeper_;
  std::vector<double> volume_;
  std::vector<PartSet> neighbours_;
  std::vector<PartSymmetry> symmetries_;  // per part; computed on first use (rigid model)
  SeparableStats stats_;
  ConeCache cones_;
  std::map<std::pair<PartSet, PartSet>, std::vector<Motion>> freedom_cache_;
  std::vector<std::pair<PartSet, PartSet>> constrained_;
};

}  // namespace grasp
