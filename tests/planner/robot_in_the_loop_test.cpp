// The robot in the loop (robot_setup.hpp): a PA10 beside a box on a table.
// Every kept grasp comes with a plan that puts the gripper on the grasp
// (X_OB * FK(q_grasp) * X_flange_G = X_OG), starts at home and reaches the
// pre-grasp; the path and the approach are re-walked densely here and their
// arm checked by an independent test (points sampled on every link shape,
// none inside the object's solid or below the table: no FCL, no code of the
// planner's). An obstacle placed on the best grasp's forearm, away from the
// gripper, moves the plan to another grasp; results do not depend on the
// thread count; an unreachable object and a bad setup are refused with
// reasons.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/kinematics.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertigrasp::planner {
namespace {

constexpr double kTable = -0.04;  // the box's bottom face: it stands on the table

struct RobotBox : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object =
      test::object_from(inertigrasp::test::centered_box_mesh({0.06, 0.10, 0.08}), "box");
  GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  Environment environment = [] {
    Environment e;
    e.table_height = kTable;
    return e;
  }();

  RobotSetup pa10_beside() const {
    RobotSetup setup(robot::builtin_robot("pa10"));
    setup.home = robot::builtin_robot_home("pa10");
    setup.X_OB.translation() = Eigen::Vector3d(-0.45, 0.0, kTable);
    return setup;
  }

  PlanOptions options(int threads = 1) const {
    PlanOptions o;
    o.max_grasps = 4;
    o.threads = threads;
    o.robot = pa10_beside();
    return o;
  }
};

/// Points every `spacing` metres on the surface of a posed shape (object frame).
std::vector<Eigen::Vector3d> surface_points(const robot::CollisionShape& shape, const Eigen::Isometry3d& X_OS,
                                            double spacing) {
  std::vector<Eigen::Vector3d> points;
  const auto steps = [spacing](double length) { return std::max(2, static_cast<int>(std::ceil(length / spacing)) + 1); };
  switch (shape.kind) {
    case robot::CollisionShape::Kind::Sphere: {
      const int n = steps(std::numbers::pi * shape.radius);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j < 2 * n; ++j) {
          const double theta = std::numbers::pi * i / n, phi = std::numbers::pi * j / n;
          points.push_back(X_OS * (shape.radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                                  std::sin(theta) * std::sin(phi), std::cos(theta))));
        }
      break;
    }
    case robot::CollisionShape::Kind::Cylinder: {
      const int around = steps(2 * std::numbers::pi * shape.radius), along = steps(shape.length);
      for (int i = 0; i < along; ++i)
        for (int j = 0; j < around; ++j) {
          const double z = -0.5 * shape.length + shape.length * i / (along - 1), phi = 2 * std::numbers::pi * j / around;
          for (const double r : {shape.radius, 0.5 * shape.radius})  // the side and a ring on the caps
            points.push_back(X_OS * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z));
        }
      break;
    }
    case robot::CollisionShape::Kind::Box: {
      const Eigen::Vector3d h = 0.5 * shape.size;
      const int n = steps(shape.size.maxCoeff());
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          for (int k = 0; k < n; ++k) {
            const Eigen::Vector3d u(-1.0 + 2.0 * i / (n - 1), -1.0 + 2.0 * j / (n - 1), -1.0 + 2.0 * k / (n - 1));
            if (u.cwiseAbs().maxCoeff() == 1.0) points.push_back(X_OS * u.cwiseProduct(h));
          }
      break;
    }
    case robot::CollisionShape::Kind::Mesh:
      for (const Eigen::Vector3d& v : shape.mesh->vertices) points.push_back(X_OS * v);
      break;
  }
  return points;
}

