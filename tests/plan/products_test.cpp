// The hand-verified facts of the example products in data/assemblies (README.md): the electric
// bell (thesis App. B.2), the friction tester (after the skin machine, App. B.3), the model
// engine (Enya 09-IV, App. B.4) and the transmission (De Fazio & Whitney, App. B.1).
//
// Each fact was worked out by the modeller from the geometry (the derivation is in each test's
// comment) and checked on the full AND/OR graph of a sub-assembly of at most 12 parts (or
// units): keep the named parts in file order and all thread declarations (those of absent parts
// are simply unused). A "cannot" fact found in a sub-assembly that holds every part touching or
// blocking the motion also holds in the whole product: more parts on the still side can only
// block more (§3.2: a part's freedom only shrinks as contacts are added). Where the friction
// tester's reports fused parts into one rigid "frame" by CSG union, these tests glue the same
// parts by declared fixed pairs instead, which makes them one unit of the graph (App. A.1).
//
// Counts of nodes, arcs and trees are regression numbers of the same runs (they were counted,
// not derived); the facts themselves are independent of the planner's tie-breaking.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/geom/types.h"
#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "grasp/plan/partitionings.h"
#include "grasp/plan/planner.h"

namespace grasp {
namespace {

using Names = std::vector<std::string>;

// The sanitizer (Debug) build runs ~50× slower: it keeps the battery order, the carriage's
// prismatic guide and the head bolts and skips the rest (every transmission test takes ~60 s
// there).
#ifndef NDEBUG
#define SKIP_IN_SANITIZER_BUILD() GTEST_SKIP() << "too slow for the sanitizer build"
#else
#define SKIP_IN_SANITIZER_BUILD() static_cast<void>(0)
#endif

const Assembly& product(const std::string& file) {
  static std::map<std::string, Assembly> cache;
  auto it = cache.find(file);
  if (it == cache.end())
    it = cache.emplace(file, load_assembly(GRASP_DATA_DIR "/assemblies/" + file).assembly).first;
  return it->second;
}

// The sub-assembly of the named parts, in file order, with all thread declarations and the
// fixed pairs among kept parts (remapped). Every name must exist.
Assembly keep(const Assembly& a, const Names& names) {
  for (const std::string& n : names)
    if (a.find_part(n) < 0) throw Error("no part '" + n + "' in " + a.name);
  Assembly s;
  s.name = a.name + "-sub";
  s.source = a.source;
  s.threads = a.threads;
  std::vector<int> index(a.parts.size(), -1);
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    if (std::find(names.begin(), names.end(), a.parts[i].name) == names.end()) continue;
    index[i] = static_cast<int>(s.parts.size());
    s.parts.push_back(a.parts[i]);
  }
  for (const FixedPair& f : a.fixed)
    if (index[f.a] >= 0 && index[f.b] >= 0) s.fixed.push_back({index[f.a], index[f.b], f.kind});
  return s;
}

// Glues the named parts into one unit (a chain of fixed pairs): the stand-in for the reports'
// CSG-fused "frame".
void glue(Assembly& a, const Names& names) {
  for (std::size_t i = 1; i < names.size(); ++i)
    a.fixed.push_back({a.find_part(names[0]), a.find_part(names[i]), FixedKind::glued});
}

struct Planned {
  Assembly a;
  PlanResult r;

