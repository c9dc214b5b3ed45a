// The connection graph (thesis Def. 3.1): a link between every two parts in contact, each with
// its contacts and the point-plane constraints that describe the local freedom between them.
//
//   grasp::ConnectionGraph g = grasp::complete_assembly(assembly);
//   for (const grasp::Link& l : g.links) ...
//
// Point-plane constraint convention (thesis §3.1.2, docs/design.md): part `moving` touches part
// `still` at `point`, where `normal` is the outward normal of still's surface. A local motion
// (twist about the world origin) ΔX = (v, ω) violates the constraint when [nᵀ, (p × n)ᵀ]·ΔX < 0.
// Every contact point gives two complementary constraints, one for each part moving.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/geom/surface.h"
#include "grasp/geom/types.h"
#include "grasp/model/assembly.h"
#include "grasp/model/tolerances.h"

namespace grasp {

// `clearance` is not a contact of the thesis: two parts that do not touch but come within the
// clearance distance (a fit with play, a washer below an arm). It links them for connectivity
// only and carries no point-plane constraint: nothing restrains them locally, and the sweeps
// decide blocking with the real geometry.
// `interference` is not a contact either: two parts that interpenetrate by more than the
// tolerance, planned anyway (--allow-interference; record_interferences in
// contact/interference.h). It carries no constraint; the sweeps take the overlap as a contact
// region of that depth (SweepOptions::overlaps), so the pair may separate along a motion that
// does not drive it deeper in.
enum class ContactType {
  planar,
  cylindrical,
  cylinder_plane,
  sphere_plane,
  threaded,
  edge,
  point,
  curved,
  clearance,
  interference
};
[[nodiscard]] std::string_view to_string(ContactType t);

// One contact between the two parts of a link, seen from the link's first part `a`.
struct Contact {
  ContactType type = ContactType::planar;
  // planar, cylinder-plane, sphere-plane, edge, point: outward normal of a's surface.
  Vec3 normal = Vec3::Zero();
  // planar: convex-hull vertices of the contact region (counter-clockwise about `normal`);
  // cylinder-plane, edge: the ends of the contact segment; sphere-plane, point: the point;
  // cylindrical, threaded: the ends of the shared axial interval, on the axis.
  std::vector<Vec3> points;
  // cylindrical, threaded: the common axis and radius; `a_is_shaft` says which part is inside.
  Vec3 axis_point = Vec3::Zero();
  Vec3 axis = Vec3::Zero();
  double radius = 0.0;
  bool a_is_shaft = false;
  // threaded: pitch (advance per turn) and hand, from the declaration.
  double pitch = 0.0;
  Hand hand = Hand::right;
  Vec3 thread_point = Vec3::Zero();  // threaded: the declared point, moved onto the surface
  // threaded, a cosmetic thread (the bolt drawn at its nominal diameter, the hole at the tap
  // drill's): the radial overlap of the two cylinders, which the sweeps take as a contact region
  // and the interference check forgives; `radius` is the bolt's. `thread_guessed`: the pitch and
  // hand come from the standard size `thread_name` (contact/threads.h), not a declaration.
  double thread_overlap = 0.0;
  bool thread_guessed = false;
  std::string_view thread_name;
  // cylindrical, threaded: angular extent of the common surface about `axis`, measured from
  // `ref`; empty when it goes all the way round.
  Vec3 ref = Vec3::Zero();
  std::vector<AngularRange> arcs;
  double area = 0.0;  // planar, cylindrical, threaded: area of the common surface
  // curved: a ball against a curved face (a bore, a seat, a groove, a ball, a socket): the
  // contact points in `points` with a's outward normal at each in `normals`, and the two faces'
  // surface types (a's first); `normal` is the first point's normal.
  std::vector<Vec3> normals;
  std::array<SurfaceType, 2> surfaces{SurfaceType::sphere, SurfaceType::sphere};
  // clearance: the smallest distance between the two parts; `points` holds the closest point
  // of a, then of b, and `normal` points from a towards b.
  double gap = 0.0;
  // interference: the estimated depth of the overlap (Interference::depth); no points, no normal.
  double depth = 0.0;
};

struct PointPlaneConstraint {
  int moving = -1, still = -1;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // outward normal of still's surface at point
  // The constraint row [nᵀ, (p × n)ᵀ] applied to the twist (v, ω).
  [[nodiscard]] double evaluate(const Vec3& v, const Vec3& omega) const {
    return normal.dot(v) + point.cross(normal).dot(omega);
  }
};

struct Link {
  int a = -1, b = -1;  // a < b
  // Either real contacts (with constraints), or one clearance "contact" and no constraints; an
  // interference "contact" may join either (it replaces a clearance one).
  std::vector<Contact> contacts;
  // In complementary pairs: for each contact point, first a moving against b, then b against a.
  std::vector<PointPlaneConstraint> constraints;
};

struct ConnectionGraph {
  int part_count = 0;
  double tolerance = 0.0;   // the length tolerance the graph was built with
  double angular_tolerance = kAngularTolerance;  // and its angular tolerance (radians)
  [[nodiscard]] Tolerances tolerances() const { return {tolerance, angular_tolerance}; }
  std::vector<Link> links;  // sorted by (a, b)

