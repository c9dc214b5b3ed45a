// Independent soundness and completeness tests of the Sequencer (thesis ch. 3: EXPAND over
// DECOMPOSE over SEPARABLE, §3.2–§3.4).
//   Soundness: every AND-arc the planner returns, on the thesis' bundled examples and on 100 random
//   voxel assemblies, and every operation of the sequence found for each product of
//   data/assemblies (issue 4), is confirmed by tests/support/motion_check.h, a checker that shares
//   no code with src/sweep or src/contact (fine sampling, exact triangle-triangle interior
//   intersection, containment, final separation).
//   Completeness: on the same voxel assemblies, every partition of every node into two
//   face-connected sides that a brute-force search over the six axis directions finds free (from
//   the grid alone, tests/support/voxels.h) must be an arc of that node.
// The checker is itself tested first on hand-made cases whose answers follow from the geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "support/motion_check.h"
#include "support/shapes.h"
#include "support/solids.h"
#include "support/voxels.h"
#include "support/reduced.h"

namespace grasp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Unoptimised or sanitizer builds run Eigen and CGAL some hundred times slower than Release; there
// the random tests use the first cases only and the long screw motions of the examples are
// sampled more coarsely, so that each test stays well under a minute. Release runs them all.
using grasp::test::kReduced;  // support/reduced.h
constexpr int kVoxelCases = kReduced ? 10 : 100;          // planning and the grid oracle
constexpr int kCheckedVoxelCases = kReduced ? 4 : 100;    // the motion checker on their arcs
constexpr int kArcLimit = kReduced ? 40 : 300;            // arcs checked per voxel assembly
constexpr int kExampleArcLimit = kReduced ? 3 : 1 << 30;  // arcs checked per thesis example
constexpr int kAgreeCases = kReduced ? 3 : 30;

SeparationCheckOptions check_options() {
  SeparationCheckOptions o;
  if (kReduced) o.max_samples = 30;
  return o;
}

PartSet one(int n, int i) { return PartSet::of(n, {i}); }

// ---- The checker on hand-made cases ----

// A slab [0,4]² × [0,1], a unit cube [2,3] × [1,2] × [1,2] resting on it (sunk `sink` into it),
// and a wall [3,4] × [0,4] × [1,4] standing on the slab and touching the cube's +x face.
Assembly cube_slab_wall(double sink = 0.0) {
  return make_assembly({make_box("slab", {0, 0, 0}, {4, 4, 1}),
                        make_box("cube", {2, 1, 1 - sink}, {3, 2, 2 - sink}),
                        make_box("wall", {3, 0, 1}, {4, 4, 4})});
}

TEST(MotionCheck, CubeLiftsOffSlabAndSlidesAlongIt) {
  const Assembly a = cube_slab_wall();
  const PartSet cube = one(3, 1), rest = cube.complement();
  const SeparationCheck up = check_separation(a, cube, rest, Motion::translation({0, 0, 1}));
  EXPECT_TRUE(up.ok) << up.failure;
  EXPECT_GT(up.samples, 8);  // 3 units to clear the wall's top, steps of 1/8
  // Sliding away from the wall along the face it rests on, and along the wall's face.
  for (const Vec3& d : {Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(-1, 1, 0)}) {
    const SeparationCheck c = check_separation(a, cube, rest, Motion::translation(d));
    EXPECT_TRUE(c.ok) << d.transpose() << ": " << c.failure;
  }
  // Either side may be the moving one: the slab and wall leaving the cube downward.
  const SeparationCheck down = check_separation(a, rest, cube, Motion::translation({0, 0, -1}));
  EXPECT_TRUE(down.ok) << down.failure;
}

TEST(MotionCheck, CubePushedIntoWallOrSlabCollides) {
  const Assembly a = cube_slab_wall();
  const PartSet cube = one(3, 1), rest = cube.complement();
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 0, -1), Vec3(1, 0, 1), Vec3(1, 1, -1)}) {
    const SeparationCheck c = check_separation(a, cube, rest, Motion::translation(d));
    EXPECT_FALSE(c.ok) << d.transpose();
    EXPECT_NE(c.failure.find("'cube'"), std::string::npos) << c.failure;
  }
  // Only the wall blocks +x: without it the cube slides off the slab's edge.
  const SeparationCheck no_wall =
      check_separation(a, cube, one(3, 0), Motion::translation({1, 0, 0}));
  EXPECT_TRUE(no_wall.ok) << no_wall.failure;
}

