// CAD files written at test time, so that reader tests state their geometry in the test: a STEP
// assembly whose components (products) hold several named solid bodies, as CAD systems export a
// spring modelled as one component of coil and legs, and a BREP file of loose solids.
//
//   grasp::test::write_step_components(dir / "spring.step", "spring_asm",
//       {{"spring", "", {{"coil", {0, 0, 0}, {10, 10, 40}}, {"leg", {9.75, 4, 0}, {20, 6, 2}}}}});
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "grasp/geom/types.h"

namespace grasp::test {

// An axis-aligned box body [lo, hi] with the body name a CAD system shows ("" for none).
struct BoxBody {
  std::string name;
  Vec3 lo, hi;
};

// One product instance: `product` names the product, `instance` the occurrence ("" writes none),
// its shape is a compound of the bodies (each a named sub-shape, written as a named
// MANIFOLD_SOLID_BREP), placed at the identity.
struct BoxComponent {
  std::string product;
  std::string instance;
  std::vector<BoxBody> bodies;
};

// A STEP (AP214) file: one assembly named `assembly` of the components, in order, through
// OpenCASCADE XCAF with sub-shape names written. Throws std::runtime_error on failure.
void write_step_components(const std::filesystem::path& path, const std::string& assembly,
                           const std::vector<BoxComponent>& components);

// An OpenCASCADE BREP file of one compound holding the boxes as loose solids (no names).
void write_brep_boxes(const std::filesystem::path& path, const std::vector<BoxBody>& boxes);

// As write_step_components, with the surface of the first planar face in the file (the first
// PLANE entity) replaced by a B-spline surface whose poles all coincide, far from the face: the
// STEP reader's healing cannot project the face's edges onto it, so OpenCASCADE's mesher leaves
// that face without triangles. Which box face it is depends on the writer's order.
void write_step_components_with_broken_face(const std::filesystem::path& path,
                                            const std::string& assembly,
                                            const std::vector<BoxComponent>& components);

// As write_brep_boxes, with face `face` of box `box` (0-based) broken so that OpenCASCADE's
// mesher leaves it without triangles: its surface collapsed to a point and its pcurves removed
// (support/broken_faces.h). Faces are numbered from 1 in BRepPrimAPI_MakeBox's order: x = lo,
// x = hi, y = lo, y = hi, z = lo, z = hi.
void write_brep_boxes_with_broken_face(const std::filesystem::path& path,
                                       const std::vector<BoxBody>& boxes, std::size_t box,
                                       int face);

}  // namespace grasp::test
