// The sequence chooser (plan/sequence_choice.h) against a brute force written here: every
// AND-tree of the graph enumerated, each tree's cost computed from its own structure (the
// workpieces' chains of hemispheres listed explicitly, docs/planning.md "The sequence"), and the
// lexicographic minimum taken. On hand-made graphs whose answer is worked out in the comments,
// on the graphs of every bundled example with at most 1e5 trees (read from
// tests/data/plan-fixtures, which fixtures_test.cpp proves are today's graphs), and on random
// AND/OR graphs.
#include "grasp/plan/sequence_choice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "grasp/model/error.h"
#include "grasp/plan/and_or_graph.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

// ---- the brute force: trees as explicit structures ----

struct Tree {
  int node = -1;
  int arc = -1;  // -1: a leaf
  std::shared_ptr<const Tree> moving, still;
};
using TreePtr = std::shared_ptr<const Tree>;

// Every AND-tree of `node`, memoised per node.
const std::vector<TreePtr>& all_trees(const AndOrGraph& g, int node,
                                      std::vector<std::unique_ptr<std::vector<TreePtr>>>& memo) {
  auto& slot = memo[static_cast<std::size_t>(node)];
  if (slot) return *slot;
  auto out = std::make_unique<std::vector<TreePtr>>();
  if (g.is_leaf(node)) {
    out->push_back(std::make_shared<Tree>(Tree{node, -1, nullptr, nullptr}));
  } else {
    for (int a : g.arcs_of(node)) {
      const std::vector<TreePtr>& ms = all_trees(g, g.arc(a).moving, memo);
      const std::vector<TreePtr>& ss = all_trees(g, g.arc(a).still, memo);
      for (const TreePtr& m : ms)
        for (const TreePtr& s : ss) out->push_back(std::make_shared<Tree>(Tree{node, a, m, s}));
    }
  }
  slot = std::move(out);
  return *slot;
}

// The side a removal direction points to, relative to up: +1 above, -1 below, 0 level. Written
// out again here (not the library's approach_hemisphere) from docs/planning.md's rule.
int side_of(const Motion& m, const Vec3& up) {
  Vec3 d = Vec3::Zero();
  if (m.type == MotionType::translation) d = m.direction;
  if (m.type == MotionType::twist) d = m.axis;
  if (m.type == MotionType::rotation) d = m.exit;
  const double c = d.norm() > 0 ? d.dot(up) / d.norm() : 0.0;
  return c > 1e-3 ? 1 : c < -1e-3 ? -1 : 0;
}

// The hemispheres of the steps done on the workpiece that becomes `t`, in assembly order: its
// still side's workpiece's, then its own step. Moving sides built separately start their own
// workpieces, collected in `others`.
std::vector<int> chain(const AndOrGraph& g, const TreePtr& t, const Vec3& up,
                       std::vector<std::vector<int>>& others) {
  if (t->arc < 0) return {};
  std::vector<int> c = chain(g, t->still, up, others);
  others.push_back(chain(g, t->moving, up, others));
  c.push_back(side_of(g.arc(t->arc).motion, up));
  return c;
}

// Turns along a chain: changes of sign between consecutive non-level entries.
int turns(const std::vector<int>& c) {
  int n = 0, last = 0;
  for (int h : c) {
    if (h == 0) continue;
    if (last != 0 && h != last) ++n;
    last = h;
  }
  return n;
}

SequenceCost brute_cost(const AndOrGraph& g, const TreePtr& t, const Vec3& up) {
  std::vector<std::vector<int>> chains;
  chains.push_back(chain(g, t, up, chains));
  SequenceCost c;
  for (const std::vector<int>& ch : chains) c.reorientations += turns(ch);
  // Subassembly steps and depth by walking the tree.
  std::vector<std::pair<TreePtr, int>> todo{{t, 0}};
  while (!todo.empty()) {
    auto [x, level] = todo.back();
    todo.pop_back();
    if (x->arc < 0) continue;
    c.depth = std::max(c.depth, level + 1);
    if (g.node(x->moving->node).size() > 1 && g.node(x->still->node).size() > 1)
      ++c.subassembly_operations;
    todo.push_back({x->moving, level + 1});
    todo.push_back({x->still, level + 1});
  }
  return c;
}

