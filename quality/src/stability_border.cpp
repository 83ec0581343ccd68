// Metric 'stability-border' (seed paper, section V.B): a grasp is "stable"
// when every contact sits well inside a facet region, away from feature edges
// and region borders, so that small pose errors do not move a finger onto
// another face. Value: min over contacts of distance_to_feature(p_i), divided
// by the object's size when the context gives one (> 0). Higher is better.
// NotApplicable without ObjectContext::distance_to_feature; Failed (value 0)
// when the callback returns a negative or non-finite distance.
#include "metric_support.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace inertigrasp::quality::detail {
namespace {

void compute_border(std::span<const wrench::Contact> contacts, const QualityOptions& options, QualityResult& result) {
  if (!contacts_usable(contacts, result)) return;
  const ObjectContext& object = *options.object;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const double d = object.distance_to_feature(contacts[i].position);
    if (!std::isfinite(d) || d < 0.0) {
      std::ostringstream out;
      out << "distance_to_feature returned " << d << " for contact " << i << " (expected a finite distance >= 0)";
      set_status(result, QualityStatus::Failed, out.str());
      return;
    }
    nearest = std::min(nearest, d);
  }
  result.value = nearest;
  if (object.size > 0.0) {
    result.value /= object.size;
    result.units = kSizeFractionUnits;
  }
}

QualityCapabilities capabilities() {
  QualityCapabilities caps;
  caps.min_contacts = 1;
  caps.needs_feature_distance = true;
  caps.uses_wrench_conventions = false;
  caps.summary = "smallest distance of a contact to a feature edge or facet-region border";
  return caps;
}

}  // namespace

const QualityMetric& stability_border_metric() {
  static const BasicMetric metric("stability-border", kLengthUnits, Direction::HigherIsBetter, capabilities(),
                                  compute_border);
  return metric;
}

}  // namespace inertigrasp::quality::detail
