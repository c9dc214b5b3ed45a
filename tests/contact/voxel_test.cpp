// COMPLETE-ASSEMBLY (thesis App. A.2) and the interference check against a brute-force oracle on
// random voxel assemblies: every expectation here is computed from the voxel grid alone
// (tests/support/voxels.h), never from the library's contact code.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/interference.h"
#include "grasp/io/load.h"
#include "support/shapes.h"
#include "support/voxels.h"

namespace grasp::test {
namespace {

constexpr double kTol = 1e-6;  // coordinates are integers or halves: far above double noise

struct VoxelCase {
  int index = 0;
  std::uint64_t seed = 0;
  std::array<int, 3> dims{2, 2, 2};
  int parts = 2;
  double fill = 1.0;
  bool shared_vertices = true;
};

std::string case_name(const VoxelCase& c) {
  std::ostringstream s;
  s << "case" << c.index << "_seed" << c.seed << '_' << c.dims[0] << 'x' << c.dims[1] << 'x'
    << c.dims[2] << "_parts" << c.parts << "_fill" << std::lround(c.fill * 100)
    << (c.shared_vertices ? "_shared" : "_split");
  return s.str();
}

// Deterministic case parameters: dims 2..6 per axis, fill 0.6..1.0, 2..12 parts (no more than
// the filled cells); the first cases pin the extremes.
VoxelCase make_case(int index) {
  VoxelCase c;
  c.index = index;
  c.seed = 1000 + static_cast<std::uint64_t>(index);
  c.shared_vertices = index % 2 == 0;
  std::mt19937_64 rng(0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(index));
  for (int& d : c.dims) d = 2 + static_cast<int>(bounded_draw(rng, 5));
  c.fill = 0.6 + 0.1 * static_cast<double>(bounded_draw(rng, 5));
  if (index == 0) c.dims = {2, 2, 2}, c.fill = 1.0;
  if (index == 1) c.dims = {6, 6, 6}, c.fill = 1.0;
  if (index == 2) c.dims = {6, 6, 6}, c.fill = 0.6;
  if (index == 3) c.dims = {2, 2, 2}, c.fill = 0.6;
  const int cells = c.dims[0] * c.dims[1] * c.dims[2];
  const int filled = static_cast<int>(std::lround(c.fill * cells));
  const int max_parts = std::min(12, filled);
  c.parts = 2 + static_cast<int>(bounded_draw(rng, max_parts - 1));
  if (index == 1 || index == 2) c.parts = 12;
  return c;
}

// A loaded voxel assembly and the voxel part of each loaded part (the loader may reorder).
struct LoadedVoxels {
  Assembly assembly;
  std::vector<int> voxel_part;   // loaded index -> voxel part
  std::vector<int> loaded_part;  // voxel part -> loaded index
};

LoadedVoxels load_voxels(const VoxelAssembly& v, const ObjOptions& options,
                         const std::string& name) {
  const std::filesystem::path path = write_temp_file(name + ".obj", to_obj(v, options));
  LoadedVoxels out;
  out.assembly = load_assembly(path).assembly;
  std::filesystem::remove(path);
  std::error_code ignored;  // the directory stays while other files are in it
  std::filesystem::remove(path.parent_path(), ignored);
  out.voxel_part.assign(out.assembly.parts.size(), -1);
  out.loaded_part.assign(v.parts, -1);
  for (int p = 0; p < v.parts; ++p) {
    const int i = out.assembly.find_part("part" + std::to_string(p));
    if (i >= 0) {
      out.loaded_part[p] = i;
      out.voxel_part[i] = p;
    }
  }
  return out;
}

std::array<double, 3> arr(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

bool is_integer(double x) { return std::abs(x - std::round(x)) <= kTol; }

// The axis of an axis-aligned unit vector and its sign, or {-1, 0}.
std::pair<int, int> axis_of(const Vec3& n) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(n[k]) - 1.0) <= kTol && std::abs(n[(k + 1) % 3]) <= kTol &&
        std::abs(n[(k + 2) % 3]) <= kTol) {
      return {k, n[k] > 0 ? 1 : -1};
    }
  }
  return {-1, 0};
}

