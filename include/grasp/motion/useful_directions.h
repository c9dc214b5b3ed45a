// USEFUL-DIRECTIONS (thesis §3.4.1): the translations worth sweeping along, chosen from the shape
// of the local translational freedom cone.
//
//   grasp::TranslationCone t = grasp::translational_freedom(g, s);
//   for (const grasp::Vec3& d : grasp::useful_directions(g, s, t)) { /* VALID-MOTION(s, d) */ }
//
// The candidates, in this order, near-duplicates (angular tolerance) merged keeping the first:
//   1. the extreme rays (the edges of a cone like fig. 3.11; for a half-space, the plane's
//      normal facing into it);
//   2. the cone's central direction, the normalised sum of its extreme rays, when it has two or
//      more (our addition: it breaks every contact at once);
//   3. the directions of the hull edges of the planar contacts between S and A∖S, both ways,
//      that lie in the cone (for a half-space the "perpendicular directions in the bounding
//      plane"; for axis-aligned boxes these are the ±x, ±y, ±z inside the cone), those parallel
//      to a coordinate axis first;
//   4. the lineality basis both ways (a line's two directions; a plane's in-plane axes);
//   5. for the full cone, ±x, ±y, ±z.
// Cost: linear in the contacts' hull vertices times the number of candidates.
#pragma once

#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/part_set.h"
#include "grasp/motion/local_freedom.h"

namespace grasp {

// From the cone and extra in-plane candidate directions `edges` (each tried both ways; not
// necessarily unit). Unit results.
[[nodiscard]] std::vector<Vec3> useful_directions(const TranslationCone& cone,
                                                  const std::vector<Vec3>& edges,
                                                  const FreedomOptions& options = {});
// With the edges taken from the planar contacts between S and A∖S in g.
[[nodiscard]] std::vector<Vec3> useful_directions(const ConnectionGraph& g, const PartSet& s,
                                                  const TranslationCone& cone,
                                                  const FreedomOptions& options = {});
// S against T (disjoint) inside the subassembly S ∪ T.
[[nodiscard]] std::vector<Vec3> useful_directions(const ConnectionGraph& g, const PartSet& s,
                                                  const PartSet& t, const TranslationCone& cone,
                                                  const FreedomOptions& options = {});

}  // namespace grasp
