// The thesis-style table of the example products (Table 4.1's Node / Tree / Graph times, Table
// 6.5's geometric calls, on the assemblies of App. B as we modelled them): for every example in
// data/assemblies/ and every DECOMPOSE method of grasp::decomposer_names(), one Markdown row with
// parts n, links m, point-plane constraints k, and
//   - node:  one DECOMPOSE of the root (the whole assembly) with a fresh SEPARABLE,
//   - tree:  grasp::plan with GraphMode::one (the first complete AND-tree),
//   - graph: grasp::plan with GraphMode::full, or "too large" with the graph reached in the limit.
// Each phase starts from scratch (fresh sweep and freedom caches) under its own deadline
// (--limit, default 60 s); a phase under 1 s is run 5 times and the median reported.
// A plain program, not Google Benchmark, because every run needs a deadline and a partial answer.
// Cost: up to three limits per (example, method), plus loading and COMPLETE-ASSEMBLY.
//
//   scripts/bench-products                        # builds Release, prints the table
//   build/bin/grasp_products_table --limit 10 --only crate,transmission-11
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/io/load.h"
#include "grasp/model/assembly.h"
#include "grasp/model/part_set.h"
#include "grasp/plan/interrupt.h"
#include "grasp/plan/path_planner.h"
#include "grasp/plan/planner.h"
#include "grasp/plan/planning_context.h"
#include "grasp/sweep/valid_motion.h"

#ifndef GRASP_BUILD_TYPE
#define GRASP_BUILD_TYPE ""
#endif

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kRepeatBelow = 1.0;  // seconds: shorter phases are timed as a median
constexpr int kRepeats = 5;
constexpr double kHeartbeat = 10.0;  // seconds between progress lines within one phase

struct Options {
  double limit = 60.0;
  std::vector<std::string> only;     // file-name substrings; empty: every example
  std::vector<std::string> methods;  // empty: every decomposer
  bool linear = false;               // Tables 6.4-6.5 instead: the linear method's seven modes
  bool questions = false;            // Tables 6.6-6.7 instead: path-planner questions
};

// Command line (CLI11, as the grasp program): bad options exit 2 with CLI11's message.
Options parse(int argc, char** argv) {
  Options o;
  const std::vector<std::string> known = grasp::decomposer_names();
  std::string methods_known;
  for (const std::string& n : known) methods_known += (methods_known.empty() ? "" : ", ") + n;
  CLI::App app(
      "Prints the Markdown table of the example products (data/assemblies/): for every example "
      "and DECOMPOSE method, the time to partition the root, to find one AND-tree and to build "
      "the full AND/OR graph, with graph sizes and geometric calls. Progress goes to standard "
      "error, the table to standard output.",
      "grasp_products_table");
  app.add_option("--limit", o.limit, "deadline of each phase in seconds (default 60)")
      ->type_name("SECONDS")
      ->check(CLI::Validator(
          [](const std::string& v) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            return *end == '\0' && x > 0.0 && std::isfinite(x)
                       ? std::string()
                       : "'" + v + "' is not a positive number of seconds";
          },
          "", "positive"));
  app.add_option("--only", o.only, "only examples whose file name contains SUBSTRING")
      ->delimiter(',')
      ->type_name("SUBSTRING");
  app.add_option("--method", o.methods, "only these methods; known: " + methods_known)
      ->delimiter(',')
      ->check(CLI::IsMember(known))
      ->type_name("NAME");
  app.add_flag("--linear", o.linear,
               "print the linear method's table instead (thesis Tables 6.4-6.5): geometric calls "
               "and time for one sequence and for the full linear graph, without precedence "
               "expressions and with local and global simple, contact and descriptive ones");
  app.add_flag("--questions", o.questions,
               "print the path-planner questions table instead (thesis Tables 6.6-6.7): the "
               "linear method with hybrid motions, a scripted answerer deciding what its sweeps "
               "cannot by 26 translations, answering yes/no or naming one blocker per direction");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
  if (o.methods.empty()) o.methods = known;
  return o;
}

