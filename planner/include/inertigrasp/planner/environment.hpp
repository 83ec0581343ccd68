// The world around the object: obstacle meshes placed with poses, an
// optional support plane (the object standing on a table) and an optional
// cone of admissible approach directions. The seed paper's collision filter
// (section IV.B) checks the gripper against these obstacles; the table and
// the approach cone are the reachability constraints the issue adds in place
// of the paper's arm inverse kinematics (reachability.hpp).
//
// Frames: everything is expressed in the object frame O (the mesh file's
// frame after scaling, metres). An obstacle's mesh is given in its own frame
// B and placed by X_OB (the pose of B in O: p_O = X_OB * p_B), which must be
// rigid. The table is the plane z_O = table_height; no gripper part may lie
// below it. The approach cone holds the admissible approach directions of the
// gripper, -Z_G (the gripper moves along -Z_G towards the object).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::planner {

struct Obstacle {
  std::string name;                                      ///< for messages and reports
  geometry::TriangleMesh mesh;                           ///< in the obstacle's frame B
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();  ///< pose of B in O
};

struct ApproachCone {
  Eigen::Vector3d direction{0.0, 0.0, -1.0};  ///< axis of the cone in O, any non-zero length
  double half_angle = 0.7853981633974483;      ///< radians, in [0, pi]
};

struct Environment {
  std::vector<Obstacle> obstacles;
  std::optional<double> table_height;          ///< the plane z_O = table_height
  std::optional<ApproachCone> approach_cone;   ///< no constraint when empty
};

/// Throws InputError "<what>: not a rigid pose (...)" unless the pose is
/// finite, its last row is (0 0 0 1) and its rotation is orthonormal with
/// determinant +1 (to 1e-6, so that poses read from text with 7 digits pass).
void validate_rigid_pose(const Eigen::Isometry3d& pose, const std::string& what);

/// The same check on a 4x4 matrix, returning it as an isometry.
[[nodiscard]] Eigen::Isometry3d rigid_pose_from_matrix(const Eigen::Matrix4d& matrix, const std::string& what);

/// Throws InputError for an obstacle with no triangles, a bad index or a
/// non-finite vertex, a non-rigid pose, a non-finite table height, or an
/// approach cone with a zero or non-finite direction or a half-angle outside
/// [0, pi].
void validate(const Environment& environment);

/// The obstacle's mesh in the object frame (vertices mapped by X_OB).
[[nodiscard]] geometry::TriangleMesh mesh_in_object_frame(const Obstacle& obstacle);

}  // namespace inertigrasp::planner
