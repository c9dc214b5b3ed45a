// One moving part's mesh against one still part's mesh along a motion to infinity; the
// geometric core of VALID-MOTION (thesis §3.4.2). Sweeper caches these per part pair.
#pragma once

#include "grasp/geom/mesh.h"

namespace grasp::sweep_detail {

// Translation along unit d from s = 0 to ∞: true iff some triangle of `still` blocks some
// triangle of `moving` by more than `tolerance` (see translation_sweep.cpp for the derivation).
[[nodiscard]] bool translation_blocks(const TriangleMesh& moving, const TriangleMesh& still,
                                      const Vec3& d, double tolerance);

// Twist about the line (point, unit axis) with signed pitch (0: pure rotation), by the
// rotational closure of the moving part (see twist_sweep.cpp).
[[nodiscard]] bool twist_blocks(const TriangleMesh& moving, const TriangleMesh& still,
                                const Vec3& point, const Vec3& axis, double pitch,
                                double tolerance);

}  // namespace grasp::sweep_detail
