// The translational non-directional blocking graph (thesis §4.2.2–4.2.3) against oracles that
// share no arrangement code with it: exact rational signs (GMP) of the circle normals at a
// direction, and the DBG read off the constraints at that direction one by one.
//   - the exact predicates against rational arithmetic on near-degenerate triples;
//   - hand-derived arrangements: the three coordinate circles (the octahedron: 6 vertices, 12
//     edges, 8 faces), no circle, one circle (a block on a slab);
//   - every visited cell: its kind matches its sign vector, its DBG is the one its signs give,
//     and every face, edge and vertex is visited (distinct sign vectors = the Euler counts);
//   - 10⁴ random directions per arrangement (faces), and directions exactly on a circle (edges)
//     and at two circles' crossing (vertices), given symbolically and signed exactly: the DBG
//     of the cell with those signs equals the direct DBG;
//   - merging within the angular tolerance, and snapping of a faceted peg's near-common vertex.
#include <gtest/gtest.h>
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "grasp/blocking/ndbg.h"
#include "support/reduced.h"

namespace grasp {
namespace {

constexpr int kArrangements = test::kReduced ? 12 : 60;
constexpr int kDirections = test::kReduced ? 2000 : 10000;

mpq_class q(double x) { return mpq_class(x); }

int exact_sign(const mpq_class& x) { return sgn(x); }

int exact_det(const Vec3& a, const Vec3& b, const Vec3& c) {
  const mpq_class m0 = q(b[1]) * q(c[2]) - q(b[2]) * q(c[1]);
  const mpq_class m1 = q(b[2]) * q(c[0]) - q(b[0]) * q(c[2]);
  const mpq_class m2 = q(b[0]) * q(c[1]) - q(b[1]) * q(c[0]);
  return exact_sign(q(a[0]) * m0 + q(a[1]) * m1 + q(a[2]) * m2);
}

int exact_dot(const Vec3& a, const Vec3& b) {
  return exact_sign(q(a[0]) * q(b[0]) + q(a[1]) * q(b[1]) + q(a[2]) * q(b[2]));
}

TEST(NdbgPredicates, MatchExactRationalArithmetic) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> small(-3, 3);
  int zeros = 0;
  for (int t = 0; t < 20000; ++t) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    Vec3 c;
    switch (t % 4) {
      case 0:  // exactly dependent in rationals when the combination is exact in doubles
        c = 0.5 * a + 0.25 * b;
        break;
      case 1:  // dependent up to rounding
        c = 0.3 * a - 1.7 * b;
        break;
      case 2:  // integer vectors, often dependent
        c = Vec3(small(rng), small(rng), small(rng));
        break;
      default:
        c = Vec3(u(rng), u(rng), u(rng));
    }
    const Vec3 ai = t % 4 == 2 ? Vec3(small(rng), small(rng), small(rng)) : a;
    const Vec3 bi = t % 4 == 2 ? Vec3(small(rng), small(rng), small(rng)) : b;
    const int want = exact_det(ai, bi, c);
    zeros += want == 0;
    ASSERT_EQ(orientation(ai, bi, c), want) << t;
    const Vec3 p = t % 2 == 0 ? Vec3(c[1], -c[0], 0.0) : c;  // p ⊥ c exactly when even
    ASSERT_EQ(dot_sign(p, c), exact_dot(p, c)) << t;
  }
  EXPECT_GT(zeros, 2000);  // the degenerate cases were exercised
}

// The DBG as per-arc weights: from explicit signs of the circles (the NDBG's merge map).
std::vector<int> weights_from_signs(const TranslationNdbg& ndbg, const std::vector<int>& signs) {
  BlockingGraph probe(ndbg.parts(), ndbg.arcs());
  std::vector<int> w(static_cast<std::size_t>(probe.arc_ids()), 0);
  for (std::size_t i = 0; i < ndbg.constraints().size(); ++i) {
    const int c = ndbg.circle_of(static_cast<int>(i));
    if (c < 0) continue;
    if (ndbg.sign_of(static_cast<int>(i)) * signs[static_cast<std::size_t>(c)] < 0) {
      const DirectionalConstraint& dc = ndbg.constraints()[i];
      ++w[static_cast<std::size_t>(probe.find(dc.moving, dc.still))];
    }
  }
  return w;
}

std::vector<int> weights_of(const BlockingGraph& g) {
  std::vector<int> w;
  for (int id = 0; id < g.arc_ids(); ++id) w.push_back(g.weight(id));
  return w;
}

struct Visited {
  std::map<std::vector<int>, std::vector<int>> dbg_of;  // sign vector → weights
  std::set<std::vector<int>> faces, edges, vertices;
  std::int64_t face_visits = 0, edge_visits = 0, vertex_visits = 0;
};

