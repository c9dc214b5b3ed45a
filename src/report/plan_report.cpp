#include "grasp/report/plan_report.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/geom/types.h"
#include "grasp/plan/sequence_choice.h"
#include "report/detail/numbers.h"

namespace grasp {
namespace {

using ordered_json = nlohmann::ordered_json;
using report_detail::direction;
using report_detail::indices;
using report_detail::number;
using report_detail::output_scale;
using report_detail::people_number;
using report_detail::people_seconds;
using report_detail::people_vec;
using report_detail::vec;

// "a", "a and b", "a, b and c".
std::string names(const Assembly& a, const PartSet& s) {
  const std::vector<int> m = s.members();
  std::string out;
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (k > 0) out += k + 1 == m.size() ? " and " : ", ";
    out += a.parts[static_cast<std::size_t>(m[k])].name;
  }
  return out;
}

// "1 node", "2 nodes"; "1 query", "2 queries".
std::string count(long long n, const std::string& singular) {
  std::string word = singular;
  if (n != 1) {
    if (word.size() > 1 && word.back() == 'y') {
      word.back() = 'i';
      word += "es";
    } else {
      word += "s";
    }
  }
  return std::to_string(n) + " " + word;
}

// Which coordinate axis v is parallel to (0, 1, 2), or -1.
int axis_of(const Vec3& v) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(v[k]) >= std::cos(1e-3) * v.norm()) return k;
  return -1;
}

// "along -z", "along (0.6, 0, 0.8)".
std::string along(const Vec3& d) {
  const int k = axis_of(d);
  if (k < 0) return "along " + people_vec(d, 1.0);
  return std::string("along ") + (d[k] > 0 ? "+" : "-") + "xyz"[k];
}

// Where something arrives from when it travels along -d: "from above" for d = up. The other
// words name a viewer standing in front (docs/cli.md "Words and the up axis"): right is +x,
// or +y when up lies along x; back = up x right, so (right, back, up) is right-handed, as
// (+x, +y, +z) is for +z up. For +z up the words are those GRASP always printed ("from above",
// "from the left (-x)"); for any other up axis each names its world axis in parentheses.
std::string from_side(const Vec3& d, UpAxis up_axis) {
  const int k = axis_of(d);
  const Vec3 up = up_vector(up_axis);
  const Vec3 right = std::abs(up.x()) > 0.5 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  const Vec3 back = up.cross(right);
  if (k < 0) {
    // Between the sides: name those it leans towards, the nearest first ("from above and the
    // right (0.6, 0, 0.8)"), then the direction itself.
    const Vec3 u = d.normalized();
    struct Lean {
      double amount;
      std::string side;
    };
    std::vector<Lean> leans;
    const double v = u.dot(up), r = u.dot(right), b = u.dot(back);
    if (std::abs(v) > 1e-3) leans.push_back({std::abs(v), v > 0 ? "above" : "below"});
    if (std::abs(r) > 1e-3) leans.push_back({std::abs(r), r > 0 ? "the right" : "the left"});
    if (std::abs(b) > 1e-3) leans.push_back({std::abs(b), b > 0 ? "the back" : "the front"});
    std::stable_sort(leans.begin(), leans.end(),
                     [](const Lean& x, const Lean& y) { return x.amount > y.amount; });
    std::string words;
    for (std::size_t i = 0; i < leans.size(); ++i)
      words += (i == 0 ? "" : i + 1 == leans.size() ? " and " : ", ") + leans[i].side;
    return "from " + words + " " + people_vec(d, 1.0);
  }
  Vec3 e = Vec3::Zero();
  e[k] = d[k] > 0 ? 1.0 : -1.0;
  const std::string axis = std::string(d[k] > 0 ? "+" : "-") + "xyz"[k];
  const std::string named = " (" + axis + ")";
  const std::string vertical = up_axis == UpAxis::plus_z ? "" : named;
  if (e.dot(up) > 0.5) return "from above" + vertical;
  if (e.dot(up) < -0.5) return "from below" + vertical;
  if (e.dot(right) > 0.5) return "from the right" + named;
  if (e.dot(right) < -0.5) return "from the left" + named;
  return (e.dot(back) > 0.5 ? "from the back" : "from the front") + named;
}

