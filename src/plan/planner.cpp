// `grasp plan` as a library call: EXPAND with the chosen decomposer over SEPARABLE.
#include "grasp/plan/planner.h"

#include <chrono>
#include <functional>
#include <memory>
#include <utility>

#include "grasp/model/error.h"
#include "grasp/plan/decomposer.h"

namespace grasp {

std::vector<PartSet> fixed_groups(const Assembly& assembly) {
  const int n = static_cast<int>(assembly.parts.size());
  // Union-find over the declared pairs.
  std::vector<int> parent(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
  const std::function<int(int)> root = [&](int i) {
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
  return groups;
}

PlanResult plan(const Assembly& assembly, const ConnectionGraph& graph,
                const PlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (graph.part_count != static_cast<int>(assembly.parts.size()))
    throw Error(assembly.source, "plan: the connection graph is of another assembly");
  std::unique_ptr<Decomposer> decomposer = make_decomposer(options.method);
  if (!options.connected && !decomposer->specs().supports_unconnected)
    throw Error("plan: method '" + options.method + "' cannot enumerate unconnected partitions");

  SeparableOptions so;
  so.motions = options.motions;
  so.freedom = options.freedom;
  so.tolerance = options.tolerance;
  so.path_planner = options.path_planner;
  so.interrupt = options.interrupt;
  GeometricSeparability separable(assembly, graph, so);

  ExpandRequest rq;
  rq.mode = options.graph;
  rq.decompose.connected = options.connected;
  rq.decompose.separability = &separable;
  rq.interrupt = options.interrupt;
  rq.progress = options.progress;
  rq.units = fixed_groups(assembly);
  ExpandResult e = expand(graph, *decomposer, rq);

  PlanResult r;
  r.graph = std::move(e.graph);
  r.status = e.status;
  r.reason = std::move(e.reason);
  r.warnings = std::move(e.warnings);
  r.sequence = first_sequence(r.graph);
  if (r.sequence.empty() && graph.part_count > 1 && r.status != ExpandStatus::interrupted) {
    r.status = ExpandStatus::no_sequence;
    // Name the smallest subassembly that cannot be taken apart at all: the user's first lead.
    const PartSet* smallest = nullptr;
    for (const PartSet& s : e.stuck)
      if (smallest == nullptr || s.size() < smallest->size()) smallest = &s;
    if (smallest != nullptr) {
      std::string names;
      const std::vector<int> m = smallest->members();
      for (std::size_t k = 0; k < m.size(); ++k) {
        if (k > 0) names += k + 1 == m.size() ? " and " : ", ";
        names += assembly.parts[static_cast<std::size_t>(m[k])].name;
      }
      r.reason = names + " cannot be taken apart: every split is locally fixed, or every " +
                 "motion tried collides (motions: " + std::string(to_string(options.motions)) + ")";
    } else {
      r.reason = "no feasible disassembly tree: some subassembly cannot be taken apart";
    }
  }
  r.stats.expand = e.stats;
  r.stats.separable = separable.stats();
  r.stats.sweeps = separable.sweeper().stats();
  r.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {

void linearise(const AndOrGraph& g, int node, const std::vector<int>& choice,
               std::vector<Operation>& out) {
  const int a = choice[static_cast<std::size_t>(node)];
  if (a < 0) return;
  const AndArc& arc = g.arc(a);
  out.push_back({g.node(arc.moving), g.node(arc.still), arc.motion});
  linearise(g, arc.moving, choice, out);
  linearise(g, arc.still, choice, out);
}

}  // namespace

std::vector<Operation> first_sequence(const AndOrGraph& graph) {
  if (graph.node_count() == 0) return {};
  const std::vector<mpz_class> trees = graph.tree_counts();
  if (trees[0] == 0) return {};
  // At each node, of the arcs whose children both have a tree, the one whose moving side holds
  // the highest part index: read in assembly order, parts then come in as nearly as possible in
  // the order the file lists them (the crate's screw1 before screw2). Leaves choose nothing.
  std::vector<int> choice(static_cast<std::size_t>(graph.node_count()), -1);
  for (int i = 0; i < graph.node_count(); ++i) {
    if (graph.is_leaf(i)) continue;
    int best = -1, best_key = -1;
    for (int a : graph.arcs_of(i)) {
      const AndArc& arc = graph.arc(a);
      if (trees[static_cast<std::size_t>(arc.moving)] == 0 ||
          trees[static_cast<std::size_t>(arc.still)] == 0)
        continue;
      const int key = graph.node(arc.moving).members().back();
      if (key > best_key) {
        best = a;
        best_key = key;
      }
    }
    choice[static_cast<std::size_t>(i)] = best;
  }
  std::vector<Operation> out;
  linearise(graph, 0, choice, out);
  return out;
}

}  // namespace grasp
