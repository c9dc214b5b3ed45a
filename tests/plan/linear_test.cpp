// The linear method and its precedence expressions (thesis ch. 6):
//   - Table 6.1 as printed in the thesis, cell by cell;
//   - the standard form's word-parallel evaluation against its own formula evaluated by Table
//     6.1, on random expressions over sets that cross a word boundary;
//   - the thesis' worked examples of §6.2.2 (the cargo);
//   - every mode (none; local and global × simple, contact, descriptive) builds the same linear
//     AND/OR graph as a brute force written here — a breadth-first walk from the root asking a
//     fresh SEPARABLE about every part whose rest is connected — on bundled examples and on
//     random voxel assemblies; on the small examples it is also the one-part part of the
//     generate-and-test graph.
#include "grasp/plan/linear.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <deque>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/plan/path_planner.h"
#include "grasp/plan/planner.h"
#include "grasp/plan/precedence_file.h"
#include "grasp/plan/separable.h"
#include "plan/plan_test_util.h"
#include "support/files.h"
#include "support/reduced.h"
#include "support/voxels.h"

namespace grasp {
namespace {

using plan_test::ArcKey;
using plan_test::arc_keys;
using test::kReduced;

TEST(Truth, Table61AsPrinted) {
  constexpr Truth T = Truth::t, M = Truth::maybe, F = Truth::f;
  const Truth values[3] = {T, M, F};  // the rows and columns of Table 6.1, in its order
  const Truth table_or[3][3] = {{T, T, T}, {T, M, M}, {T, M, F}};
  const Truth table_and[3][3] = {{T, M, F}, {M, M, F}, {F, F, F}};
  const Truth table_not[3] = {F, M, T};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(truth_not(values[i]), table_not[i]);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(truth_or(values[i], values[j]), table_or[i][j]) << i << " " << j;
      EXPECT_EQ(truth_and(values[i], values[j]), table_and[i][j]) << i << " " << j;
    }
  }
}

TEST(PrecedenceExpression, TheCargoOfSection622) {
  // E_cargo = (? ∧ ¬P_box) ∨ ¬P_lid: F with box and lid, T without the lid, ? with the lid only.
  enum { box, lid, cargo, screw1, n };
  PrecedenceExpression e(cargo, n);
  e.add_blocking_clause(PartSet::of(n, {box}));
  e.add_sufficient(PartSet::of(n, {lid}), Motion::translation({-1, 0, 0}));
  EXPECT_EQ(e.evaluate(PartSet::of(n, {box, lid, cargo, screw1})).truth, Truth::f);
  EXPECT_EQ(e.evaluate(PartSet::of(n, {box, cargo})).truth, Truth::t);
  EXPECT_EQ(e.evaluate(PartSet::of(n, {box, cargo})).sufficient, 0);
  EXPECT_EQ(e.evaluate(PartSet::of(n, {lid, cargo})).truth, Truth::maybe);
  EXPECT_EQ(e.to_string({"box", "lid", "cargo", "screw1"}), "((? ∧ ¬P[box]) ∨ ¬P[lid])");
  // The contact form of §6.3.2, ? ∧ ¬(P_box ∧ P_lid): F with both, ? otherwise, never T.
  PrecedenceExpression c(cargo, n);
  c.add_blocking_clause(PartSet::of(n, {box}));
  c.add_blocking_clause(PartSet::of(n, {lid}));
  EXPECT_EQ(c.evaluate(PartSet::of(n, {box, lid, cargo})).truth, Truth::f);
  EXPECT_EQ(c.evaluate(PartSet::of(n, {box, cargo, screw1})).truth, Truth::maybe);
  EXPECT_EQ(c.to_string({"box", "lid", "cargo", "screw1"}), "(? ∧ ¬(P[box] ∧ P[lid]))");
  // No condition at all: ?, everywhere.
  EXPECT_EQ(PrecedenceExpression(cargo, n).evaluate(PartSet::all(n)).truth, Truth::maybe);
}

