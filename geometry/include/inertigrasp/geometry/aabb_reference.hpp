// Reference implementation of the RayScene queries on CGAL's AABB tree, with
// exact predicates and double constructions (CGAL Epick; a plain double
// kernel skipped a sliver of the mannequin mesh). It is slower than the
// Embree scene (about 8x for rays, 3-4x for closest points, see
// bench/ray_scene_bench.cpp) and exists so tests can compare the fast path
// against an independent one: same triangle or same point to 1e-9, same
// closest points.
//
// Same conventions and input checks as ray_scene.hpp (ray = origin +
// t direction, t in [tmin, tmax]; normals = unit (b - a) x (c - a)).
// Zero-area triangles are left out of the tree (CGAL's ray/triangle test
// requires a proper triangle); they could never be hit anyway.
#pragma once

#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <span>

namespace inertigrasp::geometry {

class AabbReference {
 public:
  explicit AabbReference(TriangleMesh mesh);
  ~AabbReference();
  AabbReference(AabbReference&&) noexcept;
  AabbReference& operator=(AabbReference&&) noexcept;
  AabbReference(const AabbReference&) = delete;
  AabbReference& operator=(const AabbReference&) = delete;

  [[nodiscard]] std::optional<RayHit> first_hit(const Ray& ray) const;
  void first_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits) const;
  [[nodiscard]] ClosestPoint closest_point(const Eigen::Vector3d& p) const;
  [[nodiscard]] std::optional<ClosestPoint> closest_point_within(const Eigen::Vector3d& p, double max_distance) const;
  [[nodiscard]] const TriangleMesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inertigrasp::geometry
