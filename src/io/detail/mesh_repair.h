// Repair of mesh-file parts on load (docs/design.md, "Mesh repair on load"): meshes exported by
// surface modellers store each face twice (front and back) and leave seams open by a rounding
// error, which makes the ray-parity inside test blind. The repair drops duplicate triangles,
// welds the cracks and orients each connected piece consistently and outward.
//
//   grasp::detail::MeshRepairs r = grasp::detail::repair_mesh(part.mesh, tolerance);
//   if (r.any()) warnings.push_back(file + ": part '" + part.name + "' repaired: " + describe(r));
#pragma once

#include <string>

#include "grasp/geom/mesh.h"

namespace grasp::detail {

struct MeshRepairs {
  int exact_duplicates = 0;  // triangles dropped that repeat an earlier one, same orientation
  int back_to_back = 0;      // triangles dropped that repeat an earlier one reversed
  int walls = 0;             // kept sides of back-to-back pairs dropped between touching shells
  int cracks_welded = 0;     // boundary vertices merged into another or inserted into an edge
  int flipped = 0;           // kept triangles whose orientation was reversed
  [[nodiscard]] bool any() const {
    return exact_duplicates + back_to_back + walls + cracks_welded + flipped > 0;
  }
};

// Repairs `mesh` in place, in this order:
//  1. drops triangles on the same three vertices as an earlier triangle (the first one is kept,
//     whichever way round it is: of a front and back pair one stays, and step 4 orients it);
//  2. welds cracks: each boundary vertex (on an edge of exactly one triangle) joins the first
//     earlier boundary vertex within `crack_distance`, then each boundary vertex within
//     `crack_distance` of the inside of a boundary edge of another triangle splits that
//     triangle there (a T-junction); step 1 is repeated, since welding can make triangles equal;
//  3. drops walls: a connected set of kept triangles whose reverse was dropped goes too when
//     that leaves fewer border and non-manifold edges around it and none of its edges is a
//     border (two cubes stacked in one part
//     share their common face front and back: the union is closed without it; on a double-sided
//     export dropping the kept side would open the surface, so it stays);
//  4. orients: triangles connected across manifold edges are flipped to agree with the first
//     triangle of their piece; a closed piece is then turned so its signed volume is positive
//     (negative when it lies inside an odd number of other closed pieces: a cavity), an open one
//     so its signed volume about its box centre is positive when that volume is more than 2% of
//     its area times its box diagonal (a box without its lid), else to the side most of its
//     triangles came with (a sheet, or a piece that meets others at non-manifold edges).
// Vertices not on a boundary are never moved, so a closed, consistently oriented mesh comes
// back unchanged. Vertices no triangle uses any more (welded ones) are removed.
MeshRepairs repair_mesh(TriangleMesh& mesh, double crack_distance);

// "12 back-to-back duplicate faces dropped, 8 crack vertices welded, 2 faces flipped": the
// non-zero counts: back-to-back, exact duplicates, walls, cracks, flips.
[[nodiscard]] std::string describe(const MeshRepairs& repairs);

}  // namespace grasp::detail
