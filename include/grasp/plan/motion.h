// The motion of one assembly operation, stored as disassembly (DESIGN.md): the `moving` side
// travels along it to infinity away from the `still` side. The kinds match the JSON of
// `grasp plan`: translation, twist, rotation, path, unspecified (thesis §3.2.4, §3.5).
//
//   grasp::Motion m = grasp::Motion::translation({0, 0, 1});
//   if (m.type == grasp::MotionType::translation) use(m.direction);
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "grasp/geom/types.h"

namespace grasp {

enum class MotionType { translation, twist, rotation, path, unspecified };
// "translation", "twist", "rotation", "path", "unspecified" (the JSON names).
[[nodiscard]] std::string_view to_string(MotionType t);

// One placement along a path: where the moving side's frame is, relative to its assembled pose.
struct PathPose {
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond quaternion = Eigen::Quaterniond::Identity();
};

struct Motion {
  MotionType type = MotionType::unspecified;
  Vec3 direction = Vec3::Zero();   // translation: unit direction
  Vec3 axis_point = Vec3::Zero();  // twist, rotation: a point on the screw axis
  Vec3 axis = Vec3::Zero();        // twist, rotation: unit axis
  double pitch = 0.0;              // twist: advance along `axis` per radian of turn
  std::vector<PathPose> poses;     // path: from the assembled pose outwards

  // Throw grasp::Error for a zero direction or axis; directions are normalised.
  [[nodiscard]] static Motion translation(const Vec3& direction);
  [[nodiscard]] static Motion twist(const Vec3& axis_point, const Vec3& axis, double pitch);
  [[nodiscard]] static Motion rotation(const Vec3& axis_point, const Vec3& axis);
  [[nodiscard]] static Motion path(std::vector<PathPose> poses);
  // A person (or a recorded answer) said the sides separate, without saying how.
  [[nodiscard]] static Motion unspecified() { return {}; }
};

}  // namespace grasp
