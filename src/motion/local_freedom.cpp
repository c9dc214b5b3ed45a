#include "grasp/motion/local_freedom.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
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
  // The cone of a merged row matrix, and the rows it was computed from after snapping, in the
  // matrix's own coordinates.
  struct Entry {
    ExactCone cone;
    Eigen::MatrixXd rows;
  };
  std::unordered_map<std::vector<double>, Entry, Hash> cones;
  std::int64_t hits = 0, misses = 0;
};

ConeCache::ConeCache() : impl_(std::make_unique<Impl>()) {}
ConeCache::~ConeCache() = default;
std::int64_t ConeCache::hits() const { return impl_->hits; }
std::int64_t ConeCache::misses() const { return impl_->misses; }

namespace {

using Eigen::MatrixXd;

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

// Tolerant freedom (docs/tolerances.md, "Sliding within the angular tolerance"): a motion that
// every one of at least three constraints is within the angular tolerance of sliding along must
// count as sliding, even though the exact cone of the rows as given blocks it — a hexagonal peg
// whose facet normals lean 1e-7 in and out of the axis in a mesh file is otherwise locked in its
// hole. Two rows always have an exactly common perpendicular, so three is the least support.
//
// Sliding axes are found greedily, up to three mutually orthogonal ones (within the tolerance):
// each time the direction perpendicular (within sin τ) to the most rows' translational parts (the
// first three entries; for rows of 6-D twists (v, ω) too), among the cross products of row pairs,
// refined as the least singular vector of its support and made orthogonal to the axes before it.
// A ball between the two races of a bearing needs one (its meridian plane's normal, the two
// rings' fitted axes being 1e-7 apart); the ring on eight balls needs two (its own axis, for the
// balls' equator normals, and a meridian's). The rows are then rewritten in the frame of the axes
// (both halves of a twist row turn together), and each row supporting an axis gets that entry
// set exactly to zero, so that the exact conversion sees the sliding exactly. Nothing happens
// when every supporting row is exactly perpendicular already: exact models are left alone.
// Candidates: all O(m²) pairs for up to 48 rows and each row's next 8 beyond that (the rows of one
// contact come together), each checked against every row: O(m³) at worst, once per distinct
// matrix (the cone cache keeps the result).
std::optional<Eigen::Matrix3d> snap_sliding_axis(Eigen::MatrixXd& rows, double angular_tolerance) {
  const Eigen::Index m = rows.rows();
  if (m < 3) return std::nullopt;
  const double sin_tol = std::sin(angular_tolerance);
  std::vector<Vec3> u;
  u.reserve(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) {
    const Vec3 t = rows.row(i).head<3>().transpose();
    const double n = t.norm();
    u.push_back(n > 0.0 ? Vec3(t / n) : Vec3::Zero());
  }
  const auto supports = [&](const Vec3& x, const Vec3& v) {
    return x != Vec3::Zero() && std::abs(x.dot(v)) <= sin_tol;
  };
  const auto support = [&](const Vec3& v) {
    int count = 0;
    for (const Vec3& x : u) count += supports(x, v) ? 1 : 0;
    return count;
  };
  std::vector<Vec3> axes;
  bool inexact = false;
  const std::size_t reach = m <= 48 ? u.size() : 9;
  while (axes.size() < 3) {
    Vec3 best = Vec3::Zero();
    int best_count = 2;
    if (axes.size() == 2) {
      best = axes[0].cross(axes[1]).normalized();
      best_count = support(best);
    } else {
      for (std::size_t i = 0; i < u.size(); ++i) {
        for (std::size_t j = i + 1; j < u.size() && j < i + reach; ++j) {
          const Vec3 c = u[i].cross(u[j]);
          const double n = c.norm();
          if (n <= sin_tol) continue;  // near-parallel: no direction of their own
          const Vec3 v = c / n;
          bool orthogonal = true;
          for (const Vec3& a : axes) orthogonal = orthogonal && std::abs(a.dot(v)) <= sin_tol;
          if (!orthogonal) continue;
          const int k = support(v);
          if (k > best_count) {
            best_count = k;
            best = v;
          }
        }
      }
    }
    if (best_count < 3) break;
    // Refine: the direction least seen by the supporting rows, orthogonal to the axes found.
    Eigen::MatrixXd s(best_count, 3);
    int r = 0;
    for (const Vec3& x : u)
      if (supports(x, best)) s.row(r++) = x.transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(s, Eigen::ComputeFullV);
    Vec3 refined = svd.matrixV().col(2);
    for (const Vec3& a : axes) refined -= a.dot(refined) * a;
    if (axes.size() < 2 && refined.norm() > 0.5 && support(refined.normalized()) >= best_count)
      best = refined.normalized();
    for (const Vec3& x : u) inexact = inexact || (supports(x, best) && x.dot(best) != 0.0);
    axes.push_back(best);
  }
  if (axes.empty() || !inexact) return std::nullopt;
  // The frame: the axes found, completed to a right-handed orthonormal basis.
  const std::size_t found = axes.size();
  if (found == 1) axes.push_back(any_perpendicular(axes[0]));
  axes[1] = (axes[1] - axes[0].dot(axes[1]) * axes[0]).normalized();
  const Vec3 third = axes[0].cross(axes[1]);
  if (found == 3)
    axes[2] = third;
  else
    axes.push_back(third);
  Eigen::Matrix3d frame;
  for (int k = 0; k < 3; ++k) frame.row(k) = axes[static_cast<std::size_t>(k)].transpose();
  // The first `found` frame axes are sliding axes; the others only complete the frame.
  for (Eigen::Index i = 0; i < m; ++i) {
    const Vec3 x = u[static_cast<std::size_t>(i)];
    Vec3 t2 = frame * Vec3(rows.row(i).head<3>().transpose());
    for (std::size_t k = 0; k < 3; ++k) {
      if (k < found && supports(x, axes[k])) t2[static_cast<Eigen::Index>(k)] = 0.0;
    }
    rows.row(i).head<3>() = t2.transpose();
    if (rows.cols() == 6) {
      const Vec3 w = rows.row(i).tail<3>().transpose();
      rows.row(i).tail<3>() = (frame * w).transpose();
    }
  }
  return frame;
}

// Clears entries that are round-off relative to `scale`.
template <class Row>
void clear_roundoff(Row& r, double scale, double relative_zero) {
  for (Eigen::Index j = 0; j < r.size(); ++j) {
    if (std::abs(r[j]) <= relative_zero * scale) r[j] = 0.0;
  }
}

using ConeEntry = ConeCache::Impl::Entry;

// The exact cone of the merged rows `a` — snapped (snap_sliding_axis) when `snap`, merged again in
// the snapped frame — with the lineality, rays and snapped rows mapped back to a's coordinates.
ConeEntry compute_cone(const MatrixXd& a, bool snap, double angular_tolerance) {
  MatrixXd rows = a;
  const std::optional<Eigen::Matrix3d> frame =
      snap ? snap_sliding_axis(rows, angular_tolerance) : std::nullopt;
  if (!frame) return {exact_cone(a), a};
  // Snapping can bring rows within the tolerance of each other: merge once more.
  std::vector<VectorXd> list;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) list.emplace_back(rows.row(i).transpose());
  list = merge_directions(list, angular_tolerance);
  MatrixXd merged(static_cast<Eigen::Index>(list.size()), a.cols());
  for (std::size_t i = 0; i < list.size(); ++i)
    merged.row(static_cast<Eigen::Index>(i)) = list[i].transpose();
  ExactCone cone = exact_cone(merged);
  // Back from the frame: x = Rᵀ x' on each 3-vector half.
  const auto back = [&](VectorXd x) {
    for (Eigen::Index h = 0; h < x.size(); h += 3)
      x.segment<3>(h) = frame->transpose() * x.segment<3>(h);
    return x;
  };
  for (VectorXd& l : cone.lineality) l = back(l);
  for (VectorXd& r : cone.rays) r = back(r);
  for (Eigen::Index i = 0; i < merged.rows(); ++i)
    merged.row(i) = back(merged.row(i).transpose()).transpose();
  return {std::move(cone), std::move(merged)};
}

