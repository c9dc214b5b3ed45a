// The extended NDBG of bundled examples against the independent motion checker: at random
// directions, arc i → j is present exactly when the checker finds part i, translating along the
// direction, colliding with part j.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/extended/extended_ndbg.h"
#include "grasp/io/load.h"
#include "support/motion_check.h"
#include "support/reduced.h"

namespace grasp {
namespace {

// The examples whose non-convex parts (every triangle a piece) keep the arrangement small enough
// for the CGAL walk: "simple" (5 parts); the crate's 1065 pieces (425 335 pairs) are refused.
struct Example {
  const char* file;
  int directions;
};

class ExtendedExamples : public ::testing::TestWithParam<Example> {};

TEST_P(ExtendedExamples, ArcsAtRandomDirectionsMatchTheMotionChecker) {
  if (test::kReduced) GTEST_SKIP() << "Release only: the arrangement of a meshed product";
  const Example ex = GetParam();
  const Assembly a = load_assembly(std::string(GRASP_DATA_DIR "/assemblies/") + ex.file).assembly;
  const ConnectionGraph g = complete_assembly(a);
  const int n = static_cast<int>(a.parts.size());
  ExtendedNdbg ndbg = extended_ndbg(a, g, PartSet::all(n));
  std::mt19937 rng(77);
  std::normal_distribution<double> gauss;
  std::vector<Vec3> dirs;
  const int count = ex.directions;
  for (int k = 0; k < count; ++k)
    dirs.push_back(Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized());
  const auto w = ndbg.weights_at(dirs);
  int present = 0;
  for (std::size_t q = 0; q < dirs.size(); ++q) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const int id = ndbg.arc_id(i, j);
        const bool arc = id >= 0 && w[q][static_cast<std::size_t>(id)] > 0;
        const auto check = test::check_separation(a, PartSet::of(n, {i}), PartSet::of(n, {j}),
                                                  Motion::translation(dirs[q]));
        present += arc ? 1 : 0;
        EXPECT_EQ(arc, !check.ok) << ex.file << ": " << a.parts[static_cast<std::size_t>(i)].name
                                  << " -> " << a.parts[static_cast<std::size_t>(j)].name
                                  << " along " << dirs[q].transpose() << ": " << check.failure;
      }
    }
  }
  EXPECT_GT(present, 0);
  RecordProperty("pieces", static_cast<int>(ndbg.stats().pieces));
  RecordProperty("build_seconds", std::to_string(ndbg.stats().build_seconds));
  RecordProperty("faces", static_cast<int>(ndbg.stats().faces));
}

INSTANTIATE_TEST_SUITE_P(Bundled, ExtendedExamples,
                         ::testing::Values(Example{"simple.grasp.json", 6}), [](const auto& p) {
                           std::string name = p.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace grasp
