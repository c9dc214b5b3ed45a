// Contacts involving curved analytic faces (thesis App. A.2): cylindrical, threaded,
// cylinder–plane and sphere–plane.
//
// Where the thesis tests only the projections of the faces onto the axis (and so reports the
// false contacts of fig. A.3), these rules test the faces themselves: cylinder faces are unrolled
// into the (arc length, axial) plane of a common frame, where the triangles of both faces are
// intersected; the contact line of a shaft on a plane is clipped against both faces.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "contact/detail/rules.h"
#include "grasp/contact/threads.h"
#include "grasp/geom/polygon2.h"

namespace grasp::detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A frame about an axis: arc length s = r θ (θ from ref, counter-clockwise about axis) and t.
struct AxisFrame {
  Vec3 origin, axis, e1, e2;
  double radius;

  [[nodiscard]] double angle(const Vec3& p) const {
    const Vec3 d = p - origin;
    return std::atan2(e2.dot(d), e1.dot(d));
  }
  [[nodiscard]] double axial(const Vec3& p) const { return axis.dot(p - origin); }
  [[nodiscard]] Vec3 radial(double theta) const {
    return std::cos(theta) * e1 + std::sin(theta) * e2;
  }
  // The triangle in the unrolled plane, counter-clockwise, with no jump across the seam θ = ±π.
  [[nodiscard]] Polygon2 unroll(const TriangleMesh& mesh, int t) const {
    double theta[3];
    for (int k = 0; k < 3; ++k) theta[k] = angle(mesh.corner(t, k));
    const double hi = std::max({theta[0], theta[1], theta[2]});
    for (double& x : theta) {
      if (hi - x > std::numbers::pi) x += kTwoPi;
    }
    Polygon2 p(3);
    for (int k = 0; k < 3; ++k) p[k] = {radius * theta[k], axial(mesh.corner(t, k))};
    if (signed_area(p) < 0.0) std::swap(p[1], p[2]);
    return p;
  }
};

AxisFrame frame_of(const CylindricalSurface& s) {
  const Vec3 axis = s.axis.normalized();
  Vec3 e1 = s.ref - s.ref.dot(axis) * axis;
  e1 = e1.norm() > 1e-12 ? Vec3(e1.normalized()) : any_perpendicular(axis);
  return {s.axis_point, axis, e1, axis.cross(e1), s.radius};
}

Polygon2 shifted(Polygon2 p, double ds) {
  for (Vec2& x : p) x.x() += ds;
  return p;
}

// Normalises an angle to [0, 2π).
double wrap(double theta) {
  theta = std::fmod(theta, kTwoPi);
  return theta < 0.0 ? theta + kTwoPi : theta;
}

// Union of arcs [start, start + span] on the circle; empty result means the full circle.
std::vector<AngularRange> merge_arcs(std::vector<AngularRange> arcs, double eps) {
  if (arcs.empty()) return arcs;
  for (AngularRange& a : arcs) {
    a.start = wrap(a.start);
    a.span = std::min(a.span, kTwoPi);
  }
  std::sort(arcs.begin(), arcs.end(),
            [](const AngularRange& x, const AngularRange& y) { return x.start < y.start; });
  std::vector<AngularRange> merged;
  for (const AngularRange& a : arcs) {
    if (!merged.empty() && a.start <= merged.back().start + merged.back().span + eps) {
      const double end = std::max(merged.back().start + merged.back().span, a.start + a.span);
      merged.back().span = end - merged.back().start;
    } else {
      merged.push_back(a);
    }
  }
  // The last arc may wrap over 2π into the first.
  if (merged.size() > 1) {
    const double end = merged.back().start + merged.back().span;
    if (end >= kTwoPi + merged.front().start - eps) {
      const double first_end = merged.front().start + merged.front().span + kTwoPi;
      merged.back().span = std::max(end, first_end) - merged.back().start;
      merged.erase(merged.begin());
    }
  }
  double total = 0.0;
  for (const AngularRange& a : merged) total += a.span;
  if (merged.size() == 1 && merged[0].span >= kTwoPi - eps) return {};
  (void)total;
  return merged;
}

