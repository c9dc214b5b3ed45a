// Writers for a planning result (`grasp plan`): the JSON of docs/design.md ("plan --json"), the
// plan in words in assembly order, and Graphviz DOT of the AND/OR graph in the manner of the
// thesis' fig. 2.13 (subassemblies as boxes, each AND-arc a dot joining a node to its two
// children). A liaison-state view (states = sets of established liaisons) is the other
// classical picture; the AND/OR graph holds the same information and is what the thesis draws.
//
//   grasp::PlanReportContext ctx{grasp::Method::generate_test, grasp::MotionModel::hybrid, 0.02};
//   ctx.up = grasp::parse_up_axis("+y");  // "from above" is +y (default: the file's, else +z)
//   std::string json = grasp::dump_json(grasp::plan_json(assembly, result, ctx));
//   grasp::write_plan_text(std::cout, assembly, result, ctx);
//   grasp::write_plan_dot(file, assembly, result.graph);
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "grasp/contact/interference.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"
#include "grasp/model/motion.h"
#include "grasp/plan/planner.h"

namespace grasp {

struct PlanReportContext {
  Method method = Method::generate_test;
  LinearOptions linear;  // the linear method's precedence expressions
  MotionModel motions = MotionModel::hybrid;
  double contact_seconds = 0.0;  // time spent finding the contacts (reported in stats)
  // The up axis of the words ("from above" is the side up points to). Unset: the one the file
  // declares (Assembly::up; +y for glTF), else +z. Changes the words and the JSON's "up" only.
  std::optional<UpAxis> up;
  // Interferences planned anyway (--allow-interference; AssemblyAnalysis::interferences): every
  // operation that separates one of these pairs is marked, in the JSON (`through_interference`)
  // and in the words.
  std::vector<Interference> interferences;
  // The connection graph the plan was made from: each step in words names only the parts of
  // the still side linked to the moving side. Not owned; null: the whole still side is named.
  const ConnectionGraph* contacts = nullptr;
};

// The up axis the report uses: context.up, else assembly.up, else +z.
[[nodiscard]] UpAxis report_up_axis(const Assembly& assembly, const PlanReportContext& context);

// {"assembly", "parts", "method", "motions", "up", "graph": {"nodes", "arcs"}, "counts": {"nodes",
// "arcs", "trees"}, "sequence", ["reason"], ["warnings"], "stats"} as docs/design.md specifies;
// lengths tidied to the assembly's scale.
[[nodiscard]] nlohmann::ordered_json plan_json(const Assembly& assembly, const PlanResult& result,
                                               const PlanReportContext& context);
// One motion as JSON: {"type": "translation", "direction": [..]} etc. (docs/design.md).
[[nodiscard]] nlohmann::ordered_json motion_json(const Motion& motion, double scale);

// The sequence in assembly order, one numbered step a line ("1. Add cargo to box (1 part
// assembled so far), from the left (-x) (translation along +x)."), with lines announcing the
// subassemblies made separately ("Subassembly A, made separately: ...", later steps call it
// "subassembly A") and the turns ("Turn the product over: step 9 comes from below."); then
// the chosen tree's cost and a summary line with the graph's size; or the reason no sequence
// exists. Sides are named for report_up_axis(assembly, context); docs/cli.md "The plan in words".
void write_plan_text(std::ostream& out, const Assembly& assembly, const PlanResult& result,
                     const PlanReportContext& context = {});
// One assembly step in words (the reverse of disassembly operation `op`), without numbering,
// naming the whole still side ("Add cap to base from above (translation along -z)");
// `up` unset: assembly.up, else +z.
[[nodiscard]] std::string describe_assembly_step(const Assembly& assembly, const Operation& op,
                                                 std::optional<UpAxis> up = std::nullopt);
// The interferences among `all` that an operation separates (one part moving, the other still).
[[nodiscard]] std::vector<Interference> separated_interferences(
    const std::vector<Interference>& all, const PartSet& moving, const PartSet& still);

void write_plan_dot(std::ostream& out, const Assembly& assembly, const AndOrGraph& graph);

}  // namespace grasp
