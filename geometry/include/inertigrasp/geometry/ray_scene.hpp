// Ray casting and closest-point queries on a triangle mesh, the two spatial
// queries the grasp planner of the seed paper is made of (section IV.B): the
// contact search casts rays along the grasp frame's X axis from a point inside
// the object to find the first facet hit, and spherical fingertips need the
// closest surface point (docs/algorithms.md section 8).
//
// `RayScene` wraps an Embree 3 BVH. Embree works in float; after Embree has
// found the triangle, the hit is recomputed in double on the double triangle
// (Moller-Trumbore; a hit within 1e-4 barycentric of an edge is re-checked on
// every triangle sharing a vertex, for folds and slivers). Closest points
// are exact in double: the minimum over the triangles of (distance, index),
// found through a tree of near-planar patches on finely tessellated meshes,
// whose cost grows far less with resolution, else through Embree's point
// query (docs/geometry.md, "Closest points: the patch tree"). Results
// agree with the CGAL reference (`AabbReference`, aabb_reference.hpp) to
// 1e-9: closest points always; rays except where the float ray slips past a
// silhouette or boundary edge that the double ray grazes within float
// rounding, or crosses an unwelded seam (a few rays in a million on the
// shared meshes; docs/performance.md, "Agreement figures").
// A scene is immutable once built: every const member is safe to call
// from many threads at once (the Model/Data split, docs/design.md).
//
// Conventions: points and distances are in mesh units (metres for the
// planner). A ray is origin + t direction, t in [tmin, tmax]; the direction
// need not be unit length, `RayHit::t` is the ray parameter and
// `RayHit::distance` the Euclidean length t |direction|. Normals are the unit
// geometric normals of the hit triangle, (b - a) x (c - a) normalised, which
// point outward on a repaired (counter-clockwise from outside) mesh whatever
// side the ray arrives from.
//
// Bad input: a ray with a non-finite component, a zero or non-finite
// direction, tmin < 0 or tmax < tmin throws `InputError`, as does a
// non-finite query point; so do coordinates of 1e18 or more (Embree's float
// range). A mesh with no triangles, an index out of range or a non-finite or
// out-of-range vertex throws `InputError` at construction. Zero-area
// triangles are kept (so triangle ids match the mesh) but are never hit.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>

namespace inertigrasp::geometry {

struct Ray {
  Eigen::Vector3d origin{Eigen::Vector3d::Zero()};
  Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};  ///< any non-zero length
  double tmin = 0.0;                                     ///< >= 0
  double tmax = std::numeric_limits<double>::infinity();  ///< >= tmin
};

struct RayHit {
  Eigen::Vector3d point;   ///< origin + t direction, computed in double
  Eigen::Vector3d normal;  ///< unit geometric normal of `triangle`
  std::uint32_t triangle;  ///< index into mesh().triangles
  double t;                ///< ray parameter of the hit
  double distance;         ///< Euclidean distance origin -> point (t |direction|)
  double u, v;             ///< barycentric coordinates: point = (1-u-v) a + u b + v c
};

struct ClosestPoint {
  Eigen::Vector3d point;   ///< closest point on the surface
  std::uint32_t triangle;  ///< a triangle containing `point` (ties: the smallest index)
  double distance;         ///< |query - point|
};

/// Throws InputError unless the ray is usable: finite origin, finite
/// non-zero direction, 0 <= tmin <= tmax (tmax may be +inf).
void validate(const Ray& ray);

/// Embree BVH build quality. On large scanned meshes the two trace rays
/// equally fast (no difference beyond the noise of bench/ray_scene_bench.cpp;
/// docs/performance.md), so `medium`, the cheaper build, is the default.
enum class BuildQuality { medium, high };

class RayScene {
 public:
  /// Builds the BVH. Keeps the double mesh (moved in) for refinement.
  explicit RayScene(TriangleMesh mesh, BuildQuality quality = BuildQuality::medium);
  ~RayScene();
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// Nearest hit with t in [tmin, tmax], or nullopt.
  [[nodiscard]] std::optional<RayHit> first_hit(const Ray& ray) const;

  /// hits[i] = first_hit(rays[i]); the spans must have the same length.
  /// `parallel` spreads the rays over TBB's threads. A bad ray throws
  /// InputError (from whichever thread met it) before any result is relied on.
  void first_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits,
                  bool parallel = false) const;

  /// Closest surface point to p (always exists: the mesh is not empty).
  [[nodiscard]] ClosestPoint closest_point(const Eigen::Vector3d& p) const;

  /// Closest surface point within max_distance of p, or nullopt; cheaper than
  /// closest_point when max_distance is small.
  [[nodiscard]] std::optional<ClosestPoint> closest_point_within(const Eigen::Vector3d& p,
                                                                 double max_distance) const;

  /// closest_point_within seeded with `hint`, a triangle likely near p (the
  /// answer for a nearby point, e.g. the previous step of a march): the same
  /// distance, found with a smaller search sphere. Throws InputError for a
  /// hint that is not a triangle index.
  [[nodiscard]] std::optional<ClosestPoint> closest_point_within(const Eigen::Vector3d& p, double max_distance,
                                                                 std::uint32_t hint) const;

  /// True when some surface point lies within max_distance of p: the same
  /// answer as closest_point_within(p, max_distance).has_value(), but the
  /// search stops at the first triangle found within reach (collision tests).
  [[nodiscard]] bool any_within(const Eigen::Vector3d& p, double max_distance) const;

  /// Inside test for a closed mesh by crossing parity along three fixed
  /// directions and a majority vote (a grazing or edge-on ray can miscount;
  /// the vote hides a single such ray). Meaningless for open meshes.
  [[nodiscard]] bool contains(const Eigen::Vector3d& p) const;

  [[nodiscard]] const TriangleMesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inertigrasp::geometry
