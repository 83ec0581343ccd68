// Metric 'cm-distance' (Roa & Suarez 2015, docs/algorithms.md section 7): the
// distance from the centroid of the contact points to the centre of mass,
// lower is better. The centre of mass is the options' reference point (the
// torque origin, which must be the CM). Divided by the object's size when the
// context gives one (units "fraction of object size"), else in mesh units.
// A small distance means gravity and inertial loads act near the grasp and
// produce little torque: the seed paper's argument for grasping about the CM.
#include "metric_support.hpp"

#include <cmath>

namespace inertigrasp::quality::detail {
namespace {

void compute_cm_distance(std::span<const wrench::Contact> contacts, const QualityOptions& options,
                         QualityResult& result) {
  if (!contacts_usable(contacts, result)) return;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& c : contacts) centroid += c.position;
  centroid /= static_cast<double>(contacts.size());
  // stableNorm: the squares of coordinates beyond ~1e154 overflow in norm()
  // (fuzzing found inf decided for a contact 1e228 from the CM).
  result.value = (centroid - options.conventions.reference_point).stableNorm();
  if (!std::isfinite(result.value)) {
    set_status(result, QualityStatus::DegenerateInput,
               "the distance from the contact centroid to the centre of mass exceeds double range");
    return;
  }
  if (options.object != nullptr && options.object->size > 0.0) {
    result.value /= options.object->size;
    result.units = kSizeFractionUnits;
  }
}

QualityCapabilities capabilities() {
  QualityCapabilities caps;
  caps.min_contacts = 1;
  caps.uses_wrench_conventions = false;  // only the reference point
  caps.summary = "distance from the contact centroid to the centre of mass";
  return caps;
}

}  // namespace

const QualityMetric& cm_distance_metric() {
  static const BasicMetric metric("cm-distance", kLengthUnits, Direction::LowerIsBetter, capabilities(),
                                  compute_cm_distance);
  return metric;
}

}  // namespace inertigrasp::quality::detail
