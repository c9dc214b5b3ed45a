// VALID-MOTION against an independent brute-force oracle: the translation is sampled finely and
// at every sample the moved part is tested for interior intersection with the still part by
// exact triangle–triangle crossing (a Möller-style interval test) and point containment. Written
// without any of the sweep code (no projection, no height fields).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "grasp/sweep/valid_motion.h"
#include "support/solids.h"

namespace grasp {
namespace {

using Tri = std::array<Vec3, 3>;

std::vector<Tri> triangles(const TriangleMesh& m, const Vec3& offset) {
  std::vector<Tri> out;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    out.push_back({m.corner(t, 0) + offset, m.corner(t, 1) + offset, m.corner(t, 2) + offset});
  return out;
}

// The segment where triangle t meets the plane (n, c), as an interval along `line`.
bool plane_interval(const Tri& t, const std::array<double, 3>& dist, const Vec3& line, double& lo,
                    double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (int k = 0; k < 3; ++k) {
    if (dist[k] == 0.0) {
      lo = std::min(lo, line.dot(t[k]));
      hi = std::max(hi, line.dot(t[k]));
    }
    const int j = (k + 1) % 3;
    if (dist[k] * dist[j] < 0) {
      const Vec3 p = t[k] + (t[j] - t[k]) * (dist[k] / (dist[k] - dist[j]));
      lo = std::min(lo, line.dot(p));
      hi = std::max(hi, line.dot(p));
    }
  }
  return lo <= hi;
}

// Interiors of the two triangles cross along a segment longer than tol, each piercing the
// other's plane by more than tol. Coplanar and touching triangles do not cross.
bool triangles_cross(const Tri& a, const Tri& b, double tol) {
  const Vec3 na = (a[1] - a[0]).cross(a[2] - a[0]).normalized();
  const Vec3 nb = (b[1] - b[0]).cross(b[2] - b[0]).normalized();
  std::array<double, 3> da{}, db{};
  for (int k = 0; k < 3; ++k) {
    da[k] = nb.dot(a[k] - b[0]);
    db[k] = na.dot(b[k] - a[0]);
  }
  const auto straddles = [tol](const std::array<double, 3>& d) {
    return *std::min_element(d.begin(), d.end())<-tol&& * std::max_element(d.begin(), d.end())> tol;
  };
  if (!straddles(da) || !straddles(db)) return false;
  const Vec3 line = na.cross(nb);
  if (line.norm() < 1e-12) return false;
  double alo = 0, ahi = 0, blo = 0, bhi = 0;
  if (!plane_interval(a, da, line.normalized(), alo, ahi)) return false;
  if (!plane_interval(b, db, line.normalized(), blo, bhi)) return false;
  return std::min(ahi, bhi) - std::max(alo, blo) > tol;
}

double point_triangle_distance(const Vec3& p, const Tri& t) {
  // Minimum over the plane foot (if inside) and the three edges.
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
  const Vec3 foot = p - n * n.dot(p - t[0]);
  bool inside = true;
  for (int k = 0; k < 3; ++k)
    if (n.dot((t[(k + 1) % 3] - t[k]).cross(foot - t[k])) < 0) inside = false;
  if (inside) return std::abs(n.dot(p - t[0]));
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = t[(k + 1) % 3] - t[k];
    const double lambda = std::clamp(e.dot(p - t[k]) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (t[k] + lambda * e - p).norm());
  }
  return best;
}

// p strictly inside the closed triangulated solid, farther than tol from its surface.
bool inside(const Vec3& p, const std::vector<Tri>& solid, double tol) {
  int crossings = 0;
  const Vec3 ray = Vec3(0.5773, 0.5779, 0.5761).normalized();
  for (const Tri& t : solid) {
    if (point_triangle_distance(p, t) <= tol) return false;
    // Möller–Trumbore ray/triangle.
    const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const Vec3 pv = ray.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-14) continue;
    const Vec3 tv = p - t[0];
    const double u = tv.dot(pv) / det;
    const Vec3 qv = tv.cross(e1);
    const double v = ray.dot(qv) / det;
    const double s = e2.dot(qv) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && s > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

std::vector<Vec3> probes(const std::vector<Tri>& solid) {
  std::vector<Vec3> out;
  Vec3 mean = Vec3::Zero();
  for (const Tri& t : solid) {
    for (const Vec3& v : t) {
      out.push_back(v);
      mean += v / (3.0 * static_cast<double>(solid.size()));
    }
    out.push_back((t[0] + t[1] + t[2]) / 3.0);
  }
  out.push_back(mean);
  return out;
}

bool collide(const std::vector<Tri>& a, const std::vector<Tri>& b, double tol) {
  for (const Tri& ta : a)
    for (const Tri& tb : b)
      if (triangles_cross(ta, tb, tol)) return true;
  for (const Vec3& p : probes(a))
    if (inside(p, b, tol)) return true;
  for (const Vec3& p : probes(b))
    if (inside(p, a, tol)) return true;
  return false;
}

// Brute force: sample s = s0 + k·h over the range where the moved bounding box meets the still
// one (after it they are separated for good).
bool oracle_blocks(const TriangleMesh& moving, const TriangleMesh& still, const Vec3& d, double tol,
                   double h, const Pose& frame = Pose{}) {
  // The range is found where the scene's boxes are axis-aligned (frame⁻¹), so it is tight.
  const Pose back{frame.rotation.transpose(), -(frame.rotation.transpose() * frame.translation)};
  TriangleMesh moving_back = moving, still_back = still;
  moving_back.transform(back);
  still_back.transform(back);
  const Box3 a = moving_back.bounding_box(), b = still_back.bounding_box();
  const Vec3 d_back = back.apply_direction(d);
  double s0 = 0.0, s1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d_back[k]) < 1e-12) {
      if (a.hi[k] <= b.lo[k] || b.hi[k] <= a.lo[k]) return false;
      continue;
    }
    double e = (b.lo[k] - a.hi[k]) / d_back[k], f = (b.hi[k] - a.lo[k]) / d_back[k];
    if (e > f) std::swap(e, f);
    s0 = std::max(s0, e);
    s1 = std::min(s1, f);
  }
  if (s0 >= s1) return false;
  const std::vector<Tri> still_tris = triangles(still, Vec3::Zero());
  for (double s = s0; s <= s1; s += h)
    if (s > tol && collide(triangles(moving, s * d), still_tris, tol)) return true;
  return false;
}