  [[nodiscard]] int id(const std::string& n) const {
    const int i = a.find_part(n);
    if (i < 0) throw Error("no part '" + n + "'");
    return i;
  }
  [[nodiscard]] PartSet set(const Names& names) const {
    PartSet s(static_cast<int>(a.parts.size()));
    for (const std::string& n : names) s.insert(id(n));
    return s;
  }
  [[nodiscard]] const AndOrGraph& g() const { return r.graph; }
  [[nodiscard]] const PartSet& moving(int arc) const { return g().node(g().arc(arc).moving); }
  [[nodiscard]] const PartSet& still(int arc) const { return g().node(g().arc(arc).still); }
  [[nodiscard]] const Motion& motion(int arc) const { return g().arc(arc).motion; }
  [[nodiscard]] bool in_moving(int arc, const std::string& n) const {
    return moving(arc).contains(id(n));
  }
  [[nodiscard]] bool in_still(int arc, const std::string& n) const {
    return still(arc).contains(id(n));
  }
  [[nodiscard]] bool in_parent(int arc, const std::string& n) const {
    return in_moving(arc, n) || in_still(arc, n);
  }
  // x and y on opposite sides of the arc.
  [[nodiscard]] bool separates(int arc, const std::string& x, const std::string& y) const {
    return (in_moving(arc, x) && in_still(arc, y)) || (in_moving(arc, y) && in_still(arc, x));
  }
  // Both in the parent, on the same side.
  [[nodiscard]] bool together(int arc, const std::string& x, const std::string& y) const {
    return (in_moving(arc, x) && in_moving(arc, y)) || (in_still(arc, x) && in_still(arc, y));
  }
  [[nodiscard]] int count(const std::function<bool(int)>& pred) const {
    int n = 0;
    for (int i = 0; i < g().arc_count(); ++i) n += pred(i) ? 1 : 0;
    return n;
  }
  // Arcs moving `mover` while every part of `stay` is on the still side (the reports' "never").
  [[nodiscard]] int moves_while(const std::string& mover, const Names& stay) const {
    return count([&](int i) {
      return in_moving(i, mover) &&
             std::all_of(stay.begin(), stay.end(),
                         [&](const std::string& s) { return in_still(i, s); });
    });
  }
  [[nodiscard]] int moves(const std::string& mover) const { return moves_while(mover, {}); }
  // The moving sides of the root's arcs, as name lists.
  [[nodiscard]] std::set<Names> root_moves() const {
    std::set<Names> out;
    for (int i : g().arcs_of(0)) out.insert(names(moving(i)));
    return out;
  }
  [[nodiscard]] Names names(const PartSet& s) const {
    Names out;
    for (int i : s.members()) out.push_back(a.parts[i].name);
    return out;
  }
  [[nodiscard]] std::string counts() const {
    return std::to_string(g().node_count()) + " nodes, " + std::to_string(g().arc_count()) +
           " arcs, " + g().tree_count_string() + " trees";
  }
};

Planned plan_of(Assembly a, GraphMode mode = GraphMode::full,
                MotionModel motions = MotionModel::hybrid) {
  const ConnectionGraph cg = complete_assembly(a);
  PlanRequest o;
  o.graph = mode;
  o.separable.motions = motions;
  PlanResult r = plan(a, cg, o);
  return {std::move(a), std::move(r)};
}

bool along(const Motion& m, const Vec3& d) {
  return m.type == MotionType::translation && (m.direction - d.normalized()).norm() < 1e-6;
}
bool twist_about(const Motion& m, const Vec3& axis) {
  return m.type == MotionType::twist && (m.axis - axis.normalized()).norm() < 1e-6;
}

// ---------------------------------------------------------------------------------------------
// doorbell.grasp.json (22 parts) and doorbell-17.grasp.json (17 parts)

// The battery sits in an open-topped case touching its four walls (±x, ±y) and the floor (+z
// normal), so it can leave only upward; the case screw's head is flush with the case floor
// under the battery (it can turn out only once the battery is gone) and the case sits in a
// pocket of the base, so it lifts off only after its screw: exactly one order, three arcs.
TEST(ProductsTest, DoorbellBatteryComesOutInOneOrder) {
  const Planned p = plan_of(keep(product("doorbell.grasp.json"),
                                 {"base plate", "battery case", "case screw", "battery"}));
  EXPECT_EQ(p.counts(), "7 nodes, 3 arcs, 1 trees");
  std::set<std::string> arcs;
  for (int i = 0; i < p.g().arc_count(); ++i) {
    const Names m = p.names(p.moving(i));
    ASSERT_EQ(m.size(), 1U);
    if (m[0] == "battery") {
      EXPECT_EQ(p.still(i), p.set({"base plate", "battery case", "case screw"}));
      EXPECT_TRUE(along(p.motion(i), {0, 0, 1}));
    } else if (m[0] == "case screw") {
      EXPECT_EQ(p.still(i), p.set({"base plate", "battery case"}));
      EXPECT_EQ(p.motion(i).type, MotionType::twist);
    } else {
      EXPECT_EQ(m[0], "battery case");
      EXPECT_EQ(p.still(i), p.set({"base plate"}));
      EXPECT_TRUE(along(p.motion(i), {0, 0, 1}));
    }
    arcs.insert(m[0]);
  }
  EXPECT_EQ(arcs, (std::set<std::string>{"battery", "case screw", "battery case"}));
}

// The gong post's arm runs under the gong's rim, so the post never unscrews from the base with
// the gong left behind; the post and the gong unscrew together only once the hammer is gone
// (the gong's sweep about the post axis hits the hammer head, 1.2 mm away). The gong leaves the
// post straight up once the nut is off, or with its nut by the nut's twist. The armature
// spinning on its spring screw would carry the hammer head into the gong, and the armature
// cannot leave with the screw in the bracket. The bracket sits in a pocket (no spin) and needs
// its screw out.
TEST(ProductsTest, DoorbellGongArmatureAndBracket) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p =
      plan_of(keep(product("doorbell.grasp.json"),
                   {"base plate", "armature bracket", "bracket screw", "armature spring",
                    "armature", "spring screw", "hammer", "gong post", "gong", "gong nut"}));
  EXPECT_EQ(p.counts(), "74 nodes, 212 arcs, 5698 trees");
  auto post_off = [&](int i) { return p.separates(i, "gong post", "base plate"); };
  EXPECT_EQ(p.count([&](int i) { return post_off(i) && p.in_still(i, "gong"); }), 0);
  EXPECT_EQ(p.count([&](int i) {
    return post_off(i) && p.in_moving(i, "gong") && p.in_still(i, "hammer");
  }),
            0);
  EXPECT_EQ(p.count([&](int i) { return post_off(i) && p.in_moving(i, "gong"); }), 10);
  // The gong's removals from the post.
  std::set<std::pair<Names, MotionType>> gong_off;
  for (int i = 0; i < p.g().arc_count(); ++i) {
    if (!p.separates(i, "gong", "gong post")) continue;
    if (p.in_still(i, "gong nut") && p.in_still(i, "gong post") && p.in_moving(i, "gong"))
      ADD_FAILURE() << "gong leaves with its nut staying on the post";
    if (p.in_still(i, "gong post")) {
      gong_off.insert({p.names(p.moving(i)), p.motion(i).type});
      if (p.motion(i).type == MotionType::translation) {
        EXPECT_TRUE(along(p.motion(i), {0, 0, 1}));
      }
    }
  }
  EXPECT_EQ(gong_off,
            (std::set<std::pair<Names, MotionType>>{{{"gong"}, MotionType::translation},
                                                    {{"gong", "gong nut"}, MotionType::twist}}));
  // The armature with its spring screw off the bracket.
  auto arm_off = [&](int i) {
    return p.separates(i, "armature", "armature spring") && p.in_moving(i, "spring screw") &&
           p.in_still(i, "armature bracket");
  };
  EXPECT_EQ(p.count([&](int i) { return arm_off(i) && p.in_still(i, "gong"); }), 0);
  EXPECT_EQ(p.count([&](int i) { return arm_off(i) && !p.in_still(i, "gong"); }), 10);
  EXPECT_EQ(p.count([&](int i) {
    return p.separates(i, "armature", "armature bracket") && p.in_still(i, "spring screw");
  }),
            0);
  // The bracket needs its screw out, and cannot spin out with it.
  EXPECT_EQ(p.count([&](int i) {
    return p.separates(i, "armature bracket", "base plate") && p.in_still(i, "bracket screw");
  }),
            0);
  EXPECT_EQ(p.count([&](int i) {
    return p.separates(i, "armature bracket", "base plate") && p.in_moving(i, "bracket screw");
  }),
            0);
}

