// export_step (include/grasp/io/export.h): .grasp.json → STEP. The committed STEP twins of the
// example products (data/assemblies/*.step, tools/models/export-step) must be what the exporter
// writes today, and reading one back through the STEP reader must give the product the
// .grasp.json describes: the same parts in the same order with the same solids, and the same
// connection graph, except that STEP has no thread declarations (threaded contacts become
// cylindrical ones with fewer constraints).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/export.h"
#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "support/files.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

fs::path data(const std::string& name) { return fs::path(GRASP_DATA_DIR) / "assemblies" / name; }

using test::read_bytes;
using test::TempDir;

class ProductStep : public testing::TestWithParam<std::string> {};

TEST_P(ProductStep, CommittedStepIsTheExportOfTheDescription) {
  const std::string& product = GetParam();
  const TempDir tmp("grasp_step_export");
  const fs::path out = tmp.path() / (product + ".step");
  const StepExport e = export_step(data(product + ".grasp.json"), out);
  EXPECT_GT(e.parts, 0);
  EXPECT_LE(e.products, e.parts);
  EXPECT_TRUE(read_bytes(out) == read_bytes(data(product + ".step")))
      << "data/assemblies/" << product << ".step is stale: run tools/models/export-step";
}

TEST_P(ProductStep, StepReadsBackAsTheSameProduct) {
  const std::string& product = GetParam();
  const Assembly json = load_assembly(data(product + ".grasp.json")).assembly;
  const Assembly step = load_assembly(data(product + ".step")).assembly;
  ASSERT_EQ(step.parts.size(), json.parts.size());
  EXPECT_TRUE(step.threads.empty());
  for (std::size_t i = 0; i < json.parts.size(); ++i) {
    const Part& a = json.parts[i];
    const Part& b = step.parts[i];
    ASSERT_EQ(b.name, a.name) << "part " << i;
    // Both are meshes of one exact solid, each within its mesh deflection of the surface.
    const double v = a.mesh.volume();
    EXPECT_NEAR(b.mesh.volume(), v, 1e-3 * v) << a.name;
    const Box3 ba = a.mesh.bounding_box(), bb = b.mesh.bounding_box();
    const double slack = a.mesh_deflection + b.mesh_deflection + 1e-9;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(bb.lo[k], ba.lo[k], slack) << a.name << " lo[" << k << "]";
      EXPECT_NEAR(bb.hi[k], ba.hi[k], slack) << a.name << " hi[" << k << "]";
    }
  }

  const ConnectionGraph gj = complete_assembly(json);
  const ConnectionGraph gs = complete_assembly(step);
  ASSERT_EQ(gs.links.size(), gj.links.size());
  int threaded = 0;
  for (std::size_t l = 0; l < gj.links.size(); ++l) {
    const Link& lj = gj.links[l];
    const Link& ls = gs.links[l];
    const std::string pair = json.parts[lj.a].name + " / " + json.parts[lj.b].name;
    ASSERT_EQ(ls.a, lj.a) << pair;
    ASSERT_EQ(ls.b, lj.b) << pair;
    ASSERT_EQ(ls.contacts.size(), lj.contacts.size()) << pair;
    int link_threads = 0;
    for (std::size_t c = 0; c < lj.contacts.size(); ++c) {
      const Contact& cj = lj.contacts[c];
      const Contact& cs = ls.contacts[c];
      if (cj.type == ContactType::threaded) {
        ++link_threads;
        EXPECT_EQ(cs.type, ContactType::cylindrical) << pair;
        EXPECT_NEAR(cs.radius, cj.radius, 1e-9 * (1 + cj.radius)) << pair;
        EXPECT_NEAR(std::abs(cs.axis.dot(cj.axis)), 1.0, 1e-9) << pair;
      } else {
        EXPECT_EQ(cs.type, cj.type) << pair << " contact " << c;
      }
    }
    // Thesis §3.1.2, fig. 3.5c: a threaded contact is the cylinder's constraints plus two
    // point-plane constraints expressing the thread, each recorded for either part moving.
    EXPECT_EQ(lj.constraints.size(), ls.constraints.size() + 4 * link_threads) << pair;
    threaded += link_threads;
  }
  // Every declared thread was found as a threaded contact of the description.
  EXPECT_EQ(threaded, static_cast<int>(json.threads.size()));
}

