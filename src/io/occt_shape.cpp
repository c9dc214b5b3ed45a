// B-rep solid → Part (thesis App. A.1: polyhedral model plus the exact surfaces behind it).
#include "io/detail/occt_shape.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <ShapeFix_Face.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <gp_Pnt2d.hxx>
#include <gp_Torus.hxx>
#include <map>
#include <numbers>
#include <optional>
#include <string>

#include "grasp/geom/mesh.h"
#include "grasp/geom/polygon2.h"
#include "grasp/model/error.h"

namespace grasp::detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Vec3 to_vec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 to_vec(const gp_Pnt& p) { return to_vec(p.XYZ()); }
Vec3 to_vec(const gp_Dir& d) { return to_vec(d.XYZ()); }
Vec3 to_vec(const gp_Vec& d) { return to_vec(d.XYZ()); }

double normalized_angle(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  if (a >= kTwoPi) a = 0.0;
  return a;
}

// Angular range of the parameter interval [u0, u1] of a surface of revolution whose parameter
// u turns counter-clockwise about X×Y; `axis` is the axis we report, and angles are measured
// counter-clockwise about it, so an indirect (left-handed) frame reverses the interval.
AngularRange angular_range(double u0, double u1, const gp_Ax3& frame, const Vec3& axis) {
  const Vec3 xy = to_vec(frame.XDirection()).cross(to_vec(frame.YDirection()));
  const double span = std::clamp(u1 - u0, 0.0, kTwoPi);
  const double start = xy.dot(axis) > 0.0 ? u0 : -u1;
  return {normalized_angle(start), span};
}

// Points of an edge in the direction it is traversed in its wire. The edge's polygon on the
// face triangulation is preferred so that loop vertices coincide with mesh vertices; a face
// without triangulation (`tri` null: one the loader meshes from its boundary) takes the edge's
// polygon on a neighbouring face's triangulation, so that its vertices coincide with the
// neighbour's; an edge on no triangulation is sampled.
std::vector<Vec3> edge_points(const TopoDS_Edge& edge, const Handle(Poly_Triangulation) & tri,
                              const TopLoc_Location& tri_loc, double deflection,
                              double angular) {
  std::vector<Vec3> pts;
  Handle(Poly_PolygonOnTriangulation) poly;
  Handle(Poly_Triangulation) on = tri;
  TopLoc_Location on_loc = tri_loc;
  if (!tri.IsNull()) {
    poly = BRep_Tool::PolygonOnTriangulation(edge, tri, tri_loc);
  } else {
    BRep_Tool::PolygonOnTriangulation(edge, poly, on, on_loc);
  }
  if (!poly.IsNull() && !on.IsNull()) {
    const gp_Trsf tr = on_loc.Transformation();
    const TColStd_Array1OfInteger& nodes = poly->Nodes();
    for (int i = nodes.Lower(); i <= nodes.Upper(); ++i) {
      pts.push_back(to_vec(on->Node(nodes(i)).Transformed(tr)));
    }
  } else {
    const BRepAdaptor_Curve curve(edge);
    const GCPnts_TangentialDeflection sampler(curve, angular, deflection);
    for (int i = 1; i <= sampler.NbPoints(); ++i) pts.push_back(to_vec(sampler.Value(i)));
  }
  if (edge.Orientation() == TopAbs_REVERSED) std::reverse(pts.begin(), pts.end());
  return pts;
}


// The boundary loop of a wire in the plane's (u, v) frame; consecutive repeats removed.
Polygon2 wire_loop(const TopoDS_Wire& wire, const TopoDS_Face& face, const PlanarSurface& plane,
                   const Handle(Poly_Triangulation) & tri, const TopLoc_Location& tri_loc,
                   double deflection, double angular, double eps) {
  Polygon2 loop;
  for (BRepTools_WireExplorer ex(wire, face); ex.More(); ex.Next()) {
    const TopoDS_Edge& edge = ex.Current();
    if (BRep_Tool::Degenerated(edge)) continue;
    const std::vector<Vec3> pts = edge_points(edge, tri, tri_loc, deflection, angular);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {  // the last point starts the next edge
      const Vec2 q = plane.project(pts[i]);
      if (loop.empty() || (loop.back() - q).norm() > eps) loop.push_back(q);
    }
  }
  while (loop.size() > 1 && (loop.front() - loop.back()).norm() <= eps) loop.pop_back();
  return loop;
}

