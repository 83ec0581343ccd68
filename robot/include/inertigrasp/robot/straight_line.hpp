// The straight approach from a pre-grasp pose to the grasp: the tool frame
// moves along the segment between two tool poses (position linearly,
// orientation by slerp), realised as joint waypoints by inverse kinematics
// seeded from the previous waypoint, then checked densely.
//
// Steps: the segment is cut into equal steps of at most max_translation_step
// and max_rotation_step; each step's pose is solved by one Levenberg-
// Marquardt descent (the "lm" solver's step, no restarts) from the previous
// waypoint, so that the arm follows one continuous branch; a step whose
// joints move more than max_joint_step (max-norm) is refused as a jump
// (a singularity or a branch switch). Then every segment between waypoints
// is walked in joint space at `resolution`: each state must pass
// check_configuration (limits, self-collision, the environment check), and
// its tool pose must stay within max_position_deviation /
// max_orientation_deviation of the straight line's pose at the same
// parameter.
#pragma once

#include <inertigrasp/robot/configuration_check.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <vector>

namespace inertigrasp::robot {

struct StraightLineOptions {
  double max_translation_step = 0.005;  ///< metres between IK waypoints; > 0
  double max_rotation_step = 0.05;      ///< radians between IK waypoints; > 0
  double max_joint_step = 0.1;          ///< largest joint change between waypoints; > 0
  double resolution = 0.01;             ///< dense check step in joint space; > 0
  double max_position_deviation = 1e-3;      ///< metres; > 0
  double max_orientation_deviation = 1e-2;   ///< radians; > 0
  /// How close the tool at q_start must be to the first pose.
  double start_tolerance = 1e-6;  ///< metres and radians; > 0
  int max_iterations = 100;       ///< per IK step; >= 1
};

/// InputError naming the field unless usable.
void validate(const StraightLineOptions& options);

enum class StraightLineStatus { Solved, StartMismatch, InvalidStart, IkFailed, Jump, Deviation, Invalid };
[[nodiscard]] const char* to_string(StraightLineStatus status);

struct StraightLineResult {
  StraightLineStatus status = StraightLineStatus::IkFailed;
  std::string reason;                      ///< empty when solved
  std::vector<Eigen::VectorXd> waypoints;  ///< q_start first; up to the failure otherwise
  /// Fraction of the line covered by valid waypoints (1 when solved).
  double reached_fraction = 0.0;
  double max_position_deviation = 0.0;     ///< over the densely checked states
  double max_orientation_deviation = 0.0;
  std::size_t states_checked = 0;
  [[nodiscard]] bool solved() const { return status == StraightLineStatus::Solved; }
};

/// Moves the tool from X_BT_start (where q_start must put it) to X_BT_end.
/// InputError for poses that are not rigid, a q_start that does not fit the
/// model, or bad options.
[[nodiscard]] StraightLineResult plan_straight_line(const RobotModel& model, const Eigen::VectorXd& q_start,
                                                    const Eigen::Isometry3d& X_BT_start,
                                                    const Eigen::Isometry3d& X_BT_end,
                                                    const EnvironmentCheck& environment,
                                                    const StraightLineOptions& options = {});

}  // namespace inertigrasp::robot
