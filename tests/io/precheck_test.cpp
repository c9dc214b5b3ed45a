// The checks made before a third-party reader sees a file (src/io/detail/precheck.h), on headers
// and BREP texts written out by hand: each damaged one is refused with the reason, each sound one
// passes.
#include "io/detail/precheck.h"

#include <gtest/gtest.h>

#include <string>

#include "grasp/model/error.h"

namespace grasp::detail {
namespace {

std::string ply_message(const std::string& text, std::uintmax_t size) {
  try {
    check_ply_header(text, size, "m.ply");
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

std::string ply_message(const std::string& text) { return ply_message(text, text.size()); }

const std::string kHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(PlyHeader, AcceptsASoundFile) {
  EXPECT_EQ(ply_message(kHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "");
  // Comments, obj_info, CRLF line ends and the type names of PLY's later spelling.
  EXPECT_EQ(ply_message("ply\r\nformat binary_little_endian 1.0\r\ncomment made by hand\r\n"
                        "obj_info x\r\nelement vertex 1\r\nproperty float32 x\r\n"
                        "property float64 y\r\nproperty uint8 z\r\nend_header\r\n" +
                        std::string(13, '\0')),
            "");
}

TEST(PlyHeader, RefusesADamagedKeywordOrType) {
  // The fuzzer's hang (tests/data/damaged/block-bad-header-hang.ply): "int" became "i%t".
  std::string bad = kHeader;
  bad.replace(bad.find("uchar int"), 9, "uchar i%t");
  EXPECT_NE(ply_message(bad + "0 0 0\n")
                .find("m.ply: damaged PLY header: unknown type in "
                      "'property list uchar i%t vertex_indices' on line 8"),
            std::string::npos)
      << ply_message(bad);
  std::string keyword = kHeader;
  keyword.replace(keyword.find("element face"), 7, "elemant");
  EXPECT_NE(ply_message(keyword).find("unknown keyword 'elemant' on line 7"), std::string::npos);
  EXPECT_NE(ply_message("plx\n").find("does not start with 'ply' on line 1"), std::string::npos);
  EXPECT_NE(ply_message("ply\nformat ascii\nend_header\n").find("on line 2"), std::string::npos);
  EXPECT_NE(ply_message("ply\nformat ascii 1.0\nproperty float x\nend_header\n")
                .find("a property before any element on line 3"),
            std::string::npos);
  EXPECT_NE(ply_message("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n")
                .find("is not 'element NAME COUNT' on line 3"),
            std::string::npos);
}

TEST(PlyHeader, RefusesAHeaderWithoutItsEnd) {
  std::string cut = kHeader;
  cut.replace(cut.find("end_header"), 10, "en\xff_hea");
  EXPECT_NE(ply_message(cut).find("unknown keyword"), std::string::npos);
  EXPECT_NE(ply_message(kHeader.substr(0, 40)).find("no 'end_header' line"), std::string::npos);
}

TEST(PlyHeader, RefusesCountsTheFileCannotHold) {
  // 10^12 vertices of 3 floats in binary: 1.2e13 bytes; the file has 100 after its header.
  const std::string binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  const std::string msg = ply_message(binary, binary.size() + 100);
  EXPECT_NE(msg.find("claims 1000000000000 elements of at least 12 bytes, more than the 100 "
                     "bytes after the header"),
            std::string::npos)
      << msg;
  // Exactly enough: 8 elements of 12 bytes in 96 bytes; one byte less is refused.
  const std::string eight =
      "ply\nformat binary_big_endian 1.0\nelement vertex 8\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  EXPECT_EQ(ply_message(eight, eight.size() + 96), "");
  EXPECT_NE(ply_message(eight, eight.size() + 95), "");
  // ASCII: at least "0 " per property; the vertex and face elements of kHeader need 3·3·2 + 2.
  EXPECT_EQ(ply_message(kHeader, kHeader.size() + 20), "");
  EXPECT_NE(ply_message(kHeader, kHeader.size() + 19), "");
  // A count beyond 64 bits is not a number the file can hold either.
  EXPECT_NE(ply_message("ply\nformat ascii 1.0\nelement vertex 99999999999999999999999\n"
                        "property float x\nend_header\n"),
            "");
}

std::string glb_message(const std::string& bytes, std::uintmax_t size) {
  try {
    check_glb_header(bytes, size, "m.glb");
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int k = 0; k < 4; ++k) s[k] = static_cast<char>((v >> (8 * k)) & 0xff);
  return s;
}

TEST(GlbHeader, ChunkLengthsMustLieWithinTheFile) {
  // A version-2 file of 40 bytes: the 12-byte header, a JSON chunk of 8 bytes ("{}" padded), and
  // a BIN chunk of 12 bytes.
  const std::string json = "{}      ";
  const std::string file = "glTF" + le32(2) + le32(40) + le32(8) + "JSON" + json + le32(4) +
                           std::string("BIN\0", 4) + "abcd";
  ASSERT_EQ(file.size(), 40u);
  EXPECT_EQ(glb_message(file, file.size()), "");
  // The fuzzer's finding (tests/data/damaged/cube-json-chunk-claims-3gb-oom.glb): a JSON chunk
  // claiming 3 053 453 800 bytes in a file of 628, which Assimp allocated.
  std::string claims = file;
  claims.replace(12, 4, le32(3053453800u));
  EXPECT_NE(glb_message(claims, claims.size())
                .find("its JSON chunk claims 3053453800 bytes, more than the 20 after the header"),
            std::string::npos)
      << glb_message(claims, claims.size());
  EXPECT_NE(glb_message(file, 39).find("length of 40 bytes, the file has 39"), std::string::npos);
  EXPECT_NE(glb_message(file.substr(0, 12), 12).find("shorter than its 20-byte header"),
            std::string::npos);
  std::string v3 = file;
  v3.replace(4, 4, le32(3));
  EXPECT_NE(glb_message(v3, v3.size()).find("GLB version 3"), std::string::npos);
  std::string magic = file;
  magic[0] = 'x';
  EXPECT_NE(glb_message(magic, magic.size()).find("does not start with 'glTF'"),
            std::string::npos);
}

std::string brep_message(const std::string& text) {
  try {
    check_brep_text(text, "s.brep");
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

TEST(BrepText, RefusesATruncatedFile) {
  const std::string head = "DBRep_DrawableShape\n\nCASCADE Topology V1, (c) Matra-Datavision\n";
  // Sections with their counts, then the shapes and the root reference "+1 0".
  const std::string sound = head +
                            "Locations 0\nCurve2ds 0\nCurves 1\n1 0 0 0 1 0 0\nPolygon3D 0\n"
                            "PolygonOnTriangulations 0\nSurfaces 0\nTriangulations 0\n\n"
                            "TShapes 1\nVe\n1e-07\n0 0 0\n0 0\n\n0101101\n*\n\n+1 0 \n";
  EXPECT_EQ(brep_message(sound), "");
  // Cut before the root reference.
  EXPECT_NE(brep_message(sound.substr(0, sound.size() - 6)).find("does not end with the root"),
            std::string::npos);
  // Cut inside the shapes: TShapes claims more entries than the lines left.
  const std::string many = head + "Locations 0\nCurves 40\n1 0 0 0 1 0 0\nTShapes 1\nVe\n+1 0\n";
  EXPECT_NE(brep_message(many).find("section 'Curves' claims 40 entries on line 5"),
            std::string::npos)
      << brep_message(many);
  EXPECT_NE(brep_message(head + "Locations 0\n").find("no 'TShapes' section"), std::string::npos);
  // Not a text BREP: left to the reader.
  EXPECT_EQ(brep_message("binary"), "");
}

}  // namespace
}  // namespace grasp::detail
