// Contacts of a ball with curved faces (beyond the thesis' list, App. A.2): a ball in a bore or on
// a shaft (cylinder), in a conical seat or on a cone, in a bearing race's toroidal groove or on
// an O-ring (torus), on another ball or in a spherical socket.
//
// Derivation. A cylinder, a cone and a torus are surfaces of revolution about an axis u; in the
// meridian half-plane through the ball's centre c (coordinates r = distance from the axis, z =
// along it) each is a profile curve — a line r = R, a line through the apex at the half-angle, a
// circle of the tube's radius about (R, z₀) — and the ball is a circle of radius ρ about c's
// (r, z). The ball touches the face from outside exactly when c lies at distance ρ from the
// profile on the side of the face's outward normal: then the contact is the foot F of c on the
// profile, with the face's normal there. If c is off the axis, the meridian plane is unique and
// the contact is the point F. If c is on the axis, every meridian plane gives the same F: the
// contact is the ring swept by F about the axis (a ball in a bore of its radius, in a conical
// seat, in the hole of a ring). A ball whose centre lies on a groove's centre circle with the
// groove's radius equals its own (a conformal groove) touches the whole arc of the tube's circle
// in c's meridian plane that the face covers. Ball–ball and ball–socket contacts are points on
// the line of centres, and a ball in a socket of its own radius about the same centre touches
// the socket's whole face.
// Rings, arcs and patches become point-plane constraints at sample points (every 15° of a ring or
// an arc, up to 24 points of a patch spread by farthest-point selection), each with the face's
// normal there; a sample counts only where it lies on both faces (within the tolerance plus the
// mesh deflection of their triangles), so a partial face (a groove's flanks, a seat's bevel) gives
// only its part. The freedom of a ball in a conformal groove is then that of the samples'
// constraints: the ball can roll and spin, and cannot translate across the groove.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <variant>

#include "contact/detail/rules.h"
#include "grasp/geom/distance.h"

namespace grasp::detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kRingSamples = 24;   // every 15°
constexpr int kPatchSamples = 24;  // points of a ball-in-socket patch

struct Foot {
  double r = 0.0, z = 0.0;    // the foot of c on the profile, meridian coordinates
  double nr = 0.0, nz = 0.0;  // the face's outward unit normal there
};

// A surface of revolution seen in its meridian half-plane.
struct Revolution {
  Vec3 origin = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  Vec3 ref = Vec3::UnitX();
  // The foot of the meridian point (r, z) on the profile, if the profile has one there.
  std::optional<Foot> (*foot)(const Revolution&, double r, double z) = nullptr;
  double radius = 0.0;      // cylinder: R; torus: the centre circle's radius
  double tube = 0.0;        // torus: the tube's radius
  double half_angle = 0.0;  // cone
  bool convex = true;
  bool torus = false;
};

std::optional<Foot> cylinder_foot(const Revolution& s, double, double z) {
  return Foot{s.radius, z, s.convex ? 1.0 : -1.0, 0.0};
}

// Cone with apex at z = 0 of the frame, opening towards +z.
std::optional<Foot> cone_foot(const Revolution& s, double r, double z) {
  const double sa = std::sin(s.half_angle), ca = std::cos(s.half_angle);
  const double along = r * sa + z * ca;  // along the generator (sin α, cos α)
  if (along <= 0.0) return std::nullopt;
  const double sign = s.convex ? 1.0 : -1.0;
  return Foot{along * sa, along * ca, sign * ca, -sign * sa};
}

// Torus whose tube circle is centred at (radius, 0) in the meridian plane.
std::optional<Foot> torus_foot(const Revolution& s, double r, double z) {
  const double vr = r - s.radius, vz = z;
  const double len = std::hypot(vr, vz);
  if (len == 0.0) return std::nullopt;  // the tube's centre: the conformal case, handled apart
  const double sign = s.convex ? 1.0 : -1.0;
  return Foot{s.radius + s.tube * vr / len, s.tube * vz / len, sign * vr / len, sign * vz / len};
}

std::optional<Revolution> revolution_of(const Surface& surface) {
  Revolution s;
  if (const auto* c = std::get_if<CylindricalSurface>(&surface)) {
    s.origin = c->axis_point;
    s.axis = c->axis.normalized();
    s.ref = c->ref;
    s.radius = c->radius;
    s.convex = c->convex;
    s.foot = cylinder_foot;
  } else if (const auto* k = std::get_if<ConicalSurface>(&surface)) {
    s.origin = k->apex;
    s.axis = k->axis.normalized();
    s.ref = k->ref;
    s.half_angle = k->half_angle;
    s.convex = k->convex;
    s.foot = cone_foot;
  } else if (const auto* t = std::get_if<ToroidalSurface>(&surface)) {
    s.origin = t->center;
    s.axis = t->axis.normalized();
    s.ref = t->ref;
    s.radius = t->major_radius;
    s.tube = t->minor_radius;
    s.convex = t->convex;
    s.torus = true;
    s.foot = torus_foot;
  } else {
    return std::nullopt;
  }
  Vec3 e1 = s.ref - s.ref.dot(s.axis) * s.axis;
  s.ref = e1.norm() > 1e-12 ? Vec3(e1.normalized()) : any_perpendicular(s.axis);
  return s;
}

