// PATH-PLAN implementations (thesis §3.5): off, recorded answers, asking a person.
#include "grasp/plan/path_planner.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "grasp/model/error.h"

namespace grasp {
namespace {

const std::vector<std::string> kNames{"box", "cargo", "lid", "screw1", "screw2"};

PartSet named(std::initializer_list<const char*> names) {
  PartSet s(5);
  for (const char* n : names)
    for (int i = 0; i < 5; ++i)
      if (kNames[i] == n) s.insert(i);
  return s;
}

PathQuery pq(const PartSet& first, const PartSet& second) {
  PathQuery q;
  q.first = first;
  q.second = second;
  return q;
}

constexpr const char* kAnswers = R"([
  {"first": ["lid"], "second": ["box", "cargo"], "answer": "movable"},
  {"first": ["cargo"], "second": ["box"], "answer": "not movable"},
  {"first": ["lid", "cargo"], "second": ["box"], "answer": "constrained",
   "constrained_first": ["cargo"], "constrained_second": ["box"]},
  {"first": ["screw1"], "second": ["box"], "answer": "path",
   "poses": [{"position": [0, 0, 0], "quaternion": [1, 0, 0, 0]},
             {"position": [-5, 0, 0], "quaternion": [0, 1, 0, 0]}]}
])";

TEST(PathPlanner, RecordedAnswersByPartNames) {
  AnswersPathPlanner p(kAnswers, "answers.json", kNames);
  EXPECT_EQ(p.size(), 4u);
  EXPECT_EQ(p.query(pq(named({"lid"}), named({"box", "cargo"}))).answer, PathAnswer::movable);
  const PathResult back = p.query(pq(named({"box", "cargo"}), named({"lid"})));
  EXPECT_EQ(back.answer, PathAnswer::movable);  // the pair is unordered
  EXPECT_EQ(back.moving, MovingSide::second);
  EXPECT_EQ(p.query(pq(named({"cargo"}), named({"box"}))).answer, PathAnswer::not_movable);
  const PathResult c = p.query(pq(named({"box"}), named({"lid", "cargo"})));
  EXPECT_EQ(c.answer, PathAnswer::constrained);
  EXPECT_EQ(c.constrained_first, named({"box"}));  // swapped to the query's order
  EXPECT_EQ(c.constrained_second, named({"cargo"}));
  const PathResult path = p.query(pq(named({"screw1"}), named({"box"})));
  EXPECT_EQ(path.answer, PathAnswer::path);
  ASSERT_EQ(path.motion.poses.size(), 2u);
  EXPECT_EQ(path.motion.poses[1].position, Vec3(-5, 0, 0));
  EXPECT_DOUBLE_EQ(path.motion.poses[1].quaternion.x(), 1.0);
  EXPECT_EQ(p.query(pq(named({"screw2"}), named({"box"}))).answer, PathAnswer::not_known);
}

// The message of the Error thrown for `text`.
std::string error_of(const std::string& text) {
  try {
    AnswersPathPlanner p(text, "rec.json", kNames);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PathPlanner, MalformedAnswersNameFileAndLine) {
  EXPECT_EQ(error_of("[\n{\"first\": [\"lid\"],\n \"second\": }]").rfind("rec.json: line 3:", 0),
            0u)
      << error_of("[\n{\"first\": [\"lid\"],\n \"second\": }]");
  const std::string unknown = error_of(
      "[\n  {\"first\": [\"lid\"], \"second\": [\"box\"], \"answer\": \"movable\"},\n"
      "  {\"first\": [\"hat\"], \"second\": [\"box\"], \"answer\": \"movable\"}\n]");
  EXPECT_EQ(unknown.rfind("rec.json: line 3: unknown part 'hat'", 0), 0u) << unknown;
  EXPECT_NE(
      error_of(R"([{"first": ["lid"], "second": ["lid"], "answer": "movable"}])").find("disjoint"),
      std::string::npos);
  EXPECT_NE(error_of(R"([{"first": ["lid"], "second": ["box"], "answer": "maybe"}])")
                .find("unknown answer"),
            std::string::npos);
  EXPECT_NE(error_of(R"([{"first": ["lid"], "second": ["box"], "answer": "constrained",
                         "constrained_first": ["box"], "constrained_second": ["box"]}])")
                .find("subsets"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"first": ["lid"]})").find("array"), std::string::npos);
  EXPECT_THROW(AnswersPathPlanner(std::filesystem::path("/nonexistent/a.json"), kNames), Error);
}