TEST(PrecedenceExpression, BitEvaluationEqualsTable61OnItsFormula) {
  std::mt19937 rng(61);
  int decided = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 90);  // across the 64-part word boundary
    const auto random_set = [&](double p) {
      PartSet s(n);
      std::bernoulli_distribution in(p);
      for (int i = 0; i < n; ++i)
        if (in(rng)) s.insert(i);
      return s;
    };
    PrecedenceExpression e(static_cast<int>(rng() % n), n);
    const int clauses = static_cast<int>(rng() % 5), terms = static_cast<int>(rng() % 3);
    const double density = 3.0 / n;
    // The same expression built here as a formula from the raw conditions (before the class
    // absorbs redundant clauses): (? ∧ ¬B) ∨ S1 ∨ …
    std::vector<PeFormula> b, s_terms;
    const auto any_of = [](const PartSet& s) {
      std::vector<PeFormula> atoms;
      s.for_each([&](int i) { atoms.push_back(PeFormula::atom(i)); });
      return PeFormula::disjunction(std::move(atoms));
    };
    bool blocking = false;
    for (int k = 0; k < clauses; ++k) {
      // Some clauses contain others, so that absorption has work.
      PartSet c = random_set(density);
      if (k > 0 && rng() % 2 == 0) c |= e.blocking_clauses().back();
      b.push_back(any_of(c));
      e.add_blocking_clause(c);
      blocking = true;
    }
    if (rng() % 3 == 0) {
      const PartSet x = random_set(density);
      x.for_each([&](int i) { b.push_back(PeFormula::negation(PeFormula::atom(i))); });
      e.add_blocking_absence(x);
      blocking = true;
    }
    if (rng() % 5 == 0) {
      e.set_blocking();
      blocking = true;
    }
    for (int k = 0; k < terms; ++k) {
      PrecedenceExpression::Sufficient t{random_set(density), Motion::translation({0, 0, 1}),
                                         true, random_set(density / 2), random_set(density)};
      std::vector<PeFormula> f;
      t.all_of.for_each([&](int i) { f.push_back(PeFormula::atom(i)); });
      if (!t.one_of.empty()) f.push_back(any_of(t.one_of));
      f.push_back(PeFormula::negation(any_of(t.absent)));
      s_terms.push_back(PeFormula::conjunction(std::move(f)));
      e.add_sufficient(std::move(t));
    }
    std::vector<PeFormula> top{
        blocking ? PeFormula::conjunction(
                       {PeFormula::maybe(), PeFormula::negation(PeFormula::conjunction(b))})
                 : PeFormula::maybe()};
    for (PeFormula& t : s_terms) top.push_back(std::move(t));
    const PeFormula raw = PeFormula::disjunction(std::move(top));
    const PeFormula f = e.to_formula();
    for (int k = 0; k < 20; ++k) {
      const PartSet present = random_set(0.5 + 0.45 * std::sin(k));
      const PeValue v = e.evaluate(present);
      ASSERT_EQ(v.truth, f.evaluate(present)) << "trial " << trial;
      ASSERT_EQ(v.truth, raw.evaluate(present)) << "trial " << trial;
      if (v.truth == Truth::t) {
        // The term named holds.
        ASSERT_GE(v.sufficient, 0);
        EXPECT_TRUE(e.sufficient()[v.sufficient].holds(present));
      }
      decided += v.truth != Truth::maybe;
    }
  }
  EXPECT_GT(decided, 10000);
}

// ---- the linear AND/OR graph ----

struct Loaded {
  Assembly assembly;
  ConnectionGraph graph;
};

Loaded load_file(const std::string& path) {
  Loaded l;
  l.assembly = load_assembly(path).assembly;
  l.graph = complete_assembly(l.assembly);
  return l;
}

bool connected_set(const ConnectionGraph& g, const PartSet& s) {
  std::vector<PartSet> nb(static_cast<std::size_t>(g.part_count), PartSet(g.part_count));
  for (const Link& l : g.links) {
    nb[l.a].insert(l.b);
    nb[l.b].insert(l.a);
  }
  const int first = s.first();
  if (first < 0) return false;
  PartSet seen(g.part_count);
  std::deque<int> queue{first};
  seen.insert(first);
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    nb[i].for_each([&](int j) {
      if (s.contains(j) && !seen.contains(j)) {
        seen.insert(j);
        queue.push_back(j);
      }
    });
  }
  return seen == s;
}

// The brute force: from the root, every node's parts whose rest is connected asked of a fresh
// SEPARABLE (one per run, no expressions), breadth first.
std::set<ArcKey> brute_linear(const Loaded& l, MotionModel motions) {
  PlanRequest rq;
  rq.separable.motions = motions;
  GeometricSeparability sep(l.assembly, l.graph, rq);
  const int n = l.graph.part_count;
  std::set<ArcKey> arcs;
  std::set<PartSet> seen{PartSet::all(n)};
  std::deque<PartSet> queue{PartSet::all(n)};
  while (!queue.empty()) {
    const PartSet node = queue.front();
    queue.pop_front();
    if (node.size() < 2) continue;
    for (const int p : node.members()) {
      PartSet rest = node;
      rest.erase(p);
      if (!connected_set(l.graph, rest)) continue;
      const PartSet single = PartSet::of(n, {p});
      if (!sep.test(single, rest).separable) continue;
      arcs.insert({node, single < rest ? single : rest});
      if (seen.insert(rest).second) queue.push_back(rest);
    }
  }
  return arcs;
}