// The length tolerance for comparing the radii, centres and axes of two faces: L plus the fit
// errors of faces fitted to mesh facets (fit_curved_faces; 0 for exact faces), as the cylinder
// rules allow (docs/tolerances.md).
double fit_slack(const RuleContext& c, int face_a, int face_b) {
  return c.tolerance + c.a.part->faces[face_a].fit_error + c.b.part->faces[face_b].fit_error;
}

// The same for a ball's face and another face, `a_is_ball` saying which part holds the ball.
double ball_slack(const RuleContext& c, int face_ball, int face_other, bool a_is_ball) {
  return a_is_ball ? fit_slack(c, face_ball, face_other) : fit_slack(c, face_other, face_ball);
}

// Whether p lies within `slack` of one of the face's triangles.
bool on_face(const Part& part, int face, const Vec3& p, double slack) {
  const TriangleMesh& m = part.mesh;
  for (int t : part.faces[face].triangles) {
    if ((closest_point_on_triangle(p, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)) - p).norm() <=
        slack)
      return true;
  }
  return false;
}

struct Sample {
  Vec3 point;
  Vec3 normal;  // outward normal of face_other (the non-ball face, the socket) at point
};

// The contact of the samples that lie on both faces, seen from part a. `face_ball` is the face
// whose outward normal is the samples' reversed (the ball; in coaxial pairs, the first face).
void emit(const RuleContext& c, int face_ball, int face_other, bool a_is_ball,
          const std::vector<Sample>& samples, std::vector<Contact>& out) {
  const PartFeatures& fb = a_is_ball ? c.a : c.b;
  const PartFeatures& fo = a_is_ball ? c.b : c.a;
  const double slack_ball = c.tolerance + fb.deflection;
  const double slack_other = c.tolerance + fo.deflection;
  Contact contact;
  contact.type = ContactType::curved;
  contact.surfaces = {surface_type(c.a.part->faces[a_is_ball ? face_ball : face_other].surface),
                      surface_type(c.b.part->faces[a_is_ball ? face_other : face_ball].surface)};
  for (const Sample& s : samples) {
    if (!on_face(*fo.part, face_other, s.point, slack_other)) continue;
    if (!on_face(*fb.part, face_ball, s.point, slack_ball)) continue;
    contact.points.push_back(s.point);
    // The ball's outward normal is the other face's reversed.
    contact.normals.push_back(a_is_ball ? Vec3(-s.normal) : s.normal);
  }
  if (contact.points.empty()) return;
  contact.normal = contact.normals.front();
  out.push_back(std::move(contact));
}

// Ball (center, rho) against a cylinder, cone or torus face.
void ball_revolution(const RuleContext& c, int face_ball, int face_other, bool a_is_ball,
                     const SphericalSurface& ball, const Revolution& s, std::vector<Contact>& out) {
  const double tol = ball_slack(c, face_ball, face_other, a_is_ball);
  const Vec3 d = ball.center - s.origin;
  const double z = s.axis.dot(d);
  const Vec3 w = d - z * s.axis;
  const double r = w.norm();
  const bool on_axis = r <= tol;
  const Vec3 e2 = s.axis.cross(s.ref);
  const auto meridian = [&](double theta) {
    return std::cos(theta) * s.ref + std::sin(theta) * e2;
  };
  const auto point_at = [&](const Vec3& e, double fr, double fz) {
    return Vec3(s.origin + fz * s.axis + fr * e);
  };
  std::vector<Sample> samples;
  // The conformal groove: the ball's centre on the tube's centre circle, radii equal.
  if (s.torus && !s.convex && std::abs(s.tube - ball.radius) <= tol &&
      std::hypot(r - s.radius, z) <= tol && !on_axis) {
    const Vec3 e = w / r;
    for (int k = 0; k < kRingSamples; ++k) {
      const double phi = kTwoPi * k / kRingSamples;
      const Vec3 radial = std::cos(phi) * e + std::sin(phi) * s.axis;
      const Vec3 p = ball.center + ball.radius * radial;
      samples.push_back({p, -radial});  // the groove's outward normal points to its centre
    }
    emit(c, face_ball, face_other, a_is_ball, samples, out);
    return;
  }
  const std::optional<Foot> f = s.foot(s, r, z);
  if (!f) return;
  // The ball's centre must sit at distance rho from the foot, along the face's outward normal.
  if (std::hypot(r - (f->r + ball.radius * f->nr), z - (f->z + ball.radius * f->nz)) > tol) return;
  if (on_axis) {
    if (f->r <= tol) return;  // a ball on a cone's apex: a point of no defined normal
    for (int k = 0; k < kRingSamples; ++k) {
      const Vec3 e = meridian(kTwoPi * k / kRingSamples);
      samples.push_back({point_at(e, f->r, f->z), Vec3(f->nr * e + f->nz * s.axis)});
    }
  } else {
    const Vec3 e = w / r;
    samples.push_back({point_at(e, f->r, f->z), Vec3(f->nr * e + f->nz * s.axis)});
  }
  emit(c, face_ball, face_other, a_is_ball, samples, out);
}

