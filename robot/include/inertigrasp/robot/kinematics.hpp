// Forward kinematics: the pose of every link for a configuration q, as the
// product of the joint transforms from the base (robot_model.hpp gives the
// frames), the tool pose, and the tool Jacobian.
//
// KinematicsData is the per-thread workspace (Model/Data split): one per
// thread, reused across calls, so that queries in loops do not allocate.
// Poses are named after the frames they map: X_BL is link L's pose in the
// base frame B (p_B = X_BL * p_L), X_BT the tool link's.
#pragma once

#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace inertigrasp::robot {

struct KinematicsData {
  KinematicsData() = default;
  explicit KinematicsData(const RobotModel& model);
  /// X_BL[i]: pose of link i in the base frame.
  std::vector<Eigen::Isometry3d> X_BL;
};

/// Fills data.X_BL for q (data is resized for the model when needed).
/// InputError when q does not have dof() finite entries; values outside
/// the limits are accepted (kinematics does not judge them).
void forward_kinematics(const RobotModel& model, const Eigen::VectorXd& q, KinematicsData& data);

/// Every link's pose, allocating a KinematicsData.
[[nodiscard]] std::vector<Eigen::Isometry3d> link_poses(const RobotModel& model, const Eigen::VectorXd& q);

/// X_BT, the tool link's pose (the chain's product only).
[[nodiscard]] Eigen::Isometry3d tool_pose(const RobotModel& model, const Eigen::VectorXd& q);

/// The 6 x dof geometric Jacobian of the tool frame in B: rows 0-2 the
/// velocity of the tool origin, rows 3-5 the angular velocity, per unit
/// joint velocity.
[[nodiscard]] Eigen::Matrix<double, 6, Eigen::Dynamic> tool_jacobian(const RobotModel& model, const Eigen::VectorXd& q);

/// How far apart two poses are: the distance between their origins
/// (metres) and the angle of the rotation between them (radians, [0, pi]).
struct PoseError {
  double position = 0.0;
  double orientation = 0.0;
};
[[nodiscard]] PoseError pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

/// Throws InputError "<what>: not a rigid pose (...)" unless the pose is
/// finite, its last row is (0 0 0 1) and its rotation is orthonormal with
/// determinant +1 to 1e-6 (planner/environment.hpp's rule, so that poses
/// read from text with 7 digits pass).
void validate_rigid_pose(const Eigen::Isometry3d& pose, const std::string& what);

}  // namespace inertigrasp::robot
