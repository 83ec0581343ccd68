// The STL reader, binary and ASCII. A file whose size is exactly
// 84 + 50 n bytes, n being the little-endian count at byte 80, is binary
// (binary files often begin with "solid" too); otherwise a file beginning
// with "solid" is ASCII, and anything else is a binary file whose count
// does not match its size. Facets are unindexed (three new vertices each);
// their stored normals are ignored (the winding is what repair orients).
// ASCII keywords are case-insensitive; several solids in one file are read
// one after another; a facet loop of more than three vertices is a polygon.
#include "import_internal.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>

namespace inertigrasp::geometry::import_detail {
namespace {

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::uint32_t little_u32(const char* p) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(p[k]);
  return v;
}

float little_f32(const char* p) { return std::bit_cast<float>(little_u32(p)); }

PolygonSoup read_binary(const std::string& bytes) {
  const std::size_t facets = little_u32(bytes.data() + 80);
  PolygonSoup soup;
  soup.precision = CoordinatePrecision::FileSingle;
  soup.vertices.reserve(3 * facets);
  soup.indices.reserve(3 * facets);
  soup.start.reserve(facets + 1);
  for (std::size_t f = 0; f < facets; ++f) {
    const char* facet = bytes.data() + 84 + 50 * f + 12;  // after the stored normal
    for (int k = 0; k < 3; ++k) {
      const char* v = facet + 12 * k;
      soup.indices.push_back(static_cast<Index>(soup.vertices.size()));
      soup.vertices.emplace_back(little_f32(v), little_f32(v + 4), little_f32(v + 8));
    }
    soup.start.push_back(soup.indices.size());
  }
  return soup;
}

PolygonSoup read_ascii(const std::filesystem::path& path, const std::string& bytes) {
  TextCursor text(bytes, /*hash_comments=*/false);
  PolygonSoup soup;
  std::vector<Index> polygon;
  std::size_t facets = 0;
  const auto expect = [&](std::string_view keyword) {
    const std::string_view token = text.token();
    if (!equals_ignoring_case(token, keyword))
      fail(path, "ASCII STL line " + std::to_string(text.line()) + ": expected '" + std::string(keyword) + "', found " + quoted_content(token) + "");
  };
  while (true) {
    const std::string_view token = text.token();
    if (token.empty()) break;
    if (equals_ignoring_case(token, "solid") || equals_ignoring_case(token, "endsolid")) {
      text.skip_line();  // the solid's name
      continue;
    }
    if (!equals_ignoring_case(token, "facet"))
      fail(path, "ASCII STL line " + std::to_string(text.line()) + ": expected 'facet', found " + quoted_content(token) + "");
    text.skip_line();  // "normal nx ny nz"
    expect("outer");
    expect("loop");
    polygon.clear();
    while (true) {
      const std::string_view keyword = text.token();
      if (equals_ignoring_case(keyword, "endloop")) break;
      if (!equals_ignoring_case(keyword, "vertex"))
        fail(path, "ASCII STL line " + std::to_string(text.line()) + ": expected 'vertex' or 'endloop', found " + quoted_content(keyword) + "");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view number = text.token();
        if (!parse_double(number, p[k]))
          fail(path, "ASCII STL line " + std::to_string(text.line()) + ": vertex coordinate " + quoted_content(number) + " is not a number");
      }
      if (polygon.size() == kMaxPolygonVertices)
        fail(path, "ASCII STL facet " + std::to_string(facets) + " has more than " +
                       std::to_string(kMaxPolygonVertices) + " vertices");
      polygon.push_back(static_cast<Index>(soup.vertices.size()));
      soup.vertices.push_back(p);
    }
    expect("endfacet");
    soup.add_polygon(path, polygon, "facet", facets++);
  }
  return soup;
}

bool starts_with_solid(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return equals_ignoring_case(std::string_view(bytes).substr(i, 5), "solid");
}

}  // namespace

PolygonSoup read_stl(const std::filesystem::path& path, const std::string& bytes) {
  if (bytes.size() >= 84) {
    const std::uint64_t facets = little_u32(bytes.data() + 80);
    if (bytes.size() == 84 + 50 * facets) return read_binary(bytes);
    // Binary files often begin with "solid" too; text has no NUL bytes.
    if (!starts_with_solid(bytes) || std::memchr(bytes.data() + 80, '\0', std::min<std::size_t>(bytes.size() - 80, 4096)))
      fail(path, "binary STL declares " + std::to_string(facets) + " facets (" + std::to_string(84 + 50 * facets) +
                     " bytes) but the file has " + std::to_string(bytes.size()) + " bytes: truncated or corrupt");
  } else if (!starts_with_solid(bytes)) {
    fail(path, "is too short for a binary STL (" + std::to_string(bytes.size()) +
                   " bytes, at least 84) and does not start with 'solid'");
  }
  return read_ascii(path, bytes);
}

}  // namespace inertigrasp::geometry::import_detail