// ---- formatting ----

std::string seconds_text(double s) {
  char b[32];
  if (s >= 100.0) {
    std::snprintf(b, sizeof b, "%.0f", s);
  } else if (s >= 10.0) {
    std::snprintf(b, sizeof b, "%.1f", s);
  } else {
    std::snprintf(b, sizeof b, "%#.3g", s);
  }
  return b;
}

// Plain below 10 000, else groups of three digits separated by thin spaces (SI style).
std::string count_text(const std::string& digits) {
  if (digits.size() < 5) return digits;
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += "\u2009";
    out += digits[i];
  }
  return out;
}
std::string count_text(std::int64_t n) { return count_text(std::to_string(n)); }

// AND-tree counts grow like n!: more than 12 digits are shown as 1.23e45.
std::string big_count_text(const std::string& digits) {
  if (digits.size() <= 12) return count_text(digits);
  std::string out = digits.substr(0, 1) + "." + digits.substr(1, 2);
  return out + "e" + std::to_string(digits.size() - 1);
}

std::string limit_text(double limit) {
  char b[32];
  std::snprintf(b, sizeof b, "> %g s", limit);
  return b;
}

// A table cell: no pipes or line breaks.
std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// ---- timing ----

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs `phase` once; when it completed in under kRepeatBelow, kRepeats times in all, and returns
// the run with the median time (the counts are the same on every run: planning is deterministic).
template <class Outcome>
Outcome measured(const std::function<Outcome()>& phase) {
  Outcome first = phase();
  if (first.interrupted || first.seconds >= kRepeatBelow) return first;
  std::vector<Outcome> runs{std::move(first)};
  for (int i = 1; i < kRepeats; ++i) runs.push_back(phase());
  std::sort(runs.begin(), runs.end(),
            [](const Outcome& a, const Outcome& b) { return a.seconds < b.seconds; });
  return runs[runs.size() / 2];
}

// Prints "<label>: <what>" to stderr at most every kHeartbeat seconds of a long phase.
class Heartbeat {
 public:
  explicit Heartbeat(std::string label) : label_(std::move(label)), start_(Clock::now()) {}
  void beat(const std::string& what) {
    const double t = since(start_);
    if (t < next_) return;
    next_ = t + kHeartbeat;
    std::cerr << "  " << label_ << ": " << seconds_text(t) << " s, " << what << std::endl;
  }

 private:
  std::string label_;
  Clock::time_point start_;
  double next_ = kHeartbeat;
};

struct NodeOutcome {
  double seconds = 0.0;
  bool interrupted = false;
  std::size_t feasible = 0;
  std::uint64_t candidates = 0;
  std::int64_t geometric_calls = 0;
};

// The run's request: the method, hybrid motions, connected partitionings, a deadline.
grasp::PlanRequest request_for(const std::string& method, grasp::GraphMode mode, double limit) {
  grasp::PlanRequest rq;
  rq.method = grasp::parse_method(method);
  rq.graph = mode;
  rq.separable.motions = grasp::MotionModel::hybrid;
  rq.decompose.connected = true;
  rq.interrupt = grasp::Interrupt::after(
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit)));
  return rq;
}

// DECOMPOSE of the root in a fresh planning context, as plan() sets it up.
NodeOutcome partition_root(const grasp::Assembly& a, const grasp::ConnectionGraph& g,
                           const std::string& method, double limit, Heartbeat& heartbeat) {
  grasp::PlanRequest rq = request_for(method, grasp::GraphMode::full, limit);
  rq.progress = [&heartbeat](const grasp::PlanProgress& p) {
    heartbeat.beat(std::to_string(p.candidates) + " candidates");
  };
  grasp::PlanningContext context(a, g, rq);
  const grasp::NodeDecomposition d =
      grasp::decompose_node(context, grasp::PartSet::all(g.part_count));
  NodeOutcome o;
  o.seconds = d.seconds;
  o.interrupted = d.result.interrupted;
  o.feasible = d.result.feasible.size();
  o.candidates = d.result.stats.candidates;
  o.geometric_calls = d.separable.geometric_calls();
  return o;
}

