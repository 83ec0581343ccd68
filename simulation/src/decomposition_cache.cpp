// The on-disk decomposition cache (decomposition_cache.hpp).
#include "decomposition_cache.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <system_error>
#include <thread>

#include <unistd.h>

namespace inertigrasp::simulation::detail {
namespace {

constexpr const char* kMagic = "inertigrasp-decomposition";
constexpr int kVersion = 1;

class Fnv1a {
 public:
  template <class T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (const unsigned char b : bytes) hash_ = (hash_ ^ b) * 0x100000001b3ULL;
  }
  [[nodiscard]] std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

void write_bracket(std::ostream& out, const DistanceBracket& b) {
  out << ' ' << b.lower << ' ' << b.upper << ' ' << b.where.x() << ' ' << b.where.y() << ' ' << b.where.z() << ' '
      << b.evaluations;
}

bool read_bracket(std::istream& in, DistanceBracket& b) {
  return static_cast<bool>(in >> b.lower >> b.upper >> b.where.x() >> b.where.y() >> b.where.z() >> b.evaluations);
}

/// Expects the word `word` next.
bool expect(std::istream& in, const char* word) {
  std::string token;
  return in >> token && token == word;
}

std::filesystem::path entry_path(const std::filesystem::path& directory, const std::string& key) {
  return directory / (key + ".decomposition");
}

}  // namespace

std::string cache_key(const geometry::TriangleMesh& solid, const DecompositionOptions& o) {
  Fnv1a h;
  h.add(kVersion);
  h.add(solid.vertices.size());
  for (const Eigen::Vector3d& v : solid.vertices) h.add(v.x()), h.add(v.y()), h.add(v.z());
  h.add(solid.triangles.size());
  for (const geometry::Triangle& t : solid.triangles) h.add(t[0]), h.add(t[1]), h.add(t[2]);
  h.add(o.concavity), h.add(o.max_pieces), h.add(o.max_excess), h.add(o.simplify_to), h.add(o.max_hull_vertices),
      h.add(o.min_piece_volume);
  std::ostringstream key;
  key << std::hex << std::setw(16) << std::setfill('0') << h.value();
  return key.str();
}

std::optional<CachedDecomposition> read_cache(const std::filesystem::path& directory, const std::string& key,
                                              const HausdorffOptions& hausdorff_options) {
  std::ifstream in(entry_path(directory, key));
  if (!in) return std::nullopt;
  CachedDecomposition entry;
  ConvexDecomposition& d = entry.decomposition;
  std::string recorded;
  int version = 0;
  std::size_t pieces = 0;
  if (!expect(in, kMagic) || !(in >> version) || version != kVersion || !expect(in, "key") || !(in >> recorded) ||
      recorded != key || !expect(in, "input_triangles") || !(in >> d.input_triangles) ||
      !expect(in, "decomposed_triangles") || !(in >> d.decomposed_triangles) || !expect(in, "dropped") ||
      !(in >> d.dropped_pieces) || !expect(in, "splits") || !(in >> d.splits) || !expect(in, "seconds") ||
      !(in >> d.seconds) || !expect(in, "pieces") || !(in >> pieces))
    return std::nullopt;
  for (std::size_t k = 0; k < pieces; ++k) {
    ConvexPiece piece;
    std::size_t vertices = 0, triangles = 0;
    if (!expect(in, "piece") || !(in >> vertices >> triangles >> piece.volume)) return std::nullopt;
    piece.hull.vertices.resize(vertices);
    piece.hull.triangles.resize(triangles);
    for (Eigen::Vector3d& v : piece.hull.vertices)
      if (!(in >> v.x() >> v.y() >> v.z())) return std::nullopt;
    for (geometry::Triangle& t : piece.hull.triangles)
      if (!(in >> t[0] >> t[1] >> t[2]) || t[0] >= vertices || t[1] >= vertices || t[2] >= vertices)
        return std::nullopt;
    d.pieces.push_back(std::move(piece));
  }
  if (d.pieces.empty()) return std::nullopt;
  std::string hausdorff;
  if (!expect(in, "hausdorff") || !(in >> hausdorff)) return std::nullopt;
  if (hausdorff == "measured") {
    HausdorffOptions recorded_options;
    HausdorffResult h;
    int exhausted = 0;
    if (!(in >> recorded_options.tolerance >> recorded_options.max_evaluations) || !read_bracket(in, h.uncovered) ||
        !read_bracket(in, h.excess) || !(in >> h.lower >> h.upper >> h.evaluations >> exhausted >> h.seconds))
      return std::nullopt;
    h.budget_exhausted = exhausted != 0;
    if (recorded_options.tolerance == hausdorff_options.tolerance &&
        recorded_options.max_evaluations == hausdorff_options.max_evaluations)
      entry.hausdorff = h;
  } else if (hausdorff != "none") {
    return std::nullopt;
  }
  if (!expect(in, "end")) return std::nullopt;
  return entry;
}

void write_cache(const std::filesystem::path& directory, const std::string& key, const CachedDecomposition& entry,
                 const HausdorffOptions& hausdorff_options) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw InputError(directory.string() + ": cannot create the decomposition cache (" + error.message() + ")");
  std::ostringstream out;
  out << std::setprecision(17);
  const ConvexDecomposition& d = entry.decomposition;
  out << kMagic << ' ' << kVersion << "\nkey " << key << "\ninput_triangles " << d.input_triangles
      << " decomposed_triangles " << d.decomposed_triangles << " dropped " << d.dropped_pieces << " splits "
      << d.splits << " seconds " << d.seconds << "\npieces " << d.pieces.size() << '\n';
  for (const ConvexPiece& piece : d.pieces) {
    out << "piece " << piece.hull.vertices.size() << ' ' << piece.hull.triangles.size() << ' ' << piece.volume << '\n';
    for (const Eigen::Vector3d& v : piece.hull.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const geometry::Triangle& t : piece.hull.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  if (const auto& h = entry.hausdorff) {
    out << "hausdorff measured " << hausdorff_options.tolerance << ' ' << hausdorff_options.max_evaluations;
    write_bracket(out, h->uncovered);
    write_bracket(out, h->excess);
    out << ' ' << h->lower << ' ' << h->upper << ' ' << h->evaluations << ' ' << (h->budget_exhausted ? 1 : 0) << ' '
        << h->seconds << '\n';
  } else {
    out << "hausdorff none\n";
  }
  out << "end\n";
  // A name of this process and thread's own, then an atomic rename over
  // the entry.
  std::ostringstream name;
  name << key << ".tmp." << ::getpid() << '.' << std::hash<std::thread::id>{}(std::this_thread::get_id());
  const std::filesystem::path temporary = directory / name.str();
  {
    std::ofstream file(temporary);
    if (!(file << out.str()) || !file.flush())
      throw InputError(temporary.string() + ": cannot write the decomposition cache");
  }
  std::filesystem::rename(temporary, entry_path(directory, key), error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw InputError(entry_path(directory, key).string() + ": cannot write the decomposition cache");
  }
}

}  // namespace inertigrasp::simulation::detail
