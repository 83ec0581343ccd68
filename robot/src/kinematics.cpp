#include "robot_model_impl.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/kinematics.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

namespace inertigrasp::robot {

namespace detail {

Eigen::Isometry3d joint_motion(JointType type, const Eigen::Vector3d& axis, double value) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  switch (type) {
    case JointType::Revolute:
    case JointType::Continuous: motion.linear() = Eigen::AngleAxisd(value, axis).toRotationMatrix(); break;
    case JointType::Prismatic: motion.translation() = value * axis; break;
    case JointType::Fixed: break;
  }
  return motion;
}

namespace {

Eigen::Isometry3d step_motion(const ChainStep& step, double value) {
  return joint_motion(step.prismatic ? JointType::Prismatic : JointType::Revolute, step.axis, value);
}

}  // namespace

Eigen::Isometry3d Chain::tool(const double* q) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < steps.size(); ++k) X = X * steps[k].fixed * step_motion(steps[k], q[k]);
  return X * tail;
}

void Chain::tool_and_jacobian(const double* q, Eigen::Isometry3d& X_BT, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const {
  assert(J.cols() == dof());
  // Column k's linear part is a_k x (p_T - o_k): store -a_k x o_k while
  // walking the chain and add a_k x p_T once the tool origin is known.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    X = X * steps[k].fixed;
    const auto c = static_cast<Eigen::Index>(k);
    const Eigen::Vector3d axis = X.linear() * steps[k].axis;
    if (steps[k].prismatic) {
      J.block<3, 1>(0, c) = axis;
      J.block<3, 1>(3, c).setZero();
    } else {
      J.block<3, 1>(0, c) = -axis.cross(X.translation());
      J.block<3, 1>(3, c) = axis;
    }
    X = X * step_motion(steps[k], q[k]);
  }
  X_BT = X * tail;
  const Eigen::Vector3d p_T = X_BT.translation();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (steps[k].prismatic) continue;
    const auto c = static_cast<Eigen::Index>(k);
    J.block<3, 1>(0, c) += J.block<3, 1>(3, c).cross(p_T);
  }
}

}  // namespace detail

KinematicsData::KinematicsData(const RobotModel& model) : X_BL(model.links().size(), Eigen::Isometry3d::Identity()) {}

void forward_kinematics(const RobotModel& model, const Eigen::VectorXd& q, KinematicsData& data) {
  model.validate_configuration(q, "forward kinematics");
  const auto& links = model.links();
  const auto& joints = model.joints();
  data.X_BL.resize(links.size());
  data.X_BL[0] = Eigen::Isometry3d::Identity();
  // Links are in topological order, so each parent is posed before its child.
  for (std::size_t i = 1; i < links.size(); ++i) {
    const Joint& joint = joints[static_cast<std::size_t>(links[i].parent_joint)];
    const double value = joint.q_index >= 0 ? q[joint.q_index] : joint.frozen_value;
    data.X_BL[i] = data.X_BL[static_cast<std::size_t>(joint.parent_link)] * joint.X_PJ *
                   detail::joint_motion(joint.type, joint.axis, value);
  }
}

std::vector<Eigen::Isometry3d> link_poses(const RobotModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forward_kinematics(model, q, data);
  return std::move(data.X_BL);
}

Eigen::Isometry3d tool_pose(const RobotModel& model, const Eigen::VectorXd& q) {
  model.validate_configuration(q, "tool pose");
  return model.impl().chain.tool(q.data());
}

Eigen::Matrix<double, 6, Eigen::Dynamic> tool_jacobian(const RobotModel& model, const Eigen::VectorXd& q) {
  model.validate_configuration(q, "tool Jacobian");
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.dof());
  Eigen::Isometry3d X_BT;
  model.impl().chain.tool_and_jacobian(q.data(), X_BT, J);
  return J;
}

PoseError pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  PoseError error;
  error.position = (a.translation() - b.translation()).norm();
  // The angle from the quaternion's vector part and scalar: accurate near 0
  // and near pi, where acos of the trace is not.
  const Eigen::Quaterniond relative(a.linear().transpose() * b.linear());
  error.orientation = 2.0 * std::atan2(relative.vec().norm(), std::abs(relative.w()));
  return error;
}

void validate_rigid_pose(const Eigen::Isometry3d& pose, const std::string& what) {
  const Eigen::Matrix4d& m = pose.matrix();
  const auto refuse = [&](const std::string& why) { throw InputError(what + ": not a rigid pose (" + why + ")"); };
  if (!m.allFinite()) refuse("non-finite entries");
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0) refuse("last row is not 0 0 0 1");
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality > 1e-6) {
    std::ostringstream why;
    why << "rotation is not orthonormal: |R^T R - I| = " << orthonormality << " > 1e-6";
    refuse(why.str());
  }
  if (R.determinant() < 0.0) refuse("rotation is a reflection");
}

}  // namespace inertigrasp::robot
