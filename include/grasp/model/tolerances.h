// The numerical tolerances of a run, in one place (docs/tolerances.md): the length tolerance L
// against which every distance is compared, and the angular tolerance within which two normals
// or axes are parallel. The connection graph carries the values it was built with, and the
// sweeps, local freedom and symmetry tests take theirs from it, so that a model is judged with
// one L and one angle from the contacts to the plan.
//
//   grasp::Tolerances t = grasp::resolve_tolerances(assembly);      // the defaults
//   grasp::Tolerances u = grasp::resolve_tolerances(assembly, 0.01);  // --tolerance 0.01
#pragma once

#include "grasp/model/assembly.h"

namespace grasp {

// Default length tolerance, as a fraction of the assembly's bounding-box diagonal.
inline constexpr double kRelativeLengthTolerance = 1e-6;
// Length tolerance of an assembly without extent (one point, or no parts).
inline constexpr double kLengthToleranceOfAPoint = 1e-9;
// Default angular tolerance, radians.
inline constexpr double kAngularTolerance = 1e-3;

struct Tolerances {
  double length = 0.0;                 // L, in the model's units
  double angular = kAngularTolerance;  // radians
};

// kRelativeLengthTolerance × the bounding-box diagonal of the assembly (of its meshes), or
// kLengthToleranceOfAPoint when that is zero.
[[nodiscard]] double default_length_tolerance(const Assembly& assembly);

// `length` when positive (a user's --tolerance), else the default; throws grasp::Error for a
// negative or non-finite length or an angle outside (0, π/2).
[[nodiscard]] Tolerances resolve_tolerances(const Assembly& assembly, double length = 0.0,
                                            double angular = kAngularTolerance);

}  // namespace grasp
