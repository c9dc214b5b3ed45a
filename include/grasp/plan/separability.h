// The test of one proposed disassembly operation (SEPARABLE, thesis §3.2.4 fig. 3.10), as an
// interface so that the planner core needs no geometry: the geometric implementation is
// GeometricSeparability (plan/separable.h); tests inject mocks.
//
//   grasp::FunctionSeparability sep([](const grasp::PartSet& a, const grasp::PartSet& b) {
//     return grasp::Separation::yes(grasp::Motion::translation({0, 0, 1}),
//     grasp::MovingSide::first);
//   });
//   grasp::Separation s = sep.test(a, b);
//   sep.stats().geometric_calls();
//
// An answer says which stage decided it and keeps what was learned on the way: every locally
// free motion that was swept, with the blocking pairs the sweep found (an arc i → j of the
// directional blocking graph of that motion: moving part i hits still part j). Methods built
// on blocking graphs (ch. 4–6) and the reports read them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "grasp/model/blocking_pair.h"
#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"

namespace grasp {

enum class MovingSide { first, second };

// The stage of SEPARABLE that decided an answer, in the order GeometricSeparability runs them.
enum class SeparationStage {
  fixed_pair,     // the split separates a declared fixed pair: not separable, no geometry
  constrained,    // an earlier Constrained path-planner answer covers it: not separable
  local_freedom,  // no useful local motion (locally fixed)
  sweep,          // a swept motion is free (translation or twist)
  rotation_exit,  // a free rotation found its exit translation
  path_planner,   // PATH-PLAN decided (or path planning is off)
  other,          // a test that does not say (mocks, adapters)
};
// "fixed pair", "constrained", "local freedom", "sweep", "rotation exit", "path planner", "other".
[[nodiscard]] std::string_view to_string(SeparationStage stage);

// One useful motion that SEPARABLE swept, and what it hit.
struct MotionTrial {
  Motion motion;
  // Blocking pairs along it (moving part, still part), ordered by moving part, then still part;
  // empty when the motion was free.
  std::vector<BlockingPair> blocking;
};

// The answer for one partitioning: separable with a motion of one side, or not, with a reason.
struct Separation {
  bool separable = false;
  Motion motion;                          // when separable: the motion of `moving`
  MovingSide moving = MovingSide::first;  // which of the two sets travels away (or would)
  std::string reason;                     // why not (or how it was decided)
  SeparationStage stage = SeparationStage::other;
  // The motions swept, in the order tried, with their blocking pairs (the last one is the
  // separating motion when the answer was decided by a sweep).
  std::vector<MotionTrial> trials;
  // When a path planner's Constrained answer decided it (now or remembered): the subsets of
  // the first and of the second set that no path separates (thesis §3.5); otherwise empty sets
  // of universe 0.
  PartSet constrained_first, constrained_second;

  [[nodiscard]] static Separation yes(Motion m, MovingSide moving, std::string reason = {},
                                      SeparationStage stage = SeparationStage::other) {
    Separation s;
    s.separable = true;
    s.motion = std::move(m);
    s.moving = moving;
    s.reason = std::move(reason);
    s.stage = stage;
    return s;
  }
  [[nodiscard]] static Separation no(std::string reason,
                                     SeparationStage stage = SeparationStage::other) {
    Separation s;
    s.reason = std::move(reason);
    s.stage = stage;
    return s;
  }
};

// What every SeparabilityTest counts, and what the geometric one adds.
struct SeparableStats {
  std::int64_t calls = 0;               // SEPARABLE calls
  std::int64_t fixed_pruned = 0;        // decided by the fixed-pair stage
  std::int64_t constrained_pruned = 0;  // decided by an earlier Constrained answer
  std::int64_t locally_fixed = 0;       // decided by local freedom (no useful motion)
  // GeometricSeparability only:
  std::int64_t freedom_computed = 0;  // freedom cones computed (the rest came from the cache)
  std::int64_t motions_swept = 0;     // VALID-MOTION calls (a side along one motion)
  std::int64_t path_queries = 0;      // PATH-PLAN calls
  std::int64_t exact_cones = 0;       // cddlib conversions run (the rest: ConeCache hits)
  std::int64_t exact_cone_hits = 0;
  double freedom_seconds = 0.0, sweep_seconds = 0.0, path_seconds = 0.0;

  // The thesis' "geometric calls": SEPARABLE calls that reached geometry (not decided by a
  // fixed pair or an earlier Constrained answer).
  [[nodiscard]] std::int64_t geometric_calls() const {
    return calls - constrained_pruned - fixed_pruned;
  }
};

class SeparabilityTest {
 public:
  virtual ~SeparabilityTest() = default;
  // Can `first` and `second` (disjoint, non-empty) be taken apart in one operation? Counts the
  // call and its deciding stage, then asks decide().
  [[nodiscard]] Separation test(const PartSet& first, const PartSet& second);
  // The counts of every test, plus whatever an implementation adds (see extra_stats()).
  [[nodiscard]] SeparableStats stats() const;
  // Whether the answers come from the assembly's geometry by SEPARABLE's stages, so that their
  // trials list every blocking pair of every motion swept and the facts precedence expressions
  // rest on hold (thesis ch. 6: fewer parts never block more). A mock says nothing of the kind:
  // the linear method then asks it about every part in every node.
  [[nodiscard]] virtual bool geometric() const { return false; }

 protected:
  [[nodiscard]] virtual Separation decide(const PartSet& first, const PartSet& second) = 0;
  // Implementations with more to say fill the fields after `locally_fixed` here.
  virtual void extra_stats(SeparableStats& /*stats*/) const {}

 private:
  SeparableStats counts_;
};

// Adapts a function object.
class FunctionSeparability final : public SeparabilityTest {
 public:
  using Function = std::function<Separation(const PartSet&, const PartSet&)>;
  explicit FunctionSeparability(Function f) : f_(std::move(f)) {}

 protected:
  [[nodiscard]] Separation decide(const PartSet& first, const PartSet& second) override {
    return f_(first, second);
  }

 private:
  Function f_;
};

}  // namespace grasp
