#include "io/detail/precheck.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <string>
#include <vector>

#include "grasp/model/error.h"

namespace grasp::detail {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_integer(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && std::isspace(static_cast<unsigned char>(line[at]))) ++at;
    std::size_t end = at;
    while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
    if (end > at) out.push_back(line.substr(at, end - at));
    at = end;
  }
  return out;
}

// Bytes of a PLY scalar type, 0 for a name PLY does not define.
int ply_type_size(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

}  // namespace

PlyType ply_type(std::string_view t) {
  if (t == "char" || t == "int8") return {1, 'i'};
  if (t == "uchar" || t == "uint8") return {1, 'u'};
  if (t == "short" || t == "int16") return {2, 'i'};
  if (t == "ushort" || t == "uint16") return {2, 'u'};
  if (t == "int" || t == "int32") return {4, 'i'};
  if (t == "uint" || t == "uint32") return {4, 'u'};
  if (t == "float" || t == "float32") return {4, 'f'};
  if (t == "double" || t == "float64") return {8, 'f'};
  return {0, '?'};
}

PlyHeader parse_ply_header(std::string_view start, const std::string& file) {
  const auto fail = [&](int line, const std::string& what) {
    throw Error(file, "damaged PLY header: " + what + " on line " + std::to_string(line));
  };
  using Element = PlyElement;
  std::vector<Element> elements;
  bool binary = false, big_endian = false;
  bool format = false;
  std::size_t at = 0;
  int lines = 0;
  for (int line = 1;; ++line) {
    const std::size_t end = start.find('\n', at);
    if (end == std::string_view::npos)
      throw Error(file, "damaged PLY header: no 'end_header' line (is the file truncated?)");
    const std::string_view text = start.substr(at, end - at);
    at = end + 1;
    const std::vector<std::string_view> w = words(text);
    if (line == 1) {
      if (w.size() != 1 || w[0] != "ply") fail(line, "the file does not start with 'ply'");
      continue;
    }
    if (w.empty()) continue;
    const std::string_view key = w[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header" && format) {
      if (w.size() != 1) fail(line, "words after 'end_header'");
      lines = line;
      break;
    }
    if (!format) {
      if (key != "format" || w.size() != 3 ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        fail(line, "no 'format ascii|binary_little_endian|binary_big_endian 1.0' line after 'ply'");
      binary = w[1] != "ascii";
      big_endian = w[1] == "binary_big_endian";
      format = true;
      continue;
    }
    if (key == "element") {
      unsigned long long n = 0;
      if (w.size() != 3 || !is_integer(w[2]) || w[2].front() == '-' ||
          std::from_chars(w[2].data(), w[2].data() + w[2].size(), n).ec != std::errc())
        fail(line, "'" + std::string(trim(text)) + "' is not 'element NAME COUNT'");
      elements.push_back({std::string(w[1]), n, 0, 0, {}});
      continue;
    }
    if (key == "property") {
      if (elements.empty()) fail(line, "a property before any element");
      Element& e = elements.back();
      if (w.size() == 5 && w[1] == "list") {
        const int count_size = ply_type_size(w[2]);
        if (count_size == 0 || ply_type_size(w[3]) == 0)
          fail(line, "unknown type in '" + std::string(trim(text)) + "'");
        e.min_bytes += static_cast<unsigned long long>(count_size);
        e.props.push_back({std::string(w[4]), ply_type(w[3]), true, ply_type(w[2])});
      } else if (w.size() == 3 && ply_type_size(w[1]) != 0) {
        e.min_bytes += static_cast<unsigned long long>(ply_type_size(w[1]));
        e.props.push_back({std::string(w[2]), ply_type(w[1]), false, {}});
      } else {
        fail(line, "'" + std::string(trim(text)) +
                       "' is not 'property TYPE NAME' or 'property "
                       "list COUNT_TYPE TYPE NAME'");
      }
      ++e.properties;
      continue;
    }
    fail(line, "unknown keyword '" + std::string(key) + "'");
  }
  return {binary, big_endian, std::move(elements), at, lines};
}

void check_ply_header(std::string_view start, std::uintmax_t file_size, const std::string& file) {
  const PlyHeader h = parse_ply_header(start, file);
  const bool binary = h.binary;
  const std::vector<PlyElement>& elements = h.elements;
  const std::size_t at = h.body;
  const unsigned long long body = file_size > at ? file_size - at : 0;
  // Whether count elements of `per` bytes each fit in `left`, without overflow.
  unsigned long long left = body;
  for (const PlyElement& e : elements) {
    const unsigned long long per = binary ? e.min_bytes : 2 * e.properties;
    if (per == 0) continue;
    if (e.count > left / per)
      throw Error(file, "damaged PLY file: its header claims " + std::to_string(e.count) +
                            " elements of at least " + std::to_string(per) +
                            " bytes, more than the " + std::to_string(body) +
                            " bytes after the header (is the file truncated?)");
    left -= e.count * per;
  }
}

void check_glb_header(std::string_view start, std::uintmax_t file_size, const std::string& file) {
  const auto word = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(start[at + k]);
    return v;
  };
  const auto fail = [&](const std::string& what) {
    throw Error(file, "damaged GLB file: " + what + " (is the file truncated?)");
  };
  if (start.size() < 20 || file_size < 20) fail("shorter than its 20-byte header");
  if (start.substr(0, 4) != "glTF") fail("it does not start with 'glTF'");
  const std::uint32_t version = word(4);
  const std::uint64_t length = word(8), first = word(12);
  if (version != 1 && version != 2)
    throw Error(file, "GLB version " + std::to_string(version) + " (GRASP reads 1 and 2)");
  if (length > file_size)
    fail("its header gives a length of " + std::to_string(length) + " bytes, the file has " +
         std::to_string(file_size));
  // Version 1: the content's length at byte 12, the content after the 20-byte header.
  // Version 2: chunks of (length, type, data) from byte 12; the first is the JSON.
  if (20 + first > file_size)
    fail(std::string(version == 1 ? "its content" : "its JSON chunk") + " claims " +
         std::to_string(first) + " bytes, more than the " + std::to_string(file_size - 20) +
         " after the header");
}

