// The --rho option shared by plan, batch and evaluate: the torque scale of
// the wrenches (wrench/torque_scale.hpp), given as a policy name measured on
// the object or as a length.
#pragma once

#include <inertigrasp/wrench/torque_scale.hpp>

#include <string>
#include <variant>

namespace inertigrasp::apps {

/// A policy (max-radius, bbox-median, gyration) or a finite length > 0.
/// Throws InputError naming --rho and what is accepted otherwise.
[[nodiscard]] std::variant<wrench::TorqueScalePolicy, double> parse_rho_option(const std::string& text);

}  // namespace inertigrasp::apps