struct PlanOutcome {
  double seconds = 0.0;
  bool interrupted = false;
  grasp::ExpandStatus status = grasp::ExpandStatus::complete;
  std::string reason;
  std::size_t operations = 0;
  int nodes = 0, arcs = 0;
  std::string trees;
  std::int64_t geometric_calls = 0;
  grasp::LinearStats linear;  // the linear method's counters
};

PlanOutcome plan_once(const grasp::Assembly& a, const grasp::ConnectionGraph& g,
                      grasp::PlanRequest o, Heartbeat& heartbeat) {
  const grasp::GraphMode mode = o.graph;
  o.progress = [&heartbeat](const grasp::PlanProgress& p) {
    heartbeat.beat(std::to_string(p.nodes) + " nodes, " + std::to_string(p.arcs) + " arcs, " +
                   std::to_string(p.candidates) + " candidates");
  };
  const auto t0 = Clock::now();
  const grasp::PlanResult r = grasp::plan(a, g, o);
  PlanOutcome out;
  out.seconds = since(t0);
  out.status = r.status;
  out.interrupted = r.status == grasp::ExpandStatus::interrupted;
  out.reason = r.reason;
  out.operations = r.sequence.size();
  out.nodes = r.graph.node_count();
  out.arcs = r.graph.arc_count();
  if (mode == grasp::GraphMode::full && !out.interrupted) out.trees = r.graph.tree_count_string();
  out.geometric_calls = r.stats.geometric_calls();
  out.linear = r.stats.expand.linear;
  return out;
}

// Operations of a complete sequence: one per part, less one, less those inside fixed groups
// (a group is a leaf of the graph).
std::size_t expected_operations(const grasp::Assembly& a) {
  std::size_t n = a.parts.size() > 0 ? a.parts.size() - 1 : 0;
  for (const grasp::PartSet& group : grasp::fixed_groups(a))
    n -= static_cast<std::size_t>(group.size() - 1);
  return n;
}

// ---- examples ----

struct Example {
  std::string file;  // name in data/assemblies/
  std::optional<grasp::Assembly> assembly;
  std::optional<grasp::ConnectionGraph> graph;
  std::string error;  // loading or contacts failed
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The example files: every file with a loadable extension, except a CAD or mesh file whose
// .grasp.json twin (same stem) exists; the skipped ones are returned in `twins`.
std::vector<std::string> example_files(const fs::path& dir, std::vector<std::string>& twins) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> files;
  for (const std::string& name : names) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::string stem;
    for (const std::string& ext : grasp::supported_extensions()) {
      if (ends_with(lower, ext)) {
        stem = name.substr(0, name.size() - ext.size());
        if (ext != ".grasp.json" && fs::exists(dir / (stem + ".grasp.json"))) stem.clear();
        if (stem.empty()) twins.push_back(name);
        break;
      }
    }
    if (!stem.empty()) files.push_back(name);
  }
  return files;
}

bool selected(const std::string& file, const Options& o) {
  if (o.only.empty()) return true;
  return std::any_of(o.only.begin(), o.only.end(),
                     [&file](const std::string& s) { return file.find(s) != std::string::npos; });
}

std::string short_name(const std::string& file) {
  return ends_with(file, ".grasp.json") ? file.substr(0, file.size() - 11) : file;
}

// ---- one row ----

struct Row {
  std::string example, n, m, k, method, node, tree, tree_calls, graph, nodes, arcs, trees,
      graph_calls;
};

