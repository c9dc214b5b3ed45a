#include "grasp/model/tolerances.h"

#include <cmath>
#include <numbers>
#include <string>

#include "grasp/model/error.h"

namespace grasp {

double default_length_tolerance(const Assembly& assembly) {
  const double diagonal = assembly.bounding_box().diagonal();
  return diagonal > 0.0 && std::isfinite(diagonal) ? kRelativeLengthTolerance * diagonal
                                                   : kLengthToleranceOfAPoint;
}

Tolerances resolve_tolerances(const Assembly& assembly, double length, double angular) {
  if (length < 0.0 || !std::isfinite(length))
    throw Error(assembly.source,
                "length tolerance " + std::to_string(length) + " is negative or not finite");
  if (!(angular > 0.0) || angular >= std::numbers::pi / 2)
    throw Error(assembly.source,
                "angular tolerance " + std::to_string(angular) + " rad is not between 0 and pi/2");
  return {length > 0.0 ? length : default_length_tolerance(assembly), angular};
}

}  // namespace grasp
