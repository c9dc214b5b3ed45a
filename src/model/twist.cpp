#include "grasp/model/twist.h"

#include <numbers>

#include "grasp/model/error.h"

namespace grasp {

Twist Twist::translation(const Vec3& d) { return {d, Vec3::Zero()}; }

Twist Twist::rotation(const Vec3& point, const Vec3& axis) {
  if (axis.norm() == 0.0) throw Error("Twist::rotation: zero axis");
  const Vec3 w = axis.normalized();
  // The axis point must stay put: v + ω × point = 0.
  return {-w.cross(point), w};
}

Twist Twist::screw(const Vec3& point, const Vec3& axis, double pitch) {
  Twist t = rotation(point, axis);
  t.v += pitch / (2.0 * std::numbers::pi) * t.omega;
  return t;
}

Twist Twist::from_vector(const Vec6& x) { return {x.head<3>(), x.tail<3>()}; }

Vec6 Twist::as_vector() const {
  Vec6 x;
  x << v, omega;
  return x;
}

Twist::Screw Twist::screw_axis() const {
  const double w2 = omega.squaredNorm();
  if (w2 == 0.0) throw Error("Twist::screw_axis: a translation has no screw axis");
  Screw s;
  s.axis = omega / std::sqrt(w2);
  // v = h ω − ω × c with c ⟂ ω gives h = ω·v/|ω|², c = ω × v/|ω|².
  s.pitch = 2.0 * std::numbers::pi * omega.dot(v) / w2;
  s.point = omega.cross(v) / w2;
  return s;
}

}  // namespace grasp
