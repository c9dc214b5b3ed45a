// The one translation unit that instantiates CGAL's arrangement of geodesic arcs on the sphere
// with the exact kernel (about two minutes and a gigabyte to compile: keep it alone, behind
// detail/sphere_arrangement.h). docs/extended.md describes the method.
//
// Regions. A cone region is the interior of the cone spanned by its generators, which all lie in
// the open hemisphere about its axis (checked exactly). Its boundary is the spherical convex hull
// of the generators: the planar hull of their central projections on the plane axis·x = 1,
// counter-clockwise seen from outside, so that region lies to the left of every boundary arc g_k
// → g_{k+1}, i.e. on the side where (g_k × g_{k+1})·d > 0. A hemisphere {normal·d < 0} is one
// full circle with inner normal −normal. Each boundary arc is inserted as a curve carrying its
// boundary id; overlapping arcs of different regions merge into one edge carrying both ids
// (consolidated curve data), and arcs are split where they cross.
//
// Orientation. CGAL's x-monotone geodesic arc runs counter-clockwise about its normal() from its
// source to its target, and a halfedge's face lies to its left; so the face of a halfedge that
// runs along its curve is on the side where normal·d > 0, the twin's face on the other side.
// Whether the face of a halfedge lies inside a region bounded on its edge is then the sign of
// (the region's inner normal)·(the halfedge's left normal): exact.
// CGAL here runs single-threaded (a mutex serialises every use, cgal_mutex below): with its thread
// support every exact evaluation of a lazy number went through std::call_once and a futex system
// call, two fifths of the run time.
#define CGAL_HAS_NO_THREADS 1

#include "extended/detail/sphere_arrangement.h"

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_geodesic_arc_on_sphere_traits_2.h>
#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_spherical_topology_traits_2.h>
#include <CGAL/Arrangement_on_surface_2.h>
#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>

#include "grasp/model/error.h"

namespace grasp::detail {
namespace {

// CGAL's lazy numbers share static objects, without thread support unguarded: one arrangement at
// a time in the process (construction, walks, queries, destruction).
// Recursive: a walk's visitor may ask contains().
std::recursive_mutex& cgal_mutex() {
  static std::recursive_mutex m;
  return m;
}

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Vector = K::Vector_3;
using Geo = CGAL::Arr_geodesic_arc_on_sphere_traits_2<K>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<Geo, int>;
// Marks: vertex and face visited, halfedge's edge visited (on both halfedges).
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;
using Topology = CGAL::Arr_spherical_topology_traits_2<Traits, Dcel>;
using Arrangement = CGAL::Arrangement_on_surface_2<Traits, Topology>;
using Halfedge = Arrangement::Halfedge_handle;
using Face = Arrangement::Face_handle;
using VertexH = Arrangement::Vertex_handle;

// The arrangement lives in a rotated frame: CGAL's sphere has its poles at ±z and its
// identification meridian in the xz-plane, where its code takes special paths (and where its
// batched point location fails), and the directions users care about (axes, faces of boxes) lie
// exactly there. The rotation is the integer matrix of the quaternion (2, 1, 3, 5), 39 times a
// rotation: exact on doubles, and it keeps every sign of a dot or cross product.
constexpr int kRot[3][3] = {
    {2 * 2 + 1 * 1 - 3 * 3 - 5 * 5, 2 * (1 * 3 - 2 * 5), 2 * (1 * 5 + 2 * 3)},
    {2 * (1 * 3 + 2 * 5), 2 * 2 - 1 * 1 + 3 * 3 - 5 * 5, 2 * (3 * 5 - 2 * 1)},
    {2 * (1 * 5 - 2 * 3), 2 * (3 * 5 + 2 * 1), 2 * 2 - 1 * 1 - 3 * 3 + 5 * 5}};

Vec3 rotate(const Vec3& v) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = kRot[i][0] * v.x() + kRot[i][1] * v.y() + kRot[i][2] * v.z();
  return r;
}

// A double vector in the rotated frame, exactly.
Vector exact(const Vec3& v) {
  const Vector x(v.x(), v.y(), v.z());
  return Vector(kRot[0][0] * x.x() + kRot[0][1] * x.y() + kRot[0][2] * x.z(),
                kRot[1][0] * x.x() + kRot[1][1] * x.y() + kRot[1][2] * x.z(),
                kRot[2][0] * x.x() + kRot[2][1] * x.y() + kRot[2][2] * x.z());
}

// a + b exactly in doubles, or nothing (Knuth's two-sum: the rounding error must be zero).
bool exact_sum(double a, double b, double& s) {
  s = a + b;
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb) == 0.0 && std::isfinite(s);
}

