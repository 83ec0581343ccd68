// Executing a grasp with the arm, as the seed paper checks it (section
// IV.B): place the gripper by inverse kinematics, then make sure the whole
// motion is collision-free. Given the tool poses of the pre-grasp and of the
// grasp, this tries the IK solutions of the pre-grasp pose, nearest to the
// home configuration first; for each it checks the configuration, the
// straight approach to the grasp (straight_line.hpp) and a joint-space path
// from home to it (motion_planner.hpp), cheapest first, and returns the
// first candidate for which all three succeed, or why each failed.
//
// The environment check decides what counts as a collision: at the grasp
// the fingertips touch the object by construction, so a check built from
// the planner's collision world must allow that contact (as its fingertip
// tolerance does).
#pragma once

#include <inertigrasp/robot/configuration_check.hpp>
#include <inertigrasp/robot/inverse_kinematics.hpp>
#include <inertigrasp/robot/motion_planner.hpp>
#include <inertigrasp/robot/straight_line.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace inertigrasp::robot {

struct GraspExecutionOptions {
  /// IK of the pre-grasp pose; its seed, when empty, becomes the home
  /// configuration (so solutions come nearest to home first).
  IkOptions ik = [] {
    IkOptions options;
    options.max_solutions = 8;
    return options;
  }();
  StraightLineOptions approach;
  /// Per candidate: each plan has its own time budget.
  MotionPlanOptions transfer;
};

enum class GraspExecutionStatus {
  Solved,
  PregraspUnreachable,  ///< IK found no configuration for the pre-grasp pose
  NoCandidate,          ///< every IK solution failed one of the checks (reasons per candidate)
};
[[nodiscard]] const char* to_string(GraspExecutionStatus status);

struct GraspCandidate {
  Eigen::VectorXd q_pregrasp;
  std::string outcome;  ///< "ok", or the check that failed and why
};

struct GraspExecutionResult {
  GraspExecutionStatus status = GraspExecutionStatus::NoCandidate;
  std::string reason;  ///< empty when solved
  /// Home -> pre-grasp, then pre-grasp -> grasp (joint waypoints), when solved.
  std::vector<Eigen::VectorXd> transfer;
  std::vector<Eigen::VectorXd> approach;
  std::vector<GraspCandidate> candidates;  ///< in the order tried
  [[nodiscard]] bool solved() const { return status == GraspExecutionStatus::Solved; }
};

/// InputError for a home configuration that does not fit the solver's
/// model, poses that are not rigid, or bad options; a home configuration
/// that is not valid is reported by each candidate's transfer.
[[nodiscard]] GraspExecutionResult plan_grasp_execution(const IkSolver& solver, const Eigen::VectorXd& home,
                                                        const Eigen::Isometry3d& X_BT_pregrasp,
                                                        const Eigen::Isometry3d& X_BT_grasp,
                                                        const EnvironmentCheck& environment,
                                                        const GraspExecutionOptions& options = {});

}  // namespace inertigrasp::robot
