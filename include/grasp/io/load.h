// Reading assemblies from files; the loader is chosen by the file's extension.
//
//   grasp::LoadResult r = grasp::load_assembly("engine.step");
//   for (const std::string& w : r.warnings) std::cerr << "warning: " << w << '\n';
//
// Formats: STEP (.step/.stp, AP203/214/242, assemblies through XCAF), IGES (.iges/.igs),
// OpenCASCADE BREP (.brep), meshes through Assimp (.obj, .stl, .ply, .gltf, .glb), a directory of
// mesh files (one part per file, named by the file stem), and GRASP's own assembly description
// (.grasp.json, docs/grasp-json.md). Every loader produces the same Assembly: named parts with a
// world-space mesh, analytic faces where the source has them, and a pose.
// Bad input throws grasp::Error naming the file (and the part, line and column where known).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/model/assembly.h"
#include "grasp/model/tolerances.h"

namespace grasp {

// What a part is in a B-rep file (STEP, IGES, BREP), whose components (XCAF leaves: a product
// instance; for IGES and BREP the whole file) may hold several solid bodies:
//   automatic   bodies of one component that overlap in volume or share a face (a spring's coil
//               and legs) are fused into one rigid part named after the component; disjoint
//               bodies (a case's top, plate and bottom) are separate parts named by their body
//               names (the component's name where a body has none or a generic one)
//   components  one part per component, all its bodies together, named after the component
//   bodies      one part per solid, each named after its component (numbered: name, name-2, ...)
// Files with one solid per component give the same parts under all three.
enum class PartsPolicy { automatic, components, bodies };

// "auto", "components", "bodies" (the command line's spelling); nullopt for anything else.
[[nodiscard]] std::optional<PartsPolicy> parse_parts_policy(std::string_view text);
[[nodiscard]] std::string_view to_string(PartsPolicy policy);

struct LoadOptions {
  // How the bodies of a B-rep component become parts (default: automatic).
  PartsPolicy parts = PartsPolicy::automatic;
  // Meshing of exact (B-rep) surfaces: largest chord deviation, as a fraction of the part's
  // bounding-box diagonal (default 0.1%), and largest angle between adjacent facets (radians).
  double relative_deflection = 1e-3;
  double angular_deflection = 0.35;
  // Called now and then during long loads with a short description and a fraction in [0, 1].
  std::function<void(const std::string& stage, double fraction)> progress;
  // Run the readers we did not write (OpenCASCADE: STEP, IGES, BREP and the CSG of .grasp.json;
  // Assimp: STL, PLY, glTF, GLB and directories of them) in a child process, so that a crash, a
  // hang or a runaway allocation inside them becomes a grasp::Error naming the file and the
  // reader (docs/robustness.md). POSIX fork: call it before the program starts threads. OBJ is
  // our own reader and is never isolated.
  struct Isolation {
    bool enabled = false;
    // Time limit of the child; 0: 60 s plus 10 s per MB of input.
    double seconds = 0.0;
    // Address-space limit of the child in bytes; 0: the machine's physical memory.
    std::size_t memory_bytes = 0;
  } isolation;
};

struct LoadResult {
  Assembly assembly;
  std::vector<std::string> warnings;  // non-fatal problems (open mesh, renamed duplicate, ...)
};

[[nodiscard]] LoadResult load_assembly(const std::filesystem::path& path,
                                       const LoadOptions& options = {});
// Whether load_assembly isolates this path's reader when options.isolation.enabled, and the
// reader's name for messages ("the STEP reader (OpenCASCADE)"); empty for our own readers.
[[nodiscard]] std::string isolated_reader_name(const std::filesystem::path& path);

// The extensions load_assembly understands, lower case with the dot (".step", ".grasp.json").
[[nodiscard]] const std::vector<std::string>& supported_extensions();

// Derives planar faces of a mesh-only part by merging edge-adjacent, coplanar facets (within
// `tolerance` of the seed facet's plane and an angle of at most `angular_tolerance`). Each
// non-planar facet group becomes a FreeformSurface face. Replaces part.faces.
void derive_faces_from_facets(Part& part, double tolerance, double angular_tolerance = kAngularTolerance);

// Recognises cylinders, cones, spheres and tori among the planar faces derive_faces_from_facets
// gave a mesh-only part: faces joined across edges that turn by less than 30° are grouped, and a
// group becomes one CylindricalSurface, ConicalSurface, SphericalSurface or ToroidalSurface face
// (from_facets, its fit_error set) when it passes the acceptance test of docs/contacts.md
// ("Curved faces of meshes"). Raises part.mesh_deflection to the largest chord height plus fit
// error of the fitted faces, as for a CAD surface meshed with that deflection. `tolerance` is the
// length tolerance. Returns the number of faces fitted.
int fit_curved_faces(Part& part, double tolerance);

// Checks a freshly loaded mesh part: throws for an empty mesh or non-finite coordinates; adds a
// warning for an open or non-manifold mesh. `source` names the file for messages.
void validate_mesh_part(const Part& part, const std::string& source,
                        std::vector<std::string>& warnings);

}  // namespace grasp