Visited visit_all(TranslationNdbg& ndbg) {
  Visited v;
  ndbg.traverse([&](const NdbgCell& cell, const BlockingGraph& g) {
    std::vector<int> signs(cell.signs->begin(), cell.signs->end());
    const auto zeros = std::count(signs.begin(), signs.end(), 0);
    switch (cell.kind) {
      case NdbgCellKind::face:
        EXPECT_EQ(zeros, 0);
        v.faces.insert(signs);
        ++v.face_visits;
        break;
      case NdbgCellKind::edge:
        EXPECT_EQ(zeros, 1);
        v.edges.insert(signs);
        ++v.edge_visits;
        break;
      case NdbgCellKind::vertex:
        EXPECT_GE(zeros, 2);
        v.vertices.insert(signs);
        ++v.vertex_visits;
        break;
    }
    const std::vector<int> w = weights_of(g);
    EXPECT_EQ(w, weights_from_signs(ndbg, signs)) << "the crossing rules drifted";
    v.dbg_of[signs] = w;
    return true;
  });
  return v;
}

// Random parts and links, constraints in complementary pairs with normals drawn from a small
// pool (so circles coincide and three or more meet at a point) or at random.
struct Instance {
  int parts = 0;
  std::vector<std::pair<int, int>> arcs;
  std::vector<DirectionalConstraint> constraints;
};

Instance random_instance(std::mt19937& rng, int pool_size) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> coord(-2, 2);
  Instance in;
  in.parts = 2 + static_cast<int>(rng() % 5);
  std::vector<Vec3> pool;
  while (static_cast<int>(pool.size()) < pool_size) {
    Vec3 n = rng() % 3 == 0 ? Vec3(u(rng), u(rng), u(rng))
                            : Vec3(coord(rng), coord(rng), coord(rng));
    if (n.norm() > 0.1) pool.push_back(n);
  }
  for (int a = 0; a < in.parts; ++a)
    for (int b = a + 1; b < in.parts; ++b) {
      if (rng() % 3 == 0 && b != a + 1) continue;  // keep the chain, drop some others
      in.arcs.emplace_back(a, b);
      in.arcs.emplace_back(b, a);
      const int count = 1 + static_cast<int>(rng() % 4);
      for (int c = 0; c < count; ++c) {
        const Vec3 n = pool[rng() % pool.size()];
        in.constraints.push_back({a, b, n});
        in.constraints.push_back({b, a, -n});
      }
    }
  return in;
}

std::vector<int> exact_signs_at(const TranslationNdbg& ndbg, const Vec3& d) {
  std::vector<int> s;
  for (int c = 0; c < ndbg.circles(); ++c) s.push_back(exact_dot(ndbg.circle_normal(c), d));
  return s;
}

// The direct DBG at d from the raw constraints, or nothing when a raw normal is so close to
// perpendicular to d that merging could decide either way.
std::optional<std::vector<int>> direct_dbg(const Instance& in, const Vec3& d) {
  BlockingGraph probe(in.parts, in.arcs);
  std::vector<int> w(static_cast<std::size_t>(probe.arc_ids()), 0);
  for (const DirectionalConstraint& c : in.constraints) {
    const double x = c.normal.normalized().dot(d.normalized());
    if (std::abs(x) < 1e-9) return std::nullopt;
    if (x < 0) ++w[static_cast<std::size_t>(probe.find(c.moving, c.still))];
  }
  return w;
}

TEST(Ndbg, ThreeCoordinateCirclesMakeAnOctahedron) {
  // Two cubes side by side along x, a third on top of the first: normals ±x, ±z; and a fourth
  // cube behind the first along y.
  std::vector<DirectionalConstraint> cs = {{1, 0, {1, 0, 0}},  {0, 1, {-1, 0, 0}},
                                           {2, 0, {0, 0, 1}},  {0, 2, {0, 0, -1}},
                                           {3, 0, {0, 1, 0}},  {0, 3, {0, -1, 0}}};
  TranslationNdbg ndbg(4, {{0, 1}, {1, 0}, {0, 2}, {2, 0}, {0, 3}, {3, 0}}, cs);
  EXPECT_EQ(ndbg.stats().circles, 3);
  EXPECT_EQ(ndbg.stats().vertices, 6);
  EXPECT_EQ(ndbg.stats().edges, 12);
  EXPECT_EQ(ndbg.stats().faces, 8);
  const Visited v = visit_all(ndbg);
  EXPECT_EQ(v.vertices.size(), 6u);
  EXPECT_EQ(v.edges.size(), 12u);
  EXPECT_EQ(v.faces.size(), 8u);
  // At the vertex +z every contact slides or breaks except the cube on top, which cube 0
  // (moving up) pushes: only arc 0 → 2.
  const std::vector<int> at_up = v.dbg_of.at(exact_signs_at(ndbg, {0, 0, 1}));
  BlockingGraph probe(4, ndbg.arcs());
  for (int id = 0; id < probe.arc_ids(); ++id)
    EXPECT_EQ(at_up[static_cast<std::size_t>(id)], probe.arc(id) == std::make_pair(0, 2) ? 1 : 0);
}

