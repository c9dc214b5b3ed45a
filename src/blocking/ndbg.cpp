#include "grasp/blocking/ndbg.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <string>

#include "grasp/model/error.h"

namespace grasp {

namespace {

// ---- exact signs of small polynomials in doubles (error-free transformations) ----
// A product of two doubles is exactly x + y (fma); a sum of such terms is summed exactly into a
// nonoverlapping expansion (Shewchuk's GROW-EXPANSION), whose largest nonzero component has
// the sign of the sum. Inputs here are unit normals and reference vectors, far from underflow;
// entries below 1e-140 in magnitude (whose products could underflow) go through the slow path
// of scaling, which never happens in practice but keeps the predicate exact.

void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

// Adds `b` to the expansion e[0..n) (nonoverlapping, increasing magnitude); zeros dropped.
int grow(double* e, int n, double b) {
  double q = b;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, err = 0.0;
    two_sum(q, e[i], sum, err);
    q = sum;
    if (err != 0.0) e[m++] = err;
  }
  if (q != 0.0) e[m++] = q;
  return m;
}

int expansion_sign(const double* e, int n) {
  for (int i = n - 1; i >= 0; --i)
    if (e[i] != 0.0) return e[i] > 0.0 ? 1 : -1;
  return 0;
}

// Adds x·y·z exactly to the expansion.
int add_triple(double* e, int n, double x, double y, double z) {
  const double p = x * y;
  const double pe = std::fma(x, y, -p);  // x·y = p + pe exactly
  const double t[4] = {p * z, std::fma(p, z, -(p * z)), pe * z, std::fma(pe, z, -(pe * z))};
  for (double v : t)
    if (v != 0.0) n = grow(e, n, v);
  return n;
}

bool tiny(const Vec3& v) {
  for (int i = 0; i < 3; ++i)
    if (v[i] != 0.0 && std::abs(v[i]) < 1e-140) return true;
  return false;
}

// Scales by a power of two (exact) so that the largest entry is about 1.
Vec3 rescaled(const Vec3& v) {
  const double m = v.cwiseAbs().maxCoeff();
  if (m == 0.0) return v;
  int ex = 0;
  std::frexp(m, &ex);
  return Vec3(std::ldexp(v[0], -ex), std::ldexp(v[1], -ex), std::ldexp(v[2], -ex));
}

int exact_orientation(const Vec3& a, const Vec3& b, const Vec3& c) {
  // 6 triple products, each at most 4 components: an expansion of at most 24 + 1 terms.
  double e[32];
  int n = 0;
  n = add_triple(e, n, a[0], b[1], c[2]);
  n = add_triple(e, n, -a[0], b[2], c[1]);
  n = add_triple(e, n, a[1], b[2], c[0]);
  n = add_triple(e, n, -a[1], b[0], c[2]);
  n = add_triple(e, n, a[2], b[0], c[1]);
  n = add_triple(e, n, -a[2], b[1], c[0]);
  return expansion_sign(e, n);
}

}  // namespace

NdbgStats& NdbgStats::operator+=(const NdbgStats& o) {
  constraints += o.constraints;
  circles += o.circles;
  vertices += o.vertices;
  edges += o.edges;
  faces += o.faces;
  cells_visited += o.cells_visited;
  crossings += o.crossings;
  return *this;
}

int orientation(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double m0 = b[1] * c[2] - b[2] * c[1];
  const double m1 = b[2] * c[0] - b[0] * c[2];
  const double m2 = b[0] * c[1] - b[1] * c[0];
  const double det = a[0] * m0 + a[1] * m1 + a[2] * m2;
  const double perm = std::abs(a[0]) * (std::abs(b[1] * c[2]) + std::abs(b[2] * c[1])) +
                      std::abs(a[1]) * (std::abs(b[2] * c[0]) + std::abs(b[0] * c[2])) +
                      std::abs(a[2]) * (std::abs(b[0] * c[1]) + std::abs(b[1] * c[0]));
  // Each of the 6 terms carries at most two roundings and the sum four more: 8 ulps of the
  // permanent bounds the error with room to spare.
  if (std::abs(det) > 8.0 * DBL_EPSILON * perm && perm > 1e-280) return det > 0.0 ? 1 : -1;
  if (tiny(a) || tiny(b) || tiny(c)) return exact_orientation(rescaled(a), rescaled(b), rescaled(c));
  return exact_orientation(a, b, c);
}

