// The straight approach: joint waypoints whose tool poses lie on the line
// (checked here with the modified-DH product for the PA10, so not with the
// library's FK), continuity, the dense deviation bound, and each failure
// status with its reason.
#include "robot_test_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/inverse_kinematics.hpp>
#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/straight_line.hpp>

#include <gtest/gtest.h>

#include <numbers>

namespace inertigrasp::robot {
namespace {

constexpr double pi = std::numbers::pi;

Eigen::Isometry3d pa10_flange(const Eigen::VectorXd& q) {
  const double rows[7][4] = {{0, 0, 0.317, 0}, {-pi / 2, 0, 0, -pi / 2}, {0, 0.45, 0, pi / 2}, {pi / 2, 0, 0.48, 0},
                             {-pi / 2, 0, 0, 0}, {pi / 2, 0, 0, 0},       {0, 0, 0.07, 0}};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i)
    X = X * Eigen::AngleAxisd(rows[i][0], Eigen::Vector3d::UnitX()) * Eigen::Translation3d(rows[i][1], 0, 0) *
        Eigen::AngleAxisd((i < 6 ? q[i] : 0.0) + rows[i][3], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, rows[i][2]);
  return X;
}

// The pre-grasp 10 cm above a point, the flange pointing down, and the grasp.
struct Approach {
  Eigen::Isometry3d pre, grasp;
};

Approach downward(const Eigen::Vector3d& grasp_point, double yaw) {
  Approach a;
  a.grasp = Eigen::Isometry3d::Identity();
  a.grasp.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX())).toRotationMatrix();
  a.grasp.translation() = grasp_point;
  a.pre = a.grasp;
  a.pre.translation().z() += 0.10;
  return a;
}

Eigen::VectorXd solve(const RobotModel& model, const Eigen::Isometry3d& pose, const Eigen::VectorXd& near) {
  IkOptions options;
  options.seed = near;
  const IkResult result = make_ik_solver(model)->solve(pose, options);
  EXPECT_TRUE(result.solved()) << result.reason;
  return result.solved() ? result.solutions.front().q : near;
}

TEST(StraightLine, Pa10DownwardApproachStaysOnTheLine) {
  const RobotModel pa10 = builtin_robot("pa10");
  const Approach approach = downward(Eigen::Vector3d(0.5, 0.1, 0.45), 0.4);
  const Eigen::VectorXd q_pre = solve(pa10, approach.pre, builtin_robot_home("pa10"));
  const StraightLineResult result = plan_straight_line(pa10, q_pre, approach.pre, approach.grasp, {});
  ASSERT_TRUE(result.solved()) << result.reason;
  EXPECT_EQ(result.reached_fraction, 1.0);
  EXPECT_EQ(result.waypoints.front(), q_pre);
  EXPECT_EQ(result.waypoints.size(), 21u);  // 10 cm in steps of at most 5 mm
  for (std::size_t k = 0; k < result.waypoints.size(); ++k) {
    const Eigen::Isometry3d X = pa10_flange(result.waypoints[k]);
    const double s = static_cast<double>(k) / 20.0;
    const Eigen::Vector3d expected = (1 - s) * approach.pre.translation() + s * approach.grasp.translation();
    EXPECT_LT((X.translation() - expected).norm(), 1e-8) << k;
    EXPECT_LT((X.linear() - approach.grasp.linear()).norm(), 1e-8) << k;
    if (k > 0) {
      EXPECT_LE((result.waypoints[k] - result.waypoints[k - 1]).cwiseAbs().maxCoeff(), 0.1);
    }
  }
  // Between waypoints the tool leaves the line by less than the bound; the
  // result says by how much, the test measures it again, more finely.
  EXPECT_LT(result.max_position_deviation, 1e-3);
  double worst = 0.0;
  for (std::size_t k = 1; k < result.waypoints.size(); ++k)
    for (int j = 0; j <= 50; ++j) {
      const Eigen::VectorXd q = result.waypoints[k - 1] + (j / 50.0) * (result.waypoints[k] - result.waypoints[k - 1]);
      const Eigen::Vector3d p = pa10_flange(q).translation();
      const Eigen::Vector3d a = approach.pre.translation(), b = approach.grasp.translation();
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      worst = std::max(worst, (p - (a + t * (b - a))).norm());
    }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LE(worst, result.max_position_deviation + 1e-9);
  std::printf("pa10 approach: %zu waypoints, %zu states checked, off the line by %.2e m (measured here %.2e m)\n",
              result.waypoints.size(), result.states_checked, result.max_position_deviation, worst);
}

