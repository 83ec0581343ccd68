// Approach-cone and table tests (reachability.hpp).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/reachability.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace inertigrasp::planner {

const char* to_string(ReachabilityStatus status) {
  switch (status) {
    case ReachabilityStatus::Reachable: return "reachable";
    case ReachabilityStatus::OutsideApproachCone: return "outside-approach-cone";
    case ReachabilityStatus::BelowTable: return "below-table";
  }
  return "unknown";
}

bool within_approach_cone(const Eigen::Isometry3d& X_OG, const Environment& environment, double* angle) {
  if (angle) *angle = 0.0;
  if (!environment.approach_cone) return true;
  const ApproachCone& cone = *environment.approach_cone;
  // A NaN axis would compare false and pass silently as "outside the cone".
  const Eigen::Vector3d z = X_OG.linear().col(2);
  if (!z.allFinite() || !(z.squaredNorm() > 0.0))
    throw InputError("within_approach_cone: X_OG's Z axis is not a finite non-zero vector (accepted: a rigid pose)");
  const Eigen::Vector3d approach = -z.normalized();
  const double c = std::clamp(approach.dot(cone.direction.normalized()), -1.0, 1.0);
  const double between = std::acos(c);
  if (angle) *angle = between;
  // Compare cosines (acos loses precision near 0), with a rounding margin so
  // that a direction on the axis passes a zero half-angle.
  return c >= std::cos(cone.half_angle) - 1e-12;
}

ReachabilityResult check_reachability(const GripperBody& body, const Eigen::Isometry3d& X_OG,
                                      const Environment& environment) {
  ReachabilityResult result;
  result.lowest_z = std::numeric_limits<double>::infinity();
  if (!within_approach_cone(X_OG, environment, &result.approach_angle)) {
    result.status = ReachabilityStatus::OutsideApproachCone;
    std::ostringstream reason;
    reason << "approach direction -Z_G is " << result.approach_angle << " rad from the cone axis (half-angle "
           << environment.approach_cone->half_angle << " rad)";
    result.reason = reason.str();
    return result;
  }
  if (environment.table_height) {
    result.lowest_z = lowest_point_z(body);
    if (result.lowest_z < *environment.table_height) {
      result.status = ReachabilityStatus::BelowTable;
      std::ostringstream reason;
      reason << "gripper reaches z_O = " << result.lowest_z << ", below the table at " << *environment.table_height;
      result.reason = reason.str();
    }
  }
  return result;
}

ReachabilityResult check_reachability(const GripperDescription& gripper, const Grasp& grasp,
                                      const Environment& environment) {
  return check_reachability(gripper_body(gripper, grasp), grasp.X_OG, environment);
}

}  // namespace inertigrasp::planner
