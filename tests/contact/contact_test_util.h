// Shared helpers of the contact tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>

#include "grasp/contact/connection_graph.h"
#include "support/solids.h"

namespace grasp::test {

// The contact rules (App. A.2) alone: clearance links are off, since these tests place parts
// apart on purpose to show that they do not touch (clearance_test.cpp tests the links).
inline ConnectionGraph graph_of(std::vector<Part> parts, ContactOptions options = {},
                                std::vector<ThreadDeclaration> threads = {}) {
  Assembly a = make_assembly(std::move(parts));
  a.threads = std::move(threads);
  options.clearance = 0.0;
  return complete_assembly(a, options);
}

inline int count_type(const Link& link, ContactType type) {
  return static_cast<int>(std::count_if(link.contacts.begin(), link.contacts.end(),
                                        [type](const Contact& c) { return c.type == type; }));
}

inline const Contact* first_of(const Link& link, ContactType type) {
  for (const Contact& c : link.contacts) {
    if (c.type == type) return &c;
  }
  return nullptr;
}

// Worst (smallest) value of the constraint rows of `moving` against `still` for a twist; < 0
// means the twist violates a constraint, 0 that it slides, > 0 that it breaks all of them.
inline double worst(const Link& link, int moving, const Vec3& v, const Vec3& omega = Vec3::Zero()) {
  double w = std::numeric_limits<double>::infinity();
  for (const PointPlaneConstraint& c : link.constraints) {
    if (c.moving == moving) w = std::min(w, c.evaluate(v, omega));
  }
  return w;
}

// Largest value: > 0 means at least one constraint breaks.
inline double best(const Link& link, int moving, const Vec3& v, const Vec3& omega = Vec3::Zero()) {
  double b = -std::numeric_limits<double>::infinity();
  for (const PointPlaneConstraint& c : link.constraints) {
    if (c.moving == moving) b = std::max(b, c.evaluate(v, omega));
  }
  return b;
}

}  // namespace grasp::test
