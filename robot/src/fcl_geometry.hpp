// FCL 0.7 objects for the links' collision shapes, built once per model, and
// the narrow-phase test between two posed shapes. FCL stays in
// fcl_geometry.cpp; the rest of the module sees these functions only.
#pragma once

#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace inertigrasp::robot::detail {

struct FclGeometry;

/// Throws InputError when FCL cannot build a mesh's BVH.
[[nodiscard]] std::shared_ptr<const FclGeometry> make_fcl_geometry(const std::vector<Link>& links);

/// Whether shape `shape_a` of link `link_a` posed at X_BSa and shape
/// `shape_b` of link `link_b` posed at X_BSb intersect (touching included).
/// Safe to call from many threads on one FclGeometry.
[[nodiscard]] bool fcl_shapes_collide(const FclGeometry& geometry, int link_a, int shape_a, const Eigen::Isometry3d& X_BSa,
                                      int link_b, int shape_b, const Eigen::Isometry3d& X_BSb);

/// Per link, a sphere in the link frame holding all its shapes (radius 0
/// for a link without shapes).
[[nodiscard]] const std::vector<BoundingSphere>& link_bounding_spheres(const FclGeometry& geometry);

}  // namespace inertigrasp::robot::detail
