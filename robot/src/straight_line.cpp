#include "ik_common.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/straight_line.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace inertigrasp::robot {

const char* to_string(StraightLineStatus status) {
  switch (status) {
    case StraightLineStatus::Solved: return "solved";
    case StraightLineStatus::StartMismatch: return "start-mismatch";
    case StraightLineStatus::InvalidStart: return "invalid-start";
    case StraightLineStatus::IkFailed: return "ik-failed";
    case StraightLineStatus::Jump: return "jump";
    case StraightLineStatus::Deviation: return "deviation";
    case StraightLineStatus::Invalid: return "invalid";
  }
  return "?";
}

void validate(const StraightLineOptions& options) {
  const auto positive = [](double value, const char* field) {
    if (!std::isfinite(value) || !(value > 0.0)) {
      std::ostringstream message;
      message << "straight line options: " << field << " = " << value << " (finite and > 0)";
      throw InputError(message.str());
    }
  };
  positive(options.max_translation_step, "max_translation_step");
  positive(options.max_rotation_step, "max_rotation_step");
  positive(options.max_joint_step, "max_joint_step");
  positive(options.resolution, "resolution");
  positive(options.max_position_deviation, "max_position_deviation");
  positive(options.max_orientation_deviation, "max_orientation_deviation");
  positive(options.start_tolerance, "start_tolerance");
  if (options.max_iterations < 1)
    throw InputError("straight line options: max_iterations = " + std::to_string(options.max_iterations) + " (>= 1)");
}

namespace {

// The line's pose at parameter s in [0, 1]: position linear, rotation slerp.
struct Line {
  Eigen::Vector3d p0, p1;
  Eigen::Quaterniond r0, r1;
  [[nodiscard]] Eigen::Isometry3d at(double s) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = r0.slerp(s, r1).toRotationMatrix();
    X.translation() = (1.0 - s) * p0 + s * p1;
    return X;
  }
};

}  // namespace

StraightLineResult plan_straight_line(const RobotModel& model, const Eigen::VectorXd& q_start, const Eigen::Isometry3d& X_BT_start,
                                      const Eigen::Isometry3d& X_BT_end, const EnvironmentCheck& environment,
                                      const StraightLineOptions& options) {
  validate(options);
  validate_rigid_pose(X_BT_start, "straight line: start pose");
  validate_rigid_pose(X_BT_end, "straight line: end pose");
  model.validate_configuration(q_start, "straight line: q_start");

  StraightLineResult result;
  const auto fail = [&](StraightLineStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    return result;
  };
  const PoseError start_error = pose_error(tool_pose(model, q_start), X_BT_start);
  if (start_error.position > options.start_tolerance || start_error.orientation > options.start_tolerance) {
    std::ostringstream reason;
    reason << "q_start puts the tool " << start_error.position << " m and " << start_error.orientation
           << " rad from the start pose (tolerance " << options.start_tolerance << ")";
    return fail(StraightLineStatus::StartMismatch, reason.str());
  }
  KinematicsData data(model);
  if (check_configuration(model, q_start, environment, data) != ConfigurationStatus::Valid)
    return fail(StraightLineStatus::InvalidStart, "q_start: " + describe_configuration(model, q_start, environment));

  Line line{X_BT_start.translation(), X_BT_end.translation(), Eigen::Quaterniond(X_BT_start.linear()),
            Eigen::Quaterniond(X_BT_end.linear())};
  if (line.r0.dot(line.r1) < 0.0) line.r1.coeffs() = -line.r1.coeffs();  // the short way round
  const PoseError span = pose_error(X_BT_start, X_BT_end);
  // (10 cm in 5 mm steps is 20 steps, though 0.1 / 0.005 rounds above 20.)
  const auto count = [](double length, double step) { return static_cast<int>(std::ceil(length / step - 1e-9)); };
  const int steps = std::max({1, count(span.position, options.max_translation_step),
                              count(span.orientation, options.max_rotation_step)});

  // Step by step: IK from the previous waypoint, the jump test, then the
  // dense check of the joint-space segment and of the tool's distance from
  // the line along it; so every kept waypoint is checked.
  result.waypoints.push_back(q_start);
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    result.reached_fraction = static_cast<double>(k - 1) / steps;
    const Eigen::VectorXd& previous = result.waypoints.back();
    Eigen::VectorXd q = previous;
    const detail::DescentResult descent = detail::lm_descent(model, line.at(s), q, options.max_iterations, 1e-10);
    if (!descent.converged) {
      std::ostringstream reason;
      reason << "no IK solution continuing the arm's posture at " << s
             << " of the line (beyond the reach or the joint limits from there)";
      return fail(StraightLineStatus::IkFailed, reason.str());
    }
    const double jump = (q - previous).cwiseAbs().maxCoeff();
    if (jump > options.max_joint_step) {
      std::ostringstream reason;
      reason << "a joint moves " << jump << " between " << static_cast<double>(k - 1) / steps << " and " << s
             << " of the line (more than " << options.max_joint_step << ": a singularity or a change of branch)";
      return fail(StraightLineStatus::Jump, reason.str());
    }
    const int substeps = std::max(1, static_cast<int>(std::ceil(jump / options.resolution)));
    for (int j = 1; j <= substeps; ++j) {
      const double t = static_cast<double>(j) / substeps;
      const Eigen::VectorXd state = previous + t * (q - previous);
      const double at = (static_cast<double>(k - 1) + t) / steps;
      ++result.states_checked;
      if (check_configuration(model, state, environment, data) != ConfigurationStatus::Valid) {
        std::ostringstream reason;
        reason << "at " << at << " of the line: " << describe_configuration(model, state, environment);
        return fail(StraightLineStatus::Invalid, reason.str());
      }
      const PoseError deviation = pose_error(data.X_BL[static_cast<std::size_t>(model.tool_link())], line.at(at));
      result.max_position_deviation = std::max(result.max_position_deviation, deviation.position);
      result.max_orientation_deviation = std::max(result.max_orientation_deviation, deviation.orientation);
      if (deviation.position > options.max_position_deviation || deviation.orientation > options.max_orientation_deviation) {
        std::ostringstream reason;
        reason << "at " << at << " of the line the tool is " << deviation.position << " m and " << deviation.orientation
               << " rad off it (allowed " << options.max_position_deviation << " m, " << options.max_orientation_deviation
               << " rad)";
        return fail(StraightLineStatus::Deviation, reason.str());
      }
    }
    result.waypoints.push_back(std::move(q));
  }
  result.reached_fraction = 1.0;
  result.status = StraightLineStatus::Solved;
  return result;
}

}  // namespace inertigrasp::robot
