// Interference: parts whose interiors overlap by more than the tolerance.
//
// Two tests, both local to where the parts' boxes overlap:
//  - samples of each part's surface (vertices, edge midpoints, triangle centroids) that lie inside
//    the other part (ray parity; the winding number for an open mesh) farther than the
//    threshold from its surface: this finds a part sunk into, pushed through, or wholly inside
//    another, and is exact at the sample points;
//  - surfaces that cross transversally: a triangle pair whose common segment passes through the
//    interior of both triangles (touching surfaces meet only on edges or in a plane), probed
//    into the wedge behind both faces (probe_wedge), which finds crossed bars whose vertices all
//    lie outside each other. The threshold is the tolerance plus both parts' mesh deflection.
#include "grasp/contact/interference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>
#include <vector>

#include "contact/detail/features.h"

namespace grasp {
namespace {

struct Tri {
  Vec3 p[3];
  Vec3 n;
};

Tri triangle(const TriangleMesh& m, int t) {
  return {{m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}, m.normal(t)};
}

// The interval of L (direction dir) where triangle t crosses the plane with signed vertex
// distances d (vertices within eps of the plane count as on it).
std::pair<double, double> crossing(const Tri& t, const double d[3], const Vec3& dir, double eps) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](const Vec3& p) {
    const double s = dir.dot(p);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  };
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) <= eps) take(t.p[k]);
  }
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    if ((d[k] > eps && d[j] < -eps) || (d[k] < -eps && d[j] > eps)) {
      take(t.p[k] + d[k] / (d[k] - d[j]) * (t.p[j] - t.p[k]));
    }
  }
  return {lo, hi};
}

// A point where the two triangles cross transversally (their common segment passes through the
// interior of both), if they do.
std::optional<Vec3> crossing_point(const Tri& a, const Tri& b, double eps) {
  double db[3], da[3];
  for (int k = 0; k < 3; ++k) {
    db[k] = a.n.dot(b.p[k] - a.p[0]);
    da[k] = b.n.dot(a.p[k] - b.p[0]);
  }
  auto separated = [eps](const double d[3]) {
    return (d[0] > eps && d[1] > eps && d[2] > eps) || (d[0] < -eps && d[1] < -eps && d[2] < -eps);
  };
  if (separated(db) || separated(da)) return std::nullopt;
  auto flat = [eps](const double d[3]) {
    return std::abs(d[0]) <= eps && std::abs(d[1]) <= eps && std::abs(d[2]) <= eps;
  };
  if (flat(db) || flat(da)) return std::nullopt;
  Vec3 dir = a.n.cross(b.n);
  if (dir.norm() < 1e-12) return std::nullopt;
  dir.normalize();
  const auto [a0, a1] = crossing(a, da, dir, eps);
  const auto [b0, b1] = crossing(b, db, dir, eps);
  const double lo = std::max(a0, b0), hi = std::min(a1, b1);
  if (a0 > a1 || b0 > b1 || lo > hi + eps) return std::nullopt;
  // The middle of the common segment must be inside both triangles, away from their edges.
  const double mid = 0.5 * (lo + hi);
  auto point_on_line = [&](const Tri& t, const double d[3]) {
    // The crossing points of t with the other plane, interpolated to parameter `mid` along dir.
    std::vector<Vec3> pts;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(d[k]) <= eps) pts.push_back(t.p[k]);
    }
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if ((d[k] > eps && d[j] < -eps) || (d[k] < -eps && d[j] > eps)) {
        pts.push_back(t.p[k] + d[k] / (d[k] - d[j]) * (t.p[j] - t.p[k]));
      }
    }
    const auto [pmin, pmax] =
        std::minmax_element(pts.begin(), pts.end(),
                            [&](const Vec3& x, const Vec3& y) { return dir.dot(x) < dir.dot(y); });
    const double s0 = dir.dot(*pmin), s1 = dir.dot(*pmax);
    const double w = s1 > s0 ? (mid - s0) / (s1 - s0) : 0.0;
    return Vec3(*pmin + w * (*pmax - *pmin));
  };
  const Vec3 q = point_on_line(a, da);
  auto interior = [eps](const Tri& t, const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = t.p[(k + 1) % 3] - t.p[k];
      const Vec3 inward = t.n.cross(e).normalized();
      if (inward.dot(p - t.p[k]) <= eps) return false;
    }
    return true;
  };
  if (!interior(a, q) || !interior(b, q)) return std::nullopt;
  return q;
}

