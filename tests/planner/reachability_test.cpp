// Reachability: the approach cone and the table, on frames whose angles and
// heights are known by hand.
#include <inertigrasp/planner/reachability.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace inertigrasp::planner {
namespace {

const GripperDescription kPaper;
constexpr double kDeg = std::numbers::pi / 180.0;

// The paper's gripper with its frame rotated by `tilt` about X_O (Z_G leans
// away from +Z_O by `tilt`) and its origin at `origin`.
Grasp tilted_grasp(double tilt, const Eigen::Vector3d& origin) {
  Grasp grasp;
  grasp.X_OG = Eigen::Isometry3d::Identity();
  grasp.X_OG.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  grasp.X_OG.translation() = origin;
  for (const Eigen::Vector3d& p_G : {Eigen::Vector3d(-0.03, 0.011, 0), Eigen::Vector3d(-0.03, -0.011, 0),
                                     Eigen::Vector3d(0.03, 0, 0)})
    grasp.fingertip_centers.push_back(grasp.X_OG * p_G);
  return grasp;
}

TEST(Reachability, NoConstraintsMeansReachable) {
  const auto r = check_reachability(kPaper, tilted_grasp(2.0, Eigen::Vector3d::Zero()), Environment{});
  EXPECT_TRUE(r.reachable());
  EXPECT_TRUE(r.reason.empty());
}

TEST(Reachability, ApproachConeAcceptsDirectionsWithinItsHalfAngle) {
  Environment environment;
  // Approach from above: -Z_G must be within 30 degrees of -Z_O.
  environment.approach_cone = ApproachCone{{0, 0, -2}, 30 * kDeg};  // any length
  for (double tilt : {0.0, 10.0, 29.9, -29.9}) {
    const auto r = check_reachability(kPaper, tilted_grasp(tilt * kDeg, Eigen::Vector3d::Zero()), environment);
    EXPECT_TRUE(r.reachable()) << tilt;
    EXPECT_NEAR(r.approach_angle, std::abs(tilt) * kDeg, 1e-7) << tilt;
  }
  for (double tilt : {30.1, 45.0, 180.0, -90.0}) {
    const auto r = check_reachability(kPaper, tilted_grasp(tilt * kDeg, Eigen::Vector3d::Zero()), environment);
    EXPECT_EQ(r.status, ReachabilityStatus::OutsideApproachCone) << tilt;
    EXPECT_NE(r.reason.find("approach direction"), std::string::npos);
  }
  // A zero half-angle accepts the axis itself.
  environment.approach_cone->half_angle = 0.0;
  EXPECT_TRUE(within_approach_cone(tilted_grasp(0.0, Eigen::Vector3d::Zero()).X_OG, environment));
  EXPECT_FALSE(within_approach_cone(tilted_grasp(1e-3, Eigen::Vector3d::Zero()).X_OG, environment));
}

TEST(Reachability, NoPartBelowTheTable) {
  Environment environment;
  environment.table_height = 0.0;
  // From above at height h: the fingertips are lowest, at h - R_f.
  const auto high = check_reachability(kPaper, tilted_grasp(0.0, {0, 0, 0.0081}), environment);
  EXPECT_TRUE(high.reachable());
  EXPECT_NEAR(high.lowest_z, 0.0081 - kPaper.fingertip_radius, 1e-15);
  const auto low = check_reachability(kPaper, tilted_grasp(0.0, {0, 0, 0.0079}), environment);
  EXPECT_EQ(low.status, ReachabilityStatus::BelowTable);
  EXPECT_NE(low.reason.find("below the table"), std::string::npos);
  // From below, the palm goes under the table even with the grasp centre
  // high above it: the palm's lowest face is at h - L - palm height.
  const auto flipped = check_reachability(kPaper, tilted_grasp(std::numbers::pi, {0, 0, 0.05}), environment);
  EXPECT_EQ(flipped.status, ReachabilityStatus::BelowTable);
  EXPECT_NEAR(flipped.lowest_z, 0.05 - kPaper.finger_length - kPaper.palm_size.z(), 1e-15);
  // Sideways (Z_G horizontal): the palm's half-width along Y_G = +-Z_O is lowest.
  const auto side = check_reachability(kPaper, tilted_grasp(std::numbers::pi / 2, {0, 0, 0.05}), environment);
  EXPECT_NEAR(side.lowest_z, 0.05 - 0.5 * kPaper.palm_size.y(), 1e-15);
  EXPECT_TRUE(side.reachable());
}

TEST(Reachability, TheConeIsTestedBeforeTheTable) {
  Environment environment;
  environment.table_height = 0.0;
  environment.approach_cone = ApproachCone{{0, 0, -1}, 10 * kDeg};
  const auto r = check_reachability(kPaper, tilted_grasp(std::numbers::pi, {0, 0, 0.05}), environment);
  EXPECT_EQ(r.status, ReachabilityStatus::OutsideApproachCone);
  EXPECT_STREQ(to_string(r.status), "outside-approach-cone");
}

}  // namespace
}  // namespace inertigrasp::planner
