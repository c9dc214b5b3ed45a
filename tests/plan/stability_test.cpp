// The stability filter (`--stable`; grasp/plan/stability.h) against an oracle computed from the
// voxel grid alone: a part is held up by another when one of its cells sits right on top of one
// of the other's (along gravity = −up); the base parts are those with a cell on the product's
// lowest layer; a subassembly of two or more parts stands when every part reaches a base part
// of the subassembly through "held up by" inside it. No contact or constraint code is used by
// the oracle. Then the planner: with --stable every method keeps exactly the arcs of its graph
// without the filter whose two sides both stand (by the oracle), reached from the root through
// such arcs.
#include "grasp/plan/stability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "grasp/plan/planner.h"
#include "plan/plan_test_util.h"
#include "support/files.h"
#include "support/solids.h"
#include "support/reduced.h"
#include "support/voxels.h"

namespace grasp {
namespace {

using plan_test::ArcKey;
using plan_test::arc_keys;
using test::kReduced;

struct Loaded {
  Assembly assembly;
  ConnectionGraph graph;
};

Loaded load_voxels(const test::VoxelAssembly& v, const std::string& name) {
  const test::TempDir dir("grasp_stability");
  Loaded l;
  l.assembly = load_assembly(dir.file(name + ".obj", test::to_obj(v))).assembly;
  l.graph = complete_assembly(l.assembly);
  return l;
}

// The oracle. `axis` and `sign` give up (+z: 2, +1).
PartSet voxel_falling(const test::VoxelAssembly& v, const PartSet& s, int axis, int sign) {
  const int n = v.parts;
  if (s.size() < 2) return PartSet(n);
  // The lowest layer along up: the least (sign +1) or greatest (sign −1) occupied coordinate.
  int lowest = sign > 0 ? 1 << 20 : -(1 << 20);
  for (std::size_t i = 0; i < v.owner.size(); ++i) {
    if (v.owner[i] < 0) continue;
    const int c = v.cell(static_cast<int>(i))[static_cast<std::size_t>(axis)];
    lowest = sign > 0 ? std::min(lowest, c) : std::max(lowest, c);
  }
  PartSet held(n);
  std::vector<PartSet> holds(static_cast<std::size_t>(n), PartSet(n));  // holds[q]: on top of q
  for (std::size_t i = 0; i < v.owner.size(); ++i) {
    const int p = v.owner[i];
    if (p < 0) continue;
    std::array<int, 3> c = v.cell(static_cast<int>(i));
    if (c[static_cast<std::size_t>(axis)] == lowest && s.contains(p)) held.insert(p);
    c[static_cast<std::size_t>(axis)] -= sign;  // the cell right below
    const int q = v.at(c[0], c[1], c[2]);
    if (q >= 0 && q != p) holds[static_cast<std::size_t>(q)].insert(p);
  }
  std::deque<int> queue;
  held.for_each([&](int p) { queue.push_back(p); });
  while (!queue.empty()) {
    const int q = queue.front();
    queue.pop_front();
    holds[static_cast<std::size_t>(q)].for_each([&](int p) {
      if (s.contains(p) && !held.contains(p)) {
        held.insert(p);
        queue.push_back(p);
      }
    });
  }
  PartSet fall = s;
  fall -= held;
  return fall;
}

struct Up {
  UpAxis axis;
  int index, sign;
};
const std::array<Up, 4> kUps{{{UpAxis::plus_z, 2, 1},
                              {UpAxis::minus_z, 2, -1},
                              {UpAxis::plus_x, 0, 1},
                              {UpAxis::minus_y, 1, -1}}};

PartSet from_mask(int n, unsigned mask) {
  PartSet s(n);
  for (int i = 0; i < n; ++i)
    if ((mask >> i) & 1U) s.insert(i);
  return s;
}

TEST(Stability, EqualsTheVoxelOracleOnEverySubset) {
  const int cases = kReduced ? 15 : 60;
  long long standing = 0, falling = 0;
  for (int c = 0; c < cases; ++c) {
    const std::array<int, 3> dims{3, 3, 2 + c % 3};
    const test::VoxelAssembly v =
        test::random_voxel_partition(static_cast<std::uint64_t>(9100 + c), dims, 3 + c % 6, 0.8);
    const Loaded l = load_voxels(v, "v");
    for (const Up& up : kUps) {
      PlanRequest rq;
      rq.up = up.axis;
      rq.stability.on = true;
      const PlanningContext ctx(l.assembly, l.graph, rq);
      const Stability s(ctx);
      for (unsigned mask = 1; mask < (1U << v.parts); ++mask) {
        const PartSet set = from_mask(v.parts, mask);
        const PartSet want = voxel_falling(v, set, up.index, up.sign);
        const PartSet got = s.falling(set);
        ASSERT_TRUE(got == want) << "case " << c << ", up " << to_string(up.axis) << ", set "
                                 << mask << ": " << got.size() << " falling, oracle "
                                 << want.size();
        (want.empty() ? standing : falling) += set.size() >= 2;
      }
    }
  }
  // Both answers occur often: the test can fail either way.
  EXPECT_GT(standing, 500);
  EXPECT_GT(falling, 500);
}


// The arcs of `g` reached from the root through arcs whose sides both stand by the oracle;
// `refused`: the arcs of the nodes reached that have a side falling.
std::set<ArcKey> standing_arcs(const AndOrGraph& g, const test::VoxelAssembly& v,
                               std::uint64_t& refused) {
  refused = 0;
  std::set<ArcKey> out;
  std::set<int> seen{0};
  std::deque<int> queue{0};
  while (!queue.empty()) {
    const int node = queue.front();
    queue.pop_front();
    for (const int a : g.arcs_of(node)) {
      const AndArc& arc = g.arc(a);
      const PartSet& m = g.node(arc.moving);
      const PartSet& s = g.node(arc.still);
      if (!voxel_falling(v, m, 2, 1).empty() || !voxel_falling(v, s, 2, 1).empty()) {
        ++refused;
        continue;
      }
      out.insert({g.node(node), m < s ? m : s});
      for (const int child : {arc.moving, arc.still})
        if (seen.insert(child).second) queue.push_back(child);
    }
  }
  return out;
}

TEST(Stability, EveryMethodKeepsExactlyTheArcsWhoseSidesStand) {
  const int cases = kReduced ? 10 : 40;
  std::size_t kept = 0, dropped = 0;
  for (int c = 0; c < cases; ++c) {
    const std::array<int, 3> dims{3, 3, 2 + c % 3};
    const test::VoxelAssembly v =
        test::random_voxel_partition(static_cast<std::uint64_t>(9300 + c), dims, 3 + c % 5, 0.8);
    const Loaded l = load_voxels(v, "v");
    struct Run {
      Method method;
      PeKind pe;
      PeScope scope;
    };
    for (const Run& run : {Run{Method::generate_test, PeKind::none, PeScope::global},
                           Run{Method::partition, PeKind::none, PeScope::global},
                           Run{Method::linear, PeKind::none, PeScope::global},
                           Run{Method::linear, PeKind::descriptive, PeScope::local},
                           Run{Method::linear, PeKind::descriptive, PeScope::global}}) {
      PlanRequest rq;
      rq.method = run.method;
      rq.linear = {run.pe, run.scope};
      rq.separable.motions = MotionModel::translations;
      const PlanResult free = plan(l.assembly, l.graph, rq);
      rq.stability.on = true;
      const PlanResult stable = plan(l.assembly, l.graph, rq);
      std::uint64_t refused = 0;
      const std::set<ArcKey> want = standing_arcs(free.graph, v, refused);
      const std::set<ArcKey> got = arc_keys(stable.graph);
      EXPECT_TRUE(got == want) << "case " << c << ", " << to_string(run.method) << " "
                               << to_string(run.pe) << " " << to_string(run.scope) << ": "
                               << got.size() << " arcs, oracle " << want.size();
      ASSERT_TRUE(stable.stability.has_value());
      kept += want.size();
      dropped += free.graph.arc_count() - want.size();
      // Fewer subassemblies are expanded, never more.
      EXPECT_LE(stable.stats.expand.nodes_expanded, free.stats.expand.nodes_expanded);
      EXPECT_EQ(stable.stats.expand.unstable, refused) << "case " << c;
    }
  }
  EXPECT_GT(kept, static_cast<std::size_t>(cases) * 5);
  EXPECT_GT(dropped, static_cast<std::size_t>(cases) * 5);
}

// Real CAD has play: the clevis' pin has 0.2 mm of radial play in the lugs' bores and the eye
// hangs on it with as much, touching the lugs only on their vertical inner faces. Regression: by
// contacts alone the assembled clevis did not stand ("pin, collar 1, collar 2 and eye rest on no
// base part"); resting with play within the clearance distance holds them up. The eye still
// needs holding while the pin goes in (taking the pin out leaves it hanging): with the eye named
// as a base part beside the plate the clevis has stable sequences, and the eye is added before
// the pin.
TEST(Stability, PartsRestOnOthersWithPlay) {
  const Assembly a =
      load_assembly(std::string(GRASP_DATA_DIR) + "/assemblies/clevis.grasp.json").assembly;
  const AssemblyAnalysis an = analyse_assembly(a, {});
  PlanRequest rq;
  rq.stability.on = true;
  {
    const PlanningContext ctx(a, an.graph, rq);
    const Stability s(ctx);
    EXPECT_TRUE(s.stands(PartSet::all(a.parts.size() > 0 ? static_cast<int>(a.parts.size()) : 0)));
    const int n = static_cast<int>(a.parts.size());
    const int pin = a.find_part("pin"), eye = a.find_part("eye"), frame = a.find_part("frame"),
              plate = a.find_part("plate");
    // Without the pin the eye falls; without the frame the pin does (and the eye with it).
    PartSet no_pin = PartSet::all(n);
    no_pin.erase(pin);
    EXPECT_TRUE(s.falling(no_pin).contains(eye));
    EXPECT_TRUE(s.falling(PartSet::of(n, {plate, pin, eye})) == PartSet::of(n, {pin, eye}));
    EXPECT_TRUE(s.stands(PartSet::of(n, {plate, frame, pin, eye})));
  }
  rq.stability.base = {a.find_part("plate"), a.find_part("eye")};
  const PlanResult r = plan(a, an.graph, rq);
  ASSERT_FALSE(r.sequence.empty()) << r.reason;
  // Disassembly order: the pin leaves before the eye (and every step's sides stand).
  int pin_step = -1, eye_step = -1;
  for (std::size_t k = 0; k < r.sequence.size(); ++k) {
    const Operation& op = r.sequence[k];
    for (const PartSet* side : {&op.moving, &op.still}) {
      if (side->size() == 1 && side->contains(a.find_part("pin"))) pin_step = static_cast<int>(k);
      if (side->size() == 1 && side->contains(a.find_part("eye"))) eye_step = static_cast<int>(k);
    }
  }
  EXPECT_GE(pin_step, 0);
  EXPECT_LT(pin_step, eye_step);
  // The fixture holds the base: no arc moves a side with a base part away from one without.
  const PartSet base = r.stability->base;
  for (int i = 0; i < r.graph.arc_count(); ++i) {
    const AndArc& arc = r.graph.arc(i);
    EXPECT_FALSE(r.graph.node(arc.moving).intersects(base) &&
                 !r.graph.node(arc.still).intersects(base))
        << "arc " << i;
  }
  // So the first step adds the frame to the plate, not the plate to the frame.
  const Operation& first = r.sequence.back();
  EXPECT_TRUE(first.still == PartSet::of(static_cast<int>(a.parts.size()), {a.find_part("plate")}))
      << "the plate is there first";
}

// Play, measured: a unit box above another, apart by a gap g. The clearance distance of the
// pair is 5 % of the smaller diagonal, √3 · 0.05 ≈ 0.0866: a gap of 0.05 rests, one of 0.2 does
// not. A box whose corner only is over the other's edge does not rest on it however small the
// gap (it falls past). Interpenetrating boxes (planned with --allow-interference): the upper one
// is held.
TEST(Stability, PlayIsBoundedByTheClearanceDistance) {
  for (const auto& [gap, rests] : {std::pair{0.05, true}, std::pair{0.2, false}}) {
    Assembly a;
    a.parts.push_back(test::make_box("floor", {0, 0, 0}, {1, 1, 1}));
    a.parts.push_back(test::make_box("top", {0, 0, 1 + gap}, {1, 1, 2 + gap}));
    const ConnectionGraph g = complete_assembly(a);
    PlanRequest rq;
    rq.stability.on = true;
    const PlanningContext ctx(a, g, rq);
    const Stability s(ctx);
    EXPECT_EQ(s.stands(PartSet::all(2)), rests) << "gap " << gap;
  }
  {
    Assembly a;
    a.parts.push_back(test::make_box("floor", {0, 0, 0}, {1, 1, 1}));
    a.parts.push_back(test::make_box("beside", {1, 1, 1.01}, {2, 2, 2.01}));  // corner over corner
    const ConnectionGraph g = complete_assembly(a);
    PlanRequest rq;
    rq.stability.on = true;
    const PlanningContext ctx(a, g, rq);
    EXPECT_FALSE(Stability(ctx).stands(PartSet::all(2)));
  }
  {
    Assembly a;
    a.parts.push_back(test::make_box("floor", {0, 0, 0}, {1, 1, 1}));
    a.parts.push_back(test::make_box("sunk", {0.2, 0.2, 0.9}, {0.8, 0.8, 1.9}));
    AnalysisOptions o;
    o.allow_interference = true;
    const AssemblyAnalysis an = analyse_assembly(a, o);
    ASSERT_FALSE(an.interferences.empty());
    PlanRequest rq;
    rq.stability.on = true;
    const PlanningContext ctx(a, an.graph, rq);
    const Stability s(ctx);
    EXPECT_TRUE(s.base() == PartSet::of(2, {0}));
    EXPECT_TRUE(s.stands(PartSet::all(2)));
  }
}

TEST(Stability, NamedBasePartsReplaceTheLowestOnes) {
  // Three blocks in a column: a (z = 0), b, c on top. With a as the base everything stands; with
  // c named (held from above by a fixture, say) b still falls off a's side: c does not hold b up.
  test::VoxelAssembly v;
  v.dims = {1, 1, 3};
  v.owner = {0, 1, 2};
  v.parts = 3;
  const Loaded l = load_voxels(v, "column");
  PlanRequest rq;
  rq.stability.on = true;
  {
    const PlanningContext ctx(l.assembly, l.graph, rq);
    const Stability s(ctx);
    EXPECT_TRUE(s.base() == PartSet::of(3, {0}));
    EXPECT_TRUE(s.stands(PartSet::all(3)));
    EXPECT_TRUE(s.falling(PartSet::of(3, {0, 2})) == PartSet::of(3, {2}));
    EXPECT_TRUE(s.falling(PartSet::of(3, {1, 2})) == PartSet::of(3, {1, 2}));
  }
  rq.stability.base = {2};
  {
    const PlanningContext ctx(l.assembly, l.graph, rq);
    const Stability s(ctx);
    EXPECT_TRUE(s.falling(PartSet::all(3)) == PartSet::of(3, {0, 1}));
  }
  rq.stability.base = {3};
  const PlanningContext ctx(l.assembly, l.graph, rq);
  EXPECT_THROW(Stability{ctx}, Error);
}

}  // namespace
}  // namespace grasp
