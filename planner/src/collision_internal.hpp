// Internal to the collision filter: the per-backend primitive queries that
// collision_world.cpp combines. FCL lives only in collision_fcl.cpp, the
// Embree sphere covers only in collision_embree.cpp.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/planner/collision.hpp>
#include <inertigrasp/planner/gripper_body.hpp>

#include <memory>
#include <optional>

namespace inertigrasp::planner::detail {

/// An FCL BVHModel<OBBRSS> of one mesh, in the object frame. Immutable.
struct FclMesh;
[[nodiscard]] std::shared_ptr<const FclMesh> make_fcl_mesh(const geometry::TriangleMesh& mesh);

// True when the solid part intersects a triangle of the mesh.
[[nodiscard]] bool fcl_intersects(const FclMesh& mesh, const Sphere& sphere);
[[nodiscard]] bool fcl_intersects(const FclMesh& mesh, const Capsule& capsule);
[[nodiscard]] bool fcl_intersects(const FclMesh& mesh, const OrientedBox& box);

// Distance from the part to the mesh's triangles; only meaningful when the
// part does not intersect the mesh (FCL leaves it undefined otherwise).
[[nodiscard]] double fcl_distance(const FclMesh& mesh, const Sphere& sphere);
[[nodiscard]] double fcl_distance(const FclMesh& mesh, const Capsule& capsule);
[[nodiscard]] double fcl_distance(const FclMesh& mesh, const OrientedBox& box);

// Embree closest-point tests: exact for a sphere, a sphere cover bulging at
// most `excess` (relative) out of a capsule, and an adaptive subdivision of
// a box down to cells whose half-diagonal is `excess` times the box's
// smallest half-extent: a cell near the surface that small counts as a hit.
// `bounds` is the mesh's bounding box: a part (or cover sphere) that cannot
// reach it is free without a BVH query, which gives the same answers (no
// triangle lies outside the box) for a fraction of the cost, since most
// parts of a rejected or accepted grasp are well clear of the object.
[[nodiscard]] bool embree_intersects(const geometry::RayScene& scene, const geometry::Box3& bounds,
                                     const Sphere& sphere);
[[nodiscard]] bool embree_intersects(const geometry::RayScene& scene, const geometry::Box3& bounds,
                                     const Capsule& capsule, double excess);
[[nodiscard]] bool embree_intersects(const geometry::RayScene& scene, const geometry::Box3& bounds,
                                     const OrientedBox& box, double excess);

/// The link-against-object test of CollisionWorld::check on its own, for
/// plan()'s early rejection (generator.hpp, EarlyReject): true when the
/// capsule intersects the object's surface by the same query check() makes
/// for a link with these options (the EmbreeSpheres cover; a superset of the
/// mesh's bounding box gives the same answer, so the object's own bounds()
/// serve). The FCL backends build the object's model inside the world, so
/// for them this returns nullopt (undecided).
[[nodiscard]] std::optional<bool> link_hits_object(const geometry::GraspObject& object, const Capsule& link,
                                                   const CollisionOptions& options);

/// True when an arm shape, posed by X_OS in the object frame, intersects a
/// triangle of the mesh. Mesh shapes come with their own FCL model
/// (`shape_mesh`, built by the caller once per robot mesh).
[[nodiscard]] bool fcl_intersects(const FclMesh& mesh, const robot::CollisionShape& shape,
                                  const Eigen::Isometry3d& X_OS, const FclMesh* shape_mesh);

/// Squared distance from p to the axis-aligned box (0 inside).
[[nodiscard]] double squared_distance(const geometry::Box3& bounds, const Eigen::Vector3d& p);

}  // namespace inertigrasp::planner::detail
