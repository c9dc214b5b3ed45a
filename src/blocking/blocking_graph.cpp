// Directional blocking graphs, strong components, the reduced graph, ALL- and CONN-SUBASSEMBLIES
// (thesis §4.2, §4.6; figs. 4.5, 4.6).
#include "grasp/blocking/blocking_graph.h"

#include <algorithm>
#include <string>

#include "grasp/model/error.h"

namespace grasp {

BlockingGraph::BlockingGraph(int parts, std::vector<std::pair<int, int>> arcs)
    : parts_(parts), arcs_(std::move(arcs)) {
  if (parts < 0) throw Error("blocking graph: negative part count");
  by_tail_.resize(static_cast<std::size_t>(parts));
  out_.resize(static_cast<std::size_t>(parts));
  for (std::size_t id = 0; id < arcs_.size(); ++id) {
    const auto [i, j] = arcs_[id];
    if (i < 0 || i >= parts || j < 0 || j >= parts || i == j)
      throw Error("blocking graph: arc (" + std::to_string(i) + ", " + std::to_string(j) +
                  ") is not between two distinct parts");
    by_tail_[static_cast<std::size_t>(i)].emplace_back(j, static_cast<int>(id));
  }
  for (auto& list : by_tail_) {
    std::sort(list.begin(), list.end());
    for (std::size_t k = 1; k < list.size(); ++k)
      if (list[k].first == list[k - 1].first)
        throw Error("blocking graph: the arc to part " + std::to_string(list[k].first) +
                    " is given twice");
  }
  weight_.assign(arcs_.size(), 0);
  slot_.assign(arcs_.size(), -1);
}

int BlockingGraph::find(int i, int j) const {
  if (i < 0 || i >= parts_) return -1;
  const auto& list = by_tail_[static_cast<std::size_t>(i)];
  const auto it = std::lower_bound(list.begin(), list.end(), std::pair<int, int>{j, -1});
  return it != list.end() && it->first == j ? it->second : -1;
}

void BlockingGraph::add(int id, int delta) {
  const std::size_t a = static_cast<std::size_t>(id);
  const int before = weight_[a];
  const int after = before + delta;
  if (after < 0) throw Error("blocking graph: an arc weight below zero");
  weight_[a] = after;
  const auto [tail, head] = arcs_[a];
  std::vector<int>& out = out_[static_cast<std::size_t>(tail)];
  if (before == 0 && after > 0) {
    slot_[a] = static_cast<int>(out.size());
    out.push_back(id);
    ++present_;
  } else if (before > 0 && after == 0) {
    // Swap-remove: the last present arc of this tail takes the freed slot.
    const int last = out.back();
    out[static_cast<std::size_t>(slot_[a])] = last;
    slot_[static_cast<std::size_t>(last)] = slot_[a];
    out.pop_back();
    slot_[a] = -1;
    --present_;
  }
  (void)head;
}

namespace {
// The head part of arc `id`.
int head_of(const BlockingGraph& g, int id) { return g.arc(id).second; }
}  // namespace

StrongComponents strong_components(const BlockingGraph& g) {
  const int n = g.parts();
  StrongComponents sc;
  sc.component.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0);
  std::vector<char> on_stack(static_cast<std::size_t>(n), 0);
  std::vector<int> stack;
  // The explicit call stack: (part, next successor position).
  std::vector<std::pair<int, std::size_t>> calls;
  int counter = 0;
  for (int root = 0; root < n; ++root) {
    if (index[static_cast<std::size_t>(root)] >= 0) continue;
    calls.emplace_back(root, 0);
    while (!calls.empty()) {
      auto& [v, next] = calls.back();
      const std::size_t vs = static_cast<std::size_t>(v);
      if (next == 0 && index[vs] < 0) {
        index[vs] = low[vs] = counter++;
        stack.push_back(v);
        on_stack[vs] = 1;
      }
      const std::vector<int>& out = g.successors(v);
      if (next < out.size()) {
        const int w = head_of(g, out[next++]);
        const std::size_t ws = static_cast<std::size_t>(w);
        if (index[ws] < 0) {
          calls.emplace_back(w, 0);  // v's frame resumes after w's
        } else if (on_stack[ws]) {
          low[vs] = std::min(low[vs], index[ws]);
        }
        continue;
      }
      // All successors done: v closes a component when it is its root.
      if (low[vs] == index[vs]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[static_cast<std::size_t>(w)] = 0;
          sc.component[static_cast<std::size_t>(w)] = sc.count;
        } while (w != v);
        ++sc.count;
      }
      const int done = v;
      calls.pop_back();
      if (!calls.empty()) {
        const std::size_t parent = static_cast<std::size_t>(calls.back().first);
        low[parent] = std::min(low[parent], low[static_cast<std::size_t>(done)]);
      }
    }
  }
  return sc;
}