std::tuple<int, int, int> key(const SequenceCost& c, SequencePreference p) {
  if (p == SequencePreference::depth) return {c.depth, c.reorientations, c.subassembly_operations};
  return {c.reorientations, c.subassembly_operations, c.depth};
}

void fill_arcs(const TreePtr& t, std::vector<int>& arcs) {
  if (t->arc < 0) return;
  arcs[static_cast<std::size_t>(t->node)] = t->arc;
  fill_arcs(t->moving, arcs);
  fill_arcs(t->still, arcs);
}

// The chosen arcs form one complete AND-tree from the root (each arc leaving its node), and no
// node outside it has an arc.
bool is_tree(const AndOrGraph& g, const std::vector<int>& arcs) {
  std::vector<int> seen(arcs.size(), -1);
  std::vector<int> todo{0};
  while (!todo.empty()) {
    const int n = todo.back();
    todo.pop_back();
    if (g.is_leaf(n)) continue;
    const int a = arcs[static_cast<std::size_t>(n)];
    if (a < 0 || g.arc(a).parent != n) return false;
    seen[static_cast<std::size_t>(n)] = a;
    todo.push_back(g.arc(a).moving);
    todo.push_back(g.arc(a).still);
  }
  return seen == arcs;
}

// The chooser's choice against the brute force, for each preference and every up axis given;
// adds the number of trees enumerated to `enumerated`.
void check_against_brute_force(const AndOrGraph& g, const std::vector<UpAxis>& ups,
                               const std::string& what, std::size_t* enumerated = nullptr) {
  std::vector<std::unique_ptr<std::vector<TreePtr>>> memo(static_cast<std::size_t>(g.node_count()));
  const std::vector<TreePtr>& trees = all_trees(g, 0, memo);
  EXPECT_EQ(mpz_class(static_cast<unsigned long>(trees.size())), g.tree_count()) << what;
  if (enumerated != nullptr) *enumerated += trees.size();
  for (UpAxis up : ups) {
    const Vec3 u = up_vector(up);
    std::vector<SequenceCost> costs;
    for (const TreePtr& t : trees) {
      costs.push_back(brute_cost(g, t, u));
      // The library's evaluation of a given tree agrees with this one.
      std::vector<int> arcs(static_cast<std::size_t>(g.node_count()), -1);
      fill_arcs(t, arcs);
      EXPECT_EQ(tree_cost(g, arcs, up), costs.back()) << what;
    }
    for (SequencePreference p : {SequencePreference::reorientations, SequencePreference::depth,
                                 SequencePreference::file_order}) {
      const ChosenTree c = choose_tree(g, p, up);
      const std::string where =
          what + ", --prefer " + std::string(to_string(p)) + ", up " + std::string(to_string(up));
      ASSERT_EQ(c.found, !trees.empty()) << where;
      if (trees.empty()) continue;
      ASSERT_TRUE(is_tree(g, c.arcs)) << where;
      // The reported cost is the chosen tree's, evaluated independently.
      std::size_t chosen = trees.size();
      for (std::size_t i = 0; i < trees.size() && chosen == trees.size(); ++i) {
        std::vector<int> arcs(static_cast<std::size_t>(g.node_count()), -1);
        fill_arcs(trees[i], arcs);
        if (arcs == c.arcs) chosen = i;
      }
      ASSERT_LT(chosen, trees.size()) << where;
      EXPECT_EQ(c.cost, costs[chosen]) << where;
      if (p == SequencePreference::file_order) continue;
      auto best = key(costs[0], p);
      for (const SequenceCost& k : costs) best = std::min(best, key(k, p));
      EXPECT_EQ(key(c.cost, p), best) << where;
    }
  }
}

// ---- hand-made graphs ----

