// The precedence-expression file and what is done with it without geometry.
#include "grasp/plan/precedence_file.h"

#include <deque>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <nlohmann/json.hpp>

#include "grasp/model/error.h"

namespace grasp {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "grasp-precedence-expressions";
constexpr int kVersion = 1;

json set_json(const PartSet& s) {
  json a = json::array();
  s.for_each([&](int i) { a.push_back(i); });
  return a;
}

json vec_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json motion_json(const Motion& m) {
  json j;
  j["type"] = std::string(to_string(m.type));
  switch (m.type) {
    case MotionType::translation:
      j["direction"] = vec_json(m.direction);
      break;
    case MotionType::twist:
      j["axis_point"] = vec_json(m.axis_point);
      j["axis"] = vec_json(m.axis);
      j["pitch"] = m.pitch;
      break;
    case MotionType::rotation:
      j["axis_point"] = vec_json(m.axis_point);
      j["axis"] = vec_json(m.axis);
      j["angle"] = m.angle;
      j["exit"] = vec_json(m.exit);
      break;
    case MotionType::path: {
      json poses = json::array();
      for (const PathPose& p : m.poses) {
        const Eigen::Quaterniond& q = p.quaternion;
        poses.push_back({{"position", vec_json(p.position)},
                         {"quaternion", json::array({q.w(), q.x(), q.y(), q.z()})}});
      }
      j["poses"] = std::move(poses);
      break;
    }
    case MotionType::unspecified:
      break;
  }
  return j;
}

// Reading, with the entry's place in every message.
class Reader {
 public:
  Reader(std::string source, int parts) : source_(std::move(source)), n_(parts) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error(source_, where + ": " + what);
  }
  const json& field(const json& j, const char* key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) fail(where, std::string("missing \"") + key + "\"");
    return j.at(key);
  }
  PartSet set(const json& j, const std::string& where) const {
    if (!j.is_array()) fail(where, "expected an array of part indices");
    PartSet s(n_);
    for (const json& x : j) {
      if (!x.is_number_integer() || x.get<long long>() < 0 || x.get<long long>() >= n_)
        fail(where, "part index out of range (" + std::to_string(n_) + " parts)");
      s.insert(static_cast<int>(x.get<long long>()));
    }
    return s;
  }
  Vec3 vec(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
        !j[2].is_number())
      fail(where, "expected three numbers");
    return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
  }
  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number");
    return j.get<double>();
  }
  Motion motion(const json& j, const std::string& where) const {
    const json& t = field(j, "type", where);
    if (!t.is_string()) fail(where, "motion type must be a string");
    const std::string type = t.get<std::string>();
    // The factories check and normalise; the written unit vectors are kept bit for bit (a
    // second normalisation could move their last bits), so that the file reads back as written.
    const auto unit = [&](const Vec3& given, const Vec3& normalised) {
      return (given - normalised).norm() <= 1e-12 ? given : normalised;
    };
    try {
      if (type == "translation") {
        const Vec3 d = vec(field(j, "direction", where), where);
        Motion m = Motion::translation(d);
        m.direction = unit(d, m.direction);
        return m;
      }
      if (type == "twist") {
        const Vec3 axis = vec(field(j, "axis", where), where);
        Motion m = Motion::twist(vec(field(j, "axis_point", where), where), axis,
                                 number(field(j, "pitch", where), where));
        m.axis = unit(axis, m.axis);
        return m;
      }
      if (type == "rotation") {
        const Vec3 axis = vec(field(j, "axis", where), where);
        const Vec3 exit = vec(field(j, "exit", where), where);
        Motion m = Motion::rotation(vec(field(j, "axis_point", where), where), axis,
                                    number(field(j, "angle", where), where), exit);
        m.axis = unit(axis, m.axis);
        m.exit = unit(exit, m.exit);
        return m;
      }
      if (type == "path") {
        std::vector<PathPose> poses;
        const json& ps = field(j, "poses", where);
        if (!ps.is_array()) fail(where, "poses must be an array");
        for (const json& p : ps) {
          PathPose pose;
          pose.position = vec(field(p, "position", where), where);
          const json& q = field(p, "quaternion", where);
          if (!q.is_array() || q.size() != 4) fail(where, "a quaternion has four numbers");
          pose.quaternion = Eigen::Quaterniond(number(q[0], where), number(q[1], where),
                                               number(q[2], where), number(q[3], where));
          poses.push_back(pose);
        }
        return Motion::path(std::move(poses));
      }
      if (type == "unspecified") return Motion::unspecified();
    } catch (const Error& e) {
      fail(where, e.what());
    }
    fail(where, "unknown motion type '" + type + "'");
  }

 private:
  std::string source_;
  int n_;
};

}  // namespace

