// Whether a subassembly stands under gravity where it is in the product (`grasp plan --stable`):
// the opt-in filter of the subassemblies of the AND/OR graph that the thesis' sequencers leave to
// stability reasoning (fig. 6.5(a): every part free, one stable order; §7.2's test of the locally
// free subassemblies against gravity). The model, a necessary condition only (docs/planning.md,
// "Stability"):
//   - gravity is −up (`--up`, else the file's up axis, else +z is up);
//   - the product is built on a fixture in its assembled pose: the base parts — those whose
//     lowest point lies on the product's lowest plane (within the length tolerance), or the
//     parts named by `--base` — are held, and a part is held up by another when one of their
//     point-plane constraints (ch. 3) forbids it to move along gravity;
//   - parts without a real contact (a clearance link — a fit with play — an interference, or no
//     link at all) hold one another up when one, falling along gravity by at most the pair's
//     clearance distance (kDefaultClearanceFraction of the smaller bounding-box diagonal), lands
//     on the other (some sample of its faces — centroid, points near the corners and edge
//     midpoints — meets the other's faces): a pin with play in a bore rests on it; two parts that
//     overlap, seen along gravity, only where no sample falls (two bars crossing with play) are
//     taken as not resting; of two interpenetrating parts (planned
//     with --allow-interference) the one whose lowest point is higher is held by the other;
//   - a subassembly of two or more parts stands when each of its parts is held up, through a
//     chain of such contacts inside the subassembly, by one of its base parts: no set of its
//     parts is locally free to translate along gravity. One part alone always stands (it is
//     held while it is moved in). A subassembly without a base part does not stand.
// Friction, tipping and rotations are not modelled: a part on a slope is taken as held, a part
// that could only tip over is taken as standing.
//
//   grasp::Stability s(context);          // context.request().stability.on
//   if (!s.stands(node)) ...               // s.falling(node): the parts that would fall
#pragma once

#include <vector>

#include "grasp/geom/types.h"
#include "grasp/model/part_set.h"

namespace grasp {

class PlanningContext;

class Stability {
 public:
  // From the context's connection graph and request (up axis, base names); the default base
  // needs the assembly's geometry (throws grasp::Error without it, or for a base index out of
  // range).
  explicit Stability(const PlanningContext& context);

  [[nodiscard]] bool stands(const PartSet& parts) const { return falling(parts).empty(); }
  // The parts of `parts` that are not held up by one of its base parts (empty when it stands;
  // always empty for one part).
  [[nodiscard]] PartSet falling(const PartSet& parts) const;
  [[nodiscard]] const PartSet& base() const { return base_; }
  [[nodiscard]] const Vec3& gravity() const { return gravity_; }

 private:
  Vec3 gravity_;
  PartSet base_;
  // Pairs without a real contact: p is held by q when, falling, it lands on q within the pair's
  // clearance distance. `touching[p]`: the parts with a real contact with p.
  void hold_with_play(const PlanningContext& context, const std::vector<PartSet>& touching);

  // holds_[q]: the parts q holds up (their contacts with q forbid them to move along gravity, or
  // they rest on q with play).
  std::vector<PartSet> holds_;
};

}  // namespace grasp