// Random stacks and interlocks of boxes on an integer grid, every part pair and direction
// compared with the oracle. `frame` places the whole scene (and the directions), so the same
// contacts occur on faces in general position.
void compare_random_boxes(const Pose& frame, int configs, int min_each) {
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> corner(0, 4), extent(1, 3);
  const std::vector<Vec3> directions = {{1, 0, 0},  {-1, 0, 0},  {0, 1, 0},  {0, -1, 0}, {0, 0, 1},
                                        {0, 0, -1}, {1, 1, 0},   {1, -1, 0}, {0, 1, 1},  {1, 0, -1},
                                        {1, 1, 1},  {-1, 1, -1}, {1, 2, 0},  {2, -1, 1}};
  const double tol = 1e-6;
  int blocked = 0, free = 0;
  for (int config = 0; config < configs; ++config) {
    std::vector<Part> parts;
    std::vector<Box3> placed;
    for (int attempt = 0; attempt < 60 && parts.size() < 4; ++attempt) {
      const Vec3 lo(corner(rng), corner(rng), corner(rng));
      const Vec3 hi = lo + Vec3(extent(rng), extent(rng), extent(rng));
      const bool overlaps = std::any_of(placed.begin(), placed.end(), [&](const Box3& b) {
        return (lo.array() < b.hi.array()).all() && (b.lo.array() < hi.array()).all();
      });
      if (overlaps) continue;
      placed.push_back({lo, hi});
      parts.push_back(test::make_box("b" + std::to_string(parts.size()), lo, hi));
      parts.back().mesh.transform(frame);
    }
    ASSERT_GE(parts.size(), 2U);
    const Assembly assembly = test::make_assembly(parts);
    Sweeper sweeper(assembly, {.tolerance = tol, .overlaps = {}});
    const int n = static_cast<int>(parts.size());
    PartSet moving(n);
    for (int i = 0; i < n; ++i)
      if ((config >> i) & 1 || i == config % n) moving.insert(i);
    if (moving.size() == n) moving.erase((config + 1) % n);
    for (const Vec3& raw : directions) {
      const Vec3 d = frame.apply_direction(raw.normalized());
      const SweepResult r =
          sweeper.valid_motion(moving, moving.complement(), Motion::translation(d));
      for (int i : moving.members())
        for (int j : moving.complement().members()) {
          const bool expected =
              oracle_blocks(assembly.parts[i].mesh, assembly.parts[j].mesh, d, tol, 0.05, frame);
          const bool got = std::find(r.blocking.begin(), r.blocking.end(), BlockingPair{i, j}) !=
                           r.blocking.end();
          const Box3 ba = assembly.parts[i].mesh.bounding_box();
          const Box3 bb = assembly.parts[j].mesh.bounding_box();
          EXPECT_EQ(got, expected)
              << "config " << config << " parts " << i << "->" << j << " A " << ba.lo.transpose()
              << " / " << ba.hi.transpose() << " B " << bb.lo.transpose() << " / "
              << bb.hi.transpose() << " d " << raw.transpose();
          (expected ? blocked : free) += 1;
        }
    }
  }
  // The configurations exercise both answers (stacks and interlocks as well as open paths).
  EXPECT_GT(blocked, min_each);
  EXPECT_GT(free, min_each);
}

TEST(SweepOracle, RandomGridBoxesAgreeWithSampledSweep) { compare_random_boxes(Pose{}, 24, 50); }

TEST(SweepOracle, RotatedRandomGridBoxesAgreeWithSampledSweep) {
  compare_random_boxes(
      Pose::from_translation_axis_angle({0.3, -1.7, 2.9}, Vec3(1, 2, 3).normalized(), 37.0), 2, 5);
}

TEST(SweepOracle, OracleSeesTouchingAsFree) {
  // The oracle itself: a cube on a slab slides, and is blocked going down.
  const Part slab = test::make_box("slab", {-2, -2, -1}, {2, 2, 0});
  const Part cube = test::make_box("cube", {0, 0, 0}, {1, 1, 1});
  EXPECT_FALSE(oracle_blocks(cube.mesh, slab.mesh, {1, 0, 0}, 1e-6, 0.05));
  EXPECT_FALSE(oracle_blocks(cube.mesh, slab.mesh, {0, 0, 1}, 1e-6, 0.05));
  EXPECT_TRUE(oracle_blocks(cube.mesh, slab.mesh, {0, 0, -1}, 1e-6, 0.05));
}

}  // namespace
}  // namespace grasp