struct FaceFrame {
  gp_Pnt point;   // a point inside the face
  Vec3 normal;    // outward unit normal there (face orientation honoured)
  double u0, u1, v0, v1;
};

FaceFrame face_frame(const TopoDS_Face& face, const BRepAdaptor_Surface& surf) {
  FaceFrame f{};
  BRepTools::UVBounds(face, f.u0, f.u1, f.v0, f.v1);
  gp_Vec du, dv;
  surf.D1(0.5 * (f.u0 + f.u1), 0.5 * (f.v0 + f.v1), f.point, du, dv);
  gp_Vec n = du.Crossed(dv);
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  const double len = n.Magnitude();
  f.normal = len > 0.0 ? Vec3(to_vec(n) / len) : Vec3::Zero();
  return f;
}

// Component of d perpendicular to the unit vector axis.
Vec3 radial(const Vec3& d, const Vec3& axis) { return d - axis * axis.dot(d); }

Surface classify(const TopoDS_Face& face, const Handle(Poly_Triangulation) & tri,
                 const TopLoc_Location& tri_loc, double deflection, double angular, double eps) {
  const BRepAdaptor_Surface surf(face, true);
  const FaceFrame f = face_frame(face, surf);
  if (f.normal.isZero()) return FreeformSurface{};
  switch (surf.GetType()) {
    case GeomAbs_Plane: {
      const gp_Pln pln = surf.Plane();
      PlanarSurface s;
      s.origin = to_vec(pln.Location());
      s.normal = f.normal;
      s.u = to_vec(pln.Position().XDirection());
      s.v = s.normal.cross(s.u).normalized();
      const TopoDS_Wire outer = BRepTools::OuterWire(face);
      if (!outer.IsNull()) {
        s.loops.push_back(wire_loop(outer, face, s, tri, tri_loc, deflection, angular, eps));
      }
      for (TopExp_Explorer ex(face, TopAbs_WIRE); ex.More(); ex.Next()) {
        const TopoDS_Wire& w = TopoDS::Wire(ex.Current());
        if (w.IsSame(outer)) continue;
        s.loops.push_back(wire_loop(w, face, s, tri, tri_loc, deflection, angular, eps));
      }
      // Outer loop counter-clockwise seen from outside, holes clockwise, whatever the wires'
      // orientation flags said.
      for (std::size_t i = 0; i < s.loops.size(); ++i) {
        const double a = signed_area(s.loops[i]);
        if ((i == 0) != (a > 0.0)) std::reverse(s.loops[i].begin(), s.loops[i].end());
      }
      return s;
    }
    case GeomAbs_Cylinder: {
      const gp_Cylinder cyl = surf.Cylinder();
      const gp_Ax3& ax = cyl.Position();
      CylindricalSurface s;
      s.axis_point = to_vec(ax.Location());
      s.axis = to_vec(ax.Direction());
      s.ref = to_vec(ax.XDirection());
      s.radius = cyl.Radius();
      s.t_min = f.v0;  // P(u, v) = L + r (cos u X + sin u Y) + v Z
      s.t_max = f.v1;
      s.angles = angular_range(f.u0, f.u1, ax, s.axis);
      s.convex = f.normal.dot(radial(to_vec(f.point) - s.axis_point, s.axis)) > 0.0;
      return s;
    }
    case GeomAbs_Cone: {
      const gp_Cone cone = surf.Cone();
      const gp_Ax3& ax = cone.Position();
      const double alpha = cone.SemiAngle();
      ConicalSurface s;
      s.apex = to_vec(cone.Apex());
      // The radius grows with v when alpha > 0, so the cone opens towards +Z; else towards -Z.
      s.axis = to_vec(ax.Direction()) * (alpha > 0.0 ? 1.0 : -1.0);
      s.ref = to_vec(ax.XDirection());
      s.half_angle = std::abs(alpha);
      const double um = 0.5 * (f.u0 + f.u1);
      const double ta = s.axis.dot(to_vec(surf.Value(um, f.v0)) - s.apex);
      const double tb = s.axis.dot(to_vec(surf.Value(um, f.v1)) - s.apex);
      s.t_min = std::min(ta, tb);
      s.t_max = std::max(ta, tb);
      s.angles = angular_range(f.u0, f.u1, ax, s.axis);
      s.convex = f.normal.dot(radial(to_vec(f.point) - s.apex, s.axis)) > 0.0;
      return s;
    }
    case GeomAbs_Sphere: {
      const gp_Sphere sph = surf.Sphere();
      SphericalSurface s;
      s.center = to_vec(sph.Location());
      s.radius = sph.Radius();
      s.convex = f.normal.dot(to_vec(f.point) - s.center) > 0.0;
      int wires = 0;
      for (TopExp_Explorer ex(face, TopAbs_WIRE); ex.More(); ex.Next()) ++wires;
      const double tol = 1e-9;
      s.full = wires == 1 && f.u1 - f.u0 >= kTwoPi - tol && f.v0 <= -0.5 * std::numbers::pi + tol &&
               f.v1 >= 0.5 * std::numbers::pi - tol;
      return s;
    }
    case GeomAbs_Torus: {
      const gp_Torus tor = surf.Torus();
      const gp_Ax3& ax = tor.Position();
      ToroidalSurface s;
      s.center = to_vec(ax.Location());
      s.axis = to_vec(ax.Direction());
      s.ref = to_vec(ax.XDirection());
      s.major_radius = tor.MajorRadius();
      s.minor_radius = tor.MinorRadius();
      s.angles = angular_range(f.u0, f.u1, ax, s.axis);
      // P(u, v) = L + (R + r cos v)(cos u X + sin u Y) + r sin v Z: the tube's centre circle
      // point nearest the face's point decides which way the outward normal points.
      const Vec3 p = to_vec(f.point);
      const Vec3 out = radial(p - s.center, s.axis);
      const Vec3 on_circle =
          s.center + (out.norm() > 0.0 ? Vec3(out.normalized() * s.major_radius) : Vec3::Zero());
      s.convex = f.normal.dot(p - on_circle) > 0.0;
      return s;
    }
    default:
      return FreeformSurface{};
  }
}

