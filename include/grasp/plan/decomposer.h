// DECOMPOSE methods (thesis §3.2.2, ch. 4, ch. 6) as plug-ins behind one interface, made by
// name for a planning run's context (OMPL-style). Every method passes the generic conformance
// suite in tests/plan/decomposer_conformance.h.
//
//   grasp::PlanningContext ctx(assembly, graph, request);
//   std::unique_ptr<grasp::Decomposer> d = grasp::make_decomposer("generate-test", ctx);
//   grasp::GeometricSeparability sep(ctx);
//   grasp::DecomposeResult all = d->decompose_all(node, sep);          // every feasible split
//   // or lazily, stopping at the first one the caller likes:
//   grasp::PartitionCallback first([](grasp::FeasiblePartition&& f) { keep(f); return false; });
//   d->decompose(node, sep, first);
//
// A method streams the feasible partitionings of a node in its own documented, deterministic
// order, and stops as soon as the sink asks: `--graph one` takes them lazily and does only the
// work one AND-tree needs.
//
// "generate-test" is DECOMPOSE of fig. 3.8: generate the candidate partitionings
// (CONN-PARTITIONINGS in its order, or all of them when `connected` is false) and pass on those
// the SeparabilityTest accepts. Its cost is the number of candidates examined times one test.
//
// "linear" is DECOMPOSE of fig. 6.1 with precedence expressions (grasp/plan/linear.h).
//
// "partition" is PARTITION of ch. 4 (grasp/plan/partition.h): the candidates are the locally
// free partitionings the node's non-directional blocking graph gives — translations and, with
// hybrid motions, the screws and rotations of threaded and cylindrical contacts — each tested by
// the same SeparabilityTest. Every partitioning SEPARABLE accepts has a locally free side, so the
// feasible set is generate-and-test's; the cost no longer grows with the number of cut-sets.
// Translations and hybrid motions only (the rigid model throws grasp::Error).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"
#include "grasp/plan/partition.h"
#include "grasp/plan/planning_context.h"
#include "grasp/plan/separability.h"

namespace grasp {

struct FeasiblePartition {
  PartSet moving, still;  // disassembly: `moving` travels to infinity away from `still`
  Motion motion;
};

// Where a method streams its answers for one node.
class PartitionSink {
 public:
  virtual ~PartitionSink() = default;
  // A feasible partitioning; return false to stop the enumeration.
  virtual bool feasible(FeasiblePartition&& partition) = 0;
  // Every DecomposeOptions::progress_every candidates, with the count examined so far in this
  // node (a node of a fastener-rich product can have hundreds of thousands).
  virtual void progress(std::uint64_t /*candidates*/) {}
};

// A sink from a function object.
class PartitionCallback final : public PartitionSink {
 public:
  explicit PartitionCallback(std::function<bool(FeasiblePartition&&)> f) : f_(std::move(f)) {}
  bool feasible(FeasiblePartition&& p) override { return f_(std::move(p)); }

 private:
  std::function<bool(FeasiblePartition&&)> f_;
};

struct LinearStats {
  std::int64_t movable_calls = 0;    // MOVABLE calls (parts whose rest is connected)
  std::int64_t geometric_calls = 0;  // of them, answered by SEPARABLE
  std::int64_t pe_evaluations = 0;   // expressions evaluated
  std::int64_t pe_hits = 0;          // of them, T or F (a geometric call saved)
  std::int64_t pe_created = 0;       // expressions made from geometric answers
  std::int64_t root_sweeps = 0;      // extra sweeps against the root's parts (global)
  LinearStats& operator+=(const LinearStats& o);
};

struct DecomposeStats {
  std::uint64_t candidates = 0;  // partitionings examined (SEPARABLE calls)
  PartitionStats partition;      // the partition method's NDBG counters (zero otherwise)
  LinearStats linear;            // the linear method's (zero otherwise)
};

// How one streamed DECOMPOSE ended.
struct DecomposeOutcome {
  bool interrupted = false;  // the run's deadline or cancel token stopped it
  bool stopped = false;      // the sink asked to stop
  // Non-fatal notes, e.g. more than 2^20 candidates in the all-partitionings mode.
  std::vector<std::string> warnings;
  DecomposeStats stats;
};

// Every feasible partitioning of a node, collected.
struct DecomposeResult {
  std::vector<FeasiblePartition> feasible;  // in the method's order
  bool interrupted = false;
  std::vector<std::string> warnings;
  DecomposeStats stats;
};

// What a method can do (OMPL's PlannerSpecs).
struct DecomposerSpecs {
  bool supports_unconnected = false;  // honours DecomposeOptions::connected == false
};

class Decomposer {
 public:
  // `context` must outlive the decomposer.
  explicit Decomposer(PlanningContext& context) : context_(&context) {}
  virtual ~Decomposer() = default;
  Decomposer(const Decomposer&) = delete;
  Decomposer& operator=(const Decomposer&) = delete;

  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual DecomposerSpecs specs() const = 0;
  // Streams the feasible partitionings of `node` (a part set over the context's parts, at
  // least one part) to `sink`, each unordered pair at most once, in the method's order, until
  // the sink returns false or the context's interrupt triggers. Options (connected, progress
  // interval) come from the context's request. Throws grasp::Error on misuse (bad node, an
  // unconnected request the method cannot honour).
  virtual DecomposeOutcome decompose(const PartSet& node, SeparabilityTest& separability,
                                     PartitionSink& sink) = 0;
  // The whole stream, collected.
  [[nodiscard]] DecomposeResult decompose_all(const PartSet& node, SeparabilityTest& separability);

  [[nodiscard]] PlanningContext& context() const { return *context_; }

 protected:
  // Throws grasp::Error unless `node` is a non-empty set of the context's parts.
  void check_node(const PartSet& node) const;

 private:
  PlanningContext* context_;
};

// Above this many candidates the all-partitionings mode adds a warning.
inline constexpr std::uint64_t kManyPartitionings = std::uint64_t{1} << 20;

class GenerateTestDecomposer final : public Decomposer {
 public:
  using Decomposer::Decomposer;
  [[nodiscard]] std::string_view name() const override { return "generate-test"; }
  [[nodiscard]] DecomposerSpecs specs() const override { return {true}; }
  DecomposeOutcome decompose(const PartSet& node, SeparabilityTest& separability,
                             PartitionSink& sink) override;
};

// How many of a node's locally free partitionings the partition method sorts before testing.
inline constexpr std::size_t kPartitionBatch = 64;

class PartitionDecomposer final : public Decomposer {
 public:
  using Decomposer::Decomposer;
  [[nodiscard]] std::string_view name() const override { return "partition"; }
  [[nodiscard]] DecomposerSpecs specs() const override { return {true}; }
  DecomposeOutcome decompose(const PartSet& node, SeparabilityTest& separability,
                             PartitionSink& sink) override;

 private:
  std::unique_ptr<SuggestedMotions> suggested_;  // the run's, made on the first hybrid node
  std::unique_ptr<ConstraintCircles> circles_;   // the whole graph's, made on the first node
};

// The method's decomposer for `context`. The name form throws grasp::Error naming the known
// methods for an unknown name.
[[nodiscard]] std::unique_ptr<Decomposer> make_decomposer(Method method, PlanningContext& context);
[[nodiscard]] std::unique_ptr<Decomposer> make_decomposer(std::string_view name,
                                                          PlanningContext& context);
// The names make_decomposer knows (method_names()).
[[nodiscard]] std::vector<std::string> decomposer_names();

}  // namespace grasp