TEST(MotionCheck, ToleranceSeparatesTouchingFromCrossing) {
  // τ = 1e-6 · diagonal (no mesh deflection on boxes). A cube sunk τ/2 into the slab slides
  // across it (touching within tolerance); sunk 10τ it ploughs through the slab's top.
  const double tau = 1e-6 * cube_slab_wall().bounding_box().diagonal();
  const PartSet cube = one(3, 1), slab = one(3, 0);
  const SeparationCheck shallow =
      check_separation(cube_slab_wall(0.5 * tau), cube, slab, Motion::translation({-1, 0, 0}));
  EXPECT_TRUE(shallow.ok) << shallow.failure;
  const SeparationCheck deep =
      check_separation(cube_slab_wall(10 * tau), cube, slab, Motion::translation({-1, 0, 0}));
  EXPECT_FALSE(deep.ok);
  EXPECT_NE(deep.failure.find("'slab'"), std::string::npos) << deep.failure;
}

// A plate [-2, 2]² × [-1, 0] and a bar of triangular section along x (x ∈ [-5, 5], longer than
// the plate), its lower edge at z = -d: at d > 0 the edge ploughs into the plate's top while no
// vertex of either part lies inside the other, so only crossing triangles can show it.
Assembly bar_on_plate(double d) {
  Part bar = make_polyhedron(
      "bar",
      {{-5, 0, -d}, {5, 0, -d}, {5, 1, 1 - d}, {-5, 1, 1 - d}, {-5, -1, 1 - d}, {5, -1, 1 - d}},
      {{0, 3, 2, 1}, {0, 1, 5, 4}, {3, 4, 5, 2}, {0, 4, 3}, {1, 2, 5}});
  return make_assembly({make_box("plate", {-2, -2, -1}, {2, 2, 0}), bar});
}

TEST(MotionCheck, EdgeCrossingWithoutContainedVertices) {
  // The diagonal is below 12, so d = 10 · 1e-6 · 12 is at least 10τ.
  const double d = 10 * 1e-6 * 12;
  const PartSet bar = one(2, 1), plate = one(2, 0);
  const SeparationCheck along =
      check_separation(bar_on_plate(d), bar, plate, Motion::translation({1, 0, 0}));
  EXPECT_FALSE(along.ok);
  EXPECT_NE(along.failure.find("crosses"), std::string::npos) << along.failure;
  EXPECT_NE(along.failure.find("sample 0 "), std::string::npos) << along.failure;
  // Resting on its edge (d = 0), the bar slides along the plate and lifts off it.
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 1)}) {
    const SeparationCheck c =
        check_separation(bar_on_plate(0), bar, plate, Motion::translation(dir));
    EXPECT_TRUE(c.ok) << dir.transpose() << ": " << c.failure;
  }
}

TEST(MotionCheck, PegSlidesOutOfEqualRadiusHole) {
  // A collar z ∈ [0, 5] with a through-hole of radius 3 (48 facets) and a peg of radius 3
  // (40 facets, turned by 0.05 rad so no facet matches), z ∈ [-2, 8]: the facets differ by up to
  // the sag, which the parts' mesh_deflection covers.
  const Assembly a = make_assembly(
      {faceted_tube("collar", 3, 8, 0, 5, 48), faceted_tube("peg", 0, 3, -2, 10, 40, 0.05)});
  const PartSet peg = one(2, 1), collar = one(2, 0);
  for (const Vec3& d : {Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
    const SeparationCheck c = check_separation(a, peg, collar, Motion::translation(d));
    EXPECT_TRUE(c.ok) << d.transpose() << ": " << c.failure;
  }
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 0, 1)}) {
    const SeparationCheck c = check_separation(a, peg, collar, Motion::translation(d));
    EXPECT_FALSE(c.ok) << d.transpose();
  }
}

