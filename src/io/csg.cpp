// CSG trees → OpenCASCADE solids (thesis App. A.1: parts described in constructive solid geometry).
#include "grasp/geom/polygon2.h"
#include "io/detail/csg.h"

#include <BRepAlgoAPI_Common.hxx>
#include <gp_Pln.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "grasp/model/error.h"

namespace grasp::detail {
namespace {

[[noreturn]] void fail(const CsgContext& ctx, const CsgNode& node, const std::string& what) {
  throw Error(ctx.file, "part '" + ctx.part + "': " + what + " at " + node.where);
}

std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

void require_positive(const CsgContext& ctx, const CsgNode& node, const char* field, double x) {
  if (!(x > 0.0) || !std::isfinite(x)) {
    throw Error(ctx.file, "part '" + ctx.part + "': " + field + " must be a positive number, got " +
                              num(x) + " at " + node.where + "/" + field);
  }
}


// A closed polygonal wire in the z = 0 plane, counter-clockwise when `ccw`.
TopoDS_Wire polygon_wire(Polygon2 poly, bool ccw, const Vec2& shift, double z) {
  if ((signed_area(poly) > 0.0) != ccw) std::reverse(poly.begin(), poly.end());
  BRepBuilderAPI_MakePolygon make;
  for (const Vec2& p : poly) make.Add(gp_Pnt(p.x() - shift.x(), p.y() - shift.y(), z));
  make.Close();
  return make.Wire();
}

TopoDS_Shape extrusion(const CsgNode& node, const CsgContext& ctx) {
  require_positive(ctx, node, "height", node.height);
  const auto check_loop = [&](const Polygon2& poly, const std::string& field) {
    if (poly.size() < 3) fail(ctx, node, field + " needs at least 3 points");
    if (!(std::abs(signed_area(poly)) > 0.0)) fail(ctx, node, field + " encloses no area");
  };
  check_loop(node.points, "points");
  for (std::size_t i = 0; i < node.holes.size(); ++i) {
    check_loop(node.holes[i], "holes/" + std::to_string(i));
  }
  Vec2 shift = Vec2::Zero();
  double z = 0.0;
  if (node.center) {
    Vec2 lo = node.points.front(), hi = node.points.front();
    for (const Vec2& p : node.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    shift = 0.5 * (lo + hi);
    z = -0.5 * node.height;
  }
  // The outer wire counter-clockwise and holes clockwise about +z: the orientation a face on the
  // plane z = 0 with normal +z expects.
  BRepBuilderAPI_MakeFace make(gp_Pln(gp_Pnt(0, 0, z), gp::DZ()),
                               polygon_wire(node.points, true, shift, z), true);
  for (const Polygon2& hole : node.holes) make.Add(polygon_wire(hole, false, shift, z));
  if (!make.IsDone()) fail(ctx, node, "the extrusion's polygon is not a valid face");
  BRepPrimAPI_MakePrism prism(make.Face(), gp_Vec(0, 0, node.height));
  if (!prism.IsDone()) fail(ctx, node, "the extrusion failed");
  return prism.Shape();
}

// A closed profile in the (radius, z) half-plane turned about the z axis: shafts, rings, races.
TopoDS_Shape revolve(const CsgNode& node, const CsgContext& ctx) {
  if (node.points.size() < 3) fail(ctx, node, "points needs at least 3 points");
  if (!(std::abs(signed_area(node.points)) > 0.0)) fail(ctx, node, "points encloses no area");
  for (std::size_t i = 0; i < node.points.size(); ++i) {
    if (node.points[i].x() < 0.0) {
      throw Error(ctx.file, "part '" + ctx.part + "': a revolve profile lies in the half-plane " +
                                "radius >= 0, got radius " + num(node.points[i].x()) + " at " +
                                node.where + "/points/" + std::to_string(i));
    }
  }
  if (!(node.angle > 0.0 && node.angle <= 360.0))
    fail(ctx, node, "angle must be in (0, 360] degrees, got " + num(node.angle));
  // The profile in the xz plane (x = radius), counter-clockwise seen from -y so that the face's
  // normal is -y: any orientation makes a valid face; MakeRevol sweeps it either way.
  BRepBuilderAPI_MakePolygon wire;
  for (const Vec2& p : node.points) wire.Add(gp_Pnt(p.x(), 0.0, p.y()));
  wire.Close();
  BRepBuilderAPI_MakeFace face(wire.Wire(), true);
  if (!face.IsDone()) fail(ctx, node, "the revolve's profile is not a valid face");
  BRepPrimAPI_MakeRevol make(face.Face(), gp_Ax1(gp::Origin(), gp::DZ()),
                             node.angle * std::numbers::pi / 180.0, true);
  if (!make.IsDone()) fail(ctx, node, "the revolve failed");
  return make.Shape();
}

TopoDS_Shape primitive(const CsgNode& node, const CsgContext& ctx) {
  switch (node.kind) {
    case CsgKind::box: {
      for (int k = 0; k < 3; ++k) {
        if (!(node.size[k] > 0.0) || !std::isfinite(node.size[k])) {
          throw Error(ctx.file, "part '" + ctx.part + "': box size must be positive, got " +
                                    num(node.size[k]) + " at " + node.where + "/size/" +
                                    std::to_string(k));
        }
      }
      const Vec3 c = node.center ? Vec3(-0.5 * node.size) : Vec3::Zero();
      return BRepPrimAPI_MakeBox(gp_Pnt(c.x(), c.y(), c.z()), node.size.x(), node.size.y(),
                                 node.size.z())
          .Shape();
    }
    case CsgKind::cylinder: {
      require_positive(ctx, node, "radius", node.radius);
      require_positive(ctx, node, "height", node.height);
      const double z = node.center ? -0.5 * node.height : 0.0;
      return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, z), gp::DZ()), node.radius, node.height)
          .Shape();
    }
    case CsgKind::cone: {
      require_positive(ctx, node, "height", node.height);
      for (const auto& [field, r] : {std::pair{"radius1", node.radius1}, {"radius2", node.radius2}}) {
        if (!(r >= 0.0) || !std::isfinite(r)) {
          throw Error(ctx.file, "part '" + ctx.part + "': " + field +
                                    " must be a non-negative number, got " + num(r) + " at " +
                                    node.where + "/" + field);
        }
      }
      if (node.radius1 == node.radius2) {
        fail(ctx, node, "a cone needs radius1 != radius2 (equal radii make a cylinder)");
      }
      const double z = node.center ? -0.5 * node.height : 0.0;
      return BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, z), gp::DZ()), node.radius1, node.radius2,
                                  node.height)
          .Shape();
    }
    case CsgKind::sphere:
      require_positive(ctx, node, "radius", node.radius);
      return BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), node.radius).Shape();
    case CsgKind::torus:
      require_positive(ctx, node, "major_radius", node.major_radius);
      require_positive(ctx, node, "minor_radius", node.minor_radius);
      if (node.minor_radius >= node.major_radius)
        fail(ctx, node, "a torus needs minor_radius < major_radius (the tube would cross the axis)");
      // The tube's seam circle (v = v₀) on its top (z = +minor_radius) rather than OCCT's default
      // outer equator: a groove cut into a bore keeps its bottom there, and a Boolean across the
      // seam fails (a seam vertex without a point).
      return BRepPrimAPI_MakeTorus(gp_Ax2(gp::Origin(), gp::DZ()), node.major_radius,
                                   node.minor_radius, -1.5 * std::numbers::pi,
                                   0.5 * std::numbers::pi)
          .Shape();
    case CsgKind::extrusion:
      return extrusion(node, ctx);
    case CsgKind::revolve:
      return revolve(node, ctx);
    default:
      fail(ctx, node, "internal error: not a primitive");
  }
}

