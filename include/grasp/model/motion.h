// The motion of one assembly operation, stored as disassembly (docs/design.md): the `moving` side
// travels along it away from the `still` side. The kinds match the JSON of `grasp plan`:
// translation, twist, rotation, path, unspecified (thesis §3.2.4, §3.4.1, §3.5). The one motion
// value type of the library: the sweeper tests it, the planner stores it on AND-arcs, the
// reports print it.
//
//   grasp::Motion up = grasp::Motion::translation({0, 0, 1});
//   grasp::Motion out = grasp::Motion::twist({0, 10, 5}, {-1, 0, 0}, 0.2);  // 0.2 per turn
//   grasp::Motion m = grasp::Motion::from_twist(ray);   // a spanning motion of a freedom cone
//
// Conventions (docs/motions.md):
// - translation: to infinity along the unit `direction`.
// - twist: the screw motion of Twist::screw(axis_point, axis, pitch) continued to infinity:
//   `pitch` is the advance per full turn. Stored canonically with `axis` the direction of
//   advance, so the sign of `pitch` is the hand: > 0 turns right-handed about `axis` (a
//   right-hand thread unscrewing toward +axis), < 0 left-handed. pitch ≠ 0.
// - rotation: right-handed about +axis through axis_point by `angle` radians (0 < angle ≤ 2π),
//   after which the moving side is clear of the still side's bounding box and leaves by
//   translating along the unit `exit` direction to infinity.
// - path: poses of the moving side's frame relative to its assembled pose, outwards.
// - unspecified: a person (or a recorded answer) said the sides separate.
#pragma once

#include <Eigen/Geometry>
#include <compare>
#include <string_view>
#include <vector>

#include "grasp/geom/types.h"
#include "grasp/model/twist.h"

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
  Vec3 axis_point = Vec3::Zero();  // twist, rotation: a point on the axis
  Vec3 axis = Vec3::Zero();        // twist, rotation: unit axis
  double pitch = 0.0;              // twist: advance along `axis` per full turn (signed, ≠ 0)
  double angle = 0.0;              // rotation: radians turned before the exit translation
  Vec3 exit = Vec3::Zero();        // rotation: unit direction of the final translation
  std::vector<PathPose> poses;     // path: from the assembled pose outwards

  // Throw grasp::Error for a zero or non-finite direction or axis, a zero or non-finite pitch, an
  // angle outside (0, 2π]; directions are normalised.
  [[nodiscard]] static Motion translation(const Vec3& direction);
  [[nodiscard]] static Motion twist(const Vec3& axis_point, const Vec3& axis, double pitch);
  [[nodiscard]] static Motion rotation(const Vec3& axis_point, const Vec3& axis,
                                       double angle = 6.283185307179586,
                                       const Vec3& exit = Vec3::UnitZ());
  [[nodiscard]] static Motion path(std::vector<PathPose> poses);
  [[nodiscard]] static Motion unspecified() { return {}; }

  // The motion continuing the infinitesimal twist t (a spanning motion of a freedom cone,
  // thesis §3.4.1): a translation when |ω| ≤ angular_eps·|v| (or ω = 0), otherwise its screw
  // (a rotation, with the default angle and exit, when the pitch per turn is at most
  // `pitch_eps` in size). Throws grasp::Error for the zero twist.
  [[nodiscard]] static Motion from_twist(const Twist& t, double pitch_eps = 0.0,
                                         double angular_eps = 1e-12);

  // Whether a sweep can test it (translation, twist or rotation).
  [[nodiscard]] bool sweepable() const {
    return type == MotionType::translation || type == MotionType::twist ||
           type == MotionType::rotation;
  }
  // The same relative motion seen from the other side: `still` travelling away from `moving`.
  // Defined for translations (−direction) and twists (the reversed axis, the same pitch); throws
  // grasp::Error for the other kinds.
  [[nodiscard]] Motion reversed() const;

  // Exact, field by field (the sweep cache key is the motion as given); paths compare by size
  // and poses.
  friend bool operator==(const Motion& a, const Motion& b);
  friend bool operator<(const Motion& a, const Motion& b);
};

}  // namespace grasp
