#include "ik_solvers.hpp"

#include <inertigrasp/geometry/error.hpp>

namespace inertigrasp::robot {

std::vector<std::string> ik_solver_ids() { return {"auto", "analytic", "lm", "kdl-lma"}; }

std::optional<std::string> ik_solver_unavailable_reason(const RobotModel& model, std::string_view id) {
  if (id == "analytic") return detail::analytic_unavailable_reason(model);
  if (id == "auto" || id == "lm" || id == "kdl-lma") return std::nullopt;
  throw InputError("IK solver '" + std::string(id) + "': unknown (auto, analytic, lm, kdl-lma)");
}

std::unique_ptr<IkSolver> make_ik_solver(const RobotModel& model, std::string_view id) {
  if (id == "auto") {
    if (!detail::analytic_unavailable_reason(model)) return detail::make_analytic_solver(model);
    return detail::make_lm_solver(model);
  }
  if (const auto reason = ik_solver_unavailable_reason(model, id))
    throw InputError("IK solver '" + std::string(id) + "' cannot solve robot '" + model.name() + "': " + *reason);
  if (id == "analytic") return detail::make_analytic_solver(model);
  if (id == "lm") return detail::make_lm_solver(model);
  return detail::make_kdl_lma_solver(model);
}

}  // namespace inertigrasp::robot
