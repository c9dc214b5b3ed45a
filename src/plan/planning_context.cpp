// The shared state of one planning run.
#include "grasp/plan/planning_context.h"

#include <algorithm>
#include <string>
#include <utility>

#include "grasp/model/error.h"

namespace grasp {

std::vector<PartSet> fixed_groups(const Assembly& assembly) {
  const int n = static_cast<int>(assembly.parts.size());
  // Union-find over the declared pairs.
  std::vector<int> parent(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
  const auto root = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
    return i;
  };
  for (const FixedPair& f : assembly.fixed) parent[static_cast<std::size_t>(root(f.a))] = root(f.b);
  std::vector<PartSet> groups;
  for (int r = 0; r < n; ++r) {
    if (root(r) != r) continue;
    PartSet g(n);
    for (int i = 0; i < n; ++i)
      if (root(i) == r) g.insert(i);
    if (g.size() > 1) groups.push_back(std::move(g));
  }
  // In order of their lowest part.
  std::sort(groups.begin(), groups.end(), [](const PartSet& a, const PartSet& b) {
    return a.members().front() < b.members().front();
  });
  return groups;
}

PlanningContext::PlanningContext(const Assembly& assembly, const ConnectionGraph& graph,
                                 PlanRequest request)
    : PlanningContext(graph, std::move(request)) {
  if (graph.part_count != static_cast<int>(assembly.parts.size()))
    throw Error(assembly.source, "plan: the connection graph is of another assembly");
  assembly_ = &assembly;
  units_ = fixed_groups(assembly);
}

PlanningContext::PlanningContext(const ConnectionGraph& graph, PlanRequest request)
    : graph_(&graph), request_(std::move(request)), cones_(std::make_unique<ConeCache>()) {
  if (graph.part_count < 0) throw Error("plan: a connection graph with a negative part count");
  freedom_ = request_.freedom;
  // The graph's angular tolerance, the one its contacts were found with (docs/tolerances.md).
  freedom_.angular_tolerance = graph.angular_tolerance;
  freedom_.cache = cones_.get();
  const int n = graph.part_count;
  neighbours_.assign(static_cast<std::size_t>(n), PartSet(n));
  for (const Link& l : graph.links) {
    if (l.a < 0 || l.a >= n || l.b < 0 || l.b >= n)
      throw Error("plan: a link of the connection graph names a part that does not exist");
    neighbours_[static_cast<std::size_t>(l.a)].insert(l.b);
    neighbours_[static_cast<std::size_t>(l.b)].insert(l.a);
  }
}

PlanningContext::~PlanningContext() = default;

const Assembly& PlanningContext::assembly() const {
  if (assembly_ == nullptr)
    throw Error("plan: this planning context has a connection graph but no geometry");
  return *assembly_;
}

double PlanningContext::tolerance() const {
  return request_.tolerance > 0.0 ? request_.tolerance : graph_->tolerance;
}

Sweeper& PlanningContext::sweeper() {
  if (!sweeper_) {
    // Reported interferences planned anyway, and the radial overlap of cosmetic threads, are
    // contact regions in the sweeps.
    SweepOptions so;
    so.tolerance = tolerance();
    for (const Link& l : graph_->links)
      for (const Contact& c : l.contacts)
        if (c.type == ContactType::interference) so.overlaps.push_back({l.a, l.b, c.depth});
        else if (c.thread_overlap > 0.0) so.overlaps.push_back({l.a, l.b, c.thread_overlap});
    sweeper_ = std::make_unique<Sweeper>(assembly(), so);
  }
  return *sweeper_;
}

SweepCacheStats PlanningContext::sweep_stats() const {
  return sweeper_ ? sweeper_->stats() : SweepCacheStats{};
}

const std::vector<PartSymmetry>& PlanningContext::part_symmetries() {
  if (!symmetries_ready_) {
    for (const Part& p : assembly().parts)
      symmetries_.push_back(part_symmetry(p, graph_->tolerance, freedom_.angular_tolerance));
    symmetries_ready_ = true;
  }
  return symmetries_;
}

const PartSet& PlanningContext::neighbours(int part) const {
  if (part < 0 || part >= part_count())
    throw Error("plan: part " + std::to_string(part) + " does not exist");
  return neighbours_[static_cast<std::size_t>(part)];
}

}  // namespace grasp