std::string text_of(const PartSet& s) {
  std::string out = "{";
  s.for_each([&](int i) { out += (out.size() > 1 ? "," : "") + std::to_string(i); });
  return out + "}";
}

// A few arcs of each side of a difference, readably.
std::string difference(const std::set<ArcKey>& got, const std::set<ArcKey>& want) {
  std::string out;
  int shown = 0;
  for (const ArcKey& a : got)
    if (!want.count(a) && shown++ < 5) out += "\n  extra: " + text_of(a.first) + " " + text_of(a.second);
  shown = 0;
  for (const ArcKey& a : want)
    if (!got.count(a) && shown++ < 5)
      out += "\n  missing: " + text_of(a.first) + " " + text_of(a.second);
  return out;
}

struct Mode {
  PeKind pe;
  PeScope scope;
};
std::vector<Mode> all_modes() {
  std::vector<Mode> out{{PeKind::none, PeScope::global}};
  for (PeScope s : {PeScope::local, PeScope::global})
    for (PeKind k : {PeKind::simple, PeKind::contact, PeKind::descriptive}) out.push_back({k, s});
  return out;
}

PlanResult plan_linear(const Loaded& l, Mode m, MotionModel motions) {
  PlanRequest rq;
  rq.method = Method::linear;
  rq.linear = {m.pe, m.scope};
  rq.separable.motions = motions;
  return plan(l.assembly, l.graph, rq);
}

// Every mode against the brute force; returns the arcs.
std::set<ArcKey> expect_all_modes_equal(const Loaded& l, MotionModel motions,
                                        const std::string& what) {
  const std::set<ArcKey> want = brute_linear(l, motions);
  std::int64_t calls_none = -1;
  for (const Mode& m : all_modes()) {
    const PlanResult r = plan_linear(l, m, motions);
    const std::set<ArcKey> got = arc_keys(r.graph);
    EXPECT_TRUE(got == want) << what << ", " << to_string(motions) << ", pe " << to_string(m.pe)
                             << " " << to_string(m.scope) << ": " << got.size()
                             << " arcs, brute force " << want.size() << difference(got, want);
    const LinearStats& s = r.stats.expand.linear;
    EXPECT_EQ(s.geometric_calls + s.pe_hits, s.movable_calls) << what;
    if (m.pe == PeKind::none) calls_none = s.geometric_calls;
    else EXPECT_LE(s.geometric_calls, calls_none) << what << ": expressions cost calls";
  }
  return want;
}

class LinearExamples : public ::testing::TestWithParam<std::string> {};

// The examples whose linear graphs take seconds per mode (Release only), and whose full
// generate-and-test graph is not compared (the brute force is).
bool larger(const std::string& file) {
  return file.rfind("doorbell.", 0) == 0 || file.rfind("transmission-21", 0) == 0 ||
         file.rfind("model-engine-30", 0) == 0 || file.rfind("bearing", 0) == 0;
}

TEST_P(LinearExamples, EveryModeBuildsTheBruteForceGraph) {
  if (kReduced && larger(GetParam())) GTEST_SKIP() << "Release only: a larger linear graph";
  const Loaded l = load_file(std::string(GRASP_DATA_DIR "/assemblies/") + GetParam());
  const std::set<ArcKey> linear = expect_all_modes_equal(l, MotionModel::hybrid, GetParam());
  if (larger(GetParam())) return;
  // And it is the one-part part of the generate-and-test graph, reached from the root by
  // one-part arcs.
  PlanRequest rq;
  const PlanResult gt = plan(l.assembly, l.graph, rq);
  std::set<ArcKey> one_part;
  std::set<PartSet> reached{PartSet::all(l.graph.part_count)};
  const std::set<ArcKey> all = arc_keys(gt.graph);
  bool grew = true;  // (the set's order does not put parents first: repeat until nothing is new)
  while (grew) {
    grew = false;
    for (const auto& [node, side] : all) {
      if (!reached.count(node)) continue;
      PartSet other = node;
      other -= side;
      if (side.size() != 1 && other.size() != 1) continue;
      if (!one_part.insert({node, side}).second) continue;
      grew = true;
      for (const PartSet& child : {side, other})
        if (child.size() >= 2) reached.insert(child);
    }
  }
  EXPECT_EQ(one_part, linear);
}

