// Reading object meshes from files, in double precision wherever the file
// holds more than single precision.
//
// The grasp planner (seed paper, section 2) starts from a polygonal model of
// the object. This module turns a mesh file into one indexed TriangleMesh:
// polygons are triangulated (ear clipping in the polygon's plane), and every
// mesh of a scene is merged with its node transforms applied.
//
// Two readers (docs/geometry.md, "Import"):
// - the library's own readers for OFF, OBJ, PLY (ASCII and binary, any
//   scalar property type) and STL (ASCII and binary), which parse decimal
//   text with a correctly rounded conversion and keep double properties as
//   they are: no float round trip. A far-from-origin CAD part keeps its
//   digits (a 1 x 2 x 3 box 1e4 from the origin: volume to 1e-12 instead of
//   the 3e-4 error of a float import);
// - assimp 5.2 for every other format (3DS, glTF/GLB, DAE, FBX, X3D, ...),
//   whose coordinates are single precision in Debian's build (ai_real is
//   float), as most of those files store them anyway.
// `ImportedMesh::reader` and `precision` say which was used and what the
// coordinates went through.
//
// Units: coordinates are kept as the file gives them (after the node
// transforms; assimp's Collada reader folds the file's <unit> into the root
// transform), then multiplied by ImportOptions::scale. The planner assumes
// metres, so e.g. a millimetre file wants scale = 0.001.
//
// The mesh is NOT repaired: duplicated positions, flipped faces and holes are
// kept for repair_mesh() (repair.hpp) to find and report. Points and line
// primitives are dropped (counted in ImportedMesh).
//
// Errors throw inertigrasp::InputError naming the file and what was wrong:
// missing file, unreadable or unknown format, a header that claims more
// elements than the file holds, an index out of range (negative OBJ indices
// are relative, as the format says; elsewhere negative is an error), a
// polygon of more than 4096 vertices (triangulation is quadratic), no
// triangles, non-finite coordinates, invalid scale. Open Inventor (.iv) files
// are recognised and refused with a hint to convert them (no reader here
// has Inventor). assimp is guarded the same way (header counts checked
// before it allocates, its logged index errors refused, its validation run
// before post-processing). Nothing is printed. Safe to call from several
// threads at once.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace inertigrasp::geometry {

/// Which reader parses a file.
enum class MeshReader {
  Automatic,  ///< the library's own for OFF, OBJ, PLY and STL; assimp for the rest
  Assimp,     ///< assimp for every format (single precision): for comparisons
};

/// What the coordinates went through between the file and the mesh.
enum class CoordinatePrecision {
  Double,       ///< parsed into double: text, or double properties
  FileSingle,   ///< the file itself stores float32 (binary STL, float PLY properties)
  ReaderSingle, ///< assimp read them as float (ai_real), whatever the file held
};

/// "double", "float32-in-file" or "float32-reader".
[[nodiscard]] const char* to_string(CoordinatePrecision precision);

struct ImportOptions {
  /// Multiplies every coordinate after the node transforms. Must be finite
  /// and > 0.
  double scale = 1.0;
  /// One vertex per distinct position (the library's readers weld bitwise
  /// equal positions; assimp's JoinIdenticalVertices joins equal (position,
  /// normal, uv, ...) tuples). Turn it off to keep the file's own indexing,
  /// e.g. to let repair_mesh() report duplicated positions the file contains.
  bool join_identical_vertices = true;
  MeshReader reader = MeshReader::Automatic;
};

/// What was read and how (everything of ImportedMesh but the mesh).
struct ImportReport {
  std::size_t source_meshes = 0;   ///< meshes of the scene that contributed triangles (1 for the library's readers)
  std::size_t mesh_instances = 0;  ///< node references to those meshes (one mesh may be instanced twice)
  std::size_t dropped_primitives = 0;  ///< points and lines ignored
  std::string format;              ///< the file's extension, lower case, e.g. "stl"
  std::string reader;              ///< "inertigrasp-off", "-obj", "-ply", "-stl", or "assimp"
  CoordinatePrecision precision = CoordinatePrecision::Double;
  std::size_t polygons_fanned = 0;  ///< polygons without an ear to clip, triangulated as fans
  std::vector<std::string> warnings;  ///< what the reader noticed that does not change the geometry (e.g. a missing .mtl)
};

struct ImportedMesh : ImportReport {
  TriangleMesh mesh;  ///< merged, transformed, scaled triangles
};

/// Reads `path` and returns the merged triangle mesh with what was read.
/// Throws InputError (message names the file) on any failure.
[[nodiscard]] ImportedMesh import_mesh_detailed(const std::filesystem::path& path,
                                                const ImportOptions& options = {});

/// Same as import_mesh_detailed, returning only the mesh.
[[nodiscard]] TriangleMesh import_mesh(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace inertigrasp::geometry
