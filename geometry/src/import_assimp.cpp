// Mesh import through assimp 5.2 (see import.hpp for the contract).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>

#include "import_header_check.hpp"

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

namespace inertigrasp::geometry {
namespace {

// Built by appending: g++ 12 warns (-Wrestrict, a false positive) on "'" + string.
std::string quoted(const std::filesystem::path& path) {
  std::string s(1, '\'');
  s += path.string();
  s += '\'';
  return s;
}

// Polygons larger than this are refused before triangulation (see below).
constexpr unsigned kMaxPolygonVertices = 4096;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError("mesh file " + quoted(path) + ": " + what);
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// assimp 5.2 has no Open Inventor reader and reports only "no suitable
// reader"; say what the file is and what to do instead.
bool starts_with_inventor_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[9] = {};
  in.read(head, sizeof head);
  return in.gcount() == sizeof head && std::string(head, sizeof head) == "#Inventor";
}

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
  double scale;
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
      result.mesh.vertices.emplace_back(scale * q.head<3>());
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

ImportedMesh import_mesh_detailed(const std::filesystem::path& path, const ImportOptions& options) {
  if (!std::isfinite(options.scale) || !(options.scale > 0.0)) {
    std::ostringstream msg;
    msg << "ImportOptions::scale = " << options.scale << " for " << quoted(path) << ": must be finite and > 0";
    throw InputError(msg.str());
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "is not a regular file");
  if (std::filesystem::file_size(path, ec) == 0) fail(path, "is empty (0 bytes)");
  if (const auto problem = import_detail::implausible_header_counts(path, std::filesystem::file_size(path, ec)))
    fail(path, *problem);
  if (const auto problem = import_detail::negative_off_face_index(path)) fail(path, *problem);
  if (starts_with_inventor_header(path))
    fail(path, "is Open Inventor (.iv), which assimp 5.2 cannot read; convert it to OBJ, OFF, PLY or STL first");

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
    fail(path, "assimp could not read it (format '" + lower_extension(path) + "'): " + why);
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
      fail(path, "assimp reported a geometry error while reading it (format '" + lower_extension(path) + "'): " + error);
    warnings.push_back("assimp: " + error);
  }
  if (scene->mRootNode == nullptr || scene->mNumMeshes == 0) fail(path, "contains no meshes (no triangles)");

  Collector collector{scene, path, options.scale, {}, {}};
  collector.walk(*scene->mRootNode, Eigen::Matrix4d::Identity());
  ImportedMesh result = std::move(collector.result);
  result.source_meshes = collector.contributing_meshes.size();
  result.format = lower_extension(path);
  result.warnings = std::move(warnings);

  if (result.mesh.triangles.empty())
    fail(path, "contains no triangles (" + std::to_string(result.dropped_primitives) + " point/line primitives ignored)");
  for (std::size_t v = 0; v < result.mesh.vertices.size(); ++v)
    if (!result.mesh.vertices[v].allFinite())
      fail(path, "vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or inf) after import");
  return result;
}

TriangleMesh import_mesh(const std::filesystem::path& path, const ImportOptions& options) {
  return import_mesh_detailed(path, options).mesh;
}

}  // namespace inertigrasp::geometry