// Convex hull (counter-clockwise, collinear points dropped) of 2-D points: Andrew's monotone chain.
std::vector<std::array<double, 2>> hull2(std::vector<std::array<double, 2>> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                  const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 1e-12) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 1e-12) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

// Whether q lies in the convex hull of pts (within kTol).
bool in_hull2(const std::vector<std::array<double, 2>>& pts, const std::array<double, 2>& q) {
  const std::vector<std::array<double, 2>> h = hull2(pts);
  if (h.empty()) return false;
  if (h.size() == 1) return std::hypot(h[0][0] - q[0], h[0][1] - q[1]) <= kTol;
  if (h.size() == 2) {
    const double dx = h[1][0] - h[0][0], dy = h[1][1] - h[0][1];
    const double len = std::hypot(dx, dy);
    const double t = ((q[0] - h[0][0]) * dx + (q[1] - h[0][1]) * dy) / (len * len);
    const double dist = std::abs((q[0] - h[0][0]) * dy - (q[1] - h[0][1]) * dx) / len;
    return dist <= kTol && t >= -kTol / len && t <= 1 + kTol / len;
  }
  for (std::size_t i = 0; i < h.size(); ++i) {
    const auto& a = h[i];
    const auto& b = h[(i + 1) % h.size()];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double side = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])) / len;
    if (side < -kTol) return false;
  }
  return true;
}

// Shared unit squares of a plane: the lower corner (in the two in-plane axes) of each.
std::vector<std::array<int, 2>> shared_squares(const VoxelAssembly& v, const SharedPlane& plane) {
  std::vector<std::array<int, 2>> squares;
  const int u = (plane.axis + 1) % 3, w = (plane.axis + 2) % 3;
  for (int i = 0; i < v.dims[u]; ++i) {
    for (int j = 0; j < v.dims[w]; ++j) {
      std::array<int, 3> lo{}, hi{};
      lo[plane.axis] = plane.coordinate - 1;
      hi[plane.axis] = plane.coordinate;
      lo[u] = hi[u] = i;
      lo[w] = hi[w] = j;
      // Below the plane lies a when a's outward normal is +axis.
      const int below = plane.sign > 0 ? plane.a : plane.b;
      const int above = plane.sign > 0 ? plane.b : plane.a;
      if (v.at(lo[0], lo[1], lo[2]) == below && v.at(hi[0], hi[1], hi[2]) == above) {
        squares.push_back({i, j});
      }
    }
  }
  return squares;
}

