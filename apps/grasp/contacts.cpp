// `grasp contacts FILE`: the connection graph (thesis Def. 3.1, App. A.2) in words, and as JSON
// with --json (docs/design.md "contacts --json"); parts that interpenetrate are reported as
// warnings.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "commands.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/model/error.h"
#include "grasp/report/connection_graph_report.h"

namespace grasp::cli {
void add_contacts_command(CLI::App& app, ContactsArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "contacts", "Find the contacts between the parts: the connection graph (thesis App. A.2)");
  add_input_file_option(*cmd, args.input);
  cmd->add_option("--json", args.json,
                  "Write the connection graph as JSON to OUT ('-': standard output, the words then "
                  "go to standard error)")
      ->type_name("OUT");
  cmd->add_option("--dot", args.dot, "Write the connection graph as Graphviz DOT to OUT")
      ->type_name("OUT");
  cmd->add_option("--html", args.html,
                  "Write a self-contained 3-D report of the parts and their connection graph to "
                  "OUT (opens offline in a browser)")
      ->type_name("OUT");
  add_contact_options(*cmd, args.contact);
  cmd->add_flag("-q,--quiet", args.input.quiet,
                "No progress line, and no words on standard error with --json -");
}

int run_contacts(const ContactsArgs& args, const Console& console) {
  // Option values are checked before the (possibly long) load.
  ContactOptions options = contact_options(args.contact);
  // An unwritable output file is found before the (possibly long) computation, not after it.
  JsonOutput json(args.json);

  if (args.dot && (args.dot->empty() || *args.dot == "-"))
    throw UsageError("--dot needs a file name");
  std::ofstream dot_file;
  if (args.dot) {
    dot_file.open(*args.dot, std::ios::binary | std::ios::trunc);
    if (!dot_file) throw Error(*args.dot, "cannot open the DOT output file for writing");
  }

  if (args.html && (args.html->empty() || *args.html == "-"))
    throw UsageError("--html needs a file name");
  std::ofstream html_file;
  if (args.html) {
    html_file.open(*args.html, std::ios::binary | std::ios::trunc);
    if (!html_file) throw Error(*args.html, "cannot open the html output file for writing");
  }

  const LoadResult loaded = load_with_progress(args.input, console);
  const Assembly& assembly = loaded.assembly;
  std::vector<std::string> warnings = loaded.warnings;

  ConnectionGraph graph;
  {
    Progress progress(console);
    options.progress = [&progress](double f) { progress.update("contacts", f); };
    graph = complete_assembly(assembly, options);
  }
  warn_unused_threads(assembly, graph, console);
  {
    // Interference means the model is wrong (or the tolerance too small): the contacts found are
    // still printed, but the user must know the blocking relations built on them are suspect.
    Progress progress(console);
    options.progress = [&progress](double f) { progress.update("interference", f); };
    for (const std::string& w : guessed_thread_warnings(assembly, graph)) {
      console.warning(assembly.source + ": " + w);
      warnings.push_back(assembly.source + ": " + w);
    }
    const std::vector<Interference> found =
        unexplained_interferences(assembly, graph, find_interferences(assembly, options));
    for (const Interference& i : found) {
      const std::string w = "parts '" + assembly.parts[i.a].name + "' and '" +
                            assembly.parts[i.b].name + "' interpenetrate by about " +
                            short_number(i.depth) + " (more than the tolerance " +
                            short_number(graph.tolerance) + ")";
      console.warning(w);
      warnings.push_back(w);
    }
    // Shown as the planner would use them with --allow-interference: interference links.
    record_interferences(graph, found);
  }

  if (args.dot) {
    write_connection_graph_dot(dot_file, assembly, graph);
    dot_file.close();
    if (!dot_file) throw Error(*args.dot, "cannot write the DOT output");
  }
  if (args.html) {
    html_file << report_html(
        contacts_report_data(assembly, graph, html_inputs(args.input), warnings));
    html_file.close();
    if (!html_file) throw Error(*args.html, "cannot write the html output");
  }
  if (json.wanted()) json.write(dump_json(connection_graph_json(assembly, graph)));
  if (json.to_stdout()) {
    if (!console.quiet()) {
      std::ostringstream words;
      write_connection_graph_text(words, assembly, graph);
      std::cerr << words.str() << std::flush;
    }
  } else {
    write_connection_graph_text(std::cout, assembly, graph);
    std::cout.flush();
  }
  if (!std::cout) throw Error("standard output", "write failed");
  return 0;
}

}  // namespace grasp::cli
