// Constructive solid geometry for `.grasp.json` parts, as the thesis' assembly description file
// built parts from primitives and Booleans (thesis App. A.1, fig. A.1), evaluated exactly by
// OpenCASCADE so that planes, cylinders, cones and spheres survive as analytic faces.
//
//   grasp::detail::CsgNode peg;
//   peg.kind = grasp::detail::CsgKind::cylinder;
//   peg.radius = 20;
//   peg.height = 100;
//   TopoDS_Shape s = grasp::detail::build_csg(peg, {"simple.grasp.json", "peg"});
//
// Costs: one OpenCASCADE Boolean per child beyond the first of each Boolean node.
#pragma once

#include <TopLoc_Location.hxx>
#include <TopoDS_Shape.hxx>
#include <string>
#include <vector>

#include "grasp/geom/surface.h"
#include "grasp/geom/types.h"

namespace grasp::detail {

enum class CsgKind {
  box,
  cylinder,
  cone,
  sphere,
  torus,
  extrusion,
  revolve,
  union_of,
  difference,
  intersection
};

// One node of a CSG tree. Primitives are built in their own frame (box: corner at the origin,
// edges along +x, +y, +z; cylinder and cone: base disc at z = 0, along +z; sphere: centred at
// the origin; torus: centred at the origin about the z axis; extrusion: polygon in the z = 0
// plane, swept along +z; revolve: polygon in the (radius, z) half-plane, turned about the z axis
// by `angle` from the +x side counter-clockwise), `center` moves a box,
// cylinder, cone or extrusion so that its bounding box is centred at the origin, and then
// `placement` places the node in its parent's frame.
struct CsgNode {
  CsgKind kind = CsgKind::box;
  Vec3 size = Vec3::Ones();                 // box
  double radius = 1.0;                      // cylinder, sphere
  double radius1 = 1.0, radius2 = 0.0;      // cone: base and top radii (one may be 0)
  double major_radius = 2.0;                // torus: radius of the tube's centre circle
  double minor_radius = 1.0;                // torus: radius of the tube
  double angle = 360.0;                     // revolve: degrees, in (0, 360]
  double height = 1.0;                      // cylinder, cone, extrusion
  Polygon2 points;                          // extrusion: outer boundary (any orientation);
                                            // revolve: the profile, (radius ≥ 0, z) points
  std::vector<Polygon2> holes;              // extrusion: holes inside the outer boundary
  bool center = false;
  std::vector<CsgNode> children;            // Booleans: difference = first minus the rest
  Pose placement;
  std::string where;                        // JSON pointer of the node, for messages
};

struct CsgContext {
  std::string file;  // for messages
  std::string part;
};

// Builds the solid of a CSG tree. Boolean results are refined (coplanar and co-cylindrical
// faces merged) so that a box minus a cylinder keeps one face per planar side. Throws
// grasp::Error "<file>: part '<part>': <what> at <where>" when a primitive is degenerate or a
// Boolean fails or yields no solid.
[[nodiscard]] TopoDS_Shape build_csg(const CsgNode& node, const CsgContext& context);

// A gp_Trsf-backed location for a pose (rotation must be orthonormal), and the shape moved by it.
[[nodiscard]] TopLoc_Location pose_location(const Pose& pose);
[[nodiscard]] TopoDS_Shape place_shape(const TopoDS_Shape& shape, const Pose& pose);

}  // namespace grasp::detail