// The sequences of a linear graph by brute force: every AND-tree walked as a chain of
// removals, each part's join step computed (the parts of the final subassembly — a pair, a unit
// or a single part — join first, together), and the two queries counted from those steps.
struct Enumerated {
  std::int64_t sequences = 0;
  std::map<std::pair<int, int>, std::int64_t> before;  // (p, q): sequences joining p before q
  std::map<int, std::int64_t> last;
};
void enumerate(const AndOrGraph& g, int node, std::vector<int>& removed, Enumerated& out,
               std::int64_t cap) {
  if (out.sequences > cap) return;
  const auto finish = [&](const PartSet& first_joined) {
    const int n = g.node(0).universe();
    std::vector<int> step(static_cast<std::size_t>(n), 0);
    first_joined.for_each([&](int i) { step[i] = 1; });
    for (std::size_t k = 0; k < removed.size(); ++k)
      step[removed[k]] = static_cast<int>(removed.size() - k) + 1;  // first removed joins last
    ++out.sequences;
    g.node(0).for_each([&](int p) {
      g.node(0).for_each([&](int q) {
        if (p != q && step[p] < step[q]) ++out.before[{p, q}];
      });
    });
    if (!removed.empty()) ++out.last[removed.front()];
  };
  if (g.is_leaf(node)) {
    finish(g.node(node));
    return;
  }
  for (const int a : g.arcs_of(node)) {
    const AndArc& arc = g.arc(a);
    const PartSet& m = g.node(arc.moving);
    const PartSet& s = g.node(arc.still);
    if (m.size() == 1 && s.size() == 1) {
      finish(g.node(node));
      continue;
    }
    const int single = m.size() == 1 ? arc.moving : arc.still;
    const int rest = single == arc.moving ? arc.still : arc.moving;
    removed.push_back(g.node(single).first());
    enumerate(g, rest, removed, out, cap);
    removed.pop_back();
  }
}

TEST_P(LinearExamples, TheGlobalExpressionsAloneRegenerateTheGraph) {
  if (kReduced && larger(GetParam())) GTEST_SKIP() << "Release only: a larger linear graph";
  const Loaded l = load_file(std::string(GRASP_DATA_DIR "/assemblies/") + GetParam());
  for (PeKind kind : {PeKind::contact, PeKind::descriptive}) {
    PlanRequest rq;
    rq.method = Method::linear;
    rq.linear = {kind, PeScope::global};
    PlanningContext ctx(l.assembly, l.graph, rq);
    LinearDecomposer d(ctx);
    GeometricSeparability sep(ctx);
    const PlanResult r = plan(ctx, d, sep);
    const std::string json = write_precedence_json(precedence_file(d, ctx, GetParam()));
    const PrecedenceFile f = parse_precedence_json(json, "round trip");
    std::int64_t evaluations = 0;
    const AndOrGraph g = regenerate_linear_graph(f, &evaluations);
    EXPECT_TRUE(arc_keys(g) == arc_keys(r.graph)) << GetParam() << difference(arc_keys(g), arc_keys(r.graph));
    EXPECT_EQ(g.tree_count_string(), r.graph.tree_count_string());
    EXPECT_EQ(g.node_count(), r.graph.node_count());
    // Written again, the same bytes (compared quietly: the texts are long).
    EXPECT_TRUE(write_precedence_json(f) == json) << GetParam() << ": the file reads back changed";
    if (kind != PeKind::descriptive || r.graph.tree_count() > 100000) continue;
    Enumerated e;
    std::vector<int> removed;
    enumerate(g, 0, removed, e, 100000);
    EXPECT_EQ(std::to_string(e.sequences), g.tree_count_string());
    const int n = l.graph.part_count;
    for (int p = 0; p < n; ++p) {
      EXPECT_EQ(sequences_adding_last(g, p).get_si(), e.last[p]) << GetParam() << " part " << p;
      for (int q = 0; q < n; ++q) {
        if (p == q) continue;
        EXPECT_EQ(sequences_adding_before(g, p, q).get_si(), (e.before[{p, q}]))
            << GetParam() << " parts " << p << ", " << q;
      }
    }
  }
}

TEST(PrecedenceFile, BadFilesNameTheProblem) {
  const auto message = [](const std::string& text) {
    try {
      (void)parse_precedence_json(text, "f.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{").find("not a precedence-expression file"), std::string::npos);
  EXPECT_NE(message(R"({"format": "other"})").find("expected \"format\""), std::string::npos);
  const std::string head =
      R"({"format": "grasp-precedence-expressions", "version": 1, "parts": ["a", "b"],)"
      R"( "neighbours": [[1], [0]], "expressions": )";
  EXPECT_NE(message(head + R"([{"part": 5, "movable": []}]})").find("expression 1: part index"),
            std::string::npos);
  EXPECT_NE(message(head + R"([{"part": 0, "movable": [{"none_of": [2], "all_of": [],)"
                           R"( "one_of": [], "motion": {"type": "unspecified"}}]}]})")
                .find("expression 1: part index out of range (2 parts)"),
            std::string::npos);
  // Simple expressions cannot decide a stuck part: regeneration says which.
  const PrecedenceFile f = parse_precedence_json(head + "[]}", "f.json");
  try {
    (void)regenerate_linear_graph(f);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("do not decide whether 'b' can be removed from {a, b}"),
              std::string::npos)
        << e.what();
  }
}