TEST(Ndbg, NoCircleAndOneCircle) {
  TranslationNdbg none(2, {{0, 1}, {1, 0}}, std::vector<DirectionalConstraint>{});
  int cells = 0;
  none.traverse([&](const NdbgCell& c, const BlockingGraph& g) {
    ++cells;
    EXPECT_EQ(c.kind, NdbgCellKind::face);
    EXPECT_EQ(g.present_arcs(), 0);
    return true;
  });
  EXPECT_EQ(cells, 1);
  // A cube (1) on a slab (0), contact normals ±z only: all circles one; the cube is free along
  // the whole closed edge (sliding) and the upper face, the slab along the edge and below.
  TranslationNdbg slab(2, {{0, 1}, {1, 0}},
                       {{1, 0, {0, 0, 1}}, {1, 0, {0, 0, 2}}, {0, 1, {0, 0, -1}}});
  EXPECT_EQ(slab.stats().circles, 1);
  EXPECT_EQ(slab.stats().vertices, 0);
  EXPECT_EQ(slab.stats().edges, 1);
  EXPECT_EQ(slab.stats().faces, 2);
  std::map<int, std::pair<int, int>> weights;  // sign of z → (w(1→0), w(0→1))
  slab.traverse([&](const NdbgCell& c, const BlockingGraph& g) {
    const int z = (*c.signs)[0];
    weights[z] = {g.weight(g.find(1, 0)), g.weight(g.find(0, 1))};
    return true;
  });
  EXPECT_EQ(weights.at(0), std::make_pair(0, 0));
  EXPECT_EQ(weights.at(1), std::make_pair(0, 1));   // moving up: the slab is held by the cube
  EXPECT_EQ(weights.at(-1), std::make_pair(2, 0));  // moving down: both cube constraints
}

TEST(Ndbg, EveryCellIsVisitedWithItsDirectDbg) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1, 1);
  int faces_checked = 0, edges_checked = 0, vertices_checked = 0;
  for (int t = 0; t < kArrangements; ++t) {
    const Instance in = random_instance(rng, 3 + t % 9);
    TranslationNdbg ndbg(in.parts, in.arcs, in.constraints);
    const Visited v = visit_all(ndbg);
    // Distinct faces and edges have distinct sign vectors; two antipodal vertices share theirs
    // (all zeros) when every circle passes through both. Each vertex and edge is visited once,
    // each face once from each of its edges.
    ASSERT_EQ(static_cast<std::int64_t>(v.faces.size()), ndbg.stats().faces) << t;
    ASSERT_EQ(static_cast<std::int64_t>(v.edges.size()), ndbg.stats().edges) << t;
    ASSERT_EQ(v.vertex_visits, ndbg.stats().vertices) << t;
    ASSERT_EQ(v.edge_visits, ndbg.stats().edges) << t;
    if (ndbg.circles() > 1) {
      ASSERT_EQ(v.face_visits, 2 * ndbg.stats().edges) << t;
    }
    const bool one_axis = v.vertices.size() == 1 && ndbg.stats().vertices == 2;
    if (!one_axis) {
      ASSERT_EQ(static_cast<std::int64_t>(v.vertices.size()), ndbg.stats().vertices) << t;
    }
    // Faces: random directions.
    for (int r = 0; r < kDirections; ++r) {
      const Vec3 d(u(rng), u(rng), u(rng));
      if (d.norm() < 1e-3) continue;
      const std::optional<std::vector<int>> want = direct_dbg(in, d);
      if (!want) continue;
      const auto it = v.dbg_of.find(exact_signs_at(ndbg, d));
      ASSERT_NE(it, v.dbg_of.end()) << "no cell holds a random direction";
      ASSERT_EQ(it->second, *want) << t << ": " << d.transpose();
      ++faces_checked;
    }
    // Edges and vertices: directions given as exact cross products of the circle normals.
    const int k = ndbg.circles();
    for (int a = 0; a < k; ++a) {
      const Vec3& na = ndbg.circle_normal(a);
      for (int r = 0; r < 20; ++r) {
        const Vec3 w(u(rng), u(rng), u(rng));
        std::vector<int> s;  // signs at na × w, exactly: n_c·(na × w) = det[n_c, na, w]
        for (int c = 0; c < k; ++c) s.push_back(exact_det(ndbg.circle_normal(c), na, w));
        if (std::count(s.begin(), s.end(), 0) != 1) continue;
        const auto it = v.dbg_of.find(s);
        ASSERT_NE(it, v.dbg_of.end()) << "an edge direction is in no cell";
        EXPECT_EQ(it->second, weights_from_signs(ndbg, s));
        ++edges_checked;
      }
      for (int b = a + 1; b < k; ++b)
        for (int sign : {1, -1}) {
          std::vector<int> s;
          for (int c = 0; c < k; ++c)
            s.push_back(sign * exact_det(ndbg.circle_normal(c), na, ndbg.circle_normal(b)));
          const auto it = v.dbg_of.find(s);
          ASSERT_NE(it, v.dbg_of.end()) << "a crossing of two circles is in no cell";
          EXPECT_EQ(it->second, weights_from_signs(ndbg, s));
          ++vertices_checked;
        }
    }
  }
  EXPECT_GE(faces_checked, kArrangements * kDirections / 2);
  EXPECT_GT(edges_checked, 100);
  EXPECT_GT(vertices_checked, 100);
}