// "x" for a line parallel to x, else the direction.
std::string line_name(const Vec3& axis) {
  const int k = axis_of(axis);
  return k < 0 ? people_vec(axis, 1.0) : std::string(1, "xyz"[k]);
}

std::string degrees(double radians) {
  return people_number(radians * 180.0 / std::numbers::pi, 1000.0) + "°";
}

// Short motion label for the DOT picture.
std::string short_label(const Motion& m) {
  switch (m.type) {
    case MotionType::translation: {
      const int k = axis_of(m.direction);
      return k < 0 ? "translate" : std::string(m.direction[k] > 0 ? "+" : "-") + "xyz"[k];
    }
    case MotionType::twist:
      return "screw " + line_name(m.axis);
    case MotionType::rotation:
      return "turn " + line_name(m.axis);
    case MotionType::path:
      return "path";
    case MotionType::unspecified:
      return "movable";
  }
  return "";
}

std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

ordered_json motion_json(const Motion& m, double scale) {
  ordered_json j;
  j["type"] = std::string(to_string(m.type));
  switch (m.type) {
    case MotionType::translation:
      j["direction"] = direction(m.direction);
      break;
    case MotionType::twist:
      j["axis_point"] = vec(m.axis_point, scale);
      j["axis"] = direction(m.axis);
      j["pitch"] = number(m.pitch, scale);
      break;
    case MotionType::rotation:
      j["axis_point"] = vec(m.axis_point, scale);
      j["axis"] = direction(m.axis);
      j["angle"] = number(m.angle, 1.0);
      j["exit"] = direction(m.exit);
      break;
    case MotionType::path: {
      ordered_json poses = ordered_json::array();
      for (const PathPose& p : m.poses) {
        const Eigen::Quaterniond& q = p.quaternion;
        poses.push_back(
            {{"position", vec(p.position, scale)},
             {"quaternion", ordered_json::array({number(q.w(), 1.0), number(q.x(), 1.0),
                                                 number(q.y(), 1.0), number(q.z(), 1.0)})}});
      }
      j["poses"] = std::move(poses);
      break;
    }
    case MotionType::unspecified:
      break;
  }
  return j;
}

std::vector<Interference> separated_interferences(const std::vector<Interference>& all,
                                                  const PartSet& moving, const PartSet& still) {
  std::vector<Interference> out;
  for (const Interference& i : all) {
    if ((moving.contains(i.a) && still.contains(i.b)) ||
        (moving.contains(i.b) && still.contains(i.a)))
      out.push_back(i);
  }
  return out;
}

namespace {

// [[a, b], ...]: the part pairs of the interferences an operation separates.
ordered_json interference_pairs(const std::vector<Interference>& all, const PartSet& moving,
                                const PartSet& still) {
  ordered_json pairs = ordered_json::array();
  for (const Interference& i : separated_interferences(all, moving, still))
    pairs.push_back({i.a, i.b});
  return pairs;
}

}  // namespace

