// The record of one simulated grasp trial (FCL-style request/result: the
// options go in, this comes out with a status and, when the trial could not
// be run, the reason). Quantities are SI; frames as in simulation_options.hpp.
#pragma once

#include <inertigrasp/simulation/simulation_options.hpp>

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::simulation {

enum class TrialStatus {
  Completed,      ///< the protocol ran (success says whether the grasp held)
  ModelRejected,  ///< MuJoCo refused the model (reason: its message)
  Unstable,       ///< the simulation diverged or overflowed a buffer (reason says which)
};

/// "completed", "model-rejected", "unstable".
[[nodiscard]] const char* to_string(TrialStatus status);

/// The object's pose in the hand frame at one instant.
struct HandFramePose {
  double time = 0.0;            ///< s since the start of the trial, of these poses
  Eigen::Vector3d p_HO;         ///< the object frame's origin
  Eigen::Quaterniond q_HO;      ///< its orientation (w, x, y, z)
};

struct Trial {
  TrialStatus status = TrialStatus::Completed;
  std::string reason;  ///< empty when Completed

  bool success = false;
  /// Largest displacement of the object's centre of mass in the hand frame
  /// since the reference (end of the settle phase), m; and largest
  /// rotation, rad. The trial stops at a loss, so a lost grasp reports the
  /// values at that step.
  double slip_translation = 0.0;
  double slip_rotation = 0.0;
  /// When and in which phase the grasp was lost (empty when it held).
  std::optional<double> time_of_loss;  ///< s since the start of the trial
  std::optional<ProtocolPhase> phase_of_loss;
  /// Contacts between the gripper and the object at the last step, in all
  /// and per finger body.
  int contacts_at_end = 0;
  std::vector<int> finger_contacts_at_end;
  /// The motors' force per finger (the protocol's grip force), N.
  double grip_force = 0.0;
  /// Normal force each finger body exerted on the object at the reference,
  /// N (the sum over its contacts; about grip_force when it stalled on the
  /// object, 0 when it missed).
  std::vector<double> finger_normal_forces;
  /// Time the fingers took to stall (s since the start), or close_time.
  double close_seconds = 0.0;
  bool fingers_stalled = false;
  /// The protocol's peak linear acceleration of the hand (m/s^2).
  double shake_acceleration = 0.0;
  /// Largest distance between the palm and its target pose over the trial
  /// (m): how well the drive followed the trajectory.
  double hand_tracking_error = 0.0;
  double mass = 0.0;          ///< of the object, kg
  double sim_seconds = 0.0;   ///< simulated time
  double seconds = 0.0;       ///< wall clock of the trial (model set-up included)
  int steps = 0;
  /// (piece, hand geom) pairs handed to MuJoCo's collision detection per
  /// step, on average (all of them without SolverSettings::prune_far_pieces).
  double pairs_per_step = 0.0;
  /// With SimulationOptions::trajectory_every > 0.
  std::vector<HandFramePose> trajectory;
};

}  // namespace inertigrasp::simulation