TEST(PathPlanner, AsksAPersonAndReasksOnATypo) {
  std::istringstream in("mvable\nconstrained lid / hat\nconstrained cargo / box\n");
  std::ostringstream out;
  AskPathPlanner ask(in, out, kNames);
  const PathResult r = ask.query(pq(named({"lid", "cargo"}), named({"box"})));
  EXPECT_EQ(r.answer, PathAnswer::constrained);
  EXPECT_EQ(r.constrained_first, named({"cargo"}));
  EXPECT_EQ(r.constrained_second, named({"box"}));
  const std::string said = out.str();
  EXPECT_NE(said.find("first:  cargo, lid"), std::string::npos) << said;
  EXPECT_NE(said.find("second: box"), std::string::npos);
  EXPECT_NE(said.find("No part is called 'hat'"), std::string::npos);
  // Three prompts: the typo, the unknown part, the good answer.
  std::size_t prompts = 0;
  for (std::size_t at = 0; (at = said.find("Answer '", at)) != std::string::npos; ++at) ++prompts;
  EXPECT_EQ(prompts, 3u);

  std::istringstream in2("  not   movable \nmovable\n");
  AskPathPlanner ask2(in2, out, kNames);
  EXPECT_EQ(ask2.query(pq(named({"lid"}), named({"box"}))).answer, PathAnswer::not_movable);
  EXPECT_EQ(ask2.query(pq(named({"lid"}), named({"box"}))).answer, PathAnswer::movable);
  EXPECT_EQ(ask2.query(pq(named({"lid"}), named({"box"}))).answer, PathAnswer::not_known);  // EOF
  std::istringstream in3("constrained box / lid\nmovable\n");  // box is not in the first set
  AskPathPlanner ask3(in3, out, kNames);
  EXPECT_EQ(ask3.query(pq(named({"lid"}), named({"box"}))).answer, PathAnswer::movable);
}

// Names may hold blanks (OBJ groups, STEP products): the sets' names are listed one per line
// and an answer separates names by commas; a half without commas may be one name with blanks.
TEST(PathPlanner, AskHandlesNamesWithBlanks) {
  const std::vector<std::string> names = {"base slab", "left pier", "deck", "cap"};
  std::istringstream in("constrained left pier, deck / base slab\n");
  std::ostringstream out;
  AskPathPlanner ask(in, out, names);
  PartSet first(4), second(4);
  first.insert(1);
  first.insert(2);
  first.insert(3);
  second.insert(0);
  const PathResult r = ask.query(pq(first, second));
  ASSERT_EQ(r.answer, PathAnswer::constrained);
  EXPECT_EQ(r.constrained_first, PartSet::of(4, {1, 2}));
  EXPECT_EQ(r.constrained_second, PartSet::of(4, {0}));
  EXPECT_NE(out.str().find("first:  left pier, deck, cap"), std::string::npos) << out.str();
}

// After the end of input the person is not asked again: every later query is "not known" at
// once, and the end is said once.
TEST(PathPlanner, AskStopsAskingAtTheEndOfInput) {
  std::istringstream in("movable\n");
  std::ostringstream out;
  AskPathPlanner ask(in, out, kNames);
  EXPECT_EQ(ask.query(pq(named({"lid"}), named({"box"}))).answer, PathAnswer::movable);
  EXPECT_EQ(ask.query(pq(named({"lid"}), named({"box"}))).answer, PathAnswer::not_known);
  const std::size_t questions_after_end = out.str().size();
  EXPECT_EQ(ask.query(pq(named({"cargo"}), named({"box"}))).answer, PathAnswer::not_known);
  EXPECT_EQ(out.str().size(), questions_after_end);  // nothing more printed
  EXPECT_NE(out.str().find("end of input"), std::string::npos) << out.str();
}

TEST(PathPlanner, ByName) {
  std::istringstream in;
  std::ostringstream out;
  EXPECT_EQ(make_path_planner("off", kNames, in, out), nullptr);  // off: no planner
  EXPECT_EQ(make_path_planner("ask", kNames, in, out)->name(), "ask");
  EXPECT_THROW((void)make_path_planner("answers=/nonexistent.json", kNames, in, out), Error);
  EXPECT_THROW((void)make_path_planner("ompl-later", kNames, in, out), Error);
  EXPECT_EQ(to_string(PathAnswer::not_movable), "not movable");
}

}  // namespace
}  // namespace grasp