// Ray parity: does the ray from p along the unit `dir` cross the mesh an odd number of times?
bool odd_crossings(const detail::PartFeatures& f, const Vec3& p, const Vec3& dir) {
  const TriangleMesh& m = f.part->mesh;
  int hits = 0;
  f.triangles.query_ray(p, dir, [&](int t) { hits += ray_crosses_triangle(m, t, p, dir) ? 1 : 0; });
  return hits % 2 == 1;
}

// Generalised winding number of the mesh about p (Jacobson, Kavan and Sorkine-Hornung 2013): the
// signed solid angles of the triangles (Van Oosterom and Strackee's formula) summed over 4π. It
// is 1 inside and 0 outside a closed, outward-oriented mesh, and varies smoothly where a mesh
// has holes, so that an open mesh is judged like the solid it depicts. O(T) per point.
double winding_number(const TriangleMesh& m, const Vec3& p) {
  double sum = 0.0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const int i = static_cast<int>(t);
    const Vec3 a = m.corner(i, 0) - p, b = m.corner(i, 1) - p, c = m.corner(i, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += std::atan2(det, den);  // half the solid angle
  }
  return sum / (2.0 * std::numbers::pi);
}

// Is p inside the part? A closed manifold mesh answers by ray parity along one fixed direction,
// irrational-looking so that rays through vertices and edges of axis-aligned models are
// unlikely. An open or non-manifold one (the loader skipped a B-rep face it could not mesh, or a
// mesh file stayed open after repair) would let a ray out through a hole without crossing, so it
// pays for the winding number instead: inside when above one half. The callers ask only about
// points farther than the threshold from the surface, where the winding number is well away
// from its jumps.
bool inside(const detail::PartFeatures& f, const Vec3& p) {
  static const Vec3 direction = Vec3(0.5773, 0.6151, 0.5372).normalized();
  if (f.topology.closed()) return odd_crossings(f, p, direction);
  return winding_number(f.part->mesh, p) > 0.5;
}

double distance_to_triangle(const TriangleMesh& m, int i, const Vec3& p) {
  {
    const Vec3 a = m.corner(i, 0), b = m.corner(i, 1), c = m.corner(i, 2);
    // Closest point on triangle (Ericson, Real-Time Collision Detection §5.1.5).
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    Vec3 q;
    if (d1 <= 0 && d2 <= 0) {
      q = a;
    } else {
      const Vec3 bp = p - b;
      const double d3 = ab.dot(bp), d4 = ac.dot(bp);
      const Vec3 cp = p - c;
      const double d5 = ab.dot(cp), d6 = ac.dot(cp);
      const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
      if (d3 >= 0 && d4 <= d3) {
        q = b;
      } else if (d6 >= 0 && d5 <= d6) {
        q = c;
      } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        q = a + d1 / (d1 - d3) * ab;
      } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        q = a + d2 / (d2 - d6) * ac;
      } else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        q = b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
      } else {
        const double denom = 1.0 / (va + vb + vc);
        q = a + ab * (vb * denom) + ac * (vc * denom);
      }
    }
    return (p - q).norm();
  }
}

