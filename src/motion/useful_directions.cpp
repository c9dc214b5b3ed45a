#include "grasp/motion/useful_directions.h"

#include <cmath>

#include "grasp/model/error.h"

namespace grasp {

std::vector<Vec3> useful_directions(const TranslationCone& cone, const std::vector<Vec3>& edges,
                                    const FreedomOptions& options) {
  const double cos_tol = std::cos(options.angular_tolerance);
  std::vector<Vec3> out;
  auto add = [&](const Vec3& d) {
    const double n = d.norm();
    if (n <= 1e-12) return;
    const Vec3 u = d / n;
    for (const Vec3& o : out) {
      if (o.dot(u) >= cos_tol) return;
    }
    out.push_back(u);
  };
  for (const Vec3& r : cone.rays) add(r);
  if (!cone.rays.empty()) {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& r : cone.rays) sum += r;
    add(sum);
  }
  // An edge direction counts as in the cone when it satisfies every merged normal to within the
  // angular tolerance (it slides along the contact planes it lies in).
  const double eps = std::sin(options.angular_tolerance);
  // Edges parallel to a coordinate axis first: a part sliding off a round contact (a 36-gon of
  // hull edges) then leaves along the axis an engineer would name, not 5° off it.
  const auto axis_parallel = [&](const Vec3& e) {
    return e.cwiseAbs().maxCoeff() >= cos_tol * e.norm();
  };
  for (int pass = 0; pass < 2; ++pass) {
    for (const Vec3& e : edges) {
      if (axis_parallel(e) != (pass == 0)) continue;
      for (const Vec3& d : {Vec3(e), Vec3(-e)}) {
        if (d.norm() > 1e-12 && cone.contains(d, eps)) add(d);
      }
    }
  }
  for (const Vec3& l : cone.lineality) {
    add(l);
    add(-l);
  }
  if (cone.kind == TranslationCone::Kind::full) {
    for (int i = 0; i < 3; ++i) {
      add(Vec3::Unit(i));
      add(-Vec3::Unit(i));
    }
  }
  return out;
}

std::vector<Vec3> useful_directions(const ConnectionGraph& g, const PartSet& s,
                                    const TranslationCone& cone, const FreedomOptions& options) {
  if (s.universe() != g.part_count) throw Error("useful_directions: part set of wrong size");
  return useful_directions(g, s, s.complement(), cone, options);
}

std::vector<Vec3> useful_directions(const ConnectionGraph& g, const PartSet& s, const PartSet& t,
                                    const TranslationCone& cone, const FreedomOptions& options) {
  std::vector<Vec3> edges;
  for (const BoundaryContact& b : boundary_contacts(g, s, t)) {
    const Contact& c = *b.contact;
    if (c.type != ContactType::planar || c.points.size() < 2) continue;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      edges.push_back(c.points[(i + 1) % c.points.size()] - c.points[i]);
    }
  }
  return useful_directions(cone, edges, options);
}

}  // namespace grasp
