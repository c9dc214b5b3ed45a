// The extended NDBG (thesis ch. 5) against expectations derived by hand from the geometry and
// against brute-force oracles that share no code with the arrangement.
#include "grasp/extended/extended_ndbg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "support/reduced.h"
#include "support/solids.h"

namespace grasp {
namespace {

using test::make_box;

ConvexPiece box_piece(int part, const Vec3& lo, const Vec3& hi) {
  return convex_piece(part, make_box("b", lo, hi).mesh);
}

struct Weights {
  const ExtendedNdbg& ndbg;
  const std::vector<int>& w;
  int operator()(int i, int j) const {
    const int id = ndbg.arc_id(i, j);
    return id < 0 ? 0 : w[static_cast<std::size_t>(id)];
  }
};

// Fig. 5.1: four unit cubes along the x axis, one unit apart: cube k spans x in [2k, 2k + 1].
// Pair (i, j) collides along d exactly when the ray t·d meets the open box of differences
// (2(j − i) − 1, 2(j − i) + 1) × (−1, 1)²: a cone about ±x of half-width 1 / (2|j − i| − 1) in
// y/x and z/x.
std::vector<ConvexPiece> four_cubes(const std::vector<int>& part_of) {
  std::vector<ConvexPiece> pieces;
  for (int k = 0; k < 4; ++k)
    pieces.push_back(
        box_piece(part_of[static_cast<std::size_t>(k)], {2.0 * k, 0, 0}, {2.0 * k + 1, 1, 1}));
  return pieces;
}

TEST(ExtendedNdbg, FourCubesOfFigure51) {
  ExtendedNdbg ndbg(4, four_cubes({0, 1, 2, 3}), {});
  EXPECT_EQ(ndbg.stats().piece_pairs, 6);
  EXPECT_EQ(ndbg.stats().regions, 12);  // the thesis' "12 polygons"
  EXPECT_EQ(ndbg.stats().whole_regions, 0);
  // In R(1,4) (fig. 5.3a): every arc i → j, i < j, of weight 1, none backwards: cube 4 is free.
  // Along (1, 0.3, 0): y/x = 0.3 is inside the cones of |j − i| = 1 (1) and 2 (1/3), outside
  // that of 3 (1/5). Along +z nothing collides; along −x all arcs turn round.
  const std::vector<Vec3> dirs = {{1, 0.01, 0.02}, {1, 0.3, 0}, {0, 0, 1}, {-1, -0.02, 0.01}};
  const auto w = ndbg.weights_at(dirs);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i == j) continue;
      const std::string at = std::to_string(i) + " -> " + std::to_string(j);
      EXPECT_EQ((Weights{ndbg, w[0]}(i, j)), i < j ? 1 : 0) << at;
      EXPECT_EQ((Weights{ndbg, w[1]}(i, j)), i < j && j - i <= 2 ? 1 : 0) << at;
      EXPECT_EQ((Weights{ndbg, w[2]}(i, j)), 0) << at;
      EXPECT_EQ((Weights{ndbg, w[3]}(i, j)), i > j ? 1 : 0) << at;
    }
  }
  EXPECT_TRUE(ndbg.separates(PartSet::of(4, {3}), {1, 0.01, 0.02}));
  EXPECT_FALSE(ndbg.separates(PartSet::of(4, {2}), {1, 0.01, 0.02}));
  EXPECT_TRUE(ndbg.separates(PartSet::of(4, {2, 3}), {1, 0.01, 0.02}));
}

TEST(ExtendedNdbg, FourCubesWithTheSecondAndFourthOnePart) {
  // Fig. 5.3b: cubes 2 and 4 are one part (1 here); in R(1,4) the arcs 0 → 1 (two piece pairs),
  // 0 → 2, 1 → 2 (cube 2 into 3) and 2 → 1 (cube 3 into 4): parts 1 and 2 are one strong
  // component and leave together.
  ExtendedNdbg ndbg(3, four_cubes({0, 1, 2, 1}), {});
  const auto w = ndbg.weights_at({{1, 0.01, 0.02}});
  const Weights at{ndbg, w[0]};
  EXPECT_EQ(at(0, 1), 2);
  EXPECT_EQ(at(0, 2), 1);
  EXPECT_EQ(at(1, 2), 1);
  EXPECT_EQ(at(2, 1), 1);
  EXPECT_EQ(at(1, 0), 0);
  EXPECT_EQ(at(2, 0), 0);
  EXPECT_FALSE(ndbg.separates(PartSet::of(3, {1}), {1, 0.01, 0.02}));
  EXPECT_TRUE(ndbg.separates(PartSet::of(3, {1, 2}), {1, 0.01, 0.02}));
}

