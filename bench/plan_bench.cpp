// The sequencer (thesis ch. 3): plan() — EXPAND over generate-and-test DECOMPOSE over SEPARABLE
// — on the chip board of tests/support/products.h (12 chips: 4108 nodes, 24576 AND-arcs,
// 12! AND-trees) and on the crate of fig. 1.1 (10 nodes, 6 arcs). The connection graph is
// computed once, outside the timed loop; every iteration plans from scratch (fresh sweep and
// freedom caches). Targets (median, Release): board, full graph < 1 s; crate < 10 ms.
// Both DECOMPOSE methods (`generate-test`, `partition`) on the board under `--graph one` (400
// chips < 0.5 s each) and on fig. 4.1's sandwich (tests/support/products.h) of n = 4 … 24
// interlocked pieces: the root's partitions and the full graph, with the SEPARABLE calls made —
// generate-and-test examines ~2^n connected partitionings per node, PARTITION the few locally
// free ones. Targets: 18 pieces, full graph ≥ 10× faster with partition; 24-piece root < 50 ms.
// Run through scripts/bench, which prints the tables bench/README.md quotes.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "support/products.h"

namespace {

struct Expected {
  int nodes, arcs;
  const char* trees;
};

void run(benchmark::State& state, const grasp::Assembly& a, grasp::GraphMode mode,
         const Expected* expected, grasp::Method method = grasp::Method::generate_test) {
  const grasp::ConnectionGraph g = grasp::complete_assembly(a);
  grasp::PlanRequest o;
  o.graph = mode;
  o.method = method;
  grasp::PlanResult r;
  for (auto _ : state) {
    r = grasp::plan(a, g, o);
    benchmark::DoNotOptimize(r.graph.node_count());
  }
  if (expected != nullptr &&
      (r.graph.node_count() != expected->nodes || r.graph.arc_count() != expected->arcs ||
       r.graph.tree_count_string() != expected->trees)) {
    state.SkipWithError(("wrong graph: " + std::to_string(r.graph.node_count()) + " nodes, " +
                         std::to_string(r.graph.arc_count()) + " arcs, " +
                         r.graph.tree_count_string() + " trees")
                            .c_str());
    return;
  }
  if (r.sequence.empty()) {
    state.SkipWithError("no sequence found");
    return;
  }
  state.counters["parts"] = static_cast<double>(a.parts.size());
  state.counters["nodes"] = r.graph.node_count();
  state.counters["arcs"] = r.graph.arc_count();
  state.counters["separable_calls"] = static_cast<double>(r.stats.separable.calls);
  state.counters["freedom_cones"] = static_cast<double>(r.stats.separable.freedom_computed);
  state.counters["sweeps"] = static_cast<double>(r.stats.sweeps.misses + r.stats.sweeps.uncached);
  state.counters["sweep_cache_hits"] = static_cast<double>(r.stats.sweeps.hits);
  state.counters["sweeps_culled"] = static_cast<double>(r.stats.sweeps.culled);
}

void board_full(benchmark::State& state) {
  const grasp::Assembly a = grasp::test::chip_board(12);
  const Expected e{4108, 24576, "479001600"};
  run(state, a, grasp::GraphMode::full, &e);
}

void board_one(benchmark::State& state) {
  run(state, grasp::test::chip_board(12), grasp::GraphMode::one, nullptr);
}

// `--graph one` on boards of N chips: N SEPARABLE calls (the lazy search of expand.h), each
// sweeping one chip against the rest. Target: 400 chips < 0.5 s.
void board_one_n(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  run(state, grasp::test::chip_board(n), grasp::GraphMode::one, nullptr);
  state.counters["calls_per_chip"] = state.counters["separable_calls"].value / n;
}

grasp::Method method_of(std::int64_t i) {
  return i == 0 ? grasp::Method::generate_test : grasp::Method::partition;
}

void board_one_method(benchmark::State& state) {
  const int n = static_cast<int>(state.range(1));
  run(state, grasp::test::chip_board(n), grasp::GraphMode::one, nullptr, method_of(state.range(0)));
}

grasp::Assembly sandwich(int pieces) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("grasp_bench_sandwich" + std::to_string(pieces) + ".obj");
  std::ofstream(path) << grasp::test::to_obj(grasp::test::sandwich_voxels(pieces));
  grasp::Assembly a = grasp::load_assembly(path).assembly;
  std::filesystem::remove(path);
  return a;
}

// The whole graph: root → {lid} | rest → {tray} | pieces, and the pieces stay together (n + 2
// parts; geometric_plan_test.cpp derives the root's two partitions).
void sandwich_full(benchmark::State& state) {
  run(state, sandwich(static_cast<int>(state.range(1))), grasp::GraphMode::full, nullptr,
      method_of(state.range(0)));
}

