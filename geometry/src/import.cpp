// import_mesh(): checks shared by every reader, the choice of reader, and the
// polygon soup -> TriangleMesh step (see import.hpp).
#include "import_internal.hpp"
#include "position_hash.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace inertigrasp::geometry {

namespace import_detail {

void fail(const std::filesystem::path& path, const std::string& what) {
  std::string message = "mesh file '";  // built by appending: g++ 12 warns (-Wrestrict) on "'" + string
  message += path.string();
  message += "': ";
  message += what;
  throw InputError(message);
}

std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened for reading");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::string bytes;
  if (!ec) bytes.resize(static_cast<std::size_t>(size));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

void PolygonSoup::add_polygon(const std::filesystem::path& path, std::vector<Index>& polygon, const char* where,
                              std::size_t number) {
  if (polygon.size() < 3) {
    ++dropped_primitives;
    return;
  }
  if (polygon.size() > kMaxPolygonVertices)
    fail(path, std::string(where) + " " + std::to_string(number) + " is a polygon of " +
                   std::to_string(polygon.size()) + " vertices (accepted: at most " +
                   std::to_string(kMaxPolygonVertices) + "; triangulate it first)");
  for (const Index i : polygon)
    if (i >= vertices.size())
      fail(path, std::string(where) + " " + std::to_string(number) + " refers to vertex " + std::to_string(i) +
                     ", out of range (the file has " + std::to_string(vertices.size()) + " vertices)");
  indices.insert(indices.end(), polygon.begin(), polygon.end());
  start.push_back(indices.size());
}

void TextCursor::skip_blanks(bool cross_lines) {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      if (!cross_lines) return;
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comments_ && c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      return;
    }
  }
}

std::string_view TextCursor::token() {
  skip_blanks(true);
  const std::size_t begin = pos_;
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || (comments_ && c == '#')) break;
    ++pos_;
  }
  return text_.substr(begin, pos_ - begin);
}

std::string_view TextCursor::token_on_line() {
  skip_blanks(false);
  if (pos_ >= text_.size() || text_[pos_] == '\n') return {};
  return token();
}

bool TextCursor::at_line_end() {
  skip_blanks(false);
  return pos_ >= text_.size() || text_[pos_] == '\n';
}

void TextCursor::skip_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
}

std::string quoted_content(std::string_view text) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  for (const char ch : text.substr(0, 32)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (text.size() > 32) out += "...";
  return out + "'";
}

bool parse_double(std::string_view token, double& value) {
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = first + token.size();
  if (*first == '+') ++first;  // from_chars refuses a leading '+', which text writers do emit
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

bool parse_integer(std::string_view token, long long& value) {
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = first + token.size();
  if (*first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

}  // namespace import_detail

namespace {

using namespace import_detail;

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// No reader here has Open Inventor, and assimp reports only "no suitable
// reader": say what the file is and what to do instead.
bool starts_with_inventor_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[9] = {};
  in.read(head, sizeof head);
  return in.gcount() == sizeof head && std::string(head, sizeof head) == "#Inventor";
}

using OwnReader = PolygonSoup (*)(const std::filesystem::path&, const std::string&);

OwnReader own_reader(const std::string& format) {
  if (format == "off") return read_off;
  if (format == "obj") return read_obj;
  if (format == "ply") return read_ply;
  if (format == "stl") return read_stl;
  return nullptr;
}

/// One vertex per bitwise-equal position, in first-use order.
void weld_identical_positions(TriangleMesh& mesh) {
  detail::FirstAtPosition first(mesh.vertices.size());
  std::vector<Index> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto next = static_cast<Index>(kept.size());
    remap[v] = first.find_or_insert(mesh.vertices[v], next, [&](Index i) -> const Eigen::Vector3d& { return kept[i]; });
    if (remap[v] == next) kept.push_back(mesh.vertices[v]);
  }
  for (Triangle& t : mesh.triangles)
    for (Index& i : t) i = remap[i];
  mesh.vertices = std::move(kept);
}

ImportedMesh read_own(const std::filesystem::path& path, const std::string& format, OwnReader reader,
                      const ImportOptions& options) {
  PolygonSoup soup = reader(path, read_file_bytes(path));
  ImportedMesh result;
  result.format = format;
  result.reader = "inertigrasp-" + format;
  result.precision = soup.precision;
  result.dropped_primitives = soup.dropped_primitives;
  result.warnings = std::move(soup.warnings);
  result.mesh.vertices = std::move(soup.vertices);
  result.mesh.triangles.reserve(soup.indices.size() >= 2 * soup.polygons() ? soup.indices.size() - 2 * soup.polygons() : 0);
  for (std::size_t p = 0; p < soup.polygons(); ++p) {
    bool fanned = false;
    triangulate_polygon(result.mesh.vertices, soup.indices.data() + soup.start[p], soup.start[p + 1] - soup.start[p],
                        result.mesh.triangles, fanned);
    if (fanned) ++result.polygons_fanned;
  }
  if (result.polygons_fanned > 0)
    result.warnings.push_back(std::to_string(result.polygons_fanned) +
                              " polygons had no ear to clip (self-intersecting or folded) and were triangulated as fans");
  if (!result.mesh.triangles.empty()) result.source_meshes = result.mesh_instances = 1;
  if (options.join_identical_vertices) weld_identical_positions(result.mesh);
  return result;
}

}  // namespace

const char* to_string(CoordinatePrecision precision) {
  switch (precision) {
    case CoordinatePrecision::Double: return "double";
    case CoordinatePrecision::FileSingle: return "float32-in-file";
    case CoordinatePrecision::ReaderSingle: return "float32-reader";
  }
  return "?";
}

ImportedMesh import_mesh_detailed(const std::filesystem::path& path, const ImportOptions& options) {
  if (!std::isfinite(options.scale) || !(options.scale > 0.0)) {
    std::ostringstream msg;
    msg << "ImportOptions::scale = " << options.scale << " for '" << path.string() << "': must be finite and > 0";
    throw InputError(msg.str());
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "is not a regular file");
  if (std::filesystem::file_size(path, ec) == 0) fail(path, "is empty (0 bytes)");
  if (starts_with_inventor_header(path))
    fail(path, "is Open Inventor (.iv), which no reader here handles; convert it to OBJ, OFF, PLY or STL first");

  const std::string format = lower_extension(path);
  const OwnReader reader = options.reader == MeshReader::Automatic ? own_reader(format) : nullptr;
  ImportedMesh result = reader ? read_own(path, format, reader, options) : read_with_assimp(path, format, options);

  if (result.mesh.triangles.empty())
    fail(path, "contains no triangles (" + std::to_string(result.dropped_primitives) + " point/line primitives ignored)");
  for (std::size_t v = 0; v < result.mesh.vertices.size(); ++v) {
    result.mesh.vertices[v] *= options.scale;
    if (!result.mesh.vertices[v].allFinite())
      fail(path, "vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or inf) after import");
  }
  return result;
}

TriangleMesh import_mesh(const std::filesystem::path& path, const ImportOptions& options) {
  return import_mesh_detailed(path, options).mesh;
}

}  // namespace inertigrasp::geometry