// Three parts: base 0, 1 and 2. Two trees, derived below; the file-order one turns the product
// over once, the other not at all.
TEST(SequenceChoice, AvoidsATurnThatFileOrderMakes) {
  AndOrGraph g(PartSet::all(3));
  const int p0 = g.add_node(PartSet::of(3, {0})), p1 = g.add_node(PartSet::of(3, {1})),
            p2 = g.add_node(PartSet::of(3, {2}));
  const int p01 = g.add_node(PartSet::of(3, {0, 1})), p12 = g.add_node(PartSet::of(3, {1, 2}));
  // Tree A (file order: moving {2} holds index 2, added first): 2 removed up, then 1 removed
  // down from 0. Assembly: 1 onto 0 from below, then 2 from above: one workpiece, chain
  // (below, above): 1 turn, depth 2, no subassembly step.
  g.add_arc(0, p2, p01, Motion::translation({0, 0, 1}));
  g.add_arc(p01, p1, p0, Motion::translation({0, 0, -1}));
  // Tree B: {1, 2} removed sideways (+x) from 0, then 1 removed up from 2. Assembly: 1 onto 2
  // from above (a workpiece of its own), then {1, 2} onto 0 from the right (level): 0 turns,
  // depth 2, no subassembly step ({0} is one part). B wins on turns.
  g.add_arc(0, p12, p0, Motion::translation({1, 0, 0}));
  g.add_arc(p12, p1, p2, Motion::translation({0, 0, 1}));
  const ChosenTree file = choose_tree(g, SequencePreference::file_order, UpAxis::plus_z);
  EXPECT_EQ(file.arcs[0], 0);
  EXPECT_EQ(file.cost, (SequenceCost{1, 0, 2}));
  const ChosenTree best = choose_tree(g, SequencePreference::reorientations, UpAxis::plus_z);
  EXPECT_EQ(best.arcs[0], 2);
  EXPECT_EQ(best.arcs[static_cast<std::size_t>(p12)], 3);
  EXPECT_EQ(best.cost, (SequenceCost{0, 0, 2}));
  // With +x up, tree A's steps are both level (0 turns) and tree B's join comes from above and
  // its {1,2} step is level: 0 turns too. The tie goes to tree A (its last state is "none",
  // the first state in Hemisphere's order, and its arc is the file-order one).
  const ChosenTree x_up = choose_tree(g, SequencePreference::reorientations, UpAxis::plus_x);
  EXPECT_EQ(x_up.arcs[0], 0);
  EXPECT_EQ(x_up.cost, (SequenceCost{0, 0, 2}));
  check_against_brute_force(g, {UpAxis::plus_z, UpAxis::plus_x, UpAxis::minus_y}, "three parts");
}

// Four parts in a row on a base 0, each added from above: a chain of depth 3, or two pairs
// {0,1} and {2,3} joined (depth 2, one subassembly step: both sides two parts).
TEST(SequenceChoice, DepthAgainstSubassemblies) {
  AndOrGraph g(PartSet::all(4));
  std::vector<int> p;
  for (int i = 0; i < 4; ++i) p.push_back(g.add_node(PartSet::of(4, {i})));
  const Motion up = Motion::translation({0, 0, 1});
  const int p012 = g.add_node(PartSet::of(4, {0, 1, 2})), p01 = g.add_node(PartSet::of(4, {0, 1}));
  const int p23 = g.add_node(PartSet::of(4, {2, 3}));
  g.add_arc(0, p[3], p012, up);  // chain: 3, then 2, then 1 off 0
  g.add_arc(p012, p[2], p01, up);
  g.add_arc(p01, p[1], p[0], up);
  g.add_arc(0, p23, p01, up);  // pairs: {2,3} off {0,1}, each pair split
  g.add_arc(p23, p[3], p[2], up);
  // reorientations: no turns either way; fewer subassembly steps: the chain (0 vs 1), depth 3.
  const ChosenTree r = choose_tree(g, SequencePreference::reorientations, UpAxis::plus_z);
  EXPECT_EQ(r.cost, (SequenceCost{0, 0, 3}));
  EXPECT_EQ(r.arcs[0], 0);
  // depth: the pairs, depth 2, one subassembly step.
  const ChosenTree d = choose_tree(g, SequencePreference::depth, UpAxis::plus_z);
  EXPECT_EQ(d.cost, (SequenceCost{0, 1, 2}));
  EXPECT_EQ(d.arcs[0], 3);
  check_against_brute_force(g, {UpAxis::plus_z}, "four parts");
}

