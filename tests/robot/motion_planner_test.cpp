// Joint-space planning: paths around an obstacle box in joint space and a
// ball in the workspace, each checked afterwards by the test's own dense
// walk (the box test; the wrist centre and flange from the modified-DH
// product, never the library's FK); statuses for bad starts, goals and
// timeouts; the same seed giving the same path, also with planners running
// in other threads.
#include "robot_test_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/motion_planner.hpp>
#include <inertigrasp/robot/self_collision.hpp>

#include <gtest/gtest.h>

#include <numbers>
#include <thread>

namespace inertigrasp::robot {
namespace {

constexpr double pi = std::numbers::pi;

// Walks every segment in max-norm steps of `step` and calls `ok` on each
// state; returns the number of states.
template <typename F>
int walk(const std::vector<Eigen::VectorXd>& path, double step, F ok) {
  int states = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::VectorXd d = path[k + 1] - path[k];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step)));
    for (int j = 0; j <= n; ++j) {
      ++states;
      if (!ok(Eigen::VectorXd(path[k] + (static_cast<double>(j) / n) * d))) return -states;
    }
  }
  return states;
}

// The joint-space box the first two joints must go around: |q0| < 0.4 and
// q1 in [-0.5, 1.2] (the whole range of the others).
bool in_box(const Eigen::VectorXd& q) { return std::abs(q[0]) < 0.4 && q[1] > -0.5 && q[1] < 1.2; }

TEST(MotionPlanner, AroundAJointSpaceBox) {
  const RobotModel pa10 = builtin_robot("pa10");
  Eigen::VectorXd start = builtin_robot_home("pa10");
  Eigen::VectorXd goal = start;
  start[0] = -1.0;
  goal[0] = 1.0;
  const EnvironmentCheck outside_box = [](const Eigen::VectorXd& q) { return !in_box(q); };
  const MotionPlanResult result = plan_joint_motion(pa10, start, goal, outside_box);
  ASSERT_TRUE(result.solved()) << result.reason;
  EXPECT_EQ(result.waypoints.front(), start);
  EXPECT_EQ(result.waypoints.back(), goal);
  EXPECT_GE(result.waypoints.size(), 3u);  // the straight segment crosses the box
  EXPECT_LE(result.length, result.length_before_simplification + 1e-12);
  const int states = walk(result.waypoints, 1e-3, [&](const Eigen::VectorXd& q) {
    return !in_box(q) && pa10.within_limits(q) && self_collision_free(pa10, q);
  });
  EXPECT_GT(states, 0) << "the path enters the box at state " << -states;
  std::printf("box: %zu waypoints, length %.3f (%.3f before shortening), %.3f s planning, %zu tree states\n",
              result.waypoints.size(), result.length, result.length_before_simplification, result.planning_seconds,
              result.tree_states);
}

// The PA10's wrist centre and flange by the modified-DH product
// (kinematics_test.cpp's table), written again here.
std::pair<Eigen::Vector3d, Eigen::Vector3d> pa10_wrist_and_flange(const Eigen::VectorXd& q) {
  const double rows[7][4] = {{0, 0, 0.317, 0}, {-pi / 2, 0, 0, -pi / 2}, {0, 0.45, 0, pi / 2}, {pi / 2, 0, 0.48, 0},
                             {-pi / 2, 0, 0, 0}, {pi / 2, 0, 0, 0},       {0, 0, 0.07, 0}};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Vector3d wrist;
  for (int i = 0; i < 7; ++i) {
    const double theta = (i < 6 ? q[i] : 0.0) + rows[i][3];
    X = X * Eigen::AngleAxisd(rows[i][0], Eigen::Vector3d::UnitX()) * Eigen::Translation3d(rows[i][1], 0, 0) *
        Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, rows[i][2]);
    if (i == 3) wrist = X.translation();
  }
  return {wrist, X.translation()};
}