// compute_cone through the options' cache, when there is one. The key is the matrix's shape,
// the snapping flag and the entries, exactly.
ConeEntry cached_cone(const MatrixXd& a, bool snap, const FreedomOptions& options) {
  if (options.cache == nullptr) return compute_cone(a, snap, options.angular_tolerance);
  std::vector<double> key;
  key.reserve(static_cast<std::size_t>(a.size()) + 3);
  key.push_back(static_cast<double>(a.cols()));
  key.push_back(snap ? 1.0 : 0.0);
  key.push_back(options.angular_tolerance);
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) key.push_back(a(i, j));
  ConeCache::Impl& c = options.cache->impl();
  if (auto it = c.cones.find(key); it != c.cones.end()) {
    ++c.hits;
    return it->second;
  }
  ++c.misses;
  return c.cones.emplace(std::move(key), compute_cone(a, snap, options.angular_tolerance))
      .first->second;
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
  const bool identity = basis.rows() == 6 && basis.cols() == 6 && basis.isIdentity(0.0);
  const double sin_tol = std::sin(options.angular_tolerance);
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
    if (!identity) {
      // Tolerant freedom on a restriction (docs/tolerances.md): where the contact point's
      // velocity under basis motion j is within the angular tolerance of the constraint's
      // plane, the constraint slides on that motion. A screw's basis from a fitted thread axis
      // and a bearing's fitted bore 1e-7 off it in a mesh file otherwise lock each other. The
      // velocity at the point, not the 6-vector, is the measure: it does not depend on where
      // the world origin is.
      for (Eigen::Index j = 0; j < basis.cols(); ++j) {
        const Vec3 v = basis.col(j).head<3>(), w = basis.col(j).tail<3>();
        const double speed = (v + w.cross(c.point)).norm() * c.normal.norm();
        if (std::abs(r[j]) <= sin_tol * speed) r[j] = 0.0;
      }
    }
    rows.push_back(r);
  }
  const std::vector<Row> merged = merge_directions(rows, options.angular_tolerance);
  MatrixXd a(static_cast<Eigen::Index>(merged.size()), basis.cols());
  for (std::size_t i = 0; i < merged.size(); ++i) a.row(static_cast<Eigen::Index>(i)) = merged[i];
  // Snapping works on twist rows in world coordinates; a restriction basis (the §3.3.3 special
  // cases) has its axial contact's slide exactly already.
  const ExactCone cone = cached_cone(a, identity, options).cone;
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
  const ConeEntry entry = cached_cone(a, true, options);
  const ExactCone& cone = entry.cone;
  const std::vector<VectorXd> lin = orthonormalize(cone.lineality);
  const std::vector<VectorXd> rays = reduce_rays(cone.rays, lin);
  TranslationCone out;
  for (const VectorXd& l : lin) out.lineality.emplace_back(l);
  for (const VectorXd& r : rays) out.rays.emplace_back(r);
  for (Eigen::Index i = 0; i < entry.rows.rows(); ++i)
    out.normals.emplace_back(entry.rows.row(i).transpose());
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
