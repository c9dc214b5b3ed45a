// Checks of a file's text made before a third-party reader sees it, for damage that reader does
// not survive (docs/robustness.md): a truncated OpenCASCADE BREP file sends BRepTools::Read into
// an endless loop at the end of the file, so a text BREP must end with its root shape's
// reference and no section may claim more entries than the lines left; a damaged PLY header
// hangs Assimp's reader or makes it allocate what the counts claim.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace grasp::detail {

// Throws grasp::Error(file, ...) naming the damage; binary BREP files are not checked.
void check_brep_text(std::string_view text, const std::string& file);

// A PLY file's header, checked before Assimp reads the file: Assimp's PLY reader loops for ever
// on some damaged headers and allocates what the element counts claim. `start` is the file's
// beginning (at least its header; 64 KiB is plenty), `file_size` its size in bytes. Every header
// line must be one PLY defines, the property types known, and the elements must fit in the
// bytes after the header: in a binary file every element takes at least the size of its scalar
// properties plus its lists' count fields, in an ASCII file at least two characters ("0 ") per
// property. Throws grasp::Error(file, ...) naming the line.
void check_ply_header(std::string_view start, std::uintmax_t file_size, const std::string& file);

// An ASCII PLY file's body against its header (`text` the whole file): every element's values
// present, and every list's length a count that the bytes after it can hold — Assimp's reader
// spent minutes on a 315-byte file whose face list claimed 42222…2 entries (kept in
// tests/data/damaged/). Returns false for a binary file (nothing checked); throws
// grasp::Error(file, ...) naming the line otherwise.
bool check_ply_ascii_body(std::string_view text, const std::string& file);

// A GLB file's header and chunk lengths, checked before Assimp reads the file: Assimp allocates
// what a chunk's length claims (a 628-byte file claiming a 3 GB JSON chunk took 3 GB and 32 s).
// `start` is the file's first bytes (at least 20), `file_size` its size. Every length must lie
// within the file; throws grasp::Error(file, ...) naming the field.
void check_glb_header(std::string_view start, std::uintmax_t file_size, const std::string& file);

}  // namespace grasp::detail
