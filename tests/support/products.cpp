#include "support/products.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/solids.h"

namespace grasp::test {

Assembly chip_board(int chips) {
  std::vector<Part> parts;
  parts.push_back(make_box("board", {0, 0, -1}, {4.0 * chips + 1, 4, 0}));
  for (int i = 1; i <= chips; ++i) {
    parts.push_back(make_box("chip" + std::to_string(i), {4.0 * i - 3, 1, 0}, {4.0 * i - 1, 3, 1}));
  }
  Assembly a = make_assembly(std::move(parts));
  a.name = "board" + std::to_string(chips);
  return a;
}

VoxelAssembly sandwich_voxels(int pieces) {
  VoxelAssembly v;
  v.dims = {3 * pieces + 2, 4, 5};
  v.owner.assign(static_cast<std::size_t>(v.dims[0] * v.dims[1] * v.dims[2]), -1);
  v.parts = pieces + 2;
  const int xmax = 3 * pieces + 1;
  for (int x = 0; x <= xmax; ++x) {
    for (int y = 0; y < 4; ++y) {
      v.owner[v.index(x, y, 0)] = 0;  // floor
      v.owner[v.index(x, y, 4)] = 1;  // lid
      for (int z = 1; z <= 3; ++z) {
        if (x == 0 || x == xmax) {
          v.owner[v.index(x, y, z)] = 0;  // the tray's end walls
        } else if (y == 0 || y == 3) {
          v.owner[v.index(x, y, z)] = z <= 2 ? 0 : 1;  // side walls: the tray's, the lid's lips
        }
      }
    }
  }
  for (int i = 0; i < pieces; ++i) {
    for (int x = 3 * i + 1; x <= 3 * i + 3; ++x) {
      for (int y = 1; y <= 2; ++y) {
        for (int z = 1; z <= 3; ++z) {
          int owner = 2 + i;
          // The shared column: the tongue (middle) stays with piece i, the lips go to i + 1.
          if (x == 3 * i + 3 && i + 1 < pieces && z != 2) owner = 3 + i;
          v.owner[v.index(x, y, z)] = owner;
        }
      }
    }
  }
  return v;
}

Assembly rotation_channel() {
  constexpr double deg = std::numbers::pi / 180.0;
  auto sector = [&](const std::string& name, double r_in, double r_out, double z0, double h,
                    double start, double span) {
    TubeSpec s;
    s.base = Vec3(0, 0, z0);
    s.r_in = r_in;
    s.r_out = r_out;
    s.height = h;
    s.start = start * deg;
    s.span = span * deg;
    s.segments = 144;
    Part p = make_tube(name, s);
    // The chord sag of the facets, as a CAD mesher reports it: the sweeps allow for it.
    p.mesh_deflection = r_out * (1.0 - std::cos(std::numbers::pi / s.segments));
    return p;
  };
  std::vector<Part> parts;
  parts.push_back(make_box("base", {-30, -30, -2}, {30, 30, 0}));
  parts.push_back(sector("inner", 5, 10, 0, 5, -90, 180));
  parts.push_back(sector("outer", 20, 25, 0, 5, -90, 180));
  parts.push_back(sector("lid", 5, 25, 5, 2, -90, 180));
  parts.push_back(sector("slider", 10, 20, 0, 5, -20, 40));
  Assembly a = make_assembly(std::move(parts));
  a.name = "rotation-channel";
  return a;
}

}  // namespace grasp::test
