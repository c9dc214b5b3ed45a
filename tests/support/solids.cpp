#include "support/solids.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "grasp/io/load.h"

namespace grasp::test {
namespace {

// Accumulates triangles, flipping each to agree with an outward hint, into faces.
class Builder {
 public:
  int vertex(const Vec3& p) {
    part_.mesh.vertices.push_back(p);
    return static_cast<int>(part_.mesh.vertices.size()) - 1;
  }
  int begin_face(Surface surface) {
    part_.faces.push_back({std::move(surface), {}, false, 0.0});
    return static_cast<int>(part_.faces.size()) - 1;
  }
  void triangle(int face, int a, int b, int c, const Vec3& outward) {
    const auto& v = part_.mesh.vertices;
    const Vec3 n = (v[b] - v[a]).cross(v[c] - v[a]);
    if (n.dot(outward) < 0) std::swap(b, c);
    part_.faces[face].triangles.push_back(static_cast<int>(part_.mesh.triangles.size()));
    part_.mesh.triangles.push_back({a, b, c});
  }
  void quad(int face, int a, int b, int c, int d, const Vec3& outward) {
    triangle(face, a, b, c, outward);
    triangle(face, a, c, d, outward);
  }
  Part finish(const std::string& name, bool analytic) {
    part_.name = name;
    part_.from_cad = analytic;
    if (!analytic) return as_mesh(std::move(part_));
    return std::move(part_);
  }