TEST(ExtendedNdbg, TraversalVisitsEveryCellOnceAndEndsAtZero) {
  ExtendedNdbg ndbg(4, four_cubes({0, 1, 2, 3}), {});
  std::int64_t v = 0, e = 0, f = 0;
  ndbg.traverse([&](const ExtendedCell& cell, const BlockingGraph&) {
    (cell.kind == NdbgCellKind::vertex ? v : cell.kind == NdbgCellKind::edge ? e : f) += 1;
    return true;
  });
  EXPECT_EQ(v, ndbg.stats().vertices);
  EXPECT_EQ(e, ndbg.stats().edges);
  EXPECT_EQ(f, ndbg.stats().faces);
  EXPECT_GE(v - e + f, 2);  // Euler on the sphere: 1 + the number of connected components
}

// ---------------------------------------------------------------------------------------------
// Random box assemblies against oracles without arrangement code.

struct BoxAssembly {
  std::vector<Vec3> lo, hi;
  std::vector<int> part;  // of each box
  int parts = 0;
};

// k disjoint axis-aligned boxes with integer corners in [0, 12)³ (every pair at least one unit
// apart along some axis), linked at random into n parts as in Table 5.1.
BoxAssembly random_boxes(std::mt19937& rng, int k, int n) {
  BoxAssembly a;
  a.parts = n;
  std::uniform_int_distribution<int> corner(0, 10), size(1, 3), which(0, n - 1);
  while (static_cast<int>(a.lo.size()) < k) {
    Vec3 lo(corner(rng), corner(rng), corner(rng));
    Vec3 hi = lo + Vec3(size(rng), size(rng), size(rng));
    bool apart = true;
    for (std::size_t b = 0; b < a.lo.size() && apart; ++b) {
      bool separated = false;
      for (int c = 0; c < 3; ++c)
        if (hi[c] + 1 <= a.lo[b][c] || a.hi[b][c] + 1 <= lo[c]) separated = true;
      apart = separated;
    }
    if (!apart) continue;
    a.lo.push_back(lo);
    a.hi.push_back(hi);
    // The first n boxes make sure every part has one.
    a.part.push_back(static_cast<int>(a.part.size()) < n ? static_cast<int>(a.part.size())
                                                         : which(rng));
  }
  return a;
}

std::vector<ConvexPiece> pieces_of(const BoxAssembly& a) {
  std::vector<ConvexPiece> pieces;
  for (std::size_t b = 0; b < a.lo.size(); ++b)
    pieces.push_back(box_piece(a.part[b], a.lo[b], a.hi[b]));
  return pieces;
}

// Box p moving along d meets box q when the ray {t·d : t > 0} meets the open box of differences
// (q.lo − p.hi, q.hi − p.lo): the slab test with strict inequalities.
bool ray_meets_open_box(const Vec3& d, const Vec3& lo, const Vec3& hi) {
  double enter = 0.0, leave = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c) {
    if (d[c] == 0.0) {
      if (!(lo[c] < 0.0 && 0.0 < hi[c])) return false;
      continue;
    }
    double t0 = lo[c] / d[c], t1 = hi[c] / d[c];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter < leave;
}

std::vector<std::vector<int>> brute_weights(const BoxAssembly& a, const Vec3& d) {
  std::vector<std::vector<int>> w(static_cast<std::size_t>(a.parts),
                                  std::vector<int>(static_cast<std::size_t>(a.parts), 0));
  for (std::size_t p = 0; p < a.lo.size(); ++p)
    for (std::size_t q = 0; q < a.lo.size(); ++q)
      if (a.part[p] != a.part[q] && ray_meets_open_box(d, a.lo[q] - a.hi[p], a.hi[q] - a.lo[p]))
        ++w[static_cast<std::size_t>(a.part[p])][static_cast<std::size_t>(a.part[q])];
  return w;
}

