// The sequence chooser: dynamic programming over the AND/OR graph (docs/planning.md "The
// sequence").
//
// Reorientations are counted per workpiece: the still side of a step is the workpiece it is
// done on, and the joined result carries that workpiece's history on; a moving side built
// separately was held on its own, so its history ends when it is joined. The count of a tree
// is then its still child's count, plus its moving child's, plus one when the step's hemisphere
// differs from the last non-level hemisphere of the still child's workpiece. So a node's value
// depends on one more thing than its subtree's cost: that last hemisphere (none, above, below),
// the DP's state. The other two costs are a sum (subassembly operations) and a maximum (depth).
//
// reorientations first: per node and state, the lexicographic minimum of (R, S, D). This is
// exact: for a fixed arc and still-child state the two children are chosen independently;
// (R, S) adds, and a sum of lexicographically ordered pairs is least exactly when each term is
// least; among those, D = 1 + max(D_still, D_moving) is least when each child's D is.
// depth first: a maximum is not decomposable that way (a deeper moving child may be cheaper
// when the still child is deeper still), so the value is indexed by a depth bound as well:
// the least (R, S) of the trees of depth <= d, for d up to the root's least depth.
#include "grasp/plan/sequence_choice.h"

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>
#include <unordered_map>

#include "grasp/model/error.h"

