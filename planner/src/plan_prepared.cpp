#include "plan_prepared.hpp"

namespace inertigrasp::planner::detail {
namespace {

wrench::WrenchConventions make_conventions(const geometry::GraspObject& object, const PlanOptions& options) {
  const geometry::MassProperties& mass = object.mass();
  wrench::WrenchConventions conventions;
  conventions.cone = options.cone;
  conventions.reference_point = mass.center_of_mass;
  conventions.rho = options.rho ? wrench::given_torque_scale(*options.rho)
                                : wrench::torque_scale(options.rho_policy, object.mesh(), mass.center_of_mass,
                                                       mass.inertia, mass.mass);
  return conventions;
}

}  // namespace

Prepared::Prepared(const geometry::GraspObject& object, const GripperDescription& gripper, const PlanOptions& options)
    : cone(options.cone),
      rho_policy(options.rho_policy),
      rho(options.rho),
      conventions(make_conventions(object, options)),
      context(quality::make_object_context(object, conventions)),
      setup(object, gripper, options.generation) {}

bool Prepared::matches(const PlanOptions& o) const {
  // early_link_rejection changes plan()'s hook, not the setup.
  GeneratorOptions same_hook = setup.options();
  same_hook.early_link_rejection = o.generation.early_link_rejection;
  return cone == o.cone && rho_policy == o.rho_policy && rho == o.rho && same_hook == o.generation;
}

}  // namespace inertigrasp::planner::detail
