// The IK solvers behind make_ik_solver (ik_registry.cpp), one per file.
#pragma once

#include <inertigrasp/robot/inverse_kinematics.hpp>

#include <memory>
#include <optional>
#include <string>

namespace inertigrasp::robot::detail {

[[nodiscard]] std::unique_ptr<IkSolver> make_lm_solver(const RobotModel& model);
[[nodiscard]] std::unique_ptr<IkSolver> make_kdl_lma_solver(const RobotModel& model);

/// Why the closed form does not apply to the model, or nothing.
[[nodiscard]] std::optional<std::string> analytic_unavailable_reason(const RobotModel& model);
/// Requires !analytic_unavailable_reason(model).
[[nodiscard]] std::unique_ptr<IkSolver> make_analytic_solver(const RobotModel& model);

}  // namespace inertigrasp::robot::detail
