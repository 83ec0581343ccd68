// One trial on a model copy (private): the ids of the scene's elements
// (model_ids.cpp), placing hand and object for a grasp (trial_setup.cpp),
// and stepping through the protocol (trial_runner.cpp).
#pragma once

#include "contact_pruning.hpp"
#include "hand_layout.hpp"
#include "mujoco_support.hpp"

#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/simulation/prepared_object.hpp>
#include <inertigrasp/simulation/simulation_options.hpp>
#include <inertigrasp/simulation/trial.hpp>

#include <vector>

namespace inertigrasp::simulation::detail {

struct FingerIds {
  int body = -1, joint = -1, qpos = -1, dof = -1, actuator = -1;
  std::vector<int> tip_geoms, link_geoms;  ///< one per fingertip the finger carries
};

/// One explicit contact pair (piece, hand geom), and the fingertip the hand
/// geom is (-1: a link or the palm).
struct PairIds {
  int piece = -1;
  int hand_geom = -1;
  int tip = -1;
};

struct ModelIds {
  int object_body = -1, object_qpos = -1, object_dof = -1;
  int palm_body = -1, palm_geom = -1;
  int palm_qpos = -1, palm_dof = -1;  ///< HandDrive::FreeJoint
  int palm_mocap = -1;                ///< HandDrive::Mocap
  std::vector<FingerIds> fingers;
  std::vector<int> tip_geom;  ///< geom of fingertip i (the grasp's contact order)
  std::vector<int> piece_geoms;  ///< geom of convex piece k
  std::vector<PairIds> pairs;    ///< per contact pair of the compiled model
};

/// Looks the scene's names up (scene_xml.hpp); asserts they exist.
[[nodiscard]] ModelIds find_ids(const mjModel* m, planner::GripperKind kind, HandDrive drive);

/// Writes the grasp's placement and friction into the model copy, then
/// recomputes MuJoCo's position-dependent constants and resets the data.
void set_up_trial(mjModel* m, mjData* d, const ModelIds& ids, const HandLayout& layout, const planner::Grasp& grasp,
                  const SimulationOptions& options);

/// The protocol on a set-up model; fills everything of the trial but the
/// wall-clock seconds. With `pruning`, the pairs that may touch are
/// written into `m` before each step.
[[nodiscard]] Trial run_protocol(mjModel* m, mjData* d, const ModelIds& ids, const PreparedObject& object,
                                 const SimulationOptions& options, ContactPruning* pruning);

}  // namespace inertigrasp::simulation::detail
