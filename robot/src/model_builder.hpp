// From a parsed description (names, numbers already checked by the reader)
// to a RobotModel: the tree's structure checked, links ordered, the chain to
// the tool found, the allowed-collision matrix built. Kept apart from
// urdfdom so that a test or another format can feed it.
#pragma once

#include <inertigrasp/robot/robot_model.hpp>
#include <inertigrasp/robot/urdf_loader.hpp>

#include <string>
#include <vector>

namespace inertigrasp::robot::detail {

struct RawLink {
  std::string name;
  std::vector<CollisionShape> shapes;
};

struct RawJoint {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent;
  std::string child;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};  ///< unit
  double lower = 0.0;
  double upper = 0.0;
  double max_velocity = 0.0;
};

struct RawRobot {
  std::string name;
  std::string source;  ///< names the input in messages
  std::vector<RawLink> links;
  std::vector<RawJoint> joints;
};

/// Throws InputError "<source>: <problem>" for a structure that is not one
/// tree with a usable chain.
[[nodiscard]] RobotModel build_robot_model(RawRobot raw, const RobotLoadOptions& options);

}  // namespace inertigrasp::robot::detail
