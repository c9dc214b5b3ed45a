// Contact detection (COMPLETE-ASSEMBLY, thesis App. A.2) and the interference check on grids of
// unit cubes, one part per cube, touching face to face: every interior face is a planar contact
// and every cube meets up to 26 neighbours, so the broad phase and the planar contact code both
// carry real load. Targets (median, Release): 100 parts < 200 ms, 1000 parts < 2 s.
// Ball bearings with N = 12, 24 and 48 balls (exact revolved rings with toroidal grooves, finely
// meshed spheres): loading (CSG and meshing) against contacts and interference; target for 12
// balls: contacts < 1 s and < 3x the loading.
// Run through scripts/bench, which prints the table bench/README.md quotes.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

// ---- ball bearings ----

// A deep-groove bearing with `balls` balls of radius 3, as tools/models/gen_bearing.py builds the
// bundled one: rings 4 wide on either side of the pitch circle, each with a conformal toroidal
// groove 1 deep. The pitch radius is 16 (the bundled product's) or, for more balls, as large as
// keeps 1.5 between neighbours: 2 R sin(π/n) − 6 ≥ 1.5.
std::string bearing_json(int balls) {
  const double pi = std::acos(-1.0);
  const double pitch = std::max(16.0, std::ceil(3.75 / std::sin(pi / balls)));
  auto ring = [&](double r0, double r1) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  R"({"type": "difference", "of": [{"type": "revolve", "points": )"
                  R"([[%g, -5], [%g, -5], [%g, 5], [%g, 5]]}, )"
                  R"({"type": "torus", "major_radius": %g, "minor_radius": 3}]})",
                  r0, r1, r1, r0, pitch);
    return std::string(buf);
  };
  std::string parts = R"({"name": "inner ring", "shape": )" + ring(pitch - 6, pitch - 2) +
                      R"(}, {"name": "outer ring", "shape": )" + ring(pitch + 2, pitch + 8) + "}";
  for (int k = 0; k < balls; ++k) {
    const double a = 2 * pi * k / balls;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  R"(, {"name": "ball %d", "shape": {"type": "sphere", "radius": 3, )"
                  R"("translation": [%.9f, %.9f, 0]}})",
                  k + 1, pitch * std::cos(a), pitch * std::sin(a));
    parts += buf;
  }
  return R"({"name": "bearing", "units": "mm", "parts": [)" + parts + "]}";
}

// The bearing's .grasp.json, written once per ball count to the temporary directory.
std::filesystem::path bearing_file(int balls) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("grasp_bench_bearing_" + std::to_string(balls) + ".grasp.json");
  std::ofstream(path) << bearing_json(balls);
  return path;
}

const grasp::Assembly& bearing(int balls) {
  static std::map<int, grasp::Assembly> cache;
  auto it = cache.find(balls);
  if (it != cache.end()) return it->second;
  return cache.emplace(balls, grasp::load_assembly(bearing_file(balls)).assembly).first->second;
}

void bearing_load_bench(benchmark::State& state) {
  const int balls = static_cast<int>(state.range(0));
  const std::filesystem::path path = bearing_file(balls);
  std::size_t triangles = 0;
  for (auto _ : state) {
    const grasp::Assembly a = grasp::load_assembly(path).assembly;
    triangles = 0;
    for (const grasp::Part& p : a.parts) triangles += p.mesh.triangles.size();
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["parts"] = balls + 2;
  state.counters["triangles"] = static_cast<double>(triangles);
}

// What `grasp contacts` computes: COMPLETE-ASSEMBLY and the interference check, one thread.
void bearing_contacts_bench(benchmark::State& state) {
  const int balls = static_cast<int>(state.range(0));
  const grasp::Assembly& assembly = bearing(balls);
  grasp::ContactOptions options;
  options.threads = 1;
  std::size_t links = 0, found = 0;
  bool rings_only = true;
  for (auto _ : state) {
    const grasp::ConnectionGraph graph = grasp::complete_assembly(assembly, options);
    found = grasp::find_interferences(assembly, options).size();
    links = graph.links.size();
    // Parts 0 and 1 are the rings: every link joins a ball to a ring.
    for (const grasp::Link& l : graph.links) rings_only = rings_only && (l.a <= 1) != (l.b <= 1);
    benchmark::DoNotOptimize(links);
  }
  // Every ball touches both rings and nothing else; nothing interpenetrates.
  if (static_cast<int>(links) != 2 * balls || !rings_only) {
    state.SkipWithError("links are not every ball with both rings");
  } else if (found != 0) {
    state.SkipWithError("interference reported in the bearing");
  }
  state.counters["parts"] = balls + 2;
  state.counters["links"] = static_cast<double>(links);
}

BENCHMARK(bearing_load_bench)
    ->Name("bearing_load")
    ->ArgName("balls")
    ->Arg(12)
    ->Arg(24)
    ->Arg(48)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

BENCHMARK(bearing_contacts_bench)
    ->Name("bearing_contacts")
    ->ArgName("balls")
    ->Arg(12)
    ->Arg(24)
    ->Arg(48)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
