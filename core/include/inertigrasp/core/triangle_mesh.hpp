// The triangle mesh every module works on: an indexed triangle soup in double
// precision. Units are whatever the source file used, times the import scale
// (the planner assumes metres). After repair the triangles are oriented
// counter-clockwise seen from outside, so face normals point outward.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace inertigrasp::geometry {

using Index = std::uint32_t;
using Triangle = std::array<Index, 3>;

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< #V positions
  std::vector<Triangle> triangles;        ///< #F vertex-index triples

  [[nodiscard]] std::size_t num_vertices() const { return vertices.size(); }
  [[nodiscard]] std::size_t num_triangles() const { return triangles.size(); }
  [[nodiscard]] bool empty() const { return triangles.empty(); }

  /// Corner k (0, 1, 2) of triangle f.
  [[nodiscard]] const Eigen::Vector3d& corner(std::size_t f, int k) const {
    return vertices[triangles[f][static_cast<std::size_t>(k)]];
  }
};

/// Axis-aligned bounding box.
struct Box3 {
  Eigen::Vector3d min{Eigen::Vector3d::Constant(0.0)};
  Eigen::Vector3d max{Eigen::Vector3d::Constant(0.0)};

  [[nodiscard]] Eigen::Vector3d extent() const { return max - min; }
  [[nodiscard]] Eigen::Vector3d center() const { return 0.5 * (min + max); }
  [[nodiscard]] double diagonal() const { return extent().norm(); }
};

/// Bounding box of the vertices referenced by triangles (unreferenced
/// vertices are ignored). All zero for an empty mesh.
[[nodiscard]] Box3 bounding_box(const TriangleMesh& mesh);

/// (b - a) x (c - a) of triangle f: twice its area times its unit normal.
[[nodiscard]] Eigen::Vector3d area_vector(const TriangleMesh& mesh, std::size_t f);

/// Unit normal of triangle f, or zero when the triangle has no area.
[[nodiscard]] Eigen::Vector3d unit_normal(const TriangleMesh& mesh, std::size_t f);

/// Total surface area.
[[nodiscard]] double surface_area(const TriangleMesh& mesh);

/// True when every coordinate of every vertex is finite.
[[nodiscard]] bool all_finite(const TriangleMesh& mesh);

/// Throws InputError naming `what` when an index is out of range or a
/// referenced vertex is not finite.
void validate(const TriangleMesh& mesh, const char* what);

}  // namespace inertigrasp::geometry