// One tree: {3,4} removed up from {0,1,2}, which comes apart as a chain upwards; 4 leaves 3
// downwards. In assembly order: 1, 2 from above onto 0; 4 from below onto 3 (a workpiece of its
// own, made separately); {3,4} from above. The main workpiece's chain is above, above, above,
// {3,4}'s is below: no turn (counted along the one linear sequence it would be two). One
// subassembly step (two parts onto three), depth 3.
TEST(SequenceChoice, SeparateWorkpiecesDoNotTurnEachOther) {
  AndOrGraph g(PartSet::all(5));
  std::vector<int> p;
  for (int i = 0; i < 5; ++i) p.push_back(g.add_node(PartSet::of(5, {i})));
  const int p012 = g.add_node(PartSet::of(5, {0, 1, 2})), p01 = g.add_node(PartSet::of(5, {0, 1}));
  const int p34 = g.add_node(PartSet::of(5, {3, 4}));
  g.add_arc(0, p34, p012, Motion::translation({0, 0, 1}));
  g.add_arc(p012, p[2], p01, Motion::translation({0, 0, 1}));
  g.add_arc(p01, p[1], p[0], Motion::translation({0, 0, 1}));
  g.add_arc(p34, p[4], p[3], Motion::translation({0, 0, -1}));
  const ChosenTree r = choose_tree(g, SequencePreference::reorientations, UpAxis::plus_z);
  EXPECT_EQ(r.cost, (SequenceCost{0, 1, 3}));
  check_against_brute_force(g, {UpAxis::plus_z, UpAxis::minus_z, UpAxis::plus_x}, "five parts");
}

TEST(SequenceChoice, NoTreeNoChoiceAndNamesRoundTrip) {
  AndOrGraph g(PartSet::all(2));
  for (SequencePreference p : {SequencePreference::reorientations, SequencePreference::depth,
                               SequencePreference::file_order}) {
    EXPECT_FALSE(choose_tree(g, p, UpAxis::plus_z).found);
    EXPECT_EQ(parse_sequence_preference(to_string(p)), p);
  }
  EXPECT_THROW((void)parse_sequence_preference("fewest"), Error);
  // A single part is a tree of no steps.
  AndOrGraph one(PartSet::all(1));
  const ChosenTree t = choose_tree(one, SequencePreference::depth, UpAxis::plus_z);
  EXPECT_TRUE(t.found);
  EXPECT_EQ(t.cost, (SequenceCost{0, 0, 0}));
}

TEST(SequenceChoice, HemispheresOfEachMotionType) {
  const Vec3 up(0, 0, 1);
  EXPECT_EQ(approach_hemisphere(Motion::translation({0, 0.6, 0.8}), up), Hemisphere::above);
  EXPECT_EQ(approach_hemisphere(Motion::translation({1, 0, 0}), up), Hemisphere::level);
  EXPECT_EQ(approach_hemisphere(Motion::translation({1, 0, -1e-2}), up), Hemisphere::below);
  EXPECT_EQ(approach_hemisphere(Motion::translation({1, 0, -1e-5}), up), Hemisphere::level);
  EXPECT_EQ(approach_hemisphere(Motion::twist({0, 0, 0}, {0, 0, -1}, 1.0), up), Hemisphere::below);
  EXPECT_EQ(approach_hemisphere(Motion::unspecified(), up), Hemisphere::level);
}

// ---- the bundled examples ----

Motion motion_of(const nlohmann::json& m) {
  auto v = [](const nlohmann::json& a) {
    return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  };
  const std::string type = m["type"];
  if (type == "translation") return Motion::translation(v(m["direction"]));
  if (type == "twist") return Motion::twist(v(m["axis_point"]), v(m["axis"]), m["pitch"]);
  if (type == "rotation")
    return Motion::rotation(v(m["axis_point"]), v(m["axis"]), m["angle"], v(m["exit"]));
  return Motion::unspecified();
}

