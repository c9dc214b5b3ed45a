#include "grasp/motion/local_freedom.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

#include "grasp/model/error.h"
#include "grasp/motion/exact_cone.h"

namespace grasp {

struct ConeCache::Impl {
  struct Hash {
    std::size_t operator()(const std::vector<double>& v) const {
      std::size_t h = v.size();
      for (double x : v) h = h * 1099511628211ULL ^ std::hash<double>{}(x);
      return h;
    }
  };
  std::unordered_map<std::vector<double>, ExactCone, Hash> cones;
  std::int64_t hits = 0, misses = 0;
};

ConeCache::ConeCache() : impl_(std::make_unique<Impl>()) {}
ConeCache::~ConeCache() = default;
std::int64_t ConeCache::hits() const { return impl_->hits; }
std::int64_t ConeCache::misses() const { return impl_->misses; }

namespace {

using Eigen::MatrixXd;

// exact_cone through the options' cache, when there is one. The key is the matrix's
// shape and entries, exactly.
ExactCone cached_exact_cone(const MatrixXd& a, const FreedomOptions& options) {
  if (options.cache == nullptr) return exact_cone(a);
  std::vector<double> key;
  key.reserve(static_cast<std::size_t>(a.size()) + 1);
  key.push_back(static_cast<double>(a.cols()));
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) key.push_back(a(i, j));
  ConeCache::Impl& c = options.cache->impl();
  if (auto it = c.cones.find(key); it != c.cones.end()) {
    ++c.hits;
    return it->second;
  }
  ++c.misses;
  return c.cones.emplace(std::move(key), exact_cone(a)).first->second;
}
using Eigen::VectorXd;

// Merges rows whose directions are within the angular tolerance (docs/design.md): a row within the
// tolerance of an earlier representative is dropped, one within the tolerance of its opposite
// becomes exactly its opposite, so that a face pair meant to be parallel gives an exact
// lineality instead of a sliver. Rows are normalised; zero rows are dropped. Quadratic in the
// number of rows, which the merging itself keeps small.
template <class Row>
std::vector<Row> merge_directions(const std::vector<Row>& rows, double angular_tolerance) {
  const double cos_tol = std::cos(angular_tolerance);
  std::vector<Row> reps;
  for (const Row& r : rows) {
    const double norm = r.norm();
    if (norm == 0.0) continue;
    const Row u = r / norm;
    bool merged = false;
    for (Row& rep : reps) {
      const double c = rep.dot(u);
      if (c >= cos_tol) {
        merged = true;
        break;
      }
      if (c <= -cos_tol) {
        // Keep an exact opposite so that the pair spans a lineality exactly.
        bool have_opposite = false;
        for (const Row& other : reps) have_opposite = have_opposite || other == -rep;
        if (!have_opposite) reps.push_back(Row(-rep));
        merged = true;
        break;
      }
    }
    if (!merged) reps.push_back(u);
  }
  return reps;
}

// Clears entries that are round-off relative to `scale`.
template <class Row>
void clear_roundoff(Row& r, double scale, double relative_zero) {
  for (Eigen::Index j = 0; j < r.size(); ++j) {
    if (std::abs(r[j]) <= relative_zero * scale) r[j] = 0.0;
  }
}

// Orthonormal basis of the span of vs (Gram–Schmidt in the given order, so deterministic).
std::vector<VectorXd> orthonormalize(const std::vector<VectorXd>& vs) {
  std::vector<VectorXd> basis;
  for (VectorXd v : vs) {
    for (const VectorXd& b : basis) v -= b.dot(v) * b;
    const double n = v.norm();
    if (n > 1e-12) basis.push_back(v / n);
  }
  return basis;
}

// Rays made orthogonal to the lineality and unit, so that rays ∪ ±lineality is minimal.
std::vector<VectorXd> reduce_rays(const std::vector<VectorXd>& rays,
                                  const std::vector<VectorXd>& lineality) {
  std::vector<VectorXd> out;
  for (VectorXd r : rays) {
    for (const VectorXd& b : lineality) r -= b.dot(r) * b;
    const double n = r.norm();
    if (n > 1e-12) out.push_back(r / n);
  }
  return out;
}

TranslationCone::Kind kind_of(std::size_t lineality, std::size_t rays) {
  using K = TranslationCone::Kind;
  switch (lineality) {
    case 0:
      return rays == 0 ? K::point : rays == 1 ? K::ray : rays == 2 ? K::sector : K::pointed;
    case 1:
      return rays == 0 ? K::line : rays == 1 ? K::half_plane : K::wedge;
    case 2:
      return rays == 0 ? K::plane : K::half_space;
    default:
      return K::full;
  }
}

bool s_holds_moving(const PartSet& s, const PartSet& t, const PointPlaneConstraint& c) {
  return s.contains(c.moving) && t.contains(c.still);
}

void check_sets(const ConnectionGraph& g, const PartSet& s, const PartSet& t, const char* what) {
  if (s.universe() != g.part_count || t.universe() != g.part_count)
    throw Error(std::string(what) + ": part set of wrong size");
  PartSet both = s;
  both &= t;
  if (!both.empty()) throw Error(std::string(what) + ": moving and still sets overlap");
}

// The exact cone of {x : (rows·basis) x ≥ 0}, mapped back to 6-D twists.
TwistCone restricted_cone(const std::vector<PointPlaneConstraint>& constraints,
                          const MatrixXd& basis, const FreedomOptions& options) {
  // Rows of at most 6 entries on the stack: this runs once per subassembly tested, and heap
  // vectors made allocation the largest cost of planning (perf, 21-part transmission).
  using Row = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  std::vector<Row> rows;
  rows.reserve(constraints.size());
  for (const PointPlaneConstraint& c : constraints) {
    Vec6 row;
    row << c.normal, c.point.cross(c.normal);
    Row r = basis.transpose() * row;
    // Round-off is measured against the full row: a row that the restriction annihilates
    // (a cylinder's row on its own axial motions) must become exactly zero.
    const double scale = row.norm() * basis.colwise().norm().maxCoeff();
    clear_roundoff(r, scale, options.relative_zero);
    rows.push_back(r);
  }
  const std::vector<Row> merged = merge_directions(rows, options.angular_tolerance);
  MatrixXd a(static_cast<Eigen::Index>(merged.size()), basis.cols());
  for (std::size_t i = 0; i < merged.size(); ++i) a.row(static_cast<Eigen::Index>(i)) = merged[i];
  const ExactCone cone = cached_exact_cone(a, options);
  std::vector<VectorXd> lin, rays;
  for (const VectorXd& l : cone.lineality) lin.push_back(basis * l);
  for (const VectorXd& r : cone.rays) rays.push_back(basis * r);
  lin = orthonormalize(lin);
  rays = reduce_rays(rays, lin);
  TwistCone out;
  for (const VectorXd& l : lin) out.lineality.push_back(Twist::from_vector(l));
  for (const VectorXd& r : rays) out.rays.push_back(Twist::from_vector(r));
  return out;
}

}  // namespace

