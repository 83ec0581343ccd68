// Private to the import translation units: the polygon soup every reader
// fills, the text cursor the ASCII readers share, and the readers themselves
// (one format per file). Readers throw InputError through fail(), which names
// the file; import.cpp turns the soup into a TriangleMesh.
#pragma once

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace inertigrasp::geometry::import_detail {

/// Polygons larger than this are refused: triangulation is quadratic in a
/// polygon's size and the repair of its fan of slivers worse (one
/// 20000-gon took 66 s and 1.2 GB through assimp).
inline constexpr std::size_t kMaxPolygonVertices = 4096;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what);

/// Polygons in compressed rows: polygon p is indices[start[p] .. start[p + 1]).
struct PolygonSoup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::size_t> start{0};
  std::vector<Index> indices;
  std::size_t dropped_primitives = 0;  ///< points and lines (fewer than 3 vertices)
  CoordinatePrecision precision = CoordinatePrecision::Double;
  std::vector<std::string> warnings;

  [[nodiscard]] std::size_t polygons() const { return start.size() - 1; }
  /// Appends a polygon, refusing out-of-range indices and oversized polygons
  /// (`where` names it in the message, e.g. "face 12"); fewer than three
  /// vertices count as a dropped primitive.
  void add_polygon(const std::filesystem::path& path, std::vector<Index>& polygon, const char* where,
                   std::size_t number);
};

/// The whole file in memory (readers index into it; files are at most a few
/// hundred MB, and reading at once is the fastest way).
[[nodiscard]] std::string read_file_bytes(const std::filesystem::path& path);

/// Whitespace-separated tokens of a text buffer, with '#' comments skipped
/// when `hash_comments` is set; keeps track of lines for messages and for
/// the line-oriented formats' "skip the rest of this line".
class TextCursor {
 public:
  TextCursor(std::string_view text, bool hash_comments) : text_(text), comments_(hash_comments) {}

  /// Next token, or empty at the end of the text.
  std::string_view token();
  /// Next token on the current line only (empty at the end of the line).
  std::string_view token_on_line();
  /// Skips to the start of the next line.
  void skip_line();
  /// True when only whitespace/comments remain on the current line.
  bool at_line_end();
  [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] std::size_t offset() const { return pos_; }

 private:
  void skip_blanks(bool cross_lines);
  std::string_view text_;
  bool comments_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

/// At most 32 characters of file content for a message, bytes outside
/// printable ASCII written as \xNN (a binary file must not break the
/// one-line message).
[[nodiscard]] std::string quoted_content(std::string_view text);

/// Exact decimal-to-double conversion of a whole token (std::from_chars is
/// correctly rounded); false for anything else, including "nan"/"inf"
/// spelled out (non-finite values are refused by the caller anyway).
bool parse_double(std::string_view token, double& value);
/// A whole token as a base-10 integer.
bool parse_integer(std::string_view token, long long& value);

/// assimp's reading of any format it knows, unscaled (import_assimp.cpp).
ImportedMesh read_with_assimp(const std::filesystem::path& path, const std::string& format,
                              const ImportOptions& options);

PolygonSoup read_off(const std::filesystem::path& path, const std::string& bytes);
PolygonSoup read_obj(const std::filesystem::path& path, const std::string& bytes);
PolygonSoup read_ply(const std::filesystem::path& path, const std::string& bytes);
PolygonSoup read_stl(const std::filesystem::path& path, const std::string& bytes);

/// Triangles of polygon `polygon` (indices into `vertices`), same
/// orientation: ear clipping in the plane of the polygon's Newell normal;
/// a polygon with no ear to clip (self-intersecting, or folded beyond
/// rounding) is finished as a fan and `fanned` is set.
void triangulate_polygon(const std::vector<Eigen::Vector3d>& vertices, const Index* polygon, std::size_t n,
                         std::vector<Triangle>& out, bool& fanned);

}  // namespace inertigrasp::geometry::import_detail