TEST(SequenceChoice, EveryBundledExampleUpTo1e5TreesMatchesTheBruteForce) {
  std::size_t graphs = 0, trees = 0;
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(GRASP_TEST_DATA_DIR) / "plan-fixtures")) {
    std::ifstream in(e.path());
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j["graph"].contains("nodes")) continue;  // stored as a digest: > 1e5 trees
    if (std::stod(j["counts"]["trees"].get<std::string>()) > 1e5) continue;
    const auto& nodes = j["graph"]["nodes"];
    const int universe = static_cast<int>(j["parts"].size());
    auto set = [universe](const nlohmann::json& list) {
      PartSet s(universe);
      for (int i : list) s.insert(i);
      return s;
    };
    AndOrGraph g(set(nodes[0]));
    for (const auto& n : nodes) g.add_node(set(n));
    for (const auto& a : j["graph"]["arcs"])
      g.add_arc(a["node"], g.find(set(a["moving"])), g.find(set(a["still"])),
                motion_of(a["motion"]));
    // Fixed groups are leaves of several parts: none in these examples, so a node of several
    // parts without arcs is a dead end, as in the planner's graph.
    check_against_brute_force(g, {UpAxis::plus_z, UpAxis::plus_y, UpAxis::minus_x},
                              e.path().filename().string(), &trees);
    ++graphs;
  }
  // The full graphs of blocks (32 trees), crate.grasp.json (2), crate.step (6), simple (2 and
  // 2), model-engine-12 (3980, twice) and transmission-11 (9296, twice), and the 21 --graph one
  // graphs (one tree each).
  EXPECT_EQ(graphs, 9U + 21U);
  EXPECT_EQ(trees, 32U + 2 + 6 + 2 + 2 + 2 * 3980 + 2 * 9296 + 21);
}

// ---- random AND/OR graphs ----

// A random graph over `parts` parts: each node reached gets up to three random splits (random
// proper subsets), some nodes none (dead ends), some two-part leaves marked as units; motions
// along random axes, oblique directions, twists, paths. Graphs of more than 1e5 trees are
// skipped by the caller.
AndOrGraph random_graph(std::mt19937& rng, int parts) {
  AndOrGraph g(PartSet::all(parts));
  auto uniform = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto motion = [&]() {
    const int k = uniform(0, 9);
    const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    if (k < 6) return Motion::translation(axes[k]);
    if (k == 6) return Motion::translation({0.6, 0, uniform(0, 1) ? 0.8 : -0.8});
    if (k == 7) return Motion::twist({0, 0, 0}, axes[uniform(0, 5)], 1.0);
    if (k == 8) return Motion::unspecified();
    return Motion::translation({0.3, -0.4, 0.0});
  };
  for (int i = 0; i < g.node_count(); ++i) {
    const PartSet node = g.node(i);
    if (node.size() == 1) continue;
    if (node.size() == 2 && uniform(0, 9) == 0) {
      g.mark_unit(i);
      continue;
    }
    if (i > 0 && uniform(0, 7) == 0) continue;  // a dead end
    const std::vector<int> m = node.members();
    const int splits = uniform(1, 3);
    for (int s = 0; s < splits; ++s) {
      PartSet a(parts), b(parts);
      for (int x : m) (uniform(0, 1) ? a : b).insert(x);
      if (a.empty() || b.empty()) continue;
      const int ia = g.add_node(a), ib = g.add_node(b);
      bool dup = false;
      for (int arc : g.arcs_of(i)) dup = dup || (g.arc(arc).moving == ia && g.arc(arc).still == ib);
      if (!dup) g.add_arc(i, ia, ib, motion());
    }
  }
  return g;
}

TEST(SequenceChoice, RandomGraphsMatchTheBruteForce) {
  std::mt19937 rng(20261215);
  int checked = 0, with_trees = 0;
  for (int round = 0; round < 400; ++round) {
    const int parts = 3 + round % 6;
    const AndOrGraph g = random_graph(rng, parts);
    if (g.tree_count() > 100000) continue;
    if (g.tree_count() > 0) ++with_trees;
    check_against_brute_force(g, {UpAxis::plus_z, UpAxis::minus_y},
                              "random graph " + std::to_string(round));
    ++checked;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(with_trees, 100);
}

}  // namespace
}  // namespace grasp
