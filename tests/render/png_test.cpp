// PNG files: the writer's output read back, files crafted here byte by byte with each of the
// five row filters (filtered by this test's own code, deflated and checksummed with zlib
// directly), RGBA over white, damaged and unsupported files, and compare().
#include "grasp/render/png.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "grasp/model/error.h"
#include "support/files.h"

namespace {

using namespace grasp::render;
using Bytes = std::vector<std::uint8_t>;

Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      image.set(x, y,
                {static_cast<std::uint8_t>(x * 37 + y * 11), static_cast<std::uint8_t>(x * y + 3),
                 static_cast<std::uint8_t>(255 - x * 5 - y * 17)});
  }
  return image;
}

void put32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void chunk(Bytes& out, const std::string& type, const Bytes& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  Bytes body(type.begin(), type.end());
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put32(out, static_cast<std::uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
}

// A PNG file of `rows` (each `channels` bytes per pixel), row y filtered with filters[y], as the
// specification defines the filters (§9.2), computed here on the raw bytes.
Bytes craft_png(int width, int channels, const std::vector<Bytes>& rows,
                const std::vector<int>& filters, int depth = 8, int interlace = 0) {
  const int bpp = channels;
  Bytes raw;
  for (std::size_t y = 0; y < rows.size(); ++y) {
    const Bytes& row = rows[y];
    const Bytes zero(row.size(), 0);
    const Bytes& up = y > 0 ? rows[y - 1] : zero;
    raw.push_back(static_cast<std::uint8_t>(filters[y]));
    for (std::size_t i = 0; i < row.size(); ++i) {
      const int a = i >= static_cast<std::size_t>(bpp) ? row[i - bpp] : 0;
      const int b = up[i];
      const int c = i >= static_cast<std::size_t>(bpp) ? up[i - bpp] : 0;
      int pred = 0;
      switch (filters[y]) {
        case 1:
          pred = a;
          break;
        case 2:
          pred = b;
          break;
        case 3:
          pred = (a + b) >> 1;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default:
          pred = 0;
      }
      raw.push_back(static_cast<std::uint8_t>(row[i] - pred));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  Bytes deflated(size);
  EXPECT_EQ(compress(deflated.data(), &size, raw.data(), static_cast<uLong>(raw.size())), Z_OK);
  deflated.resize(size);
  Bytes out = {137, 80, 78, 71, 13, 10, 26, 10};
  Bytes header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(rows.size()));
  header.insert(header.end(),
                {static_cast<std::uint8_t>(depth), static_cast<std::uint8_t>(channels == 3 ? 2 : 6),
                 0, 0, static_cast<std::uint8_t>(interlace)});
  chunk(out, "IHDR", header);
  // Two IDAT chunks and an ancillary chunk between them, as other writers may make.
  const std::size_t half = deflated.size() / 2;
  chunk(out, "IDAT", Bytes(deflated.begin(), deflated.begin() + static_cast<long>(half)));
  chunk(out, "tEXt", Bytes{'a', 0, 'b'});
  chunk(out, "IDAT", Bytes(deflated.begin() + static_cast<long>(half), deflated.end()));
  chunk(out, "IEND", {});
  return out;
}

// Rows of an RGB image whose neighbouring bytes differ irregularly (so every filter matters).
std::vector<Bytes> rgb_rows(int width, int height) {
  std::vector<Bytes> rows;
  for (int y = 0; y < height; ++y) {
    Bytes row;
    for (int x = 0; x < width; ++x) {
      row.push_back(static_cast<std::uint8_t>((x * 53 + y * 97) % 256));
      row.push_back(static_cast<std::uint8_t>((x * x * 7 + y * 29 + 200) % 256));
      row.push_back(static_cast<std::uint8_t>((250 - x * 31 + y * y * 13) % 256));
    }
    rows.push_back(row);
  }
  return rows;
}

void expect_rows(const Image& image, const std::vector<Bytes>& rows) {
  ASSERT_EQ(image.height, static_cast<int>(rows.size()));
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      EXPECT_EQ(c, (Rgb{rows[y][3 * x], rows[y][3 * x + 1], rows[y][3 * x + 2]})) << x << ", " << y;
    }
  }
}

