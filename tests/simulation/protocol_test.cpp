// The protocol's hand trajectory (simulation/protocol.hpp) in closed form:
// phases in order and of the stated lengths, rest to rest, the peak
// accelerations 2 pi h / T^2 (lift) and 2 pi^2 A f^2 (shake, twist), and
// velocities and accelerations that are the derivatives of the poses.
#include <inertigrasp/simulation/protocol.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace inertigrasp::simulation {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Protocol, PhasesFollowInOrderWithTheirLengths) {
  const ProtocolOptions p;
  const double shake = p.shake_cycles / p.shake_frequency;
  const double gravity = p.gravity_ramp_time + p.gravity_hold_time;
  EXPECT_NEAR(duration_after_reference(p), gravity + p.lift_time + 4 * shake + p.hold_time, 1e-12);
  EXPECT_EQ(hand_target(p, 0.5 * gravity).phase, ProtocolPhase::Gravity);
  EXPECT_EQ(hand_target(p, gravity + 0.5 * p.lift_time).phase, ProtocolPhase::Lift);
  const double shake_start = gravity + p.lift_time;
  EXPECT_EQ(hand_target(p, shake_start + 0.5 * shake).phase, ProtocolPhase::ShakeX);
  EXPECT_EQ(hand_target(p, shake_start + 1.5 * shake).phase, ProtocolPhase::ShakeY);
  EXPECT_EQ(hand_target(p, shake_start + 2.5 * shake).phase, ProtocolPhase::ShakeZ);
  EXPECT_EQ(hand_target(p, shake_start + 3.5 * shake).phase, ProtocolPhase::Twist);
  EXPECT_EQ(hand_target(p, shake_start + 4.5 * shake).phase, ProtocolPhase::Hold);
  EXPECT_DOUBLE_EQ(hand_target(p, 0.5 * p.gravity_ramp_time).gravity_scale, 0.5);
  EXPECT_DOUBLE_EQ(hand_target(p, gravity).gravity_scale, 1.0);
  EXPECT_DOUBLE_EQ(hand_target(p, -1.0).gravity_scale, 0.0);
}

TEST(Protocol, LiftsAgainstGravityAndEndsAtRest) {
  ProtocolOptions p;
  p.gravity_G = {0.0, -9.81, 0.0};  // a stated direction other than -Z_G
  const HandTarget end = hand_target(p, duration_after_reference(p) + 1.0);
  EXPECT_TRUE(end.X_WH.translation().isApprox(Eigen::Vector3d(0.0, p.lift_height, 0.0), 1e-12));
  EXPECT_TRUE(end.X_WH.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_EQ(end.velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(end.acceleration, Eigen::Vector3d::Zero());
}

TEST(Protocol, PeakAccelerationsAreTheClosedForms) {
  const ProtocolOptions p;
  const double lift = 2 * pi * p.lift_height / (p.lift_time * p.lift_time);
  const double shake = 2 * pi * pi * p.shake_amplitude * p.shake_frequency * p.shake_frequency;
  EXPECT_NEAR(peak_linear_acceleration(p), std::max(lift, shake), 1e-12);
  EXPECT_NEAR(peak_angular_acceleration(p), 2 * pi * pi * p.twist_amplitude * p.shake_frequency * p.shake_frequency,
              1e-12);
  // The largest sampled acceleration agrees.
  double sampled = 0.0;
  for (double t = 0.0; t < duration_after_reference(p); t += 1e-4)
    sampled = std::max(sampled, hand_target(p, t).acceleration.norm());
  EXPECT_NEAR(sampled, peak_linear_acceleration(p), 1e-3 * peak_linear_acceleration(p));
}

TEST(Protocol, VelocityAndAccelerationAreTheDerivatives) {
  const ProtocolOptions p;
  const double h = 1e-6;
  for (double t = 0.01; t < duration_after_reference(p); t += 0.0371) {
    const HandTarget a = hand_target(p, t - h), b = hand_target(p, t), c = hand_target(p, t + h);
    if (a.phase != c.phase) continue;  // a kink in acceleration at a phase change
    const Eigen::Vector3d v = (c.X_WH.translation() - a.X_WH.translation()) / (2 * h);
    EXPECT_TRUE(v.isApprox(b.velocity, 1e-5) || (v - b.velocity).norm() < 1e-7) << t;
    const Eigen::Vector3d acc = (c.velocity - a.velocity) / (2 * h);
    EXPECT_LT((acc - b.acceleration).norm(), 1e-4 * (1.0 + b.acceleration.norm())) << t;
    const double w = (Eigen::AngleAxisd(c.X_WH.linear() * a.X_WH.linear().transpose()).angle()) / (2 * h);
    EXPECT_NEAR(w, b.angular_velocity.norm(), 1e-5) << t;
  }
}

}  // namespace
}  // namespace inertigrasp::simulation
