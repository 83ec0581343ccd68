// Every setting of a simulated grasp trial, with its default, in one place:
// the MuJoCo solver (SolverSettings), the simulated hand (HandSettings) and
// the close / gravity / lift / shake protocol (ProtocolOptions). The trial
// follows GraspIt!-style execution (close the fingers on the object until
// they stall, then test the grasp) and ACRONYM-style shaking (Eppner,
// Mousavian and Fox, ICRA 2021: after closing, the hand shakes; success
// when the object stays in the hand). docs/simulation.md gives the reasons
// behind each default and what was measured with it.
//
// Frames: W is the simulation's world, equal to the grasp frame G of the
// trial's grasp at time 0 (X_G closing direction, Z_G from the fingertips
// to the palm, approach along -Z_G: planner/grasp.hpp). H is the hand
// (palm body) frame, equal to W until the hand moves. Units: SI (metres,
// seconds, kilograms, newtons, radians).
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>

namespace inertigrasp::simulation {

/// MuJoCo's solver and contact model (mjOption and the geoms' solref /
/// solimp). Cones are always elliptic (closer to Coulomb than MuJoCo's
/// pyramidal default) and the solver is Newton on a dense Jacobian.
struct SolverSettings {
  double timestep = 0.002;  ///< s; semi-implicit Euler (joint damping implicit)
  int iterations = 50;      ///< Newton iterations at most per step
  double tolerance = 1e-10; ///< Newton's stopping tolerance
  /// Post-processing that removes the drift MuJoCo's soft friction allows
  /// under a sticking load (0: off).
  int noslip_iterations = 10;
  double noslip_tolerance = 1e-8;
  /// Friction-to-normal impedance ratio: > 1 makes friction stiffer than
  /// the normal direction (less creep while sticking).
  double impratio = 10.0;
  /// Contact softness: (time constant s, damping ratio); the time constant
  /// must be >= 2 timestep.
  std::array<double, 2> contact_solref{0.004, 1.0};
  /// Contact impedance (dmin, dmax, width m, midpoint, power).
  std::array<double, 5> contact_solimp{0.95, 0.99, 0.001, 0.5, 2.0};
  /// The joint couplings of the fingers (equality constraints), same layout.
  std::array<double, 2> coupling_solref{0.004, 1.0};
  /// Contacts are generated within this distance (m) of touching.
  double contact_margin = 0.0;
  /// Leave out of collision detection the pieces the object cannot bring
  /// within reach of the hand before it moves far enough to switch them
  /// back on (docs/simulation.md, "Speed"); the contacts are the same.
  bool prune_far_pieces = true;
  int max_contacts = 100;         ///< MuJoCo's nconmax
  int max_constraint_rows = 500;  ///< MuJoCo's njmax
  /// MuJoCo's nstack (numbers of 8 bytes): its scratch memory per mjData.
  /// MuJoCo's own default for this model is some 20 million (160 MB per
  /// trial's data); a trial that runs out stops with status Unstable.
  int stack_size = 200'000;
};

/// How the palm is driven along the protocol's trajectory.
enum class HandDrive {
  /// A free joint whose generalised force is computed each step from the
  /// trajectory's acceleration (through MuJoCo's mass matrix) plus a PD
  /// term on the pose error: the palm is a dynamic body, so contacts see its
  /// true velocity.
  FreeJoint,
  /// A mocap body set to the trajectory's pose each step. MuJoCo gives a
  /// mocap body zero velocity, so friction sees the fingers at rest while
  /// they move (kept for comparison; docs/simulation.md).
  Mocap,
};

[[nodiscard]] const char* to_string(HandDrive drive);

/// The simulated hand: masses, the finger drive and the palm drive. The
/// geometry is the gripper body of planner/gripper_body.hpp.
struct HandSettings {
  HandDrive drive = HandDrive::FreeJoint;
  double palm_mass = 1.0;    ///< kg (a box of the palm's size)
  double finger_mass = 0.05; ///< kg per finger body
  /// Reflected inertia of the finger drive (MuJoCo armature on the finger
  /// joints), kg. Without it the light fingers' stiff implicit damping and
  /// the contact solve disagree within a step and the stalled fingers
  /// chatter on the object (docs/simulation.md).
  double finger_armature = 0.5;
  /// Fingers close at most this fast: the finger joints' damping is
  /// grip_force / closing_speed, so a free finger moves at this speed and a
  /// stalled one feels no damping.
  double closing_speed = 0.1;  ///< m/s
  /// Fingers start this far back from the planned fingertip centres, along
  /// their closing directions (the opening may then exceed the gripper's
  /// max_opening by twice this).
  double opening_clearance = 0.01;  ///< m
  /// The finger joints stop this far past the planned centres (a finger
  /// that misses the object ends there).
  double travel_past_contact = 0.02;  ///< m
  /// FreeJoint: natural frequency (Hz) and damping ratio of the palm's PD.
  double drive_frequency = 30.0;
  double drive_damping_ratio = 1.0;
};

/// The trial's phases, in order.
enum class ProtocolPhase { Close, Settle, Gravity, Lift, ShakeX, ShakeY, ShakeZ, Twist, Hold };

/// "close", "settle", "gravity", "lift", "shake-x", "shake-y", "shake-z", "twist", "hold".
[[nodiscard]] const char* to_string(ProtocolPhase phase);

/// The protocol (docs/simulation.md, "The protocol"):
/// 1. close: the object free and weightless, the hand still; every finger's
///    motor pushes grip_force along its closing direction until all fingers
///    stall (speed below stall_speed for stall_time) or close_time passes;
/// 2. settle for settle_time; the object's pose in the hand is then the
///    reference that slip is measured from;
/// 3. gravity: the object's weight m g ramps in over gravity_ramp_time
///    (g = gravity_G, in the grasp frame: by default along the approach
///    direction -Z_G, as for a hand picking from above), then gravity_hold_time;
/// 4. lift: the hand rises by lift_height against gravity in lift_time
///    (s - sin(2 pi s) / (2 pi) profile: zero speed and acceleration at
///    both ends);
/// 5. shake: along X_G, Y_G, Z_G in turn, shake_cycles cycles each of
///    x(t) = (A / 2)(1 - cos(2 pi f t)), A = shake_amplitude, f =
///    shake_frequency (peak acceleration 2 pi^2 A f^2);
/// 6. twist about the approach axis Z_G: the same profile with amplitude
///    twist_amplitude (radians);
/// 7. hold for hold_time.
/// The grasp is lost at the first moment after the reference when the
/// object's centre of mass has moved more than max_translation in the hand
/// frame, or the object has turned more than max_rotation; the trial stops
/// there. Success: never lost.
struct ProtocolOptions {
  double grip_force = 20.0;  ///< N per finger (the double finger counts as one)
  double close_time = 0.3;   ///< s, at most
  double stall_speed = 0.001;  ///< m/s
  double stall_time = 0.02;    ///< s
  double settle_time = 0.05;   ///< s
  Eigen::Vector3d gravity_G{0.0, 0.0, -9.81};  ///< m/s^2 in the grasp frame
  double gravity_ramp_time = 0.05;  ///< s
  double gravity_hold_time = 0.1;   ///< s
  double lift_height = 0.05;  ///< m
  double lift_time = 0.3;     ///< s
  double shake_amplitude = 0.01;  ///< m, peak-to-peak
  double shake_frequency = 5.0;   ///< Hz
  int shake_cycles = 1;           ///< per axis
  double twist_amplitude = 0.3;   ///< rad, peak-to-peak
  double hold_time = 0.1;         ///< s
  double max_translation = 0.01;  ///< m
  double max_rotation = 0.2618;   ///< rad (15 degrees)
};

struct SimulationOptions {
  SolverSettings solver;
  HandSettings hand;
  ProtocolOptions protocol;
  /// Record the object's pose in the hand frame every this many steps
  /// (Trial::trajectory); 0 records nothing.
  int trajectory_every = 0;
};

/// Throws InputError (one line naming the field and what is accepted) for a
/// setting out of range: positive finite times, masses, forces and
/// frequencies; contact_solref[0] >= 2 timestep; solimp dmin <= dmax in
/// (0, 1); non-negative amplitudes; a finite gravity; shake_cycles >= 0;
/// max_contacts, max_constraint_rows, iterations >= 1; trajectory_every >= 0.
void validate(const SimulationOptions& options);

}  // namespace inertigrasp::simulation