PrecedenceFile precedence_file(const LinearDecomposer& decomposer, const PlanningContext& context,
                               const std::string& assembly) {
  const PlanRequest& rq = context.request();
  if (rq.linear.scope != PeScope::global || rq.linear.pe == PeKind::none)
    throw Error("precedence expressions can be written only from a plan with global ones "
                "(--pe-scope global and --pe simple, contact or descriptive)");
  PrecedenceFile f;
  f.assembly = assembly;
  const int n = context.part_count();
  for (int i = 0; i < n; ++i) {
    f.parts.push_back(context.has_geometry() ? context.assembly().parts[i].name
                                             : "part " + std::to_string(i));
    f.neighbours.push_back(context.neighbours(i));
  }
  f.units = context.units();
  f.connected = rq.decompose.connected;
  f.kind = rq.linear.pe;
  f.motions = rq.separable.motions;
  f.expressions.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (const LinearDecomposer::Kept& k : decomposer.expressions(i))
      f.expressions[i].push_back({*k.expression, k.evaluations, k.hits});
  return f;
}

std::string write_precedence_json(const PrecedenceFile& f) {
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["assembly"] = f.assembly;
  j["pe"] = std::string(to_string(f.kind));
  j["motions"] = std::string(to_string(f.motions));
  j["connected"] = f.connected;
  j["parts"] = f.parts;
  json nb = json::array();
  for (const PartSet& s : f.neighbours) nb.push_back(set_json(s));
  j["neighbours"] = std::move(nb);
  json units = json::array();
  for (const PartSet& s : f.units) units.push_back(set_json(s));
  j["units"] = std::move(units);
  json list = json::array();
  for (std::size_t p = 0; p < f.expressions.size(); ++p) {
    for (const PrecedenceFile::Entry& e : f.expressions[p]) {
      const PrecedenceExpression& x = e.expression;
      json o;
      o["part"] = static_cast<int>(p);
      o["text"] = x.to_string(f.parts);
      if (x.has_blocking()) {
        json clauses = json::array();
        for (const PartSet& c : x.blocking_clauses()) clauses.push_back(set_json(c));
        o["blocked"] = {{"one_of_each", std::move(clauses)},
                        {"none_of", set_json(x.blocking_absent())}};
      }
      json terms = json::array();
      for (const PrecedenceExpression::Sufficient& t : x.sufficient())
        terms.push_back({{"none_of", set_json(t.absent)},
                         {"all_of", set_json(t.all_of)},
                         {"one_of", set_json(t.one_of)},
                         {"motion", motion_json(t.motion)},
                         {"part_moves", t.part_moves}});
      o["movable"] = std::move(terms);
      o["evaluations"] = e.evaluations;
      o["hits"] = e.hits;
      list.push_back(std::move(o));
    }
  }
  j["expressions"] = std::move(list);
  return j.dump(1) + "\n";
}

std::string write_precedence_text(const PrecedenceFile& f) {
  std::ostringstream out;
  std::size_t total = 0;
  for (const auto& l : f.expressions) total += l.size();
  out << "Precedence expressions of " << f.assembly << " (" << to_string(f.kind) << ", global): "
      << total << " for " << f.parts.size() << " parts.\n"
      << "P[x] means part x is present; T movable, F not, ? not known (thesis Table 6.1).\n";
  for (std::size_t p = 0; p < f.expressions.size(); ++p) {
    for (const PrecedenceFile::Entry& e : f.expressions[p])
      out << f.parts[p] << ": " << e.expression.to_string(f.parts) << "   (" << e.hits << " of "
          << e.evaluations << " evaluations decided)\n";
  }
  return out.str();
}

