// The robot's collision geometry posed for a configuration: every link's
// shapes (robot_model.hpp, CollisionShape) in the base frame. A pure data
// function: the caller tests the posed shapes against whatever it likes (the
// planner's collision world, a test's own distance checks).
#pragma once

#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace inertigrasp::robot {

struct PosedShape {
  int link = -1;   ///< index into RobotModel::links()
  int shape = -1;  ///< index into that link's shapes
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  ///< the shape frame in the base frame
};

/// The shape model.links()[posed.link].shapes[posed.shape].
[[nodiscard]] const CollisionShape& shape_of(const RobotModel& model, const PosedShape& posed);

/// Every link's shapes, links in model order, for the link poses of
/// `kinematics` (forward_kinematics already run). `out` is cleared first.
void posed_collision_shapes(const RobotModel& model, const KinematicsData& kinematics, std::vector<PosedShape>& out);

/// The same for a configuration (InputError when q does not fit the model).
[[nodiscard]] std::vector<PosedShape> posed_collision_shapes(const RobotModel& model, const Eigen::VectorXd& q);

/// A sphere holding the shape (centre in the shape frame S, radius): for
/// quick rejection tests.
struct BoundingSphere {
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};
  double radius = 0.0;
};
[[nodiscard]] BoundingSphere bounding_sphere(const CollisionShape& shape);

}  // namespace inertigrasp::robot