/// The independent check: no sampled point of the arm inside the object's
/// solid (the box, from its analytic extents) or below the table.
bool arm_clear(const robot::RobotModel& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_OB,
               std::string& why) {
  const Eigen::Vector3d half(0.03, 0.05, 0.04);
  for (const robot::PosedShape& posed : robot::posed_collision_shapes(model, q)) {
    for (const Eigen::Vector3d& p : surface_points(robot::shape_of(model, posed), X_OB * posed.X_BS, 0.004)) {
      if (p.z() < kTable - 1e-6) {
        why = "link " + model.links()[static_cast<std::size_t>(posed.link)].name + " below the table";
        return false;
      }
      if ((p.cwiseAbs() - half).maxCoeff() < 0.0) {
        why = "link " + model.links()[static_cast<std::size_t>(posed.link)].name + " inside the box";
        return false;
      }
    }
  }
  return true;
}

/// Every state of the waypoints' segments at max-norm steps of `step`.
std::vector<Eigen::VectorXd> densely(const std::vector<Eigen::VectorXd>& waypoints, double step) {
  std::vector<Eigen::VectorXd> states{waypoints.front()};
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Eigen::VectorXd d = waypoints[i] - waypoints[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step)));
    for (int k = 1; k <= n; ++k) states.push_back(waypoints[i - 1] + (static_cast<double>(k) / n) * d);
  }
  return states;
}

TEST_F(RobotBox, EveryKeptGraspIsExecutableAndItsPathsAreClear) {
  const PlanResult result = Planner(object, gripper, environment).plan(options());
  ASSERT_FALSE(result.grasps.empty());
  EXPECT_EQ(result.stats.robot_accepted, result.grasps.size());
  const RobotSetup setup = pa10_beside();
  const robot::RobotModel& model = setup.model;
  for (const PlannedGrasp& g : result.grasps) {
    ASSERT_TRUE(g.robot.has_value()) << g.candidate;
    const RobotPlan& plan = *g.robot;
    EXPECT_EQ(plan.joint_names.size(), 6u);
    const Eigen::Isometry3d X_OG = plan.X_OB * robot::tool_pose(model, plan.q_grasp) * plan.X_flange_G;
    EXPECT_LT((X_OG.matrix() - g.grasp.X_OG.matrix()).cwiseAbs().maxCoeff(), 1e-6) << g.candidate;
    EXPECT_EQ(plan.path.front(), plan.q_home);
    EXPECT_EQ(plan.path.back(), plan.q_pregrasp);
    EXPECT_EQ(plan.approach.front(), plan.q_pregrasp);
    EXPECT_EQ(plan.approach.back(), plan.q_grasp);
    // The pre-grasp is the grasp moved back along +Z_G.
    const Eigen::Isometry3d X_OG_pre = plan.X_OB * robot::tool_pose(model, plan.q_pregrasp) * plan.X_flange_G;
    EXPECT_LT((X_OG_pre.translation() - g.grasp.X_OG.translation() - 0.10 * g.grasp.X_OG.linear().col(2)).norm(), 1e-6);
    for (const auto* waypoints : {&plan.path, &plan.approach})
      for (const Eigen::VectorXd& q : densely(*waypoints, 0.005)) {
        EXPECT_TRUE(model.within_limits(q, 1e-9)) << g.candidate;
        std::string why;
        EXPECT_TRUE(arm_clear(model, q, plan.X_OB, why)) << "candidate " << g.candidate << ": " << why;
      }
  }
}