TEST(MotionPlanner, AroundABallInTheWorkspace) {
  const RobotModel pa10 = builtin_robot("pa10");
  const Eigen::Vector3d ball(0.6, 0.0, 0.875);  // where the wrist centre is half-way
  const double radius = 0.12;
  // The environment check keeps the wrist centre and the flange 2 cm
  // further away than the test requires: with steps of at most 0.002 rad
  // per joint, neither point moves more than 6 x 0.002 x 1.32 m = 1.6 cm
  // between checked states.
  const EnvironmentCheck clear_of_ball = [&](const Eigen::VectorXd& q) {
    const auto poses = link_poses(pa10, q);
    const Eigen::Vector3d wrist = poses[static_cast<std::size_t>(*pa10.find_link("wrist_pitch_link"))].translation();
    const Eigen::Vector3d flange = poses[static_cast<std::size_t>(pa10.tool_link())].translation();
    return (wrist - ball).norm() > radius + 0.02 && (flange - ball).norm() > radius + 0.02;
  };
  Eigen::VectorXd start(6), goal(6);
  start << -0.8, 0.3, 1.0, 0.0, 1.2, 0.0;
  goal << 0.8, 0.3, 1.0, 0.0, 1.2, 0.0;
  MotionPlanOptions options;
  options.resolution = 0.002;
  const MotionPlanResult result = plan_joint_motion(pa10, start, goal, clear_of_ball, options);
  ASSERT_TRUE(result.solved()) << result.reason;
  int closest_state = 0;
  double closest = 1e9;
  const int states = walk(result.waypoints, 0.002, [&](const Eigen::VectorXd& q) {
    const auto [wrist, flange] = pa10_wrist_and_flange(q);
    closest = std::min({closest, (wrist - ball).norm(), (flange - ball).norm()});
    ++closest_state;
    return (wrist - ball).norm() > radius && (flange - ball).norm() > radius;
  });
  EXPECT_GT(states, 0) << "the path touches the ball";
  std::printf("ball: %zu waypoints, closest approach %.4f m (radius %.2f), %d states walked\n", result.waypoints.size(),
              closest, radius, states);
  // The straight joint-space segment would hit it: the planner went round.
  const Eigen::VectorXd middle = 0.5 * (start + goal);
  EXPECT_FALSE(clear_of_ball(middle));
}

TEST(MotionPlanner, BadStartGoalAndTimeout) {
  const RobotModel pa10 = builtin_robot("pa10");
  const Eigen::VectorXd home = builtin_robot_home("pa10");
  Eigen::VectorXd folded(6);
  folded << 0.0, 1.58, 2.39, 0.0, 0.0, 0.0;  // shoulder and elbow folded down: the wrist in the base
  const MotionPlanResult bad_start = plan_joint_motion(pa10, folded, home, {});
  EXPECT_EQ(bad_start.status, MotionPlanStatus::InvalidStart);
  EXPECT_EQ(bad_start.reason, "start: wrist_link hits base_link");
  Eigen::VectorXd outside = home;
  outside[1] = 2.0;
  const MotionPlanResult bad_goal = plan_joint_motion(pa10, home, outside, {});
  EXPECT_EQ(bad_goal.status, MotionPlanStatus::InvalidGoal);
  EXPECT_NE(bad_goal.reason.find("joint 'shoulder_pitch' = 2 outside"), std::string::npos) << bad_goal.reason;
  const MotionPlanResult rejected = plan_joint_motion(pa10, home, home, [](const Eigen::VectorXd&) { return false; });
  EXPECT_EQ(rejected.status, MotionPlanStatus::InvalidStart);
  EXPECT_EQ(rejected.reason, "start: rejected by the environment check");

  // The goal sits in a closed shell of invalid configurations.
  Eigen::VectorXd goal = home;
  goal[0] = 1.5;
  const EnvironmentCheck shell = [&](const Eigen::VectorXd& q) {
    const double d = (q - goal).cwiseAbs().maxCoeff();
    return d < 0.05 || d > 0.2;
  };
  MotionPlanOptions options;
  options.time_budget = 0.3;
  const MotionPlanResult timeout = plan_joint_motion(pa10, home, goal, shell, options);
  EXPECT_EQ(timeout.status, MotionPlanStatus::Timeout);
  EXPECT_NE(timeout.reason.find("time budget of 0.3 s"), std::string::npos) << timeout.reason;
  EXPECT_GE(timeout.planning_seconds, 0.3);
  EXPECT_LT(timeout.planning_seconds, 1.5);
  EXPECT_TRUE(timeout.waypoints.empty());
}

