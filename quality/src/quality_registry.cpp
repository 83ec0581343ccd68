// The registry: every metric once, in a stable order (the CLI prints them in
// this order). Adding a metric = one accessor in metric_support.hpp, one line here.
#include "metric_support.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <vector>

namespace inertigrasp::quality {

std::span<const QualityMetric* const> quality_metrics() {
  static const std::vector<const QualityMetric*> all = [] {
    std::vector<const QualityMetric*> metrics;
    for (const QualityMetric* m : detail::epsilon_l1_metrics()) metrics.push_back(m);
    metrics.push_back(&detail::epsilon_linf_metric());
    metrics.push_back(&detail::gws_volume_metric());
    metrics.push_back(&detail::tws_ellipsoid_metric());
    metrics.push_back(&detail::stability_border_metric());
    metrics.push_back(&detail::cm_distance_metric());
    metrics.push_back(&detail::grasp_polygon_area_metric());
    metrics.push_back(&detail::grasp_polygon_shape_metric());
    metrics.push_back(&detail::gm_min_singular_value_metric());
    metrics.push_back(&detail::gm_ellipsoid_volume_metric());
    metrics.push_back(&detail::gm_isotropy_metric());
    return metrics;
  }();
  return all;
}

const QualityMetric* find_quality_metric(std::string_view id) {
  // The short name of Ferrari-Canny Q1 is the fast implementation.
  if (id == "epsilon-l1") id = "epsilon-l1/fast";
  for (const QualityMetric* metric : quality_metrics())
    if (metric->id() == id) return metric;
  return nullptr;
}

QualityResult evaluate_quality(std::string_view id, std::span<const wrench::Contact> contacts,
                               const QualityOptions& options) {
  const QualityMetric* metric = find_quality_metric(id);
  if (metric == nullptr) {
    std::string known;
    for (const QualityMetric* m : quality_metrics()) known += (known.empty() ? "" : ", ") + std::string(m->id());
    throw InputError("unknown quality metric '" + std::string(id) + "' (known: " + known + ")");
  }
  return metric->evaluate(contacts, options);
}

}  // namespace inertigrasp::quality
