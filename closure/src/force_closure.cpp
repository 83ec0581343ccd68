#include "registered_tests.hpp"
#include "screening.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>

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
  for (const ForceClosureTest* test : force_closure_tests())
    if (test->id() == id) return test;
  return nullptr;
}

ClosureResult test_force_closure(std::string_view id, std::span<const wrench::Contact> contacts,
                                 const ClosureOptions& options) {
  const ForceClosureTest* test = find_force_closure_test(id);
  if (test == nullptr) {
    std::string known;
    for (const ForceClosureTest* t : force_closure_tests()) known += (known.empty() ? "" : ", ") + std::string(t->id());
    throw InputError("force-closure test '" + std::string(id) + "' is unknown (known: " + known + ")");
  }
  return test->test(contacts, options);
}

}  // namespace inertigrasp::closure
