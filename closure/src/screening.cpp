#include "screening.hpp"

#include <inertigrasp/core/error.hpp>

#include <cmath>
#include <sstream>

namespace inertigrasp::closure::detail {

void validate_options(const ClosureOptions& options) {
  wrench::validate(options.conventions.cone);
  (void)wrench::given_torque_scale(options.conventions.rho.value);  // throws unless finite and > 0
  if (!options.conventions.reference_point.allFinite())
    throw InputError("force closure: the reference point (centre of mass) is not finite");
  if (!std::isfinite(options.tolerance) || options.tolerance < 0.0 || options.tolerance >= 1e-2) {
    std::ostringstream out;
    out << "force closure: tolerance = " << options.tolerance << " (accepted: finite, 0 <= tolerance < 1e-2)";
    throw InputError(out.str());
  }
}

std::optional<std::string> degenerate_contacts(std::span<const wrench::Contact> contacts,
                                               const ClosureOptions& options) {
  if (contacts.size() < 2)
    return "fewer than 2 contacts (" + std::to_string(contacts.size()) + "): never force closure";
  if (auto problem = wrench::contacts_problem(contacts)) return problem;
  double extent = 0.0;
  for (const auto& a : contacts)
    for (const auto& b : contacts) extent = std::max(extent, (a.position - b.position).norm());
  const double coincident = options.tolerance * std::max(extent, options.conventions.rho.value);
  for (std::size_t i = 0; i < contacts.size(); ++i)
    for (std::size_t j = i + 1; j < contacts.size(); ++j)
      if ((contacts[i].position - contacts[j].position).norm() <= coincident)
        return "contacts " + std::to_string(i) + " and " + std::to_string(j) + " coincide";
  return std::nullopt;
}

std::optional<std::string> capability_mismatch(const ClosureCapabilities& capabilities,
                                               std::span<const wrench::Contact> contacts) {
  const auto n = static_cast<int>(contacts.size());
  if (n < capabilities.min_contacts || n > capabilities.max_contacts) {
    std::ostringstream out;
    out << n << " contacts (accepted: " << capabilities.min_contacts;
    if (capabilities.max_contacts != capabilities.min_contacts) out << " to " << capabilities.max_contacts;
    out << ")";
    return out.str();
  }
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto model = contacts[i].model;
    const bool accepted = (model == wrench::ContactModel::Frictionless && capabilities.frictionless) ||
                          (model == wrench::ContactModel::HardFinger && capabilities.hard_finger) ||
                          (model == wrench::ContactModel::SoftFinger && capabilities.soft_finger);
    if (!accepted) return "contact " + std::to_string(i) + ": " + wrench::to_string(model) + " contacts not supported";
  }
  return std::nullopt;
}

ClosureResult decided(bool force_closure, std::optional<double> margin, std::string reason) {
  ClosureResult result;
  result.force_closure = force_closure;
  result.status = ClosureStatus::Decided;
  result.margin = margin;
  result.reason = std::move(reason);
  return result;
}

ClosureResult undecided(ClosureStatus status, std::string reason) {
  ClosureResult result;
  result.status = status;
  result.reason = std::move(reason);
  return result;
}

std::optional<ClosureResult> rank_deficiency(const wrench::WrenchMatrix& wrenches, double relative_tolerance) {
  const int rank = wrench::wrench_rank(wrenches, std::max(relative_tolerance, 1e-12));
  if (rank >= 6) return std::nullopt;
  return decided(false, 0.0,
                 "wrench rank " + std::to_string(rank) + " < 6: some wrench direction cannot be resisted");
}

}  // namespace inertigrasp::closure::detail
