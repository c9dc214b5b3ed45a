// Our own PLY reader (docs/robustness.md): Assimp's crashed on a large share of damaged files
// (the fuzzer's workers died on one input in ten) and spent minutes on a list length of 35
// digits. This one reads ASCII and both binary encodings by the header's structure
// (parse_ply_header), every count bounded by the bytes left, every index checked.
#pragma once

#include <string>
#include <string_view>

#include "grasp/geom/mesh.h"

namespace grasp::detail {

// The mesh of a PLY file's text: the `vertex` element's x, y, z (any numeric type) and the
// `face` element's `vertex_indices` (or `vertex_index`) lists, polygons fanned into triangles,
// faces of fewer than three corners skipped; every other element and property read past.
// Throws grasp::Error(file, ...) naming the element, its number and the line (ASCII) or byte
// offset (binary) of any damage.
[[nodiscard]] TriangleMesh read_ply_text(std::string_view text, const std::string& file);

}  // namespace grasp::detail
