// Twists: infinitesimal rigid motions about the world origin (thesis §3.1.2, §3.3; docs/design.md).
//
//   grasp::Twist lift = grasp::Twist::translation({0, 0, 1});
//   grasp::Twist turn = grasp::Twist::rotation(axis_point, {0, 0, 1});
//   grasp::Twist screw = grasp::Twist::screw(axis_point, {1, 0, 0}, 0.2);  // right hand
//   grasp::Vec3 dp = screw.velocity_at(p);                                  // v + ω × p
//
// A point p moves with v + ω × p; the point-plane constraint row [nᵀ, (p × n)ᵀ] applied to
// (v, ω) is n · velocity_at(p).
#pragma once

#include <Eigen/Dense>

#include "grasp/geom/types.h"

namespace grasp {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct Twist {
  Vec3 v = Vec3::Zero();      // velocity of the point at the world origin
  Vec3 omega = Vec3::Zero();  // angular velocity

  // Pure translation along d (not normalised).
  [[nodiscard]] static Twist translation(const Vec3& d);
  // Rotation at unit rate (right-handed about +axis) about the line through `point` along `axis`.
  [[nodiscard]] static Twist rotation(const Vec3& point, const Vec3& axis);
  // Screw about the line through `point` along `axis` with `pitch` = advance per turn: one radian
  // of right-handed rotation about +axis advances pitch/2π along +axis (a right-hand thread
  // driven forward, as contact/constraints.cpp models thread flanks); negative pitch = left hand.
  [[nodiscard]] static Twist screw(const Vec3& point, const Vec3& axis, double pitch);
  [[nodiscard]] static Twist from_vector(const Vec6& x);

  [[nodiscard]] Vec3 velocity_at(const Vec3& p) const { return v + omega.cross(p); }
  [[nodiscard]] Vec6 as_vector() const;
  [[nodiscard]] bool is_translation(double angular_eps = 1e-12) const {
    return omega.norm() <= angular_eps;
  }

  // The screw axis of a twist with ω ≠ 0: the point of the axis nearest the origin, the unit
  // axis (along ω) and the pitch (advance per turn). Throws grasp::Error for a translation.
  struct Screw {
    Vec3 point = Vec3::Zero();
    Vec3 axis = Vec3::Zero();
    double pitch = 0.0;
  };
  [[nodiscard]] Screw screw_axis() const;

  friend Twist operator*(double s, const Twist& t) { return {s * t.v, s * t.omega}; }
  friend Twist operator+(const Twist& a, const Twist& b) { return {a.v + b.v, a.omega + b.omega}; }
  friend Twist operator-(const Twist& t) { return {-t.v, -t.omega}; }
};

}  // namespace grasp
