#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/configuration_check.hpp>
#include <inertigrasp/robot/self_collision.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace inertigrasp::robot {

const char* to_string(ConfigurationStatus status) {
  switch (status) {
    case ConfigurationStatus::Valid: return "valid";
    case ConfigurationStatus::WrongSize: return "wrong-size";
    case ConfigurationStatus::NotFinite: return "not-finite";
    case ConfigurationStatus::OutsideLimits: return "outside-limits";
    case ConfigurationStatus::SelfCollision: return "self-collision";
    case ConfigurationStatus::EnvironmentCollision: return "environment-collision";
  }
  return "?";
}

ConfigurationStatus check_configuration(const RobotModel& model, const Eigen::VectorXd& q, const EnvironmentCheck& environment,
                                        KinematicsData& data) {
  if (q.size() != model.dof()) return ConfigurationStatus::WrongSize;
  if (!q.allFinite()) return ConfigurationStatus::NotFinite;
  if (!model.within_limits(q)) return ConfigurationStatus::OutsideLimits;
  forward_kinematics(model, q, data);
  if (!check_self_collision(model, data).collision_free()) return ConfigurationStatus::SelfCollision;
  if (environment && !environment(q)) return ConfigurationStatus::EnvironmentCollision;
  return ConfigurationStatus::Valid;
}

std::string describe_configuration(const RobotModel& model, const Eigen::VectorXd& q, const EnvironmentCheck& environment) {
  KinematicsData data(model);
  const ConfigurationStatus status = check_configuration(model, q, environment, data);
  std::ostringstream text;
  switch (status) {
    case ConfigurationStatus::Valid: return "valid";
    case ConfigurationStatus::WrongSize:
      text << "expected " << model.dof() << " joint values, got " << q.size();
      return text.str();
    case ConfigurationStatus::NotFinite: return "a joint value is not finite";
    case ConfigurationStatus::OutsideLimits:
      for (int i = 0; i < model.dof(); ++i)
        if (q[i] < model.lower_limits()[i] || q[i] > model.upper_limits()[i]) {
          const Joint& joint = model.joints()[static_cast<std::size_t>(model.chain_joints()[static_cast<std::size_t>(i)])];
          text << "joint '" << joint.name << "' = " << q[i] << " outside [" << joint.lower << ", " << joint.upper << "]";
          return text.str();
        }
      return "outside the joint limits";
    case ConfigurationStatus::SelfCollision: return check_self_collision(model, data, false).describe(model);
    case ConfigurationStatus::EnvironmentCollision: return "rejected by the environment check";
  }
  return "?";
}

PathCheck check_joint_path(const RobotModel& model, const std::vector<Eigen::VectorXd>& waypoints,
                           const EnvironmentCheck& environment, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    std::ostringstream message;
    message << "path check: resolution must be finite and > 0, got " << resolution;
    throw InputError(message.str());
  }
  for (std::size_t i = 0; i < waypoints.size(); ++i)
    model.validate_configuration(waypoints[i], "path check: waypoint " + std::to_string(i));

  PathCheck check;
  KinematicsData data(model);
  const auto visit = [&](const Eigen::VectorXd& q, std::size_t segment, double fraction) {
    ++check.states_checked;
    const ConfigurationStatus status = check_configuration(model, q, environment, data);
    if (status == ConfigurationStatus::Valid) return true;
    check.valid = false;
    check.status = status;
    check.segment = segment;
    check.fraction = fraction;
    check.q = q;
    std::ostringstream reason;
    reason << "segment " << segment << " at " << fraction << ": " << describe_configuration(model, q, environment);
    check.reason = reason.str();
    return false;
  };
  if (waypoints.empty()) return check;
  if (!visit(waypoints[0], 0, 0.0)) return check;
  for (std::size_t s = 0; s + 1 < waypoints.size(); ++s) {
    const Eigen::VectorXd delta = waypoints[s + 1] - waypoints[s];
    const auto steps = std::max<long>(1, static_cast<long>(std::ceil(delta.cwiseAbs().maxCoeff() / resolution)));
    for (long k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(steps);
      const Eigen::VectorXd q = k == steps ? waypoints[s + 1] : Eigen::VectorXd(waypoints[s] + t * delta);
      if (!visit(q, s, t)) return check;
    }
  }
  return check;
}

}  // namespace inertigrasp::robot
