// Deterministic random configurations: the same seed gives the same
// sequence on every standard library (no std::uniform_real_distribution,
// whose algorithm is implementation-defined).
#pragma once

#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>

#include <random>

namespace inertigrasp::robot::detail {

/// Uniform in [0, 1) from the top 53 bits.
[[nodiscard]] inline double uniform01(std::mt19937_64& random) {
  return static_cast<double>(random() >> 11) * 0x1.0p-53;
}

/// The interval a joint is sampled from: its limits, [-pi, pi] for a
/// continuous joint.
[[nodiscard]] double sampling_lower(const RobotModel& model, int i);
[[nodiscard]] double sampling_upper(const RobotModel& model, int i);

/// Uniform within the sampling intervals.
[[nodiscard]] Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937_64& random);

}  // namespace inertigrasp::robot::detail