TEST(Ndbg, NormalsWithinTheToleranceShareACircle) {
  const double tau = kAngularTolerance;
  const Vec3 z(0, 0, 1);
  const Vec3 near(std::sin(0.5 * tau), 0, std::cos(0.5 * tau));
  const Vec3 far(std::sin(2 * tau), 0, std::cos(2 * tau));
  TranslationNdbg ndbg(2, {{0, 1}, {1, 0}},
                       {{0, 1, z}, {0, 1, near}, {1, 0, -near}, {1, 0, far}, {0, 1, {0, 0, 0}}});
  EXPECT_EQ(ndbg.circles(), 2);
  EXPECT_EQ(ndbg.circle_of(1), 0);
  EXPECT_EQ(ndbg.circle_of(2), 0);
  EXPECT_EQ(ndbg.sign_of(2), -1);
  EXPECT_EQ(ndbg.circle_of(3), 1);
  EXPECT_EQ(ndbg.circle_of(4), -1);  // a zero normal constrains nothing
}

// A pentagonal peg (1) in a pentagonal hole (0): the five wall normals lean 1e-7 out of the
// plane perpendicular to the axis, so that the exact cone of the peg is a point while the
// designer meant a sliding fit. (A hexagon would not do: its opposite walls are within the
// tolerance of opposite and merge into one circle, which already undoes the lean.)
TEST(Ndbg, SnappingFreesAFacetedPegAlongItsAxis) {
  // Wall i: unit u_i at 72°·i in the plane, normal −u_i + ε_i z. Near +z, d = (p, 1), the peg
  // needs u_i·p ≤ ε_i for all i; as 1.618·u_0 + u_2 + u_3 = 0, that needs 1.618·ε_0 + ε_2 + ε_3
  // ≥ 0, false for ε_0 = −1e-7, ε_2 = ε_3 = 0. Near −z it needs u_i·p ≤ −ε_i, and
  // u_1 + u_4 + 0.382·(u_2 + u_3) = 0 asks ε_1 + ε_4 + 0.382·(ε_2 + ε_3) ≤ 0, false for
  // ε_1 = ε_4 = 1e-7. Away from ±z the walls, which span the plane positively, block.
  const double eps[5] = {-1e-7, 1e-7, 0.0, 0.0, 1e-7};
  std::vector<DirectionalConstraint> cs;
  for (int i = 0; i < 5; ++i) {
    const double a = i * 2 * M_PI / 5;
    const Vec3 n(-std::cos(a), -std::sin(a), eps[i]);
    cs.push_back({1, 0, n});
    cs.push_back({0, 1, -n});
  }
  const auto peg_free_somewhere = [&](double snap) {
    NdbgOptions o;
    o.snap_angle = snap;
    TranslationNdbg ndbg(2, {{0, 1}, {1, 0}}, cs, o);
    bool free = false;
    ndbg.traverse(
        [&](const NdbgCell&, const BlockingGraph& g) {
          free = free || !g.present(g.find(1, 0)) || !g.present(g.find(0, 1));
          return true;
        },
        snap > 0);
    return free;
  };
  EXPECT_FALSE(peg_free_somewhere(0.0));
  EXPECT_TRUE(peg_free_somewhere(2 * kAngularTolerance));
}

}  // namespace
}  // namespace grasp
