#include "grasp/plan/and_or_graph.h"

#include <gtest/gtest.h>

#include <string>

#include "grasp/model/error.h"

namespace grasp {
namespace {

TEST(AndOrGraph, NodesAreMemoisedAndArcsChecked) {
  AndOrGraph g(PartSet::all(3));
  EXPECT_EQ(g.node_count(), 1);
  EXPECT_EQ(g.find(PartSet::all(3)), 0);
  const int a = g.add_node(PartSet::of(3, {0}));
  EXPECT_EQ(g.add_node(PartSet::of(3, {0})), a);
  EXPECT_EQ(g.find(PartSet::of(3, {1})), -1);
  const int bc = g.add_node(PartSet::of(3, {1, 2}));
  EXPECT_EQ(g.node_count(), 3);
  EXPECT_THROW(g.add_node(PartSet(3)), Error);
  EXPECT_THROW(g.add_node(PartSet::all(4)), Error);
  const int b = g.add_node(PartSet::of(3, {1}));
  EXPECT_THROW(g.add_arc(0, a, b, Motion{}), Error);   // does not cover the parent
  EXPECT_THROW(g.add_arc(0, a, 0, Motion{}), Error);   // overlaps
  EXPECT_THROW(g.add_arc(0, a, 17, Motion{}), Error);  // no such node
  EXPECT_EQ(g.add_arc(0, bc, a, Motion::translation({0, 0, 2})), 0);
  EXPECT_EQ(g.arc(0).motion.direction, Vec3(0, 0, 1));
  EXPECT_EQ(g.arcs_of(0), std::vector<int>{0});
}

TEST(AndOrGraph, TreeCountOfTheCrateLikeExample) {
  // Three parts: root splits as {0}|{1,2} or {2}|{0,1}; both pairs split once more.
  // AND-trees: 1·1 + 1·1 = 2. A node without arcs adds no trees.
  AndOrGraph g(PartSet::all(3));
  const int p0 = g.add_node(PartSet::of(3, {0})), p1 = g.add_node(PartSet::of(3, {1})),
            p2 = g.add_node(PartSet::of(3, {2}));
  const int p12 = g.add_node(PartSet::of(3, {1, 2})), p01 = g.add_node(PartSet::of(3, {0, 1}));
  g.add_arc(0, p0, p12, Motion{});
  EXPECT_EQ(g.tree_count(), 0);  // {1,2} is not yet split
  g.add_arc(p12, p1, p2, Motion{});
  EXPECT_EQ(g.tree_count_string(), "1");
  g.add_arc(0, p2, p01, Motion{});
  EXPECT_EQ(g.tree_count(), 1);
  g.add_arc(p01, p1, p0, Motion{});
  EXPECT_EQ(g.tree_count_string(), "2");
  EXPECT_EQ(g.tree_count(p12), 1);
  EXPECT_EQ(g.tree_count(p0), 1);
}

TEST(AndOrGraph, TreeCountIsExactBeyondSixtyFourBits) {
  // A chain {0..i} → ({0..i−1}, {i}) with 10 parallel arcs (ten motions) at each of the 29
  // splits of 30 parts: 10^29 trees, more than 2^64 ≈ 1.8·10^19.
  const int n = 30;
  AndOrGraph g(PartSet::all(n));
  PartSet prefix = PartSet::all(n);
  int node = 0;
  for (int i = n - 1; i >= 1; --i) {
    PartSet rest = prefix;
    rest.erase(i);
    const int r = g.add_node(rest), single = g.add_node(PartSet::of(n, {i}));
    for (int k = 0; k < 10; ++k) g.add_arc(node, single, r, Motion::translation({1, 0, 0}));
    prefix = rest;
    node = r;
  }
  EXPECT_EQ(g.tree_count_string(), "1" + std::string(29, '0'));
  EXPECT_EQ(g.arc_count(), 290);
}

}  // namespace
}  // namespace grasp
