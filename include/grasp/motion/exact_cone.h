// Exact H→V conversion of a homogeneous polyhedral cone {x ∈ ℝᵈ : A x ≥ 0} (thesis §3.3: the
// local freedom cones; ch. 4–5: the cells of the rigid-motion NDBG need the same), computed by
// cddlib's double description method in GMP rational arithmetic. The double entries of A are
// converted to rationals exactly, so the combinatorics (which rows are tight, which rays are
// extreme) are those of the matrix as given: merge near-parallel rows and clear round-off-sized
// entries first where the input is inexact (local_freedom.h does).
//
//   Eigen::MatrixXd a(2, 3);
//   a << 0, 0, 1,      // z ≥ 0
//        1, 0, 0;      // x ≥ 0
//   grasp::ExactCone c = grasp::exact_cone(a);
//   // c.lineality: one vector along ±y; c.rays: +x and +z (modulo the lineality)
//
// Cost: worst case exponential in d (here d ≤ 6), polynomial in the number of rows k for fixed d.
// Thread-safe (cddlib's globals are set once, under std::call_once).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace grasp {

struct ExactCone {
  // A basis of the lineality space {x : A x = 0}, not normalised. The whole space (d vectors,
  // the unit basis) when A has no rows.
  std::vector<Eigen::VectorXd> lineality;
  // The extreme rays modulo the lineality space, not normalised, as cddlib returns them: together
  // with ±lineality they generate the cone. Both empty: the cone is the origin alone.
  std::vector<Eigen::VectorXd> rays;
};

// rows: the k × d matrix A (d ≥ 1; k may be 0). Throws grasp::Error for d = 0 or a non-finite
// entry.
[[nodiscard]] ExactCone exact_cone(const Eigen::MatrixXd& rows);

}  // namespace grasp