// ---- faces that BRepMesh leaves without triangles ----
//
// Translators write faces BRepMesh_IncrementalMesh cannot mesh: pcurves lost, a surface that does
// not carry its edges, a wire out of order. One such face used to refuse the whole file; now it is
// retried, each fallback only when the one before failed: the face meshed again alone, coarser
// and finer and with a relative deflection; the face healed by ShapeFix_Face (missing pcurves
// added, wires ordered and oriented, a missing seam added) and meshed; the face triangulated
// flat from its boundary. What still fails is skipped, leaving a hole in the part's mesh.

// "a plane", "a B-spline surface", ... for the messages.
std::string surface_kind(const TopoDS_Face& face) {
  try {
    switch (BRepAdaptor_Surface(face, false).GetType()) {
      case GeomAbs_Plane: return "a plane";
      case GeomAbs_Cylinder: return "a cylinder";
      case GeomAbs_Cone: return "a cone";
      case GeomAbs_Sphere: return "a sphere";
      case GeomAbs_Torus: return "a torus";
      case GeomAbs_BezierSurface: return "a Bezier surface";
      case GeomAbs_BSplineSurface: return "a B-spline surface";
      case GeomAbs_SurfaceOfRevolution: return "a surface of revolution";
      case GeomAbs_SurfaceOfExtrusion: return "a surface of extrusion";
      case GeomAbs_OffsetSurface: return "an offset surface";
      default: return "a surface";
    }
  } catch (const Standard_Failure&) {
    return "a surface";
  }
}

bool has_triangles(const TopoDS_Face& face) {
  TopLoc_Location loc;
  const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(face, loc);
  return !tri.IsNull() && tri->NbTriangles() > 0;
}

// BRepMesh on the face alone; false when it leaves the face without triangles or throws.
bool mesh_face(const TopoDS_Face& face, double deflection, bool relative, double angular) {
  try {
    const BRepMesh_IncrementalMesh mesher(face, deflection, relative, angular, false);
    return has_triangles(face);
  } catch (const Standard_Failure&) {
    return false;
  }
}