ordered_json plan_json(const Assembly& assembly, const PlanResult& r,
                       const PlanReportContext& context) {
  const double scale = output_scale(assembly);
  ordered_json j;
  j["assembly"] = assembly.name;
  ordered_json parts = ordered_json::array();
  for (const Part& p : assembly.parts) parts.push_back(p.name);
  j["parts"] = std::move(parts);
  j["method"] = std::string(to_string(context.method));
  j["motions"] = std::string(to_string(context.motions));
  j["up"] = std::string(to_string(report_up_axis(assembly, context)));
  ordered_json nodes = ordered_json::array();
  for (int i = 0; i < r.graph.node_count(); ++i) nodes.push_back(indices(r.graph.node(i)));
  ordered_json arcs = ordered_json::array();
  for (int i = 0; i < r.graph.arc_count(); ++i) {
    const AndArc& a = r.graph.arc(i);
    arcs.push_back({{"node", a.parent},
                    {"moving", indices(r.graph.node(a.moving))},
                    {"still", indices(r.graph.node(a.still))},
                    {"motion", motion_json(a.motion, scale)}});
    ordered_json pairs =
        interference_pairs(context.interferences, r.graph.node(a.moving), r.graph.node(a.still));
    if (!pairs.empty()) arcs.back()["through_interference"] = std::move(pairs);
  }
  j["graph"] = {{"nodes", std::move(nodes)}, {"arcs", std::move(arcs)}};
  j["counts"] = {{"nodes", r.graph.node_count()},
                 {"arcs", r.graph.arc_count()},
                 {"trees", r.graph.node_count() > 0 ? r.graph.tree_count_string() : "0"}};
  ordered_json seq = ordered_json::array();
  for (const Operation& op : r.sequence) {
    seq.push_back({{"moving", indices(op.moving)},
                   {"still", indices(op.still)},
                   {"motion", motion_json(op.motion, scale)}});
    ordered_json pairs = interference_pairs(context.interferences, op.moving, op.still);
    if (!pairs.empty()) seq.back()["through_interference"] = std::move(pairs);
  }
  j["sequence"] = std::move(seq);
  if (!r.sequence.empty()) {
    j["cost"] = {{"prefer", std::string(to_string(r.prefer))},
                 {"reorientations", r.cost.reorientations},
                 {"subassembly_operations", r.cost.subassembly_operations},
                 {"depth", r.cost.depth}};
  }
  if (r.status != ExpandStatus::complete || r.sequence.empty()) {
    j["reason"] = r.reason.empty() && assembly.parts.size() < 2 ? "a single part needs no assembly"
                                                                : r.reason;
  }
  if (!r.warnings.empty()) j["warnings"] = r.warnings;
  const PlanStats& s = r.stats;
  j["stats"] = {{"seconds", number(s.seconds, 1.0)},
                {"contact_seconds", number(context.contact_seconds, 1.0)},
                {"geometric_calls", s.geometric_calls()},
                {"separable_calls", s.separable.calls},
                {"candidates", s.expand.candidates},
                {"nodes_expanded", s.expand.nodes_expanded},
                {"locally_fixed", s.separable.locally_fixed},
                {"freedom_cones", s.separable.freedom_computed},
                {"exact_cones", s.separable.exact_cones},
                {"exact_cone_hits", s.separable.exact_cone_hits},
                {"motions_swept", s.separable.motions_swept},
                {"sweeps", s.sweeps.misses + s.sweeps.uncached},
                {"sweep_cache_hits", s.sweeps.hits},
                {"sweeps_culled", s.sweeps.culled},
                {"path_queries", s.separable.path_queries},
                {"constrained_pruned", s.separable.constrained_pruned},
                {"fixed_pruned", s.separable.fixed_pruned},
                {"seconds_freedom", number(s.separable.freedom_seconds, 1.0)},
                {"seconds_sweep", number(s.separable.sweep_seconds, 1.0)},
                {"seconds_path", number(s.separable.path_seconds, 1.0)}};
  if (r.stability) {
    // The stability filter (--stable): its gravity, the base parts and the refusals.
    j["stability"] = {{"gravity", vec(r.stability->gravity, 1.0)},
                      {"base", indices(r.stability->base)},
                      {"refused", s.expand.unstable}};
  }
  if (context.method == Method::linear) {
    // The linear method's counters (thesis Table 6.5's geometric calls), over all nodes.
    const LinearStats& l = s.expand.linear;
    j["stats"]["linear"] = {{"pe", std::string(to_string(context.linear.pe))},
                            {"pe_scope", std::string(to_string(context.linear.scope))},
                            {"movable_calls", l.movable_calls},
                            {"geometric_calls", l.geometric_calls},
                            {"pe_evaluations", l.pe_evaluations},
                            {"pe_hits", l.pe_hits},
                            {"pe_created", l.pe_created},
                            {"root_sweeps", l.root_sweeps}};
  }
  if (context.method == Method::partition) {
    // PARTITION's own counters, summed over the nodes expanded (docs/cli.md).
    const PartitionStats& p = s.expand.partition;
    j["stats"]["partition"] = {{"circles", p.arrangement.circles},
                               {"vertices", p.arrangement.vertices},
                               {"edges", p.arrangement.edges},
                               {"faces", p.arrangement.faces},
                               {"crossings", p.arrangement.crossings},
                               {"dbgs", p.dbgs},
                               {"distinct_dbgs", p.distinct_dbgs},
                               {"suggested_motions", p.suggested_motions},
                               {"locally_free", p.locally_free},
                               {"seconds_arrangement", number(p.arrangement_seconds, 1.0)},
                               {"seconds_analysis", number(p.analysis_seconds, 1.0)}};
  }
  return j;
}

