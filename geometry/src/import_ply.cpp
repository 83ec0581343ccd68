// The PLY reader (Stanford polygon format), ASCII and binary of either byte
// order: the header declares elements with scalar and list properties; the
// "vertex" element gives x, y, z (any scalar type, kept exactly: double
// properties stay double), the "face" element a list "vertex_indices" (or
// "vertex_index"), a "tristrips" element strips with -1 restarts; every
// other element and property is read past. Element counts are checked
// against the bytes that follow the header before anything is reserved, and
// every read is bounds-checked.
#include "import_internal.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <optional>

namespace inertigrasp::geometry::import_detail {
namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalar_type(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::Int8;
  if (name == "uchar" || name == "uint8") return Scalar::UInt8;
  if (name == "short" || name == "int16") return Scalar::Int16;
  if (name == "ushort" || name == "uint16") return Scalar::UInt16;
  if (name == "int" || name == "int32") return Scalar::Int32;
  if (name == "uint" || name == "uint32") return Scalar::UInt32;
  if (name == "float" || name == "float32") return Scalar::Float32;
  if (name == "double" || name == "float64") return Scalar::Float64;
  return std::nullopt;
}

std::size_t size_of(Scalar s) {
  switch (s) {
    case Scalar::Int8: case Scalar::UInt8: return 1;
    case Scalar::Int16: case Scalar::UInt16: return 2;
    case Scalar::Int32: case Scalar::UInt32: case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 0;
}

bool is_integral(Scalar s) { return s != Scalar::Float32 && s != Scalar::Float64; }

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;           // the item type for a list
  std::optional<Scalar> list_count_type;  // set for a list property
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t data_offset = 0;
};

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > begin) out.push_back(line.substr(begin, i - begin));
  }
  return out;
}

Header parse_header(const std::filesystem::path& path, const std::string& bytes) {
  Header header;
  std::size_t pos = 0, line_number = 0;
  bool have_format = false;
  while (true) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) fail(path, "the PLY header has no end_header line: truncated or not PLY");
    const std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::vector<std::string_view> w = words(line);
    const auto bad = [&](const std::string& what) {
      fail(path, "PLY header line " + std::to_string(line_number) + ": " + what);
    };
    if (line_number == 1) {
      if (w.size() != 1 || w[0] != "ply") fail(path, "does not start with the line 'ply'");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() < 2) bad("format without an encoding");
      if (w[1] == "ascii") header.encoding = Encoding::Ascii;
      else if (w[1] == "binary_little_endian") header.encoding = Encoding::BinaryLittle;
      else if (w[1] == "binary_big_endian") header.encoding = Encoding::BinaryBig;
      else bad("unknown format '" + std::string(w[1]) + "' (accepted: ascii, binary_little_endian, binary_big_endian)");
      have_format = true;
    } else if (w[0] == "element") {
      long long n = 0;
      if (w.size() != 3 || !parse_integer(w[2], n) || n < 0) bad("expected 'element <name> <count>'");
      header.elements.push_back({std::string(w[1]), static_cast<std::size_t>(n), {}});
    } else if (w[0] == "property") {
      if (header.elements.empty()) bad("a property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        const auto count_type = scalar_type(w[2]), item_type = scalar_type(w[3]);
        if (!count_type || !item_type || !is_integral(*count_type)) bad("unknown list types");
        p.list_count_type = *count_type;
        p.type = *item_type;
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        const auto type = scalar_type(w[1]);
        if (!type) bad("unknown property type '" + std::string(w[1]) + "'");
        p.type = *type;
        p.name = std::string(w[2]);
      } else {
        bad("expected 'property <type> <name>' or 'property list <count type> <item type> <name>'");
      }
      header.elements.back().properties.push_back(std::move(p));
    } else {
      bad("unknown keyword " + quoted_content(w[0]) + "");
    }
  }
  if (!have_format) fail(path, "the PLY header has no format line");
  header.data_offset = pos;

  // The smallest number of bytes the declared elements could take.
  double needed = 0.0;
  for (const Element& e : header.elements) {
    double per_element = 0.0;
    for (const Property& p : e.properties)
      per_element += header.encoding == Encoding::Ascii ? 2.0
                     : p.list_count_type ? static_cast<double>(size_of(*p.list_count_type))
                                         : static_cast<double>(size_of(p.type));
    needed += per_element * static_cast<double>(e.count);
  }
  const double available = static_cast<double>(bytes.size() - header.data_offset);
  if (needed > available)
    fail(path, "the PLY header claims elements needing at least " +
                   std::to_string(static_cast<unsigned long long>(needed)) + " bytes but only " +
                   std::to_string(bytes.size() - header.data_offset) + " follow it: truncated or corrupt");
  return header;
}

