// The cost of reading a file in a child process (LoadOptions::isolation, docs/robustness.md):
// every bundled STEP file loaded in this process and isolated — forked, read and meshed in the
// child, the result serialised over a pipe and read back. scripts/bench-isolation prints the
// table of the README from its medians.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "grasp/io/load.h"

namespace {

namespace fs = std::filesystem;

const std::vector<fs::path>& step_files() {
  static const std::vector<fs::path> files = [] {
    std::vector<fs::path> out;
    for (const fs::directory_entry& e :
         fs::directory_iterator(fs::path(GRASP_DATA_DIR) / "assemblies")) {
      if (e.path().extension() == ".step") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
  }();
  return files;
}

void BM_load_step(benchmark::State& state) {
  const fs::path& file = step_files().at(static_cast<std::size_t>(state.range(0)));
  grasp::LoadOptions options;
  options.isolation.enabled = state.range(1) != 0;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const grasp::LoadResult r = grasp::load_assembly(file, options);
    triangles = 0;
    for (const grasp::Part& p : r.assembly.parts) triangles += p.mesh.triangles.size();
    benchmark::DoNotOptimize(triangles);
  }
  state.SetLabel(file.filename().string() +
                 (options.isolation.enabled ? " isolated" : " in-process"));
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["bytes"] = static_cast<double>(fs::file_size(file));
}

void step_args(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < step_files().size(); ++i) {
    for (int isolated : {0, 1}) b->Args({static_cast<long>(i), isolated});
  }
  b->ArgNames({"file", "isolated"});
}

BENCHMARK(BM_load_step)
    ->Apply(step_args)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
