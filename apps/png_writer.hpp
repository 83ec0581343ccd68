// A minimal PNG encoder (W3C PNG specification, 2nd edition): 8-bit RGB,
// no interlace, filter type 0 on every row, one zlib-compressed IDAT chunk.
// zlib (Debian's zlib1g) does the deflate and the CRC-32.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace inertigrasp::apps {

/// The PNG file of an image given as rows top to bottom, 3 bytes (R, G, B)
/// per pixel: rgb.size() must be 3 * width * height (else InputError).
[[nodiscard]] std::vector<std::uint8_t> encode_png_rgb(const std::vector<std::uint8_t>& rgb, int width, int height);

/// encode_png_rgb written to `file`; InputError when it cannot be written.
void write_png_rgb(const std::string& file, const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace inertigrasp::apps
