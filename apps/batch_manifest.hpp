// The manifest of `inertigrasp batch`: the list of objects of a grasp
// dataset, and the shard convention that splits it between processes.
//
// Two formats, told apart by the first non-blank, non-comment line:
// - JSON lines: one object per line, e.g.
//     {"file": "meshes/mug.off", "name": "mug", "longest_side": 0.12, "density": 500}
// - TSV: a header line naming the columns (any order), then one object per
//   line, tab-separated; an empty cell means "not given":
//     file<TAB>name<TAB>longest_side<TAB>density
//     meshes/mug.off<TAB>mug<TAB>0.12<TAB>500
// Keys/columns: `file` (required; relative to the manifest's folder, or
// absolute), `name` (default: the file's stem with characters outside
// [A-Za-z0-9._+-] replaced by '_'), `scale` or `longest_side` (metres; at
// most one; default scale 1), `mass` (kg) or `density` (kg/m^3; at most one;
// default density 1). Unknown keys, duplicate names, names outside
// [A-Za-z0-9._+-] (or starting with '.'), and values that are not finite
// and > 0 are InputErrors naming the manifest line. Lines starting with '#'
// and blank lines are ignored.
//
// Object i is the i-th object line (0-based, comments and blanks not
// counted). Shard I/N holds the objects with i mod N == I, 0 <= I < N, so
// N processes with I = 0..N-1 (a Slurm array's task id and count) cover the
// manifest exactly once, and objects are spread evenly whatever their order.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::apps {

struct ManifestEntry {
  std::size_t index = 0;           ///< position among the objects, 0-based
  std::size_t line = 0;            ///< 1-based line in the manifest, for messages
  std::string file;                ///< as written in the manifest (recorded in the output)
  std::filesystem::path path;      ///< resolved against the manifest's folder
  std::string name;                ///< output base name: <name>.h5
  std::optional<double> scale, longest_side;
  std::optional<double> mass, density;
};

/// Reads and validates the whole manifest (InputError naming the file and
/// line on any problem, and for a manifest without objects).
[[nodiscard]] std::vector<ManifestEntry> read_manifest(const std::filesystem::path& manifest);

struct Shard {
  std::size_t index = 0;  ///< I
  std::size_t count = 1;  ///< N
  [[nodiscard]] bool holds(std::size_t object_index) const { return object_index % count == index; }
};

/// "I/N" with integers 0 <= I < N; InputError otherwise.
[[nodiscard]] Shard parse_shard(const std::string& text);

}  // namespace inertigrasp::apps