// Distance from p to the part's surface if it is more than `at_least`, else a value ≤ at_least.
// Points on or near the surface (most samples of touching parts) are settled by the triangles
// within reach; the others by a best-first search of the triangle BVH. (A brute force over every
// triangle there made the contacts of a 12-ball bearing 4× slower than its loading: the balls'
// samples lie far from the races' surfaces but inside their boxes.)
double distance_beyond(const detail::PartFeatures& f, const Vec3& p, double at_least) {
  double best = std::numeric_limits<double>::infinity();
  Box3 box;
  box.extend(p);
  f.triangles.query(box.inflated(at_least), [&](int t) {
    best = std::min(best, distance_to_triangle(f.part->mesh, t, p));
  });
  if (best <= at_least) return best;
  return f.triangles.nearest(
      p, [&](int t) { return distance_to_triangle(f.part->mesh, t, p); }, best);
}

// Whether a triangle of the part lies within r of p.
bool near_surface(const detail::PartFeatures& f, const Vec3& p, double r) {
  bool near = false;
  Box3 box;
  box.extend(p);
  f.triangles.query(box.inflated(r), [&](int t) {
    if (!near && distance_to_triangle(f.part->mesh, t, p) <= r) near = true;
  });
  return near;
}

// Samples of x whose depth in y is measured exactly, at most: the nearest-triangle search can
// cost a pass over all of y's triangles (from the centre of a sphere every triangle is about as
// near), and a damaged file with a ball three orders of magnitude too large made that 25 s. Fewer
// samples are that deep in any sound assembly; beyond them an even spread is measured, and the
// depth reported is the largest of those ("about", in the warning).
constexpr std::size_t kMaxMeasuredSamples = 256;

// Deepest sample of x's surface inside y (0 when none is deeper than the threshold).
double sample_depth(const detail::PartFeatures& x, const detail::PartFeatures& y,
                    double threshold) {
  const TriangleMesh& m = x.part->mesh;
  const Box3 region = y.box.inflated(-threshold);
  if (region.empty()) return 0.0;
  std::vector<Vec3> deep;  // farther than the threshold from y's surface, and inside y
  auto test = [&](const Vec3& p) {
    if (!region.overlaps(Box3{p, p}) || near_surface(y, p, threshold)) return;
    if (inside(y, p)) deep.push_back(p);
  };
  for (const Vec3& v : m.vertices) test(v);
  for (const auto& e : x.topology.edges()) test(0.5 * (m.vertices[e.v0] + m.vertices[e.v1]));
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const int i = static_cast<int>(t);
    test((m.corner(i, 0) + m.corner(i, 1) + m.corner(i, 2)) / 3.0);
  }
  double depth = 0.0;
  const std::size_t stride = std::max<std::size_t>(1, (deep.size() + kMaxMeasuredSamples - 1) /
                                                          kMaxMeasuredSamples);
  for (std::size_t k = 0; k < deep.size(); k += stride)
    depth = std::max(depth, distance_beyond(y, deep[k], threshold));
  return depth;
}

// Where two surfaces cross, the parts overlap in the wedge behind both faces, unless the
// crossing is a meshing artefact of surfaces that meet (a shaft in a hole of equal radius, whose
// chords cross at a shallow angle with opposing normals). Probe into the wedge along the
// bisector of the inward normals: a point inside both parts, deeper than the threshold in each,
// is interference; its depth is the smaller of its two distances to the surfaces.
constexpr int kMaxProbedCrossings = 256;

double probe_wedge(const detail::PartFeatures& fa, const detail::PartFeatures& fb, const Vec3& q,
                   const Vec3& na, const Vec3& nb, double threshold) {
  const Vec3 bisector = -(na + nb);
  if (bisector.norm() < 1e-6) return 0.0;
  const Vec3 d = bisector.normalized();
  // Steps growing by 25% from 4 thresholds while the probe stays inside both parts.
  double depth = 0.0;
  for (double s = 4.0 * threshold; s < 1e6 * threshold; s *= 1.25) {
    const Vec3 p = q + s * d;
    if (!fa.box.overlaps(Box3{p, p}) || !fb.box.overlaps(Box3{p, p})) break;
    const double da = distance_beyond(fa, p, threshold);
    const double db = distance_beyond(fb, p, threshold);
    if (da <= threshold || db <= threshold) {
      if (depth > 0.0) break;
      continue;
    }
    if (!inside(fa, p) || !inside(fb, p)) break;
    depth = std::max(depth, std::min(da, db));
  }
  return depth;
}

}  // namespace