std::string_view to_string(TranslationCone::Kind kind) {
  using K = TranslationCone::Kind;
  switch (kind) {
    case K::point:
      return "point";
    case K::ray:
      return "ray";
    case K::sector:
      return "sector";
    case K::pointed:
      return "pointed";
    case K::line:
      return "line";
    case K::half_plane:
      return "half-plane";
    case K::wedge:
      return "wedge";
    case K::plane:
      return "plane";
    case K::half_space:
      return "half-space";
    case K::full:
      return "full";
  }
  return "?";
}

namespace {
bool crosses(const Link& l, const PartSet& s, const PartSet& t) {
  return (s.contains(l.a) && t.contains(l.b)) || (s.contains(l.b) && t.contains(l.a));
}
}  // namespace

std::vector<PointPlaneConstraint> boundary_constraints(const ConnectionGraph& g, const PartSet& s,
                                                       const PartSet& t) {
  check_sets(g, s, t, "boundary_constraints");
  std::vector<PointPlaneConstraint> out;
  for (const Link& l : g.links) {
    if (!crosses(l, s, t)) continue;
    for (const PointPlaneConstraint& c : l.constraints) {
      if (s_holds_moving(s, t, c)) out.push_back(c);
    }
  }
  return out;
}

std::vector<PointPlaneConstraint> boundary_constraints(const ConnectionGraph& g, const PartSet& s) {
  if (s.universe() != g.part_count) throw Error("boundary_constraints: part set of wrong size");
  return boundary_constraints(g, s, s.complement());
}

