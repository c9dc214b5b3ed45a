// Our own PLY reader (src/io/detail/ply.h) on files written by hand: ASCII and both binary
// encodings of one cube give one mesh; what a file holds beyond vertices and faces is read past;
// each kind of damage is an error naming the element, its number and where.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "grasp/model/error.h"
#include "io/detail/ply.h"

namespace grasp::detail {
namespace {

std::string message(const std::string& text) {
  try {
    (void)read_ply_text(text, "m.ply");
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

// A unit square as two faces of the cube's corners (0, 0, 0) … (1, 1, 0), with a normal and a
// colour per vertex, and an edge element the reader must read past.
const std::string kAscii =
    "ply\nformat ascii 1.0\ncomment by hand\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property double z\nproperty float nx\nproperty uchar red\nelement face 1\n"
    "property list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\n"
    "property int vertex2\nend_header\n"
    "0 0 0 0.5 255\n1 0 0 0.5 255\n1 1 0 0.5 255\n0 1 0 0.5 255\n4 0 1 2 3\n0 1\n";

template <typename T>
void put(std::string& out, T v, bool big) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

std::string binary(bool big) {
  std::string s = "ply\nformat " + std::string(big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty double z\n"
                  "property float nx\nproperty uchar red\nelement face 1\n"
                  "property list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\n"
                  "property int vertex2\nend_header\n";
  const float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& p : xy) {
    put<float>(s, p[0], big);
    put<float>(s, p[1], big);
    put<double>(s, 0.0, big);
    put<float>(s, 0.5f, big);
    put<std::uint8_t>(s, 255, big);
  }
  put<std::uint8_t>(s, 4, big);
  for (int i = 0; i < 4; ++i) put<std::int32_t>(s, i, big);
  put<std::int32_t>(s, 0, big);
  put<std::int32_t>(s, 1, big);
  return s;
}

void expect_square(const TriangleMesh& m) {
  ASSERT_EQ(m.vertices.size(), 4U);
  EXPECT_EQ(m.vertices[2], Vec3(1, 1, 0));
  ASSERT_EQ(m.triangles.size(), 2U);  // the quad fanned from its first corner
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
}

TEST(PlyReader, AsciiAndBothBinaryEncodingsGiveTheSameMesh) {
  expect_square(read_ply_text(kAscii, "m.ply"));
  expect_square(read_ply_text(binary(false), "m.ply"));
  expect_square(read_ply_text(binary(true), "m.ply"));
}

TEST(PlyReader, SignedAndUnsignedFieldsOfEverySize) {
  // A vertex of int8, uint16, int32 coordinates (−3, 65535, −70000) and a face listing it thrice
  // with uint8 indices: a degenerate triangle, kept (mesh repair judges it later).
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty char x\n"
      "property ushort y\nproperty int z\nelement face 1\n"
      "property list uchar uchar vertex_index\nend_header\n";
  put<std::int8_t>(s, -3, false);
  put<std::uint16_t>(s, 65535, false);
  put<std::int32_t>(s, -70000, false);
  put<std::uint8_t>(s, 3, false);
  for (int i = 0; i < 3; ++i) put<std::uint8_t>(s, 0, false);
  const TriangleMesh m = read_ply_text(s, "m.ply");
  ASSERT_EQ(m.vertices.size(), 1U);
  EXPECT_EQ(m.vertices[0], Vec3(-3, 65535, -70000));
  EXPECT_EQ(m.triangles.size(), 1U);
}

TEST(PlyReader, DamageIsAnErrorNamingWhere) {
  std::string bad_index = kAscii;
  bad_index.replace(bad_index.find("4 0 1 2 3"), 9, "4 0 1 2 9");
  EXPECT_NE(
      message(bad_index).find("m.ply: damaged PLY file: face 0 refers to vertex 9 of 4 on line 20"),
      std::string::npos)
      << message(bad_index);
  std::string word = kAscii;
  word.replace(word.find("1 1 0 0.5"), 9, "1 one 0 0.5");
  EXPECT_NE(message(word).find("'one' is not a number (a value) on line 18"), std::string::npos)
      << message(word);
  std::string nan = kAscii;
  nan.replace(nan.find("1 1 0 0.5"), 9, "1 inf 0 0.5");
  EXPECT_NE(message(nan).find("vertex 2 has a coordinate that is not a finite number"),
            std::string::npos)
      << message(nan);
  std::string cut = binary(false);
  cut.resize(cut.size() - 9);  // into the face's indices
  EXPECT_NE(
      message(cut).find("the data ends before the vertex index (is the file truncated?) at byte"),
      std::string::npos)
      << message(cut);
  std::string long_list = binary(false);
  long_list[long_list.size() - 8 - 16 - 1] = static_cast<char>(200);  // the face's length byte
  EXPECT_NE(message(long_list).find("a list of 200 entries in 24 bytes, in face 0"),
            std::string::npos)
      << message(long_list);
  // The fuzzer's hangs of Assimp's reader (tests/data/damaged/cube-face-list-*-hang.ply): a face
  // list of 35 digits' length.
  std::string huge = kAscii;
  huge.replace(huge.find("4 0 1 2 3"), 1, "42222222222222222222222222222222222");
  EXPECT_NE(
      message(huge).find("the list length '422222222222222222222222…' is not a count on line 20"),
      std::string::npos)
      << message(huge);
  std::string many = kAscii;
  many.replace(many.find("4 0 1 2 3"), 1, "4000");
  EXPECT_NE(message(many).find("a list of 4000 entries in 13 bytes, in face 0 on line 20"),
            std::string::npos)
      << message(many);
  EXPECT_NE(message("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n")
                .find("the vertex element has no x, y and z properties"),
            std::string::npos);
}

}  // namespace
}  // namespace grasp::detail