// The pole caps are 1 mm under the armature, so a core (screwed into the base through its
// bobbin and the yoke) cannot unscrew while the armature is there; the yoke is pinned by the
// core shanks; a bobbin leaves the yoke only with its core or after it.
TEST(ProductsTest, DoorbellCoresNeedTheArmatureOff) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p =
      plan_of(keep(product("doorbell.grasp.json"),
                   {"base plate", "yoke", "bobbin 1", "bobbin 2", "core 1", "core 2",
                    "armature bracket", "armature spring", "armature", "spring screw", "hammer"}));
  EXPECT_EQ(p.counts(), "63 nodes, 150 arcs, 5760 trees");
  for (const auto& [core_name, bobbin_name, all] :
       {std::tuple{"core 1", "bobbin 1", 22}, std::tuple{"core 2", "bobbin 2", 20}}) {
    // (named copies: a lambda may not capture a structured binding before C++20's P1091 in Clang)
    const char* const core = core_name;
    const char* const bobbin = bobbin_name;
    auto off = [&](int i) { return p.separates(i, core, "base plate"); };
    EXPECT_EQ(p.count([&](int i) { return off(i) && p.in_still(i, "armature"); }), 0) << core;
    EXPECT_EQ(p.count(off), all) << core;
    // (side-based: the yoke may be the side that moves, away from a bobbin with its core)
    EXPECT_EQ(p.count([&](int i) {
      return p.separates(i, bobbin, "yoke") && p.together(i, core, "yoke");
    }),
              0)
        << bobbin;
  }
  EXPECT_EQ(p.count([&](int i) {
    return p.separates(i, "yoke", "base plate") &&
           (p.in_still(i, "core 1") || p.in_still(i, "core 2"));
  }),
            0);
}

// The whole bell, one tree: 21 operations; the bracket screw comes out first, then the whole
// armature unit (bracket, spring, armature, spring screw, hammer) lifts off its pocket.
TEST(ProductsTest, DoorbellPlansTwentyOneSteps) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p = plan_of(product("doorbell.grasp.json"), GraphMode::one);
  ASSERT_EQ(p.r.status, ExpandStatus::complete) << p.r.reason;
  EXPECT_EQ(p.counts(), "43 nodes, 21 arcs, 1 trees");
  ASSERT_EQ(p.r.sequence.size(), 21U);
  EXPECT_EQ(p.names(p.r.sequence[0].moving), Names{"bracket screw"});
  EXPECT_EQ(p.r.sequence[0].motion.type, MotionType::twist);
  EXPECT_EQ(p.names(p.r.sequence[1].moving),
            (Names{"armature bracket", "armature spring", "armature", "spring screw", "hammer"}));
  EXPECT_TRUE(along(p.r.sequence[1].motion, {0, 0, 1}));
}

// Every fastener is threaded and sits on a blind hole's bottom or clamps, so with translations
// only nothing screwed can come out: no sequence (on both bells).
TEST(ProductsTest, DoorbellsNeedTwists) {
  SKIP_IN_SANITIZER_BUILD();
  for (const char* file : {"doorbell.grasp.json", "doorbell-17.grasp.json"}) {
    const Planned p = plan_of(product(file), GraphMode::one, MotionModel::translations);
    EXPECT_EQ(p.r.status, ExpandStatus::no_sequence) << file;
    EXPECT_EQ(p.g().tree_count_string(), "0") << file;
    if (std::string(file) == "doorbell-17.grasp.json") {
      EXPECT_NE(p.r.reason.find("armature bracket, armature, armature screw and hammer"),
                std::string::npos)
          << p.r.reason;
    }
  }
}

// The 17-part bell (no spring, bracket screw, case screw or terminal nuts): 16 steps; the same
// gong, armature and core facts; the battery leaves its case only upward, or the case lifts off
// with it (the pocket stops the case spinning, and nothing screws it down).
TEST(ProductsTest, Doorbell17Facts) {
  SKIP_IN_SANITIZER_BUILD();
  const Assembly& bell = product("doorbell-17.grasp.json");
  {
    const Planned p = plan_of(bell, GraphMode::one);
    ASSERT_EQ(p.r.status, ExpandStatus::complete) << p.r.reason;
    EXPECT_EQ(p.counts(), "33 nodes, 16 arcs, 1 trees");
    EXPECT_EQ(p.r.sequence.size(), 16U);
  }
  {
    const Planned p =
        plan_of(keep(bell, {"base plate", "armature bracket", "armature", "armature screw",
                            "hammer", "gong post", "gong", "gong nut"}));
    EXPECT_EQ(p.count([&](int i) {
      return p.separates(i, "gong post", "base plate") && p.in_moving(i, "gong") &&
             p.in_still(i, "hammer");
    }),
              0);
    EXPECT_EQ(p.count([&](int i) {
      return p.separates(i, "gong post", "base plate") && p.in_still(i, "gong");
    }),
              0);
    auto arm_off = [&](int i) {
      return p.separates(i, "armature", "armature bracket") && p.in_moving(i, "armature screw");
    };
    EXPECT_EQ(p.count([&](int i) { return arm_off(i) && p.in_still(i, "gong"); }), 0);
    EXPECT_EQ(p.count([&](int i) { return arm_off(i) && !p.in_still(i, "gong"); }), 6);
  }
  {
    const Planned p =
        plan_of(keep(bell, {"base plate", "yoke", "bobbin 1", "bobbin 2", "core 1", "core 2",
                            "armature bracket", "armature", "armature screw", "hammer"}));
    for (const char* core : {"core 1", "core 2"})
      EXPECT_EQ(p.count([&](int i) {
        return p.separates(i, core, "base plate") && p.in_still(i, "armature");
      }),
                0)
          << core;
    EXPECT_EQ(p.count([&](int i) {
      return p.separates(i, "yoke", "base plate") &&
             (p.in_still(i, "core 1") || p.in_still(i, "core 2"));
    }),
              0);
  }
  {
    const Planned p = plan_of(keep(bell, {"base plate", "battery case", "battery"}));
    EXPECT_EQ(p.counts(), "6 nodes, 4 arcs, 2 trees");
    // The battery, relative to its case, goes up (+z) in every arc that parts them (the side
    // that moves is the one without the larger part: here the hollow case may be the one).
    int parted = 0;
    for (int i = 0; i < p.g().arc_count(); ++i) {
      if (!p.separates(i, "battery", "battery case")) continue;
      ++parted;
      ASSERT_EQ(p.motion(i).type, MotionType::translation);
      const Vec3 d = p.in_moving(i, "battery") ? p.motion(i).direction : -p.motion(i).direction;
      EXPECT_LT((d - Vec3(0, 0, 1)).norm(), 1e-6) << d.transpose();
    }
    EXPECT_GT(parted, 0);
    // The other arcs part the case from the base: alone, or with the battery in it.
    int with_battery = 0;
    for (int i = 0; i < p.g().arc_count(); ++i) {
      if (p.separates(i, "battery", "battery case")) continue;
      EXPECT_TRUE(p.separates(i, "battery case", "base plate"));
      with_battery += p.together(i, "battery", "battery case") ? 1 : 0;
    }
    EXPECT_EQ(with_battery, 1);
  }
}

