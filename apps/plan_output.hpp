// What `inertigrasp plan` writes: the plan as JSON (schema in docs/cli.md).
#pragma once

#include <inertigrasp/planner/plan.hpp>

#include <nlohmann/json.hpp>

namespace inertigrasp::apps {

/// The plan in the documented schema; total_seconds runs from reading the
/// file to the result.
[[nodiscard]] nlohmann::json plan_to_json(const planner::Planner& planner, const planner::PlanResult& result,
                                          double total_seconds);

}  // namespace inertigrasp::apps
