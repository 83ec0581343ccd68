// See import_header_check.hpp. Lower bounds per element: an ASCII OFF vertex
// takes at least 6 bytes ("0 0 0\n"), a face at least 2 ("0\n"); an ASCII
// PLY property at least 2 ("0 "); a binary PLY element the sizes of its
// scalar properties plus the count of each list (lists may be empty).
#include "import_header_check.hpp"

#include <assimp/DefaultLogger.hpp>

#include <stdexcept>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace inertigrasp::geometry::import_detail {
namespace {

constexpr std::size_t kHeaderBytes = 1 << 16;  // headers are short; a PLY comment block fits easily

std::string read_head(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kHeaderBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return head;
}

bool parse_count(const std::string& token, long double& value) {
  if (token.empty() || !std::all_of(token.begin(), token.end(), [](unsigned char c) { return std::isdigit(c); }))
    return false;
  value = std::stold(token);
  return true;
}

std::string claim(long double needed, std::uintmax_t available, const std::string& what) {
  std::ostringstream out;
  out.precision(3);
  out << "the header claims " << what << " (at least " << needed << " bytes) but the file has only " << available
      << " bytes of data: truncated or corrupt";
  return out.str();
}

std::optional<std::string> check_off(const std::string& head, std::uintmax_t file_size) {
  // Tokens of the header, comments (# to the end of the line) skipped.
  std::vector<std::string> tokens;
  std::size_t pos = 0;
  while (tokens.size() < 5 && pos < head.size()) {
    const char c = head[pos];
    if (c == '#') {
      while (pos < head.size() && head[pos] != '\n') ++pos;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++pos;
    } else {
      const std::size_t start = pos;
      while (pos < head.size() && !std::isspace(static_cast<unsigned char>(head[pos])) && head[pos] != '#') ++pos;
      tokens.push_back(head.substr(start, pos - start));
    }
  }
  if (tokens.size() < 3) return std::nullopt;
  const std::string& keyword = tokens[0];
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0) return std::nullopt;
  if (tokens[1] == "BINARY") return std::nullopt;  // binary OFF: not sized here
  long double vertices = 0, faces = 0;
  if (!parse_count(tokens[1], vertices) || !parse_count(tokens[2], faces)) return std::nullopt;
  const long double needed = 6.0L * vertices + 2.0L * faces;
  if (needed <= static_cast<long double>(file_size)) return std::nullopt;
  std::ostringstream what;
  what.precision(12);
  what << vertices << " vertices and " << faces << " faces";
  return claim(needed, file_size, what.str());
}

std::optional<std::size_t> binary_size(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},  {"uint8", 1},  {"short", 2},   {"ushort", 2},  {"int16", 2},
      {"uint16", 2}, {"int", 4},   {"uint", 4},  {"int32", 4},  {"uint32", 4},  {"float", 4},   {"float32", 4},
      {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  if (it == sizes.end()) return std::nullopt;
  return it->second;
}

std::optional<std::string> check_ply(const std::string& head, std::uintmax_t file_size) {
  if (head.rfind("ply", 0) != 0) return std::nullopt;
  // end_header must be a line of its own: inside another word
  // ("vertex_indicmotend_header") assimp does not see it either.
  std::size_t end = std::string::npos;
  for (std::size_t at = head.find("\nend_header"); at != std::string::npos; at = head.find("\nend_header", at + 1)) {
    const std::size_t after = at + 11;
    if (after == head.size() || head[after] == '\n' || head[after] == '\r') {
      end = at + 1;
      break;
    }
  }
  // assimp 5.2's binary PLY reader reads out of bounds (SIGSEGV) when the
  // header never ends, e.g. "end]header", and its ASCII reader loops forever
  // (tests/fuzz/mesh_pipeline_fuzz; tests/fuzz/regressions/mesh_pipeline_fuzz/
  // ply_without_end_header.bin, ply_ascii_without_end_header_hang.bin).
  if (end == std::string::npos)
    return std::string("the PLY header has no end_header line in its first ") + std::to_string(kHeaderBytes) +
           " bytes: truncated or corrupt (not given to assimp, whose PLY reader crashes or hangs on it)";
  std::istringstream lines(head.substr(0, end));
  std::string line;
  bool ascii = false;
  struct Element {
    std::string name;
    long double count = 0;
    long double min_bytes = 0;
  };
  std::vector<Element> elements;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (keyword == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      if (!parse_count(count, e.count)) return std::nullopt;
      elements.push_back(e);
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // the count's type: an empty list is the count alone
      const auto size = binary_size(type);
      if (!size) return std::nullopt;
      elements.back().min_bytes += ascii ? 2.0L : static_cast<long double>(*size);
    }
  }
  const std::uintmax_t body = file_size > end ? file_size - end : 0;
  long double needed = 0;
  std::ostringstream what;
  what.precision(12);
  for (const Element& e : elements) {
    needed += e.count * e.min_bytes;
    what << (what.tellp() > 0 ? ", " : "") << e.count << " " << e.name;
  }
  if (needed <= static_cast<long double>(body)) return std::nullopt;
  return claim(needed, body, what.str());
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// The line's text before a '#' comment, split at whitespace.
std::vector<std::string> tokens_of(const std::string& line) {
  std::istringstream words(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string w; words >> w;) out.push_back(w);
  return out;
}

}  // namespace