// The rotated difference M·(h − t) when every step of it is exact in doubles (the extended NDBG
// snaps piece vertices to a grid for this: docs/extended.md), as a vector of exact leaves; else
// the lazy exact construction. Leaves keep the predicates' exact fallbacks short.
Vector exact_difference(const Vec3& h, const Vec3& t) {
  double d[3], r[3];
  bool ok = true;
  for (int i = 0; i < 3 && ok; ++i) ok = exact_sum(h[i], -t[i], d[i]);
  for (int i = 0; i < 3 && ok; ++i) {
    double acc = 0.0;
    for (int j = 0; j < 3 && ok; ++j) {
      const double p = kRot[i][j] * d[j];
      ok = std::fma(static_cast<double>(kRot[i][j]), d[j], -p) == 0.0 && exact_sum(acc, p, acc);
    }
    r[i] = acc;
  }
  if (ok) return Vector(r[0], r[1], r[2]);
  return exact(h) - exact(t);
}

// A vector of the rotated frame back in the model's, as a unit double vector.
Vec3 unit_double(const Vector& v) {
  const Vec3 d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  Vec3 back;
  for (int i = 0; i < 3; ++i)
    back[i] = kRot[0][i] * d.x() + kRot[1][i] * d.y() + kRot[2][i] * d.z();
  const double n = back.norm();
  return n > 0 ? Vec3(back / n) : Vec3(Vec3::UnitZ());
}

struct Boundary {
  int region = -1;
  Vector inner;  // the region lies where inner·d > 0
};

struct Region {
  SphereRegion::Kind kind = SphereRegion::Kind::cone;
  int arc = -1;
  std::vector<int> boundaries;  // empty for a whole region or a flat cone
  bool flat = false;
};

}  // namespace

struct SphereArrangement::Impl {
  Traits traits;
  Arrangement arr{&traits};
  std::vector<Region> regions;
  std::vector<Boundary> boundaries;
  std::vector<int> wholes;  // arcs of whole regions, one entry each
  SphereStats stats;

  void add_region(const SphereRegion& in, std::vector<Traits::Curve_2>& curves);
  [[nodiscard]] bool contains_exact(int r, const Vector& d) const {
    const Region& region = regions[static_cast<std::size_t>(r)];
    if (region.kind == SphereRegion::Kind::whole) return true;
    if (region.flat) return false;
    for (const int b : region.boundaries)
      if (CGAL::sign(boundaries[static_cast<std::size_t>(b)].inner * d) != CGAL::POSITIVE)
        return false;
    return true;
  }

