// Private to planner: the robot filters of a plan (robot_setup.hpp), run on
// the grasps the gripper's own filters accepted.
#pragma once

#include <inertigrasp/planner/collision.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/planner/robot_setup.hpp>
#include <inertigrasp/robot/inverse_kinematics.hpp>

#include <memory>
#include <optional>
#include <string>

namespace inertigrasp::planner::detail {

/// What the robot filters decided about one grasp.
struct RobotVerdict {
  CandidateStage stage = CandidateStage::Accepted;  ///< Ik, ArmCollision, Path, or Accepted
  std::string reason;                               ///< empty when accepted
  std::optional<RobotPlan> plan;                    ///< set when accepted
  double seconds = 0.0;
};

class RobotFilter {
 public:
  /// Checks the setup (InputError for a bad base pose, home configuration,
  /// IK solver id or options, and for a home configuration that collides).
  RobotFilter(const RobotSetup& setup, const GripperDescription& gripper, const CollisionWorld& world,
              const CollisionOptions& collision);

  /// Candidate k's grasp through IK, arm collision and the path; the path
  /// planner's seed is derived from k, so the verdict does not depend on
  /// the order or the thread the grasps are checked in.
  [[nodiscard]] RobotVerdict check(const Grasp& grasp, std::uint64_t k) const;

 private:
  [[nodiscard]] bool arm_free(const Eigen::VectorXd& q, const Grasp& grasp, bool gripper_may_touch_object,
                              std::string* why) const;

  const RobotSetup& setup_;
  const GripperDescription& gripper_;
  const CollisionWorld& world_;
  CollisionOptions collision_;
  Eigen::Isometry3d X_flange_G_;
  Eigen::Isometry3d X_G_flange_;
  std::unique_ptr<robot::IkSolver> solver_;
};

}  // namespace inertigrasp::planner::detail
