// Mesh input (OBJ, STL, PLY, glTF, directories) and planar faces derived from facets.
// Expected names, counts, boxes, areas and loops are worked out by hand from the data, which
// tests/data/mesh/make_data.py writes (it checks every solid's volume before writing).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "support/files.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

const std::string kMeshDir = std::string(GRASP_TEST_DATA_DIR) + "/mesh/";

LoadResult load(const std::string& name) { return load_assembly(kMeshDir + name); }

std::vector<std::string> names(const Assembly& a) {
  std::vector<std::string> out;
  for (const Part& p : a.parts) out.push_back(p.name);
  return out;
}

void expect_box(const Box3& box, const Vec3& lo, const Vec3& hi, double eps = 0.0) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(box.lo[k], lo[k], eps) << "lo[" << k << "]";
    EXPECT_NEAR(box.hi[k], hi[k], eps) << "hi[" << k << "]";
  }
}

double loop_area(const Polygon2& loop) {
  double twice = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[(i + 1) % loop.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

// Properties every derived face set has, checked independently of how it was built: each
// triangle in exactly one face, planar faces flat within 2 × tolerance around their plane, with
// normals agreeing with their triangles' normals.
void expect_valid_faces(const Part& part, double tolerance) {
  std::vector<int> count(part.mesh.triangles.size(), 0);
  for (const AnalyticFace& face : part.faces) {
    EXPECT_TRUE(face.from_facets);
    for (const int t : face.triangles) {
      ASSERT_GE(t, 0);
      ASSERT_LT(t, static_cast<int>(count.size()));
      ++count[t];
    }
    const auto* plane = std::get_if<PlanarSurface>(&face.surface);
    if (plane == nullptr) continue;
    EXPECT_NEAR(plane->normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(plane->u.dot(plane->v), 0.0, 1e-12);
    EXPECT_NEAR((plane->u.cross(plane->v) - plane->normal).norm(), 0.0, 1e-12);
    for (const int t : face.triangles) {
      EXPECT_GT(part.mesh.normal(t).dot(plane->normal), 0.99);
      for (int k = 0; k < 3; ++k) {
        EXPECT_LE(std::abs(plane->normal.dot(part.mesh.corner(t, k) - plane->origin)),
                  2 * tolerance + 1e-12);
      }
    }
  }
  for (size_t t = 0; t < count.size(); ++t) EXPECT_EQ(count[t], 1) << "triangle " << t;
}

const PlanarSurface& planar(const AnalyticFace& face) {
  const auto* plane = std::get_if<PlanarSurface>(&face.surface);
  EXPECT_NE(plane, nullptr);
  static const PlanarSurface none;
  return plane != nullptr ? *plane : none;
}

bool closed(const Part& part) { return MeshTopology(part.mesh).closed(); }

// A scratch directory of its own per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(testing::TempDir()) /
            (std::string("grasp_mesh_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

 private:
  fs::path path_;
};

// Bytes from a fixed linear congruential generator: "binary garbage", the same on every run, with
// NUL and other control bytes in it.
std::string garbage(size_t n) {
  std::string s(n, '\0');
  std::uint32_t x = 12345;
  for (char& c : s) {
    x = x * 1664525u + 1013904223u;
    c = static_cast<char>(x >> 24);
  }
  return s;
}

// Expects load_assembly(path) to throw grasp::Error whose message names the file and contains
// `what`.
void expect_error(const fs::path& path, const std::string& what) {
  try {
    (void)load_assembly(path);
    ADD_FAILURE() << path << " loaded without error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.filename().string()), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

// ----------------------------------------------------------------------------------------------
// OBJ

TEST(MeshReader, ObjPartsAreNamedObjectsInFileOrder) {
  const LoadResult r = load("three_parts.obj");
  EXPECT_EQ(r.assembly.name, "three_parts");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"base", "left post", "right post"}));
  EXPECT_TRUE(r.warnings.empty());
  const Vec3 lo[3] = {{0, 0, 0}, {0, 0, 1}, {5, 0, 1}};
  const Vec3 hi[3] = {{6, 2, 1}, {1, 2, 4}, {6, 2, 3}};
  const double volume[3] = {12, 6, 4};
  for (int i = 0; i < 3; ++i) {
    const Part& p = r.assembly.parts[i];
    EXPECT_EQ(p.mesh.triangles.size(), 12u) << p.name;
    EXPECT_EQ(p.mesh.vertices.size(), 8u) << p.name;  // welded: one vertex per box corner
    expect_box(p.mesh.bounding_box(), lo[i], hi[i]);
    EXPECT_NEAR(p.mesh.volume(), volume[i], 1e-12) << p.name;
    EXPECT_TRUE(closed(p)) << p.name;
    EXPECT_TRUE(p.pose.is_identity());
    EXPECT_EQ(p.mesh_deflection, 0.0);
    EXPECT_FALSE(p.from_cad);
    EXPECT_EQ(p.faces.size(), 6u) << p.name;
  }
}

TEST(MeshReader, ObjObjectWithTwoShellsIsOnePart) {
  const LoadResult r = load("two_shells.obj");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"pair"}));
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.mesh.triangles.size(), 24u);
  expect_box(p.mesh.bounding_box(), {0, 0, 0}, {4, 1, 1});
  EXPECT_NEAR(p.mesh.volume(), 2.0, 1e-12);
  // Coplanar faces of the two cubes are not edge-connected: 6 faces per cube.
  EXPECT_EQ(p.faces.size(), 12u);
  expect_valid_faces(p, 1e-6);
}

