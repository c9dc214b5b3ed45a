// The subcommands of `grasp` (docs/cli.md). Each has a plain struct of its arguments, filled by
// the parser in main.cpp, and a run function that returns the exit status or throws:
// grasp::Error for bad input (exit 2), UsageError for a bad option value (exit 2).
// Adding a command means one struct, one run function, one add_* call.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "console.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"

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
  ContactArgs contact;
};

struct PlanArgs {
  InputArgs input;
  std::string method = "generate-test";
  std::string motions = "hybrid";
  bool no_connected = false;
  std::string graph = "full";
  std::string path_planner = "off";
  ContactArgs contact;
  std::optional<std::string> json;  // "-" for standard output
  std::optional<std::string> dot;
  bool allow_interference = false;
  std::optional<std::string> up;  // unset: the file's up axis (glTF: +y), else +z
  std::string prefer = "reorientations";  // which AND-tree is shown (docs/planning.md)
};

// The FILE argument every command takes, and --parts (what a part is in a B-rep file).
void add_input_file_option(CLI::App& command, InputArgs& input);
// --tolerance, --clearance and --threads.
void add_contact_options(CLI::App& command, ContactArgs& args);
// The library's contact options for these arguments; UsageError for a bad value (checked before
// the long load).
[[nodiscard]] ContactOptions contact_options(const ContactArgs& args);
// A length or depth for messages: three significant digits.
[[nodiscard]] std::string short_number(double x);

void add_info_command(CLI::App& app, InfoArgs& args);
void add_contacts_command(CLI::App& app, ContactsArgs& args);
void add_plan_command(CLI::App& app, PlanArgs& args);

[[nodiscard]] int run_info(const InfoArgs& args, const Console& console);
[[nodiscard]] int run_contacts(const ContactsArgs& args, const Console& console);
[[nodiscard]] int run_plan(const PlanArgs& args, const Console& console);

// Loads the assembly with a progress line and prints the loader's warnings.
[[nodiscard]] LoadResult load_with_progress(const InputArgs& input, const Console& console);
// Warns about thread declarations that matched no contact (a misplaced point, a missing hole).
void warn_unused_threads(const Assembly& assembly, const ConnectionGraph& graph,
                         const Console& console);

}  // namespace grasp::cli
