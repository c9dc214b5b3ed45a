#include "grasp/plan/and_or_graph.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "grasp/model/error.h"

namespace grasp {

AndOrGraph::AndOrGraph(const PartSet& whole) {
  if (whole.empty()) throw Error("AndOrGraph: the whole assembly has no parts");
  add_node(whole);
}

int AndOrGraph::add_node(const PartSet& parts) {
  if (parts.empty()) throw Error("AndOrGraph: a node needs at least one part");
  if (!nodes_.empty() && parts.universe() != nodes_[0].universe())
    throw Error("AndOrGraph: node of a different assembly (universe " +
                std::to_string(parts.universe()) + ", expected " +
                std::to_string(nodes_[0].universe()) + ")");
  const auto [it, added] = index_.try_emplace(parts, static_cast<int>(nodes_.size()));
  if (added) {
    nodes_.push_back(parts);
    out_.emplace_back();
    unit_.push_back(false);
  }
  return it->second;
}

void AndOrGraph::mark_unit(int node) {
  if (node < 0 || node >= node_count()) throw Error("AndOrGraph: no such node");
  if (!out_[static_cast<std::size_t>(node)].empty())
    throw Error("AndOrGraph: a node with arcs cannot be a unit");
  unit_[static_cast<std::size_t>(node)] = true;
}

int AndOrGraph::find(const PartSet& parts) const {
  const auto it = index_.find(parts);
  return it == index_.end() ? -1 : it->second;
}

int AndOrGraph::add_arc(int parent, int moving, int still, Motion motion) {
  const int n = node_count();
  if (parent < 0 || parent >= n || moving < 0 || moving >= n || still < 0 || still >= n)
    throw Error("AndOrGraph: arc refers to a node that does not exist");
  PartSet both = nodes_[moving];
  both &= nodes_[still];
  PartSet sum = nodes_[moving];
  sum |= nodes_[still];
  if (!both.empty() || sum != nodes_[parent])
    throw Error("AndOrGraph: the children of an arc must partition its parent");
  arcs_.push_back({parent, moving, still, std::move(motion)});
  out_[parent].push_back(arc_count() - 1);
  return arc_count() - 1;
}

mpz_class AndOrGraph::tree_count(int root) const {
  if (root < 0 || root >= node_count()) throw Error("AndOrGraph: no such root node");
  return tree_counts()[static_cast<std::size_t>(root)];
}

std::vector<mpz_class> AndOrGraph::tree_counts() const {
  // Children are strictly smaller than their parent, so visiting nodes by increasing size
  // evaluates the recursion bottom-up without a call stack.
  std::vector<int> order(nodes_.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<int> size(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) size[i] = nodes_[i].size();
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a] < size[b]; });
  std::vector<mpz_class> trees(nodes_.size());
  for (int i : order) {
    if (size[i] == 1 || unit_[static_cast<std::size_t>(i)]) {
      trees[i] = 1;
      continue;
    }
    mpz_class t = 0;
    for (int a : out_[i]) t += trees[arcs_[a].moving] * trees[arcs_[a].still];
    trees[i] = t;
  }
  return trees;
}

std::string AndOrGraph::tree_count_string(int root) const { return tree_count(root).get_str(); }

}  // namespace grasp
