#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "commands.h"
#include "grasp/contact/connection_graph.h"

namespace grasp::cli {

void add_input_file_option(CLI::App& command, InputArgs& input) {
  command
      .add_option("FILE", input.file,
                  "Assembly file (STEP, IGES, BREP, OBJ, STL, PLY, glTF, .grasp.json) or a "
                  "directory of mesh files")
      ->required();
  command
      .add_option("--parts", input.parts,
                  "STEP/IGES/BREP: what a part is. auto: a component's bodies that overlap or "
                  "share a face are one part, disjoint bodies separate parts; components: one "
                  "part per component; bodies: one part per solid")
      ->type_name("auto|components|bodies")
      ->default_str("auto");
}

void add_contact_options(CLI::App& command, ContactArgs& args) {
  command
      .add_option("--tolerance", args.tolerance,
                  "Length tolerance: surfaces closer than L touch (default 1e-6 of the assembly's "
                  "bounding-box diagonal)")
      ->type_name("L");
  command
      .add_option("--clearance", args.clearance,
                  "Parts that do not touch but come this close are linked for connectivity "
                  "(clearance links: no constraint, the sweeps decide). auto (default): only "
                  "between islands of the contact graph, gaps up to 5% of the smaller part's "
                  "size; L: every pair within L; 0: none")
      ->type_name("auto|L");
  command
      .add_option("--threads", args.threads,
                  "Worker threads for contact detection (0: one per hardware thread); results do "
                  "not depend on it")
      ->type_name("N")
      ->capture_default_str();
  command.add_flag("--no-thread-guess", args.no_thread_guess,
                   "Do not take a bolt drawn at its nominal diameter in a hole at the tap drill's "
                   "as a cosmetic thread of that standard size (reported as interference then)");
}

ContactOptions contact_options(const ContactArgs& args) {
  ContactOptions o;
  if (args.tolerance) {
    if (!(std::isfinite(*args.tolerance) && *args.tolerance > 0.0))
      throw UsageError("--tolerance must be a positive length, got " +
                       short_number(*args.tolerance));
    o.tolerance = *args.tolerance;
  }
  if (args.clearance && *args.clearance != "auto") {
    char* end = nullptr;
    const double c = std::strtod(args.clearance->c_str(), &end);
    if (args.clearance->empty() || *end != '\0' || !std::isfinite(c) || c < 0.0)
      throw UsageError("--clearance must be auto, 0 or a positive length, got '" + *args.clearance +
                       "'");
    o.clearance = c;
  }
  if (args.threads < 0)
    throw UsageError("--threads must be 0 (one per hardware thread) or more, got " +
                     std::to_string(args.threads));
  o.threads = args.threads;
  o.guess_threads = !args.no_thread_guess;
  return o;
}

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

LoadResult load_with_progress(const InputArgs& input, const Console& console) {
  Progress progress(console);
  LoadOptions options;
  const std::optional<PartsPolicy> parts = parse_parts_policy(input.parts);
  if (!parts) {
    throw UsageError("--parts must be auto, components or bodies, got '" + input.parts + "'");
  }
  options.parts = *parts;
  options.progress = [&progress](const std::string& stage, double fraction) {
    progress.update(stage.empty() ? std::string("loading") : "loading: " + stage, fraction);
  };
  LoadResult result = load_assembly(input.file, options);
  progress.finish();
  for (const std::string& w : result.warnings) console.warning(w);
  return result;
}

void warn_unused_threads(const Assembly& assembly, const ConnectionGraph& graph,
                         const Console& console) {
  for (int k : unused_thread_declarations(assembly, graph)) {
    const ThreadDeclaration& th = assembly.threads[static_cast<std::size_t>(k)];
    char point[96];
    std::snprintf(point, sizeof point, "(%g, %g, %g)", th.point.x(), th.point.y(), th.point.z());
    console.warning(assembly.source + ": thread declaration " + std::to_string(k + 1) + " at " +
                    point + " lies on no cylindrical contact between two parts; it is ignored");
  }
}

}  // namespace grasp::cli
