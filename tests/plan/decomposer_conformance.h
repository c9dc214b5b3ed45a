// The generic conformance suite every DECOMPOSE method passes (STYLE.md §5, like OMPL's
// PlannerTest): what the planner core relies on from any method, whatever its algorithm.
//   - soundness: every partitioning returned is one the SeparabilityTest accepted, its moving
//     side the one the answer named;
//   - each unordered pair at most once; the same order on every run (determinism);
//   - the sink can stop the stream (and no SEPARABLE call follows), the interrupt is honoured;
//   - completeness against a brute-force reference over all (connected) partitionings calling
//     the real GeometricSeparability, on random small voxel assemblies;
//   - misuse throws grasp::Error.
// What only generate-and-test promises (exactly the connected partitionings a mock accepts, its
// candidate counts and order) is in decomposer_test.cpp.
// Instantiate with INSTANTIATE_TEST_SUITE_P(Name, DecomposerConformance, Values(factory...)).
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/separable.h"
#include "plan/plan_test_util.h"
#include "support/files.h"
#include "support/voxels.h"

namespace grasp::plan_test {

struct DecomposerFactory {
  std::string name;
  std::function<std::unique_ptr<Decomposer>(PlanningContext&)> make;
  // The method returns only splits with a one-part side (linear sequences, thesis ch. 6): its
  // completeness is against the brute force's one-part splits.
  bool linear = false;
};
inline std::ostream& operator<<(std::ostream& os, const DecomposerFactory& f) {
  return os << f.name;
}

class DecomposerConformance : public ::testing::TestWithParam<DecomposerFactory> {
 protected:
  // A fresh context over (a copy of) `g` and the method's decomposer for it.
  struct Run {
    std::unique_ptr<ConnectionGraph> graph;
    std::unique_ptr<PlanningContext> context;
    std::unique_ptr<Decomposer> decomposer;
  };
  static Run make(const ConnectionGraph& g, PlanRequest rq = {}) {
    Run r;
    r.graph = std::make_unique<ConnectionGraph>(g);
    r.context = std::make_unique<PlanningContext>(*r.graph, std::move(rq));
    r.decomposer = GetParam().make(*r.context);
    return r;
  }
  // `a` must outlive the run.
  static Run make(const Assembly& a, const ConnectionGraph& g, PlanRequest rq = {}) {
    Run r;
    r.graph = std::make_unique<ConnectionGraph>(g);
    r.context = std::make_unique<PlanningContext>(a, *r.graph, std::move(rq));
    r.decomposer = GetParam().make(*r.context);
    return r;
  }
};

TEST_P(DecomposerConformance, HasItsName) {
  const Run r = make(chain(2));
  EXPECT_EQ(r.decomposer->name(), GetParam().name);
}

// A random predicate on random graphs: whatever comes back was accepted, once, with the moving
// side the answer named, and the whole is a partition of the node.
TEST_P(DecomposerConformance, ReturnsOnlyAcceptedPartitionsEachOnce) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 9;
    const ConnectionGraph g = random_graph(n, 0.45, rng);
    const std::uint32_t salt = rng();
    // Accept about half the splits, by a hash of the unordered pair.
    const auto accepts = [salt](Mask a, Mask b) {
      const Mask lo = std::min(a, b);
      return ((lo * 0x9E3779B97F4A7C15ULL + salt) >> 29) % 2 == 0;
    };
    std::set<std::pair<Mask, Mask>> accepted;  // (moving, still) as answered
    FunctionSeparability sep([&](const PartSet& x, const PartSet& y) {
      const Mask a = mask_of(x), b = mask_of(y);
      if (!accepts(a, b)) return Separation::no("mock: blocked");
      const bool a_moves = (a + salt) % 3 != 0;  // either side may be the moving one
      accepted.insert(a_moves ? std::make_pair(a, b) : std::make_pair(b, a));
      return Separation::yes(Motion::translation({0, 0, 1}),
                             a_moves ? MovingSide::first : MovingSide::second);
    });
    for (bool connected : {true, false}) {
      PlanRequest rq;
      rq.decompose.connected = connected;
      Run r = make(g, rq);
      if (!connected && !r.decomposer->specs().supports_unconnected) continue;
      const Mask node = (Mask{1} << n) - 1;
      const DecomposeResult d = r.decomposer->decompose_all(set_of(node, n), sep);
      EXPECT_FALSE(d.interrupted);
      std::set<Mask> seen;
      for (const FeasiblePartition& f : d.feasible) {
        const Mask m = mask_of(f.moving), s = mask_of(f.still);
        EXPECT_EQ(m | s, node);
        EXPECT_EQ(m & s, Mask{0});
        EXPECT_TRUE(accepted.count({m, s})) << "trial " << trial << ": not accepted as returned";
        EXPECT_TRUE(seen.insert(std::min(m, s)).second) << "a partitioning appears twice";
      }
    }
  }
}

