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
//   grasp::PlanningContext ctx(assembly, graph, request);   // request.separable.motions, ...
//   grasp::GeometricSeparability sep(ctx);
//   grasp::Separation s = sep.test(lid, box_and_cargo);
//   for (const grasp::MotionTrial& t : s.trials) use(t.motion, t.blocking);
//   sep.stats().calls;  ctx.sweep_stats().hits;
//
// Each stage is a public member, run by test() in the order above and testable alone.
//
// Which side moves: the two sides are separated by one relative motion, so only one side's
// motions are tried, and that side is reported as moving: the side without the node's largest
// part by volume (the base stays put; ties: the lower part index stays). Motions of the
// moving side against the still side; parts outside S1 ∪ S2 are absent.
// Local freedom is cached per (moving side, its neighbours on the still side), because it
// depends on the contacts only; symmetries (for the rigid model) depend on the whole still side.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"
#include "grasp/model/motion.h"
#include "grasp/plan/planning_context.h"
#include "grasp/plan/separability.h"

namespace grasp {

class GeometricSeparability final : public SeparabilityTest {
 public:
  // Over a run's context (which must outlive this object and have geometry); the motion model
  // and the path time limit come from its request.
  explicit GeometricSeparability(PlanningContext& context);
  // With a context of its own, for callers that plan nothing else.
  GeometricSeparability(const Assembly& assembly, const ConnectionGraph& graph,
                        PlanRequest request = {});
  GeometricSeparability(const Assembly&&, const ConnectionGraph&, PlanRequest = {}) = delete;
  GeometricSeparability(const Assembly&, const ConnectionGraph&&, PlanRequest = {}) = delete;
  ~GeometricSeparability() override;

  [[nodiscard]] PlanningContext& context() const { return *context_; }
  [[nodiscard]] bool geometric() const override { return true; }

  // ---- the stages of test(), in order ----
  // 0. A split that separates a declared fixed pair: not separable (no geometry asked).
  [[nodiscard]] std::optional<Separation> fixed_pair_stage(const PartSet& first,
                                                           const PartSet& second) const;
  // 0'. A split covered by an earlier Constrained path-planner answer: not separable.
  [[nodiscard]] std::optional<Separation> constrained_stage(const PartSet& first,
                                                            const PartSet& second) const;
  // Which side moves: the one without the largest part by volume (ties: the lower index stays).
  [[nodiscard]] MovingSide moving_side(const PartSet& first, const PartSet& second) const;
  // 1–2. LOCAL-FREEDOM and USEFUL-DIRECTIONS: the motions SEPARABLE sweeps for `moving` against
  // `still`, in order; empty when the side is locally fixed. Cached per (moving side, its
  // neighbours on the still side), or per (moving, still) in the rigid model.
  [[nodiscard]] std::vector<Motion> useful_motions(const PartSet& moving, const PartSet& still);
  // 3. VALID-MOTION of each motion in order, through the sweep cache; the first free one
  // separates (a rotation only once rotation_exit_stage finds its exit). Every motion swept is
  // appended to `trials` with the blocking pairs found.
  [[nodiscard]] std::optional<Separation> sweep_stage(const PartSet& moving, const PartSet& still,
                                                      MovingSide side,
                                                      const std::vector<Motion>& motions,
                                                      std::vector<MotionTrial>& trials);
  // 3'. A rotation whose full turn sweeps free: its angle and exit translation, if any.
  [[nodiscard]] std::optional<Motion> rotation_exit_stage(const PartSet& moving,
                                                          const PartSet& still,
                                                          const Motion& rotation);
  // 4. PATH-PLAN (or "path planning off"); a Constrained answer is remembered for
  // constrained_stage.
  [[nodiscard]] Separation path_stage(const PartSet& first, const PartSet& second);

 protected:
  [[nodiscard]] Separation decide(const PartSet& first, const PartSet& second) override;
  void extra_stats(SeparableStats& stats) const override;

 private:
  std::unique_ptr<PlanningContext> own_context_;  // the convenience constructor's
  PlanningContext* context_;
  std::vector<double> volume_;
  SeparableStats stats_;  // the geometric counters (the base class counts calls and stages)
  std::map<std::pair<PartSet, PartSet>, std::vector<Motion>> freedom_cache_;
  std::vector<std::pair<PartSet, PartSet>> constrained_;
};

}  // namespace grasp
