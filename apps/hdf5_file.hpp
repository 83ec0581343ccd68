// A small, reproducible HDF5 writer (C API behind it, in hdf5_file.cpp):
// groups, float64/uint64 datasets of any shape, scalar string datasets and
// scalar attributes. Every object is created with time tracking off
// (H5Pset_obj_track_times false), so the same calls give a byte-identical
// file on any run and any machine; strings are fixed-length, so nothing
// goes through the global heap either.
//
// Paths are absolute inside the file ("/grasps/qualities/epsilon-l1/fast");
// missing parent groups are created (also without time tracking). Any HDF5
// failure throws std::runtime_error naming the file and the object.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace inertigrasp::apps {

/// A scalar attribute value: text, a real or an integer.
using Hdf5Scalar = std::variant<std::string, double, std::int64_t>;

class Hdf5Writer {
 public:
  /// Creates (truncates) the file.
  explicit Hdf5Writer(const std::filesystem::path& file);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  /// Creates the group and any missing parent; no-op when it exists.
  void group(const std::string& path);
  /// Row-major data of the given shape (product of dims == data.size()).
  void dataset(const std::string& path, const std::vector<std::uint64_t>& dims, const std::vector<double>& data);
  void dataset(const std::string& path, const std::vector<std::uint64_t>& dims,
               const std::vector<std::uint64_t>& data);
  /// A scalar fixed-length string dataset.
  void dataset(const std::string& path, const std::string& text);
  /// A scalar float64 dataset.
  void dataset(const std::string& path, double value);
  /// An attribute on an existing group or dataset ("/" is the root group).
  void attribute(const std::string& object_path, const std::string& name, const Hdf5Scalar& value);

  /// Flushes and closes the file; errors surface here rather than in the
  /// destructor (which closes silently).
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a finished grasp file says about itself (for the summary of a
/// resumed batch): facets of the object, grasps stored, the best ranking
/// quality (NaN without grasps).
struct Hdf5GraspFileSummary {
  std::uint64_t facets = 0;
  std::uint64_t grasps = 0;
  double best_quality = 0.0;
};

/// Reads /object/facets, the first dimension of /grasps/transforms and the
/// first entry of the ranking quality dataset named by the /grasps
/// attribute "ranking_metric". Throws std::runtime_error when the file is
/// not a grasp file.
[[nodiscard]] Hdf5GraspFileSummary read_grasp_file_summary(const std::filesystem::path& file);

}  // namespace inertigrasp::apps