std::vector<Interference> find_interferences(const Assembly& assembly,
                                             const ContactOptions& options) {
  const double tol = resolve_tolerance(assembly, options);
  const int n = static_cast<int>(assembly.parts.size());
  std::vector<detail::PartFeatures> features;
  features.reserve(n);
  std::vector<Box3> boxes;
  for (const Part& p : assembly.parts) {
    features.push_back(detail::make_features(p, tol));
    boxes.push_back(features.back().box);
  }
  const Bvh parts(boxes);
  std::vector<std::pair<int, int>> candidates;
  for_each_overlapping_pair(parts, parts, 0.0, [&](int i, int j) {
    if (i < j) candidates.emplace_back(i, j);
  });
  std::sort(candidates.begin(), candidates.end());
  std::vector<Interference> result;
  std::size_t done = 0;
  for (const auto& [i, j] : candidates) {
    if (options.progress && ++done % 64 == 0) {
      options.progress(static_cast<double>(done) / static_cast<double>(candidates.size()));
    }
    const detail::PartFeatures& fa = features[i];
    const detail::PartFeatures& fb = features[j];
    const double threshold = tol + fa.deflection + fb.deflection;
    const TriangleMesh& ma = fa.part->mesh;
    const TriangleMesh& mb = fb.part->mesh;
    // Samples first: exact where they fall; crossings only when no sample is deep enough.
    double depth = std::max(sample_depth(fa, fb, threshold), sample_depth(fb, fa, threshold));
    int crossings = 0;
    if (depth <= threshold) {
      for_each_overlapping_pair(fa.triangles, fb.triangles, tol, [&](int ta, int tb) {
        if (crossings >= kMaxProbedCrossings || depth > threshold) return;
        const Tri x = triangle(ma, ta), y = triangle(mb, tb);
        if (auto q = crossing_point(x, y, tol)) {
          ++crossings;
          depth = std::max(depth, probe_wedge(fa, fb, *q, x.n, y.n, threshold));
        }
      });
    }
    if (depth > threshold) result.push_back({i, j, depth});
  }
  if (options.progress) options.progress(1.0);
  return result;
}

void record_interferences(ConnectionGraph& graph, const std::vector<Interference>& found) {
  bool added = false;
  for (const Interference& i : found) {
    Contact c;
    c.type = ContactType::interference;
    c.depth = i.depth;
    Link* link = nullptr;
    for (Link& l : graph.links)
      if (l.a == std::min(i.a, i.b) && l.b == std::max(i.a, i.b)) link = &l;
    if (link == nullptr) {
      Link l;
      l.a = std::min(i.a, i.b);
      l.b = std::max(i.a, i.b);
      graph.links.push_back(std::move(l));
      link = &graph.links.back();
      added = true;
    }
    std::erase_if(link->contacts, [](const Contact& k) {
      return k.type == ContactType::clearance || k.type == ContactType::interference;
    });
    link->contacts.push_back(std::move(c));
  }
  if (added) {
    std::sort(graph.links.begin(), graph.links.end(),
              [](const Link& x, const Link& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  }
}

std::vector<Interference> unexplained_interferences(const Assembly& assembly,
                                                    const ConnectionGraph& graph,
                                                    std::vector<Interference> found) {
  std::erase_if(found, [&](const Interference& i) {
    const Link* l = graph.find(i.a, i.b);
    if (l == nullptr) return false;
    double overlap = 0.0;
    for (const Contact& c : l->contacts) overlap = std::max(overlap, c.thread_overlap);
    if (overlap <= 0.0) return false;
    const double margin = graph.tolerance +
                          assembly.parts[static_cast<std::size_t>(i.a)].mesh_deflection +
                          assembly.parts[static_cast<std::size_t>(i.b)].mesh_deflection;
    return i.depth <= 1.25 * overlap + margin;
  });
  return found;
}

}  // namespace grasp
