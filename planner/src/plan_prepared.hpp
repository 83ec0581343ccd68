// Private to planner: the per-object preprocessing plan() needs that depends
// only on the object, the gripper and a few options (rho, the quality
// ObjectContext with its object-wrench-space moment, the GenerationSetup),
// O(F) each, so more than a whole Table I plan on a large mesh. Planner
// keeps the one for the last options, so repeated plans do not redo it (the
// results are the same: it is a pure function of these inputs).
#pragma once

#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/quality/object_context.hpp>

#include <optional>

namespace inertigrasp::planner::detail {

struct Prepared {
  Prepared(const geometry::GraspObject& object, const GripperDescription& gripper, const PlanOptions& options);

  /// Built from the same inputs as `options` would give?
  [[nodiscard]] bool matches(const PlanOptions& options) const;

  wrench::ConeOptions cone;
  wrench::TorqueScalePolicy rho_policy;
  std::optional<double> rho;
  wrench::WrenchConventions conventions;
  quality::ObjectContext context;
  GenerationSetup setup;
};

}  // namespace inertigrasp::planner::detail