// Ball against a ball (both convex) or in a socket (the other concave).
void ball_sphere(const RuleContext& c, int face_ball, int face_other, bool a_is_ball,
                 const SphericalSurface& ball, const SphericalSurface& other,
                 std::vector<Contact>& out) {
  const double tol = ball_slack(c, face_ball, face_other, a_is_ball);
  const Vec3 d = other.center - ball.center;
  const double dist = d.norm();
  std::vector<Sample> samples;
  if (other.convex) {
    if (std::abs(dist - (ball.radius + other.radius)) > tol || dist == 0.0) return;
    const Vec3 u = d / dist;
    samples.push_back({ball.center + ball.radius * u, -u});
  } else if (dist <= tol && std::abs(other.radius - ball.radius) <= tol) {
    // Same centre, same radius: the socket's whole face, by farthest-point samples of its
    // triangles' centroids (the rim first, so the constraints span the face).
    const PartFeatures& fo = a_is_ball ? c.b : c.a;
    const TriangleMesh& m = fo.part->mesh;
    std::vector<Vec3> dirs;
    for (int t : fo.part->faces[face_other].triangles) {
      const Vec3 q = (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2)) / 3.0 - other.center;
      if (q.norm() > 0.0) dirs.push_back(q.normalized());
    }
    if (dirs.empty()) return;
    std::vector<double> gap(dirs.size(), std::numeric_limits<double>::infinity());
    std::size_t next = 0;
    for (int k = 0; k < kPatchSamples && k < static_cast<int>(dirs.size()); ++k) {
      const Vec3 u = dirs[next];
      samples.push_back({other.center + other.radius * u, -u});
      std::size_t far = 0;
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        gap[i] = std::min(gap[i], (dirs[i] - u).norm());
        if (gap[i] > gap[far]) far = i;
      }
      if (gap[far] <= 0.0) break;
      next = far;
    }
  } else {
    // A smaller ball inside a socket: the point where the line of centres leaves the socket.
    if (dist == 0.0 || std::abs(dist - (other.radius - ball.radius)) > tol) return;
    const Vec3 u = -d / dist;  // from the socket's centre towards the ball's
    samples.push_back({other.center + other.radius * u, -u});
  }
  emit(c, face_ball, face_other, a_is_ball, samples, out);
}

// Rings every 15° about (origin, axis) at meridian point (r, z), with outward normal (nr, nz) of
// the face that the normals describe.
std::vector<Sample> ring(const Revolution& s, double r, double z, double nr, double nz) {
  const Vec3 e2 = s.axis.cross(s.ref);
  std::vector<Sample> samples;
  for (int k = 0; k < kRingSamples; ++k) {
    const double theta = kTwoPi * k / kRingSamples;
    const Vec3 e = std::cos(theta) * s.ref + std::sin(theta) * e2;
    samples.push_back({Vec3(s.origin + z * s.axis + r * e), Vec3(nr * e + nz * s.axis)});
  }
  return samples;
}

bool coaxial(const Revolution& x, const Vec3& point, const Vec3& axis, double tol, double ang) {
  return x.axis.cross(axis).norm() <= std::sin(ang) &&
         (point - x.origin - x.axis.dot(point - x.origin) * x.axis).norm() <= tol;
}

}  // namespace