  // The link between parts i and j (either order), or nullptr.
  [[nodiscard]] const Link* find(int i, int j) const;
  // Whether the link is a clearance link (no contact, no constraint).
  [[nodiscard]] static bool is_clearance(const Link& link) {
    return link.contacts.size() == 1 && link.contacts[0].type == ContactType::clearance;
  }
  // Whether the contact is a real one (the thesis' kind, with constraints), not a clearance or
  // an interference record.
  [[nodiscard]] static bool is_contact(const Contact& c) {
    return c.type != ContactType::clearance && c.type != ContactType::interference;
  }
  [[nodiscard]] std::size_t constraint_count() const;
};

// Options of contact detection. Every default is documented in docs/tolerances.md.
struct ContactOptions {
  // Length tolerance: surfaces closer than this are in contact. 0 means the default,
  // 1e-6 times the assembly's bounding-box diagonal, widened by the parts' mesh deflection
  // where a curved exact surface is compared through its mesh.
  double tolerance = 0.0;
  // Largest angle (radians) between two normals or axes that are taken as parallel.
  double angular_tolerance = kAngularTolerance;
  // Detect the polyhedral contacts of thesis §3.1.3 that are not face-face (edge-face,
  // vertex-face, convex edge or vertex in a concave edge or corner) between mesh facets.
  bool polyhedral_contacts = true;
  // Clearance links between parts that do not touch (docs/tolerances.md, "Clearance"):
  // - negative (the default, "auto"): only where the contacts leave the product in pieces —
  //   between parts of different islands of the contact graph, nearest gap first, as long as it
  //   joins two islands (a minimum spanning forest over the gaps), for gaps up to
  //   kDefaultClearanceFraction of the smaller part's bounding-box diagonal. A product whose
  //   contacts connect it gets none.
  // - positive: every pair of parts without a contact whose surfaces come within this length.
  // - 0: none (the thesis' connection graph).
  double clearance = -1.0;
  // Cosmetic threads (docs/contacts.md): a shaft overlapping a coaxial hole radially by 0.4–0.65
  // of the pitch of a standard thread of the shaft's diameter is a threaded contact of that
  // thread (right-hand, unless a declaration says otherwise). Off: --no-thread-guess.
  bool guess_threads = true;
  // Worker threads for the pairwise tests (0: hardware concurrency). Results do not depend on it.
  int threads = 1;
  // Called now and then with the fraction of candidate part pairs done.
  std::function<void(double fraction)> progress;
};

// The default clearance, as a fraction of the smaller part's bounding-box diagonal
// (docs/tolerances.md).
inline constexpr double kDefaultClearanceFraction = 0.05;

// The tolerance the options resolve to for this assembly.
[[nodiscard]] double resolve_tolerance(const Assembly& assembly, const ContactOptions& options);

// COMPLETE-ASSEMBLY (thesis App. A.2): finds all contacts between the parts and records them
// with their point-plane constraints. Candidate pairs come from a BVH over part and face boxes,
// so the cost is near-linear in the number of faces for assemblies whose parts touch few others.
[[nodiscard]] ConnectionGraph complete_assembly(const Assembly& assembly,
                                                const ContactOptions& options = {});

// The thread declarations (indices into assembly.threads) that made no contact threaded: their
// point lies on no cylindrical contact between two parts, so they were ignored — almost always
// a misplaced point or a missing hole (the CLI warns).
[[nodiscard]] std::vector<int> unused_thread_declarations(const Assembly& assembly,
                                                          const ConnectionGraph& graph);

// One warning per cosmetic thread whose size was guessed (Contact::thread_guessed), naming the
// pair, the overlap and the assumed thread: "'bolt 1' and 'plate' overlap by 0.5 on a 6
// diameter cylinder: taken as a cosmetic M6 thread (pitch 1, right-hand; declare the thread to
// say otherwise, or --no-thread-guess)".
[[nodiscard]] std::vector<std::string> guessed_thread_warnings(const Assembly& assembly,
                                                               const ConnectionGraph& graph);

}  // namespace grasp
