// A larger tolerance never loses a link (issue: "7 links at 0.2, 4 at 0.3, 2 at 1.0"): for random
// tolerances t1 < t2 below the smallest feature, every link found at t1 is found at t2, or its
// pair is reported as interfering at t2. On random voxel assemblies (features of size 1) and on
// bundled examples with curved parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "support/files.h"
#include "support/voxels.h"

namespace grasp {
namespace {

std::set<std::pair<int, int>> contact_pairs(const Assembly& a, double tol) {
  ContactOptions o;
  o.tolerance = tol;
  o.clearance = 0.0;  // contacts only: clearance links would hide a lost contact
  std::set<std::pair<int, int>> out;
  for (const Link& l : complete_assembly(a, o).links) out.emplace(l.a, l.b);
  return out;
}

std::set<std::pair<int, int>> interfering(const Assembly& a, double tol) {
  ContactOptions o;
  o.tolerance = tol;
  std::set<std::pair<int, int>> out;
  for (const Interference& i : find_interferences(a, o))
    out.emplace(std::min(i.a, i.b), std::max(i.a, i.b));
  return out;
}

void expect_monotone(const Assembly& a, double t1, double t2, const std::string& what) {
  const auto low = contact_pairs(a, t1), high = contact_pairs(a, t2);
  const auto bad = interfering(a, t2);
  for (const auto& p : low) {
    EXPECT_TRUE(high.count(p) != 0 || bad.count(p) != 0)
        << what << ": link " << a.parts[p.first].name << "–" << a.parts[p.second].name
        << " found at tolerance " << t1 << " is lost at " << t2;
  }
}

TEST(ToleranceMonotone, RandomVoxelAssemblies) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> exponent(-6.0, std::log10(0.3));
  for (int c = 0; c < 20; ++c) {
    const test::VoxelAssembly v =
        test::random_voxel_partition(3000 + c, {3 + c % 2, 3, 2 + c % 3}, 3 + c % 4, 0.8);
    const test::TempDir dir("grasp_tolerance");
    const Assembly a = load_assembly(dir.file("v.obj", test::to_obj(v))).assembly;
    double t1 = std::pow(10.0, exponent(rng)), t2 = std::pow(10.0, exponent(rng));
    if (t1 > t2) std::swap(t1, t2);
    expect_monotone(a, t1, t2, "voxel case " + std::to_string(c));
  }
}

TEST(ToleranceMonotone, BundledExamplesWithCurvedParts) {
  for (const char* file : {"simple.grasp.json", "crate.grasp.json", "clevis.grasp.json",
                           "transmission-11.grasp.json"}) {
    const Assembly a = load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/" + file).assembly;
    const double d = a.bounding_box().diagonal();
    // From the default (1e-6 of the diagonal) up to a tenth of the smallest fits modelled there.
    const double steps[] = {1e-6 * d, 1e-4 * d, 1e-3 * d, 0.02};
    for (std::size_t i = 0; i + 1 < std::size(steps); ++i)
      expect_monotone(a, steps[i], steps[i + 1], file);
  }
}

// The doorbell's thinnest part is its 1 mm spring: up to half of it, no link may be lost (the
// spring screw's cylindrical contact was, at 0.3: curved_test.cpp's ThinPlateOnAShaft).
TEST(ToleranceMonotone, DoorbellUpToHalfItsThinnestPart) {
  const Assembly a =
      load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/doorbell.grasp.json").assembly;
  expect_monotone(a, 0.1, 0.3, "doorbell");
  expect_monotone(a, 0.3, 0.5, "doorbell");
}

}  // namespace
}  // namespace grasp
