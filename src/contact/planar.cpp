// Face–face contacts between planar faces (thesis App. A.2 "Planar", §3.1.3 face–face).
#include <algorithm>
#include <cmath>

#include "contact/detail/rules.h"
#include "grasp/geom/polygon2.h"

namespace grasp::detail {
void planar_contact(const RuleContext& c, int face_a, int face_b, const TrianglePairs& pairs,
                    std::vector<Contact>& out) {
  const PlanarSurface* p = planar(*c.a.part, face_a);
  const PlanarSurface* q = planar(*c.b.part, face_b);
  if (p == nullptr || q == nullptr) return;
  if (p->normal.dot(q->normal) > -std::cos(c.angular_tolerance)) return;  // not opposing
  const TriangleMesh& ma = c.a.part->mesh;
  const TriangleMesh& mb = c.b.part->mesh;
  // Coplanar: every candidate vertex of either face lies within the tolerance of the other plane.
  for (const auto& [ta, tb] : pairs) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(p->normal.dot(mb.corner(tb, k) - p->origin)) > c.tolerance) return;
      if (std::abs(q->normal.dot(ma.corner(ta, k) - q->origin)) > c.tolerance) return;
    }
  }
  const PlaneFrame frame(*p);
  double area = 0.0;
  std::vector<Vec2> points;
  for (const auto& [ta, tb] : pairs) {
    const Polygon2 common = clip_convex(frame.triangle(ma, ta), frame.triangle(mb, tb));
    if (common.size() < 3) continue;
    const double a = signed_area(common);
    if (a <= 0.0) continue;
    area += a;
    points.insert(points.end(), common.begin(), common.end());
  }
  if (points.empty()) return;
  const Polygon2 hull = convex_hull(points, c.tolerance);
  if (hull.size() < 3) return;
  double diameter = 0.0;
  for (const Vec2& x : hull) {
    for (const Vec2& y : hull) diameter = std::max(diameter, (x - y).norm());
  }
  // Positive area: the region is wider than the tolerance, not a sliver along a shared edge.
  if (signed_area(hull) <= c.tolerance * diameter || area <= c.tolerance * diameter) return;
  Contact contact;
  contact.type = ContactType::planar;
  contact.normal = p->normal;
  contact.area = area;
  for (const Vec2& x : hull) contact.points.push_back(frame.lift(x));
  out.push_back(std::move(contact));
}

}  // namespace grasp::detail
