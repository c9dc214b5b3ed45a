// PARTITION (thesis ch. 4) and the partition method, against oracles independent of the
// arrangement code:
//   - the O(k³) oracle: every crossing of two constraint circles (both antipodes), or a point of
//     the only circle, or any direction when there is none; the DBG at each read off the
//     constraints one by one with exact rational signs; then every subset of the node (up to 14
//     parts) or ALL/CONN-SUBASSEMBLIES (tested against every subset in blocking_graph_test)
//     over that DBG. PARTITION's locally free partitionings, connected and all, equal it on
//     every bundled example and on random voxel (box) assemblies; with snapping they contain it;
//   - the direct DBG of random directions against the NDBG's cells on every bundled example;
//   - `--method partition` builds exactly generate-and-test's AND/OR graph (same nodes, same
//     arcs, same motions) on the bundled examples small enough for the full graph, the root's
//     feasible partitionings and a sound first AND-tree on the others, and the full graph of
//     random voxel assemblies, every arc confirmed by the independent motion checker.
#include <gtest/gtest.h>
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "grasp/blocking/blocking_graph.h"
#include "grasp/blocking/ndbg.h"
#include "grasp/io/load.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/partition.h"
#include "grasp/plan/planner.h"
#include "grasp/plan/separable.h"
#include "plan/plan_test_util.h"
#include "support/files.h"
#include "support/motion_check.h"
#include "support/voxels.h"
#include "support/reduced.h"

