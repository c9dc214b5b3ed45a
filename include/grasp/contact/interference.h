// Interference check: parts that interpenetrate by more than the length tolerance.
//
//   for (const grasp::Interference& i : grasp::find_interferences(assembly))
//     std::cerr << assembly.parts[i.a].name << " and " << assembly.parts[i.b].name
//               << " interpenetrate by about " << i.depth << '\n';
//   grasp::record_interferences(graph, found);  // planning anyway: the overlaps join the graph
//
// Touching (coplanar faces, an edge on a face, a shaft in a hole of equal radius) is not
// interference. Detection uses the parts' meshes, so a curved surface is compared within its
// mesh deflection; the reported depth is an estimate (the largest distance found from a point
// of one part, inside the other, to the other's surface).
#pragma once

#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"

namespace grasp {

struct Interference {
  int a = -1, b = -1;  // a < b
  double depth = 0.0;  // estimated penetration depth, in model units
};

// Pairs (a < b) that interpenetrate by more than the tolerance, sorted by (a, b).
[[nodiscard]] std::vector<Interference> find_interferences(const Assembly& assembly,
                                                           const ContactOptions& options = {});

// Records each interference on its pair's link, for planning anyway (--allow-interference): an
// `interference` contact with the depth and no constraint. A clearance link of the pair (the
// automatic clearance links overlapping islands with a gap of 0) becomes an interference link; a
// link of real contacts keeps them and gains the record; a pair without a link gets one, since
// parts that overlap are as connected as parts that touch. Links stay sorted by (a, b).
void record_interferences(ConnectionGraph& graph, const std::vector<Interference>& found);

// The interferences not explained by a cosmetic thread of the graph (Contact::thread_overlap):
// a bolt drawn at its nominal diameter in a tap-drill hole overlaps it by about half the pitch,
// which is not an error; a pair that overlaps deeper than its thread (by more than the
// tolerance, both mesh deflections and a quarter of the thread's overlap for the depth
// estimate) stays.
[[nodiscard]] std::vector<Interference> unexplained_interferences(
    const Assembly& assembly, const ConnectionGraph& graph, std::vector<Interference> found);

}  // namespace grasp
