// Meshes as surface modellers export them ("polygon soup"): every face written twice, front and
// back, and some faces with vertices of their own, moved a hair away from their neighbours', so
// that the seams are cracks. Built from closed meshes given as planar quads, so that what the
// loader's repair must find (docs/design.md, "Mesh repair on load") can be counted by hand.
//
//   std::vector<Quad> box = box_quads({0, 0, 0}, {10, 10, 10});
//   SoupOptions o;
//   o.cracked = {0, 1};  // the -x and +x faces get their own, displaced vertices
//   std::string obj = soup_obj({{"a", soup(box, o)}});
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "grasp/geom/mesh.h"

namespace grasp::test {

// Corners counter-clockwise seen from outside; split into (0, 1, 2) and (0, 2, 3).
using Quad = std::array<Vec3, 4>;

// The six faces of the box [lo, hi], in the order -x, +x, -y, +y, -z, +z.
[[nodiscard]] std::vector<Quad> box_quads(const Vec3& lo, const Vec3& hi);

struct SoupOptions {
  bool double_sided = true;     // each triangle also written reversed, right after it
  std::vector<int> back_first;  // quads whose reversed triangles are written before the fronts
  std::vector<int> cracked;     // quads with vertices of their own, moved by `crack`
  Vec3 crack = Vec3::Zero();
  std::vector<int> removed;  // quads left out (an open mesh)
};

// The quads as a triangle soup: quads share their corners' vertices (exactly equal points are one
// vertex) except the cracked ones, whose four corners are fresh vertices at corner + crack.
// Triangles in quad order, each quad's front pair (0, 1, 2), (0, 2, 3) each followed by its
// reversed copy when double-sided (or preceded, for back_first quads).
[[nodiscard]] TriangleMesh soup(const std::vector<Quad>& quads, const SoupOptions& options = {});

// An OBJ file with one object per named mesh, coordinates written exactly (17 digits).
[[nodiscard]] std::string soup_obj(const std::vector<std::pair<std::string, TriangleMesh>>& parts);

}  // namespace grasp::test
