// Small 2-D polygon routines used on contact planes: convex hulls, convex clipping, segments.
//
//   grasp::Polygon2 common = grasp::clip_convex(triangle_a, triangle_b);
//   grasp::Polygon2 hull = grasp::convex_hull(points, 1e-9);
//
// Hand-written rather than CGAL's: every polygon here is a triangle or a convex hull of a few
// points, where Sutherland–Hodgman and Andrew's monotone chain are a few lines, need no exact
// kernel (the decisions are taken against a length tolerance) and keep CGAL out of this module.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "grasp/geom/surface.h"

namespace grasp {

[[nodiscard]] double cross2(const Vec2& a, const Vec2& b);
// Positive for a counter-clockwise polygon.
[[nodiscard]] double signed_area(const Polygon2& polygon);

// Convex hull, counter-clockwise, without repeated or collinear vertices (points within eps of a
// hull edge's line are dropped). Fewer than 3 points come back when the input is degenerate.
[[nodiscard]] Polygon2 convex_hull(std::vector<Vec2> points, double eps);

// Intersection of a convex polygon with a convex counter-clockwise polygon (Sutherland–Hodgman).
[[nodiscard]] Polygon2 clip_convex(const Polygon2& subject, const Polygon2& clip_ccw);

// The parameter interval [s0, s1] ⊆ [0, 1] of the segment a + s (b − a) inside the closed convex
// counter-clockwise polygon grown by eps (Cyrus–Beck), or nothing.
[[nodiscard]] std::optional<std::pair<double, double>> clip_segment(const Vec2& a, const Vec2& b,
                                                                    const Polygon2& convex_ccw,
                                                                    double eps);

// As clip_segment, but the interval is the one inside the polygon itself when there is one; the
// grown polygon only decides, for segments along an edge, whether they are inside at all.
[[nodiscard]] std::optional<std::pair<double, double>> clip_segment_tight(const Vec2& a,
                                                                          const Vec2& b,
                                                                          const Polygon2& convex_ccw,
                                                                          double eps);

// Distance from p to the closed convex counter-clockwise polygon (0 inside).
[[nodiscard]] double distance_to_convex(const Vec2& p, const Polygon2& convex_ccw);

}  // namespace grasp
