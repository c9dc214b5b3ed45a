#include "grasp/geom/polygon2.h"

#include <gtest/gtest.h>

#include <random>

namespace grasp {
namespace {

TEST(Polygon2, HullDropsInteriorAndCollinearPoints) {
  const Polygon2 hull =
      convex_hull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}, {0, 1}, {2, 2}}, 1e-12);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(signed_area(hull), 4.0, 1e-12);
}

TEST(Polygon2, HullKeepsCornersAmongNearDuplicates) {
  // Regression: clipped pieces give corners repeated with rounding noise; the hull kept an
  // interior point and lost the corner (3.5, 0.5) when the tolerance was applied in the chain.
  std::vector<Vec2> pts = {{0.5, 0.5}, {0.867, 0.5}, {3.435, 0.5}, {3.5, 0.5}, {3.5 - 1e-15, 0.5 + 1e-16},
                           {3.5, 0.5 + 1e-15}, {3.5, 0.52}, {3.5, 3.5}, {0.5, 3.5}, {3.5 + 1e-16, 0.5}};
  const Polygon2 hull = convex_hull(pts, 5e-6);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(signed_area(hull), 9.0, 1e-9);
}

TEST(Polygon2, ClipOfTwoSquaresIsTheirIntersection) {
  const Polygon2 a = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Polygon2 b = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_NEAR(signed_area(clip_convex(a, b)), 1.0, 1e-12);
  const Polygon2 far = {{5, 5}, {6, 5}, {6, 6}};
  EXPECT_LT(clip_convex(a, far).size(), 3u);
}

TEST(Polygon2, ClipMatchesMonteCarloArea) {
  // Independent estimate: the fraction of a fine grid in both triangles.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Polygon2 a(3), b(3);
    for (auto& p : a) p = {u(rng), u(rng)};
    for (auto& p : b) p = {u(rng), u(rng)};
    if (signed_area(a) < 0) std::swap(a[1], a[2]);
    if (signed_area(b) < 0) std::swap(b[1], b[2]);
    const int n = 200;
    int inside = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Vec2 p((i + 0.5) / n, (j + 0.5) / n);
        if (distance_to_convex(p, a) == 0.0 && distance_to_convex(p, b) == 0.0) ++inside;
      }
    }
    const Polygon2 c = clip_convex(a, b);
    const double area = c.size() >= 3 ? signed_area(c) : 0.0;
    EXPECT_NEAR(area, static_cast<double>(inside) / (n * n), 0.01) << trial;
  }
}

TEST(Polygon2, SegmentClip) {
  const Polygon2 square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  auto r = clip_segment({-1, 0.5}, {3, 0.5}, square, 0.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->first, 0.25, 1e-12);
  EXPECT_NEAR(r->second, 0.5, 1e-12);
  EXPECT_FALSE(clip_segment({-1, 2}, {3, 2}, square, 0.0).has_value());
  EXPECT_TRUE(clip_segment({-1, 1.0 + 1e-9}, {3, 1.0 + 1e-9}, square, 1e-6).has_value());
}

}  // namespace
}  // namespace grasp
