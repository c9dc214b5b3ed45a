// Part symmetries from analytic faces (thesis App. A.2), used later to discard useless motions
// (thesis §3.3.2).
//
// A line L is an axis of symmetry of a part when every cylindrical and conical face has L as
// its axis, L passes through the center of every spherical face, and every planar face has its
// normal parallel to L; a point C is a point of symmetry when every face is spherical about C.
// Parts with freeform faces, or mesh-only parts, have none. Cost: linear in the faces.
#pragma once

#include "grasp/geom/types.h"
#include "grasp/model/assembly.h"
#include "grasp/model/tolerances.h"

namespace grasp {

struct PartSymmetry {
  enum class Kind { none, axis, point };
  Kind kind = Kind::none;
  Vec3 point = Vec3::Zero();  // a point on the axis, or the point of symmetry
  Vec3 axis = Vec3::Zero();   // unit, for Kind::axis
};

[[nodiscard]] PartSymmetry part_symmetry(const Part& part, double tolerance,
                                         double angular_tolerance = kAngularTolerance);

}  // namespace grasp
