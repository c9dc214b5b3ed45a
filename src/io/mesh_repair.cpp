// Mesh repair on load (docs/design.md, "Mesh repair on load"). Surface modellers export every
// face twice, front and back, and write the vertices of each face separately, so that rounding
// leaves the seams between faces open by a hair. Ray parity then sees two crossings per face and
// calls every point outside; the contact rules see pairs of coincident, opposed facets. Four
// steps, each local and deterministic (triangles and vertices are visited in index order):
// duplicate triangles are dropped, boundary vertices within the crack distance are welded, faces
// shared by two touching shells are dropped, and each connected piece is oriented consistently
// and outward. Cost O(T log T) for T triangles,
// plus, for meshes of several closed pieces, one ray test per pair of nested piece boxes.
#include "io/detail/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "grasp/geom/bvh.h"

namespace grasp::detail {
namespace {

// Drops triangles on the same three vertices as an earlier one; counts them by orientation.
// twinned[t] (kept in step with the triangles) marks a triangle whose reverse was dropped.
void drop_duplicates(TriangleMesh& mesh, std::vector<char>& twinned, MeshRepairs& repairs) {
  // Key: the vertices sorted; value: whether the first triangle runs lo → mid → hi (up to
  // rotation), i.e. its orientation.
  std::map<std::array<int, 3>, std::pair<bool, int>> seen;  // → (orientation, kept index)
  std::vector<std::array<int, 3>> kept;
  std::vector<char> kept_twinned;
  kept.reserve(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    std::array<int, 3> key = t;
    std::sort(key.begin(), key.end());
    // Rotated so that the smallest index comes first, the triangle is even when the middle one
    // follows.
    const int first = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
    const bool even = t[(first + 1) % 3] == key[1];
    const auto [it, fresh] = seen.emplace(key, std::make_pair(even, static_cast<int>(kept.size())));
    if (fresh) {
      kept.push_back(t);
      kept_twinned.push_back(twinned[i]);
    } else if (it->second.first == even) {
      ++repairs.exact_duplicates;
    } else {
      ++repairs.back_to_back;
      kept_twinned[it->second.second] = 1;
    }
  }
  mesh.triangles = std::move(kept);
  twinned = std::move(kept_twinned);
}

void drop_collapsed(TriangleMesh& mesh, std::vector<char>& twinned) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    mesh.triangles[n] = t;
    twinned[n++] = twinned[i];
  }
  mesh.triangles.resize(n);
  twinned.resize(n);
}

std::vector<bool> boundary_vertices(const TriangleMesh& mesh, const MeshTopology& topology) {
  std::vector<bool> on_boundary(mesh.vertices.size(), false);
  for (const MeshTopology::Edge& e : topology.edges()) {
    if (e.t1 < 0) on_boundary[e.v0] = on_boundary[e.v1] = true;
  }
  return on_boundary;
}

// Each boundary vertex joins the first earlier boundary vertex within d that has not itself
// joined another (grid cells of size d, as weld() does), so no vertex moves farther than d.
int merge_boundary_vertices(TriangleMesh& mesh, std::vector<char>& twinned, double d) {
  const std::vector<bool> on_boundary = boundary_vertices(mesh, MeshTopology(mesh));
  std::vector<int> remap(mesh.vertices.size());
  std::map<std::tuple<long long, long long, long long>, std::vector<int>> grid;
  auto cell = [d](const Vec3& p) {
    return std::make_tuple(static_cast<long long>(std::floor(p.x() / d)),
                           static_cast<long long>(std::floor(p.y() / d)),
                           static_cast<long long>(std::floor(p.z() / d)));
  };
  int merged = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    remap[i] = static_cast<int>(i);
    if (!on_boundary[i]) continue;
    const Vec3& p = mesh.vertices[i];
    const auto [kx, ky, kz] = cell(p);
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx) {
      for (long long dy = -1; dy <= 1 && found < 0; ++dy) {
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find({kx + dx, ky + dy, kz + dz});
          if (it == grid.end()) continue;
          for (const int j : it->second) {
            if ((mesh.vertices[j] - p).norm() <= d && (found < 0 || j < found)) found = j;
          }
        }
      }
    }
    if (found >= 0) {
      remap[i] = found;
      ++merged;
    } else {
      grid[{kx, ky, kz}].push_back(static_cast<int>(i));
    }
  }
  for (auto& t : mesh.triangles) {
    for (int& v : t) v = remap[v];
  }
  drop_collapsed(mesh, twinned);
  return merged;
}

