// The Wavefront OBJ reader: "v x y z [w | r g b]" vertices and "f" faces
// whose corners are "v", "v/vt", "v//vn" or "v/vt/vn", 1-based, negative
// indices counting back from the last vertex read so far (the format's
// relative references). "l" and "p" elements are counted as dropped
// primitives; every other statement (vt, vn, g, o, s, usemtl, mtllib,
// curves and surfaces) is ignored. A backslash at the end of a line joins it
// to the next.
#include "import_internal.hpp"

namespace inertigrasp::geometry::import_detail {
namespace {

/// The text with "\\\n" continuations removed (only when there are any).
std::string join_continued_lines(const std::string& bytes) {
  std::string out;
  out.reserve(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i] == '\\') {
      std::size_t j = i + 1;
      if (j < bytes.size() && bytes[j] == '\r') ++j;
      if (j < bytes.size() && bytes[j] == '\n') {
        out += ' ';
        i = j;
        continue;
      }
    }
    out += bytes[i];
  }
  return out;
}

}  // namespace

PolygonSoup read_obj(const std::filesystem::path& path, const std::string& raw) {
  const bool continued = raw.find("\\\n") != std::string::npos || raw.find("\\\r\n") != std::string::npos;
  const std::string joined = continued ? join_continued_lines(raw) : std::string();
  TextCursor text(continued ? joined : raw, /*hash_comments=*/true);

  PolygonSoup soup;
  std::vector<Index> polygon;
  std::size_t faces = 0;
  while (!text.at_end()) {
    const std::string_view statement = text.token();
    if (statement.empty()) break;
    const std::size_t line = text.line();
    if (statement == "v") {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = text.token_on_line();
        if (!parse_double(token, p[k]))
          fail(path, "line " + std::to_string(line) + ": vertex coordinate " + quoted_content(token) + " is not a number (a vertex needs x y z)");
      }
      soup.vertices.push_back(p);
    } else if (statement == "f") {
      polygon.clear();
      std::size_t corners = 0;
      for (std::string_view corner = text.token_on_line(); !corner.empty(); corner = text.token_on_line()) {
        const std::string_view vertex = corner.substr(0, corner.find('/'));
        long long i = 0;
        if (!parse_integer(vertex, i))
          fail(path, "line " + std::to_string(line) + ": face corner " + quoted_content(corner) + " does not start with a vertex index");
        const long long n = static_cast<long long>(soup.vertices.size());
        if (i == 0 || i > n || i < -n)
          fail(path, "line " + std::to_string(line) + ": face vertex index " + std::to_string(i) +
                         " is out of range (" + std::to_string(n) +
                         " vertices read so far; 1-based, negative counts back)");
        if (++corners <= kMaxPolygonVertices) polygon.push_back(static_cast<Index>(i > 0 ? i - 1 : n + i));
      }
      if (corners > kMaxPolygonVertices)
        fail(path, "line " + std::to_string(line) + ": face " + std::to_string(faces) + " is a polygon of " +
                       std::to_string(corners) + " vertices (accepted: at most " +
                       std::to_string(kMaxPolygonVertices) + "; triangulate it first)");
      soup.add_polygon(path, polygon, "face", faces++);
    } else if (statement == "l" || statement == "p") {
      ++soup.dropped_primitives;
    }
    text.skip_line();
  }
  return soup;
}

}  // namespace inertigrasp::geometry::import_detail