 private:
  Part part_;
};

PlanarSurface plane(const Vec3& origin, const Vec3& normal) {
  PlanarSurface s;
  s.origin = origin;
  s.normal = normal.normalized();
  s.u = any_perpendicular(s.normal);
  s.v = s.normal.cross(s.u);
  return s;
}

}  // namespace

Part as_mesh(Part part, double tolerance) {
  part.faces.clear();
  part.from_cad = false;
  part.mesh_deflection = 0.0;
  derive_faces_from_facets(part, tolerance);
  return part;
}

Part make_box(const std::string& name, const Vec3& lo, const Vec3& hi, bool analytic) {
  Builder b;
  int v[8];
  for (int i = 0; i < 8; ++i) {
    v[i] =
        b.vertex({(i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()});
  }
  const Vec3 c = 0.5 * (lo + hi);
  // (normal, four corners in order around the face)
  const struct {
    Vec3 n;
    int q[4];
  } sides[6] = {{-Vec3::UnitX(), {0, 2, 6, 4}}, {Vec3::UnitX(), {1, 3, 7, 5}},
                {-Vec3::UnitY(), {0, 1, 5, 4}}, {Vec3::UnitY(), {2, 3, 7, 6}},
                {-Vec3::UnitZ(), {0, 1, 3, 2}}, {Vec3::UnitZ(), {4, 5, 7, 6}}};
  for (const auto& s : sides) {
    const Vec3 origin = c + s.n.cwiseProduct(0.5 * (hi - lo));
    const int f = b.begin_face(plane(origin, s.n));
    b.quad(f, v[s.q[0]], v[s.q[1]], v[s.q[2]], v[s.q[3]], s.n);
  }
  return b.finish(name, analytic);
}

Part make_frame(const std::string& name, const Vec3& lo, const Vec3& hi, const Vec2& hole_lo,
                const Vec2& hole_hi, bool analytic) {
  Builder b;
  const Vec2 outer[4] = {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  const Vec2 inner[4] = {{hole_lo.x(), hole_lo.y()},
                         {hole_hi.x(), hole_lo.y()},
                         {hole_hi.x(), hole_hi.y()},
                         {hole_lo.x(), hole_hi.y()}};
  int o[2][4], in[2][4];
  for (int z = 0; z < 2; ++z) {
    const double h = z ? hi.z() : lo.z();
    for (int k = 0; k < 4; ++k) {
      o[z][k] = b.vertex({outer[k].x(), outer[k].y(), h});
      in[z][k] = b.vertex({inner[k].x(), inner[k].y(), h});
    }
  }
  for (int z = 0; z < 2; ++z) {
    const Vec3 n = z ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());
    const int f = b.begin_face(plane({lo.x(), lo.y(), z ? hi.z() : lo.z()}, n));
    for (int k = 0; k < 4; ++k) {
      const int j = (k + 1) % 4;
      b.quad(f, o[z][k], o[z][j], in[z][j], in[z][k], n);
    }
  }
  const Vec2 mid = 0.5 * (hole_lo + hole_hi);
  for (int k = 0; k < 4; ++k) {
    const int j = (k + 1) % 4;
    const Vec2 e = outer[j] - outer[k];
    const Vec3 n_out = Vec3(e.y(), -e.x(), 0).normalized();
    const int fo = b.begin_face(plane({outer[k].x(), outer[k].y(), lo.z()}, n_out));
    b.quad(fo, o[0][k], o[0][j], o[1][j], o[1][k], n_out);
    const Vec2 side = 0.5 * (inner[k] + inner[j]);
    const Vec3 n_in = Vec3(mid.x() - side.x(), mid.y() - side.y(), 0).normalized();
    const int fi = b.begin_face(plane({inner[k].x(), inner[k].y(), lo.z()}, n_in));
    b.quad(fi, in[0][k], in[0][j], in[1][j], in[1][k], n_in);
  }
  return b.finish(name, analytic);
}

Part make_tube(const std::string& name, const TubeSpec& s, bool analytic) {
  Builder b;
  const Vec3 axis = s.axis.normalized();
  const Vec3 e1 = (s.ref - s.ref.dot(axis) * axis).normalized();
  const Vec3 e2 = axis.cross(e1);
  const double two_pi = 2.0 * std::numbers::pi;
  const bool full = s.span >= two_pi - 1e-12;
  const int m =
      full ? s.segments : std::max(1, static_cast<int>(std::ceil(s.segments * s.span / two_pi)));
  const int count = full ? m : m + 1;  // angle samples
  auto radial = [&](double theta) { return std::cos(theta) * e1 + std::sin(theta) * e2; };
  auto angle = [&](int k) { return s.start + s.span * k / m; };
  const bool solid = s.r_in <= 0.0;
  std::vector<int> outer[2], inner[2];
  int center[2] = {-1, -1};
  for (int z = 0; z < 2; ++z) {
    const Vec3 c = s.base + (z ? s.height : 0.0) * axis;
    for (int k = 0; k < count; ++k) {
      outer[z].push_back(b.vertex(c + s.r_out * radial(angle(k))));
      if (!solid) inner[z].push_back(b.vertex(c + s.r_in * radial(angle(k))));
    }
    if (solid) center[z] = b.vertex(c);
  }
  auto cylinder = [&](double r, bool convex) {
    CylindricalSurface cyl;
    cyl.axis_point = s.base;
    cyl.axis = axis;
    cyl.ref = e1;
    cyl.radius = r;
    cyl.t_min = 0.0;
    cyl.t_max = s.height;
    cyl.angles = {s.start, full ? two_pi : s.span};
    cyl.convex = convex;
    return cyl;
  };
  auto next = [&](int k) { return full ? (k + 1) % m : k + 1; };
  const int fo = b.begin_face(cylinder(s.r_out, true));
  for (int k = 0; k < m; ++k) {
    const Vec3 out = radial(angle(k) + 0.5 * s.span / m);
    b.quad(fo, outer[0][k], outer[0][next(k)], outer[1][next(k)], outer[1][k], out);
  }
  if (!solid) {
    const int fi = b.begin_face(cylinder(s.r_in, false));
    for (int k = 0; k < m; ++k) {
      const Vec3 in = -radial(angle(k) + 0.5 * s.span / m);
      b.quad(fi, inner[0][k], inner[0][next(k)], inner[1][next(k)], inner[1][k], in);
    }
  }
  for (int z = 0; z < 2; ++z) {
    const Vec3 n = z ? axis : Vec3(-axis);
    const int f = b.begin_face(plane(s.base + (z ? s.height : 0.0) * axis, n));
    for (int k = 0; k < m; ++k) {
      if (solid) {
        b.triangle(f, center[z], outer[z][k], outer[z][next(k)], n);
      } else {
        b.quad(f, inner[z][k], outer[z][k], outer[z][next(k)], inner[z][next(k)], n);
      }
    }
  }
  if (!full) {
    for (int end = 0; end < 2; ++end) {
      const int k = end ? m : 0;
      const double theta = angle(k);
      const Vec3 tangent = -std::sin(theta) * e1 + std::cos(theta) * e2;
      const Vec3 n = end ? tangent : Vec3(-tangent);
      const int f = b.begin_face(plane(s.base + s.r_out * radial(theta), n));
      if (solid) {
        b.quad(f, center[0], outer[0][k], outer[1][k], center[1], n);
      } else {
        b.quad(f, inner[0][k], outer[0][k], outer[1][k], inner[1][k], n);
      }
    }
  }
  return b.finish(name, analytic);
}

Part make_ball(const std::string& name, const Vec3& center, double radius, int rings,
               bool analytic) {
  Builder b;
  const int sectors = 2 * rings;
  SphericalSurface sphere;
  sphere.center = center;
  sphere.radius = radius;
  sphere.convex = true;
  sphere.full = true;
  const int f = b.begin_face(sphere);
  const int south = b.vertex(center - radius * Vec3::UnitZ());
  std::vector<std::vector<int>> ring(rings - 1);
  for (int i = 1; i < rings; ++i) {
    const double phi = std::numbers::pi * i / rings - std::numbers::pi / 2;
    for (int j = 0; j < sectors; ++j) {
      const double theta = 2 * std::numbers::pi * j / sectors;
      ring[i - 1].push_back(
          b.vertex(center + radius * Vec3(std::cos(phi) * std::cos(theta),
                                          std::cos(phi) * std::sin(theta), std::sin(phi))));
    }
  }
  const int north = b.vertex(center + radius * Vec3::UnitZ());
  const double phi0 = -std::numbers::pi / 2 + std::numbers::pi / rings;
  for (int j = 0; j < sectors; ++j) {
    const int k = (j + 1) % sectors;
    const double theta = 2 * std::numbers::pi * (j + 0.5) / sectors;
    const Vec3 low(std::cos(theta) * std::cos(phi0), std::sin(theta) * std::cos(phi0), -1);
    b.triangle(f, south, ring[0][j], ring[0][k], low);
    const Vec3 high(low.x(), low.y(), 1);
    b.triangle(f, north, ring[rings - 2][k], ring[rings - 2][j], high);
    for (int i = 0; i + 1 < rings - 1; ++i) {
      const double phi = std::numbers::pi * (i + 1.5) / rings - std::numbers::pi / 2;
      const Vec3 dir(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta),
                     std::sin(phi));
      b.quad(f, ring[i][j], ring[i][k], ring[i + 1][k], ring[i + 1][j], dir);
    }
  }
  return b.finish(name, analytic);
}

Part make_polyhedron(const std::string& name, const std::vector<Vec3>& vertices,
                     const std::vector<std::vector<int>>& faces) {
  Part part;
  part.name = name;
  part.mesh.vertices = vertices;
  for (const auto& f : faces) {
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      part.mesh.triangles.push_back({f[0], f[k], f[k + 1]});
  }
  // Orient consistently by walking across edges (a neighbour must use a shared edge in the
  // opposite direction), then outward by the sign of the volume. Faces may be given either way.
  auto& tris = part.mesh.triangles;
  const MeshTopology topo(part.mesh);
  std::vector<int> state(tris.size(), 0);  // 0 unvisited, 1 kept
  auto has_directed = [&](int t, int a, int b) {
    for (int k = 0; k < 3; ++k) {
      if (tris[t][k] == a && tris[t][(k + 1) % 3] == b) return true;
    }
    return false;
  };
  for (std::size_t seed = 0; seed < tris.size(); ++seed) {
    if (state[seed] != 0) continue;
    state[seed] = 1;
    std::vector<int> stack = {static_cast<int>(seed)};
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto& e = topo.edges()[topo.triangle_edges(t)[k]];
        const int other = e.t0 == t ? e.t1 : e.t0;
        if (other < 0 || state[other] != 0 || e.extra > 0) continue;
        const int a = tris[t][k], b = tris[t][(k + 1) % 3];
        if (has_directed(other, a, b)) std::swap(tris[other][1], tris[other][2]);
        state[other] = 1;
        stack.push_back(other);
      }
    }
  }
  if (part.mesh.volume() < 0) {
    for (auto& t : tris) std::swap(t[1], t[2]);
  }
  return as_mesh(std::move(part));
}

