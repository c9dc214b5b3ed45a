// B-rep faces that OpenCASCADE's mesher cannot mesh, made on purpose, so that the loader's
// fallbacks (src/io/occt_shape.cpp) are tested on faces known to fail: the tests first check that
// plain BRepMesh_IncrementalMesh leaves the broken face without triangles.
//
//   TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 20, 30).Shape();
//   grasp::test::break_face(box, 3, grasp::test::Breakage::collapsed_surface);
#pragma once

#include <TopoDS_Shape.hxx>
#include <vector>

namespace grasp::test {

enum class Breakage {
  // The face's plane is replaced by the same plane as a B-spline surface and the pcurves of its
  // edges are removed, as translators leave faces whose pcurves were lost: ShapeFix can project
  // the edges onto the surface again.
  bspline_without_pcurves,
  // The face's surface is replaced by a B-spline whose poles all coincide (a surface collapsed to
  // a point far from the face) and its pcurves are removed: nothing can be projected onto it, so
  // only the edges' 3-D curves are left.
  collapsed_surface,
};

// Breaks face `index` (1-based, in TopExp_Explorer order) of `shape` in place: the shape's
// other faces share the edges and keep their geometry.
void break_face(const TopoDS_Shape& shape, int index, Breakage how);

// Faces of `shape` (1-based) without a triangulation after meshing it with
// BRepMesh_IncrementalMesh at an absolute deflection; the shape's triangulation is cleared first
// and again after.
[[nodiscard]] std::vector<int> faces_brepmesh_cannot_mesh(const TopoDS_Shape& shape,
                                                          double deflection);

}  // namespace grasp::test