int count_solids(const TopoDS_Shape& s) {
  int n = 0;
  for (TopExp_Explorer ex(s, TopAbs_SOLID); ex.More(); ex.Next()) ++n;
  return n;
}

const char* boolean_name(CsgKind k) {
  switch (k) {
    case CsgKind::union_of: return "union";
    case CsgKind::difference: return "difference";
    default: return "intersection";
  }
}

TopoDS_Shape boolean(const CsgNode& node, const CsgContext& ctx) {
  if (node.children.empty()) fail(ctx, node, std::string(boolean_name(node.kind)) + " of no shapes");
  std::vector<TopoDS_Shape> shapes;
  for (const CsgNode& child : node.children) shapes.push_back(build_csg(child, ctx));
  if (shapes.size() == 1) return shapes.front();

  const auto run = [&](BRepAlgoAPI_BooleanOperation& op, const TopTools_ListOfShape& args,
                       const TopTools_ListOfShape& tools) {
    op.SetArguments(args);
    op.SetTools(tools);
    op.SetRunParallel(false);  // deterministic
    op.Build();
    if (!op.IsDone() || op.HasErrors()) {
      fail(ctx, node, std::string("Boolean ") + boolean_name(node.kind) + " failed");
    }
    return op.Shape();
  };
  TopoDS_Shape result;
  if (node.kind == CsgKind::intersection) {
    // Common is binary in meaning (each tool intersected with the arguments), so fold it.
    result = shapes.front();
    for (std::size_t i = 1; i < shapes.size(); ++i) {
      TopTools_ListOfShape args, tools;
      args.Append(result);
      tools.Append(shapes[i]);
      BRepAlgoAPI_Common op;
      result = run(op, args, tools);
    }
  } else {
    TopTools_ListOfShape args, tools;
    args.Append(shapes.front());
    for (std::size_t i = 1; i < shapes.size(); ++i) tools.Append(shapes[i]);
    if (node.kind == CsgKind::union_of) {
      BRepAlgoAPI_Fuse op;
      result = run(op, args, tools);
    } else {
      BRepAlgoAPI_Cut op;
      result = run(op, args, tools);
    }
  }
  if (count_solids(result) == 0) {
    fail(ctx, node, std::string("Boolean ") + boolean_name(node.kind) + " yields no solid");
  }
  // Booleans split faces along the tools' traces; merging faces on one surface restores the
  // faces a designer sees (one face per planar side of a box minus a cylinder).
  ShapeUpgrade_UnifySameDomain unify(result, true, true, false);
  unify.Build();
  return unify.Shape();
}

}  // namespace

