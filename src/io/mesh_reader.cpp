// Mesh files as assemblies (thesis App. A.1 reads polyhedral parts; we read today's mesh
// formats): OBJ through our own reader, STL, PLY and glTF/GLB through Assimp, and directories
// of such files (one part per file).
//
// OBJ is read here rather than through Assimp because Assimp 5.2 cuts object names at the first
// blank ("o left bracket" becomes "left"), files the faces of a re-opened object under whatever
// group came last, and stores coordinates as float; part names are a contract (docs/design.md) and
// a face in the wrong part is a wrong blocking graph. Every reader yields raw parts in world
// coordinates; finish() welds them, validates them and derives their planar faces and
// the cylinders, cones and spheres their facets approximate (curved_facets.cpp).
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/geom/mesh.h"
#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "io/detail/mesh_repair.h"
#include "io/detail/ply.h"
#include "io/detail/precheck.h"
#include "io/detail/readers.h"

namespace grasp::detail {
namespace {

namespace fs = std::filesystem;

// Vertices closer than this fraction of the assembly's bounding-box diagonal are the same vertex
// (mesh files repeat a vertex per face corner); faces are planar within kFaceTolerance.
// Boundary vertices closer than kCrackTolerance (the default length tolerance, which the contact
// rules would treat as coincident anyway) are welded across cracks by repair_mesh.
constexpr double kWeldTolerance = 1e-9;
constexpr double kFaceTolerance = 1e-6;
constexpr double kCrackTolerance = 1e-6;

struct RawPart {
  std::string name;
  TriangleMesh mesh;  // world coordinates, one vertex per corner allowed
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool is_gltf_extension(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  return ext == ".gltf" || ext == ".glb";
}

// glTF is y-up by its specification (glTF 2.0 §3.4, "Coordinate System and Units"), and Assimp
// keeps the file's coordinates; the other mesh formats say nothing about up.
std::optional<UpAxis> declared_up(const std::vector<fs::path>& files) {
  if (files.empty() || !std::all_of(files.begin(), files.end(), is_gltf_extension))
    return std::nullopt;
  return UpAxis::plus_y;
}

bool is_mesh_extension(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  return ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".gltf" || ext == ".glb";
}

// Assimp's messages can span lines; the CLI prints one line per error.
std::string one_line(const std::string& message) {
  std::string out;
  for (const char c : message) {
    const bool blank = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (blank) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.empty() ? "unknown error" : out;
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
  };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open the file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---------------------------------------------------------------------------------------------
// OBJ

// Splits a polygon into triangles by ear clipping in the plane of its Newell normal, so that
// concave faces (an L-shaped cap written as one `f` line) are covered exactly. O(n²) per polygon.
void triangulate_polygon(const std::vector<int>& poly, const std::vector<Vec3>& vertices,
                         std::vector<std::array<int, 3>>& out) {
  if (poly.size() == 3) {
    out.push_back({poly[0], poly[1], poly[2]});
    return;
  }
  Vec3 normal = Vec3::Zero();
  for (size_t i = 0; i < poly.size(); ++i) {
    normal += vertices[poly[i]].cross(vertices[poly[(i + 1) % poly.size()]]);
  }
  std::vector<int> rest = poly;
  if (normal.norm() > 0.0) {
    normal.normalize();
    const Vec3 u = any_perpendicular(normal);
    const Vec3 v = normal.cross(u);
    auto at = [&](int i) { return Vec2(u.dot(vertices[i]), v.dot(vertices[i])); };
    auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
    while (rest.size() > 3) {
      const size_t n = rest.size();
      bool clipped = false;
      for (size_t i = 0; i < n && !clipped; ++i) {
        const Vec2 a = at(rest[(i + n - 1) % n]), b = at(rest[i]), c = at(rest[(i + 1) % n]);
        if (cross(b - a, c - b) <= 0.0) continue;  // reflex or flat corner: not an ear
        // Another vertex inside the ear or on its boundary (a reflex vertex on the diagonal)
        // would make the triangles overlap; copies of the ear's own corners do not count.
        bool empty = true;
        for (size_t j = 0; j < n && empty; ++j) {
          if (j == i || j == (i + n - 1) % n || j == (i + 1) % n) continue;
          const Vec2 p = at(rest[j]);
          if (p == a || p == b || p == c) continue;
          empty = !(cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 &&
                    cross(a - c, p - c) >= 0.0);
        }
        if (!empty) continue;
        out.push_back({rest[(i + n - 1) % n], rest[i], rest[(i + 1) % n]});
        rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
        clipped = true;
      }
      if (!clipped) break;  // self-intersecting polygon: fall back to a fan for what is left
    }
  }
  for (size_t i = 1; i + 1 < rest.size(); ++i) out.push_back({rest[0], rest[i], rest[i + 1]});
}

bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

std::vector<std::string_view> split_blanks(std::string_view s) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
    if (i > start) tokens.push_back(s.substr(start, i - start));
  }
  return tokens;
}

// One part per object (`o`); in a file without objects, one part per group (`g`); faces before
// the first of them, or in a file with neither, form a part named by the file stem. A name that
// comes back later continues its part, as the format says. Names are the statement's text, only
// trimmed (they may hold blanks). Only geometry is read: v and f; vt, vn, materials, smoothing
// groups, lines and free-form statements are ignored.
std::vector<RawPart> read_obj(const fs::path& path) {
  const std::string file = path.string();
  std::string text = read_bytes(path);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte order mark
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') {
      char where[64];
      std::snprintf(where, sizeof where, "byte 0x%02x at offset %zu", c, i);
      throw Error(file, std::string("not a text OBJ file (binary data: ") + where + ")");
    }
  }
  // Logical lines: a backslash at the end of a line continues it.
  struct Line {
    int number;
    std::string text;
  };
  std::vector<Line> lines;
  {
    int number = 0;
    std::string pending;
    int pending_start = 0;
    std::istringstream in(text);
    std::string raw;
    while (std::getline(in, raw)) {
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      if (pending.empty()) pending_start = number;
      if (!raw.empty() && raw.back() == '\\') {
        raw.pop_back();
        pending += raw + ' ';
        continue;
      }
      pending += raw;
      lines.push_back({pending_start, std::move(pending)});
      pending.clear();
    }
    if (!pending.empty()) lines.push_back({pending_start, std::move(pending)});
  }
  auto keyword_of = [](std::string_view line, std::string_view& rest) {
    line = trim(line);
    const size_t end = line.find_first_of(" \t");
    rest = end == std::string_view::npos ? std::string_view{} : trim(line.substr(end));
    return line.substr(0, end);
  };
  bool has_objects = false;
  for (const Line& line : lines) {
    std::string_view rest;
    if (keyword_of(line.text, rest) == "o") has_objects = true;
  }
  const std::string naming = has_objects ? "o" : "g";
  const std::string stem = path.stem().string();