// Boundary vertices within d of the inside of a boundary edge of a triangle they are not on
// (farther than d from both its ends) are inserted into that edge: the triangle becomes a fan
// from its opposite corner. One edge per triangle and one edge per vertex in each pass; passes
// repeat until nothing is inserted.
int insert_t_junctions(TriangleMesh& mesh, std::vector<char>& twinned, double d) {
  int inserted = 0;
  for (int pass = 0; pass < 16; ++pass) {
    const MeshTopology topology(mesh);
    const std::vector<bool> on_boundary = boundary_vertices(mesh, topology);
    std::vector<int> border;
    std::vector<Box3> boxes;
    for (std::size_t e = 0; e < topology.edges().size(); ++e) {
      const MeshTopology::Edge& edge = topology.edges()[e];
      if (edge.t1 >= 0) continue;
      Box3 box;
      box.extend(mesh.vertices[edge.v0]);
      box.extend(mesh.vertices[edge.v1]);
      border.push_back(static_cast<int>(e));
      boxes.push_back(box.inflated(d));
    }
    if (border.empty()) break;
    const Bvh tree(boxes);
    // (triangle, slot of the edge in it) → (parameter along the edge from its start, vertex).
    std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> splits;
    std::vector<int> split_slot(mesh.triangles.size(), -1);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      if (!on_boundary[v]) continue;
      const Vec3& p = mesh.vertices[v];
      int best = -1;
      tree.query(Box3{p, p}, [&](int i) {
        if (best < 0 || border[i] < border[best]) {
          const MeshTopology::Edge& edge = topology.edges()[border[i]];
          const auto& tri = mesh.triangles[edge.t0];
          if (std::find(tri.begin(), tri.end(), static_cast<int>(v)) != tri.end()) return;
          const Vec3 a = mesh.vertices[edge.v0], b = mesh.vertices[edge.v1];
          const double s = (p - a).dot(b - a) / (b - a).squaredNorm();
          if (s <= 0.0 || s >= 1.0) return;
          if ((p - a).norm() <= d || (p - b).norm() <= d) return;
          if ((a + s * (b - a) - p).norm() > d) return;
          best = i;
        }
      });
      if (best < 0) continue;
      const MeshTopology::Edge& edge = topology.edges()[border[best]];
      const auto& tri = mesh.triangles[edge.t0];
      int slot = 0;
      while (!((tri[slot] == edge.v0 && tri[(slot + 1) % 3] == edge.v1) ||
               (tri[slot] == edge.v1 && tri[(slot + 1) % 3] == edge.v0)))
        ++slot;
      if (split_slot[edge.t0] >= 0 && split_slot[edge.t0] != slot) continue;  // next pass
      split_slot[edge.t0] = slot;
      const Vec3 from = mesh.vertices[tri[slot]], to = mesh.vertices[tri[(slot + 1) % 3]];
      splits[{edge.t0, slot}].emplace_back((p - from).dot(to - from), static_cast<int>(v));
    }
    if (splits.empty()) break;
    std::vector<std::array<int, 3>> out;
    std::vector<char> out_twinned;
    out.reserve(mesh.triangles.size() + 2 * splits.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const int slot = split_slot[t];
      if (slot < 0) {
        out.push_back(tri);
        out_twinned.push_back(twinned[t]);
        continue;
      }
      auto& along = splits[{static_cast<int>(t), slot}];
      std::sort(along.begin(), along.end());
      const int apex = tri[(slot + 2) % 3];
      int prev = tri[slot];
      for (const auto& [s, v] : along) {
        out.push_back({prev, v, apex});
        out_twinned.push_back(twinned[t]);
        prev = v;
        ++inserted;
      }
      out.push_back({prev, tri[(slot + 1) % 3], apex});
      out_twinned.push_back(twinned[t]);
    }
    mesh.triangles = std::move(out);
    twinned = std::move(out_twinned);
  }
  return inserted;
}

