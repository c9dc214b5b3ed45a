// Part symmetries (thesis App. A.2, end).
#include "grasp/contact/symmetry.h"

#include <cmath>
#include <vector>

namespace grasp {
namespace {

double distance_to_line(const Vec3& p, const Vec3& point, const Vec3& axis) {
  const Vec3 d = p - point;
  return (d - d.dot(axis) * axis).norm();
}

}  // namespace

PartSymmetry part_symmetry(const Part& part, double tolerance, double angular_tolerance) {
  struct Line {
    Vec3 point, axis;
  };
  std::vector<Line> axes;
  std::vector<Vec3> centers;
  std::vector<Vec3> plane_normals;
  std::vector<double> radii;
  for (const AnalyticFace& face : part.faces) {
    if (const auto* c = std::get_if<CylindricalSurface>(&face.surface)) {
      axes.push_back({c->axis_point, c->axis.normalized()});
    } else if (const auto* k = std::get_if<ConicalSurface>(&face.surface)) {
      axes.push_back({k->apex, k->axis.normalized()});
    } else if (const auto* t = std::get_if<ToroidalSurface>(&face.surface)) {
      axes.push_back({t->center, t->axis.normalized()});
    } else if (const auto* s = std::get_if<SphericalSurface>(&face.surface)) {
      centers.push_back(s->center);
    } else if (const auto* p = std::get_if<PlanarSurface>(&face.surface)) {
      plane_normals.push_back(p->normal);
    } else {
      return {};  // a freeform face: no symmetry is claimed
    }
  }
  if (part.faces.empty()) return {};
  const double sin_tol = std::sin(angular_tolerance);
  // Point symmetry: every face spherical about one center.
  if (axes.empty() && plane_normals.empty() && !centers.empty()) {
    for (const Vec3& c : centers) {
      if ((c - centers[0]).norm() > tolerance) return {};
    }
    return {PartSymmetry::Kind::point, centers[0], Vec3::Zero()};
  }
  // Candidate axis: a cylinder or cone axis, else the line through two sphere centers, else a
  // sphere center with the planes' common normal.
  Line line;
  if (!axes.empty()) {
    line = axes[0];
  } else if (centers.size() >= 2 && (centers[1] - centers[0]).norm() > tolerance) {
    line = {centers[0], (centers[1] - centers[0]).normalized()};
  } else if (!centers.empty() && !plane_normals.empty()) {
    line = {centers[0], plane_normals[0]};
  } else {
    return {};
  }
  for (const Line& l : axes) {
    if (l.axis.cross(line.axis).norm() > sin_tol) return {};
    if (distance_to_line(l.point, line.point, line.axis) > tolerance) return {};
  }
  for (const Vec3& c : centers) {
    if (distance_to_line(c, line.point, line.axis) > tolerance) return {};
  }
  for (const Vec3& n : plane_normals) {
    if (n.cross(line.axis).norm() > sin_tol) return {};
  }
  // A deterministic representative: the axis point nearest the origin, the axis pointing to the
  // positive side of its largest coordinate.
  Vec3 axis = line.axis;
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(axis[i]) > std::abs(axis[k]) + 1e-12) k = i;
  }
  if (axis[k] < 0) axis = -axis;
  const Vec3 point = line.point - line.point.dot(axis) * axis;
  return {PartSymmetry::Kind::axis, point, axis};
}

}  // namespace grasp
