// Self-collision: do two links of the arm intersect, skipping the pairs of
// the allowed-collision matrix (robot_model.hpp: rigidly joined, adjacent,
// always in collision when sampled, named by the user).
//
// Shapes are tested by FCL 0.7 (spheres, boxes, cylinders, BVHModel<OBBRSS>
// meshes) after a bounding-sphere rejection, exact up to FCL's GJK tolerance
// for cylinder pairs. Touching counts as a collision. Const and thread-safe:
// each query builds its requests on the stack.
#pragma once

#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>

#include <vector>

namespace inertigrasp::robot {

struct LinkPair {
  int link_a = -1;  ///< link_a < link_b
  int link_b = -1;
  friend bool operator==(const LinkPair&, const LinkPair&) = default;
};

struct SelfCollisionResult {
  std::vector<LinkPair> pairs;  ///< the colliding pairs (only the first with first_hit_only)
  [[nodiscard]] bool collision_free() const { return pairs.empty(); }
  /// "upper_arm_link hits base_link; ..." or "no self-collision".
  [[nodiscard]] std::string describe(const RobotModel& model) const;
};

/// Which link pairs collide at the link poses of `kinematics`
/// (forward_kinematics already run).
[[nodiscard]] SelfCollisionResult check_self_collision(const RobotModel& model, const KinematicsData& kinematics,
                                                       bool first_hit_only = true);

/// True when no checked pair collides at q (InputError when q does not fit).
[[nodiscard]] bool self_collision_free(const RobotModel& model, const Eigen::VectorXd& q);

/// The pairs a self-collision check tests: those with shapes on both links
/// that the allowed-collision matrix does not skip.
[[nodiscard]] const std::vector<LinkPair>& checked_link_pairs(const RobotModel& model);

}  // namespace inertigrasp::robot
