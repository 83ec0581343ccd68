#include "metric_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <inertigrasp/wrench/wrench_hull.hpp>

#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

namespace inertigrasp::quality {

const char* to_string(Direction direction) {
  return direction == Direction::HigherIsBetter ? "higher-is-better" : "lower-is-better";
}

const char* to_string(QualityStatus status) {
  switch (status) {
    case QualityStatus::Decided: return "decided";
    case QualityStatus::DegenerateInput: return "degenerate-input";
    case QualityStatus::NotApplicable: return "not-applicable";
    case QualityStatus::Failed: return "failed";
  }
  return "unknown";
}

QualityOptions quality_options(const ObjectContext& object, const wrench::ConeOptions& cone,
                               const wrench::TorqueScale& rho) {
  QualityOptions options;
  options.conventions.cone = cone;
  options.conventions.rho = rho;
  options.conventions.reference_point = object.center_of_mass;
  options.object = &object;
  return options;
}

std::optional<std::string> QualityMetric::why_not_applicable(std::span<const wrench::Contact> contacts,
                                                             const QualityOptions& options) const {
  const QualityCapabilities caps = capabilities();
  if (auto problem = detail::contact_count_problem(contacts.size(), caps)) return problem;
  if (caps.needs_object_mesh && (options.object == nullptr || options.object->mesh == nullptr ||
                                 options.object->mesh->empty()))
    return std::string(id()) + " needs the object's mesh (QualityOptions::object->mesh)";
  if (caps.needs_feature_distance && (options.object == nullptr || !options.object->distance_to_feature))
    return std::string(id()) + " needs the object's distance-to-feature function "
           "(QualityOptions::object->distance_to_feature)";
  return std::nullopt;
}

QualityResult QualityMetric::evaluate(std::span<const wrench::Contact> contacts,
                                      const QualityOptions& options) const {
  const auto start = std::chrono::steady_clock::now();
  // Options are the caller's settings: bad ones are input errors, not statuses.
  wrench::validate(options.conventions.cone);
  (void)wrench::given_torque_scale(options.conventions.rho.value);
  if (!options.conventions.reference_point.allFinite())
    throw InputError(std::string(id()) + ": the reference point (centre of mass) is not finite");

  QualityResult result;
  result.metric = id();
  result.units = units();
  result.direction = direction();
  result.conventions = options.conventions;
  if (auto why = why_not_applicable(contacts, options)) {
    detail::set_status(result, QualityStatus::NotApplicable, *why);
  } else {
    result.status = QualityStatus::Decided;
    try {
      compute(contacts, options, result);
    } catch (const std::exception& error) {
      // compute() must not throw; if a library does anyway, say so instead of crashing.
      detail::set_status(result, QualityStatus::Failed, std::string("internal error: ") + error.what());
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace detail {

void set_status(QualityResult& result, QualityStatus status, std::string reason, double value) {
  result.status = status;
  result.reason = std::move(reason);
  result.value = value;
}

void snap_to_boundary(QualityResult& result, std::string_view symbol) {
  if (result.status != QualityStatus::Decided || result.value == 0.0 ||
      !(std::abs(result.value) <= wrench::kForceClosureMargin))
    return;
  std::ostringstream note;
  note << "note: " << symbol << " = " << result.value << " is within " << wrench::kForceClosureMargin
       << " of the force-closure boundary (the float closure tests' margin): reported as 0, not force closure";
  if (!result.reason.empty()) note << "; " << result.reason;
  result.value = 0.0;
  result.reason = note.str();
}

bool contacts_usable(std::span<const wrench::Contact> contacts, QualityResult& result) {
  if (auto problem = wrench::contacts_problem(contacts)) {
    set_status(result, QualityStatus::DegenerateInput, *problem);
    return false;
  }
  return true;
}

std::optional<wrench::WrenchSet> wrenches_or_status(std::span<const wrench::Contact> contacts,
                                                    const QualityOptions& options, QualityResult& result) {
  if (!contacts_usable(contacts, result)) return std::nullopt;
  return wrench::primitive_wrenches(contacts, options.conventions);
}

std::optional<std::string> contact_count_problem(std::size_t count, const QualityCapabilities& caps) {
  if (count < static_cast<std::size_t>(caps.min_contacts))
    return std::to_string(count) + " contacts (accepted: at least " + std::to_string(caps.min_contacts) + ")";
  if (count > static_cast<std::size_t>(caps.max_contacts))
    return std::to_string(count) + " contacts (accepted: at most " + std::to_string(caps.max_contacts) + ")";
  return std::nullopt;
}

}  // namespace detail
}  // namespace inertigrasp::quality