// Triangles (indices into `loop`) that cover a simple polygon counter-clockwise, by ear clipping;
// nullopt when the polygon crosses itself or has no area. O(n²) for the simplicity check and
// O(n²) for the clipping (boundaries are a few hundred points).
std::optional<std::vector<std::array<int, 3>>> ear_clip(const std::vector<Vec2>& loop) {
  const std::size_t n = loop.size();
  if (n < 3 || !(signed_area(loop) > 0.0)) return std::nullopt;
  const auto orient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return cross2(b - a, c - a);
  };
  // Simple: no two edges that do not share a corner touch or cross.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 &a = loop[i], &b = loop[(i + 1) % n];
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // the closing edge shares loop[0]
      const Vec2 &c = loop[j], &d = loop[(j + 1) % n];
      const double o1 = orient(a, b, c), o2 = orient(a, b, d);
      const double o3 = orient(c, d, a), o4 = orient(c, d, b);
      if (((o1 > 0.0) != (o2 > 0.0) || o1 == 0.0 || o2 == 0.0) &&
          ((o3 > 0.0) != (o4 > 0.0) || o3 == 0.0 || o4 == 0.0)) {
        // Collinear edges only touch when their boxes overlap.
        const bool boxes = std::max(std::min(a.x(), b.x()), std::min(c.x(), d.x())) <=
                               std::min(std::max(a.x(), b.x()), std::max(c.x(), d.x())) &&
                           std::max(std::min(a.y(), b.y()), std::min(c.y(), d.y())) <=
                               std::min(std::max(a.y(), b.y()), std::max(c.y(), d.y()));
        if (boxes) return std::nullopt;
      }
    }
  }
  std::vector<int> rest(n);
  for (std::size_t i = 0; i < n; ++i) rest[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> out;
  while (rest.size() > 3) {
    const std::size_t m = rest.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      const int ia = rest[(i + m - 1) % m], ib = rest[i], ic = rest[(i + 1) % m];
      const Vec2 &a = loop[ia], &b = loop[ib], &c = loop[ic];
      if (orient(a, b, c) <= 0.0) continue;  // reflex or flat corner: no ear
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        const int k = rest[j];
        if (k == ia || k == ib || k == ic) continue;
        const Vec2& p = loop[k];
        empty = !(orient(a, b, p) >= 0.0 && orient(b, c, p) >= 0.0 && orient(c, a, p) >= 0.0);
      }
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) return std::nullopt;
  }
  out.push_back({rest[0], rest[1], rest[2]});
  return out;
}

// A face meshed flat from its boundary: world points and triangles counter-clockwise seen from
// outside, and how far the boundary lies from the plane it was triangulated in.
struct BoundaryMesh {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  double flatness = 0.0;
  PlanarSurface plane;  // the plane triangulated in, with the boundary as its one loop
};