  // The normal of h's circle on the side of h's face.
  [[nodiscard]] static Vector left_normal(Halfedge h) {
    const auto& c = h->curve();
    const Vector n = c.normal().vector();
    const bool along = (h->direction() == CGAL::ARR_LEFT_TO_RIGHT) == c.is_directed_right();
    return along ? n : -n;
  }
  // A point of h's open edge.
  [[nodiscard]] static Vector inner_point(Halfedge h) {
    const Vector s = h->source()->point().vector();
    const Vector t = h->target()->point().vector();
    const Vector n = left_normal(h);
    // The edge runs counter-clockwise about n from source to target, through at most half the
    // circle: shorter than half, s + t lies on it; exactly half, n × s does.
    if (CGAL::sign(CGAL::cross_product(s, t) * n) == CGAL::POSITIVE) return s + t;
    return CGAL::cross_product(n, s);
  }
  [[nodiscard]] bool inside_left(int b, const Vector& left) const {
    return CGAL::sign(boundaries[static_cast<std::size_t>(b)].inner * left) == CGAL::POSITIVE;
  }
  // Crossing from h's face to its twin's: the regions bounded on h's edge that hold h's face are
  // left, the others entered.
  void cross(Halfedge h, BlockingGraph& g) {
    const Vector left = left_normal(h);
    for (const int b : h->curve().data()) {
      const int arc =
          regions[static_cast<std::size_t>(boundaries[static_cast<std::size_t>(b)].region)].arc;
      g.add(arc, inside_left(b, left) ? -1 : +1);
      ++stats.crossings;
    }
  }
};

void SphereArrangement::Impl::add_region(const SphereRegion& in,
                                         std::vector<Traits::Curve_2>& curves) {
  const int r = static_cast<int>(regions.size());
  Region region;
  region.kind = in.kind;
  region.arc = in.arc;
  auto ctr_point = traits.construct_point_2_object();
  auto ctr_curve = traits.construct_curve_2_object();
  auto add_boundary = [&](const Vector& inner) {
    const int b = static_cast<int>(boundaries.size());
    boundaries.push_back({r, inner});
    region.boundaries.push_back(b);
    return b;
  };
  if (in.kind == SphereRegion::Kind::half) {
    const Vector inner = -exact(in.normal);
    if (inner == CGAL::NULL_VECTOR) throw Error("extended NDBG: a hemisphere with a zero normal");
    const int b = add_boundary(inner);
    curves.emplace_back(ctr_curve(K::Direction_3(inner)), b);
    ++stats.halves;
  } else if (in.kind == SphereRegion::Kind::cone) {
    const std::size_t n = in.heads.size();
    if (n == 0 || in.tails.size() != n) throw Error("extended NDBG: a cone without generators");
    std::vector<Vector> gen;
    gen.reserve(n);
    // Any direction that certifies the cone will do: the rounded rotation of the given axis,
    // checked exactly below, keeps the chart's arithmetic on leaves.
    const Vec3 axis_d = rotate(in.axis);
    const Vector axis(axis_d.x(), axis_d.y(), axis_d.z());
    bool pointed = true;
    for (std::size_t k = 0; k < n; ++k) {
      gen.push_back(exact_difference(in.heads[k], in.tails[k]));
      if (CGAL::sign(gen.back() * axis) != CGAL::POSITIVE) pointed = false;
    }
    if (!pointed) {
      region.kind = SphereRegion::Kind::whole;
    } else {
      // The chart: the plane axis·x = 1 with the basis u = axis × e, v = axis × u (u × v along
      // +axis, so counter-clockwise in (u, v) is counter-clockwise seen from outside).
      const Vec3 a = axis_d.cwiseAbs();
      const Vector e = a.x() <= a.y() && a.x() <= a.z() ? Vector(1, 0, 0)
                       : a.y() <= a.z()                 ? Vector(0, 1, 0)
                                                        : Vector(0, 0, 1);
      const Vector u = CGAL::cross_product(axis, e);
      const Vector v = CGAL::cross_product(axis, u);
      std::vector<K::Point_2> chart;
      chart.reserve(n);
      for (const Vector& g : gen) {
        const K::FT w = g * axis;
        chart.emplace_back((g * u) / w, (g * v) / w);
      }
      std::vector<std::size_t> index(n), hull;
      std::iota(index.begin(), index.end(), std::size_t{0});
      using Adapter =
          CGAL::Convex_hull_traits_adapter_2<K, CGAL::Pointer_property_map<K::Point_2>::type>;
      CGAL::convex_hull_2(index.begin(), index.end(), std::back_inserter(hull),
                          Adapter(CGAL::make_property_map(chart)));
      if (hull.size() < 3) {
        region.flat = true;
        ++stats.flat;
      } else {
        for (std::size_t k = 0; k < hull.size(); ++k) {
          const Vector& g0 = gen[hull[k]];
          const Vector& g1 = gen[hull[(k + 1) % hull.size()]];
          const int b = add_boundary(CGAL::cross_product(g0, g1));
          curves.emplace_back(
              ctr_curve(ctr_point(K::Direction_3(g0)), ctr_point(K::Direction_3(g1))), b);
        }
      }
      ++stats.cones;
    }
  }
  if (region.kind == SphereRegion::Kind::whole) {
    wholes.push_back(in.arc);
    ++stats.wholes;
  }
  regions.push_back(std::move(region));
}

