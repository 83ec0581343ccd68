// Metric 'grasp-polygon-shape': Roa & Suarez's deviation of the grasp
// polygon's interior angles from the regular polygon's (grasp_polygon.hpp),
// lower is better, dimensionless, 0 for a regular polygon. NaN with
// DegenerateInput for collinear or coincident contacts (no angles exist).
#include "grasp_polygon_metrics_common.hpp"

#include <cmath>

namespace inertigrasp::quality::detail {
namespace {

void compute_shape(std::span<const wrench::Contact> contacts, const QualityOptions&, QualityResult& result) {
  if (const auto polygon = polygon_or_status(contacts, result))
    result.value = grasp_polygon_shape(*polygon);
  else
    result.value = std::nan("");
}

}  // namespace

const QualityMetric& grasp_polygon_shape_metric() {
  static const BasicMetric metric("grasp-polygon-shape", "1", Direction::LowerIsBetter,
                                  polygon_capabilities("(1/theta_max) sum |theta_i - theta_bar| of the grasp polygon"),
                                  compute_shape);
  return metric;
}

}  // namespace inertigrasp::quality::detail