TEST(MotionPlanner, SameSeedSamePathAcrossThreads) {
  const RobotModel pa10 = builtin_robot("pa10");
  const RobotModel panda = builtin_robot("panda");
  Eigen::VectorXd start = builtin_robot_home("pa10");
  Eigen::VectorXd goal = start;
  start[0] = -1.0;
  goal[0] = 1.0;
  const EnvironmentCheck outside_box = [](const Eigen::VectorXd& q) { return !in_box(q); };
  MotionPlanOptions options;
  options.seed = 42;
  const MotionPlanResult first = plan_joint_motion(pa10, start, goal, outside_box, options);
  ASSERT_TRUE(first.solved()) << first.reason;
  // Again, while another thread plans for the Panda with another seed.
  Eigen::VectorXd panda_goal = builtin_robot_home("panda");
  panda_goal[0] = 1.2;
  MotionPlanResult panda_result;
  std::thread other([&] {
    MotionPlanOptions other_options;
    other_options.seed = 7;
    panda_result = plan_joint_motion(panda, builtin_robot_home("panda"), panda_goal,
                                     [](const Eigen::VectorXd& q) { return !(std::abs(q[0] - 0.6) < 0.2 && q[1] < 0.3); },
                                     other_options);
  });
  const MotionPlanResult second = plan_joint_motion(pa10, start, goal, outside_box, options);
  other.join();
  ASSERT_TRUE(second.solved());
  ASSERT_EQ(first.waypoints.size(), second.waypoints.size());
  for (std::size_t k = 0; k < first.waypoints.size(); ++k) EXPECT_EQ(first.waypoints[k], second.waypoints[k]);
  EXPECT_EQ(first.tree_states, second.tree_states);
  EXPECT_TRUE(panda_result.solved()) << panda_result.reason;

  options.seed = 43;
  const MotionPlanResult third = plan_joint_motion(pa10, start, goal, outside_box, options);
  ASSERT_TRUE(third.solved()) << third.reason;
  EXPECT_FALSE(third.waypoints.size() == first.waypoints.size() && third.waypoints[1] == first.waypoints[1]);
}

TEST(MotionPlanner, FreeSpaceAndBadInput) {
  const RobotModel pa10_7 = builtin_robot("pa10-7");
  const Eigen::VectorXd home = builtin_robot_home("pa10-7");
  Eigen::VectorXd goal = home;
  goal[0] = 0.5;
  goal[2] = -0.4;
  const MotionPlanResult free = plan_joint_motion(pa10_7, home, goal, {});
  ASSERT_TRUE(free.solved());
  EXPECT_EQ(free.waypoints.size(), 2u);  // the straight segment is valid
  EXPECT_THROW((void)plan_joint_motion(pa10_7, Eigen::VectorXd::Zero(6), goal, {}), InputError);
  MotionPlanOptions options;
  options.time_budget = 0;
  EXPECT_THROW((void)plan_joint_motion(pa10_7, home, goal, {}, options), InputError);
  options = {};
  options.seed = 0;
  EXPECT_THROW((void)plan_joint_motion(pa10_7, home, goal, {}, options), InputError);
  EXPECT_THROW((void)check_joint_path(pa10_7, {home, goal}, {}, 0.0), InputError);
}

TEST(MotionPlanner, ContinuousJointsAreWrapped) {
  // A planar 2-joint arm whose first joint is continuous: start at 3 rad and
  // goal at -3 rad (beyond [-pi, pi] once 2 pi is added) are wrapped first.
  const std::string urdf = R"(<robot name="spin">
  <link name="base"/>
  <joint name="spin" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <link name="l1"/>
  <joint name="lift" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="l2"/>
</robot>)";
  const RobotModel spin = parse_robot_urdf(urdf, "spin.urdf", test::fast_load());
  const MotionPlanResult result = plan_joint_motion(spin, Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d(-3.0 + 2 * pi, 0.5), {});
  ASSERT_TRUE(result.solved()) << result.reason;
  EXPECT_NEAR(result.waypoints.back()[0], -3.0, 1e-12);
  for (const Eigen::VectorXd& q : result.waypoints) EXPECT_LE(std::abs(q[0]), pi);
}

}  // namespace
}  // namespace inertigrasp::robot

namespace inertigrasp::robot {
namespace {

// A slab of invalid configurations thinner than the resolution: the
// planner's steps straddle it most of the time, and a shortened path's
// pieces, stepped afresh, sometimes land in it. Those paths must fall back
// to RRTConnect's own, and whatever is returned passes the re-check.
TEST(MotionPlanner, ShortenedPathsThatFailTheRecheckAreDropped) {
  const RobotModel pa10 = builtin_robot("pa10");
  Eigen::VectorXd start = builtin_robot_home("pa10");
  Eigen::VectorXd goal = start;
  start[0] = -1.0;
  goal[0] = 1.0;
  // The box forces a detour, the slab lies across every detour.
  const EnvironmentCheck slab = [](const Eigen::VectorXd& q) { return !in_box(q) && std::abs(q[0] - 1e-3) > 2e-4; };
  int reverted = 0, solved = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    MotionPlanOptions options;
    options.seed = seed;
    const MotionPlanResult result = plan_joint_motion(pa10, start, goal, slab, options);
    if (!result.solved()) continue;
    ++solved;
    reverted += !result.simplification_reverted.empty();
    EXPECT_TRUE(check_joint_path(pa10, result.waypoints, slab, options.resolution).valid) << seed;
  }
  std::printf("slab: %d of 60 solved, %d shortened paths dropped\n", solved, reverted);
  EXPECT_GT(solved, 50);
  EXPECT_GE(reverted, 1);  // seeds 1..60 are fixed, so is this count
}

}  // namespace
}  // namespace inertigrasp::robot
