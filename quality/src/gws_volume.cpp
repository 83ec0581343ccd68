// Metric 'gws-volume' (Roa & Suarez 2015; docs/algorithms.md section 4): the 6-D
// volume of the L1 grasp wrench space W1 = conv{w_ij}, from qhull's hull
// (wrench/wrench_hull.hpp). Higher is better; units wrench^6, so it depends
// on rho as rho^-3. 0 with DegenerateInput when the wrenches do not span a
// 6-D polytope (rank < 6, e.g. two hard contacts).
#include "metric_support.hpp"

#include <inertigrasp/wrench/wrench_hull.hpp>

namespace inertigrasp::quality::detail {
namespace {

void compute_volume(std::span<const wrench::Contact> contacts, const QualityOptions& options, QualityResult& result) {
  const auto set = wrenches_or_status(contacts, options, result);
  if (!set) return;
  const wrench::WrenchHull hull = wrench::wrench_hull_qhull(set->wrenches);
  switch (hull.status) {
    case wrench::HullStatus::Ok: result.value = hull.volume; break;
    case wrench::HullStatus::RankDeficient:
      set_status(result, QualityStatus::DegenerateInput, "the wrenches span no 6-D volume: " + hull.reason);
      break;
    case wrench::HullStatus::Failed: set_status(result, QualityStatus::Failed, hull.reason); break;
  }
}

QualityCapabilities capabilities() {
  QualityCapabilities caps;
  caps.min_contacts = 1;  // fewer than 2 hard contacts: rank < 6, reported as a status
  caps.summary = "6-D volume of the L1 grasp wrench space conv{w_ij}";
  return caps;
}

}  // namespace

const QualityMetric& gws_volume_metric() {
  static const BasicMetric metric("gws-volume", "wrench^6 (force, torque / rho)", Direction::HigherIsBetter,
                                  capabilities(), compute_volume);
  return metric;
}

}  // namespace inertigrasp::quality::detail