INSTANTIATE_TEST_SUITE_P(Examples, ProductStep,
                         testing::Values("doorbell", "doorbell-17", "friction-tester",
                                         "model-engine-12", "model-engine-30", "model-engine-42",
                                         "transmission-11", "transmission-21", "bearing",
                                         "bearing-angular"),
                         [](const testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           for (char& c : name) c = (c == '-') ? '_' : c;
                           return name;
                         });

TEST(ExportStep, EqualSolidsShareOneProductAndNamesAreKept) {
  // The crate (§1.2): box, cargo, lid and two screws of one shape (the same CSG tree, placed by
  // two poses) — four products, five instances; the reader names parts by instance.
  const TempDir tmp("grasp_step_export");
  const fs::path out = tmp.path() / "crate.step";
  const StepExport e = export_step(data("crate.grasp.json"), out);
  EXPECT_EQ(e.parts, 5);
  EXPECT_EQ(e.products, 4);
  ASSERT_EQ(e.warnings.size(), 1U);  // the two thread declarations
  EXPECT_NE(e.warnings[0].find("2 thread declaration(s)"), std::string::npos) << e.warnings[0];
  const Assembly a = load_assembly(out).assembly;
  std::vector<std::string> names;
  for (const Part& p : a.parts) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"box", "cargo", "lid", "screw1", "screw2"}));
  // Exporting again gives the same bytes (the header's time stamp is fixed).
  const fs::path again = tmp.path() / "again.step";
  (void)export_step(data("crate.grasp.json"), again);
  EXPECT_TRUE(read_bytes(again) == read_bytes(out)) << "two exports differ";
}

TEST(ExportStep, NestedDescriptionsComposeNamesAndPoses) {
  // An outer description placing a copy of simple.grasp.json 500 along x: its parts come out
  // named "<part>/<inner part>", moved by the outer pose.
  const TempDir tmp("grasp_step_export");
  const fs::path outer = tmp.path() / "two.grasp.json";
  std::ofstream(outer) << R"({"name": "two", "parts": [
    {"name": "left", "file": ")"
                       << data("simple.grasp.json").string() << R"("},
    {"name": "right", "file": ")"
                       << data("simple.grasp.json").string()
                       << R"(", "pose": {"translation": [500, 0, 0]}}]})";
  const fs::path out = tmp.path() / "two.step";
  const StepExport e = export_step(outer, out);
  EXPECT_EQ(e.parts, 6);
  const Assembly a = load_assembly(out).assembly;
  const Assembly inner = load_assembly(data("simple.grasp.json")).assembly;
  ASSERT_EQ(a.parts.size(), 6U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.parts[i].name, "left/" + inner.parts[i].name);
    EXPECT_EQ(a.parts[i + 3].name, "right/" + inner.parts[i].name);
    const Box3 b = inner.parts[i].mesh.bounding_box(), r = a.parts[i + 3].mesh.bounding_box();
    const double slack = 2 * inner.parts[i].mesh_deflection + 1e-9;
    EXPECT_NEAR(r.lo.x(), b.lo.x() + 500, slack) << a.parts[i + 3].name;
    EXPECT_NEAR(r.hi.y(), b.hi.y(), slack) << a.parts[i + 3].name;
  }
}

TEST(ExportStep, BadInputIsAnErrorNamingTheFile) {
  const TempDir tmp("grasp_step_export");
  // Not a description.
  EXPECT_THROW((void)export_step(data("crate.step"), tmp.path() / "x.step"), Error);
  // A part from a mesh file has no exact solid to write: the error names the part.
  const fs::path with_mesh = tmp.path() / "mesh.grasp.json";
  std::ofstream(with_mesh) << R"({"name": "m", "parts": [{"name": "blocks", "file": ")"
                           << data("blocks.obj").string() << R"("}]})";
  try {
    (void)export_step(with_mesh, tmp.path() / "m.step");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mesh.grasp.json"), std::string::npos) << what;
    EXPECT_NE(what.find("part 'blocks'"), std::string::npos) << what;
    EXPECT_NE(what.find("not a .grasp.json"), std::string::npos) << what;
  }
  // An output that cannot be written.
  try {
    (void)export_step(data("crate.grasp.json"), tmp.path() / "no" / "such" / "dir" / "c.step");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("c.step"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grasp