void print_row(const Row& r) {
  const std::vector<std::string> cells{r.example, r.n,     r.m,          r.k,     r.method,
                                       r.node,    r.tree,  r.tree_calls, r.graph, r.nodes,
                                       r.arcs,    r.trees, r.graph_calls};
  std::cout << "|";
  for (const std::string& c : cells) std::cout << " " << cell(c) << " |";
  std::cout << "\n";
}

std::string error_text(const std::exception& e) { return std::string("error: ") + e.what(); }

Row measure(const Example& ex, const std::string& method, double limit, int index, int total) {
  const grasp::Assembly& a = *ex.assembly;
  const grasp::ConnectionGraph& g = *ex.graph;
  Row row;
  row.example = short_name(ex.file);
  row.n = std::to_string(a.parts.size());
  row.m = std::to_string(g.links.size());
  row.k = count_text(static_cast<std::int64_t>(g.constraint_count()));
  row.method = method;
  const std::string label =
      "[" + std::to_string(index) + "/" + std::to_string(total) + "] " + row.example + " " + method;

  try {
    Heartbeat hb(label + " node");
    const NodeOutcome node =
        measured<NodeOutcome>([&] { return partition_root(a, g, method, limit, hb); });
    const std::string counts = std::to_string(node.feasible) + "/" +
                               count_text(static_cast<std::int64_t>(node.candidates));
    row.node = node.interrupted ? limit_text(limit) + " (" + counts + " so far)"
                                : seconds_text(node.seconds) + " (" + counts + ")";
  } catch (const std::exception& e) {
    row.node = error_text(e);
  }
  std::cerr << label << " node: " << row.node << std::endl;

  try {
    Heartbeat hb(label + " tree");
    const PlanOutcome tree = measured<PlanOutcome>(
        [&] { return plan_once(a, g, request_for(method, grasp::GraphMode::one, limit), hb); });
    const std::size_t expected = expected_operations(a);
    if (tree.interrupted) {
      row.tree = limit_text(limit);
      row.tree_calls = "≥ " + count_text(tree.geometric_calls);
    } else {
      row.tree_calls = count_text(tree.geometric_calls);
      if (tree.status == grasp::ExpandStatus::no_sequence) {
        row.tree = "no sequence: " + tree.reason;
      } else if (tree.operations != expected) {
        row.tree = "incomplete: " + std::to_string(tree.operations) + " of " +
                   std::to_string(expected) + " operations";
      } else {
        row.tree = seconds_text(tree.seconds);
      }
    }
  } catch (const std::exception& e) {
    row.tree = error_text(e);
  }
  std::cerr << label << " tree: " << row.tree << ", " << row.tree_calls << " geometric calls"
            << std::endl;

  try {
    Heartbeat hb(label + " graph");
    const PlanOutcome full = measured<PlanOutcome>(
        [&] { return plan_once(a, g, request_for(method, grasp::GraphMode::full, limit), hb); });
    if (full.interrupted) {
      // The rate the graph grew at until the limit: how far beyond reach the full graph is.
      const double rate = full.seconds > 0 ? static_cast<double>(full.arcs) / full.seconds : 0.0;
      row.graph = "too large (" + limit_text(limit) + "; " +
                  count_text(static_cast<std::int64_t>(std::llround(rate))) + " AND-arcs/s)";
      row.nodes = "≥ " + count_text(full.nodes);
      row.arcs = "≥ " + count_text(full.arcs);
      row.trees = "—";
      row.graph_calls = "≥ " + count_text(full.geometric_calls);
    } else {
      row.graph = seconds_text(full.seconds);
      row.nodes = count_text(full.nodes);
      row.arcs = count_text(full.arcs);
      row.trees = big_count_text(full.trees);
      row.graph_calls = count_text(full.geometric_calls);
    }
  } catch (const std::exception& e) {
    row.graph = error_text(e);
  }
  std::cerr << label << " graph: " << row.graph << ", " << row.nodes << " nodes, " << row.arcs
            << " arcs, " << row.trees << " trees" << std::endl;
  return row;
}