// Random directions (generic: in faces) and the 26 lattice directions with coordinates in
// {−1, 0, 1} (on edges and at vertices of these arrangements, whose boundaries are spanned by
// integer differences).
std::vector<Vec3> test_directions(std::mt19937& rng, int random) {
  std::vector<Vec3> dirs;
  std::normal_distribution<double> g;
  for (int i = 0; i < random; ++i) dirs.emplace_back(g(rng), g(rng), g(rng));
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0) dirs.emplace_back(x, y, z);
  return dirs;
}

TEST(ExtendedNdbg, RandomBoxAssembliesMatchTheRayOracleInEveryCell) {
  std::mt19937 rng(5150);
  int directions = 0;
  // 24 assemblies in Release (10 224 directions); the sanitizer builds run the first 4.
  const int samples = test::kReduced ? 4 : 24;
  for (int sample = 0; sample < samples; ++sample) {
    const int k = 4 + sample % 5, n = 2 + sample % 3;
    const BoxAssembly a = random_boxes(rng, k, n);
    ExtendedNdbg ndbg(n, pieces_of(a), {});
    const std::vector<Vec3> dirs = test_directions(rng, 400);
    const auto w = ndbg.weights_at(dirs);
    for (std::size_t q = 0; q < dirs.size(); ++q) {
      const auto brute = brute_weights(a, dirs[q]);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          if (i == j) continue;
          ASSERT_EQ((Weights{ndbg, w[q]}(i, j)),
                    brute[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)])
              << "sample " << sample << ", direction " << dirs[q].transpose() << ", arc " << i
              << " -> " << j;
        }
      }
      ++directions;
    }
  }
  EXPECT_GE(directions, test::kReduced ? 1000 : 10000);
}

// ---------------------------------------------------------------------------------------------
// Two tight parts: the set of separating directions, cell by cell, against the region derived by
// hand. Contacts are exact (pieces eroded by 1e-7, contact constraints as hemispheres).

std::vector<ConvexPiece> eroded_boxes(const std::vector<std::tuple<int, Vec3, Vec3>>& boxes,
                                      const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  std::vector<ConvexPiece> out;
  for (const auto& [part, lo, hi] : boxes) {
    TriangleMesh m = make_box("b", lo, hi).mesh;
    for (Vec3& v : m.vertices) v = r * v;
    for (ConvexPiece& p : erode(convex_piece(part, m), 1e-7)) out.push_back(std::move(p));
  }
  return out;
}

// Calls `check(free, d, cell)` for every cell: whether part 0 translates away from part 1 there,
// and a witness direction d of the cell. A face's rounded point may fall outside a narrow face:
// its witness is the first of the points ever closer to its bounding edge where every arc weight
// by direct region membership equals the walk's (the cell's DBG, not only its freedom).
void for_each_cell_of_part0(
    ExtendedNdbg& ndbg, const std::function<void(bool, const Vec3&, const ExtendedCell&)>& check) {
  ndbg.traverse([&](const ExtendedCell& cell, const BlockingGraph& g) {
    std::vector<int> walk(static_cast<std::size_t>(g.arc_ids()));
    for (int a = 0; a < g.arc_ids(); ++a) walk[static_cast<std::size_t>(a)] = g.weight(a);
    Vec3 witness = cell.direction;
    if (cell.kind == NdbgCellKind::face && ndbg.weights_by_membership(witness) != walk) {
      bool found = false;
      for (double eps = 1e-2; eps >= 1e-14 && !found; eps *= 0.5) {
        witness = (cell.edge_point + eps * cell.inward).normalized();
        found = ndbg.weights_by_membership(witness) == walk;
      }
      EXPECT_TRUE(found) << "no witness for the face at " << cell.edge_point.transpose();
    }
    const int id = ndbg.arc_id(0, 1);
    check(id < 0 || g.weight(id) == 0, witness, cell);
    return true;
  });
}

