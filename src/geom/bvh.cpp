#include "grasp/geom/bvh.h"

#include <algorithm>
#include <numeric>
#include <queue>
#include <utility>

namespace grasp {
namespace {
constexpr int kLeafSize = 4;
}

Bvh::Bvh(std::vector<Box3> boxes) : boxes_(std::move(boxes)) {
  order_.resize(boxes_.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (!boxes_.empty()) {
    nodes_.reserve(2 * boxes_.size() / kLeafSize + 2);
    build(0, static_cast<int>(boxes_.size()));
  }
}

int Bvh::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Box3 box, centers;
  for (int i = first; i < first + count; ++i) {
    box.extend(boxes_[order_[i]]);
    centers.extend(boxes_[order_[i]].center());
  }
  nodes_[index].box = box;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  const Vec3 extent = centers.size();
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int a, int b) {
                     const double ca = boxes_[a].center()[axis], cb = boxes_[b].center()[axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = build(first, mid - first);
  const int right = build(mid, first + count - mid);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void Bvh::query(const Box3& box, const std::function<void(int)>& visit) const {
  if (nodes_.empty()) return;
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!node.box.overlaps(box)) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        if (boxes_[order_[i]].overlaps(box)) visit(order_[i]);
      }
    } else {
      stack.push_back(node.right);
      stack.push_back(node.left);
    }
  }
}

void Bvh::query_ray(const Vec3& origin, const Vec3& direction,
                    const std::function<void(int)>& visit) const {
  if (nodes_.empty()) return;
  auto hits = [&](const Box3& b) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      if (direction[k] == 0.0) {
        if (origin[k] < b.lo[k] || origin[k] > b.hi[k]) return false;
        continue;
      }
      double a = (b.lo[k] - origin[k]) / direction[k];
      double c = (b.hi[k] - origin[k]) / direction[k];
      if (a > c) std::swap(a, c);
      t0 = std::max(t0, a);
      t1 = std::min(t1, c);
      if (t0 > t1) return false;
    }
    return true;
  };
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!hits(node.box)) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        if (hits(boxes_[order_[i]])) visit(order_[i]);
      }
    } else {
      stack.push_back(node.right);
      stack.push_back(node.left);
    }
  }
}

namespace {
// Distance from p to the box (0 inside it).
double box_distance(const Box3& b, const Vec3& p) {
  const Vec3 below = (b.lo - p).cwiseMax(0.0);
  const Vec3 above = (p - b.hi).cwiseMax(0.0);
  return (below + above).norm();
}
}  // namespace

double Bvh::nearest(const Vec3& p, const std::function<double(int)>& dist, double upper) const {
  double best = upper;
  if (nodes_.empty()) return best;
  // Best-first: a min-heap of (box distance, node).
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.emplace(box_distance(nodes_[0].box, p), 0);
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    if (d >= best) break;  // every other open node is at least as far
    const Node& node = nodes_[index];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int b = order_[i];
        if (box_distance(boxes_[b], p) < best) best = std::min(best, dist(b));
      }
    } else {
      for (const int child : {node.left, node.right}) {
        const double dc = box_distance(nodes_[child].box, p);
        if (dc < best) open.emplace(dc, child);
      }
    }
  }
  return best;
}

void for_each_overlapping_pair(const Bvh& a, const Bvh& b, double margin,
                               const std::function<void(int, int)>& visit) {
  if (a.nodes_.empty() || b.nodes_.empty()) return;
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  while (!stack.empty()) {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const Bvh::Node& na = a.nodes_[ia];
    const Bvh::Node& nb = b.nodes_[ib];
    if (!na.box.inflated(margin).overlaps(nb.box)) continue;
    const bool leaf_a = na.left < 0, leaf_b = nb.left < 0;
    if (leaf_a && leaf_b) {
      for (int i = na.first; i < na.first + na.count; ++i) {
        const Box3 box = a.boxes_[a.order_[i]].inflated(margin);
        for (int j = nb.first; j < nb.first + nb.count; ++j) {
          if (box.overlaps(b.boxes_[b.order_[j]])) visit(a.order_[i], b.order_[j]);
        }
      }
    } else if (leaf_b || (!leaf_a && na.box.diagonal() >= nb.box.diagonal())) {
      stack.emplace_back(na.right, ib);
      stack.emplace_back(na.left, ib);
    } else {
      stack.emplace_back(ia, nb.right);
      stack.emplace_back(ia, nb.left);
    }
  }
}

}  // namespace grasp