// The face's one wire, its edges where the neighbouring faces' triangulations have them (so the
// weld closes the mesh), projected onto the plane through their centroid with the Newell normal
// of the loop (for a planar boundary, its plane; for a curved one, a best fit that keeps the
// loop's orientation) and ear-clipped there. The wire runs counter-clockwise about the face's
// outward normal (OpenCASCADE orients a face's edges so), so the Newell normal points outwards.
// The triangles are chords of the boundary: a face that bulges inside it is flattened, by at
// least `flatness` and at most the face's bulge. nullopt for a face with holes, or a boundary
// that bounds no region of its plane (a cylinder's side: two circles and a seam).
std::optional<BoundaryMesh> boundary_mesh(const TopoDS_Face& face, double deflection,
                                          double angular, double eps) {
  int wires = 0;
  for (TopExp_Explorer ex(face, TopAbs_WIRE); ex.More(); ex.Next()) ++wires;
  if (wires != 1) return std::nullopt;
  const TopoDS_Wire wire = TopoDS::Wire(TopExp_Explorer(face, TopAbs_WIRE).Current());
  BoundaryMesh m;
  try {
    // The explorer orders the edges by the pcurves where it can; without them it may stop
    // early (a cylinder's side gave one of its circles), and a loop of some edges is no
    // boundary, so every edge of the wire must be walked.
    int edges = 0, walked = 0;
    for (TopExp_Explorer ex(wire, TopAbs_EDGE); ex.More(); ex.Next()) ++edges;
    for (BRepTools_WireExplorer ex(wire, face); ex.More(); ex.Next()) {
      const TopoDS_Edge& edge = ex.Current();
      ++walked;
      if (BRep_Tool::Degenerated(edge)) continue;
      const std::vector<Vec3> pts =
          edge_points(edge, Handle(Poly_Triangulation)(), TopLoc_Location(), deflection, angular);
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {  // the last point starts the next edge
        if (m.points.empty() || (m.points.back() - pts[i]).norm() > eps) m.points.push_back(pts[i]);
      }
    }
    if (walked != edges) return std::nullopt;
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
  while (m.points.size() > 1 && (m.points.front() - m.points.back()).norm() <= eps) {
    m.points.pop_back();
  }
  if (m.points.size() < 3) return std::nullopt;
  Vec3 normal = Vec3::Zero(), centroid = Vec3::Zero();
  double perimeter = 0.0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Vec3& next = m.points[(i + 1) % m.points.size()];
    normal += m.points[i].cross(next);
    centroid += m.points[i];
    perimeter += (next - m.points[i]).norm();
  }
  centroid /= static_cast<double>(m.points.size());
  // Twice the enclosed area: a loop that goes out and back (a cylinder's two circles and its
  // seam) encloses next to nothing for its length.
  if (!(normal.norm() > 1e-9 * perimeter * perimeter)) return std::nullopt;
  normal.normalize();
  const Vec3 u = any_perpendicular(normal);
  const Vec3 v = normal.cross(u);
  std::vector<Vec2> loop;
  for (const Vec3& p : m.points) {
    loop.emplace_back(u.dot(p - centroid), v.dot(p - centroid));
    m.flatness = std::max(m.flatness, std::abs(normal.dot(p - centroid)));
  }
  std::optional<std::vector<std::array<int, 3>>> triangles = ear_clip(loop);
  if (!triangles) return std::nullopt;
  m.triangles = std::move(*triangles);
  m.plane.origin = centroid;
  m.plane.normal = normal;
  m.plane.u = u;
  m.plane.v = v;
  m.plane.loops = {std::move(loop)};
  return m;
}

// What became of a face BRepMesh left without triangles.
struct Recovery {
  enum class How { remeshed, healed, boundary, skipped } how = How::skipped;
  TopoDS_Face face;              // the face to classify: ShapeFix's result when healed
  std::string what;              // how, for the warning
  std::optional<BoundaryMesh> boundary;
};

Recovery recover_face(const TopoDS_Face& face, double deflection, double angular, double eps) {
  Recovery r;
  r.face = face;
  // Coarser first: it keeps the edges' discretization, which the neighbours share.
  for (const double factor : {4.0, 0.25}) {
    if (mesh_face(face, factor * deflection, false, angular)) {
      r.how = Recovery::How::remeshed;
      char d[64];
      std::snprintf(d, sizeof d, "%.3g", factor * deflection);
      r.what = std::string("meshed again with deflection ") + d;
      return r;
    }
  }
  if (mesh_face(face, 0.01, true, angular)) {
    r.how = Recovery::How::remeshed;
    r.what = "meshed again with a deflection relative to its edges";
    return r;
  }
  try {
    ShapeFix_Face fix(face);
    fix.Perform();
    const TopoDS_Face healed = fix.Face();
    if (!healed.IsNull() && mesh_face(healed, deflection, false, angular)) {
      r.how = Recovery::How::healed;
      r.face = healed;
      r.what = "healed with ShapeFix and meshed";
      return r;
    }
  } catch (const Standard_Failure&) {
  }
  r.boundary = boundary_mesh(face, deflection, angular, eps);
  if (r.boundary) {
    r.how = Recovery::How::boundary;
    char flat[64];
    std::snprintf(flat, sizeof flat, "%.3g", r.boundary->flatness);
    r.what = "meshed flat from its boundary (" + std::to_string(r.boundary->points.size()) +
             " points, within " + flat + " of their plane)";
  }
  return r;
}

