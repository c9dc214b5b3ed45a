// The contact rules of COMPLETE-ASSEMBLY (thesis App. A.2, §3.1.3), one function per pair of
// surface types. Each looks at one face of part A and one of part B, given the candidate
// triangle pairs of the two faces from the broad phase, and appends the contacts it finds, seen
// from A (Contact::normal is A's outward normal).
#pragma once

#include <utility>
#include <vector>

#include "contact/detail/features.h"
#include "grasp/contact/connection_graph.h"

namespace grasp::detail {

struct RuleContext {
  const PartFeatures& a;
  const PartFeatures& b;
  double tolerance;          // length
  double angular_tolerance;  // radians
  const std::vector<ThreadDeclaration>& threads;
  bool guess_threads = true;  // ContactOptions::guess_threads
};

using TrianglePairs = std::vector<std::pair<int, int>>;  // (triangle of A, triangle of B)

// Coplanar faces with opposing normals whose regions overlap in positive area; the contact is the
// convex hull of the common region (thesis §3.1.3 face–face).
void planar_contact(const RuleContext& c, int face_a, int face_b, const TrianglePairs& pairs,
                    std::vector<Contact>& out);

// A shaft in a hole of equal radius on a common axis whose surfaces overlap in positive area of
// the unrolled (angle, axial) parameter plane, which rules out the false positive of fig. A.3a.
// Becomes threaded when a declaration lies on the common surface.
void cylindrical_contact(const RuleContext& c, int face_a, int face_b, const TrianglePairs& pairs,
                         std::vector<Contact>& out);

// A shaft lying on a plane along a line of positive length that is on both faces (rules out the
// false positive of fig. A.3b). `a_is_cylinder` says which face is the cylinder.
void cylinder_plane_contact(const RuleContext& c, int face_a, int face_b, bool a_is_cylinder,
                            std::vector<Contact>& out);

// A ball touching a plane at a point inside the plane's face.
void sphere_plane_contact(const RuleContext& c, int face_a, int face_b, bool a_is_sphere,
                          std::vector<Contact>& out);

// A ball against a cylinder, cone, torus or sphere face (a ball in a bore, a seat, a groove, a
// socket; on a shaft, a cone, an O-ring, another ball): points, rings, arcs or a patch, each
// sample with the other face's normal (revolution.cpp). `a_is_sphere` says which face is the
// ball (a convex sphere).
void sphere_curved_contact(const RuleContext& c, int face_a, int face_b, bool a_is_sphere,
                           std::vector<Contact>& out);

// Coaxial surfaces of revolution that touch along circles: a convex torus (an O-ring) on a plane
// ⟂ its axis, in a bore of radius R + r or on a shaft of radius R − r; a taper in a seat of the
// same apex and half-angle. Rings of samples with the faces' normals (revolution.cpp).
void coaxial_contact(const RuleContext& c, int face_a, int face_b, std::vector<Contact>& out);

// A freeform face (FreeformSurface with exact vertex normals) against a face of any type: the
// vertices of each face that lie on the other within the tolerance plus both mesh deflections,
// with opposed exact normals, each a sample with the flatter side's exact normal; at most 24,
// spread by farthest-point selection (freeform.cpp, docs/contacts.md "Freeform faces").
void freeform_contact(const RuleContext& c, int face_a, int face_b, const TrianglePairs& pairs,
                      std::vector<Contact>& out);

// Polyhedral contacts between facets that are not face–face (thesis §3.1.3): a convex edge of
// one part in a planar face of the other (edge–face, also convex edge–concave edge), and a convex
// vertex in a face (vertex–face, also convex vertex–concave edge or vertex). Aligned convex edges
// and vertex–convex-edge touches cannot be described by point-plane constraints (fig. 3.4) and
// are not reported.
void polyhedral_contacts(const RuleContext& c, const TrianglePairs& pairs,
                         std::vector<Contact>& out);

// Point-plane constraints of a contact between link parts a and b (thesis §3.1.3–3.1.4).
void append_constraints(const Contact& contact, int a, int b,
                        std::vector<PointPlaneConstraint>& out);

}  // namespace grasp::detail
