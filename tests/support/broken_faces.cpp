#include "support/broken_faces.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Poly_Triangulation.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <stdexcept>

namespace grasp::test {

void break_face(const TopoDS_Shape& shape, int index, Breakage how) {
  TopExp_Explorer ex(shape, TopAbs_FACE);
  for (int i = 1; i < index && ex.More(); ++i) ex.Next();
  if (!ex.More()) throw std::runtime_error("break_face: no face " + std::to_string(index));
  const TopoDS_Face face = TopoDS::Face(ex.Current());
  TopLoc_Location loc;
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face, loc);
  const double tol = BRep_Tool::Tolerance(face);
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  BRep_Builder builder;
  if (how == Breakage::bspline_without_pcurves) {
    // One unit of margin round the face's parameter box, so the B-spline covers the face.
    const Handle(Geom_RectangularTrimmedSurface) patch =
        new Geom_RectangularTrimmedSurface(surface, u0 - 1, u1 + 1, v0 - 1, v1 + 1);
    builder.UpdateFace(face, GeomConvert::SurfaceToBSplineSurface(patch), loc, tol);
  } else {
    TColgp_Array2OfPnt poles(1, 2, 1, 2);
    poles.Init(gp_Pnt(1000, 1000, 1000));
    TColStd_Array1OfReal uknots(1, 2), vknots(1, 2);
    uknots(1) = u0 - 1;
    uknots(2) = u1 + 1;
    vknots(1) = v0 - 1;
    vknots(2) = v1 + 1;
    TColStd_Array1OfInteger mults(1, 2);
    mults.Init(2);
    builder.UpdateFace(face, new Geom_BSplineSurface(poles, uknots, vknots, mults, mults, 1, 1),
                       loc, tol);
  }
  for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
    builder.UpdateEdge(TopoDS::Edge(e.Current()), Handle(Geom2d_Curve)(), face, tol);
  }
}

std::vector<int> faces_brepmesh_cannot_mesh(const TopoDS_Shape& shape, double deflection) {
  BRepTools::Clean(shape);
  const BRepMesh_IncrementalMesh mesher(shape, deflection, false, 0.35, false);
  std::vector<int> failed;
  int index = 1;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next(), ++index) {
    TopLoc_Location loc;
    const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(TopoDS::Face(ex.Current()), loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) failed.push_back(index);
  }
  BRepTools::Clean(shape);
  return failed;
}

}  // namespace grasp::test