int dot_sign(const Vec3& a, const Vec3& b) {
  const double d = a.dot(b);
  const double bound = std::abs(a[0] * b[0]) + std::abs(a[1] * b[1]) + std::abs(a[2] * b[2]);
  if (std::abs(d) > 4.0 * DBL_EPSILON * bound && bound > 1e-280) return d > 0.0 ? 1 : -1;
  const Vec3 x = tiny(a) ? rescaled(a) : a, y = tiny(b) ? rescaled(b) : b;
  double e[8];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const double p = x[i] * y[i];
    if (p != 0.0) n = grow(e, n, p);
    const double pe = std::fma(x[i], y[i], -p);
    if (pe != 0.0) n = grow(e, n, pe);
  }
  return expansion_sign(e, n);
}

namespace {

// Circle k's crossings with the other circles of `normals`, sorted and grouped.
std::vector<std::vector<NdbgCrossing>> sorted_crossings(const std::vector<Vec3>& normals, int k) {
  const Vec3& nk = normals[static_cast<std::size_t>(k)];
  const auto normal = [&](int c) -> const Vec3& { return normals[static_cast<std::size_t>(c)]; };
  // Reference vectors a, b spanning the circle's plane (projected), b turned +90° about n_k.
  int small = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(nk[i]) < std::abs(nk[small])) small = i;
  const Vec3 a = nk.cross(Vec3::Unit(small));
  const Vec3 b = nk.cross(a);
  // The point s·(n_k × n_m): its coordinates along b and a are s·det[n_k, n_m, b], s·det[…, a].
  const auto half_of = [&](const NdbgCrossing& e) {
    const int y = e.sign * orientation(nk, normal(e.other), b);
    if (y != 0) return y > 0 ? 0 : 1;
    return e.sign * orientation(nk, normal(e.other), a) > 0 ? 0 : 1;
  };
  std::vector<std::pair<int, NdbgCrossing>> keyed;
  keyed.reserve(2 * normals.size());
  for (int m = 0; m < static_cast<int>(normals.size()); ++m) {
    if (m == k) continue;
    for (int s : {1, -1}) {
      const NdbgCrossing e{m, s};
      keyed.emplace_back(half_of(e), e);
    }
  }
  // Within a half, v1 before v2 when v2 is counter-clockwise of v1 about n_k:
  // n_k·(v1 × v2) = s1·s2·|n_k|²·det[n_k, n_m1, n_m2] > 0.
  const auto before = [&](const std::pair<int, NdbgCrossing>& x,
                          const std::pair<int, NdbgCrossing>& y) {
    if (x.first != y.first) return x.first < y.first;
    if (x.second.other == y.second.other) return false;  // same circle, same half: same point
    return x.second.sign * y.second.sign *
               orientation(nk, normal(x.second.other), normal(y.second.other)) >
           0;
  };
  std::sort(keyed.begin(), keyed.end(), before);
  std::vector<std::vector<NdbgCrossing>> groups;
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || before(keyed[i - 1], keyed[i])) groups.emplace_back();
    groups.back().push_back(keyed[i].second);
  }
  return groups;
}

}  // namespace

CrossingOrder::CrossingOrder(std::vector<Vec3> normals) : normals_(std::move(normals)) {
  groups_.resize(normals_.size());
  for (int c = 0; c < circles(); ++c) groups_[static_cast<std::size_t>(c)] = sorted_crossings(normals_, c);
}

