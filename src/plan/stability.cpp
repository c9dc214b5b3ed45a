#include "grasp/plan/stability.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "grasp/contact/connection_graph.h"
#include "grasp/geom/bvh.h"
#include "grasp/geom/mesh.h"
#include "grasp/model/error.h"
#include "grasp/plan/planning_context.h"

namespace grasp {

namespace {

// Whether the ray o + t·d (t in [0, limit]) meets triangle (a, b, c), edges included.
bool ray_hits(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c,
              double limit) {
  constexpr double slack = 1e-12;
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14 * e1.norm() * e2.norm()) return false;  // parallel to the triangle
  const Vec3 s = o - a;
  const double u = s.dot(h) / det;
  if (u < -slack || u > 1.0 + slack) return false;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < -slack || u + v > 1.0 + slack) return false;
  const double t = e2.dot(q) / det;
  return t >= 0.0 && t <= limit;
}

// Whether `from`, moved along d by at most `limit`, lands on `onto` (its triangles' BVH `tree`):
// some sample of a face of `from` that faces d — the triangle's centroid, and points 2 % inside
// its corners and its edges' midpoints — meets a face of `onto`. The samples lie inside the
// faces, so two parts whose outlines only touch along gravity (a corner over a corner, an edge
// beside an edge) fall past each other.
bool lands_on(const TriangleMesh& from, const TriangleMesh& onto, const Bvh& tree, const Vec3& d,
              double limit) {
  for (int t = 0; t < static_cast<int>(from.triangles.size()); ++t) {
    if (from.normal(t).dot(d) <= 0.0) continue;
    const Vec3 a = from.corner(t, 0), b = from.corner(t, 1), c = from.corner(t, 2);
    const Vec3 centre = (a + b + c) / 3.0;
    const std::array<Vec3, 7> samples{centre,
                                      centre + 0.98 * (a - centre),
                                      centre + 0.98 * (b - centre),
                                      centre + 0.98 * (c - centre),
                                      centre + 0.98 * (0.5 * (a + b) - centre),
                                      centre + 0.98 * (0.5 * (b + c) - centre),
                                      centre + 0.98 * (0.5 * (c + a) - centre)};
    for (const Vec3& o : samples) {
      bool hit = false;
      tree.query_ray(o, d, [&](int k) {
        if (!hit)
          hit = ray_hits(o, d, onto.corner(k, 0), onto.corner(k, 1), onto.corner(k, 2), limit);
      });
      if (hit) return true;
    }
  }
  return false;
}

// Each part's lowest point along `up` (its least height; +∞ for a part without vertices).
std::vector<double> lowest_points(const PlanningContext& context, const Vec3& up) {
  const Assembly& a = context.assembly();
  std::vector<double> out(a.parts.size(), std::numeric_limits<double>::infinity());
  for (std::size_t p = 0; p < a.parts.size(); ++p)
    for (const Vec3& v : a.parts[p].mesh.vertices) out[p] = std::min(out[p], v.dot(up));
  return out;
}

UpAxis up_axis_of(const PlanningContext& context) {
  if (context.request().up) return *context.request().up;
  if (context.has_geometry() && context.assembly().up) return *context.assembly().up;
  return UpAxis::plus_z;
}

}  // namespace

Stability::Stability(const PlanningContext& context) {
  const int n = context.part_count();
  const Vec3 up = up_vector(up_axis_of(context));
  gravity_ = -up;
  base_ = PartSet(n);
  const std::vector<int>& named = context.request().stability.base;
  if (!named.empty()) {
    for (const int p : named) {
      if (p < 0 || p >= n)
        throw Error("plan: base part index " + std::to_string(p) + " out of range (" +
                    std::to_string(n) + " parts)");
      base_.insert(p);
    }
  } else {
    // The parts on the product's lowest plane: their lowest point within the tolerance (widened
    // by the part's own mesh deflection) of the lowest point of all.
    const std::vector<double> low = lowest_points(context, up);
    const double floor = *std::min_element(low.begin(), low.end());
    for (int p = 0; p < n; ++p) {
      const double slack = context.tolerance() +
                           context.assembly().parts[static_cast<std::size_t>(p)].mesh_deflection;
      if (low[static_cast<std::size_t>(p)] <= floor + slack) base_.insert(p);
    }
  }
  // A constraint of p against q forbids p to move along gravity when gravity points into q's
  // surface by more than the angular tolerance: n·g < −sin(tolerance).
  holds_.assign(static_cast<std::size_t>(n), PartSet(n));
  const double limit = -std::sin(context.graph().angular_tolerance);
  std::vector<PartSet> touching(static_cast<std::size_t>(n), PartSet(n));
  for (const Link& link : context.graph().links) {
    if (!link.constraints.empty()) {
      touching[static_cast<std::size_t>(link.a)].insert(link.b);
      touching[static_cast<std::size_t>(link.b)].insert(link.a);
    }
    for (const PointPlaneConstraint& c : link.constraints) {
      if (c.normal.dot(gravity_) >= limit) continue;
      holds_[static_cast<std::size_t>(c.still)].insert(c.moving);
    }
  }
  if (context.has_geometry()) hold_with_play(context, touching);
}

