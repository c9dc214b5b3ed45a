// Test solids built directly as grasp::Part, with analytic faces as a CAD reader would give them
// (`analytic = true`) or as bare meshes whose faces are derived from facets (`analytic = false`).
// Geometry is exact and simple, so expected contacts can be worked out by hand.
#pragma once

#include <string>

#include "grasp/model/assembly.h"

namespace grasp::test {

// Axis-aligned box [lo, hi].
Part make_box(const std::string& name, const Vec3& lo, const Vec3& hi, bool analytic = true);

// Axis-aligned plate [lo, hi] with a rectangular through-hole [hole_lo, hole_hi] in x and y.
Part make_frame(const std::string& name, const Vec3& lo, const Vec3& hi, const Vec2& hole_lo,
                const Vec2& hole_hi, bool analytic = true);

// A sector of a tube about the axis through `base` along unit `axis`, radii [r_in, r_out]
// (r_in = 0: solid), axial length `height`, angles [start, start + span] measured from `ref`
// (span = 2π: full). `segments` facets per full turn.
struct TubeSpec {
  Vec3 base = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  Vec3 ref = Vec3::UnitX();
  double r_in = 0.0, r_out = 1.0;
  double height = 1.0;
  double start = 0.0, span = 6.283185307179586;
  int segments = 48;
};
Part make_tube(const std::string& name, const TubeSpec& spec, bool analytic = true);

// The chord sag r·(1 − cos(π/segments)) of a circle of radius r cut into `segments` facets.
[[nodiscard]] double chord_sag(double r, int segments);
// A tube along +z from z0, the facets turned by `phase` radians, with its mesh_deflection set to
// the outer circle's chord sag, as a CAD mesher would report it (the sweeps allow for it).
Part faceted_tube(const std::string& name, double r_in, double r_out, double z0, double height,
                  int segments, double phase = 0.0);

// A ball (UV sphere with rings × 2·rings facets).
Part make_ball(const std::string& name, const Vec3& center, double radius, int rings = 16,
               bool analytic = true);

// A polyhedron given by its vertices and its faces (vertex indices, counter-clockwise seen from
// outside); the faces are fan-triangulated and become planar faces.
Part make_polyhedron(const std::string& name, const std::vector<Vec3>& vertices,
                     const std::vector<std::vector<int>>& faces);

// A bearing's inner ring as a bare mesh: the profile 10 ≤ r ≤ 14, |z| ≤ 5 less the groove — the
// torus of centre circle 16 and tube 3 — where it reaches r < 14, i.e. the tube's angles φ (from
// the outward radial direction towards +axis) with cos φ ≤ −2/3, split into `tube_steps`;
// revolved about `axis` through `centre` with `segments` facets per turn (planar quads).
Part make_grooved_ring(int segments, int tube_steps, const Vec3& centre, const Vec3& axis);

// Drops the analytic faces and derives planar faces from the facets, as for a mesh file.
Part as_mesh(Part part, double tolerance = 1e-9);

Assembly make_assembly(std::vector<Part> parts);

// The mesh as a binary STL file's bytes: float coordinates, zero normals (readers recompute
// them), as exporters of faceted CAD write it.
[[nodiscard]] std::string binary_stl(const TriangleMesh& mesh);

}  // namespace grasp::test
