// The subcommands of `grasp` (docs/cli.md). Each has a plain struct of its arguments, filled by
// the parser in main.cpp, and a run function that returns the exit status or throws:
// grasp::Error for bad input (exit 2), UsageError for a bad option value (exit 2).
// Adding a command means one struct, one run function, one add_* call.
#pragma once

#include <CLI/CLI.hpp>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "console.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/plan/planner.h"
#include "grasp/plan/precedence_file.h"
#include "grasp/report/html_report.h"
#include "grasp/report/plan_report.h"

namespace grasp::cli {

// A bad option value found after parsing (CLI11's own checks throw CLI::ParseError).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Options shared by the commands that read an assembly.
struct InputArgs {
  std::string file;
  std::string parts = "auto";  // --parts: grasp::parse_parts_policy's spelling
  bool quiet = false;
  std::string command_line;  // the whole command, for the HTML report's inputs (set by main)
  // Limits of the whole run (docs/cli.md "Limits"): seconds, and an address-space size ("8G").
  std::optional<double> timeout;
  std::optional<std::string> max_memory;
  bool no_isolation = false;  // read third-party formats in this process (for debugging)
};

struct InfoArgs {
  InputArgs input;
};

// Options of contact detection shared by the commands that find contacts.
struct ContactArgs {
  std::optional<double> tolerance;       // unset: the library's default
  std::optional<std::string> clearance;  // "auto", a length, or 0; unset: auto
  int threads = 0;                       // 0: one per hardware thread
  bool no_thread_guess = false;          // --no-thread-guess
};

struct ContactsArgs {
  InputArgs input;
  std::optional<std::string> json;  // "-" for standard output
  std::optional<std::string> dot;   // Graphviz picture of the connection graph
  std::optional<std::string> html;  // the self-contained 3-D report (docs/report.md)
  ContactArgs contact;
};

struct PlanArgs {
  InputArgs input;
  std::string method = "generate-test";
  std::string motions = "hybrid";
  bool no_connected = false;
  std::string pe = "descriptive";  // --method linear's precedence expressions (thesis ch. 6)
  std::string pe_scope = "global";
  std::optional<std::string> emit_pes;  // --method linear: the global expressions (JSON or text)
  std::string graph = "full";
  std::string path_planner = "off";
  ContactArgs contact;
  std::optional<std::string> json;  // "-" for standard output
  std::optional<std::string> dot;
  std::optional<std::string> html;  // the self-contained 3-D report (docs/report.md)
  bool allow_interference = false;
  std::optional<std::string> up;          // unset: the file's up axis (glTF: +y), else +z
  std::string prefer = "reorientations";  // which AND-tree is shown (docs/planning.md)
  bool stable = false;                    // every subassembly must stand under gravity (−up)
  std::vector<std::string> base;          // --stable: the parts the fixture holds (names)
};

// A planning run as `grasp plan` makes it: the file loaded, its contacts (interference refused
// unless --allow-interference), the plan, and the report context (which points into `analysis`,
// hence the unique_ptr).
struct PlanRun {
  LoadResult loaded;
  AssemblyAnalysis analysis;
  PlanResult result;
  PlanReportContext context;
  std::optional<PrecedenceFile> expressions;  // --emit-pes: the run's global expressions
};
// The request for these options; UsageError for a bad value (checked before the long load).
[[nodiscard]] PlanRequest plan_request(const PlanArgs& args);
// Loads, analyses and plans with progress lines and warnings, as `grasp plan` does; Ctrl-C stops
// planning with a partial graph.
[[nodiscard]] std::unique_ptr<PlanRun> run_planner(const PlanArgs& args, PlanRequest request,
                                                   const Console& console);

// `grasp render`: the input and the planning options that matter (used with --step only, which
// plans as `grasp plan` does), and the image.
struct RenderArgs {
  PlanArgs plan;
  std::string png;
  std::optional<int> step;  // 1-based assembly step; unset: the assembled product, unplanned
  std::string view = "iso";
  std::string size = "800x600";
};

// The FILE argument every command takes, --parts (what a part is in a B-rep file), and the
// run's limits (--timeout, --max-memory, --no-isolation).
void add_input_file_option(CLI::App& command, InputArgs& input);
// Starts the limits of the whole run: an alarm that ends the program with exit status 2 and one
// line naming the file after --timeout seconds, and the address-space limit of --max-memory.
// UsageError for a bad value.
void apply_run_limits(const InputArgs& input);
// --max-memory's value in bytes: a number with an optional K, M, G or T (powers of 1024;
// "512M", "8G", "1.5GiB"); nullopt for anything else or a size under 64 MiB.
[[nodiscard]] std::optional<std::size_t> parse_memory_size(const std::string& text);
// Whether --max-memory is in force (an allocation that fails is then the input's fault).
[[nodiscard]] bool memory_limited();
// --tolerance, --clearance and --threads.
void add_contact_options(CLI::App& command, ContactArgs& args);
// The library's contact options for these arguments; UsageError for a bad value (checked before
// the long load).
[[nodiscard]] ContactOptions contact_options(const ContactArgs& args);
// A length or depth for messages: three significant digits.
[[nodiscard]] std::string short_number(double x);

// `grasp sequences --pes FILE`: the linear sequences a precedence-expression file describes.
struct SequencesArgs {
  std::string pes;
  std::optional<std::string> before;  // "P,Q": sequences adding P before Q
  std::vector<std::string> last;      // parts: sequences adding each last
  std::optional<std::string> json;
  bool quiet = false;
};

// `grasp directions`: the directions along which some parts leave others (thesis ch. 5).
struct DirectionsArgs {
  InputArgs input;
  std::string moving;                // names, comma-separated
  std::optional<std::string> still;  // unset: every other part
  std::optional<std::string> json;
  ContactArgs contact;
};

void add_info_command(CLI::App& app, InfoArgs& args);
void add_directions_command(CLI::App& app, DirectionsArgs& args);
void add_contacts_command(CLI::App& app, ContactsArgs& args);
void add_plan_command(CLI::App& app, PlanArgs& args);
void add_render_command(CLI::App& app, RenderArgs& args);
void add_sequences_command(CLI::App& app, SequencesArgs& args);

[[nodiscard]] int run_info(const InfoArgs& args, const Console& console);
[[nodiscard]] int run_directions(const DirectionsArgs& args, const Console& console);
[[nodiscard]] int run_contacts(const ContactsArgs& args, const Console& console);
[[nodiscard]] int run_plan(const PlanArgs& args, const Console& console);
[[nodiscard]] int run_render(const RenderArgs& args, const Console& console);
[[nodiscard]] int run_sequences(const SequencesArgs& args, const Console& console);

// A command's --json output: the file opened at once (before the long computation, so that an
// unwritable name is found first), or standard output for "-". UsageError for an empty name.
class JsonOutput {
 public:
  explicit JsonOutput(const std::optional<std::string>& json);
  [[nodiscard]] bool wanted() const { return name_.has_value(); }
  [[nodiscard]] bool to_stdout() const { return name_ && *name_ == "-"; }
  // Writes the text (and closes the file); grasp::Error when the write fails.
  void write(const std::string& text);

 private:
  std::optional<std::string> name_;
  std::ofstream file_;
};

// Loads the assembly with a progress line and prints the loader's warnings.
[[nodiscard]] LoadResult load_with_progress(const InputArgs& input, const Console& console);
// The HTML report's inputs: the file, the command line, the program's version.
[[nodiscard]] HtmlInputs html_inputs(const InputArgs& input);

// Warns about thread declarations that matched no contact (a misplaced point, a missing hole).
void warn_unused_threads(const Assembly& assembly, const ConnectionGraph& graph,
                         const Console& console);

}  // namespace grasp::cli
