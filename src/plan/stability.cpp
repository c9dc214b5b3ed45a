#include "grasp/plan/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "grasp/model/error.h"
#include "grasp/plan/planning_context.h"

namespace grasp {

namespace {

UpAxis up_axis_of(const PlanningContext& context) {
  if (context.request().up) return *context.request().up;
  if (context.has_geometry() && context.assembly().up) return *context.assembly().up;
  return UpAxis::plus_z;
}

}  // namespace

Stability::Stability(const PlanningContext& context) {
  const int n = context.part_count();
  const Vec3 up = up_vector(up_axis_of(context));
  gravity_ = -up;
  base_ = PartSet(n);
  const std::vector<int>& named = context.request().stability.base;
  if (!named.empty()) {
    for (const int p : named) {
      if (p < 0 || p >= n)
        throw Error("plan: base part index " + std::to_string(p) + " out of range (" +
                    std::to_string(n) + " parts)");
      base_.insert(p);
    }
  } else {
    // The parts on the product's lowest plane: their lowest point within the tolerance (widened
    // by the part's own mesh deflection) of the lowest point of all.
    const Assembly& a = context.assembly();
    std::vector<double> lowest(static_cast<std::size_t>(n),
                               std::numeric_limits<double>::infinity());
    double floor = std::numeric_limits<double>::infinity();
    for (int p = 0; p < n; ++p) {
      for (const Vec3& v : a.parts[static_cast<std::size_t>(p)].mesh.vertices)
        lowest[static_cast<std::size_t>(p)] =
            std::min(lowest[static_cast<std::size_t>(p)], v.dot(up));
      floor = std::min(floor, lowest[static_cast<std::size_t>(p)]);
    }
    const double tol = context.tolerance();
    for (int p = 0; p < n; ++p) {
      const double slack = tol + a.parts[static_cast<std::size_t>(p)].mesh_deflection;
      if (lowest[static_cast<std::size_t>(p)] <= floor + slack) base_.insert(p);
    }
  }
  // A constraint of p against q forbids p to move along gravity when gravity points into q's
  // surface by more than the angular tolerance: n·g < −sin(tolerance).
  holds_.assign(static_cast<std::size_t>(n), PartSet(n));
  const double limit = -std::sin(context.graph().angular_tolerance);
  for (const Link& link : context.graph().links) {
    for (const PointPlaneConstraint& c : link.constraints) {
      if (c.normal.dot(gravity_) >= limit) continue;
      holds_[static_cast<std::size_t>(c.still)].insert(c.moving);
    }
  }
}

PartSet Stability::falling(const PartSet& parts) const {
  if (parts.size() < 2) return PartSet(parts.universe());
  // Held up: the base parts of `parts`, then every part whose downward motion a held part stops.
  PartSet held = parts;
  held &= base_;
  std::vector<int> work = held.members();
  while (!work.empty()) {
    const int q = work.back();
    work.pop_back();
    PartSet up = holds_[static_cast<std::size_t>(q)];
    up &= parts;
    up -= held;
    up.for_each([&](int p) {
      held.insert(p);
      work.push_back(p);
    });
  }
  PartSet fall = parts;
  fall -= held;
  return fall;
}

}  // namespace grasp