// Checks the connection graph of a loaded voxel assembly against the oracle; returns nothing,
// reports through gtest with the case label so that a failure names the seed and the pair.
void check_against_oracle(const VoxelAssembly& v, const LoadedVoxels& loaded,
                          const ConnectionGraph& graph, const std::string& label) {
  SCOPED_TRACE(label);
  const auto face_sharing = face_sharing_pairs(v);
  const auto touching = touching_pairs(v);
  const auto planes = shared_face_counts(v);
  ASSERT_EQ(graph.part_count, v.parts);

  auto pair_name = [&](int a, int b) {
    return "part" + std::to_string(a) + "-part" + std::to_string(b);
  };

  std::set<std::pair<int, int>> linked;  // in voxel part indices, (min, max)
  for (std::size_t li = 0; li < graph.links.size(); ++li) {
    const Link& link = graph.links[li];
    ASSERT_LT(link.a, link.b);
    if (li > 0) {
      const Link& prev = graph.links[li - 1];
      EXPECT_LT(std::make_pair(prev.a, prev.b), std::make_pair(link.a, link.b))
          << "links not sorted by (a, b) or repeated";
    }
    const int va = loaded.voxel_part[link.a], vb = loaded.voxel_part[link.b];
    const std::pair<int, int> key{std::min(va, vb), std::max(va, vb)};
    linked.insert(key);
    EXPECT_TRUE(touching.count(key) > 0)
        << "link between " << pair_name(key.first, key.second) << ", which do not touch";
    SCOPED_TRACE("link " + pair_name(va, vb));

    // Planar contacts: axis-aligned normal, region on one grid plane inside both parts, and the
    // area per plane and side equal to the number of shared unit squares.
    std::map<SharedPlane, double> area;
    for (const Contact& c : link.contacts) {
      if (c.type != ContactType::planar) continue;
      const auto [axis, sign_a] = axis_of(c.normal);
      EXPECT_GE(axis, 0) << "planar contact normal (" << c.normal.transpose()
                         << ") is not axis-aligned";
      if (axis < 0) continue;
      EXPECT_FALSE(c.points.empty());
      if (c.points.empty()) continue;
      const double k = c.points[0][axis];
      EXPECT_TRUE(is_integer(k)) << "planar contact off the grid planes at " << k;
      std::vector<std::array<double, 2>> in_plane;
      for (const Vec3& p : c.points) {
        EXPECT_NEAR(p[axis], k, kTol) << "planar contact points not coplanar";
        EXPECT_TRUE(part_contains(v, va, arr(p), kTol) && part_contains(v, vb, arr(p), kTol))
            << "planar contact point (" << p.transpose() << ") not on both parts";
        in_plane.push_back({p[(axis + 1) % 3], p[(axis + 2) % 3]});
      }
      // The region lies in the hull of its listed points: its area cannot exceed the hull's.
      const auto h = hull2(in_plane);
      double hull_area = 0;
      for (std::size_t i = 0; h.size() >= 3 && i < h.size(); ++i) {
        const auto& p = h[i];
        const auto& q = h[(i + 1) % h.size()];
        hull_area += 0.5 * (p[0] * q[1] - p[1] * q[0]);
      }
      EXPECT_LE(c.area, hull_area + kTol) << "contact area above the area of its points' hull";
      EXPECT_GE(c.area, -kTol);
      SharedPlane plane{key.first, key.second, axis, static_cast<int>(std::lround(k)),
                        va == key.first ? sign_a : -sign_a};
      area[plane] += c.area;
    }
    for (const auto& [plane, sum] : area) {
      if (planes.count(plane) == 0) {
        EXPECT_NEAR(sum, 0.0, kTol) << "planar contact area on axis " << plane.axis << " at "
                                    << plane.coordinate << " where the parts share no face";
      }
    }

    // Constraints, in complementary pairs (a moving against b, then b against a, same point,
    // opposite normals): unit normal; the point on both parts and on a grid plane; still's side
    // behind the normal, moving's in front.
    EXPECT_EQ(link.constraints.size() % 2, 0u) << "constraints not in complementary pairs";
    for (std::size_t ki = 0; ki + 1 < link.constraints.size(); ki += 2) {
      const PointPlaneConstraint& first = link.constraints[ki];
      const PointPlaneConstraint& second = link.constraints[ki + 1];
      EXPECT_TRUE(first.moving == link.a && first.still == link.b && second.moving == link.b &&
                  second.still == link.a && (first.point - second.point).norm() <= kTol &&
                  (first.normal + second.normal).norm() <= kTol)
          << "constraints " << ki << " and " << ki + 1 << " are not a complementary pair";
    }
    for (const PointPlaneConstraint& k : link.constraints) {
      const bool ok_parts =
          (k.moving == link.a && k.still == link.b) || (k.moving == link.b && k.still == link.a);
      EXPECT_TRUE(ok_parts) << "constraint between " << k.moving << " and " << k.still;
      if (!ok_parts) continue;
      EXPECT_NEAR(k.normal.norm(), 1.0, kTol);
      const int vm = loaded.voxel_part[k.moving], vs = loaded.voxel_part[k.still];
      const Vec3& p = k.point;
      std::ostringstream what;
      what << "constraint moving part" << vm << " still part" << vs << " at (" << p.transpose()
           << ") normal (" << k.normal.transpose() << ")";
      EXPECT_TRUE(part_contains(v, vm, arr(p), kTol) && part_contains(v, vs, arr(p), kTol))
          << what.str() << ": point not on both parts";
      EXPECT_TRUE(is_integer(p.x()) || is_integer(p.y()) || is_integer(p.z()))
          << what.str() << ": point on no grid plane";
      if (const int axis = axis_of(k.normal).first; axis >= 0) {
        EXPECT_TRUE(is_integer(p[axis])) << what.str() << ": point off the constraint's plane";
      }
      constexpr double kStep = 1e-3;
      EXPECT_TRUE(part_contains(v, vs, arr(p - kStep * k.normal), kTol))
          << what.str() << ": still part is not behind the normal";
      EXPECT_TRUE(part_contains(v, vm, arr(p + kStep * k.normal), kTol))
          << what.str() << ": moving part is not in front of the normal";
    }
  }

  for (const auto& [plane, count] : planes) {
    const std::string where =
        pair_name(plane.a, plane.b) + " on axis " + std::to_string(plane.axis) + " at " +
        std::to_string(plane.coordinate) + " sign " + std::to_string(plane.sign);
    const int la = loaded.loaded_part[plane.a], lb = loaded.loaded_part[plane.b];
    const Link* link = graph.find(la, lb);
    if (link == nullptr) continue;  // reported below as a missing link
    // Area: the sum of the planar contacts on this plane and side.
    double sum = 0;
    const bool a_first = link->a == la;
    for (const Contact& c : link->contacts) {
      if (c.type != ContactType::planar || c.points.empty()) continue;
      const auto [axis, s] = axis_of(c.normal);
      if (axis != plane.axis || std::lround(c.points[0][axis]) != plane.coordinate) continue;
      if ((a_first ? s : -s) == plane.sign) sum += c.area;
    }
    EXPECT_NEAR(sum, count, kTol * count)
        << where << ": planar contact area differs from the " << count << " shared unit squares";

    // First-order freedom is right only if the points of the constraints with a still, normal
    // a's outward normal, span every shared square (thesis §3.1.2: the hull of the region).
    Vec3 n = Vec3::Zero();
    n[plane.axis] = plane.sign;
    const int u = (plane.axis + 1) % 3, w = (plane.axis + 2) % 3;
    std::vector<std::array<double, 2>> points;
    for (const PointPlaneConstraint& k : link->constraints) {
      if (k.still == la && k.moving == lb && (k.normal - n).norm() <= kTol &&
          std::abs(k.point[plane.axis] - plane.coordinate) <= kTol) {
        points.push_back({k.point[u], k.point[w]});
      }
    }
    EXPECT_FALSE(points.empty()) << where << ": no constraint with part" << plane.a << " still";
    if (points.empty()) continue;
    for (const auto& sq : shared_squares(v, plane)) {
      for (const auto& corner :
           std::array<std::array<double, 2>, 4>{{{1.0 * sq[0], 1.0 * sq[1]},
                                                 {sq[0] + 1.0, 1.0 * sq[1]},
                                                 {1.0 * sq[0], sq[1] + 1.0},
                                                 {sq[0] + 1.0, sq[1] + 1.0}}}) {
        EXPECT_TRUE(in_hull2(points, corner))
            << where << ": shared square corner (" << corner[0] << ", " << corner[1]
            << ") outside the hull of the constraint points";
      }
    }
  }

  for (const auto& pr : face_sharing) {
    EXPECT_TRUE(linked.count(pr) > 0)
        << "missing link: " << pair_name(pr.first, pr.second) << " share a face";
  }
}

