#include "grasp/model/motion.h"

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include "grasp/model/error.h"

namespace grasp {

std::string_view to_string(MotionType t) {
  switch (t) {
    case MotionType::translation:
      return "translation";
    case MotionType::twist:
      return "twist";
    case MotionType::rotation:
      return "rotation";
    case MotionType::path:
      return "path";
    case MotionType::unspecified:
      return "unspecified";
  }
  return "unspecified";
}

namespace {

Vec3 unit(const Vec3& v, const char* what) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n))
    throw Error(std::string("motion: zero or non-finite ") + what);
  return v / n;
}

auto key(const Vec3& v) { return std::make_tuple(v.x(), v.y(), v.z()); }

auto key(const PathPose& p) {
  const Eigen::Quaterniond& q = p.quaternion;
  return std::make_tuple(key(p.position), q.w(), q.x(), q.y(), q.z());
}

auto key(const Motion& m) {
  return std::make_tuple(static_cast<int>(m.type), key(m.direction), key(m.axis_point), key(m.axis),
                         m.pitch, m.angle, key(m.exit), m.poses.size());
}

}  // namespace

Motion Motion::translation(const Vec3& direction) {
  Motion m;
  m.type = MotionType::translation;
  m.direction = unit(direction, "translation direction");
  return m;
}

Motion Motion::twist(const Vec3& axis_point, const Vec3& axis, double pitch) {
  if (pitch == 0.0 || !std::isfinite(pitch))
    throw Error("motion: a twist needs a non-zero finite pitch (a rotation has none)");
  if (!axis_point.allFinite()) throw Error("motion: non-finite twist axis point");
  Motion m;
  m.type = MotionType::twist;
  m.axis_point = axis_point;
  m.axis = unit(axis, "twist axis");
  // Canonical form: the axis points where the screw advances; the pitch's sign is the hand.
  if (pitch < 0.0) m.axis = -m.axis;
  m.pitch = pitch;
  return m;
}

Motion Motion::rotation(const Vec3& axis_point, const Vec3& axis, double angle, const Vec3& exit) {
  if (!(angle > 0.0) || angle > 2.0 * std::numbers::pi + 1e-12 || !std::isfinite(angle))
    throw Error("motion: a rotation angle must be in (0, 2π]");
  if (!axis_point.allFinite()) throw Error("motion: non-finite rotation axis point");
  Motion m;
  m.type = MotionType::rotation;
  m.axis_point = axis_point;
  m.axis = unit(axis, "rotation axis");
  m.angle = angle;
  m.exit = unit(exit, "rotation exit direction");
  return m;
}

Motion Motion::path(std::vector<PathPose> poses) {
  if (poses.empty()) throw Error("motion: a path needs at least one pose");
  Motion m;
  m.type = MotionType::path;
  m.poses = std::move(poses);
  return m;
}

Motion Motion::from_twist(const Twist& t, double pitch_eps, double angular_eps) {
  const double w = t.omega.norm(), v = t.v.norm();
  if (w == 0.0 && v == 0.0) throw Error("motion: the zero twist is no motion");
  if (w <= angular_eps * v) return translation(t.v);
  const Twist::Screw s = t.screw_axis();
  if (std::abs(s.pitch) <= pitch_eps) return rotation(s.point, s.axis);
  return twist(s.point, s.axis, s.pitch);
}

Motion Motion::reversed() const {
  switch (type) {
    case MotionType::translation:
      return translation(-direction);
    case MotionType::twist: {
      Motion m = *this;
      m.axis = -axis;
      return m;
    }
    default:
      break;
  }
  throw Error(std::string("motion: a ") + std::string(to_string(type)) + " cannot be reversed");
}

bool operator==(const Motion& a, const Motion& b) {
  if (key(a) != key(b)) return false;
  for (std::size_t i = 0; i < a.poses.size(); ++i)
    if (key(a.poses[i]) != key(b.poses[i])) return false;
  return true;
}

bool operator<(const Motion& a, const Motion& b) {
  if (key(a) != key(b)) return key(a) < key(b);
  for (std::size_t i = 0; i < a.poses.size(); ++i)
    if (key(a.poses[i]) != key(b.poses[i])) return key(a.poses[i]) < key(b.poses[i]);
  return false;
}

}  // namespace grasp
