// Local freedom of a part set (thesis §3.3, §3.3.1–3.3.3): the constraints between S and A∖S,
// the 3-D translational freedom cone, the 6-D twist freedom cone with the fast special cases of
// LOCAL-FREEDOM, and the useless-motion filter of §3.3.2.
//
//   grasp::ConnectionGraph g = grasp::complete_assembly(assembly);
//   grasp::PartSet s(assembly.parts.size());  s.insert(2);
//   grasp::TranslationCone t = grasp::translational_freedom(g, s);
//   if (t.kind != grasp::TranslationCone::Kind::point) { /* S is locally free */ }
//   grasp::TwistCone f = grasp::twist_freedom(g, s);
//
// Both cones are exact in the combinatorial sense: the H→V conversion runs in cddlib's GMP
// rational arithmetic on the (exactly converted) double constraint rows, after near-parallel
// normals have been merged and round-off-sized row entries cleared (docs/design.md), so a cube on
// a slab is a half-space and not a narrow wedge. Cost: one double description run, polynomial
// in the number of constraints k for the fixed dimension 3 or 6.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/symmetry.h"
#include "grasp/model/assembly.h"
#include "grasp/model/part_set.h"
#include "grasp/model/twist.h"

namespace grasp {

// A memo of the exact H→V conversions, keyed by the merged constraint matrix exactly as it goes
// into cddlib: the many subassemblies a planner asks about share few distinct sets of contact
// normals (a bolt's, a box face's), so most conversions are found here. Owned by the caller
// (SEPARABLE keeps one per planning run); not thread-safe. Why: on the 21-part transmission
// (32 082 SEPARABLE calls, most of them locally fixed) cddlib's GMP arithmetic took most of the
// planning time (perf), for a few hundred distinct matrices.
class ConeCache {
 public:
  ConeCache();
  ~ConeCache();
  ConeCache(const ConeCache&) = delete;
  ConeCache& operator=(const ConeCache&) = delete;
  [[nodiscard]] std::int64_t hits() const;
  [[nodiscard]] std::int64_t misses() const;
  struct Impl;
  [[nodiscard]] Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct FreedomOptions {
  // Largest angle (radians) between two constraint normals that are merged into one
  // (the contact module's ContactOptions::angular_tolerance default).
  double angular_tolerance = kAngularTolerance;
  // Row entries smaller than this fraction of the row's largest entry are round-off and set to
  // zero before the exact conversion (a normal (1e-17, 0, 1) is the designer's (0, 0, 1)).
  double relative_zero = 1e-9;
  // Use the special cases of §3.3.3 (cylindrical and threaded contacts) before the general
  // 6-D computation; off: always the general computation (the special cases' test oracle).
  bool special_cases = true;
  // Where to remember exact conversions (optional, not owned); results are identical with and
  // without it.
  ConeCache* cache = nullptr;
};

// A contact between S and A∖S, and whether S holds the link's part `a` (whose view the
// Contact's normal is given in).
struct BoundaryContact {
  const Contact* contact = nullptr;
  bool s_is_a = false;
};

// The constraints of the links between S and A∖S with `moving` in S: the rows that constrain
// the motion of S against a stationary A∖S. In link order, then constraint order.
// Every function taking a set S against A∖S also comes with an explicit still set T (disjoint
// from S): S against T inside a subassembly S ∪ T, parts outside both ignored.
[[nodiscard]] std::vector<PointPlaneConstraint> boundary_constraints(const ConnectionGraph& g,
                                                                     const PartSet& s);
[[nodiscard]] std::vector<PointPlaneConstraint> boundary_constraints(const ConnectionGraph& g,
                                                                     const PartSet& s,
                                                                     const PartSet& t);
[[nodiscard]] std::vector<BoundaryContact> boundary_contacts(const ConnectionGraph& g,
                                                             const PartSet& s);
[[nodiscard]] std::vector<BoundaryContact> boundary_contacts(const ConnectionGraph& g,
                                                             const PartSet& s, const PartSet& t);

// The translational local freedom cone {d : n·d ≥ 0 for every constraint normal n} (§3.3.1).
struct TranslationCone {
  // Every case, by (lineality dimension, number of extreme rays):
  //   point (0,0)      only d = 0: S cannot translate
  //   ray (0,1)        one direction
  //   sector (0,2)     a flat 2-D pointed cone between two rays
  //   pointed (0,≥3)   a 3-D pointed cone (fig. 3.11), e.g. the octant of a corner
  //   line (1,0)       both ways along one line (shaft in a through hole)
  //   half_plane (1,1) a line and one side of it within a plane (box in a U-channel)
  //   wedge (1,2)      3-D: a line times a 2-D sector (dihedral wedge between two half-planes)
  //   plane (2,0)      a whole plane (block between two parallel plates)
  //   half_space (2,1) one side of a plane (cube on a slab)
  //   full (3,0)       no constraint
  enum class Kind { point, ray, sector, pointed, line, half_plane, wedge, plane, half_space, full };
  Kind kind = Kind::full;
  std::vector<Vec3> lineality;  // orthonormal basis of the lineality space
  std::vector<Vec3> rays;       // unit extreme rays, orthogonal to the lineality: a minimal
                                // generating set together with ±lineality
  std::vector<Vec3> normals;    // the merged constraint normals (unit) that define the cone