void Stability::hold_with_play(const PlanningContext& context,
                               const std::vector<PartSet>& touching) {
  // Parts without a real contact (a clearance link, an interference, or no link at all): p rests
  // on q with play when p, falling along gravity by at most the clearance distance of the pair
  // (kDefaultClearanceFraction of the smaller bounding-box diagonal, as the automatic clearance
  // links measure it), lands on q — some vertex of p meets a face of q, or a vertex of q, going
  // up, meets a face of p.
  const Assembly& a = context.assembly();
  const int n = context.part_count();
  std::vector<Box3> boxes(static_cast<std::size_t>(n));
  std::vector<std::optional<Bvh>> trees(static_cast<std::size_t>(n));
  for (int p = 0; p < n; ++p)
    boxes[static_cast<std::size_t>(p)] = a.parts[static_cast<std::size_t>(p)].mesh.bounding_box();
  const auto tree = [&](int p) -> const Bvh& {
    std::optional<Bvh>& t = trees[static_cast<std::size_t>(p)];
    if (!t) {
      const TriangleMesh& m = a.parts[static_cast<std::size_t>(p)].mesh;
      std::vector<Box3> tb;
      tb.reserve(m.triangles.size());
      for (int i = 0; i < static_cast<int>(m.triangles.size()); ++i)
        tb.push_back(m.triangle_box(i));
      t.emplace(std::move(tb));
    }
    return *t;
  };
  // Interpenetrating pairs (planned with --allow-interference): the one whose lowest point is
  // higher sits in the other from above and is held by it.
  const std::vector<double> lowest = lowest_points(context, -gravity_);
  for (const Link& link : context.graph().links) {
    const bool overlap =
        std::any_of(link.contacts.begin(), link.contacts.end(),
                    [](const Contact& c) { return c.type == ContactType::interference; });
    if (!overlap) continue;
    const double la = lowest[static_cast<std::size_t>(link.a)],
                 lb = lowest[static_cast<std::size_t>(link.b)];
    if (la > lb + context.tolerance()) holds_[static_cast<std::size_t>(link.b)].insert(link.a);
    if (lb > la + context.tolerance()) holds_[static_cast<std::size_t>(link.a)].insert(link.b);
  }
  for (int p = 0; p < n; ++p) {
    for (int q = 0; q < n; ++q) {
      if (p == q || touching[static_cast<std::size_t>(p)].contains(q)) continue;
      const Box3& bp = boxes[static_cast<std::size_t>(p)];
      const Box3& bq = boxes[static_cast<std::size_t>(q)];
      if (bp.empty() || bq.empty()) continue;
      const double reach =
          kDefaultClearanceFraction * std::min(bp.diagonal(), bq.diagonal()) + context.tolerance();
      // The fall of p's box by `reach` must meet q's box.
      Box3 fall = bp;
      fall.extend(Box3{bp.lo + reach * gravity_, bp.hi + reach * gravity_});
      if (!fall.inflated(context.tolerance()).overlaps(bq)) continue;
      const TriangleMesh& mp = a.parts[static_cast<std::size_t>(p)].mesh;
      const TriangleMesh& mq = a.parts[static_cast<std::size_t>(q)].mesh;
      if (lands_on(mp, mq, tree(q), gravity_, reach) || lands_on(mq, mp, tree(p), -gravity_, reach))
        holds_[static_cast<std::size_t>(q)].insert(p);
    }
  }
}

PartSet Stability::falling(const PartSet& parts) const {
  if (parts.size() < 2) return PartSet(parts.universe());
  // Held up: the base parts of `parts`, then every part whose downward motion a held part stops.
  PartSet held = parts;
  held &= base_;
  std::vector<int> work = held.members();
  while (!work.empty()) {
    const int q = work.back();
    work.pop_back();
    PartSet up = holds_[static_cast<std::size_t>(q)];
    up &= parts;
    up -= held;
    up.for_each([&](int p) {
      held.insert(p);
      work.push_back(p);
    });
  }
  PartSet fall = parts;
  fall -= held;
  return fall;
}

}  // namespace grasp