// The axial interval where the vertical line s = x crosses the triangle (within eps), if any.
std::optional<std::pair<double, double>> vertical_interval(const Polygon2& tri, double x,
                                                           double eps) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < 3; ++k) {
    const Vec2& p = tri[k];
    const Vec2& q = tri[(k + 1) % 3];
    if (std::abs(p.x() - x) <= eps) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
    if ((p.x() - x) * (q.x() - x) < 0.0) {
      const double y = p.y() + (x - p.x()) / (q.x() - p.x()) * (q.y() - p.y());
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  if (lo > hi) return std::nullopt;
  return std::make_pair(lo, hi);
}

// The length tolerance for comparing the radii and positions of two faces: L plus the fit errors
// of faces fitted to mesh facets (fit_curved_faces; 0 for exact faces).
double fit_slack(const RuleContext& c, int face_a, int face_b) {
  return c.tolerance + c.a.part->faces[face_a].fit_error + c.b.part->faces[face_b].fit_error;
}

// For a curved face fitted to mesh facets (from_facets): its facets lie inside the fitted
// surface by up to the part's chord height, so a faceted shaft or ball may rest on a plane with a
// facet while the fitted surface reaches below it. Given the axis' or centre's height `h` above
// the plane and the fitted radius, true when h lies within that chord height below the radius
// and the face's lowest vertex is on the plane (within L): the facets touch it.
bool facets_touch_plane(const RuleContext& c, const PartFeatures& owner, int face,
                        const PlanarSurface& plane, double h, double radius, double slack) {
  if (!owner.part->faces[face].from_facets) return false;
  if (h > radius || h < radius - owner.deflection - slack) return false;
  double lowest = std::numeric_limits<double>::infinity();
  const TriangleMesh& m = owner.part->mesh;
  for (const int t : owner.part->faces[face].triangles) {
    for (int k = 0; k < 3; ++k)
      lowest = std::min(lowest, plane.normal.dot(m.corner(t, k) - plane.origin));
  }
  return std::abs(lowest) <= c.tolerance;
}

}  // namespace

void cylindrical_contact(const RuleContext& c, int face_a, int face_b, const TrianglePairs& pairs,
                         std::vector<Contact>& out) {
  const auto* p = std::get_if<CylindricalSurface>(&c.a.part->faces[face_a].surface);
  const auto* q = std::get_if<CylindricalSurface>(&c.b.part->faces[face_b].surface);
  if (p == nullptr || q == nullptr) return;
  if (p->convex == q->convex) return;  // a shaft in a hole only
  // Radii and axes of faces fitted to mesh facets are known to within their fit errors.
  const double fit = fit_slack(c, face_a, face_b);
  const double shaft_r = p->convex ? p->radius : q->radius;
  const double hole_r = p->convex ? q->radius : p->radius;
  // A cosmetic thread: the bolt at its nominal diameter in a hole at the tap drill's.
  std::optional<ThreadSize> cosmetic;
  if (std::abs(p->radius - q->radius) > fit) {
    if (!c.guess_threads || shaft_r <= hole_r) return;
    cosmetic = cosmetic_thread(2.0 * shaft_r, shaft_r - hole_r, std::max(fit, 0.01 * shaft_r));
    if (!cosmetic) return;
  }
  const AxisFrame f = frame_of(*p);
  if (f.axis.cross(q->axis.normalized()).norm() > c.angular_tolerance) return;
  const Vec3 d = q->axis_point - f.origin;
  if ((d - d.dot(f.axis) * f.axis).norm() > fit) return;

  const TriangleMesh& ma = c.a.part->mesh;
  const TriangleMesh& mb = c.b.part->mesh;
  // The broad phase pairs triangles within the tolerance; the two cylinders of a cosmetic thread
  // are a radial overlap apart, so their common surface needs every triangle pair of the faces.
  TrianglePairs all;
  if (cosmetic) {
    for (int ta : c.a.part->faces[face_a].triangles)
      for (int tb : c.b.part->faces[face_b].triangles) all.emplace_back(ta, tb);
  }
  const double circumference = kTwoPi * f.radius;
  double area = 0.0;
  double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
  std::vector<AngularRange> arcs;
  for (const auto& [ta, tb] : cosmetic ? all : pairs) {
    const Polygon2 pa = f.unroll(ma, ta);
    const Polygon2 pb = f.unroll(mb, tb);
    for (double shift : {0.0, circumference, -circumference}) {
      const Polygon2 common = clip_convex(pa, shifted(pb, shift));
      if (common.size() < 3) continue;
      const double a = signed_area(common);
      if (a <= 0.0) continue;
      area += a;
      double s0 = std::numeric_limits<double>::infinity(), s1 = -s0;
      for (const Vec2& x : common) {
        s0 = std::min(s0, x.x());
        s1 = std::max(s1, x.x());
        t_lo = std::min(t_lo, x.y());
        t_hi = std::max(t_hi, x.y());
      }
      arcs.push_back({s0 / f.radius, (s1 - s0) / f.radius});
    }
  }
  // Positive area: longer than the tolerance in both directions.
  if (area <= 0.0 || t_hi - t_lo <= c.tolerance) return;
  // The extent round the axis is that of the merged arcs (the pieces are single facet pairs,
  // each narrower than the surface they make up): a full circle when they close.
  const std::vector<AngularRange> merged = merge_arcs(arcs, c.tolerance / f.radius);
  double arc_length = merged.empty() ? circumference : 0.0;
  for (const AngularRange& a : merged) arc_length = std::max(arc_length, a.span * f.radius);
  if (area <= c.tolerance * (t_hi - t_lo) || arc_length <= c.tolerance) return;

  Contact contact;
  contact.type = ContactType::cylindrical;
  contact.axis_point = f.origin + t_lo * f.axis;
  contact.axis = f.axis;
  contact.ref = f.e1;
  contact.radius = f.radius;
  contact.a_is_shaft = p->convex;
  contact.points = {f.origin + t_lo * f.axis, f.origin + t_hi * f.axis};
  contact.arcs = merged;
  contact.area = area;
  if (cosmetic) {
    // The common surface was unrolled at face_a's radius, the hole's or the bolt's by the parts'
    // order; the contact is the bolt's cylinder, so its area is measured there.
    contact.area = area * shaft_r / f.radius;
    contact.radius = shaft_r;
    contact.type = ContactType::threaded;
    contact.pitch = cosmetic->pitch;
    contact.hand = Hand::right;
    contact.thread_overlap = shaft_r - hole_r;
    contact.thread_guessed = true;
    contact.thread_name = cosmetic->name;
    contact.thread_point = f.origin + 0.5 * (t_lo + t_hi) * f.axis + shaft_r * f.e1;
  }
  // Threaded when a declaration lies on the common surface (thesis App. A.2 "Threaded"); the
  // declared point is user input, so it is matched within 2% of the radius (of either cylinder
  // of a cosmetic thread). A declaration wins over a guessed size.
  const double slack = std::max(c.tolerance, 0.02 * f.radius) + (shaft_r - hole_r);
  for (const ThreadDeclaration& th : c.threads) {
    const double t = f.axial(th.point);
    const Vec3 foot = f.origin + t * f.axis;
    const Vec3 radial = th.point - foot;
    if (std::abs(radial.norm() - contact.radius) > slack) continue;
    if (t < t_lo - slack || t > t_hi + slack) continue;
    contact.type = ContactType::threaded;
    contact.pitch = th.pitch;
    contact.hand = th.hand;
    contact.thread_guessed = false;
    contact.thread_name = {};
    const Vec3 w = radial.norm() > 0.0 ? Vec3(radial.normalized()) : f.e1;
    contact.thread_point = foot + contact.radius * w;
    break;
  }
  out.push_back(std::move(contact));
}

