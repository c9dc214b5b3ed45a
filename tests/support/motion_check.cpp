// The independent motion checker (motion_check.h). Deliberately written without src/sweep or
// src/contact: poses are built from the Motion fields by the formulas of motion.h, collisions are
// decided per triangle pair with CGAL's exact Epick predicates and a depth rule in doubles.
#include "support/motion_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "grasp/geom/bvh.h"

namespace grasp::test {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPoint = K::Point_3;
using CTriangle = K::Triangle_3;
using CRay = K::Ray_3;

constexpr double kTwoPi = 6.283185307179586;

CPoint cgal(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

// Rotation by `angle` radians right-handed about the unit `axis` through `point`, then `shift`.
Pose screw_pose(const Vec3& point, const Vec3& axis, double angle, const Vec3& shift) {
  const Mat3 r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return {r, point - r * point + shift};
}

Pose translation_pose(const Vec3& shift) { return {Mat3::Identity(), shift}; }

// Distance from p to the closed triangle (a, b, c): the closest point by regions of the
// triangle's plane (vertex, edge or face region), as in any geometry text.
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = va + vb + vc;
  if (denom <= 0) {  // degenerate triangle: the nearest of its edges' endpoints is close enough
    return std::min({(p - a).norm(), (p - b).norm(), (p - c).norm()});
  }
  return (p - (a + ab * (vb / denom) + ac * (vc / denom))).norm();
}

// The triangle eroded by e: moved by e against its outward normal (counter-clockwise order) and
// its edges moved e inwards in its plane, i.e. scaled about its incentre by (r − e) / r for the
// inradius r. Empty (nullopt) when r ≤ e or the triangle is degenerate: a sliver thinner than
// 2e cannot witness a crossing deeper than e on its own (its neighbours or containment do).
std::optional<std::array<Vec3, 3>> eroded(const std::array<Vec3, 3>& t, double e) {
  const double la = (t[1] - t[2]).norm(), lb = (t[2] - t[0]).norm(), lc = (t[0] - t[1]).norm();
  const Vec3 cross = (t[1] - t[0]).cross(t[2] - t[0]);
  const double area2 = cross.norm(), perimeter = la + lb + lc;
  if (!(area2 > 0) || !(perimeter > 0)) return std::nullopt;
  const double r = area2 / perimeter;  // inradius = area / semi-perimeter
  if (!(r > e)) return std::nullopt;
  const Vec3 incentre = (la * t[0] + lb * t[1] + lc * t[2]) / perimeter;
  const Vec3 shift = -e * cross / area2;
  const double scale = (r - e) / r;
  std::array<Vec3, 3> out;
  for (int k = 0; k < 3; ++k) out[k] = incentre + scale * (t[k] - incentre) + shift;
  return out;
}

CTriangle cgal(const std::array<Vec3, 3>& t) { return {cgal(t[0]), cgal(t[1]), cgal(t[2])}; }

bool degenerate(const std::array<Vec3, 3>& t) {
  return CGAL::collinear(cgal(t[0]), cgal(t[1]), cgal(t[2]));
}

// One part in its own (assembled) frame, built once per check: its surface with a BVH (for the
// containment test) and its triangles eroded by `erosion` (for the crossing test).
struct Solid {
  int index = -1;
  const std::vector<Vec3>* vertices = nullptr;
  const std::vector<std::array<int, 3>>* triangles = nullptr;
  Bvh bvh;
  Box3 box;
  double erosion = 0.0;
  std::vector<std::array<Vec3, 3>> eroded;  // the triangles that survive erosion
  std::vector<int> eroded_source;           // their indices among `triangles`
  Bvh eroded_bvh;                           // over `eroded`

