// Contact detection (COMPLETE-ASSEMBLY, thesis App. A.2) and the interference check on grids of
// unit cubes, one part per cube, touching face to face: every interior face is a planar contact
// and every cube meets up to 26 neighbours, so the broad phase and the planar contact code both
// carry real load. Targets (median, Release): 100 parts < 200 ms, 1000 parts < 2 s.
// Run through scripts/bench, which prints the table bench/README.md quotes.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "grasp/model/assembly.h"

namespace {

// The grid of each benchmarked part count.
std::array<int, 3> grid_for(int parts) {
  if (parts == 100) return {5, 5, 4};
  if (parts == 1000) return {10, 10, 10};
  // Any other count: a row of cubes.
  return {parts, 1, 1};
}

// A unit cube at `corner` as 12 counter-clockwise (outward) triangles; vertex index x + 2y + 4z.
grasp::TriangleMesh unit_cube(const grasp::Vec3& corner) {
  grasp::TriangleMesh m;
  for (int z = 0; z < 2; ++z) {
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 2; ++x) m.vertices.push_back(corner + grasp::Vec3(x, y, z));
    }
  }
  m.triangles = {{0, 2, 3}, {0, 3, 1},   // z = 0
                 {4, 5, 7}, {4, 7, 6},   // z = 1
                 {0, 1, 5}, {0, 5, 4},   // y = 0
                 {2, 6, 7}, {2, 7, 3},   // y = 1
                 {0, 4, 6}, {0, 6, 2},   // x = 0
                 {1, 3, 7}, {1, 7, 5}};  // x = 1
  return m;
}

// The cube grid as an Assembly with faces derived from the facets, as the OBJ loader builds it;
// built once per part count, outside the timed loops.
const grasp::Assembly& cube_grid(int parts) {
  static std::map<int, grasp::Assembly> cache;
  auto it = cache.find(parts);
  if (it != cache.end()) return it->second;
  const std::array<int, 3> dims = grid_for(parts);
  grasp::Assembly a;
  a.name = "cube-grid-" + std::to_string(parts);
  for (int z = 0; z < dims[2]; ++z) {
    for (int y = 0; y < dims[1]; ++y) {
      for (int x = 0; x < dims[0]; ++x) {
        grasp::Part p;
        p.name = "cube_" + std::to_string(x) + "_" + std::to_string(y) + "_" + std::to_string(z);
        p.mesh = unit_cube(grasp::Vec3(x, y, z));
        grasp::derive_faces_from_facets(p, 1e-9);
        a.parts.push_back(std::move(p));
      }
    }
  }
  return cache.emplace(parts, std::move(a)).first->second;
}

// Face-adjacent cube pairs of the grid: the links the graph must at least have.
int face_adjacent_pairs(const std::array<int, 3>& d) {
  return (d[0] - 1) * d[1] * d[2] + d[0] * (d[1] - 1) * d[2] + d[0] * d[1] * (d[2] - 1);
}

void complete_assembly_bench(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  const grasp::Assembly& assembly = cube_grid(parts);
  if (std::abs(assembly.parts.front().mesh.volume() - 1.0) > 1e-12) {
    state.SkipWithError("cube mesh is not outward-oriented");
    return;
  }
  std::size_t links = 0, constraints = 0;
  for (auto _ : state) {
    const grasp::ConnectionGraph graph = grasp::complete_assembly(assembly);
    links = graph.links.size();
    constraints = graph.constraint_count();
    benchmark::DoNotOptimize(links);
  }
  if (static_cast<int>(links) < face_adjacent_pairs(grid_for(parts))) {
    state.SkipWithError("fewer links than face-adjacent cube pairs");
  }
  state.counters["parts"] = parts;
  state.counters["links"] = static_cast<double>(links);
  state.counters["constraints"] = static_cast<double>(constraints);
}

void find_interferences_bench(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  const grasp::Assembly& assembly = cube_grid(parts);
  std::size_t found = 0;
  for (auto _ : state) {
    const std::vector<grasp::Interference> result = grasp::find_interferences(assembly);
    found = result.size();
    benchmark::DoNotOptimize(found);
  }
  // Cubes that share faces touch; none interpenetrates.
  if (found != 0) state.SkipWithError("interference reported between touching cubes");
  state.counters["parts"] = parts;
}

BENCHMARK(complete_assembly_bench)
    ->Name("complete_assembly")
    ->ArgName("parts")
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

BENCHMARK(find_interferences_bench)
    ->Name("find_interferences")
    ->ArgName("parts")
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
