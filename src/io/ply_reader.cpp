// Our own PLY reader (io/detail/ply.h).
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "grasp/model/error.h"
#include "io/detail/ply.h"
#include "io/detail/precheck.h"

namespace grasp::detail {
namespace {

// The body as a stream of values: whitespace-separated numbers (ASCII) or fixed-size fields.
class Body {
 public:
  Body(std::string_view text, const PlyHeader& h, const std::string& file)
      : text_(text),
        at_(h.body),
        binary_(h.binary),
        big_(h.binary && h.big_endian),
        line_(h.lines + 1),
        file_(file) {}

  double number(const PlyType& t, const char* what) {
    if (binary_) return binary_value(t, what);
    const std::string_view token = next(what);
    double v = 0.0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if (r.ec != std::errc() || r.ptr != token.data() + token.size())
      fail(std::string("'") + std::string(token.substr(0, 24)) + "' is not a number (" + what +
           ")");
    return v;
  }

  // A non-negative integer (a list length or an index).
  unsigned long long count(const PlyType& t, const char* what) {
    if (!binary_) {
      const std::string_view token = next(what);
      unsigned long long n = 0;
      const auto r = std::from_chars(token.data(), token.data() + token.size(), n);
      if (r.ec != std::errc() || r.ptr != token.data() + token.size())
        fail(std::string("the ") + what + " '" + std::string(token.substr(0, 24)) +
             (token.size() > 24 ? "…" : "") + "' is not a count");
      return n;
    }
    const double v = binary_value(t, what);
    if (!(v >= 0) || v != std::floor(v) || v > 9.0e15)
      fail(std::string("the ") + what + " " + std::to_string(v) + " is not a count");
    return static_cast<unsigned long long>(v);
  }

  [[nodiscard]] std::size_t left() const { return text_.size() - at_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(file_, "damaged PLY file: " + what + " " + where());
  }
  [[nodiscard]] std::string where() const {
    return binary_ ? "at byte " + std::to_string(at_) : "on line " + std::to_string(line_);
  }

 private:
  std::string_view next(const char* what) {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) {
      if (text_[at_] == '\n') ++line_;
      ++at_;
    }
    if (at_ >= text_.size())
      fail(std::string("the data ends before the ") + what + " (is the file truncated?)");
    const std::size_t from = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    return text_.substr(from, at_ - from);
  }

  double binary_value(const PlyType& t, const char* what) {
    if (t.size <= 0 || left() < static_cast<std::size_t>(t.size))
      fail(std::string("the data ends before the ") + what + " (is the file truncated?)");
    unsigned char b[8] = {};
    std::memcpy(b, text_.data() + at_, static_cast<std::size_t>(t.size));
    at_ += static_cast<std::size_t>(t.size);
    const bool swap = big_ != (std::endian::native == std::endian::big);
    if (swap)
      for (int i = 0; i < t.size / 2; ++i) std::swap(b[i], b[t.size - 1 - i]);
    switch (t.kind) {
      case 'f':
        if (t.size == 4) {
          float f;
          std::memcpy(&f, b, 4);
          return f;
        } else {
          double d;
          std::memcpy(&d, b, 8);
          return d;
        }
      case 'u': {
        std::uint64_t u = 0;
        std::memcpy(&u, b, static_cast<std::size_t>(t.size));  // little-endian host
        return static_cast<double>(u);
      }
      default: {
        std::int64_t i = 0;
        std::memcpy(&i, b, static_cast<std::size_t>(t.size));
        const int shift = 64 - 8 * t.size;  // sign-extend
        i = static_cast<std::int64_t>(static_cast<std::uint64_t>(i) << shift) >> shift;
        return static_cast<double>(i);
      }
    }
  }

  std::string_view text_;
  std::size_t at_;
  bool binary_, big_;
  int line_;
  const std::string& file_;
};

}  // namespace

TriangleMesh read_ply_text(std::string_view text, const std::string& file) {
  static_assert(std::endian::native == std::endian::little,
                "the binary reader assumes a little-endian host");
  const PlyHeader h = parse_ply_header(text, file);
  check_ply_header(text, text.size(), file);  // element counts within the bytes
  Body body(text, h, file);
  TriangleMesh mesh;
  bool have_vertices = false;
  for (const PlyElement& e : h.elements) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, indices = -1;
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const PlyProperty& p = e.props[k];
      if (vertex && !p.list) {
        if (p.name == "x") xyz[0] = static_cast<int>(k);
        if (p.name == "y") xyz[1] = static_cast<int>(k);
        if (p.name == "z") xyz[2] = static_cast<int>(k);
      }
      if (face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
        indices = static_cast<int>(k);
    }
    if (vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
      throw Error(file, "damaged PLY file: the vertex element has no x, y and z properties");
    if (vertex) {
      have_vertices = true;
      mesh.vertices.reserve(static_cast<std::size_t>(e.count));
    }
    std::vector<int> corners;
    for (unsigned long long i = 0; i < e.count; ++i) {
      Vec3 v = Vec3::Zero();
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& p = e.props[k];
        if (!p.list) {
          const double x = body.number(p.type, "a value");
          for (int c = 0; c < 3; ++c)
            if (vertex && static_cast<int>(k) == xyz[c]) v[c] = x;
          continue;
        }
        const unsigned long long n = body.count(p.count, "list length");
        // Every entry takes a byte at least (two characters in ASCII): a length beyond that is
        // damage, refused before the loop.
        if (n > body.left())
          body.fail("a list of " + std::to_string(n) + " entries in " +
                    std::to_string(body.left()) + " bytes, in " + e.name + " " + std::to_string(i));
        const bool wanted = face && static_cast<int>(k) == indices;
        if (wanted) corners.clear();
        for (unsigned long long q = 0; q < n; ++q) {
          if (!wanted) {
            (void)body.number(p.type, "a list entry");
            continue;
          }
          const unsigned long long idx = body.count(p.type, "vertex index");
          if (!have_vertices || idx >= mesh.vertices.size())
            throw Error(file, "damaged PLY file: face " + std::to_string(i) + " refers to vertex " +
                                  std::to_string(idx) + " of " +
                                  std::to_string(mesh.vertices.size()) + " " + body.where());
          corners.push_back(static_cast<int>(idx));
        }
        if (wanted)
          for (std::size_t c = 1; c + 1 < corners.size(); ++c)
            mesh.triangles.push_back({corners[0], corners[c], corners[c + 1]});
      }
      if (vertex) {
        if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z()))
          throw Error(file, "damaged PLY file: vertex " + std::to_string(i) +
                                " has a coordinate that is not a finite number " + body.where());
        mesh.vertices.push_back(v);
      }
    }
  }
  return mesh;
}

}  // namespace grasp::detail