PrecedenceFile parse_precedence_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(source, std::string("not a precedence-expression file: ") + e.what());
  }
  Reader top(source, 0);
  if (!j.is_object() || j.value("format", std::string()) != kFormat)
    throw Error(source, std::string("not a precedence-expression file (expected \"format\": \"") +
                            kFormat + "\")");
  if (j.value("version", 0) != kVersion)
    throw Error(source, "precedence-expression file version " +
                            std::to_string(j.value("version", 0)) + " (this program reads " +
                            std::to_string(kVersion) + ")");
  PrecedenceFile f;
  const json& parts = top.field(j, "parts", "the file");
  if (!parts.is_array() || parts.empty()) top.fail("\"parts\"", "expected a non-empty array");
  for (const json& p : parts) {
    if (!p.is_string()) top.fail("\"parts\"", "part names must be strings");
    f.parts.push_back(p.get<std::string>());
  }
  const int n = static_cast<int>(f.parts.size());
  Reader r(source, n);
  f.assembly = j.value("assembly", std::string());
  try {
    f.kind = parse_pe_kind(j.value("pe", std::string("descriptive")));
    f.motions = parse_motion_model(j.value("motions", std::string("hybrid")));
  } catch (const Error& e) {
    r.fail("the file", e.what());
  }
  f.connected = j.value("connected", true);
  const json& nb = r.field(j, "neighbours", "the file");
  if (!nb.is_array() || static_cast<int>(nb.size()) != n)
    r.fail("\"neighbours\"", "expected one list per part");
  for (int i = 0; i < n; ++i)
    f.neighbours.push_back(r.set(nb[i], "\"neighbours\" of '" + f.parts[i] + "'"));
  if (j.contains("units")) {
    if (!j["units"].is_array()) r.fail("\"units\"", "expected an array");
    for (const json& u : j["units"]) f.units.push_back(r.set(u, "\"units\""));
  }
  f.expressions.resize(static_cast<std::size_t>(n));
  const json& list = r.field(j, "expressions", "the file");
  if (!list.is_array()) r.fail("\"expressions\"", "expected an array");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const json& o = list[k];
    const std::string where = "expression " + std::to_string(k + 1);
    const json& pj = r.field(o, "part", where);
    if (!pj.is_number_integer() || pj.get<long long>() < 0 || pj.get<long long>() >= n)
      r.fail(where, "part index out of range");
    const int part = static_cast<int>(pj.get<long long>());
    PrecedenceExpression e(part, n);
    if (o.contains("blocked") && !o["blocked"].is_null()) {
      const json& b = o["blocked"];
      e.set_blocking();
      const json& clauses = r.field(b, "one_of_each", where);
      if (!clauses.is_array()) r.fail(where, "\"one_of_each\" must be an array");
      for (const json& c : clauses) e.add_blocking_clause(r.set(c, where));
      e.add_blocking_absence(r.set(r.field(b, "none_of", where), where));
    }
    const json& terms = r.field(o, "movable", where);
    if (!terms.is_array()) r.fail(where, "\"movable\" must be an array");
    for (const json& t : terms) {
      PrecedenceExpression::Sufficient s{r.set(r.field(t, "none_of", where), where),
                                         r.motion(r.field(t, "motion", where), where),
                                         t.value("part_moves", true),
                                         r.set(r.field(t, "all_of", where), where),
                                         r.set(r.field(t, "one_of", where), where)};
      e.add_sufficient(std::move(s));
    }
    f.expressions[part].push_back({std::move(e), o.value("evaluations", std::int64_t{0}),
                                   o.value("hits", std::int64_t{0})});
  }
  return f;
}

PrecedenceFile read_precedence_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open the precedence-expression file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_precedence_json(text.str(), path.string());
}

namespace {

std::string names(const PrecedenceFile& f, const PartSet& s) {
  std::string out;
  s.for_each([&](int i) { out += (out.empty() ? "" : ", ") + f.parts[i]; });
  return "{" + out + "}";
}

}  // namespace