void expect_same_graph(const ConnectionGraph& x, const ConnectionGraph& y) {
  ASSERT_EQ(x.part_count, y.part_count);
  EXPECT_EQ(x.tolerance, y.tolerance);
  ASSERT_EQ(x.links.size(), y.links.size());
  for (std::size_t i = 0; i < x.links.size(); ++i) {
    const Link& l = x.links[i];
    const Link& m = y.links[i];
    SCOPED_TRACE("link " + std::to_string(i));
    ASSERT_EQ(l.a, m.a);
    ASSERT_EQ(l.b, m.b);
    ASSERT_EQ(l.contacts.size(), m.contacts.size());
    for (std::size_t j = 0; j < l.contacts.size(); ++j) {
      const Contact& c = l.contacts[j];
      const Contact& d = m.contacts[j];
      EXPECT_EQ(c.type, d.type);
      EXPECT_EQ(c.normal, d.normal);
      EXPECT_EQ(c.points, d.points);
      EXPECT_EQ(c.axis_point, d.axis_point);
      EXPECT_EQ(c.axis, d.axis);
      EXPECT_EQ(c.radius, d.radius);
      EXPECT_EQ(c.a_is_shaft, d.a_is_shaft);
      EXPECT_EQ(c.pitch, d.pitch);
      EXPECT_EQ(c.hand, d.hand);
      EXPECT_EQ(c.thread_point, d.thread_point);
      EXPECT_EQ(c.ref, d.ref);
      ASSERT_EQ(c.arcs.size(), d.arcs.size());
      for (std::size_t r = 0; r < c.arcs.size(); ++r) {
        EXPECT_EQ(c.arcs[r].start, d.arcs[r].start);
        EXPECT_EQ(c.arcs[r].span, d.arcs[r].span);
      }
      EXPECT_EQ(c.area, d.area);
    }
    ASSERT_EQ(l.constraints.size(), m.constraints.size());
    for (std::size_t j = 0; j < l.constraints.size(); ++j) {
      EXPECT_EQ(l.constraints[j].moving, m.constraints[j].moving);
      EXPECT_EQ(l.constraints[j].still, m.constraints[j].still);
      EXPECT_EQ(l.constraints[j].point, m.constraints[j].point);
      EXPECT_EQ(l.constraints[j].normal, m.constraints[j].normal);
    }
  }
}