// ---------------------------------------------------------------------------------------------
// friction-tester.grasp.json (36 parts: 12 main parts and 24 M6 screws)

const Names kFrictionMain = {"base plate",         "front rail",      "rear rail",
                             "carriage",           "sample plate",    "clamp plate",
                             "load arm",           "bearing block 1", "bearing block 2",
                             "force sensor block", "end plate",       "motor mount plate"};

Assembly friction_with_frame(const Names& loose, const Names& frame) {
  Names all = frame;
  all.insert(all.end(), loose.begin(), loose.end());
  Assembly a = keep(product("friction-tester.grasp.json"), all);
  glue(a, frame);
  return a;
}

Names numbered(const std::string& stem, std::initializer_list<int> ks) {
  Names out;
  for (int k : ks) out.push_back(stem + " " + std::to_string(k));
  return out;
}

// Every screw can come out first, in any order: with the 12 main parts glued into one frame
// (every non-screw obstacle present) and a group of screws, each screw unscrews along its own
// axis from every subset, so the full graph of k screws is the Boolean lattice of the group,
// counted by hand: the frame with any subset of the screws (2^k nodes) plus the k single
// screws; k·2^(k−1) arcs (one per screw per subset holding it); k! trees (k = 11: 2059 nodes,
// 11264 arcs, 39916800 trees; k = 10: 1034, 5120, 3628800).
// The groups cover all 24 screws (g4 takes one of every kind); screws of different groups are
// far apart (their swept paths along their own axes meet nothing but their own holes).
TEST(ProductsTest, FrictionTesterEveryScrewComesOutFirstInAnyOrder) {
  SKIP_IN_SANITIZER_BUILD();
  struct Group {
    Names screws;
    const char* counts;
  };
  std::vector<Group> groups = {
      {{"end plate screw 1", "end plate screw 2", "end plate screw 3", "end plate screw 4",
        "sensor screw 1", "sensor screw 2", "front rail screw 3", "front rail screw 4",
        "rear rail screw 4", "bearing block 2 screw 1", "bearing block 2 screw 2"},
       "2059 nodes, 11264 arcs, 39916800 trees"},
      {{"motor mount screw 1", "motor mount screw 2", "front rail screw 1", "front rail screw 2",
        "rear rail screw 1", "rear rail screw 2", "rear rail screw 3", "clamp screw 1",
        "clamp screw 2", "clamp screw 3", "clamp screw 4"},
       "2059 nodes, 11264 arcs, 39916800 trees"},
      {{"bearing block 1 screw 1", "bearing block 1 screw 2", "bearing block 2 screw 1",
        "bearing block 2 screw 2", "front rail screw 2", "front rail screw 3", "rear rail screw 2",
        "rear rail screw 3", "clamp screw 3", "clamp screw 4"},
       "1034 nodes, 5120 arcs, 3628800 trees"},
      {{"front rail screw 1", "rear rail screw 4", "bearing block 1 screw 1",
        "bearing block 2 screw 2", "clamp screw 1", "clamp screw 4", "end plate screw 1",
        "end plate screw 4", "sensor screw 2", "motor mount screw 1", "motor mount screw 2"},
       "2059 nodes, 11264 arcs, 39916800 trees"},
  };
#ifndef NDEBUG
  // Sanitizer builds: only the 10-screw group (the 11-screw ones take 4× longer each).
  groups.erase(groups.begin(), groups.begin() + 2);
  groups.pop_back();
#endif
  std::set<std::string> covered;
  for (const Group& grp : groups) {
    const Planned p = plan_of(friction_with_frame(grp.screws, kFrictionMain));
    EXPECT_EQ(p.counts(), grp.counts);
    // Every arc takes one screw out of the frame by a twist about its axis.
    for (int i = 0; i < p.g().arc_count(); ++i) {
      const Names m = p.names(p.moving(i));
      ASSERT_EQ(m.size(), 1U);
      EXPECT_NE(std::find(grp.screws.begin(), grp.screws.end(), m[0]), grp.screws.end());
      EXPECT_EQ(p.motion(i).type, MotionType::twist) << m[0];
    }
    // At the root, every screw of the group comes out first.
    std::set<Names> expected;
    for (const std::string& s : grp.screws) expected.insert({s});
    EXPECT_EQ(p.root_moves(), expected);
    covered.insert(grp.screws.begin(), grp.screws.end());
  }
#ifdef NDEBUG
  EXPECT_EQ(covered.size(), 24U);
#endif
}

