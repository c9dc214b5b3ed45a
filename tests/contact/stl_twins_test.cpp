// Faceted-STL twins of the bundled products (issue 11): each part's mesh, as the CAD mesher
// made it, written to a binary STL file of its own and read back as a directory of meshes, has
// to give the connection graph of the exact original: the same links, with the same contact
// types. The twin knows nothing of the exact surfaces; its cylinders come from the facets
// (fit_curved_faces). Thread declarations are copied over, since a mesh file cannot carry them.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "support/solids.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "support/files.h"

namespace grasp {
namespace {

using test::binary_stl;


// Per link (by part names), the sorted contact types.
std::map<std::pair<std::string, std::string>, std::vector<std::string>> links_by_name(
    const Assembly& a, const ConnectionGraph& g) {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> out;
  for (const Link& l : g.links) {
    std::string x = a.parts[l.a].name, y = a.parts[l.b].name;
    if (y < x) std::swap(x, y);
    std::vector<std::string>& types = out[{x, y}];
    for (const Contact& c : l.contacts) types.emplace_back(to_string(c.type));
    std::sort(types.begin(), types.end());
  }
  return out;
}

// The product's parts written as one binary STL file each and read back as a directory.
Assembly stl_twin(const Assembly& exact, const test::TempDir& dir) {
  std::filesystem::create_directory(dir.path() / "parts");
  for (const Part& p : exact.parts) (void)dir.file("parts/" + p.name + ".stl", binary_stl(p.mesh));
  Assembly twin = load_assembly(dir.path() / "parts").assembly;
  twin.threads = exact.threads;
  return twin;
}

Assembly product(const std::string& file) {
  return load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/" + file).assembly;
}

class StlTwin : public testing::TestWithParam<const char*> {};

TEST_P(StlTwin, SameLinksAndContactTypesAsTheOriginal) {
  const Assembly exact = product(GetParam());
  test::TempDir dir("grasp_stl_twin");
  const Assembly twin = stl_twin(exact, dir);
  ASSERT_EQ(twin.parts.size(), exact.parts.size());
  ContactOptions o;
  o.clearance = 0.0;
  const ConnectionGraph ge = complete_assembly(exact, o);
  const ConnectionGraph gt = complete_assembly(twin, o);
  EXPECT_EQ(links_by_name(twin, gt), links_by_name(exact, ge));
  EXPECT_TRUE(find_interferences(twin).empty());
}

class StlTwinPlan : public testing::TestWithParam<const char*> {};

// The twin plans like the original: the same AND/OR graph (tree count) and a sequence of the
// same length.
TEST_P(StlTwinPlan, SameAndOrGraphAsTheOriginal) {
  const Assembly exact = product(GetParam());
  test::TempDir dir("grasp_stl_twin");
  const Assembly twin = stl_twin(exact, dir);
  const PlanResult re = plan(exact, analyse_assembly(exact, {}).graph, PlanRequest{});
  const PlanResult rt = plan(twin, analyse_assembly(twin, {}).graph, PlanRequest{});
  EXPECT_EQ(rt.status, re.status);
  EXPECT_EQ(rt.graph.tree_count_string(), re.graph.tree_count_string());
  EXPECT_EQ(rt.sequence.size(), re.sequence.size());
  EXPECT_FALSE(re.sequence.empty());
}

INSTANTIATE_TEST_SUITE_P(Products, StlTwinPlan,
                         testing::Values("simple.grasp.json", "crate.grasp.json",
                                         "clevis.grasp.json"),
                         [](const testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           return n.substr(0, n.find('.'));
                         });

INSTANTIATE_TEST_SUITE_P(Products, StlTwin,
                         testing::Values("simple.grasp.json", "crate.grasp.json",
                                         "clevis.grasp.json", "doorbell.grasp.json",
                                         "friction-tester.grasp.json",
                                         "transmission-11.grasp.json"),
                         [](const testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           n = n.substr(0, n.find('.'));
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace grasp
