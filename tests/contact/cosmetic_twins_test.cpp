// Cosmetic-thread variants of bundled products and their faceted-STL twins (issue 11, item 8):
// the crate's two screws and the clevis' four bolts are M6 (6 mm, pitch 1 declared), drawn here as
// CAD programs draw them — the shank at its nominal 6 mm, the tapped hole at the 5 mm tap drill
// (6 − 1, nominal minus pitch, the ISO rule) — and with no thread declarations. Shank and hole
// overlap radially by 0.5 = ½ × pitch, inside the cosmetic window [0.4, 0.65] × pitch of
// contact/threads.h, so each screw–hole pair has to be guessed as an M6 thread (pitch 1, right
// hand), forgiven by the interference check, and the variant has to have the original's links
// and contact types; so does its twin written to binary STL, whose cylinders come from facets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "support/files.h"
#include "support/solids.h"
#include "support/reduced.h"

namespace grasp {
namespace {

using test::binary_stl;

// Sanitizer and unoptimised builds skip the plan comparison (the contacts and interference
// checks of these small products stay cheap there).
using grasp::test::kReduced;  // support/reduced.h

constexpr double kNominalRadius = 3.0;   // M6
constexpr double kTapDrillRadius = 2.5;  // (6 − 1) / 2

struct Product {
  const char* file;
  const char* tapped;               // the part whose holes are tapped
  std::vector<std::string> screws;  // the M6 screws threaded into it
  double engaged;                   // the length of each screw in its tapped hole
};

void PrintTo(const Product& p, std::ostream* os) { *os << p.file; }

const std::vector<Product>& products() {
  static const std::vector<Product> all = {
      // The screws along x from x = −10 to 25, the box's floor from x = 0, its holes blind to 25.
      {"crate.grasp.json", "box", {"screw1", "screw2"}, 25.0},
      // The bolts' shanks from z = −10 to 6, the plate from z = −10 to 0.
      {"clevis.grasp.json", "plate", {"bolt 1", "bolt 2", "bolt 3", "bolt 4"}, 10.0},
  };
  return all;
}

std::string data_file(const std::string& file) {
  return std::string(GRASP_DATA_DIR) + "/assemblies/" + file;
}

// The product as bundled, with its thread declarations.
Assembly original(const Product& p) { return load_assembly(data_file(p.file)).assembly; }

// The cosmetic variant: the tapped part's holes of the nominal radius (the subtracted cylinders
// of radius 3 in its "difference") drawn at the tap drill's, the declarations dropped. The
// screws are already drawn at their nominal 6 mm.
Assembly cosmetic(const Product& p, const test::TempDir& dir) {
  std::ifstream in(data_file(p.file));
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.contains("threads"));
  j.erase("threads");
  int holes = 0;
  for (nlohmann::json& part : j["parts"]) {
    if (part["name"] != p.tapped) continue;
    nlohmann::json& shape = part["shape"];
    EXPECT_EQ(shape["type"], "difference");
    for (std::size_t k = 1; k < shape["of"].size(); ++k) {
      nlohmann::json& cut = shape["of"][k];
      if (cut["type"] == "cylinder" && cut["radius"].get<double>() == kNominalRadius) {
        cut["radius"] = kTapDrillRadius;
        ++holes;
      }
    }
  }
  EXPECT_EQ(holes, static_cast<int>(p.screws.size()));
  return load_assembly(dir.file("cosmetic.grasp.json", j.dump())).assembly;
}

// Each part's mesh as a binary STL file of its own, read back as a directory; no declarations.
Assembly stl_twin(const Assembly& exact, const test::TempDir& dir) {
  std::filesystem::create_directory(dir.path() / "parts");
  for (const Part& part : exact.parts)
    (void)dir.file("parts/" + part.name + ".stl", binary_stl(part.mesh));
  return load_assembly(dir.path() / "parts").assembly;
}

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

// The threaded contacts of the graph, by (screw, tapped part) names.
std::map<std::pair<std::string, std::string>, const Contact*> threads_by_name(
    const Assembly& a, const ConnectionGraph& g) {
  std::map<std::pair<std::string, std::string>, const Contact*> out;
  for (const Link& l : g.links) {
    for (const Contact& c : l.contacts) {
      if (c.type != ContactType::threaded) continue;
      const int shaft = c.a_is_shaft ? l.a : l.b, hole = c.a_is_shaft ? l.b : l.a;
      EXPECT_EQ(out.count({a.parts[shaft].name, a.parts[hole].name}), 0u);
      out[{a.parts[shaft].name, a.parts[hole].name}] = &c;
    }
  }
  return out;
}

// Every screw–tapped-part pair, and nothing else, is a guessed M6 thread: pitch 1, right hand,
// the shank's radius 3 and an overlap of 3 − 2.5 = 0.5 (to within `slack`, the facets' float
// coordinates for a twin); the interferences found are these pairs, all forgiven.
void expect_guessed_m6(const Product& p, const Assembly& a, double slack) {
  ContactOptions o;
  o.clearance = 0.0;
  const ConnectionGraph g = complete_assembly(a, o);
  const auto threads = threads_by_name(a, g);
  EXPECT_EQ(threads.size(), p.screws.size());
  for (const std::string& screw : p.screws) {
    SCOPED_TRACE(screw);
    const auto it = threads.find({screw, p.tapped});
    ASSERT_NE(it, threads.end());
    const Contact& c = *it->second;
    EXPECT_TRUE(c.thread_guessed);
    EXPECT_EQ(c.thread_name, "M6");
    EXPECT_DOUBLE_EQ(c.pitch, 1.0);
    EXPECT_EQ(c.hand, Hand::right);
    EXPECT_NEAR(c.radius, kNominalRadius, slack);
    EXPECT_NEAR(c.thread_overlap, kNominalRadius - kTapDrillRadius, 2 * slack);
    // The common surface measured on the bolt's cylinder, whichever part comes first: the
    // whole circle of radius 3 along the engaged length.
    EXPECT_NEAR(c.area, 2 * std::numbers::pi * kNominalRadius * p.engaged, 1e3 * slack);
  }
  const std::vector<Interference> found = find_interferences(a);
  EXPECT_EQ(found.size(), p.screws.size());
  for (const Interference& i : found) {
    std::string x = a.parts[i.a].name, y = a.parts[i.b].name;
    if (x == p.tapped) std::swap(x, y);
    EXPECT_EQ(y, p.tapped) << x;
    EXPECT_NE(std::find(p.screws.begin(), p.screws.end(), x), p.screws.end()) << x;
  }
  EXPECT_TRUE(unexplained_interferences(a, g, found).empty());
  // As the planner sees it: no interference, one warning per guessed thread.
  AnalysisOptions ao;
  ao.allow_interference = true;
  const AssemblyAnalysis an = analyse_assembly(a, ao);
  EXPECT_TRUE(an.interferences.empty());
  std::size_t warned = 0;
  for (const std::string& w : an.warnings)
    warned += w.find("taken as a cosmetic M6 thread (pitch 1") != std::string::npos ? 1 : 0;
  EXPECT_EQ(warned, p.screws.size());
}

class CosmeticVariant : public testing::TestWithParam<Product> {};

TEST_P(CosmeticVariant, ThreadsGuessedWithTheOriginalsLinks) {
  const Product& p = GetParam();
  const test::TempDir dir("grasp_cosmetic_twin");
  const Assembly exact = original(p);
  const Assembly variant = cosmetic(p, dir);
  ASSERT_EQ(variant.parts.size(), exact.parts.size());
  EXPECT_TRUE(variant.threads.empty());
  ContactOptions o;
  o.clearance = 0.0;
  const ConnectionGraph ge = complete_assembly(exact, o);
  // The original declares the same screws' threads.
  const auto declared = threads_by_name(exact, ge);
  EXPECT_EQ(declared.size(), p.screws.size());
  for (const std::string& screw : p.screws) {
    const auto it = declared.find({screw, p.tapped});
    ASSERT_NE(it, declared.end()) << screw;
    EXPECT_FALSE(it->second->thread_guessed);
  }
  EXPECT_EQ(links_by_name(variant, complete_assembly(variant, o)), links_by_name(exact, ge));
  expect_guessed_m6(p, variant, 1e-9);
}

TEST_P(CosmeticVariant, StlTwinGuessesTheSameThreads) {
  const Product& p = GetParam();
  const test::TempDir dir("grasp_cosmetic_twin");
  const Assembly exact = original(p);
  const Assembly twin = stl_twin(cosmetic(p, dir), dir);
  ASSERT_EQ(twin.parts.size(), exact.parts.size());
  EXPECT_TRUE(twin.threads.empty());
  ContactOptions o;
  o.clearance = 0.0;
  EXPECT_EQ(links_by_name(twin, complete_assembly(twin, o)),
            links_by_name(exact, complete_assembly(exact, o)));
  // Binary STL rounds the coordinates (at most ~120 from the origin) to float: radii known to
  // about 1e-5.
  expect_guessed_m6(p, twin, 1e-4);
  // Without the guess the 0.5 overlaps are interference, far beyond the tolerance.
  AnalysisOptions off;
  off.contacts.guess_threads = false;
  EXPECT_THROW((void)analyse_assembly(twin, off), Error);
}

// The twin plans like the original with its declared threads: the same AND/OR graph.
TEST_P(CosmeticVariant, StlTwinPlansLikeTheOriginal) {
  if (kReduced) GTEST_SKIP() << "plans only in optimised builds without sanitizers";
  const Product& p = GetParam();
  const test::TempDir dir("grasp_cosmetic_twin");
  const Assembly exact = original(p);
  const Assembly twin = stl_twin(cosmetic(p, dir), dir);
  const PlanResult re = plan(exact, analyse_assembly(exact, {}).graph, PlanRequest{});
  const PlanResult rt = plan(twin, analyse_assembly(twin, {}).graph, PlanRequest{});
  EXPECT_EQ(re.status, ExpandStatus::complete);
  EXPECT_EQ(rt.status, re.status);
  EXPECT_EQ(rt.graph.node_count(), re.graph.node_count());
  EXPECT_EQ(rt.graph.arc_count(), re.graph.arc_count());
  EXPECT_EQ(rt.graph.tree_count_string(), re.graph.tree_count_string());
  EXPECT_EQ(rt.sequence.size(), re.sequence.size());
  if (std::string(p.file) == "crate.grasp.json") {
    // By hand (tests/plan/geometric_plan_test.cpp): 10 nodes, 6 AND-arcs, the two screw orders.
    EXPECT_EQ(rt.graph.node_count(), 10);
    EXPECT_EQ(rt.graph.arc_count(), 6);
    EXPECT_EQ(rt.graph.tree_count_string(), "2");
  }
}

INSTANTIATE_TEST_SUITE_P(Products, CosmeticVariant, testing::ValuesIn(products()),
                         [](const testing::TestParamInfo<Product>& param) {
                           std::string n = param.param.file;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace grasp
