// Metric 'gm-min-singular-value': smallest singular value of G (Roa & Suarez 2015): the weakest direction's wrench per unit contact force.
// Higher is better; 0 with DegenerateInput when rank G < 6 or a contact is
// unusable. G uses the options' reference point and rho (docs/algorithms.md
// section 7 values are for rho = 1).
#include "grasp_matrix_spectrum.hpp"
#include "metric_support.hpp"

namespace inertigrasp::quality::detail {
namespace {

void compute_gm_min_singular_value(std::span<const wrench::Contact> contacts, const QualityOptions& options,
                   QualityResult& result) {
  if (const auto sigma = grasp_matrix_singular_values(contacts, options, result)) result.value = (*sigma)(5);
}

}  // namespace

const QualityMetric& gm_min_singular_value_metric() {
  static const BasicMetric metric("gm-min-singular-value", "1 (wrench per unit force)", Direction::HigherIsBetter,
                                  grasp_matrix_capabilities("sigma_min of the grasp matrix"), compute_gm_min_singular_value);
  return metric;
}

}  // namespace inertigrasp::quality::detail
