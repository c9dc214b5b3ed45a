// What a part is when a component holds several solid bodies (LoadOptions::parts), and whose
// names the parts get. The STEP and BREP files are written at test time (support/cad_files.h)
// from boxes, so the expected parts, names and volumes follow from the boxes by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "grasp/contact/interference.h"
#include "grasp/geom/mesh.h"
#include "grasp/io/load.h"
#include "support/cad_files.h"
#include "support/files.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;
using test::BoxBody;
using test::BoxComponent;

std::vector<std::string> names(const Assembly& a) {
  std::vector<std::string> out;
  for (const Part& p : a.parts) out.push_back(p.name);
  return out;
}

const Part& part(const Assembly& a, const std::string& name) {
  for (const Part& p : a.parts) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no part " + name);
}

// A spring as one component: a coil block [0,10]x[0,10]x[0,40] (4000) and two legs of
// 10.25 x 2 x 2 (41 each) reaching 0.25 into the coil (overlaps 0.25 x 2 x 2 = 1 each), so the
// union is 4000 + 41 + 41 - 1 - 1 = 4080.
BoxComponent spring() {
  return {"spring",
          "",
          {{"Coil", {0, 0, 0}, {10, 10, 40}},
           {"Leg 1", {9.75, 4, 0}, {20, 6, 2}},
           {"Leg 2", {-10, 4, 38}, {0.25, 6, 40}}}};
}

// A keyboard case as one component of three separate bodies stacked with gaps:
// 100 x 60 x 5 (30000), 100 x 60 x 2 (12000), 100 x 60 x 5 (30000).
BoxComponent keyboard_case() {
  return {"case",
          "",
          {{"Top", {200, 0, 20}, {300, 60, 25}},
           {"Plate", {200, 0, 10}, {300, 60, 12}},
           {"Bottom", {200, 0, 0}, {300, 60, 5}}}};
}

// A bracket whose one body has the translator's generic name.
BoxComponent bracket() { return {"bracket", "", {{"SOLID", {400, 0, 0}, {410, 10, 10}}}}; }

class OcctBodies : public testing::Test {
 protected:
  void SetUp() override {
    file_ = dir_.path() / "product.step";
    test::write_step_components(file_, "product", {spring(), keyboard_case(), bracket()});
  }
  [[nodiscard]] LoadResult load(PartsPolicy policy) const {
    LoadOptions options;
    options.parts = policy;
    return load_assembly(file_, options);
  }

  test::TempDir dir_{"grasp_occt_bodies"};
  fs::path file_;
};

TEST_F(OcctBodies, AutoFusesOverlappingBodiesAndSeparatesDisjointOnes) {
  const LoadResult r = load(PartsPolicy::automatic);
  EXPECT_EQ(names(r.assembly),
            (std::vector<std::string>{"spring", "Top", "Plate", "Bottom", "bracket"}));
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  const Part& s = part(r.assembly, "spring");
  EXPECT_TRUE(MeshTopology(s.mesh).closed());
  EXPECT_NEAR(s.mesh.volume(), 4080.0, 1e-6);
  const Box3 b = s.mesh.bounding_box();
  EXPECT_NEAR(b.lo.x(), -10.0, 1e-9);
  EXPECT_NEAR(b.hi.x(), 20.0, 1e-9);
  EXPECT_NEAR(part(r.assembly, "Top").mesh.volume(), 30000.0, 1e-6);
  EXPECT_NEAR(part(r.assembly, "Plate").mesh.volume(), 12000.0, 1e-6);
  EXPECT_NEAR(part(r.assembly, "Bottom").mesh.volume(), 30000.0, 1e-6);
  EXPECT_NEAR(part(r.assembly, "bracket").mesh.volume(), 1000.0, 1e-6);
  EXPECT_TRUE(find_interferences(r.assembly).empty());
}

TEST_F(OcctBodies, DefaultOptionsAreAuto) {
  EXPECT_EQ(LoadOptions{}.parts, PartsPolicy::automatic);
  EXPECT_EQ(names(load_assembly(file_).assembly),
            (std::vector<std::string>{"spring", "Top", "Plate", "Bottom", "bracket"}));
}

TEST_F(OcctBodies, ComponentsGiveOnePartPerComponent) {
  const LoadResult r = load(PartsPolicy::components);
  EXPECT_EQ(names(r.assembly), (std::vector<std::string>{"spring", "case", "bracket"}));
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_NEAR(part(r.assembly, "spring").mesh.volume(), 4080.0, 1e-6);
  EXPECT_NEAR(part(r.assembly, "case").mesh.volume(), 72000.0, 1e-6);
  EXPECT_TRUE(MeshTopology(part(r.assembly, "case").mesh).closed());
  EXPECT_TRUE(find_interferences(r.assembly).empty());
}

TEST_F(OcctBodies, BodiesGiveOnePartPerSolidNumberedAsBefore) {
  const LoadResult r = load(PartsPolicy::bodies);
  EXPECT_EQ(names(r.assembly), (std::vector<std::string>{"spring", "spring-2", "spring-3", "case",
                                                         "case-2", "case-3", "bracket"}));
  EXPECT_NEAR(r.assembly.parts[0].mesh.volume(), 4000.0, 1e-6);
  EXPECT_NEAR(r.assembly.parts[1].mesh.volume(), 41.0, 1e-6);
  // The legs reach into the coil: each interpenetrates it.
  const std::vector<Interference> hits = find_interferences(r.assembly);
  ASSERT_EQ(hits.size(), 2u);
  for (const Interference& h : hits) {
    EXPECT_EQ(std::min(h.a, h.b), 0);
    EXPECT_GE(std::max(h.a, h.b), 1);
    EXPECT_LE(std::max(h.a, h.b), 2);
  }
}

