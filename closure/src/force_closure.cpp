#include "registered_tests.hpp"
#include "screening.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/core/error.hpp>
#include <inertigrasp/core/registry.hpp>

#include <array>

namespace inertigrasp::closure {

const char* to_string(ClosureStatus status) {
  switch (status) {
    case ClosureStatus::Decided: return "decided";
    case ClosureStatus::DegenerateInput: return "degenerate-input";
    case ClosureStatus::NotApplicable: return "not-applicable";
    case ClosureStatus::Failed: return "failed";
  }
  return "unknown";
}

std::optional<std::string> ForceClosureTest::why_not_applicable(std::span<const wrench::Contact> contacts) const {
  return detail::capability_mismatch(capabilities(), contacts);
}

ClosureResult ForceClosureTest::test(std::span<const wrench::Contact> contacts, const ClosureOptions& options) const {
  return detail::run_screened(*this, contacts, options, [&] { return decide(contacts, options); });
}

std::span<const ForceClosureTest* const> force_closure_tests() {
  // Built on first use (thread-safe static initialisation): the instances live
  // in their own translation units, whose static-init order is unspecified.
  static const std::array<const ForceClosureTest*, 7> registry{
      &detail::li_geometric_test(), &detail::li_geometric_coulomb_test(), &detail::nguyen_antipodal_test(),
      &detail::lp_margin_test(),    &detail::lp_exact_test(),          &detail::hull_qhull_test(),
      &detail::hull_exact_test(),
  };
  return registry;
}

const ForceClosureTest* find_force_closure_test(std::string_view id) {
  return find_in_registry(force_closure_tests(), id);
}

const ForceClosureTest& force_closure_test(std::string_view id) {
  return find_or_throw(force_closure_tests(), id, "force-closure test");
}

ClosureResult test_force_closure(std::string_view id, std::span<const wrench::Contact> contacts,
                                 const ClosureOptions& options) {
  return force_closure_test(id).test(contacts, options);
}

}  // namespace inertigrasp::closure
