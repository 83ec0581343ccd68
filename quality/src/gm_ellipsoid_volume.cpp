// Metric 'gm-ellipsoid-volume': volume of the grasp-matrix ellipsoid, sqrt(det G G^T) = product of the singular values (the constant k of Roa & Suarez taken as 1).
// Higher is better; 0 with DegenerateInput when rank G < 6 or a contact is
// unusable. G uses the options' reference point and rho (docs/algorithms.md
// section 7 values are for rho = 1).
#include "grasp_matrix_spectrum.hpp"
#include "metric_support.hpp"

namespace inertigrasp::quality::detail {
namespace {

void compute_gm_ellipsoid_volume(std::span<const wrench::Contact> contacts, const QualityOptions& options,
                   QualityResult& result) {
  if (const auto sigma = grasp_matrix_singular_values(contacts, options, result)) result.value = sigma->prod();
}

}  // namespace

const QualityMetric& gm_ellipsoid_volume_metric() {
  static const BasicMetric metric("gm-ellipsoid-volume", "1 (wrench^6 per unit force^6)", Direction::HigherIsBetter,
                                  grasp_matrix_capabilities("sqrt(det G G^T) of the grasp matrix"), compute_gm_ellipsoid_volume);
  return metric;
}

}  // namespace inertigrasp::quality::detail