ReducedGraph reduce(const BlockingGraph& g, const StrongComponents& sc) {
  ReducedGraph r;
  r.parts = g.parts();
  r.node_of = sc.component;
  r.members.assign(static_cast<std::size_t>(sc.count), PartSet(g.parts()));
  r.succ.resize(static_cast<std::size_t>(sc.count));
  r.pred.resize(static_cast<std::size_t>(sc.count));
  for (int p = 0; p < g.parts(); ++p)
    r.members[static_cast<std::size_t>(sc.component[static_cast<std::size_t>(p)])].insert(p);
  std::vector<int> seen(static_cast<std::size_t>(sc.count), -1);
  for (int c = 0; c < sc.count; ++c) {
    for (const int p : r.members[static_cast<std::size_t>(c)].members()) {
      for (const int id : g.successors(p)) {
        const int d = sc.component[static_cast<std::size_t>(head_of(g, id))];
        if (d == c || seen[static_cast<std::size_t>(d)] == c) continue;
        seen[static_cast<std::size_t>(d)] = c;
        r.succ[static_cast<std::size_t>(c)].push_back(d);
        r.pred[static_cast<std::size_t>(d)].push_back(c);
      }
    }
  }
  return r;
}

ReducedGraph reduce(const BlockingGraph& g) { return reduce(g, strong_components(g)); }

Closures::Closures(const ReducedGraph& r) : r_(&r), mark_(r.members.size(), 0) {}

void Closures::close(int node, std::vector<char>& set, const std::vector<std::vector<int>>& next) {
  if (++epoch_ == 0) {  // wrapped: start the marks afresh
    std::fill(mark_.begin(), mark_.end(), 0);
    epoch_ = 1;
  }
  stack_.assign(1, node);
  mark_[static_cast<std::size_t>(node)] = epoch_;
  while (!stack_.empty()) {
    const int v = stack_.back();
    stack_.pop_back();
    set[static_cast<std::size_t>(v)] = 1;
    for (const int w : next[static_cast<std::size_t>(v)]) {
      // Nodes already in the set have their closure there already (the sets kept are closed).
      if (mark_[static_cast<std::size_t>(w)] == epoch_ || set[static_cast<std::size_t>(w)])
        continue;
      mark_[static_cast<std::size_t>(w)] = epoch_;
      stack_.push_back(w);
    }
  }
}

void Closures::add_pred(int node, std::vector<char>& set) { close(node, set, r_->pred); }
void Closures::add_succ(int node, std::vector<char>& set) { close(node, set, r_->succ); }

namespace {

using NodeSet = std::vector<char>;

PartSet parts_of(const ReducedGraph& r, const NodeSet& nodes) {
  PartSet s(r.parts);
  for (std::size_t c = 0; c < nodes.size(); ++c)
    if (nodes[c])
      r.members[c].for_each([&](int p) { s.insert(p); });
  return s;
}

// ALL-REDUCED (fig. 4.5): every directed partitioning (S1 ⊇ s1 closed under PRED, S2 ⊇ s2 closed
// under SUCC); reports S2, which nothing leaves.
bool all_reduced(const ReducedGraph& r, Closures& cl, const NodeSet& s1, const NodeSet& s2,
                 const std::function<bool(const PartSet&)>& report) {
  const std::size_t k = r.members.size();
  std::size_t pivot = k;
  for (std::size_t c = 0; c < k && pivot == k; ++c)
    if (!s1[c] && !s2[c]) pivot = c;
  if (pivot == k) {
    const bool any1 = std::find(s1.begin(), s1.end(), 1) != s1.end();
    const bool any2 = std::find(s2.begin(), s2.end(), 1) != s2.end();
    return !(any1 && any2) || report(parts_of(r, s2));
  }
  NodeSet with = s1;
  cl.add_pred(static_cast<int>(pivot), with);
  if (!all_reduced(r, cl, with, s2, report)) return false;
  NodeSet without = s2;
  cl.add_succ(static_cast<int>(pivot), without);
  return all_reduced(r, cl, s1, without, report);
}

struct ConnSearch {
  const ReducedGraph& r;
  std::vector<std::vector<int>> adjacent;  // per node, distinct neighbouring nodes in C(A)
  Closures cl;
  const std::function<bool(const PartSet&)>& report;
  bool stopped = false;

