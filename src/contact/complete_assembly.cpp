// COMPLETE-ASSEMBLY (thesis App. A.2): the broad phase and the dispatch to the contact rules.
//
// Broad phase: a BVH over part boxes gives the candidate part pairs; for each, a dual descent of
// the two parts' triangle BVHs gives the triangle pairs within the tolerance, which are grouped
// by (face of A, face of B). Only face pairs with nearby triangles are ever tested, so the cost
// is near-linear in the number of triangles for assemblies whose parts touch a few neighbours.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <tuple>

#include "contact/detail/features.h"
#include "contact/detail/rules.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/geom/distance.h"
#include "grasp/geom/polygon2.h"

namespace grasp {
namespace detail {

const PlanarSurface* planar(const Part& part, int face) {
  if (face < 0) return nullptr;
  return std::get_if<PlanarSurface>(&part.faces[face].surface);
}

PlaneFrame::PlaneFrame(const PlanarSurface& plane)
    : origin(plane.origin),
      normal(plane.normal),
      u(any_perpendicular(plane.normal)),
      v(plane.normal.cross(any_perpendicular(plane.normal))) {}

Polygon2 PlaneFrame::triangle(const TriangleMesh& mesh, int t) const {
  Polygon2 p = {project(mesh.corner(t, 0)), project(mesh.corner(t, 1)), project(mesh.corner(t, 2))};
  if (signed_area(p) < 0.0) std::swap(p[1], p[2]);
  return p;
}

int triangle_edge(const PartFeatures& f, int triangle, int slot) {
  return f.topology.triangle_edges(triangle)[slot];
}

PartFeatures make_features(const Part& part, double eps) {
  PartFeatures f;
  f.part = &part;
  const TriangleMesh& mesh = part.mesh;
  f.topology = MeshTopology(mesh);
  const int nt = static_cast<int>(mesh.triangles.size());
  f.face_of_triangle.assign(nt, -1);
  for (std::size_t i = 0; i < part.faces.size(); ++i) {
    for (int t : part.faces[i].triangles) {
      if (t >= 0 && t < nt) f.face_of_triangle[t] = static_cast<int>(i);
    }
  }
  const auto& edges = f.topology.edges();
  f.edge_kind.assign(edges.size(), EdgeKind::border);
  f.polyhedral_edge.assign(edges.size(), false);
  // Facets of planar faces, or of no face at all, take part in the polyhedral rules; facets that
  // approximate a curved face do not (their contacts are the analytic ones).
  auto on_plane = [&](int t) {
    const int face = f.face_of_triangle[t];
    return face < 0 || planar(part, face) != nullptr;
  };
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto& edge = edges[e];
    if (edge.extra > 0) {
      f.edge_kind[e] = EdgeKind::nonmanifold;
      continue;
    }
    if (edge.t1 < 0) continue;  // border
    if (f.face_of_triangle[edge.t0] == f.face_of_triangle[edge.t1] &&
        f.face_of_triangle[edge.t0] >= 0) {
      f.edge_kind[e] = EdgeKind::flat;
      continue;
    }
    // Third vertex of t1 against the plane of t0.
    const auto& tri = mesh.triangles[edge.t1];
    int w = tri[0];
    for (int v : tri) {
      if (v != edge.v0 && v != edge.v1) w = v;
    }
    const double d = mesh.normal(edge.t0).dot(mesh.vertices[w] - mesh.vertices[edge.v0]);
    f.edge_kind[e] = d < -eps ? EdgeKind::convex : (d > eps ? EdgeKind::concave : EdgeKind::flat);
    f.polyhedral_edge[e] = on_plane(edge.t0) && on_plane(edge.t1);
  }
  // Convex corners: every incident triangle's plane has the neighbourhood behind it, and the
  // incident normals span space (a vertex inside a face or on an edge is not a corner).
  const int nv = static_cast<int>(mesh.vertices.size());
  f.convex_vertex.assign(nv, false);
  for (int v = 0; v < nv; ++v) {
    const std::vector<int> tris = f.topology.vertex_triangles(v);
    if (tris.size() < 3) continue;
    if (!std::all_of(tris.begin(), tris.end(), on_plane)) continue;
    bool convex = true;
    for (int t : tris) {
      const Vec3 n = mesh.normal(t);
      for (int s : tris) {
        for (int w : mesh.triangles[s]) {
          if (n.dot(mesh.vertices[w] - mesh.vertices[v]) > eps) convex = false;
        }
      }
      if (!convex) break;
    }
    if (!convex) continue;
    bool spans = false;
    for (std::size_t i = 0; i < tris.size() && !spans; ++i) {
      for (std::size_t j = i + 1; j < tris.size() && !spans; ++j) {
        for (std::size_t k = j + 1; k < tris.size() && !spans; ++k) {
          spans =
              std::abs(mesh.normal(tris[i]).cross(mesh.normal(tris[j])).dot(mesh.normal(tris[k]))) >
              1e-6;
        }
      }
    }
    f.convex_vertex[v] = spans;
  }
  std::vector<Box3> boxes(nt);
  for (int t = 0; t < nt; ++t) boxes[t] = mesh.triangle_box(t);
  f.triangles = Bvh(std::move(boxes));
  f.box = mesh.bounding_box();
  f.deflection = part.mesh_deflection;
  return f;
}

namespace {

template <class Fn>
void parallel_for(int count, int threads, const Fn& fn) {
  if (threads <= 1 || count < 2) {
    for (int i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) {
    pool.emplace_back([&] {
      for (int i = next++; i < count; i = next++) fn(i);
    });
  }
  for (std::thread& t : pool) t.join();
}

// The box of a face's triangles.
Box3 face_box(const Part& part, int face) {
  Box3 box;
  for (int t : part.faces[static_cast<std::size_t>(face)].triangles)
    for (int k = 0; k < 3; ++k) box.extend(part.mesh.corner(t, k));
  return box;
}

std::vector<Contact> pair_contacts(const PartFeatures& fa, const PartFeatures& fb,
                                   const Assembly& assembly, const ContactOptions& options,
                                   double tolerance) {
  const double margin = tolerance + fa.deflection + fb.deflection;
  TrianglePairs pairs;
  for_each_overlapping_pair(fa.triangles, fb.triangles, margin,
                            [&](int i, int j) { pairs.emplace_back(i, j); });
  std::vector<Contact> contacts;
  if (pairs.empty() && !options.guess_threads) return contacts;
  std::sort(pairs.begin(), pairs.end());
  std::map<std::pair<int, int>, TrianglePairs> by_faces;
  for (const auto& [ta, tb] : pairs) {
    const int a = fa.face_of_triangle[ta], b = fb.face_of_triangle[tb];
    if (a >= 0 && b >= 0) by_faces[{a, b}].emplace_back(ta, tb);
  }
  const detail::RuleContext context{fa,        fb, tolerance, options.angular_tolerance,
                                    assembly.threads, options.guess_threads};
  const Part& pa = *fa.part;
  const Part& pb = *fb.part;
  for (const auto& [faces, face_pairs] : by_faces) {
    const SurfaceType ta = surface_type(pa.faces[faces.first].surface);
    const SurfaceType tb = surface_type(pb.faces[faces.second].surface);
    if (ta == SurfaceType::freeform || tb == SurfaceType::freeform) {
      detail::freeform_contact(context, faces.first, faces.second, face_pairs, contacts);
    } else if (ta == SurfaceType::plane && tb == SurfaceType::plane) {
      detail::planar_contact(context, faces.first, faces.second, face_pairs, contacts);
    } else if (ta == SurfaceType::cylinder && tb == SurfaceType::cylinder) {
      detail::cylindrical_contact(context, faces.first, faces.second, face_pairs, contacts);
    } else if (ta == SurfaceType::cylinder && tb == SurfaceType::plane) {
      detail::cylinder_plane_contact(context, faces.first, faces.second, true, contacts);
    } else if (ta == SurfaceType::plane && tb == SurfaceType::cylinder) {
      detail::cylinder_plane_contact(context, faces.first, faces.second, false, contacts);
    } else if (ta == SurfaceType::sphere && tb == SurfaceType::plane) {
      detail::sphere_plane_contact(context, faces.first, faces.second, true, contacts);
    } else if (ta == SurfaceType::plane && tb == SurfaceType::sphere) {
      detail::sphere_plane_contact(context, faces.first, faces.second, false, contacts);
    } else if (ta == SurfaceType::sphere && tb == SurfaceType::sphere) {
      // The ball is a convex one; a socket meets the other ball.
      const auto& sa = std::get<SphericalSurface>(pa.faces[faces.first].surface);
      detail::sphere_curved_contact(context, faces.first, faces.second, sa.convex, contacts);
    } else if (ta == SurfaceType::sphere) {
      detail::sphere_curved_contact(context, faces.first, faces.second, true, contacts);
    } else if (tb == SurfaceType::sphere) {
      detail::sphere_curved_contact(context, faces.first, faces.second, false, contacts);
    } else if (ta == SurfaceType::torus || tb == SurfaceType::torus ||
               (ta == SurfaceType::cone && tb == SurfaceType::cone)) {
      detail::coaxial_contact(context, faces.first, faces.second, contacts);
    }
  }
  // Cosmetic threads: a bolt's cylinder and its hole's overlap radially by up to 0.65 × pitch,
  // farther apart than the broad phase's margin wherever their facets' boxes are thin; every
  // shaft–hole pair of cylinder faces whose boxes meet is a candidate.
  if (options.guess_threads) {
    for (std::size_t i = 0; i < pa.faces.size(); ++i) {
      const auto* ci = std::get_if<CylindricalSurface>(&pa.faces[i].surface);
      if (ci == nullptr) continue;
      for (std::size_t j = 0; j < pb.faces.size(); ++j) {
        const auto* cj = std::get_if<CylindricalSurface>(&pb.faces[j].surface);
        if (cj == nullptr || ci->convex == cj->convex) continue;
        if (by_faces.count({static_cast<int>(i), static_cast<int>(j)}) != 0) continue;
        const double shaft = ci->convex ? ci->radius : cj->radius;
        const double hole = ci->convex ? cj->radius : ci->radius;
        if (shaft <= hole) continue;
        if (!face_box(pa, static_cast<int>(i)).inflated(margin).overlaps(
                face_box(pb, static_cast<int>(j))))
          continue;
        detail::cylindrical_contact(context, static_cast<int>(i), static_cast<int>(j), {},
                                    contacts);
      }
    }
  }
  if (options.polyhedral_contacts) detail::polyhedral_contacts(context, pairs, contacts);
  return contacts;
}

}  // namespace
}  // namespace detail

namespace {

// The clearance of a pair under the options (see ContactOptions::clearance).
double pair_clearance(const detail::PartFeatures& a, const detail::PartFeatures& b,
                      const ContactOptions& options) {
  if (options.clearance >= 0.0) return options.clearance;
  return kDefaultClearanceFraction * std::min(a.box.diagonal(), b.box.diagonal());
}

// Smallest distance between two boxes (0 when they overlap).
double box_distance(const Box3& a, const Box3& b) {
  const Vec3 gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(Vec3::Zero());
  return gap.norm();
}

// Union-find over part indices, for the islands of the contact graph.
struct Islands {
  explicit Islands(int n) : parent(static_cast<std::size_t>(n)) {
    for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
  }
  int find(int i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  }
  bool join(int i, int j) {
    i = find(i);
    j = find(j);
    if (i == j) return false;
    parent[static_cast<std::size_t>(std::max(i, j))] = std::min(i, j);
    return true;
  }
  std::vector<int> parent;
};

// Clearance links (ContactOptions::clearance): pairs without a contact whose surfaces come within
// their clearance; in the automatic mode only those that join islands, nearest first. Links stay
// sorted by (a, b).
void add_clearance_links(const Assembly& assembly, const std::vector<detail::PartFeatures>& f,
                         const ContactOptions& options, int threads, ConnectionGraph& graph) {
  if (options.clearance == 0.0) return;
  const bool automatic = options.clearance < 0.0;
  const int n = graph.part_count;
  Islands islands(n);
  std::set<std::pair<int, int>> linked;
  for (const Link& l : graph.links) {
    linked.emplace(l.a, l.b);
    islands.join(l.a, l.b);
  }
  double margin = 0.0;
  std::vector<Box3> boxes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    boxes[i] = f[i].box;
    margin = std::max(margin, pair_clearance(f[i], f[i], options));
  }
  const Bvh parts(boxes);
  std::vector<std::pair<int, int>> candidates;
  for_each_overlapping_pair(parts, parts, margin, [&](int i, int j) {
    if (i >= j || linked.count({i, j}) != 0) return;
    if (automatic && islands.find(i) == islands.find(j)) return;
    if (box_distance(f[i].box, f[j].box) <= pair_clearance(f[i], f[j], options))
      candidates.emplace_back(i, j);
  });
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::optional<ClosestPair>> found(candidates.size());
  detail::parallel_for(static_cast<int>(candidates.size()), threads, [&](int k) {
    const auto [i, j] = candidates[k];
    found[k] = mesh_distance(assembly.parts[i].mesh, f[i].triangles, assembly.parts[j].mesh,
                             f[j].triangles, pair_clearance(f[i], f[j], options));
  });
  // Nearest first (ties by part pair), so the automatic mode keeps the smallest gaps.
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (found[k]) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return std::tie(found[x]->distance, candidates[x]) <
           std::tie(found[y]->distance, candidates[y]);
  });
  bool added = false;
  for (std::size_t k : order) {
    Link link;
    link.a = candidates[k].first;
    link.b = candidates[k].second;
    if (automatic && !islands.join(link.a, link.b)) continue;
    Contact c;
    c.type = ContactType::clearance;
    c.gap = found[k]->distance;
    c.points = {found[k]->on_first, found[k]->on_second};
    const Vec3 d = found[k]->on_second - found[k]->on_first;
    const Vec3 towards = d.norm() > 0.0 ? d : Vec3(f[link.b].box.center() - f[link.a].box.center());
    c.normal = towards.norm() > 0.0 ? Vec3(towards.normalized()) : Vec3(Vec3::UnitZ());
    link.contacts.push_back(std::move(c));
    graph.links.push_back(std::move(link));
    added = true;
  }
  if (added) {
    std::sort(graph.links.begin(), graph.links.end(),
              [](const Link& x, const Link& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  }
}

}  // namespace