// A nut z ∈ [0, 5] with a hole of radius 3 and a screw whose shank fills the hole and whose round
// head (radius 6) rests on the nut's top (the fixture of tests/sweep/twist_test.cpp).
Assembly screw_in_nut() {
  Part nut = faceted_tube("nut", 3, 8, 0, 5, 48);
  Part screw = faceted_tube("screw", 0, 3, 0, 5, 40, 0.05);
  const Part head = faceted_tube("head", 0, 6, 5, 2, 40);
  screw.mesh.append(head.mesh);
  screw.mesh_deflection = std::max(screw.mesh_deflection, head.mesh_deflection);
  return make_assembly({nut, screw});
}

TEST(MotionCheck, ScrewTwistsOutOfNutOnlyUpward) {
  const Assembly a = screw_in_nut();
  const PartSet screw = one(2, 1), nut = one(2, 0);
  // Unscrewing: 1 per turn toward +z (right hand), or toward +z turning the other way (left).
  for (double pitch : {1.0, -1.0}) {
    const Vec3 axis = pitch > 0 ? Vec3(0, 0, 1) : Vec3(0, 0, -1);  // stored axis: +z either way
    const SeparationCheck c =
        check_separation(a, screw, nut, Motion::twist({0, 0, 0}, axis, pitch), check_options());
    EXPECT_TRUE(c.ok) << pitch << ": " << c.failure;
  }
  // Screwing in drives the head into the nut.
  const SeparationCheck in =
      check_separation(a, screw, nut, Motion::twist({0, 0, 0}, {0, 0, 1}, -1.0), check_options());
  EXPECT_FALSE(in.ok);
  EXPECT_NE(in.failure.find("moving part 'screw'"), std::string::npos) << in.failure;
  // Turning about an axis off the screw's own sweeps the shank through the nut.
  const SeparationCheck off =
      check_separation(a, screw, nut, Motion::twist({1, 0, 0}, {0, 0, 1}, 1.0), check_options());
  EXPECT_FALSE(off.ok);
}

TEST(MotionCheck, RotationArcMustBeClear) {
  // A lever along +x, pivoting about the z axis through the origin, beside a block in the
  // quadrant x, y > 0: turning right-handed about +z (toward +y) sweeps the lever through the
  // block; turning the other way (toward −y) is clear, and the lever then leaves along −y.
  const Assembly a = make_assembly(
      {make_box("block", {2, 1, 0}, {3, 2, 1}), make_box("lever", {0.5, -0.5, 0}, {4, 0.5, 1})});
  const PartSet lever = one(2, 1), block = one(2, 0);
  const SeparationCheck toward =
      check_separation(a, lever, block, Motion::rotation({0, 0, 0}, {0, 0, 1}, kPi / 2, {0, 1, 0}));
  EXPECT_FALSE(toward.ok);
  const SeparationCheck away = check_separation(
      a, lever, block, Motion::rotation({0, 0, 0}, {0, 0, -1}, kPi / 2, {0, -1, 0}));
  EXPECT_TRUE(away.ok) << away.failure;
  // The same clear turn followed by an exit diagonally back through the block is caught too.
  const SeparationCheck bad_exit = check_separation(
      a, lever, block, Motion::rotation({0, 0, 0}, {0, 0, -1}, kPi / 2, {1, 1, 0}));
  EXPECT_FALSE(bad_exit.ok);
}

// ---- Soundness over the planner's output ----

// Checks every AND-arc of the full graph; returns the number checked. A sample of at most
// `limit` arcs (every k-th, deterministic) when the graph is larger.
int check_all_arcs(const Assembly& a, const AndOrGraph& g, const std::string& label,
                   int limit = 1 << 30, const SeparationCheckOptions& options = check_options()) {
  const int arcs = g.arc_count();
  const int stride = arcs > limit ? (arcs + limit - 1) / limit : 1;
  int checked = 0;
  for (int i = 0; i < arcs; i += stride) {
    const AndArc& arc = g.arc(i);
    const PartSet& moving = g.node(arc.moving);
    const PartSet& still = g.node(arc.still);
    EXPECT_TRUE(arc.motion.sweepable())
        << label << " arc " << i << ": motion " << to_string(arc.motion.type)
        << " (no path planner was given)";
    if (!arc.motion.sweepable()) continue;
    const SeparationCheck c = check_separation(a, moving, still, arc.motion, options);
    ++checked;
    EXPECT_TRUE(c.ok) << label << " arc " << i << " (node " << arc.parent << "): " << c.failure;
  }
  return checked;
}

