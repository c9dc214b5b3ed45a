// The extended NDBG's removable sets on random voxel assemblies (thesis Thm 5.2) against a
// brute-force search over lattice directions, and its directions against the independent motion
// checker (tests/support/motion_check.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "grasp/extended/extended_ndbg.h"
#include "grasp/io/load.h"
#include "support/motion_check.h"
#include "support/reduced.h"
#include "support/shapes.h"
#include "support/solids.h"
#include "support/voxels.h"

namespace grasp {
namespace {

using test::VoxelAssembly;

// The primitive integer directions with coordinates in −3 … 3.
std::vector<std::array<int, 3>> lattice_directions() {
  std::vector<std::array<int, 3>> out;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int z = -3; z <= 3; ++z)
        if (std::gcd(std::gcd(std::abs(x), std::abs(y)), std::abs(z)) == 1)
          out.push_back({x, y, z});
  return out;
}

// Unit cell c moving along integer d meets cell c + δ when the ray t·d, t > 0, meets the open box
// δ + (−1, 1)³: per axis an open interval of t ((δ_k − 1)/d_k, (δ_k + 1)/d_k) when d_k ≠ 0, and
// |δ_k| < 1 when d_k = 0; the intervals and t > 0 must meet. Exact: fractions compared by cross
// multiplication.
bool cell_ray_collides(const std::array<int, 3>& delta, const std::array<int, 3>& d) {
  // lower bound lo_n/lo_d (start at 0/1), upper bound hi_n/hi_d (start at +infinity).
  long lo_n = 0, lo_d = 1, hi_n = 1, hi_d = 0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (delta[k] != 0) return false;
      continue;
    }
    long a = delta[k] - 1, b = delta[k] + 1, den = d[k];
    if (den < 0) {
      a = -a;
      b = -b;
      den = -den;
      std::swap(a, b);
    }
    if (a * lo_d > lo_n * den) {
      lo_n = a;
      lo_d = den;
    }
    if (hi_d == 0 || b * hi_d < hi_n * den) {
      hi_n = b;
      hi_d = den;
    }
  }
  return hi_d == 0 || lo_n * hi_d < hi_n * lo_d;
}

bool separates_by_lattice(const VoxelAssembly& v, std::uint32_t moving,
                          const std::array<int, 3>& d) {
  const int cells = static_cast<int>(v.owner.size());
  for (int a = 0; a < cells; ++a) {
    const int pa = v.owner[static_cast<std::size_t>(a)];
    if (pa < 0 || !((moving >> pa) & 1U)) continue;
    const auto ca = v.cell(a);
    for (int b = 0; b < cells; ++b) {
      const int pb = v.owner[static_cast<std::size_t>(b)];
      if (pb < 0 || ((moving >> pb) & 1U)) continue;
      const auto cb = v.cell(b);
      if (cell_ray_collides({cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2]}, d)) return false;
    }
  }
  return true;
}

// Every cell an eroded unit cube of its part; every face shared by two parts two contact
// constraints (the still part's outward normal).
ExtendedNdbg extended_of(const VoxelAssembly& v, double erosion) {
  std::vector<ConvexPiece> pieces;
  std::vector<DirectionalConstraint> contacts;
  for (int i = 0; i < static_cast<int>(v.owner.size()); ++i) {
    const int p = v.owner[static_cast<std::size_t>(i)];
    if (p < 0) continue;
    const auto c = v.cell(i);
    const Vec3 lo(c[0], c[1], c[2]);
    for (ConvexPiece& e :
         erode(convex_piece(p, test::make_box("c", lo, lo + Vec3::Ones()).mesh), erosion))
      pieces.push_back(std::move(e));
    for (int k = 0; k < 3; ++k) {
      std::array<int, 3> n = c;
      ++n[k];
      const int q = v.at(n[0], n[1], n[2]);
      if (q < 0 || q == p) continue;
      Vec3 up = Vec3::Zero();
      up[k] = 1.0;
      contacts.push_back({p, q, Vec3(-up)});  // p moving against q, whose face looks at −up
      contacts.push_back({q, p, up});
    }
  }
  return ExtendedNdbg(v.parts, pieces, contacts);
}

