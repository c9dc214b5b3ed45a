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
#include "grasp/plan/partitionings.h"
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

// The islands of the connection graph restricted to `node` (connected components, in order of
// their lowest part).
std::vector<PartSet> islands_of(const PlanningContext& context, const PartSet& node) {
  std::vector<PartSet> out;
  PartSet seen(node.universe());
  for (int s : node.members()) {
    if (seen.contains(s)) continue;
    PartSet island(node.universe());
    std::vector<int> stack{s};
    seen.insert(s);
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      island.insert(u);
      for (int w : context.neighbours(u).members())
        if (node.contains(w) && !seen.contains(w)) {
          seen.insert(w);
          stack.push_back(w);
        }
    }
    out.push_back(std::move(island));
  }
  return out;
}

// Why `node` (decomposed, no feasible partitioning) cannot be taken apart, from the geometry:
// the node's islands when they leave connected planning nothing to split; else, for the first
// candidates, whether the moving side is locally fixed (and by which parts' contacts) or which
// still parts the swept motions hit. Uses SEPARABLE's stages without the path planner, so no
// question is asked again.
std::string explain_stuck(PlanningContext& context, GeometricSeparability* geometric,
                          const PartSet& node) {
  const Assembly& a = context.assembly();
  const std::vector<PartSet> islands = islands_of(context, node);
  const bool connected = context.request().decompose.connected;
  std::string island_text;
  if (connected && islands.size() > 1) {
    std::string list;
    for (std::size_t i = 0; i < islands.size() && i < 6; ++i)
      list += (i > 0 ? "; " : "") + std::string("{") + names_of(a, islands[i]) + "}";
    if (islands.size() > 6) list += "; ...";
    island_text = "the connection graph falls into " + std::to_string(islands.size()) +
                  " islands (" + list +
                  "): parts that touch nothing cannot be planned as connected subassemblies; "
                  "link them with --clearance L (a gap they leave, e.g. a fit's play) or plan "
                  "with --no-connected";
    // More than two islands leave no connected split at all; two leave the one between them.
    if (islands.size() > 2) return island_text;
  }
  if (geometric == nullptr) return island_text;
  int fixed = 0, blocked = 0, tried = 0;
  PartSet hit(node.universe()), holding(node.universe());
  std::string example;
  const auto examine = [&](const Partitioning& p) {
    if (++tried > 64) return false;
    if (geometric->fixed_pair_stage(p.first, p.second)) return true;
    const MovingSide side = geometric->moving_side(p.first, p.second);
    const PartSet& moving = side == MovingSide::first ? p.first : p.second;
    const PartSet& still = side == MovingSide::first ? p.second : p.first;
    const std::vector<Motion> motions = geometric->useful_motions(moving, still);
    if (motions.empty()) {
      ++fixed;
      PartSet touching(node.universe());
      for (int i : moving.members()) touching |= context.neighbours(i);
      touching &= still;
      holding |= touching;
      if (example.empty())
        example =
            names_of(a, moving) + " is locally fixed by its contacts with " + names_of(a, touching);
      return true;
    }
    std::vector<MotionTrial> trials;
    if (geometric->sweep_stage(moving, still, side, motions, trials)) return true;
    ++blocked;
    PartSet these(node.universe());
    for (const MotionTrial& t : trials)
      for (const BlockingPair& b : t.blocking) these.insert(b.still);
    hit |= these;
    if (example.empty())
      example = "every motion of " + names_of(a, moving) + " tried hits " + names_of(a, these);
    return true;
  };
  if (connected) {
    for_each_conn_partitioning(context.graph(), node, examine);
  } else if (node.size() <= 21) {
    for_each_partitioning(node, examine);
  }
  if (fixed + blocked == 0) return island_text;
  std::string why = island_text.empty() ? example : island_text + "; and " + example;
  if (fixed + blocked > 1) {
    why += " (of the " + std::to_string(fixed + blocked) + " splits examined, " +
           std::to_string(fixed) + " locally fixed";
    if (fixed > 0) why += " by contacts with " + names_of(a, holding);
    why += ", " + std::to_string(blocked) + " blocked";
    if (blocked > 0) why += " by " + names_of(a, hit);
    why += ")";
  }
  return why;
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
  for (std::string& w : guessed_thread_warnings(assembly, an.graph))
    an.warnings.push_back(assembly.source + ": " + std::move(w));
  co.progress = phase("interference");
  an.interferences =
      unexplained_interferences(assembly, an.graph, find_interferences(assembly, co));
  an.seconds = seconds_since(t0);
  if (an.interferences.empty()) return an;
  std::string list;
  for (const Interference& i : an.interferences) {
    if (!list.empty()) list += "; ";
    list += "'" + assembly.parts[i.a].name + "' and '" + assembly.parts[i.b].name +
            "' interpenetrate by about " + short_number(i.depth);
  }
  if (!options.allow_interference) {
    throw Error(ErrorKind::interference, assembly.source,
                list + " (more than the tolerance " + short_number(an.graph.tolerance) +
                    "); fix the model, or plan anyway with --allow-interference");
  }
  an.warnings.push_back(list + "; planning anyway (--allow-interference)");
  record_interferences(an.graph, an.interferences);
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
  r.stability = std::move(e.stability);
  if (r.stability && !r.stability->root_falling.empty() && context.has_geometry())
    r.warnings.push_back("--stable: the assembled product itself does not stand: " +
                         names_of(context.assembly(), r.stability->root_falling) +
                         " rest on no base part (is the up axis right? --up, --base)");
  {
    const UpAxis up = context.request().up.value_or(
        context.has_geometry() ? context.assembly().up.value_or(UpAxis::plus_z) : UpAxis::plus_z);
    r.prefer = context.request().prefer;
    const ChosenTree t = choose_tree(r.graph, r.prefer, up);
    if (t.found) {
      r.sequence = tree_sequence(r.graph, t.arcs);
      r.cost = t.cost;
    }
  }
  // The run's statistics, before any diagnosis of a missing sequence adds to the counters.
  r.stats.expand = e.stats;
  r.stats.separable = separability.stats();
  r.stats.sweeps = context.sweep_stats();
  if (r.sequence.empty() && context.part_count() > 1 && r.status != ExpandStatus::interrupted) {
    r.status = ExpandStatus::no_sequence;
    // Name the smallest subassembly that cannot be taken apart at all: the user's first lead.
    const PartSet* smallest = nullptr;
    for (const PartSet& s : e.stuck)
      if (smallest == nullptr || s.size() < smallest->size()) smallest = &s;
    const auto refused =
        smallest == nullptr ? e.unstable_only.end() : e.unstable_only.find(*smallest);
    if (refused != e.unstable_only.end() && context.has_geometry()) {
      r.reason = names_of(context.assembly(), *smallest) +
                 " cannot be taken apart so that both sides stand (--stable): taking " +
                 names_of(context.assembly(), refused->second.away) + " away leaves " +
                 names_of(context.assembly(), refused->second.falling) + " without support" +
                 (r.stability ? " (base: " + names_of(context.assembly(), r.stability->base) +
                                    "; --base names the parts a fixture holds)"
                              : std::string());
    } else if (smallest != nullptr && context.has_geometry()) {
      const std::string why =
          explain_stuck(context, dynamic_cast<GeometricSeparability*>(&separability), *smallest);
      r.reason =
          names_of(context.assembly(), *smallest) + " cannot be taken apart (motions: " +
          std::string(to_string(context.request().separable.motions)) + "): " +
          (why.empty() ? "every split is locally fixed, or every motion tried collides" : why);
    } else {
      r.reason = "no feasible disassembly tree: some subassembly cannot be taken apart";
    }
  }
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

std::vector<Operation> first_sequence(const AndOrGraph& graph) {
  const ChosenTree t = choose_tree(graph, SequencePreference::file_order, UpAxis::plus_z);
  return t.found ? tree_sequence(graph, t.arcs) : std::vector<Operation>{};
}

}  // namespace grasp
