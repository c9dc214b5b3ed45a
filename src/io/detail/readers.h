// The individual readers behind load_assembly (include/grasp/io/load.h). Each returns a fully
// built Assembly (names unique, parts in world coordinates, faces covering the mesh) or throws
// grasp::Error naming the file.
#pragma once

#include <TopoDS_Shape.hxx>
#include <filesystem>
#include <string>
#include <vector>

#include "grasp/geom/types.h"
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

// load_assembly(path, options) in a forked child (LoadOptions::isolation): io/isolated_load.cpp.
[[nodiscard]] LoadResult load_isolated(const std::filesystem::path& path,
                                       const LoadOptions& options);

// One part's exact solid, for writers: `shape` in the part's own frame (its CSG tree built, the
// tree's own placements included), `pose` placing it in the assembly. Parts whose `key`s are
// equal have identical trees (the same file and the same JSON), so a writer may store one
// product and place it several times.
struct PartShape {
  std::string name;
  std::string key;
  TopoDS_Shape shape;
  Pose pose;
};

// As above, and also collects every part's solid into `shapes`, in part order. Parts included
// from a file must then come from another .grasp.json (their names and poses composed as the
// loader composes them); a mesh or CAD file throws grasp::Error naming the part.
[[nodiscard]] LoadResult read_grasp_json(const std::filesystem::path& path,
                                         const LoadOptions& options,
                                         std::vector<PartShape>* shapes);

}  // namespace grasp::detail