// The exact unit outward normal of the face's surface at each node of its triangulation, in world
// coordinates (zero where the surface has none: a pole, a degenerate edge, no (u, v) nodes).
// Normals are evaluated at the nodes' (u, v); at a singular point the parameter is moved 1e-6,
// then 1e-4, then 1e-2 of the way towards the middle of the face's (u, v) box, where the normal
// is continuous. `flip` is the triangles' flip: a reversed face or a mirroring location.
std::vector<Vec3> node_normals(const TopoDS_Face& face, const Handle(Poly_Triangulation) & tri,
                               bool flip) {
  std::vector<Vec3> normals(static_cast<std::size_t>(tri->NbNodes()), Vec3::Zero());
  if (!tri->HasUVNodes()) return normals;
  const BRepAdaptor_Surface surf(face, false);
  double u0 = 0.0, u1 = 0.0, v0 = 0.0, v1 = 0.0;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
  // A normal is defined where |∂u × ∂v| is not negligible beside its size in the middle of the
  // face: at a pole one derivative vanishes up to round-off, and its direction is noise.
  double scale = 0.0;
  try {
    gp_Pnt p;
    gp_Vec du, dv;
    surf.D1(um, vm, p, du, dv);
    scale = du.Crossed(dv).Magnitude();
  } catch (const Standard_Failure&) {
    return normals;
  }
  if (!(scale > 0.0)) return normals;
  for (int i = 1; i <= tri->NbNodes(); ++i) {
    const gp_Pnt2d uv = tri->UVNode(i);
    for (const double w : {0.0, 1e-6, 1e-4, 1e-2}) {
      const double u = uv.X() + w * (um - uv.X()), v = uv.Y() + w * (vm - uv.Y());
      gp_Pnt p;
      gp_Vec du, dv;
      try {
        surf.D1(u, v, p, du, dv);
      } catch (const Standard_Failure&) {
        break;
      }
      const gp_Vec n = du.Crossed(dv);
      const double len = n.Magnitude();
      if (len > 1e-8 * scale) {
        normals[static_cast<std::size_t>(i - 1)] = to_vec(n) / len * (flip ? -1.0 : 1.0);
        break;
      }
    }
  }
  return normals;
}

}  // namespace