TopLoc_Location pose_location(const Pose& pose) {
  if (pose.is_identity()) return {};
  const Mat3& r = pose.rotation;
  const Vec3& t = pose.translation;
  gp_Trsf trsf;
  trsf.SetValues(r(0, 0), r(0, 1), r(0, 2), t.x(), r(1, 0), r(1, 1), r(1, 2), t.y(), r(2, 0),
                 r(2, 1), r(2, 2), t.z());
  return TopLoc_Location(trsf);
}

TopoDS_Shape place_shape(const TopoDS_Shape& shape, const Pose& pose) {
  if (pose.is_identity()) return shape;
  return shape.Moved(pose_location(pose));
}

TopoDS_Shape build_csg(const CsgNode& node, const CsgContext& ctx) {
  TopoDS_Shape shape;
  try {
    const bool is_boolean = node.kind == CsgKind::union_of || node.kind == CsgKind::difference ||
                            node.kind == CsgKind::intersection;
    shape = is_boolean ? boolean(node, ctx) : primitive(node, ctx);
  } catch (const Standard_Failure& e) {
    fail(ctx, node, std::string("OpenCASCADE failed: ") + e.GetMessageString());
  }
  try {
    return place_shape(shape, node.placement);
  } catch (const Standard_Failure& e) {
    fail(ctx, node, std::string("invalid placement: ") + e.GetMessageString());
  }
}

}  // namespace grasp::detail
