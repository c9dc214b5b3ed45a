// An independent checker of disassembly motions, for the soundness tests of the Sequencer
// (thesis ch. 3, §3.4): it shares no code with src/sweep or src/contact — only the geometry value
// types, the meshes and the BVH of grasp/geom — and decides by sampling the motion finely and
// testing the posed triangles of every (moving part, still part) pair at each sample.
//
//   grasp::test::SeparationCheck c = grasp::test::check_separation(assembly, moving, still, m);
//   EXPECT_TRUE(c.ok) << c.failure;   // which sample, which parts, which triangles
//
// Motion semantics are those of include/grasp/model/motion.h, implemented here from the header's
// text alone: translation to infinity along the unit direction; twist = screw about
// (axis_point, axis) advancing along +axis by |pitch| per full turn, turning right-handed about
// +axis when pitch > 0 (left-handed when < 0); rotation = right-handed about +axis through
// axis_point by `angle`, then translation along `exit` to infinity.
//
// The collision rule (why touching never counts and a real crossing does). Let
// τ = relative_tolerance · (assembly bounding-box diagonal) + the two parts' mesh_deflection.
// Erode every triangle of a part by e = relative_tolerance·diagonal/2 + that part's
// mesh_deflection (so a pair's two erosions add up to its τ): move it e against its outward
// normal and move its edges e inwards in its plane (a triangle of inradius ≤ e vanishes). A
// moving triangle A and a still triangle B collide when their eroded copies intersect, decided
// by CGAL's exact Epick triangle-triangle predicate. This is the triangle-level form of "the two
// solids, each eroded, still overlap", i.e. they overlap by more than τ.
// Touching never counts: faces in contact (coplanar and overlapping, meeting along an edge or at
// a point, overlapping by less than τ in any direction, or a facetted shaft sliding in a hole of
// the same nominal radius, whose facets cross each other's planes by at most the sag, which is at
// most the parts' mesh_deflection) are pulled apart by the two erosions, which move each surface
// τ/2 into its own solid and each face boundary τ/2 back.
// A real crossing does: when an edge of one part is driven a depth d through a face of the other,
// the erosions take back at most e_A·(sin θ + cos θ) + e_B ≤ 1.42τ of that depth (θ: the angle
// of the crossing face), so at d = 10τ the eroded triangles still cross, unless the crossing runs
// within e of a triangulation edge for its whole length (then the neighbouring triangle of the
// same face sees it). A part wholly inside another with no crossing triangles is caught by the
// containment test: a vertex of one part more than τ from every triangle of the other and inside
// it by ray parity (the majority of three generic rays, exact ray-triangle predicates).
// Sampling starts at the assembled pose (which must itself be free of collisions). The step moves
// no point of the moving set by more than `step_fraction` times the smallest extent of the parts
// involved (so a feature thinner than that could be stepped over), with at most `max_samples`
// samples (then the step grows; SeparationCheck::step says how large it was: a long screw motion
// of small pitch is then sampled more coarsely in angle than in advance). A translation (and a
// rotation's exit) is followed until the moving set's projection on the direction lies beyond
// the still set's, a twist until the moving set's axial range lies beyond the still set's (from
// there on no contact is possible any more), and in both cases on until the moving set's box has
// cleared the still set's along the coordinate axis where the direction is largest. At the last
// sample the two sets' bounding boxes must be disjoint (the final separation).
// Cost: samples × (a BVH of the posed moving triangles, the pairs of overlapping boxes, and the
// vertices of either part inside the other's box × a distance query and three ray queries).
#pragma once

#include <string>

#include "grasp/model/assembly.h"
#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"

namespace grasp::test {

struct SeparationCheckOptions {
  double relative_tolerance = 1e-6;  // τ's share of the assembly's bounding-box diagonal
  double step_fraction = 1.0 / 8.0;  // of the smallest extent of the parts involved
  int max_samples = 4000;            // per motion; the step grows beyond it
};

struct SeparationCheck {
  bool ok = false;
  std::string failure;     // empty when ok: the sample, the parts and the triangles that collide
  int samples = 0;         // poses tested
  double step = 0.0;       // largest displacement of a moving point between two samples
  double tolerance = 0.0;  // the relative share of τ (the parts' deflections are added per pair)
};

// Whether `moving` travelling along `m` separates from `still` (disjoint, non-empty sets of
// `assembly`'s parts; parts in neither are absent). Throws std::invalid_argument for a motion
// that cannot be sampled (path, unspecified) or empty / overlapping sets.
[[nodiscard]] SeparationCheck check_separation(const Assembly& assembly, const PartSet& moving,
                                               const PartSet& still, const Motion& m,
                                               const SeparationCheckOptions& options = {});

}  // namespace grasp::test