void check_brep_text(std::string_view text, const std::string& file) {
  // Text BREP files start with "DBRep_DrawableShape" or "CASCADE Topology V<n>".
  const std::string_view head = text.substr(0, 256);
  if (head.find("CASCADE Topology V") == std::string_view::npos) return;
  std::vector<std::string_view> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    lines.push_back(trim(text.substr(at, end - at)));
    at = end + 1;
  }
  static constexpr std::array<std::string_view, 9> sections = {
      "Locations", "Curve2ds",       "Curves",    "Polygon3D", "PolygonOnTriangulations",
      "Surfaces",  "Triangulations", "Polygon2D", "TShapes"};
  bool shapes = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const std::size_t blank = line.find(' ');
    if (blank == std::string_view::npos) continue;
    const std::string_view name = line.substr(0, blank);
    if (std::find(sections.begin(), sections.end(), name) == sections.end()) continue;
    const std::string_view count = trim(line.substr(blank + 1));
    if (!is_integer(count)) continue;
    unsigned long long n = 0;
    const auto [p, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
    if (ec != std::errc() || n > lines.size() - i - 1)
      throw Error(file, "damaged BREP file: section '" + std::string(name) + "' claims " +
                            std::string(count) + " entries on line " + std::to_string(i + 1) +
                            ", more than the " + std::to_string(lines.size() - i - 1) +
                            " lines left (is the file truncated?)");
    if (name == "TShapes") shapes = true;
  }
  if (!shapes)
    throw Error(file, "damaged BREP file: no 'TShapes' section (is the file truncated?)");
  // The last line names the root shape: an orientation sign and index, then a location index.
  std::size_t last = lines.size();
  while (last > 0 && lines[last - 1].empty()) --last;
  const std::string_view root = last > 0 ? lines[last - 1] : std::string_view();
  const std::size_t blank = root.find(' ');
  if (blank == std::string_view::npos || !is_integer(root.substr(0, blank)) ||
      !is_integer(trim(root.substr(blank + 1))))
    throw Error(file,
                "damaged BREP file: it does not end with the root shape's reference (is the "
                "file truncated?)");
}

}  // namespace grasp::detail
