// `grasp plan` as a library call: EXPAND with the chosen decomposer over SEPARABLE.
#include "grasp/plan/planner.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "grasp/model/error.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/separable.h"

namespace grasp {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Three significant digits, for messages.
std::string short_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

std::string names_of(const Assembly& assembly, const PartSet& s) {
  std::string names;
  const std::vector<int> m = s.members();
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (k > 0) names += k + 1 == m.size() ? " and " : ", ";
    names += assembly.parts[static_cast<std::size_t>(m[k])].name;
  }
  return names;
}

}  // namespace

AssemblyAnalysis analyse_assembly(const Assembly& assembly, const AnalysisOptions& options) {
  const auto t0 = Clock::now();
  AssemblyAnalysis an;
  ContactOptions co = options.contacts;
  const auto phase = [&options](const char* name) {
    return options.progress ? std::function<void(double)>(
                                  [&options, name](double f) { options.progress(name, f); })
                            : std::function<void(double)>();
  };
  co.progress = phase("contacts");
  an.graph = complete_assembly(assembly, co);
  for (int k : unused_thread_declarations(assembly, an.graph)) {
    const ThreadDeclaration& th = assembly.threads[static_cast<std::size_t>(k)];
    char point[96];
    std::snprintf(point, sizeof point, "(%g, %g, %g)", th.point.x(), th.point.y(), th.point.z());
    an.warnings.push_back(assembly.source + ": thread declaration " + std::to_string(k + 1) +
                          " at " + point +
                          " lies on no cylindrical contact between two parts; it is ignored");
  }
  co.progress = phase("interference");
  an.interferences = find_interferences(assembly, co);
  an.seconds = seconds_since(t0);
  if (an.interferences.empty()) return an;
  std::string list;
  for (const Interference& i : an.interferences) {
    if (!list.empty()) list += "; ";
    list += "'" + assembly.parts[i.a].name + "' and '" + assembly.parts[i.b].name +
            "' interpenetrate by about " + short_number(i.depth);
  }
  if (!options.allow_interference) {
    throw Error(assembly.source, list + " (more than the tolerance " +
                                     short_number(an.graph.tolerance) +
                                     "); fix the model, or plan anyway with --allow-interference");
  }
  an.warnings.push_back(list + "; planning anyway (--allow-interference)");
  return an;
}

PlanResult plan(PlanningContext& context, Decomposer& decomposer, SeparabilityTest& separability) {
  const auto t0 = Clock::now();
  if (&decomposer.context() != &context)
    throw Error("plan: the decomposer was made for another planning context");
  ExpandResult e = expand(decomposer, separability);

  PlanResult r;
  r.graph = std::move(e.graph);
  r.status = e.status;
  r.reason = std::move(e.reason);
  r.warnings = std::move(e.warnings);
  r.sequence = first_sequence(r.graph);
  if (r.sequence.empty() && context.part_count() > 1 && r.status != ExpandStatus::interrupted) {
    r.status = ExpandStatus::no_sequence;
    // Name the smallest subassembly that cannot be taken apart at all: the user's first lead.
    const PartSet* smallest = nullptr;
    for (const PartSet& s : e.stuck)
      if (smallest == nullptr || s.size() < smallest->size()) smallest = &s;
    if (smallest != nullptr && context.has_geometry()) {
      r.reason = names_of(context.assembly(), *smallest) +
                 " cannot be taken apart: every split is locally fixed, or every motion tried "
                 "collides (motions: " +
                 std::string(to_string(context.request().separable.motions)) + ")";
    } else {
      r.reason = "no feasible disassembly tree: some subassembly cannot be taken apart";
    }
  }
  r.stats.expand = e.stats;
  r.stats.separable = separability.stats();
  r.stats.sweeps = context.sweep_stats();
  r.stats.seconds = seconds_since(t0);
  return r;
}

PlanResult plan(PlanningContext& context) {
  std::unique_ptr<Decomposer> decomposer = make_decomposer(context.request().method, context);
  GeometricSeparability separability(context);
  return plan(context, *decomposer, separability);
}

NodeDecomposition decompose_node(PlanningContext& context, const PartSet& node) {
  const auto t0 = Clock::now();
  std::unique_ptr<Decomposer> decomposer = make_decomposer(context.request().method, context);
  GeometricSeparability separability(context);
  NodeDecomposition out;
  // decompose_all, with the candidate counts passed on as progress.
  struct Sink final : PartitionSink {
    Sink(const PlanRequest& rq, DecomposeResult& r) : request(rq), result(r) {}
    bool feasible(FeasiblePartition&& p) override {
      result.feasible.push_back(std::move(p));
      return true;
    }
    void progress(std::uint64_t n) override {
      if (request.progress) request.progress({0, 0, 0, n});
    }
    const PlanRequest& request;
    DecomposeResult& result;
  } sink(context.request(), out.result);
  DecomposeOutcome o = decomposer->decompose(node, separability, sink);
  out.result.interrupted = o.interrupted;
  out.result.warnings = std::move(o.warnings);
  out.result.stats = o.stats;
  out.separable = separability.stats();
  out.seconds = seconds_since(t0);
  return out;
}

PlanResult plan(const Assembly& assembly, const ConnectionGraph& graph,
                const PlanRequest& request) {
  PlanningContext context(assembly, graph, request);
  return plan(context);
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
