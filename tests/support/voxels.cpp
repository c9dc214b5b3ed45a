#include "support/voxels.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grasp::test {
namespace {

constexpr std::array<std::array<int, 3>, 6> kFaceSteps = {
    {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

void check_dims(const std::array<int, 3>& dims) {
  for (int d : dims) {
    if (d < 1) throw std::invalid_argument("voxel grid dimensions must be positive");
  }
}

}  // namespace

std::uint64_t bounded_draw(std::mt19937_64& rng, std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("bounded_draw: empty range");
  // Values below 2^64 mod n would make the low residues more likely; drop them.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t r = rng();
    if (r >= threshold) return r % n;
  }
}

VoxelAssembly random_voxel_partition(std::uint64_t seed, std::array<int, 3> dims, int parts,
                                     double fill) {
  check_dims(dims);
  VoxelAssembly v;
  v.dims = dims;
  v.parts = parts;
  const int cells = dims[0] * dims[1] * dims[2];
  v.owner.assign(cells, -1);
  if (parts < 1 || parts > cells) {
    throw std::invalid_argument("random_voxel_partition: cannot place " + std::to_string(parts) +
                                " parts in " + std::to_string(cells) + " cells");
  }
  if (!(fill > 0.0 && fill <= 1.0)) {
    throw std::invalid_argument("random_voxel_partition: fill must be in (0, 1]");
  }
  const int target = std::min(cells, std::max(parts, static_cast<int>(std::lround(fill * cells))));
  std::mt19937_64 rng(seed);

  // Distinct seed cells: a partial Fisher-Yates shuffle of the cell indices.
  std::vector<int> order(cells);
  for (int i = 0; i < cells; ++i) order[i] = i;
  for (int i = 0; i < parts; ++i) {
    const int j = i + static_cast<int>(bounded_draw(rng, cells - i));
    std::swap(order[i], order[j]);
  }

  // Frontier entries (cell, part): an empty face neighbour that `part` may claim. A claimed cell
  // is a face neighbour of a cell already in the part, so every part stays face-connected.
  std::vector<std::pair<int, int>> frontier;
  auto push_neighbours = [&](int c, int part) {
    const std::array<int, 3> xyz = v.cell(c);
    for (const auto& s : kFaceSteps) {
      const int x = xyz[0] + s[0], y = xyz[1] + s[1], z = xyz[2] + s[2];
      if (v.inside(x, y, z) && v.owner[v.index(x, y, z)] < 0)
        frontier.emplace_back(v.index(x, y, z), part);
    }
  };
  for (int p = 0; p < parts; ++p) v.owner[order[p]] = p;
  for (int p = 0; p < parts; ++p) push_neighbours(order[p], p);

  int filled = parts;
  while (filled < target && !frontier.empty()) {
    const std::size_t k = bounded_draw(rng, frontier.size());
    const auto [c, part] = frontier[k];
    frontier[k] = frontier.back();
    frontier.pop_back();
    if (v.owner[c] >= 0) continue;
    v.owner[c] = part;
    ++filled;
    push_neighbours(c, part);
  }
  return v;
}

std::string to_obj(const VoxelAssembly& voxels, const ObjOptions& options) {
  std::ostringstream out;
  out << "# voxel assembly " << voxels.dims[0] << 'x' << voxels.dims[1] << 'x' << voxels.dims[2]
      << ", " << voxels.parts << " parts\n";
  int next_vertex = 1;  // OBJ indices are global and 1-based
  const int cells = static_cast<int>(voxels.owner.size());
  for (int p = 0; p < voxels.parts; ++p) {
    std::array<double, 3> offset{0, 0, 0};
    if (p < static_cast<int>(options.part_offsets.size())) offset = options.part_offsets[p];
    out << "o part" << p << '\n';
    std::map<std::array<int, 3>, int> vertex_ids;  // per object, for shared vertices
    auto vertex = [&](const std::array<int, 3>& g) {
      if (options.shared_vertices) {
        auto it = vertex_ids.find(g);
        if (it != vertex_ids.end()) return it->second;
      }
      out << "v " << g[0] + offset[0] << ' ' << g[1] + offset[1] << ' ' << g[2] + offset[2] << '\n';
      if (options.shared_vertices) vertex_ids.emplace(g, next_vertex);
      return next_vertex++;
    };
    for (int c = 0; c < cells; ++c) {
      if (voxels.owner[c] != p) continue;
      const std::array<int, 3> xyz = voxels.cell(c);
      for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {1, -1}) {
          std::array<int, 3> n = xyz;
          n[axis] += sign;
          if (voxels.at(n[0], n[1], n[2]) == p) continue;
          // Corners base, base+e_u, base+e_u+e_w, base+e_w have normal e_u × e_w = e_axis
          // ((axis, u, w) cyclic); reversed for the face on the negative side.
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          std::array<int, 3> base = xyz;
          if (sign > 0) base[axis] += 1;
          std::array<std::array<int, 3>, 4> q{base, base, base, base};
          q[1][u] += 1;
          q[2][u] += 1;
          q[2][w] += 1;
          q[3][w] += 1;
          if (sign < 0) std::swap(q[1], q[3]);
          std::array<int, 4> id{};
          for (int k = 0; k < 4; ++k) id[k] = vertex(q[k]);
          out << "f " << id[0] << ' ' << id[1] << ' ' << id[2] << '\n';
          out << "f " << id[0] << ' ' << id[2] << ' ' << id[3] << '\n';
        }
      }
    }
  }
  return out.str();
}