  std::vector<Vec3> vertices;
  std::vector<std::string> names;
  std::map<std::string, int> part_of_name;
  // Faces per part as polygons of file vertex indices, triangulated once every vertex is known
  // (positive indices may refer ahead).
  struct Polygons {
    std::vector<int> corners;
    std::vector<int> sizes;
  };
  std::vector<Polygons> polygons;
  int current = -1;
  auto select = [&](const std::string& name) {
    auto [it, inserted] = part_of_name.emplace(name, static_cast<int>(names.size()));
    if (inserted) {
      names.push_back(name);
      polygons.emplace_back();
    }
    current = it->second;
  };
  auto fail = [&](int line, const std::string& what) {
    throw Error(file, "line " + std::to_string(line) + ": " + what);
  };
  std::vector<std::pair<int, int>> index_lines;  // (largest index, line) for the range check
  for (const Line& line : lines) {
    std::string_view rest;
    const std::string_view keyword = keyword_of(line.text, rest);
    if (keyword.empty() || keyword.front() == '#') continue;
    if (keyword == "v") {
      const std::vector<std::string_view> tokens = split_blanks(rest.substr(0, rest.find('#')));
      if (tokens.size() < 3) fail(line.number, "vertex with fewer than 3 coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        if (!parse_double(tokens[k], p[k])) {
          fail(line.number, "bad vertex coordinate '" + std::string(tokens[k]) + "'");
        }
      }
      vertices.push_back(p);
    } else if (keyword == "f") {
      const std::vector<std::string_view> tokens = split_blanks(rest.substr(0, rest.find('#')));
      if (tokens.size() < 3) fail(line.number, "face with fewer than 3 vertices");
      int largest = 0;
      if (current < 0) select(stem);
      Polygons& faces = polygons[current];
      for (const std::string_view token : tokens) {
        const std::string_view index_text = token.substr(0, token.find('/'));
        int index = 0;
        const auto [end, ec] =
            std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
        if (ec != std::errc() || end != index_text.data() + index_text.size() || index == 0) {
          fail(line.number, "bad face vertex '" + std::string(token) + "'");
        }
        if (index < 0) {
          index += static_cast<int>(vertices.size()) + 1;
          if (index < 1)
            fail(line.number,
                 "face vertex '" + std::string(token) + "' is before the first vertex");
        }
        largest = std::max(largest, index);
        faces.corners.push_back(index - 1);
      }
      faces.sizes.push_back(static_cast<int>(tokens.size()));
      index_lines.emplace_back(largest, line.number);
    } else if (keyword == naming) {
      select(rest.empty() ? stem : std::string(rest));
    }
  }
  for (const auto& [largest, number] : index_lines) {
    if (largest > static_cast<int>(vertices.size())) {
      fail(number, "face refers to vertex " + std::to_string(largest) + " but the file has only " +
                       std::to_string(vertices.size()) + " vertices");
    }
  }

  std::vector<RawPart> parts;
  std::vector<int> local(vertices.size(), -1);
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> polygon;
  for (size_t i = 0; i < names.size(); ++i) {
    if (polygons[i].sizes.empty()) continue;  // a declared object without faces (lines, points)
    triangles.clear();
    auto corner = polygons[i].corners.begin();
    for (const int size : polygons[i].sizes) {
      polygon.assign(corner, corner + size);
      corner += size;
      triangulate_polygon(polygon, vertices, triangles);
    }
    RawPart part{names[i], {}};
    for (const auto& tri : triangles) {
      std::array<int, 3> mapped{};
      for (int k = 0; k < 3; ++k) {
        int& l = local[tri[k]];
        if (l < 0) {
          l = static_cast<int>(part.mesh.vertices.size());
          part.mesh.vertices.push_back(vertices[tri[k]]);
        }
        mapped[k] = l;
      }
      part.mesh.triangles.push_back(mapped);
    }
    for (const auto& tri : triangles) {
      for (const int v : tri) local[v] = -1;
    }
    parts.push_back(std::move(part));
  }
  if (parts.empty()) throw Error(file, "no faces in the file (an OBJ part needs 'f' statements)");
  return parts;
}