TEST(MeshReader, ObjGroupsNamePartsAndAReopenedGroupContinuesItsPart) {
  const LoadResult r = load("groups.obj");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"alpha", "beta"}));
  EXPECT_TRUE(r.warnings.empty());  // alpha's two halves close the cube
  const Part& alpha = r.assembly.parts[0];
  const Part& beta = r.assembly.parts[1];
  EXPECT_EQ(alpha.mesh.triangles.size(), 12u);
  EXPECT_EQ(beta.mesh.triangles.size(), 12u);
  EXPECT_TRUE(closed(alpha));
  EXPECT_TRUE(closed(beta));
  expect_box(alpha.mesh.bounding_box(), {0, 0, 0}, {1, 1, 1});
  expect_box(beta.mesh.bounding_box(), {0, 0, 1}, {1, 1, 2});
}

TEST(MeshReader, ObjMaterialSplitsAreMergedIntoOnePart) {
  const LoadResult r = load("materials.obj");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"crate"}));
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.mesh.triangles.size(), 12u);
  EXPECT_TRUE(closed(p));
  EXPECT_NEAR(p.mesh.volume(), 1.0, 1e-12);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(MeshReader, ObjDegenerateTrianglesAreDropped) {
  const LoadResult r = load("degenerate.obj");
  ASSERT_EQ(r.assembly.parts.size(), 1u);
  EXPECT_EQ(r.assembly.parts[0].mesh.triangles.size(), 12u);
  EXPECT_TRUE(closed(r.assembly.parts[0]));
  EXPECT_TRUE(r.warnings.empty());
}

TEST(MeshReader, ObjOpenMeshLoadsWithAWarning) {
  const LoadResult r = load("open_cube.obj");
  ASSERT_EQ(r.assembly.parts.size(), 1u);
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.mesh.triangles.size(), 10u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("open_cube.obj"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("'open'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("open mesh"), std::string::npos) << r.warnings[0];
  EXPECT_EQ(p.faces.size(), 5u);
  expect_valid_faces(p, 1e-6);
}

TEST(MeshReader, ObjFaceWithoutObjectsOrGroupsIsNamedByStem) {
  ScratchDir dir;
  // Starts with a UTF-8 byte order mark, as some Windows tools write.
  const fs::path p = dir.write("lone.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const LoadResult r = load_assembly(p);
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"lone"}));
  EXPECT_EQ(r.warnings.size(), 1u);  // a single triangle is open
}

// A concave hexagon given before its vertices (allowed by the format) is still ear-clipped into
// 4 triangles covering the L of area 3 exactly (a fan from its first corner, (2, 1), would
// cover area 4 with one triangle flipped).
TEST(MeshReader, ObjFaceMayReferToVerticesDefinedLater) {
  ScratchDir dir;
  const fs::path p = dir.write("ell.obj",
                               "o ell\nf 1 2 3 4 5 6\n"
                               "v 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\n");
  const LoadResult r = load_assembly(p);
  ASSERT_EQ(r.assembly.parts.size(), 1u);
  const Part& part = r.assembly.parts[0];
  ASSERT_EQ(part.mesh.triangles.size(), 4u);
  double area = 0.0;
  for (int t = 0; t < 4; ++t) {
    area += part.mesh.area(t);
    EXPECT_NEAR((part.mesh.normal(t) - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

// ----------------------------------------------------------------------------------------------
// STL, PLY, glTF

TEST(MeshReader, AsciiStlIsOnePartNamedByFileStem) {
  const LoadResult r = load("cube_ascii.stl");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"cube_ascii"}));
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.mesh.triangles.size(), 12u);
  EXPECT_EQ(p.mesh.vertices.size(), 8u);
  EXPECT_TRUE(closed(p));
  expect_box(p.mesh.bounding_box(), {0, 0, 0}, {2, 1, 1});
  EXPECT_EQ(p.faces.size(), 6u);
}