Part make_grooved_ring(int segments, int tube_steps, const Vec3& centre, const Vec3& axis) {
  const double phi0 = std::acos(-2.0 / 3.0);  // 131.8°
  std::vector<std::pair<double, double>> profile = {{10, -5}, {14, -5}};
  for (int k = 0; k <= tube_steps; ++k) {  // from φ = 2π − φ0 (below) back to φ0 (above)
    const double phi =
        2 * std::numbers::pi - phi0 - (2 * std::numbers::pi - 2 * phi0) * k / tube_steps;
    profile.emplace_back(16 + 3 * std::cos(phi), 3 * std::sin(phi));
  }
  profile.emplace_back(14, 5);
  profile.emplace_back(10, 5);
  const Vec3 a = axis.normalized();
  const Vec3 e1 = any_perpendicular(a).normalized(), e2 = a.cross(e1);
  std::vector<Vec3> v;
  const int n = segments, m = static_cast<int>(profile.size());
  for (int j = 0; j < n; ++j) {
    const double th = 2 * std::numbers::pi * j / n;
    for (const auto& [r, z] : profile)
      v.push_back(centre + r * (std::cos(th) * e1 + std::sin(th) * e2) + z * a);
  }
  std::vector<std::vector<int>> faces;
  for (int j = 0; j < n; ++j) {
    const int j1 = (j + 1) % n;
    for (int k = 0; k < m; ++k) {
      const int k1 = (k + 1) % m;
      faces.push_back({j * m + k, j1 * m + k, j1 * m + k1, j * m + k1});
    }
  }
  return make_polyhedron("inner ring", v, faces);
}