  // Whether d satisfies every constraint, n·d ≥ −eps·|d|.
  [[nodiscard]] bool contains(const Vec3& d, double eps = 1e-9) const;
};
[[nodiscard]] std::string_view to_string(TranslationCone::Kind kind);

[[nodiscard]] TranslationCone translational_freedom(const std::vector<Vec3>& normals,
                                                    const FreedomOptions& options = {});
[[nodiscard]] TranslationCone translational_freedom(const ConnectionGraph& g, const PartSet& s,
                                                    const FreedomOptions& options = {});
[[nodiscard]] TranslationCone translational_freedom(const ConnectionGraph& g, const PartSet& s,
                                                    const PartSet& t,
                                                    const FreedomOptions& options = {});

// The 6-D local freedom cone {ΔX : row·ΔX ≥ 0 for every row} (eq. 3.1–3.2).
struct TwistCone {
  // How it was found: the general computation, fixed by two non-parallel cylindrical or
  // threaded contacts, or the general computation restricted to the motions a threaded or
  // cylindrical contact allows (the finite set D of §3.3.3, or its span).
  enum class Method { general, fixed_by_axes, restricted };
  Method method = Method::general;
  std::vector<Twist> lineality;  // a basis (6-vectors orthonormal in the (v, ω) coordinates)
  std::vector<Twist> rays;       // extreme rays, unit 6-vectors orthogonal to the lineality
  [[nodiscard]] bool fixed() const { return lineality.empty() && rays.empty(); }
};

// General case from rows alone.
[[nodiscard]] TwistCone twist_freedom(const std::vector<PointPlaneConstraint>& constraints,
                                      const FreedomOptions& options = {});
// LOCAL-FREEDOM (§3.3.3) for S: special cases from the boundary contacts, else the general case.
[[nodiscard]] TwistCone twist_freedom(const ConnectionGraph& g, const PartSet& s,
                                      const FreedomOptions& options = {});
[[nodiscard]] TwistCone twist_freedom(const ConnectionGraph& g, const PartSet& s, const PartSet& t,
                                      const FreedomOptions& options = {});

// Useless motions (§3.3.2): the symmetries of S, of A∖S and of their contact C. A set's symmetry
// is the common symmetry of its parts (an axis shared by all, or a point shared by all, or an
// axis through the common point); C's is the common axis of its cylindrical contacts when they
// go all the way round and are the only contacts.
[[nodiscard]] std::vector<PartSymmetry> motion_symmetries(const Assembly& assembly,
                                                          const ConnectionGraph& g,
                                                          const PartSet& s,
                                                          const FreedomOptions& options = {});
[[nodiscard]] std::vector<PartSymmetry> motion_symmetries(const Assembly& assembly,
                                                          const ConnectionGraph& g,
                                                          const PartSet& s, const PartSet& t,
                                                          const FreedomOptions& options = {});
// The same from the parts' symmetries (part_symmetry of every part, index by index), computed
// once by a caller that asks for many subassemblies.
[[nodiscard]] std::vector<PartSymmetry> motion_symmetries(
    const std::vector<PartSymmetry>& part_symmetries, const ConnectionGraph& g, const PartSet& s,
    const PartSet& t, const FreedomOptions& options = {});
// Whether t is a pure rotation (|pitch| ≤ `tolerance`, a length per turn) about an axis of one of
// the symmetries (within `tolerance` and `angular_tolerance`), or about any line through a point
// of symmetry: such a motion maps the set into itself.
[[nodiscard]] bool is_useless(const Twist& t, const std::vector<PartSymmetry>& symmetries,
                              double tolerance, double angular_tolerance = kAngularTolerance);

// The spanning motions of F worth extending to infinity (§3.4.1, last case): the rays, then the
// lineality basis both ways, without the useless ones. Of a lineality the basis is what is tried,
// so a useless rotation mixed into a basis vector by the general computation is kept.
[[nodiscard]] std::vector<Twist> useful_twists(const TwistCone& f,
                                               const std::vector<PartSymmetry>& symmetries,
                                               double tolerance, double angular_tolerance = kAngularTolerance);

}  // namespace grasp
