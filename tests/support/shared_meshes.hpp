// Access to ../shared/meshes for tests: the folder holds real third-party
// meshes that are never copied into the repository. Tests that need one call
// `shared_mesh_or_skip()`, which skips the test, saying why, when the folder
// or the file is absent.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace inertigrasp::test {

inline std::filesystem::path shared_meshes_dir() {
  if (const char* env = std::getenv("INERTIGRASP_SHARED_MESHES")) return env;
  return INERTIGRASP_SHARED_MESHES;
}

inline bool have_shared_meshes() { return std::filesystem::is_directory(shared_meshes_dir()); }

/// Full path of a mesh in the shared folder; empty when it is not there.
inline std::filesystem::path shared_mesh(const std::string& name) {
  const auto path = shared_meshes_dir() / name;
  return std::filesystem::exists(path) ? path : std::filesystem::path{};
}

/// Every mesh file of the shared folder, sorted by name (MANIFEST.tsv excluded).
inline std::vector<std::filesystem::path> all_shared_meshes() {
  std::vector<std::filesystem::path> files;
  if (!have_shared_meshes()) return files;
  for (const auto& entry : std::filesystem::directory_iterator(shared_meshes_dir()))
    if (entry.is_regular_file() && entry.path().extension() != ".tsv") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace inertigrasp::test

/// Skips the current test (with the reason) unless the shared mesh exists;
/// otherwise declares `path_var` holding its path.
#define INERTIGRASP_SHARED_MESH_OR_SKIP(path_var, name)                                           \
  const std::filesystem::path path_var = ::inertigrasp::test::shared_mesh(name);                 \
  if (path_var.empty())                                                                           \
  GTEST_SKIP() << "shared mesh " << (name) << " not found under "                                 \
               << ::inertigrasp::test::shared_meshes_dir() << " (../shared/meshes absent?)"
