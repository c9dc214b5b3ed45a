// Closest points: hand cases, and random triangle pairs against a sampling oracle (barycentric
// grids on both triangles; it shares no code with the case analysis under test).
#include "grasp/geom/distance.h"

#include <gtest/gtest.h>

#include <random>

namespace grasp {
namespace {

TEST(Distance, PointOnTriangleRegions) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_TRUE(closest_point_on_triangle({0.5, 0.5, 3}, a, b, c).isApprox(Vec3(0.5, 0.5, 0)));
  EXPECT_TRUE(closest_point_on_triangle({-1, -1, 0}, a, b, c).isApprox(a));  // vertex region
  EXPECT_TRUE(closest_point_on_triangle({1, -5, 1}, a, b, c).isApprox(Vec3(1, 0, 0)));  // edge
  EXPECT_TRUE(closest_point_on_triangle({2, 2, 0}, a, b, c).isApprox(Vec3(1, 1, 0)));  // hypotenuse
  // A degenerate triangle is its longest edge.
  EXPECT_TRUE(closest_point_on_triangle({1, 1, 0}, a, b, b).isApprox(Vec3(1, 0, 0)));
}

TEST(Distance, Segments) {
  // Skew perpendicular segments 3 apart.
  const ClosestPair s = segment_distance({-1, 0, 0}, {1, 0, 0}, {0, -1, 3}, {0, 1, 3});
  EXPECT_NEAR(s.distance, 3.0, 1e-12);
  EXPECT_TRUE(s.on_first.isApprox(Vec3(0, 0, 0)));
  // Parallel overlapping segments 1 apart; collinear disjoint ones 2 apart.
  EXPECT_NEAR(segment_distance({0, 0, 0}, {4, 0, 0}, {1, 1, 0}, {2, 1, 0}).distance, 1.0, 1e-12);
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {5, 0, 0}).distance, 2.0, 1e-12);
  EXPECT_NEAR(segment_distance({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}).distance, 5.0, 1e-12);
}

TEST(Distance, Triangles) {
  // Parallel, 0.4 apart (a clearance): the distance is the gap.
  EXPECT_NEAR(
      triangle_distance({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.4}, {1, 0, 0.4}, {0, 1, 0.4})
          .distance,
      0.4, 1e-12);
  // Piercing: an edge of one goes through the other's interior, no vertex or edge near.
  const ClosestPair p =
      triangle_distance({-5, -5, 0}, {5, -5, 0}, {0, 5, 0}, {0, 0, -1}, {0, 0, 1}, {0.1, 3, 0.5});
  EXPECT_EQ(p.distance, 0.0);
  EXPECT_TRUE(p.on_first.isApprox(Vec3(0, 0, 0)));
}

// The minimum over a barycentric grid of both triangles bounds the true distance from above,
// and converges to it: the case analysis must be ≤ it and within the grid's resolution.
TEST(Distance, RandomTrianglesAgreeWithSampling) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto point = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  constexpr int kGrid = 40;
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 offset = 1.5 * point();
    const std::array<Vec3, 3> a{point(), point(), point()};
    const std::array<Vec3, 3> b{point() + offset, point() + offset, point() + offset};
    const ClosestPair c = triangle_distance(a[0], a[1], a[2], b[0], b[1], b[2]);
    double sampled = 1e300;
    std::vector<Vec3> sa, sb;
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; i + j <= kGrid; ++j) {
        const double s = double(i) / kGrid, t = double(j) / kGrid;
        sa.push_back(a[0] + s * (a[1] - a[0]) + t * (a[2] - a[0]));
        sb.push_back(b[0] + s * (b[1] - b[0]) + t * (b[2] - b[0]));
      }
    for (const Vec3& x : sa)
      for (const Vec3& y : sb) sampled = std::min(sampled, (x - y).norm());
    // The witnesses are on the triangles and realise the distance.
    EXPECT_NEAR((c.on_first - c.on_second).norm(), c.distance, 1e-12);
    EXPECT_LE(c.distance, sampled + 1e-12) << "trial " << trial;
    // Grid spacing: a point of a triangle is within h of the grid, h ≤ max edge / kGrid.
    double edge = 0.0;
    for (int k = 0; k < 3; ++k) {
      edge = std::max(edge, (a[k] - a[(k + 1) % 3]).norm());
      edge = std::max(edge, (b[k] - b[(k + 1) % 3]).norm());
    }
    EXPECT_GE(c.distance, sampled - 2.0 * edge / kGrid) << "trial " << trial;
  }
}

}  // namespace
}  // namespace grasp
