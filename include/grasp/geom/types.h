// Basic geometric value types: vectors, rigid poses and axis-aligned boxes.
//
//   grasp::Pose p = grasp::Pose::from_translation_euler({0, 0, 75}, {0, 90, 0});
//   grasp::Vec3 q = p.apply({1, 0, 0});
//
// One scalar type (double) throughout; tolerances are explicit lengths (docs/tolerances.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>

namespace grasp {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// A rigid placement x ↦ R x + t.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  [[nodiscard]] Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
  [[nodiscard]] Vec3 apply_direction(const Vec3& d) const { return rotation * d; }
  // (this ∘ inner): first inner, then this.
  [[nodiscard]] Pose compose(const Pose& inner) const {
    return {rotation * inner.rotation, rotation * inner.translation + translation};
  }
  [[nodiscard]] bool is_identity() const {
    return rotation.isIdentity(0.0) && translation.isZero(0.0);
  }
  // Rotation given as successive rotations about the fixed x, y, z axes, in degrees
  // (R = Rz * Ry * Rx), then the translation; the convention of the thesis' CSG nodes.
  static Pose from_translation_euler(const Vec3& t, const Vec3& euler_deg);
  // Rotation by angle_deg about a unit axis, then the translation.
  static Pose from_translation_axis_angle(const Vec3& t, const Vec3& axis, double angle_deg);
};

// Axis-aligned box; empty when lo > hi in some coordinate.
struct Box3 {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  [[nodiscard]] bool empty() const { return (lo.array() > hi.array()).any(); }
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Box3& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  [[nodiscard]] Box3 inflated(double r) const {
    return {lo - Vec3::Constant(r), hi + Vec3::Constant(r)};
  }
  [[nodiscard]] bool overlaps(const Box3& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
  [[nodiscard]] Vec3 center() const { return 0.5 * (lo + hi); }
  [[nodiscard]] Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(hi - lo); }
  [[nodiscard]] double diagonal() const { return size().norm(); }
};

// A unit vector perpendicular to the unit vector n (deterministic choice).
[[nodiscard]] Vec3 any_perpendicular(const Vec3& n);

// Snaps a value to a grid of 1e-9 relative to `scale` and rounds tiny values to zero, so that
// printed coordinates do not show floating-point noise (-0, 1e-17). Used only for output.
[[nodiscard]] double tidy(double x, double scale);

}  // namespace grasp