UpAxis report_up_axis(const Assembly& assembly, const PlanReportContext& context) {
  return context.up.value_or(assembly.up.value_or(UpAxis::plus_z));
}

namespace {

// One assembly step in words: `moving` (names or "subassembly A") brought to `target` (the
// parts it is joined to), with `so_far` ("3 parts assembled so far") after the target when
// given, then the side it comes from and the motion.
std::string step_words(const Assembly& a, const std::string& moving, const std::string& target,
                       const std::string& so_far, const Motion& mo, UpAxis up) {
  const double scale = output_scale(a);
  // "Add x to y (3 parts assembled so far), from above": the comma keeps the side with the
  // motion rather than with the count.
  const std::string to = target + (so_far.empty() ? " " : " (" + so_far + "), ");
  switch (mo.type) {
    case MotionType::translation:
      // Removal along d: it arrives from side d, travelling along -d.
      return "Add " + moving + " to " + to + from_side(mo.direction, up) + " (translation " +
             along(-mo.direction) + ")";
    case MotionType::twist:
      return "Screw " + moving + " into " + to + from_side(mo.axis, up) + " (twist about " +
             line_name(mo.axis) + " through " + people_vec(mo.axis_point, scale) + ", pitch " +
             people_number(std::abs(mo.pitch), scale) + (mo.pitch < 0 ? ", left-hand" : "") + ")";
    case MotionType::rotation:
      return "Bring " + moving + " to " + to + from_side(mo.exit, up) + ", then turn it " +
             degrees(mo.angle) + " into place (rotation about " + line_name(mo.axis) + " through " +
             people_vec(mo.axis_point, scale) + ")";
    case MotionType::path:
      return "Bring " + moving + " to " + to + "along the planned path (" +
             count(static_cast<long long>(mo.poses.size()), "pose") + ")";
    case MotionType::unspecified:
      return "Join " + moving + " and " + to + "(a path exists; the path planner did not give it)";
  }
  return "";
}

// "A", "B", ..., "Z", "AA", "AB", ...: the name of the k-th subassembly announced.
std::string letter_name(int k) {
  std::string out;
  for (int n = k + 1; n > 0; n = (n - 1) / 26)
    out.insert(out.begin(), static_cast<char>('A' + (n - 1) % 26));
  return out;
}

// The parts of `still` linked to `moving` in the connection graph (touching, or within the
// clearance), in index order.
PartSet touched(const ConnectionGraph& graph, const PartSet& moving, const PartSet& still) {
  PartSet out(still.universe());
  for (const Link& l : graph.links) {
    if (l.a >= still.universe() || l.b >= still.universe()) continue;
    if (moving.contains(l.a) && still.contains(l.b)) out.insert(l.b);
    if (moving.contains(l.b) && still.contains(l.a)) out.insert(l.a);
  }
  return out;
}

}  // namespace

std::string describe_assembly_step(const Assembly& a, const Operation& op,
                                   std::optional<UpAxis> up_choice) {
  const UpAxis up = up_choice.value_or(a.up.value_or(UpAxis::plus_z));
  return step_words(a, names(a, op.moving), names(a, op.still), "", op.motion, up);
}