// Fig. 6.5(c): a board with N chips on it, every order valid. Board: the cells z = 0 of an
// (2N + 1) × 3 × 2 grid; chip i: the cell (2i + 1, 1, 1), apart from the others. The linear graph
// holds the board with every non-empty subset of chips: 2^N − 1 nodes with two parts or more.
// In a node of the board and k chips the board's rest is k unconnected chips (not asked unless
// k = 1, where the node is one split, asked once: the chip), so MOVABLE is asked k times.
// Without expressions: Σ_k k·C(N, k) = N·2^(N−1) geometric calls. With any kind and scope the
// N questions at the root find every chip free upwards, its only neighbour the board, which
// stays put (it is the largest part): those answers decide every later question, N calls in all.
TEST(LinearMethod, Figure65cBoardWithChips) {
  for (int chips = 2; chips <= (kReduced ? 5 : 8); ++chips) {
    test::VoxelAssembly v;
    v.dims = {2 * chips + 1, 3, 2};
    v.owner.assign(static_cast<std::size_t>(v.dims[0] * v.dims[1] * v.dims[2]), -1);
    for (int x = 0; x < v.dims[0]; ++x)
      for (int y = 0; y < 3; ++y) v.owner[v.index(x, y, 0)] = 0;
    for (int i = 0; i < chips; ++i) v.owner[v.index(2 * i + 1, 1, 1)] = i + 1;
    v.parts = chips + 1;
    const test::TempDir dir("grasp_linear_chips");
    const Loaded l = load_file(dir.file("board.obj", test::to_obj(v)));
    for (const Mode& m : all_modes()) {
      const PlanResult r = plan_linear(l, m, MotionModel::hybrid);
      const std::int64_t want = m.pe == PeKind::none ? chips * (std::int64_t{1} << (chips - 1))
                                                      : chips;
      EXPECT_EQ(r.stats.expand.linear.geometric_calls, want)
          << chips << " chips, pe " << to_string(m.pe) << " " << to_string(m.scope);
      EXPECT_EQ(r.graph.node_count(), (1 << chips) - 1 + chips + 1);  // + single chips, board
      // Every order of the chips: N! sequences (the last chip and the board join together).
      mpz_class orders = 1;
      for (int k = 2; k <= chips; ++k) orders *= k;
      EXPECT_EQ(r.graph.tree_count(), orders);
    }
  }
}

// Regression: with --graph one the search is depth first, so a node's DECOMPOSE is still running
// while its children are decomposed; the linear counters of the children were counted again in
// the parent's (the crate: 19 MOVABLE calls reported for 9 SEPARABLE calls). Each geometric call
// is one SEPARABLE call, and every MOVABLE call is decided by an expression or by the geometry.
TEST(LinearMethod, CountersAreNotDoubledByTheDepthFirstSearch) {
  for (const char* file : {"crate.grasp.json", "doorbell-17.grasp.json", "clevis.grasp.json"}) {
    const Loaded l = load_file(std::string(GRASP_DATA_DIR "/assemblies/") + file);
    for (const GraphMode g : {GraphMode::one, GraphMode::full}) {
      for (const Mode& m : all_modes()) {
        PlanRequest rq;
        rq.method = Method::linear;
        rq.linear = {m.pe, m.scope};
        rq.graph = g;
        const PlanResult r = plan(l.assembly, l.graph, rq);
        const LinearStats& s = r.stats.expand.linear;
        const std::string what = std::string(file) + ", graph " + std::string(to_string(g)) +
                                 ", pe " + std::string(to_string(m.pe)) + " " +
                                 std::string(to_string(m.scope));
        EXPECT_EQ(s.geometric_calls, r.stats.separable.calls) << what;
        EXPECT_EQ(s.geometric_calls + s.pe_hits, s.movable_calls) << what;
        EXPECT_EQ(static_cast<std::uint64_t>(s.movable_calls), r.stats.expand.candidates) << what;
      }
    }
  }
}