std::uint32_t mask(const PartSet& s) {
  std::uint32_t m = 0;
  s.for_each([&](int i) { m |= 1U << i; });
  return m;
}

// Random voxel assemblies, mostly in 3 × 3 × 2 and 3 × 2 × 2 grids, every tenth in 3 × 3 × 3;
// every third with its last part merged into part 0 (a part of several disjoint blocks, usually
// unconnected).
VoxelAssembly sample(int k) {
  const std::array<int, 3> dims = {3, k % 10 == 9 ? 3 : 2 + k % 2, k % 10 == 9 ? 3 : 2};
  const int parts = 3 + k % 3;
  VoxelAssembly v = test::random_voxel_partition(1000 + static_cast<std::uint64_t>(k), dims,
                                                 k % 3 == 2 ? parts + 1 : parts, 0.7);
  if (k % 3 == 2) {
    for (int& o : v.owner)
      if (o == parts) o = 0;
    v.parts = parts;
  }
  return v;
}

TEST(ExtendedVoxels, EveryLatticeSeparableSetIsFoundAndEveryDirectionSeparates) {
  const auto dirs = lattice_directions();
  int assemblies = 0, lattice_sets = 0, found_sets = 0, beyond_lattice = 0;
  // 210 assemblies in Release; the sanitizer builds run the first 15.
  const int count = test::kReduced ? 15 : 210;
  for (int k = 0; k < count; ++k) {
    const VoxelAssembly v = sample(k);
    ExtendedNdbg ndbg = extended_of(v, 5e-7);
    const std::vector<RemovableSet> found = ndbg.removable_sets();
    std::set<std::uint32_t> extended;
    for (const RemovableSet& r : found) {
      EXPECT_TRUE(r.certified) << "assembly " << k << ", set " << mask(r.moving);
      extended.insert(mask(r.moving));
    }
    const std::uint32_t all = (1U << v.parts) - 1;
    for (std::uint32_t s = 1; s < all; ++s) {
      bool lattice = false;
      for (const auto& d : dirs)
        if (separates_by_lattice(v, s, d)) {
          lattice = true;
          break;
        }
      if (lattice) {
        ++lattice_sets;
        EXPECT_TRUE(extended.count(s)) << "assembly " << k << ": set " << s
                                       << " separates along a lattice direction, not found";
      } else if (extended.count(s)) {
        ++beyond_lattice;  // free only along directions of larger coordinates
      }
    }
    found_sets += static_cast<int>(found.size());
    ++assemblies;
  }
  EXPECT_GE(assemblies, test::kReduced ? 15 : 200);
  EXPECT_GT(lattice_sets, 0);
  RecordProperty("lattice_sets", lattice_sets);
  RecordProperty("found_sets", found_sets);
  RecordProperty("beyond_lattice", beyond_lattice);
}

TEST(ExtendedVoxels, TheMotionCheckerAgreesWithEveryReportedDirection) {
  for (int k = 0; k < (test::kReduced ? 3 : 12); ++k) {
    const VoxelAssembly v = sample(k);
    const auto path =
        test::write_temp_file("extended-voxels-" + std::to_string(k) + ".obj", test::to_obj(v));
    const Assembly a = load_assembly(path).assembly;
    std::filesystem::remove(path);
    ASSERT_EQ(static_cast<int>(a.parts.size()), v.parts);
    // The OBJ's objects are "part<i>" in order, the parts of the voxel assembly.
    for (int i = 0; i < v.parts; ++i)
      ASSERT_EQ(a.parts[static_cast<std::size_t>(i)].name, "part" + std::to_string(i));
    ExtendedNdbg ndbg = extended_of(v, 5e-7);
    for (const RemovableSet& r : ndbg.removable_sets()) {
      PartSet still = PartSet::all(v.parts);
      r.moving.for_each([&](int i) { still.erase(i); });
      const auto check =
          test::check_separation(a, r.moving, still, Motion::translation(r.direction));
      EXPECT_TRUE(check.ok) << "assembly " << k << ", set " << mask(r.moving) << " along "
                            << r.direction.transpose() << ": " << check.failure;
    }
  }
}

}  // namespace
}  // namespace grasp