/// Reads values of the data section, ASCII tokens or binary scalars.
class DataReader {
 public:
  DataReader(const std::filesystem::path& path, const std::string& bytes, const Header& header)
      : path_(path), bytes_(bytes), encoding_(header.encoding), pos_(header.data_offset),
        text_(std::string_view(bytes).substr(header.data_offset), false) {}

  double real(Scalar type) {
    if (encoding_ == Encoding::Ascii) {
      const std::string_view token = next_token();
      double value = 0.0;
      if (!parse_double(token, value)) fail(path_, "PLY data value " + quoted_content(token) + " is not a number");
      return value;
    }
    return binary(type);
  }

  long long integer(Scalar type) {
    if (encoding_ == Encoding::Ascii) {
      const std::string_view token = next_token();
      long long value = 0;
      if (!parse_integer(token, value))
        fail(path_, "PLY data value " + quoted_content(token) + " is not an integer");
      return value;
    }
    const double value = binary(type);
    if (!is_integral(type) && value != static_cast<double>(static_cast<long long>(value)))
      fail(path_, "PLY list holds a non-integer index");
    return static_cast<long long>(value);
  }

  void skip(Scalar type) {
    if (encoding_ == Encoding::Ascii) {
      (void)next_token();
    } else {
      need(size_of(type));
      pos_ += size_of(type);
    }
  }

 private:
  std::string_view next_token() {
    const std::string_view token = text_.token();
    if (token.empty()) fail(path_, "PLY data ends before every element declared in the header was read");
    return token;
  }

  void need(std::size_t n) {
    if (pos_ + n > bytes_.size())
      fail(path_, "PLY data ends before every element declared in the header was read");
  }

  template <class T>
  T load() {
    need(sizeof(T));
    std::array<char, sizeof(T)> raw;
    std::memcpy(raw.data(), bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    const bool file_little = encoding_ == Encoding::BinaryLittle;
    if (file_little != (std::endian::native == std::endian::little)) std::reverse(raw.begin(), raw.end());
    T value;
    std::memcpy(&value, raw.data(), sizeof(T));
    return value;
  }

  double binary(Scalar type) {
    switch (type) {
      case Scalar::Int8: return load<std::int8_t>();
      case Scalar::UInt8: return load<std::uint8_t>();
      case Scalar::Int16: return load<std::int16_t>();
      case Scalar::UInt16: return load<std::uint16_t>();
      case Scalar::Int32: return load<std::int32_t>();
      case Scalar::UInt32: return load<std::uint32_t>();
      case Scalar::Float32: return load<float>();
      case Scalar::Float64: return load<double>();
    }
    return 0.0;
  }

  const std::filesystem::path& path_;
  const std::string& bytes_;
  Encoding encoding_;
  std::size_t pos_;
  TextCursor text_;
};

std::optional<std::size_t> find_property(const Element& e, std::initializer_list<std::string_view> names, bool list) {
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    for (std::string_view name : names)
      if (e.properties[i].name == name && e.properties[i].list_count_type.has_value() == list) return i;
  return std::nullopt;
}

std::size_t list_length(const std::filesystem::path& path, DataReader& data, Scalar count_type, const char* what,
                        std::size_t number) {
  const long long n = data.integer(count_type);
  if (n < 0 || static_cast<unsigned long long>(n) > kMaxPolygonVertices)
    fail(path, std::string(what) + " " + std::to_string(number) + " lists " + std::to_string(n) +
                   " vertices (accepted: 0 to " + std::to_string(kMaxPolygonVertices) + ")");
  return static_cast<std::size_t>(n);
}

void skip_property(DataReader& data, const Property& p) {
  if (!p.list_count_type) {
    data.skip(p.type);
    return;
  }
  const long long n = data.integer(*p.list_count_type);
  for (long long k = 0; k < n; ++k) data.skip(p.type);
}

Index vertex_index(const std::filesystem::path& path, long long i, std::size_t vertices, const char* what,
                   std::size_t number) {
  if (i < 0 || i >= static_cast<long long>(vertices))
    fail(path, std::string(what) + " " + std::to_string(number) + " refers to vertex index " + std::to_string(i) +
                   ", out of range (the file has " + std::to_string(vertices) + " vertices)");
  return static_cast<Index>(i);
}

void read_vertices(const std::filesystem::path& path, DataReader& data, const Element& e, bool binary,
                   PolygonSoup& soup) {
  std::array<std::optional<std::size_t>, 3> xyz = {find_property(e, {"x"}, false), find_property(e, {"y"}, false),
                                                   find_property(e, {"z"}, false)};
  if (!xyz[0] || !xyz[1] || !xyz[2]) fail(path, "the PLY vertex element lacks a scalar x, y or z property");
  // Text is parsed into double whatever type the header names; binary
  // float properties are what the file holds.
  for (const auto& k : xyz)
    if (binary && e.properties[*k].type == Scalar::Float32) soup.precision = CoordinatePrecision::FileSingle;
  soup.vertices.reserve(e.count);
  std::vector<int> axis_of(e.properties.size(), -1);
  for (int k = 0; k < 3; ++k) axis_of[*xyz[static_cast<std::size_t>(k)]] = k;
  for (std::size_t v = 0; v < e.count; ++v) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t q = 0; q < e.properties.size(); ++q) {
      if (axis_of[q] >= 0) p[axis_of[q]] = data.real(e.properties[q].type);
      else skip_property(data, e.properties[q]);
    }
    soup.vertices.push_back(p);
  }
}