SphereArrangement::SphereArrangement(const std::vector<SphereRegion>& regions) {
  const std::lock_guard<std::recursive_mutex> lock(cgal_mutex());
  impl_ = std::make_unique<Impl>();
  std::vector<Traits::Curve_2> curves;
  impl_->regions.reserve(regions.size());
  for (const SphereRegion& r : regions) {
    if (r.arc < 0) throw Error("extended NDBG: a region without an arc");
    impl_->add_region(r, curves);
  }
  impl_->stats.regions = static_cast<std::int64_t>(regions.size());
  impl_->stats.boundary_arcs = static_cast<std::int64_t>(curves.size());
  CGAL::insert(impl_->arr, curves.begin(), curves.end());
  impl_->stats.vertices = static_cast<std::int64_t>(impl_->arr.number_of_vertices());
  impl_->stats.edges = static_cast<std::int64_t>(impl_->arr.number_of_edges());
  impl_->stats.faces = static_cast<std::int64_t>(impl_->arr.number_of_faces());
}

SphereArrangement::~SphereArrangement() {
  const std::lock_guard<std::recursive_mutex> lock(cgal_mutex());
  impl_.reset();
}

const SphereStats& SphereArrangement::stats() const { return impl_->stats; }

bool SphereArrangement::contains(int region, const Vec3& d) const {
  const std::lock_guard<std::recursive_mutex> lock(cgal_mutex());
  return impl_->contains_exact(region, exact(d));
}

namespace {
using Visit = std::function<bool(const SphereCell&, const void* key, const BlockingGraph&)>;
const void* edge_key(Halfedge h) {
  const void* a = &*h;
  const void* b = &*h->twin();
  return std::min(a, b);
}
}  // namespace

bool SphereArrangement::traverse(
    BlockingGraph& g, const std::function<bool(const SphereCell&, const BlockingGraph&)>& visit) {
  const std::lock_guard<std::recursive_mutex> lock(cgal_mutex());
  return walk(g, [&](const SphereCell& cell, const void*, const BlockingGraph& dbg) {
    return visit(cell, dbg);
  });
}