std::optional<std::string> negative_off_face_index(const std::filesystem::path& path) {
  if (lower_extension(path) != ".off") return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  // Header: the keyword, then the counts (on the keyword's line or the next).
  std::vector<std::string> header;
  while (header.size() < 3 && std::getline(in, line))
    for (const std::string& t : tokens_of(line)) header.push_back(t);
  long double vertices = 0, faces = 0;
  if (header.size() < 3 || header[0].size() < 3 || header[0].compare(header[0].size() - 3, 3, "OFF") != 0 ||
      header[1] == "BINARY" || !parse_count(header[1], vertices) || !parse_count(header[2], faces))
    return std::nullopt;
  for (long double v = 0; v < vertices && std::getline(in, line);)
    if (!tokens_of(line).empty()) ++v;
  for (long double f = 0; f < faces && std::getline(in, line);) {
    const std::vector<std::string> t = tokens_of(line);
    if (t.empty()) continue;
    std::size_t n = 0;
    if (!std::all_of(t[0].begin(), t[0].end(), [](unsigned char c) { return std::isdigit(c); })) return std::nullopt;
    n = static_cast<std::size_t>(std::min<long double>(std::stold(t[0]), static_cast<long double>(t.size())));
    for (std::size_t k = 1; k <= n && k < t.size(); ++k)
      if (t[k].front() == '-') {
        std::ostringstream out;
        out << "face " << static_cast<unsigned long long>(f) << " lists vertex index " << t[k]
            << " (accepted: 0 to " << static_cast<unsigned long long>(vertices) - 1 << ")";
        return out.str();
      }
    ++f;
  }
  return std::nullopt;
}

std::optional<std::string> implausible_header_counts(const std::filesystem::path& path, std::uintmax_t file_size) {
  const std::string ext = lower_extension(path);
  if (ext != ".off" && ext != ".ply") return std::nullopt;
  const std::string head = read_head(path);
  return ext == ".off" ? check_off(head, file_size) : check_ply(head, file_size);
}

}  // namespace inertigrasp::geometry::import_detail

// Debian's assimp 5.2 is built with ASSIMP_BUILD_DEBUG: its internal
// ai_assert checks call Assimp::aiAssertViolation, which prints and calls
// abort(). A PLY file with an unknown list type made TriangulateProcess
// assert ("numOut != pMesh->mNumFaces") and kill the process
// (tests/fuzz/regressions/mesh_pipeline_fuzz/ply_unknown_list_type_assert.bin).
// libassimp calls the function through its PLT, so this definition in the
// program replaces it: it logs the failed check as an assimp error and
// throws, which Importer::ReadFile catches (it returns no scene), and the
// importer refuses the file with an InputError. (DeadlyImportError cannot be
// thrown from here: its base constructor is not exported.) Defined here because this
// translation unit is always linked with the importer. Exported even from a
// shared object built with hidden visibility (the Python module): loaded
// with RTLD_LOCAL, the module comes before its dependency libassimp in the
// scope libassimp's PLT entries are bound in, so the module's definition
// wins there too (tests/python/test_geometry.py checks it).
namespace Assimp {
[[gnu::visibility("default")]] void aiAssertViolation(const char* failed_expression, const char* file, int line) {
  const std::string message = std::string("assimp internal check failed: ") + failed_expression + " (" + file + ":" +
                              std::to_string(line) + ")";
  DefaultLogger::get()->error(message.c_str());
  throw std::runtime_error(message);
}
}  // namespace Assimp
