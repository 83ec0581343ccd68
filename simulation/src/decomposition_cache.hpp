// The decomposition of an object kept on disk between runs (private; used by
// PreparedObject when ObjectPhysicsOptions::cache_directory is set): one
// text file per (solid, decomposition options), named by a 64-bit FNV-1a
// hash of the solid's vertices and triangles and of every option, holding
// the pieces with 17 significant digits (so that doubles read back equal)
// and, when measured, the Hausdorff result with its options. A file that
// does not parse, or whose recorded key differs, is ignored and rewritten;
// files are written to a temporary name and renamed, so concurrent runs
// never read half a file.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/simulation/convex_decomposition.hpp>
#include <inertigrasp/simulation/hausdorff.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace inertigrasp::simulation::detail {

struct CachedDecomposition {
  ConvexDecomposition decomposition;
  std::optional<HausdorffResult> hausdorff;  ///< when it was measured with the same options
};

/// The file's name in the cache directory for this solid and these options.
[[nodiscard]] std::string cache_key(const geometry::TriangleMesh& solid, const DecompositionOptions& options);

/// The cached entry, or nothing (absent, unreadable or another key).
/// `hausdorff` is filled only when recorded with `hausdorff_options`.
[[nodiscard]] std::optional<CachedDecomposition> read_cache(const std::filesystem::path& directory,
                                                            const std::string& key,
                                                            const HausdorffOptions& hausdorff_options);

/// Writes the entry; InputError when the directory cannot be created or
/// written.
void write_cache(const std::filesystem::path& directory, const std::string& key, const CachedDecomposition& entry,
                 const HausdorffOptions& hausdorff_options);

}  // namespace inertigrasp::simulation::detail
