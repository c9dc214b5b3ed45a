// Generated test products for the sequencer (thesis ch. 3–4), each built so that its AND/OR
// graph can be counted by hand:
//   - chip_board(n): a board with n chips on top, no two chips touching: every chip comes off
//     upwards in any order, so nodes = 2^n + n, AND-arcs = n·2^(n−1), AND-trees = n!.
//   - sandwich_voxels(n): fig. 4.1's sandwich, a row of n tongue-and-groove pieces in a tray
//     under a lid: only {lid} and {tray} come away from the whole, while ~2^n connected
//     partitionings are candidates; each plate's side walls hold the pieces in y.
//   - rotation_channel(): an arc-shaped slider held in translation by a curved channel (inner
//     and outer walls, base, lid over the channel), freed only by turning about the channel's
//     axis until it is out from under the lid (figs. 3.13–3.14 in spirit).
#pragma once

#include "grasp/model/assembly.h"
#include "support/voxels.h"

namespace grasp::test {

// Part 0 "board" [0, 4n + 1] × [0, 4] × [−1, 0]; part i "chip<i>" (i = 1…n) the box
// [4i − 3, 4i − 1] × [1, 3] × [0, 1]: chips 2 apart, each resting on the board.
[[nodiscard]] Assembly chip_board(int chips);

// Cells (x, y, z) of a (3n + 2) × 4 × 5 grid. Parts: 0 tray (floor z = 0, end walls x = 0 and
// x = 3n + 1 for z = 1…3, side walls y = 0 and y = 3 for z = 1, 2), 1 lid (the whole layer
// z = 4 and, between the end walls, its lips y = 0 and y = 3 at z = 3), 2 + i
// piece i (i = 0…n−1): columns x = 3i + 1 … 3i + 3 inside the walls (y = 1, 2; z = 1…3), where
// the column x = 3i + 3 (i < n − 1) is shared: piece i owns its middle cell (z = 2, the tongue),
// piece i + 1 its cells at z = 1 and z = 3 (the groove's lips). Neighbours thus block each other
// in z both ways and in x one way; the tray's end walls and the lid do the rest. Either plate's
// side walls hold the pieces in y, so the pieces come apart only once both plates are gone (or,
// under the lid alone, by sliding off its ends in x): the full graph stays polynomial while
// every node with a plate and k pieces has ~2^k connected partitionings.
[[nodiscard]] VoxelAssembly sandwich_voxels(int pieces);

// Axis z through the origin. base [−30, 30]² × [−2, 0]; inner wall r 5…10, outer wall
// r 20…25, both z 0…5 over φ ∈ [−90°, 90°]; lid r 5…25, z 5…7 over the same φ; slider r 10…20,
// z 0…5, φ ∈ [−20°, 20°]. Parts in that order: base, inner, outer, lid, slider.
[[nodiscard]] Assembly rotation_channel();

}  // namespace grasp::test