// Without the screws nothing holds: the 12 main parts come apart, the end plate first along +x,
// the motor mount plate along −x, the load arm with its bearing blocks straight up.
TEST(ProductsTest, FrictionTesterWithoutScrewsNothingHolds) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p = plan_of(keep(product("friction-tester.grasp.json"), kFrictionMain));
  EXPECT_EQ(p.counts(), "239 nodes, 1175 arcs, 104648 trees");
  bool end = false, motor = false, arm = false;
  for (int i : p.g().arcs_of(0)) {
    const Names m = p.names(p.moving(i));
    end |= m == Names{"end plate"} && along(p.motion(i), {1, 0, 0});
    motor |= m == Names{"motor mount plate"} && along(p.motion(i), {-1, 0, 0});
    arm |= m == Names{"load arm", "bearing block 1", "bearing block 2"} &&
           along(p.motion(i), {0, 0, 1});
  }
  EXPECT_TRUE(end);
  EXPECT_TRUE(motor);
  EXPECT_TRUE(arm);
}

// The carriage's T-slots hold it on the rails in every direction but ±x (the guide is
// over-constrained: top, sides and underside of the flange, sides of the stem), and the end
// plate (+x) and the motor mount plate (−x) close both ends: with the rails glued to the base,
// only the two plates come off first; without the end plate the carriage leaves along +x,
// without the motor mount plate along −x, and along nothing else.
TEST(ProductsTest, FrictionTesterCarriageIsPrismaticAlongX) {
  const Planned p = plan_of(friction_with_frame({"carriage", "end plate", "motor mount plate"},
                                                {"base plate", "front rail", "rear rail"}));
  EXPECT_EQ(p.counts(), "10 nodes, 9 arcs, 4 trees");
  EXPECT_EQ(p.root_moves(), (std::set<Names>{{"end plate"}, {"motor mount plate"}}));
  int plus = 0, minus = 0;
  for (int i = 0; i < p.g().arc_count(); ++i) {
    if (!p.separates(i, "carriage", "base plate")) continue;
    // Direction of the carriage relative to the frame.
    Vec3 d = p.motion(i).direction;
    if (p.in_still(i, "carriage")) d = -d;
    ASSERT_EQ(p.motion(i).type, MotionType::translation);
    if ((d - Vec3(1, 0, 0)).norm() < 1e-6) {
      ++plus;
      EXPECT_FALSE(p.together(i, "end plate", "base plate"));
    } else {
      EXPECT_LT((d - Vec3(-1, 0, 0)).norm(), 1e-6) << d.transpose();
      ++minus;
      EXPECT_FALSE(p.together(i, "motor mount plate", "base plate"));
    }
  }
  EXPECT_GT(plus, 0);
  EXPECT_GT(minus, 0);
}

// With the motor mount plate out and the bearing blocks, sensor block and end plate glued to the
// railed base: the carriage leaves only along −x (bearing block 1 stops it along +x); the load
// arm's probe sits in the clamp plate's window, so the carriage never leaves with the clamp
// plate while the load arm stays; the load arm alone is caught in its bores between the sensor
// block (+x) and the window edge (−x).
TEST(ProductsTest, FrictionTesterCarriageLeavesOnlyAlongMinusX) {
  SKIP_IN_SANITIZER_BUILD();
  Names loose = {"carriage", "sample plate", "clamp plate", "load arm"};
  for (const std::string& s : numbered("clamp screw", {1, 2, 3, 4})) loose.push_back(s);
  const Planned p = plan_of(
      friction_with_frame(loose, {"base plate", "front rail", "rear rail", "bearing block 1",
                                  "bearing block 2", "force sensor block", "end plate"}));
  EXPECT_EQ(p.counts(), "74 nodes, 170 arcs, 1896 trees");
  int off = 0;
  for (int i = 0; i < p.g().arc_count(); ++i) {
    if (p.in_moving(i, "carriage") && p.in_still(i, "base plate")) {
      ++off;
      EXPECT_TRUE(along(p.motion(i), {-1, 0, 0}));
    }
  }
  EXPECT_GT(off, 0);
  EXPECT_EQ(p.count([&](int i) {
    return p.in_moving(i, "carriage") && p.in_moving(i, "clamp plate") && p.in_still(i, "load arm");
  }),
            0);
  EXPECT_EQ(p.count([&](int i) {
    return p.names(p.moving(i)) == Names{"load arm"} && p.in_still(i, "base plate");
  }),
            0);
}

// The whole rig's connection graph: 67 links and 3488 point-plane constraints, 24 of the links
// threaded (one per screw: each M6 screw is declared, and each sits in one tapped part). Its
// first decomposition has 177,972 connected partitionings, more than 2^16 as in the thesis'
// skin machine (App. B.3) — counted by the modeller from the contacts JSON with a script
// independent of src/plan; the sum over the 35 expanded nodes matched `grasp plan`'s candidates.
// (The full `--graph one` plan, 35 steps, takes ~25 s: too slow for this file.)
TEST(ProductsTest, FrictionTesterConnectionGraph) {
  SKIP_IN_SANITIZER_BUILD();
  const ConnectionGraph g = complete_assembly(product("friction-tester.grasp.json"));
  EXPECT_EQ(g.links.size(), 67U);
  EXPECT_EQ(g.constraint_count(), 3488U);
  int threaded = 0;
  for (const Link& l : g.links)
    threaded += std::any_of(l.contacts.begin(), l.contacts.end(),
                            [](const Contact& c) { return c.type == ContactType::threaded; })
                    ? 1
                    : 0;
  EXPECT_EQ(threaded, 24);
  std::int64_t root = 0;
  for_each_conn_partitioning(g, PartSet::all(g.part_count), [&](const Partitioning&) {
    ++root;
    return true;
  });
  EXPECT_EQ(root, 177972);
  EXPECT_GT(root, std::int64_t{1} << 16);
}

