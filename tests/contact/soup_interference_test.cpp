// Boxes exported as a surface modeller writes them (support/soup.h: every face front and back,
// two faces with vertices of their own a hair away from their neighbours'), read back from OBJ
// and STL files: the loader's repair makes them solids again, so overlaps are refused, touching
// is a planar contact as for the clean boxes, and each part's repairs are one warning. A box
// without its lid is judged by its winding number like the box it depicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "support/shapes.h"
#include "support/solids.h"
#include "support/soup.h"

namespace grasp::test {
namespace {

// Every assembly below fits in a 40-diagonal box, so its length tolerance (1e-6 of its diagonal)
// is over 4.9e-5 and its vertex welding (1e-9) under 5e-8: cracks of 4e-6 are about a tenth of
// the tolerance, too wide to weld as one vertex, narrow enough to weld as a crack.
const Vec3 kCrack = 4e-6 * Vec3(1, 2, 2) / 3.0;

// Part a: the box [0, 10]³ with cracks around its -x and +x faces (disjoint: 8 corners, one copy
// each) and its -y face's back written first (2 kept triangles face inward).
TriangleMesh soup_a() {
  SoupOptions o;
  o.cracked = {0, 1};
  o.crack = kCrack;
  o.back_first = {2};
  return soup(box_quads({0, 0, 0}, {10, 10, 10}), o);
}

// Part b: a 20 × 30 × 30 box from x = x0, wider than a in y and z, cracked around its -y and +y
// faces.
TriangleMesh soup_b(double x0) {
  SoupOptions o;
  o.cracked = {2, 3};
  o.crack = kCrack;
  return soup(box_quads({x0, -10, -10}, {x0 + 20, 20, 20}), o);
}

TriangleMesh clean(const std::vector<Quad>& quads) {
  SoupOptions o;
  o.double_sided = false;
  return soup(quads, o);
}

LoadResult load_obj(const std::string& name, const TriangleMesh& a, const TriangleMesh& b) {
  const std::filesystem::path path = write_temp_file(name, soup_obj({{"a", a}, {"b", b}}));
  LoadResult r = load_assembly(path);
  std::filesystem::remove(path);
  return r;
}

const Contact* only_planar(const ConnectionGraph& g) {
  if (g.links.size() != 1 || g.links[0].contacts.size() != 1) return nullptr;
  const Contact& c = g.links[0].contacts[0];
  return c.type == ContactType::planar ? &c : nullptr;
}

TEST(SoupInterference, RepairsAreOneWarningPerPart) {
  const LoadResult r = load_obj("soup-warnings.obj", soup_a(), soup_b(10));
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("soup-warnings.obj: part 'a' repaired: 12 back-to-back duplicate "
                               "faces dropped, 8 crack vertices welded, 2 faces flipped"),
            std::string::npos)
      << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("part 'b' repaired: 12 back-to-back duplicate faces dropped, 8 "
                               "crack vertices welded"),
            std::string::npos)
      << r.warnings[1];
  EXPECT_EQ(r.warnings[1].find("flipped"), std::string::npos) << r.warnings[1];
  // Both are closed boxes again: 8 corners, 12 triangles, outward.
  const Part& a = r.assembly.parts[0];
  const Part& b = r.assembly.parts[1];
  EXPECT_EQ(a.mesh.vertices.size(), 8u);
  EXPECT_EQ(a.mesh.triangles.size(), 12u);
  EXPECT_TRUE(MeshTopology(a.mesh).closed());
  EXPECT_TRUE(MeshTopology(b.mesh).closed());
  EXPECT_NEAR(a.mesh.volume(), 1000.0, 1e-2);
  EXPECT_NEAR(b.mesh.volume(), 18000.0, 1e-1);
  EXPECT_EQ(a.faces.size(), 6u);  // one planar face per side, as for the clean box
}

TEST(SoupInterference, StlSoupIsRepairedToo) {
  // Binary STL has no shared vertices at all and float coordinates: a crack of 5.2e-6, 0.3 of
  // the tolerance of this 17.3-diagonal box, is still several float steps (9.5e-7 at 10) wide.
  SoupOptions o;
  o.cracked = {0, 1};
  o.crack = 5.2e-6 * Vec3(1, 2, 2) / 3.0;
  o.back_first = {2};
  const std::filesystem::path path =
      write_temp_file("stl-soup.stl", binary_stl(soup(box_quads({0, 0, 0}, {10, 10, 10}), o)));
  const LoadResult r = load_assembly(path);
  std::filesystem::remove(path);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("part 'stl-soup' repaired: 12 back-to-back duplicate faces "
                               "dropped, 8 crack vertices welded, 2 faces flipped"),
            std::string::npos)
      << r.warnings[0];
  EXPECT_TRUE(MeshTopology(r.assembly.parts[0].mesh).closed());
  EXPECT_NEAR(r.assembly.parts[0].mesh.volume(), 1000.0, 1e-2);
}