TEST_P(DecomposerConformance, SameOrderOnEveryRun) {
  std::mt19937 rng(5);
  const ConnectionGraph g = random_graph(9, 0.5, rng);
  FunctionSeparability sep = mock([](Mask a, Mask) { return __builtin_popcountll(a) % 2 == 1; });
  std::vector<std::vector<Mask>> runs;
  for (int k = 0; k < 2; ++k) {
    Run r = make(g);
    std::vector<Mask> order;
    for (const FeasiblePartition& f : r.decomposer->decompose_all(PartSet::all(9), sep).feasible)
      order.push_back(mask_of(f.moving));
    runs.push_back(order);
  }
  EXPECT_EQ(runs[0], runs[1]);
}

TEST_P(DecomposerConformance, MovingSideFollowsTheAnswer) {
  FunctionSeparability first_moves([](const PartSet&, const PartSet&) {
    return Separation::yes(Motion::unspecified(), MovingSide::first);
  });
  FunctionSeparability second_moves([](const PartSet&, const PartSet&) {
    return Separation::yes(Motion::unspecified(), MovingSide::second);
  });
  Run r = make(chain(2));
  const DecomposeResult a = r.decomposer->decompose_all(PartSet::all(2), first_moves);
  const DecomposeResult b = r.decomposer->decompose_all(PartSet::all(2), second_moves);
  ASSERT_EQ(a.feasible.size(), 1u);
  ASSERT_EQ(b.feasible.size(), 1u);
  EXPECT_EQ(a.feasible[0].moving, b.feasible[0].still);
  EXPECT_EQ(a.feasible[0].still, b.feasible[0].moving);
}

TEST_P(DecomposerConformance, NothingWhenNothingSeparatesOrOnePart) {
  FunctionSeparability sep = mock([](Mask, Mask) { return false; });
  Run r = make(chain(5));
  EXPECT_TRUE(r.decomposer->decompose_all(PartSet::all(5), sep).feasible.empty());
  PartSet one(5);
  one.insert(3);
  EXPECT_TRUE(r.decomposer->decompose_all(one, sep).feasible.empty());
}

// The sink's "stop" ends the stream at once: what `--graph one` relies on.
TEST_P(DecomposerConformance, TheSinkCanStopTheStream) {
  int calls = 0;
  FunctionSeparability sep = mock([](Mask, Mask) { return true; }, &calls);
  Run r = make(star(8));
  int taken = 0;
  PartitionCallback first([&](FeasiblePartition&&) {
    ++taken;
    return false;
  });
  const DecomposeOutcome o = r.decomposer->decompose(PartSet::all(9), sep, first);
  EXPECT_TRUE(o.stopped);
  EXPECT_FALSE(o.interrupted);
  EXPECT_EQ(taken, 1);
  EXPECT_EQ(calls, 1) << "SEPARABLE was asked again after the sink stopped";
}