double resolve_tolerance(const Assembly& assembly, const ContactOptions& options) {
  return resolve_tolerances(assembly, options.tolerance, options.angular_tolerance).length;
}

ConnectionGraph complete_assembly(const Assembly& assembly, const ContactOptions& options) {
  ConnectionGraph graph;
  graph.part_count = static_cast<int>(assembly.parts.size());
  graph.tolerance = resolve_tolerance(assembly, options);
  graph.angular_tolerance = options.angular_tolerance;
  const double tol = graph.tolerance;
  const int n = graph.part_count;
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  std::vector<detail::PartFeatures> features(n);
  detail::parallel_for(n, threads,
                       [&](int i) { features[i] = detail::make_features(assembly.parts[i], tol); });

  double max_deflection = 0.0;
  std::vector<Box3> boxes(n);
  for (int i = 0; i < n; ++i) {
    boxes[i] = features[i].box;
    max_deflection = std::max(max_deflection, features[i].deflection);
  }
  const Bvh parts_bvh(boxes);
  std::vector<std::pair<int, int>> candidates;
  for_each_overlapping_pair(parts_bvh, parts_bvh, tol + 2 * max_deflection, [&](int i, int j) {
    if (i < j) candidates.emplace_back(i, j);
  });
  std::sort(candidates.begin(), candidates.end());

  std::vector<std::vector<Contact>> found(candidates.size());
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  detail::parallel_for(static_cast<int>(candidates.size()), threads, [&](int k) {
    const auto [i, j] = candidates[k];
    found[k] = detail::pair_contacts(features[i], features[j], assembly, options, tol);
    const int finished = ++done;
    if (options.progress && (finished % 64 == 0)) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(static_cast<double>(finished) / static_cast<double>(candidates.size()));
    }
  });

  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (found[k].empty()) continue;
    Link link;
    link.a = candidates[k].first;
    link.b = candidates[k].second;
    link.contacts = std::move(found[k]);
    for (const Contact& c : link.contacts) {
      detail::append_constraints(c, link.a, link.b, link.constraints);
    }
    graph.links.push_back(std::move(link));
  }
  add_clearance_links(assembly, features, options, threads, graph);
  if (options.progress) options.progress(1.0);
  return graph;
}

}  // namespace grasp