// ---- the linear table (Tables 6.4-6.5) ----

struct PeMode {
  grasp::PeKind pe;
  grasp::PeScope scope;
};
std::vector<PeMode> pe_modes() {
  std::vector<PeMode> out{{grasp::PeKind::none, grasp::PeScope::global}};
  for (grasp::PeScope sc : {grasp::PeScope::local, grasp::PeScope::global})
    for (grasp::PeKind k :
         {grasp::PeKind::simple, grasp::PeKind::contact, grasp::PeKind::descriptive})
      out.push_back({k, sc});
  return out;
}

std::string pe_mode_text(const PeMode& m) {
  if (m.pe == grasp::PeKind::none) return "none";
  return std::string(grasp::to_string(m.scope)) + " " + std::string(grasp::to_string(m.pe));
}

// One row per mode: the first sequence and the full linear graph, each from scratch.
void measure_linear(const Example& ex, double limit, int index, int total) {
  const grasp::Assembly& a = *ex.assembly;
  const grasp::ConnectionGraph& g = *ex.graph;
  const std::string name = short_name(ex.file);
  for (const PeMode& m : pe_modes()) {
    const std::string label = "[" + std::to_string(index) + "/" + std::to_string(total) + "] " +
                              name + " " + pe_mode_text(m);
    std::vector<std::string> cells{name, std::to_string(a.parts.size()), pe_mode_text(m)};
    for (const grasp::GraphMode mode : {grasp::GraphMode::one, grasp::GraphMode::full}) {
      try {
        grasp::PlanRequest rq = request_for("linear", mode, limit);
        rq.linear = {m.pe, m.scope};
        Heartbeat hb(label + (mode == grasp::GraphMode::one ? " one" : " graph"));
        const PlanOutcome o = measured<PlanOutcome>([&] { return plan_once(a, g, rq, hb); });
        const std::string calls = count_text(o.linear.geometric_calls);
        if (o.interrupted) {
          cells.push_back("≥ " + calls);
          cells.push_back(limit_text(limit));
        } else {
          cells.push_back(calls);
          cells.push_back(o.status == grasp::ExpandStatus::no_sequence ? "no sequence"
                                                                       : seconds_text(o.seconds));
        }
        if (mode == grasp::GraphMode::full) {
          const std::string at_least = o.interrupted ? "≥ " : "";
          cells.push_back(at_least + count_text(o.nodes));
          cells.push_back(at_least + count_text(o.arcs));
          cells.push_back(o.interrupted ? "—" : big_count_text(o.trees));
          cells.push_back(count_text(o.linear.pe_created));
          cells.push_back(count_text(o.linear.root_sweeps));
        }
      } catch (const std::exception& e) {
        cells.push_back(error_text(e));
        cells.push_back("");
      }
    }
    std::cerr << label << ": one " << cells[3] << " calls, graph " << cells[5] << " calls"
              << std::endl;
    std::cout << "|";
    for (const std::string& c : cells) std::cout << " " << cell(c) << " |";
    std::cout << "\n" << std::flush;
  }
}

// ---- the questions table (Tables 6.6-6.7) ----

