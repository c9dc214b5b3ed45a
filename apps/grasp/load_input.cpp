#include <sys/resource.h>
#include <sys/time.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "commands.h"
#include "grasp/contact/connection_graph.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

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
  command
      .add_option("--timeout", input.timeout,
                  "Stop with an error (exit 2) when the run takes more than S seconds (default: "
                  "no limit; a reader of STEP, IGES, BREP, STL, PLY or glTF files has its own: "
                  "60 s plus 10 s per MB)")
      ->type_name("S");
  command
      .add_option("--max-memory", input.max_memory,
                  "Stop with an error (exit 2) when the run needs more memory than SIZE, e.g. "
                  "8G or 512M (default: no limit)")
      ->type_name("SIZE");
  command.add_flag("--no-isolation", input.no_isolation,
                   "Read STEP, IGES, BREP, STL, PLY and glTF files in this process, not in a child "
                   "process (for debugging: a crash in the reader then ends the program)");
}

namespace {

std::string g_timeout_message;  // written by the alarm's handler
bool g_memory_limited = false;

extern "C" void on_timeout(int /*signal*/) {
  const ssize_t n = ::write(STDERR_FILENO, g_timeout_message.data(), g_timeout_message.size());
  (void)n;
  _exit(2);
}

}  // namespace

std::optional<std::size_t> parse_memory_size(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(value) || value <= 0) return std::nullopt;
  std::string unit(end);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() >= 3 && unit.compare(unit.size() - 3, 3, "IB") == 0) unit.erase(1);
  else if (unit.size() == 2 && unit[1] == 'B') unit.erase(1);
  double scale = 1.0;
  if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1048576.0;
  else if (unit == "G") scale = 1073741824.0;
  else if (unit == "T") scale = 1099511627776.0;
  else if (!unit.empty() && unit != "B") return std::nullopt;
  const double bytes = value * scale;
  if (bytes < 64.0 * 1048576.0 || bytes > 1e18) return std::nullopt;
  return static_cast<std::size_t>(bytes);
}

bool memory_limited() { return g_memory_limited; }

void apply_run_limits(const InputArgs& input) {
  if (input.timeout) {
    const double s = *input.timeout;
    if (!(std::isfinite(s) && s > 0 && s < 1e7))
      throw UsageError("--timeout must be a positive number of seconds, got " + short_number(s));
    g_timeout_message = "grasp: error: " + input.file + ": the run did not finish within " +
                        short_number(s) + " s (--timeout)\n";
    std::signal(SIGALRM, on_timeout);
    itimerval timer{};
    timer.it_value.tv_sec = static_cast<time_t>(s);
    timer.it_value.tv_usec = static_cast<suseconds_t>((s - std::floor(s)) * 1e6);
    ::setitimer(ITIMER_REAL, &timer, nullptr);
  }
  if (input.max_memory) {
    const std::optional<std::size_t> bytes = parse_memory_size(*input.max_memory);
    if (!bytes)
      throw UsageError("--max-memory must be a size of at least 64M, such as 512M or 8G, got '" +
                       *input.max_memory + "'");
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of address space: the limit cannot be set under it.
#else
    const rlimit limit{*bytes, *bytes};
    if (::setrlimit(RLIMIT_AS, &limit) != 0)
      throw UsageError("--max-memory: the limit cannot be set on this system");
#endif
    g_memory_limited = true;
  }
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
  options.isolation.enabled = !input.no_isolation;
  if (input.timeout) options.isolation.seconds = *input.timeout;
  if (input.max_memory) options.isolation.memory_bytes = parse_memory_size(*input.max_memory).value_or(0);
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

HtmlInputs html_inputs(const InputArgs& input) {
  return {input.file, input.command_line, std::string("grasp ") + GRASP_VERSION};
}

JsonOutput::JsonOutput(const std::optional<std::string>& json) : name_(json) {
  if (name_ && name_->empty()) throw UsageError("--json needs a file name or '-'");
  if (name_ && !to_stdout()) {
    file_.open(*name_, std::ios::binary | std::ios::trunc);
    if (!file_) throw Error(*name_, "cannot open the JSON output file for writing");
  }
}

void JsonOutput::write(const std::string& text) {
  if (!name_) return;
  if (to_stdout()) {
    std::cout << text << std::flush;
    return;
  }
  file_ << text;
  file_.close();
  if (!file_) throw Error(*name_, "cannot write the JSON output");
}

}  // namespace grasp::cli
