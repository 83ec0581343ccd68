#include "ik_common.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace inertigrasp::robot {

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::Solved: return "solved";
    case IkStatus::Unreachable: return "unreachable";
    case IkStatus::NotFound: return "not-found";
  }
  return "?";
}

void validate(const IkOptions& options, const RobotModel& model) {
  const auto refuse = [](const std::string& field, double value, const std::string& accepted) {
    std::ostringstream message;
    message << "IK options: " << field << " = " << value << " (" << accepted << ")";
    throw InputError(message.str());
  };
  if (options.seed) model.validate_configuration(*options.seed, "IK options: seed");
  if (options.max_solutions < 1) refuse("max_solutions", options.max_solutions, "must be >= 1");
  if (options.max_attempts < 1) refuse("max_attempts", options.max_attempts, "must be >= 1");
  if (options.max_iterations < 1) refuse("max_iterations", options.max_iterations, "must be >= 1");
  if (!std::isfinite(options.min_separation) || options.min_separation < 0.0)
    refuse("min_separation", options.min_separation, "must be finite and >= 0");
  if (!std::isfinite(options.position_tolerance) || !(options.position_tolerance > 0.0))
    refuse("position_tolerance", options.position_tolerance, "must be finite and > 0");
  if (!std::isfinite(options.orientation_tolerance) || !(options.orientation_tolerance > 0.0))
    refuse("orientation_tolerance", options.orientation_tolerance, "must be finite and > 0");
}

namespace detail {

void validate_ik_request(const RobotModel& model, const Eigen::Isometry3d& X_BT, const IkOptions& options) {
  validate_rigid_pose(X_BT, "IK target");
  validate(options, model);
}

std::optional<std::string> beyond_reach(const RobotModel& model, const Eigen::Isometry3d& X_BT) {
  const Eigen::Vector3d first_axis_point = model.impl().chain.steps.front().fixed.translation();
  const double distance = (X_BT.translation() - first_axis_point).norm();
  if (distance <= model.reach() * (1.0 + 1e-12)) return std::nullopt;
  std::ostringstream reason;
  reason << "the target is " << distance << " m from the first joint, beyond the arm's reach of " << model.reach() << " m";
  return reason.str();
}

Eigen::Matrix<double, 6, 1> pose_residual(const Eigen::Isometry3d& target, const Eigen::Isometry3d& X) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - X.translation();
  Eigen::Quaterniond q(target.linear() * X.linear().transpose());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  // 2 atan2(s, w) / s -> 2 as s -> 0 (the small-angle limit).
  const double scale = s > 1e-12 ? 2.0 * std::atan2(s, q.w()) / s : 2.0;
  e.tail<3>() = scale * q.vec();
  return e;
}

DescentResult lm_descent(const RobotModel& model, const Eigen::Isometry3d& target, Eigen::VectorXd& q, int max_iterations,
                         double tolerance, bool clamp_to_limits) {
  const RobotModelImpl& impl = model.impl();
  const Chain& chain = impl.chain;
  const int n = chain.dof();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n), J_trial(6, n);
  Eigen::Isometry3d X, X_trial;
  Eigen::VectorXd trial(n);
  chain.tool_and_jacobian(q.data(), X, J);
  Eigen::Matrix<double, 6, 1> e = pose_residual(target, X);
  double error = e.squaredNorm();
  double scale = 1.0;
  DescentResult result;
  const auto converged = [&](const Eigen::Matrix<double, 6, 1>& r) {
    return r.head<3>().norm() < tolerance && r.tail<3>().norm() < tolerance;
  };
  if (converged(e)) return {true, 0};
  for (int it = 0; it < max_iterations; ++it) {
    ++result.iterations;
    Eigen::Matrix<double, 6, 6> A = J * J.transpose();
    A.diagonal().array() += scale * (error + 1e-9);
    const Eigen::Matrix<double, 6, 1> y = A.llt().solve(e);
    trial = q + J.transpose() * y;
    if (clamp_to_limits)
      for (int i = 0; i < n; ++i)
        if (!impl.continuous[static_cast<std::size_t>(i)]) trial[i] = std::clamp(trial[i], impl.lower[i], impl.upper[i]);
    chain.tool_and_jacobian(trial.data(), X_trial, J_trial);
    const Eigen::Matrix<double, 6, 1> e_trial = pose_residual(target, X_trial);
    const double error_trial = e_trial.squaredNorm();
    if (error_trial < error) {
      q.swap(trial);
      J.swap(J_trial);
      e = e_trial;
      error = error_trial;
      scale = std::max(scale * 0.1, 1e-3);
      if (converged(e)) {
        result.converged = true;
        return result;
      }
    } else {
      scale *= 10.0;
      if (scale > 1e8) break;  // a local minimum (or a limit) holds it: give up this start
    }
  }
  return result;
}

