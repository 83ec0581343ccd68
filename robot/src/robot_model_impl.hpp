// The module's private view of a RobotModel: the public description plus the
// tables the algorithms run on (the chain as a product of fixed transforms
// and joint motions, FCL shapes, the pairs self-collision checks test).
#pragma once

#include <inertigrasp/robot/robot_model.hpp>
#include <inertigrasp/robot/self_collision.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace inertigrasp::robot::detail {

/// X_BT(q) = F_0 M_0(q_0) F_1 M_1(q_1) ... F_{n-1} M_{n-1}(q_{n-1}) F_n: the
/// fixed transforms between consecutive movable joint frames, with the
/// joints' motions in between.
struct ChainStep {
  Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();  ///< F_k: previous joint's child frame to joint k's frame
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  bool prismatic = false;
};

struct Chain {
  std::vector<ChainStep> steps;
  Eigen::Isometry3d tail = Eigen::Isometry3d::Identity();  ///< F_n: last movable joint's child frame to the tool

  [[nodiscard]] int dof() const { return static_cast<int>(steps.size()); }
  [[nodiscard]] Eigen::Isometry3d tool(const double* q) const;
  /// Tool pose and its geometric Jacobian in B (J must be 6 x dof()).
  void tool_and_jacobian(const double* q, Eigen::Isometry3d& X_BT, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const;
};

/// The motion of a joint of this type and axis by `value`.
[[nodiscard]] Eigen::Isometry3d joint_motion(JointType type, const Eigen::Vector3d& axis, double value);

struct FclGeometry;  // fcl_geometry.cpp

struct RobotModelImpl {
  std::string name;
  std::string source;
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::unordered_map<std::string, int> link_by_name;
  std::unordered_map<std::string, int> joint_by_name;
  int tool_link = 0;
  std::vector<int> chain_links;
  std::vector<int> chain_joints;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  std::vector<bool> continuous;
  double reach = 0.0;
  Chain chain;
  AllowedCollisionMatrix acm;
  std::vector<LinkPair> checked_pairs;
  std::shared_ptr<const FclGeometry> fcl;
};

}  // namespace inertigrasp::robot::detail
