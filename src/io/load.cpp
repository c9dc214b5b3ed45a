#include "grasp/io/load.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "grasp/model/error.h"
#include "io/detail/readers.h"

namespace grasp {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::optional<PartsPolicy> parse_parts_policy(std::string_view text) {
  if (text == "auto") return PartsPolicy::automatic;
  if (text == "components") return PartsPolicy::components;
  if (text == "bodies") return PartsPolicy::bodies;
  return std::nullopt;
}

std::string_view to_string(PartsPolicy policy) {
  switch (policy) {
    case PartsPolicy::automatic:
      return "auto";
    case PartsPolicy::components:
      return "components";
    case PartsPolicy::bodies:
      return "bodies";
  }
  return "auto";
}

const std::vector<std::string>& supported_extensions() {
  static const std::vector<std::string> extensions = {".grasp.json", ".step", ".stp", ".iges",
                                                      ".igs",        ".brep", ".obj", ".stl",
                                                      ".ply",        ".gltf", ".glb"};
  return extensions;
}

std::string isolated_reader_name(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return "the mesh reader (Assimp)";
  const std::string name = lower(path.filename().string());
  if (ends_with(name, ".grasp.json")) return "the .grasp.json reader (OpenCASCADE for its solids)";
  if (ends_with(name, ".step") || ends_with(name, ".stp")) return "the STEP reader (OpenCASCADE)";
  if (ends_with(name, ".iges") || ends_with(name, ".igs")) return "the IGES reader (OpenCASCADE)";
  if (ends_with(name, ".brep")) return "the BREP reader (OpenCASCADE)";
  if (ends_with(name, ".stl")) return "the STL reader (Assimp)";
  if (ends_with(name, ".gltf") || ends_with(name, ".glb")) return "the glTF reader (Assimp)";
  return {};  // OBJ and PLY (our own readers), or an unknown type refused below
}

LoadResult load_assembly(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(file, "no such file or directory");
  if (options.isolation.enabled && !isolated_reader_name(path).empty())
    return detail::load_isolated(path, options);
  if (std::filesystem::is_directory(path, ec)) return detail::read_mesh_directory(path, options);
  const std::string name = lower(path.filename().string());
  if (ends_with(name, ".grasp.json")) return detail::read_grasp_json(path, options);
  for (const char* ext : {".step", ".stp", ".iges", ".igs", ".brep"}) {
    if (ends_with(name, ext)) return detail::read_cad_file(path, options);
  }
  for (const char* ext : {".obj", ".stl", ".ply", ".gltf", ".glb"}) {
    if (ends_with(name, ext)) return detail::read_mesh_file(path, options);
  }
  std::string list;
  for (const std::string& e : supported_extensions()) list += (list.empty() ? "" : ", ") + e;
  throw Error(file, "unknown file type '" + path.extension().string() + "' (GRASP reads " + list +
                        ", or a directory of mesh files)");
}

void validate_mesh_part(const Part& part, const std::string& source,
                        std::vector<std::string>& warnings) {
  if (part.mesh.triangles.empty())
    throw Error(source, "part '" + part.name + "' has an empty mesh");
  for (const Vec3& v : part.mesh.vertices) {
    if (!v.allFinite()) {
      throw Error(source, "part '" + part.name + "' has a non-finite (NaN or infinite) coordinate");
    }
  }
  const MeshTopology topo(part.mesh);
  if (topo.border_edges() > 0) {
    warnings.push_back(source + ": part '" + part.name + "' is an open mesh (" +
                       std::to_string(topo.border_edges()) +
                       " border edges); contacts are found, interference is judged as if its holes "
                       "were closed");
  }
}

}  // namespace grasp
