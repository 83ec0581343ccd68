// Where the simulated hand's parts sit for one grasp (private): the gripper
// body of planner/gripper_body.hpp, regrouped into finger bodies that slide
// along their closing directions, in the hand frame H (= G at time 0).
#pragma once

#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <Eigen/Geometry>

#include <vector>

namespace inertigrasp::simulation::detail {

/// The fingertips each finger body carries, by kind: two-finger-three-contact
/// {0, 1} (the double finger) and {2}; parallel-jaw {0}, {1}; three-finger
/// {0}, {1}, {2}.
[[nodiscard]] std::vector<std::vector<int>> finger_tips(planner::GripperKind kind);

struct FingerLayout {
  /// The finger body's frame in H at the planned configuration (joint at
  /// 0): origin at the mean of its tips' centres, x axis along the closing
  /// direction, z axis along Z_G.
  Eigen::Isometry3d X_HF = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> tips_F;  ///< tip centres in the finger frame
};

struct HandLayout {
  std::vector<FingerLayout> fingers;
  Eigen::Isometry3d X_HP = Eigen::Isometry3d::Identity();  ///< the palm box's centre and axes
  Eigen::Vector3d palm_half_extents = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_HO = Eigen::Isometry3d::Identity();  ///< the object at time 0
  double finger_length = 0.0;
  double fingertip_radius = 0.0, finger_radius = 0.0;
};

/// Throws InputError for a grasp that does not fit the gripper
/// (planner::gripper_body's checks, a contact count other than the
/// fingertip count, a three-finger tip on the grasp axis).
[[nodiscard]] HandLayout hand_layout(const planner::GripperDescription& gripper, const planner::Grasp& grasp);

}  // namespace inertigrasp::simulation::detail