TEST(SoupInterference, DeepOverlapIsRefusedWithItsDepth) {
  // b from x = 5: a's +x face lies 5 inside b (b's -x face is 5 away, its others at least 10);
  // no point of b's surface is farther than 5 (half a's width) inside a. Depth 5, up to cracks.
  const LoadResult r = load_obj("soup-deep.obj", soup_a(), soup_b(5));
  const auto found = find_interferences(r.assembly);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].a, 0);
  EXPECT_EQ(found[0].b, 1);
  EXPECT_NEAR(found[0].depth, 5.0, 1e-4);
}

TEST(SoupInterference, TouchingIsAPlanarContactAsForTheCleanBoxes) {
  // b from x = 10: a's +x face (10 × 10) lies wholly on b's -x face.
  const LoadResult r = load_obj("soup-touch.obj", soup_a(), soup_b(10));
  EXPECT_TRUE(find_interferences(r.assembly).empty());
  const ConnectionGraph g = complete_assembly(r.assembly);
  const Contact* c = only_planar(g);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->area, 100.0, 1e-3);
  EXPECT_NEAR(c->normal.x(), 1.0, 1e-6);

  const LoadResult originals =
      load_obj("clean-touch.obj", clean(box_quads({0, 0, 0}, {10, 10, 10})),
               clean(box_quads({10, -10, -10}, {30, 20, 20})));
  EXPECT_TRUE(originals.warnings.empty());
  // The graph outlives the pointer into it (a temporary here was a use after free under ASan).
  const ConnectionGraph go = complete_assembly(originals.assembly);
  const Contact* k = only_planar(go);
  ASSERT_NE(k, nullptr);
  EXPECT_NEAR(c->area, k->area, 1e-3);
  EXPECT_EQ(c->points.size(), k->points.size());
}

TEST(SoupInterference, OneMillimetreApartIsClear) {
  const LoadResult r = load_obj("soup-apart.obj", soup_a(), soup_b(11));
  EXPECT_TRUE(find_interferences(r.assembly).empty());
  const ConnectionGraph g = complete_assembly(r.assembly);
  for (const Link& l : g.links) {
    for (const Contact& c : l.contacts) EXPECT_NE(c.type, ContactType::planar);
  }
}

// The box [0, 10]³ without its lid (+z), single-sided: an open mesh after repair.
TriangleMesh cup() {
  SoupOptions o;
  o.double_sided = false;
  o.removed = {5};
  return soup(box_quads({0, 0, 0}, {10, 10, 10}), o);
}

TEST(SoupInterference, OpenBoxIsLoadedAsItCame) {
  const LoadResult r =
      load_obj("cup-load.obj", cup(), clean(box_quads({10, -10, -10}, {30, 20, 20})));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("'a' is an open mesh (4 border edges)"), std::string::npos)
      << r.warnings[0];
  EXPECT_EQ(r.assembly.parts[0].mesh.triangles.size(), 10u);
}

TEST(SoupInterference, OpenBoxTouchingOrApartIsClear) {
  for (const double x0 : {10.0, 11.0}) {
    const LoadResult r =
        load_obj("cup-clear.obj", cup(), clean(box_quads({x0, -10, -10}, {x0 + 20, 20, 20})));
    EXPECT_TRUE(find_interferences(r.assembly).empty()) << x0;
  }
}

TEST(SoupInterference, OpenBoxPushedIntoABoxIsRefused) {
  // As DeepOverlapIsRefusedWithItsDepth: 5, whether a has a lid or not.
  const LoadResult r =
      load_obj("cup-deep.obj", cup(), clean(box_quads({5, -10, -10}, {25, 20, 20})));
  const auto found = find_interferences(r.assembly);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].depth, 5.0, 1e-9);
}

TEST(SoupInterference, BoxSunkInAnOpenBoxIsRefused) {
  // The cube [2, 8]³ in the lidless box: no point of the cup is inside the cube, so only the
  // cup's own inside test can see it — ray parity would let rays out through the missing lid.
  // The cube's deepest sample is the centre of its top face, (5, 5, 8): 5 from the walls, 8 from
  // the floor, √29 from the rim (the lid, 2 above, is not there). With the lid the depth is 2.
  const TriangleMesh cube = clean(box_quads({2, 2, 2}, {8, 8, 8}));
  const auto open = find_interferences(load_obj("cup-sunk.obj", cup(), cube).assembly);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_NEAR(open[0].depth, 5.0, 1e-9);
  const auto lidded = find_interferences(
      load_obj("box-sunk.obj", clean(box_quads({0, 0, 0}, {10, 10, 10})), cube).assembly);
  ASSERT_EQ(lidded.size(), 1u);
  EXPECT_NEAR(lidded[0].depth, 2.0, 1e-9);
}

}  // namespace
}  // namespace grasp::test