void coaxial_contact(const RuleContext& c, int face_a, int face_b, std::vector<Contact>& out) {
  const Surface& sa = c.a.part->faces[face_a].surface;
  const Surface& sb = c.b.part->faces[face_b].surface;
  const double tol = fit_slack(c, face_a, face_b);
  // A torus (an O-ring, a fillet) on a plane ⟂ its axis or in a coaxial bore / on a shaft.
  const auto torus_with = [&](const ToroidalSurface& t, const Surface& other, int face_t,
                              int face_o, bool a_is_torus) {
    if (!t.convex) return;
    const std::optional<Revolution> rt = revolution_of(Surface{t});
    std::vector<Sample> samples;  // normals: the other face's
    if (const auto* p = std::get_if<PlanarSurface>(&other)) {
      if (p->normal.cross(rt->axis).norm() > std::sin(c.angular_tolerance)) return;
      const double h = p->normal.dot(rt->origin - p->origin);  // torus centre above the plane
      if (std::abs(h - t.minor_radius) > tol) return;
      const double z = -h * rt->axis.dot(p->normal);  // the plane's height along the axis
      const double nz = rt->axis.dot(p->normal);
      samples = ring(*rt, t.major_radius, z, 0.0, nz > 0 ? 1.0 : -1.0);
    } else if (const auto* cy = std::get_if<CylindricalSurface>(&other)) {
      if (!coaxial(*rt, cy->axis_point, cy->axis.normalized(), tol, c.angular_tolerance)) return;
      if (!cy->convex && std::abs(cy->radius - (t.major_radius + t.minor_radius)) <= tol) {
        samples = ring(*rt, cy->radius, 0.0, -1.0, 0.0);  // in a bore: its wall faces inwards
      } else if (cy->convex && std::abs(cy->radius - (t.major_radius - t.minor_radius)) <= tol) {
        samples = ring(*rt, cy->radius, 0.0, 1.0, 0.0);  // on a shaft
      } else {
        return;
      }
    } else {
      return;
    }
    emit(c, face_t, face_o, a_is_torus, samples, out);
  };
  if (const auto* t = std::get_if<ToroidalSurface>(&sa)) {
    torus_with(*t, sb, face_a, face_b, true);
    return;
  }
  if (const auto* t = std::get_if<ToroidalSurface>(&sb)) {
    torus_with(*t, sa, face_b, face_a, false);
    return;
  }
  // A taper in its seat: coaxial cones of one apex and half-angle, one convex and one concave,
  // over a common axial interval; rings at both ends of it (the constraints of a surface of
  // revolution are those of its end circles, as for a cylinder, thesis §3.1.4).
  const auto* ka = std::get_if<ConicalSurface>(&sa);
  const auto* kb = std::get_if<ConicalSurface>(&sb);
  if (ka == nullptr || kb == nullptr || ka->convex == kb->convex) return;
  if (ka->axis.normalized().dot(kb->axis.normalized()) < std::cos(c.angular_tolerance)) return;
  if ((ka->apex - kb->apex).norm() > tol) return;
  if (std::abs(ka->half_angle - kb->half_angle) > c.angular_tolerance) return;
  const double t0 = std::max(ka->t_min, kb->t_min), t1 = std::min(ka->t_max, kb->t_max);
  if (t1 - t0 <= c.tolerance) return;
  const std::optional<Revolution> rb = revolution_of(sb);
  const double sa_ = std::sin(rb->half_angle), ca = std::cos(rb->half_angle);
  const double sign = kb->convex ? 1.0 : -1.0;  // b's outward normal (sign·cos α, −sign·sin α)
  std::vector<Sample> samples;
  for (double t : {t0, t1}) {
    const std::vector<Sample> r = ring(*rb, t * sa_ / ca, t, sign * ca, -sign * sa_);
    samples.insert(samples.end(), r.begin(), r.end());
  }
  emit(c, face_a, face_b, true, samples, out);
}

void sphere_curved_contact(const RuleContext& c, int face_a, int face_b, bool a_is_sphere,
                           std::vector<Contact>& out) {
  const Part& ball_part = a_is_sphere ? *c.a.part : *c.b.part;
  const Part& other_part = a_is_sphere ? *c.b.part : *c.a.part;
  const int face_ball = a_is_sphere ? face_a : face_b;
  const int face_other = a_is_sphere ? face_b : face_a;
  const auto* ball = std::get_if<SphericalSurface>(&ball_part.faces[face_ball].surface);
  if (ball == nullptr || !ball->convex) return;
  const Surface& other = other_part.faces[face_other].surface;
  if (const auto* s = std::get_if<SphericalSurface>(&other)) {
    ball_sphere(c, face_ball, face_other, a_is_sphere, *ball, *s, out);
  } else if (const std::optional<Revolution> rev = revolution_of(other)) {
    ball_revolution(c, face_ball, face_other, a_is_sphere, *ball, *rev, out);
  }
}

}  // namespace grasp::detail