void cylinder_plane_contact(const RuleContext& c, int face_a, int face_b, bool a_is_cylinder,
                            std::vector<Contact>& out) {
  const PartFeatures& fc = a_is_cylinder ? c.a : c.b;
  const PartFeatures& fp = a_is_cylinder ? c.b : c.a;
  const int face_c = a_is_cylinder ? face_a : face_b;
  const int face_p = a_is_cylinder ? face_b : face_a;
  const auto* cyl = std::get_if<CylindricalSurface>(&fc.part->faces[face_c].surface);
  const PlanarSurface* plane = planar(*fp.part, face_p);
  if (cyl == nullptr || plane == nullptr || !cyl->convex) return;
  const AxisFrame f = frame_of(*cyl);
  const Vec3 n = plane->normal;
  if (std::abs(f.axis.dot(n)) > std::sin(c.angular_tolerance)) return;
  const double h = n.dot(f.origin - plane->origin);
  // The shaft rests on the plane's outside: its surface, or for a fitted face its facets. The
  // line of contact is on the plane, at distance `reach` from the axis.
  const double slack = fit_slack(c, face_a, face_b);
  double reach = f.radius;
  if (std::abs(h - f.radius) > slack) {
    if (!facets_touch_plane(c, fc, face_c, *plane, h, f.radius, slack)) return;
    reach = h;
  }

  // The generator of the cylinder that touches the plane, and where the cylinder face has it.
  const Vec3 w = -n;
  const double theta = std::atan2(f.e2.dot(w), f.e1.dot(w));
  const double s_line = f.radius * theta;
  const double circumference = kTwoPi * f.radius;
  const TriangleMesh& mc = fc.part->mesh;
  std::vector<std::pair<double, double>> along;  // axial intervals of the generator on the face
  for (int t : fc.part->faces[face_c].triangles) {
    const Polygon2 tri = f.unroll(mc, t);
    for (double shift : {0.0, circumference, -circumference}) {
      if (auto r = vertical_interval(tri, s_line + shift, c.tolerance)) along.push_back(*r);
    }
  }
  if (along.empty()) return;  // the touching generator is not on this face (fig. A.3b)
  std::sort(along.begin(), along.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& x : along) {
    if (!merged.empty() && x.first <= merged.back().second + c.tolerance) {
      merged.back().second = std::max(merged.back().second, x.second);
    } else {
      merged.push_back(x);
    }
  }
  // Clip each piece of the generator against the planar face's triangles.
  const Vec3 base = f.origin + reach * w;
  const PlaneFrame frame(*plane);
  const TriangleMesh& mp = fp.part->mesh;
  for (const auto& [t0, t1] : merged) {
    const Vec3 p0 = base + t0 * f.axis, p1 = base + t1 * f.axis;
    const Vec2 a2 = frame.project(p0), b2 = frame.project(p1);
    std::vector<std::pair<double, double>> inside;
    for (int t : fp.part->faces[face_p].triangles) {
      if (auto r = clip_segment_tight(a2, b2, frame.triangle(mp, t), c.tolerance)) {
        inside.push_back(*r);
      }
    }
    std::sort(inside.begin(), inside.end());
    const double length = (p1 - p0).norm();
    std::vector<std::pair<double, double>> pieces;
    for (const auto& x : inside) {
      if (!pieces.empty() && x.first * length <= pieces.back().second * length + c.tolerance) {
        pieces.back().second = std::max(pieces.back().second, x.second);
      } else {
        pieces.push_back(x);
      }
    }
    for (const auto& [s0, s1] : pieces) {
      if ((s1 - s0) * length <= c.tolerance) continue;
      Contact contact;
      contact.type = ContactType::cylinder_plane;
      contact.normal = a_is_cylinder ? w : n;
      contact.points = {p0 + s0 * (p1 - p0), p0 + s1 * (p1 - p0)};
      out.push_back(std::move(contact));
    }
  }
}

