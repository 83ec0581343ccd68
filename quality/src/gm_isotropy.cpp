// Metric 'gm-isotropy': isotropy sigma_min / sigma_max of G (Roa & Suarez 2015), in (0, 1]: 1 when every wrench direction is resisted alike.
// Higher is better; 0 with DegenerateInput when rank G < 6 or a contact is
// unusable. G uses the options' reference point and rho (docs/algorithms.md
// section 7 values are for rho = 1).
#include "grasp_matrix_spectrum.hpp"
#include "metric_support.hpp"

namespace inertigrasp::quality::detail {
namespace {

void compute_gm_isotropy(std::span<const wrench::Contact> contacts, const QualityOptions& options,
                   QualityResult& result) {
  if (const auto sigma = grasp_matrix_singular_values(contacts, options, result)) result.value = (*sigma)(5) / (*sigma)(0);
}

}  // namespace

const QualityMetric& gm_isotropy_metric() {
  static const BasicMetric metric("gm-isotropy", "1", Direction::HigherIsBetter,
                                  grasp_matrix_capabilities("sigma_min / sigma_max of the grasp matrix"), compute_gm_isotropy);
  return metric;
}

}  // namespace inertigrasp::quality::detail
