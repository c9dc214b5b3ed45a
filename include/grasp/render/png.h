// PNG files for the still images (grasp render) and the reference pictures the tests compare
// them with.
//
//   grasp::render::write_png(image, "crate.png");
//   const grasp::render::Image ref = grasp::render::read_png("docs/images/crate.png");
//   if (grasp::render::compare(image, ref, 8) > 0.001) ...  // more than 0.1 % of pixels differ
//
// The writer makes 8-bit RGB, non-interlaced files, every row with the Sub filter, deflated by
// zlib. The reader takes 8-bit RGB and RGBA non-interlaced files with any of the five filters
// (RGBA is composited over white); other kinds, and damaged files, are a grasp::Error naming the
// file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grasp/render/raster.h"

namespace grasp::render {

// The bytes of a PNG file holding the image.
[[nodiscard]] std::vector<std::uint8_t> encode_png(const Image& image);
// The image of a PNG file's bytes; `name` is the file named in errors.
[[nodiscard]] Image decode_png(const std::vector<std::uint8_t>& bytes, const std::string& name);

// Throws grasp::Error naming the file when it cannot be written or read.
void write_png(const Image& image, const std::string& path);
[[nodiscard]] Image read_png(const std::string& path);

// The fraction of pixels whose largest channel difference exceeds `threshold` (0 ≤ threshold <
// 255); 1 for images of different sizes.
[[nodiscard]] double compare(const Image& a, const Image& b, int threshold);

}  // namespace grasp::render
