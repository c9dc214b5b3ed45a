// B-rep faces that OpenCASCADE's mesher leaves without triangles: the loader retries them
// (ShapeFix, then a triangulation of the face's boundary) and skips what still fails, with a
// warning naming the file, the part and the face, instead of refusing the whole file. Every test
// first checks that plain BRepMesh_IncrementalMesh really fails on the broken face
// (support/broken_faces.h), so that none can pass because the face happened to mesh.
#include <gtest/gtest.h>

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "io/detail/occt_shape.h"
#include "support/broken_faces.h"
#include "support/cad_files.h"
#include "support/files.h"
#include "support/solids.h"

namespace grasp {
namespace {

using test::Breakage;

// The 10 x 20 x 30 box at the origin; BRepPrimAPI_MakeBox's faces are x = 0, x = 10, y = 0,
// y = 20, z = 0, z = 30, so face 3 is the 10 x 30 side y = 0 (area 300) and face 5 the
// 10 x 20 bottom z = 0 (area 200).
TopoDS_Shape box() { return BRepPrimAPI_MakeBox(10, 20, 30).Shape(); }
constexpr double kBoxVolume = 6000.0;
constexpr double kDeflection = 1e-3 * 37.416573867739416;  // 1e-3 of the diagonal sqrt(1400)

Part load(const TopoDS_Shape& solid, const std::string& name, std::vector<std::string>& warnings) {
  std::optional<Part> p = detail::solid_to_part(solid, name, "test.brep", LoadOptions{}, warnings);
  if (!p) throw std::runtime_error("no part");
  return std::move(*p);
}

// Area of the part's triangles whose corners all lie in the plane coordinate[axis] = value.
double area_in_plane(const Part& p, int axis, double value) {
  double area = 0.0;
  for (std::size_t t = 0; t < p.mesh.triangles.size(); ++t) {
    bool in = true;
    for (int k = 0; k < 3; ++k) {
      in = in && std::abs(p.mesh.vertices[p.mesh.triangles[t][k]][axis] - value) < 1e-9;
    }
    if (in) area += p.mesh.area(static_cast<int>(t));
  }
  return area;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// The warnings that mention `fragment`.
int count_mentioning(const std::vector<std::string>& warnings, const std::string& fragment) {
  return static_cast<int>(std::count_if(warnings.begin(), warnings.end(), [&](const std::string& w) {
    return w.find(fragment) != std::string::npos;
  }));
}

void expect_closed_box(const Part& p) {
  EXPECT_TRUE(MeshTopology(p.mesh).closed());
  EXPECT_NEAR(p.mesh.volume(), kBoxVolume, 1e-6);
  EXPECT_NEAR(area_in_plane(p, 1, 0.0), 300.0, 1e-9);   // the broken side y = 0
  EXPECT_NEAR(area_in_plane(p, 2, 0.0), 200.0, 1e-9);   // the bottom z = 0
  EXPECT_NEAR(area_in_plane(p, 1, 20.0), 300.0, 1e-9);  // the side opposite
  // Every triangle belongs to exactly one face.
  std::vector<int> seen(p.mesh.triangles.size(), 0);
  for (const AnalyticFace& f : p.faces) {
    for (int t : f.triangles) ++seen.at(static_cast<std::size_t>(t));
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

TEST(OcctMeshRecovery, FaceWithoutPcurvesIsHealedWithShapeFix) {
  const TopoDS_Shape solid = box();
  test::break_face(solid, 3, Breakage::bspline_without_pcurves);
  ASSERT_EQ(test::faces_brepmesh_cannot_mesh(solid, kDeflection), std::vector<int>{3});

  std::vector<std::string> warnings;
  const Part p = load(solid, "box", warnings);
  ASSERT_EQ(warnings.size(), 1U) << joined(warnings);
  const std::string& w = warnings[0];
  EXPECT_NE(w.find("test.brep: part 'box'"), std::string::npos) << w;
  EXPECT_NE(w.find("face 3 of 6"), std::string::npos) << w;
  EXPECT_NE(w.find("a B-spline surface"), std::string::npos) << w;
  EXPECT_NE(w.find("ShapeFix"), std::string::npos) << w;
  expect_closed_box(p);
  EXPECT_EQ(p.faces.size(), 6U);
}

TEST(OcctMeshRecovery, FaceOnACollapsedSurfaceIsMeshedFromItsBoundary) {
  const TopoDS_Shape solid = box();
  test::break_face(solid, 3, Breakage::collapsed_surface);
  ASSERT_EQ(test::faces_brepmesh_cannot_mesh(solid, kDeflection), std::vector<int>{3});

  std::vector<std::string> warnings;
  const Part p = load(solid, "box", warnings);
  ASSERT_EQ(warnings.size(), 1U) << joined(warnings);
  const std::string& w = warnings[0];
  EXPECT_NE(w.find("part 'box'"), std::string::npos) << w;
  EXPECT_NE(w.find("face 3 of 6"), std::string::npos) << w;
  EXPECT_NE(w.find("boundary"), std::string::npos) << w;
  expect_closed_box(p);
  EXPECT_EQ(p.faces.size(), 6U);
}

// Two faces broken two ways: one warning line for the part, naming both faces and how each was
// recovered.
TEST(OcctMeshRecovery, OneWarningPerPartNamesEveryRecoveredFace) {
  const TopoDS_Shape solid = box();
  test::break_face(solid, 3, Breakage::collapsed_surface);
  test::break_face(solid, 5, Breakage::bspline_without_pcurves);
  ASSERT_EQ(test::faces_brepmesh_cannot_mesh(solid, kDeflection), (std::vector<int>{3, 5}));

  std::vector<std::string> warnings;
  const Part p = load(solid, "box", warnings);
  ASSERT_EQ(warnings.size(), 1U) << joined(warnings);
  const std::string& w = warnings[0];
  EXPECT_NE(w.find("face 3 of 6"), std::string::npos) << w;
  EXPECT_NE(w.find("face 5 of 6"), std::string::npos) << w;
  EXPECT_LT(w.find("face 3 of 6"), w.find("face 5 of 6")) << w;
  expect_closed_box(p);
}

// A cylinder whose side lies on a collapsed surface: its boundary (two circles and the seam)
// bounds no flat region, so the face is skipped; the part still loads with its two caps, and
// the open mesh is warned of.
// The index of the cylinder's side among its faces (0 when there is none).
int side_of(const TopoDS_Shape& cylinder) {
  int index = 1;
  for (TopExp_Explorer ex(cylinder, TopAbs_FACE); ex.More(); ex.Next(), ++index) {
    TopLoc_Location loc;
    if (BRep_Tool::Surface(TopoDS::Face(ex.Current()), loc)->IsKind(
            STANDARD_TYPE(Geom_CylindricalSurface))) {
      return index;
    }
  }
  return 0;
}

TEST(OcctMeshRecovery, FaceThatCannotBeRecoveredIsSkippedWithAWarning) {
  const TopoDS_Shape solid = BRepPrimAPI_MakeCylinder(5, 20).Shape();
  const int side = side_of(solid);
  ASSERT_GT(side, 0);
  test::break_face(solid, side, Breakage::collapsed_surface);
  ASSERT_EQ(test::faces_brepmesh_cannot_mesh(solid, 1e-3 * std::sqrt(500.0)),
            std::vector<int>{side});

  std::vector<std::string> warnings;
  const Part p = load(solid, "roller", warnings);
  const std::string face = "face " + std::to_string(side) + " of 3";
  ASSERT_EQ(count_mentioning(warnings, face), 1) << joined(warnings);
  const std::string& w = *std::find_if(warnings.begin(), warnings.end(), [&](const std::string& s) {
    return s.find(face) != std::string::npos;
  });
  EXPECT_NE(w.find("test.brep: part 'roller': " + face + " (a B-spline surface) could not be "
                   "meshed; skipped"),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("hole"), std::string::npos) << w;
  EXPECT_EQ(count_mentioning(warnings, "open mesh"), 1) << joined(warnings);
  EXPECT_FALSE(MeshTopology(p.mesh).closed());
  EXPECT_EQ(p.faces.size(), 2U);  // the caps
  const double cap = std::numbers::pi * 25.0;
  EXPECT_NEAR(area_in_plane(p, 2, 0.0), cap, 0.01 * cap);
  EXPECT_NEAR(area_in_plane(p, 2, 20.0), cap, 0.01 * cap);
}

// Planning goes on with a part that has a hole: the roller whose side was skipped stands on a
// plate [-10,10]^2 x [-2,0]. Contacts, the interference check and the sweeps take its open mesh:
// the bottom cap rests on the plate (one planar link), nothing interferes, and the plan lifts
// the roller off.
TEST(OcctMeshRecovery, PlanningGoesOnWithAPartWhoseFaceWasSkipped) {
  const TopoDS_Shape solid = BRepPrimAPI_MakeCylinder(5, 20).Shape();
  const int side = side_of(solid);
  ASSERT_GT(side, 0);
  test::break_face(solid, side, Breakage::collapsed_surface);
  ASSERT_EQ(test::faces_brepmesh_cannot_mesh(solid, 1e-3 * std::sqrt(500.0)),
            std::vector<int>{side});
  std::vector<std::string> warnings;
  const Assembly a =
      test::make_assembly({test::make_box("plate", {-10, -10, -2}, {10, 10, 0}),
                           load(solid, "roller", warnings)});
  ASSERT_FALSE(MeshTopology(a.parts[1].mesh).closed());

  const AssemblyAnalysis an = analyse_assembly(a, {});
  EXPECT_TRUE(an.interferences.empty());
  ASSERT_EQ(an.graph.links.size(), 1U);
  const PlanResult r = plan(a, an.graph, PlanRequest{});
  ASSERT_EQ(r.sequence.size(), 1U) << r.reason;
  EXPECT_EQ(r.sequence[0].moving.members(), std::vector<int>{1});  // the roller moves
}

// The same through a file: a BREP file whose box has a face BRepMesh cannot mesh loads, with the
// warning naming the file.
TEST(OcctMeshRecovery, BrepFileWithABrokenFaceLoads) {
  const test::TempDir dir("grasp_mesh_recovery");
  const TopoDS_Shape solid = box();
  test::break_face(solid, 3, Breakage::collapsed_surface);
  const std::string file = (dir.path() / "broken.brep").string();
  ASSERT_TRUE(BRepTools::Write(solid, file.c_str()));

  const LoadResult r = load_assembly(file);
  ASSERT_EQ(r.assembly.parts.size(), 1U);
  ASSERT_EQ(r.warnings.size(), 1U) << joined(r.warnings);
  EXPECT_NE(r.warnings[0].find(file + ": part 'broken': BRepMesh left faces without triangles; "
                               "face 3 of 6 (a B-spline surface) meshed flat from its boundary"),
            std::string::npos)
      << r.warnings[0];
  expect_closed_box(r.assembly.parts[0]);
}

// A STEP file whose face still fails after the STEP reader's own healing: the first planar face
// written lies on a surface collapsed to a point (support/cad_files.h). The part loads, that face
// meshed from its boundary.
TEST(OcctMeshRecovery, StepFileWithABrokenFaceLoads) {
  const test::TempDir dir("grasp_mesh_recovery");
  const std::string file = (dir.path() / "broken.step").string();
  test::write_step_components_with_broken_face(file, "product",
                                               {{"housing", "", {{"", {0, 0, 0}, {10, 20, 30}}}}});
  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(file.c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  ASSERT_EQ(test::faces_brepmesh_cannot_mesh(reader.OneShape(), kDeflection).size(), 1U);

  const LoadResult r = load_assembly(file);
  ASSERT_EQ(r.assembly.parts.size(), 1U);
  ASSERT_EQ(r.warnings.size(), 1U) << joined(r.warnings);
  const std::string& w = r.warnings[0];
  EXPECT_NE(w.find(file + ": part 'housing': BRepMesh left faces without triangles; face "),
            std::string::npos)
      << w;
  EXPECT_NE(w.find(" of 6 (a B-spline surface) meshed flat from its boundary"), std::string::npos)
      << w;
  expect_closed_box(r.assembly.parts[0]);
}

}  // namespace
}  // namespace grasp
