// The exact cone of grasp/motion/exact_cone.h over cddlib's GMP rational variant.
#include "grasp/motion/exact_cone.h"

// cddlib's exact variant: the same dd_ API compiled over mpq_t when GMPRATIONAL is defined.
#define GMPRATIONAL
// clang-format off: setoper.h must come first
#include <cddlib/setoper.h>
#include <cddlib/cdd.h>
// clang-format on

#include <mutex>
#include <string>

#include "grasp/model/error.h"

namespace grasp {

namespace {

void init_cdd() {
  // cddlib keeps its constants in globals; set them once for the whole process.
  static std::once_flag once;
  std::call_once(once, [] { dd_set_global_constants(); });
}

}  // namespace

ExactCone exact_cone(const Eigen::MatrixXd& rows) {
  const auto dim = static_cast<int>(rows.cols());
  if (dim <= 0) throw Error("exact_cone: a cone needs at least one coordinate");
  if (!rows.allFinite()) throw Error("exact_cone: a constraint row has a non-finite entry");
  ExactCone out;
  if (rows.rows() == 0) {
    // No constraint: the whole space, which cddlib would also return, but without a matrix.
    for (int j = 0; j < dim; ++j) out.lineality.push_back(Eigen::VectorXd::Unit(dim, j));
    return out;
  }
  init_cdd();
  dd_MatrixPtr h = dd_CreateMatrix(static_cast<dd_rowrange>(rows.rows()), dim + 1);
  h->representation = dd_Inequality;
  h->numbtype = dd_Rational;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    dd_set_si(h->matrix[i][0], 0);  // homogeneous: 0 + a·x ≥ 0
    for (int j = 0; j < dim; ++j) dd_set_d(h->matrix[i][j + 1], rows(i, j));
  }
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr poly = dd_DDMatrix2Poly(h, &err);
  if (err != dd_NoError || poly == nullptr) {
    dd_FreeMatrix(h);
    if (poly != nullptr) dd_FreePolyhedra(poly);
    throw Error("exact_cone: cddlib failed with error " + std::to_string(static_cast<int>(err)));
  }
  dd_MatrixPtr g = dd_CopyGenerators(poly);
  for (dd_rowrange i = 0; i < g->rowsize; ++i) {
    // Column 0 is 1 for a vertex (only the origin here) and 0 for a ray or a lineality vector.
    if (dd_sgn(g->matrix[i][0]) != 0) continue;
    Eigen::VectorXd v(dim);
    for (int j = 0; j < dim; ++j) v[j] = dd_get_d(g->matrix[i][j + 1]);
    if (set_member(i + 1, g->linset)) {
      out.lineality.push_back(v);
    } else {
      out.rays.push_back(v);
    }
  }
  dd_FreeMatrix(g);
  dd_FreePolyhedra(poly);
  dd_FreeMatrix(h);
  return out;
}

}  // namespace grasp