int assign_circle(std::vector<Vec3>& normals, const Vec3& n, double cos_tolerance,
                  double relative_zero, int& sign) {
  // Round-off entries cleared, then normalised (as local freedom cleans its rows).
  Vec3 r = n;
  const double scale = r.cwiseAbs().maxCoeff();
  for (int j = 0; j < 3; ++j)
    if (std::abs(r[j]) <= relative_zero * scale) r[j] = 0.0;
  const double len = r.norm();
  sign = 0;
  if (len == 0.0 || !std::isfinite(len)) return -1;  // constrains nothing
  const Vec3 u = r / len;
  for (std::size_t k = 0; k < normals.size(); ++k) {
    const double d = normals[k].dot(u);
    if (std::abs(d) >= cos_tolerance) {
      sign = d > 0.0 ? 1 : -1;
      return static_cast<int>(k);
    }
  }
  sign = 1;
  normals.push_back(u);
  return static_cast<int>(normals.size()) - 1;
}

TranslationNdbg::TranslationNdbg(int parts, std::vector<std::pair<int, int>> arcs,
                                 std::vector<DirectionalConstraint> constraints,
                                 const NdbgOptions& options)
    : parts_(parts), arcs_(std::move(arcs)), constraints_(std::move(constraints)),
      options_(options) {
  const BlockingGraph probe(parts_, arcs_);  // validates the arcs
  const double cos_tol = std::cos(options_.angular_tolerance);
  std::vector<Vec3> normals;
  for (const DirectionalConstraint& c : constraints_) {
    const int arc = probe.find(c.moving, c.still);
    if (arc < 0)
      throw Error("non-directional blocking graph: a constraint from part " +
                  std::to_string(c.moving) + " to part " + std::to_string(c.still) +
                  " is not on one of the graph's arcs");
    int sign = 0;
    const int circle = assign_circle(normals, c.normal, cos_tol, options_.relative_zero, sign);
    circle_of_.push_back(circle);
    sign_of_.push_back(sign);
    if (circle < 0) continue;
    if (circle == static_cast<int>(circles_.size())) circles_.push_back({normals.back(), {}});
    std::vector<NdbgCircle::Weight>& w = circles_[static_cast<std::size_t>(circle)].weights;
    auto it = std::find_if(w.begin(), w.end(), [arc](const NdbgCircle::Weight& x) { return x.arc == arc; });
    if (it == w.end()) it = w.insert(w.end(), {arc, 0, 0});
    ++(sign > 0 ? it->plus : it->minus);
  }
  stats_.constraints = static_cast<int>(constraints_.size());
  finish();
}

TranslationNdbg::TranslationNdbg(int parts, std::vector<std::pair<int, int>> arcs,
                                 std::vector<NdbgCircle> circles, const NdbgOptions& options)
    : parts_(parts), arcs_(std::move(arcs)), options_(options), circles_(std::move(circles)) {
  check_circles();
  finish();
}

void TranslationNdbg::check_circles() {
  const BlockingGraph probe(parts_, arcs_);  // validates the arcs
  for (const NdbgCircle& c : circles_)
    for (const NdbgCircle::Weight& w : c.weights) {
      if (w.arc < 0 || w.arc >= probe.arc_ids())
        throw Error("non-directional blocking graph: a circle weighs on an arc that does not exist");
      stats_.constraints += w.plus + w.minus;
    }
}

TranslationNdbg::TranslationNdbg(int parts, std::vector<std::pair<int, int>> arcs,
                                 std::vector<NdbgCircle> circles, const CrossingOrder& order,
                                 const std::vector<int>& ids, const NdbgOptions& options)
    : parts_(parts), arcs_(std::move(arcs)), options_(options), circles_(std::move(circles)) {
  if (ids.size() != circles_.size())
    throw Error("non-directional blocking graph: one crossing-order id per circle needed");
  check_circles();
  for (const int id : ids)
    if (id < 0 || id >= order.circles())
      throw Error("non-directional blocking graph: a circle id outside the crossing order");
  finish(&order, &ids);
}