// ---------------------------------------------------------------------------------------------
// STL, PLY, glTF/GLB through Assimp

// Assimp stores coordinates as float. The shortest decimal that rounds to the float is, for any
// file written with up to 7 significant digits, the number in the file; reading that decimal as
// a double gives back 0.1 rather than 0.10000000149, so parts from mesh files and from
// .grasp.json descriptions meet on exactly the same planes.
double widen(float f) {
  char buffer[32];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, f);
  double d = f;
  std::from_chars(buffer, written.ptr, d);
  return d;
}

Vec3 widen(const aiVector3D& p) { return {widen(p.x), widen(p.y), widen(p.z)}; }

struct Affine {
  Mat3 linear = Mat3::Identity();  // may hold scale as well as rotation
  Vec3 translation = Vec3::Zero();
  [[nodiscard]] Affine then_inner(const Affine& inner) const {
    return {linear * inner.linear, linear * inner.translation + translation};
  }
};

Affine to_affine(const aiMatrix4x4& m) {
  Affine a;
  const float rows[3][4] = {
      {m.a1, m.a2, m.a3, m.a4}, {m.b1, m.b2, m.b3, m.b4}, {m.c1, m.c2, m.c3, m.c4}};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.linear(r, c) = widen(rows[r][c]);
    a.translation[r] = widen(rows[r][3]);
  }
  return a;
}

