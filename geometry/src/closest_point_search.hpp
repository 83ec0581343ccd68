// What the ray scene's closest-point searches share: the answer they all
// give, the minimum over the triangles of (squared distance in double,
// triangle index), and the interface the scene holds one of (patch_tree.hpp,
// closest_points_embree.hpp; which one, and why: docs/geometry.md).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <vector>

namespace inertigrasp::geometry::detail {

/// The triangles around each vertex as CSR: those of vertex v are
/// faces[start[v] .. start[v + 1]).
void vertex_faces(const TriangleMesh& mesh, std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& faces);

/// The best answer so far: a query starts from a real candidate (a hint
/// triangle's exact closest point) and improves it.
struct ClosestCandidate {
  double d2 = std::numeric_limits<double>::infinity();
  std::uint32_t triangle = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

class ClosestPointSearch {
 public:
  virtual ~ClosestPointSearch() = default;

  /// Improves `best` to the minimum of (d2, triangle) over every triangle
  /// whose distance to p could be at most min(max_distance, current best).
  /// What is left may lie beyond max_distance (the caller then has none).
  virtual void closest(const Eigen::Vector3d& p, double max_distance, ClosestCandidate& best) const = 0;

  /// True when some triangle lies within max_distance of p (the distance
  /// computed as closest() does: sqrt of the double squared distance).
  [[nodiscard]] virtual bool any_within(const Eigen::Vector3d& p, double max_distance) const = 0;
};

}  // namespace inertigrasp::geometry::detail
