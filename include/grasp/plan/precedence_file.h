// The global precedence expressions of a linear plan as an implicit representation of all its
// linear sequences (thesis §7.2.4): written to a file (`grasp plan --emit-pes FILE`), read back
// and expanded into the linear AND/OR graph with no geometry at all (`grasp sequences --pes
// FILE`), and asked questions — how many sequences, is P ever added before Q, which sequences add
// P last — by dynamic programming over that graph, never by enumerating sequences.
//
//   grasp::PrecedenceFile f = grasp::precedence_file(decomposer, context);  // after planning
//   std::string json = grasp::write_precedence_json(f);
//   grasp::PrecedenceFile g = grasp::read_precedence_json(path);            // grasp::Error if bad
//   grasp::AndOrGraph graph = grasp::regenerate_linear_graph(g);
//   mpz_class n = graph.tree_count();                  // the linear sequences
//   mpz_class k = grasp::sequences_adding_before(graph, p, q);
//
// The file holds what DECOMPOSE of fig. 6.1 needs besides MOVABLE: the parts' names, the
// connection graph's adjacency (for CONNECTED), the declared units, whether splits must leave the
// rest connected; and every part's expressions in the order they were made, each evaluated in
// that order as MOVABLE of fig. 6.4 does. Only global contact and descriptive expressions decide
// every question the plan asked (simple ones say nothing when a part is stuck): regeneration stops
// with a grasp::Error naming the part and the subassembly an expression list cannot decide.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "grasp/plan/and_or_graph.h"
#include "grasp/plan/linear.h"
#include "grasp/plan/plan_request.h"
#include "grasp/plan/precedence.h"

namespace grasp {

struct PrecedenceFile {
  std::string assembly;  // where it came from (the input file)
  std::vector<std::string> parts;
  std::vector<PartSet> neighbours;  // per part, the connection graph's adjacency
  std::vector<PartSet> units;       // parts never separated (declared fixed groups)
  bool connected = true;            // DecomposeOptions::connected of the run
  PeKind kind = PeKind::descriptive;
  MotionModel motions = MotionModel::hybrid;
  struct Entry {
    PrecedenceExpression expression;
    std::int64_t evaluations = 0, hits = 0;  // in the planning run
  };
  std::vector<std::vector<Entry>> expressions;  // per part
};

// The global expressions of a finished linear planning run (the decomposer's, over `context`).
// Throws grasp::Error unless the run used global expressions.
[[nodiscard]] PrecedenceFile precedence_file(const LinearDecomposer& decomposer,
                                             const PlanningContext& context,
                                             const std::string& assembly);

// JSON (format "grasp-precedence-expressions", version 1; docs/cli.md) and readable text.
[[nodiscard]] std::string write_precedence_json(const PrecedenceFile& file);
[[nodiscard]] std::string write_precedence_text(const PrecedenceFile& file);
// Throws grasp::Error (naming `path`, and the entry) for a file that is not one, or whose sets
// name parts that do not exist.
[[nodiscard]] PrecedenceFile read_precedence_json(const std::filesystem::path& path);
[[nodiscard]] PrecedenceFile parse_precedence_json(const std::string& text,
                                                   const std::string& source);

// The linear AND/OR graph from the expressions alone: breadth first from the whole product,
// each part whose rest is connected decided by the first of its expressions that says T or F.
// `evaluations` (optional) counts the expressions evaluated.
[[nodiscard]] AndOrGraph regenerate_linear_graph(const PrecedenceFile& file,
                                                 std::int64_t* evaluations = nullptr);

// Over a linear AND/OR graph (node 0 the whole product): the number of its sequences (AND-trees)
// in which part `first` joins the product strictly before part `second` (the two parts of the
// first operation join together, neither before the other).
[[nodiscard]] mpz_class sequences_adding_before(const AndOrGraph& graph, int first, int second);
// The number of sequences that add `part` last (its removal is the root's operation).
[[nodiscard]] mpz_class sequences_adding_last(const AndOrGraph& graph, int part);

}  // namespace grasp