  // Nodes outside `s` adjacent to it.
  std::vector<int> neighbours_of(const NodeSet& s) const {
    std::vector<int> out;
    std::vector<char> taken(s.size(), 0);
    for (std::size_t c = 0; c < s.size(); ++c) {
      if (!s[c]) continue;
      for (const int d : adjacent[c]) {
        if (s[static_cast<std::size_t>(d)] || taken[static_cast<std::size_t>(d)]) continue;
        taken[static_cast<std::size_t>(d)] = 1;
        out.push_back(d);
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // CONN-REDUCED (fig. 4.6).
  void conn_reduced(NodeSet s1, NodeSet s2) {
    if (stopped) return;
    const std::size_t k = s1.size();
    // Connected components of A ∖ S1.
    std::vector<int> comp(k, -1);
    int count = 0;
    for (std::size_t c = 0; c < k; ++c) {
      if (s1[c] || comp[c] >= 0) continue;
      std::vector<int> stack = {static_cast<int>(c)};
      comp[c] = count;
      while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        for (const int w : adjacent[static_cast<std::size_t>(v)]) {
          if (s1[static_cast<std::size_t>(w)] || comp[static_cast<std::size_t>(w)] >= 0) continue;
          comp[static_cast<std::size_t>(w)] = count;
          stack.push_back(w);
        }
      }
      ++count;
    }
    if (count > 1) {
      int holder = -1;
      for (std::size_t c = 0; c < k; ++c) {
        if (!s2[c]) continue;
        if (holder >= 0 && comp[c] != holder) return;  // S2 spans two components
        holder = comp[c];
      }
      for (std::size_t c = 0; c < k; ++c)
        if (!s1[c] && comp[c] != holder) s1[c] = 1;
    }
    NodeSet rest(k, 0);
    for (std::size_t c = 0; c < k; ++c) rest[c] = s1[c] ? 0 : 1;
    if (!report(parts_of(r, rest))) {
      stopped = true;
      return;
    }
    for (const int n : neighbours_of(s1)) {
      if (stopped) return;
      if (s2[static_cast<std::size_t>(n)]) continue;
      NodeSet grown = s1;
      cl.add_pred(n, grown);
      conn_reduced(std::move(grown), s2);
      cl.add_succ(n, s2);
    }
  }
};

}  // namespace

void all_subassemblies(const ReducedGraph& r,
                       const std::function<void(const PartSet&)>& free_along_d) {
  all_subassemblies_until(r, [&](const PartSet& s) {
    free_along_d(s);
    return true;
  });
}

bool all_subassemblies_until(const ReducedGraph& r,
                             const std::function<bool(const PartSet&)>& free_along_d) {
  const std::size_t k = r.members.size();
  if (k < 2) return true;
  Closures cl(r);
  return all_reduced(r, cl, NodeSet(k, 0), NodeSet(k, 0), free_along_d);
}

void conn_subassemblies(const ReducedGraph& r, const std::vector<PartSet>& neighbours,
                        const std::function<void(const PartSet&)>& free_along_d) {
  conn_subassemblies_until(r, neighbours, [&](const PartSet& s) {
    free_along_d(s);
    return true;
  });
}

bool conn_subassemblies_until(const ReducedGraph& r, const std::vector<PartSet>& neighbours,
                              const std::function<bool(const PartSet&)>& free_along_d) {
  const std::size_t k = r.members.size();
  if (static_cast<int>(neighbours.size()) != r.parts)
    throw Error("conn_subassemblies: one neighbour set per part needed");
  if (k < 2) return true;
  ConnSearch search{r, std::vector<std::vector<int>>(k), Closures(r), free_along_d};
  for (int p = 0; p < r.parts; ++p) {
    const int c = r.node_of[static_cast<std::size_t>(p)];
    for (const int q : neighbours[static_cast<std::size_t>(p)].members()) {
      const int d = r.node_of[static_cast<std::size_t>(q)];
      if (d != c) search.adjacent[static_cast<std::size_t>(c)].push_back(d);
    }
  }
  for (auto& list : search.adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  // CONN-SUBASSEMBLIES (fig. 4.6): the first pivot n_i splits the partitionings into those with
  // n_i on the S1 side (S1, closed under PRED, moves along −d) and those with n_i on the other;
  // S3 collects the pivots already placed on the other side, with their successors. CONN-REDUCED
  // needs two non-empty sides: while S3 is empty (the first pivot), a second pivot n_j among S1's
  // neighbours splits again, as in the figure; once S3 holds nodes it is the second side itself.
  // (The figure's second loop, read literally, only tries neighbours outside S3 and so misses
  // the partitionings in which every neighbour of PRED(n_i) on the other side is in S3 — found
  // by the brute-force test.)
  NodeSet s3(k, 0);
  bool s3_empty = true;
  for (std::size_t ni = 0; ni < k && !search.stopped; ++ni) {
    if (s3[ni]) continue;
    NodeSet s1(k, 0);
    search.cl.add_pred(static_cast<int>(ni), s1);
    if (!s3_empty) {
      search.conn_reduced(s1, s3);
    } else {
      while (!search.stopped) {
        const std::vector<int> around = search.neighbours_of(s1);
        if (around.empty()) break;
        const int nj = around.front();
        NodeSet s2(k, 0);
        search.cl.add_succ(nj, s2);
        bool disjoint = true;
        for (std::size_t c = 0; c < k && disjoint; ++c) disjoint = !(s1[c] && s2[c]);
        if (disjoint) search.conn_reduced(s1, s2);
        search.cl.add_pred(nj, s1);
      }
    }
    search.cl.add_succ(static_cast<int>(ni), s3);
    s3_empty = false;
  }
  return !search.stopped;
}

}  // namespace grasp