TEST(ExtendedNdbg, ABoxInAnLShapedNotchLeavesThroughAClosedQuarterSphere) {
  // Part 1: a floor [−2, 4] × [−2, 4] × [−1, 0] and a wall [−1, 0] × [−2, 4] × [0, 3]; part 0 the
  // unit box [0, 1]³ in their corner, touching both. By hand: free exactly where d_x ≥ 0 and
  // d_z ≥ 0 (the floor and the wall are half-spaces for it; nothing else is in the way), so the
  // free cells are the open quarter sphere, its two bounding half circles and their endpoints ±y.
  const std::vector<ConvexPiece> pieces = eroded_boxes(
      {{0, {0, 0, 0}, {1, 1, 1}}, {1, {-2, -2, -1}, {4, 4, 0}}, {1, {-1, -2, 0}, {0, 4, 3}}});
  const std::vector<DirectionalConstraint> contacts = {
      {0, 1, {0, 0, 1}}, {1, 0, {0, 0, -1}}, {0, 1, {1, 0, 0}}, {1, 0, {-1, 0, 0}}};
  ExtendedNdbg ndbg(2, pieces, contacts);
  int free_faces = 0, free_edges = 0, free_vertices = 0;
  for_each_cell_of_part0(ndbg, [&](bool free, const Vec3& d, const ExtendedCell& cell) {
    const double x = std::abs(d.x()) < 1e-12 ? 0.0 : d.x(),
                 z = std::abs(d.z()) < 1e-12 ? 0.0 : d.z();
    EXPECT_EQ(free, x >= 0 && z >= 0)
        << "cell " << static_cast<int>(cell.kind) << " at " << d.transpose();
    if (free)
      (cell.kind == NdbgCellKind::face   ? free_faces
       : cell.kind == NdbgCellKind::edge ? free_edges
                                         : free_vertices) += 1;
  });
  EXPECT_GE(free_faces, 1);
  EXPECT_GE(free_edges, 2);
  EXPECT_GE(free_vertices, 2);
  // Merged: one region, holding faces, bounded by arcs of the two half circles x = 0 and z = 0,
  // which belong to it.
  const std::vector<SeparatingRegion> regions = ndbg.separating_regions(PartSet::of(2, {0}));
  ASSERT_EQ(regions.size(), 1U);
  EXPECT_EQ(regions[0].dimension, 2);
  EXPECT_TRUE(regions[0].checked);
  EXPECT_GT(regions[0].direction.x(), 0);
  EXPECT_GT(regions[0].direction.z(), 0);
  ASSERT_FALSE(regions[0].boundary.empty());
  for (const SeparatingRegion::Arc& arc : regions[0].boundary) {
    EXPECT_TRUE(arc.included);
    const bool on_x0 = std::abs(arc.from.x()) < 1e-12 && std::abs(arc.to.x()) < 1e-12;
    const bool on_z0 = std::abs(arc.from.z()) < 1e-12 && std::abs(arc.to.z()) < 1e-12;
    EXPECT_TRUE(on_x0 || on_z0) << arc.from.transpose() << " to " << arc.to.transpose();
    // The region on the arc's left: its normal points into d_x > 0 or d_z > 0.
    EXPECT_GT(on_x0 ? arc.normal.x() : arc.normal.z(), 0.5);
  }
  EXPECT_TRUE(ndbg.separates(PartSet::of(2, {0}), {0, 1, 0}));  // along both faces
  EXPECT_TRUE(ndbg.separates(PartSet::of(2, {0}), {1, 0, 1}));
  EXPECT_FALSE(ndbg.separates(PartSet::of(2, {0}), {1, 0, -1e-9}));
}

TEST(ExtendedNdbg, ATightSquarePegInASlantedBlindHoleLeavesAlongItsAxisOnly) {
  // Part 1: a block around a square blind hole along z — bottom [−2, 3]² × [−2, 0], walls
  // [−2, 0] × [−2, 3] × [0, 3], [1, 3] × …, [0, 1] × [−2, 0] × …, [0, 1] × [1, 3] × …; part 0 the
  // peg [0, 1]² × [0, 4], touching the bottom and all four walls; everything turned by a rotation
  // R. By hand: the contacts leave only d ∥ R z with d·R z ≥ 0, and along +R z the peg is free:
  // one free cell, a vertex at R z.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const std::vector<ConvexPiece> pieces = eroded_boxes({{0, {0, 0, 0}, {1, 1, 4}},
                                                        {1, {-2, -2, -2}, {3, 3, 0}},
                                                        {1, {-2, -2, 0}, {0, 3, 3}},
                                                        {1, {1, -2, 0}, {3, 3, 3}},
                                                        {1, {0, -2, 0}, {1, 0, 3}},
                                                        {1, {0, 1, 0}, {1, 3, 3}}},
                                                       r);
  std::vector<DirectionalConstraint> contacts;
  for (const Vec3& n :
       {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)}) {
    contacts.push_back({0, 1, r * n});  // the still block's outward normal at the contact
    contacts.push_back({1, 0, -(r * n)});
  }
  ExtendedNdbg ndbg(2, pieces, contacts);
  std::vector<ExtendedCell> free_cells;
  for_each_cell_of_part0(ndbg, [&](bool free, const Vec3&, const ExtendedCell& cell) {
    if (free) free_cells.push_back(cell);
  });
  ASSERT_EQ(free_cells.size(), 1U);
  EXPECT_EQ(free_cells[0].kind, NdbgCellKind::vertex);
  EXPECT_LT((free_cells[0].direction - r * Vec3::UnitZ()).norm(), 1e-12);
  const std::vector<SeparatingRegion> regions = ndbg.separating_regions(PartSet::of(2, {0}));
  ASSERT_EQ(regions.size(), 1U);
  EXPECT_EQ(regions[0].dimension, 0);
  EXPECT_EQ(regions[0].vertices, 1);
  EXPECT_TRUE(regions[0].boundary.empty());
}

