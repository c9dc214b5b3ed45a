// Checks of a file's text made before a third-party reader sees it, for damage that reader does
// not survive (docs/robustness.md): a truncated OpenCASCADE BREP file sends BRepTools::Read into
// an endless loop at the end of the file, so a text BREP must end with its root shape's
// reference and no section may claim more entries than the lines left; a damaged PLY header
// hangs Assimp's reader or makes it allocate what the counts claim.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace grasp::detail {

// Throws grasp::Error(file, ...) naming the damage; binary BREP files are not checked.
void check_brep_text(std::string_view text, const std::string& file);

// A PLY file's header, checked before any body is read (our PLY reader, io/detail/ply.h, runs it
// first; Assimp's PLY reader, used before it, looped for ever on some damaged headers and
// allocated what the element counts claimed). `start` is the file's
// beginning (at least its header; 64 KiB is plenty), `file_size` its size in bytes. Every header
// line must be one PLY defines, the property types known, and the elements must fit in the
// bytes after the header: in a binary file every element takes at least the size of its scalar
// properties plus its lists' count fields, in an ASCII file at least two characters ("0 ") per
// property. Throws grasp::Error(file, ...) naming the line.
void check_ply_header(std::string_view start, std::uintmax_t file_size, const std::string& file);

// A PLY header's structure, for our PLY reader (io/ply_reader.cpp) and the checks above.
struct PlyType {
  int size = 0;     // bytes
  char kind = '?';  // 'i' signed, 'u' unsigned integer, 'f' floating point
};
[[nodiscard]] PlyType ply_type(std::string_view name);  // {0, '?'} for an unknown name
struct PlyProperty {
  std::string name;
  PlyType type;  // a scalar's, or a list's entries'
  bool list = false;
  PlyType count;  // a list's length field
};
struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  unsigned long long min_bytes = 0;  // binary: the least one element can take
  unsigned long long properties = 0;
  std::vector<PlyProperty> props;
};
struct PlyHeader {
  bool binary = false, big_endian = false;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // offset of the first byte after the header
  int lines = 0;         // the header's lines
};
// Throws grasp::Error(file, ...) naming the line of any damage (check_ply_header's rules for the
// header's lines).
[[nodiscard]] PlyHeader parse_ply_header(std::string_view start, const std::string& file);

// A GLB file's header and chunk lengths, checked before Assimp reads the file: Assimp allocates
// what a chunk's length claims (a 628-byte file claiming a 3 GB JSON chunk took 3 GB and 32 s).
// `start` is the file's first bytes (at least 20), `file_size` its size. Every length must lie
// within the file; throws grasp::Error(file, ...) naming the field.
void check_glb_header(std::string_view start, std::uintmax_t file_size, const std::string& file);

}  // namespace grasp::detail