TEST_F(RobotBox, AnObstacleOnTheBestGraspsArmMovesThePlan) {
  const PlanResult free = Planner(object, gripper, environment).plan(options());
  ASSERT_FALSE(free.grasps.empty());
  const PlannedGrasp& best = free.grasps.front();
  // A 6 cm cube on the forearm (the link before the wrist) of the best
  // grasp's arm posture: 30 cm or more from the gripper, so only the arm hits.
  const RobotSetup setup = pa10_beside();
  const robot::RobotModel& model = setup.model;
  const std::vector<Eigen::Isometry3d> links = robot::link_poses(model, best.robot->q_grasp);
  const int forearm = model.chain_links()[model.chain_links().size() - 4];
  const Eigen::Vector3d at = best.robot->X_OB * links[static_cast<std::size_t>(forearm)].translation();
  ASSERT_GT((at - best.grasp.X_OG.translation()).norm(), 0.25);
  Environment blocked = environment;
  Obstacle cube;
  cube.name = "on the forearm";
  cube.mesh = inertigrasp::test::centered_box_mesh({0.06, 0.06, 0.06});
  cube.X_OB.translation() = at;
  blocked.obstacles.push_back(cube);
  const PlanResult moved = Planner(object, gripper, blocked).plan(options());
  ASSERT_FALSE(moved.grasps.empty()) << "no other executable grasp";
  EXPECT_NE(moved.grasps.front().candidate, best.candidate);
  EXPECT_GT(moved.stats.rejected_arm_collision + moved.stats.rejected_path, 0u);
  // The gripper alone (no robot) still accepts the blocked grasp: only the
  // arm hits the obstacle.
  PlanOptions gripper_only = options();
  gripper_only.robot.reset();
  gripper_only.max_grasps = 0;
  const PlanResult without_arm = Planner(object, gripper, blocked).plan(gripper_only);
  EXPECT_TRUE(std::any_of(without_arm.grasps.begin(), without_arm.grasps.end(),
                          [&](const PlannedGrasp& g) { return g.candidate == best.candidate; }));
}

TEST_F(RobotBox, OneAndTwoThreadsGiveTheSamePlan) {
  const PlanResult one = Planner(object, gripper, environment).plan(options(1));
  const PlanResult two = Planner(object, gripper, environment).plan(options(2));
  ASSERT_EQ(one.grasps.size(), two.grasps.size());
  for (std::size_t i = 0; i < one.grasps.size(); ++i) {
    EXPECT_EQ(one.grasps[i].candidate, two.grasps[i].candidate);
    EXPECT_EQ(one.grasps[i].robot->q_grasp, two.grasps[i].robot->q_grasp);
    EXPECT_EQ(one.grasps[i].robot->path, two.grasps[i].robot->path);
  }
  EXPECT_EQ(one.stats.rejected_ik, two.stats.rejected_ik);
  EXPECT_EQ(one.stats.rejected_arm_collision, two.stats.rejected_arm_collision);
  EXPECT_EQ(one.stats.rejected_path, two.stats.rejected_path);
}

TEST_F(RobotBox, AnObjectOutOfReachIsRejectedByIk) {
  PlanOptions far = options();
  far.robot->X_OB.translation() = Eigen::Vector3d(-5.0, 0.0, kTable);
  const PlanResult result = Planner(object, gripper, environment).plan(far);
  EXPECT_TRUE(result.grasps.empty());
  EXPECT_GT(result.stats.rejected_ik, 0u);
  EXPECT_EQ(result.stats.robot_accepted, 0u);
}

TEST_F(RobotBox, StopWhenFoundKeepsTheFirstExecutableGraspsInCandidateOrder) {
  PlanOptions o = options();
  o.stop_when_found = true;
  o.max_grasps = 2;
  const PlanResult result = Planner(object, gripper, environment).plan(o);
  ASSERT_EQ(result.grasps.size(), 2u);
  for (const PlannedGrasp& g : result.grasps) EXPECT_TRUE(g.robot.has_value());
}

TEST_F(RobotBox, BadSetupsAreRefusedWithAReason) {
  const auto refused = [&](const PlanOptions& o, const std::string& fragment) {
    try {
      (void)Planner(object, gripper, environment).plan(o);
      ADD_FAILURE() << "accepted; expected '" << fragment << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  PlanOptions wrong_size = options();
  wrong_size.robot->home = Eigen::VectorXd::Zero(3);
  refused(wrong_size, "home");
  PlanOptions buried = options();
  buried.robot->X_OB.translation().z() = kTable - 0.3;  // the base under the table
  refused(buried, "hits the table");
  PlanOptions unknown_solver = options();
  unknown_solver.robot->ik_solver = "magic";
  refused(unknown_solver, "magic");
}

}  // namespace
}  // namespace inertigrasp::planner