std::vector<BoundaryContact> boundary_contacts(const ConnectionGraph& g, const PartSet& s,
                                               const PartSet& t) {
  check_sets(g, s, t, "boundary_contacts");
  std::vector<BoundaryContact> out;
  for (const Link& l : g.links) {
    if (!crosses(l, s, t)) continue;
    for (const Contact& c : l.contacts) out.push_back({&c, s.contains(l.a)});
  }
  return out;
}

std::vector<BoundaryContact> boundary_contacts(const ConnectionGraph& g, const PartSet& s) {
  if (s.universe() != g.part_count) throw Error("boundary_contacts: part set of wrong size");
  return boundary_contacts(g, s, s.complement());
}

bool TranslationCone::contains(const Vec3& d, double eps) const {
  const double len = d.norm();
  return std::all_of(normals.begin(), normals.end(),
                     [&](const Vec3& n) { return n.dot(d) >= -eps * len; });
}

TranslationCone translational_freedom(const std::vector<Vec3>& normals,
                                      const FreedomOptions& options) {
  std::vector<Vec3> rows;
  rows.reserve(normals.size());
  for (const Vec3& n : normals) {
    Vec3 r = n;
    clear_roundoff(r, n.cwiseAbs().maxCoeff(), options.relative_zero);
    rows.push_back(r);
  }
  const std::vector<Vec3> merged = merge_directions(rows, options.angular_tolerance);
  MatrixXd a(static_cast<Eigen::Index>(merged.size()), 3);
  for (std::size_t i = 0; i < merged.size(); ++i) a.row(static_cast<Eigen::Index>(i)) = merged[i];
  const ExactCone cone = cached_exact_cone(a, options);
  const std::vector<VectorXd> lin = orthonormalize(cone.lineality);
  const std::vector<VectorXd> rays = reduce_rays(cone.rays, lin);
  TranslationCone out;
  for (const VectorXd& l : lin) out.lineality.emplace_back(l);
  for (const VectorXd& r : rays) out.rays.emplace_back(r);
  for (const Vec3& n : merged) out.normals.push_back(n);
  out.kind = kind_of(out.lineality.size(), out.rays.size());
  return out;
}

TranslationCone translational_freedom(const ConnectionGraph& g, const PartSet& s, const PartSet& t,
                                      const FreedomOptions& options) {
  std::vector<Vec3> normals;
  for (const PointPlaneConstraint& c : boundary_constraints(g, s, t)) normals.push_back(c.normal);
  return translational_freedom(normals, options);
}

TranslationCone translational_freedom(const ConnectionGraph& g, const PartSet& s,
                                      const FreedomOptions& options) {
  if (s.universe() != g.part_count) throw Error("translational_freedom: part set of wrong size");
  return translational_freedom(g, s, s.complement(), options);
}

TwistCone twist_freedom(const std::vector<PointPlaneConstraint>& constraints,
                        const FreedomOptions& options) {
  return restricted_cone(constraints, MatrixXd::Identity(6, 6), options);
}

TwistCone twist_freedom(const ConnectionGraph& g, const PartSet& s, const FreedomOptions& options) {
  if (s.universe() != g.part_count) throw Error("twist_freedom: part set of wrong size");
  return twist_freedom(g, s, s.complement(), options);
}