// Fig. 6.5(a): every part free in the whole product, one order stable. A column of N blocks
// b1 … bN (bottom to top), each a unit cell, with gravity along −z (--stable): every block can
// slide off sideways, but a subassembly stands only when each block rests on b1, the one on the
// lowest plane, through the blocks below it. The stable linear graph is the chain of columns
// T_k = {b1 … bk}: only the top block may leave (T_k without a lower block leaves the blocks
// above it unsupported, or holds no base part). N − 1 subassemblies of two parts or more, one
// sequence. The stability filter drops operations after MOVABLE has answered (as the thesis
// counts), so the calls are those of the nodes T_N … T_2, the two parts of T_2 asked once:
//   every split a candidate (--no-connected, the thesis' case): without expressions every block of
//   every T_k, Σ_{k=3}^{N} k + 1 = N(N + 1)/2 − 2 — O(N²); with any kind and scope, the N "free"
//   answers at the root decide every later question whose part keeps its neighbours; the new top
//   block of each T_k (k = N − 1 … 2) has lost the one above it and is asked again: N + N − 2
//   = 2N − 2 — O(N) (the thesis' N reuses an answer across a change of neighbours, which our
//   exact terms do not, docs/planning.md);
//   connected splits only (the default): b1 and bk are the candidates of T_k (k ≥ 3): 2(N − 2)
//   + 1 = 2N − 3 calls without expressions; with them, the root's two, then one new top block in
//   each T_k, b1's answer reused: 2 + (N − 3) + 1 = N.
TEST(LinearMethod, Figure65aAColumnOfFreeBlocksWithOneStableOrder) {
  for (int n = 3; n <= (kReduced ? 6 : 10); ++n) {
    test::VoxelAssembly v;
    v.dims = {1, 1, n};
    v.parts = n;
    for (int z = 0; z < n; ++z) v.owner.push_back(z);
    const test::TempDir dir("grasp_linear_column");
    const Loaded l = load_file(dir.file("column.obj", test::to_obj(v)));
    for (const bool connected : {false, true}) {
      for (const Mode& m : all_modes()) {
        PlanRequest rq;
        rq.method = Method::linear;
        rq.linear = {m.pe, m.scope};
        rq.decompose.connected = connected;
        rq.stability.on = true;
        const PlanResult r = plan(l.assembly, l.graph, rq);
        const bool none = m.pe == PeKind::none;
        const std::int64_t want = connected ? (none ? 2 * n - 3 : n)
                                            : (none ? n * (n + 1) / 2 - 2 : 2 * n - 2);
        EXPECT_EQ(r.stats.expand.linear.geometric_calls, want)
            << n << " blocks, connected " << connected << ", pe " << to_string(m.pe) << " "
            << to_string(m.scope);
        EXPECT_EQ(r.graph.tree_count(), 1) << n << " blocks: one stable order";
        EXPECT_EQ(r.graph.arc_count(), n - 1);
        ASSERT_EQ(r.sequence.size(), static_cast<std::size_t>(n - 1));
        for (int k = 0; k + 1 < n; ++k)  // disassembly: the top block first
          EXPECT_TRUE(r.sequence[static_cast<std::size_t>(k)].moving ==
                          PartSet::of(n, {n - 1 - k}) ||
                      (k + 2 == n && r.sequence[static_cast<std::size_t>(k)].moving ==
                                         PartSet::of(n, {0})))
              << "step " << k;
      }
      // Without the filter every block is free and, with every split a candidate, every order
      // is feasible: N! / 2 AND-trees (the last two blocks join in one operation).
      if (!connected) {
        PlanRequest rq;
        rq.method = Method::linear;
        rq.decompose.connected = false;
        const PlanResult r = plan(l.assembly, l.graph, rq);
        mpz_class orders = 1;
        for (int k = 3; k <= n; ++k) orders *= k;
        EXPECT_EQ(r.graph.tree_count(), orders) << n << " blocks without --stable";
      }
    }
  }
}

// Fig. 6.5(b): N − 1 plates stacked in a box, one part removable at a time. Box: a 3 × 3 × N cup
// (the base z = 0 and the ring of eight cells around the centre column above it); plate i
// (i = 1 … N − 1): the centre cell at height i, touching the walls and the plates i ± 1. Only
// the top plate can leave (upwards). As in the thesis the box cannot: here it is glued to plate
// 1 (a declared fixed pair, so {box, plate 1} is a unit that is never taken apart), which keeps
// it from sliding off the stack. Every plate touches the walls, so every part's rest is connected
// and MOVABLE is asked of every part of every node B_k = {box, plates 1 … k}, k = N − 1 … 2:
//   none, and simple of either scope (a movable part is the top plate, removed at once, so a
//   "movable" is never reused): Σ_{k=2}^{N−1} (k + 1) = N(N + 1)/2 − 3 calls — O(N²);
//   contact and descriptive of either scope: N calls at the root, then in each B_k one — the new
//   top plate, whose "blocked" named plate k + 1 (its one neighbour above, a facet group of its
//   own) — while the box and plate 1 stay decided by their fixed partner and the plates below by
//   neighbours still there: N + (N − 3) = 2N − 3 calls — O(N).
TEST(LinearMethod, Figure65bPlatesInABox) {
  for (int n = 4; n <= (kReduced ? 7 : 12); ++n) {
    test::VoxelAssembly v;
    v.dims = {3, 3, n};
    v.owner.assign(static_cast<std::size_t>(9 * n), 0);
    for (int z = 1; z < n; ++z) v.owner[v.index(1, 1, z)] = z;
    v.parts = n;
    const test::TempDir dir("grasp_linear_plates");
    Loaded l;
    l.assembly = load_assembly(dir.file("box.obj", test::to_obj(v))).assembly;
    l.assembly.fixed.push_back({0, 1, FixedKind::glued});
    l.graph = complete_assembly(l.assembly);
    for (const Mode& m : all_modes()) {
      const PlanResult r = plan_linear(l, m, MotionModel::hybrid);
      const bool reuses = m.pe == PeKind::contact || m.pe == PeKind::descriptive;
      const std::int64_t want = reuses ? 2 * n - 3 : n * (n + 1) / 2 - 3;
      EXPECT_EQ(r.stats.expand.linear.geometric_calls, want)
          << n << " parts, pe " << to_string(m.pe) << " " << to_string(m.scope);
      EXPECT_EQ(r.graph.tree_count(), 1) << "one sequence";
      EXPECT_EQ(r.graph.arc_count(), n - 2);
    }
  }
}