// Binary STL stores float; 0.1f must come back as the double 0.1, the number the exporter wrote.
TEST(MeshReader, BinaryStlKeepsTheWrittenDecimals) {
  const Vec3 lo(0.1, 0.2, 0.3), hi(1.1, 2.7, 0.9);
  const Vec3 c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                     {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                     {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::string bytes(80, ' ');
  bytes.replace(0, 11, "solid fake ");  // binary files may start like ASCII ones
  auto put_u32 = [&](std::uint32_t x) { bytes.append(reinterpret_cast<const char*>(&x), 4); };
  auto put_f = [&](float x) { bytes.append(reinterpret_cast<const char*>(&x), 4); };
  put_u32(12);
  for (const auto& q : quads) {
    const int tris[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
    for (const auto& t : tris) {
      for (int k = 0; k < 3; ++k) put_f(0.0f);  // normal: readers must not rely on it
      for (const int v : t) {
        for (int k = 0; k < 3; ++k) put_f(static_cast<float>(c[v][k]));
      }
      bytes.append(2, '\0');
    }
  }
  ASSERT_EQ(bytes.size(), 84u + 12u * 50u);
  ScratchDir dir;
  const LoadResult r = load_assembly(dir.write("plate.stl", bytes));
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"plate"}));
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.mesh.triangles.size(), 12u);
  EXPECT_TRUE(closed(p));
  expect_box(p.mesh.bounding_box(), lo, hi);  // exact
  EXPECT_TRUE(r.warnings.empty());
}

TEST(MeshReader, PlyIsOnePartNamedByFileStem) {
  const LoadResult r = load("block.ply");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"block"}));
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.mesh.triangles.size(), 12u);
  EXPECT_TRUE(closed(p));
  EXPECT_NEAR(p.mesh.volume(), 1.0, 1e-12);
  expect_box(p.mesh.bounding_box(), {10, 0, 0}, {11, 1, 1});
}

// nodes.gltf: "left" translated by (5, 0, 0); "inner" translated by (2, 0, 0) inside "frame",
// which is rotated 90° about z and translated by (0, 10, 0), so the unit cube lands on
// x in [-1, 0], y in [12, 13]; an unnamed node at (20, 0, 0) takes its mesh's name.
TEST(MeshReader, GltfNodeTransformsAreComposed) {
  const LoadResult r = load("nodes.gltf");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"left", "inner", "unit cube"}));
  const double eps = 1e-6;  // the rotation passes through float
  expect_box(r.assembly.parts[0].mesh.bounding_box(), {5, 0, 0}, {6, 1, 1}, eps);
  expect_box(r.assembly.parts[1].mesh.bounding_box(), {-1, 12, 0}, {0, 13, 1}, eps);
  expect_box(r.assembly.parts[2].mesh.bounding_box(), {20, 0, 0}, {21, 1, 1}, eps);
  for (const Part& p : r.assembly.parts) {
    EXPECT_EQ(p.mesh.triangles.size(), 12u) << p.name;
    EXPECT_NEAR(p.mesh.volume(), 1.0, 1e-5) << p.name;
    EXPECT_TRUE(closed(p)) << p.name;
    EXPECT_EQ(p.faces.size(), 6u) << p.name;
  }
  EXPECT_TRUE(r.warnings.empty());
}