// A scripted path planner that knows the answers of a model of its own: the query's first side
// leaves the second when one of the 26 translations along the lattice directions (coordinates
// in −1…1) sweeps it free. That model is monotone — a translation blocked by some parts stays
// blocked while they are present — so its constraining sets are exact: naming one blocker per
// direction, "not movable while these are present" holds in every subassembly holding them,
// and a planner that remembers the answer must build the graph the yes/no answers give (the
// table checks it). Yes/no: movable along the first free direction, or not movable.
class TranslationAnswerer final : public grasp::PathPlanner {
 public:
  TranslationAnswerer(const grasp::Assembly& a, const grasp::ConnectionGraph& g, bool name_parts)
      : context_(a, g), name_(name_parts) {
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x != 0 || y != 0 || z != 0) directions_.push_back(grasp::Vec3(x, y, z).normalized());
  }
  [[nodiscard]] std::string_view name() const override { return "26 translations"; }
  grasp::PathResult query(const grasp::PathQuery& q) override {
    grasp::PathResult r;
    grasp::PartSet blockers(q.second.universe());
    for (const grasp::Vec3& d : directions_) {
      const grasp::Motion m = grasp::Motion::translation(d);
      const grasp::SweepResult s = context_.sweeper().valid_motion(q.first, q.second, m);
      if (s.free()) {
        r.answer = grasp::PathAnswer::movable;
        r.motion = m;
        r.moving = grasp::MovingSide::first;
        return r;
      }
      blockers.insert(s.blocking.front().still);  // one blocker of this direction suffices
    }
    if (!name_) {
      r.answer = grasp::PathAnswer::not_movable;
      return r;
    }
    r.answer = grasp::PathAnswer::constrained;
    r.constrained_first = q.first;
    r.constrained_second = blockers;
    return r;
  }

 private:
  grasp::PlanningContext context_;
  std::vector<grasp::Vec3> directions_;
  bool name_;
};

struct QuestionOutcome {
  double seconds = 0.0;
  bool interrupted = false;
  bool found = false;  // a complete sequence (one) / graph
  std::int64_t questions = 0, calls = 0;
  int nodes = 0, arcs = 0;
  std::set<std::pair<grasp::PartSet, grasp::PartSet>> graph;  // (node, lower side)
};

QuestionOutcome ask_once(const grasp::Assembly& a, const grasp::ConnectionGraph& g, const PeMode& m,
                         bool name_parts, grasp::GraphMode mode, double limit) {
  TranslationAnswerer answerer(a, g, name_parts);
  grasp::PlanRequest rq = request_for("linear", mode, limit);
  rq.linear = {m.pe, m.scope};
  rq.path_planner = &answerer;
  const auto t0 = Clock::now();
  const grasp::PlanResult r = grasp::plan(a, g, rq);
  QuestionOutcome o;
  o.seconds = since(t0);
  o.interrupted = r.status == grasp::ExpandStatus::interrupted;
  o.found = !r.sequence.empty();
  o.questions = r.stats.separable.path_queries;
  o.calls = r.stats.expand.linear.geometric_calls;
  o.nodes = r.graph.node_count();
  o.arcs = r.graph.arc_count();
  for (int i = 0; i < r.graph.arc_count(); ++i) {
    const grasp::AndArc& arc = r.graph.arc(i);
    const grasp::PartSet& x = r.graph.node(arc.moving);
    const grasp::PartSet& y = r.graph.node(arc.still);
    o.graph.insert({r.graph.node(arc.parent), x < y ? x : y});
  }
  return o;
}

