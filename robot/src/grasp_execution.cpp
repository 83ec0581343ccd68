#include <inertigrasp/robot/grasp_execution.hpp>
#include <inertigrasp/robot/kinematics.hpp>

namespace inertigrasp::robot {

const char* to_string(GraspExecutionStatus status) {
  switch (status) {
    case GraspExecutionStatus::Solved: return "solved";
    case GraspExecutionStatus::PregraspUnreachable: return "pregrasp-unreachable";
    case GraspExecutionStatus::NoCandidate: return "no-candidate";
  }
  return "?";
}

GraspExecutionResult plan_grasp_execution(const IkSolver& solver, const Eigen::VectorXd& home,
                                          const Eigen::Isometry3d& X_BT_pregrasp, const Eigen::Isometry3d& X_BT_grasp,
                                          const EnvironmentCheck& environment, const GraspExecutionOptions& options) {
  const RobotModel& model = solver.model();
  model.validate_configuration(home, "grasp execution: home");
  validate_rigid_pose(X_BT_pregrasp, "grasp execution: pre-grasp pose");
  validate_rigid_pose(X_BT_grasp, "grasp execution: grasp pose");
  validate(options.approach);
  validate(options.transfer);
  IkOptions ik = options.ik;
  if (!ik.seed) ik.seed = home;

  GraspExecutionResult result;
  const IkResult pregrasp = solver.solve(X_BT_pregrasp, ik);
  if (!pregrasp.solved()) {
    result.status = GraspExecutionStatus::PregraspUnreachable;
    result.reason = "pre-grasp pose: " + pregrasp.reason;
    return result;
  }
  KinematicsData data(model);
  for (const IkSolution& solution : pregrasp.solutions) {
    GraspCandidate& candidate = result.candidates.emplace_back(GraspCandidate{solution.q, {}});
    if (check_configuration(model, solution.q, environment, data) != ConfigurationStatus::Valid) {
      candidate.outcome = "pre-grasp configuration: " + describe_configuration(model, solution.q, environment);
      continue;
    }
    StraightLineResult approach = plan_straight_line(model, solution.q, X_BT_pregrasp, X_BT_grasp, environment, options.approach);
    if (!approach.solved()) {
      candidate.outcome = std::string("approach ") + to_string(approach.status) + ": " + approach.reason;
      continue;
    }
    MotionPlanResult transfer = plan_joint_motion(model, home, solution.q, environment, options.transfer);
    if (!transfer.solved()) {
      candidate.outcome = std::string("transfer ") + to_string(transfer.status) + ": " + transfer.reason;
      continue;
    }
    candidate.outcome = "ok";
    result.status = GraspExecutionStatus::Solved;
    result.transfer = std::move(transfer.waypoints);
    result.approach = std::move(approach.waypoints);
    return result;
  }
  result.status = GraspExecutionStatus::NoCandidate;
  result.reason = "none of the " + std::to_string(result.candidates.size()) + " pre-grasp IK solutions works (first: " +
                  result.candidates.front().outcome + ")";
  return result;
}

}  // namespace inertigrasp::robot
