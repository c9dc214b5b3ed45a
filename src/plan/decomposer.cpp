#include "grasp/plan/decomposer.h"

#include <string>
#include <utility>

#include "grasp/model/error.h"
#include "grasp/plan/partitionings.h"

namespace grasp {

namespace {

// SEPARABLE on one candidate; records it when feasible. Returns false to stop.
bool test_candidate(const Partitioning& p, const DecomposeRequest& request, DecomposeResult& r) {
  if (request.interrupt.triggered()) {
    r.interrupted = true;
    return false;
  }
  ++r.stats.candidates;
  if (request.progress && request.progress_every > 0 &&
      r.stats.candidates % request.progress_every == 0)
    request.progress(r.stats.candidates);
  Separation s = request.separability->test(p.first, p.second);
  if (s.separable) {
    const bool first_moves = s.moving == MovingSide::first;
    r.feasible.push_back(
        {first_moves ? p.first : p.second, first_moves ? p.second : p.first, std::move(s.motion)});
  }
  return true;
}

}  // namespace

DecomposeResult GenerateTestDecomposer::decompose(const ConnectionGraph& graph, const PartSet& node,
                                                  const DecomposeRequest& request) {
  if (request.separability == nullptr)
    throw Error("generate-test decomposer: the request has no separability test");
  if (node.universe() != graph.part_count || node.empty())
    throw Error("generate-test decomposer: the node is empty or not a set of the graph's parts");
  DecomposeResult r;
  if (request.connected) {
    for_each_conn_partitioning(
        graph, node, [&](const Partitioning& p) { return test_candidate(p, request, r); });
  } else {
    const std::uint64_t count = partitioning_count(node.size());
    if (count > kManyPartitionings)
      r.warnings.push_back("testing all " + std::to_string(count) + " partitionings of " +
                           std::to_string(node.size()) +
                           " parts (more than 2^20); consider connected partitionings only");
    for_each_partitioning(node,
                          [&](const Partitioning& p) { return test_candidate(p, request, r); });
  }
  return r;
}

std::vector<std::string> decomposer_names() { return {"generate-test"}; }

std::unique_ptr<Decomposer> make_decomposer(std::string_view name) {
  if (name == "generate-test") return std::make_unique<GenerateTestDecomposer>();
  std::string known;
  for (const std::string& n : decomposer_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error("unknown decomposition method '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace grasp
