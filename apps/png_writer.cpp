// PNG encoding (png_writer.hpp). Chunk layout: length (4 bytes, big endian),
// type, data, CRC-32 over type and data.
#include "png_writer.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <zlib.h>

#include <fstream>

namespace inertigrasp::apps {
namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void chunk(std::vector<std::uint8_t>& out, const char type[4], const std::vector<std::uint8_t>& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::vector<std::uint8_t> encode_png_rgb(const std::vector<std::uint8_t>& rgb, int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw InputError("PNG size " + std::to_string(width) + "x" + std::to_string(height) +
                     " (accepted: 1..16384 each)");
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  if (rgb.size() != 3 * w * h) throw InputError("PNG: pixel buffer does not hold width * height RGB pixels");
  // Each row: filter byte 0 (None), then the row's bytes.
  std::vector<std::uint8_t> raw;
  raw.reserve(h * (3 * w + 1));
  for (std::size_t y = 0; y < h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + static_cast<std::ptrdiff_t>(3 * w * y),
               rgb.begin() + static_cast<std::ptrdiff_t>(3 * w * (y + 1)));
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), Z_BEST_COMPRESSION) != Z_OK)
    throw std::runtime_error("PNG: zlib compress2 failed");
  packed.resize(packed_size);

  std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // bit depth 8, colour type 2 (RGB), deflate, filter 0, no interlace
  chunk(out, "IHDR", header);
  chunk(out, "IDAT", packed);
  chunk(out, "IEND", {});
  return out;
}

void write_png_rgb(const std::string& file, const std::vector<std::uint8_t>& rgb, int width, int height) {
  const std::vector<std::uint8_t> png = encode_png_rgb(rgb, width, height);
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file + ": cannot write the PNG output");
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!out) throw InputError(file + ": writing the PNG output failed");
}

}  // namespace inertigrasp::apps
