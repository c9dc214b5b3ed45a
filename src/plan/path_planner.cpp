#include "grasp/plan/path_planner.h"

#include <fstream>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "grasp/model/error.h"

namespace grasp {

std::string_view to_string(PathAnswer a) {
  switch (a) {
    case PathAnswer::movable:
      return "movable";
    case PathAnswer::path:
      return "path";
    case PathAnswer::not_movable:
      return "not movable";
    case PathAnswer::constrained:
      return "constrained";
    case PathAnswer::not_known:
      return "not known";
  }
  return "not known";
}

namespace {

void check_query(const PathQuery& q) {
  PartSet both = q.first;
  if (q.first.empty() || q.second.empty() || q.first.universe() != q.second.universe())
    throw Error("path planner: a query needs two non-empty sets of the same assembly");
  both &= q.second;
  if (!both.empty()) throw Error("path planner: the two sets of a query overlap");
}

std::string names_of(const PartSet& s, const std::vector<std::string>& names) {
  std::string out;
  for (int i : s.members()) {
    if (!out.empty()) out += ", ";
    out += i < static_cast<int>(names.size()) ? names[i] : "#" + std::to_string(i);
  }
  return out;
}

int find_name(const std::vector<std::string>& names, const std::string& n) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  return -1;
}

// Line (1-based) of byte `offset` in `text`.
int line_of(std::string_view text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

// Lines where each element of the top-level array starts (a scan that skips strings), so that
// messages about an entry can name its line.
std::vector<int> entry_lines(std::string_view text) {
  std::vector<int> lines;
  int depth = 0, line = 1;
  bool in_string = false, escaped = false, want = true;
  for (char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (depth == 1 && want && c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != ',' &&
        c != ']') {
      lines.push_back(line);
      want = false;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{')
      ++depth;
    else if (c == ']' || c == '}')
      --depth;
    else if (c == ',' && depth == 1)
      want = true;
  }
  return lines;
}

}  // namespace

AnswersPathPlanner::AnswersPathPlanner(const std::filesystem::path& file,
                                       std::vector<std::string> part_names)
    : names_(std::move(part_names)) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string(), "cannot open the path-planner answers file");
  std::stringstream ss;
  ss << in.rdbuf();
  parse(ss.str(), file.string());
}

AnswersPathPlanner::AnswersPathPlanner(std::string_view text, const std::string& source,
                                       std::vector<std::string> part_names)
    : names_(std::move(part_names)) {
  parse(text, source);
}

void AnswersPathPlanner::parse(std::string_view text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(source, "line " + std::to_string(line_of(text, e.byte == 0 ? 0 : e.byte - 1)) +
                            ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_array()) throw Error(source, "line 1: expected an array of answers");
  const std::vector<int> lines = entry_lines(text);
  const int n = static_cast<int>(names_.size());
  for (std::size_t k = 0; k < doc.size(); ++k) {
    const nlohmann::json& e = doc[k];
    const std::string where = "line " + std::to_string(k < lines.size() ? lines[k] : 1) + ": ";
    auto fail = [&](const std::string& what) { throw Error(source, where + what); };
    auto set_of = [&](const char* key) {
      if (!e.contains(key) || !e[key].is_array())
        fail(std::string("'") + key + "' must be a list of part names");
      PartSet s(n);
      for (const auto& v : e[key]) {
        if (!v.is_string()) fail(std::string("'") + key + "' must be a list of part names");
        const int i = find_name(names_, v.get<std::string>());
        if (i < 0) fail("unknown part '" + v.get<std::string>() + "'");
        s.insert(i);
      }
      return s;
    };
    if (!e.is_object()) fail("an answer must be an object");
    const PartSet first = set_of("first"), second = set_of("second");
    PartSet both = first;
    both &= second;
    if (first.empty() || second.empty() || !both.empty())
      fail("'first' and 'second' must be non-empty and disjoint");
    if (!e.contains("answer") || !e["answer"].is_string()) fail("missing 'answer'");
    const std::string a = e["answer"].get<std::string>();
    PathResult r;
    r.reason = "recorded in " + source;
    if (a == "movable") {
      r.answer = PathAnswer::movable;
    } else if (a == "not movable") {
      r.answer = PathAnswer::not_movable;
    } else if (a == "constrained") {
      r.answer = PathAnswer::constrained;
      r.constrained_first = set_of("constrained_first");
      r.constrained_second = set_of("constrained_second");
      if (!r.constrained_first.is_subset_of(first) || !r.constrained_second.is_subset_of(second) ||
          r.constrained_first.empty() || r.constrained_second.empty())
        fail("constraining sets must be non-empty subsets of 'first' and 'second'");
    } else if (a == "path") {
      r.answer = PathAnswer::path;
      if (!e.contains("poses") || !e["poses"].is_array() || e["poses"].empty())
        fail("a path needs a non-empty list 'poses'");
      std::vector<PathPose> poses;
      for (const auto& p : e["poses"]) {
        if (!p.is_object() || !p.contains("position") || !p.contains("quaternion") ||
            !p["position"].is_array() || p["position"].size() != 3 || !p["quaternion"].is_array() ||
            p["quaternion"].size() != 4)
          fail("a pose needs 'position' [x, y, z] and 'quaternion' [w, x, y, z]");
        for (const auto& v : p["position"])
          if (!v.is_number()) fail("pose values must be numbers");
        for (const auto& v : p["quaternion"])
          if (!v.is_number()) fail("pose values must be numbers");
        PathPose pose;
        pose.position = Vec3(p["position"][0].get<double>(), p["position"][1].get<double>(),
                             p["position"][2].get<double>());
        pose.quaternion =
            Eigen::Quaterniond(p["quaternion"][0].get<double>(), p["quaternion"][1].get<double>(),
                               p["quaternion"][2].get<double>(), p["quaternion"][3].get<double>());
        if (!(pose.quaternion.norm() > 0.0)) fail("zero quaternion");
        pose.quaternion.normalize();
        poses.push_back(pose);
      }
      r.motion = Motion::path(std::move(poses));
    } else {
      fail("unknown answer '" + a + "' (movable, not movable, constrained or path)");
    }
    if (!answers_.emplace(std::make_pair(first, second), r).second ||
        answers_.count({second, first}) != 0)
      fail("a second answer for the same two sets");
  }
}

PathResult AnswersPathPlanner::query(const PathQuery& q) {
  check_query(q);
  if (q.first.universe() != static_cast<int>(names_.size()))
    throw Error("answers path planner: query of a different assembly");
  if (auto it = answers_.find({q.first, q.second}); it != answers_.end()) return it->second;
  if (auto it = answers_.find({q.second, q.first}); it != answers_.end()) {
    // Recorded the other way round: the path moves the query's second set.
    PathResult r = it->second;
    r.moving = MovingSide::second;
    std::swap(r.constrained_first, r.constrained_second);
    return r;
  }
  PathResult r;
  r.reason = "no recorded answer";
  return r;
}

AskPathPlanner::AskPathPlanner(std::istream& in, std::ostream& out,
                               std::vector<std::string> part_names)
    : in_(in), out_(out), names_(std::move(part_names)) {}

namespace {

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The names of one half of a "constrained" answer: comma-separated; without commas, the whole
// half when it is one part's name (names may hold blanks), else blank-separated words.
std::vector<std::string> answer_names(const std::string& half,
                                      const std::vector<std::string>& names) {
  std::vector<std::string> out;
  const std::string t = trim(half);
  if (t.empty()) return out;
  if (t.find(',') != std::string::npos) {
    std::istringstream parts(t);
    for (std::string item; std::getline(parts, item, ',');)
      if (!trim(item).empty()) out.push_back(trim(item));
    return out;
  }
  if (find_name(names, t) >= 0) return {t};
  std::istringstream words(t);
  for (std::string w; words >> w;) out.push_back(w);
  return out;
}

}  // namespace

PathResult AskPathPlanner::query(const PathQuery& q) {
  check_query(q);
  const int n = static_cast<int>(names_.size());
  if (q.first.universe() != n) throw Error("ask path planner: query of a different assembly");
  PathResult unknown;
  unknown.reason = "no answer (end of input)";
  if (ended_) return unknown;
  out_ << "Can these two subassemblies be separated in one operation?\n"
       << "  first:  " << names_of(q.first, names_) << "\n"
       << "  second: " << names_of(q.second, names_) << "\n";
  for (;;) {
    out_ << "Answer 'movable', 'not movable' or 'constrained FIRST-PARTS / SECOND-PARTS': "
         << std::flush;
    std::string line;
    if (!std::getline(in_, line)) {
      ended_ = true;
      out_ << "\n(end of input: this and every later question is answered 'not known')\n"
           << std::flush;
      return unknown;
    }
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    PathResult r;
    r.reason = "answered by a person";
    if (w.size() == 1 && w[0] == "movable") {
      r.answer = PathAnswer::movable;
      return r;
    }
    if (w.size() == 2 && w[0] == "not" && w[1] == "movable") {
      r.answer = PathAnswer::not_movable;
      return r;
    }
    if (!w.empty() && w[0] == "constrained") {
      const std::string rest = trim(line).substr(std::string("constrained").size());
      const std::size_t slash = rest.find('/');
      if (slash == std::string::npos || rest.find('/', slash + 1) != std::string::npos) {
        out_ << "Name parts of both sets, separated by ' / '.\n";
        continue;
      }
      PartSet f(n), s(n);
      bool ok = true;
      for (int side = 0; side < 2 && ok; ++side) {
        const std::string half = side == 0 ? rest.substr(0, slash) : rest.substr(slash + 1);
        for (const std::string& name : answer_names(half, names_)) {
          const int p = find_name(names_, name);
          if (p < 0) {
            out_ << "No part is called '" << name << "'.\n";
            ok = false;
            break;
          }
          if (!(side == 0 ? q.first : q.second).contains(p)) {
            out_ << "'" << name << "' is not in the " << (side == 0 ? "first" : "second")
                 << " set.\n";
            ok = false;
            break;
          }
          (side == 0 ? f : s).insert(p);
        }
      }
      if (ok && !f.empty() && !s.empty()) {
        r.answer = PathAnswer::constrained;
        r.constrained_first = f;
        r.constrained_second = s;
        return r;
      }
      if (ok) out_ << "Name parts of both sets, separated by ' / '.\n";
      continue;
    }
    out_ << "Please answer 'movable', 'not movable' or 'constrained ... / ...'.\n";
  }
}

std::unique_ptr<PathPlanner> make_path_planner(std::string_view spec,
                                               std::vector<std::string> part_names,
                                               std::istream& in, std::ostream& out) {
  if (spec == "off") return nullptr;
  if (spec == "ask") return std::make_unique<AskPathPlanner>(in, out, std::move(part_names));
  if (spec.substr(0, 8) == "answers=" && spec.size() > 8)
    return std::make_unique<AnswersPathPlanner>(std::filesystem::path(std::string(spec.substr(8))),
                                                std::move(part_names));
  throw Error("unknown path planner '" + std::string(spec) + "' (off, ask, answers=FILE)");
}

}  // namespace grasp
