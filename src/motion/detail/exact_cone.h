// Exact H→V conversion of a homogeneous polyhedral cone {x : A x ≥ 0} with cddlib in GMP rational
// arithmetic (the double inputs are converted exactly), used by the 3-D and 6-D freedom cones.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace grasp::detail {

struct ExactCone {
  std::vector<Eigen::VectorXd> lineality;  // a basis of the lineality space (not normalised)
  std::vector<Eigen::VectorXd> rays;       // extreme rays modulo the lineality (cddlib's output)
};

// rows: k × d matrix A. Cost: cddlib's double description method (worst case exponential in d,
// which is at most 6 here; polynomial in k for fixed d).
[[nodiscard]] ExactCone exact_cone(const Eigen::MatrixXd& rows);

}  // namespace grasp::detail