// ---------------------------------------------------------------------------------------------
// model-engine-12/30/42.grasp.json

Assembly engine_sub(const Names& names) {
  return keep(product("model-engine-42.grasp.json"), names);
}

// App. B.4's obstruction: the carburettor bolts come up through the intake manifold shelf
// behind the backplate, their heads (z 10..12) in the +y path of the heads of backplate bolts 1
// and 2 (swept z 6.95..11.45, same x). So only the lower backplate bolts and the carburettor
// bolts come out first; bolt 1 (2) never leaves while carburettor bolt 1 (2) is in; the cross
// pairs and the lower bolts are free; it is the bolts, not the carburettor body; and the
// backplate needs both carburettor bolts out.
TEST(ProductsTest, EngineCarburettorBoltsBlockBackplateBolts) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p = plan_of(
      engine_sub({"crankcase", "backplate gasket", "backplate", "backplate bolt 1",
                  "backplate bolt 2", "backplate bolt 3", "backplate bolt 4", "carburettor gasket",
                  "carburettor body", "carburettor bolt 1", "carburettor bolt 2"}));
  EXPECT_EQ(p.counts(), "86 nodes, 213 arcs, 7980 trees");
  EXPECT_EQ(p.root_moves(), (std::set<Names>{{"backplate bolt 3"},
                                             {"backplate bolt 4"},
                                             {"carburettor bolt 1"},
                                             {"carburettor bolt 2"}}));
  EXPECT_EQ(p.moves("backplate bolt 1"), 28);
  EXPECT_EQ(p.moves("backplate bolt 2"), 28);
  EXPECT_EQ(p.moves_while("backplate bolt 1", {"carburettor bolt 1"}), 0);
  EXPECT_EQ(p.moves_while("backplate bolt 2", {"carburettor bolt 2"}), 0);
  EXPECT_EQ(p.moves_while("backplate bolt 1", {"carburettor bolt 2"}), 4);
  EXPECT_EQ(p.moves_while("backplate bolt 2", {"carburettor bolt 1"}), 4);
  for (const char* low : {"backplate bolt 3", "backplate bolt 4"})
    for (const char* carb : {"carburettor bolt 1", "carburettor bolt 2"})
      EXPECT_EQ(p.moves_while(low, {carb}), 6) << low << " / " << carb;
  EXPECT_EQ(p.moves_while("backplate bolt 1", {"carburettor body", "carburettor gasket"}), 12);
  EXPECT_EQ(p.moves("backplate"), 6);
  EXPECT_EQ(p.count([&](int i) {
    return p.in_moving(i, "backplate") &&
           (p.in_still(i, "carburettor bolt 1") || p.in_still(i, "carburettor bolt 2"));
  }),
            0);
}

// The head bolts and the glow plug hold the head down: only they come out first (each by its
// twist), and the head never leaves with a bolt or the plug and washer still in.
TEST(ProductsTest, EngineHeadBoltsComeOutBeforeTheHead) {
  const Planned p = plan_of(engine_sub(
      {"crankcase", "cylinder liner", "head gasket", "cylinder head", "head bolt 1", "head bolt 2",
       "head bolt 3", "head bolt 4", "glow plug washer", "glow plug", "piston"}));
  EXPECT_EQ(p.counts(), "78 nodes, 196 arcs, 10656 trees");
  for (int i : p.g().arcs_of(0)) {
    const Names m = p.names(p.moving(i));
    EXPECT_EQ(p.motion(i).type, MotionType::twist);
    const bool plug = m == Names{"glow plug"} || m == Names{"glow plug washer", "glow plug"};
    const bool bolt = m.size() == 1 && m[0].rfind("head bolt ", 0) == 0;
    EXPECT_TRUE(plug || bolt) << m[0];
  }
  for (const std::string& b : numbered("head bolt", {1, 2, 3, 4})) {
    EXPECT_EQ(p.root_moves().count({b}), 1U) << b;
    EXPECT_EQ(p.moves_while("cylinder head", {b}), 0) << b;
  }
  EXPECT_EQ(p.moves("cylinder head"), 9);
  EXPECT_EQ(p.moves_while("cylinder head", {"glow plug", "glow plug washer"}), 0);
  EXPECT_EQ(p.moves_while("piston", {"cylinder head", "crankcase"}), 0);
}

// The crank mechanism: the piston cannot leave up the bore under the head; the wrist pin is
// enclosed by the liner around the piston; the crankshaft's web is in front of the rod's big
// end, so it leaves only forward (−y), after the front housing or with it; the rod is threaded
// on the crankpin, so it never leaves while the crankshaft is there.
TEST(ProductsTest, EngineCrankMechanism) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p = plan_of(
      engine_sub({"crankcase", "front housing", "rear ball bearing", "thrust washer", "crankshaft",
                  "connecting rod", "piston", "wrist pin", "wrist pin pad front",
                  "wrist pin pad rear", "cylinder liner", "cylinder head"}));
  EXPECT_EQ(p.counts(), "45 nodes, 68 arcs, 1568 trees");
  EXPECT_EQ(p.moves("piston"), 5);
  EXPECT_EQ(p.moves_while("piston", {"cylinder head", "crankcase"}), 0);
  EXPECT_EQ(p.moves("wrist pin"), 13);
  EXPECT_EQ(p.moves_while("wrist pin", {"cylinder liner", "piston"}), 0);
  EXPECT_EQ(p.moves_while("crankshaft", {"front housing", "crankcase"}), 0);
  EXPECT_EQ(p.moves("connecting rod"), 8);
  EXPECT_EQ(p.moves_while("connecting rod", {"crankshaft"}), 0);
  int crank = 0;
  for (int i = 0; i < p.g().arc_count(); ++i)
    if (p.in_moving(i, "crankshaft") && p.in_still(i, "crankcase")) {
      ++crank;
      EXPECT_TRUE(along(p.motion(i), {0, -1, 0}));
    }
  EXPECT_GT(crank, 0);
  // With the rear open (no backplate or front housing) the crankshaft still leaves only forward.
  const Planned c = plan_of(engine_sub(
      {"crankcase", "crankshaft", "connecting rod", "piston", "wrist pin", "cylinder liner"}));
  ASSERT_EQ(c.g().arcs_of(0).size(), 1U);
  const int a = c.g().arcs_of(0)[0];
  EXPECT_EQ(c.names(c.moving(a)), Names{"crankshaft"});
  EXPECT_TRUE(along(c.motion(a), {0, -1, 0}));
}

