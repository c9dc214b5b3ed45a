// Analytic faces of a part, kept as the thesis' Vantage modeller kept them (thesis App. A.1):
// planes as polygons with holes, cylinders with axis, radius, axial interval and angular range,
// cones and spheres. Every face also knows the triangles of the part's mesh that cover it, so
// that exact area computations (planar contact regions) work on CAD and mesh input alike.
//
//   for (const grasp::AnalyticFace& f : part.faces)
//     if (const auto* c = std::get_if<grasp::CylindricalSurface>(&f.surface)) use(c->radius);
#pragma once

#include <string_view>
#include <variant>
#include <vector>

#include "grasp/geom/types.h"

namespace grasp {

using Polygon2 = std::vector<Vec2>;

// A bounded planar face: the plane through `origin` with outward unit normal `normal`, and its
// boundary loops in the in-plane frame (u, v) (first the outer loop, then the holes; curved
// edges are sampled).
struct PlanarSurface {
  Vec3 origin = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY();
  std::vector<Polygon2> loops;

  [[nodiscard]] double offset() const { return normal.dot(origin); }
  [[nodiscard]] Vec2 project(const Vec3& p) const { return {u.dot(p - origin), v.dot(p - origin)}; }
  [[nodiscard]] Vec3 lift(const Vec2& q) const { return origin + q.x() * u + q.y() * v; }
};

// Angular range of a surface of revolution about its axis: angles measured from `ref`
// (perpendicular to the axis) counter-clockwise about the axis, [start, start + span], span in
// (0, 2π]. A full surface has span = 2π.
struct AngularRange {
  double start = 0.0;
  double span = 0.0;
  [[nodiscard]] bool full(double eps = 1e-9) const;
};

// Part of the cylinder of points at distance `radius` from the line (axis_point, axis), with
// axial parameter t = axis·(p − axis_point) in [t_min, t_max]. `convex` is true for a shaft
// (outward normal points away from the axis), false for a hole.
struct CylindricalSurface {
  Vec3 axis_point = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  Vec3 ref = Vec3::UnitX();
  double radius = 1.0;
  double t_min = 0.0, t_max = 1.0;
  AngularRange angles{0.0, 6.283185307179586};
  bool convex = true;
};

// Part of the cone with apex `apex`, unit axis `axis` (opening towards +axis) and half-angle
// `half_angle`; t = axis·(p − apex) in [t_min, t_max].
struct ConicalSurface {
  Vec3 apex = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  Vec3 ref = Vec3::UnitX();
  double half_angle = 0.5;
  double t_min = 0.0, t_max = 1.0;
  AngularRange angles{0.0, 6.283185307179586};
  bool convex = true;
};

// Part of a sphere; `convex` is true for a ball (outward normal away from the center).
// `full` says whether the face is the whole sphere; otherwise its extent is its triangles.
struct SphericalSurface {
  Vec3 center = Vec3::Zero();
  double radius = 1.0;
  bool convex = true;
  bool full = false;
};

// Part of a torus: the tube of radius `minor_radius` about the circle of radius `major_radius`
// centred at `center` in the plane ⟂ unit `axis`. A point is (θ, φ): θ about the axis from `ref`
// (counter-clockwise about it), φ about the tube from the outward radial direction towards +axis.
// `convex` is true when the outward normal points away from the tube's centre circle (an O-ring,
// a fillet on a shaft's shoulder), false when towards it (a bearing race's groove). The face's
// extent in θ is `angles`; its extent in φ is its triangles.
struct ToroidalSurface {
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  Vec3 ref = Vec3::UnitX();
  double major_radius = 2.0;
  double minor_radius = 1.0;
  AngularRange angles{0.0, 6.283185307179586};
  bool convex = true;
};

// A face whose surface is none of the above (B-spline, Bézier, offset, ...). Its extent is its
// triangles. A face read from a CAD model also keeps its exact surface's unit outward normal at
// each of its mesh vertices (evaluated on the OpenCASCADE surface at the triangulation's (u, v)
// nodes, which lie on the surface), so that the contact rules use exact normals at sample
// points without linking OpenCASCADE (docs/contacts.md, "Freeform faces"). A face of a mesh file
// has none (`vertices` empty).
struct FreeformSurface {
  std::vector<int> vertices;  // indices into the part's mesh, ascending
  std::vector<Vec3> normals;  // the exact outward unit normal at each of `vertices`
  // The exact normal at mesh vertex `vertex`, or nullptr when the face has none there.
  [[nodiscard]] const Vec3* normal_at(int vertex) const;
};

using Surface = std::variant<PlanarSurface, CylindricalSurface, ConicalSurface, SphericalSurface,
                             ToroidalSurface, FreeformSurface>;

enum class SurfaceType { plane, cylinder, cone, sphere, torus, freeform };

[[nodiscard]] SurfaceType surface_type(const Surface& s);
[[nodiscard]] std::string_view to_string(SurfaceType t);

struct AnalyticFace {
  Surface surface;
  std::vector<int> triangles;  // indices into the part's mesh
  bool from_facets = false;    // derived from mesh facets rather than read from a CAD model
  // For a curved surface fitted to mesh facets (fit_curved_faces): the largest distance of the
  // face's vertices from the fitted surface, which the contact rules add to their tolerance
  // when they compare its radius and axis. 0 for exact (CAD) and planar faces.
  double fit_error = 0.0;
};

// Moves a surface by a rigid pose.
void transform(Surface& s, const Pose& pose);

}  // namespace grasp
