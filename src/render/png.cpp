// PNG encoding and decoding over zlib (the PNG specification, ISO/IEC 15948): chunks with CRCs,
// IHDR, IDAT (zlib stream of filtered rows), IEND.
#include "grasp/render/png.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "grasp/model/error.h"

namespace grasp::render {
namespace {

constexpr std::array<std::uint8_t, 8> kSignature = {137, 80, 78, 71, 13, 10, 26, 10};

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

std::uint32_t get_u32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

void put_chunk(std::vector<std::uint8_t>& out, const char* type,
               const std::vector<std::uint8_t>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

// The Paeth predictor of the specification (§9.4).
std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
  if (pb <= pc) return static_cast<std::uint8_t>(b);
  return static_cast<std::uint8_t>(c);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != 3 * static_cast<std::size_t>(image.width) * image.height)
    throw Error("png: cannot encode an image of " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " pixels and " +
                std::to_string(image.pixels.size()) + " bytes");
  const std::size_t stride = 3 * static_cast<std::size_t>(image.width);
  std::vector<std::uint8_t> raw;
  raw.reserve((stride + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = &image.pixels[y * stride];
    raw.push_back(1);  // Sub: each byte minus the same channel of the pixel to its left
    for (std::size_t i = 0; i < stride; ++i)
      raw.push_back(static_cast<std::uint8_t>(row[i] - (i >= 3 ? row[i - 3] : 0)));
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> deflated(size);
  if (compress2(deflated.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9) != Z_OK)
    throw Error("png: zlib could not compress the image");
  deflated.resize(size);

  std::vector<std::uint8_t> out(kSignature.begin(), kSignature.end());
  std::vector<std::uint8_t> header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, filters, no interlace
  put_chunk(out, "IHDR", header);
  put_chunk(out, "IDAT", deflated);
  put_chunk(out, "IEND", {});
  return out;
}

Image decode_png(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  if (bytes.size() < kSignature.size() ||
      !std::equal(kSignature.begin(), kSignature.end(), bytes.begin()))
    throw Error(name, "not a PNG file (no PNG signature)");
  std::size_t at = kSignature.size();
  std::uint32_t width = 0, height = 0;
  int channels = 0;
  bool have_header = false, have_end = false;
  std::vector<std::uint8_t> deflated;
  while (at < bytes.size() && !have_end) {
    if (bytes.size() - at < 12) throw Error(name, "truncated PNG chunk");
    const std::uint32_t length = get_u32(&bytes[at]);
    if (length > bytes.size() - at - 12) throw Error(name, "truncated PNG chunk");
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    const std::uint8_t* data = &bytes[at + 8];
    const uLong crc = crc32(0L, &bytes[at + 4], static_cast<uInt>(length + 4));
    if (get_u32(data + length) != static_cast<std::uint32_t>(crc))
      throw Error(name, "PNG chunk " + type + " fails its CRC check (damaged file)");
    if (type == "IHDR") {
      if (length != 13) throw Error(name, "bad PNG header");
      width = get_u32(data);
      height = get_u32(data + 4);
      const int depth = data[8], colour = data[9];
      if (depth != 8 || (colour != 2 && colour != 6))
        throw Error(name, "PNG of bit depth " + std::to_string(depth) + " and colour type " +
                              std::to_string(colour) +
                              " is not supported (only 8-bit RGB or RGBA)");
      if (data[10] != 0 || data[11] != 0)
        throw Error(name, "unknown PNG compression or filter method");
      if (data[12] != 0) throw Error(name, "interlaced PNG files are not supported");
      if (width < 1 || height < 1 || width > 65536 || height > 65536 ||
          std::uint64_t{width} * height > (std::uint64_t{1} << 28))
        throw Error(name, "PNG image size " + std::to_string(width) + "x" + std::to_string(height) +
                              " is out of range");
      channels = colour == 2 ? 3 : 4;
      have_header = true;
    } else if (type == "IDAT") {
      if (!have_header) throw Error(name, "PNG image data before the header");
      deflated.insert(deflated.end(), data, data + length);
    } else if (type == "IEND") {
      have_end = true;
    } else if (!(type[0] & 0x20)) {  // a critical chunk we do not know (PLTE: a palette)
      throw Error(name, "PNG chunk " + type + " is not supported");
    }
    at += 12 + length;
  }
  if (!have_header) throw Error(name, "PNG file without a header");
  if (!have_end) throw Error(name, "truncated PNG file (no IEND chunk)");

  const std::size_t stride = channels * static_cast<std::size_t>(width);
  const std::size_t expected = (stride + 1) * height;
  std::vector<std::uint8_t> raw(expected);
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw Error(name, "zlib could not start decompressing");
  z.next_in = deflated.data();
  z.avail_in = static_cast<uInt>(deflated.size());
  z.next_out = raw.data();
  z.avail_out = static_cast<uInt>(raw.size());
  const int status = inflate(&z, Z_FINISH);
  const std::size_t produced = raw.size() - z.avail_out;
  inflateEnd(&z);
  if (status != Z_STREAM_END || produced != expected) {
    if (status == Z_DATA_ERROR) throw Error(name, "PNG image data is damaged");
    throw Error(name, produced == expected ? "PNG image data is longer than the image"
                                           : "PNG image data is shorter than the image");
  }

  // Undo the filters in place, row by row (§9.2): a is the byte one pixel to the left, b the
  // byte above, c the byte above a.
  std::vector<std::uint8_t> prior(stride, 0), row(stride);
  Image image(static_cast<int>(width), static_cast<int>(height));
  for (std::uint32_t y = 0; y < height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? row[i - channels] : 0;
      const int b = prior[i];
      const int c = i >= static_cast<std::size_t>(channels) ? prior[i - channels] : 0;
      int predicted = 0;
      switch (filter) {
        case 0:
          predicted = 0;
          break;
        case 1:
          predicted = a;
          break;
        case 2:
          predicted = b;
          break;
        case 3:
          predicted = (a + b) / 2;
          break;
        case 4:
          predicted = paeth(a, b, c);
          break;
        default:
          throw Error(name, "PNG row " + std::to_string(y) + " has unknown filter type " +
                                std::to_string(filter));
      }
      row[i] = static_cast<std::uint8_t>(in[i] + predicted);
    }
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::uint8_t* p = &row[x * channels];
      if (channels == 3) {
        image.set(static_cast<int>(x), static_cast<int>(y), {p[0], p[1], p[2]});
      } else {  // over white, rounded
        auto over = [alpha = p[3]](int v) {
          return static_cast<std::uint8_t>((v * alpha + 255 * (255 - alpha) + 127) / 255);
        };
        image.set(static_cast<int>(x), static_cast<int>(y), {over(p[0]), over(p[1]), over(p[2])});
      }
    }
    std::swap(prior, row);
  }
  return image;
}

void write_png(const Image& image, const std::string& path) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path, "cannot open the PNG output file for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error(path, "cannot write the PNG file");
}

Image read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open the PNG file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path, "cannot read the PNG file");
  return decode_png(bytes, path);
}

double compare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height) return 1.0;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  if (n == 0) return 0.0;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(int{a.pixels[3 * i + k]} - int{b.pixels[3 * i + k]}));
    if (worst > threshold) ++differing;
  }
  return static_cast<double>(differing) / static_cast<double>(n);
}

}  // namespace grasp::render
