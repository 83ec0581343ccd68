// Planned grasps executed in MuJoCo (GraspIt!-style execution, ACRONYM-style
// shaking; the protocol is in simulation_options.hpp, the reasons in
// docs/simulation.md).
//
// The scene, generated in memory (MJCF text through MuJoCo's virtual file
// system, compiled once per Simulator):
// - the object: a free body whose geoms are the convex pieces of its
//   PreparedObject, with the library's mass, centre of mass and inertia
//   (an explicit inertial with fullinertia);
// - the hand: the gripper body of planner/gripper_body.hpp, the palm box
//   driven along the protocol's trajectory (HandDrive), each finger a body
//   (fingertip spheres and link capsules) on a slide joint along its closing
//   direction, pushed by a motor of force grip_force; the fingers' joints are
//   coupled (equal travel) as in a gripper with one drive. Finger bodies:
//   two-finger-three-contact: the double finger (tips 0 and 1, closing along
//   +X_G) and the thumb (tip 2, along -X_G); parallel-jaw: tip 0 along +X_G,
//   tip 1 along -X_G; three-finger: each tip towards the grasp centre in
//   the grasp plane;
// - friction from the grasp: each fingertip takes its contact's mu (and the
//   gripper's torsional_mu for soft-finger contacts, MuJoCo condim 4;
//   hard finger condim 3; frictionless condim 1); links and palm take the
//   gripper's mu. Elliptic cones.
// Each trial copies the compiled model into its workspace, places the hand
// and the object for the grasp (W = G at time 0), and runs the protocol.
//
// Threading: a Simulator is immutable after construction; run() may be
// called from many threads at once (each call or Workspace owns its MuJoCo
// model copy and data). A trial's outcome depends only on (object, gripper,
// options, grasp): it is bit-identical across runs and thread counts
// (`seconds` aside).
//
// MuJoCo reports fatal errors through a process-wide callback; the first
// Simulator installs one that turns them into a trial status (and silences
// MuJoCo's warning log file), replacing any callback set before.
#pragma once

#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/simulation/prepared_object.hpp>
#include <inertigrasp/simulation/simulation_options.hpp>
#include <inertigrasp/simulation/trial.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace inertigrasp::simulation {

class Simulator;

/// The mutable side of a trial (a model copy and its data), reusable
/// across trials of one Simulator on one thread.
class Workspace {
 public:
  Workspace();
  ~Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

 private:
  friend class Simulator;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class Simulator {
 public:
  /// Validates the gripper and the options (InputError) and compiles the
  /// MuJoCo model. A model MuJoCo refuses is not an exception: every trial
  /// then has status ModelRejected and model_error() says why.
  Simulator(std::shared_ptr<const PreparedObject> object, planner::GripperDescription gripper,
            SimulationOptions options = {});
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  /// Throws InputError for a grasp that does not fit the gripper (the wrong
  /// number of fingertips or contacts, a non-rigid X_OG, a non-finite centre
  /// or a negative or non-finite mu); run() checks the same.
  void check(const planner::Grasp& grasp) const;

  /// One trial. InputError as check().
  [[nodiscard]] Trial run(const planner::Grasp& grasp) const;
  [[nodiscard]] Trial run(const planner::Grasp& grasp, Workspace& workspace) const;
  /// Trials of several grasps, in their order; `threads` 0: all hardware
  /// threads. The same trials as one run() each.
  [[nodiscard]] std::vector<Trial> run(std::span<const planner::Grasp> grasps, int threads = 0) const;

  [[nodiscard]] const PreparedObject& object() const;
  [[nodiscard]] const planner::GripperDescription& gripper() const;
  [[nodiscard]] const SimulationOptions& options() const;
  /// Empty when the model compiled.
  [[nodiscard]] const std::string& model_error() const;
  /// The generated MJCF text (for inspection; the hand at a neutral pose).
  [[nodiscard]] const std::string& model_xml() const;
  [[nodiscard]] double compile_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Simulator(object, gripper, options).run(grasp).
[[nodiscard]] Trial simulate(std::shared_ptr<const PreparedObject> object, const planner::GripperDescription& gripper,
                             const planner::Grasp& grasp, const SimulationOptions& options = {});

/// The same from a GraspObject: prepares it first (decomposition and mass
/// at object_options), which dominates the cost; prepare once and use the
/// overload above or a Simulator for many grasps.
[[nodiscard]] Trial simulate(const geometry::GraspObject& object, const planner::GripperDescription& gripper,
                             const planner::Grasp& grasp, const SimulationOptions& options = {},
                             const ObjectPhysicsOptions& object_options = {});

/// MuJoCo's version string ("2.2.2").
[[nodiscard]] std::string mujoco_version();

}  // namespace inertigrasp::simulation
