// Closest points by the usual case analysis: the Voronoi regions of a triangle's vertices,
// edges and face for a point; the clamped parametric minimum for two segments; and for two
// triangles, either an edge of one crossing the other (distance 0) or the minimum over the six
// vertex-triangle and nine edge-edge pairs (the closest points of two disjoint triangles always
// include a vertex or lie on two edges).
#include "grasp/geom/distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace grasp {

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // A degenerate triangle: the closest point of its three edges.
    Vec3 best = a;
    double best_d = (p - a).squaredNorm();
    for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const ClosestPair s = segment_distance(p, p, u, v);
      if (s.distance * s.distance < best_d) {
        best_d = s.distance * s.distance;
        best = s.on_second;
      }
    }
    return best;
  }
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

ClosestPair segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) {
    // both points
  } else if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  ClosestPair out;
  out.on_first = p0 + s * d1;
  out.on_second = q0 + t * d2;
  out.distance = (out.on_first - out.on_second).norm();
  return out;
}

namespace {

// Where segment [p, q] crosses triangle (a, b, c), if it does (its interior or boundary).
std::optional<Vec3> segment_crosses(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                                    const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  if (n.squaredNorm() == 0.0) return std::nullopt;
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  if ((dp > 0.0 && dq > 0.0) || (dp < 0.0 && dq < 0.0) || dp == dq) return std::nullopt;
  const Vec3 x = p + (dp / (dp - dq)) * (q - p);
  // Inside: the same side of every edge as the normal.
  if (n.dot((b - a).cross(x - a)) < 0.0 || n.dot((c - b).cross(x - b)) < 0.0 ||
      n.dot((a - c).cross(x - c)) < 0.0)
    return std::nullopt;
  return x;
}

}  // namespace

ClosestPair triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                              const Vec3& b1, const Vec3& b2) {
  const std::array<Vec3, 3> a{a0, a1, a2}, b{b0, b1, b2};
  for (int i = 0; i < 3; ++i) {
    if (auto x = segment_crosses(a[i], a[(i + 1) % 3], b0, b1, b2)) return {0.0, *x, *x};
    if (auto x = segment_crosses(b[i], b[(i + 1) % 3], a0, a1, a2)) return {0.0, *x, *x};
  }
  ClosestPair best;
  best.distance = std::numeric_limits<double>::infinity();
  const auto consider = [&best](const ClosestPair& c) {
    if (c.distance < best.distance) best = c;
  };
  for (int i = 0; i < 3; ++i) {
    const Vec3 on_b = closest_point_on_triangle(a[i], b0, b1, b2);
    consider({(a[i] - on_b).norm(), a[i], on_b});
    const Vec3 on_a = closest_point_on_triangle(b[i], a0, a1, a2);
    consider({(b[i] - on_a).norm(), on_a, b[i]});
    for (int j = 0; j < 3; ++j)
      consider(segment_distance(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]));
  }
  return best;
}

std::optional<ClosestPair> mesh_distance(const TriangleMesh& a, const Bvh& bvh_a,
                                         const TriangleMesh& b, const Bvh& bvh_b, double limit) {
  std::optional<ClosestPair> best;
  for_each_overlapping_pair(bvh_a, bvh_b, limit, [&](int i, int j) {
    const ClosestPair c = triangle_distance(a.corner(i, 0), a.corner(i, 1), a.corner(i, 2),
                                            b.corner(j, 0), b.corner(j, 1), b.corner(j, 2));
    if (c.distance <= limit && (!best || c.distance < best->distance)) best = c;
  });
  return best;
}

}  // namespace grasp