void TranslationNdbg::finish(const CrossingOrder* order, const std::vector<int>* ids) {
  signs_.assign(circles_.size(), 0);
  const int k = circles();
  stats_.circles = k;
  std::vector<int> local;  // crossing-order id → circle here, or −1
  if (order != nullptr) {
    local.assign(static_cast<std::size_t>(order->circles()), -1);
    for (int c = 0; c < k; ++c) local[static_cast<std::size_t>((*ids)[static_cast<std::size_t>(c)])] = c;
  }
  std::vector<Vec3> normals;
  if (order == nullptr)
    for (const NdbgCircle& c : circles_) normals.push_back(c.normal);
  if (k == 0) {
    stats_.faces = 1;
  } else if (k == 1) {
    stats_.edges = 1;
    stats_.faces = 2;
  } else {
    groups_.resize(static_cast<std::size_t>(k));
    for (int c = 0; c < k; ++c) {
      if (order == nullptr) {
        groups_[static_cast<std::size_t>(c)] = sorted_crossings(normals, c);
      } else {
        // The superset's order restricted to these circles; groups left empty vanish.
        std::vector<std::vector<Entry>>& mine = groups_[static_cast<std::size_t>(c)];
        for (const std::vector<NdbgCrossing>& g : order->of((*ids)[static_cast<std::size_t>(c)])) {
          std::vector<Entry> kept;
          for (const NdbgCrossing& e : g) {
            const int o = local[static_cast<std::size_t>(e.other)];
            if (o >= 0) kept.push_back({o, e.sign});
          }
          if (!kept.empty()) mine.push_back(std::move(kept));
        }
      }
      const std::vector<std::vector<Entry>>& groups = groups_[static_cast<std::size_t>(c)];
      stats_.edges += static_cast<std::int64_t>(groups.size());
      for (const std::vector<Entry>& g : groups) {
        const bool lowest = std::all_of(g.begin(), g.end(), [c](const Entry& e) { return e.other > c; });
        if (lowest) ++stats_.vertices;
      }
    }
    stats_.faces = stats_.edges - stats_.vertices + 2;  // Euler: every face is a disc
  }
}


void TranslationNdbg::set_sign(int circle, int sign, BlockingGraph& g) {
  const int old = signs_[circle];
  if (old == sign) return;
  // Where n·d > 0 the constraints whose normal is the circle's opposite are violated, where
  // n·d < 0 those along it.
  const auto violated = [](const NdbgCircle::Weight& a, int side) {
    return side > 0 ? a.minus : side < 0 ? a.plus : 0;
  };
  for (const NdbgCircle::Weight& a : circles_[static_cast<std::size_t>(circle)].weights) {
    const int delta = violated(a, sign) - violated(a, old);
    if (delta == 0) continue;
    g.add(a.arc, delta);
    ++stats_.crossings;
  }
  signs_[circle] = static_cast<signed char>(sign);
}

