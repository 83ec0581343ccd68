// The ray scene's former closest-point search, kept as the reference of the
// patch tree (patch_tree.hpp) in the differential tests and the resolution
// benchmark: Embree's float BVH of the triangles traversed with
// rtcPointQuery, each triangle behind a float lower bound on its distance,
// the distance computed in double. It answers the same minimum of
// (squared distance, triangle index), so the two agree bit for bit.
#pragma once

#include "patch_tree.hpp"

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

namespace inertigrasp::geometry::detail {

class EmbreeClosestPoints {
 public:
  /// `mesh` must outlive this object and not change.
  explicit EmbreeClosestPoints(const TriangleMesh& mesh);
  ~EmbreeClosestPoints();
  EmbreeClosestPoints(const EmbreeClosestPoints&) = delete;
  EmbreeClosestPoints& operator=(const EmbreeClosestPoints&) = delete;

  /// As PatchTree::closest.
  void closest(const Eigen::Vector3d& p, double max_distance, ClosestCandidate& best) const;
  /// As PatchTree::any_within.
  [[nodiscard]] bool any_within(const Eigen::Vector3d& p, double max_distance) const;

  struct alignas(32) TriangleBound {
    std::array<float, 3> center;
    float radius;
    std::array<float, 3> normal;
    float slab;
  };

 private:
  const TriangleMesh* mesh_;
  double float_pad_ = 0.0;
  std::vector<std::uint32_t> triangle_of_;  // Embree primitive -> mesh triangle
  std::vector<TriangleBound> bounds_;        // by Embree primitive
  RTCScene scene_ = nullptr;

  double query_pad(const Eigen::Vector3d& p) const;
};

}  // namespace inertigrasp::geometry::detail
