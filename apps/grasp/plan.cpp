// `grasp plan FILE`: the AND/OR graph of assembly sequences (thesis ch. 3), one sequence in
// words, JSON (docs/design.md "plan --json") and a DOT picture. The policy (contacts, then
// interference refused by name unless --allow-interference) is the library's analyse_assembly.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "commands.h"
#include "grasp/model/error.h"
#include "grasp/plan/decomposer.h"
#include "grasp/plan/linear.h"
#include "grasp/plan/path_planner.h"
#include "grasp/plan/planner.h"
#include "grasp/plan/separable.h"
#include "grasp/report/connection_graph_report.h"
#include "grasp/report/plan_report.h"

namespace grasp::cli {
namespace {

// Ctrl-C stops planning between two SEPARABLE calls; the partial graph is still reported.
std::atomic<bool> g_cancel{false};
extern "C" void on_interrupt(int /*signal*/) { g_cancel.store(true); }

// An output file opened before the long computation, so that a bad path fails at once.
struct Output {
  bool to_stdout = false;
  std::ofstream file;
  std::string name;
};

Output open_output(const std::optional<std::string>& name, bool allow_stdout, const char* what) {
  Output o;
  if (!name) return o;
  if (name->empty())
    throw UsageError(std::string("--") + what + " needs a file name" +
                     (allow_stdout ? " or '-'" : ""));
  o.name = *name;
  if (allow_stdout && *name == "-") {
    o.to_stdout = true;
    return o;
  }
  o.file.open(*name, std::ios::binary | std::ios::trunc);
  if (!o.file)
    throw Error(*name, std::string("cannot open the ") + what + " output file for writing");
  return o;
}

void write_output(Output& o, const std::string& text) {
  if (o.to_stdout) {
    std::cout << text << std::flush;
    return;
  }
  if (!o.file.is_open()) return;
  o.file << text;
  o.file.close();
  if (!o.file) throw Error(o.name, "cannot write the output");
}

}  // namespace

void add_plan_command(CLI::App& app, PlanArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan the assembly: every feasible sequence as an AND/OR graph (thesis ch. 3)");
  add_input_file_option(*cmd, args.input);
  cmd->add_option("--method", args.method,
                  "How subassemblies are split: generate-test (thesis fig. 3.8), partition "
                  "(the non-directional blocking graph, ch. 4; translations and hybrid motions) "
                  "or linear (one part at a time, with precedence expressions, ch. 6)")
      ->type_name("M")
      ->capture_default_str();
  cmd->add_option("--motions", args.motions,
                  "Motions tried: translations; hybrid (+ screws of threaded contacts); rigid "
                  "(+ the 6-D twist cone: rotations and twists)")
      ->check(CLI::IsMember({"translations", "hybrid", "rigid"}))
      ->capture_default_str();
  cmd->add_flag("--no-connected,!--connected", args.no_connected,
                "Also try splits whose sides are not connected by contacts (default: only "
                "connected ones, thesis §3.2.2)");
  cmd->add_option("--pe", args.pe,
                  "--method linear: the precedence expressions that reuse earlier answers: none, "
                  "simple, contact, descriptive (thesis §6.3, §6.4)")
      ->check(CLI::IsMember({"none", "simple", "contact", "descriptive"}))
      ->capture_default_str();
  cmd->add_option("--pe-scope", args.pe_scope,
                  "--method linear: local (inherited from the parent subassembly) or global "
                  "(valid everywhere) precedence expressions")
      ->check(CLI::IsMember({"local", "global"}))
      ->capture_default_str();
  cmd->add_option("--emit-pes", args.emit_pes,
                  "--method linear with global expressions: write them to OUT, JSON when OUT "
                  "ends in .json (what 'grasp sequences --pes' reads), readable text otherwise")
      ->type_name("OUT");
  cmd->add_option("--graph", args.graph,
                  "full: the whole AND/OR graph; one: stop at the first complete sequence")
      ->check(CLI::IsMember({"full", "one"}))
      ->capture_default_str();
  cmd->add_option("--path-planner", args.path_planner,
                  "Asked when a subassembly is locally free but no simple motion separates it: "
                  "off, ask (you answer on the terminal), answers=FILE (recorded answers)")
      ->type_name("P")
      ->capture_default_str();
  add_contact_options(*cmd, args.contact);
  cmd->add_option("--json", args.json,
                  "Write the plan as JSON to OUT ('-': standard output, the words then go to "
                  "standard error)")
      ->type_name("OUT");
  cmd->add_option("--dot", args.dot, "Write the AND/OR graph as Graphviz DOT to OUT")
      ->type_name("OUT");
  cmd->add_option("--html", args.html,
                  "Write a self-contained 3-D report to OUT: the assembly, the sequence "
                  "animated, the connection and AND/OR graphs (opens offline in a browser)")
      ->type_name("OUT");
  cmd->add_option("--up", args.up,
                  "The world axis that points up in the words (\"from above\"): +x, -x, +y, -y, "
                  "+z, -z (default: the file's, +y for glTF/GLB, else +z)")
      ->type_name("AXIS");
  cmd->add_option("--prefer", args.prefer,
                  "Which sequence of the AND/OR graph is shown: reorientations (fewest turns of "
                  "the product, then fewest subassemblies, then most parallel), depth (most "
                  "parallel first), file-order (parts in the order the file lists them)")
      ->check(CLI::IsMember({"reorientations", "depth", "file-order"}))
      ->capture_default_str();
  cmd->add_flag("--stable", args.stable,
                "Keep only subassemblies that stand under gravity (down: -up) where they are in "
                "the product, each part held up through its contacts by a base part (a "
                "necessary condition: no friction, no tipping)");
  cmd->add_option("--base", args.base,
                  "--stable: the parts a fixture holds (default: the parts on the product's "
                  "lowest plane)")
      ->type_name("P,Q")
      ->delimiter(',');
  cmd->add_flag("--allow-interference", args.allow_interference,
                "Plan even when parts interpenetrate (they are reported as warnings)");
  cmd->add_flag("-q,--quiet", args.input.quiet,
                "No progress line, and no words on standard error with --json -");
}

PlanRequest plan_request(const PlanArgs& args) {
  PlanRequest request;
  request.method = parse_method(args.method);
  request.separable.motions = parse_motion_model(args.motions);
  if (request.method == Method::partition && request.separable.motions == MotionModel::rigid)
    throw UsageError(
        "--method partition finds translations and the screws and rotations of threaded and "
        "cylindrical contacts (--motions translations or hybrid); --motions rigid needs "
        "--method generate-test");
  request.graph = parse_graph_mode(args.graph);
  request.decompose.connected = !args.no_connected;
  request.linear.pe = parse_pe_kind(args.pe);
  request.linear.scope = parse_pe_scope(args.pe_scope);
  if (args.emit_pes &&
      (request.method != Method::linear || request.linear.scope != PeScope::global ||
       request.linear.pe == PeKind::none))
    throw UsageError(
        "--emit-pes writes the global precedence expressions of --method linear "
        "(with --pe-scope global and --pe simple, contact or descriptive)");
  request.prefer = parse_sequence_preference(args.prefer);
  request.stability.on = args.stable;
  if (!args.base.empty() && !args.stable)
    throw UsageError("--base names the parts the fixture holds for --stable; add --stable");
  if (args.contact.tolerance) request.tolerance = *args.contact.tolerance;
  if (args.up) {
    try {
      request.up = parse_up_axis(*args.up);
    } catch (const Error& e) {
      throw UsageError(std::string("--up: ") + e.what());
    }
  }
  return request;
}

std::unique_ptr<PlanRun> run_planner(const PlanArgs& args, PlanRequest request,
                                     const Console& console) {
  AnalysisOptions analysis;
  analysis.contacts = contact_options(args.contact);
  auto owned = std::make_unique<PlanRun>();
  PlanRun& run = *owned;
  run.loaded = load_with_progress(args.input, console);
  const Assembly& assembly = run.loaded.assembly;

  analysis.allow_interference = args.allow_interference;
  {
    Progress progress(console);
    analysis.progress = [&progress](std::string_view phase, double f) {
      progress.update(std::string(phase), f);
    };
    run.analysis = analyse_assembly(assembly, analysis);
  }
  for (const std::string& w : run.analysis.warnings) console.warning(w);

  std::vector<std::string> names;
  for (const Part& p : assembly.parts) names.push_back(p.name);
  for (const std::string& b : args.base) {
    const int k = assembly.find_part(b);
    if (k < 0) {
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + ("'" + n + "'");
      throw UsageError("--base: no part '" + b + "' in " + args.input.file + " (parts: " + known +
                       ")");
    }
    request.stability.base.push_back(k);
  }
  // The person answering `ask` reads the questions on standard error, so that --json - stays
  // clean.
  std::unique_ptr<PathPlanner> path_planner =
      make_path_planner(args.path_planner, names, std::cin, std::cerr);
  request.path_planner = path_planner.get();
  g_cancel.store(false);
  request.interrupt.cancel = &g_cancel;
  {
    Progress progress(console);
    request.progress = [&progress](const PlanProgress& p) {
      progress.status("plan", std::to_string(p.nodes_expanded) + " nodes expanded, " +
                                  std::to_string(p.nodes) + " nodes, " + std::to_string(p.arcs) +
                                  " arcs, " + std::to_string(p.candidates) + " candidates tested");
    };
    auto previous = std::signal(SIGINT, on_interrupt);
    PlanningContext context(assembly, run.analysis.graph, request);
    std::unique_ptr<Decomposer> decomposer = make_decomposer(request.method, context);
    GeometricSeparability separability(context);
    run.result = plan(context, *decomposer, separability);
    std::signal(SIGINT, previous == SIG_ERR ? SIG_DFL : previous);
    if (args.emit_pes)
      run.expressions = precedence_file(dynamic_cast<const LinearDecomposer&>(*decomposer), context,
                                        args.input.file);
  }
  for (const std::string& w : run.result.warnings) console.warning(w);
  if (run.result.status == ExpandStatus::interrupted)
    console.warning("planning interrupted: the graph below is partial");

  run.context.method = request.method;
  run.context.linear = request.linear;
  run.context.motions = request.separable.motions;
  run.context.contact_seconds = run.analysis.seconds;
  run.context.up = request.up;
  run.context.interferences = run.analysis.interferences;
  run.context.contacts = &run.analysis.graph;
  return owned;
}

int run_plan(const PlanArgs& args, const Console& console) {
  // Bad option values fail before the long load.
  const PlanRequest request = plan_request(args);
  Output json = open_output(args.json, true, "json");
  Output dot = open_output(args.dot, false, "dot");
  if (dot.to_stdout) throw UsageError("--dot needs a file name");
  if (args.html && *args.html == "-") throw UsageError("--html needs a file name");
  Output html = open_output(args.html, false, "html");
  Output pes = open_output(args.emit_pes, false, "emit-pes");

  const std::unique_ptr<PlanRun> owned = run_planner(args, request, console);
  const PlanRun& run = *owned;
  const Assembly& assembly = run.loaded.assembly;
  const PlanResult& result = run.result;
  const PlanReportContext& context = run.context;
  if (json.to_stdout || json.file.is_open())
    write_output(json, dump_json(plan_json(assembly, result, context)));
  if (dot.file.is_open()) {
    std::ostringstream d;
    write_plan_dot(d, assembly, result.graph);
    write_output(dot, d.str());
  }
  if (html.file.is_open()) {
    std::vector<std::string> warnings = run.loaded.warnings;
    warnings.insert(warnings.end(), run.analysis.warnings.begin(), run.analysis.warnings.end());
    warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
    write_output(html, report_html(plan_report_data(assembly, result, context,
                                                    html_inputs(args.input), warnings)));
  }
  if (pes.file.is_open() && run.expressions) {
    const bool as_json =
        pes.name.size() >= 5 && pes.name.compare(pes.name.size() - 5, 5, ".json") == 0;
    write_output(pes, as_json ? write_precedence_json(*run.expressions)
                              : write_precedence_text(*run.expressions));
  }
  std::ostringstream words;
  write_plan_text(words, assembly, result, context);
  if (json.to_stdout) {
    if (!console.quiet()) std::cerr << words.str() << std::flush;
  } else {
    std::cout << words.str() << std::flush;
  }
  if (!std::cout) throw Error("standard output", "write failed");
  return 0;
}

}  // namespace grasp::cli
