// Reading object meshes from files, through assimp 5.2.
//
// The grasp planner (seed paper, section 2) starts from a polygonal model of
// the object. This module turns any file assimp reads (OBJ, STL ascii and
// binary, PLY, OFF, 3DS, glTF/GLB, DAE, ...) into one indexed TriangleMesh:
// polygons are triangulated, vertices with identical attributes joined, and
// every mesh of the scene is merged with its node transforms applied (the
// node tree is walked and the 4x4 transforms accumulated from the root).
// Points and line primitives are dropped (counted in ImportedMesh).
//
// Units: coordinates are kept as the file gives them (after the node
// transforms; assimp's Collada reader folds the file's <unit> into the root
// transform), then multiplied by ImportOptions::scale. The planner assumes
// metres, so e.g. a millimetre file wants scale = 0.001.
//
// The mesh is NOT repaired: duplicated positions, flipped faces and holes are
// kept for repair_mesh() (repair.hpp) to find and report.
//
// Errors throw inertigrasp::InputError naming the file and what was wrong:
// missing file, unreadable or unknown format (with assimp's own message),
// no triangles, non-finite coordinates, invalid scale. Open Inventor (.iv)
// files are recognised and refused with a hint to convert them (assimp 5.2
// has no Inventor reader). Some assimp readers do not fail on bad indices but
// log an error and clamp them; such logged errors are caught and refused too
// (through a silent assimp logger installed once, unless the application has
// its own). Hostile files are refused before they cost time or memory: an
// OFF or PLY header claiming more elements than the file can hold, an OFF
// face with a negative index (assimp would read it as 0), a polygon of more
// than 4096 vertices (triangulation is quadratic), and data assimp's own
// validation rejects (truncated files). Nothing is printed. Safe to call
// from several threads at once.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace inertigrasp::geometry {

struct ImportOptions {
  /// Multiplies every coordinate after the node transforms. Must be finite
  /// and > 0.
  double scale = 1.0;
  /// assimp's JoinIdenticalVertices: one vertex per distinct (position,
  /// normal, uv, ...) tuple. Turn it off to keep the file's own indexing, e.g.
  /// to let repair_mesh() report duplicated positions the file contains.
  bool join_identical_vertices = true;
};

struct ImportedMesh {
  TriangleMesh mesh;               ///< merged, transformed, scaled triangles
  std::size_t source_meshes = 0;   ///< assimp meshes that contributed triangles
  std::size_t mesh_instances = 0;  ///< node references to those meshes (one mesh may be instanced twice)
  std::size_t dropped_primitives = 0;  ///< points and lines ignored
  std::string format;              ///< the file's extension, lower case, e.g. "stl"
  std::vector<std::string> warnings;  ///< errors assimp logged that do not affect geometry (e.g. missing .mtl)
};

/// Reads `path` and returns the merged triangle mesh with what was read.
/// Throws InputError (message names the file) on any failure.
[[nodiscard]] ImportedMesh import_mesh_detailed(const std::filesystem::path& path,
                                                const ImportOptions& options = {});

/// Same as import_mesh_detailed, returning only the mesh.
[[nodiscard]] TriangleMesh import_mesh(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace inertigrasp::geometry
