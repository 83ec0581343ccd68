// Manifest parsing and validation (format: batch_manifest.hpp).
#include "batch_manifest.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace inertigrasp::apps {
namespace {

const std::set<std::string> kKeys = {"file", "name", "scale", "longest_side", "mass", "density"};

bool name_character(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '+' || c == '-';
}

std::string default_name(const std::string& file) {
  std::string name = std::filesystem::path(file).stem().string();
  for (char& c : name)
    if (!name_character(c)) c = '_';
  if (!name.empty() && name.front() == '.') name.front() = '_';
  return name;
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    cells.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return cells;
    start = tab + 1;
  }
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \r") - first + 1);
}

/// The raw key -> text cells of one object, from either format.
using Fields = std::map<std::string, std::string>;

class ManifestReader {
 public:
  explicit ManifestReader(std::filesystem::path manifest) : manifest_(std::move(manifest)) {}

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError("manifest " + manifest_.string() + " line " + std::to_string(line) + ": " + what);
  }

  double positive(std::size_t line, const std::string& key, const std::string& text) const {
    std::size_t used = 0;
    double value = std::nan("");
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value) || value <= 0.0)
      fail(line, key + " '" + text + "' (accepted: a finite number > 0)");
    return value;
  }

  ManifestEntry entry(std::size_t line, std::size_t index, const Fields& fields) const {
    for (const auto& [key, value] : fields)
      if (kKeys.count(key) == 0)
        fail(line, "unknown key '" + key + "' (accepted: file, name, scale, longest_side, mass, density)");
    ManifestEntry e;
    e.index = index;
    e.line = line;
    const auto get = [&](const std::string& key) -> std::optional<std::string> {
      const auto it = fields.find(key);
      if (it == fields.end() || it->second.empty()) return std::nullopt;
      return it->second;
    };
    const auto file = get("file");
    if (!file) fail(line, "no file");
    e.file = *file;
    const std::filesystem::path file_path(*file);
    e.path = file_path.is_absolute() ? file_path : manifest_.parent_path() / file_path;
    e.name = get("name").value_or(default_name(*file));
    if (e.name.empty() || e.name.front() == '.' ||
        e.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._+-") !=
            std::string::npos)
      fail(line, "name '" + e.name + "' (accepted: characters A-Z a-z 0-9 . _ + -, not starting with '.')");
    if (const auto v = get("scale")) e.scale = positive(line, "scale", *v);
    if (const auto v = get("longest_side")) e.longest_side = positive(line, "longest_side", *v);
    if (const auto v = get("mass")) e.mass = positive(line, "mass", *v);
    if (const auto v = get("density")) e.density = positive(line, "density", *v);
    if (e.scale && e.longest_side) fail(line, "both scale and longest_side (accepted: at most one)");
    if (e.mass && e.density) fail(line, "both mass and density (accepted: at most one)");
    return e;
  }

  Fields json_fields(std::size_t line, const std::string& text) const {
    nlohmann::json object;
    try {
      object = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      fail(line, std::string("not a JSON object: ") + e.what());
    }
    if (!object.is_object()) fail(line, "not a JSON object");
    Fields fields;
    for (const auto& [key, value] : object.items()) {
      if (value.is_string())
        fields[key] = value.get<std::string>();
      else if (value.is_number())
        // Shortest text that reads back to the same double.
        fields[key] = value.dump();
      else if (!value.is_null())
        fail(line, "'" + key + "' must be a string or a number");
    }
    return fields;
  }

  std::vector<ManifestEntry> read() const {
    std::ifstream in(manifest_);
    if (!in) throw InputError("manifest " + manifest_.string() + ": cannot be read");
    std::vector<ManifestEntry> entries;
    std::optional<std::vector<std::string>> header;  // TSV columns
    bool json_lines = false;
    std::map<std::string, std::size_t> name_line;
    std::string raw;
    for (std::size_t line = 1; std::getline(in, raw); ++line) {
      const std::string text = trim(raw);
      if (text.empty() || text.front() == '#') continue;
      if (!json_lines && !header) {
        if (text.front() == '{') {
          json_lines = true;
        } else {
          header = split_tabs(text);
          for (auto& column : *header) column = trim(column);
          std::set<std::string> seen;
          for (const auto& column : *header) {
            if (kKeys.count(column) == 0)
              fail(line, "unknown column '" + column + "' (accepted: file, name, scale, longest_side, mass, density)");
            if (!seen.insert(column).second) fail(line, "column '" + column + "' twice");
          }
          if (seen.count("file") == 0) fail(line, "the header has no 'file' column");
          continue;
        }
      }
      Fields fields;
      if (json_lines) {
        fields = json_fields(line, text);
      } else {
        const auto cells = split_tabs(raw);
        if (cells.size() > header->size())
          fail(line, std::to_string(cells.size()) + " cells for " + std::to_string(header->size()) + " columns");
        for (std::size_t c = 0; c < cells.size(); ++c) fields[(*header)[c]] = trim(cells[c]);
      }
      ManifestEntry e = entry(line, entries.size(), fields);
      if (const auto [it, inserted] = name_line.emplace(e.name, line); !inserted)
        fail(line, "name '" + e.name + "' already used on line " + std::to_string(it->second) +
                       " (names must be unique: they name the output files)");
      entries.push_back(std::move(e));
    }
    if (entries.empty()) throw InputError("manifest " + manifest_.string() + ": no objects");
    return entries;
  }

 private:
  std::filesystem::path manifest_;
};

}  // namespace

std::vector<ManifestEntry> read_manifest(const std::filesystem::path& manifest) {
  return ManifestReader(manifest).read();
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto number = [&](const std::string& part, std::size_t& value) {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) return false;
    value = std::stoul(part);
    return true;
  };
  Shard shard;
  if (slash == std::string::npos || !number(text.substr(0, slash), shard.index) ||
      !number(text.substr(slash + 1), shard.count) || shard.count == 0 || shard.index >= shard.count)
    throw InputError("--shard '" + text + "' (accepted: I/N with integers 0 <= I < N, e.g. 0/4)");
  return shard;
}

}  // namespace inertigrasp::apps