// The prop nut clamps the stack (washer, propeller, driver, front bearing) against the front
// housing: none of them, nor the housing, leaves while the nut and crankshaft are both in; the
// nut unscrews about −y, alone or carrying the stack; the propeller's blade covers the front
// housing bolts' heads.
TEST(ProductsTest, EnginePropNutAndPropeller) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p = plan_of(
      engine_sub({"crankcase", "front housing gasket", "front housing", "front ball bearing",
                  "rear ball bearing", "crankshaft", "prop driver", "propeller", "prop washer",
                  "prop nut", "front housing bolt 1", "front housing bolt 2"}));
  EXPECT_EQ(p.counts(), "86 nodes, 238 arcs, 23916 trees");
  for (const auto& [part, all] :
       {std::pair{"prop washer", 31}, std::pair{"propeller", 27}, std::pair{"prop driver", 66},
        std::pair{"front ball bearing", 64}, std::pair{"front housing", 18}}) {
    EXPECT_EQ(p.moves(part), all) << part;
    EXPECT_EQ(p.moves_while(part, {"prop nut", "crankshaft"}), 0) << part;
  }
  for (int i = 0; i < p.g().arc_count(); ++i)
    if (p.in_moving(i, "prop nut") && p.in_still(i, "crankshaft")) {
      EXPECT_TRUE(twist_about(p.motion(i), {0, -1, 0}));
    }
  for (const char* bolt : {"front housing bolt 1", "front housing bolt 2"}) {
    EXPECT_EQ(p.moves(bolt), 18) << bolt;
    EXPECT_EQ(p.moves_while(bolt, {"propeller"}), 0) << bolt;
  }
}

// model-engine-12 (the 12 major parts, no fasteners): the full graph, and the same mechanism
// facts as on the 42-part engine's subsets.
TEST(ProductsTest, Engine12FullGraph) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p = plan_of(product("model-engine-12.grasp.json"));
  EXPECT_EQ(p.counts(), "78 nodes, 208 arcs, 3980 trees");
  EXPECT_EQ(p.moves("piston"), 14);
  EXPECT_EQ(p.moves_while("piston", {"cylinder head", "crankcase"}), 0);
  EXPECT_EQ(p.moves("crankshaft"), 36);
  EXPECT_EQ(p.moves_while("crankshaft", {"front housing", "crankcase"}), 0);
  EXPECT_EQ(p.moves("connecting rod"), 15);
  EXPECT_EQ(p.moves_while("connecting rod", {"crankshaft", "crankcase"}), 0);
  EXPECT_EQ(p.moves("wrist pin"), 15);
  EXPECT_EQ(p.moves_while("wrist pin", {"cylinder liner", "piston"}), 0);
  for (int i = 0; i < p.g().arc_count(); ++i)
    if (p.separates(i, "crankshaft", "crankcase")) {
      Vec3 d = p.motion(i).direction;
      if (p.in_moving(i, "crankcase")) d = -d;
      EXPECT_EQ(p.motion(i).type, MotionType::translation);
      EXPECT_LT((d - Vec3(0, -1, 0)).norm(), 1e-6) << d.transpose();
    }
  const Planned one = plan_of(product("model-engine-12.grasp.json"), GraphMode::one);
  EXPECT_EQ(one.r.sequence.size(), 11U);
}

// model-engine-30 (all non-bolt parts): 29 steps, the prop nut (with the stack it clamps) first.
// model-engine-42: 41 steps, the same first operation, and every carburettor bolt before the
// backplate bolt it blocks.
TEST(ProductsTest, Engine30And42Sequences) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p30 = plan_of(product("model-engine-30.grasp.json"), GraphMode::one);
  ASSERT_EQ(p30.r.status, ExpandStatus::complete) << p30.r.reason;
  // One complete binary tree over n leaves has n − 1 arcs and 2n − 1 nodes.
  EXPECT_EQ(p30.counts(), "59 nodes, 29 arcs, 1 trees");
  ASSERT_EQ(p30.r.sequence.size(), 29U);
  EXPECT_TRUE(p30.r.sequence[0].moving.contains(p30.id("prop nut")));
#ifdef NDEBUG
  const Planned p = plan_of(product("model-engine-42.grasp.json"), GraphMode::one);
  ASSERT_EQ(p.r.status, ExpandStatus::complete) << p.r.reason;
  // The report (an older binary) had 84 nodes and 42 arcs: one dead-end arc more than the
  // chosen tree. Today's graph is exactly the tree: 2·42 − 1 nodes, 41 arcs.
  EXPECT_EQ(p.counts(), "83 nodes, 41 arcs, 1 trees");
  ASSERT_EQ(p.r.sequence.size(), 41U);
  EXPECT_TRUE(p.r.sequence[0].moving.contains(p.id("prop nut")));
  auto step = [&](const std::string& n) {
    for (std::size_t k = 0; k < p.r.sequence.size(); ++k)
      if (p.names(p.r.sequence[k].moving) == Names{n}) return static_cast<int>(k);
    return -1;
  };
  EXPECT_GE(step("carburettor bolt 1"), 0);
  EXPECT_LT(step("carburettor bolt 1"), step("backplate bolt 1"));
  EXPECT_GE(step("carburettor bolt 2"), 0);
  EXPECT_LT(step("carburettor bolt 2"), step("backplate bolt 2"));
#endif
}

