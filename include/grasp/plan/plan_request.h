// What a planning run is asked to do (`grasp plan`'s options as a library value): one request
// holding the sub-requests by value, each field in one place, every default documented. The
// PlanningContext of a run keeps it; the decomposers, SEPARABLE and EXPAND read their part.
//
//   grasp::PlanRequest rq;
//   rq.method = grasp::parse_method("generate-test");
//   rq.graph = grasp::GraphMode::one;
//   rq.separable.motions = grasp::MotionModel::translations;
//   rq.interrupt = grasp::Interrupt::after(std::chrono::seconds(60));
//   grasp::PlanResult r = grasp::plan(assembly, graph, rq);
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/model/assembly.h"
#include "grasp/motion/local_freedom.h"
#include "grasp/plan/interrupt.h"
#include "grasp/plan/sequence_choice.h"

namespace grasp {

class PathPlanner;

// DECOMPOSE methods (`--method`): how a subassembly's feasible partitionings are found.
enum class Method {
  generate_test,  // generate the candidates (CONN-PARTITIONINGS), test each (fig. 3.8)
  partition,      // candidates from the non-directional blocking graph (PARTITION, ch. 4)
  linear,         // one part at a time, with precedence expressions (DECOMPOSE of fig. 6.1, ch. 6)
};
// "generate-test", "partition".
[[nodiscard]] std::string_view to_string(Method method);
// The method of that name; throws grasp::Error naming the known ones otherwise.
[[nodiscard]] Method parse_method(std::string_view name);
// Every method's name, in the enum's order.
[[nodiscard]] std::vector<std::string> method_names();

// What EXPAND builds (`--graph`).
enum class GraphMode {
  full,  // the whole AND/OR graph of feasible sequences
  one,   // the first complete AND-tree in the documented search order, and nothing more
};
[[nodiscard]] std::string_view to_string(GraphMode mode);  // "full", "one"
[[nodiscard]] GraphMode parse_graph_mode(std::string_view name);

// Which local motions SEPARABLE considers (`--motions`).
enum class MotionModel {
  translations,  // the 3-D translational cone and its useful directions only
  hybrid,        // + the screw motions of threaded contacts (§3.3.3's finite set D); default
  rigid,         // + the 6-D twist cone (cddlib, exact), all its useful spanning twists
};
[[nodiscard]] std::string_view to_string(MotionModel m);  // "translations", "hybrid", "rigid"
[[nodiscard]] MotionModel parse_motion_model(std::string_view name);

struct DecomposeOptions {
  // Only partitionings whose two sides are both connected in the connection graph (thesis
  // §3.2.2; default). When false every partitioning is a candidate (`--no-connected`).
  bool connected = true;
  // Candidate progress is reported every this many candidates within one node.
  std::uint64_t progress_every = 4096;
};

// The precedence expressions of the linear method (thesis ch. 6; `--pe`, `--pe-scope`).
enum class PeKind {
  none,         // MOVABLE of fig. 6.2: every part asked of the geometry in every node
  simple,       // §6.3.1 / §6.4.1: a sufficient condition when the part is movable
  contact,      // §6.3.2 / §6.4.2: + the constraining parts when it is not
  descriptive,  // §6.3.3 / §6.4.3: + the freedom cone's facets and the directions' blockers
};
[[nodiscard]] std::string_view to_string(PeKind k);  // "none", "simple", "contact", "descriptive"
[[nodiscard]] PeKind parse_pe_kind(std::string_view name);
enum class PeScope {
  local,   // §6.3: one expression per part per node, inherited from the node's first parent
  global,  // §6.4: a list per part, valid in every subassembly of the root
};
[[nodiscard]] std::string_view to_string(PeScope s);  // "local", "global"
[[nodiscard]] PeScope parse_pe_scope(std::string_view name);

struct LinearOptions {
  PeKind pe = PeKind::descriptive;
  PeScope scope = PeScope::global;
};

// The stability filter (`--stable`, `--base`; grasp/plan/stability.h, docs/planning.md
// "Stability"): every subassembly of the graph must stand under gravity (−up) in its assembled
// pose, held up through its contacts by a base part.
struct StabilityOptions {
  bool on = false;
  // The parts the fixture holds; empty: those on the product's lowest plane.
  std::vector<int> base;
};

struct SeparableOptions {
  MotionModel motions = MotionModel::hybrid;
  // Seconds the path planner may take per query (a person answering is not timed).
  double path_time_limit = 10.0;
};

// Progress of a run: after each node is expanded, and every few thousand candidates within one.
struct PlanProgress {
  int nodes_expanded = 0;
  int nodes = 0;  // nodes in the graph so far
  int arcs = 0;
  std::uint64_t candidates = 0;  // partitionings examined so far, over all nodes
};

struct PlanRequest {
  Method method = Method::generate_test;
  GraphMode graph = GraphMode::full;
  DecomposeOptions decompose;
  LinearOptions linear;  // the linear method's only
  StabilityOptions stability;
  SeparableOptions separable;
  // Length tolerance of the sweeps; 0: the connection graph's tolerance (docs/tolerances.md).
  double tolerance = 0.0;
  // Local freedom: round-off clearing, special cases. Its `cache` and `angular_tolerance` are
  // ignored: the run's PlanningContext supplies its own cache and the connection graph's angle.
  FreedomOptions freedom;
  // Asked when a side is locally free but no motion tried is valid (thesis §3.5). Not owned.
  // Null means path planning is off — the only form of "off".
  PathPlanner* path_planner = nullptr;
  // The run's one deadline and cancel token: checked between SEPARABLE calls and passed to the
  // path planner. A run that is stopped returns what it has, marked as interrupted.
  Interrupt interrupt;
  std::function<void(const PlanProgress&)> progress;  // optional
  // Which AND-tree of the graph becomes the sequence (`--prefer`; docs/planning.md "The
  // sequence"). The graph does not depend on it.
  SequencePreference prefer = SequencePreference::reorientations;
  // The up axis of the reorientations and of the stability filter's gravity (`--up`); unset:
  // the assembly's, else +z.
  std::optional<UpAxis> up;
};

}  // namespace grasp
