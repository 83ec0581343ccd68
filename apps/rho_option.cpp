// The --rho option (rho_option.hpp).
#include "rho_option.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <cmath>
#include <exception>

namespace inertigrasp::apps {

std::variant<wrench::TorqueScalePolicy, double> parse_rho_option(const std::string& text) {
  if (const auto policy = wrench::parse_torque_scale_policy(text)) return *policy;
  std::size_t used = 0;
  double length = std::nan("");
  try {
    length = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;  // not a number at all
  }
  if (used == 0 || used != text.size() || !std::isfinite(length) || length <= 0.0)
    throw InputError("--rho " + text + " (accepted: a length > 0, max-radius, bbox-median or gyration)");
  return length;
}

}  // namespace inertigrasp::apps