// ---------------------------------------------------------------------------------------------
// transmission-11/21.grasp.json

// The housing's central web (hole r 25) stops the front bearing from above and the rear bearing
// sits on the shoulder at z 70, so the front bearing leaves only by the front (−z) and the rear
// bearing only by the end (+z); the output shaft's collar (r 26) is larger than the web hole,
// so it leaves only upward, after the end cover or with it; the input shaft can go up with the
// output train through the web hole even with the front cover on.
void expect_transmission_directions(const Planned& p) {
  auto zdirs = [&](const std::string& part) {
    std::set<int> out;
    for (int i = 0; i < p.g().arc_count(); ++i) {
      if (!p.separates(i, part, "housing")) continue;
      const Motion& m = p.motion(i);
      double z = m.type == MotionType::translation ? m.direction.z() : m.axis.z();
      if (p.in_moving(i, "housing")) z = -z;
      out.insert(z > 0.5 ? 1 : (z < -0.5 ? -1 : 0));
    }
    return out;
  };
  EXPECT_EQ(zdirs("front bearing"), std::set<int>{-1});
  EXPECT_EQ(zdirs("rear bearing"), std::set<int>{1});
  EXPECT_EQ(zdirs("output shaft"), std::set<int>{1});
  EXPECT_EQ(zdirs("spacer"), std::set<int>{1});
  EXPECT_EQ(zdirs("input shaft"), (std::set<int>{-1, 1}));
  EXPECT_EQ(zdirs("spline hub"), (std::set<int>{-1, 1}));
  EXPECT_EQ(p.count([&](int i) {
    return p.separates(i, "output shaft", "housing") && p.together(i, "end cover", "housing");
  }),
            0);
}

TEST(ProductsTest, Transmission11FullGraph) {
  SKIP_IN_SANITIZER_BUILD();
  const Planned p = plan_of(product("transmission-11.grasp.json"));
  EXPECT_EQ(p.counts(), "70 nodes, 208 arcs, 9296 trees");
  expect_transmission_directions(p);
  EXPECT_EQ(p.count([&](int i) {
    return p.separates(i, "retaining nut", "housing") && p.together(i, "end cover", "housing") &&
           !p.together(i, "retaining nut", "end cover");
  }),
            0);
  EXPECT_EQ(p.count([&](int i) {
    return p.separates(i, "input shaft", "housing") && p.together(i, "front cover", "housing");
  }),
            8);
  // Every first removal carries a cover.
  for (int i : p.g().arcs_of(0))
    EXPECT_TRUE(p.in_moving(i, "end cover") || p.in_moving(i, "front cover"));
  const Planned one = plan_of(product("transmission-11.grasp.json"), GraphMode::one);
  EXPECT_EQ(one.counts(), "21 nodes, 10 arcs, 1 trees");
}

// transmission-21 adds 4 front and 6 end cover bolts; its `--graph one` run takes ~20 s CPU, too
// slow here, so its facts are tested on the 12-part variants of the reports (the 11 parts plus
// one cover bolt): the covers never leave the housing while a bolt is in them, so the first
// operation of every disassembly of the 21 is unscrewing a cover bolt (every root arc of the 11
// moves a cover); the bearing and shaft directions are those of the 11.
TEST(ProductsTest, Transmission21CoverBoltsFirst) {
  SKIP_IN_SANITIZER_BUILD();
  const Names eleven = {"housing",       "front bearing", "input shaft", "front cover",
                        "spline hub",    "output shaft",  "spacer",      "rear bearing",
                        "retaining nut", "oil seal",      "end cover"};
  struct Variant {
    const char* bolt;
    const char* cover;
    const char* other;
    const char* counts;
  };
  for (const Variant& v :
       {Variant{"end cover bolt 1", "end cover", "front cover", "76 nodes, 223 arcs, 14651 trees"},
        Variant{"front cover bolt 1", "front cover", "end cover",
                "81 nodes, 251 arcs, 20790 trees"}}) {
#ifndef NDEBUG
    if (std::string(v.bolt) == "front cover bolt 1") continue;  // the slower variant: Release only
#endif
    Names names = eleven;
    names.push_back(v.bolt);
    const Planned p = plan_of(keep(product("transmission-21.grasp.json"), names));
    EXPECT_EQ(p.counts(), v.counts) << v.bolt;
    // A cover never leaves the housing while its bolt is in the node — except, with the single
    // front cover bolt of this variant, one arc: the front cover spins out on that bolt (twist
    // about the bolt's axis) away from {housing, front bearing} once the input shaft is gone;
    // impossible with the 4 bolts of the real file (the reports note it).
    for (int i = 0; i < p.g().arc_count(); ++i) {
      if (!(p.separates(i, v.cover, "housing") && p.in_parent(i, v.bolt))) continue;
      EXPECT_EQ(std::string(v.cover), "front cover");
      EXPECT_EQ(p.names(p.moving(i)), (Names{"front cover", "front cover bolt 1"}));
      EXPECT_EQ(p.names(p.still(i)), (Names{"housing", "front bearing"}));
      EXPECT_EQ(p.motion(i).type, MotionType::twist);
    }
    EXPECT_EQ(p.count([&](int i) {
      return p.separates(i, v.cover, "housing") && p.in_parent(i, v.bolt);
    }),
              std::string(v.cover) == "front cover" ? 1 : 0)
        << v.bolt;
    // The root: the bolt's twist, or groups of the unbolted other cover.
    for (int i : p.g().arcs_of(0)) {
      if (p.names(p.moving(i)) == Names{v.bolt}) {
        EXPECT_EQ(p.motion(i).type, MotionType::twist);
      } else {
        EXPECT_TRUE(p.in_moving(i, v.other)) << p.names(p.moving(i))[0];
      }
    }
    EXPECT_EQ(p.root_moves().count({v.bolt}), 1U);
    expect_transmission_directions(p);
  }
}

}  // namespace
}  // namespace grasp