TwistCone twist_freedom(const ConnectionGraph& g, const PartSet& s, const PartSet& still,
                        const FreedomOptions& options) {
  const std::vector<PointPlaneConstraint> constraints = boundary_constraints(g, s, still);
  if (!options.special_cases) return twist_freedom(constraints, options);
  const double cos_tol = std::cos(options.angular_tolerance);
  std::vector<const Contact*> axial;
  const Contact* thread = nullptr;
  for (const BoundaryContact& b : boundary_contacts(g, s, still)) {
    const ContactType t = b.contact->type;
    if (t != ContactType::cylindrical && t != ContactType::threaded) continue;
    axial.push_back(b.contact);
    if (t == ContactType::threaded && thread == nullptr) thread = b.contact;
  }
  if (axial.empty()) return twist_freedom(constraints, options);
  const Vec3 axis = axial.front()->axis.normalized();
  const Vec3 axis_point = axial.front()->axis_point;
  bool coaxial = true;
  for (const Contact* c : axial) {
    // Two non-parallel axial contacts leave no local motion at all (§3.3.3, first case).
    if (std::abs(axis.dot(c->axis.normalized())) < cos_tol) {
      TwistCone fixed;
      fixed.method = TwistCone::Method::fixed_by_axes;
      return fixed;
    }
    const Vec3 off = c->axis_point - axis_point;
    coaxial = coaxial && (off - axis.dot(off) * axis).norm() <= g.tolerance;
  }
  // The motions the axial contacts allow (§3.3.3, second case): a thread, its screw both ways;
  // coaxial cylinders, axial translation and rotation; parallel ones, axial translation. The
  // other contacts then cut this subspace down exactly.
  std::vector<Twist> span;
  if (thread != nullptr) {
    const double pitch = (thread->hand == Hand::right ? 1.0 : -1.0) * thread->pitch;
    span.push_back(Twist::screw(thread->axis_point, thread->axis, pitch));
  } else {
    span.push_back(Twist::translation(axis));
    if (coaxial) span.push_back(Twist::rotation(axis_point, axis));
  }
  MatrixXd basis(6, static_cast<Eigen::Index>(span.size()));
  for (std::size_t j = 0; j < span.size(); ++j) {
    basis.col(static_cast<Eigen::Index>(j)) = span[j].as_vector();
  }
  TwistCone out = restricted_cone(constraints, basis, options);
  out.method = TwistCone::Method::restricted;
  return out;
}

namespace {

// The common symmetry of a list of symmetries (none when they disagree).
PartSymmetry common_symmetry(const std::vector<PartSymmetry>& syms, double tol, double cos_tol) {
  PartSymmetry none;
  if (syms.empty()) return none;
  const PartSymmetry* axis = nullptr;
  const PartSymmetry* point = nullptr;
  for (const PartSymmetry& s : syms) {
    if (s.kind == PartSymmetry::Kind::none) return none;
    if (s.kind == PartSymmetry::Kind::axis) {
      if (axis == nullptr) {
        axis = &s;
        continue;
      }
      const Vec3 off = s.point - axis->point;
      if (std::abs(axis->axis.dot(s.axis)) < cos_tol ||
          (off - axis->axis.dot(off) * axis->axis).norm() > tol) {
        return none;
      }
    } else {
      if (point == nullptr) {
        point = &s;
      } else if ((s.point - point->point).norm() > tol) {
        return none;
      }
    }
  }
  if (axis == nullptr) return *point;
  if (point != nullptr) {
    const Vec3 off = point->point - axis->point;
    if ((off - axis->axis.dot(off) * axis->axis).norm() > tol) return none;
  }
  return *axis;
}

}  // namespace

std::vector<PartSymmetry> motion_symmetries(const Assembly& assembly, const ConnectionGraph& g,
                                            const PartSet& s, const FreedomOptions& options) {
  if (static_cast<int>(assembly.parts.size()) != s.universe()) {
    throw Error(assembly.source, "motion_symmetries: part set of wrong size");
  }
  return motion_symmetries(assembly, g, s, s.complement(), options);
}