// One row per (expressions, answers): questions and geometric calls for the first sequence and
// for the full linear graph, and whether the graph is the yes/no one's.
void measure_questions(const Example& ex, double limit, int index, int total) {
  const grasp::Assembly& a = *ex.assembly;
  const grasp::ConnectionGraph& g = *ex.graph;
  const std::string name = short_name(ex.file);
  const std::vector<PeMode> modes{{grasp::PeKind::none, grasp::PeScope::global},
                                  {grasp::PeKind::descriptive, grasp::PeScope::local},
                                  {grasp::PeKind::descriptive, grasp::PeScope::global}};
  std::optional<QuestionOutcome> reference;  // none, yes/no: the graph every row must equal
  for (const PeMode& m : modes) {
    for (const bool name_parts : {false, true}) {
      const std::string answers = name_parts ? "constrain" : "yes/no";
      const std::string label = "[" + std::to_string(index) + "/" + std::to_string(total) + "] " +
                                name + " " + pe_mode_text(m) + " " + answers;
      std::vector<std::string> cells{name, std::to_string(a.parts.size()), pe_mode_text(m),
                                     answers};
      try {
        const QuestionOutcome one = ask_once(a, g, m, name_parts, grasp::GraphMode::one, limit);
        const QuestionOutcome full = ask_once(a, g, m, name_parts, grasp::GraphMode::full, limit);
        if (!one.interrupted && one.questions == 0 && !reference) {
          std::cerr << label << ": the sweeps decide everything; no row" << std::endl;
          return;
        }
        const std::string more = one.interrupted ? "≥ " : "";
        cells.push_back(more + count_text(one.questions));
        cells.push_back(more + count_text(one.calls));
        cells.push_back(one.interrupted ? limit_text(limit)
                        : one.found     ? seconds_text(one.seconds)
                                        : "no sequence");
        const std::string at_least = full.interrupted ? "≥ " : "";
        cells.push_back(at_least + count_text(full.questions));
        cells.push_back(at_least + count_text(full.calls));
        cells.push_back(full.interrupted ? limit_text(limit) : seconds_text(full.seconds));
        cells.push_back(at_least + count_text(full.nodes));
        cells.push_back(at_least + count_text(full.arcs));
        if (!reference && !full.interrupted) reference = full;
        cells.push_back(full.interrupted || !reference   ? "—"
                        : full.graph == reference->graph ? "yes"
                                                         : "no");
      } catch (const std::exception& e) {
        cells.push_back(error_text(e));
      }
      std::cerr << label << " done" << std::endl;
      std::cout << "|";
      for (const std::string& c : cells) std::cout << " " << cell(c) << " |";
      std::cout << "\n" << std::flush;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  const fs::path dir = GRASP_DATA_DIR "/assemblies";

  std::vector<std::string> twins;
  std::vector<Example> examples;
  try {
    for (const std::string& f : example_files(dir, twins))
      if (selected(f, options)) examples.push_back({f, std::nullopt, std::nullopt, {}});
  } catch (const std::exception& e) {
    std::cerr << "grasp_products_table: cannot list " << dir.string() << ": " << e.what() << "\n";
    return 1;
  }
  if (examples.empty()) {
    std::cerr << "grasp_products_table: no example matches --only\n";
    return 2;
  }

  for (Example& ex : examples) {
    const auto t0 = Clock::now();
    try {
      grasp::LoadResult loaded = grasp::load_assembly(dir / ex.file);
      for (const std::string& w : loaded.warnings)
        std::cerr << "warning: " << ex.file << ": " << w << "\n";
      ex.assembly = std::move(loaded.assembly);
      ex.graph = grasp::complete_assembly(*ex.assembly);
    } catch (const std::exception& e) {
      ex.error = error_text(e);
    }
    std::cerr << "loaded " << ex.file << " in " << seconds_text(since(t0)) << " s"
              << (ex.error.empty() ? "" : ": " + ex.error) << std::endl;
  }
  // Small to large, as the thesis orders its tables; examples that failed to load go last.
  std::stable_sort(examples.begin(), examples.end(), [](const Example& x, const Example& y) {
    const std::size_t nx = x.assembly ? x.assembly->parts.size() : SIZE_MAX;
    const std::size_t ny = y.assembly ? y.assembly->parts.size() : SIZE_MAX;
    return nx < ny;
  });

#ifdef NDEBUG
  const std::string assertions = "NDEBUG";
#else
  const std::string assertions = "assertions on";
#endif
  std::string build = GRASP_BUILD_TYPE;
  build = (build.empty() ? "" : build + " build ") + "(" + assertions + ")";
  std::string skipped;
  for (std::size_t i = 0; i < twins.size(); ++i)
    skipped += (i > 0 ? (i + 1 == twins.size() ? " and " : ", ") : "") + twins[i];

  if (options.questions) {
    std::cout << "Path-planner questions (thesis Tables 6.6-6.7) on the example products of "
                 "data/assemblies/ where sweeps alone cannot decide: the linear method with "
                 "hybrid motions, connected subassemblies; a part locally free whose every "
                 "motion tried collides is a question, answered by a scripted planner that "
                 "decides it by sweeping the 26 lattice translations (a monotone model, so its "
                 "constraining sets are exact), either yes/no or naming one blocker per "
                 "direction. "
              << build << "; limit " << options.limit
              << " s per run. questions: path-planner queries; GC: geometric calls; same "
                 "graph: the full graph equals the one with no expressions and yes/no answers "
                 "(arcs, whatever their motions).\n\n"
              << "| example | n | PEs | answers | one: questions | one: GC | one s | graph: "
                 "questions | graph: GC | graph s | nodes | AND-arcs | same graph |\n"
              << "| --- | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
                 "---: | --- |\n"
              << std::flush;
    int index = 0;
    const int total = static_cast<int>(examples.size());
    for (const Example& ex : examples) {
      ++index;
      if (ex.error.empty()) measure_questions(ex, options.limit, index, total);
    }
    return 0;
  }
  if (options.linear) {
    std::cout << "The linear method (thesis ch. 6) on the example products of data/assemblies/, "
                 "smallest first. Hybrid motions, connected subassemblies; "
              << build << ", " << std::thread::hardware_concurrency() << " hardware threads; limit "
              << options.limit << " s per run; every run from scratch, one under " << kRepeatBelow
              << " s timed as the median of " << kRepeats
              << " runs. GC: geometric calls (MOVABLE questions answered by SEPARABLE, not by a "
                 "precedence expression), as in Tables 6.4-6.5; one: the first sequence (--graph "
                 "one); graph: the full linear AND/OR graph; PEs: expressions made; root sweeps: "
                 "the global expressions' extra sweeps against the whole product.\n\n"
              << "| example | n | PEs | one GC | one s | graph GC | graph s | nodes | AND-arcs | "
                 "AND-trees | PEs made | root sweeps |\n"
              << "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
                 "---: |\n"
              << std::flush;
    int index = 0;
    const int total = static_cast<int>(examples.size());
    for (const Example& ex : examples) {
      ++index;
      if (!ex.error.empty()) {
        std::cout << "| " << short_name(ex.file) << " | | | " << cell(ex.error) << " |\n";
        continue;
      }
      measure_linear(ex, options.limit, index, total);
    }
    return 0;
  }
  std::cout << "Example products of data/assemblies/, smallest first"
            << (skipped.empty()
                    ? ""
                    : " (skipped, as their .grasp.json twin is planned instead: " + skipped + ")")
            << ". Hybrid motions, connected partitionings; " << build << ", "
            << std::thread::hardware_concurrency() << " hardware threads; limit " << options.limit
            << " s per phase; every phase planned from scratch, one under " << kRepeatBelow
            << " s timed as the median of " << kRepeats << " runs.\n\n"
            << "n parts, m links (the thesis' contacts), k point-plane constraints. node: "
               "DECOMPOSE of the root (feasible partitionings/candidates); tree: the first "
               "AND-tree (--graph one); graph: the full AND/OR graph, or the part of it reached "
               "in the limit; calls: geometric calls (SEPARABLE calls that reached geometry).\n\n";
  std::cout << "| example | n | m | k | method | node s (partitions/candidates) | tree s | "
               "tree calls | graph s | nodes | AND-arcs | AND-trees | graph calls |\n";
  std::cout << "| --- | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
               "| ---: |\n";
  std::cout << std::flush;

  const int total = static_cast<int>(examples.size() * options.methods.size());
  int index = 0;
  for (const Example& ex : examples) {
    for (const std::string& method : options.methods) {
      ++index;
      if (!ex.error.empty()) {
        Row row;
        row.example = short_name(ex.file);
        row.method = method;
        row.node = ex.error;
        print_row(row);
      } else {
        print_row(measure(ex, method, options.limit, index, total));
      }
      std::cout << std::flush;
    }
  }
  return 0;
}
