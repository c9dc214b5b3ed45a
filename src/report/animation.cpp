#include "grasp/report/animation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace grasp {
namespace {

// Bounding box of a set of parts' vertices (assembled pose).
Box3 parts_box(const Assembly& assembly, const PartSet& parts) {
  Box3 box;
  parts.for_each([&](int p) {
    for (const Vec3& v : assembly.parts[p].mesh.vertices) box.extend(v);
  });
  return box;
}

// How far the moving side must go along unit d (after `placement`) before every one of its
// vertices lies beyond every vertex of the still side: max_still(s·d) − min_moving(m·d), at least
// 0. The half-space test is conservative (the two sides' hulls are then apart).
double clearance_along(const Assembly& assembly, const PartSet& moving, const PartSet& still,
                       const Vec3& d, const Eigen::Isometry3d& placement) {
  double still_max = -std::numeric_limits<double>::infinity();
  double moving_min = std::numeric_limits<double>::infinity();
  still.for_each([&](int p) {
    for (const Vec3& v : assembly.parts[p].mesh.vertices) still_max = std::max(still_max, v.dot(d));
  });
  moving.for_each([&](int p) {
    for (const Vec3& v : assembly.parts[p].mesh.vertices)
      moving_min = std::min(moving_min, (placement * v).dot(d));
  });
  if (!std::isfinite(still_max) || !std::isfinite(moving_min)) return 0.0;
  return std::max(0.0, still_max - moving_min);
}

Eigen::Isometry3d turn_about(const Vec3& point, const Vec3& axis, double angle) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(point);
  t.rotate(Eigen::AngleAxisd(angle, axis));
  t.translate(-point);
  return t;
}

}  // namespace

ViewFrame view_frame(UpAxis up_axis) {
  const Vec3 up = up_vector(up_axis);
  const Vec3 right = std::abs(up.x()) > 0.5 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  return {right, up.cross(right), up};
}

AnimationStep animate_operation(const Assembly& assembly, const Operation& op, int index) {
  AnimationStep s;
  s.operation = index;
  s.moving = op.moving;
  s.still = op.still;
  s.motion = op.motion;
  const Box3 moving_box = parts_box(assembly, op.moving);
  Box3 all = moving_box;
  all.extend(parts_box(assembly, op.still));
  const double margin = std::max(0.3 * moving_box.diagonal(), 0.05 * all.diagonal());
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  s.marker = moving_box.center();
  switch (op.motion.type) {
    case MotionType::translation:
      s.direction = op.motion.direction;
      break;
    case MotionType::twist:
      s.direction = op.motion.axis;
      break;
    case MotionType::rotation:
      s.direction = op.motion.exit;
      break;
    case MotionType::path:
      s.direction = Vec3::UnitZ();
      break;
    case MotionType::unspecified: {
      const Vec3 away = moving_box.center() - parts_box(assembly, op.still).center();
      s.direction = away.norm() > 1e-9 * std::max(1.0, all.diagonal())
                        ? Vec3(away.normalized())
                        : up_vector(assembly.up.value_or(UpAxis::plus_z));
      break;
    }
  }
  if (op.motion.type == MotionType::rotation) {
    const Eigen::Isometry3d turned =
        turn_about(op.motion.axis_point, op.motion.axis, op.motion.angle);
    s.travel = clearance_along(assembly, op.moving, op.still, s.direction, turned) + margin;
  } else if (op.motion.type != MotionType::path) {
    s.travel = clearance_along(assembly, op.moving, op.still, s.direction, identity) + margin;
  }
  if (op.motion.type == MotionType::twist || op.motion.type == MotionType::rotation) {
    // A marker on the axis would draw a line, not a helix or an arc: move it out to the moving
    // side's radius about the axis.
    const Vec3& a = op.motion.axis;
    const Vec3& p = op.motion.axis_point;
    double radius = 0.0;
    op.moving.for_each([&](int part) {
      for (const Vec3& v : assembly.parts[part].mesh.vertices) {
        const Vec3 r = (v - p) - (v - p).dot(a) * a;
        radius = std::max(radius, r.norm());
      }
    });
    const Vec3 c = s.marker;
    const Vec3 on_axis = p + (c - p).dot(a) * a;
    if ((c - on_axis).norm() < 0.25 * radius) s.marker = on_axis + radius * any_perpendicular(a);
  }
  return s;
}