void read_faces(const std::filesystem::path& path, DataReader& data, const Element& e, PolygonSoup& soup,
                std::size_t vertices) {
  const auto list = find_property(e, {"vertex_indices", "vertex_index"}, true);
  if (!list) fail(path, "the PLY face element has no list property vertex_indices");
  std::vector<Index> polygon;
  soup.start.reserve(soup.start.size() + e.count);
  for (std::size_t f = 0; f < e.count; ++f) {
    for (std::size_t q = 0; q < e.properties.size(); ++q) {
      const Property& p = e.properties[q];
      if (q != *list) {
        skip_property(data, p);
        continue;
      }
      const std::size_t n = list_length(path, data, *p.list_count_type, "face", f);
      polygon.clear();
      for (std::size_t k = 0; k < n; ++k) polygon.push_back(vertex_index(path, data.integer(p.type), vertices, "face", f));
    }
    soup.add_polygon(path, polygon, "face", f);
  }
}

// A strip (a, b, c, d, ...) is the triangles (a b c), (c b d), (c d e), ...:
// every second one reversed so that all keep the strip's orientation.
void read_tristrips(const std::filesystem::path& path, DataReader& data, const Element& e, PolygonSoup& soup,
                    std::size_t vertices) {
  const auto list = find_property(e, {"vertex_indices"}, true);
  if (!list) fail(path, "the PLY tristrips element has no list property vertex_indices");
  std::vector<Index> strip, triangle(3);
  std::size_t triangles = 0;
  const auto flush = [&] {
    for (std::size_t k = 2; k < strip.size(); ++k) {
      triangle = k % 2 == 0 ? std::vector<Index>{strip[k - 2], strip[k - 1], strip[k]}
                            : std::vector<Index>{strip[k - 1], strip[k - 2], strip[k]};
      soup.add_polygon(path, triangle, "strip triangle", triangles++);
    }
    strip.clear();
  };
  for (std::size_t s = 0; s < e.count; ++s) {
    for (std::size_t q = 0; q < e.properties.size(); ++q) {
      const Property& p = e.properties[q];
      if (q != *list) {
        skip_property(data, p);
        continue;
      }
      const long long n = data.integer(*p.list_count_type);
      if (n < 0) fail(path, "tristrip " + std::to_string(s) + " has a negative length");
      for (long long k = 0; k < n; ++k) {
        const long long i = data.integer(p.type);
        if (i == -1) flush();
        else strip.push_back(vertex_index(path, i, vertices, "tristrip", s));
      }
      flush();
    }
  }
}

}  // namespace

PolygonSoup read_ply(const std::filesystem::path& path, const std::string& bytes) {
  const Header header = parse_header(path, bytes);
  DataReader data(path, bytes, header);
  PolygonSoup soup;
  std::size_t vertices = 0;
  bool have_vertices = false;
  for (const Element& e : header.elements) {
    if (e.name == "vertex") {
      if (have_vertices) fail(path, "the PLY header declares two vertex elements");
      read_vertices(path, data, e, header.encoding != Encoding::Ascii, soup);
      vertices = soup.vertices.size();
      have_vertices = true;
    } else if (e.name == "face" || e.name == "tristrips") {
      if (!have_vertices) fail(path, "the PLY " + e.name + " element comes before the vertex element");
      if (e.name == "face") read_faces(path, data, e, soup, vertices);
      else read_tristrips(path, data, e, soup, vertices);
    } else {
      for (std::size_t i = 0; i < e.count; ++i)
        for (const Property& p : e.properties) skip_property(data, p);
    }
  }
  return soup;
}

}  // namespace inertigrasp::geometry::import_detail