AndOrGraph regenerate_linear_graph(const PrecedenceFile& f, std::int64_t* evaluations) {
  const int n = static_cast<int>(f.parts.size());
  AndOrGraph g(PartSet::all(n));
  std::int64_t evaluated = 0;
  std::deque<int> queue{0};
  std::vector<bool> done;
  const auto is_unit = [&](const PartSet& s) {
    for (const PartSet& u : f.units)
      if (u == s) return true;
    return false;
  };
  while (!queue.empty()) {
    const int node = queue.front();
    queue.pop_front();
    if (static_cast<int>(done.size()) <= node) done.resize(static_cast<std::size_t>(node) + 1);
    if (done[node]) continue;
    done[node] = true;
    const PartSet parts = g.node(node);  // copy: add_node may reallocate
    if (parts.size() < 2) continue;
    if (is_unit(parts)) {
      g.mark_unit(node);
      continue;
    }
    const std::vector<int> members = parts.members();
    for (const int p : members) {
      if (members.size() == 2 && p == members[0]) continue;  // one split, asked once
      PartSet rest = parts;
      rest.erase(p);
      if (f.connected && !connected_within(f.neighbours, rest)) continue;
      PeValue v;
      const PrecedenceExpression* decided = nullptr;
      for (const PrecedenceFile::Entry& e : f.expressions[p]) {
        ++evaluated;
        v = e.expression.evaluate(parts);
        if (v.truth != Truth::maybe) {
          decided = &e.expression;
          break;
        }
      }
      if (decided == nullptr)
        throw Error(f.assembly, "the precedence expressions do not decide whether '" +
                                    f.parts[p] + "' can be removed from " + names(f, parts) +
                                    " (only global contact and descriptive expressions of a "
                                    "whole plan decide every question)");
      if (v.truth != Truth::t) continue;
      const PrecedenceExpression::Sufficient& t = decided->sufficient()[v.sufficient];
      const PartSet single = PartSet::of(n, {p});
      const int a = g.add_node(t.part_moves ? single : rest);
      const int b = g.add_node(t.part_moves ? rest : single);
      g.add_arc(node, a, b, t.motion);
      queue.push_back(g.find(rest));
    }
  }
  if (evaluations != nullptr) *evaluations = evaluated;
  return g;
}

mpz_class sequences_adding_before(const AndOrGraph& g, int first, int second) {
  // before(S): the trees of S in which `first` joins before `second`. Removing `second` from S
  // while `first` stays (S has three parts or more) puts it after everything left: all of the
  // rest's trees count. Removing `first` puts it after `second`: none. Removing another part r:
  // before(S ∖ {r}). Nodes without both parts count 0.
  const std::vector<mpz_class> trees = g.tree_counts();
  std::vector<mpz_class> memo(static_cast<std::size_t>(g.node_count()));
  std::vector<bool> known(static_cast<std::size_t>(g.node_count()), false);
  const std::function<mpz_class(int)> before = [&](int node) -> mpz_class {
    if (known[node]) return memo[node];
    const PartSet& s = g.node(node);
    mpz_class total = 0;
    if (s.contains(first) && s.contains(second) && s.size() >= 3) {
      for (const int a : g.arcs_of(node)) {
        const AndArc& arc = g.arc(a);
        const int single = g.node(arc.moving).size() == 1 ? arc.moving : arc.still;
        const int rest = single == arc.moving ? arc.still : arc.moving;
        const int removed = g.node(single).first();
        if (removed == second) total += trees[rest];
        else if (removed != first) total += before(rest);
      }
    }
    known[node] = true;
    return memo[node] = total;
  };
  return before(0);
}

mpz_class sequences_adding_last(const AndOrGraph& g, int part) {
  const std::vector<mpz_class> trees = g.tree_counts();
  mpz_class total = 0;
  if (g.node(0).size() < 3) return total;  // two parts join together: neither is last
  for (const int a : g.arcs_of(0)) {
    const AndArc& arc = g.arc(a);
    const int single = g.node(arc.moving).size() == 1 ? arc.moving : arc.still;
    const int rest = single == arc.moving ? arc.still : arc.moving;
    if (g.node(single).first() == part) total += trees[rest];
  }
  return total;
}

}  // namespace grasp
