#include "grasp/geom/surface.h"

#include <algorithm>
#include <numbers>

namespace grasp {

bool AngularRange::full(double eps) const { return span >= 2.0 * std::numbers::pi - eps; }

const Vec3* FreeformSurface::normal_at(int vertex) const {
  const auto it = std::lower_bound(vertices.begin(), vertices.end(), vertex);
  if (it == vertices.end() || *it != vertex) return nullptr;
  return &normals[static_cast<std::size_t>(it - vertices.begin())];
}

SurfaceType surface_type(const Surface& s) {
  switch (s.index()) {
    case 0: return SurfaceType::plane;
    case 1: return SurfaceType::cylinder;
    case 2: return SurfaceType::cone;
    case 3: return SurfaceType::sphere;
    case 4: return SurfaceType::torus;
    default: return SurfaceType::freeform;
  }
}

std::string_view to_string(SurfaceType t) {
  switch (t) {
    case SurfaceType::plane: return "planar";
    case SurfaceType::cylinder: return "cylindrical";
    case SurfaceType::cone: return "conical";
    case SurfaceType::sphere: return "spherical";
    case SurfaceType::torus: return "toroidal";
    case SurfaceType::freeform: return "freeform";
  }
  return "freeform";
}

void transform(Surface& s, const Pose& pose) {
  const Mat3& r = pose.rotation;
  std::visit(
      [&](auto& f) {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, PlanarSurface>) {
          f.origin = pose.apply(f.origin);
          f.normal = r * f.normal;
          f.u = r * f.u;
          f.v = r * f.v;
        } else if constexpr (std::is_same_v<T, CylindricalSurface>) {
          f.axis_point = pose.apply(f.axis_point);
          f.axis = r * f.axis;
          f.ref = r * f.ref;
        } else if constexpr (std::is_same_v<T, ConicalSurface>) {
          f.apex = pose.apply(f.apex);
          f.axis = r * f.axis;
          f.ref = r * f.ref;
        } else if constexpr (std::is_same_v<T, SphericalSurface>) {
          f.center = pose.apply(f.center);
        } else if constexpr (std::is_same_v<T, ToroidalSurface>) {
          f.center = pose.apply(f.center);
          f.axis = r * f.axis;
          f.ref = r * f.ref;
        } else if constexpr (std::is_same_v<T, FreeformSurface>) {
          for (Vec3& n : f.normals) n = r * n;
        }
      },
      s);
}

}  // namespace grasp
