// Reachability, the cheap filter run before collision: a stand-in
// for the seed paper's arm inverse kinematics (section IV.B). A grasp is
// reachable when its approach direction -Z_G lies in the environment's
// approach cone and no part of the gripper body (gripper_body.hpp) is below
// the support plane z_O = table_height (environment.hpp). Both tests are a
// few dot products; the collision filter (collision.hpp) repeats the table
// test part by part, so a pipeline may skip either.
#pragma once

#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/gripper_body.hpp>

#include <string>

namespace inertigrasp::planner {

enum class ReachabilityStatus { Reachable, OutsideApproachCone, BelowTable };
[[nodiscard]] const char* to_string(ReachabilityStatus status);

struct ReachabilityResult {
  ReachabilityStatus status = ReachabilityStatus::Reachable;
  /// Angle (radians) between -Z_G and the cone's axis; 0 without a cone.
  double approach_angle = 0.0;
  /// Lowest z_O of the gripper body (+inf when not computed: no table).
  double lowest_z = 0.0;
  std::string reason;  ///< empty when reachable
  [[nodiscard]] bool reachable() const { return status == ReachabilityStatus::Reachable; }
};

/// The approach cone test alone (true without a cone). Throws InputError
/// when there is a cone and X_OG's Z axis is not finite and non-zero.
[[nodiscard]] bool within_approach_cone(const Eigen::Isometry3d& X_OG, const Environment& environment,
                                        double* angle = nullptr);

/// Approach cone first (it needs only X_OG), then the table. The
/// environment is assumed validated (validate(Environment)).
[[nodiscard]] ReachabilityResult check_reachability(const GripperBody& body, const Eigen::Isometry3d& X_OG,
                                                    const Environment& environment);
/// The same, building the body (InputError when the grasp does not fit the gripper).
[[nodiscard]] ReachabilityResult check_reachability(const GripperDescription& gripper, const Grasp& grasp,
                                                    const Environment& environment);

}  // namespace inertigrasp::planner