bool SphereArrangement::walk(BlockingGraph& g, const Visit& visit) {
  Impl& m = *impl_;
  for (const int arc : m.wholes) g.add(arc, +1);
  auto undo_wholes = [&] {
    for (const int arc : m.wholes) g.add(arc, -1);
  };
  if (m.arr.number_of_edges() == 0) {
    // No boundary: one face, the whole sphere (flat and whole regions only).
    SphereCell cell;
    const bool go_on = visit(cell, nullptr, g);
    undo_wholes();
    return go_on;
  }
  for (auto v = m.arr.vertices_begin(); v != m.arr.vertices_end(); ++v) v->set_data(0);
  for (auto h = m.arr.halfedges_begin(); h != m.arr.halfedges_end(); ++h) h->set_data(0);
  for (auto f = m.arr.faces_begin(); f != m.arr.faces_end(); ++f) f->set_data(0);

  // The DBG of the first edge's inner point by testing every region, then of its left face.
  const Halfedge h0 = m.arr.edges_begin();
  {
    const Vector p = Impl::inner_point(h0);
    for (std::size_t r = 0; r < m.regions.size(); ++r) {
      const Region& region = m.regions[r];
      if (region.kind == SphereRegion::Kind::whole || region.flat) continue;
      if (m.contains_exact(static_cast<int>(r), p)) g.add(region.arc, +1);
    }
    const Vector left = Impl::left_normal(h0);
    for (const int b : h0->curve().data())
      if (m.inside_left(b, left))
        g.add(m.regions[static_cast<std::size_t>(m.boundaries[static_cast<std::size_t>(b)].region)]
                  .arc,
              +1);
  }

  auto region_arc = [&](int b) {
    return m.regions[static_cast<std::size_t>(m.boundaries[static_cast<std::size_t>(b)].region)]
        .arc;
  };
  // Cells next to face f (g holds its DBG): h's edge, then h's target vertex.
  auto visit_edge_and_vertex = [&](Halfedge h) -> bool {
    if (h->data() != 0) return true;
    h->set_data(1);
    h->twin()->set_data(1);
    const Vector left = Impl::left_normal(h);
    std::vector<int> bounded;  // arcs of the regions bounded here that hold f
    for (const int b : h->curve().data())
      if (m.inside_left(b, left)) bounded.push_back(region_arc(b));
    for (const int arc : bounded) g.add(arc, -1);
    const Vector p = Impl::inner_point(h);
    SphereCell edge;
    edge.kind = SphereCellKind::edge;
    edge.direction = unit_double(p);
    edge.from = unit_double(h->source()->point().vector());
    edge.to = unit_double(h->target()->point().vector());
    edge.normal = unit_double(left);
    edge.id = reinterpret_cast<std::uintptr_t>(edge_key(h));
    edge.left = reinterpret_cast<std::uintptr_t>(&*h->face());
    edge.right = reinterpret_cast<std::uintptr_t>(&*h->twin()->face());
    edge.from_id = reinterpret_cast<std::uintptr_t>(&*h->source());
    edge.to_id = reinterpret_cast<std::uintptr_t>(&*h->target());
    bool go_on = visit(edge, edge_key(h), g);
    // The vertices: the regions whose boundary passes through v and that hold the edge are not
    // there (open regions); the others hold v exactly when they hold the edge.
    for (const VertexH v : {h->source(), h->target()}) {
      if (!go_on || v->data() != 0) continue;
      v->set_data(1);
      std::vector<int> through;
      auto c = v->incident_halfedges(), first = c;
      do {
        for (const int b : c->curve().data())
          through.push_back(m.boundaries[static_cast<std::size_t>(b)].region);
      } while (++c != first);
      std::sort(through.begin(), through.end());
      through.erase(std::unique(through.begin(), through.end()), through.end());
      std::vector<int> on_edge;
      for (const int b : h->curve().data())
        on_edge.push_back(m.boundaries[static_cast<std::size_t>(b)].region);
      std::vector<int> removed;
      for (const int r : through) {
        if (std::find(on_edge.begin(), on_edge.end(), r) != on_edge.end()) continue;
        if (m.contains_exact(r, p)) removed.push_back(m.regions[static_cast<std::size_t>(r)].arc);
      }
      for (const int arc : removed) g.add(arc, -1);
      SphereCell vertex;
      vertex.kind = SphereCellKind::vertex;
      vertex.id = reinterpret_cast<std::uintptr_t>(&*v);
      vertex.direction = unit_double(v->point().vector());
      go_on = visit(vertex, &*v, g);
      for (const int arc : removed) g.add(arc, +1);
    }
    for (const int arc : bounded) g.add(arc, +1);
    return go_on;
  };
  auto face_halfedges = [](Face f) {
    std::vector<Halfedge> hs;
    for (auto ccb = f->outer_ccbs_begin(); ccb != f->outer_ccbs_end(); ++ccb) {
      auto c = *ccb, first = c;
      do hs.push_back(c);
      while (++c != first);
    }
    for (auto ccb = f->inner_ccbs_begin(); ccb != f->inner_ccbs_end(); ++ccb) {
      auto c = *ccb, first = c;
      do hs.push_back(c);
      while (++c != first);
    }
    return hs;
  };
  auto visit_face = [&](Halfedge by) -> bool {
    // `by`: a halfedge of the face (its face is on by's left).
    by->face()->set_data(1);
    SphereCell face;
    face.kind = SphereCellKind::face;
    face.id = reinterpret_cast<std::uintptr_t>(&*by->face());
    face.edge_point = unit_double(Impl::inner_point(by));
    face.inward = unit_double(Impl::left_normal(by));
    face.direction = (face.edge_point + 1e-3 * face.inward).normalized();
    if (boundaries_) {
      const Face f = by->face();
      auto add_ccb = [&](Arrangement::Ccb_halfedge_circulator c) {
        std::vector<Vec3> cycle;
        const auto first = c;
        do cycle.push_back(unit_double(c->source()->point().vector()));
        while (++c != first);
        face.boundary.push_back(std::move(cycle));
      };
      for (auto ccb = f->outer_ccbs_begin(); ccb != f->outer_ccbs_end(); ++ccb) add_ccb(*ccb);
      for (auto ccb = f->inner_ccbs_begin(); ccb != f->inner_ccbs_end(); ++ccb) add_ccb(*ccb);
    }
    return visit(face, &*by->face(), g);
  };

  struct Frame {
    std::vector<Halfedge> hs;
    std::size_t next = 0;
    Halfedge entered_by;  // the twin's face is the parent; invalid for the root
    bool root = false;
  };
  std::vector<Frame> stack;
  bool go_on = visit_face(h0);
  if (go_on) stack.push_back({face_halfedges(h0->face()), 0, Halfedge(), true});
  while (go_on && !stack.empty()) {
    Frame& top = stack.back();
    if (top.next == top.hs.size()) {
      if (!top.root) m.cross(top.entered_by, g);  // back to the parent face
      stack.pop_back();
      continue;
    }
    const Halfedge h = top.hs[top.next++];
    go_on = visit_edge_and_vertex(h);
    if (!go_on) break;
    const Halfedge t = h->twin();
    if (t->face()->data() != 0) continue;
    m.cross(h, g);
    go_on = visit_face(t);
    stack.push_back({face_halfedges(t->face()), 0, t, false});
  }
  // Unwind to the first face, then to zero.
  while (!stack.empty()) {
    if (!stack.back().root) m.cross(stack.back().entered_by, g);
    stack.pop_back();
  }
  {
    const Vector left = Impl::left_normal(h0);
    for (const int b : h0->curve().data())
      if (m.inside_left(b, left)) g.add(region_arc(b), -1);
    const Vector p = Impl::inner_point(h0);
    for (std::size_t r = 0; r < m.regions.size(); ++r) {
      const Region& region = m.regions[r];
      if (region.kind == SphereRegion::Kind::whole || region.flat) continue;
      if (m.contains_exact(static_cast<int>(r), p)) g.add(region.arc, -1);
    }
  }
  undo_wholes();
  return go_on;
}