void write_plan_text(std::ostream& out, const Assembly& a, const PlanResult& r,
                     const PlanReportContext& context) {
  const UpAxis up = report_up_axis(a, context);
  if (r.sequence.empty()) {
    out << "No assembly sequence for " << a.name << ": "
        << (r.reason.empty() ? "a single part needs no assembly" : r.reason) << ".\n";
  } else {
    // Assembly order: the reverse of the disassembly sequence. A step whose moving side was the
    // result of an earlier step joins a subassembly made separately (docs/planning.md "The
    // sequence": the still side is built first, then the moving side on its own, then the two
    // are joined); such sides are named A, B, ... when their first step comes.
    const std::vector<Operation> steps(r.sequence.rbegin(), r.sequence.rend());
    const std::size_t n = steps.size();
    std::vector<PartSet> result;
    for (const Operation& op : steps) {
      PartSet joined = op.moving;
      joined |= op.still;
      result.push_back(joined);
    }
    std::vector<std::size_t> sub_of_join;  // the steps that join a subassembly
    for (std::size_t k = 0; k < n; ++k) {
      if (steps[k].moving.size() < 2) continue;
      for (std::size_t i = 0; i < k; ++i)
        if (result[i] == steps[k].moving) {
          sub_of_join.push_back(k);
          break;
        }
    }
    // The subassembly each step works on: the smallest joined-later moving side holding its
    // result (the sides form a tree, so the smallest is the innermost); n for the product.
    std::vector<std::size_t> owner(n, n);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t j : sub_of_join) {
        if (j <= k || !result[k].is_subset_of(steps[j].moving)) continue;
        if (owner[k] == n || steps[j].moving.size() < steps[owner[k]].moving.size()) owner[k] = j;
      }
    }
    std::vector<std::string> label(n);  // per joining step: "A", "B", ...
    int named = 0;
    std::unordered_map<PartSet, int, PartSetHash> last;  // each workpiece's last hemisphere
    out << "Assembly sequence for " << a.name << " ("
        << count(static_cast<long long>(a.parts.size()), "part") << ", "
        << count(static_cast<long long>(n), "step") << "):\n";
    for (std::size_t k = 0; k < n; ++k) {
      const Operation& op = steps[k];
      // Announce the subassemblies this step starts, outermost first.
      std::vector<std::size_t> chain;
      for (std::size_t o = owner[k]; o != n; o = owner[o])
        if (label[o].empty()) chain.push_back(o);
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        label[*it] = letter_name(named++);
        out << "  Subassembly " << label[*it]
            << ", made separately: " << names(a, steps[*it].moving) << ".\n";
      }
      const std::string where = owner[k] == n ? "the product" : "subassembly " + label[owner[k]];
      // Turning over: the step's hemisphere against the last one of its workpiece.
      const Hemisphere h = approach_hemisphere(op.motion, up_vector(up));
      const auto found = last.find(op.still);
      const Hemisphere before =
          found == last.end() ? Hemisphere::level : static_cast<Hemisphere>(found->second);
      if (h != Hemisphere::level && before != Hemisphere::level && h != before)
        out << "  Turn " << where << " over: step " << k + 1 << " comes from "
            << (h == Hemisphere::above ? "above" : "below") << ".\n";
      last.erase(op.still);
      last.erase(op.moving);
      last[result[k]] = static_cast<int>(h == Hemisphere::level ? before : h);

      const bool joins_sub = !label[k].empty();
      const std::string moving = joins_sub ? "subassembly " + label[k] : names(a, op.moving);
      const PartSet target =
          context.contacts != nullptr ? touched(*context.contacts, op.moving, op.still) : op.still;
      const long long so_far = op.still.size();
      std::string note = owner[k] == n ? count(so_far, "part") + " assembled so far"
                                       : "subassembly " + label[owner[k]] + ", " +
                                             count(so_far, "part") + " so far";
      const std::string target_words =
          target.empty() ? "the " + count(so_far, "part") + " assembled" : names(a, target);
      if (target.empty()) note.clear();
      out << "  " << k + 1 << ". " << step_words(a, moving, target_words, note, op.motion, up);
      for (const Interference& i :
           separated_interferences(context.interferences, op.moving, op.still)) {
        out << "; " << a.parts[i.a].name << " and " << a.parts[i.b].name << " overlap by about "
            << people_number(i.depth, output_scale(a)) << " in the model (planned through it)";
      }
      out << ".\n";
    }
    const SequenceCost& c = r.cost;
    out << "Chosen for "
        << (r.prefer == SequencePreference::file_order ? "file order (--prefer file-order)"
            : r.prefer == SequencePreference::depth
                ? "most parallelism (--prefer depth)"
                : "fewest reorientations (--prefer reorientations)")
        << ": " << count(c.reorientations, "reorientation") << ", "
        << count(c.subassembly_operations, "subassembly operation") << ", depth " << c.depth
        << ".\n";
  }
  const PlanStats& s = r.stats;
  const std::string trees = r.graph.node_count() > 0 ? r.graph.tree_count_string() : "0";
  out << "AND/OR graph: " << count(r.graph.node_count(), "node") << ", "
      << count(r.graph.arc_count(), "AND-arc") << ", " << trees
      << (trees == "1" ? " AND-tree" : " AND-trees")
      << (r.status == ExpandStatus::interrupted ? " (partial: interrupted)" : "") << ". "
      << count(s.separable.calls, "SEPARABLE call") << ", "
      << count(s.sweeps.misses + s.sweeps.uncached, "part-part sweep") << " ("
      << count(s.sweeps.hits, "cache hit") << "), "
      << count(s.separable.path_queries, "path-planner query") << ", " << people_seconds(s.seconds)
      << ".\n";
  if (r.stability) {
    const Vec3& g = r.stability->gravity;
    const int k = axis_of(g);
    const std::string down =
        k >= 0 ? std::string(g[k] < 0 ? "-" : "+") + "xyz"[k] : people_vec(g, 1.0);
    out << "Stability (--stable, gravity along " << down << "): held by "
        << names(a, r.stability->base) << "; "
        << count(static_cast<long long>(s.expand.unstable), "feasible operation")
        << " refused because a side would not stand.\n";
  }
  if (context.method == Method::linear) {
    const LinearStats& l = s.expand.linear;
    out << "Linear sequences: precedence expressions (" << to_string(context.linear.pe) << ", "
        << to_string(context.linear.scope) << ") decided " << l.pe_hits << " of "
        << count(l.movable_calls, "question") << "; " << l.geometric_calls
        << " asked the geometry.\n";
  }
}

