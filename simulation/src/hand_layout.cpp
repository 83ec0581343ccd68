// hand_layout() (hand_layout.hpp).
#include "hand_layout.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/gripper_body.hpp>

#include <cmath>
#include <string>

namespace inertigrasp::simulation::detail {

std::vector<std::vector<int>> finger_tips(planner::GripperKind kind) {
  switch (kind) {
    case planner::GripperKind::TwoFingerThreeContact: return {{0, 1}, {2}};
    case planner::GripperKind::ParallelJaw: return {{0}, {1}};
    case planner::GripperKind::ThreeFinger: return {{0}, {1}, {2}};
  }
  return {};
}

HandLayout hand_layout(const planner::GripperDescription& gripper, const planner::Grasp& grasp) {
  // Checks the fingertip count, finite centres and a rigid X_OG.
  const planner::GripperBody body = planner::gripper_body(gripper, grasp);
  if (grasp.contacts.size() != grasp.fingertip_centers.size())
    throw InputError("grasp has " + std::to_string(grasp.contacts.size()) + " contacts for " +
                     std::to_string(grasp.fingertip_centers.size()) + " fingertips (accepted: one per fingertip)");
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i)
    if (!(std::isfinite(grasp.contacts[i].mu) && grasp.contacts[i].mu >= 0.0))
      throw InputError("grasp contact " + std::to_string(i) + " mu " + std::to_string(grasp.contacts[i].mu) +
                       " (accepted: a finite number >= 0)");

  HandLayout layout;
  const Eigen::Isometry3d X_GO = grasp.X_OG.inverse(Eigen::Isometry);
  layout.X_HO = X_GO;
  layout.finger_length = gripper.finger_length;
  layout.fingertip_radius = gripper.fingertip_radius;
  layout.finger_radius = gripper.finger_radius;
  layout.X_HP = X_GO * body.palm.X_OB;
  layout.palm_half_extents = body.palm.half_extents;

  const std::vector<std::vector<int>> groups = finger_tips(gripper.kind);
  for (std::size_t f = 0; f < groups.size(); ++f) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const int tip : groups[f]) mean += X_GO * body.fingertips[static_cast<std::size_t>(tip)].center;
    mean /= static_cast<double>(groups[f].size());
    Eigen::Vector3d closing;
    if (gripper.kind == planner::GripperKind::ThreeFinger) {
      // Borst's fingers close towards the grasp centre in the grasp plane.
      closing = -Eigen::Vector3d(mean.x(), mean.y(), 0.0);
      if (!(closing.norm() > 1e-9 * gripper.max_opening))
        throw InputError("grasp fingertip " + std::to_string(f) +
                         " lies on the grasp axis (accepted: three-finger tips off the axis Z_G)");
      closing.normalize();
    } else {
      // X_G runs from the first finger towards the second (planner/grasp.hpp).
      closing = Eigen::Vector3d(f == 0 ? 1.0 : -1.0, 0.0, 0.0);
    }
    FingerLayout finger;
    finger.X_HF.linear().col(0) = closing;
    finger.X_HF.linear().col(1) = Eigen::Vector3d::UnitZ().cross(closing);
    finger.X_HF.linear().col(2) = Eigen::Vector3d::UnitZ();
    finger.X_HF.translation() = mean;
    const Eigen::Isometry3d X_FH = finger.X_HF.inverse(Eigen::Isometry);
    for (const int tip : groups[f])
      finger.tips_F.push_back(X_FH * (X_GO * body.fingertips[static_cast<std::size_t>(tip)].center));
    layout.fingers.push_back(std::move(finger));
  }
  return layout;
}

}  // namespace inertigrasp::simulation::detail