std::vector<std::pair<SphereCellKind, std::uintptr_t>> SphereArrangement::locate_cells(
    const std::vector<Vec3>& directions) {
  const std::lock_guard<std::recursive_mutex> lock(cgal_mutex());
  Impl& m = *impl_;
  std::vector<std::pair<SphereCellKind, std::uintptr_t>> out;
  out.reserve(directions.size());
  if (m.arr.number_of_edges() == 0) {
    out.assign(directions.size(), {SphereCellKind::face, 0});
    return out;
  }
  auto ctr_point = m.traits.construct_point_2_object();
  // Naive point location, O(arrangement) per query: CGAL 5.5's batched point location on the
  // sphere crashed on a query at a pole and, in the rotated frame, returned wrong faces
  // (RandomBoxAssembliesMatchTheRayOracleInEveryCell fails with it).
  CGAL::Arr_naive_point_location<Arrangement> pl(m.arr);
  for (const Vec3& d : directions) {
    if (!(d.norm() > 0)) throw Error("extended NDBG: a zero direction");
    const auto where = pl.locate(ctr_point(K::Direction_3(exact(d))));
    if (const auto* f = boost::get<Arrangement::Face_const_handle>(&where)) {
      out.emplace_back(SphereCellKind::face, reinterpret_cast<std::uintptr_t>(&**f));
    } else if (const auto* e = boost::get<Arrangement::Halfedge_const_handle>(&where)) {
      const void* a = &**e;
      const void* b = &*(*e)->twin();
      out.emplace_back(SphereCellKind::edge, reinterpret_cast<std::uintptr_t>(std::min(a, b)));
    } else if (const auto* v = boost::get<Arrangement::Vertex_const_handle>(&where)) {
      out.emplace_back(SphereCellKind::vertex, reinterpret_cast<std::uintptr_t>(&**v));
    } else {
      throw Error("extended NDBG: point location returned no cell");
    }
  }
  return out;
}