// Two closed shells touching face to face in one part (two cubes stacked) share that face front
// and back; step 1 kept one side, a wall inside the union on non-manifold edges. A connected set
// of such kept triangles is dropped when the edges it touches then have fewer problems (border
// or non-manifold) than before and none of them is a border edge; on a double-sided export the
// kept side closes the surface (or is a sheet with a border), so it stays. Returns the number
// of triangles dropped.
int drop_walls(TriangleMesh& mesh, std::vector<char>& twinned) {
  const int nt = static_cast<int>(mesh.triangles.size());
  const MeshTopology topology(mesh);
  const auto& edges = topology.edges();
  auto count = [](const MeshTopology::Edge& e) { return (e.t1 < 0 ? 1 : 2) + e.extra; };
  auto problem = [](int n) { return n == 1 || n > 2; };
  // Triangles on each edge, for walking the clusters (MeshTopology keeps only two of them).
  std::vector<std::vector<int>> on_edge(edges.size());
  for (int t = 0; t < nt; ++t) {
    if (!twinned[t]) continue;
    for (const int e : topology.triangle_edges(t)) on_edge[e].push_back(t);
  }
  std::vector<char> seen(nt, 0), drop(nt, 0);
  int dropped = 0;
  for (int seed = 0; seed < nt; ++seed) {
    if (!twinned[seed] || seen[seed]) continue;
    std::vector<int> cluster = {seed};
    seen[seed] = 1;
    for (std::size_t i = 0; i < cluster.size(); ++i) {
      for (const int e : topology.triangle_edges(cluster[i])) {
        for (const int u : on_edge[e]) {
          if (!seen[u]) {
            seen[u] = 1;
            cluster.push_back(u);
          }
        }
      }
    }
    std::map<int, int> removed;  // edge → cluster triangles on it
    for (const int t : cluster) {
      for (const int e : topology.triangle_edges(t)) ++removed[e];
    }
    // A wall ends on non-manifold edges; a set with a border edge is a sheet, kept.
    int before = 0, after = 0;
    bool sheet = false;
    for (const auto& [e, k] : removed) {
      sheet = sheet || count(edges[e]) == 1;
      before += problem(count(edges[e])) ? 1 : 0;
      after += problem(count(edges[e]) - k) ? 1 : 0;
    }
    if (sheet || after >= before) continue;
    for (const int t : cluster) drop[t] = 1;
    dropped += static_cast<int>(cluster.size());
  }
  if (dropped == 0) return 0;
  std::size_t n = 0;
  for (int t = 0; t < nt; ++t) {
    if (drop[t]) continue;
    mesh.triangles[n] = mesh.triangles[t];
    twinned[n++] = twinned[t];
  }
  mesh.triangles.resize(n);
  twinned.resize(n);
  return dropped;
}

// +1 when triangle t runs from a to b, -1 when from b to a.
int direction(const std::array<int, 3>& t, int a, int b) {
  for (int k = 0; k < 3; ++k) {
    if (t[k] == a && t[(k + 1) % 3] == b) return +1;
  }
  return -1;
}

// Does the ray from p along a fixed, irrational-looking direction cross the triangles an odd
// number of times?
bool odd_crossings(const TriangleMesh& mesh, const std::vector<int>& triangles, const Vec3& p) {
  static const Vec3 dir = Vec3(0.5773, 0.6151, 0.5372).normalized();
  int hits = 0;
  for (const int t : triangles) hits += ray_crosses_triangle(mesh, t, p, dir) ? 1 : 0;
  return hits % 2 == 1;
}

