// The OFF reader (Geomview's Object File Format, ASCII): a keyword with
// optional prefixes ("OFF", "COFF", "NOFF", "STCNOFF", ...), the counts
// "vertices faces edges", one vertex per line ("x y z" and per-vertex
// normal/colour/texture values, which are skipped), one face per line
// ("n i_1 ... i_n" and an optional colour). Comments run from '#' to the end
// of the line. The counts are checked against what the file can hold before
// anything is reserved, and a file that ends early says where.
#include "import_internal.hpp"

namespace inertigrasp::geometry::import_detail {
namespace {

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

std::size_t count(const std::filesystem::path& path, TextCursor& text, const char* what) {
  const std::string_view token = text.token();
  long long n = 0;
  if (!parse_integer(token, n) || n < 0)
    fail(path, std::string("the OFF header's ") + what + " count is '" + std::string(token) +
                   "' (accepted: a non-negative integer)");
  return static_cast<std::size_t>(n);
}

}  // namespace

PolygonSoup read_off(const std::filesystem::path& path, const std::string& bytes) {
  TextCursor text(bytes, /*hash_comments=*/true);
  const std::string_view keyword = text.token();
  if (!ends_with(keyword, "OFF"))
    fail(path, "does not start with an OFF keyword (found " + quoted_content(keyword) + ")");
  const std::string_view prefixes = keyword.substr(0, keyword.size() - 3);
  if (prefixes.find('4') != std::string_view::npos || prefixes.find('n') != std::string_view::npos)
    fail(path, "is a " + std::string(keyword) + " file (4-D or n-D vertices); only 3-D OFF is accepted");
  if (text.token_on_line() == "BINARY")
    fail(path, "is binary OFF, which is not supported; write it as ASCII OFF, PLY or STL");

  // The keyword may share its line with the counts ("OFF 8 6 0"): restart
  // after the keyword.
  TextCursor counts(bytes, true);
  (void)counts.token();
  const std::size_t n_vertices = count(path, counts, "vertex");
  const std::size_t n_faces = count(path, counts, "face");
  (void)count(path, counts, "edge");
  counts.skip_line();
  text = counts;

  // An ASCII vertex takes at least 6 bytes ("0 0 0\n"), a face at least 2.
  const double needed = 6.0 * static_cast<double>(n_vertices) + 2.0 * static_cast<double>(n_faces);
  if (needed > static_cast<double>(bytes.size()))
    fail(path, "the header claims " + std::to_string(n_vertices) + " vertices and " + std::to_string(n_faces) +
                   " faces (at least " + std::to_string(static_cast<unsigned long long>(needed)) +
                   " bytes) but the file has only " + std::to_string(bytes.size()) + " bytes: truncated or corrupt");

  PolygonSoup soup;
  soup.vertices.reserve(n_vertices);
  for (std::size_t v = 0; v < n_vertices; ++v) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = text.token();
      if (token.empty())
        fail(path, "ends after " + std::to_string(v) + " of the " + std::to_string(n_vertices) +
                       " vertices its header announces");
      if (!parse_double(token, p[k]))
        fail(path, "vertex " + std::to_string(v) + " (line " + std::to_string(text.line()) + ") has coordinate " + quoted_content(token) + ", not a number");
    }
    soup.vertices.push_back(p);
    text.skip_line();  // normals, colours, texture coordinates
  }

  std::vector<Index> polygon;
  soup.start.reserve(n_faces + 1);
  for (std::size_t f = 0; f < n_faces; ++f) {
    const std::string_view size_token = text.token();
    if (size_token.empty())
      fail(path, "ends after " + std::to_string(f) + " of the " + std::to_string(n_faces) +
                     " faces its header announces");
    long long n = 0;
    if (!parse_integer(size_token, n) || n < 0)
      fail(path, "face " + std::to_string(f) + " (line " + std::to_string(text.line()) + ") starts with " + quoted_content(size_token) + " instead of its vertex count");
    if (static_cast<unsigned long long>(n) > kMaxPolygonVertices)
      fail(path, "face " + std::to_string(f) + " is a polygon of " + std::to_string(n) +
                     " vertices (accepted: at most " + std::to_string(kMaxPolygonVertices) + "; triangulate it first)");
    polygon.clear();
    for (long long k = 0; k < n; ++k) {
      const std::string_view token = text.token();
      long long i = 0;
      if (!parse_integer(token, i))
        fail(path, "face " + std::to_string(f) + " (line " + std::to_string(text.line()) + ") lists " + quoted_content(token) + " where a vertex index belongs");
      if (i < 0 || i >= static_cast<long long>(n_vertices))
        fail(path, "face " + std::to_string(f) + " refers to vertex index " + std::to_string(i) +
                       ", out of range (the file has " + std::to_string(n_vertices) + " vertices)");
      polygon.push_back(static_cast<Index>(i));
    }
    soup.add_polygon(path, polygon, "face", f);
    text.skip_line();  // a face colour
  }
  return soup;
}

}  // namespace inertigrasp::geometry::import_detail