namespace grasp::plan_test {
namespace {

using grasp::test::kReduced;  // support/reduced.h
constexpr int kBoxCases = kReduced ? 60 : 1000;
constexpr int kGraphCases = kReduced ? 10 : 100;
constexpr int kDirections = kReduced ? 1000 : 10000;

// ---- exact signs, written for the oracle ----
mpq_class q(double x) { return mpq_class(x); }
int det_sign(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double d = a.dot(b.cross(c));
  const double mag = a.cwiseAbs().dot(b.cwiseAbs().cross(c.cwiseAbs()).cwiseAbs()) +
                     a.norm() * b.norm() * c.norm();
  if (std::abs(d) > 1e-12 * mag) return d > 0 ? 1 : -1;
  const mpq_class m0 = q(b[1]) * q(c[2]) - q(b[2]) * q(c[1]);
  const mpq_class m1 = q(b[2]) * q(c[0]) - q(b[0]) * q(c[2]);
  const mpq_class m2 = q(b[0]) * q(c[1]) - q(b[1]) * q(c[0]);
  return sgn(q(a[0]) * m0 + q(a[1]) * m1 + q(a[2]) * m2);
}
int dot_exact(const Vec3& a, const Vec3& b) {
  const double d = a.dot(b);
  if (std::abs(d) > 1e-12 * a.norm() * b.norm()) return d > 0 ? 1 : -1;
  return sgn(q(a[0]) * q(b[0]) + q(a[1]) * q(b[1]) + q(a[2]) * q(b[2]));
}

// The node's constraints with their circles, merged by the documented rule (docs/design.md):
// round-off entries cleared, then each normal joins the first earlier circle within the angular
// tolerance of it or of its opposite.
struct OracleConstraint {
  int moving, still, circle, sign;
};
struct Circles {
  std::vector<Vec3> normals;
  std::vector<OracleConstraint> constraints;
};
Circles circles_of(const ConnectionGraph& g, Mask node, double tau) {
  Circles out;
  for (const Link& l : g.links) {
    if (!((node >> l.a) & 1U) || !((node >> l.b) & 1U)) continue;
    for (const PointPlaneConstraint& c : l.constraints) {
      Vec3 r = c.normal;
      const double scale = r.cwiseAbs().maxCoeff();
      for (int j = 0; j < 3; ++j)
        if (std::abs(r[j]) <= 1e-9 * scale) r[j] = 0;
      if (r.norm() == 0) continue;
      const Vec3 u = r.normalized();
      int circle = -1, sign = 1;
      for (std::size_t k = 0; k < out.normals.size() && circle < 0; ++k) {
        const double d = out.normals[k].dot(u);
        if (std::abs(d) >= std::cos(tau)) {
          circle = static_cast<int>(k);
          sign = d > 0 ? 1 : -1;
        }
      }
      if (circle < 0) {
        circle = static_cast<int>(out.normals.size());
        out.normals.push_back(u);
      }
      out.constraints.push_back({c.moving, c.still, circle, sign});
    }
  }
  return out;
}

// Per part, the mask of parts it is blocked by at the direction with these circle signs.
std::vector<Mask> blocked_by(const Circles& cs, const std::vector<int>& signs, int n) {
  std::vector<Mask> b(static_cast<std::size_t>(n), 0);
  for (const OracleConstraint& c : cs.constraints)
    if (c.sign * signs[static_cast<std::size_t>(c.circle)] < 0)
      b[static_cast<std::size_t>(c.moving)] |= Mask{1} << c.still;
  return b;
}

// The side of a partitioning of `node` without its lowest part.
Mask key(Mask side, Mask node) {
  const Mask lowest = node & (~node + 1);
  return (side & lowest) != 0 ? node & ~side : side;
}

std::set<Mask> cubic_oracle(const ConnectionGraph& g, Mask node, bool connected, double tau) {
  const int n = g.part_count;
  const Circles cs = circles_of(g, node, tau);
  const int k = static_cast<int>(cs.normals.size());
  std::vector<std::vector<int>> candidates;
  if (k == 0) candidates.emplace_back();
  if (k == 1) candidates.push_back({0});
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b)
      for (int s : {1, -1}) {
        std::vector<int> signs;
        for (int c = 0; c < k; ++c)
          signs.push_back(s * det_sign(cs.normals[static_cast<std::size_t>(c)],
                                       cs.normals[static_cast<std::size_t>(a)],
                                       cs.normals[static_cast<std::size_t>(b)]));
        candidates.push_back(std::move(signs));
      }
  const std::vector<Mask> nb = neighbour_masks(g);
  std::vector<int> parts;
  for (int i = 0; i < n; ++i)
    if ((node >> i) & 1U) parts.push_back(i);
  std::set<Mask> out;
  std::set<std::vector<Mask>> done;
  for (const std::vector<int>& signs : candidates) {
    std::vector<Mask> blocked = blocked_by(cs, signs, n);
    for (Mask& m : blocked) m &= node;
    if (!done.insert(blocked).second) continue;
    if (parts.size() <= 14) {
      for (Mask s : all_splits(node))
        for (Mask side : {s, node & ~s}) {  // `side` moves along the direction
          bool free = true;
          for (int i : parts)
            if (((side >> i) & 1U) && (blocked[static_cast<std::size_t>(i)] & ~side) != 0)
              free = false;
          if (!free) continue;
          if (connected && !(plan_test::connected(nb, side) && plan_test::connected(nb, node & ~side)))
            continue;
          out.insert(key(side, node));
        }
      continue;
    }
    // Larger nodes: the enumerations over this DBG (blocking_graph_test checks them exhaustively).
    std::vector<int> local(static_cast<std::size_t>(n), -1);
    for (std::size_t i = 0; i < parts.size(); ++i) local[static_cast<std::size_t>(parts[i])] = static_cast<int>(i);
    std::vector<std::pair<int, int>> arcs;
    const int m = static_cast<int>(parts.size());
    std::vector<PartSet> neighbours(static_cast<std::size_t>(m), PartSet(m));
    for (const Link& l : g.links) {
      const int a = local[static_cast<std::size_t>(l.a)], b = local[static_cast<std::size_t>(l.b)];
      if (a < 0 || b < 0) continue;
      arcs.emplace_back(a, b);
      arcs.emplace_back(b, a);
      neighbours[static_cast<std::size_t>(a)].insert(b);
      neighbours[static_cast<std::size_t>(b)].insert(a);
    }
    BlockingGraph dbg(m, arcs);
    for (int i : parts)
      for (int j : parts)
        if ((blocked[static_cast<std::size_t>(i)] >> j) & 1U)
          dbg.add(dbg.find(local[static_cast<std::size_t>(i)], local[static_cast<std::size_t>(j)]), 1);
    const auto take = [&](const PartSet& free_local) {
      Mask side = 0;
      for (int p : free_local.members()) side |= Mask{1} << parts[static_cast<std::size_t>(p)];
      out.insert(key(side, node));
    };
    if (connected)
      conn_subassemblies(reduce(dbg), neighbours, take);
    else
      all_subassemblies(reduce(dbg), take);
  }
  return out;
}

std::set<Mask> partition_sets(const ConnectionGraph& g, Mask node, bool connected, bool snap,
                              MotionModel motions = MotionModel::translations) {
  PartitionOptions o;
  o.connected = connected;
  o.motions = motions;
  o.angular_tolerance = g.angular_tolerance;
  o.snap = snap;
  std::set<Mask> out;
  const Mask nd = node;
  partition(g, set_of(node, g.part_count), o,
            [&](const PartSet& moving, const PartSet& still, const Twist&) {
              EXPECT_EQ(mask_of(moving) | mask_of(still), nd);
              EXPECT_TRUE(out.insert(key(mask_of(moving), nd)).second) << "reported twice";
              return true;
            });
  return out;
}

bool connected_graph(const ConnectionGraph& g, Mask node) {
  return plan_test::connected(neighbour_masks(g), node);
}

std::vector<std::string> bundled() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(GRASP_DATA_DIR "/assemblies")) {
    const std::string name = e.path().filename().string();
    if (name.ends_with(".grasp.json") || name.ends_with(".obj")) files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The examples the oracle tests load: all of them in Release; in a sanitizer build, where
// loading and contact detection of the larger products take most of a minute, the small ones.
std::vector<std::string> oracle_examples() {
  std::vector<std::string> files = bundled();
  if (!kReduced) return files;
  const std::set<std::string> small = {"blocks.obj", "clevis.grasp.json", "crate.grasp.json",
                                       "model-engine-12.grasp.json", "simple.grasp.json",
                                       "transmission-11.grasp.json"};
  std::erase_if(files, [&](const std::string& f) { return small.count(f) == 0; });
  return files;
}

struct Loaded {
  Assembly assembly;
  ConnectionGraph graph;
};
Loaded load(const std::string& file) {
  Loaded l;
  l.assembly = load_assembly(std::string(GRASP_DATA_DIR "/assemblies/") + file).assembly;
  l.graph = complete_assembly(l.assembly);
  return l;
}

Loaded voxel_case(int seed) {
  const std::array<int, 3> dims{3, 3, 2 + seed % 2};
  const test::VoxelAssembly v = test::random_voxel_partition(static_cast<std::uint64_t>(5000 + seed), dims, 3 + seed % 5, 0.8);
  const test::TempDir dir("grasp_partition");
  Loaded l;
  l.assembly = load_assembly(dir.file("v.obj", test::to_obj(v))).assembly;
  l.graph = complete_assembly(l.assembly);
  return l;
}

TEST(Partition, EqualsTheCubicOracleOnRandomBoxAssemblies) {
  int compared = 0, nonempty = 0;
  for (int c = 0; c < kBoxCases; ++c) {
    const Loaded l = voxel_case(c);
    const int n = l.graph.part_count;
    const Mask all = (Mask{1} << n) - 1;
    for (Mask node : {all, all & ~Mask{1}}) {
      if (__builtin_popcountll(node) < 2) continue;
      for (bool connected : {true, false}) {
        if (connected && !connected_graph(l.graph, node)) continue;
        const std::set<Mask> want = cubic_oracle(l.graph, node, connected, l.graph.angular_tolerance);
        EXPECT_EQ(partition_sets(l.graph, node, connected, false), want)
            << "case " << c << (connected ? " connected" : " all") << ", node " << node;
        const std::set<Mask> snapped = partition_sets(l.graph, node, connected, true);
        EXPECT_TRUE(std::includes(snapped.begin(), snapped.end(), want.begin(), want.end()));
        nonempty += !want.empty();
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, kBoxCases * 2);
  EXPECT_GT(nonempty, compared / 2);
}

TEST(Partition, EqualsTheCubicOracleOnEveryBundledExample) {
  for (const std::string& file : oracle_examples()) {
    SCOPED_TRACE(file);
    const Loaded l = load(file);
    const int n = l.graph.part_count;
    ASSERT_LE(n, 64);
    const Mask all = n == 64 ? ~Mask{0} : (Mask{1} << n) - 1;
    const std::set<Mask> want = cubic_oracle(l.graph, all, true, l.graph.angular_tolerance);
    EXPECT_EQ(partition_sets(l.graph, all, true, false), want);
    const std::set<Mask> snapped = partition_sets(l.graph, all, true, true);
    EXPECT_TRUE(std::includes(snapped.begin(), snapped.end(), want.begin(), want.end()));
    if (n <= 16) {  // every locally free set, connected or not (larger: exponentially many)
      EXPECT_EQ(partition_sets(l.graph, all, false, false),
                cubic_oracle(l.graph, all, false, l.graph.angular_tolerance));
    }
  }
}

// The direct DBG at random directions (from the constraints, merged as documented) equals the
// DBG of the NDBG's cell with the same exact signs. Returns the directions checked.
int check_cells(const ConnectionGraph& graph, int directions, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = graph.part_count;
  const Mask all = (Mask{1} << n) - 1;
  const Circles cs = circles_of(graph, all, graph.angular_tolerance);
  std::vector<std::pair<int, int>> arcs;
  std::vector<DirectionalConstraint> dc;
  for (const Link& link : graph.links) {
    arcs.emplace_back(link.a, link.b);
    arcs.emplace_back(link.b, link.a);
    for (const PointPlaneConstraint& c : link.constraints) dc.push_back({c.moving, c.still, c.normal});
  }
  NdbgOptions o;
  o.angular_tolerance = graph.angular_tolerance;
  TranslationNdbg ndbg(n, arcs, dc, o);
  EXPECT_EQ(ndbg.circles(), static_cast<int>(cs.normals.size()));
  std::map<std::vector<int>, std::vector<Mask>> cells;  // signs → blocked-by masks
  ndbg.traverse([&](const NdbgCell& cell, const BlockingGraph& g) {
    std::vector<Mask> b(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i)
      for (int id : g.successors(i)) b[static_cast<std::size_t>(i)] |= Mask{1} << g.arc(id).second;
    cells[std::vector<int>(cell.signs->begin(), cell.signs->end())] = b;
    return true;
  });
  EXPECT_EQ(static_cast<std::int64_t>(std::count_if(cells.begin(), cells.end(), [](const auto& e) {
              return std::count(e.first.begin(), e.first.end(), 0) == 0;
            })),
            ndbg.stats().faces);
  int checked = 0;
  for (int r = 0; r < directions; ++r) {
    const Vec3 d(u(rng), u(rng), u(rng));
    if (d.norm() < 1e-3) continue;
    std::vector<int> signs;
    for (const Vec3& c : cs.normals) signs.push_back(dot_exact(c, d));
    const auto it = cells.find(signs);
    if (it == cells.end()) {
      ADD_FAILURE() << "a random direction is in no cell";
      break;
    }
    EXPECT_EQ(it->second, blocked_by(cs, signs, n)) << d.transpose();
    ++checked;
  }
  return checked;
}

TEST(Partition, NdbgCellsHoldTheDirectDbgOfBundledExamples) {
  std::mt19937 rng(41);
  for (const std::string& file : oracle_examples()) {
    SCOPED_TRACE(file);
    EXPECT_GT(check_cells(load(file).graph, kDirections, rng), kDirections * 9 / 10);
  }
}

TEST(Partition, NdbgCellsHoldTheDirectDbgOfRandomBoxAssemblies) {
  std::mt19937 rng(43);
  for (int c = 0; c < kGraphCases; ++c) {
    SCOPED_TRACE(c);
    EXPECT_GT(check_cells(voxel_case(20000 + c).graph, kDirections, rng), kDirections * 9 / 10);
  }
}

// ---- the partition method: the same AND/OR graph ----

using ArcKey = std::tuple<Mask, Mask, Mask>;  // parent, moving, still
struct GraphKey {
  std::set<Mask> nodes;
  std::map<ArcKey, Motion> arcs;  // with the motion
  bool operator==(const GraphKey&) const = default;
};
GraphKey key_of(const AndOrGraph& g) {
  GraphKey k;
  for (int i = 0; i < g.node_count(); ++i) k.nodes.insert(mask_of(g.node(i)));
  for (int i = 0; i < g.arc_count(); ++i) {
    const AndArc& a = g.arc(i);
    k.arcs[{mask_of(g.node(a.parent)), mask_of(g.node(a.moving)), mask_of(g.node(a.still))}] =
        a.motion;
  }
  return k;
}

PlanResult plan_with(const Loaded& l, Method m, GraphMode mode,
                     MotionModel motions = MotionModel::hybrid) {
  PlanRequest rq;
  rq.method = m;
  rq.graph = mode;
  rq.separable.motions = motions;
  return plan(l.assembly, l.graph, rq);
}

std::set<std::pair<Mask, Mask>> root_partitions(const Loaded& l, Method m) {
  PlanRequest rq;
  rq.method = m;
  PlanningContext ctx(l.assembly, l.graph, rq);
  std::unique_ptr<Decomposer> d = make_decomposer(m, ctx);
  GeometricSeparability sep(ctx);
  std::set<std::pair<Mask, Mask>> out;
  for (const FeasiblePartition& f :
       d->decompose_all(PartSet::all(l.graph.part_count), sep).feasible)
    out.insert({mask_of(f.moving), mask_of(f.still)});
  return out;
}

int check_arcs(const Loaded& l, const AndOrGraph& g, int limit) {
  const int arcs = g.arc_count();
  const int stride = arcs > limit ? (arcs + limit - 1) / limit : 1;
  int checked = 0;
  test::SeparationCheckOptions o;
  if (kReduced) o.max_samples = 30;
  for (int i = 0; i < arcs; i += stride) {
    const AndArc& a = g.arc(i);
    if (!a.motion.sweepable()) continue;
    const test::SeparationCheck c =
        test::check_separation(l.assembly, g.node(a.moving), g.node(a.still), a.motion, o);
    EXPECT_TRUE(c.ok) << "arc " << i << ": " << c.failure;
    ++checked;
  }
  return checked;
}

// The bundled examples whose full graph generate-and-test builds in about a second or less.
const std::set<std::string>& full_graph_examples() {
  static const std::set<std::string> s = {
      "blocks.obj",         "bearing.grasp.json",         "bearing-angular.grasp.json",
      "clevis.grasp.json",  "crate.grasp.json",           "doorbell-17.grasp.json",
      "doorbell.grasp.json", "model-engine-12.grasp.json", "model-engine-30.grasp.json",
      "simple.grasp.json",  "transmission-11.grasp.json"};
  return s;
}

class PartitionMethod : public testing::TestWithParam<std::string> {};

TEST_P(PartitionMethod, BuildsGenerateAndTestsGraph) {
  const std::string& file = GetParam();
  // Generate-and-test's root examines 12 639 and 177 972 candidates on these (the cut-set bad
  // case PARTITION is for): seconds in Release, minutes in a sanitizer build.
  if (kReduced && (file == "friction-tester.grasp.json" || file == "transmission-21.grasp.json"))
    GTEST_SKIP() << "Release only: generate-and-test's root is too slow unoptimised";
  const Loaded l = load(file);
  EXPECT_EQ(root_partitions(l, Method::partition), root_partitions(l, Method::generate_test));
  if (full_graph_examples().count(file) != 0) {
    if (kReduced && l.graph.part_count > 12) GTEST_SKIP() << "Release only: a larger full graph";
    const PlanResult gt = plan_with(l, Method::generate_test, GraphMode::full);
    const PlanResult pt = plan_with(l, Method::partition, GraphMode::full);
    ASSERT_EQ(gt.status, pt.status);
    EXPECT_TRUE(key_of(gt.graph) == key_of(pt.graph))
        << gt.graph.node_count() << " nodes, " << gt.graph.arc_count() << " arcs vs "
        << pt.graph.node_count() << ", " << pt.graph.arc_count();
    EXPECT_EQ(gt.graph.tree_count_string(), pt.graph.tree_count_string());
    return;
  }
  if (kReduced) return;
  const PlanResult one = plan_with(l, Method::partition, GraphMode::one);
  ASSERT_EQ(one.status, ExpandStatus::complete) << one.reason;
  EXPECT_EQ(one.graph.arc_count(), l.graph.part_count - 1);
  EXPECT_EQ(check_arcs(l, one.graph, 1 << 30), one.graph.arc_count());
}

INSTANTIATE_TEST_SUITE_P(Bundled, PartitionMethod, testing::ValuesIn(bundled()),
                         [](const testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(PartitionMethod, BuildsGenerateAndTestsGraphOnRandomVoxelAssemblies) {
  int arcs = 0;
  for (int c = 0; c < kGraphCases; ++c) {
    const Loaded l = voxel_case(10000 + c);
    for (MotionModel motions : {MotionModel::translations, MotionModel::hybrid}) {
      const PlanResult gt = plan_with(l, Method::generate_test, GraphMode::full, motions);
      const PlanResult pt = plan_with(l, Method::partition, GraphMode::full, motions);
      ASSERT_EQ(gt.status, pt.status) << c;
      EXPECT_TRUE(key_of(gt.graph) == key_of(pt.graph)) << "voxel case " << c;
      if (motions == MotionModel::hybrid) arcs += check_arcs(l, pt.graph, kReduced ? 10 : 100);
    }
  }
  EXPECT_GT(arcs, kGraphCases * 3);
}

TEST(PartitionMethod, RefusesTheRigidModel) {
  const Loaded l = load("crate.grasp.json");
  PlanRequest rq;
  rq.method = Method::partition;
  rq.separable.motions = MotionModel::rigid;
  EXPECT_THROW((void)plan(l.assembly, l.graph, rq), Error);
}

}  // namespace
}  // namespace grasp::plan_test
