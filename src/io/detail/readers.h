// The individual readers behind load_assembly (include/grasp/io/load.h). Each returns a fully
// built Assembly (names unique, parts in world coordinates, faces covering the mesh) or throws
// grasp::Error naming the file.
#pragma once

#include <filesystem>

#include "grasp/io/load.h"

namespace grasp::detail {

// STEP (.step/.stp), IGES (.iges/.igs) and OpenCASCADE BREP (.brep) through OpenCASCADE.
[[nodiscard]] LoadResult read_cad_file(const std::filesystem::path& path, const LoadOptions& options);

// OBJ, STL, PLY, glTF/GLB through Assimp.
[[nodiscard]] LoadResult read_mesh_file(const std::filesystem::path& path, const LoadOptions& options);

// A directory of mesh files: one part per file, named by the file stem (files in name order).
[[nodiscard]] LoadResult read_mesh_directory(const std::filesystem::path& dir,
                                             const LoadOptions& options);

// GRASP's assembly description (.grasp.json, docs/grasp-json.md).
[[nodiscard]] LoadResult read_grasp_json(const std::filesystem::path& path, const LoadOptions& options);

}  // namespace grasp::detail