std::vector<std::vector<int>> SphereArrangement::weights_at(BlockingGraph& g,
                                                            const std::vector<Vec3>& directions) {
  const std::lock_guard<std::recursive_mutex> lock(cgal_mutex());
  Impl& m = *impl_;
  std::vector<std::vector<int>> out(directions.size());
  auto snapshot = [&] {
    std::vector<int> w(static_cast<std::size_t>(g.arc_ids()));
    for (int a = 0; a < g.arc_ids(); ++a) w[static_cast<std::size_t>(a)] = g.weight(a);
    return w;
  };
  if (m.arr.number_of_edges() == 0) {
    traverse(g, [&](const SphereCell&, const BlockingGraph&) {
      for (auto& w : out) w = snapshot();
      return true;
    });
    return out;
  }
  // Which cell holds each direction: a map from the cell's identity to the query indices.
  std::unordered_map<const void*, std::vector<std::size_t>> at_face, at_edge, at_vertex;
  const std::vector<std::pair<SphereCellKind, std::uintptr_t>> where = locate_cells(directions);
  for (std::size_t q = 0; q < where.size(); ++q) {
    auto& map = where[q].first == SphereCellKind::face   ? at_face
                : where[q].first == SphereCellKind::edge ? at_edge
                                                         : at_vertex;
    map[reinterpret_cast<const void*>(where[q].second)].push_back(q);
  }
  std::size_t found = 0;
  walk(g, [&](const SphereCell& cell, const void* handle, const BlockingGraph&) {
    auto& map = cell.kind == SphereCellKind::face   ? at_face
                : cell.kind == SphereCellKind::edge ? at_edge
                                                    : at_vertex;
    const auto it = map.find(handle);
    if (it != map.end()) {
      const std::vector<int> w = snapshot();
      for (const std::size_t q : it->second) out[q] = w;
      found += it->second.size();
    }
    return found < directions.size();
  });
  if (found != directions.size()) {
    std::string which;
    for (std::size_t q = 0; q < out.size(); ++q)
      if (out[q].empty()) which += " " + std::to_string(q);
    throw Error("extended NDBG: point location found a cell the traversal did not visit (" +
                std::to_string(at_face.size()) + " faces, " + std::to_string(at_edge.size()) +
                " edges, " + std::to_string(at_vertex.size()) + " vertices; queries" + which + ")");
  }
  return out;
}

}  // namespace grasp::detail
