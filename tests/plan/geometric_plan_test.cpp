// The sequencer end to end on real geometry (thesis ch. 3): SEPARABLE over local freedom,
// useful motions and sweeps, EXPAND over generate-and-test. Every expectation is worked out by
// hand from the geometry (the derivations are in the comments) or counted combinatorially.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/path_planner.h"
#include "grasp/plan/planner.h"
#include "grasp/plan/separable.h"
#include "grasp/model/error.h"
#include "support/products.h"
#include "support/shapes.h"
#include "support/solids.h"
#include "support/voxels.h"

namespace grasp {
namespace {

std::string names_of(const Assembly& a, const PartSet& s) {
  std::string out;
  for (int i : s.members()) out += (out.empty() ? "" : ",") + a.parts[i].name;
  return out;
}

// Arcs as "parent | moving" by part names (the still side is the rest of the parent).
std::set<std::string> arc_names(const Assembly& a, const AndOrGraph& g) {
  std::set<std::string> out;
  for (int i = 0; i < g.arc_count(); ++i) {
    const AndArc& arc = g.arc(i);
    out.insert(names_of(a, g.node(arc.parent)) + " | " + names_of(a, g.node(arc.moving)));
  }
  return out;
}

std::set<std::string> node_names(const Assembly& a, const AndOrGraph& g) {
  std::set<std::string> out;
  for (int i = 0; i < g.node_count(); ++i) out.insert(names_of(a, g.node(i)));
  return out;
}

Assembly load(const std::string& file) {
  return load_assembly(GRASP_DATA_DIR "/assemblies/" + file).assembly;
}

Assembly load_voxels(const test::VoxelAssembly& v, const std::string& name) {
  const auto path = test::write_temp_file(name + ".obj", test::to_obj(v));
  Assembly a = load_assembly(path).assembly;
  std::filesystem::remove(path);
  return a;
}

// The crate of fig. 1.1 (data/assemblies/crate.grasp.json): box (open at the top and at the
// left, −x), cargo inside it, the inverted-L lid over the top and the left opening, screw1 and
// screw2 along x through the lid's left plate into the box, threaded in the box.
// By hand, node by node (a part set's arcs are its feasible connected partitionings):
//  - whole: each screw unscrews to −x (its thread allows only the screw motions; the head is
//    outside); nothing else moves: the lid is pinned by both screws' shanks, the cargo is shut
//    in by the lid (top and left plate), the box holds the screws' threads. 2 arcs.
//  - whole − screw1: screw2 unscrews; the lid is still pinned by screw2. 1 arc. Same for
//    whole − screw2.
//  - {box, cargo, lid}: the lid lifts off (+z) or slides off to −x (one arc either way); the
//    cargo is locally free (+z, −x) but swept into the lid; {box} and {cargo, lid} is no
//    candidate (cargo and lid do not touch). 1 arc.
//  - {box, cargo}: the cargo leaves the box (+z or −x). 1 arc.
// Nodes: those 5 and the 5 single parts = 10; arcs 2 + 1 + 1 + 1 + 1 = 6; AND-trees 2 (the two
// screw orders).
TEST(GeometricPlan, CrateGraphIsTheOneDerivedByHand) {
  const Assembly a = load("crate.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  const PlanResult r = plan(a, g, {});
  EXPECT_EQ(r.status, ExpandStatus::complete);
  EXPECT_EQ(node_names(a, r.graph),
            (std::set<std::string>{"box,cargo,lid,screw1,screw2", "box,cargo,lid,screw2",
                                   "box,cargo,lid,screw1", "box,cargo,lid", "box,cargo", "box",
                                   "cargo", "lid", "screw1", "screw2"}));
  EXPECT_EQ(arc_names(a, r.graph),
            (std::set<std::string>{"box,cargo,lid,screw1,screw2 | screw1",
                                   "box,cargo,lid,screw1,screw2 | screw2",
                                   "box,cargo,lid,screw1 | screw1", "box,cargo,lid,screw2 | screw2",
                                   "box,cargo,lid | lid", "box,cargo | cargo"}));
  EXPECT_EQ(r.graph.tree_count_string(), "2");

  // The sequence, read in assembly order, is the thesis' one (§1.2): cargo into the box from
  // the left (or from above), the lid, then screw1 and screw2 screwed in from the left.
  ASSERT_EQ(r.sequence.size(), 4U);
  const std::vector<std::string> moving = {"cargo", "lid", "screw1", "screw2"};
  const std::vector<std::string> still = {"box", "box,cargo", "box,cargo,lid",
                                          "box,cargo,lid,screw1"};
  for (std::size_t k = 0; k < 4; ++k) {
    const Operation& op = r.sequence[3 - k];
    EXPECT_EQ(names_of(a, op.moving), moving[k]) << k;
    EXPECT_EQ(names_of(a, op.still), still[k]) << k;
  }
  const Motion& cargo = r.sequence[3].motion;
  ASSERT_EQ(cargo.type, MotionType::translation);
  EXPECT_TRUE(cargo.direction.isApprox(-Vec3::UnitX()) || cargo.direction.isApprox(Vec3::UnitZ()));
  for (std::size_t k : {0U, 1U}) {
    const Motion& screw = r.sequence[k].motion;
    ASSERT_EQ(screw.type, MotionType::twist) << k;
    // Unscrewing a right-hand thread toward −x: advance along −x, pitch +1 (the declared one).
    EXPECT_TRUE(screw.axis.isApprox(-Vec3::UnitX())) << k;
    EXPECT_DOUBLE_EQ(screw.pitch, 1.0) << k;
  }
  // The screws' axes at y = 15 and y = 45, z = 5 (the file's thread points).
  EXPECT_NEAR(r.sequence[1].motion.axis_point.y(), 15.0, 1e-9);
  EXPECT_NEAR(r.sequence[0].motion.axis_point.y(), 45.0, 1e-9);
  // Sweep caching: the same part pairs recur in the sub-nodes.
  EXPECT_GT(r.stats.sweeps.hits, 0);
  EXPECT_EQ(r.stats.separable.calls, static_cast<std::int64_t>(r.stats.expand.candidates));
}

// The threaded peg of the simple assembly sits on the bottom of its blind hole: no translation
// frees it (the thread's flanks forbid axial translation), only the outward screw.
TEST(GeometricPlan, SimpleNeedsTheScrewMotion) {
  const Assembly a = load("simple.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  PlanRequest o;
  o.separable.motions = MotionModel::hybrid;
  const PlanResult hybrid = plan(a, g, o);
  ASSERT_EQ(hybrid.sequence.size(), 2U);
  bool screwed = false;
  for (const Operation& op : hybrid.sequence) {
    if (names_of(a, op.moving) != "peg") continue;
    screwed = true;
    ASSERT_EQ(op.motion.type, MotionType::twist);
    EXPECT_TRUE(
        op.motion.axis.isApprox(Vec3::UnitX()));  // out of the hole, open on block2's +x face
    EXPECT_NEAR(std::abs(op.motion.pitch), 0.2, 1e-12);
  }
  EXPECT_TRUE(screwed);

  o.separable.motions = MotionModel::translations;
  const PlanResult translations = plan(a, g, o);
  EXPECT_TRUE(translations.sequence.empty());
  EXPECT_EQ(translations.status, ExpandStatus::no_sequence);
  EXPECT_EQ(translations.graph.tree_count_string(), "0");
  // The reason names the subassembly that cannot come apart.
  EXPECT_EQ(translations.reason.rfind("block2 and peg cannot be taken apart", 0), 0U)
      << translations.reason;
  // block1 still lifts off; the peg never leaves block2.
  EXPECT_EQ(arc_names(a, translations.graph),
            (std::set<std::string>{"block1,block2,peg | block1"}));
}

std::string factorial(int n) {
  unsigned long long f = 1;
  for (int i = 2; i <= n; ++i) f *= static_cast<unsigned long long>(i);
  return std::to_string(f);
}

// Any subset of the chips may sit on the board, and each chip comes off alone (up, or sliding
// sideways off the board's top: one arc per chip either way); a set of chips is never
// connected without the board. So the nodes are board ∪ C for every C (2^N) and the N single
// chips; board ∪ C has |C| arcs, Σ k·C(N, k) = N·2^(N−1); the AND-trees are the N! orders.
class ChipBoard : public ::testing::TestWithParam<int> {};

TEST_P(ChipBoard, CountsAreExact) {
  const int n = GetParam();
  const Assembly a = test::chip_board(n);
  const ConnectionGraph g = complete_assembly(a);
  ASSERT_EQ(g.links.size(), static_cast<std::size_t>(n));  // each chip touches the board only
  const PlanResult r = plan(a, g, {});
  EXPECT_EQ(r.graph.node_count(), (1 << n) + n);
  EXPECT_EQ(r.graph.arc_count(), n * (1 << (n - 1)));
  EXPECT_EQ(r.graph.tree_count_string(), factorial(n));
  for (int i = 0; i < r.graph.arc_count(); ++i) {
    const AndArc& arc = r.graph.arc(i);
    ASSERT_EQ(r.graph.node(arc.moving).size(), 1);  // a chip leaves; the board stays
    EXPECT_FALSE(r.graph.node(arc.moving).contains(0));
  }
  // Local freedom and sweeps are reused: a chip against the board is computed once.
  EXPECT_EQ(r.stats.separable.freedom_computed, n);
}

INSTANTIATE_TEST_SUITE_P(ThreeToTen, ChipBoard, ::testing::Range(3, 11));

// `--graph one` on large boards does the work of one tree only. Each node board ∪ {chip k…N}
// offers {chip k} first (CONN-PARTITIONINGS' first pivot) and it leaves: N SEPARABLE calls. The
// chip's first useful motion is straight up (the normal of its half-space cone); of the still
// parts only the board's box lies on that path (the other chips stand 2 apart in x), so the
// broad phase leaves one part-pair sweep per call and culls the other N − k boxes.
TEST(ChipBoardOne, LinearWorkOnLargeBoards) {
  for (int n : {50, 120}) {
    const Assembly a = test::chip_board(n);
    const ConnectionGraph g = complete_assembly(a);
    PlanRequest rq;
    rq.graph = GraphMode::one;
    const PlanResult r = plan(a, g, rq);
    ASSERT_EQ(r.sequence.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(r.stats.separable.calls, n);
    EXPECT_EQ(r.stats.sweeps.misses, n);
    EXPECT_EQ(r.stats.sweeps.culled, static_cast<std::int64_t>(n) * (n - 1) / 2);
    for (const Operation& op : r.sequence) EXPECT_TRUE(op.motion.direction.isApprox(Vec3::UnitZ()));
  }
}

// Fig. 4.1's sandwich (tests/support/products.h): the tray, the lid and n interlocked pieces.
// The connection graph: tray and lid touch each other and every piece; piece i touches i ± 1.
// Connected partitionings {A, B}: tray and lid apart, A = tray + any subset X of the pieces,
// B = lid + the rest (both sides connected through tray and lid): 2^n; tray and lid together,
// B a non-empty run of consecutive pieces: n(n + 1)/2. Of these only {lid} (it lifts off) and
// {tray} (it drops away, walls sliding past the pieces) separate: any split of the pieces cuts a
// tongue from its groove (blocked in z both ways), and pieces alone are boxed in by the tray's
// walls, floor and the lid.
class Sandwich : public ::testing::TestWithParam<int> {};

TEST_P(Sandwich, RootHasExactlyTwoOfExponentiallyManyCandidates) {
  const int n = GetParam();
  const Assembly a = load_voxels(test::sandwich_voxels(n), "sandwich" + std::to_string(n));
  const ConnectionGraph g = complete_assembly(a);
  PlanningContext ctx(a, g);
  GeometricSeparability sep(ctx);
  GenerateTestDecomposer d(ctx);
  const PartSet whole = PartSet::all(n + 2);
  const DecomposeResult r = d.decompose_all(whole, sep);
  EXPECT_EQ(r.stats.candidates,
            (std::uint64_t{1} << n) + static_cast<std::uint64_t>(n * (n + 1) / 2));
  // Each feasible partition by its one-part side. The tray is the largest part, so it stays
  // put and the rest leaves it upwards (SEPARABLE reports the side without the largest part).
  std::set<std::string> single;
  for (const FeasiblePartition& f : r.feasible) {
    single.insert(names_of(a, f.moving.size() == 1 ? f.moving : f.still));
    ASSERT_EQ(f.motion.type, MotionType::translation);
    EXPECT_FALSE(f.moving.contains(0));
    if (f.still == PartSet::of(n + 2, {0})) {
      EXPECT_TRUE(f.motion.direction.isApprox(Vec3::UnitZ()));  // off the tray: up only
    } else {
      EXPECT_GE(f.motion.direction.z(), 0.0);  // the lid: up, or sliding on its flat top
    }
  }
  EXPECT_EQ(single, (std::set<std::string>{"part0", "part1"}));  // tray, lid
}

INSTANTIATE_TEST_SUITE_P(TwoToEight, Sandwich, ::testing::Range(2, 9));

// The slider in its curved channel (tests/support/products.h) cannot translate at all (inner
// and outer walls all round its arcs, base below, lid above), but turning about the channel's
// axis slides it along every contact, and once it has turned out from under the lid (by more
// than 110°) it lifts off. Only the rigid model's twist cone contains that rotation.
TEST(GeometricPlan, SliderFreedOnlyByARotation) {
  const Assembly a = test::rotation_channel();
  const ConnectionGraph g = complete_assembly(a);
  const int slider = a.find_part("slider");
  const PartSet s = PartSet::of(5, {slider});
  const auto root_arc_for_slider = [&](const PlanResult& r) -> const AndArc* {
    for (int i : r.graph.arcs_of(0)) {
      const AndArc& arc = r.graph.arc(i);
      if (r.graph.node(arc.moving) == s) return &arc;
    }
    return nullptr;
  };
  PlanRequest o;
  o.separable.motions = MotionModel::hybrid;
  EXPECT_EQ(root_arc_for_slider(plan(a, g, o)), nullptr);
  o.separable.motions = MotionModel::rigid;
  const PlanResult rigid = plan(a, g, o);
  const AndArc* arc = root_arc_for_slider(rigid);
  ASSERT_NE(arc, nullptr);
  ASSERT_EQ(arc->motion.type, MotionType::rotation);
  EXPECT_TRUE(arc->motion.axis.isApprox(Vec3::UnitZ()) ||
              arc->motion.axis.isApprox(-Vec3::UnitZ()));
  EXPECT_NEAR(arc->motion.axis_point.head<2>().norm(), 0.0, 1e-6);
  // Out from under the lid: the slider's φ range [−20°, 20°] must clear 90° (or −90°).
  EXPECT_GE(arc->motion.angle, 110.0 * std::numbers::pi / 180.0 - 1e-9);
  EXPECT_LE(arc->motion.angle, 250.0 * std::numbers::pi / 180.0 + 1e-9);
}

// Recorded path-planner answers change the graph exactly as they say. In {box, cargo, lid} the
// cargo is locally free (+z, −x) but swept into the lid: declared movable, it adds the arc
// {cargo} | {box, lid}, the new node {box, lid} and its arc (the lid lifts off the box), so that
// node {box, cargo, lid} has two trees and the root 2 · 2 = 4. The root question for the cargo
// is answered "constrained by the two screws": every later candidate with the cargo on one side
// and both screws on the other is then rejected without asking.
TEST(GeometricPlan, AnswersFileChangesTheGraphAsDeclared) {
  const Assembly a = load("crate.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  std::vector<std::string> names;
  for (const Part& p : a.parts) names.push_back(p.name);
  const std::string answers = R"([
    {"first": ["cargo"], "second": ["box", "lid"], "answer": "movable"},
    {"first": ["cargo"], "second": ["box", "lid", "screw1", "screw2"], "answer": "constrained",
     "constrained_first": ["cargo"], "constrained_second": ["screw1", "screw2"]}])";
  AnswersPathPlanner recorded(answers, "answers.json", names);
  PlanRequest o;
  o.path_planner = &recorded;
  const PlanResult r = plan(a, g, o);
  EXPECT_EQ(r.graph.node_count(), 11);
  EXPECT_EQ(r.graph.arc_count(), 8);
  EXPECT_EQ(r.graph.tree_count_string(), "4");
  const std::set<std::string> arcs = arc_names(a, r.graph);
  EXPECT_EQ(arcs.count("box,cargo,lid | cargo"), 1U);
  EXPECT_EQ(arcs.count("box,lid | lid"), 1U);
  for (int i = 0; i < r.graph.arc_count(); ++i) {
    const AndArc& arc = r.graph.arc(i);
    if (names_of(a, r.graph.node(arc.parent)) == "box,cargo,lid" &&
        names_of(a, r.graph.node(arc.moving)) == "cargo") {
      EXPECT_EQ(arc.motion.type, MotionType::unspecified);
    }
  }
  EXPECT_GE(r.stats.separable.constrained_pruned, 1);
  EXPECT_GE(r.stats.separable.path_queries, 2);

  // Without answers the same run asks nobody and finds the hand-derived graph.
  const PlanResult plain = plan(a, g, {});
  EXPECT_EQ(plain.graph.node_count(), 10);
  EXPECT_EQ(plain.stats.separable.path_queries, 0);
}

// A declared fixed pair (App. A.1) never comes apart: with the cargo glued into the crate's
// box, {box, cargo} is a unit (a leaf), no arc separates the two, and the graph is the crate's
// of the hand derivation without {box, cargo}'s arc and without the leaves {box} and {cargo}:
// 8 nodes, 5 arcs, still 2 trees (the screw orders).
TEST(GeometricPlan, FixedPairsAreNeverSeparated) {
  Assembly a = load("crate.grasp.json");
  a.fixed.push_back({a.find_part("box"), a.find_part("cargo"), FixedKind::glued});
  const ConnectionGraph g = complete_assembly(a);
  const PlanResult r = plan(a, g, {});
  for (int i = 0; i < r.graph.arc_count(); ++i) {
    const PartSet& m = r.graph.node(r.graph.arc(i).moving);
    EXPECT_EQ(m.contains(0), m.contains(1)) << "arc " << i << " splits box and cargo";
  }
  EXPECT_EQ(r.graph.node_count(), 8);
  EXPECT_EQ(r.graph.arc_count(), 5);
  EXPECT_EQ(r.graph.tree_count_string(), "2");
  ASSERT_EQ(r.sequence.size(), 3U);
  EXPECT_EQ(names_of(a, r.sequence.back().still), "box,cargo");  // the unit is the base
  EXPECT_GT(r.stats.separable.fixed_pruned, 0);
}

// --graph one keeps exactly one tree: parts − 1 arcs (the depth-first search's abandoned
// subtrees are dropped).
TEST(GeometricPlan, GraphOneKeepsOnlyTheTree) {
  const Assembly a = load("crate.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  PlanRequest o;
  o.graph = GraphMode::one;
  const PlanResult r = plan(a, g, o);
  EXPECT_EQ(r.graph.arc_count(), 4);
  EXPECT_EQ(r.graph.node_count(), 9);
  EXPECT_EQ(r.graph.tree_count_string(), "1");
}

// The side holding the node's largest part stays put and the other side is reported moving,
// whichever order the partitioning lists them in.
TEST(Separable, TheBaseStaysPut) {
  const Assembly a = load("crate.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  GeometricSeparability sep(a, g);
  const PartSet box = PartSet::of(5, {0}), cargo = PartSet::of(5, {1});
  const Separation s1 = sep.test(box, cargo);
  ASSERT_TRUE(s1.separable);
  EXPECT_EQ(s1.moving, MovingSide::second);
  const Separation s2 = sep.test(cargo, box);
  ASSERT_TRUE(s2.separable);
  EXPECT_EQ(s2.moving, MovingSide::first);
  EXPECT_EQ(s1.motion, s2.motion);
  EXPECT_EQ(sep.stats().freedom_computed, 1);  // the second call reused the cone
}

// ---- SEPARABLE's stages, one at a time (fig. 3.10), on the crate and the simple assembly ----

namespace stages {

PartSet parts_named(const Assembly& a, std::initializer_list<const char*> names) {
  PartSet s(static_cast<int>(a.parts.size()));
  for (const char* n : names) s.insert(a.find_part(n));
  return s;
}

// In the whole crate the cargo is locally free (the box is open at the top and on the left) but
// the L-shaped lid covers both openings: every useful motion is swept, every one hits the lid,
// and with path planning off the answer is "no" from the last stage. The trials keep what was
// learned: each motion with its blocking pairs, all of the cargo (moving) against still parts,
// the lid among them.
TEST(SeparableStages, TrialsKeepTheBlockingPairs) {
  const Assembly a = load("crate.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  GeometricSeparability sep(a, g);
  const int cargo = a.find_part("cargo"), lid = a.find_part("lid");
  const PartSet moving = parts_named(a, {"cargo"});
  const PartSet rest = parts_named(a, {"box", "lid", "screw1", "screw2"});
  const Separation s = sep.test(moving, rest);
  EXPECT_FALSE(s.separable);
  EXPECT_EQ(s.stage, SeparationStage::path_planner);
  EXPECT_EQ(s.moving, MovingSide::first);
  ASSERT_FALSE(s.trials.empty());
  EXPECT_EQ(s.trials.size(), sep.useful_motions(moving, rest).size());
  for (const MotionTrial& t : s.trials) {
    ASSERT_FALSE(t.blocking.empty()) << "a free motion would have separated";
    bool lid_blocks = false;
    for (const BlockingPair& b : t.blocking) {
      EXPECT_EQ(b.moving, cargo);
      EXPECT_TRUE(rest.contains(b.still));
      lid_blocks |= b.still == lid;
    }
    EXPECT_TRUE(lid_blocks);
  }
  // The screw unscrews: decided by a sweep, the separating motion the last trial, free.
  const Separation screw =
      sep.test(parts_named(a, {"box", "cargo", "lid", "screw2"}), parts_named(a, {"screw1"}));
  ASSERT_TRUE(screw.separable);
  EXPECT_EQ(screw.stage, SeparationStage::sweep);
  EXPECT_EQ(screw.moving, MovingSide::second);  // the box is the largest part: it stays
  ASSERT_FALSE(screw.trials.empty());
  EXPECT_TRUE(screw.trials.back().blocking.empty());
  EXPECT_EQ(screw.trials.back().motion, screw.motion);
  EXPECT_EQ(sep.stats().calls, 2);
}

TEST(SeparableStages, FixedPairsAndMovingSide) {
  Assembly a = load("crate.grasp.json");
  a.fixed.push_back({a.find_part("box"), a.find_part("cargo"), FixedKind::welded});
  const ConnectionGraph g = complete_assembly(a);
  GeometricSeparability sep(a, g);
  const PartSet cargo = parts_named(a, {"cargo"}), box = parts_named(a, {"box"});
  const std::optional<Separation> f = sep.fixed_pair_stage(cargo, box);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->stage, SeparationStage::fixed_pair);
  EXPECT_EQ(f->reason, "'box' and 'cargo' are declared welded");
  EXPECT_FALSE(sep.fixed_pair_stage(parts_named(a, {"lid"}), box).has_value());
  // Through test(): decided before any geometry, and counted as pruned.
  EXPECT_EQ(sep.test(cargo, box).stage, SeparationStage::fixed_pair);
  EXPECT_TRUE(sep.test(cargo, box).trials.empty());
  EXPECT_EQ(sep.stats().fixed_pruned, 2);
  EXPECT_EQ(sep.stats().geometric_calls(), 0);
  // The box is the largest part by volume: the other side moves, whichever is first.
  EXPECT_EQ(sep.moving_side(parts_named(a, {"lid"}), box), MovingSide::first);
  EXPECT_EQ(sep.moving_side(box, parts_named(a, {"lid"})), MovingSide::second);
}

// The peg of the simple assembly is threaded into block2: with translations only its cone is
// the origin (the flanks forbid the axial slide, the cylinder every radial one), so local
// freedom decides; with hybrid motions the screw is the one useful motion and it is free.
TEST(SeparableStages, LocalFreedomDecidesALockedPeg) {
  const Assembly a = load("simple.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  const PartSet peg = parts_named(a, {"peg"}), block2 = parts_named(a, {"block2"});
  PlanRequest rq;
  rq.separable.motions = MotionModel::translations;
  GeometricSeparability translations(a, g, rq);
  EXPECT_TRUE(translations.useful_motions(peg, block2).empty());
  const Separation s = translations.test(peg, block2);
  EXPECT_EQ(s.stage, SeparationStage::local_freedom);
  EXPECT_EQ(translations.stats().locally_fixed, 1);
  GeometricSeparability hybrid(a, g);
  const std::vector<Motion> m = hybrid.useful_motions(peg, block2);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].type, MotionType::twist);
  std::vector<MotionTrial> trials;
  const std::optional<Separation> swept =
      hybrid.sweep_stage(peg, block2, MovingSide::first, m, trials);
  ASSERT_TRUE(swept.has_value());
  EXPECT_EQ(swept->stage, SeparationStage::sweep);
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_TRUE(trials[0].blocking.empty());
}

// A Constrained answer of the path planner is remembered: a later split whose sides hold the
// constraining sets is refused by the constrained stage, without asking again.
TEST(SeparableStages, ConstrainedAnswersAreRemembered) {
  const Assembly a = load("crate.grasp.json");
  const ConnectionGraph g = complete_assembly(a);
  std::vector<std::string> names;
  for (const Part& p : a.parts) names.push_back(p.name);
  AnswersPathPlanner recorded(R"([{"first": ["cargo"], "second": ["box", "lid", "screw1", "screw2"],
      "answer": "constrained", "constrained_first": ["cargo"], "constrained_second": ["lid"]}])",
                              "answers.json", names);
  PlanRequest rq;
  rq.path_planner = &recorded;
  GeometricSeparability sep(a, g, rq);
  const PartSet cargo = parts_named(a, {"cargo"});
  EXPECT_FALSE(sep.constrained_stage(cargo, parts_named(a, {"box", "lid"})).has_value());
  const Separation first = sep.test(cargo, parts_named(a, {"box", "lid", "screw1", "screw2"}));
  EXPECT_EQ(first.stage, SeparationStage::path_planner);
  EXPECT_FALSE(first.separable);
  const std::optional<Separation> later =
      sep.constrained_stage(cargo, parts_named(a, {"box", "lid", "screw1"}));
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->stage, SeparationStage::constrained);
  EXPECT_FALSE(sep.constrained_stage(cargo, parts_named(a, {"box", "screw1"})).has_value());
  EXPECT_EQ(sep.stats().path_queries, 1);
}

}  // namespace stages

// analyse_assembly refuses interpenetrating parts with an Error of its own kind, so that the
// CLI can tell a refused model (exit 3) from bad input (exit 2): the unit cubes [0,1]^3 and
// [0.5,1.5]x[0,1]^2 overlap by half their width.
TEST(AnalyseAssembly, RefusesInterferenceWithItsOwnErrorKind) {
  const Assembly a = test::make_assembly({test::make_box("left", {0, 0, 0}, {1, 1, 1}),
                                          test::make_box("right", {0.5, 0, 0}, {1.5, 1, 1})});
  try {
    (void)analyse_assembly(a, {});
    FAIL() << "interference not refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::interference);
    EXPECT_NE(std::string(e.what()).find("'left' and 'right' interpenetrate"), std::string::npos)
        << e.what();
  }
  AnalysisOptions allow;
  allow.allow_interference = true;
  const AssemblyAnalysis an = analyse_assembly(a, allow);
  EXPECT_EQ(an.interferences.size(), 1U);
  EXPECT_EQ(Error("file", "bad").kind(), ErrorKind::bad_input);
}

}  // namespace
}  // namespace grasp