void sphere_plane_contact(const RuleContext& c, int face_a, int face_b, bool a_is_sphere,
                          std::vector<Contact>& out) {
  const PartFeatures& fs = a_is_sphere ? c.a : c.b;
  const PartFeatures& fp = a_is_sphere ? c.b : c.a;
  const int face_s = a_is_sphere ? face_a : face_b;
  const int face_p = a_is_sphere ? face_b : face_a;
  const auto* sphere = std::get_if<SphericalSurface>(&fs.part->faces[face_s].surface);
  const PlanarSurface* plane = planar(*fp.part, face_p);
  if (sphere == nullptr || plane == nullptr || !sphere->convex) return;
  const Vec3 n = plane->normal;
  const double h = n.dot(sphere->center - plane->origin);
  const double radial_slack = fit_slack(c, face_a, face_b);
  if (std::abs(h - sphere->radius) > radial_slack &&
      !facets_touch_plane(c, fs, face_s, *plane, h, sphere->radius, radial_slack)) {
    return;
  }
  const Vec3 point = sphere->center - h * n;
  // The point must be on the planar face ...
  const PlaneFrame frame(*plane);
  const Vec2 q = frame.project(point);
  const TriangleMesh& mp = fp.part->mesh;
  bool on_plane = false;
  for (int t : fp.part->faces[face_p].triangles) {
    if (distance_to_convex(q, frame.triangle(mp, t)) <= c.tolerance) {
      on_plane = true;
      break;
    }
  }
  if (!on_plane) return;
  // ... and on the spherical face: the ray from the center towards the plane meets its facets.
  if (!sphere->full) {
    const TriangleMesh& ms = fs.part->mesh;
    bool on_sphere = false;
    for (int t : fs.part->faces[face_s].triangles) {
      const Vec3 a = ms.corner(t, 0), e1 = ms.corner(t, 1) - a, e2 = ms.corner(t, 2) - a;
      const Vec3 pv = (-n).cross(e2);
      const double det = e1.dot(pv);
      if (std::abs(det) < 1e-300) continue;
      const Vec3 s = sphere->center - a;
      const double bu = s.dot(pv) / det;
      const Vec3 qv = s.cross(e1);
      const double bv = (-n).dot(qv) / det;
      const double slack = 1e-9;
      if (bu >= -slack && bv >= -slack && bu + bv <= 1 + slack) {
        on_sphere = true;
        break;
      }
    }
    if (!on_sphere) return;
  }
  Contact contact;
  contact.type = ContactType::sphere_plane;
  contact.normal = a_is_sphere ? Vec3(-n) : n;
  contact.points = {point};
  out.push_back(std::move(contact));
}

}  // namespace grasp::detail
