// Bounding-volume hierarchy over axis-aligned boxes, the broad phase of contact detection.
//
//   grasp::Bvh tree(boxes);                 // O(n log n)
//   tree.query(box, [&](int i) { ... });    // every i with boxes[i] overlapping box
//   grasp::for_each_overlapping_pair(a, b, [&](int i, int j) { ... });
//
// Median split on the longest axis, leaves of up to 4 boxes; deterministic (ties broken by
// index). A query costs O(log n + k) for k answers on well-spread boxes.
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "grasp/geom/types.h"

namespace grasp {

class Bvh {
 public:
  Bvh() = default;
  explicit Bvh(std::vector<Box3> boxes);

  [[nodiscard]] bool empty() const { return nodes_.empty(); }
  [[nodiscard]] const Box3& box(int i) const { return boxes_[i]; }
  [[nodiscard]] Box3 bounds() const { return nodes_.empty() ? Box3{} : nodes_[0].box; }
  void query(const Box3& box, const std::function<void(int)>& visit) const;
  // Calls visit(i) for every box whose segment-box slab test passes for the ray o + s d, s ≥ 0.
  void query_ray(const Vec3& origin, const Vec3& direction,
                 const std::function<void(int)>& visit) const;
  // The smallest dist(i) over all boxes, or `upper` when none is smaller. dist(i) must never be
  // below the distance from p to box(i) (a point-to-triangle distance for triangle boxes, say):
  // nodes are opened nearest first and skipped once their box is no nearer than the best found,
  // so a query near the surface costs O(log n) evaluations instead of n.
  [[nodiscard]] double nearest(const Vec3& p, const std::function<double(int)>& dist,
                               double upper = std::numeric_limits<double>::infinity()) const;

 private:
  struct Node {
    Box3 box;
    int first = 0, count = 0;  // leaf: range in order_; inner: count = 0
    int left = -1, right = -1;
  };
  int build(int first, int count);
  friend void for_each_overlapping_pair(const Bvh&, const Bvh&, double,
                                        const std::function<void(int, int)>&);

  std::vector<Box3> boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// Every pair (i, j) with a.box(i) inflated by `margin` overlapping b.box(j); dual-tree descent.
void for_each_overlapping_pair(const Bvh& a, const Bvh& b, double margin,
                               const std::function<void(int, int)>& visit);

}  // namespace grasp