  [[nodiscard]] std::array<Vec3, 3> triangle(int t) const {
    const auto& tri = (*triangles)[t];
    return {(*vertices)[tri[0]], (*vertices)[tri[1]], (*vertices)[tri[2]]};
  }
};

std::vector<Box3> boxes_of(const std::vector<std::array<Vec3, 3>>& triangles) {
  std::vector<Box3> boxes;
  boxes.reserve(triangles.size());
  for (const auto& t : triangles) {
    Box3 b;
    for (const Vec3& v : t) b.extend(v);
    boxes.push_back(b);
  }
  return boxes;
}

Solid make_solid(const Part& part, int index, double erosion) {
  Solid s;
  s.index = index;
  s.vertices = &part.mesh.vertices;
  s.triangles = &part.mesh.triangles;
  s.erosion = erosion;
  std::vector<std::array<Vec3, 3>> all;
  all.reserve(part.mesh.triangles.size());
  for (int t = 0; t < static_cast<int>(part.mesh.triangles.size()); ++t) {
    all.push_back(s.triangle(t));
    if (const auto e = eroded(all.back(), erosion); e && !degenerate(*e)) {
      s.eroded.push_back(*e);
      s.eroded_source.push_back(t);
    }
  }
  std::vector<Box3> boxes = boxes_of(all);
  for (const Box3& b : boxes) s.box.extend(b);
  s.bvh = Bvh(std::move(boxes));
  s.eroded_bvh = Bvh(boxes_of(s.eroded));
  return s;
}

// A moving solid at one sample pose: its vertices and eroded triangles moved there.
struct PosedSolid {
  const Solid* solid = nullptr;
  Pose pose, inverse;
  std::vector<Vec3> vertices;
  std::vector<std::array<Vec3, 3>> eroded;
  Bvh eroded_bvh;
  Box3 box;
};

PosedSolid pose_solid(const Solid& s, const Pose& pose) {
  PosedSolid p;
  p.solid = &s;
  p.pose = pose;
  p.inverse = {pose.rotation.transpose(), -(pose.rotation.transpose() * pose.translation)};
  p.vertices.reserve(s.vertices->size());
  for (const Vec3& v : *s.vertices) {
    p.vertices.push_back(pose.apply(v));
    p.box.extend(p.vertices.back());
  }
  p.eroded.reserve(s.eroded.size());
  for (const auto& t : s.eroded)
    p.eroded.push_back({pose.apply(t[0]), pose.apply(t[1]), pose.apply(t[2])});
  p.eroded_bvh = Bvh(boxes_of(p.eroded));
  return p;
}

// Point in a closed mesh by ray parity: three generic directions, the majority decides, so that
// one ray through an edge or a vertex (counted twice or not at all) cannot decide alone.
bool inside_by_parity(const Vec3& p, const Solid& part) {
  static const std::array<Vec3, 3> kDirections = {
      Vec3(0.5773502691, 0.5773312, 0.5773692).normalized(),
      Vec3(-0.3141592, 0.8660254, 0.3874183).normalized(),
      Vec3(0.2718281, -0.4142135, -0.8688477).normalized()};
  int inside_votes = 0;
  for (const Vec3& d : kDirections) {
    const CRay ray(cgal(p), K::Vector_3(d.x(), d.y(), d.z()));
    int crossings = 0;
    part.bvh.query_ray(p, d, [&](int t) {
      const auto tri = part.triangle(t);
      if (!degenerate(tri) && CGAL::do_intersect(ray, cgal(tri))) ++crossings;
    });
    if (crossings % 2 == 1) ++inside_votes;
  }
  return inside_votes >= 2;
}

// Whether p is more than tau from every triangle of the part (BVH query of the box of radius tau).
bool farther_than(const Vec3& p, const Solid& part, double tau) {
  Box3 q;
  q.extend(p);
  bool near = false;
  part.bvh.query(q.inflated(tau), [&](int t) {
    if (near) return;
    const auto tri = part.triangle(t);
    if (point_triangle_distance(p, tri[0], tri[1], tri[2]) <= tau) near = true;
  });
  return !near;
}

// The first of `points` (given in the solid's frame) lying more than tau inside it, or -1.
template <typename PointAt>
int contained_point(int count, const PointAt& point_at, const Solid& outer, double tau) {
  const Box3 deep{outer.box.lo + Vec3::Constant(tau), outer.box.hi - Vec3::Constant(tau)};
  if (deep.empty()) return -1;
  for (int v = 0; v < count; ++v) {
    const Vec3 p = point_at(v);
    if ((p.array() <= deep.lo.array()).any() || (p.array() >= deep.hi.array()).any()) continue;
    if (farther_than(p, outer, tau) && inside_by_parity(p, outer)) return v;
  }
  return -1;
}

std::string describe(const Assembly& a, int part) {
  return "part '" + a.parts[part].name + "' (#" + std::to_string(part) + ")";
}

std::string triangle_text(const std::array<Vec3, 3>& t) {
  std::ostringstream s;
  s << '[';
  for (int k = 0; k < 3; ++k) s << (k ? " (" : "(") << t[k].transpose() << ')';
  s << ']';
  return s.str();
}

// The collision of one moving part with one still part at one pose, as text; empty when none.
// tau: the pair's tolerance, the sum of the two solids' erosions (motion_check.h).
std::string collision(const Assembly& a, const PosedSolid& mover, const Solid& still, double tau) {
  if (!mover.box.inflated(tau).overlaps(still.box)) return {};
  std::string found;
  for_each_overlapping_pair(mover.eroded_bvh, still.eroded_bvh, 0.0, [&](int i, int j) {
    if (!found.empty()) return;
    if (!CGAL::do_intersect(cgal(mover.eroded[i]), cgal(still.eroded[j]))) return;
    const int ti = mover.solid->eroded_source[i], tj = still.eroded_source[j];
    const auto ta = mover.solid->triangle(ti);
    std::ostringstream s;
    s << "moving " << describe(a, mover.solid->index) << " triangle " << ti << ' '
      << triangle_text({mover.pose.apply(ta[0]), mover.pose.apply(ta[1]), mover.pose.apply(ta[2])})
      << " crosses still " << describe(a, still.index) << " triangle " << tj << ' '
      << triangle_text(still.triangle(tj)) << " deeper than tau " << tau;
    found = s.str();
  });
  if (!found.empty()) return found;
  const int mv = contained_point(
      static_cast<int>(mover.vertices.size()), [&](int v) { return mover.vertices[v]; }, still,
      tau);
  if (mv >= 0) {
    std::ostringstream s;
    s << "vertex " << mv << " (" << mover.vertices[mv].transpose() << ") of moving "
      << describe(a, mover.solid->index) << " lies inside still " << describe(a, still.index)
      << ", farther than tau " << tau << " from its surface";
    return s.str();
  }
  // The still part's vertices, taken into the moving part's own frame.
  const int sv = contained_point(
      static_cast<int>(still.vertices->size()),
      [&](int v) { return mover.inverse.apply((*still.vertices)[v]); }, *mover.solid, tau);
  if (sv >= 0) {
    std::ostringstream s;
    s << "vertex " << sv << " (" << (*still.vertices)[sv].transpose() << ") of still "
      << describe(a, still.index) << " lies inside moving " << describe(a, mover.solid->index)
      << ", farther than tau " << tau << " from its surface";
    return s.str();
  }
  return {};
}

// The extreme projections of a point set on a direction.
std::pair<double, double> projection(const std::vector<Vec3>& points, const Vec3& d) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& p : points) {
    lo = std::min(lo, d.dot(p));
    hi = std::max(hi, d.dot(p));
  }
  return {lo, hi};
}

