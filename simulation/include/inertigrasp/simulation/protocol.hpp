// The hand's trajectory and the object's load along the protocol of
// simulation_options.hpp, as closed-form functions of the time since the
// reference (the end of the settle phase): what the simulator tracks and
// what a viewer or a test can evaluate without MuJoCo. ACRONYM-style
// shaking (Eppner et al., ICRA 2021) after a lift.
//
// Poses are of the hand frame H in the world W (= the grasp frame G at time
// 0); velocities and accelerations in W, angular ones included.
#pragma once

#include <inertigrasp/simulation/simulation_options.hpp>

#include <Eigen/Geometry>

namespace inertigrasp::simulation {

struct HandTarget {
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< of H's origin, m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();      ///< m/s^2
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();
  ProtocolPhase phase = ProtocolPhase::Gravity;
  /// Fraction of the object's weight applied, in [0, 1].
  double gravity_scale = 0.0;
};

/// The target `tau` seconds after the reference (tau < 0 is before it: the
/// hand at rest, no weight). Past the end, the last pose at rest.
[[nodiscard]] HandTarget hand_target(const ProtocolOptions& protocol, double tau);

/// Seconds from the reference to the end of the hold phase.
[[nodiscard]] double duration_after_reference(const ProtocolOptions& protocol);

/// Largest |acceleration| of the hand over the protocol (the lift's or a
/// shake's, whichever is larger), m/s^2: 2 pi h / T^2 for the lift,
/// 2 pi^2 A f^2 for a shake.
[[nodiscard]] double peak_linear_acceleration(const ProtocolOptions& protocol);

/// Largest angular acceleration of the twist, 2 pi^2 A f^2 (rad/s^2).
[[nodiscard]] double peak_angular_acceleration(const ProtocolOptions& protocol);

}  // namespace inertigrasp::simulation