// glTF is y-up by its specification (§3.4); OBJ, STL and PLY say nothing about up.
TEST(MeshReader, GltfDeclaresYUpAndOtherFormatsNothing) {
  const LoadResult stacked = load("stacked_y.gltf");
  EXPECT_EQ(stacked.assembly.up, UpAxis::plus_y);
  EXPECT_EQ(names(stacked.assembly), (std::vector<std::string>{"bottom", "top"}));
  // "top" sits on "bottom" along +y: the unit cube moved by (0, 1, 0).
  expect_box(stacked.assembly.parts[1].mesh.bounding_box(), {0, 1, 0}, {1, 2, 1});
  EXPECT_EQ(load("nodes.gltf").assembly.up, UpAxis::plus_y);
  for (const char* file : {"cube.obj", "cube_ascii.stl", "block.ply"})
    EXPECT_FALSE(load(file).assembly.up.has_value()) << file;
  // A directory declares y-up only when all its files are glTF; dir/ mixes OBJ, STL and PLY.
  EXPECT_FALSE(load("dir").assembly.up.has_value());
  const grasp::test::TempDir tmp("grasp_mesh_test");
  fs::copy_file(kMeshDir + "stacked_y.gltf", tmp.path() / "a.gltf");
  fs::copy_file(kMeshDir + "nodes.gltf", tmp.path() / "b.gltf");
  EXPECT_EQ(load_assembly(tmp.path()).assembly.up, UpAxis::plus_y);
  fs::copy_file(kMeshDir + "cube.obj", tmp.path() / "c.obj");
  EXPECT_FALSE(load_assembly(tmp.path()).assembly.up.has_value());
}

TEST(MeshReader, DuplicateNamesAreRenamedWithAWarning) {
  const LoadResult r = load("duplicates.gltf");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"peg", "peg-2"}));
  expect_box(r.assembly.parts[1].mesh.bounding_box(), {3, 0, 0}, {4, 1, 1});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("duplicates.gltf"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("peg -> peg-2"), std::string::npos) << r.warnings[0];
}

// ----------------------------------------------------------------------------------------------
// Directories

TEST(MeshReader, DirectoryGivesOnePartPerFileInNameOrder) {
  const LoadResult r = load_assembly(kMeshDir + "dir");
  EXPECT_EQ(r.assembly.name, "dir");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"alpha", "beta", "gamma"}));
  // Two objects, one file: two unit cubes stacked, 24 triangles, whose common square is written
  // front and back. The repair on load drops both sides (2 + 2 triangles): one 1 × 1 × 2 solid.
  EXPECT_EQ(r.assembly.parts[0].mesh.triangles.size(), 20u);
  EXPECT_TRUE(closed(r.assembly.parts[0]));
  EXPECT_NEAR(r.assembly.parts[0].mesh.volume(), 2.0, 1e-12);
  expect_box(r.assembly.parts[0].mesh.bounding_box(), {0, 0, 0}, {1, 1, 2});
  expect_box(r.assembly.parts[1].mesh.bounding_box(), {1, 0, 0}, {2, 1, 1});
  expect_box(r.assembly.parts[2].mesh.bounding_box(), {2, 0, 0}, {3, 1, 1});
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("notes.txt"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("part 'alpha' repaired: 2 back-to-back duplicate faces dropped, 2 "
                               "faces between touching shells dropped"),
            std::string::npos)
      << r.warnings[1];
  // A trailing slash names the assembly the same way.
  EXPECT_EQ(load_assembly(kMeshDir + "dir/").assembly.name, "dir");
}

TEST(MeshReader, DirectoryFilesWithTheSameStemAreRenamed) {
  const LoadResult r = load_assembly(kMeshDir + "dup");
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"box", "box-2"}));
  expect_box(r.assembly.parts[0].mesh.bounding_box(), {0, 0, 0}, {1, 1, 1});  // box.obj
  expect_box(r.assembly.parts[1].mesh.bounding_box(), {1, 0, 0}, {2, 1, 1});  // box.stl
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("box -> box-2"), std::string::npos) << r.warnings[0];
}

TEST(MeshReader, DirectoryWithoutMeshFilesIsAnError) {
  ScratchDir dir;
  expect_error(dir.path(), "no mesh files");
  dir.write("readme.txt", "nothing here");
  expect_error(dir.path(), "no mesh files");
}

// ----------------------------------------------------------------------------------------------
// Bad input

TEST(MeshReader, MissingFileIsAnError) {
  expect_error(kMeshDir + "does_not_exist.obj", "no such file");
}

TEST(MeshReader, UnknownExtensionIsAnError) {
  ScratchDir dir;
  expect_error(dir.write("model.xyz", "v 0 0 0\n"), "unknown file type");
}

TEST(MeshReader, ObjWithoutFacesIsAnError) { expect_error(kMeshDir + "no_faces.obj", "no faces"); }

