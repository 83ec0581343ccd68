// Mesh import through assimp 5.2, for the formats the library's own readers
// do not handle (see import.hpp for the contract).
#include "import_header_check.hpp"
#include "import_internal.hpp"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

namespace inertigrasp::geometry::import_detail {
namespace {

// Some assimp readers do not fail on bad data but log an error and make
// something up (the OFF reader clamps an out-of-range vertex index to the
// last vertex). We install, once, a logger of our own that prints nothing and
// collects error messages into a per-thread list, so that an import that
// logged an error can be refused. Not assimp's DefaultLogger with a stream:
// DefaultLogger::WriteToStreams copies every message (info and warnings too)
// into one buffer shared by all threads and hands the streams that buffer,
// so concurrent imports (batch --in-process --jobs K, or any caller's
// threads) race on it and may collect another thread's message (TSan:
// scripts/test --sanitize thread). assimp's Logger::error() passes the
// message straight to OnError, with no shared state.
thread_local std::vector<std::string>* t_assimp_errors = nullptr;

class CollectErrors final : public Assimp::Logger {
 public:
  CollectErrors() : Assimp::Logger(Assimp::Logger::NORMAL) {}
  bool attachStream(Assimp::LogStream*, unsigned int) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned int) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char*) override {}
  void OnError(const char* message) override {
    if (t_assimp_errors == nullptr) return;
    std::string m = message;
    while (!m.empty() && (m.back() == '\n' || m.back() == '\r')) m.pop_back();
    t_assimp_errors->push_back(std::move(m));
  }
};

void install_error_collector() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!Assimp::DefaultLogger::isNullLogger()) return;  // the application has its own logger: leave it
    Assimp::DefaultLogger::set(new CollectErrors);       // assimp owns it (DefaultLogger::kill deletes it)
  });
}

struct ErrorScope {
  std::vector<std::string> errors;
  ErrorScope() { t_assimp_errors = &errors; }
  ~ErrorScope() { t_assimp_errors = nullptr; }
  ErrorScope(const ErrorScope&) = delete;
  ErrorScope& operator=(const ErrorScope&) = delete;
};

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

struct Collector {
  const aiScene* scene;
  const std::filesystem::path& path;
  ImportedMesh result;
  std::set<unsigned> contributing_meshes;

  void append_mesh(const aiMesh& mesh, const Eigen::Matrix4d& X_world_mesh) {
    const auto base = static_cast<Index>(result.mesh.vertices.size());
    bool any_triangle = false;
    // Only vertices referenced by triangles would be needed, but keeping all
    // keeps indices trivial; unreferenced ones are ignored by every consumer
    // and removed by repair.
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector4d q = X_world_mesh * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      result.mesh.vertices.emplace_back(q.head<3>());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) {  // points and lines; polygons were triangulated
        ++result.dropped_primitives;
        continue;
      }
      Triangle t{};
      for (int k = 0; k < 3; ++k) {
        const unsigned i = face.mIndices[k];
        if (i >= mesh.mNumVertices)
          fail(path, "face " + std::to_string(f) + " of mesh '" + mesh.mName.C_Str() + "' refers to vertex " +
                         std::to_string(i) + " of " + std::to_string(mesh.mNumVertices));
        t[static_cast<std::size_t>(k)] = base + static_cast<Index>(i);
      }
      result.mesh.triangles.push_back(t);
      any_triangle = true;
    }
    if (any_triangle) ++result.mesh_instances;
  }

  void walk(const aiNode& node, const Eigen::Matrix4d& X_world_parent) {
    const Eigen::Matrix4d X_world_node = X_world_parent * to_eigen(node.mTransformation);
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const unsigned m = node.mMeshes[k];
      if (m >= scene->mNumMeshes) fail(path, "scene node refers to mesh " + std::to_string(m) + " which does not exist");
      const std::size_t before = result.mesh.triangles.size();
      append_mesh(*scene->mMeshes[m], X_world_node);
      if (result.mesh.triangles.size() > before) contributing_meshes.insert(m);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) walk(*node.mChildren[c], X_world_node);
  }
};

}  // namespace

ImportedMesh read_with_assimp(const std::filesystem::path& path, const std::string& format,
                              const ImportOptions& options) {
  std::error_code ec;
  if (const auto problem = implausible_header_counts(path, std::filesystem::file_size(path, ec))) fail(path, *problem);
  if (const auto problem = negative_off_face_index(path)) fail(path, *problem);

  // One Importer per call: it owns the scene and is not shared between threads.
  install_error_collector();
  ErrorScope logged;
  Assimp::Importer importer;
  // Read and validate first, post-process after our own checks: the OFF and
  // PLY readers build faces with missing indices from a truncated file, and
  // Triangulate then aborts (an assimp assertion) or reads out of bounds;
  // ValidateDataStructure turns that into a read error. Triangulate is
  // quadratic in a polygon's size and the repair of its fan of slivers worse:
  // one 20000-gon took 66 s and 1.2 GB, so polygons are bounded.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  const auto read_failed = [&] {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown error";
    fail(path, "assimp could not read it (format '" + format + "'): " + why);
  };
  if (scene == nullptr) read_failed();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f)
      if (scene->mMeshes[m]->mFaces[f].mNumIndices > kMaxPolygonVertices)
        fail(path, "face " + std::to_string(f) + " is a polygon of " +
                       std::to_string(scene->mMeshes[m]->mFaces[f].mNumIndices) + " vertices (accepted: at most " +
                       std::to_string(kMaxPolygonVertices) + "; triangulate it first)");
  try {  // ReadFile catches assimp's exceptions; ApplyPostProcessing may not
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate |
                                         (options.join_identical_vertices ? aiProcess_JoinIdenticalVertices : 0u));
  } catch (const std::exception& e) {
    fail(path, std::string("assimp could not triangulate it: ") + e.what());
  }
  if (scene == nullptr) read_failed();
  // Errors about indices mean the reader replaced data (geometry is wrong);
  // others (a missing .mtl material file, ...) do not touch the geometry and
  // are passed on as warnings.
  std::vector<std::string> warnings;
  for (const std::string& error : logged.errors) {
    std::string lower = error;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower.find("out of range") != std::string::npos || lower.find("index") != std::string::npos)
      fail(path, "assimp reported a geometry error while reading it (format '" + format + "'): " + error);
    warnings.push_back("assimp: " + error);
  }
  if (scene->mRootNode == nullptr || scene->mNumMeshes == 0) fail(path, "contains no meshes (no triangles)");

  Collector collector{scene, path, {}, {}};
  collector.walk(*scene->mRootNode, Eigen::Matrix4d::Identity());
  ImportedMesh result = std::move(collector.result);
  result.source_meshes = collector.contributing_meshes.size();
  result.format = format;
  result.reader = "assimp";
  result.precision = CoordinatePrecision::ReaderSingle;
  result.warnings = std::move(warnings);
  return result;
}

}  // namespace inertigrasp::geometry::import_detail
