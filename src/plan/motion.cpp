#include "grasp/plan/motion.h"

#include <cmath>
#include <string>
#include <utility>

#include "grasp/model/error.h"

namespace grasp {

std::string_view to_string(MotionType t) {
  switch (t) {
    case MotionType::translation: return "translation";
    case MotionType::twist: return "twist";
    case MotionType::rotation: return "rotation";
    case MotionType::path: return "path";
    case MotionType::unspecified: return "unspecified";
  }
  return "unspecified";
}

namespace {
Vec3 unit(const Vec3& v, const char* what) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) throw Error(std::string("motion: zero or non-finite ") + what);
  return v / n;
}
}  // namespace

Motion Motion::translation(const Vec3& direction) {
  Motion m;
  m.type = MotionType::translation;
  m.direction = unit(direction, "translation direction");
  return m;
}

Motion Motion::twist(const Vec3& axis_point, const Vec3& axis, double pitch) {
  Motion m;
  m.type = MotionType::twist;
  m.axis_point = axis_point;
  m.axis = unit(axis, "twist axis");
  m.pitch = pitch;
  return m;
}

Motion Motion::rotation(const Vec3& axis_point, const Vec3& axis) {
  Motion m;
  m.type = MotionType::rotation;
  m.axis_point = axis_point;
  m.axis = unit(axis, "rotation axis");
  return m;
}

Motion Motion::path(std::vector<PathPose> poses) {
  if (poses.empty()) throw Error("motion: a path needs at least one pose");
  Motion m;
  m.type = MotionType::path;
  m.poses = std::move(poses);
  return m;
}

}  // namespace grasp