void shift_into_limits(const RobotModel& model, Eigen::VectorXd& q) {
  constexpr double turn = 2.0 * std::numbers::pi;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints()[static_cast<std::size_t>(model.chain_joints()[static_cast<std::size_t>(i)])];
    if (joint.type != JointType::Revolute) continue;
    if (q[i] > joint.upper) q[i] -= turn * std::ceil((q[i] - joint.upper) / turn);
    if (q[i] < joint.lower) q[i] += turn * std::ceil((joint.lower - q[i]) / turn);
  }
}

void clamp_into_limits(const RobotModel& model, Eigen::VectorXd& q) {
  for (int i = 0; i < model.dof(); ++i)
    if (!model.continuous()[static_cast<std::size_t>(i)])
      q[i] = std::clamp(q[i], model.lower_limits()[i], model.upper_limits()[i]);
}

void wrap_continuous(const RobotModel& model, Eigen::VectorXd& q) {
  for (int i = 0; i < model.dof(); ++i)
    if (model.continuous()[static_cast<std::size_t>(i)]) {
      q[i] = std::remainder(q[i], 2.0 * std::numbers::pi);
      if (q[i] <= -std::numbers::pi) q[i] += 2.0 * std::numbers::pi;
    }
}

SolutionCollector::SolutionCollector(const RobotModel& model, const Eigen::Isometry3d& X_BT, const IkOptions& options)
    : model_(model), X_BT_(X_BT), options_(options), data_(model) {}

bool SolutionCollector::offer(Eigen::VectorXd q) {
  if (!q.allFinite()) {
    ++inaccurate_;
    return false;
  }
  wrap_continuous(model_, q);
  for (int i = 0; i < model_.dof(); ++i) {
    const double lo = model_.lower_limits()[i];
    const double hi = model_.upper_limits()[i];
    if (q[i] < lo && q[i] > lo - 1e-9) q[i] = lo;
    if (q[i] > hi && q[i] < hi + 1e-9) q[i] = hi;
  }
  if (!model_.within_limits(q)) {
    ++out_of_limits_;
    return false;
  }
  forward_kinematics(model_, q, data_);
  const PoseError error = pose_error(data_.X_BL[static_cast<std::size_t>(model_.tool_link())], X_BT_);
  if (!(error.position < options_.position_tolerance) || !(error.orientation < options_.orientation_tolerance)) {
    ++inaccurate_;
    return false;
  }
  for (const IkSolution& kept : solutions_)
    if ((kept.q - q).cwiseAbs().maxCoeff() < options_.min_separation) return false;
  solutions_.push_back({std::move(q), error.position, error.orientation});
  return true;
}

bool SolutionCollector::full() const { return static_cast<int>(solutions_.size()) >= options_.max_solutions; }

IkResult SolutionCollector::finish(IkStatus status, std::string reason, int attempts, int iterations) {
  IkResult result;
  result.attempts = attempts;
  result.iterations = iterations;
  if (options_.seed) {
    const Eigen::VectorXd& seed = *options_.seed;
    std::stable_sort(solutions_.begin(), solutions_.end(), [&](const IkSolution& a, const IkSolution& b) {
      return (a.q - seed).cwiseAbs().maxCoeff() < (b.q - seed).cwiseAbs().maxCoeff();
    });
  }
  if (static_cast<int>(solutions_.size()) > options_.max_solutions)
    solutions_.resize(static_cast<std::size_t>(options_.max_solutions));
  result.solutions = std::move(solutions_);
  if (!result.solutions.empty()) {
    result.status = IkStatus::Solved;
  } else {
    result.status = status;
    result.reason = std::move(reason);
  }
  return result;
}

}  // namespace detail
}  // namespace inertigrasp::robot
