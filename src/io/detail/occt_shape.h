// OpenCASCADE B-rep solids → GRASP parts: a closed, outward-oriented triangle mesh plus one
// analytic face per B-rep face, as the thesis' Vantage kept "a parametric description of the
// original surface" next to its polyhedral approximation (thesis App. A.1).
//
//   std::vector<grasp::Part> parts;
//   for (const TopoDS_Shape& s : grasp::detail::solids_of(shape, file, warnings))
//     if (auto p = grasp::detail::solid_to_part(s, "lid", file, options, warnings)) ...
//
// Meshing costs O(faces + triangles); the chord deviation is LoadOptions::relative_deflection
// times the solid's bounding-box diagonal, so the mesh is within that distance of the surface.
#pragma once

#include <TopoDS_Shape.hxx>
#include <optional>
#include <string>
#include <vector>

#include "grasp/io/load.h"
#include "grasp/model/assembly.h"

namespace grasp::detail {

// Converts one solid (already in world placement, its Location included) into a part named
// `name`: mesh welded along shared edges, faces classified as plane / cylinder / cone / sphere /
// freeform, mesh_deflection set, from_cad = true. A solid with no faces yields no part and a
// warning naming the part. A face BRepMesh leaves without triangles is meshed again, healed
// with ShapeFix, or triangulated flat from its boundary (one warning for the part naming every
// such face and how), else skipped with a warning naming it: the mesh then has a hole (docs/
// cli.md, "Faces the mesher cannot mesh"). Throws grasp::Error (naming `source` and the part)
// when BRepMesh fails on the whole solid, or no face could be meshed.
[[nodiscard]] std::optional<Part> solid_to_part(const TopoDS_Shape& solid, const std::string& name,
                                                const std::string& source,
                                                const LoadOptions& options,
                                                std::vector<std::string>& warnings);

// The solids of a shape (a solid, a compsolid, a compound, nested compounds), in the shape's
// order. When the shape holds faces but no solid (a surface model, typical of IGES), they are
// sewn into closed shells and made into solids; throws grasp::Error("<source>", "<what> surface
// model could not be sewn into a closed solid: ...") when that fails. `what` names the format
// for the message ("IGES", "STEP", ...).
[[nodiscard]] std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape,
                                                  const std::string& source,
                                                  const std::string& what);

// Detaches OpenCASCADE's default message printers (it reports STEP/IGES progress on standard
// output), once per process: the library never prints. Called by every OpenCASCADE reader.
void silence_opencascade();

}  // namespace grasp::detail