std::string motion_text(const Motion& m) {
  std::ostringstream s;
  s << to_string(m.type);
  if (m.type == MotionType::translation) s << " direction (" << m.direction.transpose() << ')';
  if (m.type == MotionType::twist || m.type == MotionType::rotation) {
    s << " axis_point (" << m.axis_point.transpose() << ") axis (" << m.axis.transpose() << ')';
  }
  if (m.type == MotionType::twist) s << " pitch " << m.pitch;
  if (m.type == MotionType::rotation) {
    s << " angle " << m.angle << " exit (" << m.exit.transpose() << ')';
  }
  return s.str();
}

}  // namespace

SeparationCheck check_separation(const Assembly& assembly, const PartSet& moving,
                                 const PartSet& still, const Motion& m,
                                 const SeparationCheckOptions& options) {
  const int n = static_cast<int>(assembly.parts.size());
  if (moving.universe() != n || still.universe() != n || moving.empty() || still.empty()) {
    throw std::invalid_argument("check_separation: empty sides or sides of another assembly");
  }
  PartSet both = moving;
  both &= still;
  if (!both.empty()) throw std::invalid_argument("check_separation: the sides overlap");
  if (!m.sweepable()) {
    throw std::invalid_argument("check_separation: a " + std::string(to_string(m.type)) +
                                " motion cannot be sampled");
  }

  SeparationCheck result;
  result.tolerance = options.relative_tolerance * assembly.bounding_box().diagonal();
  const std::vector<int> movers = moving.members(), stills = still.members();

  // The step: a fraction of the smallest extent (smallest box side) of the parts involved.
  double smallest = std::numeric_limits<double>::infinity();
  for (int p : movers)
    smallest = std::min(smallest, assembly.parts[p].mesh.bounding_box().size().minCoeff());
  for (int p : stills)
    smallest = std::min(smallest, assembly.parts[p].mesh.bounding_box().size().minCoeff());
  double step = options.step_fraction * std::max(smallest, 1e3 * result.tolerance);

  std::vector<Vec3> rest;  // the moving set's vertices, assembled
  for (int p : movers) {
    rest.insert(rest.end(), assembly.parts[p].mesh.vertices.begin(),
                assembly.parts[p].mesh.vertices.end());
  }
  std::vector<Vec3> still_points;
  Box3 still_box;
  for (int p : stills) {
    still_points.insert(still_points.end(), assembly.parts[p].mesh.vertices.begin(),
                        assembly.parts[p].mesh.vertices.end());
    still_box.extend(assembly.parts[p].mesh.bounding_box());
  }
  const double gap = result.tolerance + 1e-9 * std::max(1.0, assembly.bounding_box().diagonal());

  // The poses, by motion parameter: translation and exit by distance, twist by advance,
  // rotation by angle. Each segment runs from 0 to its end in equal steps not above `step`.
  std::vector<Pose> poses;
  auto sample_segment = [&](double end, double per_unit, const std::function<Pose(double)>& at) {
    // per_unit: the largest displacement of a moving point per unit of the parameter.
    const double length = std::max(end, 0.0) * per_unit;
    const int count = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k <= count; ++k) poses.push_back(at(end * k / count));
  };
  // How far the moving points must travel along d (by translation, or by the advance of a screw
  // about (axis_point, d) of radial reach `reach`) until (1) their projection on d lies beyond
  // the still set's, after which no contact is possible any more, and (2) their bounding box is
  // clear of the still set's along the coordinate axis where d is largest: the box's side there
  // moves by the advance times d_k, give or take the reach of the turning.
  auto exit_end = [&](const std::vector<Vec3>& points, const Vec3& d, double reach = 0.0) {
    const double plane = projection(still_points, d).second - projection(points, d).first;
    int k = 0;
    d.cwiseAbs().maxCoeff(&k);
    double box;
    if (reach == 0.0) {
      Box3 b;
      for (const Vec3& p : points) b.extend(p);
      box = d[k] > 0 ? (still_box.hi[k] - b.lo[k]) / d[k] : (b.hi[k] - still_box.lo[k]) / -d[k];
    } else {
      // p_k(s) = axis_point_k + (d·(p − axis_point) + s)·d_k + (the radial part, perpendicular
      // to d and at most `reach` long, so at most reach·√(1 − d_k²) along e_k).
      const double lo = projection(points, d).first - d.dot(m.axis_point);
      const double wobble = reach * std::sqrt(std::max(0.0, 1 - d[k] * d[k]));
      box = d[k] > 0 ? (still_box.hi[k] - m.axis_point[k] + wobble) / d[k] - lo
                     : (m.axis_point[k] - still_box.lo[k] + wobble) / -d[k] - lo;
    }
    return std::max(plane, box) + gap;
  };

  // Pose counts first, to keep within max_samples: grow the step if needed.
  double max_radius = 0.0;
  if (m.type != MotionType::translation) {
    for (const Vec3& p : rest) {
      const Vec3 r = p - m.axis_point;
      max_radius = std::max(max_radius, (r - m.axis.dot(r) * m.axis).norm());
    }
  }
  auto planned_samples = [&]() -> double {
    switch (m.type) {
      case MotionType::translation:
        return std::max(exit_end(rest, m.direction), 0.0) / step;
      case MotionType::twist: {
        const double per = std::sqrt(1 + std::pow(kTwoPi * max_radius / m.pitch, 2));
        return std::max(exit_end(rest, m.axis, std::max(max_radius, 1e-300)), 0.0) * per / step;
      }
      default:  // rotation; the exit is bounded by the diagonal of both sets together
        Box3 all = still_box;
        for (const Vec3& p : rest) all.extend(p);
        return (m.angle * max_radius + 2 * all.diagonal()) / step;
    }
  };
  if (planned_samples() > options.max_samples) step *= planned_samples() / options.max_samples;
  result.step = step;

  switch (m.type) {
    case MotionType::translation: {
      const Vec3 d = m.direction;
      sample_segment(exit_end(rest, d), 1.0, [&](double s) { return translation_pose(s * d); });
      break;
    }
    case MotionType::twist: {
      const double per = std::sqrt(1 + std::pow(kTwoPi * max_radius / m.pitch, 2));
      sample_segment(exit_end(rest, m.axis, std::max(max_radius, 1e-300)), per, [&](double s) {
        return screw_pose(m.axis_point, m.axis, kTwoPi * s / m.pitch, s * m.axis);
      });
      break;
    }
    case MotionType::rotation: {
      sample_segment(m.angle, std::max(max_radius, 1e-300), [&](double phi) {
        return screw_pose(m.axis_point, m.axis, phi, Vec3::Zero());
      });
      const Pose turned = poses.back();
      std::vector<Vec3> turned_points;
      turned_points.reserve(rest.size());
      for (const Vec3& p : rest) turned_points.push_back(turned.apply(p));
      const Vec3 d = m.exit;
      sample_segment(exit_end(turned_points, d), 1.0,
                     [&](double s) { return translation_pose(s * d).compose(turned); });
      break;
    }
    default:
      break;
  }

  // Each part is eroded by its own mesh deflection plus half the relative tolerance, so that a
  // pair's erosions add up to its tau.
  auto erosion = [&](int p) { return 0.5 * result.tolerance + assembly.parts[p].mesh_deflection; };
  std::vector<Solid> moving_solids, still_solids;
  for (int p : movers) moving_solids.push_back(make_solid(assembly.parts[p], p, erosion(p)));
  for (int p : stills) still_solids.push_back(make_solid(assembly.parts[p], p, erosion(p)));

  for (std::size_t k = 0; k < poses.size(); ++k) {
    ++result.samples;
    Box3 moving_box;
    for (const Solid& m_solid : moving_solids) {
      // Posing a part far from every still part is wasted work: test its box first.
      Box3 box;
      for (const Vec3& v : *m_solid.vertices) box.extend(poses[k].apply(v));
      moving_box.extend(box);
      if (!box.inflated(result.tolerance).overlaps(still_box)) continue;
      const PosedSolid mover = pose_solid(m_solid, poses[k]);
      for (const Solid& s : still_solids) {
        const std::string c = collision(assembly, mover, s, m_solid.erosion + s.erosion);
        if (!c.empty()) {
          std::ostringstream f;
          f << "sample " << k << " of " << poses.size() << " along " << motion_text(m)
            << " (pose translation (" << poses[k].translation.transpose() << ")): " << c;
          result.failure = f.str();
          return result;
        }
      }
    }
    if (k + 1 == poses.size()) {
      const bool apart = (moving_box.hi.array() < still_box.lo.array()).any() ||
                         (still_box.hi.array() < moving_box.lo.array()).any();
      if (!apart) {
        std::ostringstream f;
        f << "after the last sample of " << motion_text(m) << " the moving set's box ["
          << moving_box.lo.transpose() << "; " << moving_box.hi.transpose()
          << "] still meets the still set's box [" << still_box.lo.transpose() << "; "
          << still_box.hi.transpose() << ']';
        result.failure = f.str();
        return result;
      }
    }
  }
  result.ok = true;
  return result;
}

}  // namespace grasp::test