TEST(MeshReader, NanCoordinateIsAnError) { expect_error(kMeshDir + "nan.obj", "non-finite"); }

TEST(MeshReader, AllDegenerateTrianglesLeaveAnEmptyMesh) {
  ScratchDir dir;
  const fs::path p = dir.write("flat.obj", "o line\nv 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  expect_error(p, "empty mesh");
}

TEST(MeshReader, ObjIndexOutOfRangeIsAnErrorWithLine) {
  ScratchDir dir;
  expect_error(dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "line 4");
  expect_error(dir.write("bad2.obj", "v 0 0 zero\n"), "line 1");
}

TEST(MeshReader, BinaryGarbageWithAMeshExtensionIsAnError) {
  ScratchDir dir;
  for (const char* name : {"junk.stl", "junk.obj", "junk.ply", "junk.gltf", "junk.glb"}) {
    SCOPED_TRACE(name);
    expect_error(dir.write(name, garbage(3001)), "");
  }
  // Text that starts like an ASCII STL but holds no facet.
  expect_error(dir.write("words.stl", "solid words\nthis is not a facet\nendsolid words\n"), "");
}

// data/assemblies/blocks.obj (scripts/make-blocks-obj): five boxes touching face to face.
TEST(MeshReader, BlocksExampleLoads) {
  const LoadResult r = load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/blocks.obj");
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(names(r.assembly),
            (std::vector<std::string>{"base slab", "left pier", "right pier", "deck", "capstone"}));
  const double volume[5] = {6, 2, 2, 6, 1};
  for (int i = 0; i < 5; ++i) {
    const Part& p = r.assembly.parts[i];
    EXPECT_TRUE(closed(p)) << p.name;
    EXPECT_NEAR(p.mesh.volume(), volume[i], 1e-12) << p.name;
    EXPECT_EQ(p.faces.size(), 6u) << p.name;
  }
  // Boxes meet in rectangles of positive area (face contact) or not at all, never in volume:
  // slab-piers, piers-deck, deck-capstone.
  int touching = 0;
  for (int i = 0; i < 5; ++i) {
    for (int j = i + 1; j < 5; ++j) {
      const Box3 a = r.assembly.parts[i].mesh.bounding_box();
      const Box3 b = r.assembly.parts[j].mesh.bounding_box();
      const Vec3 overlap = (a.hi.cwiseMin(b.hi) - a.lo.cwiseMax(b.lo)).cwiseMax(0.0);
      EXPECT_EQ(overlap.prod(), 0.0) << i << " " << j;
      const bool face_contact = (overlap.array() == 0.0).count() == 1 &&
                                (a.hi.cwiseMin(b.hi).array() >= a.lo.cwiseMax(b.lo).array()).all();
      touching += face_contact ? 1 : 0;
    }
  }
  EXPECT_EQ(touching, 5);
}

// ----------------------------------------------------------------------------------------------
// Faces derived from facets

TEST(DerivedFaces, CubeHasSixSquareFaces) {
  const LoadResult r = load("cube.obj");
  const Part& p = r.assembly.parts[0];
  ASSERT_EQ(p.faces.size(), 6u);
  expect_valid_faces(p, 1e-6);
  std::vector<Vec3> normals;
  for (const AnalyticFace& f : p.faces) {
    const PlanarSurface& s = planar(f);
    EXPECT_EQ(f.triangles.size(), 2u);
    ASSERT_EQ(s.loops.size(), 1u);
    EXPECT_EQ(s.loops[0].size(), 4u);
    EXPECT_NEAR(loop_area(s.loops[0]), 1.0, 1e-12);  // counter-clockwise seen from outside
    // The face lies on the cube's boundary plane its normal points out of.
    const Vec3 centre(0.5, 0.5, 0.5);
    EXPECT_NEAR(s.normal.dot(s.origin - centre), 0.5, 1e-12);
    normals.push_back(s.normal);
  }
  // The six axis directions, once each.
  for (int k = 0; k < 3; ++k) {
    for (const double sign : {-1.0, 1.0}) {
      const Vec3 axis = sign * Vec3::Unit(k);
      EXPECT_EQ(std::count_if(normals.begin(), normals.end(),
                              [&](const Vec3& n) { return (n - axis).norm() < 1e-12; }),
                1);
    }
  }
}

// The L prism's caps are concave hexagons (4 triangles each, 6-vertex loop of area 3); its 6
// sides are rectangles.
TEST(DerivedFaces, LShapedPrismHasEightFaces) {
  const LoadResult r = load("lprism.obj");
  const Part& p = r.assembly.parts[0];
  EXPECT_EQ(p.mesh.triangles.size(), 20u);
  EXPECT_TRUE(closed(p));
  EXPECT_NEAR(p.mesh.volume(), 3.0, 1e-12);
  ASSERT_EQ(p.faces.size(), 8u);
  expect_valid_faces(p, 1e-6);
  int caps = 0;
  double side_area = 0.0;
  for (const AnalyticFace& f : p.faces) {
    const PlanarSurface& s = planar(f);
    ASSERT_EQ(s.loops.size(), 1u);
    if (std::abs(s.normal.z()) > 0.5) {
      ++caps;
      EXPECT_EQ(f.triangles.size(), 4u);
      EXPECT_EQ(s.loops[0].size(), 6u);
      EXPECT_NEAR(loop_area(s.loops[0]), 3.0, 1e-12);
      // The concave cap's triangles cover it without overlap.
      double area = 0.0;
      for (const int t : f.triangles) area += p.mesh.area(t);
      EXPECT_NEAR(area, 3.0, 1e-12);
    } else {
      EXPECT_EQ(f.triangles.size(), 2u);
      EXPECT_EQ(s.loops[0].size(), 4u);
      side_area += loop_area(s.loops[0]);
    }
  }
  EXPECT_EQ(caps, 2);
  EXPECT_NEAR(side_area, 8.0, 1e-12);  // perimeter 8 × height 1
}

// 3 × 3 × 3 cube with a 1 × 1 square hole along z: caps have an outer loop (area 9,
// counter-clockwise) and a hole (area 1, clockwise); 4 outer and 4 hole walls.
TEST(DerivedFaces, CubeWithSquareHoleHasCapsWithTwoLoops) {
  const LoadResult r = load("holed_cube.obj");
  const Part& p = r.assembly.parts[0];
  EXPECT_TRUE(closed(p));
  EXPECT_NEAR(p.mesh.volume(), 24.0, 1e-12);
  ASSERT_EQ(p.faces.size(), 10u);
  expect_valid_faces(p, 1e-6);
  int caps = 0, hole_walls = 0, outer_walls = 0;
  for (const AnalyticFace& f : p.faces) {
    const PlanarSurface& s = planar(f);
    if (std::abs(s.normal.z()) > 0.5) {
      ++caps;
      EXPECT_EQ(f.triangles.size(), 8u);
      ASSERT_EQ(s.loops.size(), 2u);
      EXPECT_EQ(s.loops[0].size(), 4u);
      EXPECT_EQ(s.loops[1].size(), 4u);
      EXPECT_NEAR(loop_area(s.loops[0]), 9.0, 1e-12);
      EXPECT_NEAR(loop_area(s.loops[1]), -1.0, 1e-12);
      for (const Vec2& q : s.loops[1]) {
        const Vec3 x = s.lift(q);
        EXPECT_TRUE(std::abs(x.x() - 1) < 1e-12 || std::abs(x.x() - 2) < 1e-12) << x.transpose();
        EXPECT_TRUE(std::abs(x.y() - 1) < 1e-12 || std::abs(x.y() - 2) < 1e-12) << x.transpose();
      }
    } else {
      ASSERT_EQ(s.loops.size(), 1u);
      EXPECT_EQ(f.triangles.size(), 2u);
      // Hole walls face the hole's axis (x = y = 1.5); outer walls face away from it.
      const Vec3 to_axis = Vec3(1.5, 1.5, s.origin.z()) - s.origin;
      if (s.normal.dot(to_axis) > 0) {
        ++hole_walls;
        EXPECT_NEAR(loop_area(s.loops[0]), 3.0, 1e-12);
      } else {
        ++outer_walls;
        EXPECT_NEAR(loop_area(s.loops[0]), 9.0, 1e-12);
      }
    }
  }
  EXPECT_EQ(caps, 2);
  EXPECT_EQ(hole_walls, 4);
  EXPECT_EQ(outer_walls, 4);
}

TriangleMesh cube_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  }
  // Corner index = x + 2y + 4z; quads counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

