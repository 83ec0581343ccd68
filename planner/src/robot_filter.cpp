// The robot filters (robot_filter.hpp, robot_setup.hpp).
#include "robot_filter.hpp"

#include "candidate_evaluator.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/gripper_body.hpp>
#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/configuration_check.hpp>
#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/motion_planner.hpp>
#include <inertigrasp/robot/straight_line.hpp>

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

namespace inertigrasp::planner {

Eigen::Isometry3d default_gripper_mount(const GripperDescription& gripper) {
  Eigen::Isometry3d X_FG = Eigen::Isometry3d::Identity();
  X_FG.translation() = Eigen::Vector3d(0.0, 0.0, gripper.finger_length + gripper.palm_size.z());
  X_FG.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return X_FG;
}

namespace detail {
namespace {

using Clock = std::chrono::steady_clock;

/// The grasp moved rigidly so that its frame is X_OG_new (the gripper
/// carried along the approach).
Grasp moved(const Grasp& grasp, const Eigen::Isometry3d& X_OG_new) {
  Grasp g = grasp;
  const Eigen::Isometry3d X = X_OG_new * grasp.X_OG.inverse(Eigen::Isometry);
  g.X_OG = X_OG_new;
  for (Eigen::Vector3d& c : g.fingertip_centers) c = X * c;
  return g;
}

/// The seed of the path planner for candidate k: any positive 32-bit value
/// that depends only on the setup's seed and k.
std::uint32_t path_seed(std::uint32_t base, std::uint64_t k) {
  std::uint64_t h = (std::uint64_t{base} << 32) ^ (k * 0x9E3779B97F4A7C15ull);
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  const auto seed = static_cast<std::uint32_t>(h);
  return seed == 0 ? 1u : seed;
}

}  // namespace

RobotFilter::RobotFilter(const RobotSetup& setup, const GripperDescription& gripper, const CollisionWorld& world,
                         const CollisionOptions& collision)
    : setup_(setup),
      gripper_(gripper),
      world_(world),
      collision_(collision),
      X_flange_G_(setup.X_flange_G.value_or(default_gripper_mount(gripper))),
      X_G_flange_(X_flange_G_.inverse(Eigen::Isometry)),
      solver_(robot::make_ik_solver(setup.model, setup.ik_solver)) {
  robot::validate_rigid_pose(setup.X_OB, "robot base pose X_OB");
  robot::validate_rigid_pose(X_flange_G_, "robot gripper mount X_flange_G");
  setup.model.validate_configuration(setup.home, "robot home configuration");
  if (!std::isfinite(setup.pregrasp_distance) || setup.pregrasp_distance < 0.0)
    throw InputError("robot pre-grasp distance = " + std::to_string(setup.pregrasp_distance) +
                     " (accepted: a finite length >= 0)");
  robot::validate(setup.execution.approach);
  robot::validate(setup.execution.transfer);
  collision_.first_hit_only = true;
  // The home posture must be usable: every path starts there.
  const robot::EnvironmentCheck home_free = [this](const Eigen::VectorXd& q) {
    return world_.check_arm(setup_.model, robot::posed_collision_shapes(setup_.model, q), setup_.X_OB) ==
           std::nullopt;
  };
  robot::KinematicsData data(setup.model);
  const robot::ConfigurationStatus home = robot::check_configuration(setup.model, setup.home, home_free, data);
  if (home == robot::ConfigurationStatus::EnvironmentCollision) {
    const auto hit = world_.check_arm(setup.model, robot::posed_collision_shapes(setup.model, setup.home), setup.X_OB);
    throw InputError("robot home configuration is not usable: the arm's " +
                     hit->describe(setup.model, world.environment()) + " (move --robot-base or choose --home)");
  }
  if (home != robot::ConfigurationStatus::Valid)
    throw InputError("robot home configuration is not usable: " +
                     robot::describe_configuration(setup.model, setup.home, home_free));
}

bool RobotFilter::arm_free(const Eigen::VectorXd& q, const Grasp& grasp, bool gripper_may_touch_object,
                           std::string* why) const {
  if (const auto hit = world_.check_arm(setup_.model, robot::posed_collision_shapes(setup_.model, q), setup_.X_OB)) {
    if (why) *why = "arm " + hit->describe(setup_.model, world_.environment());
    return false;
  }
  // The gripper travels with the flange: X_OG = X_OB * X_BF(q) * X_FG.
  const Eigen::Isometry3d X_OG = setup_.X_OB * robot::tool_pose(setup_.model, q) * X_flange_G_;
  CollisionOptions options = collision_;
  options.include_object = !gripper_may_touch_object;
  const CollisionResult body = world_.check(gripper_body(gripper_, moved(grasp, X_OG)), options);
  if (!body.collision_free()) {
    if (why) *why = "gripper " + body.describe(world_.environment());
    return false;
  }
  return true;
}

RobotVerdict RobotFilter::check(const Grasp& grasp, std::uint64_t k) const {
  const auto start = Clock::now();
  RobotVerdict verdict;
  const auto finish = [&](CandidateStage stage, std::string reason) {
    verdict.stage = stage;
    verdict.reason = std::move(reason);
    verdict.seconds = seconds_since(start);
    return verdict;
  };
  const robot::RobotModel& model = setup_.model;
  const Eigen::Isometry3d X_BO = setup_.X_OB.inverse(Eigen::Isometry);
  const Eigen::Isometry3d X_BF_grasp = X_BO * grasp.X_OG * X_G_flange_;
  Eigen::Isometry3d X_OG_pregrasp = grasp.X_OG;
  X_OG_pregrasp.translation() += setup_.pregrasp_distance * grasp.X_OG.linear().col(2);
  const Eigen::Isometry3d X_BF_pregrasp = X_BO * X_OG_pregrasp * X_G_flange_;

  // 1. ik: the pre-grasp's configurations, nearest the home first.
  robot::IkOptions ik = setup_.execution.ik;
  if (!ik.seed) ik.seed = setup_.home;
  const robot::IkResult pregrasp = solver_->solve(X_BF_pregrasp, ik);
  if (!pregrasp.solved()) return finish(CandidateStage::Ik, "no IK solution for the pre-grasp: " + pregrasp.reason);

  // Along the approach the gripper may touch the object (it ends touching
  // it); the arm may not. On the transfer neither may.
  const robot::EnvironmentCheck approach_free = [&](const Eigen::VectorXd& q) {
    return arm_free(q, grasp, /*gripper_may_touch_object=*/true, nullptr);
  };
  const robot::EnvironmentCheck transfer_free = [&](const Eigen::VectorXd& q) {
    return arm_free(q, grasp, /*gripper_may_touch_object=*/false, nullptr);
  };

  // 2-3. for each pre-grasp posture: its own collisions, the straight
  // approach, then the path from home. The first that passes all wins; the
  // verdict of a failure is the furthest stage any posture reached.
  CandidateStage furthest = CandidateStage::Ik;
  std::string first_reason;
  robot::KinematicsData data(model);
  robot::MotionPlanOptions transfer_options = setup_.execution.transfer;
  transfer_options.seed = path_seed(transfer_options.seed, k);
  for (const robot::IkSolution& solution : pregrasp.solutions) {
    const auto fail = [&](CandidateStage stage, std::string why) {
      if (first_reason.empty() || stage > furthest) first_reason = std::move(why);
      furthest = std::max(furthest, stage);
    };
    const robot::ConfigurationStatus status = robot::check_configuration(model, solution.q, transfer_free, data);
    if (status != robot::ConfigurationStatus::Valid) {
      std::string why;
      if (status == robot::ConfigurationStatus::EnvironmentCollision) (void)arm_free(solution.q, grasp, false, &why);
      else why = robot::describe_configuration(model, solution.q, transfer_free);
      fail(CandidateStage::ArmCollision, "pre-grasp posture: " + why);
      continue;
    }
    const robot::StraightLineResult approach =
        robot::plan_straight_line(model, solution.q, X_BF_pregrasp, X_BF_grasp, approach_free, setup_.execution.approach);
    if (!approach.solved()) {
      // A collision on the line is the arm's; no joint path along it is IK's.
      const bool collision = approach.status == robot::StraightLineStatus::Invalid;
      fail(collision ? CandidateStage::ArmCollision : CandidateStage::Ik,
           std::string("approach (") + robot::to_string(approach.status) + "): " + approach.reason);
      continue;
    }
    const robot::MotionPlanResult transfer =
        robot::plan_joint_motion(model, setup_.home, solution.q, transfer_free, transfer_options);
    if (!transfer.solved()) {
      fail(CandidateStage::Path, std::string("path from home (") + robot::to_string(transfer.status) +
                                     "): " + transfer.reason);
      continue;
    }
    RobotPlan plan;
    plan.robot = model.name();
    for (const int j : model.chain_joints()) plan.joint_names.push_back(model.joints()[static_cast<std::size_t>(j)].name);
    plan.q_home = setup_.home;
    plan.q_pregrasp = solution.q;
    plan.q_grasp = approach.waypoints.back();
    plan.path = transfer.waypoints;
    plan.approach = approach.waypoints;
    plan.X_OB = setup_.X_OB;
    plan.X_flange_G = X_flange_G_;
    const std::vector<Eigen::Isometry3d> X_BL = robot::link_poses(model, plan.q_grasp);
    for (std::size_t l = 0; l < X_BL.size(); ++l) {
      plan.link_names.push_back(model.links()[l].name);
      plan.X_OL_grasp.push_back(setup_.X_OB * X_BL[l]);
    }
    verdict.plan = std::move(plan);
    return finish(CandidateStage::Accepted, {});
  }
  std::ostringstream reason;
  reason << first_reason << " (" << pregrasp.solutions.size() << " pre-grasp postures tried)";
  return finish(furthest, reason.str());
}

}  // namespace detail
}  // namespace inertigrasp::planner