TEST_P(DecomposerConformance, HonoursTheInterrupt) {
  FunctionSeparability sep = mock([](Mask, Mask) { return true; });
  std::atomic<bool> stop{true};
  PlanRequest rq;
  rq.interrupt.cancel = &stop;
  Run r = make(chain(4), rq);
  const DecomposeResult d = r.decomposer->decompose_all(PartSet::all(4), sep);
  EXPECT_TRUE(d.interrupted);
  EXPECT_TRUE(d.feasible.empty());
  // Stopped midway: after the third SEPARABLE call, nothing more is asked.
  stop = false;
  int calls = 0;
  FunctionSeparability counting([&](const PartSet&, const PartSet&) {
    if (++calls == 3) stop = true;
    return Separation::no("blocked");
  });
  std::mt19937 rng(3);
  Run r2 = make(random_graph(10, 0.6, rng), rq);
  const DecomposeResult d2 = r2.decomposer->decompose_all(PartSet::all(10), counting);
  EXPECT_TRUE(d2.interrupted);
  EXPECT_EQ(calls, 3);
}

TEST_P(DecomposerConformance, Misuse) {
  FunctionSeparability sep = mock([](Mask, Mask) { return true; });
  Run r = make(chain(4));
  EXPECT_THROW((void)r.decomposer->decompose_all(PartSet::all(5), sep), Error);
  EXPECT_THROW((void)r.decomposer->decompose_all(PartSet(4), sep), Error);
}

// ---- completeness against brute force, with the real SEPARABLE ----

// Every partitioning of `node` (connected sides only when `connected`; with `linear`, only those
// with a one-part side) that a fresh GeometricSeparability accepts, as the side without the
// node's lowest part.
inline std::set<Mask> brute_feasible(const Assembly& a, const ConnectionGraph& g, Mask node,
                                     const PlanRequest& rq, bool connected, bool linear = false) {
  GeometricSeparability sep(a, g, rq);
  const std::vector<Mask> nb = neighbour_masks(g);
  std::set<Mask> out;
  for (Mask first : all_splits(node)) {
    const Mask second = node & ~first;
    if (connected && !(plan_test::connected(nb, first) && plan_test::connected(nb, second)))
      continue;
    if (linear && __builtin_popcountll(first) != 1 && __builtin_popcountll(second) != 1) continue;
    const int n = g.part_count;
    if (sep.test(set_of(first, n), set_of(second, n)).separable) out.insert(first);
  }
  return out;
}

TEST_P(DecomposerConformance, EqualsBruteForceWithTheGeometricTestOnVoxelAssemblies) {
  int compared = 0;
  for (int c = 0; c < 12; ++c) {
    const std::array<int, 3> dims{3, 3, 2 + c % 2};
    const test::VoxelAssembly v = test::random_voxel_partition(900 + c, dims, 3 + c % 4, 0.8);
    const test::TempDir dir("grasp_conformance");
    const Assembly a = load_assembly(dir.file("v.obj", test::to_obj(v))).assembly;
    const ConnectionGraph g = complete_assembly(a);
    const int n = g.part_count;
    const Mask all = (Mask{1} << n) - 1;
    for (MotionModel motions : {MotionModel::translations, MotionModel::hybrid}) {
      for (bool connected : {true, false}) {
        PlanRequest rq;
        rq.separable.motions = motions;
        rq.decompose.connected = connected;
        Run r = make(a, g, rq);
        if (!connected && !r.decomposer->specs().supports_unconnected) continue;
        GeometricSeparability sep(*r.context);
        // The root and, below it, the node without part 0.
        for (Mask node : {all, all & ~Mask{1}}) {
          if (__builtin_popcountll(node) < 2) continue;
          std::set<Mask> got;
          for (const FeasiblePartition& f :
               r.decomposer->decompose_all(set_of(node, n), sep).feasible) {
            const Mask m = mask_of(f.moving), s = mask_of(f.still);
            got.insert((m & (node & ~(node - 1))) != 0 ? s : m);
          }
          EXPECT_EQ(got, brute_feasible(a, g, node, rq, connected, GetParam().linear))
              << "voxel case " << c << ", " << to_string(motions)
              << (connected ? ", connected" : ", unconnected") << ", node " << node;
          ++compared;
        }
      }
    }
  }
  EXPECT_GE(compared, 48);
}

}  // namespace grasp::plan_test
