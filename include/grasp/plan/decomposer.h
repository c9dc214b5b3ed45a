// DECOMPOSE strategies (thesis §3.2.2, ch. 4, ch. 6) as plug-ins behind one interface, chosen
// by name at run time (OMPL-style). Every implementation passes the conformance suite in
// tests/plan/decomposer_conformance.h.
//
//   auto d = grasp::make_decomposer("generate-test");
//   grasp::DecomposeRequest rq;  rq.separability = &my_test;
//   grasp::DecomposeResult r = d->decompose(graph, node, rq);
//   for (const grasp::FeasiblePartition& f : r.feasible) use(f.moving, f.still, f.motion);
//
// "generate-test" is DECOMPOSE of fig. 3.8: generate the candidate partitionings
// (CONN-PARTITIONINGS, or all of them when `connected` is false) and keep those the
// SeparabilityTest accepts. Its cost is the number of candidates times one test.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/part_set.h"
#include "grasp/plan/interrupt.h"
#include "grasp/motion/motion.h"
#include "grasp/plan/separability.h"

namespace grasp {

struct DecomposeRequest {
  // Only partitionings whose two sides are both connected in the connection graph (thesis
  // §3.2.2; default). When false every partitioning is a candidate (`--no-connected`).
  bool connected = true;
  // Required: answers SEPARABLE for each candidate. Not owned.
  SeparabilityTest* separability = nullptr;
  // Checked between candidates; when triggered the result is marked interrupted.
  Interrupt interrupt;
  // Called every `progress_every` candidates with the number examined so far in this node
  // (a node of a fastener-rich product can have hundreds of thousands). Optional.
  std::function<void(std::uint64_t)> progress;
  std::uint64_t progress_every = 4096;
};

struct FeasiblePartition {
  PartSet moving, still;  // disassembly: `moving` travels to infinity away from `still`
  Motion motion;
};

struct DecomposeStats {
  std::uint64_t candidates = 0;  // partitionings examined (SEPARABLE calls)
};

struct DecomposeResult {
  std::vector<FeasiblePartition> feasible;  // in the order the candidates were generated
  bool interrupted = false;                 // the deadline or cancel token stopped it
  // Non-fatal notes, e.g. more than 2^20 candidates in the all-partitionings mode.
  std::vector<std::string> warnings;
  DecomposeStats stats;
};

// What a decomposer can do (OMPL's PlannerSpecs).
struct DecomposerSpecs {
  bool supports_unconnected = false;  // honours DecomposeRequest::connected == false
};

class Decomposer {
 public:
  virtual ~Decomposer() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual DecomposerSpecs specs() const = 0;
  // The feasible partitionings of `node` (a part set over graph.part_count parts, at least one
  // part), each unordered pair at most once. Throws grasp::Error on misuse (no separability
  // test, bad node).
  [[nodiscard]] virtual DecomposeResult decompose(const ConnectionGraph& graph,
                                                  const PartSet& node,
                                                  const DecomposeRequest& request) = 0;
};

// Above this many candidates the all-partitionings mode adds a warning.
inline constexpr std::uint64_t kManyPartitionings = std::uint64_t{1} << 20;

class GenerateTestDecomposer final : public Decomposer {
 public:
  [[nodiscard]] std::string_view name() const override { return "generate-test"; }
  [[nodiscard]] DecomposerSpecs specs() const override { return {true}; }
  [[nodiscard]] DecomposeResult decompose(const ConnectionGraph& graph, const PartSet& node,
                                          const DecomposeRequest& request) override;
};

// The decomposer with this name; throws grasp::Error naming the known ones otherwise.
[[nodiscard]] std::unique_ptr<Decomposer> make_decomposer(std::string_view name);
[[nodiscard]] std::vector<std::string> decomposer_names();

}  // namespace grasp
