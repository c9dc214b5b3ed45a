// Table 5.1 of the thesis (§5.8): the extended NDBG of k random disjoint blocks (v = 8k
// vertices) linked at random into n parts, the whole arrangement built and every cell's DBG
// computed and tested for strong connectivity (nothing stops at the first removable set). Each
// benchmark iteration runs the row's 32 samples (seeds 1 … 32) and reports t (mean), t_min and
// t_max per sample in seconds, and the largest heap in use while a sample's arrangement exists
// (s_max, KiB; glibc's mallinfo2, minus the heap before the sample). Blocks: boxes of random
// size and orientation at random places in a cube, kept when their bounding spheres are apart.
// Thesis figures (C on a 1992 workstation): v = 1024, n = 16 in 1150.7 s and 88 264 KiB.
// Targets: every row ≥ 100× faster than the thesis; v = 1024, n = 16 < 11.5 s median (aim 1 s),
// < 500 MB. scripts/bench-extended prints the table beside the thesis' numbers.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include "grasp/blocking/blocking_graph.h"
#include "grasp/extended/extended_ndbg.h"
#include "grasp/geom/mesh.h"

namespace {

using grasp::Vec3;

std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

// A box of half-extents h about c, turned by a random rotation: 8 corners, 12 outward triangles.
grasp::TriangleMesh block(const Vec3& c, const Vec3& h, const Eigen::Matrix3d& r) {
  grasp::TriangleMesh m;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x)
        m.vertices.push_back(
            c + r * Vec3((2 * x - 1) * h.x(), (2 * y - 1) * h.y(), (2 * z - 1) * h.z()));
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

std::vector<grasp::ConvexPiece> random_blocks(int k, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss;
  // Blocks of size 1 … 3 in a cube whose volume grows with k (density about constant).
  const double side = 4.0 * std::cbrt(static_cast<double>(k));
  std::vector<Vec3> centres;
  std::vector<double> radii;
  std::vector<grasp::ConvexPiece> pieces;
  while (static_cast<int>(pieces.size()) < k) {
    const Vec3 h(0.5 + unit(rng), 0.5 + unit(rng), 0.5 + unit(rng));
    const Vec3 c(side * unit(rng), side * unit(rng), side * unit(rng));
    const double radius = h.norm();
    bool apart = true;
    for (std::size_t b = 0; b < centres.size() && apart; ++b)
      apart = (centres[b] - c).norm() > radius + radii[b];
    if (!apart) continue;
    const Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    const int part = static_cast<int>(pieces.size()) < n ? static_cast<int>(pieces.size())
                                                         : static_cast<int>(unit(rng) * n) % n;
    pieces.push_back(grasp::convex_piece(part, block(c, h, q.normalized().toRotationMatrix())));
    centres.push_back(c);
    radii.push_back(radius);
  }
  return pieces;
}

void table_5_1(benchmark::State& state) {
  const int v = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  // GRASP_BENCH_SAMPLES caps the samples per row (quick runs).
  const char* cap = std::getenv("GRASP_BENCH_SAMPLES");
  const int k = v / 8, samples = cap != nullptr ? std::min(static_cast<int>(state.range(2)),
                                                           std::max(1, std::atoi(cap)))
                                                : static_cast<int>(state.range(2));
  std::vector<double> times;
  std::size_t peak = 0;
  grasp::ExtendedNdbgStats last;
  std::int64_t cells = 0, removable_cells = 0;
  for (auto _ : state) {
    times.clear();
    for (int s = 1; s <= samples; ++s) {
      const std::vector<grasp::ConvexPiece> pieces = random_blocks(k, n, static_cast<unsigned>(s));
      const std::size_t before = heap_in_use();
      const auto start = std::chrono::steady_clock::now();
      grasp::ExtendedNdbg ndbg(n, pieces, {});
      std::size_t high = heap_in_use();
      ndbg.traverse([&](const grasp::ExtendedCell&, const grasp::BlockingGraph& g) {
        const grasp::StrongComponents sc = grasp::strong_components(g);
        ++cells;
        if (sc.count > 1) ++removable_cells;
        return true;
      });
      high = std::max(high, heap_in_use());
      times.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      peak = std::max(peak, high > before ? high - before : 0);
      last = ndbg.stats();
    }
  }
  const double mean =
      std::accumulate(times.begin(), times.end(), 0.0) / static_cast<double>(times.size());
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  state.counters["v"] = v;
  state.counters["n"] = n;
  state.counters["samples"] = samples;
  state.counters["t"] = mean;
  state.counters["t_median"] = sorted[sorted.size() / 2];
  state.counters["t_min"] = sorted.front();
  state.counters["t_max"] = sorted.back();
  state.counters["s_max_kib"] = static_cast<double>(peak) / 1024.0;
  state.counters["regions"] = static_cast<double>(last.regions);
  state.counters["faces"] = static_cast<double>(last.faces);
  state.counters["edges"] = static_cast<double>(last.edges);
  state.counters["vertices"] = static_cast<double>(last.vertices);
  state.counters["cells_visited"] = static_cast<double>(cells);
  state.counters["removable_cells"] = static_cast<double>(removable_cells);
}

// (v, n, samples): the thesis' rows, and v = 4096.
BENCHMARK(table_5_1)
    ->Args({32, 2, 32})
    ->Args({64, 4, 32})
    ->Args({128, 4, 32})
    ->Args({256, 8, 32})
    ->Args({512, 8, 32})
    ->Args({1024, 16, 32})
    ->Args({4096, 16, 8})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
