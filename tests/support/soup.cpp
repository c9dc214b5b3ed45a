#include "support/soup.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

namespace grasp::test {

std::vector<Quad> box_quads(const Vec3& lo, const Vec3& hi) {
  auto p = [&](int x, int y, int z) {
    return Vec3(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
  };
  return {
      Quad{p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0)},  // -x
      Quad{p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1)},  // +x
      Quad{p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1)},  // -y
      Quad{p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0)},  // +y
      Quad{p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0)},  // -z
      Quad{p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1)},  // +z
  };
}

TriangleMesh soup(const std::vector<Quad>& quads, const SoupOptions& options) {
  auto has = [](const std::vector<int>& list, int i) {
    return std::find(list.begin(), list.end(), i) != list.end();
  };
  TriangleMesh mesh;
  std::map<std::tuple<double, double, double>, int> shared;
  auto shared_vertex = [&](const Vec3& p) {
    const auto [it, fresh] = shared.emplace(std::make_tuple(p.x(), p.y(), p.z()),
                                            static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(p);
    return it->second;
  };
  for (int q = 0; q < static_cast<int>(quads.size()); ++q) {
    if (has(options.removed, q)) continue;
    std::array<int, 4> v{};
    for (int k = 0; k < 4; ++k) {
      if (has(options.cracked, q)) {
        v[k] = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(quads[q][k] + options.crack);
      } else {
        v[k] = shared_vertex(quads[q][k]);
      }
    }
    for (const std::array<int, 3> front :
         {std::array{v[0], v[1], v[2]}, std::array{v[0], v[2], v[3]}}) {
      const std::array<int, 3> back = {front[0], front[2], front[1]};
      if (!options.double_sided) {
        mesh.triangles.push_back(front);
      } else if (has(options.back_first, q)) {
        mesh.triangles.push_back(back);
        mesh.triangles.push_back(front);
      } else {
        mesh.triangles.push_back(front);
        mesh.triangles.push_back(back);
      }
    }
  }
  return mesh;
}

std::string soup_obj(const std::vector<std::pair<std::string, TriangleMesh>>& parts) {
  std::string out;
  char line[128];
  int base = 1;
  for (const auto& [name, mesh] : parts) {
    out += "o " + name + "\n";
    for (const Vec3& p : mesh.vertices) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      out += line;
    }
    for (const auto& t : mesh.triangles) {
      std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + base, t[1] + base, t[2] + base);
      out += line;
    }
    base += static_cast<int>(mesh.vertices.size());
  }
  return out;
}

}  // namespace grasp::test