TEST(OcctBodyGroups, BodiesSharingAFaceAreOnePartBodiesTouchingAtAnEdgeAreNot) {
  const test::TempDir dir("grasp_occt_groups");
  const fs::path file = dir.path() / "blocks.step";
  // "block": [0,10]^3 and [10,20]x[0,10]x[0,10] share the face x = 10 (area 100).
  // "corner": [0,10]^3 and [10,20]x[10,20]x[0,10] meet only along the edge x = y = 10.
  test::write_step_components(
      file, "blocks",
      {{"block", "", {{"A", {0, 0, 0}, {10, 10, 10}}, {"B", {10, 0, 0}, {20, 10, 10}}}},
       {"corner", "", {{"C", {0, 50, 0}, {10, 60, 10}}, {"D", {10, 60, 0}, {20, 70, 10}}}}});
  const LoadResult r = load_assembly(file);
  EXPECT_EQ(names(r.assembly), (std::vector<std::string>{"block", "C", "D"}));
  EXPECT_NEAR(part(r.assembly, "block").mesh.volume(), 2000.0, 1e-6);
  // Fused, the shared face is gone and the coplanar faces are merged: a 20 x 10 x 10 box.
  EXPECT_EQ(part(r.assembly, "block").faces.size(), 6u);
}

TEST(OcctNames, InstanceNameWinsAndGenericNamesGiveWayToTheComponent) {
  const test::TempDir dir("grasp_occt_names");
  const fs::path file = dir.path() / "widget.step";
  // A product named "SOLID" (a translator's default) under the assembly "widget", unnamed;
  // a product "pin" used as the instance "locating pin".
  // A product "tray" of two disjoint bodies, "Lid" and the default-named "Body2"; a product
  // "Part1" (a CAD system's default part name, which the designer sees in the tree).
  test::write_step_components(
      file, "widget",
      {{"SOLID", "", {{"", {0, 0, 0}, {10, 10, 10}}}},
       {"pin", "locating pin", {{"Body1", {20, 0, 0}, {30, 10, 10}}}},
       {"tray", "", {{"Lid", {40, 0, 20}, {50, 10, 30}}, {"Body2", {40, 0, 0}, {50, 10, 10}}}},
       {"Part1", "", {{"SOLID", {60, 0, 0}, {70, 10, 10}}}}});
  const LoadResult r = load_assembly(file);
  EXPECT_EQ(names(r.assembly),
            (std::vector<std::string>{"widget", "locating pin", "Lid", "tray", "Part1"}));
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

TEST(OcctBodyGroups, LooseBrepSolidsFollowAuto) {
  const test::TempDir dir("grasp_occt_loose");
  const fs::path file = dir.path() / "loose.brep";
  // [0,10]^3 and [5,15]x[0,10]x[0,10] overlap (union 1500); [30,40]x[0,10]x[0,10] is apart.
  test::write_brep_boxes(file, {{"", {0, 0, 0}, {10, 10, 10}},
                                {"", {5, 0, 0}, {15, 10, 10}},
                                {"", {30, 0, 0}, {40, 10, 10}}});
  const LoadResult r = load_assembly(file);
  // Loose solids have no names: the file is the component, the parts are numbered.
  ASSERT_EQ(names(r.assembly), (std::vector<std::string>{"loose", "loose-2"}));
  EXPECT_NEAR(r.assembly.parts[0].mesh.volume(), 1500.0, 1e-6);
  EXPECT_NEAR(r.assembly.parts[1].mesh.volume(), 1000.0, 1e-6);
  EXPECT_TRUE(find_interferences(r.assembly).empty());

  LoadOptions bodies;
  bodies.parts = PartsPolicy::bodies;
  EXPECT_EQ(load_assembly(file, bodies).assembly.parts.size(), 3u);
  LoadOptions components;
  components.parts = PartsPolicy::components;
  const LoadResult c = load_assembly(file, components);
  ASSERT_EQ(names(c.assembly), (std::vector<std::string>{"loose"}));
  EXPECT_NEAR(c.assembly.parts[0].mesh.volume(), 2500.0, 1e-6);
}

TEST(OcctPartsPolicy, ParsesTheCommandLineSpelling) {
  EXPECT_EQ(parse_parts_policy("auto"), PartsPolicy::automatic);
  EXPECT_EQ(parse_parts_policy("components"), PartsPolicy::components);
  EXPECT_EQ(parse_parts_policy("bodies"), PartsPolicy::bodies);
  EXPECT_EQ(parse_parts_policy("Auto"), std::nullopt);
  EXPECT_EQ(parse_parts_policy(""), std::nullopt);
  for (PartsPolicy p : {PartsPolicy::automatic, PartsPolicy::components, PartsPolicy::bodies}) {
    EXPECT_EQ(parse_parts_policy(to_string(p)), p);
  }
}

}  // namespace
}  // namespace grasp