std::set<std::pair<int, int>> face_sharing_pairs(const VoxelAssembly& voxels) {
  std::set<std::pair<int, int>> pairs;
  for (const auto& [plane, count] : shared_face_counts(voxels)) pairs.emplace(plane.a, plane.b);
  return pairs;
}

std::set<std::pair<int, int>> touching_pairs(const VoxelAssembly& voxels) {
  std::set<std::pair<int, int>> pairs;
  const int cells = static_cast<int>(voxels.owner.size());
  for (int c = 0; c < cells; ++c) {
    const int p = voxels.owner[c];
    if (p < 0) continue;
    const std::array<int, 3> xyz = voxels.cell(c);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const int q = voxels.at(xyz[0] + dx, xyz[1] + dy, xyz[2] + dz);
          if (q >= 0 && q != p) pairs.emplace(std::min(p, q), std::max(p, q));
        }
      }
    }
  }
  return pairs;
}

std::map<SharedPlane, int> shared_face_counts(const VoxelAssembly& voxels) {
  std::map<SharedPlane, int> counts;
  const int cells = static_cast<int>(voxels.owner.size());
  for (int c = 0; c < cells; ++c) {
    const int p = voxels.owner[c];
    if (p < 0) continue;
    const std::array<int, 3> xyz = voxels.cell(c);
    for (int axis = 0; axis < 3; ++axis) {
      // Only the face towards +axis, so every shared square is counted once.
      std::array<int, 3> n = xyz;
      n[axis] += 1;
      const int q = voxels.at(n[0], n[1], n[2]);
      if (q < 0 || q == p) continue;
      // p lies below the plane x_axis = xyz[axis] + 1: its outward normal there is +e_axis.
      SharedPlane plane{std::min(p, q), std::max(p, q), axis, xyz[axis] + 1, p < q ? 1 : -1};
      ++counts[plane];
    }
  }
  return counts;
}

bool part_contains(const VoxelAssembly& voxels, int part, const std::array<double, 3>& p,
                   double tol) {
  // Cell x covers [x - tol, x + 1 + tol] in each coordinate, so the candidates along one axis
  // are x in [ceil(p - 1 - tol), floor(p + tol)].
  std::array<int, 3> lo{}, hi{};
  for (int k = 0; k < 3; ++k) {
    lo[k] = static_cast<int>(std::ceil(p[k] - 1.0 - tol));
    hi[k] = static_cast<int>(std::floor(p[k] + tol));
  }
  for (int x = lo[0]; x <= hi[0]; ++x) {
    for (int y = lo[1]; y <= hi[1]; ++y) {
      for (int z = lo[2]; z <= hi[2]; ++z) {
        if (voxels.at(x, y, z) == part) return true;
      }
    }
  }
  return false;
}

std::vector<int> part_sizes(const VoxelAssembly& voxels) {
  std::vector<int> sizes(voxels.parts, 0);
  for (int p : voxels.owner) {
    if (p >= 0) ++sizes[p];
  }
  return sizes;
}

std::vector<int> boundary_square_counts(const VoxelAssembly& voxels) {
  std::vector<int> counts(voxels.parts, 0);
  const int cells = static_cast<int>(voxels.owner.size());
  for (int c = 0; c < cells; ++c) {
    const int p = voxels.owner[c];
    if (p < 0) continue;
    const std::array<int, 3> xyz = voxels.cell(c);
    for (const auto& s : kFaceSteps) {
      if (voxels.at(xyz[0] + s[0], xyz[1] + s[1], xyz[2] + s[2]) != p) ++counts[p];
    }
  }
  return counts;
}

// ---- The six-axis translation oracle ----

int axis_free_directions(const VoxelAssembly& voxels, std::uint64_t moving_parts,
                         std::uint64_t still_parts) {
  auto in = [](std::uint64_t mask, int part) {
    return part >= 0 && part < 64 && ((mask >> part) & 1U) != 0;
  };
  int free = (1 << 6) - 1;
  const int cells = static_cast<int>(voxels.owner.size());
  for (int c = 0; c < cells && free != 0; ++c) {
    if (!in(moving_parts, voxels.owner[c])) continue;
    const std::array<int, 3> xyz = voxels.cell(c);
    for (int k = 0; k < 3; ++k) {
      for (int sign : {1, -1}) {
        const int bit = 1 << (2 * k + (sign > 0 ? 0 : 1));
        if ((free & bit) == 0) continue;
        std::array<int, 3> q = xyz;
        for (q[k] += sign; voxels.inside(q[0], q[1], q[2]); q[k] += sign) {
          if (in(still_parts, voxels.at(q[0], q[1], q[2]))) {
            free &= ~bit;
            break;
          }
        }
      }
    }
  }
  return free;
}

}  // namespace grasp::test
