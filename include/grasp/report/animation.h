// The assembly sequence as an animation: where every part is at each moment of the plan, for the
// HTML report (`grasp plan --html`) and the still images (`grasp render`). The rules are in
// docs/report.md ("The animation"); the viewer's JavaScript implements the same formulas and the
// browser test checks it against an independent reading of the plan JSON.
//
//   grasp::SequenceAnimation a = grasp::animate_sequence(assembly, result.sequence);
//   // time tau runs from 0 (nothing assembled) to a.steps.size() (all done); step k plays
//   // during [k, k + 1], its moving side coming in from u = 1 (apart) to u = 0 (in place).
//   Eigen::Isometry3d x = grasp::part_placement(a, part, 2.5);  // halfway through step 2
//
// Conventions: an assembly step is the reverse of a disassembly operation, whose motion is stored
// as disassembly (model/motion.h). step_placement(step, u) is the moving side's placement after a
// fraction u of its removal; u = 1 is far enough that the moving side is clear of the still side
// (by `travel`, below). A part's placement at time tau composes the placements of every step
// whose moving side holds it, the outermost (latest in assembly order) last applied.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "grasp/geom/types.h"
#include "grasp/model/assembly.h"
#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"
#include "grasp/plan/sequence_choice.h"

namespace grasp {

// The frame of a person standing in front of the product, upright (docs/cli.md "Words and the
// up axis"): right is +x, or +y when up lies along x; back = up × right.
struct ViewFrame {
  Vec3 right, back, up;
};
[[nodiscard]] ViewFrame view_frame(UpAxis up);

// One assembly step: the reverse of disassembly operation `operation` of the sequence.
struct AnimationStep {
  int operation = 0;  // index into the disassembly sequence (PlanResult::sequence)
  PartSet moving, still;
  Motion motion;  // as stored: the disassembly motion of the moving side
  // How far the removal goes at u = 1: translation and unspecified: the distance along
  // `direction`; twist: the advance along its axis; rotation: the exit translation after the
  // turn; path: unused (the poses are the motion). Always the clearance of the moving side's
  // vertices from the still side's along that direction, plus a margin (docs/report.md).
  double travel = 0.0;
  // translation: the motion's direction; unspecified: from the still side's centre towards the
  // moving side's (the up axis when they coincide); twist: the axis; rotation: the exit.
  Vec3 direction = Vec3::UnitZ();
  // The point (on the moving side, assembled) whose trajectory is drawn: its bounding box's
  // centre, moved off the axis of a twist or rotation when the centre lies on it.
  Vec3 marker = Vec3::Zero();
};

struct SequenceAnimation {
  std::vector<AnimationStep> steps;  // assembly order: steps[0] is done first
  // Per part: the first step that involves it (on either side); -1 when none does (an assembly of
  // one part, or no sequence). A viewer shows part p from time first_step[p] on.
  std::vector<int> first_step;
};

// One operation as an animation step (`index`: its place in the disassembly sequence, or -1 for an
// AND-arc played alone).
[[nodiscard]] AnimationStep animate_operation(const Assembly& assembly, const Operation& op,
                                              int index = -1);

// The animation of a disassembly sequence (first removal first, as PlanResult::sequence holds
// it). An empty sequence gives no steps and every first_step -1.
[[nodiscard]] SequenceAnimation animate_sequence(const Assembly& assembly,
                                                 const std::vector<Operation>& sequence);

// The moving side's placement after a fraction u ∈ [0, 1] of its removal (u = 0: assembled).
//   translation, unspecified: x + u·travel·direction
//   twist: advance a = u·travel along the axis, turning 2π·a/pitch right-handed about it
//   rotation: for u ≤ ½ the turn by 2u·angle about the axis; after it the exit translation by
//             (2u − 1)·travel along `exit`
//   path: identity, then the poses, each segment an equal share of u (positions linear,
//         rotations by slerp)
[[nodiscard]] Eigen::Isometry3d step_placement(const AnimationStep& step, double u);

// The parameter u of step k at time tau: 1 until the step starts (tau ≤ k), 0 after it ends
// (tau ≥ k + 1), k + 1 − tau in between.
[[nodiscard]] double step_parameter(int k, double tau);

// Where part p is at time tau ∈ [0, steps.size()]: the composition, over the steps whose moving
// side holds p, of step_placement(step, step_parameter(k, tau)), the latest step outermost.
[[nodiscard]] Eigen::Isometry3d part_placement(const SequenceAnimation& animation, int part,
                                               double tau);

// Points of the trajectory of step k's marker from u = 1 to u = 0 (assembly direction), at time
// step k + 1 of the other steps (so inside the subassemblies it is part of): `samples` + 1
// points. A translation gives a segment, a twist a helix, a rotation an arc then a segment.
[[nodiscard]] std::vector<Vec3> marker_trajectory(const SequenceAnimation& animation, int k,
                                                  int samples = 64);

}  // namespace grasp
