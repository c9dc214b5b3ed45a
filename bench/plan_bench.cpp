// The sequencer (thesis ch. 3): plan() — EXPAND over generate-and-test DECOMPOSE over SEPARABLE
// — on the chip board of tests/support/products.h (12 chips: 4108 nodes, 24576 AND-arcs,
// 12! AND-trees) and on the crate of fig. 1.1 (10 nodes, 6 arcs). The connection graph is
// computed once, outside the timed loop; every iteration plans from scratch (fresh sweep and
// freedom caches). Targets (median, Release): board, full graph < 1 s; crate < 10 ms.
// Run through scripts/bench, which prints the tables bench/README.md quotes.
#include <benchmark/benchmark.h>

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
         const Expected* expected) {
  const grasp::ConnectionGraph g = grasp::complete_assembly(a);
  grasp::PlanRequest o;
  o.graph = mode;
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
BENCHMARK(crate_full)
    ->Name("plan_full/crate")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
