// Closest points through Embree's float BVH of the triangles, traversed
// with rtcPointQuery, each triangle behind a float lower bound on its
// distance, the distance computed in double. The ray scene uses it on
// meshes whose patches are small (a coarse or noisy tessellation, where the
// patch tree only adds work; docs/geometry.md), and it is the reference of
// the patch tree in the differential tests and the resolution benchmark:
// both answer the same minimum of (squared distance, triangle index), bit
// for bit.
#pragma once

#include "closest_point_search.hpp"

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <embree3/rtcore.h>

#include <cstdint>
#include <span>
#include <vector>

namespace inertigrasp::geometry::detail {

class EmbreeClosestPoints final : public ClosestPointSearch {
 public:
  /// Builds its own scene of `mesh`, which must outlive this object and
  /// not change.
  explicit EmbreeClosestPoints(const TriangleMesh& mesh);
  /// Shares `scene`, whose primitive k is mesh triangle triangle_of[k];
  /// the order must outlive this object too.
  EmbreeClosestPoints(const TriangleMesh& mesh, RTCScene scene, std::span<const std::uint32_t> triangle_of);
  ~EmbreeClosestPoints() override;
  EmbreeClosestPoints(const EmbreeClosestPoints&) = delete;
  EmbreeClosestPoints& operator=(const EmbreeClosestPoints&) = delete;

  void closest(const Eigen::Vector3d& p, double max_distance, ClosestCandidate& best) const override;
  [[nodiscard]] bool any_within(const Eigen::Vector3d& p, double max_distance) const override;

  struct alignas(32) TriangleBound {
    std::array<float, 3> center;
    float radius;
    std::array<float, 3> normal;
    float slab;
  };

 private:
  const TriangleMesh* mesh_;
  double float_pad_ = 0.0;
  std::vector<std::uint32_t> own_order_;     // when the scene is this object's own
  std::span<const std::uint32_t> triangle_of_;  // Embree primitive -> mesh triangle
  std::vector<TriangleBound> bounds_;        // by Embree primitive
  RTCScene scene_ = nullptr;

  double query_pad(const Eigen::Vector3d& p) const;
  void build_bounds();
};

}  // namespace inertigrasp::geometry::detail