Assembly make_assembly(std::vector<Part> parts) {
  Assembly a;
  a.name = "test";
  a.parts = std::move(parts);
  return a;
}

double chord_sag(double r, int segments) {
  return r * (1.0 - std::cos(std::numbers::pi / segments));
}

Part faceted_tube(const std::string& name, double r_in, double r_out, double z0, double height,
                  int segments, double phase) {
  TubeSpec spec;
  spec.base = Vec3(0, 0, z0);
  spec.r_in = r_in;
  spec.r_out = r_out;
  spec.height = height;
  spec.segments = segments;
  spec.ref = Vec3(std::cos(phase), std::sin(phase), 0);
  Part p = make_tube(name, spec);
  p.mesh_deflection = chord_sag(std::max(r_in, r_out), segments);
  return p;
}

std::string binary_stl(const TriangleMesh& mesh) {
  std::string bytes(80, ' ');
  auto put_u32 = [&](std::uint32_t x) { bytes.append(reinterpret_cast<const char*>(&x), 4); };
  auto put_f = [&](float x) { bytes.append(reinterpret_cast<const char*>(&x), 4); };
  put_u32(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) put_f(0.0f);
    for (const int v : t) {
      for (int k = 0; k < 3; ++k) put_f(static_cast<float>(mesh.vertices[v][k]));
    }
    bytes.append(2, '\0');
  }
  return bytes;
}

}  // namespace grasp::test