// Two voxels touching along one edge (x = y = 1): that edge has four triangles. Nothing merges
// across it, and the coplanar tops meet only at a vertex, so each cube keeps its 6 faces.
TEST(DerivedFaces, NonManifoldEdgeIsHandled) {
  Part part;
  part.mesh = cube_mesh({0, 0, 0}, {1, 1, 1});
  part.mesh.append(cube_mesh({1, 1, 0}, {2, 2, 1}));
  part.mesh = weld(part.mesh, 1e-9);
  ASSERT_EQ(part.mesh.vertices.size(), 14u);
  ASSERT_EQ(MeshTopology(part.mesh).nonmanifold_edges(), 1);
  derive_faces_from_facets(part, 1e-6);
  ASSERT_EQ(part.faces.size(), 12u);
  expect_valid_faces(part, 1e-6);
  for (const AnalyticFace& f : part.faces) {
    const PlanarSurface& s = planar(f);
    ASSERT_EQ(s.loops.size(), 1u);
    EXPECT_EQ(s.loops[0].size(), 4u);
    EXPECT_NEAR(loop_area(s.loops[0]), 1.0, 1e-12);
  }
}

// A flat sheet: the 3 × 3 grid of unit squares without the centre one and the corner one at
// (2..3, 2..3). The hole touches the outer boundary at the vertex (2, 2); the boundary must come
// out as two loops (outer: 6 corners, area 8; hole: 4 corners, area -1), not one loop through
// the pinch twice.
TEST(DerivedFaces, RegionTouchingItselfAtAVertexGivesSeparateLoops) {
  Part part;
  auto id = [](int i, int j) { return 4 * j + i; };
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) part.mesh.vertices.emplace_back(i, j, 0);
  }
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      if ((i == 1 && j == 1) || (i == 2 && j == 2)) continue;
      part.mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      part.mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  derive_faces_from_facets(part, 1e-6);
  ASSERT_EQ(part.faces.size(), 1u);
  expect_valid_faces(part, 1e-6);
  const PlanarSurface& s = planar(part.faces[0]);
  EXPECT_NEAR((s.normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  ASSERT_EQ(s.loops.size(), 2u);
  EXPECT_EQ(s.loops[0].size(), 6u);
  EXPECT_NEAR(loop_area(s.loops[0]), 8.0, 1e-12);
  EXPECT_EQ(s.loops[1].size(), 4u);
  EXPECT_NEAR(loop_area(s.loops[1]), -1.0, 1e-12);
}

// A quarter cylinder of radius 1 cut into 400 strips: neighbouring strips differ by 0.0039 rad,
// well inside a generous angular tolerance of 0.1, so only the test against the seed's plane
// keeps the faces flat. Strips whose vertices stay within 1e-3 of the seed plane span at most
// 2·acos(1 − 1e-3) ≈ 0.0894 rad of arc (22 strips), so at least 400 / 22 faces come out.
TEST(DerivedFaces, CurvedSurfaceDoesNotDriftIntoOneFace) {
  Part part;
  const int strips = 400;
  for (int i = 0; i <= strips; ++i) {
    const double a = 0.5 * std::numbers::pi * i / strips;
    part.mesh.vertices.emplace_back(std::cos(a), std::sin(a), 0.0);
    part.mesh.vertices.emplace_back(std::cos(a), std::sin(a), 1.0);
  }
  for (int i = 0; i < strips; ++i) {
    const int a = 2 * i, b = 2 * i + 2;  // outward normal: away from the z axis
    part.mesh.triangles.push_back({a, b, b + 1});
    part.mesh.triangles.push_back({a, b + 1, a + 1});
  }
  const double tolerance = 1e-3;
  derive_faces_from_facets(part, tolerance, 0.1);
  EXPECT_GE(part.faces.size(), static_cast<size_t>(strips / 22));
  EXPECT_LE(part.faces.size(), static_cast<size_t>(strips));
  expect_valid_faces(part, tolerance);
}

// Facets off the plane by less than the tolerance still join (CAD exports jitter).
TEST(DerivedFaces, FacetsWithinToleranceMerge) {
  Part part;
  part.mesh = cube_mesh({0, 0, 0}, {1, 1, 1});
  part.mesh.vertices[7].z() += 1e-9;  // corner (1, 1, 1): lifts one triangle of the top
  derive_faces_from_facets(part, 1e-6);
  EXPECT_EQ(part.faces.size(), 6u);
  derive_faces_from_facets(part, 1e-12);  // tighter than the lift: the top splits
  EXPECT_GT(part.faces.size(), 6u);
  expect_valid_faces(part, 1e-12);
}

}  // namespace
}  // namespace grasp