// A prism along x over [x0, x1] on a convex polygon of (y, z) points.
ConvexPiece prism_piece(int part, double x0, double x1, const std::vector<Vec2>& yz,
                        double erosion) {
  TriangleMesh m;
  const int k = static_cast<int>(yz.size());
  for (const double x : {x0, x1})
    for (const Vec2& p : yz) m.vertices.emplace_back(x, p.x(), p.y());
  for (int i = 1; i + 1 < k; ++i) {
    m.triangles.push_back({0, i, i + 1});
    m.triangles.push_back({k, k + i + 1, k + i});
  }
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    m.triangles.push_back({i, j, k + j});
    m.triangles.push_back({i, k + j, k + i});
  }
  return erode(convex_piece(part, m), erosion).at(0);
}

TEST(ExtendedNdbg, ADovetailSliderLeavesAlongItsGrooveOnly) {
  // Part 1: a base [−4, 4] × [−3, 3] × [−1, 0] and two rails whose inner faces lean over the
  // slot, from y = ∓1.5 at z = 0 to y = ∓1 at z = 1; part 0 the slider [−1, 1] along x between
  // them, touching the base and both leaning faces. By hand: the leaning faces' normals
  // (0, ±1, −1/2) and the base's (0, 0, 1) leave d_z = d_y = 0; the groove is open at both ends:
  // the free cells are exactly the two vertices ±x.
  const double e = 1e-7;
  std::vector<ConvexPiece> pieces = {
      prism_piece(0, -1, 1, {{-1.5, 0}, {1.5, 0}, {1, 1}, {-1, 1}}, e),
      prism_piece(1, -4, 4, {{-3, -1}, {3, -1}, {3, 0}, {-3, 0}}, e),
      prism_piece(1, -4, 4, {{-3, 0}, {-1.5, 0}, {-1, 1}, {-3, 1}}, e),
      prism_piece(1, -4, 4, {{1.5, 0}, {3, 0}, {3, 1}, {1, 1}}, e)};
  std::vector<DirectionalConstraint> contacts;
  for (const Vec3& n : {Vec3(0, 0, 1), Vec3(0, 1, -0.5), Vec3(0, -1, -0.5)}) {
    contacts.push_back({0, 1, n});
    contacts.push_back({1, 0, -n});
  }
  ExtendedNdbg ndbg(2, pieces, contacts);
  std::vector<Vec3> free_vertices;
  int free_other = 0;
  for_each_cell_of_part0(ndbg, [&](bool free, const Vec3& d, const ExtendedCell& cell) {
    if (!free) return;
    if (cell.kind == NdbgCellKind::vertex)
      free_vertices.push_back(d);
    else
      ++free_other;
  });
  EXPECT_EQ(free_other, 0);
  ASSERT_EQ(free_vertices.size(), 2U);
  std::sort(free_vertices.begin(), free_vertices.end(),
            [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  EXPECT_LT((free_vertices[0] - Vec3(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((free_vertices[1] - Vec3(1, 0, 0)).norm(), 1e-12);
  const std::vector<SeparatingRegion> regions = ndbg.separating_regions(PartSet::of(2, {0}));
  ASSERT_EQ(regions.size(), 2U);
  for (const SeparatingRegion& r : regions) {
    EXPECT_EQ(r.dimension, 0);
    EXPECT_TRUE(r.checked);  // ±x exactly: the nearest small-integer direction of the vertex
    EXPECT_LT(std::abs(std::abs(r.direction.x()) - 1.0), 1e-15);
  }
}

}  // namespace
}  // namespace grasp