bool TranslationNdbg::traverse(
    const std::function<bool(const NdbgCell&, const BlockingGraph&)>& visit, bool vertices_only) {
  BlockingGraph g(parts_, arcs_);
  std::fill(signs_.begin(), signs_.end(), 0);
  NdbgCell cell;
  cell.signs = &signs_;
  const auto emit = [&](NdbgCellKind kind, const Vec3& d, int circle) {
    cell.kind = kind;
    cell.direction = d;
    cell.circle = circle;
    ++stats_.cells_visited;
    return visit(cell, g);
  };
  const int k = circles();
  if (k == 0) return emit(NdbgCellKind::face, Vec3::UnitZ(), -1);
  // Faces on both sides of an edge of circle c at direction d.
  const auto faces = [&](int c, const Vec3& d) {
    for (int side : {1, -1}) {
      set_sign(c, side, g);
      const Vec3 f = (d + side * 1e-3 * circle_normal(c)).normalized();
      if (!emit(NdbgCellKind::face, f, c)) return false;
    }
    set_sign(c, 0, g);
    return true;
  };
  if (k == 1) {
    if (vertices_only) {
      // No vertex: the closed edge is the critical set of directions (thesis §4.2.3).
      return emit(NdbgCellKind::edge, circle_normal(0).cross(Vec3::Unit(0)).norm() > 0.5
                                          ? circle_normal(0).cross(Vec3::Unit(0)).normalized()
                                          : circle_normal(0).cross(Vec3::Unit(1)).normalized(),
                  0);
    }
    Vec3 d = circle_normal(0).cross(Vec3::Unit(0));
    if (d.norm() < 0.5) d = circle_normal(0).cross(Vec3::Unit(1));
    d.normalize();
    if (!emit(NdbgCellKind::edge, d, 0)) return false;
    return faces(0, d);
  }
  const bool snapping = options_.snap_angle > 0.0;
  for (int c = 0; c < k; ++c) {
    const Vec3 nk = circle_normal(c);
    const std::vector<std::vector<Entry>>& groups = groups_[static_cast<std::size_t>(c)];
    std::vector<Vec3> at;  // rounded unit direction of each group
    for (const std::vector<Entry>& grp : groups)
      at.push_back((grp.front().sign * nk.cross(circle_normal(grp.front().other))).normalized());
    // Snapped: consecutive vertices within the snap angle form one cluster, starting after the
    // widest gap so that no cluster wraps around.
    std::vector<std::vector<int>> clusters;  // group indices
    if (snapping) {
      const std::size_t n = groups.size();
      std::size_t start = 0;
      double widest = -2.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double gap = -at[(i + n - 1) % n].dot(at[i]);  // larger when farther apart
        if (gap > widest) {
          widest = gap;
          start = i;
        }
      }
      const double cos_snap = std::cos(options_.snap_angle);
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t i = (start + j) % n;
        if (clusters.empty() || at[static_cast<std::size_t>(clusters.back().front())].dot(at[i]) < cos_snap)
          clusters.emplace_back();
        clusters.back().push_back(static_cast<int>(i));
      }
    } else {
      for (std::size_t i = 0; i < groups.size(); ++i) clusters.push_back({static_cast<int>(i)});
    }
    // The first cluster's DBG directly: the sign of every circle at its first vertex.
    // (The circles through the first vertex or its cluster slide there: no predicate needed.)
    const Entry& e0 = groups[static_cast<std::size_t>(clusters.front().front())].front();
    ++epoch_;
    at_first_.resize(static_cast<std::size_t>(k), 0);
    at_first_[static_cast<std::size_t>(c)] = epoch_;
    for (int gi : clusters.front())
      for (const Entry& e : groups[static_cast<std::size_t>(gi)]) at_first_[static_cast<std::size_t>(e.other)] = epoch_;
    for (int m = 0; m < k; ++m) {
      const int s = at_first_[static_cast<std::size_t>(m)] == epoch_
                        ? 0
                        : e0.sign * orientation(circle_normal(m), nk, circle_normal(e0.other));
      set_sign(m, s, g);
    }
    const std::size_t nc = clusters.size();
    for (std::size_t ci = 0; ci < nc; ++ci) {
      const std::vector<int>& cl = clusters[ci];
      const Vec3& here = at[static_cast<std::size_t>(cl.front())];
      // The vertex, from its lowest circle (snapping: from every circle through it).
      bool canonical = snapping;
      if (!snapping) {
        canonical = true;
        for (const Entry& e : groups[static_cast<std::size_t>(cl.front())])
          canonical = canonical && e.other > c;
      }
      if (canonical && !emit(NdbgCellKind::vertex, here, c)) return false;
      // Into the edge after it: each circle through the cluster takes the sign it has just past
      // its vertex, −s for the vertex s·(n_k × n_m) walked counter-clockwise about n_k.
      for (int gi : cl)
        for (const Entry& e : groups[static_cast<std::size_t>(gi)]) set_sign(e.other, -e.sign, g);
      const std::vector<int>& next = clusters[(ci + 1) % nc];
      if (!vertices_only) {
        const Vec3& from = at[static_cast<std::size_t>(cl.back())];
        const Vec3& to = at[static_cast<std::size_t>(next.front())];
        const Vec3 side = nk.cross(from);
        double theta = std::atan2(side.dot(to), from.dot(to));
        if (theta <= 0.0) theta += 2.0 * M_PI;
        const Vec3 mid = (std::cos(theta / 2) * from + std::sin(theta / 2) * side).normalized();
        if (!emit(NdbgCellKind::edge, mid, c)) return false;
        if (!faces(c, mid)) return false;
      }
      // Onto the next vertex (the first cluster again after the last edge).
      if (ci + 1 < nc)
        for (int gi : next)
          for (const Entry& e : groups[static_cast<std::size_t>(gi)]) set_sign(e.other, 0, g);
    }
  }
  return true;
}

}  // namespace grasp
