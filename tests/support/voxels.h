// Voxel assemblies: random partitions of a grid into face-connected parts, their OBJ boundary
// meshes, and a brute-force contact oracle computed from the grid alone (it never calls the
// library's contact code), used to test COMPLETE-ASSEMBLY (thesis App. A.2) at random.
//
//   grasp::test::VoxelAssembly v = grasp::test::random_voxel_partition(7, {4, 4, 4}, 6, 0.8);
//   std::string obj = grasp::test::to_obj(v);        // "o part0" ... one object per part
//   auto expected = grasp::test::face_sharing_pairs(v);  // must all be links
//
// Cell (x, y, z) is the closed unit box [x, x+1] × [y, y+1] × [z, z+1]; its index in `owner` is
// x + dims[0] * (y + dims[1] * z). Everything here is deterministic across standard libraries
// (std::mt19937_64 with our own bounded draw; no std::*_distribution).
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace grasp::test {

struct VoxelAssembly {
  std::array<int, 3> dims{0, 0, 0};
  std::vector<int> owner;  // dims[0] * dims[1] * dims[2] cells, part index or -1 (empty)
  int parts = 0;

  [[nodiscard]] bool inside(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < dims[0] && y < dims[1] && z < dims[2];
  }
  [[nodiscard]] int index(int x, int y, int z) const { return x + dims[0] * (y + dims[1] * z); }
  // Owner of cell (x, y, z); -1 for an empty cell or a cell outside the grid.
  [[nodiscard]] int at(int x, int y, int z) const {
    return inside(x, y, z) ? owner[index(x, y, z)] : -1;
  }
  [[nodiscard]] std::array<int, 3> cell(int i) const {
    return {i % dims[0], (i / dims[0]) % dims[1], i / (dims[0] * dims[1])};
  }
};

// A uniform draw from [0, n) (n > 0) by rejection, so that it is the same on every platform.
// (std::uniform_int_distribution's output differs between standard libraries.)
[[nodiscard]] std::uint64_t bounded_draw(std::mt19937_64& rng, std::uint64_t n);

// Partitions about fill · (cell count) cells of a dims grid into `parts` parts, each non-empty
// and face-connected: `parts` distinct random seed cells, then random region growth (a random
// frontier entry — an empty face neighbour of a part — is claimed by that part) until the target
// is filled. The remaining cells are empty. Throws std::invalid_argument when the grid cannot
// hold `parts` non-empty parts at this fill. Same seed, same result, everywhere.
[[nodiscard]] VoxelAssembly random_voxel_partition(std::uint64_t seed, std::array<int, 3> dims,
                                                   int parts, double fill);

struct ObjOptions {
  // One vertex per grid point within each object (true), or four fresh vertices per square.
  bool shared_vertices = true;
  // Added to every vertex of part i (empty: no offsets); used to build interpenetrating parts.
  std::vector<std::array<double, 3>> part_offsets;
};

// A multi-object OBJ, one object "o part<i>" per part in index order, whose faces are the boundary
// unit squares of the part's voxels (between a cell of the part and a cell not of the part, or
// the outside), each as two counter-clockwise triangles (outward normals), on the integer grid.
[[nodiscard]] std::string to_obj(const VoxelAssembly& voxels, const ObjOptions& options = {});

// ---- The oracle (from the grid alone) ----

// Pairs (a < b) of parts owning two face-adjacent cells.
[[nodiscard]] std::set<std::pair<int, int>> face_sharing_pairs(const VoxelAssembly& voxels);

// Pairs (a < b) of parts whose closed voxels intersect at all: they own two cells that are
// face, edge or corner neighbours (among the 26).
[[nodiscard]] std::set<std::pair<int, int>> touching_pairs(const VoxelAssembly& voxels);

// A plane on which parts a < b share faces, with the side of a: a's cells lie below the plane
// x_axis = coordinate when sign = +1 (a's outward normal is +e_axis), above it when sign = -1.
struct SharedPlane {
  int a = -1, b = -1;
  int axis = 0;
  int coordinate = 0;
  int sign = 1;
  auto operator<=>(const SharedPlane&) const = default;
};

// Number of unit squares (= area) shared by each pair on each plane and side.
[[nodiscard]] std::map<SharedPlane, int> shared_face_counts(const VoxelAssembly& voxels);

// Whether the point lies in the closed union of part's cells, grown by tol.
[[nodiscard]] bool part_contains(const VoxelAssembly& voxels, int part,
                                 const std::array<double, 3>& p, double tol);

// Number of cells owned by each part.
[[nodiscard]] std::vector<int> part_sizes(const VoxelAssembly& voxels);

// Number of boundary unit squares of each part (the faces to_obj writes, two triangles each).
[[nodiscard]] std::vector<int> boundary_square_counts(const VoxelAssembly& voxels);

// ---- The six-axis translation oracle (from the grid alone; for the Sequencer's completeness
// test, thesis ch. 3) ----

// Which of the six axis directions let the cells of the parts in `moving_parts` (bit p = part p;
// at most 64 parts) translate to infinity without ever overlapping the interior of a cell of a
// part in `still_parts`: bit 2k is +e_k, bit 2k + 1 is −e_k (k = 0, 1, 2 for x, y, z). Unit cells
// translating along an axis sweep their own row of the grid and meet a cell of another row only
// on its boundary, so a moving cell at (x, y, z) is blocked along +x exactly when a still cell
// lies at (x', y, z) with x' > x (and likewise for the other five). Cost O(cells · extent).
[[nodiscard]] int axis_free_directions(const VoxelAssembly& voxels, std::uint64_t moving_parts,
                                       std::uint64_t still_parts);

}  // namespace grasp::test
