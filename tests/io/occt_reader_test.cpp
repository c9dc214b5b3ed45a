// STEP / IGES / BREP reading through OpenCASCADE. The CAD files were written by
// tools/make_step_examples.cpp, which builds the geometry on its own (not through the .grasp.json
// reader), so comparing a STEP model with its .grasp.json twin cross-checks both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/io/load.h"
#include "grasp/model/error.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

fs::path data(const std::string& name) { return fs::path(GRASP_DATA_DIR) / "assemblies" / name; }
fs::path occt(const std::string& name) { return fs::path(GRASP_TEST_DATA_DIR) / "occt" / name; }

std::vector<std::string> names(const Assembly& a) {
  std::vector<std::string> out;
  for (const Part& p : a.parts) out.push_back(p.name);
  return out;
}

void expect_box(const Box3& b, const Vec3& lo, const Vec3& hi, double tol, const std::string& what) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.lo[k], lo[k], tol) << what << " lo[" << k << "]";
    EXPECT_NEAR(b.hi[k], hi[k], tol) << what << " hi[" << k << "]";
  }
}

void expect_closed_and_covered(const Part& p) {
  SCOPED_TRACE(p.name);
  EXPECT_TRUE(p.from_cad);
  EXPECT_TRUE(MeshTopology(p.mesh).closed());
  EXPECT_GT(p.mesh.volume(), 0.0);
  std::vector<int> seen(p.mesh.triangles.size(), 0);
  for (const AnalyticFace& f : p.faces) {
    for (int t : f.triangles) ++seen.at(static_cast<std::size_t>(t));
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

int count_type(const Part& p, SurfaceType t) {
  int n = 0;
  for (const AnalyticFace& f : p.faces) n += surface_type(f.surface) == t ? 1 : 0;
  return n;
}

std::string message_of(const fs::path& path) {
  try {
    (void)load_assembly(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Every part of a STEP model has the bounding box of its .grasp.json twin (same name).
void expect_same_as_json(const Assembly& step, const Assembly& json) {
  ASSERT_EQ(names(step), names(json));
  for (std::size_t i = 0; i < step.parts.size(); ++i) {
    const Part& s = step.parts[i];
    const Part& j = json.parts[i];
    // Both meshes have their vertices on the exact surfaces; their boxes differ at most by the
    // chord deviation of either mesh.
    const double tol = s.mesh_deflection + j.mesh_deflection + 1e-9;
    expect_box(s.mesh.bounding_box(), j.mesh.bounding_box().lo, j.mesh.bounding_box().hi, tol, s.name);
    EXPECT_EQ(s.faces.size(), j.faces.size()) << s.name;
    for (const SurfaceType t : {SurfaceType::plane, SurfaceType::cylinder}) {
      EXPECT_EQ(count_type(s, t), count_type(j, t)) << s.name << ' ' << to_string(t);
    }
    EXPECT_NEAR(s.mesh.volume(), j.mesh.volume(), 1e-3 * std::abs(j.mesh.volume())) << s.name;
    expect_closed_and_covered(s);
  }
}

TEST(StepReader, CrateRoundTrip) {
  const LoadResult step = load_assembly(data("crate.step"));
  const LoadResult json = load_assembly(data("crate.grasp.json"));
  EXPECT_EQ(step.assembly.name, "crate");
  EXPECT_EQ(names(step.assembly), (std::vector<std::string>{"box", "cargo", "lid", "screw1", "screw2"}));
  EXPECT_TRUE(step.warnings.empty()) << step.warnings.front();
  expect_same_as_json(step.assembly, json.assembly);
  // The screws are two instances of one product, placed by their locations.
  const Part& s1 = step.assembly.parts[3];
  const Part& s2 = step.assembly.parts[4];
  EXPECT_NEAR((s1.pose.translation - Vec3(-10, 15, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s2.pose.translation - Vec3(-10, 45, 5)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(s1.pose.rotation.isIdentity(1e-12));
  expect_box(s2.mesh.bounding_box(), {-15, 39, -1}, {25, 51, 11}, s2.mesh_deflection, "screw2");
  // Same product, same mesh shape: the second is the first moved by (0, 30, 0).
  ASSERT_EQ(s1.mesh.vertices.size(), s2.mesh.vertices.size());
  for (std::size_t i = 0; i < s1.mesh.vertices.size(); ++i) {
    EXPECT_NEAR((s2.mesh.vertices[i] - s1.mesh.vertices[i] - Vec3(0, 30, 0)).norm(), 0.0, 1e-9);
  }
}

TEST(StepReader, SimpleRoundTrip) {
  const LoadResult step = load_assembly(data("simple.step"));
  const LoadResult json = load_assembly(data("simple.grasp.json"));
  EXPECT_EQ(step.assembly.name, "simple");
  expect_same_as_json(step.assembly, json.assembly);
  // block1's product is centred at its own origin and placed by a location (0, 0, 75).
  EXPECT_NEAR((step.assembly.parts[0].pose.translation - Vec3(0, 0, 75)).norm(), 0.0, 1e-12);
  // The peg's product runs along +z; its location turns +z onto +x.
  EXPECT_NEAR((step.assembly.parts[2].pose.apply_direction(Vec3::UnitZ()) - Vec3::UnitX()).norm(), 0.0,
              1e-12);
}

TEST(StepReader, NestedLocationsCompose) {
  const LoadResult r = load_assembly(occt("nested.step"));
  ASSERT_EQ(r.assembly.parts.size(), 2u);
  // The instance name wins; an unnamed instance takes its product's name.
  EXPECT_EQ(r.assembly.parts[0].name, "corner cube");
  EXPECT_EQ(r.assembly.parts[1].name, "cube");
  // [0,10]^3 turned a quarter about +z -> [-10,0] x [0,10]; + (0,50,0) + (100,0,0).
  expect_box(r.assembly.parts[0].mesh.bounding_box(), {90, 50, 0}, {100, 60, 10}, 1e-9, "corner");
  expect_box(r.assembly.parts[1].mesh.bounding_box(), {100, 0, 20}, {110, 10, 30}, 1e-9, "cube");
  for (const Part& p : r.assembly.parts) {
    expect_closed_and_covered(p);
    EXPECT_EQ(count_type(p, SurfaceType::plane), 6);
    EXPECT_NEAR(p.mesh.volume(), 1000.0, 1e-9);
  }
}

TEST(BrepReader, CompoundOfTwoSolidsGivesTwoParts) {
  const LoadResult r = load_assembly(occt("two_boxes.brep"));
  EXPECT_EQ(r.assembly.name, "two_boxes");
  EXPECT_EQ(names(r.assembly), (std::vector<std::string>{"two_boxes", "two_boxes-2"}));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("two_boxes -> two_boxes-2"), std::string::npos) << r.warnings[0];
  expect_box(r.assembly.parts[0].mesh.bounding_box(), {0, 0, 0}, {10, 10, 10}, 1e-12, "first");
  expect_box(r.assembly.parts[1].mesh.bounding_box(), {20, 0, 0}, {30, 10, 10}, 1e-12, "second");
  for (const Part& p : r.assembly.parts) {
    expect_closed_and_covered(p);
    EXPECT_NEAR(p.mesh.volume(), 1000.0, 1e-9);
    EXPECT_EQ(p.faces.size(), 6u);
  }
}

TEST(BrepReader, SolidWithoutFacesIsSkippedWithAWarning) {
  const LoadResult r = load_assembly(occt("empty_solid.brep"));
  ASSERT_EQ(r.assembly.parts.size(), 1u);
  EXPECT_NEAR(r.assembly.parts[0].mesh.volume(), 6000.0, 1e-9);
  bool warned = false;
  for (const std::string& w : r.warnings) {
    warned = warned || (w.find("without faces") != std::string::npos &&
                        w.find("empty_solid") != std::string::npos);
  }
  EXPECT_TRUE(warned);
}

TEST(IgesReader, SurfaceModelIsSewnIntoASolid) {
  const LoadResult r = load_assembly(occt("box_faces.igs"));
  ASSERT_EQ(r.assembly.parts.size(), 1u);
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.name, "box_faces");
  expect_closed_and_covered(p);
  EXPECT_NEAR(p.mesh.volume(), 10.0 * 20.0 * 30.0, 1e-3);
  EXPECT_EQ(count_type(p, SurfaceType::plane), 6);
  expect_box(p.mesh.bounding_box(), {0, 0, 0}, {10, 20, 30}, 1e-6, "box_faces");
  // Outward normals after sewing: the +z face's triangles face +z.
  for (const AnalyticFace& f : p.faces) {
    const auto& pl = std::get<PlanarSurface>(f.surface);
    for (int t : f.triangles) EXPECT_GT(p.mesh.normal(t).dot(pl.normal), 0.999);
    const Vec3 c = p.mesh.corner(f.triangles[0], 0);
    const Vec3 centre(5, 10, 15);
    EXPECT_GT(pl.normal.dot(c - centre), 0.0);  // points away from the box centre
  }
}

TEST(IgesReader, OpenSurfaceModelIsAnError) {
  const std::string msg = message_of(occt("open_box.igs"));
  EXPECT_NE(msg.find("open_box.igs"), std::string::npos) << msg;
  EXPECT_NE(msg.find("IGES surface model could not be sewn into a closed solid"), std::string::npos)
      << msg;
}

TEST(StepReader, GarbageIsAnErrorNamingTheFile) {
  const std::string msg = message_of(occt("garbage.step"));
  EXPECT_NE(msg.find("garbage.step: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("STEP"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(OcctReader, CoarserDeflectionGivesFewerTriangles) {
  LoadOptions fine, coarse;
  fine.relative_deflection = 1e-4;
  coarse.relative_deflection = 1e-2;
  const Part peg_fine = load_assembly(data("simple.step"), fine).assembly.parts[2];
  const Part peg_coarse = load_assembly(data("simple.step"), coarse).assembly.parts[2];
  EXPECT_GT(peg_fine.mesh.triangles.size(), peg_coarse.mesh.triangles.size());
  // Deflection = fraction x bounding-box diagonal (peg: 100 x 40 x 40).
  const double diagonal = std::sqrt(100.0 * 100.0 + 2 * 40.0 * 40.0);
  EXPECT_NEAR(peg_fine.mesh_deflection, 1e-4 * diagonal, 1e-3 * 1e-4 * diagonal);
  // Every vertex of the coarse mesh lies on the exact cylinder (r = 20) or the end discs.
  for (const Vec3& v : peg_coarse.mesh.vertices) EXPECT_LE(std::hypot(v.y(), v.z()), 20.0 + 1e-9);
}

}  // namespace
}  // namespace grasp