void append_mesh(const aiMesh& mesh, const Affine& world, const std::string& file,
                 TriangleMesh& out) {
  const int base = static_cast<int>(out.vertices.size());
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    out.vertices.push_back(world.linear * widen(mesh.mVertices[i]) + world.translation);
  }
  // A mirroring transform turns the winding inside out; undo it so normals stay outward.
  const bool mirrored = world.linear.determinant() < 0.0;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines have no area
    for (unsigned k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= mesh.mNumVertices) {
        throw Error(file, "face " + std::to_string(f) + " of mesh '" + mesh.mName.C_Str() +
                              "' refers to vertex " + std::to_string(face.mIndices[k]) +
                              " of " + std::to_string(mesh.mNumVertices));
      }
    }
    std::array<int, 3> tri = {base + static_cast<int>(face.mIndices[0]),
                              base + static_cast<int>(face.mIndices[1]),
                              base + static_cast<int>(face.mIndices[2])};
    if (mirrored) std::swap(tri[1], tri[2]);
    out.triangles.push_back(tri);
  }
}

// glTF nodes without a name come out of Assimp as "nodes[<index>]".
bool is_generated_name(const std::string& name) {
  if (name.size() < 8 || name.rfind("nodes[", 0) != 0 || name.back() != ']') return false;
  return std::all_of(name.begin() + 6, name.end() - 1, [](char c) { return c >= '0' && c <= '9'; });
}

void collect_nodes(const aiScene& scene, const aiNode& node, const Affine& parent,
                   const std::string& stem, const std::string& file, std::vector<RawPart>& parts,
                   int depth = 0) {
  // A node tree deeper than any CAD export's, from a damaged file, must not exhaust the stack.
  constexpr int kMaxNodeDepth = 256;
  if (depth > kMaxNodeDepth)
    throw Error(file, "the scene's nodes nest more than " + std::to_string(kMaxNodeDepth) + " deep");
  const Affine world = parent.then_inner(to_affine(node.mTransformation));
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    if (node.mMeshes[i] >= scene.mNumMeshes)
      throw Error(file, "node '" + std::string(node.mName.C_Str()) + "' refers to mesh " +
                            std::to_string(node.mMeshes[i]) + " of " +
                            std::to_string(scene.mNumMeshes));
  }
  if (node.mNumMeshes > 0) {
    RawPart part;
    part.name = node.mName.C_Str();
    if (part.name.empty() || is_generated_name(part.name)) {
      part.name = scene.mMeshes[node.mMeshes[0]]->mName.C_Str();
    }
    if (part.name.empty()) part.name = stem;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      append_mesh(*scene.mMeshes[node.mMeshes[i]], world, file, part.mesh);
    }
    if (!part.mesh.triangles.empty()) parts.push_back(std::move(part));
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) {
    collect_nodes(scene, *node.mChildren[i], world, stem, file, parts, depth + 1);
  }
}

std::vector<RawPart> read_with_assimp(const fs::path& path) {
  const std::string file = path.string();
  const std::string ext = lower(path.extension().string());
  const std::string stem = path.stem().string();
  if (ext == ".glb") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(file, "cannot open the file for reading");
    std::string head(64 * 1024, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ext == ".glb") check_glb_header(head, ec ? head.size() : size, file);
  }
  Assimp::Importer importer;
  // No step that merges nodes or pre-transforms vertices: the node tree carries the parts.
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr)
    throw Error(file, "cannot read the file: " + one_line(importer.GetErrorString()));
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr ||
      scene->mNumMeshes == 0) {
    throw Error(file, "no meshes in the file");
  }
  std::vector<RawPart> parts;
  collect_nodes(*scene, *scene->mRootNode, Affine{}, stem, file, parts);
  if (parts.empty()) throw Error(file, "no triangles in the file");
  if (ext == ".stl") {
    // An STL file is one part whatever its solids are called.
    RawPart whole{stem, {}};
    for (const RawPart& p : parts) whole.mesh.append(p.mesh);
    parts.assign(1, std::move(whole));
  }
  return parts;
}

// PLY by our own reader (io/detail/ply.h): one part named by the file stem.
std::vector<RawPart> read_ply(const fs::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(file, "cannot open the file for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  RawPart part{path.stem().string(), read_ply_text(text, file)};
  if (part.mesh.triangles.empty()) throw Error(file, "no triangles in the file");
  return {std::move(part)};
}

std::vector<RawPart> read_raw(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".obj") return read_obj(path);
  if (ext == ".ply") return read_ply(path);
  return read_with_assimp(path);
}

