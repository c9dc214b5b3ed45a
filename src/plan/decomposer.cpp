#include "grasp/plan/decomposer.h"

#include <algorithm>
#include <string>
#include <utility>

#include "grasp/model/error.h"
#include "grasp/plan/linear.h"
#include "grasp/plan/partitionings.h"

namespace grasp {

DecomposeResult Decomposer::decompose_all(const PartSet& node, SeparabilityTest& separability) {
  DecomposeResult r;
  PartitionCallback collect([&r](FeasiblePartition&& f) {
    r.feasible.push_back(std::move(f));
    return true;
  });
  DecomposeOutcome o = decompose(node, separability, collect);
  r.interrupted = o.interrupted;
  r.warnings = std::move(o.warnings);
  r.stats = o.stats;
  return r;
}

void Decomposer::check_node(const PartSet& node) const {
  if (node.universe() != context_->part_count() || node.empty())
    throw Error(std::string(name()) +
                " decomposer: the node is empty or not a set of the graph's parts");
}

namespace {

// SEPARABLE on one candidate; passes it on when feasible. Returns false to stop.
bool test_candidate(const Partitioning& p, const PlanningContext& context,
                    SeparabilityTest& separability, PartitionSink& sink, DecomposeOutcome& r) {
  if (context.interrupt().triggered()) {
    r.interrupted = true;
    return false;
  }
  ++r.stats.candidates;
  const std::uint64_t every = context.request().decompose.progress_every;
  if (every > 0 && r.stats.candidates % every == 0) sink.progress(r.stats.candidates);
  Separation s = separability.test(p.first, p.second);
  if (!s.separable) return true;
  const bool first_moves = s.moving == MovingSide::first;
  if (sink.feasible({first_moves ? p.first : p.second, first_moves ? p.second : p.first,
                     std::move(s.motion)}))
    return true;
  r.stopped = true;
  return false;
}

}  // namespace

DecomposeOutcome GenerateTestDecomposer::decompose(const PartSet& node,
                                                   SeparabilityTest& separability,
                                                   PartitionSink& sink) {
  check_node(node);
  const PlanningContext& ctx = context();
  DecomposeOutcome r;
  const auto visit = [&](const Partitioning& p) {
    return test_candidate(p, ctx, separability, sink, r);
  };
  if (ctx.request().decompose.connected) {
    for_each_conn_partitioning(ctx.graph(), node, visit);
  } else {
    const std::uint64_t count = partitioning_count(node.size());
    if (count > kManyPartitionings)
      r.warnings.push_back("testing all " + std::to_string(count) + " partitionings of " +
                           std::to_string(node.size()) +
                           " parts (more than 2^20); consider connected partitionings only");
    for_each_partitioning(node, visit);
  }
  return r;
}

DecomposeOutcome PartitionDecomposer::decompose(const PartSet& node,
                                                 SeparabilityTest& separability,
                                                 PartitionSink& sink) {
  check_node(node);
  const PlanningContext& ctx = context();
  PartitionOptions o;
  o.connected = ctx.request().decompose.connected;
  o.motions = ctx.request().separable.motions;
  o.angular_tolerance = ctx.freedom().angular_tolerance;
  o.relative_zero = ctx.freedom().relative_zero;
  DecomposeOutcome r;
  if (o.motions == MotionModel::hybrid && suggested_ == nullptr)
    suggested_ = std::make_unique<SuggestedMotions>(ctx.graph(), o.angular_tolerance);
  if (circles_ == nullptr)
    circles_ = std::make_unique<ConstraintCircles>(ctx.graph(), PartSet::all(ctx.part_count()),
                                                   o.angular_tolerance, o.relative_zero);
  // The first kPartitionBatch locally free partitionings are collected (no SEPARABLE call yet:
  // the NDBG's work) and tested in the order of CONN-PARTITIONINGS (fig. 3.9), approximately —
  // by the pivot, the lowest part of the first side; then by the first side's size; then by its
  // parts — which reaches a first AND-tree with few dead ends (model-engine-42: 6 857 SEPARABLE
  // calls, against 101 258 in the NDBG's discovery order). Any further ones are tested as they
  // come, so that `--graph one` on a node with very many free splits (a board of 400 chips: 800
  // per node) stops the enumeration at its first success.
  const int lowest = node.first();
  std::vector<Partitioning> batch;
  bool flushed = false, go = true;
  const auto flush = [&] {
    flushed = true;
    std::vector<std::pair<int, int>> key(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i)
      key[i] = {batch[i].first.first(), batch[i].first.size()};
    std::vector<std::size_t> order(batch.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (key[a] != key[b]) return key[a] < key[b];
      return batch[a].first < batch[b].first;
    });
    for (const std::size_t i : order)
      if (!test_candidate(batch[i], ctx, separability, sink, r)) return false;
    return true;
  };
  partition(
      ctx.graph(), node, o,
      [&](const PartSet& moving, const PartSet& still, const Twist&) {
        // As CONN-PARTITIONINGS gives them: the node's lowest part in the second set.
        const bool moving_has_lowest = moving.contains(lowest);
        Partitioning p{moving_has_lowest ? still : moving, moving_has_lowest ? moving : still};
        if (flushed) return go = test_candidate(p, ctx, separability, sink, r);
        batch.push_back(std::move(p));
        if (batch.size() == kPartitionBatch) return go = flush();
        return go = !ctx.interrupt().triggered();
      },
      &r.stats.partition, suggested_.get(), circles_.get());
  if (go && !flushed) flush();
  if (ctx.interrupt().triggered()) r.interrupted = true;
  return r;
}

std::vector<std::string> decomposer_names() { return method_names(); }

std::unique_ptr<Decomposer> make_decomposer(Method method, PlanningContext& context) {
  switch (method) {
    case Method::generate_test:
      return std::make_unique<GenerateTestDecomposer>(context);
    case Method::partition:
      return std::make_unique<PartitionDecomposer>(context);
    case Method::linear:
      return std::make_unique<LinearDecomposer>(context);
  }
  throw Error("make_decomposer: unknown method");
}

std::unique_ptr<Decomposer> make_decomposer(std::string_view name, PlanningContext& context) {
  return make_decomposer(parse_method(name), context);
}

}  // namespace grasp