// Every file of data/assemblies (README.md describes them): the examples the thesis describes,
// and the products of issue 4, which are too large for the full graph.
std::vector<std::string> bundled_examples() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(GRASP_DATA_DIR "/assemblies")) {
    const std::string name = e.path().filename().string();
    if (name != "README.md") files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

const std::set<std::string>& thesis_examples() {
  static const std::set<std::string> files = {"blocks.obj", "crate.grasp.json", "crate.step",
                                              "simple.grasp.json", "simple.step"};
  return files;
}

// Plans `a` from its connection graph with the default (hybrid) motions, which the thesis'
// "simple" needs for its screw.
PlanResult plan_example(const Assembly& a, GraphMode mode) {
  PlanRequest o;
  o.separable.motions = MotionModel::hybrid;
  o.graph = mode;
  return plan(a, complete_assembly(a), o);
}

TEST(Soundness, EveryArcOfTheThesisExamples) {
  // The full AND/OR graph of each, every arc checked (the first kExampleArcLimit in reduced
  // builds).
  const std::vector<std::string> files = bundled_examples();
  for (const std::string& file : thesis_examples()) {
    SCOPED_TRACE(file);
    ASSERT_EQ(std::count(files.begin(), files.end(), file), 1);
    const Assembly a = load_assembly(std::string(GRASP_DATA_DIR "/assemblies/") + file).assembly;
    const PlanResult r = plan_example(a, GraphMode::full);
    EXPECT_EQ(r.status, ExpandStatus::complete) << r.reason;
    EXPECT_FALSE(r.sequence.empty()) << r.reason;
    const int checked = check_all_arcs(a, r.graph, file, kExampleArcLimit);
    EXPECT_GT(checked, 0);
    if (!kReduced) {
      EXPECT_EQ(checked, r.graph.arc_count());
    }
  }
}

// The products of issue 4 (every other file of data/assemblies: the .grasp.json descriptions and
// their STEP twins, whose fasteners have no threads and slide out), one test each: the single
// AND-tree `grasp plan --graph one` finds, and every one of its parts − 1 operations confirmed
// by the checker at its full sampling. Release only: the long screw motions of these products
// take the unoptimised checker minutes (each takes 0.5–25 s in Release).
class ProductSequence : public testing::TestWithParam<std::string> {};

TEST_P(ProductSequence, EveryOperationSeparates) {
  if (kReduced) GTEST_SKIP() << "Release only: the checker runs ~100x slower unoptimised";
  const std::string& file = GetParam();
  const Assembly a = load_assembly(std::string(GRASP_DATA_DIR "/assemblies/") + file).assembly;
  const PlanResult r = plan_example(a, GraphMode::one);
  ASSERT_EQ(r.status, ExpandStatus::complete) << r.reason;
  // expand.h: mode `one` keeps only the one AND-tree found, which has parts − 1 arcs, and the
  // sequence is that tree.
  const int n = static_cast<int>(a.parts.size());
  ASSERT_EQ(static_cast<int>(r.sequence.size()), n - 1) << r.reason;
  ASSERT_EQ(r.graph.arc_count(), n - 1);
  for (std::size_t i = 0; i < r.sequence.size(); ++i) {
    const Operation& op = r.sequence[i];
    ASSERT_TRUE(op.motion.sweepable()) << "operation " << i << ": " << to_string(op.motion.type);
    const SeparationCheck c = check_separation(a, op.moving, op.still, op.motion, check_options());
    EXPECT_TRUE(c.ok) << file << " operation " << i << ": " << c.failure;
  }
}

// Products that cannot be taken apart (tests/plan/bearing_test.cpp says why).
const std::set<std::string>& unplannable_examples() {
  static const std::set<std::string> files = {"bearing.grasp.json", "bearing.step"};
  return files;
}

std::vector<std::string> product_files() {
  std::vector<std::string> products;
  for (const std::string& file : bundled_examples()) {
    if (thesis_examples().count(file) == 0 && unplannable_examples().count(file) == 0)
      products.push_back(file);
  }
  return products;
}

TEST(ProductSequence, AllEightProductsAndTheirStepTwinsAreChecked) {
  // Issue 4's products (doorbell, doorbell-17, friction-tester, model-engine-12/30/42,
  // transmission-11/21), each as .grasp.json and .step; a new file in data/assemblies joins
  // ProductSequence by itself.
  EXPECT_GE(product_files().size(), 16U);
}

INSTANTIATE_TEST_SUITE_P(Bundled, ProductSequence, testing::ValuesIn(product_files()),
                         [](const testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           if (name.ends_with(".grasp.json")) name.resize(name.size() - 11);
                           for (char& c : name) {
                             if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
                           }
                           return name;
                         });

// ---- Random voxel assemblies ----

struct VoxelCase {
  int index = 0;
  std::uint64_t seed = 0;
  std::array<int, 3> dims{2, 2, 2};
  int parts = 2;
  double fill = 0.8;
};

std::string case_name(const VoxelCase& c) {
  std::ostringstream s;
  s << "case" << c.index << " (random_voxel_partition(" << c.seed << ", {" << c.dims[0] << ", "
    << c.dims[1] << ", " << c.dims[2] << "}, " << c.parts << ", " << c.fill << "))";
  return s.str();
}

// Dims 2..4 × 2..4 × 2..3, fill 0.7..0.9, 2..6 parts (at most the filled cells).
VoxelCase make_case(int index) {
  VoxelCase c;
  c.index = index;
  c.seed = 5000 + static_cast<std::uint64_t>(index);
  std::mt19937_64 rng(0x5eed0000ULL + static_cast<std::uint64_t>(index));
  c.dims = {2 + static_cast<int>(bounded_draw(rng, 3)), 2 + static_cast<int>(bounded_draw(rng, 3)),
            2 + static_cast<int>(bounded_draw(rng, 2))};
  c.fill = 0.7 + 0.1 * static_cast<double>(bounded_draw(rng, 3));
  const int cells = c.dims[0] * c.dims[1] * c.dims[2];
  const int filled = static_cast<int>(std::lround(c.fill * cells));
  c.parts = 2 + static_cast<int>(bounded_draw(rng, std::min(6, filled) - 1));
  return c;
}

struct LoadedVoxels {
  VoxelAssembly voxels;
  Assembly assembly;
  std::vector<int> voxel_part;   // loaded index -> voxel part
  std::vector<int> loaded_part;  // voxel part -> loaded index
};

LoadedVoxels load_case(const VoxelCase& c) {
  LoadedVoxels out;
  out.voxels = random_voxel_partition(c.seed, c.dims, c.parts, c.fill);
  const std::filesystem::path path =
      write_temp_file("soundness_" + std::to_string(c.index) + ".obj", to_obj(out.voxels));
  out.assembly = load_assembly(path).assembly;
  std::filesystem::remove(path);
  std::error_code ignored;  // the directory stays while other files are in it
  std::filesystem::remove(path.parent_path(), ignored);
  out.voxel_part.assign(out.assembly.parts.size(), -1);
  out.loaded_part.assign(out.voxels.parts, -1);
  for (int p = 0; p < out.voxels.parts; ++p) {
    const int i = out.assembly.find_part("part" + std::to_string(p));
    if (i >= 0) {
      out.loaded_part[p] = i;
      out.voxel_part[i] = p;
    }
  }
  return out;
}

using Mask = std::uint64_t;

Mask voxel_mask(const LoadedVoxels& v, const PartSet& s) {
  Mask m = 0;
  for (int i : s.members()) m |= Mask{1} << v.voxel_part[i];
  return m;
}

std::string mask_text(Mask m) {
  std::string s = "{";
  for (int i = 0; i < 64; ++i) {
    if ((m >> i) & 1U) s += (s.size() > 1 ? ", part" : "part") + std::to_string(i);
  }
  return s + "}";
}

// Whether the parts of `side` form one component of the graph `pairs` restricted to `side`.
bool connected(Mask side, const std::set<std::pair<int, int>>& pairs) {
  if (side == 0) return false;
  Mask reached = side & (~side + 1);  // the lowest part
  for (bool grew = true; grew;) {
    grew = false;
    for (auto [a, b] : pairs) {
      const Mask ma = Mask{1} << a, mb = Mask{1} << b;
      if ((side & ma) && (side & mb) && ((reached & ma) != 0) != ((reached & mb) != 0)) {
        reached |= ma | mb;
        grew = true;
      }
    }
  }
  return reached == side;
}

// The unordered partitions {S, node − S} of `node` with both sides connected under `pairs` and
// one side free along one of the six axes relative to the other (grid oracle), keyed by the
// side holding the node's lowest part.
std::set<Mask> free_partitions(const VoxelAssembly& v, Mask node,
                               const std::set<std::pair<int, int>>& pairs) {
  std::set<Mask> out;
  const Mask low = node & (~node + 1);
  // Enumerate the subsets of node that hold its lowest part (each unordered pair once).
  const Mask others = node & ~low;
  for (Mask sub = others;; sub = (sub - 1) & others) {
    const Mask side = sub | low, rest = node & ~side;
    if (rest != 0 && connected(side, pairs) && connected(rest, pairs) &&
        axis_free_directions(v, side, rest) != 0) {
      out.insert(side);
    }
    if (sub == 0) break;
  }
  return out;
}

// The axis direction index (bit of axis_free_directions) of an axis-aligned unit vector, or -1.
int axis_bit(const Vec3& d) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(d[k]) - 1.0) < 1e-12) return 2 * k + (d[k] > 0 ? 0 : 1);
  }
  return -1;
}