std::vector<PartSymmetry> motion_symmetries(const Assembly& assembly, const ConnectionGraph& g,
                                            const PartSet& s, const PartSet& t,
                                            const FreedomOptions& options) {
  if (static_cast<int>(assembly.parts.size()) != s.universe()) {
    throw Error(assembly.source, "motion_symmetries: part set of wrong size");
  }
  std::vector<PartSymmetry> parts(assembly.parts.size());
  for (int i = 0; i < s.universe(); ++i) {
    if (s.contains(i) || t.contains(i))
      parts[static_cast<std::size_t>(i)] = part_symmetry(
          assembly.parts[static_cast<std::size_t>(i)], g.tolerance, options.angular_tolerance);
  }
  return motion_symmetries(parts, g, s, t, options);
}

std::vector<PartSymmetry> motion_symmetries(const std::vector<PartSymmetry>& part_symmetries,
                                            const ConnectionGraph& g, const PartSet& s,
                                            const PartSet& t, const FreedomOptions& options) {
  if (static_cast<int>(part_symmetries.size()) != s.universe())
    throw Error("motion_symmetries: one symmetry per part needed");
  check_sets(g, s, t, "motion_symmetries");
  const double cos_tol = std::cos(options.angular_tolerance);
  std::vector<PartSymmetry> in, out;
  for (int i = 0; i < s.universe(); ++i) {
    const PartSymmetry& sym = part_symmetries[static_cast<std::size_t>(i)];
    if (s.contains(i)) in.push_back(sym);
    if (t.contains(i)) out.push_back(sym);
  }
  std::vector<PartSymmetry> result;
  for (const PartSymmetry& sym :
       {common_symmetry(in, g.tolerance, cos_tol), common_symmetry(out, g.tolerance, cos_tol)}) {
    if (sym.kind != PartSymmetry::Kind::none) result.push_back(sym);
  }
  // The contact C: cylindrical contacts all the way round about one axis, and nothing else.
  std::vector<PartSymmetry> contact_axes;
  bool only_round = true;
  for (const BoundaryContact& b : boundary_contacts(g, s, t)) {
    const Contact& c = *b.contact;
    if (!ConnectionGraph::is_contact(c)) continue;  // clearance, interference: no contact
    if (c.type != ContactType::cylindrical || !c.arcs.empty()) {
      only_round = false;
      break;
    }
    contact_axes.push_back({PartSymmetry::Kind::axis, c.axis_point, c.axis.normalized()});
  }
  if (only_round && !contact_axes.empty()) {
    const PartSymmetry sym = common_symmetry(contact_axes, g.tolerance, cos_tol);
    if (sym.kind != PartSymmetry::Kind::none) result.push_back(sym);
  }
  return result;
}

bool is_useless(const Twist& t, const std::vector<PartSymmetry>& symmetries, double tolerance,
                double angular_tolerance) {
  if (t.is_translation()) return false;
  const Twist::Screw screw = t.screw_axis();
  if (std::abs(screw.pitch) > tolerance) return false;  // it advances: not a pure rotation
  const double cos_tol = std::cos(angular_tolerance);
  for (const PartSymmetry& s : symmetries) {
    const Vec3 off = s.point - screw.point;
    const double dist = (off - screw.axis.dot(off) * screw.axis).norm();
    if (s.kind == PartSymmetry::Kind::point && dist <= tolerance) return true;
    if (s.kind == PartSymmetry::Kind::axis && std::abs(s.axis.dot(screw.axis)) >= cos_tol &&
        dist <= tolerance) {
      return true;
    }
  }
  return false;
}

std::vector<Twist> useful_twists(const TwistCone& f, const std::vector<PartSymmetry>& symmetries,
                                 double tolerance, double angular_tolerance) {
  std::vector<Twist> candidates = f.rays;
  for (const Twist& l : f.lineality) {
    candidates.push_back(l);
    candidates.push_back(-l);
  }
  std::vector<Twist> out;
  for (const Twist& t : candidates) {
    if (!is_useless(t, symmetries, tolerance, angular_tolerance)) out.push_back(t);
  }
  return out;
}

}  // namespace grasp