// Flips triangles to agree with their neighbours across manifold edges, then turns each piece
// outward (see the header). Returns the number of triangles reversed.
int orient(TriangleMesh& mesh) {
  const int nt = static_cast<int>(mesh.triangles.size());
  const MeshTopology topology(mesh);
  const auto& edges = topology.edges();
  std::vector<int> piece(nt, -1);
  std::vector<char> flip(nt, 0);
  struct Piece {
    std::vector<int> triangles;
    bool orientable = true, closed = true, nonmanifold = false;
    Box3 box;
  };
  std::vector<Piece> pieces;
  for (int seed = 0; seed < nt; ++seed) {
    if (piece[seed] >= 0) continue;
    const int id = static_cast<int>(pieces.size());
    pieces.emplace_back();
    Piece& pc = pieces.back();
    piece[seed] = id;
    pc.triangles.push_back(seed);
    for (std::size_t i = 0; i < pc.triangles.size(); ++i) {
      const int t = pc.triangles[i];
      for (const int e : topology.triangle_edges(t)) {
        const MeshTopology::Edge& edge = edges[e];
        if (edge.t1 < 0 || edge.extra > 0) {
          pc.closed = false;
          pc.nonmanifold = pc.nonmanifold || edge.extra > 0;
          continue;
        }
        const int u = edge.t0 == t ? edge.t1 : edge.t0;
        // Neighbours that run along the edge the same way disagree.
        const bool same = direction(mesh.triangles[t], edge.v0, edge.v1) ==
                          direction(mesh.triangles[u], edge.v0, edge.v1);
        const char want = static_cast<char>(flip[t] ^ (same ? 1 : 0));
        if (piece[u] < 0) {
          piece[u] = id;
          flip[u] = want;
          pc.triangles.push_back(u);
        } else if (flip[u] != want) {
          pc.orientable = false;
        }
      }
    }
    std::sort(pc.triangles.begin(), pc.triangles.end());
    for (const int t : pc.triangles) {
      for (int k = 0; k < 3; ++k) pc.box.extend(mesh.corner(t, k));
    }
  }
  auto signed_volume = [&](const Piece& pc, const Vec3& r) {
    double v = 0.0;
    for (const int t : pc.triangles) {
      const double x =
          (mesh.corner(t, 0) - r).dot((mesh.corner(t, 1) - r).cross(mesh.corner(t, 2) - r));
      v += flip[t] ? -x : x;
    }
    return v / 6.0;
  };
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    Piece& pc = pieces[i];
    if (!pc.orientable) {
      // A Möbius-like piece has no consistent orientation: leave it as it came.
      for (const int t : pc.triangles) flip[t] = 0;
      continue;
    }
    const double size = pc.box.diagonal();
    const Vec3 centre = pc.box.center();
    const double volume = signed_volume(pc, centre);
    bool outward = true;  // the sign the volume should have
    if (pc.closed) {
      // A closed piece inside an odd number of other closed pieces bounds a cavity.
      const Vec3 p = mesh.corner(pc.triangles.front(), 0);
      int around = 0;
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        const Piece& other = pieces[j];
        const bool encloses = (other.box.lo.array() <= pc.box.lo.array()).all() &&
                              (pc.box.hi.array() <= other.box.hi.array()).all();
        if (j == i || !other.closed || !encloses) continue;
        if (odd_crossings(mesh, other.triangles, p)) ++around;
      }
      outward = around % 2 == 0;
    }
    // An open piece is a sheet, whose sides are equally good, unless it wraps around its box
    // centre: its volume is then a fair part of its area times its size (5/6 of the box, 0.1
    // of area × diagonal, for a cube without its lid). A piece cut off at non-manifold edges is
    // part of a surface that goes on beyond them (voxel parts touching along an edge), where its
    // own volume says nothing: it keeps its orientation too.
    double area = 0.0;
    for (const int t : pc.triangles) area += mesh.area(t);
    const double negligible = pc.closed ? 1e-12 * size * size * size : 0.02 * area * size;
    bool reverse = false;
    if (!pc.nonmanifold && std::abs(volume) > negligible) {
      reverse = (volume > 0.0) != outward;
    } else {
      // No volume to go by (a sheet): keep the orientation most of its triangles came with.
      const auto flipped = std::count_if(pc.triangles.begin(), pc.triangles.end(),
                                         [&](int t) { return flip[t] != 0; });
      reverse = 2 * flipped > static_cast<std::ptrdiff_t>(pc.triangles.size());
    }
    if (reverse) {
      for (const int t : pc.triangles) flip[t] = static_cast<char>(flip[t] ^ 1);
    }
  }
  int flipped = 0;
  for (int t = 0; t < nt; ++t) {
    if (!flip[t]) continue;
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    ++flipped;
  }
  return flipped;
}

void drop_unused_vertices(TriangleMesh& mesh) {
  std::vector<int> index(mesh.vertices.size(), -1);
  std::vector<Vec3> kept;
  for (auto& t : mesh.triangles) {
    for (int& v : t) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(kept.size());
        kept.push_back(mesh.vertices[v]);
      }
      v = index[v];
    }
  }
  mesh.vertices = std::move(kept);
}

}  // namespace

MeshRepairs repair_mesh(TriangleMesh& mesh, double crack_distance) {
  MeshRepairs repairs;
  std::vector<char> twinned(mesh.triangles.size(), 0);
  drop_collapsed(mesh, twinned);
  drop_duplicates(mesh, twinned, repairs);
  if (crack_distance > 0.0) {
    repairs.cracks_welded = merge_boundary_vertices(mesh, twinned, crack_distance);
    repairs.cracks_welded += insert_t_junctions(mesh, twinned, crack_distance);
    if (repairs.cracks_welded > 0) drop_duplicates(mesh, twinned, repairs);
  }
  repairs.walls = drop_walls(mesh, twinned);
  if (repairs.cracks_welded > 0 || repairs.walls > 0) drop_unused_vertices(mesh);
  repairs.flipped = orient(mesh);
  return repairs;
}

std::string describe(const MeshRepairs& repairs) {
  std::string out;
  auto add = [&](int count, const char* one, const char* many) {
    if (count == 0) return;
    if (!out.empty()) out += ", ";
    out += std::to_string(count) + (count == 1 ? one : many);
  };
  add(repairs.back_to_back, " back-to-back duplicate face dropped",
      " back-to-back duplicate faces dropped");
  add(repairs.exact_duplicates, " duplicate face dropped", " duplicate faces dropped");
  add(repairs.walls, " face between touching shells dropped",
      " faces between touching shells dropped");
  add(repairs.cracks_welded, " crack vertex welded", " crack vertices welded");
  add(repairs.flipped, " face flipped", " faces flipped");
  return out;
}

}  // namespace grasp::detail