namespace grasp {
namespace {

constexpr int kStates = 3;  // Hemisphere as the last non-level hemisphere: level means "none"
constexpr int kInf = INT_MAX / 4;

int state(Hemisphere h) { return static_cast<int>(h); }

// One step on a workpiece whose last non-level hemisphere is `last`: the new last, and whether
// the workpiece had to be turned over.
std::pair<int, int> step(int last, Hemisphere h) {
  if (h == Hemisphere::level) return {last, 0};
  return {state(h), last != state(Hemisphere::level) && last != state(h) ? 1 : 0};
}

bool subassembly_step(const AndOrGraph& g, const AndArc& a) {
  return g.node(a.moving).size() > 1 && g.node(a.still).size() > 1;
}

// The file-order rule's key: the highest part index of the moving side.
int file_key(const AndOrGraph& g, int arc) { return g.node(g.arc(arc).moving).members().back(); }

// Between arcs of equal cost: the one whose moving side has fewer parts (a part added to the
// base rather than a subassembly brought to it), then the file-order rule.
bool preferred_on_tie(const AndOrGraph& g, int a, int b) {
  const int sa = g.node(g.arc(a).moving).size(), sb = g.node(g.arc(b).moving).size();
  return sa != sb ? sa < sb : file_key(g, a) > file_key(g, b);
}

// Nodes children first: a child is a strict subset of its parent.
std::vector<int> by_size(const AndOrGraph& g) {
  std::vector<int> order(static_cast<std::size_t>(g.node_count()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&g](int a, int b) { return g.node(a).size() < g.node(b).size(); });
  return order;
}

std::vector<Hemisphere> arc_hemispheres(const AndOrGraph& g, UpAxis up) {
  std::vector<Hemisphere> h;
  h.reserve(static_cast<std::size_t>(g.arc_count()));
  for (int a = 0; a < g.arc_count(); ++a)
    h.push_back(approach_hemisphere(g.arc(a).motion, up_vector(up)));
  return h;
}

using Triple = std::tuple<int, int, int>;  // lexicographic; (kInf, ..) is "no tree"

// reorientations first: (R, S, D) per node and state, with the arc and still-child state that
// reach it.
ChosenTree choose_by_reorientations(const AndOrGraph& g, UpAxis up) {
  const std::size_t n = static_cast<std::size_t>(g.node_count());
  const std::vector<Hemisphere> hemi = arc_hemispheres(g, up);
  std::vector<std::array<Triple, kStates>> best(n);
  std::vector<std::array<std::pair<int, int>, kStates>> how(n);  // (arc, still state)
  for (auto& b : best) b.fill({kInf, kInf, kInf});
  for (auto& w : how) w.fill({-1, -1});
  auto cheapest = [&best](int node) {  // a moving child's state is irrelevant
    int h = 0;
    for (int k = 1; k < kStates; ++k)
      if (best[node][k] < best[node][h]) h = k;
    return h;
  };
  for (int i : by_size(g)) {
    auto& b = best[static_cast<std::size_t>(i)];
    if (g.is_leaf(i)) {
      b[state(Hemisphere::level)] = {0, 0, 0};
      continue;
    }
    auto& w = how[static_cast<std::size_t>(i)];
    for (int a : g.arcs_of(i)) {
      const AndArc& arc = g.arc(a);
      const Triple& m = best[static_cast<std::size_t>(arc.moving)][cheapest(arc.moving)];
      if (std::get<0>(m) >= kInf) continue;
      for (int hs = 0; hs < kStates; ++hs) {
        const Triple& s = best[static_cast<std::size_t>(arc.still)][hs];
        if (std::get<0>(s) >= kInf) continue;
        const auto [next, turn] = step(hs, hemi[static_cast<std::size_t>(a)]);
        const Triple c{std::get<0>(s) + std::get<0>(m) + turn,
                       std::get<1>(s) + std::get<1>(m) + (subassembly_step(g, arc) ? 1 : 0),
                       1 + std::max(std::get<2>(s), std::get<2>(m))};
        const int prev = w[next].first;
        if (c < b[next] || (c == b[next] && prev >= 0 && preferred_on_tie(g, a, prev))) {
          b[next] = c;
          w[next] = {a, hs};
        }
      }
    }
  }
  ChosenTree t;
  t.arcs.assign(n, -1);
  const int root_state = cheapest(0);
  const Triple& root = best[0][root_state];
  if (std::get<0>(root) >= kInf) return t;
  t.found = true;
  t.cost = {std::get<0>(root), std::get<1>(root), std::get<2>(root)};
  std::vector<std::pair<int, int>> todo{{0, root_state}};
  while (!todo.empty()) {
    const auto [node, h] = todo.back();
    todo.pop_back();
    if (g.is_leaf(node)) continue;
    const auto [a, hs] = how[static_cast<std::size_t>(node)][h];
    t.arcs[static_cast<std::size_t>(node)] = a;
    todo.push_back({g.arc(a).still, hs});
    todo.push_back({g.arc(a).moving, cheapest(g.arc(a).moving)});
  }
  return t;
}

// depth first: the least depth of each node's trees (kInf: none).
std::vector<int> least_depths(const AndOrGraph& g) {
  std::vector<int> depth(static_cast<std::size_t>(g.node_count()), kInf);
  for (int i : by_size(g)) {
    if (g.is_leaf(i)) {
      depth[static_cast<std::size_t>(i)] = 0;
      continue;
    }
    for (int a : g.arcs_of(i)) {
      const int d = std::max(depth[static_cast<std::size_t>(g.arc(a).moving)],
                             depth[static_cast<std::size_t>(g.arc(a).still)]);
      if (d < kInf)
        depth[static_cast<std::size_t>(i)] = std::min(depth[static_cast<std::size_t>(i)], d + 1);
    }
  }
  return depth;
}

// depth first: (R, S) per node, state and depth bound d <= cap(node) = min(|node| - 1, D*),
// D* the root's least depth. A tree of a node of k leaves has depth <= k - 1 <= |node| - 1, so
// the value saturates there and a larger bound reads the value at the cap.
ChosenTree choose_by_depth(const AndOrGraph& g, UpAxis up) {
  const std::size_t n = static_cast<std::size_t>(g.node_count());
  ChosenTree t;
  t.arcs.assign(n, -1);
  const std::vector<int> least = least_depths(g);
  const int root_depth = least[0];
  if (root_depth >= kInf) return t;
  const std::vector<Hemisphere> hemi = arc_hemispheres(g, up);
  using Pair = std::pair<int, int>;  // (R, S)
  std::vector<int> cap(n);
  std::vector<std::size_t> offset(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cap[i] = std::min(g.node(static_cast<int>(i)).size() - 1, root_depth);
    offset[i + 1] = offset[i] + static_cast<std::size_t>(kStates * (cap[i] + 1));
  }
  std::vector<Pair> f(offset[n], {kInf, kInf});
  auto at = [&](int node, int h, int d) -> Pair& {
    const std::size_t i = static_cast<std::size_t>(node);
    return f[offset[i] + static_cast<std::size_t>(h * (cap[i] + 1) + std::min(d, cap[i]))];
  };
  auto cheapest = [&](int node, int d) {
    int h = 0;
    for (int k = 1; k < kStates; ++k)
      if (at(node, k, d) < at(node, h, d)) h = k;
    return h;
  };
  // The best (R, S) of node i at state `next` and bound d over its arcs, and the arc and still
  // state reaching it; the same scan serves the pass and the reconstruction.
  auto scan = [&](int i, int next, int d) {
    Pair best{kInf, kInf};
    std::pair<int, int> how{-1, -1};
    for (int a : g.arcs_of(i)) {
      const AndArc& arc = g.arc(a);
      const Pair& m = at(arc.moving, cheapest(arc.moving, d - 1), d - 1);
      if (m.first >= kInf) continue;
      for (int hs = 0; hs < kStates; ++hs) {
        const Pair& s = at(arc.still, hs, d - 1);
        if (s.first >= kInf) continue;
        const auto [to, turn] = step(hs, hemi[static_cast<std::size_t>(a)]);
        if (to != next) continue;
        const Pair c{s.first + m.first + turn,
                     s.second + m.second + (subassembly_step(g, arc) ? 1 : 0)};
        if (c < best || (c == best && how.first >= 0 && preferred_on_tie(g, a, how.first))) {
          best = c;
          how = {a, hs};
        }
      }
    }
    return std::make_pair(best, how);
  };
  for (int i : by_size(g)) {
    const std::size_t k = static_cast<std::size_t>(i);
    for (int d = 0; d <= cap[k]; ++d) {
      if (g.is_leaf(i)) {
        at(i, state(Hemisphere::level), d) = {0, 0};
        continue;
      }
      if (d < least[k]) continue;
      for (int h = 0; h < kStates; ++h) at(i, h, d) = scan(i, h, d).first;
    }
  }
  const int root_state = cheapest(0, root_depth);
  const Pair root = at(0, root_state, root_depth);
  t.found = true;
  t.cost = {root.first, root.second, root_depth};
  struct Todo {
    int node, h, d;
  };
  std::vector<Todo> todo{{0, root_state, root_depth}};
  while (!todo.empty()) {
    const Todo x = todo.back();
    todo.pop_back();
    if (g.is_leaf(x.node)) continue;
    const auto [a, hs] = scan(x.node, x.h, x.d).second;
    t.arcs[static_cast<std::size_t>(x.node)] = a;
    todo.push_back({g.arc(a).still, hs, x.d - 1});
    todo.push_back({g.arc(a).moving, cheapest(g.arc(a).moving, x.d - 1), x.d - 1});
  }
  return t;
}

// file order: at each node the arc whose moving side holds the highest part index (the first
// added on ties), among those whose children both have a tree.
ChosenTree choose_by_file_order(const AndOrGraph& g, UpAxis up) {
  ChosenTree t;
  t.arcs.assign(static_cast<std::size_t>(g.node_count()), -1);
  const std::vector<mpz_class> trees = g.tree_counts();
  if (trees[0] == 0) return t;
  std::vector<int> choice(t.arcs.size(), -1);
  for (int i = 0; i < g.node_count(); ++i) {
    if (g.is_leaf(i)) continue;
    int best = -1;
    for (int a : g.arcs_of(i)) {
      const AndArc& arc = g.arc(a);
      if (trees[static_cast<std::size_t>(arc.moving)] == 0 ||
          trees[static_cast<std::size_t>(arc.still)] == 0)
        continue;
      if (best < 0 || file_key(g, a) > file_key(g, best)) best = a;
    }
    choice[static_cast<std::size_t>(i)] = best;
  }
  // Keep only the nodes the tree reaches.
  std::vector<int> todo{0};
  while (!todo.empty()) {
    const int node = todo.back();
    todo.pop_back();
    const int a = choice[static_cast<std::size_t>(node)];
    if (a < 0) continue;
    t.arcs[static_cast<std::size_t>(node)] = a;
    todo.push_back(g.arc(a).moving);
    todo.push_back(g.arc(a).still);
  }
  t.found = true;
  t.cost = tree_cost(g, t.arcs, up);
  return t;
}

void linearise(const AndOrGraph& g, int node, const std::vector<int>& arcs,
               std::vector<Operation>& out) {
  const int a = arcs[static_cast<std::size_t>(node)];
  if (a < 0) return;
  const AndArc& arc = g.arc(a);
  out.push_back({g.node(arc.moving), g.node(arc.still), arc.motion});
  linearise(g, arc.moving, arcs, out);
  linearise(g, arc.still, arcs, out);
}

int tree_depth(const AndOrGraph& g, int node, const std::vector<int>& arcs) {
  const int a = arcs[static_cast<std::size_t>(node)];
  if (a < 0) return 0;
  return 1 + std::max(tree_depth(g, g.arc(a).moving, arcs), tree_depth(g, g.arc(a).still, arcs));
}

}  // namespace

std::string_view to_string(SequencePreference p) {
  switch (p) {
    case SequencePreference::reorientations:
      return "reorientations";
    case SequencePreference::depth:
      return "depth";
    case SequencePreference::file_order:
      return "file-order";
  }
  return "?";
}

SequencePreference parse_sequence_preference(std::string_view name) {
  for (SequencePreference p : {SequencePreference::reorientations, SequencePreference::depth,
                               SequencePreference::file_order})
    if (name == to_string(p)) return p;
  throw Error("unknown sequence preference '" + std::string(name) +
              "' (choose reorientations, depth or file-order)");
}

Hemisphere approach_hemisphere(const Motion& m, const Vec3& up) {
  Vec3 d = Vec3::Zero();
  switch (m.type) {
    case MotionType::translation:
      d = m.direction;
      break;
    case MotionType::twist:
      d = m.axis;
      break;
    case MotionType::rotation:
      d = m.exit;
      break;
    case MotionType::path:
    case MotionType::unspecified:
      return Hemisphere::level;
  }
  const double norm = d.norm();
  if (!(norm > 0.0)) return Hemisphere::level;
  const double c = d.dot(up) / norm;
  if (c > std::sin(1e-3)) return Hemisphere::above;
  if (c < -std::sin(1e-3)) return Hemisphere::below;
  return Hemisphere::level;
}

ChosenTree choose_tree(const AndOrGraph& graph, SequencePreference preference, UpAxis up) {
  if (graph.node_count() == 0) return {};
  switch (preference) {
    case SequencePreference::reorientations:
      return choose_by_reorientations(graph, up);
    case SequencePreference::depth:
      return choose_by_depth(graph, up);
    case SequencePreference::file_order:
      return choose_by_file_order(graph, up);
  }
  return {};
}

SequenceCost tree_cost(const AndOrGraph& graph, const std::vector<int>& arcs, UpAxis up) {
  SequenceCost c;
  if (graph.node_count() == 0 || arcs.empty() || arcs[0] < 0) return c;
  const std::vector<Operation> ops = tree_sequence(graph, arcs);
  // In assembly order, each workpiece's last non-level hemisphere; a part never worked on has
  // none. The joined result continues the still side's workpiece.
  std::unordered_map<PartSet, int, PartSetHash> last;
  for (auto it = ops.rbegin(); it != ops.rend(); ++it) {
    const auto found = last.find(it->still);
    const int before = found == last.end() ? state(Hemisphere::level) : found->second;
    const auto [after, turn] = step(before, approach_hemisphere(it->motion, up_vector(up)));
    c.reorientations += turn;
    if (it->moving.size() > 1 && it->still.size() > 1) ++c.subassembly_operations;
    PartSet joined = it->moving;
    joined |= it->still;
    last.erase(it->still);
    last.erase(it->moving);
    last[joined] = after;
  }
  c.depth = tree_depth(graph, 0, arcs);
  return c;
}

std::vector<Operation> tree_sequence(const AndOrGraph& graph, const std::vector<int>& arcs) {
  std::vector<Operation> out;
  if (graph.node_count() == 0 || arcs.empty()) return out;
  linearise(graph, 0, arcs, out);
  return out;
}

}  // namespace grasp
