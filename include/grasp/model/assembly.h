// Parts, assemblies and declarations (thesis §2.3, App. A.1).
//
//   grasp::Assembly a = grasp::load_assembly("data/assemblies/simple.grasp.json").assembly;
//   for (const grasp::Part& p : a.parts) std::cout << p.name << ' ' << p.mesh.triangles.size();
//
// Parts are stored in world coordinates: the mesh and analytic faces are already placed by the
// part's pose, which is kept for reporting and for writing the model back out.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/geom/surface.h"
#include "grasp/geom/types.h"

namespace grasp {

struct Part {
  std::string name;
  TriangleMesh mesh;                // world coordinates, outward-oriented
  std::vector<AnalyticFace> faces;  // cover the mesh's triangles (each triangle in one face)
  Pose pose;                        // placement of the part's own frame in the world
  // Largest distance between the mesh and the exact surface it approximates (0 for a mesh
  // that is the part's exact geometry); contact and interference tests widen by it.
  double mesh_deflection = 0.0;
  bool from_cad = false;  // analytic faces come from an exact (B-rep) model
};

enum class Hand { right, left };

// A threaded contact, declared because threads are not modelled geometrically (App. A.1): a
// point on the threaded surfaces, the pitch (advance per turn, in the model's length unit) and
// the hand. Contact detection turns a cylindrical contact through this point into a threaded one.
struct ThreadDeclaration {
  Vec3 point = Vec3::Zero();
  double pitch = 0.0;
  Hand hand = Hand::right;
};

// How two parts are joined so that they never come apart.
enum class FixedKind { glued, press_fit, welded };
// "glued", "press-fit", "welded" (the .grasp.json names).
[[nodiscard]] std::string_view to_string(FixedKind kind);
// The kind with that name; throws grasp::Error naming the choices otherwise.
[[nodiscard]] FixedKind parse_fixed_kind(std::string_view name);

// Two parts that are never separated (glued, press-fit, welded).
struct FixedPair {
  int a = -1, b = -1;
  FixedKind kind = FixedKind::glued;
};

// Which world axis points up, for the plan in words (`grasp plan --up`; docs/cli.md "Words
// and the up axis"). The geometry never depends on it.
enum class UpAxis { plus_x, minus_x, plus_y, minus_y, plus_z, minus_z };
// "+x", "-x", "+y", "-y", "+z", "-z".
[[nodiscard]] std::string_view to_string(UpAxis up);
// "+x" ... "-z", and "x", "y", "z" for the positive axes; throws grasp::Error naming the
// choices otherwise.
[[nodiscard]] UpAxis parse_up_axis(std::string_view name);
// The unit vector along the axis ((0, 1, 0) for +y).
[[nodiscard]] Vec3 up_vector(UpAxis up);

struct Assembly {
  std::string name;
  std::string source;  // file it was read from, for messages
  // The up axis the file declares: +y for glTF/GLB (the glTF 2.0 specification, §3.4
  // "Coordinate System and Units"), a .grasp.json's "up" field; unset when the format says
  // nothing (reports then take +z).
  std::optional<UpAxis> up;
  std::vector<Part> parts;
  std::vector<ThreadDeclaration> threads;
  std::vector<FixedPair> fixed;

  [[nodiscard]] Box3 bounding_box() const;
  // Index of the part with this name, or -1.
  [[nodiscard]] int find_part(const std::string& name) const;
};

// Makes part names unique by appending "-2", "-3", ... to repeats (in order of appearance).
// Returns the renamings done, as "old -> new" strings, for warnings.
std::vector<std::string> make_names_unique(std::vector<Part>& parts);

}  // namespace grasp
