// Forward kinematics against closed forms written independently of the
// URDF files: the modified-DH (Craig) products of the three built-in arms
// (docs/robot.md derives the PA10 tables; the Panda's is Franka's), the
// Panda's published check poses, KDL's FK of the same URDF read by
// kdl_parser, and the Jacobian against finite differences.
#include "robot_test_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/kinematics.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace inertigrasp::robot {
namespace {

constexpr double pi = std::numbers::pi;

struct DhRow {
  double alpha;   // alpha_{i-1}
  double a;       // a_{i-1}
  double d;       // d_i
  double offset;  // theta_i = q_i + offset
};

// RotX(alpha) TransX(a) RotZ(theta) TransZ(d), one row per joint, then the
// fixed flange row (theta = offset).
Eigen::Isometry3d dh_product(const std::vector<DhRow>& rows, const Eigen::VectorXd& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DhRow& r = rows[i];
    const double theta = (i < static_cast<std::size_t>(q.size()) ? q[static_cast<Eigen::Index>(i)] : 0.0) + r.offset;
    X = X * Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX()) * Eigen::Translation3d(r.a, 0, 0) *
        Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, r.d);
  }
  return X;
}

// PA10 6-axis, zero upright (docs/robot.md): the DH frames' x axes sit
// along the upper arm, hence the -pi/2 and +pi/2 offsets of joints 2 and 3.
const std::vector<DhRow> kPa10 = {
    {0, 0, 0.317, 0}, {-pi / 2, 0, 0, -pi / 2}, {0, 0.45, 0, pi / 2}, {pi / 2, 0, 0.48, 0},
    {-pi / 2, 0, 0, 0}, {pi / 2, 0, 0, 0}, {0, 0, 0.07, 0}};
// PA10-7C layout: d1 0.317, d3 0.45, d5 0.48, d7 0.07, alternating twists.
const std::vector<DhRow> kPa10_7 = {{0, 0, 0.317, 0},     {-pi / 2, 0, 0, 0}, {pi / 2, 0, 0.45, 0},
                                    {-pi / 2, 0, 0, 0},   {pi / 2, 0, 0.48, 0}, {-pi / 2, 0, 0, 0},
                                    {pi / 2, 0, 0, 0},    {0, 0, 0.07, 0}};
// Franka's table.
const std::vector<DhRow> kPanda = {{0, 0, 0.333, 0},          {-pi / 2, 0, 0, 0},     {pi / 2, 0, 0.316, 0},
                                   {pi / 2, 0.0825, 0, 0},    {-pi / 2, -0.0825, 0.384, 0},
                                   {pi / 2, 0, 0, 0},         {pi / 2, 0.088, 0, 0},  {0, 0, 0.107, 0}};

const std::vector<DhRow>& table(const std::string& name) {
  if (name == "pa10") return kPa10;
  if (name == "pa10-7") return kPa10_7;
  return kPanda;
}