// DECOMPOSE of the whole assembly (the thesis' "Node" time), each iteration in a fresh context,
// with the partitions and SEPARABLE calls as counters.
grasp::NodeDecomposition time_root(benchmark::State& state, const grasp::Assembly& a) {
  const grasp::ConnectionGraph g = grasp::complete_assembly(a);
  grasp::PlanRequest o;
  o.method = method_of(state.range(0));
  grasp::NodeDecomposition d;
  for (auto _ : state) {
    grasp::PlanningContext ctx(a, g, o);
    d = grasp::decompose_node(ctx, grasp::PartSet::all(static_cast<int>(a.parts.size())));
    benchmark::DoNotOptimize(d.result.feasible.size());
  }
  state.counters["partitions"] = static_cast<double>(d.result.feasible.size());
  state.counters["separable_calls"] = static_cast<double>(d.result.stats.candidates);
  return d;
}

// The sandwich's root: its two feasible partitions.
void sandwich_root(benchmark::State& state) {
  const grasp::NodeDecomposition d = time_root(state, sandwich(static_cast<int>(state.range(1))));
  if (d.result.feasible.size() != 2) state.SkipWithError("the root should have two partitions");
}

// The root of a bundled product (the thesis' "Node" time of Table 4.1) by either method, with
// the SEPARABLE calls and, for partition, the NDBG's share.
void product_root(benchmark::State& state, const char* file) {
  const grasp::NodeDecomposition d = time_root(
      state, grasp::load_assembly(std::string(GRASP_DATA_DIR "/assemblies/") + file).assembly);
  const grasp::PartitionStats& p = d.result.stats.partition;
  state.counters["circles"] = p.arrangement.circles;
  state.counters["vertices"] = static_cast<double>(p.arrangement.vertices);
  state.counters["ndbg_ms"] = 1e3 * (p.arrangement_seconds + p.analysis_seconds);
}

// The first AND-tree (`--graph one`) of a bundled product by either method (Table 4.1's "Tree").
void product_tree(benchmark::State& state, const char* file) {
  const grasp::Assembly a =
      grasp::load_assembly(std::string(GRASP_DATA_DIR "/assemblies/") + file).assembly;
  run(state, a, grasp::GraphMode::one, nullptr, method_of(state.range(0)));
}

void crate_full(benchmark::State& state) {
  const grasp::Assembly a =
      grasp::load_assembly(GRASP_DATA_DIR "/assemblies/crate.grasp.json").assembly;
  const Expected e{10, 6, "2"};
  run(state, a, grasp::GraphMode::full, &e);
}

BENCHMARK(board_full)
    ->Name("plan_full/board12")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(board_one)
    ->Name("plan_one/board12")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(board_one_n)
    ->Name("plan_one/board")
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Arg(800)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(board_one_method)
    ->Name("plan_one/board_method")
    ->ArgNames({"partition", "chips"})
    ->Args({0, 400})
    ->Args({1, 400})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
// generate-test (0) up to 18 pieces (2^18 candidates per node), partition (1) up to 24.
void sandwich_sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"partition", "pieces"})
      ->ArgsProduct({{0, 1}, {4, 8, 12, 16, 18}})
      ->Args({1, 20})
      ->Args({1, 24})
      ->Unit(benchmark::kMillisecond)
      ->Repetitions(3)
      ->ReportAggregatesOnly(true);
}
BENCHMARK(sandwich_root)->Name("sandwich_root")->Apply(sandwich_sizes);
BENCHMARK(sandwich_full)->Name("sandwich_full")->Apply(sandwich_sizes);
// Both methods, 5 repetitions, the median reported.
void both_methods(benchmark::internal::Benchmark* b) {
  b->ArgName("partition")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)
      ->ReportAggregatesOnly(true);
}
BENCHMARK_CAPTURE(product_root, friction_tester, "friction-tester.grasp.json")->Apply(both_methods);
BENCHMARK_CAPTURE(product_root, transmission_21, "transmission-21.grasp.json")->Apply(both_methods);
BENCHMARK_CAPTURE(product_root, model_engine_42, "model-engine-42.grasp.json")->Apply(both_methods);
BENCHMARK_CAPTURE(product_tree, friction_tester, "friction-tester.grasp.json")->Apply(both_methods);
BENCHMARK_CAPTURE(product_tree, model_engine_42, "model-engine-42.grasp.json")->Apply(both_methods);
BENCHMARK(crate_full)
    ->Name("plan_full/crate")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