// Welds, repairs (mesh_repair.h), validates and names the raw parts and derives their planar and
// curved faces.
LoadResult finish(std::vector<RawPart> raw, const fs::path& source, std::string assembly_name,
                  std::optional<UpAxis> up, const LoadOptions& options,
                  std::vector<std::string> warnings) {
  const std::string file = source.string();
  Box3 box;
  for (const RawPart& p : raw) {
    for (const Vec3& v : p.mesh.vertices) {
      // Checked before welding, which hashes coordinates to grid cells.
      if (!v.allFinite()) {
        throw Error(file, "part '" + p.name + "' has a non-finite (NaN or infinite) coordinate");
      }
      box.extend(v);
    }
  }
  const double diagonal = box.empty() || box.diagonal() == 0.0 ? 1.0 : box.diagonal();

  LoadResult result;
  result.warnings = std::move(warnings);
  Assembly& assembly = result.assembly;
  assembly.name = std::move(assembly_name);
  assembly.source = file;
  assembly.up = up;
  std::vector<MeshRepairs> repairs;
  for (RawPart& p : raw) {
    Part part;
    part.name = std::move(p.name);
    part.mesh = weld(p.mesh, kWeldTolerance * diagonal);  // also drops degenerate triangles
    // Each part on its own: touching parts must stay apart, however close their vertices.
    repairs.push_back(repair_mesh(part.mesh, kCrackTolerance * diagonal));
    assembly.parts.push_back(std::move(part));
  }
  for (const std::string& renaming : make_names_unique(assembly.parts)) {
    result.warnings.push_back(file + ": duplicate part name renamed " + renaming);
  }
  for (size_t i = 0; i < assembly.parts.size(); ++i) {
    if (!repairs[i].any()) continue;
    result.warnings.push_back(file + ": part '" + assembly.parts[i].name +
                              "' repaired: " + describe(repairs[i]));
  }
  for (const Part& part : assembly.parts) validate_mesh_part(part, file, result.warnings);
  const double tolerance = kFaceTolerance * assembly.bounding_box().diagonal();
  for (size_t i = 0; i < assembly.parts.size(); ++i) {
    if (options.progress) {
      options.progress("deriving faces",
                       static_cast<double>(i) / static_cast<double>(assembly.parts.size()));
    }
    derive_faces_from_facets(assembly.parts[i], tolerance);
    // Facet strips of cylinders, cones and spheres become the surfaces they approximate, so
    // that the analytic contact rules apply and faceting is not read as interference.
    fit_curved_faces(assembly.parts[i], tolerance);
  }
  if (options.progress) options.progress("deriving faces", 1.0);
  return result;
}

}  // namespace

LoadResult read_mesh_file(const fs::path& path, const LoadOptions& options) {
  return finish(read_raw(path), path, path.stem().string(), declared_up({path}), options, {});
}

LoadResult read_mesh_directory(const fs::path& dir, const LoadOptions& options) {
  const std::string name = dir.string();
  std::vector<fs::path> files;
  std::vector<std::string> warnings;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const fs::path& p = it->path();
    if (is_mesh_extension(p)) {
      files.push_back(p);
    } else if (p.filename().string().front() != '.') {
      warnings.push_back(name + ": ignoring '" + p.filename().string() + "' (not a mesh file)");
    }
  }
  if (ec) throw Error(name, "cannot list the directory: " + ec.message());
  if (files.empty())
    throw Error(name, "no mesh files (.obj, .stl, .ply, .gltf, .glb) in the directory");
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  std::sort(warnings.begin(), warnings.end());
  std::vector<RawPart> parts;
  for (const fs::path& p : files) {
    if (options.progress) {
      options.progress("reading " + p.filename().string(),
                       static_cast<double>(parts.size()) / static_cast<double>(files.size()));
    }
    RawPart whole{p.stem().string(), {}};
    for (const RawPart& piece : read_raw(p)) whole.mesh.append(piece.mesh);
    parts.push_back(std::move(whole));
  }
  // "parts/" names the assembly "parts", as "parts" does.
  const fs::path trimmed = dir.filename().empty() ? dir.parent_path() : dir;
  // A directory of glTF files only is y-up; a mixed one declares nothing.
  return finish(std::move(parts), dir, trimmed.filename().string(), declared_up(files), options,
                std::move(warnings));
}

}  // namespace grasp::detail
