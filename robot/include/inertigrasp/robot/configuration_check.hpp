// Is a configuration usable: finite, within the joint limits, free of
// self-collision, and accepted by the caller's environment check. The
// environment (object, obstacles, table) is the caller's business: it comes
// in as a callback, so this module needs no collision world of its own; the
// planner connects it to posed_collision_shapes() (collision_shapes.hpp).
#pragma once

#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace inertigrasp::robot {

/// Returns true when the arm at q is free of the environment. It is called
/// with configurations that are within the limits and free of
/// self-collision, from the thread that runs the query (planners here are
/// single-threaded), so it needs no locking of its own unless it shares
/// state with other threads. An empty function accepts everything.
using EnvironmentCheck = std::function<bool(const Eigen::VectorXd& q)>;

enum class ConfigurationStatus { Valid, WrongSize, NotFinite, OutsideLimits, SelfCollision, EnvironmentCollision };
[[nodiscard]] const char* to_string(ConfigurationStatus status);

/// The checks in the order above, stopping at the first that fails; `data`
/// is the caller's workspace (filled with q's link poses when the limits
/// pass).
[[nodiscard]] ConfigurationStatus check_configuration(const RobotModel& model, const Eigen::VectorXd& q,
                                                      const EnvironmentCheck& environment, KinematicsData& data);

/// One line: "joint 'elbow_pitch' = 2.5 outside [-2.39, 2.39]",
/// "upper_arm_link hits base_link", "rejected by the environment check", ...
[[nodiscard]] std::string describe_configuration(const RobotModel& model, const Eigen::VectorXd& q,
                                                 const EnvironmentCheck& environment);

/// The first failing state of a joint-space path checked densely: every
/// segment between consecutive waypoints is walked by linear interpolation
/// in steps of at most `resolution` (max-norm, radians or metres), and every
/// state, the waypoints included, is checked.
struct PathCheck {
  bool valid = true;
  ConfigurationStatus status = ConfigurationStatus::Valid;
  std::size_t segment = 0;  ///< the failing segment (waypoint index of its start)
  double fraction = 0.0;    ///< where on it, in [0, 1]
  Eigen::VectorXd q;        ///< the failing state
  std::size_t states_checked = 0;
  std::string reason;  ///< empty when valid
};

/// InputError when a waypoint does not have dof() entries or resolution is
/// not > 0.
[[nodiscard]] PathCheck check_joint_path(const RobotModel& model, const std::vector<Eigen::VectorXd>& waypoints,
                                         const EnvironmentCheck& environment, double resolution);

}  // namespace inertigrasp::robot
