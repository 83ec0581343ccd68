#include "sampling.hpp"

#include <numbers>

namespace inertigrasp::robot::detail {

double sampling_lower(const RobotModel& model, int i) {
  return model.continuous()[static_cast<std::size_t>(i)] ? -std::numbers::pi : model.lower_limits()[i];
}

double sampling_upper(const RobotModel& model, int i) {
  return model.continuous()[static_cast<std::size_t>(i)] ? std::numbers::pi : model.upper_limits()[i];
}

Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937_64& random) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const double lo = sampling_lower(model, i);
    const double hi = sampling_upper(model, i);
    q[i] = lo + (hi - lo) * uniform01(random);
  }
  return q;
}

}  // namespace inertigrasp::robot::detail