TEST(StraightLine, RedundantArmsAndRotation) {
  for (const char* name : {"pa10-7", "panda"}) {
    const RobotModel model = builtin_robot(name);
    const Eigen::VectorXd home = builtin_robot_home(name);
    const Eigen::Isometry3d start = tool_pose(model, home);
    Eigen::Isometry3d end = start;
    end.translation() += Eigen::Vector3d(0.05, -0.08, -0.12);
    end.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    const StraightLineResult result = plan_straight_line(model, home, start, end, {});
    ASSERT_TRUE(result.solved()) << name << ": " << result.reason;
    EXPECT_LT(pose_error(tool_pose(model, result.waypoints.back()), end).position, 1e-9);
    EXPECT_LT(pose_error(tool_pose(model, result.waypoints.back()), end).orientation, 1e-9);
    EXPECT_LT(result.max_orientation_deviation, 1e-2);
  }
}

TEST(StraightLine, FailuresHaveReasons) {
  const RobotModel pa10 = builtin_robot("pa10");
  const Approach approach = downward(Eigen::Vector3d(0.5, 0.1, 0.45), 0.4);
  const Eigen::VectorXd q_pre = solve(pa10, approach.pre, builtin_robot_home("pa10"));

  const StraightLineResult mismatch = plan_straight_line(pa10, builtin_robot_home("pa10"), approach.pre, approach.grasp, {});
  EXPECT_EQ(mismatch.status, StraightLineStatus::StartMismatch);
  EXPECT_NE(mismatch.reason.find("from the start pose"), std::string::npos) << mismatch.reason;

  // A table at z = 0.5: the grasp is 5 cm into it.
  const EnvironmentCheck table = [&](const Eigen::VectorXd& q) { return tool_pose(pa10, q).translation().z() > 0.5; };
  const StraightLineResult blocked = plan_straight_line(pa10, q_pre, approach.pre, approach.grasp, table);
  EXPECT_EQ(blocked.status, StraightLineStatus::Invalid);
  EXPECT_NE(blocked.reason.find("rejected by the environment check"), std::string::npos) << blocked.reason;
  EXPECT_NEAR(blocked.reached_fraction, 0.5, 0.05 + 1e-9);
  for (const Eigen::VectorXd& q : blocked.waypoints) EXPECT_TRUE(table(q));

  Eigen::Isometry3d far = approach.grasp;
  far.translation() = Eigen::Vector3d(1.6, 0.1, 0.45);
  // Stretching out towards it, the elbow speeds up near the singularity: a
  // jump; without the jump test, the IK fails past the reach.
  const StraightLineResult stretched = plan_straight_line(pa10, q_pre, approach.pre, far, {});
  EXPECT_EQ(stretched.status, StraightLineStatus::Jump) << stretched.reason;
  StraightLineOptions no_jump_test;
  no_jump_test.max_joint_step = 10.0;
  const StraightLineResult out_of_reach = plan_straight_line(pa10, q_pre, approach.pre, far, {}, no_jump_test);
  EXPECT_EQ(out_of_reach.status, StraightLineStatus::IkFailed) << out_of_reach.reason;
  EXPECT_NE(out_of_reach.reason.find("no IK solution continuing the arm's posture"), std::string::npos);
  EXPECT_GT(out_of_reach.reached_fraction, 0.3);
  EXPECT_LT(out_of_reach.reached_fraction, 1.0);
  EXPECT_GE(out_of_reach.reached_fraction, stretched.reached_fraction);

  StraightLineOptions tight;
  tight.max_joint_step = 1e-4;
  EXPECT_EQ(plan_straight_line(pa10, q_pre, approach.pre, approach.grasp, {}, tight).status, StraightLineStatus::Jump);
  tight = {};
  tight.max_position_deviation = 1e-9;
  const StraightLineResult deviates = plan_straight_line(pa10, q_pre, approach.pre, approach.grasp, {}, tight);
  EXPECT_EQ(deviates.status, StraightLineStatus::Deviation);
  EXPECT_NE(deviates.reason.find("off it"), std::string::npos);

  Eigen::VectorXd folded(6);
  folded << 0.0, 1.58, 2.39, 0.0, 0.0, 0.0;
  const StraightLineResult invalid_start = plan_straight_line(pa10, folded, tool_pose(pa10, folded), approach.grasp, {});
  EXPECT_EQ(invalid_start.status, StraightLineStatus::InvalidStart);
  EXPECT_EQ(invalid_start.reason, "q_start: wrist_link hits base_link");

  StraightLineOptions bad;
  bad.resolution = -1;
  EXPECT_THROW((void)plan_straight_line(pa10, q_pre, approach.pre, approach.grasp, {}, bad), InputError);
  Eigen::Isometry3d sheared = approach.grasp;
  sheared.linear()(0, 1) += 0.2;
  EXPECT_THROW((void)plan_straight_line(pa10, q_pre, approach.pre, sheared, {}), InputError);
}

}  // namespace
}  // namespace inertigrasp::robot
