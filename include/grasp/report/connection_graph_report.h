// Writers for the connection graph: the JSON of `grasp contacts --json` (docs/design.md) and a
// description in words in the manner of the thesis' fig. A.4.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/assembly.h"

namespace grasp {

// {"assembly", "parts", "links": [{"parts", "constraints", "contacts": [...]}], ...}
[[nodiscard]] nlohmann::ordered_json connection_graph_json(const Assembly& assembly,
                                                           const ConnectionGraph& graph);
void write_connection_graph_text(std::ostream& out, const Assembly& assembly,
                                 const ConnectionGraph& graph);
// Graphviz DOT of the connection graph (thesis fig. 4.4a): a node per part, an edge per link
// labelled with its contact types ("planar ×2, threaded").
void write_connection_graph_dot(std::ostream& out, const Assembly& assembly,
                                const ConnectionGraph& graph);
// Fixed-format JSON text (deterministic: insertion order, shortest round-trip numbers).
[[nodiscard]] std::string dump_json(const nlohmann::ordered_json& j);

}  // namespace grasp
