// Point-plane constraints of contacts (thesis §3.1.3–3.1.4).
#include <cmath>
#include <numbers>

#include "contact/detail/rules.h"

namespace grasp::detail {
namespace {

// Angles at which a cylindrical contact is replaced by tangent planes. A full circle needs three
// planes 120° apart (the "round peg in a triangular hole" of §3.1.4). A partial surface needs its
// two end generators and enough between them that no gap reaches 180°: a radial direction
// violates no constraint only if it lies in a gap of 180° or more.
std::vector<double> tangent_angles(const std::vector<AngularRange>& arcs) {
  if (arcs.empty()) return {0.0, 2.0 * std::numbers::pi / 3.0, 4.0 * std::numbers::pi / 3.0};
  std::vector<double> angles;
  for (const AngularRange& arc : arcs) {
    const int pieces = std::max(1, static_cast<int>(std::ceil(arc.span / (std::numbers::pi / 2))));
    for (int k = 0; k <= pieces; ++k) angles.push_back(arc.start + arc.span * k / pieces);
  }
  return angles;
}

}  // namespace

void append_constraints(const Contact& contact, int a, int b,
                        std::vector<PointPlaneConstraint>& out) {
  // normal_a is a's outward normal at p, so b's outward normal there is its opposite.
  auto add = [&](const Vec3& p, const Vec3& normal_a) {
    out.push_back({a, b, p, -normal_a});
    out.push_back({b, a, p, normal_a});
  };
  switch (contact.type) {
    case ContactType::planar:
    case ContactType::cylinder_plane:
    case ContactType::sphere_plane:
    case ContactType::edge:
    case ContactType::point:
      for (const Vec3& p : contact.points) add(p, contact.normal);
      break;
    case ContactType::curved:
      for (std::size_t i = 0; i < contact.points.size() && i < contact.normals.size(); ++i)
        add(contact.points[i], contact.normals[i]);
      break;
    case ContactType::clearance:
    case ContactType::interference:
      break;  // connectivity only: no constraint
    case ContactType::cylindrical:
    case ContactType::threaded: {
      const Vec3 axis = contact.axis.normalized();
      const Vec3 e1 = contact.ref;
      const Vec3 e2 = axis.cross(e1);
      for (double theta : tangent_angles(contact.arcs)) {
        const Vec3 w = std::cos(theta) * e1 + std::sin(theta) * e2;
        const Vec3 normal_a = contact.a_is_shaft ? w : Vec3(-w);
        for (const Vec3& on_axis : contact.points) add(on_axis + contact.radius * w, normal_a);
      }
      if (contact.type == ContactType::threaded) {
        // The screw motion moves the thread point with velocity h·axis + r·tangent (h = pitch/2π,
        // negative for a left-hand thread); the two thread flanks are the planes through the point
        // that contain this velocity, with opposing normals (§3.1.4, fig. 3.5c).
        const Vec3 q = contact.thread_point;
        const Vec3 foot = contact.points[0] + axis.dot(q - contact.points[0]) * axis;
        const Vec3 radial = (q - foot).normalized();
        const Vec3 tangent = axis.cross(radial);
        const double h =
            (contact.hand == Hand::right ? 1.0 : -1.0) * contact.pitch / (2.0 * std::numbers::pi);
        const Vec3 flank = (contact.radius * axis - h * tangent).normalized();
        add(q, flank);
        add(q, -flank);
      }
      break;
    }
  }
}

}  // namespace grasp::detail