std::optional<Part> solid_to_part(const TopoDS_Shape& solid, const std::string& name,
                                  const std::string& source, const LoadOptions& options,
                                  std::vector<std::string>& warnings) {
  const std::string who = "part '" + name + "'";
  int face_count = 0;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) ++face_count;
  if (face_count == 0) {
    warnings.push_back(source + ": " + who + " is a solid without faces; skipped");
    return std::nullopt;
  }
  Bnd_Box bnd;
  BRepBndLib::AddOptimal(solid, bnd, false, false);
  const double diagonal = bnd.IsVoid() ? 0.0 : std::sqrt(bnd.SquareExtent());
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) {
    throw Error(source, who + ": the solid has no extent (empty or degenerate bounding box)");
  }
  const double deflection = options.relative_deflection * diagonal;
  const double eps = 1e-7 * diagonal;  // welding: far below any feature, far above round-off

  try {
    // Drop any triangulation stored with the shape so the mesh has the deflection we report.
    BRepTools::Clean(solid);
    const BRepMesh_IncrementalMesh mesher(solid, deflection, false, options.angular_deflection,
                                          false);
    if (!mesher.IsDone()) throw Error(source, who + ": meshing failed");
  } catch (const Standard_Failure& e) {
    throw Error(source, who + ": meshing failed (" + e.GetMessageString() + ")");
  }

  Part part;
  part.name = name;
  part.from_cad = true;
  part.mesh_deflection = deflection;
  const gp_Trsf placement = solid.Location().Transformation();
  const Mat3 rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
      std::array<double, 9>{placement.Value(1, 1), placement.Value(1, 2), placement.Value(1, 3),
                            placement.Value(2, 1), placement.Value(2, 2), placement.Value(2, 3),
                            placement.Value(3, 1), placement.Value(3, 2), placement.Value(3, 3)}
          .data());
  part.pose.rotation = rot;
  part.pose.translation = to_vec(placement.TranslationPart());

  TriangleMesh raw;
  std::vector<int> raw_face;  // face index of each raw triangle
  std::vector<Surface> surfaces;
  std::vector<Vec3> raw_normal;  // freeform faces: the exact normal at each raw vertex, else 0
  std::string recovered;  // "face 3 of 884 (a B-spline surface) healed ...; face 9 ..."
  int fi = 0;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next(), ++fi) {
    TopoDS_Face face = TopoDS::Face(ex.Current());
    TopLoc_Location loc;
    Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) {
      const std::string which = "face " + std::to_string(fi + 1) + " of " +
                                std::to_string(face_count) + " (" + surface_kind(face) + ")";
      const Recovery r = recover_face(face, deflection, options.angular_deflection, eps);
      if (r.how == Recovery::How::skipped) {
        warnings.push_back(source + ": " + who + ": " + which +
                           " could not be meshed; skipped — the part's mesh has a hole there");
        surfaces.push_back(FreeformSurface{});  // no triangles: dropped below
        continue;
      }
      recovered += (recovered.empty() ? "" : "; ") + which + " " + r.what;
      if (r.how == Recovery::How::boundary) {
        // Already in world coordinates and counter-clockwise seen from outside.
        const int base = static_cast<int>(raw.vertices.size());
        raw.vertices.insert(raw.vertices.end(), r.boundary->points.begin(),
                            r.boundary->points.end());
        for (const std::array<int, 3>& t : r.boundary->triangles) {
          raw.triangles.push_back({base + t[0], base + t[1], base + t[2]});
          raw_face.push_back(fi);
        }
        // The face's own surface where OpenCASCADE can still say what it is; else, for a flat
        // boundary, the plane it was triangulated in (so planar contacts are found on it).
        Surface s = FreeformSurface{};
        try {
          s = classify(face, tri, loc, deflection, options.angular_deflection, eps);
        } catch (const Standard_Failure&) {
        }
        if (std::holds_alternative<FreeformSurface>(s) && r.boundary->flatness <= eps) {
          s = r.boundary->plane;
        }
        surfaces.push_back(std::move(s));
        continue;
      }
      face = r.face;
      tri = BRep_Tool::Triangulation(face, loc);
    }
    const gp_Trsf tr = loc.Transformation();
    // Triangles are stored counter-clockwise about the surface's natural normal; a reversed face
    // (or a mirroring location) turns them round so that they are CCW seen from outside.
    const bool flip = (face.Orientation() == TopAbs_REVERSED) != tr.IsNegative();
    const int base = static_cast<int>(raw.vertices.size());
    for (int i = 1; i <= tri->NbNodes(); ++i) raw.vertices.push_back(to_vec(tri->Node(i).Transformed(tr)));
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int a = 0, b = 0, c = 0;
      tri->Triangle(i).Get(a, b, c);
      if (flip) std::swap(b, c);
      raw.triangles.push_back({base + a - 1, base + b - 1, base + c - 1});
      raw_face.push_back(fi);
    }
    surfaces.push_back(classify(face, tri, loc, deflection, options.angular_deflection, eps));
    raw_normal.resize(raw.vertices.size(), Vec3::Zero());
    if (std::holds_alternative<FreeformSurface>(surfaces.back())) {
      const std::vector<Vec3> normals = node_normals(face, tri, flip);
      std::copy(normals.begin(), normals.end(), raw_normal.begin() + base);
    }
  }
  raw_normal.resize(raw.vertices.size(), Vec3::Zero());
  if (!recovered.empty()) {
    warnings.push_back(source + ": " + who + ": BRepMesh left faces without triangles; " +
                       recovered);
  }

  part.mesh = weld(raw, eps);
  // weld keeps the surviving triangles in order (it only drops degenerate ones), so a merge walk
  // recovers each welded triangle's face.
  std::vector<AnalyticFace> faces(surfaces.size());
  for (std::size_t i = 0; i < surfaces.size(); ++i) faces[i].surface = surfaces[i];
  std::vector<std::map<int, Vec3>> exact_normals(surfaces.size());  // by welded vertex
  std::size_t j = 0;
  for (std::size_t t = 0; t < part.mesh.triangles.size(); ++t) {
    const auto same = [&](std::size_t r) {
      for (int k = 0; k < 3; ++k) {
        if ((raw.vertices[raw.triangles[r][k]] - part.mesh.vertices[part.mesh.triangles[t][k]])
                .norm() > 2.0 * eps) {
          return false;
        }
      }
      return true;
    };
    while (j < raw.triangles.size() && !same(j)) ++j;
    if (j == raw.triangles.size()) {
      throw Error(source, who + ": internal error: welded triangle " + std::to_string(t) +
                              " has no source face");
    }
    faces[raw_face[j]].triangles.push_back(static_cast<int>(t));
    if (std::holds_alternative<FreeformSurface>(faces[raw_face[j]].surface)) {
      for (int k = 0; k < 3; ++k) {
        const Vec3& n = raw_normal[static_cast<std::size_t>(raw.triangles[j][k])];
        if (!n.isZero()) exact_normals[raw_face[j]].emplace(part.mesh.triangles[t][k], n);
      }
    }
    ++j;
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    auto* freeform = std::get_if<FreeformSurface>(&faces[i].surface);
    if (freeform == nullptr) continue;
    for (const auto& [v, n] : exact_normals[i]) {
      freeform->vertices.push_back(v);
      freeform->normals.push_back(n);
    }
  }
  // A face whose triangles all collapsed (a sliver) carries no area; drop it.
  for (AnalyticFace& f : faces) {
    if (!f.triangles.empty()) part.faces.push_back(std::move(f));
  }
  validate_mesh_part(part, source, warnings);
  return part;
}