PartSet loaded_set(const LoadedVoxels& v, Mask m) {
  PartSet s(static_cast<int>(v.assembly.parts.size()));
  for (int p = 0; p < v.voxels.parts; ++p) {
    if ((m >> p) & 1U) s.insert(v.loaded_part[p]);
  }
  return s;
}

TEST(MotionCheck, AgreesWithGridOracleOnVoxelAssemblies) {
  // The checker and the grid oracle share nothing; on every partition of the whole assembly into
  // two face-connected sides and every axis direction they must give the same answer, blocked
  // or free (so the checker is seen to fail where it must, not only to pass).
  int free = 0, blocked = 0;
  const std::array<Vec3, 6> axes = {Vec3(1, 0, 0),  Vec3(-1, 0, 0), Vec3(0, 1, 0),
                                    Vec3(0, -1, 0), Vec3(0, 0, 1),  Vec3(0, 0, -1)};
  for (int index = 0; index < kAgreeCases; ++index) {
    const VoxelCase c = make_case(index);
    SCOPED_TRACE(case_name(c));
    const LoadedVoxels v = load_case(c);
    ASSERT_EQ(static_cast<int>(v.assembly.parts.size()), c.parts);
    const auto face = face_sharing_pairs(v.voxels);
    const Mask all = (Mask{1} << c.parts) - 1;
    for (Mask sub = all & ~Mask{1};; sub = (sub - 1) & all & ~Mask{1}) {
      const Mask side = sub | 1, rest = all & ~side;
      if (rest != 0 && connected(side, face) && connected(rest, face)) {
        const int grid = axis_free_directions(v.voxels, side, rest);
        for (int bit = 0; bit < 6; ++bit) {
          const SeparationCheck check = check_separation(
              v.assembly, loaded_set(v, side), loaded_set(v, rest), Motion::translation(axes[bit]));
          const bool expect = ((grid >> bit) & 1) != 0;
          (expect ? free : blocked) += 1;
          EXPECT_EQ(check.ok, expect)
              << mask_text(side) << " leaving " << mask_text(rest) << " along ("
              << axes[bit].transpose() << "): " << check.failure;
        }
      }
      if (sub == 0) break;
    }
  }
  EXPECT_GT(free, kReduced ? 5 : 50);
  EXPECT_GT(blocked, kReduced ? 20 : 200);
}