// Path-planner answers that name constraining parts become precedence expressions (thesis
// §6.3.2, Table 6.6). The product: k balls, each in a closed cavity of a box made of two halves —
// the lower half H1 holds the ball (floor and walls), the upper half H2 is the ceiling, one cell
// above the ball — and m chips on the lid. A ball is locally free (upwards) and every motion
// SEPARABLE tries hits the box: PATH-PLAN is asked, and the truth is that it cannot leave while
// both halves are there. Chips come off first in any order (2^m subsets), then H2, then the
// balls. A planner that answers only "no" is asked about every ball in each of the 2^m
// subassemblies holding both halves — k·2^m questions — without precedence expressions; one that
// names {H1, H2} is asked once per ball — k — whatever the expressions, the answer's
// expression (or SEPARABLE's own memo of Constrained answers) deciding the other subassemblies.
// With a plain "no", global expressions can only reuse it in larger subassemblies (the superset
// rule): between the two.
class CageOracle final : public PathPlanner {
 public:
  CageOracle(int h1, int h2, bool name_parts) : h1_(h1), h2_(h2), name_(name_parts) {}
  [[nodiscard]] std::string_view name() const override { return "cage oracle"; }
  PathResult query(const PathQuery& q) override {
    ++queries;
    PathResult r;
    const bool first_alone = q.first.size() == 1;
    const PartSet& other = first_alone ? q.second : q.first;
    if ((q.first.size() == 1 || q.second.size() == 1) && other.contains(h1_) &&
        other.contains(h2_)) {
      if (!name_) {
        r.answer = PathAnswer::not_movable;
        return r;
      }
      r.answer = PathAnswer::constrained;
      PartSet halves = PartSet::of(other.universe(), {h1_, h2_});
      r.constrained_first = first_alone ? q.first : halves;
      r.constrained_second = first_alone ? halves : q.second;
      return r;
    }
    ++unexpected;
    return r;  // not known
  }
  int queries = 0, unexpected = 0;

 private:
  int h1_, h2_;
  bool name_;
};

TEST(LinearMethod, ConstrainingAnswersBecomeExpressions) {
  for (const auto& [balls, chips] : {std::pair{1, 2}, std::pair{2, 3}, std::pair{3, 4}}) {
    const int width = 2 * std::max(balls, chips) + 1;
    test::VoxelAssembly v;
    v.dims = {width, 3, 5};
    v.owner.assign(static_cast<std::size_t>(width * 3 * 5), -1);
    const int h1 = 0, h2 = 1;
    for (int x = 0; x < width; ++x)
      for (int y = 0; y < 3; ++y) {
        for (int z = 0; z < 3; ++z) v.owner[v.index(x, y, z)] = h1;
        v.owner[v.index(x, y, 3)] = h2;
      }
    for (int i = 0; i < balls; ++i) {
      v.owner[v.index(2 * i + 1, 1, 1)] = 2 + i;  // the ball
      v.owner[v.index(2 * i + 1, 1, 2)] = -1;     // the space above it
    }
    for (int j = 0; j < chips; ++j) v.owner[v.index(2 * j + 1, 1, 4)] = 2 + balls + j;
    v.parts = 2 + balls + chips;
    const test::TempDir dir("grasp_linear_cage");
    const Loaded l = load_file(dir.file("cage.obj", test::to_obj(v)));
    const std::int64_t plain = static_cast<std::int64_t>(balls) << chips;
    std::string graph;
    for (const bool name_parts : {false, true}) {
      for (const Mode& m : all_modes()) {
        CageOracle oracle(h1, h2, name_parts);
        PlanRequest rq;
        rq.method = Method::linear;
        rq.linear = {m.pe, m.scope};
        rq.path_planner = &oracle;
        const PlanResult r = plan(l.assembly, l.graph, rq);
        const std::string what = std::to_string(balls) + " balls, " + std::to_string(chips) +
                                 " chips, pe " + std::string(to_string(m.pe)) + " " +
                                 std::string(to_string(m.scope)) +
                                 (name_parts ? ", naming" : ", yes/no");
        EXPECT_EQ(oracle.unexpected, 0) << what;
        EXPECT_EQ(r.stats.separable.path_queries, oracle.queries) << what;
        if (name_parts) {
          EXPECT_EQ(oracle.queries, balls) << what;
        } else if (m.pe == PeKind::none || m.scope == PeScope::local) {
          EXPECT_EQ(oracle.queries, plain) << what;
        } else {
          EXPECT_LE(oracle.queries, plain) << what;
          EXPECT_GE(oracle.queries, balls) << what;
        }
        // The same graph whatever the answers' form and the expressions.
        std::string key;
        for (const ArcKey& a : arc_keys(r.graph)) key += text_of(a.first) + text_of(a.second);
        if (graph.empty()) graph = key;
        EXPECT_TRUE(key == graph) << what;
      }
    }
  }
}

