// Brute-force oracles for the motion tests, independent of cddlib: membership in a cone given by
// generators, by trying every subset of at most three rays (Carathéodory in the ≤ 3-D quotient).
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <numbers>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/geom/types.h"
#include "support/solids.h"

namespace grasp::test {

// The ring (r 1..3, 2 long, along +z from the origin) that the shaft tests put a shaft through.
inline TubeSpec ring_spec() {
  TubeSpec ring;
  ring.r_in = 1.0;
  ring.r_out = 3.0;
  ring.height = 2.0;
  return ring;
}

// d ∈ span(lineality) + cone(rays), the rays orthogonal to the lineality.
inline bool in_generated_cone(const Vec3& d, const std::vector<Vec3>& lineality,
                              const std::vector<Vec3>& rays, double eps = 1e-7) {
  Vec3 r = d;
  for (const Vec3& l : lineality) r -= l.dot(r) * l;
  if (r.norm() <= eps * d.norm()) return true;
  const int n = static_cast<int>(rays.size());
  for (int mask = 1; mask < (1 << n); ++mask) {
    if (__builtin_popcount(static_cast<unsigned>(mask)) > 3) continue;
    std::vector<int> idx;
    for (int i = 0; i < n; ++i) {
      if ((mask >> i) & 1) idx.push_back(i);
    }
    Eigen::MatrixXd a(3, static_cast<Eigen::Index>(idx.size()));
    for (std::size_t k = 0; k < idx.size(); ++k) {
      a.col(static_cast<Eigen::Index>(k)) = rays[static_cast<std::size_t>(idx[k])];
    }
    const Eigen::VectorXd x = a.colPivHouseholderQr().solve(r);
    if ((a * x - r).norm() <= eps * d.norm() && x.minCoeff() >= -eps) return true;
  }
  return false;
}

// Deterministic directions: a Fibonacci sphere plus the 26 lattice directions.
inline std::vector<Vec3> sample_directions(int count = 2000) {
  std::vector<Vec3> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double rho = std::sqrt(1.0 - z * z);
    out.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x != 0 || y != 0 || z != 0) out.push_back(Vec3(x, y, z).normalized());
      }
    }
  }
  return out;
}

// d satisfies every raw constraint row (translation only).
inline bool allowed_translation(const std::vector<PointPlaneConstraint>& cs, const Vec3& d,
                                double eps = 1e-7) {
  for (const PointPlaneConstraint& c : cs) {
    if (c.normal.normalized().dot(d) < -eps) return false;
  }
  return true;
}

}  // namespace grasp::test
