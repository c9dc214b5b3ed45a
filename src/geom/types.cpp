#include "grasp/geom/types.h"

#include <cmath>
#include <numbers>

namespace grasp {

Pose Pose::from_translation_euler(const Vec3& t, const Vec3& euler_deg) {
  const double k = std::numbers::pi / 180.0;
  const Mat3 r = (Eigen::AngleAxisd(euler_deg.z() * k, Vec3::UnitZ()) *
                  Eigen::AngleAxisd(euler_deg.y() * k, Vec3::UnitY()) *
                  Eigen::AngleAxisd(euler_deg.x() * k, Vec3::UnitX()))
                     .toRotationMatrix();
  return {r, t};
}

Pose Pose::from_translation_axis_angle(const Vec3& t, const Vec3& axis, double angle_deg) {
  const Mat3 r =
      Eigen::AngleAxisd(angle_deg * std::numbers::pi / 180.0, axis.normalized()).toRotationMatrix();
  return {r, t};
}

Vec3 any_perpendicular(const Vec3& n) {
  // Cross with the coordinate axis least aligned with n; ties go to the lowest axis.
  const Vec3 a = n.cwiseAbs();
  Vec3 e = Vec3::UnitX();
  if (a.y() < a.x() && a.y() <= a.z()) {
    e = Vec3::UnitY();
  } else if (a.z() < a.x() && a.z() < a.y()) {
    e = Vec3::UnitZ();
  }
  return n.cross(e).normalized();
}

double tidy(double x, double scale) {
  // A power-of-ten grid 1e-9 of the scale or finer, so that round inputs stay round (50 prints
  // as 50, 0.2 as 0.2) and noise below the grid disappears.
  const double magnitude = scale > 0.0 ? scale : 1.0;
  const double q = std::pow(10.0, std::floor(std::log10(magnitude)) - 9);
  const double r = std::round(x / q) * q;
  if (r == 0.0) return 0.0;  // no negative zero
  // Division by the inverse grid gives the nearest double to the decimal (0.2, not 0.2000..01).
  const double inverse = std::pow(10.0, 9 - std::floor(std::log10(magnitude)));
  return std::round(x * inverse) / inverse;
}

}  // namespace grasp