// ---- The oracle and the generator, checked by hand ----

TEST(VoxelOracle, TwoCellsSideBySide) {
  const VoxelAssembly v{{2, 1, 1}, {0, 1}, 2};
  EXPECT_EQ(face_sharing_pairs(v), (std::set<std::pair<int, int>>{{0, 1}}));
  EXPECT_EQ(touching_pairs(v), (std::set<std::pair<int, int>>{{0, 1}}));
  const auto planes = shared_face_counts(v);
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_EQ(planes.begin()->first, (SharedPlane{0, 1, 0, 1, 1}));
  EXPECT_EQ(planes.begin()->second, 1);
  // Reversed owners: part 0 now lies above the plane x = 1.
  const VoxelAssembly r{{2, 1, 1}, {1, 0}, 2};
  EXPECT_EQ(shared_face_counts(r).begin()->first, (SharedPlane{0, 1, 0, 1, -1}));
  // The shared square bounds each part too: it lies between a cell of the part and one not of it.
  EXPECT_EQ(boundary_square_counts(v), (std::vector<int>{6, 6}));
}

TEST(VoxelOracle, EdgeAndCornerNeighboursTouchWithoutSharingFaces) {
  // 2x2x2 with four single cells: part 1 at (1,1,0) shares an edge with part 0 at (0,0,0);
  // part 2 at (1,1,1) a face with 1 and a corner with 0; part 3 at (0,1,1) an edge with 0 and
  // with 1, a face with 2.
  VoxelAssembly v{{2, 2, 2}, std::vector<int>(8, -1), 4};
  v.owner[v.index(0, 0, 0)] = 0;
  v.owner[v.index(1, 1, 0)] = 1;
  v.owner[v.index(1, 1, 1)] = 2;
  v.owner[v.index(0, 1, 1)] = 3;
  EXPECT_EQ(face_sharing_pairs(v), (std::set<std::pair<int, int>>{{1, 2}, {2, 3}}));
  EXPECT_EQ(touching_pairs(v),
            (std::set<std::pair<int, int>>{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_TRUE(part_contains(v, 0, {1.0, 1.0, 1.0}, 0.0));
  EXPECT_TRUE(part_contains(v, 2, {1.0, 1.0, 1.0}, 0.0));
  EXPECT_FALSE(part_contains(v, 0, {1.0 + 1e-3, 0.5, 0.5}, 1e-6));
  EXPECT_TRUE(part_contains(v, 0, {1.0 + 1e-7, 0.5, 0.5}, 1e-6));
}

TEST(VoxelPartition, BoundedDrawIsInRangeAndRoughlyUniform) {
  std::mt19937_64 rng(42);
  std::array<int, 3> counts{0, 0, 0};
  for (int i = 0; i < 30000; ++i) {
    const std::uint64_t r = bounded_draw(rng, 3);
    ASSERT_LT(r, 3u);
    ++counts[r];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);  // > 8 standard deviations
}

TEST(VoxelPartition, PartsAreNonEmptyFaceConnectedAndDeterministic) {
  for (int i = 0; i < 200; ++i) {
    const VoxelCase c = make_case(i);
    SCOPED_TRACE(case_name(c));
    const VoxelAssembly v = random_voxel_partition(c.seed, c.dims, c.parts, c.fill);
    EXPECT_EQ(v.owner, random_voxel_partition(c.seed, c.dims, c.parts, c.fill).owner);
    const int cells = c.dims[0] * c.dims[1] * c.dims[2];
    ASSERT_EQ(static_cast<int>(v.owner.size()), cells);
    const auto sizes = part_sizes(v);
    int filled = 0;
    for (int s : sizes) {
      EXPECT_GT(s, 0);
      filled += s;
    }
    EXPECT_EQ(filled, std::max(c.parts, static_cast<int>(std::lround(c.fill * cells))));
    // Face-connectivity by flood fill from the first cell of each part.
    for (int p = 0; p < v.parts; ++p) {
      std::vector<char> seen(cells, 0);
      std::vector<int> stack;
      const int first =
          static_cast<int>(std::find(v.owner.begin(), v.owner.end(), p) - v.owner.begin());
      stack.push_back(first);
      seen[first] = 1;
      int reached = 0;
      while (!stack.empty()) {
        const int cell = stack.back();
        stack.pop_back();
        ++reached;
        const auto xyz = v.cell(cell);
        for (int axis = 0; axis < 3; ++axis) {
          for (int s : {-1, 1}) {
            auto n = xyz;
            n[axis] += s;
            if (v.at(n[0], n[1], n[2]) != p) continue;
            const int ni = v.index(n[0], n[1], n[2]);
            if (!seen[ni]) seen[ni] = 1, stack.push_back(ni);
          }
        }
      }
      EXPECT_EQ(reached, sizes[p]) << "part " << p << " is not face-connected";
    }
  }
  EXPECT_THROW((void)random_voxel_partition(1, {2, 2, 2}, 9, 1.0), std::invalid_argument);
}

TEST(VoxelObj, LoadsAsOutwardPartsOfTheRightVolumeAndArea) {
  for (int i = 0; i < 8; ++i) {
    const VoxelCase c = make_case(i);
    SCOPED_TRACE(case_name(c));
    const VoxelAssembly v = random_voxel_partition(c.seed, c.dims, c.parts, c.fill);
    ObjOptions options;
    options.shared_vertices = c.shared_vertices;
    const LoadedVoxels loaded = load_voxels(v, options, "obj_" + case_name(c));
    ASSERT_EQ(static_cast<int>(loaded.assembly.parts.size()), v.parts);
    const auto sizes = part_sizes(v);
    const auto squares = boundary_square_counts(v);
    for (int p = 0; p < v.parts; ++p) {
      ASSERT_GE(loaded.loaded_part[p], 0) << "no part named part" << p;
      const TriangleMesh& mesh = loaded.assembly.parts[loaded.loaded_part[p]].mesh;
      EXPECT_NEAR(mesh.volume(), sizes[p], kTol) << "part" << p << " (signed volume)";
      double area = 0;
      for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) area += mesh.area(t);
      EXPECT_NEAR(area, squares[p], kTol) << "part" << p;
    }
  }
}

// ---- COMPLETE-ASSEMBLY against the oracle ----

class VoxelContactTest : public ::testing::TestWithParam<int> {};

TEST_P(VoxelContactTest, MatchesOracle) {
  const VoxelCase c = make_case(GetParam());
  const VoxelAssembly v = random_voxel_partition(c.seed, c.dims, c.parts, c.fill);
  ObjOptions options;
  options.shared_vertices = c.shared_vertices;
  const LoadedVoxels loaded = load_voxels(v, options, case_name(c));
  ASSERT_EQ(static_cast<int>(loaded.assembly.parts.size()), v.parts);
  for (int p = 0; p < v.parts; ++p) ASSERT_GE(loaded.loaded_part[p], 0) << "part" << p;

  const ConnectionGraph graph = complete_assembly(loaded.assembly);
  check_against_oracle(v, loaded, graph, case_name(c));

  // Face-sharing voxels touch; they never overlap.
  for (const Interference& i : find_interferences(loaded.assembly)) {
    ADD_FAILURE() << case_name(c) << ": interference reported between part"
                  << loaded.voxel_part[i.a] << " and part" << loaded.voxel_part[i.b] << " (depth "
                  << i.depth << "), which only touch";
  }
}

INSTANTIATE_TEST_SUITE_P(RandomPartitions, VoxelContactTest, ::testing::Range(0, 120),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return case_name(make_case(param.param));
                         });

TEST(VoxelContact, ThreadCountDoesNotChangeTheGraph) {
  for (int i : {1, 2, 5, 8, 13, 21}) {
    const VoxelCase c = make_case(i);
    SCOPED_TRACE(case_name(c));
    const VoxelAssembly v = random_voxel_partition(c.seed, c.dims, c.parts, c.fill);
    const LoadedVoxels loaded = load_voxels(v, {}, "threads_" + case_name(c));
    ContactOptions one, two;
    one.threads = 1;
    two.threads = 2;
    expect_same_graph(complete_assembly(loaded.assembly, one),
                      complete_assembly(loaded.assembly, two));
  }
}

// ---- Interference ----

TEST(VoxelInterference, HalfVoxelOverlapIsReportedByIndex) {
  // Three cells in a row, one part each; part 2 shifted by -0.5 in x into part 1.
  const VoxelAssembly v{{3, 1, 1}, {0, 1, 2}, 3};
  ObjOptions options;
  options.part_offsets = {{0, 0, 0}, {0, 0, 0}, {-0.5, 0, 0}};
  const LoadedVoxels loaded = load_voxels(v, options, "half_voxel");
  ASSERT_EQ(loaded.assembly.parts.size(), 3u);
  const std::vector<Interference> found = find_interferences(loaded.assembly);
  std::ostringstream listed;
  for (const Interference& f : found) {
    listed << " part" << loaded.voxel_part[f.a] << "-part" << loaded.voxel_part[f.b] << " (depth "
           << f.depth << ")";
  }
  // Parts 0 and 1 only touch (face to face at x = 1); 1 and 2 overlap on [1.5, 2].
  ASSERT_EQ(found.size(), 1u) << "found:" << listed.str();
  const int l1 = loaded.loaded_part[1], l2 = loaded.loaded_part[2];
  EXPECT_EQ(found[0].a, std::min(l1, l2));
  EXPECT_EQ(found[0].b, std::max(l1, l2));
  EXPECT_GT(found[0].depth, 0.25);
  EXPECT_LE(found[0].depth, 1.0);
}

TEST(VoxelInterference, ShiftedPartOfARandomPartitionOverlapsExactlyItsXNeighbours) {
  for (int i = 0; i < 12; ++i) {
    const VoxelCase c = make_case(i);
    const VoxelAssembly v = random_voxel_partition(c.seed, c.dims, c.parts, c.fill);
    const int s = i % v.parts;
    SCOPED_TRACE(case_name(c) + ", part" + std::to_string(s) + " shifted by +0.5 in x");
    // Shifted cell (x, y, z) of s covers [x + 0.5, x + 1.5] in x: it overlaps the interior of
    // cell (x + 1, y, z) only (cell (x, y, z) is s's own).
    std::set<std::pair<int, int>> expected;
    for (int cell = 0; cell < static_cast<int>(v.owner.size()); ++cell) {
      if (v.owner[cell] != s) continue;
      const auto xyz = v.cell(cell);
      const int q = v.at(xyz[0] + 1, xyz[1], xyz[2]);
      if (q >= 0 && q != s) expected.emplace(std::min(s, q), std::max(s, q));
    }
    ObjOptions options;
    options.shared_vertices = c.shared_vertices;
    options.part_offsets.assign(v.parts, {0, 0, 0});
    options.part_offsets[s] = {0.5, 0, 0};
    const LoadedVoxels loaded = load_voxels(v, options, "shifted_" + case_name(c));
    std::set<std::pair<int, int>> found;
    for (const Interference& f : find_interferences(loaded.assembly)) {
      const int a = loaded.voxel_part[f.a], b = loaded.voxel_part[f.b];
      found.emplace(std::min(a, b), std::max(a, b));
      EXPECT_LT(f.a, f.b);
      // The overlap is a slab 0.5 deep in x: some point of s lies 0.5 inside the other part, and
      // no point lies deeper than 0.5.
      EXPECT_GT(f.depth, 0.25) << "part" << a << "-part" << b;
      EXPECT_LE(f.depth, 1.0) << "part" << a << "-part" << b;
    }
    EXPECT_EQ(found, expected);
  }
}

}  // namespace
}  // namespace grasp::test
