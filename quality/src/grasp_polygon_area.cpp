// Metric 'grasp-polygon-area': area of the grasp polygon (grasp_polygon.hpp),
// higher is better; length^2 in mesh units, or a fraction of size^2 when the
// object context gives a size. 0 with DegenerateInput for collinear or
// coincident contacts.
#include "grasp_polygon_metrics_common.hpp"

namespace inertigrasp::quality::detail {
namespace {

void compute_area(std::span<const wrench::Contact> contacts, const QualityOptions& options, QualityResult& result) {
  if (const auto polygon = polygon_or_status(contacts, result)) {
    result.value = polygon->area;
    if (options.object != nullptr && options.object->size > 0.0) {
      result.value /= options.object->size * options.object->size;
      result.units = "fraction of object size squared";
    }
  }
}

}  // namespace

const QualityMetric& grasp_polygon_area_metric() {
  static const BasicMetric metric("grasp-polygon-area", "length^2 (mesh units)", Direction::HigherIsBetter,
                                  polygon_capabilities("area of the polygon of the contact points"), compute_area);
  return metric;
}

}  // namespace inertigrasp::quality::detail