TEST(Png, RoundTripThroughAFile) {
  const grasp::test::TempDir dir("grasp_png_test");
  const Image image = pattern(37, 23);
  const std::string path = (dir.path() / "pattern.png").string();
  write_png(image, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_EQ(decode_png(encode_png(pattern(1, 1)), "one").pixels, pattern(1, 1).pixels);
}

TEST(Png, ReadsEachFilterType) {
  const std::vector<Bytes> rows = rgb_rows(6, 5);
  for (int filter = 0; filter <= 4; ++filter) {
    const Bytes file = craft_png(6, 3, rows, std::vector<int>(rows.size(), filter));
    expect_rows(decode_png(file, "filter" + std::to_string(filter)), rows);
  }
  // A different filter on every row: each undoes against the row above as decoded.
  expect_rows(decode_png(craft_png(6, 3, rows, {4, 0, 3, 1, 2}), "mixed"), rows);
  expect_rows(decode_png(craft_png(6, 3, rows, {2, 4, 4, 3, 1}), "mixed"), rows);
}

TEST(Png, ReadsRgbaOverWhite) {
  // One row: opaque red, transparent black, half-transparent blue.
  const Bytes row = {255, 0, 0, 255, 0, 0, 0, 0, 0, 0, 255, 128};
  for (int filter = 0; filter <= 4; ++filter) {
    const Image image = decode_png(craft_png(3, 4, {row, row}, {filter, filter}), "rgba");
    ASSERT_EQ(image.width, 3);
    EXPECT_EQ(image.at(0, 1), (Rgb{255, 0, 0}));
    EXPECT_EQ(image.at(1, 1), (Rgb{255, 255, 255}));
    // 255·127/255 of white plus 255·128/255 of blue: (127, 127, 255).
    EXPECT_EQ(image.at(2, 1), (Rgb{127, 127, 255}));
  }
}

// The message of the grasp::Error that reading `bytes` as `name` throws ("" when none).
std::string error_of(const Bytes& bytes, const std::string& name) {
  try {
    (void)decode_png(bytes, name);
  } catch (const grasp::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Png, BadFilesAreErrorsNamingTheFile) {
  const std::vector<Bytes> rows = rgb_rows(4, 3);
  const Bytes good = craft_png(4, 3, rows, {0, 1, 2});
  EXPECT_NE(error_of(Bytes{'G', 'I', 'F', '8'}, "a.png").find("a.png: not a PNG"),
            std::string::npos);
  Bytes damaged = good;
  damaged[45] ^= 0x55;  // inside the first IDAT: its CRC no longer matches
  EXPECT_NE(error_of(damaged, "b.png").find("b.png: PNG chunk IDAT fails its CRC"),
            std::string::npos);
  const Bytes truncated(good.begin(), good.begin() + 50);
  EXPECT_NE(error_of(truncated, "c.png").find("c.png: truncated"), std::string::npos);
  EXPECT_NE(
      error_of(craft_png(4, 3, rows, {0, 0, 0}, 16), "d.png").find("d.png: PNG of bit depth 16"),
      std::string::npos);
  EXPECT_NE(error_of(craft_png(4, 3, rows, {0, 0, 0}, 8, 1), "e.png").find("e.png: interlaced"),
            std::string::npos);
  EXPECT_NE(error_of(craft_png(4, 3, rows, {0, 7, 0}), "f.png")
                .find("f.png: PNG row 1 has unknown filter type 7"),
            std::string::npos);
  // Rows of another width than the header says: the image data has the wrong size.
  Bytes wrong = craft_png(4, 3, rgb_rows(5, 3), {0, 0, 0});
  EXPECT_NE(error_of(wrong, "g.png").find("g.png: PNG image data is longer"), std::string::npos);
  EXPECT_EQ(error_of(good, "ok.png"), "");

  const grasp::test::TempDir dir("grasp_png_test");
  const std::string missing = (dir.path() / "missing.png").string();
  try {
    (void)read_png(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const grasp::Error& e) {
    EXPECT_EQ(e.file(), missing);
  }
  EXPECT_THROW(write_png(pattern(2, 2), (dir.path() / "no" / "dir.png").string()), grasp::Error);
}

TEST(Png, CompareCountsPixelsBeyondTheThreshold) {
  const Image a = pattern(10, 10);
  EXPECT_EQ(compare(a, a, 0), 0.0);
  Image b = a;
  Rgb c = b.at(3, 4);
  c.g = static_cast<std::uint8_t>(c.g + 10);
  b.set(3, 4, c);
  Rgb d = b.at(9, 9);
  d.b = static_cast<std::uint8_t>(d.b - 4);
  b.set(9, 9, d);
  EXPECT_DOUBLE_EQ(compare(a, b, 0), 0.02);
  EXPECT_DOUBLE_EQ(compare(a, b, 4), 0.01);  // a difference of 4 does not exceed 4
  EXPECT_DOUBLE_EQ(compare(a, b, 9), 0.01);
  EXPECT_DOUBLE_EQ(compare(a, b, 10), 0.0);
  EXPECT_EQ(compare(a, pattern(10, 9), 0), 1.0);
}

}  // namespace
