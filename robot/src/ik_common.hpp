// What every IK solver shares: input checks, the reach test, the
// Levenberg-Marquardt descent (the "lm" solver's core, also the polish of
// the analytic branches and the straight-line steps), and the collector
// that verifies each candidate by forward kinematics before it is kept.
#pragma once

#include "robot_model_impl.hpp"

#include <inertigrasp/robot/inverse_kinematics.hpp>
#include <inertigrasp/robot/kinematics.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace inertigrasp::robot::detail {

/// Throws InputError for a target that is not rigid or bad options.
void validate_ik_request(const RobotModel& model, const Eigen::Isometry3d& X_BT, const IkOptions& options);

/// The reason when the target's origin is farther from the first joint's
/// axis point than the arm can reach (RobotModel::reach).
[[nodiscard]] std::optional<std::string> beyond_reach(const RobotModel& model, const Eigen::Isometry3d& X_BT);

/// Pose error as the 6-vector the descent drives to zero: the position
/// difference and the rotation vector of R_target R^T, both in B.
[[nodiscard]] Eigen::Matrix<double, 6, 1> pose_residual(const Eigen::Isometry3d& target, const Eigen::Isometry3d& X);

struct DescentResult {
  bool converged = false;
  int iterations = 0;
};

/// Levenberg-Marquardt from q (updated in place): steps solve
/// (J J^T + lambda I) y = e, dq = J^T y with lambda = s (|e|^2 + 1e-9), s
/// raised tenfold on a step that does not lower |e| and lowered on one that
/// does; with clamp_to_limits every step is clamped into [lower, upper]
/// (continuous joints never are). Converged when |position error| and
/// |rotation error| are both below `tolerance`.
[[nodiscard]] DescentResult lm_descent(const RobotModel& model, const Eigen::Isometry3d& target, Eigen::VectorXd& q,
                                       int max_iterations, double tolerance = 1e-11, bool clamp_to_limits = true);

/// Revolute joints shifted by whole turns into their limits where that fits.
void shift_into_limits(const RobotModel& model, Eigen::VectorXd& q);

/// Every joint but the continuous ones clamped into its limits.
void clamp_into_limits(const RobotModel& model, Eigen::VectorXd& q);

/// Continuous joints wrapped into (-pi, pi].
void wrap_continuous(const RobotModel& model, Eigen::VectorXd& q);

/// Collects candidate configurations: wraps continuous joints, clamps
/// values within 1e-9 of a limit onto it, verifies the tool pose by the full
/// tree forward kinematics and the limits, and keeps it unless it is within
/// min_separation of one already kept.
class SolutionCollector {
 public:
  SolutionCollector(const RobotModel& model, const Eigen::Isometry3d& X_BT, const IkOptions& options);
  /// True when q was kept.
  bool offer(Eigen::VectorXd q);
  [[nodiscard]] bool full() const;
  [[nodiscard]] bool empty() const { return solutions_.empty(); }
  /// The candidates offered that failed the checks, and the smallest pose
  /// error among all offered (for reasons).
  [[nodiscard]] int rejected_out_of_limits() const { return out_of_limits_; }
  [[nodiscard]] int rejected_inaccurate() const { return inaccurate_; }
  /// Solutions sorted by distance to the seed when there is one; the status
  /// is Solved when any, else `status` with `reason`.
  [[nodiscard]] IkResult finish(IkStatus status, std::string reason, int attempts, int iterations);

 private:
  const RobotModel& model_;
  const Eigen::Isometry3d& X_BT_;
  const IkOptions& options_;
  KinematicsData data_;
  std::vector<IkSolution> solutions_;
  int out_of_limits_ = 0;
  int inaccurate_ = 0;
};

}  // namespace inertigrasp::robot::detail
