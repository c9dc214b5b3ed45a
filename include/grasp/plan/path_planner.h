// PATH-PLAN (thesis §3.5): asked when a subassembly is locally free but no simple motion
// separates it. Answers are values: Movable (a path not given), Path (a given path), Not
// Movable, Constrained (S1' ⊆ S1 and S2' ⊆ S2 that no path separates), plus Not Known when the
// planner has no answer (no recorded answer, time limit, cancelled, end of input).
// Implementations, chosen by name: "answers=FILE" (recorded answers), "ask" (a person is the
// path-planning expert). "off" (the thesis' path planning turned off: nothing is movable) is no
// planner at all: make_path_planner returns null, and PlanRequest::path_planner = nullptr means
// off — one form only.
//
//   grasp::AskPathPlanner person(std::cin, std::cerr, part_names);
//   grasp::PathResult r = person.query({s1, s2});
//   if (r.answer == grasp::PathAnswer::constrained) prune(r.constrained_first,
//   r.constrained_second);
//
// Answers file (JSON, parts by name; the pair is unordered, `path` moves `first`):
//   [{"first": ["lid"], "second": ["box", "cargo"], "answer": "movable"},
//    {"first": ["cargo"], "second": ["box"], "answer": "not movable"},
//    {"first": ["a", "b"], "second": ["c"], "answer": "constrained",
//     "constrained_first": ["a"], "constrained_second": ["c"]},
//    {"first": ["a"], "second": ["b"], "answer": "path",
//     "poses": [{"position": [0, 0, 0], "quaternion": [1, 0, 0, 0]}]}]    (quaternion w, x, y, z)
#pragma once

#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"
#include "grasp/plan/interrupt.h"
#include "grasp/plan/separability.h"

namespace grasp {

enum class PathAnswer { movable, path, not_movable, constrained, not_known };
// "movable", "path", "not movable", "constrained", "not known".
[[nodiscard]] std::string_view to_string(PathAnswer a);

struct PathQuery {
  PartSet first, second;  // disjoint, non-empty
  // Longest time the planner may take, seconds (default 10; a person answering is not
  // timed). Planners that cannot meet it answer not_known.
  double time_limit = 10.0;
  Interrupt interrupt;  // checked by automatic planners while they work
};

struct PathResult {
  PathAnswer answer = PathAnswer::not_known;
  // movable: Motion::unspecified(); path: the path. Travelled by `moving`.
  Motion motion;
  MovingSide moving = MovingSide::first;
  // constrained: the constraining subsets of the query's first and second sets.
  PartSet constrained_first, constrained_second;
  std::string reason;
};

class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual PathResult query(const PathQuery& q) = 0;
};

// Recorded answers. Throws grasp::Error naming the file and line for a file that cannot be read
// or parsed, an unknown part name, overlapping sets or a bad answer.
class AnswersPathPlanner final : public PathPlanner {
 public:
  AnswersPathPlanner(const std::filesystem::path& file, std::vector<std::string> part_names);
  // The same, from text (`source` names it in messages).
  AnswersPathPlanner(std::string_view text, const std::string& source,
                     std::vector<std::string> part_names);
  [[nodiscard]] std::string_view name() const override { return "answers"; }
  // The recorded answer for the unordered pair {q.first, q.second}, or not_known.
  [[nodiscard]] PathResult query(const PathQuery& q) override;
  [[nodiscard]] std::size_t size() const { return answers_.size(); }

 private:
  void parse(std::string_view text, const std::string& source);
  std::vector<std::string> names_;
  // Keyed by (first, second) as recorded.
  std::map<std::pair<PartSet, PartSet>, PathResult> answers_;
};

// Asks a person: prints both sets by name to `out`, reads a line from `in`:
//   movable | not movable | constrained NAMES / NAMES
// (the constraining parts of the first set, a slash, those of the second; names separated by
// commas, or by blanks when no name holds one), and asks again after anything else. At the
// end of input it says so once and answers not_known to this and every later query without
// asking.
class AskPathPlanner final : public PathPlanner {
 public:
  AskPathPlanner(std::istream& in, std::ostream& out, std::vector<std::string> part_names);
  [[nodiscard]] std::string_view name() const override { return "ask"; }
  [[nodiscard]] PathResult query(const PathQuery& q) override;

 private:
  std::istream& in_;
  std::ostream& out_;
  std::vector<std::string> names_;
  bool ended_ = false;
};

// "off" (null), "ask" (standard input and error are the caller's to pass) or "answers=FILE".
[[nodiscard]] std::unique_ptr<PathPlanner> make_path_planner(std::string_view spec,
                                                             std::vector<std::string> part_names,
                                                             std::istream& in, std::ostream& out);

}  // namespace grasp