void write_plan_dot(std::ostream& out, const Assembly& a, const AndOrGraph& g) {
  out << "digraph \"" << dot_escape(a.name) << "\" {\n"
      << "  // AND/OR graph of assembly sequences (thesis fig. 2.13): boxes are subassemblies,\n"
      << "  // each dot an AND-arc joining a subassembly to the two it comes apart into.\n"
      << "  node [shape=box, fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [arrowsize=0.6, fontname=\"Helvetica\", fontsize=8];\n";
  for (int i = 0; i < g.node_count(); ++i) {
    std::string label;
    for (int p : g.node(i).members()) {
      if (!label.empty()) label += "\\n";
      label += dot_escape(a.parts[static_cast<std::size_t>(p)].name);
    }
    out << "  n" << i << " [label=\"" << label << "\"];\n";
  }
  for (int i = 0; i < g.arc_count(); ++i) {
    const AndArc& arc = g.arc(i);
    out << "  a" << i << " [shape=point, width=0.08];\n"
        << "  n" << arc.parent << " -> a" << i << " [arrowhead=none];\n"
        << "  a" << i << " -> n" << arc.moving << " [label=\""
        << dot_escape(short_label(arc.motion)) << "\"];\n"
        << "  a" << i << " -> n" << arc.still << ";\n";
  }
  out << "}\n";
}

}  // namespace grasp