void silence_opencascade() {
  static const bool done = [] {
    Message::DefaultMessenger()->ChangePrinters().Clear();
    return true;
  }();
  (void)done;
}

std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape, const std::string& source,
                                    const std::string& what) {
  std::vector<TopoDS_Shape> solids;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) solids.push_back(ex.Current());
  if (!solids.empty()) return solids;

  int faces = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) ++faces;
  if (faces == 0) return solids;

  // A surface model: sew the faces into shells, then each closed shell bounds a solid. The sewing
  // tolerance is relative to the model size, as CAD exporters leave gaps of that order.
  Bnd_Box bnd;
  BRepBndLib::Add(shape, bnd);
  const double diagonal = bnd.IsVoid() ? 1.0 : std::sqrt(bnd.SquareExtent());
  const std::string fail = what + " surface model could not be sewn into a closed solid: ";
  try {
    BRepBuilderAPI_Sewing sewing(std::max(1e-6, 1e-5 * diagonal));
    for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) sewing.Add(ex.Current());
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    if (sewing.NbFreeEdges() > 0) {
      throw Error(source, fail + std::to_string(sewing.NbFreeEdges()) + " free edges remain among " +
                              std::to_string(faces) + " faces");
    }
    int free_faces = 0;
    for (TopExp_Explorer ex(sewn, TopAbs_FACE, TopAbs_SHELL); ex.More(); ex.Next()) ++free_faces;
    if (free_faces > 0) {
      throw Error(source, fail + std::to_string(free_faces) + " faces could not be joined to a shell");
    }
    for (TopExp_Explorer ex(sewn, TopAbs_SHELL); ex.More(); ex.Next()) {
      const TopoDS_Shell& shell = TopoDS::Shell(ex.Current());
      if (!BRep_Tool::IsClosed(shell)) throw Error(source, fail + "a sewn shell is open");
      BRepBuilderAPI_MakeSolid make(shell);
      if (!make.IsDone()) throw Error(source, fail + "no solid could be made from a closed shell");
      TopoDS_Solid solid = make.Solid();
      // Sewn shells come in either orientation; turn each so that its volume is positive.
      if (!BRepLib::OrientClosedSolid(solid)) {
        throw Error(source, fail + "a sewn shell does not bound a volume");
      }
      solids.push_back(solid);
    }
  } catch (const Standard_Failure& e) {
    throw Error(source, fail + e.GetMessageString());
  }
  if (solids.empty()) throw Error(source, fail + "no shell was formed");
  return solids;
}

}  // namespace grasp::detail
