#include "grasp/geom/polygon2.h"

#include <algorithm>
#include <cmath>

namespace grasp {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const Polygon2& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) twice += cross2(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twice;
}

Polygon2 convex_hull(std::vector<Vec2> points, double eps) {
  // Exact monotone chain first (strict turns), then the tolerance: a vertex within eps of the
  // chord of its neighbours is dropped, again until none is. Applying eps inside the chain
  // instead loses extreme points among clusters of near-duplicates.
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  Polygon2 hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    const Vec2& p = points[i];
    while (k >= lower && cross2(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  bool changed = true;
  while (changed && hull.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < hull.size() && hull.size() >= 3; ++i) {
      const Vec2& prev = hull[(i + hull.size() - 1) % hull.size()];
      const Vec2& next = hull[(i + 1) % hull.size()];
      const Vec2 chord = next - prev;
      const double len = chord.norm();
      const double dist = len > 0.0 ? std::abs(cross2(chord, hull[i] - prev)) / len
                                    : (hull[i] - prev).norm();
      if (dist <= eps || (hull[i] - prev).norm() <= eps) {
        hull.erase(hull.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  if (hull.size() < 3) return hull;
  return hull;
}

Polygon2 clip_convex(const Polygon2& subject, const Polygon2& clip_ccw) {
  Polygon2 output = subject;
  const std::size_t m = clip_ccw.size();
  for (std::size_t e = 0; e < m && !output.empty(); ++e) {
    const Vec2& a = clip_ccw[e];
    const Vec2 edge = clip_ccw[(e + 1) % m] - a;
    Polygon2 input;
    input.swap(output);
    const std::size_t n = input.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& p = input[i];
      const Vec2& q = input[(i + 1) % n];
      const double sp = cross2(edge, p - a);
      const double sq = cross2(edge, q - a);
      if (sp >= 0.0) output.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0)) {
        const double s = sp / (sp - sq);
        output.push_back(p + s * (q - p));
      }
    }
  }
  return output;
}

std::optional<std::pair<double, double>> clip_segment(const Vec2& a, const Vec2& b,
                                                      const Polygon2& convex_ccw, double eps) {
  double s0 = 0.0, s1 = 1.0;
  const Vec2 d = b - a;
  const std::size_t m = convex_ccw.size();
  if (m < 3) return std::nullopt;
  for (std::size_t e = 0; e < m; ++e) {
    const Vec2& p = convex_ccw[e];
    const Vec2 edge = convex_ccw[(e + 1) % m] - p;
    const double len = edge.norm();
    if (len == 0.0) continue;
    // Signed distance of a point to the edge's line, positive inside; grown by eps.
    const double fa = cross2(edge, a - p) / len + eps;
    const double fd = cross2(edge, d) / len;
    if (fd == 0.0) {
      if (fa < 0.0) return std::nullopt;
      continue;
    }
    const double s = -fa / fd;
    if (fd > 0.0) {
      s0 = std::max(s0, s);
    } else {
      s1 = std::min(s1, s);
    }
    if (s0 > s1) return std::nullopt;
  }
  return std::make_pair(s0, s1);
}

std::optional<std::pair<double, double>> clip_segment_tight(const Vec2& a, const Vec2& b,
                                                            const Polygon2& convex_ccw,
                                                            double eps) {
  auto grown = clip_segment(a, b, convex_ccw, eps);
  if (!grown) return grown;
  auto exact = clip_segment(a, b, convex_ccw, 0.0);
  if (exact && exact->second > exact->first) return exact;
  return grown;
}

double distance_to_convex(const Vec2& p, const Polygon2& convex_ccw) {
  const std::size_t m = convex_ccw.size();
  bool inside = m >= 3;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < m; ++e) {
    const Vec2& a = convex_ccw[e];
    const Vec2& b = convex_ccw[(e + 1) % m];
    const Vec2 ab = b - a;
    if (cross2(ab, p - a) < 0.0) inside = false;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + s * ab - p).norm());
  }
  return inside ? 0.0 : best;
}

}  // namespace grasp