SequenceAnimation animate_sequence(const Assembly& assembly,
                                   const std::vector<Operation>& sequence) {
  SequenceAnimation a;
  a.first_step.assign(assembly.parts.size(), -1);
  const int n = static_cast<int>(sequence.size());
  for (int k = 0; k < n; ++k) {
    const int index = n - 1 - k;  // assembly step k reverses the last removal first
    a.steps.push_back(animate_operation(assembly, sequence[index], index));
    const AnimationStep& s = a.steps.back();
    for (const PartSet* side : {&s.moving, &s.still})
      side->for_each([&](int p) {
        if (a.first_step[p] < 0) a.first_step[p] = k;
      });
  }
  return a;
}

Eigen::Isometry3d step_placement(const AnimationStep& step, double u) {
  u = std::clamp(u, 0.0, 1.0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Motion& m = step.motion;
  switch (m.type) {
    case MotionType::translation:
    case MotionType::unspecified:
      t.translation() = u * step.travel * step.direction;
      return t;
    case MotionType::twist: {
      const double advance = u * step.travel;
      t = turn_about(m.axis_point, m.axis, 2.0 * std::numbers::pi * advance / m.pitch);
      t.pretranslate(advance * m.axis);
      return t;
    }
    case MotionType::rotation: {
      if (u <= 0.5) return turn_about(m.axis_point, m.axis, 2.0 * u * m.angle);
      t = turn_about(m.axis_point, m.axis, m.angle);
      t.pretranslate((2.0 * u - 1.0) * step.travel * m.exit);
      return t;
    }
    case MotionType::path: {
      if (m.poses.empty()) return t;
      const int segments = static_cast<int>(m.poses.size());
      const double x = u * segments;
      const int i = std::min(static_cast<int>(std::floor(x)), segments - 1);
      const double f = x - i;
      const Vec3 p0 = i == 0 ? Vec3::Zero() : m.poses[i - 1].position;
      const Eigen::Quaterniond q0 =
          i == 0 ? Eigen::Quaterniond::Identity() : m.poses[i - 1].quaternion.normalized();
      const Vec3 p1 = m.poses[i].position;
      const Eigen::Quaterniond q1 = m.poses[i].quaternion.normalized();
      t.linear() = q0.slerp(f, q1).toRotationMatrix();
      t.translation() = (1.0 - f) * p0 + f * p1;
      return t;
    }
  }
  return t;
}

double step_parameter(int k, double tau) { return std::clamp(k + 1.0 - tau, 0.0, 1.0); }

Eigen::Isometry3d part_placement(const SequenceAnimation& animation, int part, double tau) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // Innermost first: each later step's placement is applied on the outside.
  for (int k = 0; k < static_cast<int>(animation.steps.size()); ++k)
    if (animation.steps[k].moving.contains(part))
      t = step_placement(animation.steps[k], step_parameter(k, tau)) * t;
  return t;
}

std::vector<Vec3> marker_trajectory(const SequenceAnimation& animation, int k, int samples) {
  const AnimationStep& step = animation.steps.at(k);
  // The later steps that carry this step's moving side, at u = 1 (not started yet).
  Eigen::Isometry3d outer = Eigen::Isometry3d::Identity();
  const int first = step.moving.first();
  for (int j = k + 1; j < static_cast<int>(animation.steps.size()); ++j)
    if (animation.steps[j].moving.contains(first))
      outer = step_placement(animation.steps[j], 1.0) * outer;
  std::vector<Vec3> points;
  samples = std::max(samples, 1);
  for (int i = 0; i <= samples; ++i) {
    const double u = 1.0 - static_cast<double>(i) / samples;
    points.push_back(outer * (step_placement(step, u) * step.marker));
  }
  return points;
}

}  // namespace grasp