// The two examples whose full linear graphs are too large for a test (the friction tester's
// passes 1.3 million nodes in a minute; the 42-part engine's 573 236 nodes take 10-25 s and 2 GB
// per mode): EXPAND's depth-first order is deterministic, so modes that decide every question
// alike build the same first nodes. Each run is stopped after the same number of subassemblies
// expanded (the progress report sets the cancel token), and the partial graphs must be equal,
// arc for arc, to that of no expressions (every question asked of SEPARABLE). 20 000
// subassemblies each: about 7 s in all.
TEST(LinearMethod, TheLargestExamplesAgreeOnTheirFirstNodesInEveryMode) {
  if (kReduced) GTEST_SKIP() << "Release only: two large products";
  for (const char* file : {"friction-tester.grasp.json", "model-engine-42.grasp.json"}) {
    const Loaded l = load_file(std::string(GRASP_DATA_DIR "/assemblies/") + file);
    std::set<ArcKey> none;
    for (const Mode& m : all_modes()) {
      std::atomic<bool> cancel{false};
      PlanRequest rq;
      rq.method = Method::linear;
      rq.linear = {m.pe, m.scope};
      rq.interrupt.cancel = &cancel;
      rq.progress = [&cancel](const PlanProgress& p) {
        if (p.nodes_expanded >= 20000) cancel.store(true);
      };
      const PlanResult r = plan(l.assembly, l.graph, rq);
      EXPECT_EQ(r.status, ExpandStatus::interrupted) << file;
      EXPECT_EQ(r.stats.expand.nodes_expanded, 20000) << file << ", pe " << to_string(m.pe) << " "
                                                     << to_string(m.scope);
      const std::set<ArcKey> got = arc_keys(r.graph);
      if (m.pe == PeKind::none) {
        none = got;
        EXPECT_GT(none.size(), 10000U) << file;
      }
      EXPECT_TRUE(got == none) << file << ", pe " << to_string(m.pe) << " " << to_string(m.scope)
                               << ": " << got.size() << " arcs, none " << none.size()
                               << difference(got, none);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, LinearExamples,
                         ::testing::Values("simple.grasp.json", "blocks.obj", "crate.grasp.json",
                                           "clevis.grasp.json", "transmission-11.grasp.json",
                                           "model-engine-12.grasp.json", "doorbell-17.grasp.json",
                                           "bearing.grasp.json", "bearing-angular.grasp.json",
                                           "doorbell.grasp.json", "transmission-21.grasp.json",
                                           "model-engine-30.grasp.json"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(LinearMethod, EveryModeBuildsTheBruteForceGraphOnRandomVoxelAssemblies) {
  const int cases = kReduced ? 20 : 100;
  std::size_t arcs = 0;
  for (int c = 0; c < cases; ++c) {
    const std::array<int, 3> dims{3, 3, 2 + c % 3};
    const test::VoxelAssembly v =
        test::random_voxel_partition(static_cast<std::uint64_t>(7100 + c), dims, 3 + c % 6, 0.8);
    const test::TempDir dir("grasp_linear");
    const Loaded l = load_file(dir.file("v.obj", test::to_obj(v)));
    for (MotionModel m : {MotionModel::translations, MotionModel::hybrid})
      arcs += expect_all_modes_equal(l, m, "voxel case " + std::to_string(c)).size();
  }
  EXPECT_GT(arcs, static_cast<std::size_t>(cases) * 4);
}

}  // namespace
}  // namespace grasp
