// Executing a grasp: IK of the pre-grasp pose, the straight approach and the
// transfer from home, candidate after candidate.
#include "robot_test_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/grasp_execution.hpp>
#include <inertigrasp/robot/kinematics.hpp>

#include <gtest/gtest.h>

#include <numbers>

namespace inertigrasp::robot {
namespace {

struct Poses {
  Eigen::Isometry3d pregrasp, grasp;
};

// The flange pointing down at `point`, the pre-grasp 10 cm above it.
Poses from_above(const Eigen::Vector3d& point) {
  Poses poses;
  poses.grasp = Eigen::Isometry3d::Identity();
  poses.grasp.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  poses.grasp.translation() = point;
  poses.pregrasp = poses.grasp;
  poses.pregrasp.translation().z() += 0.1;
  return poses;
}

TEST(GraspExecution, FreeSpace) {
  const RobotModel pa10 = builtin_robot("pa10");
  const auto solver = make_ik_solver(pa10);
  const Eigen::VectorXd home = builtin_robot_home("pa10");
  const Poses poses = from_above(Eigen::Vector3d(0.4, 0.3, 0.4));
  const GraspExecutionResult result = plan_grasp_execution(*solver, home, poses.pregrasp, poses.grasp, {});
  ASSERT_TRUE(result.solved()) << result.reason;
  ASSERT_EQ(result.candidates.size(), 1u);
  EXPECT_EQ(result.candidates[0].outcome, "ok");
  EXPECT_EQ(result.transfer.front(), home);
  EXPECT_EQ(result.transfer.back(), result.approach.front());
  EXPECT_LT(pose_error(tool_pose(pa10, result.approach.front()), poses.pregrasp).position, 1e-9);
  EXPECT_LT(pose_error(tool_pose(pa10, result.approach.back()), poses.grasp).position, 1e-9);
}

TEST(GraspExecution, FallsThroughCandidates) {
  const RobotModel pa10 = builtin_robot("pa10");
  const auto solver = make_ik_solver(pa10);
  const Eigen::VectorXd home = builtin_robot_home("pa10");
  const Poses poses = from_above(Eigen::Vector3d(0.4, 0.3, 0.4));
  // The environment rejects the neighbourhood of the solution nearest home.
  IkOptions nearest;
  nearest.seed = home;
  const Eigen::VectorXd first = solver->solve(poses.pregrasp, nearest).solutions.front().q;
  const EnvironmentCheck not_there = [&](const Eigen::VectorXd& q) { return (q - first).cwiseAbs().maxCoeff() > 0.05; };
  const GraspExecutionResult result = plan_grasp_execution(*solver, home, poses.pregrasp, poses.grasp, not_there);
  ASSERT_TRUE(result.solved()) << result.reason;
  ASSERT_GE(result.candidates.size(), 2u);
  EXPECT_EQ(result.candidates[0].q_pregrasp, first);
  EXPECT_EQ(result.candidates[0].outcome, "pre-grasp configuration: rejected by the environment check");
  EXPECT_EQ(result.candidates.back().outcome, "ok");
  EXPECT_EQ(result.transfer.back(), result.candidates.back().q_pregrasp);
}

TEST(GraspExecution, FailuresHaveReasons) {
  const RobotModel pa10 = builtin_robot("pa10");
  const auto solver = make_ik_solver(pa10);
  const Eigen::VectorXd home = builtin_robot_home("pa10");
  const Poses far = from_above(Eigen::Vector3d(1.5, 0.0, 0.4));
  const GraspExecutionResult unreachable = plan_grasp_execution(*solver, home, far.pregrasp, far.grasp, {});
  EXPECT_EQ(unreachable.status, GraspExecutionStatus::PregraspUnreachable);
  EXPECT_NE(unreachable.reason.find("beyond the arm's reach"), std::string::npos) << unreachable.reason;

  // A table 5 cm above the grasp point: every approach stops half-way.
  const Poses poses = from_above(Eigen::Vector3d(0.4, 0.3, 0.4));
  const EnvironmentCheck table = [&](const Eigen::VectorXd& q) { return tool_pose(pa10, q).translation().z() > 0.45; };
  const GraspExecutionResult blocked = plan_grasp_execution(*solver, home, poses.pregrasp, poses.grasp, table);
  EXPECT_EQ(blocked.status, GraspExecutionStatus::NoCandidate);
  ASSERT_FALSE(blocked.candidates.empty());
  for (const GraspCandidate& candidate : blocked.candidates)
    EXPECT_EQ(candidate.outcome.rfind("approach invalid: ", 0), 0u) << candidate.outcome;
  EXPECT_NE(blocked.reason.find("pre-grasp IK solutions works"), std::string::npos) << blocked.reason;

  EXPECT_THROW((void)plan_grasp_execution(*solver, Eigen::VectorXd::Zero(3), poses.pregrasp, poses.grasp, {}), InputError);
}

}  // namespace
}  // namespace inertigrasp::robot
