// The protocol's closed-form hand trajectory (protocol.hpp).
#include <inertigrasp/simulation/protocol.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertigrasp::simulation {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

/// Displacement, speed and acceleration of one profile at a time.
struct Profile {
  double x = 0.0, v = 0.0, a = 0.0;
};

/// Rest to rest over T: x = h (s - sin(2 pi s) / (2 pi)), s = t / T.
Profile lift_profile(double h, double T, double t) {
  const double s = std::clamp(t / T, 0.0, 1.0);
  return {h * (s - std::sin(two_pi * s) / two_pi), h / T * (1.0 - std::cos(two_pi * s)),
          h / (T * T) * two_pi * std::sin(two_pi * s)};
}

/// x = (A / 2)(1 - cos(2 pi f t)) for t in [0, cycles / f], else rest at 0.
Profile shake_profile(double A, double f, double t) {
  const double w = two_pi * f;
  return {0.5 * A * (1.0 - std::cos(w * t)), 0.5 * A * w * std::sin(w * t), 0.5 * A * w * w * std::cos(w * t)};
}

struct Schedule {
  double gravity_end, lift_end, shake_end[3], twist_end, hold_end;
};

Schedule schedule(const ProtocolOptions& p) {
  Schedule s{};
  const double shake = p.shake_frequency > 0.0 ? p.shake_cycles / p.shake_frequency : 0.0;
  s.gravity_end = p.gravity_ramp_time + p.gravity_hold_time;
  s.lift_end = s.gravity_end + p.lift_time;
  s.shake_end[0] = s.lift_end + shake;
  s.shake_end[1] = s.shake_end[0] + shake;
  s.shake_end[2] = s.shake_end[1] + shake;
  s.twist_end = s.shake_end[2] + shake;
  s.hold_end = s.twist_end + p.hold_time;
  return s;
}

/// Unit vector against gravity (+Z_G when there is no gravity).
Eigen::Vector3d up(const ProtocolOptions& p) {
  const double g = p.gravity_G.norm();
  return g > 0.0 ? Eigen::Vector3d(-p.gravity_G / g) : Eigen::Vector3d::UnitZ();
}

}  // namespace

HandTarget hand_target(const ProtocolOptions& p, double tau) {
  HandTarget target;
  if (tau < 0.0) return target;  // before the reference: at rest, weightless
  const Schedule s = schedule(p);
  tau = std::min(tau, s.hold_end);
  target.gravity_scale = p.gravity_ramp_time > 0.0 ? std::min(1.0, tau / p.gravity_ramp_time) : 1.0;

  const Eigen::Vector3d lift_direction = up(p);
  const Profile lift = lift_profile(p.lift_height, p.lift_time, tau - s.gravity_end);
  Eigen::Vector3d position = lift.x * lift_direction;
  if (tau >= s.gravity_end) {
    target.velocity = lift.v * lift_direction;
    target.acceleration = lift.a * lift_direction;
  }
  double twist = 0.0;
  if (tau < s.gravity_end) {
    target.phase = ProtocolPhase::Gravity;
  } else if (tau < s.lift_end) {
    target.phase = ProtocolPhase::Lift;
  } else if (tau < s.shake_end[2]) {
    const int axis = tau < s.shake_end[0] ? 0 : tau < s.shake_end[1] ? 1 : 2;
    const double begin = axis == 0 ? s.lift_end : s.shake_end[axis - 1];
    const Profile shake = shake_profile(p.shake_amplitude, p.shake_frequency, tau - begin);
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    position += shake.x * e;
    target.velocity = shake.v * e;
    target.acceleration = shake.a * e;
    target.phase = axis == 0 ? ProtocolPhase::ShakeX : axis == 1 ? ProtocolPhase::ShakeY : ProtocolPhase::ShakeZ;
  } else if (tau < s.twist_end) {
    const Profile turn = shake_profile(p.twist_amplitude, p.shake_frequency, tau - s.shake_end[2]);
    twist = turn.x;
    target.angular_velocity = turn.v * Eigen::Vector3d::UnitZ();
    target.angular_acceleration = turn.a * Eigen::Vector3d::UnitZ();
    target.phase = ProtocolPhase::Twist;
  } else {
    target.phase = ProtocolPhase::Hold;
  }
  if (tau >= s.hold_end) {
    target.velocity.setZero();
    target.acceleration.setZero();
    target.angular_velocity.setZero();
    target.angular_acceleration.setZero();
  }
  target.X_WH.linear() = Eigen::AngleAxisd(twist, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  target.X_WH.translation() = position;
  return target;
}

double duration_after_reference(const ProtocolOptions& p) { return schedule(p).hold_end; }

double peak_linear_acceleration(const ProtocolOptions& p) {
  const double lift = p.lift_time > 0.0 ? two_pi * p.lift_height / (p.lift_time * p.lift_time) : 0.0;
  const double shake = p.shake_cycles > 0 ? 0.5 * p.shake_amplitude * std::pow(two_pi * p.shake_frequency, 2) : 0.0;
  return std::max(lift, shake);
}

double peak_angular_acceleration(const ProtocolOptions& p) {
  return p.shake_cycles > 0 ? 0.5 * p.twist_amplitude * std::pow(two_pi * p.shake_frequency, 2) : 0.0;
}

}  // namespace inertigrasp::simulation