TEST(ForwardKinematics, MatchesModifiedDhProducts) {
  for (const std::string& name : builtin_robot_names()) {
    const RobotModel model = builtin_robot(name);
    std::mt19937_64 random(7);
    KinematicsData data(model);
    for (int s = 0; s < 500; ++s) {
      const Eigen::VectorXd q = test::random_configuration(model, random);
      const Eigen::Isometry3d expected = dh_product(table(name), q);
      const Eigen::Isometry3d X_BT = tool_pose(model, q);
      forward_kinematics(model, q, data);
      EXPECT_LT((X_BT.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12) << name << " sample " << s;
      EXPECT_LT((data.X_BL[static_cast<std::size_t>(model.tool_link())].matrix() - expected.matrix()).cwiseAbs().maxCoeff(),
                1e-12)
          << name << " sample " << s;
    }
  }
}

TEST(ForwardKinematics, PandaCheckPoses) {
  const RobotModel panda = builtin_robot("panda");
  // q = 0 is outside joint 4's limits, but kinematics does not judge limits.
  const Eigen::Isometry3d zero = tool_pose(panda, Eigen::VectorXd::Zero(7));
  EXPECT_LT((zero.translation() - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-12);
  EXPECT_LT((zero.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);  // pointing down
  const Eigen::Isometry3d ready = tool_pose(panda, builtin_robot_home("panda"));
  // Franka quotes "about (0.307, 0, 0.590)"; the exact product is
  // (0.30689, 0, 0.59028).
  EXPECT_LT((ready.translation() - Eigen::Vector3d(0.307, 0, 0.590)).norm(), 5e-4) << ready.translation().transpose();
  EXPECT_LT((ready.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
}

TEST(ForwardKinematics, Pa10HandChecks) {
  const RobotModel pa10 = builtin_robot("pa10");
  // Upright: the flange 0.317 + 0.45 + 0.48 + 0.07 above the base.
  EXPECT_LT((tool_pose(pa10, Eigen::VectorXd::Zero(6)).translation() - Eigen::Vector3d(0, 0, 1.317)).norm(), 1e-12);
  // Home: forearm horizontal along +x at the elbow's height, flange pointing down.
  const Eigen::Isometry3d home = tool_pose(pa10, builtin_robot_home("pa10"));
  EXPECT_LT((home.translation() - Eigen::Vector3d(0.48, 0, 0.767 - 0.07)).norm(), 1e-12);
  EXPECT_LT((home.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  // Shoulder yaw by pi/2 turns the home flange onto +y.
  Eigen::VectorXd q = builtin_robot_home("pa10");
  q[0] = pi / 2;
  EXPECT_LT((tool_pose(pa10, q).translation() - Eigen::Vector3d(0, 0.48, 0.697)).norm(), 1e-12);
}

// KDL's own reading of the same URDF text, through kdl_parser.
void expect_matches_kdl(const RobotModel& model, const std::string& urdf, const std::string& base, const std::string& tool) {
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromString(urdf, tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain(base, tool, chain));
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model.dof());
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937_64 random(11);
  for (int s = 0; s < 200; ++s) {
    const Eigen::VectorXd q = test::random_configuration(model, random);
    KDL::JntArray joints(chain.getNrOfJoints());
    for (int i = 0; i < model.dof(); ++i) joints(static_cast<unsigned>(i)) = q[i];
    KDL::Frame frame;
    ASSERT_GE(fk.JntToCart(joints, frame), 0);
    const Eigen::Isometry3d X_BT = tool_pose(model, q);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(X_BT.translation()[r], frame.p(r), 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(X_BT.linear()(r, c), frame.M(r, c), 1e-12);
    }
  }
}

TEST(ForwardKinematics, MatchesKdlOnBuiltins) {
  for (const std::string& name : builtin_robot_names())
    expect_matches_kdl(builtin_robot(name), std::string(builtin_robot_urdf(name)),
                       name == "panda" ? "link0" : "base_link", "flange");
}

TEST(ForwardKinematics, MatchesKdlWithPrismaticContinuousAndTiltedFrames) {
  const std::string urdf = test::mixed_joint_urdf();
  const RobotModel model = parse_robot_urdf(urdf, "mixed.urdf", test::fast_load());
  EXPECT_EQ(model.dof(), 4);
  expect_matches_kdl(model, urdf, "base", "tip");
}

TEST(ForwardKinematics, JacobianMatchesFiniteDifferences) {
  for (const std::string& name : builtin_robot_names()) {
    const RobotModel model = builtin_robot(name);
    std::mt19937_64 random(3);
    for (int s = 0; s < 20; ++s) {
      const Eigen::VectorXd q = test::random_configuration(model, random);
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J = tool_jacobian(model, q);
      const Eigen::Isometry3d X = tool_pose(model, q);
      const double h = 1e-6;
      for (int i = 0; i < model.dof(); ++i) {
        Eigen::VectorXd qp = q;
        qp[i] += h;
        const Eigen::Isometry3d Xp = tool_pose(model, qp);
        const Eigen::Vector3d v = (Xp.translation() - X.translation()) / h;
        const Eigen::AngleAxisd w(Xp.linear() * X.linear().transpose());
        const Eigen::Vector3d omega = w.angle() * w.axis() / h;
        EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-5) << name;
        EXPECT_LT((J.block<3, 1>(3, i) - omega).norm(), 1e-5) << name;
      }
    }
  }
  const RobotModel mixed = parse_robot_urdf(test::mixed_joint_urdf(), "mixed.urdf", test::fast_load());
  const Eigen::Vector4d q(0.3, 0.05, -1.0, 2.0);
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J = tool_jacobian(mixed, q);
  for (int i = 0; i < 4; ++i) {
    Eigen::VectorXd qp = q;
    qp[i] += 1e-7;
    EXPECT_LT(((tool_pose(mixed, qp).translation() - tool_pose(mixed, q).translation()) / 1e-7 - J.block<3, 1>(0, i)).norm(),
              1e-5);
  }
}

TEST(ForwardKinematics, FrozenSideBranchAndLinkOrder) {
  const RobotModel model = parse_robot_urdf(test::branched_urdf(), "branched.urdf", test::fast_load("tip"));
  EXPECT_EQ(model.dof(), 2);
  // Parents before children.
  for (std::size_t i = 1; i < model.links().size(); ++i)
    EXPECT_LT(model.joints()[static_cast<std::size_t>(model.links()[i].parent_joint)].parent_link, static_cast<int>(i));
  const Joint& finger = model.joints()[static_cast<std::size_t>(*model.find_joint("finger_joint"))];
  EXPECT_EQ(finger.q_index, -1);
  EXPECT_DOUBLE_EQ(finger.frozen_value, 0.01);  // 0 clamped into [0.01, 0.04]
  const auto poses = link_poses(model, Eigen::Vector2d(0.4, -0.2));
  const auto finger_link = static_cast<std::size_t>(*model.find_link("finger"));
  const auto hand = static_cast<std::size_t>(*model.find_link("hand"));
  EXPECT_LT((poses[finger_link].translation() - poses[hand] * Eigen::Vector3d(0.01, 0, 0.05)).norm(), 1e-12);
}

TEST(ForwardKinematics, RefusesBadConfigurations) {
  const RobotModel pa10 = builtin_robot("pa10");
  EXPECT_THROW((void)tool_pose(pa10, Eigen::VectorXd::Zero(5)), InputError);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)tool_pose(pa10, q);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elbow_pitch"), std::string::npos) << e.what();
  }
}

TEST(PoseError, AnglesAndDistances) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d b = a;
  b.translate(Eigen::Vector3d(0.3, 0.4, 0));
  b.rotate(Eigen::AngleAxisd(3.0, Eigen::Vector3d(1, 2, 3).normalized()));
  const PoseError e = pose_error(a, b);
  EXPECT_NEAR(e.position, 0.5, 1e-15);
  EXPECT_NEAR(e.orientation, 3.0, 1e-14);
  b.linear() = Eigen::AngleAxisd(1e-9, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(pose_error(a, b).orientation, 1e-9, 1e-20);
}

}  // namespace
}  // namespace inertigrasp::robot
