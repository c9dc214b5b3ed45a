// `grasp sequences --pes FILE`: the linear sequences a precedence-expression file describes,
// regenerated and counted without geometry (thesis §7.2.4; docs/cli.md).
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "grasp/model/error.h"
#include "grasp/plan/precedence_file.h"

namespace grasp::cli {

namespace {

int part_named(const PrecedenceFile& f, const std::string& name, const char* option) {
  for (std::size_t i = 0; i < f.parts.size(); ++i)
    if (f.parts[i] == name) return static_cast<int>(i);
  std::string known;
  for (const std::string& p : f.parts) known += (known.empty() ? "" : ", ") + ("'" + p + "'");
  throw UsageError(std::string(option) + ": no part '" + name + "' in " + f.assembly +
                   " (parts: " + known + ")");
}

nlohmann::ordered_json set_json(const PartSet& s) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  s.for_each([&](int i) { a.push_back(i); });
  return a;
}

}  // namespace

void add_sequences_command(CLI::App& app, SequencesArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "sequences",
      "The linear sequences a precedence-expression file describes (grasp plan --method linear "
      "--emit-pes FILE.json), regenerated, counted and queried without geometry (thesis §7.2.4)");
  cmd->add_option("--pes", args.pes, "The precedence-expression file (JSON)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--before", args.before,
                  "P,Q: how many sequences add part P before part Q (names as in the file)")
      ->type_name("P,Q");
  cmd->add_option("--last", args.last, "P: how many sequences add part P last (repeatable)")
      ->type_name("P");
  cmd->add_option("--json", args.json, "Write the results as JSON to OUT ('-': standard output)")
      ->type_name("OUT");
  cmd->add_flag("-q,--quiet", args.quiet, "No words on standard error with --json -");
}

int run_sequences(const SequencesArgs& args, const Console& console) {
  const PrecedenceFile f = read_precedence_json(args.pes);
  int first = -1, second = -1;
  if (args.before) {
    const std::size_t comma = args.before->find(',');
    if (comma == std::string::npos)
      throw UsageError("--before needs two part names separated by a comma, P,Q");
    first = part_named(f, args.before->substr(0, comma), "--before");
    second = part_named(f, args.before->substr(comma + 1), "--before");
    if (first == second) throw UsageError("--before: P and Q must be different parts");
  }
  std::vector<int> last;
  for (const std::string& name : args.last) last.push_back(part_named(f, name, "--last"));

  std::int64_t evaluations = 0;
  const AndOrGraph g = regenerate_linear_graph(f, &evaluations);
  std::size_t expressions = 0;
  for (const auto& l : f.expressions) expressions += l.size();
  const std::string count = g.tree_count_string();

  std::ostringstream words;
  words << f.assembly << ": " << count << " linear assembly sequence"
        << (count == "1" ? "" : "s") << ", regenerated from " << expressions
        << " precedence expressions alone (" << g.node_count() << " subassemblies, "
        << g.arc_count() << " operations, " << evaluations << " evaluations).\n";
  nlohmann::ordered_json j;
  j["assembly"] = f.assembly;
  j["parts"] = f.parts;
  j["expressions"] = expressions;
  j["evaluations"] = evaluations;
  j["sequences"] = count;
  nlohmann::ordered_json queries = nlohmann::ordered_json::array();
  if (args.before) {
    const std::string k = sequences_adding_before(g, first, second).get_str();
    words << "'" << f.parts[first] << "' is added before '" << f.parts[second] << "' in " << k
          << " of them" << (k == "0" ? ": never.\n" : ".\n");
    queries.push_back({{"before", {f.parts[first], f.parts[second]}},
                       {"sequences", k},
                       {"ever", k != "0"}});
  }
  for (const int p : last) {
    const std::string k = sequences_adding_last(g, p).get_str();
    words << "'" << f.parts[p] << "' is added last in " << k << " of them.\n";
    queries.push_back({{"last", f.parts[p]}, {"sequences", k}});
  }
  j["queries"] = std::move(queries);
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (int i = 0; i < g.node_count(); ++i) nodes.push_back(set_json(g.node(i)));
  nlohmann::ordered_json arcs = nlohmann::ordered_json::array();
  for (int i = 0; i < g.arc_count(); ++i) {
    const AndArc& a = g.arc(i);
    arcs.push_back({{"node", a.parent},
                    {"moving", set_json(g.node(a.moving))},
                    {"still", set_json(g.node(a.still))}});
  }
  j["graph"] = {{"nodes", std::move(nodes)}, {"arcs", std::move(arcs)}};

  if (args.json) {
    const std::string text = j.dump(1) + "\n";
    if (*args.json == "-") {
      std::cout << text << std::flush;
      if (!console.quiet() && !args.quiet) std::cerr << words.str() << std::flush;
      return 0;
    }
    std::ofstream out(*args.json, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(*args.json, "cannot open the json output file for writing");
    out << text;
    if (!out) throw Error(*args.json, "cannot write the output");
  }
  std::cout << words.str() << std::flush;
  return 0;
}

}  // namespace grasp::cli