TEST(Soundness, EveryArcOfRandomVoxelAssemblies) {
  int total_checked = 0;
  for (int index = 0; index < kCheckedVoxelCases; ++index) {
    const VoxelCase c = make_case(index);
    SCOPED_TRACE(case_name(c));
    const LoadedVoxels v = load_case(c);
    ASSERT_EQ(static_cast<int>(v.assembly.parts.size()), c.parts);
    const PlanResult r = plan_example(v.assembly, GraphMode::full);
    ASSERT_EQ(r.status, ExpandStatus::complete) << r.reason;
    total_checked += check_all_arcs(v.assembly, r.graph, case_name(c), kArcLimit);
  }
  EXPECT_GT(total_checked, kReduced ? 10 : 100);
}

TEST(Completeness, AxisFreePartitionsOfRandomVoxelAssemblies) {
  int oracle_partitions = 0, exact_roots = 0;
  for (int index = 0; index < kVoxelCases; ++index) {
    const VoxelCase c = make_case(index);
    SCOPED_TRACE(case_name(c));
    const LoadedVoxels v = load_case(c);
    ASSERT_EQ(static_cast<int>(v.assembly.parts.size()), c.parts);
    const PlanResult r = plan_example(v.assembly, GraphMode::full);
    ASSERT_EQ(r.status, ExpandStatus::complete) << r.reason;
    const AndOrGraph& graph = r.graph;
    const auto face = face_sharing_pairs(v.voxels);
    const auto touch = touching_pairs(v.voxels);

    for (int n = 0; n < graph.node_count(); ++n) {
      const Mask node = voxel_mask(v, graph.node(n));
      if (graph.node(n).size() < 2) continue;
      const Mask low = node & (~node + 1);
      std::set<Mask> planner;  // each arc as the side holding the node's lowest part
      bool only_axis_translations = true;
      for (int ai : graph.arcs_of(n)) {
        const AndArc& arc = graph.arc(ai);
        const Mask moving = voxel_mask(v, graph.node(arc.moving));
        const Mask still = voxel_mask(v, graph.node(arc.still));
        planner.insert((moving & low) ? moving : still);
        // The converse, from the grid: an arc along an axis must be free along it.
        const int bit =
            arc.motion.type == MotionType::translation ? axis_bit(arc.motion.direction) : -1;
        if (bit < 0) {
          only_axis_translations = false;
          continue;
        }
        EXPECT_TRUE((axis_free_directions(v.voxels, moving, still) >> bit) & 1)
            << "node " << n << " arc " << ai << ": " << mask_text(moving) << " leaving "
            << mask_text(still) << " along (" << arc.motion.direction.transpose()
            << ") is blocked on the grid";
      }
      // Completeness: every face-connected axis-free partition is an arc.
      const std::set<Mask> must = free_partitions(v.voxels, node, face);
      oracle_partitions += static_cast<int>(must.size());
      for (Mask side : must) {
        EXPECT_TRUE(planner.count(side) > 0)
            << "node " << n << " " << mask_text(node) << ": the partition " << mask_text(side)
            << " | " << mask_text(node & ~side) << " is free along an axis (grid directions "
            << axis_free_directions(v.voxels, side, node & ~side) << ") but is not an arc";
      }
      // At the root, when the planner used axis translations only, its partitions lie between
      // the face-connected and the touching-connected oracle sets (the library's links are
      // between the two); equal to both when those agree.
      if (n == 0 && only_axis_translations) {
        const std::set<Mask> may = free_partitions(v.voxels, node, touch);
        for (Mask side : planner) {
          EXPECT_TRUE(may.count(side) > 0)
              << "root arc " << mask_text(side) << " | " << mask_text(node & ~side)
              << " is not an axis-free partition of connected sides";
        }
        if (may == must) {
          ++exact_roots;
          EXPECT_EQ(planner, must);
        }
      }
    }
  }
  EXPECT_GT(oracle_partitions, kReduced ? 10 : 100);
  EXPECT_GT(exact_roots, kReduced ? 3 : 50);
}

}  // namespace
}  // namespace grasp::test
