// The AND/OR graphs and sequences of every bundled example, as `grasp plan --json` wrote them
// before the planner core was reshaped (main at 5d46633, tests/data/plan-fixtures/): planning
// today must give the same graph, counts, sequence and reason. Statistics are left out (they
// measure the work, which the reshaping reduced). Graphs whose JSON exceeds 100 kB are stored as
// the FNV-1a 64 digest of their compact dump (nlohmann's), with the byte count.
// File names: <example>.<one|full>.json. The unoptimised build checks the small ones only.
// The sequences were chosen by what is now `--prefer file-order`, so that is asked for here;
// the JSON's "cost" came later (sequence_choice_test.cpp checks the chooser).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "grasp/report/connection_graph_report.h"
#include "grasp/report/plan_report.h"
#include "support/reduced.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

using grasp::test::kReduced;  // support/reduced.h

std::string fnv1a64(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char b[32];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

struct Fixture {
  std::string file;  // the fixture's name
  std::string example;
  GraphMode mode = GraphMode::one;
};

inline std::ostream& operator<<(std::ostream& os, const Fixture& f) { return os << f.file; }

std::vector<Fixture> fixtures() {
  std::vector<Fixture> out;
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(GRASP_TEST_DATA_DIR) / "plan-fixtures")) {
    const std::string name = e.path().filename().string();
    const std::string suffix_one = ".one.json", suffix_full = ".full.json";
    Fixture f;
    f.file = name;
    if (name.size() > suffix_full.size() &&
        name.compare(name.size() - suffix_full.size(), suffix_full.size(), suffix_full) == 0) {
      f.example = name.substr(0, name.size() - suffix_full.size());
      f.mode = GraphMode::full;
    } else if (name.size() > suffix_one.size() &&
               name.compare(name.size() - suffix_one.size(), suffix_one.size(), suffix_one) == 0) {
      f.example = name.substr(0, name.size() - suffix_one.size());
    } else {
      continue;
    }
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(),
            [](const Fixture& a, const Fixture& b) { return a.file < b.file; });
  return out;
}

class PlanFixture : public ::testing::TestWithParam<Fixture> {};

TEST_P(PlanFixture, SameGraphAndSequenceAsBefore) {
  const Fixture& f = GetParam();
  std::ifstream in(fs::path(GRASP_TEST_DATA_DIR) / "plan-fixtures" / f.file);
  const ordered_json want = ordered_json::parse(in);
  const bool digest = want["graph"].contains("fnv1a64");
  // The unoptimised build plans only the three small examples (the others take minutes there).
  const bool slow =
      digest || !(f.example.rfind("crate", 0) == 0 || f.example.rfind("simple", 0) == 0 ||
                  f.example.rfind("blocks", 0) == 0);
  if (kReduced && slow) GTEST_SKIP() << "slow in the unoptimised build; checked in Release";

  const Assembly a = load_assembly(fs::path(GRASP_DATA_DIR) / "assemblies" / f.example).assembly;
  const AssemblyAnalysis an = analyse_assembly(a, {});
  PlanRequest rq;
  rq.graph = f.mode;
  rq.prefer = SequencePreference::file_order;
  const PlanResult r = plan(a, an.graph, rq);
  // Through the JSON writer and back, as the fixture was made.
  ordered_json got = ordered_json::parse(dump_json(plan_json(a, r, {})));
  got.erase("stats");
  // "up" came after the fixtures were recorded; no bundled example declares an up axis.
  EXPECT_EQ(got["up"], "+z");
  got.erase("up");
  if (!got["sequence"].empty()) {
    EXPECT_EQ(got["cost"]["prefer"], "file-order");
    EXPECT_LE(got["cost"]["depth"].get<std::size_t>(), got["sequence"].size());
  }
  got.erase("cost");
  if (digest) {
    const std::string g = got["graph"].dump();
    EXPECT_EQ(g.size(), want["graph"]["bytes"].get<std::size_t>());
    EXPECT_EQ(fnv1a64(g), want["graph"]["fnv1a64"].get<std::string>());
    got.erase("graph");
    ordered_json rest = want;
    rest.erase("graph");
    EXPECT_EQ(got, rest);
  } else {
    EXPECT_EQ(got, want);
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, PlanFixture, ::testing::ValuesIn(fixtures()),
                         [](const ::testing::TestParamInfo<Fixture>& i) {
                           std::string s = i.param.file.substr(0, i.param.file.size() - 5);
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace
}  // namespace grasp
