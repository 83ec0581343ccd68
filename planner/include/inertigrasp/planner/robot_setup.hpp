// The robot in the loop (seed paper, section IV.B): "when a grasp is found,
// we place the gripper by calculating the inverse kinematics of the arm and
// we test that the execution is free of collision of any kind: arm-object,
// arm-obstacles, gripper-obstacles". With PlanOptions::robot set, every
// grasp the gripper's own filters accept goes through three more
// (docs/robot.md, "In the planner"):
//   1. ik: the arm's configurations for the pre-grasp pose (the grasp frame
//      moved back along +Z_G, towards the palm, by pregrasp_distance) and
//      the straight approach from it to the grasp, by inverse kinematics;
//   2. arm_collision: the arm's links against the object, the obstacles,
//      the table and themselves, and the gripper against the obstacles and
//      the table, at every state of the approach;
//   3. path: a collision-free joint-space path (OMPL RRTConnect, shortened,
//      re-checked densely) from the home configuration to the pre-grasp,
//      within the time budget.
// A grasp that fails says which and why. The frames: X_OB is the robot's
// base B in the object frame O; the arm's tool link is its flange F; the
// gripper is mounted on it by the fixed X_flange_G (the grasp frame G in F),
// so that X_OB * FK(q_grasp) * X_flange_G = X_OG.
#pragma once

#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/robot/grasp_execution.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace inertigrasp::planner {

struct RobotSetup {
  explicit RobotSetup(robot::RobotModel arm) : model(std::move(arm)) {}

  robot::RobotModel model;
  /// The robot's base frame B in the object frame O (rigid).
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();
  /// Where every execution path starts: dof() entries within the limits,
  /// free of self-collision and of the environment (InputError otherwise).
  Eigen::VectorXd home;
  /// The grasp frame G in the flange frame; nullopt: default_gripper_mount().
  std::optional<Eigen::Isometry3d> X_flange_G;
  /// Metres from the grasp back to the pre-grasp along +Z_G (>= 0).
  double pregrasp_distance = 0.10;
  std::string ik_solver = "auto";  ///< robot::make_ik_solver id
  /// IK of the pre-grasp (max_solutions tried nearest the home first), the
  /// straight approach and the transfer path (time budget per grasp).
  robot::GraspExecutionOptions execution = [] {
    robot::GraspExecutionOptions o;
    o.transfer.time_budget = 2.0;
    return o;
  }();
};

/// The mount of a gripper on a flange whose z axis points out of the arm:
/// the palm's top face on the flange, so G lies finger_length + palm height
/// along the flange's z, with Z_G pointing back at the flange (the approach
/// direction -Z_G is the flange's z) and X_G along the flange's x.
[[nodiscard]] Eigen::Isometry3d default_gripper_mount(const GripperDescription& gripper);

/// How the arm executes one grasp (set on every grasp a plan with a robot
/// keeps).
struct RobotPlan {
  std::string robot;                     ///< the model's name
  std::vector<std::string> joint_names;  ///< of the chain, in q's order
  Eigen::VectorXd q_home, q_pregrasp, q_grasp;
  std::vector<Eigen::VectorXd> path;      ///< q_home ... q_pregrasp, re-checked densely
  std::vector<Eigen::VectorXd> approach;  ///< q_pregrasp ... q_grasp along the straight line
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_flange_G = Eigen::Isometry3d::Identity();
  /// Every link of the model (its name) and its pose in the object frame at
  /// q_grasp, for pictures and for placing things relative to the arm.
  std::vector<std::string> link_names;
  std::vector<Eigen::Isometry3d> X_OL_grasp;
};

}  // namespace inertigrasp::planner
