// The gripper's collision body at a grasp (gripper_body.hpp).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/gripper_body.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace inertigrasp::planner {

const char* to_string(GripperPartKind kind) {
  switch (kind) {
    case GripperPartKind::Fingertip: return "fingertip";
    case GripperPartKind::Link: return "link";
    case GripperPartKind::Palm: return "palm";
  }
  return "unknown";
}

std::string to_string(const GripperPart& part) {
  if (part.kind == GripperPartKind::Palm) return "palm";
  return std::string(to_string(part.kind)) + " " + std::to_string(part.index);
}

GripperBody gripper_body(const GripperDescription& gripper, const Grasp& grasp) {
  const auto expected = static_cast<std::size_t>(gripper.fingertips());
  if (grasp.fingertip_centers.size() != expected)
    throw InputError("gripper_body: the grasp has " + std::to_string(grasp.fingertip_centers.size()) +
                     " fingertip centres; gripper '" + gripper.name + "' needs " + std::to_string(expected));
  validate_rigid_pose(grasp.X_OG, "grasp X_OG");
  const Eigen::Matrix3d R_OG = grasp.X_OG.linear();
  const Eigen::Vector3d z_G = R_OG.col(2);
  const Eigen::Isometry3d X_GO = grasp.X_OG.inverse(Eigen::Isometry);

  GripperBody body;
  Eigen::Vector3d mean_G = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < expected; ++i) {
    const Eigen::Vector3d& c = grasp.fingertip_centers[i];
    if (!c.allFinite()) throw InputError("gripper_body: fingertip centre " + std::to_string(i) + " is not finite");
    body.fingertips.push_back({c, gripper.fingertip_radius});
    body.links.push_back({c, c + gripper.finger_length * z_G, gripper.finger_radius});
    mean_G += X_GO * c;
  }
  mean_G /= static_cast<double>(expected);

  const Eigen::Vector3d half = 0.5 * gripper.palm_size;
  const Eigen::Vector3d palm_center_G(mean_G.x(), mean_G.y(), mean_G.z() + gripper.finger_length + half.z());
  body.palm.half_extents = half;
  body.palm.X_OB.linear() = R_OG;
  body.palm.X_OB.translation() = grasp.X_OG * palm_center_G;
  return body;
}

std::vector<Eigen::Vector3d> box_corners(const OrientedBox& box) {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    corners.push_back(box.X_OB * sign.cwiseProduct(box.half_extents));
  }
  return corners;
}

double lowest_point_z(const GripperBody& body) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& s : body.fingertips) lowest = std::min(lowest, s.center.z() - s.radius);
  for (const auto& c : body.links) lowest = std::min(lowest, std::min(c.a.z(), c.b.z()) - c.radius);
  // A box's lowest point: the centre minus the sum of |R_zj| h_j.
  const Eigen::Matrix3d& R = body.palm.X_OB.linear();
  const double reach = R.row(2).cwiseAbs().dot(body.palm.half_extents);
  lowest = std::min(lowest, body.palm.X_OB.translation().z() - reach);
  return lowest;
}

}  // namespace inertigrasp::planner
